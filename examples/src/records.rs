//! A run folder's records as the studies read them back: its files found by their
//! suffix, and series resampled on an even grid for the analyses that need one.

use anyhow::{Context, Result};
use sphwave::core::Real;
use std::path::{Path, PathBuf};

/// The file of the run folder `dir` whose name ends in `suffix` (`"_gauges.csv"`,
/// `"_loads.csv"`: a run writes one of each, prefixed by its case's name).
///
/// # Errors
/// The folder cannot be read, or holds no such file.
pub fn run_file(dir: &Path, suffix: &str) -> Result<PathBuf> {
    std::fs::read_dir(dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.to_string_lossy().ends_with(suffix))
        .with_context(|| format!("no *{suffix} in {}", dir.display()))
}

/// The columns `names` of the run folder's file ending in `suffix` ([`run_file`]), each
/// as its samples (t, x), the file read once.
///
/// # Errors
/// The file missing or unreadable, or a column not in it (named, with the file).
pub fn run_columns(dir: &Path, suffix: &str, names: &[&str]) -> Result<Vec<Vec<(Real, Real)>>> {
    let file = run_file(dir, suffix)?;
    let (header, rows) = sphwave_outputs::series::read_csv_series(&file)?;
    names
        .iter()
        .map(|name| {
            let k = header
                .iter()
                .position(|h| h == name)
                .with_context(|| format!("{}: no column {name}", file.display()))?;
            Ok(rows
                .iter()
                .filter_map(|(t, v)| v[k].map(|x| (*t, x)))
                .collect())
        })
        .collect()
}

/// `samples` (t, x), sorted by t, linearly interpolated every `dt` s from `from` to
/// their last time (from their first time where `from` is `None`).
///
/// ```
/// use sphwave_examples::records::resampled;
/// let samples = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0)];
/// assert_eq!(resampled(&samples, Some(0.5), 0.5), vec![1.0, 2.0, 1.0, 0.0]);
/// assert_eq!(resampled(&samples, None, 1.0), vec![0.0, 2.0, 0.0]);
/// assert!(resampled(&samples, Some(3.0), 0.5).is_empty());
/// ```
pub fn resampled(samples: &[(Real, Real)], from: Option<Real>, dt: Real) -> Vec<Real> {
    let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
        return Vec::new();
    };
    let from = from.unwrap_or(first.0);
    let count = ((last.0 - from) / dt).floor();
    if count < 0.0 {
        return Vec::new();
    }
    let mut j = 0;
    (0..=count as usize)
        .map(|i| {
            let t = from + i as Real * dt;
            while j + 2 < samples.len() && samples[j + 1].0 < t {
                j += 1;
            }
            let (a, b) = (samples[j], samples[(j + 1).min(samples.len() - 1)]);
            let w = if b.0 > a.0 {
                ((t - a.0) / (b.0 - a.0)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            a.1 + w * (b.1 - a.1)
        })
        .collect()
}
