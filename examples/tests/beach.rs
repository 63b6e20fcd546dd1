//! The beach example (issue 15): its scenario file is the one checked in, and a coarse
//! run keeps its mass, makes the wave it asks for, and its run-up probe finds the
//! shoreline that the particles show.

use sphwave::boundaries::Bed;
use sphwave::core::{ParticleKind, Real, Vector2};
use sphwave_examples::solitary_beach::{BeachCase, BeachResult, synolakis_run_up};
use sphwave_scenarios::runs::{Frame, Quiet, RunOptions};

#[test]
fn the_checked_in_scenario_is_the_default_case() {
    let file = include_str!("../solitary_beach.toml");
    assert_eq!(
        file,
        BeachCase::default().scenario_text().unwrap(),
        "examples/solitary_beach.toml is stale: rewrite it with \
         `cargo run --release --bin solitary-beach -- --scenario-only --out out/beach` \
         and copy out/beach/*.toml over it"
    );
    // Synolakis's law for the default: R/d = 2.831 sqrt(3) 0.15^(5/4).
    assert!((synolakis_run_up(0.15, 3.0) - 0.4577).abs() < 1e-4);
}

/// d/dp = 10, the toe 2.5 m from the paddle: a minute's run on 2 cores.
#[test]
fn the_run_up_probe_finds_the_shoreline_the_particles_show() {
    let mut case = BeachCase {
        layers_in_depth: 10,
        toe: Some(2.5),
        frame_interval: 0.05,
        ..BeachCase::default()
    };
    // To just past the largest run-up (at 3.94 s, 0.2 s after the estimated arrival).
    case.t_end = Some(case.arrival_time().unwrap() + 0.6);
    let built = case.case().unwrap();
    let (dp, d) = (case.dp(), case.depth);
    let toe = case.toe_x().unwrap();
    let top = case.top();
    let bed = Bed::new(vec![
        Vector2::new(0.0, 0.0),
        Vector2::new(toe, 0.0),
        Vector2::new(toe + top * case.cot_slope, top),
    ])
    .unwrap();
    // The shoreline in each frame from the particles themselves: the highest point of
    // the beach's face with a fluid particle within 2 dp of it that has two fluid
    // neighbours within 1.5 dp (a film, not a lone droplet).
    let mut shorelines: Vec<(Real, Real)> = Vec::new();
    let mut hook = |f: &Frame<'_>| -> sphwave_outputs::Result<()> {
        let p = f.particles;
        let fluid: Vec<Vector2> = (0..p.len())
            .filter(|&i| p.kind[i] == ParticleKind::Fluid && p.position[i].x > toe)
            .map(|i| p.position[i])
            .collect();
        let z = fluid
            .iter()
            .filter(|x| bed.distance(x) < 2.0 * dp)
            .filter(|x| fluid.iter().filter(|y| (*y - *x).norm() < 1.5 * dp).count() >= 3)
            .map(|x| (x - bed.normal_at(x) * bed.distance(x)).y)
            .fold(Real::NEG_INFINITY, Real::max);
        shorelines.push((f.time, z));
        Ok(())
    };
    let dir = tempfile::tempdir().unwrap();
    let summary = sphwave_scenarios::run(
        &built,
        dir.path(),
        &RunOptions::default(),
        &mut Quiet,
        &mut hook,
    )
    .unwrap();
    assert!(summary.complete);
    assert_eq!(summary.excluded, 0, "fluid lost");
    let result = BeachResult::new(case, summary);
    // The wave the paddle was asked for, half way to the toe: within 10 % of H.
    let crest = result.offshore_crest.unwrap();
    assert!(
        (crest / case.height() - 1.0).abs() < 0.1,
        "offshore crest {crest:.4} m for H = {:.4} m",
        case.height()
    );
    // The probe's largest run-up against the particles' shoreline over the frames: the
    // probe samples ten times as often, so it may see a little more, never much less.
    let (t_max, r_max) = result.max_run_up.unwrap();
    let from_frames = shorelines
        .iter()
        .map(|s| s.1 - d)
        .fold(Real::NEG_INFINITY, Real::max);
    eprintln!(
        "run-up: probe {r_max:.4} m at {t_max:.2} s, particles {from_frames:.4} m, Synolakis {:.4} m",
        result.synolakis
    );
    assert!(
        r_max > from_frames - 0.5 * dp && r_max < from_frames + dp,
        "probe {r_max:.4} m, particles {from_frames:.4} m"
    );
    // The water runs up: above the still level by more than a dp's height on the
    // slope, and at most to Synolakis's non-breaking law with a margin.
    assert!(
        r_max > dp / case.cot_slope && r_max < 1.2 * result.synolakis,
        "{r_max}"
    );
    // The bed pressure at the toe starts hydrostatic, within 2 %.
    let p0 = result.summary.pressure("toe_bed").unwrap()[0].1;
    assert!(
        (p0 / (1000.0 * 9.81 * d) - 1.0).abs() < 0.02,
        "p at the toe {p0} Pa"
    );
}
