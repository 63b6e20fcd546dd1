#!/usr/bin/env bash
# The convergence and sensitivity study of the main job (docs/solitary-box.md,
# "Convergence" and "Sensitivity to round-off"), H/d = 0.3. With the diffusion switched
# off next to walls (the default until 2026-12-22, pinned here for those runs): at
# coefsound 10 (the default until 2026-12-21) d0/dp = 10, 20 and 40, d0/dp = 20 again
# with every initial position moved by 1e-6 dp, and that pair with mDBC; at coefsound 20
# the round-off pair at d0/dp = 20, then d0/dp = 10 and 30 (to t = 15 s, past the load
# window's end at 14.6 s) and 40. About 5 min, 4 x 20 min, 3 h, then 2 x 40 min, 5 min,
# 50 min and 4 h on 2 cores (more when shared). Then today's defaults (coefsound 20, the
# diffusion on every fluid pair, the `-fp` runs): the same five runs, about 20 min each
# at d0/dp = 20, 3 min at 10, 45 min at 30 and 100 min at 40 on 2 cores. Each run checkpoints every 5 minutes; run
# the script again to go on where it stopped (a finished run is skipped), so the study
# can be split across sittings. Then the tables, from the runs' summaries:
#   scripts/convergence-study.sh OUT_DIR [runs|tables]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/convergence}
part=${2:-all}
mkdir -p "$out"
cargo build --release -p sphwave-examples --bins
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/solitary-box target/release/results-table "$bin/"
git rev-parse --short HEAD >>"$out/commits"
run() {
    local name=$1
    shift
    if [[ ! -f $out/$name/summary.csv ]]; then
        echo "$name: $*"
        local resume=()
        [[ -d $out/$name ]] && resume=(--resume)
        "$bin/solitary-box" "$@" --out "$out/$name" --checkpoint-seconds 300 "${resume[@]}" \
            >>"$out/$name.log"
    fi
}
if [[ $part == all || $part == runs ]]; then
    away=(--diffusion-scope away-from-walls)
    run dp0.1 --dp 0.1 --coefsound 10 "${away[@]}"
    run dp0.05 --dp 0.05 --coefsound 10 "${away[@]}"
    run dp0.05-perturbed --dp 0.05 --coefsound 10 --perturb 1e-6 "${away[@]}"
    run dp0.05-mdbc --dp 0.05 --coefsound 10 --boundary mdbc "${away[@]}"
    run dp0.05-mdbc-perturbed --dp 0.05 --coefsound 10 --boundary mdbc --perturb 1e-6 "${away[@]}"
    run dp0.025 --dp 0.025 --coefsound 10 "${away[@]}"
    # The round-off pair with the box's acoustic mode at twice the frequency.
    run dp0.05-cs20 --dp 0.05 --coefsound 20 "${away[@]}"
    run dp0.05-cs20-perturbed --dp 0.05 --coefsound 20 --perturb 1e-6 "${away[@]}"
    run dp0.1-cs20 --dp 0.1 --coefsound 20 "${away[@]}"
    run dp0.0333-cs20 --dp 0.03333333333333333 --coefsound 20 --t-end 15 "${away[@]}"
    run dp0.025-cs20 --dp 0.025 --coefsound 20 --t-end 15 "${away[@]}"
    # Today's defaults.
    run dp0.05-fp --dp 0.05
    run dp0.0333-fp --dp 0.03333333333333333 --t-end 15
    run dp0.05-fp-perturbed --dp 0.05 --perturb 1e-6
    run dp0.1-fp --dp 0.1
    run dp0.025-fp --dp 0.025 --t-end 15
fi
if [[ $part == all || $part == tables ]]; then
    "$bin/results-table" box "$out"/dp*/summary.csv
    [[ -f $out/dp0.025/summary.csv ]] &&
        "$bin/results-table" convergence "$out"/dp0.1/summary.csv "$out"/dp0.05/summary.csv \
            "$out"/dp0.025/summary.csv
    [[ -f $out/dp0.0333-cs20/summary.csv ]] &&
        "$bin/results-table" convergence "$out"/dp0.1-cs20/summary.csv \
            "$out"/dp0.05-cs20/summary.csv "$out"/dp0.0333-cs20/summary.csv
    [[ -f $out/dp0.025-cs20/summary.csv ]] &&
        "$bin/results-table" convergence "$out"/dp0.1-cs20/summary.csv \
            "$out"/dp0.05-cs20/summary.csv "$out"/dp0.025-cs20/summary.csv
    [[ -f $out/dp0.05-cs20-perturbed/summary.csv ]] &&
        "$bin/results-table" filters 0.1346,0.2155 "$out"/dp0.05-cs20 "$out"/dp0.05-cs20-perturbed
    for finest in dp0.0333-fp dp0.025-fp; do
        [[ -f $out/$finest/summary.csv ]] &&
            "$bin/results-table" convergence "$out"/dp0.1-fp/summary.csv \
                "$out"/dp0.05-fp/summary.csv "$out"/$finest/summary.csv
    done
    [[ -f $out/dp0.05-fp-perturbed/summary.csv ]] &&
        "$bin/results-table" filters 0,0.1346,0.2,0.2155,0.3,0.43 "$out"/dp0.05-fp "$out"/dp0.05-fp-perturbed
    true
fi
