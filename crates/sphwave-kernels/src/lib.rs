//! SPH smoothing kernels.
//!
//! A kernel W(r, h) weights the contribution of a neighbour at distance r. Every kernel
//! here has compact support of radius 2h, where h is the smoothing length, is normalised
//! so that its integral over the plane (2D) or space (3D) is one, and is radial, so its
//! gradient is a scalar factor times the separation vector:
//! grad W(r_vec) = F(r) r_vec, F(r) = (dW/dr) / r. The solvers use that factor
//! ([`Kernel::gradient_factor`]) in their pair loops.
//!
//! ```
//! use sphwave_kernels::{Kernel, WendlandC2};
//! let kernel = WendlandC2::<2>::new(0.02).unwrap();
//! assert_eq!(kernel.support_radius(), 0.04);
//! // W(0) is the kernel's normalisation constant a_D = 7 / (4 pi h^2).
//! approx::assert_relative_eq!(kernel.value(0.0), 7.0 / (4.0 * std::f64::consts::PI * 0.02 * 0.02));
//! assert_eq!(kernel.value(0.04), 0.0);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod cubic_spline;
mod wendland_c2;

pub use cubic_spline::CubicSpline;
pub use wendland_c2::WendlandC2;

use sphwave_core::{Real, Vector};

/// A radial SPH smoothing kernel in `D` dimensions with support radius 2h.
///
/// Implementors are small `Copy` values (h and precomputed constants) so that the pair
/// loops can hold them by value.
pub trait Kernel<const D: usize>: Copy + Send + Sync + std::fmt::Debug {
    /// The smoothing length h (m).
    fn smoothing_length(&self) -> Real;

    /// The radius beyond which W and its gradient vanish: 2h.
    #[inline]
    fn support_radius(&self) -> Real {
        2.0 * self.smoothing_length()
    }

    /// W at distance `r >= 0`; zero for `r >= 2h`.
    fn value(&self, r: Real) -> Real;

    /// F(r) = (dW/dr) / r, so that grad W(r_vec) = F(|r_vec|) r_vec; zero for `r >= 2h`.
    /// F is finite at r = 0 for every kernel here.
    fn gradient_factor(&self, r: Real) -> Real;

    /// W at the separation vector `r`.
    #[inline]
    fn value_at(&self, r: &Vector<D>) -> Real {
        self.value(r.norm())
    }

    /// The gradient of W with respect to the first particle's position, at separation
    /// `r = x_i - x_j`.
    #[inline]
    fn gradient(&self, r: &Vector<D>) -> Vector<D> {
        r * self.gradient_factor(r.norm())
    }
}
