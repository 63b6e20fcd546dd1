//! The density diffusion term next to walls.
//!
//! Molteni & Colagrossi's term (paper eq. 5) is a Laplacian of the density only over a
//! full kernel: for a linear density field it vanishes. With dynamic boundary particles
//! it sums over fluid neighbours only, so next to a wall its kernel is cut and its
//! first-order part, about delta c0 |grad rho|, no longer cancels: a spurious source
//! that bleeds away the pressure pulse a moving piston makes (docs/validation.md,
//! "Formulation"). `DiffusionScope::AwayFromWalls` switches the term off at fluid
//! particles with a boundary particle within reach, as DualSPHysics does; the default,
//! `DiffusionScope::FluidPairs`, keeps it, source and all, because switched off it
//! leaves the density noise next to DBC walls undamped (the still box at d0/dp = 40,
//! docs/solitary-box.md). This test pins both behaviours.

use sphwave::{SimulationBuilder, parameters::Parameters, parameters::SoundSpeed};
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{BodyId, ParticleKind, Real, Vector2};
use sphwave_fluid::{DiffusionScope, Formulation, LinearEos, MolteniColagrossi2009};

const DP: Real = 0.01;
const C0: Real = 20.0;
const RHO0: Real = 1000.0;
/// The density gradient along x, (1 / rho0) d rho / dx (1/m).
const GRADIENT: Real = 0.01;

/// The density rates of a closed box filled with still water whose density grows
/// linearly along x, with no gravity, so that only the diffusion term is non-zero.
/// Returns (distance of each fluid particle from the nearest wall particle, its rate).
fn diffusion_rates(formulation: Formulation) -> Vec<(Real, Real)> {
    let lattice = Lattice::new(DP).unwrap();
    let (width, height) = (0.4, 0.2);
    let eos = LinearEos::new(RHO0, C0).unwrap();
    let mut particles = lattice
        .fluid_block(
            Vector2::zeros(),
            Vector2::new(width, height),
            height,
            0.0,
            &eos,
            BodyId(0),
        )
        .unwrap();
    for i in 0..particles.len() {
        particles.density[i] = RHO0 * (1.0 + GRADIENT * particles.position[i].x);
    }
    let closed = TankFaces {
        lower: [true; 3],
        upper: [true; 3],
    };
    particles.append(&lattice.tank_walls(
        Vector2::zeros(),
        Vector2::new(width, height),
        2,
        closed,
        RHO0,
        BodyId(1),
    ));
    let mut parameters = Parameters::new(DP);
    parameters.gravity = 0.0;
    parameters.sound_speed = SoundSpeed::Given(C0);
    parameters.formulation = formulation;
    let mut sim = SimulationBuilder::new(
        particles,
        parameters,
        Vector2::new(-0.1, -0.1),
        Vector2::new(width + 0.1, height + 0.1),
    )
    .eos::<LinearEos>()
    .diffusion::<MolteniColagrossi2009>()
    .build()
    .unwrap();
    sim.first_time_step().unwrap();
    let p = &sim.state().particles;
    let walls: Vec<Vector2> = (0..p.len())
        .filter(|&i| p.kind[i] != ParticleKind::Fluid)
        .map(|i| p.position[i])
        .collect();
    (0..p.len())
        .filter(|&i| p.kind[i] == ParticleKind::Fluid)
        .map(|i| {
            let distance = walls
                .iter()
                .map(|w| (w - p.position[i]).norm())
                .fold(Real::INFINITY, Real::min);
            (distance, sim.state().density_rate[i])
        })
        .collect()
}

#[test]
fn the_diffusion_of_a_linear_density_field_vanishes_also_next_to_walls() {
    // The first-order defect's scale: delta c0 rho0 |grad rho / rho0| (kg/m^3/s).
    let scale = 0.1 * C0 * RHO0 * GRADIENT;
    let support = 2.0 * 2.0_f64.sqrt() * DP;
    let largest = |rates: &[(Real, Real)], near: bool| -> Real {
        rates
            .iter()
            .filter(|(d, _)| (*d < support) == near)
            .map(|(_, r)| r.abs())
            .fold(0.0, Real::max)
    };

    // Away from walls: no spurious source anywhere. Inside, the lattice's symmetry
    // cancels the first-order part; what remains is second order (V_j varies with rho_j).
    let away = Formulation {
        diffusion_scope: DiffusionScope::AwayFromWalls,
        ..Formulation::default()
    };
    let ours = diffusion_rates(away);
    let inside = largest(&ours, false);
    let near = largest(&ours, true);
    assert!(inside < 1e-3 * scale, "inside: {inside} against {scale}");
    assert_eq!(near, 0.0, "next to a wall: {near}");

    // The term over every fluid pair, next to walls too (the default, the paper's
    // formulation and DualSPHysics's "full" variant): the same inside, a source of the
    // defect's size at the walls.
    assert_eq!(
        Formulation::default().diffusion_scope,
        DiffusionScope::FluidPairs
    );
    let cut = diffusion_rates(Formulation::default());
    let inside_cut = largest(&cut, false);
    let near_cut = largest(&cut, true);
    assert!(
        (inside_cut - inside).abs() <= 1e-9 * scale,
        "{inside_cut} against {inside}"
    );
    assert!(
        near_cut > 0.3 * scale,
        "next to a wall the cut kernel gives {near_cut}, against {scale}"
    );
}
