//! The paddle laws against the reference values of issue 4 (g = 9.81, H = 0.1 m,
//! d = 0.5 m), which follow from the formulas in the laws' doc comments.

use proptest::prelude::*;
use sphwave_boundaries::Motion;
use sphwave_core::Real;
use sphwave_wavemakers::theory::{FirstOrder, Grimshaw1971, crest_time, law_elevation};
use sphwave_wavemakers::{Goring1978, KdV, Piston, Rayleigh, SolitaryLaw, WaveLaw};

fn check_table<L: SolitaryLaw>(law: L, stroke: Real, duration: Real, xs: [Real; 5]) {
    assert!(
        (law.stroke() - stroke).abs() < 1e-5,
        "stroke {}",
        law.stroke()
    );
    assert!(
        (law.duration() - duration).abs() < 1e-5,
        "duration {}",
        law.duration()
    );
    let tf = law.duration();
    for (k, want) in xs.iter().enumerate() {
        let tau = tf * k as Real / 4.0 - 0.5 * tf;
        let got = law.position(tau);
        assert!(
            (got - want).abs() < 1e-5,
            "x_s at t/T_f = {}: {got} vs {want}",
            k as Real / 4.0
        );
    }
}

#[test]
fn rayleigh_matches_the_table() {
    check_table(
        Rayleigh::new(0.1, 0.5, 9.81).unwrap(),
        0.56569,
        4.64401,
        [0.00027, 0.01420, 0.28284, 0.55149, 0.56541],
    );
}

#[test]
fn goring_matches_the_table() {
    check_table(
        Goring1978::new(0.1, 0.5, 9.81).unwrap(),
        0.51588,
        4.25701,
        [0.0, 0.01320, 0.25794, 0.50268, 0.51588],
    );
}

#[test]
fn kdv_matches_the_table() {
    check_table(
        KdV::new(0.1, 0.5, 9.81).unwrap(),
        0.51640,
        4.23938,
        [0.00017, 0.00929, 0.25820, 0.50711, 0.51622],
    );
}

fn laws(h: Real, d: Real) -> [WaveLaw; 3] {
    [
        WaveLaw::Rayleigh(Rayleigh::new(h, d, 9.81).unwrap()),
        WaveLaw::Goring1978(Goring1978::new(h, d, 9.81).unwrap()),
        WaveLaw::KdV(KdV::new(h, d, 9.81).unwrap()),
    ]
}

proptest! {
    /// Each law's speed is the derivative of its position, and the paddle only moves
    /// forwards.
    #[test]
    fn speed_is_the_derivative_of_position(ratio in 0.02f64..0.7, d in 0.1f64..2.0, frac in 0.0f64..1.0) {
        for law in laws(ratio * d, d) {
            let tau = (frac - 0.5) * law.duration();
            let e = 1e-6 * law.duration();
            let fd = (law.position(tau + e) - law.position(tau - e)) / (2.0 * e);
            let v = law.speed(tau);
            prop_assert!(v >= 0.0);
            prop_assert!((fd - v).abs() <= 1e-6 * law.stroke() / law.duration() + 1e-7 * v, "{law:?}: {fd} vs {v}");
        }
    }

    /// The piston starts where it stands, moves continuously through one stroke and
    /// stops.
    #[test]
    fn piston_is_continuous_and_still_outside_its_stroke(ratio in 0.02f64..0.7, start in 0.0f64..5.0) {
        for law in laws(ratio * 0.5, 0.5) {
            let p = Piston::new(law, start);
            let tf = law.duration();
            let x = |t: Real| Motion::<2>::displacement(&p, t).x;
            prop_assert_eq!(x(start - 1.0), 0.0);
            prop_assert_eq!(x(start), 0.0);
            prop_assert_eq!(Motion::<2>::velocity(&p, start - 0.1).x, 0.0);
            prop_assert_eq!(Motion::<2>::velocity(&p, start + tf + 0.1).x, 0.0);
            let travel = law.position(0.5 * tf) - law.position(-0.5 * tf);
            prop_assert!((x(start + tf + 3.0) - travel).abs() < 1e-12);
            // The truncated stroke loses less than 0.2 % of the full one.
            prop_assert!((travel / law.stroke() - 1.0).abs() < 2e-3);
            let mut prev = 0.0;
            for k in 1..=200 {
                let xt = x(start + tf * k as Real / 200.0);
                prop_assert!(xt >= prev - 1e-15);
                prop_assert!(xt - prev < 0.05 * law.stroke(), "jump at step {k}");
                prev = xt;
            }
        }
    }
}

#[test]
fn impossible_waves_are_refused() {
    assert!(
        Rayleigh::new(0.9, 1.0, 9.81).is_err(),
        "H/d = 0.9 exceeds the breaking limit"
    );
    assert!(Goring1978::new(-0.1, 1.0, 9.81).is_err());
    assert!(KdV::new(0.1, 0.0, 9.81).is_err());
    assert!(Rayleigh::with_duration_coefficient(0.1, 1.0, 9.81, 0.0).is_err());
}

#[test]
fn theory_profiles_agree_where_they_should() {
    // For a small wave the third-order profile reduces to the first-order one.
    let (h, d) = (0.01, 1.0);
    let first = FirstOrder::new(h, d, 9.81);
    let third = Grimshaw1971::new(h, d, 9.81);
    for k in -40..=40 {
        let xi = k as Real * 0.5;
        assert!(
            (first.elevation(xi) - third.elevation(xi)).abs() < 0.02 * h,
            "xi = {xi}"
        );
    }
    assert_eq!(first.elevation(0.0), h);
    assert!(
        (third.elevation(0.0) - h).abs() < 1e-12,
        "Grimshaw's crest is H: {}",
        third.elevation(0.0)
    );
    // Celerities: both exceed sqrt(g d) by about H / (2 d).
    let c_lin = (9.81 * d).sqrt();
    assert!((first.c / c_lin - 1.0 - 0.5 * h / d).abs() < 1e-4);
    assert!((third.c / c_lin - 1.0 - 0.5 * h / d).abs() < 1e-4);
    // A law's crest: at the mid-stroke paddle position at mid-stroke, H there.
    let law = Rayleigh::new(0.04, 0.143, 9.81).unwrap();
    let t = crest_time(&law, 0.0, 0.0, 2.0);
    assert!((law_elevation(&law, 0.0, 0.0, 2.0, t) - 0.04).abs() < 1e-12);
    assert!((crest_time(&law, 0.0, 0.0, 0.5 * law.stroke()) - 0.5 * law.duration()).abs() < 1e-12);
}
