//! Property tests of the equations of state.

use proptest::prelude::*;
use sphwave_fluid::{EquationOfState, LinearEos, Tait};

type Real = f64;

fn check_invariants<E: EquationOfState>(
    eos: E,
    rho: Real,
    drho: Real,
) -> Result<(), TestCaseError> {
    let rho0 = eos.reference_density();
    prop_assert_eq!(eos.pressure(rho0), 0.0);
    // Strictly increasing.
    prop_assert!(eos.pressure(rho + drho) > eos.pressure(rho));
    // Round trip.
    let back = eos.density(eos.pressure(rho)).unwrap();
    prop_assert!((back - rho).abs() <= 1e-9 * rho, "rho {rho} -> {back}");
    // c^2 = dP/drho by a central difference.
    let eps = 1e-5 * rho;
    let dp = (eos.pressure(rho + eps) - eos.pressure(rho - eps)) / (2.0 * eps);
    let c2 = eos.sound_speed(rho).powi(2);
    prop_assert!((dp - c2).abs() <= 1e-6 * c2, "dP/drho {dp} vs c^2 {c2}");
    // c = c0 at rest density.
    prop_assert!(
        (eos.sound_speed(rho0) - eos.reference_sound_speed()).abs()
            <= 1e-12 * eos.reference_sound_speed()
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn tait_invariants(c0 in 1.0f64..200.0, rho_rel in 0.7f64..1.3, drho in 1e-3f64..10.0, gamma in prop::sample::select(vec![7.0, 1.0, 1.4, 3.0])) {
        let eos = Tait::with_gamma(1000.0, c0, gamma).unwrap();
        check_invariants(eos, 1000.0 * rho_rel, drho)?;
        // B = c0^2 rho0 / gamma (paper eq. 9).
        prop_assert!((eos.b() - c0 * c0 * 1000.0 / gamma).abs() <= 1e-12 * eos.b());
    }

    #[test]
    fn linear_invariants(c0 in 1.0f64..200.0, rho_rel in 0.7f64..1.3, drho in 1e-3f64..10.0) {
        check_invariants(LinearEos::new(1000.0, c0).unwrap(), 1000.0 * rho_rel, drho)?;
    }

    #[test]
    fn hydrostatic_density_gives_hydrostatic_pressure(depth in 0.01f64..10.0, zrel in 0.0f64..1.0, coefsound in 10.0f64..40.0) {
        let g = 9.81;
        let c0 = coefsound * (g * depth).sqrt();
        let z = zrel * depth;
        let tait = Tait::new(1000.0, c0).unwrap();
        let linear = LinearEos::new(1000.0, c0).unwrap();
        let want = 1000.0 * g * (depth - z);
        for p in [
            tait.pressure(tait.hydrostatic_density(g, depth, z).unwrap()),
            linear.pressure(linear.hydrostatic_density(g, depth, z).unwrap()),
        ] {
            prop_assert!((p - want).abs() <= 1e-9 * (1000.0 * g * depth), "P = {p}, rho0 g (d - z) = {want}");
        }
        // The closed form of the digest: rho0 (1 + rho0 g (d - z) / B)^(1/gamma).
        let closed = 1000.0 * (1.0 + 1000.0 * g * (depth - z) / tait.b()).powf(1.0 / 7.0);
        prop_assert!((tait.hydrostatic_density(g, depth, z).unwrap() - closed).abs() < 1e-9);
    }
}

#[test]
fn impossible_pressures_and_parameters_are_errors() {
    let tait = Tait::new(1000.0, 20.0).unwrap();
    assert!(tait.density(-2.0 * tait.b()).is_err());
    assert!(tait.density(Real::NAN).is_err());
    assert!(
        LinearEos::new(1000.0, 20.0)
            .unwrap()
            .density(-1e12)
            .is_err()
    );
    assert!(Tait::new(-1.0, 20.0).is_err());
    assert!(Tait::new(1000.0, 0.0).is_err());
    assert!(Tait::with_gamma(1000.0, 20.0, 0.5).is_err());
    assert!(LinearEos::new(1000.0, Real::INFINITY).is_err());
}
