//! Property tests of the kernel invariants, for each kernel in 2D and 3D.

use nalgebra::SVector;
use proptest::prelude::*;
use sphwave_kernels::{CubicSpline, Kernel, WendlandC2};
use std::f64::consts::PI;

type Real = f64;

/// The integral of W over its support by composite Simpson on the radial coordinate:
/// 2 pi r dr in 2D, 4 pi r^2 dr in 3D.
fn radial_integral<const D: usize, K: Kernel<D>>(k: &K) -> Real {
    let n = 4000;
    let rmax = k.support_radius();
    let dr = rmax / n as Real;
    let shell = |r: Real| match D {
        2 => 2.0 * PI * r,
        _ => 4.0 * PI * r * r,
    };
    let f = |r: Real| k.value(r) * shell(r);
    let mut sum = f(0.0) + f(rmax);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(i as Real * dr);
    }
    sum * dr / 3.0
}

/// The integral of W as a sum over a Cartesian lattice of spacing `dx` shifted by
/// `offset`, which exercises the D-dimensional vector interface.
fn lattice_sum<const D: usize, K: Kernel<D>>(k: &K, dx: Real, offset: SVector<Real, D>) -> Real {
    let m = (k.support_radius() / dx).ceil() as i64 + 1;
    let mut sum = 0.0;
    let mut idx = [-m; D];
    loop {
        let r = SVector::<Real, D>::from_fn(|a, _| idx[a] as Real * dx + offset[a]);
        sum += k.value_at(&r);
        let mut a = 0;
        loop {
            if a == D {
                return sum * dx.powi(D as i32);
            }
            idx[a] += 1;
            if idx[a] <= m {
                break;
            }
            idx[a] = -m;
            a += 1;
        }
    }
}

fn unit_vector<const D: usize>(angles: &[Real]) -> SVector<Real, D> {
    let v = SVector::<Real, D>::from_fn(|a, _| (angles[a] * 1.7 + a as Real).sin() + 0.1);
    v / v.norm()
}

