#!/usr/bin/env python3
"""Checks the built LPC1768 image files: the valid-user-code checksum in .bin and .elf, a
deliberate non-locking CRP word at 0x2FC, an ARM ELF whose reset vector is a Thumb address
inside flash, and the .hex agreeing with the .bin.

usage: test_lpc1768_image.py BUILD_DIR
"""
import os
import shutil
import struct
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "cmake",
                                "scripts"))
from elf32 import Elf32  # noqa: E402

LOCKING_CRP = {0x12345678: "CRP1", 0x87654321: "CRP2", 0x43218765: "CRP3", 0x4E697370: "NO_ISP"}
BUILD_DIR = None


def load_hex(path):
    """Intel HEX to {address: byte}."""
    memory, base = {}, 0
    with open(path, encoding="ascii") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            if not line.startswith(":"):
                raise ValueError(f"{path}:{n}: not an Intel HEX record")
            rec = bytes.fromhex(line[1:])
            if sum(rec) & 0xFF:
                raise ValueError(f"{path}:{n}: bad record checksum")
            count, addr, kind = rec[0], (rec[1] << 8) | rec[2], rec[3]
            payload = rec[4:4 + count]
            if kind == 0:
                for i, b in enumerate(payload):
                    memory[base + addr + i] = b
            elif kind == 4:
                base = ((payload[0] << 8) | payload[1]) << 16
            elif kind == 2:
                base = ((payload[0] << 8) | payload[1]) << 4
    return memory


class Lpc1768Image(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.elf_path = os.path.join(BUILD_DIR, "wimu-lpc1768.elf")
        cls.bin_path = os.path.join(BUILD_DIR, "wimu-lpc1768.bin")
        cls.hex_path = os.path.join(BUILD_DIR, "wimu-lpc1768.hex")
        for p in (cls.elf_path, cls.bin_path, cls.hex_path):
            if not os.path.isfile(p):
                raise AssertionError(f"{p} is missing: build the lpc1768 preset first "
                                     "(cmake --preset lpc1768 && cmake --build --preset lpc1768)")
        with open(cls.bin_path, "rb") as f:
            cls.bin = f.read()

    def test_bin_vector_checksum(self):
        words = struct.unpack_from("<8I", self.bin, 0)
        self.assertEqual(sum(words) & 0xFFFFFFFF, 0, f"first eight words {words}")

    def test_elf_vector_checksum(self):
        elf = Elf32(self.elf_path)
        vec = elf.section(".isr_vector")
        self.assertEqual(vec.addr, 0)
        words = elf.read_words(vec, 8)
        self.assertEqual(sum(words) & 0xFFFFFFFF, 0)
        self.assertEqual(words, list(struct.unpack_from("<8I", self.bin, 0)))

    def test_crp_word_is_deliberate_and_not_locking(self):
        self.assertGreaterEqual(len(self.bin), 0x300)
        (crp,) = struct.unpack_from("<I", self.bin, 0x2FC)
        self.assertNotIn(crp, LOCKING_CRP, f"CRP word 0x{crp:08X} is {LOCKING_CRP.get(crp)}")
        self.assertEqual(crp, 0xFFFFFFFF, "the startup code writes 0xFFFFFFFF (no CRP)")
        elf = Elf32(self.elf_path)
        self.assertEqual(elf.section(".crp").addr, 0x2FC)

    def test_elf_is_arm_with_thumb_reset_vector_in_flash(self):
        elf = Elf32(self.elf_path)
        self.assertEqual(elf.machine, Elf32.EM_ARM)
        sp, reset = struct.unpack_from("<2I", self.bin, 0)
        self.assertEqual(reset & 1, 1, "reset vector must have the Thumb bit set")
        self.assertLess(reset & ~1, 512 * 1024, "reset handler must be in flash")
        self.assertEqual(sp, 0x10007FE0, "initial SP just below the 32 bytes IAP uses")
        readelf = shutil.which("arm-none-eabi-readelf")
        self.assertIsNotNone(readelf, "arm-none-eabi-readelf is not installed")
        out = subprocess.run([readelf, "-h", self.elf_path], check=True, capture_output=True,
                             text=True).stdout
        self.assertRegex(out, r"Machine:\s+ARM")

    def test_hex_matches_bin(self):
        memory = load_hex(self.hex_path)
        self.assertEqual(max(memory) + 1, len(self.bin), "hex and bin end at different addresses")
        for addr, byte in enumerate(self.bin):
            # objcopy fills the gaps between sections of the .bin with 0; the .hex omits them.
            self.assertEqual(memory.get(addr, 0), byte, f"hex and bin differ at 0x{addr:X}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    BUILD_DIR = sys.argv.pop(1)
    unittest.main(verbosity=2)
