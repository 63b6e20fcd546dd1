//! Delta-SPH density diffusion terms added to the continuity equation.
//!
//! sphwave applies them to fluid-fluid pairs only, and by default not at all to a fluid
//! particle within reach of a wall (see [`crate::DiffusionScope`]); the loop driver
//! enforces that.

use crate::{EquationOfState, PairState, Tait};
use sphwave_core::{Real, Result, require_non_negative, require_positive};

/// A density diffusion pair term: its contribution to drho_i/dt from neighbour j.
pub trait DensityDiffusion: Copy + Send + Sync + std::fmt::Debug {
    /// Whether the term can be non-zero (false only for [`NoDiffusion`]), so that a loop
    /// can skip its bookkeeping.
    const ACTIVE: bool = true;

    /// The diffusive density rate of i due to j; `dz = z_i - z_j` is the pair's vertical
    /// separation (the last component of r).
    fn density_rate<const D: usize>(&self, pair: &PairState<D>, dz: Real) -> Real;

    /// Both rates of one pair visit: (the rate of i due to j, the rate of j due to i),
    /// for a loop that visits each pair once; `volume_i` is V_i = m_i / rho_i. The
    /// default evaluates [`DensityDiffusion::density_rate`] on the pair and on its
    /// mirror ([`PairState::mirrored`]); models override it to share the common factor.
    #[inline]
    fn density_rates<const D: usize>(
        &self,
        pair: &PairState<D>,
        dz: Real,
        volume_i: Real,
    ) -> (Real, Real) {
        let mirror = pair.mirrored(0.0, volume_i);
        (self.density_rate(pair, dz), self.density_rate(&mirror, -dz))
    }

    /// [`DensityDiffusion::density_rates`] without calls or data-dependent branches, for
    /// a pair loop that evaluates several pairs at once in vector lanes, and whether the
    /// value holds for this pair. Where it does not (a model whose exact value takes a
    /// call on some pairs), the loop takes [`DensityDiffusion::density_rates`] for the
    /// pair instead; where it does, the two must give the same bits. The default is
    /// `density_rates` itself, always holding: right for any model whose rates are plain
    /// arithmetic.
    #[inline(always)]
    fn density_rates_in_lanes<const D: usize>(
        &self,
        pair: &PairState<D>,
        dz: Real,
        volume_i: Real,
    ) -> (Real, Real, bool) {
        let (i, j) = self.density_rates(pair, dz, volume_i);
        (i, j, true)
    }
}

/// No density diffusion: plain continuity (paper eq. 3 alone).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NoDiffusion;

impl DensityDiffusion for NoDiffusion {
    const ACTIVE: bool = false;

    #[inline]
    fn density_rate<const D: usize>(&self, _pair: &PairState<D>, _dz: Real) -> Real {
        0.0
    }
}

/// The delta-SPH diffusion of Molteni & Colagrossi (2009), Comput. Phys. Commun. 180.
///
/// Lin et al. (2022), eq. 5: drho_i/dt gains delta h c0 sum_j psi_ij . grad_i W_ij V_j,
/// with psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / (r_ij^2 + eta^2), V_j = m_j / rho_j,
/// eta^2 = 0.01 h^2 and delta = 0.1. With grad_i W_ij = F (x_i - x_j) the term is
/// -2 delta h c0 (rho_j - rho_i) F r^2 / (r^2 + eta^2) V_j: since F < 0 it raises rho_i
/// where the neighbour is denser, a diffusion.
///
/// At hydrostatic rest the density grows with depth, so this term does not vanish: it
/// slowly moves mass upwards (Fourtakas et al. 2019). See [`Fourtakas2019`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MolteniColagrossi2009 {
    coefficient: Real,
}

impl MolteniColagrossi2009 {
    /// The term with coefficient `delta` (0.1 in the paper), smoothing length `h` and
    /// sound speed `c0`.
    pub fn new(delta: Real, h: Real, c0: Real) -> Result<Self> {
        let delta = require_non_negative("delta", delta)?;
        let h = require_positive("h", h)?;
        let c0 = require_positive("c0", c0)?;
        Ok(Self {
            coefficient: 2.0 * delta * h * c0,
        })
    }
}

impl DensityDiffusion for MolteniColagrossi2009 {
    #[inline]
    fn density_rate<const D: usize>(&self, pair: &PairState<D>, _dz: Real) -> Real {
        -self.coefficient
            * (pair.rho_j - pair.rho_i)
            * pair.grad_factor
            * pair.r2
            * pair.inv_r2_eta2
            * pair.volume_j
    }

