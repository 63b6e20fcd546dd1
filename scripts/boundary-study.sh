#!/usr/bin/env bash
# Every run here keeps coefsound 10, the main job's until 2026-12-21, and the diffusion
# switched off next to walls (--diffusion-scope away-from-walls), the default until
# 2026-12-22, when the documented runs were made (docs/solitary-box.md).
# The boundary study of docs/validation.md ("Boundaries: DBC and mDBC"): DBC against
# mDBC (English et al. 2022) in
#   flume:  issue 13's side-by-side flume (d = 0.2 m, H/d = 0.3, d/dp = 20, 6 m, gauges
#           at 1 and 2 m), with the default model, with coefh 1, and with particle
#           shifting (about 4 min a run);
#   case-b: the main job (d0/dp = 20) with mDBC, and again with every initial position
#           moved by 1e-6 dp (about 20 min a run on 2 cores).
# Then the tables, from the runs' own CSV files. A part can be run alone, to split the
# study across sittings: scripts/boundary-study.sh OUT_DIR flume|case-b|tables
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/boundary-study}
part=${2:-all}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/solitary-flume target/release/solitary-box target/release/results-table "$bin/"
flume() {
    local name=$1
    shift
    echo "$name: $*"
    "$bin/solitary-flume" --depth 0.2 --ratios 0.3 --dp-ratio 0.05 --length 6 --gauge-x 2 \
        --t-end 2.65 --coefsound 10 --diffusion-scope away-from-walls --out "$out/flume/$name" "$@" >"$out/flume/$name.log"
}
if [[ $part == all || $part == flume ]]; then
    mkdir -p "$out/flume"
    flume dbc-coefh1.2 --boundary dbc --coefh 1.2
    flume mdbc-coefh1.2 --boundary mdbc --coefh 1.2
    flume dbc-coefh1 --boundary dbc --coefh 1.0
    flume mdbc-coefh1 --boundary mdbc --coefh 1.0
    flume dbc-coefh1.2-shifting --boundary dbc --coefh 1.2 --shifting
    flume mdbc-coefh1.2-shifting --boundary mdbc --coefh 1.2 --shifting
fi
if [[ $part == all || $part == case-b ]]; then
    for run in mdbc mdbc-perturbed; do
        extra=()
        [[ $run == *perturbed ]] && extra=(--perturb 1e-6)
        if [[ ! -f $out/case-b/$run/summary.csv ]]; then
            echo "case B $run"
            "$bin/solitary-box" --boundary mdbc --coefsound 10 --diffusion-scope away-from-walls --frame-interval 0 --resume \
                --out "$out/case-b/$run" "${extra[@]}" >"$out/case-b-$run.log"
        fi
    done
fi
if [[ $part == all || $part == tables ]]; then
    "$bin/results-table" crests 0.06 "$out"/flume/*/
    ls "$out"/case-b/*/summary.csv >/dev/null 2>&1 &&
        "$bin/results-table" box "$out"/case-b/*/summary.csv
fi
