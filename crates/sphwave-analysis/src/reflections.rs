//! Incident and reflected waves from three gauges by Mansard & Funke's (1980) least
//! squares (Proc. 17th ICCE, "The measurement of incident and reflected spectra using
//! a least squares method"): at each frequency f of the records' Fourier transforms,
//! with k from the linear dispersion relation, gauge p at x_p reads
//!
//! B_p = Z_I e^(-i k x_p) + Z_R e^(+i k x_p) + noise,
//!
//! an incident wave travelling towards +x and a reflected one towards -x; the two
//! complex amplitudes that fit the three readings best in least squares give the
//! incident and reflected spectra, and the reflection coefficient
//! K_r = sqrt(E_R / E_I) over a band of frequencies.
//!
//! Their spacing rules make the fit well posed: x_12 = L / 10, L / 6 < x_13 < L / 3,
//! x_13 neither L / 5 nor 3 L / 10 (L the peak wavelength). A frequency at which the
//! three gauges cannot tell the two waves apart (every spacing a multiple of half its
//! wavelength) is left out of the band and counted.

use crate::{check_series, demeaned};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;
use sphwave_core::{Error, Real, Result};
use sphwave_wavemakers::linear::wavenumber;
use std::f64::consts::PI;

/// The incident and reflected waves of a band of frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct Reflection {
    /// The frequencies used (Hz).
    pub frequencies: Vec<Real>,
    /// The incident wave's amplitude at each (m).
    pub incident: Vec<Real>,
    /// The reflected wave's amplitude at each (m).
    pub reflected: Vec<Real>,
    /// Frequencies of the band left out, where the gauges' spacing cannot separate the
    /// two waves.
    pub singular: usize,
}

impl Reflection {
    /// The reflection coefficient K_r = sqrt(E_R / E_I), E the sum of the squared
    /// amplitudes over the band.
    pub fn coefficient(&self) -> Real {
        let energy = |a: &[Real]| a.iter().map(|v| v * v).sum::<Real>();
        (energy(&self.reflected) / energy(&self.incident)).sqrt()
    }

    /// The incident wave's significant height Hm0 = 4 sqrt(m0), m0 = sum of a^2 / 2
    /// over the band (m).
    pub fn incident_hm0(&self) -> Real {
        4.0 * (0.5 * self.incident.iter().map(|a| a * a).sum::<Real>()).sqrt()
    }

    /// The reflected wave's Hm0 (m).
    pub fn reflected_hm0(&self) -> Real {
        4.0 * (0.5 * self.reflected.iter().map(|a| a * a).sum::<Real>()).sqrt()
    }
}

/// Where three gauges stand and the water they stand in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaugeArray {
    /// The gauges' x (m), in any order.
    pub x: [Real; 3],
    /// The still depth d (m).
    pub depth: Real,
    /// The gravity g (m/s^2).
    pub gravity: Real,
}

/// The incident and reflected waves in the band `lo <= f <= hi` (Hz) from the records
/// `eta` of the gauges of `array`, sampled every `dt` seconds, each over the same
/// times (the shortest length is used). The records are transformed whole, less their
/// means and untapered: a regular wave is best analysed over a whole number of its
/// periods, an irregular one over a long record.
///
/// # Errors
/// A record of fewer than 16 samples or not finite, a `dt`, depth or gravity that is
/// not finite and positive, or a band that holds no frequency the gauges can resolve.
pub fn mansard_funke(
    eta: [&[Real]; 3],
    dt: Real,
    array: &GaugeArray,
    (lo, hi): (Real, Real),
) -> Result<Reflection> {
    sphwave_core::require_positive("dt", dt)?;
    let n = eta.iter().map(|e| e.len()).min().unwrap_or(0);
    let mut spectra = Vec::with_capacity(3);
    let fft = FftPlanner::new().plan_fft_forward(n.max(1));
    for (p, e) in eta.iter().enumerate() {
        let name = ["eta[0]", "eta[1]", "eta[2]"][p];
        check_series(
            name,
            &e[..n.min(e.len())],
            16,
            "a gauge record needs 16 samples or more",
        )?;
        let mut buffer: Vec<Complex64> = demeaned(&e[..n])
            .into_iter()
            .map(|v| Complex64::new(v, 0.0))
            .collect();
        fft.process(&mut buffer);
        spectra.push(buffer);
    }
    let df = 1.0 / (n as Real * dt);
    let mut out = Reflection {
        frequencies: Vec::new(),
        incident: Vec::new(),
        reflected: Vec::new(),
        singular: 0,
    };
    for k in 1..n.div_ceil(2) {
        let f = k as Real * df;
        if f < lo || f > hi {
            continue;
        }
        let wave_k = wavenumber(2.0 * PI * f, array.depth, array.gravity)?;
        let readings = [spectra[0][k], spectra[1][k], spectra[2][k]];
        match fit(&readings, &array.x, wave_k) {
            Some((incident, reflected)) => {
                // A cosine of amplitude a gives |X_k| = n a / 2.
                out.frequencies.push(f);
                out.incident.push(2.0 * incident.norm() / n as Real);
                out.reflected.push(2.0 * reflected.norm() / n as Real);
            }
            None => out.singular += 1,
        }
    }
    if out.frequencies.is_empty() {
        return Err(Error::InvalidParameter {
            name: "band",
            value: lo,
            reason: "no frequency of the band that the gauges' spacing can resolve",
        });
    }
    Ok(out)
}

/// The least-squares incident and reflected complex amplitudes of three readings `b`
/// at `x` for wavenumber `k`: the 2 x 2 normal equations of
/// min sum_p |b_p - Z_I a_p - Z_R conj(a_p)|^2, a_p = e^(-i k x_p); `None` where they
/// are singular.
fn fit(b: &[Complex64; 3], x: &[Real; 3], k: Real) -> Option<(Complex64, Complex64)> {
    let a: Vec<Complex64> = x
        .iter()
        .map(|&xp| Complex64::from_polar(1.0, -k * xp))
        .collect();
    // M = [[3, S], [conj(S), 3]] with S = sum conj(a_p)^2; rhs = [sum conj(a_p) b_p,
    // sum a_p b_p].
    let s: Complex64 = a.iter().map(|ap| ap.conj() * ap.conj()).sum();
    let r1: Complex64 = a.iter().zip(b).map(|(ap, bp)| ap.conj() * bp).sum();
    let r2: Complex64 = a.iter().zip(b).map(|(ap, bp)| ap * bp).sum();
    let det = 9.0 - s.norm_sqr();
    if det < 1e-6 * 9.0 {
        return None;
    }
    let incident = (3.0 * r1 - s * r2) / det;
    let reflected = (3.0 * r2 - s.conj() * r1) / det;
    Some((incident, reflected))
}
