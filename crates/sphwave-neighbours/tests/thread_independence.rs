//! The grid gives the same order and the same neighbour sums with 1 and several threads.

use sphwave_core::{Real, Vector, Vector2};
use sphwave_neighbours::CellGrid;

fn jittered_lattice(n: usize) -> Vec<Vector<2>> {
    // A deterministic pseudo-random jitter (a linear congruential sequence).
    let mut state: u64 = 12345;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as Real / (1u64 << 53) as Real - 0.5
    };
    let side = (n as Real).sqrt() as usize;
    (0..side * side)
        .map(|k| {
            Vector2::new(
                (k % side) as Real + 0.3 * next(),
                (k / side) as Real + 0.3 * next(),
            )
        })
        .collect()
}

fn run(threads: usize, points: &[Vector<2>]) -> (Vec<usize>, Vec<Vec<usize>>, Vec<Real>) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut grid =
            CellGrid::<2>::new(Vector::from_element(-1.0), Vector::from_element(200.0), 2.0)
                .unwrap();
        grid.build(points, None).unwrap();
        let mut sums = vec![0.0; grid.len()];
        grid.par_for_each(&mut sums, |k, s| {
            grid.for_each_neighbour(k, |_, _, r2| *s += (1.0 + r2).ln());
        });
        (grid.order().to_vec(), grid.neighbour_lists(), sums)
    })
}

#[test]
fn same_result_with_one_and_several_threads() {
    let points = jittered_lattice(40_000);
    let one = run(1, &points);
    for threads in [2, 3, 4] {
        let many = run(threads, &points);
        assert_eq!(one.0, many.0, "order differs at {threads} threads");
        assert_eq!(one.1, many.1, "neighbour lists differ at {threads} threads");
        // Bit-identical sums, not merely close ones.
        let bits = |v: &[Real]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&one.2),
            bits(&many.2),
            "sums differ at {threads} threads"
        );
    }
}
