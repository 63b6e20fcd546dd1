//! The harmonic of a periodic record at one frequency, by its Fourier coefficient.

use rustfft::num_complex::Complex64;
use sphwave_core::Real;

/// The Fourier coefficient c = (2 / N) sum_j x_j e^(-i omega t_j), t_j = j dt, of a
/// record x sampled every `dt` s: for x = a cos(omega t + phi) + (other harmonics of the
/// record's period) over a whole number of periods, c = a e^(i phi) exactly (the
/// discrete orthogonality of the harmonics), so |c| is the harmonic's amplitude and
/// arg c its phase at the record's first sample.
///
/// ```
/// use sphwave_analysis::harmonics::fourier_coefficient;
/// let (dt, omega) = (0.01, 2.0 * std::f64::consts::PI / 2.5);
/// // Four periods of 0.3 cos(omega t + 0.7) + 0.1 cos(2 omega t) + 1 (a mean).
/// let x: Vec<f64> = (0..1000)
///     .map(|j| {
///         let t = j as f64 * dt;
///         0.3 * (omega * t + 0.7).cos() + 0.1 * (2.0 * omega * t).cos() + 1.0
///     })
///     .collect();
/// let c = fourier_coefficient(&x, dt, omega);
/// approx::assert_relative_eq!(c.norm(), 0.3, max_relative = 1e-9);
/// approx::assert_relative_eq!(c.arg(), 0.7, max_relative = 1e-9);
/// ```
pub fn fourier_coefficient(x: &[Real], dt: Real, omega: Real) -> Complex64 {
    let n = x.len().max(1) as Real;
    x.iter()
        .enumerate()
        .map(|(j, &e)| Complex64::from_polar(e, -omega * j as Real * dt))
        .sum::<Complex64>()
        * (2.0 / n)
}
