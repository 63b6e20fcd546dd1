#!/usr/bin/env bash
# Every run here keeps coefsound 10, the main job's until 2026-12-21, and the diffusion
# switched off next to walls (--diffusion-scope away-from-walls), the default until
# 2026-12-22, when the documented runs were made (docs/solitary-box.md).
# The study of docs/validation.md ("A start in balance"): the paper's box in still water
# (the main job's flume cut to 15 m around the box, paddle at 45 m, far wall at 60 m,
# the paddle never started, 1.2 s from the start, C_z sampled every 0.005 s), DBC and
# mDBC, from the balanced start and from DualSPHysics's GenCase start
# (--start reference-mass), at d0/dp = 10, 20 and 40. About 1, 3 and 15 minutes a run
# on 2 cores; a finished run is skipped, so the study can be split across sittings.
# Then the table, from the runs' own CSV files:
#   scripts/start-study.sh OUT_DIR [runs|tables] [RESOLUTIONS, default "10 20 40"]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/start-study}
part=${2:-all}
resolutions=${3:-10 20 40}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/solitary-box target/release/results-table "$bin/"
git rev-parse --short HEAD >>"$out/commits"
if [[ $part == all || $part == runs ]]; then
    for resolution in $resolutions; do
        dp=$(awk "BEGIN { print 1 / $resolution }")
        for start in balanced reference-mass; do
            for boundary in dbc mdbc; do
                name=$boundary-$start-d0dp$resolution
                [[ -f $out/$name/summary.csv ]] && continue
                echo "$name"
                "$bin/solitary-box" --paddle-x 45 --end-x 60 --settle 1000 --t-end 1.2 \
                    --frame-interval 0 --sample-interval 0.005 --force --boundary "$boundary" --coefsound 10 --diffusion-scope away-from-walls \
                    --start "$start" --dp "$dp" --out "$out/$name" >"$out/$name.log"
            done
        done
    done
fi
if [[ $part == all || $part == tables ]]; then
    "$bin/results-table" still-box "$out"/*/
fi