    #[inline]
    fn density_rates<const D: usize>(
        &self,
        pair: &PairState<D>,
        _dz: Real,
        volume_i: Real,
    ) -> (Real, Real) {
        // psi_ji = -psi_ij: rho_i - rho_j against rho_j - rho_i, the rest symmetric.
        let common = -self.coefficient
            * (pair.rho_j - pair.rho_i)
            * pair.grad_factor
            * pair.r2
            * pair.inv_r2_eta2;
        (common * pair.volume_j, -common * volume_i)
    }
}

/// The delta-SPH diffusion with the hydrostatic correction of Fourtakas, Domínguez,
/// Vacondio & Rogers (2019), Comput. Fluids 190, "Local uniform stencil (LUST) boundary
/// condition for arbitrary 3-D boundaries in parallel SPH", eq. 9-11 (DualSPHysics's
/// "Fourtakas full").
///
/// It is the term of [`MolteniColagrossi2009`] with rho_j - rho_i replaced by
/// (rho_j - rho_i) - rho_ji^H, where the hydrostatic density difference of the pair for
/// the Tait equation is rho_ji^H = rho0 (1 + rho0 g (z_i - z_j) / B)^(1/gamma) - rho0
/// (positive when j lies below i). At hydrostatic rest the two differences cancel, up to
/// the curvature of the Tait equation (a fraction of about (gamma - 1) g (d - z) / c0^2),
/// so the term no longer moves mass upwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fourtakas2019 {
    coefficient: Real,
    rho0: Real,
    /// rho0 g / B.
    gz_over_b: Real,
    inv_gamma: Real,
    /// The binomial coefficients binom(1/gamma, k), k = 1 ..= 10.
    series: [Real; SERIES_TERMS],
}

/// Below this |x| the power (1 + x)^(1/gamma) is summed as a binomial series. Within a
/// kernel support |x| <= 2 h gamma g / c0^2, which with c0 = 10 sqrt(g d0) (the main
/// job's) and h = 1.70 dp is 0.24 dp / d0: 0.012 at d0/dp = 20 and 0.024 at d0/dp = 10,
/// so the series covers every pair of the cases down to d0/dp = 8.
const SERIES_LIMIT: Real = 3e-2;

/// The series' terms: with 10, its truncation error is below 1e-15 of the result for
/// |x| < 0.03 at gamma = 7 (each term is below |x|/k times the one before).
const SERIES_TERMS: usize = 10;

impl Fourtakas2019 {
    /// The term with coefficient `delta` (0.1 in DualSPHysics's cases), smoothing length
    /// `h`, gravity `g` (> 0, m/s^2) and the Tait equation of the fluid (which gives c0,
    /// rho0, B and gamma).
    pub fn new(delta: Real, h: Real, g: Real, eos: &Tait) -> Result<Self> {
        let delta = require_non_negative("delta", delta)?;
        let h = require_positive("h", h)?;
        require_non_negative("g", g)?;
        let rho0 = eos.reference_density();
        let inv_gamma = 1.0 / eos.gamma();
        let mut series = [0.0; SERIES_TERMS];
        let mut c = 1.0;
        for (k, s) in series.iter_mut().enumerate() {
            c *= (inv_gamma - k as Real) / (k as Real + 1.0);
            *s = c;
        }
        Ok(Self {
            coefficient: 2.0 * delta * h * eos.reference_sound_speed(),
            rho0,
            gz_over_b: rho0 * g / eos.b(),
            inv_gamma,
            series,
        })
    }

    /// The hydrostatic density difference rho_j - rho_i of a pair with z_i - z_j = `dz`:
    /// rho0 [(1 + x)^(1/gamma) - 1] with x = rho0 g dz / B.
    ///
    /// Within a kernel support x is small (see `SERIES_LIMIT`), so the power is summed
    /// as its binomial series sum_(k=1..10) binom(1/gamma, k) x^k, whose truncation
    /// error is below 1e-15 of the result for |x| < 0.03, instead of a `powf` per pair
    /// (which took 17 % of the main job's time while the series stopped at |x| = 0.01);
    /// larger |x| use `powf`.
    #[inline]
    pub fn hydrostatic_difference(&self, dz: Real) -> Real {
        let x = self.gz_over_b * dz;
        if x.abs() < SERIES_LIMIT {
            let (even, odd) = self.series_parts(x);
            self.rho0 * x * (even + odd)
        } else {
            self.power_difference(x)
        }
    }

