//! Wave-tank analysis of gauge series, as a laboratory analyses its records: the waves
//! of a record by zero up-crossing, with their mean and significant heights
//! ([`zero_crossings`]); the spectrum of a record by Welch's method, with its moments,
//! Hm0 = 4 sqrt(m0) and the peak period ([`spectra`]); and the incident and reflected
//! waves from three gauges, with the reflection coefficient, by Mansard & Funke's
//! (1980) least squares ([`reflections`]); and a regular wave's second harmonic split
//! into its bound and free parts from two or more gauges ([`second_harmonics`]), each
//! harmonic a record's Fourier coefficient at its frequency ([`harmonics`]).
//!
//! Every function takes a series sampled at a constant interval (the gauges'
//! `sample_interval`), in metres, and refuses a series that is too short or not finite
//! with the field at fault.
//!
//! ```
//! use sphwave_analysis::{spectra, zero_crossings};
//! // A regular wave of H = 0.08 m, T = 1.4 s, sampled at 50 Hz for 100 periods.
//! let dt = 0.02;
//! let eta: Vec<f64> = (0..7000)
//!     .map(|n| 0.04 * (2.0 * std::f64::consts::PI * n as f64 * dt / 1.4).cos())
//!     .collect();
//! let heights = zero_crossings::wave_heights(&eta, dt).unwrap();
//! approx::assert_relative_eq!(heights.mean, 0.08, max_relative = 2e-3);
//! let spectrum = spectra::welch(&eta, dt, 1400).unwrap();
//! // A sine's Hm0 is 4 sqrt(a^2 / 2) = sqrt(2) H.
//! approx::assert_relative_eq!(spectrum.hm0(), 2f64.sqrt() * 0.08, max_relative = 1e-2);
//! approx::assert_relative_eq!(spectrum.peak_period(), 1.4, max_relative = 1e-2);
//! ```

pub mod harmonics;
pub mod reflections;
pub mod second_harmonics;
pub mod spectra;
pub mod zero_crossings;

use sphwave_core::{Error, Real, Result};

/// Refuses a series shorter than `min` samples (`short` says what it needs) or with a
/// value that is not finite.
fn check_series(
    name: &'static str,
    series: &[Real],
    min: usize,
    short: &'static str,
) -> Result<()> {
    if series.len() < min {
        return Err(Error::InvalidParameter {
            name,
            value: series.len() as Real,
            reason: short,
        });
    }
    if let Some(v) = series.iter().find(|v| !v.is_finite()) {
        return Err(Error::InvalidParameter {
            name,
            value: *v,
            reason: "a sample is not finite",
        });
    }
    Ok(())
}

/// The series less its mean.
fn demeaned(series: &[Real]) -> Vec<Real> {
    let mean = series.iter().sum::<Real>() / series.len() as Real;
    series.iter().map(|v| v - mean).collect()
}
