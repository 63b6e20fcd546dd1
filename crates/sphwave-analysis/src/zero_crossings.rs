//! The waves of a record by the zero up-crossing method (IAHR/PIANC 1986, *List of
//! sea-state parameters*; Goda 2000, *Random Seas and Design of Maritime Structures*,
//! sec. 2.1): the record's mean removed, a wave runs from one up-crossing of the mean
//! level to the next (the crossing times interpolated linearly between samples), and
//! its height is its highest crest less its lowest trough.

use crate::{check_series, demeaned};
use sphwave_core::{Error, Real, Result};

/// One wave of a record, between two zero up-crossings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroCrossingWave {
    /// When it starts: its first up-crossing (s from the record's start).
    pub start: Real,
    /// Its period: the time to the next up-crossing (s).
    pub period: Real,
    /// Its height: crest to trough (m).
    pub height: Real,
}

/// The mean and significant heights of a record's waves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveHeights {
    /// How many whole waves the record holds.
    pub count: usize,
    /// The mean height H_mean (m).
    pub mean: Real,
    /// The significant height H_1/3: the mean of the highest third (m).
    pub significant: Real,
    /// The highest wave H_max (m).
    pub max: Real,
    /// The mean zero-crossing period T_z (s).
    pub mean_period: Real,
}

/// The whole waves of `eta`, sampled every `dt` seconds, in time order.
///
/// # Errors
/// A series of fewer than 3 samples or with a value that is not finite, or a `dt` that
/// is not finite and positive.
pub fn waves(eta: &[Real], dt: Real) -> Result<Vec<ZeroCrossingWave>> {
    sphwave_core::require_positive("dt", dt)?;
    check_series("eta", eta, 3, "a record needs 3 samples or more")?;
    let eta = demeaned(eta);
    // Up-crossings: eta[i] < 0 <= eta[i + 1], at the linearly interpolated time.
    let crossings: Vec<(usize, Real)> = (0..eta.len() - 1)
        .filter(|&i| eta[i] < 0.0 && eta[i + 1] >= 0.0)
        .map(|i| (i, (i as Real + eta[i] / (eta[i] - eta[i + 1])) * dt))
        .collect();
    Ok(crossings
        .windows(2)
        .map(|w| {
            let part = &eta[w[0].0 + 1..=w[1].0];
            let crest = part.iter().copied().fold(Real::NEG_INFINITY, Real::max);
            let trough = part.iter().copied().fold(Real::INFINITY, Real::min);
            ZeroCrossingWave {
                start: w[0].1,
                period: w[1].1 - w[0].1,
                height: crest - trough,
            }
        })
        .collect())
}

/// The statistics of the waves of `eta` ([`waves`]).
///
/// # Errors
/// As [`waves`], and a record with no whole wave.
pub fn wave_heights(eta: &[Real], dt: Real) -> Result<WaveHeights> {
    statistics(&waves(eta, dt)?).ok_or(Error::InvalidParameter {
        name: "eta",
        value: eta.len() as Real,
        reason: "the record holds no whole wave (two up-crossings of its mean)",
    })
}

/// The statistics of `waves`, `None` if there are none.
pub fn statistics(waves: &[ZeroCrossingWave]) -> Option<WaveHeights> {
    if waves.is_empty() {
        return None;
    }
    let n = waves.len() as Real;
    let mut heights: Vec<Real> = waves.iter().map(|w| w.height).collect();
    heights.sort_by(|a, b| b.total_cmp(a));
    let third = (waves.len() / 3).max(1);
    Some(WaveHeights {
        count: waves.len(),
        mean: heights.iter().sum::<Real>() / n,
        significant: heights[..third].iter().sum::<Real>() / third as Real,
        max: heights[0],
        mean_period: waves.iter().map(|w| w.period).sum::<Real>() / n,
    })
}
