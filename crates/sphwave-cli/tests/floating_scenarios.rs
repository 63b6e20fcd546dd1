//! Floating bodies in scenario files (issue 17): the fields, the motion CSV, and a
//! resumed run that writes the same bytes.

use sphwave::core::ParticleKind;
use sphwave_scenarios::runs::{NoHook, Quiet, RunOptions};
use sphwave_scenarios::{Case, RunSummary, Scenario};
use std::path::Path;

/// A box of half the water's density, 0.3 m x 0.1 m, released 1 cm above its
/// equilibrium draft of 0.05 m in a tank 0.62 m wide, with a load probe on it.
const FLOATING: &str = include_str!("floating_small.toml");

fn case(text: &str) -> Case {
    Scenario::parse(text, "float.toml")
        .unwrap()
        .build("float.toml", text)
        .unwrap()
}

/// Runs `case` quietly into `dir` with `options`.
fn run_in(case: &Case, dir: &Path, options: &RunOptions) -> RunSummary {
    sphwave_scenarios::run(case, dir, options, &mut Quiet, &mut NoHook).unwrap()
}

/// Runs `case` into a new temporary folder (kept while the caller holds it).
fn run(case: &Case) -> (tempfile::TempDir, RunSummary) {
    let dir = tempfile::tempdir().unwrap();
    let summary = run_in(case, dir.path(), &RunOptions::default());
    (dir, summary)
}

/// The scenario makes the box's particles floating, its mass rho_b B H = 15 kg/m and
/// its centre the box's middle; the run writes its motion, in which the box, released
/// above its equilibrium, first sinks and stays level and centred.
#[test]
fn a_floating_box_from_a_scenario_sinks_towards_its_draft_and_writes_its_motion() {
    let case = case(FLOATING);
    let floating = case
        .particles
        .kind
        .iter()
        .filter(|&&k| k == ParticleKind::FloatingBoundary);
    assert_eq!(floating.count(), 15 * 5);
    let body = &case.floating[0].body;
    approx::assert_relative_eq!(body.mass, 500.0 * 0.3 * 0.1, max_relative = 1e-12);
    approx::assert_relative_eq!(body.centre.x, 0.31, epsilon = 1e-12);
    approx::assert_relative_eq!(body.centre.z, 0.21, epsilon = 1e-12);
    let (dir, summary) = run(&case);
    assert!(summary.complete && summary.excluded == 0);
    let z = summary.motion("pontoon", "z", 2).unwrap();
    let lowest = z.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
    assert!(
        lowest < 0.21 - 0.005,
        "the box did not sink: lowest centre {lowest}"
    );
    for column in ["x", "pitch"] {
        let drift = summary
            .motion("pontoon", column, 2)
            .unwrap()
            .iter()
            .map(|s| s.1 - if column == "x" { 0.31 } else { 0.0 })
            .fold(0.0, |a: f64, b| a.max(b.abs()));
        assert!(drift < 1e-6, "{column} moved by {drift}");
    }
    let (columns, rows) =
        sphwave_outputs::series::read_csv_series(dir.path().join("float_pontoon_motion.csv"))
            .unwrap();
    assert_eq!(
        columns,
        ["x", "z", "pitch", "u", "w", "omega_y", "Fx", "Fz", "My"]
    );
    assert_eq!(rows.len(), z.len());
    // The frames carry the body's rotation on its particles, and mark them floating.
    let (_, file) = summary.frames.last().unwrap();
    let frame =
        sphwave_outputs::frame_readers::VtuFrame::read(&dir.path().join("frames").join(file))
            .unwrap();
    let kinds = frame.kinds().unwrap();
    assert_eq!(
        kinds
            .iter()
            .filter(|&&k| k == ParticleKind::FloatingBoundary)
            .count(),
        75
    );
    assert_eq!(frame.scalar("body_rotation").unwrap().len(), kinds.len());
    // Its load probe reads the fluid's force on it, which the motion series holds too.
    let cz = summary.load("pontoon_Fz").unwrap();
    let fz = summary.motion("pontoon", "Fz", 2).unwrap();
    let last = |s: &[(f64, f64)]| *s.last().unwrap();
    assert_eq!(last(&cz).0, last(&fz).0);
    approx::assert_relative_eq!(last(&cz).1, last(&fz).1, max_relative = 1e-12);
}

/// Half the steps, a stop, a resume: the motion series and every other file are the
/// straight run's, byte for byte.
#[test]
fn a_resumed_floating_run_writes_the_same_bytes() {
    let case = case(&FLOATING.replace("t_end = 0.3", "t_end = 0.1"));
    let (straight, s) = run(&case);
    let chunked = tempfile::tempdir().unwrap();
    let first = run_in(
        &case,
        chunked.path(),
        &RunOptions {
            stop_after_steps: Some(s.steps / 2),
            ..RunOptions::default()
        },
    );
    assert!(!first.complete);
    let second = run_in(
        &case,
        chunked.path(),
        &RunOptions {
            resume: true,
            ..RunOptions::default()
        },
    );
    assert!(second.complete);
    let (a, b) = (
        sphwave_scenarios::runs::output_files(straight.path()).unwrap(),
        sphwave_scenarios::runs::output_files(chunked.path()).unwrap(),
    );
    assert!(a.contains_key("float_pontoon_motion.csv"));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        assert!(bytes == &b[name], "{name} differs");
    }
}

/// Heave only: the box sinks but never drifts or turns, even with a heel-making
/// centre of mass off its middle.
#[test]
fn constraints_hold_a_floating_box_to_heave() {
    let text = FLOATING.replace(
        "density = 500.0",
        "density = 500.0\ncentre = [0.35, 0.21]\ninertia = 0.2\nconstraints = [\"surge\", \"pitch\"]",
    );
    let case = case(&text);
    let body = &case.floating[0].body;
    assert_eq!(body.constraints.fixed_translation, [true, true, false]);
    assert_eq!(body.constraints.fixed_rotation, [true, true, true]);
    approx::assert_relative_eq!(body.inertia[(1, 1)], 0.2);
    let (_dir, summary) = run(&case);
    let moved = |column: &str, from: f64| {
        summary
            .motion("pontoon", column, 2)
            .unwrap()
            .iter()
            .map(|s| (s.1 - from).abs())
            .fold(0.0, f64::max)
    };
    assert_eq!(moved("x", 0.35), 0.0);
    assert_eq!(moved("pitch", 0.0), 0.0);
    assert!(moved("z", 0.21) > 0.005);
}

/// `examples/floating_pontoon.toml` (the scenario example of a floating body) builds a
/// pontoon of 15 kg/m floating at its draft, and its first steps run.
#[test]
fn the_pontoon_example_builds_and_runs() {
    let text = include_str!("../../../examples/floating_pontoon.toml");
    let mut case = Scenario::parse(text, "floating_pontoon.toml")
        .unwrap()
        .build("floating_pontoon.toml", text)
        .unwrap();
    let body = &case.floating[0];
    assert_eq!(body.name, "pontoon");
    approx::assert_relative_eq!(body.body.mass, 500.0 * 0.3 * 0.1, max_relative = 1e-12);
    case.output.t_end = 0.02;
    let (dir, summary) = run(&case);
    assert!(summary.complete && summary.excluded == 0);
    assert!(dir.path().join("pontoon_pontoon_motion.csv").exists());
}
