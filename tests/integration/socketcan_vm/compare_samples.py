#!/usr/bin/env python3
"""Compares the samples `wimu can-dump` received over CAN with those `wimu decode` read from the
UART capture of the same simulation: same samples (by t_s), same values in every column CAN
carries. Numbers are compared to the printing precision of the coarser of the two files.

usage: compare_samples.py CAN.csv UART.csv
"""
import csv
import sys

COLUMNS = ["oss", "temperature_c", "pressure_pa", "altitude_m", "relative_m", "method", "flags"]


def read(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = list(csv.DictReader(lines))
    if not rows:
        sys.exit(f"compare_samples: {path}: no samples")
    return rows


def decimals(text):
    return len(text.split(".", 1)[1]) if "." in text else 0


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    can_rows, uart_rows = read(sys.argv[1]), read(sys.argv[2])
    uart_by_t = {round(float(r["t_s"]) * 50): r for r in uart_rows}
    can_by_t = {round(float(r["t_s"]) * 50): r for r in can_rows}
    missing = sorted(set(uart_by_t) - set(can_by_t))
    extra = sorted(set(can_by_t) - set(uart_by_t))
    problems = []
    if missing:
        problems.append(f"{len(missing)} UART samples missing on CAN (first index {missing[0]})")
    if extra:
        problems.append(f"{len(extra)} CAN samples not in the UART capture (first {extra[0]})")
    for index in sorted(set(can_by_t) & set(uart_by_t)):
        c, u = can_by_t[index], uart_by_t[index]
        for col in COLUMNS:
            if col not in u:
                problems.append(f"UART CSV has no column {col}")
                continue
            a, b = c[col].strip(), u[col].strip()
            if a == "" or b == "":
                same = a == b  # both CSVs leave a value empty exactly when it is not valid
            elif col == "method":
                same = a.upper() == b.upper() or {a, b} in ({"A", "0"}, {"B", "1"}, {"C", "2"})
            else:
                tol = 0.5 * 10 ** -min(decimals(a), decimals(b)) + 1e-9
                same = abs(float(a) - float(b)) <= tol
            if not same:
                problems.append(f"sample {index} {col}: CAN {a} UART {b}")
        if len(problems) > 20:
            break
    if problems:
        print("\n".join(problems[:20]), file=sys.stderr)
        return 1
    print(f"compare_samples: {len(can_by_t)} samples identical over CAN and UART "
          f"({', '.join(COLUMNS)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
