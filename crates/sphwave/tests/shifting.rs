//! Particle shifting (Lind et al. 2012): it evens out a disordered lattice, never pushes
//! a particle out through a free surface, and leaves still water still (issue 13).

use crate::common;

use common::*;
use sphwave::{SimulationBuilder, observers::StepReport, particle_shifts::shift_particles};
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{ParticleKind, Particles, Real, Vector2};
use sphwave_fluid::Lind2012Shifting;
use sphwave_integrators::State;
use sphwave_kernels::{Kernel, WendlandC2};
use sphwave_neighbours::CellGrid;

const DP: Real = 0.01;

/// Sorts `p` into a fresh grid and shifts its fluid once with every fluid particle at
/// speed `speed` for a step of `dt`.
fn shift_once(p: &mut Particles<2>, shifting: &Lind2012Shifting, speed: Real, dt: Real) {
    let kernel = WendlandC2::<2>::new(1.2 * 2f64.sqrt() * DP).unwrap();
    let margin = 5.0 * DP;
    let (lo, hi) = bounds(p);
    let mut grid = CellGrid::new(
        lo.add_scalar(-margin),
        hi.add_scalar(margin),
        kernel.support_radius(),
    )
    .unwrap();
    grid.build(&p.position, None).unwrap();
    p.permute(grid.order(), &mut sphwave_core::InPlacePermuter::default());
    for (v, k) in p.velocity.iter_mut().zip(&p.kind) {
        *v = if *k == ParticleKind::Fluid {
            Vector2::new(speed, 0.0)
        } else {
            Vector2::zeros()
        };
    }
    shift_particles(p, &grid, &kernel, shifting, dt);
}

fn bounds(p: &Particles<2>) -> (Vector2, Vector2) {
    let lo = p
        .position
        .iter()
        .fold(Vector2::repeat(Real::INFINITY), |a, x| a.inf(x));
    let hi = p
        .position
        .iter()
        .fold(Vector2::repeat(Real::NEG_INFINITY), |a, x| a.sup(x));
    (lo, hi)
}

/// The standard deviation of the fluid particles' nearest-neighbour distances, in dp.
fn spacing_spread(p: &Particles<2>) -> Real {
    let fluid: Vec<Vector2> = (0..p.len())
        .filter(|&i| p.kind[i] == ParticleKind::Fluid)
        .map(|i| p.position[i])
        .collect();
    let nearest: Vec<Real> = (0..fluid.len())
        .map(|i| {
            (0..p.len())
                .filter(|&j| p.position[j] != fluid[i])
                .map(|j| (p.position[j] - fluid[i]).norm())
                .fold(Real::INFINITY, Real::min)
        })
        .collect();
    let mean = nearest.iter().sum::<Real>() / nearest.len() as Real;
    let var = nearest.iter().map(|d| (d - mean).powi(2)).sum::<Real>() / nearest.len() as Real;
    var.sqrt() / DP
}

/// A closed box filled with water on the lattice, every fluid particle moved by a fixed
/// pseudo-random amount of up to `amplitude` dp along each axis.
fn perturbed_box(amplitude: Real) -> Particles<2> {
    let lattice = Lattice::new(DP).unwrap();
    let side = 20.0 * DP;
    let eos = sphwave_fluid::Tait::new(1000.0, 10.0).unwrap();
    let mut p = lattice
        .fluid_block(
            Vector2::zeros(),
            Vector2::repeat(side),
            side,
            0.0,
            &eos,
            FLUID,
        )
        .unwrap();
    let mut random = sphwave_core::SplitMix64::new(0x5eed);
    for x in &mut p.position {
        let (dx, dz) = (random.next_symmetric(), random.next_symmetric());
        *x += Vector2::new(dx, dz) * (amplitude * DP);
    }
    let walls = lattice.tank_walls(
        Vector2::zeros(),
        Vector2::repeat(side),
        3,
        TankFaces::closed(),
        1000.0,
        WALLS,
    );
    p.append(&walls);
    p
}

