//! Solitary-wave theory: the surface elevations that the numerical waves are checked
//! against.

use crate::SolitaryLaw;
use sphwave_core::Real;

fn sech2(x: Real) -> Real {
    let c = x.cosh();
    1.0 / (c * c)
}

/// The first-order solitary wave of Rayleigh (1876) and Serre / Green-Naghdi theory, the
/// paper's reference (Lin et al. 2022, eq. 14):
///
/// eta(x, t) = H sech^2(k (x - x_c(t))), k = sqrt(3 H / (4 d^2 (d + H))),
/// travelling at c = sqrt(g (d + H)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstOrder {
    /// Wave height H (m).
    pub height: Real,
    /// Still depth d (m).
    pub depth: Real,
    /// Wave number k (1/m).
    pub k: Real,
    /// Celerity c (m/s).
    pub c: Real,
}

impl FirstOrder {
    /// The wave of height `h` on depth `d` under gravity `g`.
    pub fn new(h: Real, d: Real, g: Real) -> Self {
        Self {
            height: h,
            depth: d,
            k: (3.0 * h / (4.0 * d * d * (d + h))).sqrt(),
            c: (g * (d + h)).sqrt(),
        }
    }

    /// The elevation at distance `xi = x - x_crest` from the crest (m).
    pub fn elevation(&self, xi: Real) -> Real {
        self.height * sech2(self.k * xi)
    }
}

/// Grimshaw's (1971) third-order solitary wave, J. Fluid Mech. 46(3), "The solitary
/// wave in water of variable depth. Part 2", eq. 13 (in the form quoted by Fenton 1972),
/// with eps = H / d, s = sech(alpha xi), q = tanh(alpha xi):
///
/// eta / d = eps s^2 - 3/4 eps^2 s^2 q^2 + eps^3 (5/8 s^2 q^2 - 101/80 s^4 q^2),
/// alpha d = sqrt(3 eps / 4) (1 - 5/8 eps + 71/128 eps^2),
/// c / sqrt(g d) = 1 + eps/2 - 3/20 eps^2 + 3/56 eps^3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grimshaw1971 {
    /// eps = H / d.
    pub eps: Real,
    /// Still depth d (m).
    pub depth: Real,
    /// The decay rate alpha (1/m).
    pub alpha: Real,
    /// Celerity c (m/s).
    pub c: Real,
}

impl Grimshaw1971 {
    /// The wave of height `h` on depth `d` under gravity `g`.
    pub fn new(h: Real, d: Real, g: Real) -> Self {
        let e = h / d;
        Self {
            eps: e,
            depth: d,
            alpha: (0.75 * e).sqrt() * (1.0 - 0.625 * e + 71.0 / 128.0 * e * e) / d,
            c: (g * d).sqrt() * (1.0 + 0.5 * e - 0.15 * e * e + 3.0 / 56.0 * e * e * e),
        }
    }

    /// The elevation at distance `xi = x - x_crest` from the crest (m).
    pub fn elevation(&self, xi: Real) -> Real {
        let e = self.eps;
        let s2 = sech2(self.alpha * xi);
        let q2 = 1.0 - s2;
        self.depth
            * (e * s2 - 0.75 * e * e * s2 * q2
                + e * e * e * (0.625 * s2 * q2 - 101.0 / 80.0 * s2 * s2 * q2))
    }
}

/// The time at which the crest of the wave made by `law`, with the stroke starting at
/// `start` from a paddle at `paddle_x`, passes `x`: the law's crest stands at the paddle's
/// mid-stroke position paddle_x + S/2 at mid-stroke, t = start + T_f / 2, and travels at
/// the law's celerity (Lin et al. 2022, eq. 14).
pub fn crest_time<L: SolitaryLaw>(law: &L, start: Real, paddle_x: Real, x: Real) -> Real {
    start + 0.5 * law.duration() + (x - paddle_x - 0.5 * law.stroke()) / law.celerity()
}

/// The theoretical elevation at `x` and time `t` of the wave made by `law` (the
/// first-order profile of the paper's eq. 14, with the law's k, c and phase).
pub fn law_elevation<L: SolitaryLaw>(
    law: &L,
    start: Real,
    paddle_x: Real,
    x: Real,
    t: Real,
) -> Real {
    let crest = paddle_x + 0.5 * law.stroke() + law.celerity() * (t - start - 0.5 * law.duration());
    law.height() * sech2(law.wavenumber() * (x - crest))
}
