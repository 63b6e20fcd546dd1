//! Helpers shared by the runner's integration tests.
#![allow(dead_code)]

use sphwave::core::Real;
use sphwave_cli::runs::{NoHook, Quiet, RunOptions};
use sphwave_cli::{Case, RunSummary};
use std::path::Path;

/// Runs `case` into `dir` with the default options, no progress and no frame hook.
pub fn run_quietly<const D: usize>(case: &Case<D>, dir: &Path) -> RunSummary {
    sphwave_cli::run(case, dir, &RunOptions::default(), &mut Quiet, &mut NoHook).unwrap()
}

/// The mean of a series over the samples at `from <= t`.
pub fn mean_from(series: &[(Real, Real)], from: Real) -> Real {
    let tail: Vec<Real> = series
        .iter()
        .filter(|(t, _)| *t >= from)
        .map(|p| p.1)
        .collect();
    tail.iter().sum::<Real>() / tail.len() as Real
}
