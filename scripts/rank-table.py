#!/usr/bin/env python3
"""The table of docs/performance.md ("Several ranks: measured on this machine") from the
CSV that scripts/rank-study.sh writes: for each case, the median wall time of the runs
of 2 ranks x 1 thread and of 1 process x 2 threads, and their ratio; where the program
reports its step loop's own time (the dam break), the same for that.

Usage: scripts/rank-table.py RANK_STUDY.csv
"""

import csv
import statistics
import sys
from collections import defaultdict


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scripts/rank-table.py RANK_STUDY.csv")
    path = sys.argv[1]
    runs = defaultdict(list)
    loops = defaultdict(list)
    commits = set()
    with open(path, newline="") as f:
        for line, row in enumerate(csv.DictReader(f), start=2):
            try:
                key = (row["case"], int(row["ranks"]), int(row["threads"]))
                runs[key].append(float(row["wall_s"]))
                if row["loop_s"]:
                    loops[key].append(float(row["loop_s"]))
                commits.add(row["commit"])
            except (KeyError, ValueError) as e:
                sys.exit(f"{path}, line {line}: {e}")
    print(f"From `{path}` (commit {', '.join(sorted(commits))}), medians of each layout's runs:")
    print()
    print("| case | time | runs | 2 ranks x 1 thread (s) | 1 rank x 2 threads (s) | ratio (2 ranks / 1 rank) | all runs, 2 ranks | all runs, 1 rank |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    fmt = lambda xs: ", ".join(f"{x:.1f}" for x in xs)
    for case in sorted({k[0] for k in runs}):
        for what, table in (("process", runs), ("step loop", loops)):
            two = table.get((case, 2, 1), [])
            one = table.get((case, 1, 2), [])
            if not two and not one:
                continue
            if not two or not one:
                sys.exit(f"{path}: case {case} lacks one of the two layouts ({what})")
            m2, m1 = statistics.median(two), statistics.median(one)
            print(f"| {case} | {what} | {len(two)} + {len(one)} | {m2:.1f} | {m1:.1f} | {m2 / m1:.2f} | {fmt(two)} | {fmt(one)} |")

if __name__ == "__main__":
    main()
