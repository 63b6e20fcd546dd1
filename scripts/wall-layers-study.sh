#!/usr/bin/env bash
# Every run here keeps coefsound 10, the main job's until 2026-12-21, and the diffusion
# switched off next to walls (--diffusion-scope away-from-walls), the default until
# 2026-12-22, when the documented runs were made (docs/solitary-box.md).
# The wall-layers study of docs/validation.md ("Wall layers"):
#   still:  the main job's flume cut to 15 m around the box (paddle at 45 m, far wall at
# 60 m), the paddle never started, 1.2 s from the hydrostatic start, C_z sampled every
# 0.005 s; DBC and mDBC at d0/dp = 10, 20 and 40 with the default walls (one kernel
# support thick), and at d0/dp = 20 with the two layers of before. About 1, 3 and 15
# minutes a run on 2 cores;
#   case-b: the main job at d0/dp = 10 with two wall layers (the default's three are
#           the convergence study's run), about 5 minutes.
# Then the tables, from the runs' own CSV files:
#   scripts/wall-layers-study.sh OUT_DIR [still|case-b|tables]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/wall-layers-study}
part=${2:-all}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/solitary-box target/release/results-table "$bin/"
still() {
    local name=$1
    shift
    if [[ ! -f $out/still/$name/summary.csv ]]; then
        echo "$name: $*"
        "$bin/solitary-box" --paddle-x 45 --end-x 60 --settle 1000 --t-end 1.2 \
            --frame-interval 0 --sample-interval 0.005 --force --coefsound 10 --diffusion-scope away-from-walls --out "$out/still/$name" "$@" \
            >"$out/still/$name.log"
    fi
}
if [[ $part == all || $part == still ]]; then
    mkdir -p "$out/still"
    for boundary in dbc mdbc; do
        still "$boundary-d0dp20-2layers" --boundary "$boundary" --dp 0.05 --layers 2
        for dp in 0.1 0.05 0.025; do
            still "$boundary-d0dp$(awk "BEGIN { print 1 / $dp }")" --boundary "$boundary" --dp "$dp"
        done
    done
fi
if [[ $part == all || $part == case-b ]]; then
    if [[ ! -f $out/case-b/d0dp10-2layers/summary.csv ]]; then
        echo "case B, d0/dp = 10, two wall layers"
        "$bin/solitary-box" --dp 0.1 --layers 2 --coefsound 10 --diffusion-scope away-from-walls --frame-interval 0 --force \
            --out "$out/case-b/d0dp10-2layers" >"$out/case-b-d0dp10-2layers.log"
    fi
fi
if [[ $part == all || $part == tables ]]; then
    "$bin/results-table" still-box "$out"/still/*/
    "$bin/results-table" box "$out"/case-b/*/summary.csv
fi
