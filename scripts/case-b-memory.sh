#!/usr/bin/env bash
# Peak resident memory of case B at d0/dp = 50 (docs/performance.md, "Memory"; issue
# 19), from /usr/bin/time (%M): for each label given with its folder of binaries
# (LABEL=DIR, holding `solitary-box` and `sphwave`), alternately, the main job stopped
# after 3 steps on one thread and after 200 steps on two (a few gauge samples and load
# rows), `sphwave run` of examples/solitary_box.toml at dp = 0.02, all without frames,
# and the main job at dp = 0.2 (2,503 particles: the program's own). Appends
# `case,binary,round,particles,peak_kb` rows to OUT.csv (the table:
# scripts/case-b-memory-table.py OUT.csv) and checks that every binary wrote the same
# bytes as the first. About 4 minutes a binary.
#   scripts/case-b-memory.sh OUT.csv LABEL=DIR [LABEL=DIR ...]
set -euo pipefail
cd "$(dirname "$0")/.."
csv=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/^dp = .*/dp = 0.02/' -e 's/^frame_interval = .*/frame_interval = 0.0/' \
    examples/solitary_box.toml > "$work/box02.toml"
grep -q '^dp = 0.02' "$work/box02.toml" && grep -q '^frame_interval = 0.0' "$work/box02.toml"
[[ -f $csv ]] || echo "case,binary,round,particles,peak_kb" > "$csv"
particles=162118

# Runs "$@" with its output in $work/run, and prints its peak resident memory (kB,
# the kernel's count of the process's largest resident set).
peak() {
    rm -rf "$work/run"
    /usr/bin/time -f "%M" -o "$work/rss" "$@" --out "$work/run" > "$work/log" 2>&1 \
        || { cat "$work/log" >&2; return 1; }
    cat "$work/rss"
}

# Keeps the first binary's files of each case, and compares the others' with them.
same_bytes() {
    local kept="$work/first-$1"
    if [[ ! -d $kept ]]; then
        cp -r "$work/run" "$kept"
    else
        diff -r "$kept" "$work/run" > /dev/null || { echo "$2 wrote other bytes in $1" >&2; exit 1; }
    fi
}

for round in 1 2; do
    for entry in "$@"; do
        label=${entry%%=*}
        dir=${entry#*=}
        box=(--dp 0.02 --frame-interval 0)
        kb=$(peak "$dir/solitary-box" --dp 0.2 --frame-interval 0 --threads 1 --stop-after-steps 3)
        echo "main job d0/dp = 5 (the program's own),$label,$round,2503,$kb" >> "$csv"
        kb=$(peak "$dir/solitary-box" "${box[@]}" --threads 1 --stop-after-steps 3)
        same_bytes main-3 "$label"
        echo "main job 3 steps 1 thread,$label,$round,$particles,$kb" >> "$csv"
        kb=$(peak "$dir/solitary-box" "${box[@]}" --threads 2 --stop-after-steps 200)
        same_bytes main-200 "$label"
        echo "main job 200 steps 2 threads,$label,$round,$particles,$kb" >> "$csv"
        kb=$(peak "$dir/sphwave" run "$work/box02.toml" --threads 1 --stop-after-steps 3)
        same_bytes run-3 "$label"
        echo "sphwave run 3 steps 1 thread,$label,$round,$particles,$kb" >> "$csv"
    done
done
