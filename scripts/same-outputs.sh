#!/usr/bin/env bash
# Whether two builds of sphwave write the same bytes: case B (solitary-box --dp 0.1
# --t-end 2), `sphwave check` and 15 steps of `sphwave run` of every scenario in
# examples/, and `sphwave check` of every file of the bad-scenario corpus, run by the
# binaries in OLD_BIN and in NEW_BIN (each a folder holding `sphwave` and
# `solitary-box`, e.g. copies of target/release at two commits). What may differ is
# what a clock measures (case B's wall time and speed, the runs' timing lines), the
# output folder's name in the reports, and a backtrace under RUST_BACKTRACE; every
# other byte must match.
#
#   scripts/same-outputs.sh /tmp/old-bin /tmp/new-bin [WORK_DIR]
#
# Exits 0 when the outputs agree, 1 otherwise (the differing files listed). About a
# minute on 2 cores for each build.
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2"); work=${3:-$(mktemp -d)}
cd "$(dirname "$0")/.."
corpus=crates/sphwave-cli/tests/bad-scenarios

outputs() {  # outputs BIN OUT
    local bin=$1 out=$2
    rm -rf "$out"; mkdir -p "$out"
    "$bin/solitary-box" --dp 0.1 --t-end 2 --out "$out/case-b" > "$out/case-b.stdout" 2>&1
    for f in examples/*.toml examples/periodic/*.toml; do
        [ "$(basename "$f")" = Cargo.toml ] && continue
        local n; n=$(echo "$f" | tr '/' '_')
        "$bin/sphwave" check "$f" > "$out/check_$n.txt" 2>&1 || true
        "$bin/sphwave" run "$f" --out "$out/run_$n" --stop-after-steps 15 > "$out/run_$n.txt" 2>&1 || true
    done
    for f in "$corpus"/*.toml; do
        RUST_BACKTRACE=0 "$bin/sphwave" check "$f" > "$out/bad_$(basename "$f").txt" 2>&1 || true
    done
}

outputs "$old" "$work/old"
outputs "$new" "$work/new"
python3 - "$work" <<'PY'
import pathlib, re, sys
work = pathlib.Path(sys.argv[1])
def normal(path, side):
    data = path.read_bytes()
    if path.suffix in (".txt", ".stdout") or path.name == "summary.csv":
        text = data.decode().replace(str(work / side), "OUT")
        # What a clock measures: wall times and speeds.
        text = re.sub(r"in [0-9.]+ s \([0-9.e+]+ particle-steps/s, [0-9.]+ %", "in T", text)
        text = re.sub(r"steps in [0-9.]+ s", "steps in T", text)
        if path.name == "summary.csv":
            text = "\n".join(",".join(l.split(",")[:-2]) for l in text.splitlines())
        return text.encode()
    return data
old, new = work / "old", work / "new"
names = sorted({p.relative_to(old) for p in old.rglob("*") if p.is_file()}
               | {p.relative_to(new) for p in new.rglob("*") if p.is_file()})
differ = [str(n) for n in names
          if not (old / n).is_file() or not (new / n).is_file()
          or normal(old / n, "old") != normal(new / n, "new")]
print(f"{len(names)} files compared, {len(differ)} differ")
for n in differ:
    print("  differs:", n)
sys.exit(1 if differ else 0)
PY
