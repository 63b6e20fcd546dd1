//! The state of one interacting pair, as the pair terms read it, and the two
//! conservation-law pair terms of the paper (momentum and continuity).

use sphwave_core::{Real, Vector};

/// What the pair terms need to know about particle i and its neighbour j.
///
/// Conventions: `r = x_i - x_j`, `v = v_i - v_j`, and the kernel gradient with respect
/// to x_i is `grad_i W_ij = grad_factor * r` (see `sphwave_kernels::Kernel`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairState<const D: usize> {
    /// x_i - x_j (m).
    pub r: Vector<D>,
    /// |x_i - x_j|^2 (m^2).
    pub r2: Real,
    /// v_i - v_j (m/s).
    pub v: Vector<D>,
    /// F with grad_i W_ij = F (x_i - x_j); negative inside the support.
    pub grad_factor: Real,
    /// m_j (kg).
    pub mass_j: Real,
    /// rho_i (kg/m^3).
    pub rho_i: Real,
    /// rho_j (kg/m^3).
    pub rho_j: Real,
    /// V_j = m_j / rho_j (m^3; m^2 in 2D), computed once per particle and stage.
    pub volume_j: Real,
    /// 1 / (r^2 + eta^2) with eta^2 = 0.01 h^2, shared by the viscosity, the diffusion
    /// and the time-step terms so that each pair divides once.
    pub inv_r2_eta2: Real,
    /// 1 / rho_ij = 2 / (rho_i + rho_j), the inverse of the pair's mean density (the
    /// viscosity models' rho_ij); symmetric in i and j, computed once per pair.
    pub inv_rho_mean: Real,
}

impl<const D: usize> PairState<D> {
    /// The pair state from its primary quantities, for smoothing length `h`
    /// (eta^2 = 0.01 h^2); the solver's loop fills the derived fields from per-particle
    /// arrays instead.
    pub fn new(
        r: Vector<D>,
        v: Vector<D>,
        grad_factor: Real,
        mass_j: Real,
        rho_i: Real,
        rho_j: Real,
        h: Real,
    ) -> Self {
        let r2 = r.norm_squared();
        Self {
            r,
            r2,
            v,
            grad_factor,
            mass_j,
            rho_i,
            rho_j,
            volume_j: mass_j / rho_j,
            inv_r2_eta2: 1.0 / (r2 + 0.01 * h * h),
            inv_rho_mean: 2.0 / (rho_i + rho_j),
        }
    }

    /// grad_i W_ij.
    #[inline]
    pub fn grad(&self) -> Vector<D> {
        self.r * self.grad_factor
    }

    /// The same pair seen from j: r and v change sign, the densities swap, and j's
    /// neighbour is i, of mass `mass_i` and volume `volume_i`. The kernel factor and the
    /// shared 1 / (r^2 + eta^2) and 1 / rho_ij are symmetric and carry over.
    #[inline]
    pub fn mirrored(&self, mass_i: Real, volume_i: Real) -> Self {
        Self {
            r: -self.r,
            v: -self.v,
            mass_j: mass_i,
            rho_i: self.rho_j,
            rho_j: self.rho_i,
            volume_j: volume_i,
            ..*self
        }
    }
}

/// The pressure part of the momentum equation for the pair (i, j).
///
/// Lin et al. (2022), eq. 4 (Monaghan 1992): dv_i/dt = -sum_j m_j (P_i / rho_i^2 +
/// P_j / rho_j^2) grad_i W_ij + ...; `p_over_rho2_i` = P_i / rho_i^2 and likewise for j,
/// computed once per particle and stage. This is m_j times
/// [`pressure_acceleration_per_mass`].
#[inline]
pub fn pressure_acceleration<const D: usize>(
    pair: &PairState<D>,
    p_over_rho2_i: Real,
    p_over_rho2_j: Real,
) -> Vector<D> {
    pressure_acceleration_per_mass(pair, p_over_rho2_i, p_over_rho2_j) * pair.mass_j
}

/// The pressure pair term of eq. 4 per unit mass of the neighbour:
/// G_ij = -(P_i / rho_i^2 + P_j / rho_j^2) grad_i W_ij.
///
/// G_ji = -G_ij (grad_j W_ji = -grad_i W_ij), so a loop that visits each pair once adds
/// m_j G_ij to i and -m_i G_ij to j; the pair forces m_i m_j G_ij then cancel and
/// linear momentum is conserved exactly.
#[inline]
pub fn pressure_acceleration_per_mass<const D: usize>(
    pair: &PairState<D>,
    p_over_rho2_i: Real,
    p_over_rho2_j: Real,
) -> Vector<D> {
    pair.r * (-(p_over_rho2_i + p_over_rho2_j) * pair.grad_factor)
}

/// The pressure pair term in DualSPHysics's form ([`crate::PressureForm::OverDensityProduct`])
/// per unit mass of the neighbour: G_ij = -(P_i + P_j) / (rho_i rho_j) grad_i W_ij, from
/// the pressures and the inverse densities, computed once per particle and stage.
///
/// Symmetric in (i, j) but for the gradient, so G_ji = -G_ij as for eq. 4 and a loop
/// that visits each pair once conserves linear momentum exactly.
#[inline]
pub fn pressure_acceleration_per_mass_product<const D: usize>(
    pair: &PairState<D>,
    p_i: Real,
    p_j: Real,
    inv_rho_i: Real,
    inv_rho_j: Real,
) -> Vector<D> {
    pair.r * (-(p_i + p_j) * inv_rho_i * inv_rho_j * pair.grad_factor)
}

/// The continuity rates of one pair visit in DualSPHysics's form
/// ([`crate::ContinuityForm::Volume`]): drho_i/dt gains rho_i V_j v_ij . grad_i W_ij
/// and drho_j/dt gains rho_j V_i v_ij . grad_i W_ij (v and the gradient both change
/// sign from j); `volume_i` = m_i / rho_i. Returns (the rate of i, the rate of j).
#[inline]
pub fn density_rates_volume_form<const D: usize>(
    pair: &PairState<D>,
    volume_i: Real,
) -> (Real, Real) {
    let c = density_rate_per_mass(pair);
    (c * pair.rho_i * pair.volume_j, c * pair.rho_j * volume_i)
}

/// The continuity equation's pair term.
///
/// Lin et al. (2022), eq. 3: drho_i/dt = sum_j m_j v_ij . grad_i W_ij; m_j times
/// [`density_rate_per_mass`].
#[inline]
pub fn density_rate<const D: usize>(pair: &PairState<D>) -> Real {
    density_rate_per_mass(pair) * pair.mass_j
}

/// The continuity pair term of eq. 3 per unit mass of the neighbour,
/// v_ij . grad_i W_ij. It is symmetric in (i, j) (v and the gradient both change
/// sign), so one visit of the pair adds m_j times it to rho_i's rate and m_i times it to
/// rho_j's.
#[inline]
pub fn density_rate_per_mass<const D: usize>(pair: &PairState<D>) -> Real {
    pair.grad_factor * pair.v.dot(&pair.r)
}

/// The pair's contribution to the convective time-step limit: h |v_ij . r_ij| /
/// (r_ij^2 + eta^2), with eta^2 = 0.01 h^2 (Monaghan & Kos 1999, eq. 19).
#[inline]
pub fn convective_rate<const D: usize>(pair: &PairState<D>, h: Real) -> Real {
    h * pair.v.dot(&pair.r).abs() * pair.inv_r2_eta2
}
