#!/usr/bin/env python3
"""The memory table of docs/performance.md ("Memory") from the CSV files that
scripts/memory-study.sh writes (one per binary, named <label>.csv): for each run, the
peak resident memory per particle, and the same above the smallest run's peak (the
program, its libraries and threads: what a particle adds, which is what a large run
pays).

Usage: scripts/memory-table.py LABEL.csv [LABEL.csv ...]
"""

import csv
import os
import sys


def read(path):
    rows = []
    with open(path, newline="") as f:
        for line, row in enumerate(csv.DictReader(f), start=2):
            try:
                n = int(row["particles"])
                peak = float(row["bytes_per_particle"]) * n
                rows.append((int(row["dim"]), n, peak))
            except (KeyError, ValueError) as e:
                sys.exit(f"{path}:{line}: {e}")
    if not rows:
        sys.exit(f"{path}: no runs")
    return rows


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: scripts/memory-table.py LABEL.csv [LABEL.csv ...]")
    tables = {os.path.basename(p).removesuffix(".csv"): read(p) for p in sys.argv[1:]}
    labels = list(tables)
    base = {label: min(rows, key=lambda r: r[1])[2] for label, rows in tables.items()}
    cases = sorted({(d, n) for rows in tables.values() for d, n, _ in rows})
    head = "| case | particles |"
    rule = "| --- | --- |"
    for label in labels:
        head += f" {label}: peak per particle | {label}: above the program's own |"
        rule += " --- | --- |"
    print(head)
    print(rule)
    for d, n in cases:
        line = f"| {d}D | {n:,} |"
        for label in labels:
            peak = next((p for dd, nn, p in tables[label] if (dd, nn) == (d, n)), None)
            if peak is None:
                line += " - | - |"
            else:
                line += f" {peak / n:,.0f} B | {(peak - base[label]) / n:,.0f} B |"
        print(line)
    print()
    print(
        "Peak resident memory (VmHWM) of `dam-break --threads 1`; 'above the program's "
        "own': less the smallest run's peak ("
        + ", ".join(f"{label} {base[label] / 1e6:.1f} MB" for label in labels)
        + ")."
    )


if __name__ == "__main__":
    main()
