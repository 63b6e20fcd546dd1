//! A tank of still water must stay still and hydrostatic (issue 3's acceptance test).

use crate::common;

use common::*;
use sphwave::{SimulationBuilder, models::FromParameters};
use sphwave_core::{ParticleKind, Real, Vector2};
use sphwave_fluid::{
    DensityDiffusion, EquationOfState, Formulation, Fourtakas2019, HydrostaticStart,
    MolteniColagrossi2009, NoDiffusion, Tait,
};
use sphwave_kernels::Kernel;

const DEPTH: Real = 1.0;

struct Outcome {
    worst_pressure_error: Real,
    bottom_force_ratio: Real,
    max_speed: Real,
    surface_drift: Real,
}

fn settle<Df: DensityDiffusion + FromParameters<Tait>>() -> Outcome {
    settle_in::<Df>(Formulation::default())
}

fn settle_in<Df: DensityDiffusion + FromParameters<Tait>>(formulation: Formulation) -> Outcome {
    let dp = DEPTH / 30.0;
    // coefsound 10 (the paper's cases): the fluid compresses by 1 % at the bottom. From
    // GenCase's start (masses rho0 dp^D) the compression brings a pressure excess of 3 %
    // and this test fails; from the balanced start it passes.
    let (particles, mut parameters, lo, hi) = still_tank::<2>(DEPTH, 1.0, dp, 2, 10.0);
    parameters.formulation = formulation;
    let top_row: Vec<u32> = (0..particles.len())
        .filter(|&i| {
            particles.kind[i] == ParticleKind::Fluid && particles.position[i].y > DEPTH - dp
        })
        .map(|i| particles.id[i])
        .collect();
    let mean_top = |p: &sphwave_core::Particles<2>| {
        let zs: Vec<Real> = (0..p.len())
            .filter(|&i| top_row.contains(&p.id[i]))
            .map(|i| p.position[i].y)
            .collect();
        zs.iter().sum::<Real>() / zs.len() as Real
    };
    let surface0 = mean_top(&particles);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .diffusion::<Df>()
        .build()
        .unwrap();
    let g = parameters.gravity;
    let mut max_speed: Real = 0.0;
    // Settle for 1 s (about three gravity-wave periods of the tank and 30 sound
    // crossings), recording the largest speed in the second half.
    sim.run_until(
        1.0,
        &mut |report: &sphwave::observers::StepReport, state: &sphwave_integrators::State<2>| {
            if report.time > 0.5 {
                max_speed = max_speed.max(max_fluid_speed(&state.particles));
            }
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(sim.exclusions().total(), 0);
    let state = sim.state();
    let p = &state.particles;
    let kernel = *sim.forces().kernel();
    let h = kernel.smoothing_length();
    let eos = *sim.forces().eos();
    let mut worst: Real = 0.0;
    let samples = 20;
    for k in 0..=samples {
        let z = 2.0 * h + (DEPTH - 4.0 * h) * k as Real / samples as Real;
        let measured = fluid_pressure_at(p, &kernel, &Vector2::new(0.5, z));
        // The column's own weight: rho0 g (d - z) and the compression's 0.5 % at the bed.
        let exact = eos.pressure(eos.balanced_hydrostatic_density(g, DEPTH, z).unwrap());
        worst = worst.max((measured / exact - 1.0).abs());
    }
    let mut bottom_force = 0.0;
    let mut weight = 0.0;
    for i in 0..p.len() {
        match p.kind[i] {
            ParticleKind::Fluid => weight += p.mass[i] * g,
            _ if p.position[i].y < 0.0 => bottom_force += p.mass[i] * state.acceleration[i].y,
            _ => {}
        }
    }
    Outcome {
        worst_pressure_error: worst,
        bottom_force_ratio: -bottom_force / weight,
        max_speed,
        surface_drift: (mean_top(p) - surface0).abs() / dp,
    }
}

fn check(name: &str, o: Outcome) {
    let speed_bound = 0.02 * (9.81 * DEPTH).sqrt();
    eprintln!(
        "{name}: pressure error {:.4}, bottom force / weight {:.4}, max speed {:.4} m/s (bound {:.4}), surface drift {:.3} dp",
        o.worst_pressure_error, o.bottom_force_ratio, o.max_speed, speed_bound, o.surface_drift
    );
    assert!(
        o.worst_pressure_error < 0.02,
        "{name}: centreline pressure off by {:.2} %",
        100.0 * o.worst_pressure_error
    );
    assert!(
        (o.bottom_force_ratio - 1.0).abs() < 0.02,
        "{name}: bottom force / weight = {}",
        o.bottom_force_ratio
    );
    assert!(
        o.max_speed < speed_bound,
        "{name}: max speed {} m/s",
        o.max_speed
    );
    assert!(
        o.surface_drift < 0.5,
        "{name}: surface drifted {} dp",
        o.surface_drift
    );
}

#[test]
fn still_water_stays_hydrostatic_with_fourtakas_diffusion() {
    check("Fourtakas2019", settle::<Fourtakas2019>());
}

#[test]
fn still_water_stays_hydrostatic_with_molteni_colagrossi_diffusion() {
    check("MolteniColagrossi2009", settle::<MolteniColagrossi2009>());
}

/// Zhang, Hu & Adams's Riemann solver in both equations, with no density diffusion (its
/// velocity jump is one), once the hydrostatic part of the pressure is out of that jump.
#[test]
fn still_water_stays_hydrostatic_with_the_riemann_formulation() {
    check("Riemann", settle_in::<NoDiffusion>(Formulation::riemann()));
}

/// The vertical acceleration over g, at t = 0, of the fluid away from the walls and the
/// free surface (more than a kernel support from both), by layer from the surface down:
/// the lowest and the highest of the layers' means.
fn initial_imbalance(start: HydrostaticStart, coefsound: Real) -> (Real, Real) {
    let dp = DEPTH / 20.0;
    let (particles, parameters, lo, hi) =
        still_tank_from::<2>(DEPTH, 1.0, dp, 3, coefsound, 1.2, start);
    let g = parameters.gravity;
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    sim.first_time_step().unwrap();
    let support = sim.forces().kernel().support_radius();
    let state = sim.state();
    let p = &state.particles;
    let mut layers: std::collections::BTreeMap<i64, (Real, usize)> = Default::default();
    for i in 0..p.len() {
        let x = p.position[i];
        let inside = x.x > support && x.x < 1.0 - support;
        let deep = x.y > support && x.y < DEPTH - support;
        if p.kind[i] == ParticleKind::Fluid && inside && deep {
            let e = layers.entry((x.y / dp).floor() as i64).or_default();
            e.0 += state.acceleration[i].y / g;
            e.1 += 1;
        }
    }
    let means = layers.values().map(|(sum, n)| sum / *n as Real);
    means.fold((Real::INFINITY, Real::NEG_INFINITY), |(a, b), m| {
        (a.min(m), b.max(m))
    })
}

/// The balanced start (`HydrostaticStart::Balanced`: densities in exact balance for the
/// kernel's lattice gradient, masses rho dp^D) puts the inside of a still tank at rest
/// in the SPH momentum equation, at every depth. GenCase's start (masses rho0 dp^D under
/// hydrostatic densities) pulls each layer down by the lattice's quadrature error of the
/// pressure gradient (0.6 % of g with h = 1.70 dp) and about 4 g (d - z) / c0^2 more:
/// with c0 = 10 sqrt(g d), from 1 % of g under the surface to 4 % at the bed, which is
/// what starts the still box's acoustic mode (docs/validation.md, "A start in balance").
#[test]
fn the_balanced_start_is_at_rest_at_every_depth() {
    let (low, high) = initial_imbalance(HydrostaticStart::Balanced, 10.0);
    eprintln!("balanced: a_z / g from {low:.6} to {high:.6}");
    assert!(
        low > -1e-4 && high < 1e-4,
        "balanced start: a_z / g from {low} to {high}"
    );
    let (low, high) = initial_imbalance(HydrostaticStart::ReferenceMass, 10.0);
    eprintln!("masses rho0 dp^2: a_z / g from {low:.5} to {high:.5}");
    assert!(
        high < -0.01 && low < -0.035,
        "GenCase's start: a_z / g from {low} to {high}"
    );
}
