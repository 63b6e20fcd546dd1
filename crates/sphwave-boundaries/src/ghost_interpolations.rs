//! The density and velocity at a ghost node, interpolated from the fluid around it.
//!
//! English et al. (2022, Comp. Part. Mech. 9:1-15, eq. 8-11), after Liu & Liu (2006,
//! Arch. Comput. Methods Eng. 13(4), "corrective SPH"): a first-order Taylor expansion
//! rho_j = rho_g + grad rho_g . (x_j - x_g), multiplied by V_j W_gj and by V_j grad W_gj
//! and summed over the fluid neighbours j of the ghost node g, gives the linear system
//!
//! ```text
//! | sum V_j W_gj        sum V_j (x_j - x_g)^T W_gj        | | rho_g      |   | sum V_j rho_j W_gj      |
//! | sum V_j grad W_gj   sum V_j grad W_gj (x_j - x_g)^T   | | grad rho_g | = | sum V_j rho_j grad W_gj |
//! ```
//!
//! (grad taken at x_g), exact for a linear density field whatever the neighbours'
//! arrangement. Where the matrix is near singular (a ghost node with few fluid
//! neighbours, near a free surface) the Shepard sum rho_g = sum V_j rho_j W_gj /
//! sum V_j W_gj is used instead, with no gradient. The boundary particle's density is
//! then extrapolated linearly, rho_b = rho_g + grad rho_g . (x_b - x_g).

use nalgebra::{Matrix4, Vector4};
use sphwave_core::{Real, Vector};

/// Below this |determinant| of the correction matrix, the Shepard sum is used. The
/// matrix is dimensionless (about diag(1, -1, ..) with a full kernel support), so the
/// threshold is too; 1e-3 is DualSPHysics 5's mDBC value.
pub const CORRECTION_DETERMINANT_THRESHOLD: Real = 1e-3;

/// The sums of the corrected interpolation at one ghost node (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GhostInterpolation<const D: usize> {
    matrix: Matrix4<Real>,
    rhs: Vector4<Real>,
    momentum: Vector<D>,
}

/// The fluid's state at a ghost node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GhostEstimate<const D: usize> {
    /// The density at the ghost node (kg/m^3).
    pub density: Real,
    /// Its gradient (kg/m^4; zero where the Shepard sum was used).
    pub gradient: Vector<D>,
    /// The velocity at the ghost node, a Shepard sum (m/s).
    pub velocity: Vector<D>,
    /// Whether the first-order correction was used (false: the Shepard sum).
    pub corrected: bool,
}

impl<const D: usize> GhostEstimate<D> {
    /// The density extrapolated from the ghost node to the boundary particle at
    /// `ghost_offset` = x_g - x_b from it: rho_b = rho_g - grad rho_g . (x_g - x_b)
    /// (English et al. 2022, eq. 11).
    #[inline]
    pub fn extrapolated_density(&self, ghost_offset: &Vector<D>) -> Real {
        self.density - self.gradient.dot(ghost_offset)
    }
}

impl<const D: usize> Default for GhostInterpolation<D> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const D: usize> GhostInterpolation<D> {
    /// Empty sums.
    pub fn new() -> Self {
        sphwave_core::assert_supported_dimension::<D>();
        Self {
            matrix: Matrix4::zeros(),
            rhs: Vector4::zeros(),
            momentum: Vector::zeros(),
        }
    }

    /// Adds a fluid neighbour j of volume `volume` = m_j / rho_j, density `density` and
    /// velocity `velocity`, at `r` = x_j - x_g from the ghost node, with kernel value
    /// `w` = W(|r|) and gradient factor `f` = (dW/dr) / r (so grad_g W = -f r).
    #[inline]
    pub fn add(
        &mut self,
        r: &Vector<D>,
        w: Real,
        f: Real,
        volume: Real,
        density: Real,
        velocity: &Vector<D>,
    ) {
        let vw = volume * w;
        self.matrix[(0, 0)] += vw;
        self.rhs[0] += vw * density;
        for a in 0..D {
            // grad_g W along axis a: the gradient with respect to the ghost node's
            // position of W(x_g - x_j) = f (x_g - x_j) = -f r.
            let vg = -volume * f * r[a];
            self.matrix[(0, a + 1)] += vw * r[a];
            self.matrix[(a + 1, 0)] += vg;
            for b in 0..D {
                self.matrix[(a + 1, b + 1)] += vg * r[b];
            }
            self.rhs[a + 1] += vg * density;
        }
        self.momentum += velocity * vw;
    }

