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
