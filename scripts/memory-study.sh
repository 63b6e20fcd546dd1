#!/usr/bin/env bash
# Peak memory per particle of the dam break (docs/performance.md, "Memory"; issue 19):
# each dam-break binary given (default: this checkout's, built here) at a few sizes in 2D
# and 3D, a few steps each on one thread (the peak is reached at the first grid and list
# build and held from then on), every run appended to OUT_DIR/<label>.csv through
# `dam-break --record`; then the table. A label names each binary (LABEL=PATH; the
# default label is the commit). About 3 minutes a binary on 2 cores.
#   scripts/memory-study.sh OUT_DIR [LABEL=PATH ...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/memory}
shift || true
mkdir -p "$out"
bins=("$@")
if [[ ${#bins[@]} -eq 0 ]]; then
    cargo build --release -p sphwave-examples --bin dam-break
    bins=("$(git rev-parse --short HEAD)=target/release/dam-break")
fi
runs=(
    "--dp 0.05 --steps 5"
    "--dp 0.01 --steps 20"
    "--dp 0.004 --steps 20"
    "--dp 0.0014 --steps 4"
    "--dim 3 --dp 0.02 --steps 4"
    "--dim 3 --dp 0.01 --steps 2"
)
for entry in "${bins[@]}"; do
    label=${entry%%=*}
    bin=${entry#*=}
    csv="$out/$label.csv"
    rm -f "$csv"
    for run in "${runs[@]}"; do
        # shellcheck disable=SC2086
        "$bin" $run --threads 1 --record "$csv" >/dev/null
    done
done
python3 scripts/memory-table.py "$out"/*.csv
