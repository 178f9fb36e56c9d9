"""`wimu` against bad input: every case must fail with a clear one-line reason, create or change
no file, and never write over an input; write failures (a full disk, /dev/full) must exit
non-zero and leave no truncated file. Expected values are written here by hand, not produced
by the code under test.  Usage: test_bad_input_cli.py WIMU MAKE_STATIC_CSV WORKDIR"""
import json
import math
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tty

wimu, make_static, work = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(*args, fsize=None, stdin=None):
    def limit():
        # A "full disk" of `fsize` bytes per file: writes beyond it fail with EFBIG.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    return subprocess.run([wimu, *args], capture_output=True, text=True, stdin=stdin,
                          preexec_fn=limit if fsize is not None else None, timeout=300)


def path(name):
    return os.path.join(work, name)


def listing():
    return sorted(os.listdir(work))


def refused(r, *needles, what):
    ok = r.returncode != 0 and all(n in r.stderr for n in needles)
    check(ok, f"{what}: expected a refusal naming {needles}; rc {r.returncode}, stderr: {r.stderr.strip()}")
    lines = [l for l in r.stderr.splitlines() if l.strip() and not l.startswith("Run with --help")]
    check(len(lines) <= 1, f"{what}: one-line message, got {lines}")


def read(p):
    with open(p, "rb") as f:
        return f.read()


# Inputs made once: a short capture and truth, a static recording, a filter from design.
capture, truth = path("in.bin"), path("in-truth.csv")
r = run("sim", "--scenario", "static", "--seconds", "4", "--out", capture, "--truth", truth)
assert r.returncode == 0, r.stderr
static_csv = path("static.csv")
subprocess.run([make_static, static_csv, "600", "5"], check=True)
model = path("model.json")
r = run("identify", static_csv, "--json", model, "--quiet")
assert r.returncode == 0, r.stdout + r.stderr
good_filter = path("filter.json")
r = run("design", model, "--out", good_filter)
assert r.returncode == 0, r.stderr


# --- Filters: the DC gain must be in [1/64, 1.99]; Q2.29 integers must fit 32 bits. ---------
def filter_file(name, b0, b1, a1, raw=None):
    p = path(name)
    with open(p, "w") as f:
        f.write(raw if raw is not None else json.dumps({"b0_q29": b0, "b1_q29": b1, "a1_q29": a1}))
    return p


