#!/usr/bin/env bash
# The formulation study of docs/validation.md ("Formulation and smoothing length"):
# issue 13's side-by-side flume (d = 0.2 m, H/d = 0.3, d/dp = 20, a Rayleigh piston, a
# 6 m flume, coefsound 10, alpha 0.01, delta 0.1), gauges at 1 and 2 m, run in each
# configuration; then the table of crests and level drifts, from the gauge CSVs. The
# `sphwave` runs pin --diffusion-scope away-from-walls, the `sphwave` formulation's until
# 2026-12-22; the documented runs (2026-12-16) also started from GenCase's masses, the
# preset's start until commit 0815d35, which `--formulation sphwave` no longer gives.
# `sphwave-fluid-pairs` is today's default, beside `sphwave-away-from-walls`.
# Usage: scripts/formulation-study.sh [OUT_DIR]   (about 40 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/formulation-study}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/solitary-flume target/release/results-table "$bin/"
flume() {
    local name=$1
    shift
    echo "$name: $*"
    "$bin/solitary-flume" --depth 0.2 --ratios 0.3 --dp-ratio 0.05 --length 6 --gauge-x 2 \
        --t-end 2.65 --coefsound 10 --coefh 1.0 --out "$out/$name" "$@" >"$out/$name.log"
}
flume paper-molteni --formulation paper --diffusion molteni-colagrossi
flume paper-no-diffusion --formulation paper --delta 0
flume paper-no-diffusion-no-viscosity --formulation paper --delta 0 --alpha 0
flume sphwave-molteni --formulation sphwave --diffusion-scope away-from-walls --diffusion molteni-colagrossi
flume dualsphysics-molteni --formulation dualsphysics --diffusion molteni-colagrossi
flume paper-fourtakas --formulation paper --diffusion fourtakas
flume sphwave-fourtakas --formulation sphwave --diffusion-scope away-from-walls --diffusion fourtakas
flume dualsphysics-fourtakas --formulation dualsphysics --diffusion fourtakas
flume sphwave-fourtakas-coefh1.2 --formulation sphwave --diffusion-scope away-from-walls --diffusion fourtakas --coefh 1.2
flume sphwave-fourtakas-coefh1.41 --formulation sphwave --diffusion-scope away-from-walls --diffusion fourtakas --coefh 1.41421356
flume sphwave-away-from-walls --formulation sphwave --diffusion-scope away-from-walls --diffusion fourtakas --coefh 1.2
flume sphwave-fluid-pairs --formulation sphwave --diffusion fourtakas --coefh 1.2
"$bin/results-table" crests 0.06 "$out"/*/
