//! Sea-state spectra and the wave components that make them: JONSWAP (Hasselmann et
//! al. 1973) in Goda's (1988) form with Hm0 and Tp, Pierson-Moskowitz as its gamma = 1,
//! and the discrete components of a record with random phases (and optionally random
//! amplitudes) from a seed.

use sphwave_core::{Error, Real, Result, require_positive};
use std::f64::consts::PI;

/// A JONSWAP spectrum of significant height Hm0 and peak period Tp with peak
/// enhancement gamma, in Goda's (1988) form:
///
/// S(f) = beta Hm0^2 Tp^-4 f^-5 exp(-1.25 (Tp f)^-4) gamma^r,
/// r = exp(-(Tp f - 1)^2 / (2 sigma^2)), sigma = 0.07 for f <= fp, 0.09 above,
///
/// with beta chosen so that 4 sqrt(m0) = Hm0 exactly (Goda's closed form
/// beta = 0.0624 / (0.230 + 0.0336 gamma - 0.185 / (1.9 + gamma)) gives it to 0.2 %;
/// here m0 is integrated numerically). gamma = 1 is the Pierson-Moskowitz spectrum,
/// 3.3 the mean JONSWAP.
///
/// ```
/// use sphwave_wavemakers::spectra::Jonswap;
/// let s = Jonswap::new(0.08, 1.4, 3.3).unwrap();
/// // The peak is at fp = 1 / Tp, and m0 = Hm0^2 / 16.
/// assert!(s.density(1.0 / 1.4) > s.density(1.05 / 1.4));
/// assert!(s.density(1.0 / 1.4) > s.density(0.95 / 1.4));
/// let df = 1e-4;
/// let m0: f64 = (1..200_000).map(|n| s.density(n as f64 * df) * df).sum();
/// approx::assert_relative_eq!(4.0 * m0.sqrt(), 0.08, max_relative = 1e-4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jonswap {
    hm0: Real,
    tp: Real,
    gamma: Real,
    beta: Real,
}

impl Jonswap {
    /// The spectrum of significant height `hm0` (m), peak period `tp` (s) and peak
    /// enhancement `gamma` (1 to 10).
    ///
    /// # Errors
    /// A height or period that is not finite and positive, or a gamma outside 1 to 10.
    pub fn new(hm0: Real, tp: Real, gamma: Real) -> Result<Self> {
        require_positive("Hm0", hm0)?;
        require_positive("Tp", tp)?;
        if !(gamma.is_finite() && (1.0..=10.0).contains(&gamma)) {
            return Err(Error::InvalidParameter {
                name: "gamma",
                value: gamma,
                reason: "the peak enhancement factor must lie in [1, 10] (1: Pierson-Moskowitz, 3.3: mean JONSWAP)",
            });
        }
        let unit = Self {
            hm0,
            tp,
            gamma,
            beta: 1.0,
        };
        // m0 of the shape with beta = 1, by the midpoint rule in x = Tp f up to 20 fp
        // (the f^-5 tail beyond holds 1e-6 of it).
        let n = 400_000;
        let dx = 20.0 / n as Real;
        let m0: Real = (0..n)
            .map(|i| unit.density(((i as Real + 0.5) * dx) / tp) * dx / tp)
            .sum();
        Ok(Self {
            beta: hm0 * hm0 / (16.0 * m0),
            ..unit
        })
    }

    /// The Pierson-Moskowitz spectrum (gamma = 1) of `hm0` and `tp`.
    ///
    /// # Errors
    /// As [`Jonswap::new`].
    pub fn pierson_moskowitz(hm0: Real, tp: Real) -> Result<Self> {
        Self::new(hm0, tp, 1.0)
    }

    /// The significant height Hm0 (m).
    pub fn hm0(&self) -> Real {
        self.hm0
    }

    /// The peak period Tp (s).
    pub fn peak_period(&self) -> Real {
        self.tp
    }

    /// The peak enhancement gamma.
    pub fn gamma(&self) -> Real {
        self.gamma
    }