macro_rules! kernel_invariants {
    ($name:ident, $kernel:ident, $d:literal) => {
        mod $name {
            use super::*;
            const D: usize = $d;

            fn kernel(h: Real) -> $kernel<D> {
                $kernel::<D>::new(h).unwrap()
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(32))]

                #[test]
                fn integrates_to_one(h in 1e-3f64..10.0) {
                    let k = kernel(h);
                    let integral = radial_integral::<D, _>(&k);
                    prop_assert!((integral - 1.0).abs() < 1e-4, "integral {integral}");
                }

                #[test]
                fn lattice_sum_is_one(ox in 0.0f64..1.0, oy in 0.0f64..1.0, oz in 0.0f64..1.0) {
                    let h = 0.37;
                    let k = kernel(h);
                    let dx = if D == 2 { h / 20.0 } else { h / 8.0 };
                    let o = [ox, oy, oz];
                    let offset = SVector::<Real, D>::from_fn(|a, _| o[a] * dx);
                    let sum = lattice_sum::<D, _>(&k, dx, offset);
                    prop_assert!((sum - 1.0).abs() < 1e-4, "lattice sum {sum}");
                }

                #[test]
                fn non_negative_and_zero_beyond_support(h in 1e-3f64..10.0, q in 0.0f64..4.0,
                                                       a in proptest::array::uniform3(-3.0f64..3.0)) {
                    let k = kernel(h);
                    let r = unit_vector::<D>(&a) * (q * h);
                    let w = k.value_at(&r);
                    prop_assert!(w >= 0.0);
                    if q >= 2.0 {
                        prop_assert_eq!(w, 0.0);
                        prop_assert_eq!(k.gradient(&r), SVector::<Real, D>::zeros());
                    } else if q < 1.999 {
                        prop_assert!(w > 0.0);
                    }
                }

                #[test]
                fn radial_and_monotone(h in 1e-3f64..10.0, q1 in 0.0f64..2.2, dq in 0.0f64..1.0,
                                       a in proptest::array::uniform3(-3.0f64..3.0),
                                       b in proptest::array::uniform3(-3.0f64..3.0)) {
                    let k = kernel(h);
                    let (ua, ub) = (unit_vector::<D>(&a), unit_vector::<D>(&b));
                    let r = q1 * h;
                    // The same |r| in two directions: the same value and gradient magnitude.
                    // To round-off: the two vectors' lengths differ by a few ulps of r,
                    // which near the support's edge (W ~ (2 - q)^4) is a relative
                    // difference in W far above 1e-12, so the bound adds a few ulps of r
                    // times the largest slope, W(0) / h.
                    let (wa, wb) = (k.value_at(&(ua * r)), k.value_at(&(ub * r)));
                    let slope = 4.0 * k.value(0.0) / h;
                    let ulps = 8.0 * Real::EPSILON * r;
                    prop_assert!((wa - wb).abs() <= 1e-12 * wa.abs() + slope * ulps + 1e-300,
                        "W = {wa} and {wb}");
                    let (ga, gb) = (k.gradient(&(ua * r)).norm(), k.gradient(&(ub * r)).norm());
                    prop_assert!((ga - gb).abs() <= 1e-12 * ga + 4.0 * slope / h * ulps + 1e-300,
                        "|grad W| = {ga} and {gb}");
                    // The gradient points inwards (towards the other particle's side).
                    prop_assert!(k.gradient(&(ua * r)).dot(&ua) <= 0.0);
                    // W does not increase with distance.
                    prop_assert!(k.value(r + dq * h) <= k.value(r));
                }

                #[test]
                fn gradient_is_odd(h in 1e-3f64..10.0, q in 0.0f64..2.2,
                                   a in proptest::array::uniform3(-3.0f64..3.0)) {
                    let k = kernel(h);
                    let r = unit_vector::<D>(&a) * (q * h);
                    let (g, gm) = (k.gradient(&r), k.gradient(&(-r)));
                    prop_assert_eq!(g, -gm);
                }

                #[test]
                fn gradient_matches_finite_difference(h in 1e-2f64..10.0, q in 0.02f64..1.98,
                                                      a in proptest::array::uniform3(-3.0f64..3.0)) {
                    let k = kernel(h);
                    let r = unit_vector::<D>(&a) * (q * h);
                    let g = k.gradient(&r);
                    let eps = 1e-6 * h;
                    // The largest |grad W| is of order a_D / h = W(0) / h.
                    let scale = k.value(0.0) / h;
                    for axis in 0..D {
                        let mut e = SVector::<Real, D>::zeros();
                        e[axis] = eps;
                        let fd = (k.value_at(&(r + e)) - k.value_at(&(r - e))) / (2.0 * eps);
                        prop_assert!((fd - g[axis]).abs() < 1e-6 * scale,
                            "axis {axis}: finite difference {fd}, gradient {}", g[axis]);
                    }
                }
            }

            #[test]
            fn bad_smoothing_length_is_an_error() {
                for h in [0.0, -1.0, Real::NAN, Real::INFINITY] {
                    assert!($kernel::<D>::new(h).is_err(), "h = {h} accepted");
                }
            }
        }
    };
}

kernel_invariants!(wendland_2d, WendlandC2, 2);
kernel_invariants!(wendland_3d, WendlandC2, 3);
kernel_invariants!(cubic_2d, CubicSpline, 2);
kernel_invariants!(cubic_3d, CubicSpline, 3);

#[test]
fn normalisation_constants_are_the_published_ones() {
    let h: Real = 0.3;
    let cases = [
        (
            WendlandC2::<2>::new(h).unwrap().normalisation(),
            7.0 / (4.0 * PI * h * h),
        ),
        (
            WendlandC2::<3>::new(h).unwrap().normalisation(),
            21.0 / (16.0 * PI * h.powi(3)),
        ),
        (
            CubicSpline::<2>::new(h).unwrap().normalisation(),
            10.0 / (7.0 * PI * h * h),
        ),
        (
            CubicSpline::<3>::new(h).unwrap().normalisation(),
            1.0 / (PI * h.powi(3)),
        ),
    ];
    for (got, want) in cases {
        approx::assert_relative_eq!(got, want, max_relative = 1e-14);
    }
}
