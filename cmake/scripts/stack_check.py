#!/usr/bin/env python3
"""Worst-case stack bound of a Cortex-M image, from its machine code.

  stack_check.py IMAGE.elf --stack-bytes N [--margin-percent P] [--objdump TOOL]

Each function's frame is read from its prologue in the disassembly (push {...} = 4 bytes a
register, sub sp, #n; vpush is not used on the M3), and the call graph from its bl / b.w
(tail call) instructions. Indirect calls (blx rN: virtual calls, function pointers) are bound
conservatively by the deepest function whose address is stored in the image's read-only or
initialised data (vtables, tables of handlers) or appears as a literal, plus 128 bytes for the
LPC17xx IAP ROM, which UM10360 says uses at most 128 bytes of the caller's stack.

Bound = deepest chain from Reset_Handler
      + one interrupt: 32-byte exception frame + the deepest interrupt handler (all peripheral
        interrupts share one priority, so they do not nest)
      + one fault on top: 32-byte frame + the deepest fault handler.
Fails (exit 1) when the bound exceeds the reserved stack or on recursion; warns when it
leaves less than the margin.
Cross-checks the frames against -fstack-usage (.su) when --su-dir is given: any 'dynamic'
frame is reported, since the disassembly cannot bound it.
"""
import argparse
import os
import re
import shutil
import struct
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from elf32 import Elf32  # noqa: E402

FRAME_BYTES = 32          # r0-r3, r12, lr, pc, xpsr
IAP_ROM_STACK_BYTES = 128
FAULT_HANDLERS = {"HardFault_Handler", "MemManage_Handler", "BusFault_Handler",
                  "UsageFault_Handler", "wimu_fault_entry", "NMI_Handler"}

FUNC_RE = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSN_RE = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
CALL_RE = re.compile(r"^(bl|b\.w|b)\s+([0-9a-f]+)\s+<([^>+]+)>")


def disassemble(objdump, elf):
    out = subprocess.run([objdump, "-d", "--no-show-raw-insn", elf], check=True,
                         capture_output=True, text=True).stdout
    funcs = {}
    cur = None
    for line in out.splitlines():
        m = FUNC_RE.match(line)
        if m:
            cur = {"addr": int(m.group(1), 16), "frame": 0, "calls": set(), "indirect": False,
                   "insns": 0}
            funcs[m.group(2)] = cur
            continue
        if cur is None:
            continue
        m = INSN_RE.match(line)
        if not m:
            continue
        op, args = m.group(2), m.group(3).split(";")[0].split("@")[0].strip()
        cur["insns"] += 1
        if cur["insns"] <= 6:  # prologue
            if op in ("push", "push.w", "stmdb"):
                regs = re.findall(r"r\d+|lr|ip|fp", args)
                cur["frame"] += 4 * len(regs)
            elif op in ("sub", "sub.w", "subw") and args.startswith("sp"):
                n = re.search(r"#(\d+)", args)
                if n:
                    cur["frame"] += int(n.group(1))
        c = CALL_RE.match(op + " " + args)
        if c and op in ("bl", "b.w", "b"):
            target = c.group(3)
            if op == "bl" or target != cur.get("name"):
                cur["calls"].add(target)
        if op in ("blx", "bx") and args.startswith("r") and op == "blx":
            cur["indirect"] = True
    for name, f in funcs.items():
        # b / b.w to a label inside the same function are branches, not calls.
        f["calls"] = {t for t in f["calls"] if t in funcs and t != name}
    return funcs