    /// The variance density S(f) (m^2/Hz) at frequency `f` (Hz); 0 at f <= 0.
    pub fn density(&self, f: Real) -> Real {
        if f <= 0.0 {
            return 0.0;
        }
        let x = self.tp * f;
        let sigma = if x <= 1.0 { 0.07 } else { 0.09 };
        let r = (-(x - 1.0).powi(2) / (2.0 * sigma * sigma)).exp();
        self.beta
            * self.hm0.powi(2)
            * self.tp.powi(-4)
            * f.powi(-5)
            * (-1.25 * x.powi(-4)).exp()
            * self.gamma.powf(r)
    }
}

/// One wave component of a record: eta = amplitude cos(2 pi f t + phase) at the paddle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Its frequency f (Hz).
    pub frequency: Real,
    /// Its amplitude a (m).
    pub amplitude: Real,
    /// Its phase (rad).
    pub phase: Real,
}

/// How a spectrum is cut into components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretization {
    /// The lowest frequency (Hz).
    pub f_min: Real,
    /// The highest frequency (Hz).
    pub f_max: Real,
    /// The number of components, equally spaced at the centres of bands of df =
    /// (f_max - f_min) / count: the record repeats after 1 / df.
    pub count: usize,
    /// The seed of the phases (and amplitudes).
    pub seed: u64,
    /// Random amplitudes too: a_n Rayleigh-distributed about sqrt(2 S df) (Tucker et
    /// al. 1984, J. Hydraul. Res. 22), instead of deterministic ones.
    pub random_amplitudes: bool,
}

/// The components of `spectrum` over `cut`: at f_n = f_min + (n + 1/2) df, a_n =
/// sqrt(2 S(f_n) df) (or Rayleigh about it), phases uniform in [0, 2 pi) from the
/// seed (SplitMix64, Steele, Lea & Flood 2014: the same components for a seed on any
/// machine).
///
/// # Errors
/// A band that is not 0 < f_min < f_max, or no component.
pub fn components(spectrum: &Jonswap, cut: &Discretization) -> Result<Vec<Component>> {
    if !(cut.f_min > 0.0 && cut.f_max > cut.f_min && cut.f_max.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "f_min",
            value: cut.f_min,
            reason: "the band must be 0 < f_min < f_max",
        });
    }
    if cut.count == 0 {
        return Err(Error::InvalidParameter {
            name: "components",
            value: 0.0,
            reason: "a record needs at least one component",
        });
    }
    let df = (cut.f_max - cut.f_min) / cut.count as Real;
    let mut random = SplitMix64::new(cut.seed);
    Ok((0..cut.count)
        .map(|n| {
            let f = cut.f_min + (n as Real + 0.5) * df;
            let mean = (2.0 * spectrum.density(f) * df).sqrt();
            let phase = 2.0 * PI * random.uniform();
            let amplitude = if cut.random_amplitudes {
                // Rayleigh with E[a^2] = mean^2: a = mean sqrt(-ln u), u in (0, 1].
                mean * (-(1.0 - random.uniform()).ln()).sqrt()
            } else {
                mean
            };
            Component {
                frequency: f,
                amplitude,
                phase,
            }
        })
        .collect())
}

/// SplitMix64 (Steele, Lea & Flood 2014, OOPSLA, "Fast splittable pseudorandom number
/// generators"): a small generator whose stream is fixed by its seed on every machine,
/// for the phases of a record and the synthetic records of tests.
///
/// ```
/// let mut a = sphwave_wavemakers::spectra::SplitMix64::new(7);
/// let mut b = sphwave_wavemakers::spectra::SplitMix64::new(7);
/// let u = a.uniform();
/// assert!((0.0..1.0).contains(&u));
/// assert_eq!(u, b.uniform());
/// ```
#[derive(Debug, Clone, Copy)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator of `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next number, uniform in [0, 1).
    pub fn uniform(&mut self) -> Real {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as Real / 2f64.powi(64)
    }
}
