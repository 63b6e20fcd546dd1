//! Particle shifting: small displacements that keep the particles evenly spread.
//!
//! Lind, Xu, Stansby & Rogers (2012, J. Comput. Phys. 231:1499-1523, eq. 12-14, after
//! Xu, Stansby & Laurence 2009), in the form DualSPHysics uses (Skillen et al. 2013,
//! Comput. Methods Appl. Mech. Engrg. 265; Mokos et al. 2017, Comput. Part. Mech. 4):
//! after each step a fluid particle moves by
//!
//! dr_i = -D_i grad C_i, grad C_i = sum_j V_j grad_i W_ij, D_i = A h |v_i| dt,
//!
//! away from where its neighbours are crowded (C is the particle concentration; its
//! gradient vanishes on a uniform lattice). Near a free surface, where the support is
//! cut and grad C points into the fluid whatever the order, the part of the shift along
//! the surface normal n = grad C / |grad C| is removed (Lind et al. 2012, eq. 14 with
//! alpha = 0), so that no particle is pushed out through the surface. A particle is near
//! the surface when the divergence of position, div r_i = -sum_j V_j r_ij . grad_i W_ij
//! (D inside the fluid: 2 in 2D, 3 in 3D), falls below a threshold (DualSPHysics's
//! `ShiftTFS`: 1.5 in 2D, 2.75 in 3D).

use sphwave_core::{Error, Real, Result, Vector, require_positive};

/// Lind et al. (2012) particle shifting, with its free-surface treatment (see the
/// module docs).
///
/// ```
/// use sphwave_fluid::Lind2012Shifting;
/// use sphwave_core::Vector2;
///
/// let shifting = Lind2012Shifting::for_dimension::<2>();
/// // Inside the fluid (div r = 2) the particle moves down the concentration gradient.
/// let grad_c = Vector2::new(0.0, 10.0);
/// let d = shifting.diffusion_coefficient(0.017, 0.5, 1e-4);
/// let shift = shifting.displacement(&grad_c, 2.0, d);
/// assert!((shift - Vector2::new(0.0, -10.0 * d)).norm() < 1e-15);
/// // At a free surface (div r = 1.2) the normal part is removed: nothing is left here.
/// assert!(shifting.displacement(&grad_c, 1.2, d).norm() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lind2012Shifting {
    /// A, the shift's size in D = A h |v| dt (DualSPHysics's default 2; Skillen et al.
    /// 2013 found 1 to 6 to work).
    pub coefficient: Real,
    /// The divergence of position below which a particle counts as near a free
    /// surface (1.5 in 2D, 2.75 in 3D; 0 switches the treatment off).
    pub free_surface_threshold: Real,
}

impl Lind2012Shifting {
    /// DualSPHysics's defaults for dimension `D`: A = 2, threshold 1.5 (2D) or 2.75 (3D).
    pub fn for_dimension<const D: usize>() -> Self {
        sphwave_core::assert_supported_dimension::<D>();
        Self {
            coefficient: 2.0,
            free_surface_threshold: if D == 2 { 1.5 } else { 2.75 },
        }
    }

    /// Checks A > 0 and a threshold in [0, 3].
    pub fn validate(&self) -> Result<()> {
        require_positive("shifting coefficient", self.coefficient)?;
        let t = self.free_surface_threshold;
        if !(t.is_finite() && (0.0..=3.0).contains(&t)) {
            return Err(Error::InvalidParameter {
                name: "shifting free-surface threshold",
                value: t,
                reason: "the divergence-of-position threshold must be in [0, 3] (1.5 in 2D, 2.75 in 3D)",
            });
        }
        Ok(())
    }

    /// D_i = A h |v_i| dt (m^2).
    #[inline]
    pub fn diffusion_coefficient(&self, h: Real, speed: Real, dt: Real) -> Real {
        self.coefficient * h * speed * dt
    }

    /// The shift dr_i = -D grad C_i, less its part along grad C_i where `div_r` is below
    /// the free-surface threshold.
    #[inline]
    pub fn displacement<const D: usize>(
        &self,
        grad_c: &Vector<D>,
        div_r: Real,
        diffusion: Real,
    ) -> Vector<D> {
        let shift = grad_c * -diffusion;
        if div_r >= self.free_surface_threshold {
            return shift;
        }
        let norm = grad_c.norm();
        if norm == 0.0 {
            return shift;
        }
        let n = grad_c / norm;
        shift - n * shift.dot(&n)
    }
}
