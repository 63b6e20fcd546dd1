//! Issue 17's example case: the paper's box floating at the fixed box's draft.

use sphwave::core::ParticleKind;
use sphwave_examples::floating_box::{BoxMotion, MotionResult};
use sphwave_examples::solitary_box::BoxCase;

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