one = 1 << 29
bad_filters = [
    (filter_file("f-zero.json", 0, 0, 0), "DC gain", "all-zero filter (relative_m frozen at 0)"),
    (filter_file("f-invert.json", -one, 0, 0), "DC gain", "inverting filter (gain -1)"),
    (filter_file("f-tiny.json", one // 128, 0, 0), "DC gain", "DC gain 1/128, below 1/64"),
    (filter_file("f-wrap.json", 0, 0, 0, raw='{"b0_q29": 4831838208, "b1_q29": 0, "a1_q29": 0}'),
     "does not fit", "b0 that wraps to 1.0 in 32 bits"),
    (filter_file("f-neg-wrap.json", 0, 0, 0, raw='{"b0_q29": 536870912, "b1_q29": -6442450944, "a1_q29": 0}'),
     "does not fit", "b1 below -2^31"),
    (filter_file("f-float.json", 0, 0, 0, raw='{"b0_q29": 536870912.5, "b1_q29": 0, "a1_q29": 0}'),
     "not an integer", "a fractional coefficient"),
]
for f, needle, what in bad_filters:
    before = listing()
    out = path("cap-filter.bin")
    r = run("sim", "--scenario", "static", "--seconds", "1", "--filter", f, "--out", out)
    refused(r, needle, os.path.basename(f), what=f"sim --filter {what}")
    check(listing() == before, f"sim --filter {what}: no file created")
    r = run("replay", capture, "--filter", f, "--out", path("replay-filter.csv"))
    check(r.returncode != 0 and needle in r.stderr, f"replay --filter {what}: {r.stderr.strip()}")
    r = run("send", "--port", "/dev/null", "--timeout", "0.1", "filter", f)
    check(r.returncode != 0 and needle in r.stderr, f"send filter {what}: refused before sending: {r.stderr.strip()}")
r = run("sim", "--scenario", "static", "--seconds", "1", "--filter", good_filter, "--out", path("cap-good-filter.bin"))
check(r.returncode == 0, "sim --filter with a filter from design: " + r.stderr)
for words, what in ((["filter", "1", "2"], "two integers"), (["filter", "0x10", "0", "0"], "hex"),
                    (["filter", "4831838208", "0", "0"], "beyond 32 bits"), (["filter", "1.5", "0", "0"], "fraction")):
    r = run("send", "--port", "/dev/null", "--timeout", "0.1", *words)
    check(r.returncode != 0 and "filter" in r.stderr and "no reply" not in r.stderr,
          f"send {' '.join(words)} ({what}) refused by the parser: {r.stderr.strip()}")

# --- Numeric options: checked against their range before anything narrows them. ------------
range_cases = [
    (["--oss", "258"], "258"), (["--oss", "256"], "256"), (["--oss", "-1"], "-1"), (["--oss", "010"], None),
    (["--ma", "65537"], "65537"), (["--ma", "0"], "0"), (["--ma", "0x10"], "0x10"),
    (["--p0-pa", "4294967296"], "4294967296"), (["--p0-pa", "1e5"], "1e5"),
    (["--seed", "-1"], "-1"), (["--seconds", "nan"], "nan"), (["--seconds", "0"], None),
    (["--seconds", "-5"], None), (["--seconds", "inf"], None), (["--speed", "inf"], None),
    (["--speed", "0"], None), (["--link-bytes", "-1"], None),
]
for extra, needle in range_cases:
    before = listing()
    r = run("sim", "--scenario", "static", "--out", path("cap-range.bin"), "--truth", path("truth-range.csv"), *extra)
    what = "sim " + " ".join(extra)
    check(r.returncode != 0, f"{what} refused (rc {r.returncode})")
    if needle is not None:
        check(needle in r.stderr, f"{what}: the message quotes the value: {r.stderr.strip()}")
    check(listing() == before, f"{what}: no capture or truth file left behind")
# --oss 010 is not octal 8 but refused as a non-decimal form; --oss 2 works.
r = run("sim", "--scenario", "static", "--seconds", "1", "--oss", "2", "--out", path("cap-oss2.bin"))
check(r.returncode == 0, "sim --oss 2 works: " + r.stderr)

for cmd in (["stream", "--port", "/dev/null"], ["send", "--port", "/dev/null", "info"]):
    for opt in ("--seconds", "--timeout"):
        if cmd[0] == "send" and opt == "--seconds":
            continue
        for value in ("-1", "nan", "inf", "x"):
            before = listing()
            r = run(*cmd, opt, value, "--out" if cmd[0] == "stream" else "--baud",
                    path("s.csv") if cmd[0] == "stream" else "115200")
            check(r.returncode != 0 and opt in r.stderr, f"{cmd[0]} {opt} {value} refused: {r.stderr.strip()}")
            check(listing() == before, f"{cmd[0]} {opt} {value}: no file")
r = run("evaluate", "--truth", truth, "--estimate", path("decoded-for-evaluate.csv"), "--max-lag-s", "nan")
check(r.returncode != 0 and "--max-lag-s" in r.stderr, "evaluate --max-lag-s nan refused: " + r.stderr.strip())
r = run("paper", "--seed", "-1", "--out", path("paper-out"))
check(r.returncode != 0 and "--seed" in r.stderr and not os.path.exists(path("paper-out")),
      "paper --seed -1 refused: " + r.stderr.strip())
r = run("design", model, "--fs", "0")
check(r.returncode != 0 and "(0, 1000000]" in r.stderr and "1.79769" not in r.stderr,
      "design --fs 0 prints a readable range: " + r.stderr.strip())
r = run("design", model, "--unity-hz", "30")
check(r.returncode != 0 and "Nyquist" in r.stderr, "design --unity-hz above fs/2: " + r.stderr.strip())

# --- sim --pty --out: the capture holds what the pty carried. -------------------------------
pty_capture = path("pty.bin")
r = run("sim", "--scenario", "static", "--seconds", "1", "--speed", "50", "--pty", "--out", pty_capture)
check(r.returncode == 0, "sim --pty --out: " + r.stderr)
if r.returncode == 0:
    check(os.path.getsize(pty_capture) > 500, f"sim --pty --out wrote the bytes: {os.path.getsize(pty_capture)} bytes")
    d = run("decode", pty_capture, "--out", path("pty.csv"))
    rows = [l for l in open(path("pty.csv")) if l[0].isdigit()] if d.returncode == 0 else []
    check(d.returncode == 0 and len(rows) >= 40, f"the pty capture decodes: {len(rows)} samples, {d.stderr.strip()}")
r = run("sim", "--scenario", "static", "--seconds", "1", "--pty", "--out", "-")
check(r.returncode != 0 and "--pty" in r.stderr, "sim --pty --out - refused: " + r.stderr.strip())

# --- Outputs on a full disk: non-zero exit, no truncated file, an old file kept whole. -------
decoded = path("decoded.csv")
check(run("decode", capture, "--out", decoded).returncode == 0, "decode")
decoded_size = os.path.getsize(decoded)
old = b"old content that must survive\n"
full_disk = [
    (["decode", capture, "--out", path("full-decode.csv")], [path("full-decode.csv")], 4096),
    (["sim", "--scenario", "static", "--seconds", "4", "--out", path("full-cap.bin"), "--truth", path("full-truth.csv")],
     [path("full-cap.bin"), path("full-truth.csv")], 4096),
    (["identify", static_csv, "--quiet", "--json", path("full-model.json")], [path("full-model.json")], 2048),
    (["identify", static_csv, "--quiet", "--windows-out", path("full-windows.csv")], [path("full-windows.csv")], 1024),
    (["allan", static_csv, "--out", path("full-allan.csv")], [path("full-allan.csv")], 300),
    (["design", model, "--out", path("full-filter.json")], [path("full-filter.json")], 200),
    (["sim", "--scenario", "static", "--seconds", "4", "--out", path("full-can-cap.bin"), "--candump", path("full-candump.log")],
     [path("full-can-cap.bin"), path("full-candump.log")], 4096),
]
for args, outputs, limit in full_disk:
    what = " ".join(a if not a.startswith(work) else os.path.basename(a) for a in args[:2])
    for p in outputs:
        with open(p, "wb") as f:
            f.write(old)
    r = run(*args, fsize=limit)
    check(r.returncode != 0, f"{what} on a full disk ({limit} bytes per file) exits non-zero (rc {r.returncode})")
    for p in outputs:
        check(read(p) == old, f"{what} on a full disk: {os.path.basename(p)} keeps its old content")
    check(not any(n.startswith(".full-") for n in os.listdir(work)), f"{what}: no temporary file left")
for args in (["design", model, "--out", "/dev/full"],
             ["sim", "--scenario", "static", "--seconds", "1", "--out", path("devfull-cap.bin"), "--truth", "/dev/full"],
             ["decode", capture, "--out", "/dev/full"],
             ["identify", static_csv, "--quiet", "--json", "/dev/full"],
             ["sim", "--scenario", "static", "--seconds", "1", "--out", path("devfull-can-cap.bin"), "--candump", "/dev/full"]):
    before = listing()
    r = run(*args)
    check(r.returncode != 0 and "/dev/full" in r.stderr, f"{args[0]} writing /dev/full fails: rc {r.returncode} {r.stderr.strip()}")
    check(listing() == before, f"{args[0]} writing /dev/full: no other output left")
r = run("decode", capture, "--out", "/dev/null")
check(r.returncode == 0, "decode --out /dev/null (a device is written directly): " + r.stderr)
r = run("decode", capture)
check(r.returncode == 0 and r.stdout.count("\n") > 100, "decode to stdout by default")

# --- An output over an input is refused, whatever its spelling. ----------------------------
same = [
    (["decode", capture, "--out", capture], capture),
    (["decode", capture, "--out", os.path.join(work, ".", "in.bin")], capture),
    (["identify", static_csv, "--json", static_csv], static_csv),
    (["identify", static_csv, "--windows-out", static_csv], static_csv),
    (["allan", static_csv, "--out", static_csv], static_csv),
    (["design", model, "--out", model], model),
    (["evaluate", "--truth", truth, "--estimate", decoded, "--plot", decoded], decoded),
]
os.link(capture, path("in-link.bin"))
same.append((["decode", path("in-link.bin"), "--out", capture], capture))
for args, victim in same:
    content = read(victim)
    r = run(*args)
    refused(r, "input", what=" ".join(os.path.basename(a) for a in args))
    check(read(victim) == content, f"{' '.join(args[:1])}: the input is untouched")
before = listing()
r = run("sim", "--scenario", "static", "--seconds", "1", "--out", path("F"), "--truth", path("F"))
refused(r, "same file", what="sim --out F --truth F")
check(listing() == before, "sim --out F --truth F: no file")
os.makedirs(path("sub"), exist_ok=True)
r = run("stream", "--port", "/dev/null", "--out", path("F"), "--capture", os.path.join(work, "sub", "..", "F"))
refused(r, "same file", what="stream --out F --capture F")

# --- Messages name what the user gave. ------------------------------------------------------
# A capture spanning a restart (two runs concatenated): the error names the capture.
restart = path("restart.bin")
with open(restart, "wb") as f:
    f.write(read(capture) + read(capture))
r = run("identify", restart)
check(r.returncode != 0 and "restart.bin" in r.stderr and "wimu-identify-" not in r.stderr,
      "identify error on a capture names the capture: " + r.stderr.strip())
d = path("a-directory")
os.makedirs(d)
for args, what in ((["decode", d], "decode"), (["identify", d], "identify"), (["allan", d], "allan"),
                   (["design", d], "design"), (["evaluate", "--truth", d, "--estimate", decoded], "evaluate"),
                   (["sim", "--scenario", "static", "--seconds", "1", "--out", path("c.bin"), "--commands", d], "sim --commands"),
                   (["sim", "--scenario", "static", "--seconds", "1", "--out", path("c.bin"), "--filter", d], "sim --filter"),
                   (["decode", capture, "--out", d], "decode --out DIR")):
    r = run(*args)
    refused(r, d, "directory", what=f"{what} with a directory")


def commands_file(name, text):
    p = path(name)
    with open(p, "w") as f:
        f.write(text)
    return p


for text, what in (("0x10 rezero\n", "hex time"), ("1e0 rezero\n", "exponent"), ("inf rezero\n", "infinity"),
                   ("-1 rezero\n", "negative"), ("+1 rezero\n", "sign"), ("1,5 rezero\n", "comma")):
    cf = commands_file("cmds-bad.txt", text)
    r = run("sim", "--scenario", "static", "--seconds", "2", "--out", path("c.bin"), "--commands", cf)
    refused(r, "cmds-bad.txt:1", "decimal", what=f"--commands with a {what}")
    check(not os.path.exists(path("c.bin")), f"--commands with a {what}: no capture")
cf = commands_file("cmds-late.txt", "1.5 rezero\n100 method C\n")
r = run("sim", "--scenario", "static", "--seconds", "2", "--out", path("c.bin"), "--commands", cf)
check(r.returncode == 0 and "cmds-late.txt:2" in r.stderr and "warning" in r.stderr and "cmds-late.txt:1" not in r.stderr,
      "a command timed after the end gets a warning: " + r.stderr.strip())

# stream discards what waited on the port before it opened: stale frames are not recorded.
master, slave = os.openpty()
tty.setraw(slave)
os.write(master, read(capture)[:2000])
slave_name = os.ttyname(slave)
r = run("stream", "--port", slave_name, "--timeout", "1", "--out", path("stale.csv"), "--capture", path("stale.bin"))
check(r.returncode != 0 and "no frame" in r.stderr, "stream on a port with only stale bytes: " + r.stderr.strip())
check(not os.path.exists(path("stale.csv")) and not os.path.exists(path("stale.bin")),
      "stream: no samples CSV or capture from stale bytes or a silent port")
os.close(master)
os.close(slave)

# --- identify on data it cannot model: a distinct exit status and a JSON that says why. ------
def altitude_csv(name, f):
    p = path(name)
    rng = random.Random(7)
    with open(p, "w") as out:
        out.write("t_s,altitude_m\n")
        for k in range(30000):
            t = k * 0.02
            out.write(f"{t:.2f},{f(t, rng):.6f}\n")
    return p


unmodelled = [
    ("white.csv", lambda t, rng: 250.0 + rng.gauss(0.0, 0.3), "white noise"),
    ("sine.csv", lambda t, rng: 250.0 + 2.0 * math.sin(2 * math.pi * 0.05 * t) + rng.gauss(0.0, 0.01), "a sine"),
    ("ramp.csv", lambda t, rng: 250.0 + 0.01 * t + 0.5 * math.sin(2 * math.pi * 0.3 * t), "a ramp with a swing"),
]
for name, fn, what in unmodelled:
    src = altitude_csv(name, fn)
    out = path(name + ".model.json")
    r = run("identify", src, "--quiet", "--json", out)
    check(r.returncode == 3, f"identify on {what} exits 3 (no usable model): rc {r.returncode} {r.stderr.strip()}")
    if not os.path.exists(out):
        check(False, f"identify on {what}: the model JSON is written, saying why it is unusable")
        continue
    j = json.load(open(out))
    check(j.get("usable") is False and j.get("problems") and j.get("advice"),
          f"identify on {what}: usable false with problems and advice: {j.get('usable')} {j.get('problems')}")
    r = run("design", out)
    check(r.returncode != 0 and "no usable model" in r.stderr and "is not a number" not in r.stderr,
          f"design on the model of {what} explains: {r.stderr.strip()}")
j = json.load(open(model))
check(j.get("usable") is True and j.get("problems") == [], "a static recording gives a usable model")

print("FAILED" if failures else "PASSED", len(failures))
sys.exit(1 if failures else 0)
