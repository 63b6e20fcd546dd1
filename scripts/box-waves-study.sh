#!/usr/bin/env bash
# The paper's box in regular waves (issue 43; docs/validation.md, "The paper's box in
# regular waves"): examples/box_regular_waves.toml run once a period, then the table of
# its incident wave, reflection and load harmonics and their plot against the period,
# from the runs' own series by `results-table box-waves`.
#
#   scripts/box-waves-study.sh OUT_DIR [PERIOD...]     (default periods 2.0 2.5 3.0 3.5 s)
#
# About 16 min a period on 2 cores. A run stopped (Ctrl-C, a sitting's end) goes on
# from its checkpoint when the script is started again with the same arguments; a
# finished run is not run again.
set -euo pipefail
# One function, read whole before it runs: an edit of this file during a study cannot
# change what the running study does next.
main() {
    cd "$(dirname "$0")/.."
    out=${1:-out/box-waves}
    shift $(( $# < 1 ? $# : 1 ))
    periods=("$@")
    if [[ ${#periods[@]} -eq 0 ]]; then periods=(2.0 2.5 3.0 3.5); fi
    mkdir -p "$out"
    cargo build --release -p sphwave-cli --bin sphwave
    cargo build --release -p sphwave-examples --bin results-table
    bin=$(mktemp -d)
    # Copies, so that a rebuild during the study cannot replace a running binary.
    cp target/release/sphwave target/release/results-table "$bin/"
    runs=()
    for period in "${periods[@]}"; do
        scenario="$out/T$period.toml"
        sed "s/^period = 2.5$/period = $period/" examples/box_regular_waves.toml >"$scenario"
        grep -q "^period = $period$" "$scenario" || { echo "no period line in the scenario" >&2; exit 2; }
        run="$out/T$period"
        runs+=("$period=$run")
        if [[ -f "$run/done" ]]; then
            echo "T = $period s: done before"
            continue
        fi
        where=(--out "$run" --force)
        if [[ -f "$run/box_regular.checkpoint" ]]; then where=(--resume "$run"); fi
        echo "T = $period s"
        "$bin/sphwave" run "$scenario" "${where[@]}" >"$out/T$period.log" 2>&1
        touch "$run/done"
    done
    "$bin/results-table" box-waves "$out/box_waves.png" "${runs[@]}"
}
main "$@"
exit
