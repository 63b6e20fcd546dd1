#!/usr/bin/env bash
# The scaling study of docs/performance.md: the dam break at about 2e4, 1e5 and 1e6
# particles in 2D and 1e5 in 3D, on 1 and 2 threads, recorded to a CSV and plotted.
# Usage: scripts/scaling-study.sh [OUT_DIR]   (about 3 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/scaling}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/dam-break target/release/scaling-plot "$bin/"
rm -f "$out/scaling.csv"
# Three rounds, the thread counts alternating, so that a noisy minute on this shared
# machine spoils one run of a case and not all; the plot and table take medians.
for round in 1 2 3; do
    for threads in 1 2; do
        echo "round $round, $threads thread(s)"
        "$bin/dam-break" --dp 0.01 --steps 400 --threads "$threads" --record "$out/scaling.csv"
        "$bin/dam-break" --dp 0.0045 --steps 100 --threads "$threads" --record "$out/scaling.csv"
        "$bin/dam-break" --dp 0.0014 --steps 24 --threads "$threads" --record "$out/scaling.csv"
        "$bin/dam-break" --dim 3 --dp 0.02 --span 0.4 --steps 40 --threads "$threads" --record "$out/scaling.csv"
    done
done
"$bin/scaling-plot" "$out/scaling.csv" "$out/scaling.png" | tee "$out/scaling.md"