/// Thirty shift passes (each a shift of D = A h |v| dt = 2 h x 0.05 h) take the spread
/// of nearest-neighbour distances of a lattice perturbed by 0.25 dp down by more than
/// half; with no shifting it stays.
#[test]
fn shifting_evens_out_a_perturbed_lattice() {
    let mut p = perturbed_box(0.25);
    let before = spacing_spread(&p);
    let shifting = Lind2012Shifting::for_dimension::<2>();
    let h = 1.2 * 2f64.sqrt() * DP;
    for _ in 0..30 {
        shift_once(&mut p, &shifting, 1.0, 0.05 * h);
    }
    let after = spacing_spread(&p);
    eprintln!("nearest-neighbour spread: {before:.4} dp before, {after:.4} dp after");
    assert!(after < 0.5 * before, "{before} -> {after}");
    // Fluid stays in the box.
    for i in (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::Fluid) {
        let x = p.position[i];
        assert!(
            x.x > 0.0 && x.y > 0.0 && x.x < 20.0 * DP && x.y < 20.0 * DP,
            "{x:?}"
        );
    }
}

/// On a still lattice block with a free surface, the surface's cut support makes grad C
/// point down: without the free-surface treatment the top layers are pushed up (out of
/// the water; by 0.11 dp in one pass here); with it, no particle moves up by more than
/// 1e-3 dp (measured 4.5e-4 dp, next to the side walls, where the layer's normal
/// tilts).
#[test]
fn shifting_does_not_push_particles_out_through_a_free_surface() {
    let lattice = Lattice::new(DP).unwrap();
    let eos = sphwave_fluid::Tait::new(1000.0, 10.0).unwrap();
    let make = || {
        let mut p = lattice
            .fluid_block(
                Vector2::zeros(),
                Vector2::new(0.3, 0.1),
                0.1,
                0.0,
                &eos,
                FLUID,
            )
            .unwrap();
        let walls = lattice.tank_walls(
            Vector2::zeros(),
            Vector2::new(0.3, 0.2),
            3,
            TankFaces::open_top(),
            1000.0,
            WALLS,
        );
        p.append(&walls);
        p
    };
    let h = 1.2 * 2f64.sqrt() * DP;
    let rise = |shifting: Lind2012Shifting| {
        let mut p = make();
        let before: std::collections::HashMap<u32, Real> =
            (0..p.len()).map(|i| (p.id[i], p.position[i].y)).collect();
        shift_once(&mut p, &shifting, 1.0, 0.05 * h);
        (0..p.len())
            .filter(|&i| p.kind[i] == ParticleKind::Fluid)
            .map(|i| (p.position[i].y - before[&p.id[i]]) / DP)
            .fold(Real::NEG_INFINITY, Real::max)
    };
    let treated = rise(Lind2012Shifting::for_dimension::<2>());
    let untreated = rise(Lind2012Shifting {
        free_surface_threshold: 0.0,
        ..Lind2012Shifting::for_dimension::<2>()
    });
    eprintln!("largest rise: {treated:.3e} dp with the treatment, {untreated:.3e} dp without");
    assert!(treated < 1e-3, "{treated}");
    assert!(untreated > 1e-3, "{untreated}");
}

/// A still tank with shifting on stays still: its surface stays within 0.1 dp of where
/// it started over 1 s (the shift scales with the speed, which stays small).
#[test]
fn a_still_tank_stays_still_with_shifting() {
    let depth = 0.4;
    let dp = depth / 20.0;
    let (particles, mut parameters, lo, hi) = still_tank::<2>(depth, 0.4, dp, 2, 20.0);
    parameters.shifting = Some(Lind2012Shifting::for_dimension::<2>());
    let top: Vec<u32> = (0..particles.len())
        .filter(|&i| {
            particles.kind[i] == ParticleKind::Fluid && particles.position[i].y > depth - dp
        })
        .map(|i| particles.id[i])
        .collect();
    let mean_top = |p: &Particles<2>| {
        let zs: Vec<Real> = (0..p.len())
            .filter(|&i| top.contains(&p.id[i]))
            .map(|i| p.position[i].y)
            .collect();
        zs.iter().sum::<Real>() / zs.len() as Real
    };
    let surface0 = mean_top(&particles);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    let mut max_speed: Real = 0.0;
    sim.run_until(1.0, &mut |report: &StepReport, state: &State<2>| {
        if report.time > 0.5 {
            max_speed = max_speed.max(max_fluid_speed(&state.particles));
        }
        Ok(())
    })
    .unwrap();
    let drift = (mean_top(&sim.state().particles) - surface0).abs() / dp;
    eprintln!(
        "still tank with shifting: surface drift {drift:.4} dp, max speed {max_speed:.4} m/s"
    );
    assert_eq!(sim.exclusions().total(), 0);
    assert!(drift < 0.1, "{drift}");
    assert!(max_speed < 0.02 * (9.81 * depth).sqrt(), "{max_speed}");
}
