#!/usr/bin/env python3
"""The pair-loop tables of docs/performance.md, from the runs' own output.

Usage: scripts/pair-loop-table.py FILE...

A file of side-by-side example runs (lines `== CASE BINARY round N`, each followed by
the example's `steps: S, wall time: T s, particle-steps/s: R ...` line) gives one row per
case and binary: the wall times and rates of its rounds, their medians, and the ratio
of each binary's median rate to the first binary's. Where each run is also followed by
a `cpu U user S sys E wall` line (`/usr/bin/time -f "cpu %U user %S sys %e wall"`),
two more columns give the runs' user CPU times and the ratio of the first binary's
median to each binary's: on a machine that other work shares, a process's CPU time
counts only while it runs. A file of criterion output (lines
`Benchmarking GROUP/CASE/LOOP/N` followed by `time: [lo median hi]`) gives one row per
benchmark with its median and range, and the ratio of the one-pair loop's median to
each loop's.
"""
import re
import statistics
import sys


def runs(lines):
    rows = {}
    cpu = {}
    key = None
    last = None
    for line in lines:
        m = re.match(r"== (.+) (\S+) round (\d+)", line)
        if m:
            key = (m.group(1), m.group(2))
            continue
        m = re.search(r"wall time: ([0-9.]+) s, particle-steps/s: ([0-9.e+]+)", line)
        if m and key:
            rows.setdefault(key, []).append((float(m.group(1)), float(m.group(2))))
            last, key = key, None
            continue
        m = re.match(r"cpu ([0-9.]+) user", line)
        if m and last:
            cpu.setdefault(last, []).append(float(m.group(1)))
            last = None
    timed = bool(cpu)
    extra = " user CPU (s) | CPU ratio |" if timed else ""
    print("| case | binary | wall times (s) | particle-steps/s (10^6) | median rate (10^6) | ratio |" + extra)
    print("| --- | --- | --- | --- | --- | --- |" + (" --- | --- |" if timed else ""))
    first = {}
    first_cpu = {}
    for (case, binary), values in rows.items():
        rate = statistics.median(r for _, r in values)
        first.setdefault(case, rate)
        times = ", ".join(f"{t:.2f}" for t, _ in values)
        rates = ", ".join(f"{r / 1e6:.2f}" for _, r in values)
        line = f"| {case} | {binary} | {times} | {rates} | {rate / 1e6:.2f} | {rate / first[case]:.2f} |"
        if timed:
            spent = cpu.get((case, binary), [])
            if spent:
                median = statistics.median(spent)
                first_cpu.setdefault(case, median)
                line += f" {', '.join(f'{c:.1f}' for c in spent)} | {first_cpu[case] / median:.2f} |"
            else:
                line += " | |"
        print(line)


def criterion(lines):
    rows = []
    name = None
    for line in lines:
        m = re.match(r"Benchmarking (\S+)$", line.strip())
        if m:
            name = m.group(1)
            continue
        m = re.search(r"time:\s+\[([0-9.]+) (\S+) ([0-9.]+) (\S+) ([0-9.]+) (\S+)\]", line)
        if m and name:
            scale = {"ns": 1e-6, "µs": 1e-3, "us": 1e-3, "ms": 1.0, "s": 1e3}[m.group(4)]
            lo, mid, hi = (float(m.group(k)) * scale for k in (1, 3, 5))
            rows.append((name, lo, mid, hi))
            name = None
    reference = {}
    for name, _, mid, _ in rows:
        case, loop = name.split("/")[1], name.split("/")[2]
        if loop == "one-pair":
            reference[case] = mid
    print("| case | loop | particles | median (ms) | range (ms) | one-pair / this |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, lo, mid, hi in rows:
        _, case, loop, n = name.split("/")
        ratio = reference[case] / mid if case in reference else float("nan")
        print(f"| {case} | {loop} | {int(n):,} | {mid:.2f} | {lo:.2f}-{hi:.2f} | {ratio:.2f} |")


def main():
    for path in sys.argv[1:]:
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        if any(line.startswith("Benchmarking") for line in lines):
            criterion(lines)
        else:
            runs(lines)
        print()


if __name__ == "__main__":
    main()
