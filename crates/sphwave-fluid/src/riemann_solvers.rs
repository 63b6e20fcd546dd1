//! The low-dissipation Riemann solver of Zhang, Hu & Adams (2017): the pressure of the
//! momentum equation and the velocity of the continuity equation taken from a
//! one-dimensional Riemann problem between the two particles of each pair.

use crate::PairState;
use sphwave_core::{Real, Result, Vector, require_finite, require_positive};

/// The dissipation limiter's eta of Zhang, Hu & Adams (2017): 3.
pub const ZHANG2017_LIMITER: Real = 3.0;

/// The interparticle Riemann problem of Zhang, Hu & Adams (2017), "A weakly
/// compressible SPH method based on a low-dissipation Riemann solver", J. Comput.
/// Phys. 335, 605-620, linearised (Toro's acoustic solver) with their dissipation
/// limiter.
///
/// Along e_ij = (x_j - x_i) / |x_j - x_i|, the left state is i's, the right state j's:
/// U_L = v_i . e_ij, U_R = v_j . e_ij, P_L = P_i, P_R = P_j. Their linearised solution
/// is
///
/// - P* = (P_i + P_j) / 2 + beta rho0 (U_L - U_R) / 2, with the limiter
///   beta = min(eta max(U_L - U_R, 0), c0): no dissipation where the particles recede
///   (U_L < U_R), and the full acoustic one, rho0 c0 (U_L - U_R) / 2, only where they
///   approach at c0 / eta or faster;
/// - U* = (U_L + U_R) / 2 + (P_i - P_j) / (2 rho0 c0), and
///   v* = U* e_ij + ((v_i + v_j) / 2 - e_ij (U_L + U_R) / 2);
///
/// and the equations become
///
/// - dv_i/dt = -2 sum_j m_j P* / (rho_i rho_j) grad_i W_ij + ... ;
/// - drho_i/dt = 2 rho_i sum_j V_j (v_i - v*) . grad_i W_ij.
///
/// Where P_i = P_j and U_L <= U_R, the two reduce to DualSPHysics's forms
/// ([`crate::PressureForm::OverDensityProduct`] and [`crate::ContinuityForm::Volume`]):
/// the Riemann solver adds only a pressure jump that acts as a viscosity in compression
/// and a velocity jump that acts as a density diffusion. As in Zhang's own code
/// (SPHinXsys's acoustic Riemann solver), the impedance is the reference one, rho0 c0.
///
/// With gravity the pressure jump of still water, rho0 g (z_j - z_i), is not zero: over
/// a kernel cut by the free surface its velocity jump moves mass upwards, as Molteni &
/// Colagrossi's diffusion does (Fourtakas et al. 2019). [`Self::hydrostatic_removed`]
/// takes the jump of the pressure less its hydrostatic part, the correction Fourtakas et
/// al. (2019) make to the density diffusion; the one [`crate::Formulation::riemann`]
/// uses.
///
/// ```
/// use sphwave_fluid::{PairState, Zhang2017Riemann};
/// use sphwave_core::Vector2;
/// let riemann = Zhang2017Riemann::new(1000.0, 20.0).unwrap();
/// // i at the origin, j 0.01 m to its right; i moves towards j at 2 m/s.
/// let pair = PairState::new(
///     Vector2::new(-0.01, 0.0), Vector2::new(2.0, 0.0), -1e5, 0.1, 1000.0, 1000.0, 0.014,
/// );
/// // beta = min(3 * 2, 20) = 6 m/s: P* = 500 + 6 * 1000 * 2 / 2 = 6500 Pa.
/// assert!((riemann.pressure_star(&pair, 0.0, 1000.0) - 6500.0).abs() < 1e-9);
/// // Receding, no dissipation: P* is the mean pressure.
/// let receding = PairState { v: -pair.v, ..pair };
/// assert_eq!(riemann.pressure_star(&receding, 0.0, 1000.0), 500.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zhang2017Riemann {
    rho0: Real,
    c0: Real,
    inv_impedance: Real,
    eta: Real,
    /// rho0 g_z, with g_z the vertical (last) component of gravity (negative downwards);
    /// zero: the jump of the whole pressure, as published.
    rho0_gz: Real,
}

impl Zhang2017Riemann {
    /// The solver for reference density `rho0` and sound speed `c0`, with the
    /// published limiter (eta = [`ZHANG2017_LIMITER`]) and the jump of the whole
    /// pressure.
    pub fn new(rho0: Real, c0: Real) -> Result<Self> {
        Self::with_limiter(rho0, c0, ZHANG2017_LIMITER)
    }

