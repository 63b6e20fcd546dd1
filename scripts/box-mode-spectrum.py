#!/usr/bin/env python3
"""The box's acoustic mode in case B's load series (docs/solitary-box.md, "Sensitivity to
round-off"): for each run folder, the frequency and amplitude of the largest Fourier
component of C_z (about its mean) between 1 and 8 Hz, 0.05 Hz apart, over still water
before the wave (1 to 8.5 s) and after it has passed (15 s to the end, where the run
goes on past 15 s).

    scripts/box-mode-spectrum.py DIR...
"""
import cmath
import csv
import math
import sys


def strongest(samples, lo=1.0, hi=8.0, step=0.05):
    mean = sum(c for _, c in samples) / len(samples)
    best = (0.0, 0.0)
    for k in range(int(round((hi - lo) / step)) + 1):
        f = lo + k * step
        s = sum((c - mean) * cmath.exp(-2j * math.pi * f * t) for t, c in samples)
        amp = 2.0 * abs(s) / len(samples)
        if amp > best[1]:
            best = (f, amp)
    return best


print("| run | window (s) | frequency (Hz) | amplitude of C_z |")
print("| --- | --- | --- | --- |")
for folder in sys.argv[1:]:
    rows = list(csv.DictReader(open(f"{folder}/box_Hd0.300_loads.csv")))
    series = [(float(r["time"]), float(r["box_Cz"])) for r in rows]
    end = series[-1][0]
    for lo, hi in [(1.0, 8.5), (15.0, end)]:
        window = [(t, c) for t, c in series if lo <= t <= hi]
        if len(window) < 2:  # a run that ended before the window (to t = 15 s)
            continue
        f, a = strongest(window)
        print(f"| {folder.rstrip('/').split('/')[-1]} | {lo:.1f}-{hi:.1f} | {f:.2f} | {a:.4f} |")
