#!/usr/bin/env python3
"""The case B memory table of docs/performance.md ("Memory"), from the CSV that
scripts/case-b-memory.sh writes.

Usage: scripts/case-b-memory-table.py CSV

One row per case and binary: the peaks of its rounds (MB), their median per particle,
and the median above the program's own: per particle more than the same binary's
median peak at d0/dp = 5 (the case whose name says "the program's own").
"""
import csv
import statistics
import sys



def main():
    rows = {}
    with open(sys.argv[1], encoding="utf-8") as f:
        for r in csv.DictReader(f):
            rows.setdefault((r["case"], r["binary"]), []).append((int(r["particles"]), int(r["peak_kb"])))
    own = {}
    for (case, binary), runs in rows.items():
        if "the program's own" in case:
            own[binary] = (runs[0][0], statistics.median(kb for _, kb in runs))
    print("| case | binary | peaks (MB) | bytes a particle | above the program's own |")
    print("| --- | --- | --- | --- | --- |")
    for (case, binary), runs in rows.items():
        if "the program's own" in case:
            continue
        n = runs[0][0]
        median = statistics.median(kb for _, kb in runs)
        peaks = ", ".join(f"{kb * 1024 / 1e6:.1f}" for _, kb in runs)
        n0, kb0 = own.get(binary, (0, 0))
        above = (median - kb0) * 1024 / (n - n0)
        print(f"| {case} | {binary} | {peaks} | {median * 1024 / n:.0f} B | {above:.0f} B |")
    for binary, (n0, kb0) in own.items():
        print(f"\nThe program's own ({binary}): {kb0 * 1024 / 1e6:.1f} MB at {n0:,} particles.", end="")
    print()


if __name__ == "__main__":
    main()
