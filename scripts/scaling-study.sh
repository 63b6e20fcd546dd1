#!/usr/bin/env bash
# The scaling study of docs/performance.md: the dam break at about 2e4, 1e5 and 1e6
# particles in 2D and 1e5 in 3D, on 1 and 2 threads, recorded to a CSV and plotted.
# Usage: scripts/scaling-study.sh [OUT_DIR]   (about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/scaling}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/dam-break target/release/scaling-plot "$bin/"
rm -f "$out/scaling.csv"
for threads in 1 2; do
    "$bin/dam-break" --dp 0.01 --steps 400 --threads "$threads" --record "$out/scaling.csv"
    "$bin/dam-break" --dp 0.0045 --steps 100 --threads "$threads" --record "$out/scaling.csv"
    "$bin/dam-break" --dp 0.0014 --steps 12 --threads "$threads" --record "$out/scaling.csv"
    "$bin/dam-break" --dim 3 --dp 0.02 --span 0.4 --steps 40 --threads "$threads" --record "$out/scaling.csv"
done
"$bin/scaling-plot" "$out/scaling.csv" "$out/scaling.png"
cat "$out/scaling.csv"
