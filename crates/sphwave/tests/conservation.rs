//! Conservation laws of the discrete equations.

use crate::common;

use sphwave::{SimulationBuilder, parameters::Parameters, parameters::SoundSpeed};
use sphwave_core::{BodyId, ParticleKind, Particles, Real, Vector2};
use sphwave_fluid::{Formulation, MolteniColagrossi2009};

/// A free blob of water with no walls and no gravity, with a swirling velocity field and
/// a density bump, so that every pair term is active.
fn blob() -> (Particles<2>, Parameters) {
    let dp = 0.01;
    let mut p = Particles::<2>::new();
    let n = 20;
    for k in 0..n * n {
        let (i, j) = ((k % n) as Real, (k / n) as Real);
        let x = Vector2::new((i + 0.5) * dp, (j + 0.5) * dp);
        let c = x - Vector2::new(0.1, 0.1);
        let v = Vector2::new(-c.y, c.x) * 5.0 + Vector2::new(0.3, -0.2);
        let rho = 1000.0 + 3.0 * (-(c.norm_squared()) / 0.002).exp();
        p.push(
            x,
            v,
            rho,
            1000.0 * dp * dp * (1.0 + 0.1 * (k % 7) as Real),
            ParticleKind::Fluid,
            BodyId(0),
        );
    }
    let mut parameters = Parameters::new(dp);
    parameters.gravity = 0.0;
    parameters.sound_speed = SoundSpeed::Given(20.0);
    (p, parameters)
}

fn momentum(p: &Particles<2>) -> (Vector2, Real) {
    let mut total = Vector2::zeros();
    let mut scale = 0.0;
    for i in 0..p.len() {
        total += p.velocity[i] * p.mass[i];
        scale += p.mass[i] * p.velocity[i].norm();
    }
    (total, scale)
}

#[test]
fn pair_forces_conserve_momentum_and_masses_never_change() {
    conserves_momentum_and_masses(Formulation::default());
}

/// Zhang, Hu & Adams's P* is symmetric in the pair, so its pressure term is as
/// antisymmetric as the others.
#[test]
fn riemann_pair_forces_conserve_momentum() {
    conserves_momentum_and_masses(Formulation::riemann());
}

fn conserves_momentum_and_masses(formulation: Formulation) {
    let (particles, mut parameters) = blob();
    parameters.formulation = formulation;
    let (p0, scale) = momentum(&particles);
    let mut masses0: Vec<(u32, u64)> = particles
        .id
        .iter()
        .zip(&particles.mass)
        .map(|(&i, m)| (i, m.to_bits()))
        .collect();
    masses0.sort_unstable();
    let mut sim = SimulationBuilder::new(
        particles,
        parameters,
        Vector2::new(-1.0, -1.0),
        Vector2::new(1.2, 1.2),
    )
    .diffusion::<MolteniColagrossi2009>()
    .build()
    .unwrap();
    for _ in 0..200 {
        sim.step().unwrap();
    }
    let p = &sim.state().particles;
    let (p1, _) = momentum(p);
    let drift = (p1 - p0).norm();
    // The pairwise forces cancel exactly up to rounding: the drift is a few ulps of the
    // momentum scale per step, not the O(1) error of a non-antisymmetric force.
    assert!(
        drift < 1e-12 * scale,
        "momentum drift {drift:e} (scale {scale:e})"
    );
    // The particles did move: the test is not vacuous.
    assert!(sim.state().acceleration.iter().any(|a| a.norm() > 1.0));
    let mut masses1: Vec<(u32, u64)> =
        p.id.iter()
            .zip(&p.mass)
            .map(|(&i, m)| (i, m.to_bits()))
            .collect();
    masses1.sort_unstable();
    assert_eq!(masses0, masses1, "particle masses changed");
}

#[test]
fn dam_break_keeps_every_particle_and_its_mass() {
    let (particles, parameters, lo, hi) = common::dam_break(0.02, 0.2, 0.4, 0.8);
    let mass0: Real = {
        let mut m: Vec<(u32, Real)> = particles
            .id
            .iter()
            .copied()
            .zip(particles.mass.iter().copied())
            .collect();
        m.sort_by_key(|e| e.0);
        m.iter().map(|e| e.1).sum()
    };
    let n0 = particles.len();
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    sim.run_to(0.3).unwrap();
    let p = &sim.state().particles;
    assert_eq!(p.len() + sim.excluded().len(), n0);
    let mut m: Vec<(u32, Real)> = p.id.iter().copied().zip(p.mass.iter().copied()).collect();
    m.extend(
        sim.excluded()
            .id
            .iter()
            .copied()
            .zip(sim.excluded().mass.iter().copied()),
    );
    m.sort_by_key(|e| e.0);
    let mass1: Real = m.iter().map(|e| e.1).sum();
    assert_eq!(mass0.to_bits(), mass1.to_bits(), "total mass changed");
    // The front has run out along the bottom: the flow is real.
    let front = (0..p.len())
        .filter(|&i| p.kind[i] == ParticleKind::Fluid)
        .map(|i| p.position[i].x)
        .fold(0.0, Real::max);
    assert!(front > 0.4, "dam-break front at {front} m after 0.3 s");
}
