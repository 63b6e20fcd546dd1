#!/usr/bin/env bash
# Issue 18's side-by-side on this 2-core machine: 2 MPI ranks x 1 thread against
# 1 process x 2 threads, on the dam break (dp = 0.005 m, 1000 steps) and on the main job's
# case B scenario (examples/solitary_box.toml, 1500 steps), three rounds with the two
# layouts alternating, so that a noisy minute spoils one run and not a layout. Each
# run's wall time (the process's: mpirun's start-up and the case's build included) goes
# to a CSV, with the dam break's own time for its step loop (its "wall time: T s");
# scripts/rank-table.py turns it into the table of docs/performance.md.
# Needs Open MPI (Debian: libopenmpi-dev openmpi-bin libclang-dev, as .ci/run installs).
# Usage: scripts/rank-study.sh [OUT_DIR]   (about 7 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/rank-study}
mkdir -p "$out"
cargo build --release --locked -p sphwave-examples --features mpi --bin dam-break
cargo build --release --locked -p sphwave-cli --features mpi --bin sphwave
bin=$(mktemp -d)
# Copies, so that a rebuild during the study cannot replace a running binary.
cp target/release/dam-break target/release/sphwave "$bin/"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
csv="$out/rank-study.csv"
echo "case,ranks,threads,round,wall_s,loop_s,commit" > "$csv"
commit=$(git rev-parse --short HEAD)

# `timed CASE RANKS THREADS ROUND COMMAND...`: runs the command, appends its wall time.
timed() {
    local case=$1 ranks=$2 threads=$3 round=$4
    shift 4
    local start end
    start=$(date +%s.%N)
    local log="$out/${case}_${ranks}x${threads}_$round.log"
    "$@" > "$log" 2>&1
    end=$(date +%s.%N)
    local loop
    loop=$(sed -n 's/.*wall time: \([0-9.]*\) s.*/\1/p' "$log" | tail -n 1)
    echo "$case,$ranks,$threads,$round,$(echo "$end - $start" | bc),$loop,$commit" >> "$csv"
    tail -n 1 "$csv"
}

for round in 1 2 3; do
    timed dam-break 2 1 "$round" mpirun -np 2 "$bin/dam-break" --dp 0.005 --steps 1000 --threads 1
    timed dam-break 1 2 "$round" "$bin/dam-break" --dp 0.005 --steps 1000 --threads 2
    rm -rf "$out/b2" "$out/b1"
    timed case-b 2 1 "$round" mpirun -np 2 "$bin/sphwave" run examples/solitary_box.toml \
        --out "$out/b2" --stop-after-steps 1500 --threads 1 --checkpoint-seconds 0
    timed case-b 1 2 "$round" "$bin/sphwave" run examples/solitary_box.toml \
        --out "$out/b1" --stop-after-steps 1500 --threads 2 --checkpoint-seconds 0
done
python3 scripts/rank-table.py "$csv" | tee "$out/rank-study.md"
