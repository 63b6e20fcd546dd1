//! The spectrum of a record by Welch's (1967) method (IEEE Trans. Audio Electroacoust.
//! 15(2)): the record cut into segments of equal length overlapping by half, each
//! less its mean and tapered by a Hann window, their periodograms averaged; one-sided
//! and scaled so that the spectrum's integral is the record's variance. From it the
//! spectral moments m_j = Int f^j S(f) df, the significant height Hm0 = 4 sqrt(m0) and
//! the peak period Tp (IAHR/PIANC 1986; Goda 2000, sec. 2.3).

use crate::{check_series, demeaned};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;
use sphwave_core::{Error, Real, Result};
use std::f64::consts::PI;

/// A one-sided variance density spectrum S(f) (m^2/Hz) at f = k df, k = 0, 1, ...
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The frequency resolution df (Hz): one over a segment's duration.
    pub df: Real,
    /// S(k df), k = 0 to the Nyquist frequency's bin.
    pub density: Vec<Real>,
}

impl Spectrum {
    /// The frequencies k df (Hz) of [`Spectrum::density`].
    pub fn frequencies(&self) -> Vec<Real> {
        (0..self.density.len())
            .map(|k| k as Real * self.df)
            .collect()
    }

    /// The moment m_j = Int f^j S(f) df over the band `lo <= f <= hi` (Hz), by the
    /// rectangle rule over the bins.
    pub fn band_moment(&self, j: i32, lo: Real, hi: Real) -> Real {
        self.density
            .iter()
            .enumerate()
            .map(|(k, s)| (k as Real * self.df, s))
            .filter(|(f, _)| *f >= lo && *f <= hi)
            .map(|(f, s)| f.powi(j) * s * self.df)
            .sum()
    }

    /// The moment m_j over every frequency above 0.
    pub fn moment(&self, j: i32) -> Real {
        self.band_moment(j, 0.5 * self.df, Real::INFINITY)
    }

    /// The significant height from the spectrum, Hm0 = 4 sqrt(m0) (m).
    pub fn hm0(&self) -> Real {
        4.0 * self.moment(0).sqrt()
    }

    /// The peak frequency fp (Hz): the bin of the largest density above 0, refined by
    /// the vertex of the parabola through it and its two neighbours.
    pub fn peak_frequency(&self) -> Real {
        let s = &self.density;
        let k = (1..s.len())
            .max_by(|&a, &b| s[a].total_cmp(&s[b]))
            .unwrap_or(1);
        if k + 1 >= s.len() {
            return k as Real * self.df;
        }
        let (a, b, c) = (s[k - 1], s[k], s[k + 1]);
        let curvature = a - 2.0 * b + c;
        let shift = if curvature < 0.0 {
            0.5 * (a - c) / curvature
        } else {
            0.0
        };
        (k as Real + shift.clamp(-0.5, 0.5)) * self.df
    }

    /// The peak period Tp = 1 / fp (s).
    pub fn peak_period(&self) -> Real {
        1.0 / self.peak_frequency()
    }
}

/// The spectrum of `eta`, sampled every `dt` seconds, from segments of `segment`
/// samples (df = 1 / (segment dt)) overlapping by half.
///
/// # Errors
/// A `dt` that is not finite and positive, a segment of fewer than 8 samples, or a
/// record shorter than one segment or with a value that is not finite.
pub fn welch(eta: &[Real], dt: Real, segment: usize) -> Result<Spectrum> {
    sphwave_core::require_positive("dt", dt)?;
    if segment < 8 {
        return Err(Error::InvalidParameter {
            name: "segment",
            value: segment as Real,
            reason: "a Welch segment needs 8 samples or more",
        });
    }
    check_series(
        "eta",
        eta,
        segment,
        "the record is shorter than one Welch segment",
    )?;
    let window: Vec<Real> = (0..segment)
        .map(|n| 0.5 * (1.0 - (2.0 * PI * n as Real / segment as Real).cos()))
        .collect();
    let power: Real = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let bins = segment / 2 + 1;
    let mut density = vec![0.0; bins];
    let step = segment / 2;
    let starts: Vec<usize> = (0..=(eta.len() - segment) / step)
        .map(|s| s * step)
        .collect();
    let mut buffer = vec![Complex64::new(0.0, 0.0); segment];
    for &start in &starts {
        let piece = demeaned(&eta[start..start + segment]);
        for (b, (x, w)) in buffer.iter_mut().zip(piece.iter().zip(&window)) {
            *b = Complex64::new(x * w, 0.0);
        }
        fft.process(&mut buffer);
        for (k, d) in density.iter_mut().enumerate() {
            // One-sided: every bin but 0 and Nyquist's holds its negative twin too.
            let twin = if k == 0 || 2 * k == segment { 1.0 } else { 2.0 };
            *d += twin * buffer[k].norm_sqr() * dt / power;
        }
    }
    for d in &mut density {
        *d /= starts.len() as Real;
    }
    Ok(Spectrum {
        df: 1.0 / (segment as Real * dt),
        density,
    })
}
