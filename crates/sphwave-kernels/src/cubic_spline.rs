//! The cubic B-spline kernel.

use crate::Kernel;
use sphwave_core::{Real, Result, assert_supported_dimension, require_positive};
use std::f64::consts::PI;

/// The cubic B-spline kernel of Monaghan & Lattanzio (1985), in the form of
/// Monaghan (1992), "Smoothed particle hydrodynamics", Annu. Rev. Astron. Astrophys. 30,
/// eq. 2.6 with support 2h:
///
/// W = a_D (1 - 3/2 q^2 + 3/4 q^3) for 0 <= q < 1, W = a_D (2 - q)^3 / 4 for 1 <= q < 2,
/// zero beyond; a_D = 10 / (7 pi h^2) in 2D and 1 / (pi h^3) in 3D.
///
/// Its gradient factor F(r) = (dW/dr) / r is a_D (-3 + 9/4 q) / h^2 for q < 1 and
/// -3/4 a_D (2 - q)^2 / (h^2 q) for 1 <= q < 2.
///
/// ```
/// use sphwave_kernels::{Kernel, CubicSpline};
/// let k = CubicSpline::<2>::new(1.0).unwrap();
/// // At q = 1 both branches give a_D / 4.
/// approx::assert_relative_eq!(k.value(1.0), 10.0 / (7.0 * std::f64::consts::PI) / 4.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicSpline<const D: usize> {
    h: Real,
    inv_h: Real,
    support: Real,
    alpha: Real,
    grad_coefficient: Real,
}

impl<const D: usize> CubicSpline<D> {
    /// The kernel for smoothing length `h`; an error if `h` is not positive and finite.
    pub fn new(h: Real) -> Result<Self> {
        assert_supported_dimension::<D>();
        let h = require_positive("h", h)?;
        let alpha = match D {
            2 => 10.0 / (7.0 * PI * h * h),
            _ => 1.0 / (PI * h * h * h),
        };
        Ok(Self {
            h,
            inv_h: 1.0 / h,
            support: 2.0 * h,
            alpha,
            grad_coefficient: alpha / (h * h),
        })
    }

    /// The normalisation constant a_D.
    pub fn normalisation(&self) -> Real {
        self.alpha
    }
}

impl<const D: usize> Kernel<D> for CubicSpline<D> {
    #[inline]
    fn smoothing_length(&self) -> Real {
        self.h
    }

    #[inline]
    fn support_radius(&self) -> Real {
        self.support
    }

    #[inline]
    fn value(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            0.25 * self.alpha * t * t * t
        } else {
            0.0
        }
    }

    #[inline]
    fn gradient_factor(&self, r: Real) -> Real {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.grad_coefficient * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            -0.75 * self.grad_coefficient * t * t / q
        } else {
            0.0
        }
    }
}