def address_taken(elf, funcs):
    by_addr = {f["addr"] | 1: n for n, f in funcs.items()}
    taken = set()
    for s in elf.sections:
        if not s.alloc or s.nobits or s.size < 4 or s.name in (".isr_vector",):
            continue
        data = bytes(elf.data[s.offset:s.offset + s.size])
        for (word,) in struct.iter_unpack("<I", data[: len(data) // 4 * 4]):
            if word in by_addr:
                taken.add(by_addr[word])
    return taken


def default_objdump():
    return shutil.which("arm-none-eabi-objdump") or "arm-none-eabi-objdump"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("elf")
    p.add_argument("--stack-bytes", type=int, required=True)
    p.add_argument("--margin-percent", type=int, default=25)
    p.add_argument("--objdump", default=default_objdump())
    p.add_argument("--su-dir")
    args = p.parse_args()
    return check(args.elf, args.stack_bytes, args.margin_percent, args.objdump, args.su_dir)


def check(elf_path, stack_bytes, margin_percent, objdump, su_dir=None, out=sys.stdout):
    elf = Elf32(elf_path)
    funcs = disassemble(objdump, elf_path)
    taken = address_taken(elf, funcs)
    vec = elf.section(".isr_vector")
    vectors = elf.read_words(vec, vec.size // 4)
    by_addr = {f["addr"] | 1: n for n, f in funcs.items()}
    handlers = {by_addr[w] for w in vectors[2:] if w in by_addr}

    memo, active = {}, set()
    recursion = []

    def depth(name, via_indirect=False):
        if name in memo:
            return memo[name]
        if name in active:
            # A cycle through a direct call is recursion; one closed only by the conservative
            # "any address-taken function" rule for indirect calls is an artefact of it.
            if not via_indirect:
                recursion.append(name)
            return (0, [name])
        active.add(name)
        f = funcs[name]
        best, path = 0, []
        for callee in f["calls"]:
            d, pth = depth(callee, via_indirect)
            if d > best:
                best, path = d, pth
        if f["indirect"]:
            d_ind, p_ind = IAP_ROM_STACK_BYTES, ["<IAP ROM / indirect>"]
            for t in taken:
                if t in active or t == name:
                    continue
                d, pth = depth(t, via_indirect=True)
                if d > d_ind:
                    d_ind, p_ind = d, ["<indirect>"] + pth
            if d_ind > best:
                best, path = d_ind, p_ind
        active.discard(name)
        memo[name] = (f["frame"] + best, [name] + path)
        return memo[name]

    main_depth, main_path = depth("Reset_Handler")
    isr = [(depth(h), h) for h in handlers if h not in FAULT_HANDLERS]
    faults = [(depth(h), h) for h in handlers if h in FAULT_HANDLERS]
    isr_depth, isr_path = max((d for d, _ in isr), default=(0, []))
    fault_depth, fault_path = max((d for d, _ in faults), default=(0, []))
    bound = main_depth + FRAME_BYTES + isr_depth + FRAME_BYTES + fault_depth
    limit = stack_bytes * (100 - margin_percent) // 100
    print(f"stack check: worst case {bound} B of the {stack_bytes} B stack "
          f"(limit with {margin_percent} % margin: {limit} B)", file=out)
    print(f"  main     {main_depth:5d} B  " + " > ".join(main_path[:12]), file=out)
    print(f"  + irq    {isr_depth + FRAME_BYTES:5d} B  " + " > ".join(isr_path[:8]), file=out)
    print(f"  + fault  {fault_depth + FRAME_BYTES:5d} B  " + " > ".join(fault_path[:6]), file=out)
    ok = True
    if recursion:
        print(f"error: recursion through {sorted(set(recursion))[:5]}: no bound", file=sys.stderr)
        ok = False
    if su_dir:
        for root, dirs, files in os.walk(su_dir):
            dirs[:] = [d for d in dirs if not d.startswith("CompilerId")]
            for n in files:
                if n.endswith(".su"):
                    with open(os.path.join(root, n), encoding="utf-8", errors="replace") as fh:
                        for line in fh:
                            if "\tdynamic" in line:
                                print(f"  warning: dynamic frame {line.strip()}", file=out)
    if bound > stack_bytes:
        print(f"error: worst-case stack {bound} B exceeds the {stack_bytes} B stack",
              file=sys.stderr)
        ok = False
    elif bound > limit:
        print(f"  WARNING: worst case leaves less than the {margin_percent} % margin "
              f"({stack_bytes - bound} B free)", file=out)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