    /// The Shepard sum sum V_j W_gj: about 1 with a full support, 0 with no fluid.
    #[inline]
    pub fn shepard_sum(&self) -> Real {
        self.matrix[(0, 0)]
    }

    /// The estimate at the ghost node, or `None` if no fluid neighbour was added.
    pub fn solve(&self) -> Option<GhostEstimate<D>> {
        let shepard = self.shepard_sum();
        if shepard <= 0.0 {
            return None;
        }
        let velocity = self.momentum / shepard;
        let mut matrix = self.matrix;
        // The unused rows and columns of the 4 x 4 storage in 2D: the identity.
        for a in D + 1..4 {
            matrix[(a, a)] = 1.0;
        }
        if matrix.determinant().abs() >= CORRECTION_DETERMINANT_THRESHOLD
            && let Some(solution) = matrix.lu().solve(&self.rhs)
            && solution.iter().all(|c| c.is_finite())
        {
            return Some(GhostEstimate {
                density: solution[0],
                gradient: Vector::<D>::from_fn(|a, _| solution[a + 1]),
                velocity,
                corrected: true,
            });
        }
        Some(GhostEstimate {
            density: self.rhs[0] / shepard,
            gradient: Vector::zeros(),
            velocity,
            corrected: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave_core::Vector2;

    /// The Wendland C2 kernel in 2D (Lin et al. 2022, eq. 6): W and (dW/dr)/r.
    fn wendland(r: Real, h: Real) -> (Real, Real) {
        let q = r / h;
        if q >= 2.0 {
            return (0.0, 0.0);
        }
        let a = 7.0 / (4.0 * std::f64::consts::PI * h * h);
        let w = a * (1.0 - 0.5 * q).powi(4) * (2.0 * q + 1.0);
        let f = a * (-5.0 * (1.0 - 0.5 * q).powi(3)) / (h * h);
        (w, f)
    }

    /// A half-filled lattice (fluid only above z = 0) around a ghost node near its edge,
    /// carrying a linear density field: the corrected estimate recovers the field and
    /// its gradient exactly; the Shepard sum alone does not.
    #[test]
    fn a_linear_field_is_recovered_from_a_truncated_support() {
        let (dp, h) = (0.01, 0.017);
        let ghost = Vector2::new(0.003, 0.012);
        let field = |x: &Vector2| 1000.0 + 50.0 * x.x - 120.0 * x.y;
        let mut sums = GhostInterpolation::<2>::new();
        for i in -6..6 {
            for k in 0..6 {
                let x = Vector2::new((i as Real + 0.5) * dp, (k as Real + 0.5) * dp);
                let r = x - ghost;
                let (w, f) = wendland(r.norm(), h);
                sums.add(&r, w, f, dp * dp, field(&x), &Vector2::new(0.1, 0.0));
            }
        }
        let estimate = sums.solve().unwrap();
        assert!(estimate.corrected);
        approx::assert_relative_eq!(estimate.density, field(&ghost), max_relative = 1e-12);
        approx::assert_relative_eq!(estimate.gradient.x, 50.0, max_relative = 1e-9);
        approx::assert_relative_eq!(estimate.gradient.y, -120.0, max_relative = 1e-9);
        approx::assert_relative_eq!(estimate.velocity.x, 0.1, max_relative = 1e-12);
        // Extrapolated to a boundary particle 2 dp below the ghost: still exact.
        let offset = Vector2::new(0.0, 0.02);
        approx::assert_relative_eq!(
            estimate.extrapolated_density(&offset),
            field(&(ghost - offset)),
            max_relative = 1e-12
        );
        // The Shepard sum of the same neighbours is biased by the truncated support.
        let shepard = sums.rhs[0] / sums.shepard_sum();
        assert!((shepard - field(&ghost)).abs() > 0.1);
    }

    /// One neighbour makes a singular matrix: the Shepard sum is used; none gives none.
    #[test]
    fn a_lone_neighbour_falls_back_to_shepard() {
        let mut sums = GhostInterpolation::<2>::new();
        assert!(sums.solve().is_none());
        let r = Vector2::new(0.0, 0.01);
        let (w, f) = wendland(r.norm(), 0.017);
        sums.add(&r, w, f, 1e-4, 1010.0, &Vector2::zeros());
        let estimate = sums.solve().unwrap();
        assert!(!estimate.corrected);
        approx::assert_relative_eq!(estimate.density, 1010.0, max_relative = 1e-12);
    }
}
