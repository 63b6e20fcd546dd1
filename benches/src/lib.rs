//! Realistic particle data for the sphwave benchmarks.

use sphwave_core::{Real, Vector2};

/// A regular square lattice of about `n` points with spacing `dp`, starting at
/// (dp/2, dp/2): the initial layout of a 2D SPH fluid block. Returns the points and the
/// side of the square they fill.
pub fn square_lattice(n: usize, dp: Real) -> (Vec<Vector2>, Real) {
    let side = (n as Real).sqrt().round() as usize;
    let points = (0..side * side)
        .map(|k| {
            Vector2::new(
                ((k % side) as Real + 0.5) * dp,
                ((k / side) as Real + 0.5) * dp,
            )
        })
        .collect();
    (points, side as Real * dp)
}

/// The README's code examples, compiled and run as doc tests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;
