#!/usr/bin/python3
"""Compares `wimu identify` with independent ARMA(1,1) estimators on the same windows.

Run with Debian's /usr/bin/python3 (python3-statsmodels, python3-scipy):
    tools/identify/compare_statsmodels.py --wimu build/release/wimu INPUT [--min-agreement 0.95]
or on files written by `wimu identify INPUT --preprocessed-out P.csv --windows-out W.csv`:
    tools/identify/compare_statsmodels.py --preprocessed P.csv --windows W.csv

For every window (300 fitted samples, the window's mean removed as the tool does) it fits
statsmodels ARIMA(1,0,1) without a constant by exact Gaussian ML (statsmodels reports
ar.L1 = -a and ma.L1 = +b) and scipy least squares on the conditional prediction errors, and
compares (a, b) with the tool's. Exit status 1 when fewer than --min-agreement of the windows
agree within --tolerance on both a and b. It also times statsmodels, scipy and the tool's own
per-window fit (`wimu identify --no-order-check --quiet`, whole run divided by the windows).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
import warnings


def read_csv(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(rows))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input", nargs="?", help="recording for `wimu identify` (with --wimu)")
    parser.add_argument("--wimu", help="the wimu executable")
    parser.add_argument("--preprocessed", help="--preprocessed-out CSV of wimu identify")
    parser.add_argument("--windows", help="--windows-out CSV of wimu identify")
    parser.add_argument("--tolerance", type=float, default=0.01)
    parser.add_argument("--min-agreement", type=float, default=0.95)
    parser.add_argument("--window", type=int, default=300)
    parser.add_argument("--max-windows", type=int, default=0, help="compare only the first N windows (0 = all)")
    args = parser.parse_args()

    try:
        import numpy as np
        from scipy.optimize import least_squares
        from statsmodels.tsa.arima.model import ARIMA
    except ImportError as e:  # the python3 first on PATH may lack them: say which one to use
        print(f"compare_statsmodels: {e}; run with /usr/bin/python3 (python3-statsmodels, python3-scipy)",
              file=sys.stderr)
        return 77  # ctest's skip code

    tool_seconds = None
    with tempfile.TemporaryDirectory() as tmp:
        if args.wimu:
            if not args.input:
                parser.error("--wimu needs INPUT")
            pre = os.path.join(tmp, "p.csv")
            win = os.path.join(tmp, "w.csv")
            subprocess.run([args.wimu, "identify", args.input, "--preprocessed-out", pre, "--windows-out", win,
                            "--quiet", "--no-order-check"], check=True, stdout=subprocess.DEVNULL)
            runs = 5
            start = time.perf_counter()
            for _ in range(runs):
                subprocess.run([args.wimu, "identify", args.input, "--quiet", "--no-order-check"], check=True,
                               stdout=subprocess.DEVNULL)
            tool_seconds = (time.perf_counter() - start) / runs
        else:
            if not (args.preprocessed and args.windows):
                parser.error("give --wimu and INPUT, or --preprocessed and --windows")
            pre, win = args.preprocessed, args.windows
        series = read_csv(pre)
        windows = read_csv(win)

    # Rebuild the windows exactly as the tool cut them: per segment, consecutive blocks of N.
    by_segment = {}
    for row in series:
        by_segment.setdefault(int(row.get("segment", 0) or 0), []).append(float(row["value_m"]))
    blocks = []
    for seg in sorted(by_segment):
        v = by_segment[seg]
        for k in range(len(v) // args.window):
            blocks.append(np.array(v[k * args.window:(k + 1) * args.window]))
    if len(blocks) != len(windows):
        print(f"compare_statsmodels: {len(blocks)} windows in the series, {len(windows)} in the table", file=sys.stderr)
        return 1
    if args.max_windows:
        blocks, windows = blocks[:args.max_windows], windows[:args.max_windows]

    def css_residuals(p, y):
        phi, theta = p
        e = np.zeros_like(y)
        for k in range(1, len(y)):
            e[k] = y[k] - phi * y[k - 1] - theta * e[k - 1]
        return e[1:]

    agree = 0
    agree_scipy = 0
    t_sm = 0.0
    t_sp = 0.0
    worst = 0.0
    for y, row in zip(blocks, windows):
        y = y - y.mean()
        a_tool, b_tool = float(row["a"]), float(row["b"])
        start = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = ARIMA(y, order=(1, 0, 1), trend="n").fit()
        t_sm += time.perf_counter() - start
        a_sm, b_sm = -res.params[0], res.params[1]
        start = time.perf_counter()
        ls = least_squares(css_residuals, x0=[0.5, 0.0], args=(y,), bounds=([-0.999, -0.999], [0.999, 0.999]))
        t_sp += time.perf_counter() - start
        a_sp, b_sp = -ls.x[0], ls.x[1]
        d = max(abs(a_sm - a_tool), abs(b_sm - b_tool))
        worst = max(worst, d)
        agree += d <= args.tolerance
        agree_scipy += max(abs(a_sp - a_tool), abs(b_sp - b_tool)) <= args.tolerance
    n = len(blocks)
    rate = agree / n if n else 0.0
    print(f"windows: {n}")
    print(f"(a, b) within {args.tolerance} of statsmodels ARIMA(1,0,1) exact ML: {agree}/{n} = {100 * rate:.1f} %"
          f" (largest difference {worst:.4f})")
    print(f"(a, b) within {args.tolerance} of scipy conditional least squares: {agree_scipy}/{n}")
    print(f"time per window: statsmodels {1e3 * t_sm / n:.2f} ms, scipy least squares {1e3 * t_sp / n:.2f} ms", end="")
    if tool_seconds is not None:
        print(f", wimu identify {1e6 * tool_seconds / n:.1f} us (whole run incl. start-up, reading, pre-processing,"
              f" whiteness; see the benchmark for the fit alone)")
    else:
        print()
    return 0 if rate >= args.min_agreement else 1


if __name__ == "__main__":
    sys.exit(main())
