//! The paper's box in still water, with no settling: the vertical load must be its
//! buoyancy, C_z = (0.4 m x 5 m) / 3 m^2 (issue 13); made to float, it must rest at
//! its draft (issue 17).

use sphwave::core::{ParticleKind, Real};
use sphwave_examples::floating_box::{BoxMotion, MotionResult};
use sphwave_examples::solitary_box::BoxCase;
use sphwave_scenarios::cases::BoundaryChoice;

/// The buoyancy coefficient: the submerged area 0.4 m x 5 m over A = 0.6 m x 5 m.
const BUOYANCY: Real = 0.4 * 5.0 / 3.0;

/// The main job's flume cut to 15 m around the box (paddle at 45 m, far wall at 60 m),
/// the paddle never started, 1.4 s from the hydrostatic start.
fn still_case(boundary: BoundaryChoice) -> BoxCase {
    BoxCase {
        boundary,
        paddle_x: 45.0,
        end_x: 60.0,
        settle: 1.0e3,
        t_end: 1.4,
        frame_interval: 0.0,
        ..BoxCase::default()
    }
}

/// C_z over the buoyancy, less one, averaged over each `window` from 0.2 s on.
fn window_errors(boundary: BoundaryChoice, window: Real) -> Vec<Real> {
    let case = still_case(boundary);
    let dir = tempfile::tempdir().unwrap();
    case.run_in(dir.path()).unwrap();
    let name = case.case().unwrap().name;
    let (cols, rows) =
        sphwave_outputs::series::read_csv_series(dir.path().join(format!("{name}_loads.csv")))
            .unwrap();
    let cz = cols.iter().position(|c| c == "box_Cz").unwrap();
    let mut means = Vec::new();
    let mut start = 0.2;
    while start + window <= case.t_end + 1e-9 {
        let values: Vec<Real> = rows
            .iter()
            .filter(|(t, _)| *t >= start - 1e-9 && *t < start + window - 1e-9)
            .filter_map(|(_, v)| v[cz])
            .collect();
        means.push(values.iter().sum::<Real>() / values.len() as Real / BUOYANCY - 1.0);
        start += window;
    }
    means
}

/// With mDBC the box carries its buoyancy within 1 % from the start, averaged over each
/// 0.2 s from 0.2 s on (issue 13's target), with no settling.
///
/// It needs the balanced start (`HydrostaticStart::Balanced`): from GenCase's (masses
/// rho0 dp^D under hydrostatic densities) the water column starts 1 % to 4 % of g out
/// of balance, falls, and rings in an acoustic mode trapped under the box, of period
/// 0.4 s (sound at c0 = 31 m/s crossing the box's 5 m and back, with end corrections),
/// which swings C_z by 3.6 % and puts 0.2 s windows up to 1.8 % off (measured
/// 2026-12-16; this test then fails). From the balanced start the swing is 1.2 % and
/// the worst window 0.4 % (docs/validation.md, "A start in balance"). With the
/// diffusion switched off next to mDBC walls the same mode grows, to 100 % of the
/// buoyancy by 3 s, and this test fails too.
#[test]
fn the_still_box_feels_its_buoyancy_from_the_start() {
    let windows = window_errors(BoundaryChoice::Mdbc, 0.2);
    eprintln!("mdbc: C_z over 0.2 s windows / buoyancy - 1: {windows:+.4?}");
    assert_eq!(windows.len(), 6);
    for e in &windows {
        assert!(
            e.abs() < 0.01,
            "C_z off its buoyancy by {:.2} %: {windows:?}",
            100.0 * e
        );
    }
}

/// The paper's box made to float (issue 17's example case, at 666.7 kg/m^3).
/// Its density puts it where the fixed box stands (0.4 m of 0.6 m under water): the
/// case has the mass and inertia of the 5 m x 0.6 m box at 666.7 kg/m^3, and with the
/// paddle held still it stays at its draft (its centre within dp/20 over 0.5 s) and
/// level, free or held to heave.
#[test]
fn the_floating_box_rests_at_the_fixed_boxs_draft() {
    for motion in [BoxMotion::Free, BoxMotion::Heave] {
        let case = motion.case(&BoxCase {
            dp: 0.1,
            settle: 1.0e3,
            t_end: 0.5,
            frame_interval: 0.0,
            ..BoxCase::default()
        });
        approx::assert_relative_eq!(case.floating_density(), 2000.0 / 3.0, max_relative = 1e-12);
        let built = case.case().unwrap();
        let floating = built
            .particles
            .kind
            .iter()
            .filter(|&&k| k == ParticleKind::FloatingBoundary);
        assert_eq!(floating.count(), 50 * 6);
        let body = &built.floating[0].body;
        approx::assert_relative_eq!(body.mass, 2000.0, max_relative = 1e-12);
        approx::assert_relative_eq!(
            body.inertia[(1, 1)],
            2000.0 * (25.0 + 0.36) / 12.0,
            max_relative = 1e-12
        );
        let dir = tempfile::tempdir().unwrap();
        let result = case.run_in(dir.path()).unwrap();
        let r = MotionResult::new(motion, case.dp, result.summary);
        eprintln!(
            "{motion:?}: heave {:+.5} / {:+.5} m, pitch {:+.4} / {:+.4} deg",
            r.heave.0, r.heave.1, r.pitch.0, r.pitch.1
        );
        assert!(
            r.heave.0 < 0.005 && r.heave.1 > -0.005,
            "heave {:?}",
            r.heave
        );
        assert!(r.pitch.0 < 0.05 && r.pitch.1 > -0.05, "pitch {:?}", r.pitch);
    }
}
