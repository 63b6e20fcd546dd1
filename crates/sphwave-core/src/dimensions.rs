//! Scalar and vector types.

use nalgebra::SVector;

/// The floating-point type of every physical quantity in sphwave.
///
/// sphwave computes in double precision throughout: weakly compressible SPH resolves
/// pressure from density changes of order 1 %, which single precision loses over the
/// long runs of coastal cases.
pub type Real = f64;

/// A point or vector in `D` dimensions (2: the vertical x-z plane; 3: x-y-z, z up).
///
/// The last component is always the vertical one, so gravity is `(0, -g)` in 2D and
/// `(0, 0, -g)` in 3D.
pub type Vector<const D: usize> = SVector<Real, D>;

/// Refuses, at compile time, a spatial dimension other than 2 or 3.
///
/// Call it from any constructor that is generic over `D`; with `D = 1` or `D = 4` the
/// program does not compile, so no run can fail on it.
///
/// ```
/// sphwave_core::assert_supported_dimension::<2>();
/// sphwave_core::assert_supported_dimension::<3>();
/// ```
#[inline(always)]
pub const fn assert_supported_dimension<const D: usize>() {
    const { assert!(D == 2 || D == 3, "sphwave supports D = 2 and D = 3 only") }
}

/// A vector of the vertical x-z plane (2D cases).
pub type Vector2 = Vector<2>;

/// A vector of x-y-z space, z up (3D cases).
pub type Vector3 = Vector<3>;

/// The point (x, y, z) in `D` dimensions: (x, z) in 2D, where there is no y, and
/// (x, y, z) in 3D; the vertical coordinate z is the last component either way.
///
/// ```
/// use sphwave_core::{Vector2, Vector3, from_xyz};
/// assert_eq!(from_xyz::<2>(1.0, 2.0, 3.0), Vector2::new(1.0, 3.0));
/// assert_eq!(from_xyz::<3>(1.0, 2.0, 3.0), Vector3::new(1.0, 2.0, 3.0));
/// ```
pub fn from_xyz<const D: usize>(x: Real, y: Real, z: Real) -> Vector<D> {
    assert_supported_dimension::<D>();
    let mut v = Vector::<D>::zeros();
    v[0] = x;
    if D == 3 {
        v[1] = y;
    }
    v[D - 1] = z;
    v
}
