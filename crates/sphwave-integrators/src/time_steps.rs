//! The variable time step.

use crate::Rates;
use sphwave_core::{Error, Real, Result, require_positive};

/// The variable time step of Monaghan & Kos (1999), J. Waterw. Port Coast. Ocean Eng.
/// 125(3), eq. 18-19, as in DualSPHysics:
///
/// dt = CFL min(dt_f, dt_cv), dt_f = min_i sqrt(h / |a_i|),
/// dt_cv = h / (c0 + max_ij h |v_ij . r_ij| / (r_ij^2 + eta^2)),
///
/// with gravity left out of |a_i|, CFL = 0.2 by default, and a floor dt_min = 0.05 h / c0
/// below which the step is held at the floor (and the clamp reported).
///
/// ```
/// use sphwave_integrators::{Rates, TimeStepControl};
/// let control = TimeStepControl::new(0.02, 30.0).unwrap();
/// // At rest the acoustic limit rules: dt = 0.2 h / c0.
/// let (dt, clamped) = control.dt(&Rates::default());
/// approx::assert_relative_eq!(dt, 0.2 * 0.02 / 30.0);
/// assert!(!clamped);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeStepControl {
    /// The Courant number.
    pub cfl: Real,
    /// The smoothing length h (m).
    pub h: Real,
    /// The reference sound speed c0 (m/s).
    pub c0: Real,
    /// The floor of the time step (s).
    pub dt_min: Real,
    /// A fixed time step that overrides the variable one, when set (s).
    pub fixed: Option<Real>,
}

impl TimeStepControl {
    /// CFL 0.2 and dt_min = 0.05 h / c0, for smoothing length `h` and sound speed `c0`.
    pub fn new(h: Real, c0: Real) -> Result<Self> {
        require_positive("h", h)?;
        require_positive("c0", c0)?;
        Ok(Self {
            cfl: 0.2,
            h,
            c0,
            dt_min: 0.05 * h / c0,
            fixed: None,
        })
    }

    /// The same control with Courant number `cfl` (in (0, 1]).
    pub fn with_cfl(mut self, cfl: Real) -> Result<Self> {
        if !(cfl.is_finite() && cfl > 0.0 && cfl <= 1.0) {
            return Err(Error::InvalidParameter {
                name: "cfl",
                value: cfl,
                reason: "the Courant number must be in (0, 1]",
            });
        }
        self.cfl = cfl;
        Ok(self)
    }

    /// The time step for the given rates, and whether it was held at the floor.
    pub fn dt(&self, rates: &Rates) -> (Real, bool) {
        if let Some(dt) = self.fixed {
            return (dt, false);
        }
        // At rest (|a| = 0) this is +inf; a NaN acceleration stays NaN.
        let dt_f = (self.h / rates.max_acceleration).sqrt();
        let dt_cv = self.h / (self.c0 + rates.max_convective);
        // `f64::min` would drop a NaN; keep it, so that the floor check below sees it.
        let limit = if dt_f.is_nan() || dt_cv.is_nan() {
            Real::NAN
        } else {
            dt_f.min(dt_cv)
        };
        let dt = self.cfl * limit;
        // A NaN from non-finite rates is held at the floor too, and reported.
        if dt.is_nan() || dt < self.dt_min {
            (self.dt_min, true)
        } else {
            (dt, false)
        }
    }
}
