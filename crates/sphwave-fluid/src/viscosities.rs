//! Viscosity models: the viscous part of the momentum equation for one pair.

use crate::PairState;
use sphwave_core::{Real, Result, Vector, require_non_negative, require_positive};

/// A viscous pair term: the acceleration of particle i due to neighbour j.
///
/// Every model here has the form m_j G_ij with G_ji = -G_ij, so a loop that visits each
/// pair once adds m_j G_ij to i and -m_i G_ij to j, and the viscous pair forces conserve
/// linear momentum exactly.
pub trait Viscosity: Copy + Send + Sync + std::fmt::Debug {
    /// G_ij, the viscous acceleration of i due to j per unit mass of j; antisymmetric
    /// under [`PairState::mirrored`].
    fn acceleration_per_mass<const D: usize>(&self, pair: &PairState<D>) -> Vector<D>;

    /// The viscous acceleration of i due to j, m_j G_ij.
    #[inline]
    fn acceleration<const D: usize>(&self, pair: &PairState<D>) -> Vector<D> {
        self.acceleration_per_mass(pair) * pair.mass_j
    }
}

/// Monaghan's artificial viscosity.
///
/// Lin et al. (2022), eq. 7-8 (Monaghan 1992): the momentum equation gains
/// -sum_j m_j Pi_ij grad_i W_ij, with Pi_ij = -alpha c_ij mu_ij / rho_ij when
/// v_ij . r_ij < 0 (approaching particles) and 0 otherwise; mu_ij = h v_ij . r_ij /
/// (r_ij^2 + eta^2), eta^2 = 0.01 h^2, rho_ij = (rho_i + rho_j) / 2. As in DualSPHysics,
/// c_ij is the reference sound speed c0. The paper's cases use alpha = 0.01.
///
/// ```
/// use sphwave_fluid::{MonaghanArtificial, PairState, Viscosity};
/// use sphwave_core::Vector2;
/// let visc = MonaghanArtificial::new(0.01, 20.0, 0.01).unwrap();
/// // Two particles approaching along x: the viscous force pushes i back (+x).
/// let pair = PairState::new(Vector2::new(0.01, 0.0), Vector2::new(-1.0, 0.0), -100.0, 0.1, 1000.0, 1000.0, 0.01);
/// assert!(visc.acceleration(&pair).x > 0.0);
/// // Receding particles feel nothing.
/// let receding = PairState { v: Vector2::new(1.0, 0.0), ..pair };
/// assert_eq!(visc.acceleration(&receding), Vector2::zeros());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonaghanArtificial {
    alpha: Real,
    c0: Real,
    h: Real,
}

impl MonaghanArtificial {
    /// Artificial viscosity with coefficient `alpha`, sound speed `c0` and smoothing
    /// length `h`.
    pub fn new(alpha: Real, c0: Real, h: Real) -> Result<Self> {
        let h = require_positive("h", h)?;
        Ok(Self {
            alpha: require_non_negative("alpha", alpha)?,
            c0: require_positive("c0", c0)?,
            h,
        })
    }

    /// The coefficient alpha.
    pub fn alpha(&self) -> Real {
        self.alpha
    }
}

impl Viscosity for MonaghanArtificial {
    #[inline]
    fn acceleration_per_mass<const D: usize>(&self, pair: &PairState<D>) -> Vector<D> {
        // Only approaching pairs (v_ij . r_ij < 0) are damped: clamping v.r at zero makes
        // mu, and the term, vanish for receding pairs without a branch in the pair loop.
        let vr = pair.v.dot(&pair.r).min(0.0);
        let mu = self.h * vr * pair.inv_r2_eta2;
        let pi = -self.alpha * self.c0 * mu * pair.inv_rho_mean;
        pair.r * (-pi * pair.grad_factor)
    }
}

/// Laminar viscosity in the form of Lo & Shao (2002), Appl. Ocean Res. 24, eq. 8 (as in
/// DualSPHysics's documentation): nu grad^2 v_i = sum_j m_j 4 nu (r_ij . grad_i W_ij) /
/// ((rho_i + rho_j)(r_ij^2 + eta^2)) v_ij, with kinematic viscosity nu (1e-6 m^2/s for
/// water) and eta^2 = 0.01 h^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Laminar {
    nu: Real,
}

impl Laminar {
    /// Laminar viscosity with kinematic viscosity `nu` (m^2/s) and smoothing length `h`.
    pub fn new(nu: Real, h: Real) -> Result<Self> {
        require_positive("h", h)?;
        Ok(Self {
            nu: require_non_negative("nu", nu)?,
        })
    }
}

impl Viscosity for Laminar {
    #[inline]
    fn acceleration_per_mass<const D: usize>(&self, pair: &PairState<D>) -> Vector<D> {
        let r_dot_grad = pair.grad_factor * pair.r2;
        let coefficient = 2.0 * self.nu * r_dot_grad * pair.inv_r2_eta2 * pair.inv_rho_mean;
        pair.v * coefficient
    }
}

/// No viscosity at all (for tests of the inviscid equations).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inviscid;

impl Viscosity for Inviscid {
    #[inline]
    fn acceleration_per_mass<const D: usize>(&self, _pair: &PairState<D>) -> Vector<D> {
        Vector::zeros()
    }
}