    /// The solver with limiter coefficient `eta` (> 0; large: the full acoustic
    /// dissipation wherever the particles approach).
    pub fn with_limiter(rho0: Real, c0: Real, eta: Real) -> Result<Self> {
        let rho0 = require_positive("rho0", rho0)?;
        let c0 = require_positive("c0", c0)?;
        Ok(Self {
            rho0,
            c0,
            inv_impedance: 1.0 / (rho0 * c0),
            eta: require_positive("eta", eta)?,
            rho0_gz: 0.0,
        })
    }

    /// The same solver with the velocity jump of the pressure less its hydrostatic
    /// part: (P_i - P_j) - rho0 g_z (z_i - z_j), for gravity of vertical (last)
    /// component `gz` (m/s^2, negative downwards), which vanishes in still water.
    pub fn hydrostatic_removed(self, gz: Real) -> Result<Self> {
        Ok(Self {
            rho0_gz: self.rho0 * require_finite("gz", gz)?,
            ..self
        })
    }

    /// The reference sound speed c0 (m/s).
    pub fn sound_speed(&self) -> Real {
        self.c0
    }

    /// The limiter's eta.
    pub fn limiter(&self) -> Real {
        self.eta
    }

    /// U_L - U_R = (v_i - v_j) . e_ij = -v_ij . r_ij / |r_ij|: positive where the
    /// particles approach (zero for coincident ones).
    #[inline(always)]
    pub fn approach_speed<const D: usize>(&self, pair: &PairState<D>) -> Real {
        -pair.v.dot(&pair.r) / pair.r2.sqrt().max(Real::MIN_POSITIVE)
    }

    /// 2 P* - (P_i + P_j) = beta rho0 (U_L - U_R): the limited acoustic pressure jump,
    /// symmetric in i and j.
    #[inline(always)]
    pub fn dissipative_pressure<const D: usize>(&self, pair: &PairState<D>) -> Real {
        let u = self.approach_speed(pair);
        let beta = (self.eta * u.max(0.0)).min(self.c0);
        beta * self.rho0 * u
    }

    /// P*, the pressure at the pair's interface.
    #[inline(always)]
    pub fn pressure_star<const D: usize>(&self, pair: &PairState<D>, p_i: Real, p_j: Real) -> Real {
        0.5 * (p_i + p_j + self.dissipative_pressure(pair))
    }

    /// G_ij = -2 P* / (rho_i rho_j) grad_i W_ij, the pressure acceleration of i per
    /// unit mass of j, from the pressures and the inverse densities; antisymmetric
    /// (P* is symmetric), so a loop that visits each pair once conserves linear
    /// momentum exactly.
    #[inline(always)]
    pub fn acceleration_per_mass<const D: usize>(
        &self,
        pair: &PairState<D>,
        p_i: Real,
        p_j: Real,
        inv_rho_i: Real,
        inv_rho_j: Real,
    ) -> Vector<D> {
        let two_p_star = p_i + p_j + self.dissipative_pressure(pair);
        pair.r * (-two_p_star * inv_rho_i * inv_rho_j * pair.grad_factor)
    }

