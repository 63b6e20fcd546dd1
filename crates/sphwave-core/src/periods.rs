//! Periodic coordinates: bringing a coordinate back into its period.

use crate::Real;

/// `x` brought into the period `lo .. hi` by whole periods, lo + (x - lo) mod (hi - lo)
/// (the Euclidean remainder, so that points below `lo` wrap too). A coordinate already
/// in the period, or one that is not finite, is returned bit for bit as it is; one that
/// round-off would put at `hi` is put at `lo`, so that the result always lies in
/// `lo .. hi`. Shared by the neighbour grid's wrap and the probes' periodic images.
///
/// ```
/// use sphwave_core::{Real, wrap_into_period};
/// assert_eq!(wrap_into_period(0.3, 0.0, 1.0), 0.3);
/// assert!((wrap_into_period(1.25, 0.0, 1.0) - 0.25).abs() < 1e-15);
/// assert!((wrap_into_period(-0.25, 0.0, 1.0) - 0.75).abs() < 1e-15);
/// assert_eq!(wrap_into_period(1.0, 0.0, 1.0), 0.0);
/// assert!(wrap_into_period(Real::NAN, 0.0, 1.0).is_nan());
/// ```
#[inline]
pub fn wrap_into_period(x: Real, lo: Real, hi: Real) -> Real {
    if !x.is_finite() || (lo..hi).contains(&x) {
        return x;
    }
    let wrapped = lo + (x - lo).rem_euclid(hi - lo);
    if wrapped < hi { wrapped } else { lo }
}
