//! The Wendland C2 kernel.

use crate::Kernel;
use sphwave_core::{Real, Result, assert_supported_dimension, require_positive};
use std::f64::consts::PI;

/// The Wendland (1995) C2 kernel, the paper's "quintic" kernel.
///
/// Lin et al. (2022), eq. 6: W(r, h) = a_D (1 - q/2)^4 (2q + 1) for 0 <= q = r/h <= 2,
/// zero beyond, with a_D = 7 / (4 pi h^2) in 2D and 21 / (16 pi h^3) in 3D.
///
/// Differentiating, dW/dq = -5 a_D q (1 - q/2)^3, so the gradient factor is
/// F(r) = (dW/dr) / r = -5 a_D (1 - q/2)^3 / h^2, finite at r = 0.
///
/// ```
/// use sphwave_kernels::{Kernel, WendlandC2};
/// let k = WendlandC2::<3>::new(1.0).unwrap();
/// // Halfway through the support: W = a_D (1/2)^4 (3).
/// approx::assert_relative_eq!(k.value(1.0), 21.0 / (16.0 * std::f64::consts::PI) * 3.0 / 16.0);
/// assert!(k.gradient_factor(1.0) < 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WendlandC2<const D: usize> {
    h: Real,
    inv_h: Real,
    support: Real,
    alpha: Real,
    grad_coefficient: Real,
}

impl<const D: usize> WendlandC2<D> {
    /// The kernel for smoothing length `h`; an error if `h` is not positive and finite.
    pub fn new(h: Real) -> Result<Self> {
        assert_supported_dimension::<D>();
        let h = require_positive("h", h)?;
        let alpha = match D {
            2 => 7.0 / (4.0 * PI * h * h),
            _ => 21.0 / (16.0 * PI * h * h * h),
        };
        Ok(Self {
            h,
            inv_h: 1.0 / h,
            support: 2.0 * h,
            alpha,
            grad_coefficient: -5.0 * alpha / (h * h),
        })
    }

    /// The normalisation constant a_D.
    pub fn normalisation(&self) -> Real {
        self.alpha
    }
}

impl<const D: usize> Kernel<D> for WendlandC2<D> {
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
        if r >= self.support {
            return 0.0;
        }
        let q = r * self.inv_h;
        let t = 1.0 - 0.5 * q;
        let t2 = t * t;
        self.alpha * t2 * t2 * (2.0 * q + 1.0)
    }

    #[inline]
    fn gradient_factor(&self, r: Real) -> Real {
        if r >= self.support {
            return 0.0;
        }
        let t = 1.0 - 0.5 * r * self.inv_h;
        self.grad_coefficient * t * t * t
    }
}
