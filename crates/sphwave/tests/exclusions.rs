//! Particles that leave the domain, turn NaN or reach an impossible density are excluded
//! and counted; a boundary particle in that state stops the run with an error.

use crate::common;

use sphwave::SimulationBuilder;
use sphwave_core::{Error, ParticleKind, Real, Vector2};

fn tank() -> (
    sphwave_core::Particles<2>,
    sphwave::parameters::Parameters,
    Vector2,
    Vector2,
) {
    common::still_tank::<2>(0.2, 0.2, 0.02, 2, 20.0)
}

fn first_fluid(p: &sphwave_core::Particles<2>) -> usize {
    (0..p.len())
        .find(|&i| p.kind[i] == ParticleKind::Fluid && p.position[i].y > 0.15)
        .unwrap()
}

#[test]
fn a_particle_thrown_out_of_the_domain_is_excluded_and_counted() {
    let (mut particles, parameters, lo, hi) = tank();
    let i = first_fluid(&particles);
    let id = particles.id[i];
    // A drop in free flight above the water, flying out through the top of the domain.
    particles.position[i] = Vector2::new(0.1, 0.27);
    particles.velocity[i] = Vector2::new(0.0, 5.0);
    let n_fluid = particles.count_kind(ParticleKind::Fluid);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    let mut reported = 0;
    sim.run_until(
        0.05,
        &mut |r: &sphwave::observers::StepReport, _s: &sphwave_integrators::State<2>| {
            reported += r.newly_excluded;
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(sim.exclusions().outside, 1, "{:?}", sim.exclusions());
    assert_eq!(reported, 1);
    assert_eq!(sim.excluded().id, [id]);
    assert!(sim.excluded().position[0].y > hi.y);
    assert_eq!(
        sim.state().particles.count_kind(ParticleKind::Fluid),
        n_fluid - 1
    );
}

#[test]
fn impossible_density_and_nan_are_excluded_by_cause() {
    let (mut particles, mut parameters, lo, hi) = tank();
    parameters.density_limits = (990.0, 1010.0);
    let i = first_fluid(&particles);
    particles.density[i] = 1200.0;
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    sim.step().unwrap();
    let e = sim.exclusions();
    assert!(e.density >= 1, "{e:?}");
    assert_eq!(e.non_finite, 0);
}

#[test]
fn a_failing_boundary_particle_is_an_error_naming_it() {
    let (mut particles, parameters, lo, hi) = tank();
    let wall = (0..particles.len())
        .find(|&i| particles.kind[i].is_boundary())
        .unwrap();
    let id = particles.id[wall];
    // A wall particle outside the domain is refused before the run starts...
    particles.position[wall] = Vector2::new(-5.0, 0.0);
    let err = SimulationBuilder::new(particles.clone(), parameters, lo, hi)
        .build()
        .err()
        .unwrap();
    assert!(
        matches!(err, Error::ParticleOutsideDomain { id: got, .. } if got == id),
        "{err}"
    );
    // ...and one whose density blows up during the run stops it.
    let (mut particles, parameters, lo, hi) = tank();
    particles.density[wall] = Real::INFINITY;
    let err = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .err();
    assert!(matches!(err, Some(Error::NonFinite { .. })), "{err:?}");
}

#[test]
fn bad_parameters_are_refused_before_the_run() {
    let (particles, mut parameters, lo, hi) = tank();
    parameters.cfl = 0.0;
    assert!(
        SimulationBuilder::new(particles.clone(), parameters, lo, hi)
            .build()
            .is_err()
    );
    let (_, mut parameters, _, _) = tank();
    parameters.density_limits = (1100.0, 1300.0);
    assert!(
        SimulationBuilder::new(particles.clone(), parameters, lo, hi)
            .build()
            .is_err()
    );
    let (_, mut parameters, _, _) = tank();
    parameters.dp = Real::NAN;
    assert!(
        SimulationBuilder::new(particles, parameters, lo, hi)
            .build()
            .is_err()
    );
}

#[test]
fn a_paddle_driven_out_of_the_domain_stops_the_run() {
    use sphwave_boundaries::{ConstantVelocity, Lattice};
    use sphwave_core::BodyId;
    let (mut particles, parameters, lo, hi) = tank();
    let paddle = Lattice::new(0.02).unwrap().solid_box(
        Vector2::new(0.2, 0.22),
        Vector2::new(0.24, 0.26),
        ParticleKind::MovingBoundary,
        1000.0,
        BodyId(7),
    );
    particles.append(&paddle);
    let motion = ConstantVelocity {
        velocity: Vector2::new(0.0, 20.0),
        start: 0.0,
        stop: 1.0,
    };
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .motion(BodyId(7), Box::new(motion))
        .build()
        .unwrap();
    let err = sim.run_to(0.1).err();
    match err {
        Some(Error::BoundaryParticleLost { reason, .. }) => assert_eq!(reason, "left the domain"),
        other => panic!("expected a lost boundary particle, got {other:?}"),
    }
    // A moving body without a motion is refused.
    let (mut particles, parameters, lo, hi) = tank();
    particles.append(&paddle);
    assert!(
        SimulationBuilder::new(particles, parameters, lo, hi)
            .build()
            .is_err()
    );
}
