//! Checks of scalar parameters, shared by every crate so that each refuses bad input the
//! same way and with the same message.

use crate::{Error, Real, Result};

/// `value` if it is positive and finite, else [`Error::InvalidParameter`] naming it.
/// NaN is refused.
///
/// ```
/// assert_eq!(sphwave_core::require_positive("dp", 0.01).unwrap(), 0.01);
/// assert!(sphwave_core::require_positive("dp", f64::NAN).is_err());
/// ```
pub fn require_positive(name: &'static str, value: Real) -> Result<Real> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}

/// `value` if it is zero or positive and finite, else [`Error::InvalidParameter`].
///
/// ```
/// assert_eq!(sphwave_core::require_non_negative("alpha", 0.0).unwrap(), 0.0);
/// assert!(sphwave_core::require_non_negative("alpha", -1.0).is_err());
/// ```
pub fn require_non_negative(name: &'static str, value: Real) -> Result<Real> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            reason: "must be zero or positive and finite",
        })
    }
}

/// `value` if it is finite (of either sign), else [`Error::InvalidParameter`].
///
/// ```
/// assert_eq!(sphwave_core::require_finite("gz", -9.81).unwrap(), -9.81);
/// assert!(sphwave_core::require_finite("gz", f64::INFINITY).is_err());
/// ```
pub fn require_finite(name: &'static str, value: Real) -> Result<Real> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}
