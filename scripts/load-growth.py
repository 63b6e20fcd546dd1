#!/usr/bin/env python3
"""The growth of an oscillation in a load series: per window of WINDOW seconds, the
mean of C_z, its half-range (max - min) / 2, the frequency of its largest Fourier
component (the window's mean removed) and the half-range of C_x, as a markdown table.

Usage: scripts/load-growth.py LOADS_CSV [WINDOW]   (the `<case>_loads.csv` of a run,
columns time, box_Fx, box_Fz, box_Cx, box_Cz; WINDOW 0.5 s by default). Needs numpy.
"""

import sys

import numpy as np


def main():
    path = sys.argv[1]
    window = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
    d = np.genfromtxt(path, delimiter=",", names=True)
    t, cz, cx = d["time"], d["box_Cz"], d["box_Cx"]
    dt = float(np.median(np.diff(t)))
    print(f"From `{path}`, sampled every {dt:.4g} s (Nyquist {0.5 / dt:.0f} Hz).\n")
    print("| window (s) | mean C_z | half-range of C_z | strongest frequency (Hz) | half-range of C_x |")
    print("| --- | --- | --- | --- | --- |")
    for a in np.arange(0.0, t[-1], window):
        m = (t >= a) & (t < a + window)
        if m.sum() < 10:
            continue
        z = cz[m] - cz[m].mean()
        spectrum = np.abs(np.fft.rfft(z))
        f = np.fft.rfftfreq(len(z), dt)
        peak = f[1 + np.argmax(spectrum[1:])]
        print(f"| {a:.1f}-{a + window:.1f} | {cz[m].mean():.4f} | {0.5 * np.ptp(cz[m]):.4f} | "
              f"{peak:.1f} | {0.5 * np.ptp(cx[m]):.1e} |")


if __name__ == "__main__":
    main()
