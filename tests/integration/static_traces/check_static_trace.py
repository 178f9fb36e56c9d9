#!/usr/bin/env python3
"""check_static_trace.py WIMU TRACE.raw.csv WORKDIR

The recorded static traces (tests/data/static/) through the firmware pipeline on the PC
(`wimu replay`), per method: every row becomes a valid sample, the bias is captured after one
second, and the relative altitude of a unit lying still has the spread the noise model and
each method give. Stdlib only.

Expected spreads, derived from the simulator's noise (tau 0.7 s, sigma_c 0.27 m, white
0.47 m at 50 Hz in oss 0, scaled 5/6 and 4/6 for oss 1 and 2, plus a slow drift of 0.2 m over
1200 s which a 10-minute trace only partly shows):
  A: total SD = sqrt(sigma_c^2 + sigma_u^2 + drift) ~ 0.54 m at oss 0
  B: the 4-point average divides the white variance by 4 and barely touches the correlated
     part: sqrt(0.27^2 + 0.47^2/4 + drift) ~ 0.36 m
  C: the whitening filter (DC gain ~0.21) shrinks the slow parts; SD well below B's.
The bounds below are wide enough for one 10-minute realisation (the slow drift dominates the
uncertainty) and tight enough to catch a broken stage (a lost factor, a wrong scale).
"""
import csv
import math
import os
import subprocess
import sys


def replay(wimu, trace, method, out):
    subprocess.run([wimu, "replay", trace, "--method", method, "--out", out], check=True)
    with open(out, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    col = {name: i for i, name in enumerate(header)}
    return col, data


def sd(values):
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)), m


def main():
    wimu, trace, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    with open(trace) as f:
        n_rows = sum(1 for line in f if not line.startswith("#")) - 1
        f.seek(0)
        oss = int(next(r for r in csv.DictReader(l for l in f if not l.startswith("#")))["oss"])
    white = 0.47 * (0.06, 0.05, 0.04)[oss] / 0.06
    bounds = {  # method: (min SD, max SD) of relative_m
        "A": (0.8 * math.hypot(0.27, white), 1.6 * math.hypot(0.27, white)),
        "B": (0.8 * math.hypot(0.27, white / 2), 1.6 * math.hypot(0.27, white / 2)),
        "C": (0.02, 0.8 * math.hypot(0.27, white / 2)),
    }
    failures = []
    sds = {}
    for method in "ABC":
        col, data = replay(wimu, trace, method, os.path.join(work, f"{method}.csv"))
        if len(data) != n_rows:
            failures.append(f"{method}: {len(data)} samples for {n_rows} rows")
        flags = [int(r[col["flags"]]) for r in data]
        if any(f & 0x8000 for f in flags):
            failures.append(f"{method}: a sample has no data (flag 0x8000)")
        not_valid = [i for i, f in enumerate(flags) if f & 0x0400]
        if not_valid != list(range(49)):
            failures.append(f"{method}: relative not valid at {not_valid[:5]}..., expected 0..48")
        if any(r[col["method"]] != method for r in data):
            failures.append(f"{method}: method column differs")
        rel = [float(r[col["relative_m"]]) for r in data[49:]]
        s, m = sd(rel)
        sds[method] = s
        lo, hi = bounds[method]
        print(f"{os.path.basename(trace)} method {method}: relative_m mean {m:+.3f} m, SD {s:.3f} m"
              f" (bounds {lo:.3f}..{hi:.3f})")
        if not lo <= s <= hi:
            failures.append(f"{method}: SD {s:.3f} m outside {lo:.3f}..{hi:.3f}")
        if abs(m) > 3 * s + 0.5:
            failures.append(f"{method}: mean {m:.3f} m far from the captured bias")
    if not sds["C"] < sds["B"] < sds["A"]:
        failures.append(f"expected SD(C) < SD(B) < SD(A), got {sds}")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
