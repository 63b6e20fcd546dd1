#!/usr/bin/env python3
"""The heap at one of massif's snapshots, by the line of sphwave's code that allocated it.

Usage: scripts/massif-sites.py MASSIF_OUT [peak | N]

MASSIF_OUT is the file `valgrind --tool=massif --massif-out-file=MASSIF_OUT PROGRAM ...`
writes. The snapshot is massif's peak (the default) or its N-th detailed snapshot
(from 0). Each leaf of the snapshot's allocation tree is charged to its first frame in
sphwave's code (a function of a `sphwave` crate or of an example, not of the standard
library's allocation and collection code), and the sites are printed with their bytes,
largest first (docs/performance.md, "Memory").
"""
import re
import sys

NODE = re.compile(r"^( *)n(\d+): (\d+) (.*)$")
OURS = re.compile(r"sphwave|solitary|dam_break")
GENERIC = re.compile(r"raw_vec|alloc::|spec_|extend|from_elem|clone|to_vec|collect|<alloc")


def snapshot_tree(lines, which):
    """The line index of the chosen snapshot's tree, and its heap size line."""
    trees = [k for k, line in enumerate(lines) if line.startswith("heap_tree=")]
    if which == "peak":
        start = next(k for k in trees if lines[k] == "heap_tree=peak")
    else:
        start = [k for k in trees if lines[k] != "heap_tree=empty"][int(which)]
    heap = next(line for line in lines[start - 4:start] if line.startswith("mem_heap_B"))
    return start, heap


def sites(lines, start):
    """Bytes by allocating site for the tree that starts after line `start`."""
    stack, bytes_at = [], {}
    for line in lines[start + 1:]:
        if line.startswith("#") or line.startswith("snapshot="):
            break
        m = NODE.match(line)
        if not m:
            continue
        depth, children, size, what = len(m.group(1)), int(m.group(2)), int(m.group(3)), m.group(4)
        stack = stack[:depth] + [what]
        if children:
            continue
        site = next((f for f in stack[1:] if OURS.search(f) and not GENERIC.search(f)), stack[-1])
        site = re.sub(r"^0x[0-9A-F]+: ", "", site)[:150]
        bytes_at[site] = bytes_at.get(site, 0) + size
    return bytes_at


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    start, heap = snapshot_tree(lines, sys.argv[2] if len(sys.argv) > 2 else "peak")
    print(heap)
    for site, size in sorted(sites(lines, start).items(), key=lambda t: -t[1])[:40]:
        print(f"{size / 1e6:8.2f} MB  {site}")


if __name__ == "__main__":
    main()
