#!/usr/bin/env python3
"""The communication model of sphwave's slab decomposition (issue 18), printed as the
markdown tables of docs/performance.md ("Several ranks: the model").

Per step, each rank (symplectic: two evaluations):
  - refreshes its two halos at each evaluation: 2 x 2 slabs x n_s particles x (2D+1)
    f64 (x, v, rho), n_s = particles per slab;
  - at a rebuild (every R steps) moves its halos as whole records (17 f64 + 9 bytes in
    2D, 24 f64 + 9 bytes in 3D), migrating particles being a small part of that;
  - takes 11 small collectives (per evaluation: the rebuild vote, the agreement after
    the halo refresh and the two time-step maxima; per step: two exclusion sums and
    the runner's agreement), each an MPI_Allgather(v) of a few bytes, costed at
    ceil(log2 P) latencies.
Since 2026-12-24 the halo refreshes and the rebuild's halo go point-to-point to the
two neighbours (`Communicator::exchange_with_neighbours`); only the rebuild's
migration is an all-to-all, whose latency term is P - 1 (empty messages to the ranks
that are not neighbours). Until then every exchange was an all-to-all. Both are shown.

Compute per step per rank: N / (P x T x s), s the measured speed of one core
(docs/performance.md: 5.0e6 particle-steps/s on 2 cores in 2D, 1.09e6 in 3D).

Usage: scripts/halo-model.py   (no arguments; the inputs are stated in the output)
"""

import math

BANDWIDTH = 10e9 / 8  # bytes/s, a 10 Gb/s network
LATENCY = 20e-6  # s per message, 10 Gb/s Ethernet over TCP (RDMA: about 2 us)
REBUILD_EVERY = 10  # steps between neighbour-list rebuilds (skin 10 % of 2h)
SLAB = 2 * 1.697 * 1.1  # slab width in dp: 2h (h = 1.697 dp) plus the 10 % skin


def case(name, n, dim, water, length, speed_per_core):
    """A case: n particles filling `water` (m^2 or m^3) along `length` (m)."""
    dp = (water / n) ** (1.0 / dim)
    slabs = length / (SLAB * dp)
    return dict(name=name, n=n, dim=dim, dp=dp, slabs=slabs,
                per_slab=n / slabs, speed=speed_per_core)


def per_step(c, ranks, threads, neighbour_only):
    """(halo bytes, communication time, compute time) per step on one rank."""
    d = c["dim"]
    refresh = (2 * d + 1) * 8
    record = (6 * d + 5) * 8 + 9
    n_s = c["per_slab"]
    halo = 2 * 2 * n_s * refresh + 2 * n_s * record / REBUILD_EVERY
    halo_messages = 2 if neighbour_only else ranks - 1
    # Two refreshes and, every REBUILD_EVERY steps, the rebuild's halo (neighbour
    # messages) and its migration (an all-to-all either way).
    halo_exchanges = 2 + 1.0 / REBUILD_EVERY
    migration = (ranks - 1) / REBUILD_EVERY
    collectives = 11 * math.ceil(math.log2(max(ranks, 2)))
    latency = (halo_exchanges * halo_messages + migration + collectives) * LATENCY
    comm = halo / BANDWIDTH + latency
    compute = c["n"] / (ranks * threads * c["speed"])
    return halo, comm, compute


def largest_ranks(c, threads, neighbour_only):
    """The largest P (at most one slab each) with communication under 10 % of the step."""
    best = 1
    for p in range(2, int(c["slabs"]) + 1):
        _, comm, compute = per_step(c, p, threads, neighbour_only)
        if comm <= 0.1 * compute:
            best = p
        else:
            break
    return best


def main():
    cases = [
        case("paper case B, 2D (60 m x 1 m of water)", 1.0e6, 2, 60.0, 60.0, 5.0e6 / 2),
        case("3D flume (60 m x 2 m x 1 m of water)", 1.0e8, 3, 120.0, 60.0, 1.09e6 / 2),
    ]
    print(f"Inputs: {BANDWIDTH * 8 / 1e9:.0f} Gb/s, {LATENCY * 1e6:.0f} us a message, "
          f"a rebuild every {REBUILD_EVERY} steps, slabs {SLAB:.2f} dp wide.\n")
    print("| case | N | dp (m) | slabs | particles a slab | halo bytes a step a rank |")
    print("| --- | --- | --- | --- | --- | --- |")
    for c in cases:
        halo, _, _ = per_step(c, 2, 1, True)
        print(f"| {c['name']} | {c['n']:.0e} | {c['dp']:.4f} | {c['slabs']:.0f} | "
              f"{c['per_slab']:.0f} | {halo / 1e3:.0f} kB |")
    print()
    print("| case | threads a rank | compute a step, P = 8 | communication a step, P = 8 "
          "| largest P at 10 %, neighbour-only halos (now) "
          "| largest P at 10 %, all-to-all halos (until 2026-12-24) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for c in cases:
        for threads in (1, 16):
            _, comm, compute = per_step(c, 8, threads, True)
            print(f"| {c['name']} | {threads} | {compute * 1e3:.2f} ms | {comm * 1e3:.3f} ms | "
                  f"{largest_ranks(c, threads, True)} | {largest_ranks(c, threads, False)} |")


if __name__ == "__main__":
    main()