    /// The continuity rates of one pair visit: drho_i/dt gains
    /// 2 rho_i V_j (v_i - v*) . grad_i W_ij = rho_i V_j F (v_ij . r_ij + |r_ij| J) and
    /// drho_j/dt gains rho_j V_i F (v_ij . r_ij - |r_ij| J), with J = (P_i - P_j) /
    /// (rho0 c0) (less the hydrostatic part, if removed) and grad_i W_ij = F r_ij;
    /// `volume_i` = m_i / rho_i. Returns (the rate of i, the rate of j).
    #[inline(always)]
    pub fn density_rates<const D: usize>(
        &self,
        pair: &PairState<D>,
        p_i: Real,
        p_j: Real,
        volume_i: Real,
    ) -> (Real, Real) {
        let jump = (p_i - p_j - self.rho0_gz * pair.r[D - 1]) * self.inv_impedance;
        let convective = pair.v.dot(&pair.r);
        let diffusive = pair.r2.sqrt() * jump;
        let f = pair.grad_factor;
        (
            f * (convective + diffusive) * pair.rho_i * pair.volume_j,
            f * (convective - diffusive) * pair.rho_j * volume_i,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{density_rates_volume_form, pressure_acceleration_per_mass_product};
    use approx::assert_relative_eq;
    use sphwave_core::Vector2;

    fn pair(r: Vector2, v: Vector2) -> PairState<2> {
        PairState::new(r, v, -2.0e5, 0.1, 1002.0, 998.0, 0.017)
    }

    #[test]
    fn without_jumps_it_is_dualsphysics_form() {
        let riemann = Zhang2017Riemann::new(1000.0, 20.0).unwrap();
        // Receding particles and equal pressures: no jump in either equation.
        let p = pair(Vector2::new(0.006, 0.008), Vector2::new(0.3, 0.4));
        assert!(riemann.approach_speed(&p) < 0.0);
        let (inv_i, inv_j) = (1.0 / p.rho_i, 1.0 / p.rho_j);
        assert_eq!(
            riemann.acceleration_per_mass(&p, 700.0, 300.0, inv_i, inv_j),
            pressure_acceleration_per_mass_product(&p, 700.0, 300.0, inv_i, inv_j)
        );
        let (di, dj) = riemann.density_rates(&p, 500.0, 500.0, 1e-4);
        let (vi, vj) = density_rates_volume_form(&p, 1e-4);
        assert_relative_eq!(di, vi, max_relative = 1e-14);
        assert_relative_eq!(dj, vj, max_relative = 1e-14);
    }

    #[test]
    fn the_limiter_grows_from_zero_to_the_acoustic_jump() {
        let riemann = Zhang2017Riemann::new(1000.0, 20.0).unwrap();
        let r = Vector2::new(-0.01, 0.0);
        let at = |u: Real| riemann.dissipative_pressure(&pair(r, Vector2::new(u, 0.0)));
        assert_eq!(at(-1.0), 0.0);
        // Slow approach: beta = 3 u, quadratic in u.
        assert_relative_eq!(at(0.5), 3.0 * 0.5 * 1000.0 * 0.5, max_relative = 1e-14);
        assert_relative_eq!(at(1.0) / at(0.5), 4.0, max_relative = 1e-14);
        // Past c0 / 3, the acoustic solver's rho0 c0 u.
        assert_relative_eq!(at(10.0), 20.0 * 1000.0 * 10.0, max_relative = 1e-14);
        // Only the normal velocity counts: a shearing pair feels nothing.
        assert_eq!(
            riemann.dissipative_pressure(&pair(r, Vector2::new(0.0, 5.0))),
            0.0
        );
    }

    #[test]
    fn the_momentum_term_is_antisymmetric_and_the_mass_exchange_balanced() {
        let riemann = Zhang2017Riemann::new(1000.0, 20.0).unwrap();
        let p = pair(Vector2::new(-0.006, 0.008), Vector2::new(1.2, -0.7));
        let (vol_i, vol_j) = (1e-4, p.volume_j);
        let mirror = p.mirrored(0.1, vol_i);
        let (inv_i, inv_j) = (1.0 / p.rho_i, 1.0 / p.rho_j);
        let g_ij = riemann.acceleration_per_mass(&p, 900.0, 100.0, inv_i, inv_j);
        let g_ji = riemann.acceleration_per_mass(&mirror, 100.0, 900.0, inv_j, inv_i);
        assert_relative_eq!(g_ij, -g_ji, max_relative = 1e-14);
        // The pair's rates from j's side are those of one visit, swapped.
        let (di, dj) = riemann.density_rates(&p, 900.0, 100.0, vol_i);
        let (dj2, di2) = riemann.density_rates(&mirror, 100.0, 900.0, vol_j);
        assert_relative_eq!(di, di2, max_relative = 1e-12);
        assert_relative_eq!(dj, dj2, max_relative = 1e-12);
        // Its velocity jump moves mass from the high pressure to the low: with equal
        // volumes (rho V = m) the masses' rates are equal and opposite.
        let at_rest = PairState {
            v: Vector2::zeros(),
            ..p
        };
        let (di, dj) = riemann.density_rates(&at_rest, 900.0, 100.0, vol_i);
        assert!(di < 0.0 && dj > 0.0);
        assert_relative_eq!(di / (p.rho_i * p.volume_j), -dj / (p.rho_j * vol_i));
    }

    #[test]
    fn still_water_has_no_jump_once_the_hydrostatic_part_is_removed() {
        let (rho0, g) = (1000.0, -9.81);
        let riemann = Zhang2017Riemann::new(rho0, 20.0).unwrap();
        let removed = riemann.hydrostatic_removed(g).unwrap();
        // i 0.01 m above j: P_j - P_i = rho0 |g| 0.01.
        let p = PairState {
            v: Vector2::zeros(),
            ..pair(Vector2::new(0.003, 0.01), Vector2::zeros())
        };
        let (p_i, p_j) = (1000.0, 1000.0 + rho0 * 9.81 * 0.01);
        let (di, dj) = riemann.density_rates(&p, p_i, p_j, 1e-4);
        // As published, the jump raises the upper particle's density.
        assert!(di > 0.0 && dj < 0.0);
        let (ri, rj) = removed.density_rates(&p, p_i, p_j, 1e-4);
        assert!(ri.abs() < 1e-9 * di && rj.abs() < 1e-9 * -dj, "{ri} {rj}");
        assert!(Zhang2017Riemann::new(1000.0, 0.0).is_err());
        assert!(Zhang2017Riemann::with_limiter(1000.0, 20.0, -1.0).is_err());
        assert!(riemann.hydrostatic_removed(Real::NAN).is_err());
    }
}
