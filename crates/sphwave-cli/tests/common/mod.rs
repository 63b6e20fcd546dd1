//! Helpers shared by the runner's integration tests.
#![allow(dead_code)]

use sphwave::core::Real;
use sphwave_cli::runs::{NoHook, Quiet, RunOptions};
use sphwave_cli::{Case, Compiled, CompiledDimension, RunSummary};
use std::collections::BTreeMap;
use std::path::Path;

/// Runs `case` into `dir` with the default options, no progress and no frame hook.
pub fn run_quietly<const D: usize>(case: &Case<D>, dir: &Path) -> RunSummary
where
    Compiled: CompiledDimension<D>,
{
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

/// Every file under an output folder (`sphwave_cli::runs::output_files`), by name.
pub fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    sphwave_cli::runs::output_files(dir).unwrap()
}

/// Asserts that two output folders' files (from [`files`]) have the same names and
/// bytes; `what` names the comparison in the failure.
pub fn assert_same(a: &BTreeMap<String, Vec<u8>>, b: &BTreeMap<String, Vec<u8>>, what: &str) {
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "{what}: other files"
    );
    for (name, bytes) in a {
        assert!(bytes == &b[name], "{what}: {name} differs");
    }
}
