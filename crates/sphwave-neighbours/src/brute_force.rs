//! The O(N^2) neighbour search, kept only as the reference for tests.

use sphwave_core::{Real, Vector};

/// For each particle, the indices of all other particles closer than `radius`
/// (r^2 < radius^2, the same rule as [`crate::CellGrid`]), in increasing order.
///
/// Quadratic in the number of particles: use it to check the grid, never in a run.
pub fn neighbour_lists<const D: usize>(positions: &[Vector<D>], radius: Real) -> Vec<Vec<usize>> {
    let r2max = radius * radius;
    positions
        .iter()
        .enumerate()
        .map(|(i, xi)| {
            positions
                .iter()
                .enumerate()
                .filter(|&(j, xj)| j != i && (xi - xj).norm_squared() < r2max)
                .map(|(j, _)| j)
                .collect()
        })
        .collect()
}

/// For each particle, every image of every particle closer than `radius`, where axis a
/// is periodic with period `periods[a]` (`None`: not periodic): the pairs (j, n) with
/// |x_i - (x_j + n L)| < radius for a whole number of periods n_a in -1, 0, 1 along each
/// periodic axis (0 along the others), except a particle's own position (j = i, n = 0);
/// sorted. One period at most either way: the reference for grids whose periods are at
/// least one neighbour radius, as [`crate::CellGrid::with_periodic_axes`] requires.
pub fn periodic_neighbour_lists<const D: usize>(
    positions: &[Vector<D>],
    radius: Real,
    periods: [Option<Real>; D],
) -> Vec<Vec<(usize, [i8; D])>> {
    let r2max = radius * radius;
    // Every combination of -1, 0, 1 over the periodic axes.
    let mut images: Vec<[i8; D]> = vec![[0; D]];
    for (a, period) in periods.iter().enumerate() {
        if period.is_some() {
            images = images
                .iter()
                .flat_map(|n| {
                    [-1, 0, 1].map(|m| {
                        let mut n = *n;
                        n[a] = m;
                        n
                    })
                })
                .collect();
        }
    }
    positions
        .iter()
        .enumerate()
        .map(|(i, xi)| {
            let mut found = Vec::new();
            for (j, xj) in positions.iter().enumerate() {
                for n in &images {
                    let image = Vector::<D>::from_fn(|a, _| {
                        xj[a] + periods[a].map_or(0.0, |l| n[a] as Real * l)
                    });
                    let own = j == i && n.iter().all(|&m| m == 0);
                    if !own && (xi - image).norm_squared() < r2max {
                        found.push((j, *n));
                    }
                }
            }
            found.sort_unstable();
            found
        })
        .collect()
}
