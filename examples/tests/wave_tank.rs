//! The `wave-tank` example at a coarse resolution: its scenario builds for each kind of
//! sea and paddle, and a short regular run reads the wave height one wavelength out near
//! the target and a reflection coefficient below 10 % from its damping zone.

use sphwave_examples::wave_tank::{TankModel, WaveTankCase, WaveTankResult};
use sphwave_scenarios::runs::{NoHook, Quiet, RunOptions};

#[test]
fn every_kind_of_tank_builds() {
    let kinds = [(false, false), (true, false), (false, true), (true, true)];
    let models = [TankModel::SolverDefaults, TankModel::LowDissipation];
    for ((irregular, flap), model) in kinds.into_iter().flat_map(|k| models.map(|m| (k, m))) {
        let case = WaveTankCase {
            irregular,
            flap,
            layers_in_depth: 8,
            model,
            ..WaveTankCase::default()
        };
        let built = case.case().unwrap();
        let mdbc = built.physics.boundary == sphwave_scenarios::cases::BoundaryChoice::Mdbc;
        assert_eq!(mdbc, model == TankModel::LowDissipation, "{model:?}");
        assert_eq!(built.wave_paddles.len(), 1);
        assert_eq!(built.damping.len(), 1);
        assert_eq!(built.gauges.len(), 3 + 4, "{:?}", case.gauges());
    }
}

#[test]
fn a_coarse_regular_tank_reads_its_wave_and_absorbs_it() {
    let case = WaveTankCase {
        height: 0.04,
        layers_in_depth: 8,
        wavelengths: 2,
        t_end: Some(12.0),
        ..WaveTankCase::default()
    };
    let dir = tempfile::tempdir().unwrap();
    let summary = sphwave_scenarios::run_owned(
        case.case().unwrap(),
        dir.path(),
        &RunOptions::default(),
        &mut Quiet,
        &mut NoHook,
    )
    .unwrap();
    let result = WaveTankResult::new(case, summary, vec![(0.0, 0.0), (1.0, 0.0)]).unwrap();
    result.write(dir.path()).unwrap();
    let at_one = &result.gauges[0];
    println!("{:?}, reflection {:.3}", result.gauges, result.reflection);
    // d/dp = 8, H/dp = 0.8, the low-dissipation model (the default): 101 % of H one
    // wavelength out (the solver's defaults: 82 %).
    assert!((at_one.mean_height - 1.0).abs() < 0.1, "{at_one:?}");
    assert!((at_one.peak_period / 1.4 - 1.0).abs() < 0.05, "{at_one:?}");
    assert!(result.reflection < 0.1, "{}", result.reflection);
    assert!(dir.path().join("wave_tank_heights.png").exists());
}
