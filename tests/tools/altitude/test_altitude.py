#!/usr/bin/env python3
"""`wimu altitude` against the ISA formula evaluated here in double precision.

Usage: test_altitude.py WIMU
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from timeout_scale import scaled  # noqa: E402

T0, L, R, G = 288.15, 0.0065, 287.058, 9.80665


def isa(p, p0):
    return T0 / L * (1.0 - (p / p0) ** (R * L / G))


def run(wimu, *args):
    return subprocess.run([wimu, "altitude", *args], capture_output=True, text=True,
                          timeout=scaled(30))


def main():
    wimu = sys.argv[1]
    failures = []
    cases = [(101325, None), (101325, 101325), (30000, None), (110000, None), (89875, None),
             (30000, 90000), (30000, 110000), (110000, 90000), (100000, 100000), (95000, 101000)]
    for p, p0 in cases:
        args = ["--pressure-pa", str(p)] + ([] if p0 is None else ["--p0-pa", str(p0)])
        r = run(wimu, *args)
        m = re.fullmatch(r"altitude_m=(-?\d+\.(\d+))\n", r.stdout)
        if r.returncode != 0 or not m or len(m.group(2)) < 4:
            failures.append(f"{args}: rc={r.returncode} out={r.stdout!r} err={r.stderr!r}")
            continue
        expected = isa(p, 101325 if p0 is None else p0)
        if abs(float(m.group(1)) - expected) > 0.001:
            failures.append(f"{args}: {m.group(1)} vs {expected:.6f}")
    bad = [["--pressure-pa", "29999"], ["--pressure-pa", "110001"], ["--pressure-pa", "abc"],
           ["--pressure-pa", "101325.5"], ["--pressure-pa", "1e5"], ["--pressure-pa", ""],
           ["--pressure-pa", "101325", "--p0-pa", "80000"],
           ["--pressure-pa", "101325", "--p0-pa", "x"], ["--pressure-pa", "99999999999"], []]
    for args in bad:
        r = run(wimu, *args)
        lines = [line for line in r.stderr.splitlines() if line.strip()]
        if r.returncode == 0 or r.stdout or not lines:
            failures.append(f"bad {args}: rc={r.returncode} out={r.stdout!r} err={r.stderr!r}")
        elif args and len(lines) != 1:
            failures.append(f"bad {args}: not one line: {r.stderr!r}")
    for f in failures:
        print("FAIL", f)
    print(f"{len(cases) + len(bad)} cases, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