    /// The series' even and odd parts over x: (1 + x)^(1/gamma) - 1 = x (E(x^2) + x O(x^2)),
    /// returned as (E(x^2), x O(x^2)), each summed by Horner's rule.
    #[inline(always)]
    fn series_parts(&self, x: Real) -> (Real, Real) {
        let s = &self.series;
        let x2 = x * x;
        let even = s[0] + x2 * (s[2] + x2 * (s[4] + x2 * (s[6] + x2 * s[8])));
        let odd = x * (s[1] + x2 * (s[3] + x2 * (s[5] + x2 * (s[7] + x2 * s[9]))));
        (even, odd)
    }

    /// rho0 [(1 + x)^(1/gamma) - 1] by `powf`, out of line: no pair of the cases takes
    /// it (see `SERIES_LIMIT`), and kept apart it leaves the pair loop small enough to
    /// inline.
    #[cold]
    #[inline(never)]
    fn power_difference(&self, x: Real) -> Real {
        self.rho0 * ((1.0 + x).powf(self.inv_gamma) - 1.0)
    }

    /// The hydrostatic differences at `dz` and `-dz` together, as
    /// [`Fourtakas2019::hydrostatic_difference`] gives them: the series splits into its
    /// even and odd parts, E(x^2) + x O(x^2) and E(x^2) - x O(x^2), so the two share one
    /// evaluation.
    #[inline(always)]
    pub fn hydrostatic_differences(&self, dz: Real) -> (Real, Real) {
        let x = self.gz_over_b * dz;
        if x.abs() < SERIES_LIMIT {
            self.series_differences(x)
        } else {
            (
                self.hydrostatic_difference(dz),
                self.hydrostatic_difference(-dz),
            )
        }
    }

    /// The two hydrostatic differences at x = rho0 g dz / B by the series alone (exact
    /// for |x| < `SERIES_LIMIT`).
    #[inline(always)]
    fn series_differences(&self, x: Real) -> (Real, Real) {
        let (even, odd) = self.series_parts(x);
        let rx = self.rho0 * x;
        (rx * (even + odd), -rx * (even - odd))
    }

    /// Both rates of a pair (eq. 9-11) given its two hydrostatic differences, `up` at
    /// z_i - z_j and `down` at z_j - z_i.
    #[inline(always)]
    fn rates_with<const D: usize>(
        &self,
        pair: &PairState<D>,
        (up, down): (Real, Real),
        volume_i: Real,
    ) -> (Real, Real) {
        let common = -self.coefficient * pair.grad_factor * pair.r2 * pair.inv_r2_eta2;
        let drho = pair.rho_j - pair.rho_i;
        let i = common * (drho - up) * pair.volume_j;
        let j = common * (-drho - down) * volume_i;
        (i, j)
    }
}

impl DensityDiffusion for Fourtakas2019 {
    #[inline]
    fn density_rate<const D: usize>(&self, pair: &PairState<D>, dz: Real) -> Real {
        let drho = pair.rho_j - pair.rho_i - self.hydrostatic_difference(dz);
        -self.coefficient * drho * pair.grad_factor * pair.r2 * pair.inv_r2_eta2 * pair.volume_j
    }

    #[inline(always)]
    fn density_rates<const D: usize>(
        &self,
        pair: &PairState<D>,
        dz: Real,
        volume_i: Real,
    ) -> (Real, Real) {
        // From j the density difference is rho_i - rho_j and the height z_j - z_i = -dz;
        // the hydrostatic difference is not odd in dz (the Tait law is not linear), so
        // it is evaluated at both.
        self.rates_with(pair, self.hydrostatic_differences(dz), volume_i)
    }

    /// The series for every pair, holding where |x| < `SERIES_LIMIT` (every pair of
    /// the cases down to d0/dp = 8); `powf` is left to the one-pair form.
    #[inline(always)]
    fn density_rates_in_lanes<const D: usize>(
        &self,
        pair: &PairState<D>,
        dz: Real,
        volume_i: Real,
    ) -> (Real, Real, bool) {
        let x = self.gz_over_b * dz;
        let (i, j) = self.rates_with(pair, self.series_differences(x), volume_i);
        (i, j, x.abs() < SERIES_LIMIT)
    }
}
