#!/usr/bin/env bash
# The periodic twin of case B (docs/validation.md, "3D: periodic boundaries"): paper
# case B at d0/dp = 10 in 2D and in 3D periodic across 8 dp (examples/periodic/), and
# in 2D at the 3D run's kernel (h = 1.2 sqrt(3) dp, 4 wall layers: box_2d_h3d.toml),
# then the comparison tables and charts (3D against each 2D run) from the runs' own CSV
# files. The 3D run takes
# about 35 minutes on 2 cores and checkpoints every 5 minutes: run the script again to
# go on after an interruption.
#   scripts/periodic-twin.sh [OUT_DIR] [runs|table]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/periodic-twin}
part=${2:-all}
mkdir -p "$out"
cargo build --release -p sphwave-cli --bin sphwave -p sphwave-examples --bin results-table
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/sphwave target/release/results-table "$bin/"
if [[ $part == all || $part == runs ]]; then
    for d in 2d 2d_h3d 3d; do
        if [[ -f $out/$d/twin$d.checkpoint && ! -f $out/$d.done ]]; then
            "$bin/sphwave" run "examples/periodic/box_$d.toml" --resume "$out/$d" \
                --checkpoint-seconds 300 >>"$out/$d.log" 2>&1
        elif [[ ! -f $out/$d.done ]]; then
            "$bin/sphwave" run "examples/periodic/box_$d.toml" --out "$out/$d" \
                --checkpoint-seconds 300 >"$out/$d.log" 2>&1
        fi
        touch "$out/$d.done"
    done
fi
if [[ $part == all || $part == table ]]; then
    # The main job's filter and event window (BoxCase::load_filter_window and
    # load_event_window at H/d = 0.3: 0.13 s, and 10.4-15.3 s there), the window moved
    # 10 m / sqrt(g (d + H)) = 2.8 s earlier for the box 20 m (not 30 m) from the paddle.
    "$bin/results-table" twin 0.13 7.6 12.5 "$out/2d" "$out/3d" "$out/twin"
    "$bin/results-table" twin 0.13 7.6 12.5 "$out/2d_h3d" "$out/3d" "$out/twin_h3d"
fi
