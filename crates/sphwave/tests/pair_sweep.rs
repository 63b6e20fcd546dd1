//! The solver's pair sweep (each pair once, added to both particles, slab by slab)
//! against the plain definition: for every particle, the sum over all its neighbours
//! found by an O(N^2) search, with the same pure pair terms.

use crate::common;

use sphwave::SimulationBuilder;
use sphwave_core::{ParticleKind, Real, Vector};
use sphwave_fluid::{
    ContinuityForm, DensityDiffusion, DiffusionScope, EquationOfState, Formulation, PairState,
    PressureForm, Viscosity, convective_rate, density_rate, pressure_acceleration,
};
use sphwave_integrators::Rates;
use sphwave_kernels::Kernel;

/// The reference fluid's rho0 and c0, for the Riemann forms, and the factor on the
/// viscous term of fluid-boundary pairs.
struct Reference {
    rho0: Real,
    c0: Real,
    wall_viscosity: Real,
}

/// Acceleration and density rate of every particle, by the definition (paper eq. 3-5,
/// 7-8, in the forms of `formulation`, the Riemann forms as Zhang, Hu & Adams (2017)
/// write them, from the left and right states along e_ij; DBC walls see the fluid only,
/// diffusion acts between fluid particles only, and with
/// [`DiffusionScope::AwayFromWalls`] not at all on a fluid particle with a boundary
/// particle within its support).
#[allow(clippy::too_many_arguments)]
fn reference_rates<K: Kernel<2>, V: Viscosity, Df: DensityDiffusion>(
    p: &sphwave_core::Particles<2>,
    kernel: &K,
    viscosity: &V,
    diffusion: &Df,
    gravity: Vector<2>,
    p_over_rho2: &[Real],
    formulation: Formulation,
    Reference {
        rho0,
        c0,
        wall_viscosity,
    }: Reference,
) -> (Vec<Vector<2>>, Vec<Real>, Rates) {
    let h = kernel.smoothing_length();
    let support = kernel.support_radius();
    let n = p.len();
    let mut acc = vec![Vector::<2>::zeros(); n];
    let mut drho = vec![0.0; n];
    let mut rates = Rates {
        max_acceleration: 0.0,
        max_convective: 0.0,
    };
    for i in 0..n {
        let fluid_i = p.kind[i] == ParticleKind::Fluid;
        let walled = (0..n).any(|j| {
            p.kind[j] != ParticleKind::Fluid && (p.position[i] - p.position[j]).norm() < support
        });
        let mut diffusion_i = 0.0;
        for j in 0..n {
            let fluid_j = p.kind[j] == ParticleKind::Fluid;
            let r = p.position[i] - p.position[j];
            if i == j || r.norm() >= support || !(fluid_i || fluid_j) {
                continue;
            }
            let pair = PairState::new(
                r,
                p.velocity[i] - p.velocity[j],
                kernel.gradient_factor(r.norm()),
                p.mass[j],
                p.density[i],
                p.density[j],
                h,
            );
            // The Riemann problem along e_ij, from i to j: U_L, U_R and U*.
            let e = -r / r.norm();
            let (ul, ur) = (p.velocity[i].dot(&e), p.velocity[j].dot(&e));
            let hydrostatic = match formulation.continuity {
                ContinuityForm::RiemannHydrostaticRemoved => rho0 * gravity.y * r.y,
                _ => 0.0,
            };
            let u_star =
                0.5 * (ul + ur) + (p.pressure[i] - p.pressure[j] - hydrostatic) / (2.0 * rho0 * c0);
            let v_star =
                e * u_star + ((p.velocity[i] + p.velocity[j]) * 0.5 - e * (0.5 * (ul + ur)));
            let pressure = match formulation.pressure {
                PressureForm::OverDensitySquared => {
                    pressure_acceleration(&pair, p_over_rho2[i], p_over_rho2[j])
                }
                PressureForm::OverDensityProduct => {
                    pair.grad()
                        * (-p.mass[j] * (p.pressure[i] + p.pressure[j])
                            / (p.density[i] * p.density[j]))
                }
                PressureForm::Riemann => {
                    let beta = (3.0 * (ul - ur).max(0.0)).min(c0);
                    let p_star =
                        0.5 * (p.pressure[i] + p.pressure[j]) + 0.5 * beta * rho0 * (ul - ur);
                    pair.grad() * (-2.0 * p.mass[j] * p_star / (p.density[i] * p.density[j]))
                }
            };
            let factor = if fluid_i && fluid_j {
                1.0
            } else {
                wall_viscosity
            };
            acc[i] += pressure + viscosity.acceleration(&pair) * factor;
            drho[i] += match formulation.continuity {
                ContinuityForm::Mass => density_rate(&pair),
                ContinuityForm::Volume => {
                    p.density[i] * p.mass[j] / p.density[j] * pair.v.dot(&pair.grad())
                }
                ContinuityForm::Riemann | ContinuityForm::RiemannHydrostaticRemoved => {
                    2.0 * p.density[i] * p.mass[j] / p.density[j]
                        * (p.velocity[i] - v_star).dot(&pair.grad())
                }
            };
            if fluid_i && fluid_j {
                diffusion_i += diffusion.density_rate(&pair, r.y);
            }
            rates.max_convective = rates.max_convective.max(convective_rate(&pair, h));
        }
        if !(walled && formulation.diffusion_scope == DiffusionScope::AwayFromWalls) {
            drho[i] += diffusion_i;
        }
        if fluid_i {
            rates.max_acceleration = rates.max_acceleration.max(acc[i].norm());
            acc[i] += gravity;
        }
    }
    (acc, drho, rates)
}

#[test]
fn the_pair_sweep_equals_the_sum_over_all_neighbours_in_every_formulation() {
    for formulation in [
        Formulation::default(),
        Formulation::paper(),
        Formulation::dualsphysics(),
        Formulation::riemann(),
        Formulation::zhang2017(),
    ] {
        sweep_against_definition(formulation, 1.0);
    }
    // And with half the viscous term between the fluid and the walls.
    sweep_against_definition(Formulation::default(), 0.5);
}

fn sweep_against_definition(formulation: Formulation, wall_viscosity: Real) {
    let (particles, mut parameters, lo, hi) = common::dam_break(0.01, 0.2, 0.3, 0.6);
    parameters.formulation = formulation;
    parameters.wall_viscosity = wall_viscosity;
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    // Past the release, so that the flow is disordered and the walls are loaded.
    for _ in 0..300 {
        sim.step().unwrap();
    }
    // One evaluation at the current state leaves its rates in the state.
    let dt = sim.first_time_step().unwrap();
    let state = sim.state();
    let p = &state.particles;
    let forces = sim.forces();
    let p_over_rho2: Vec<Real> = (0..p.len())
        .map(|i| p.pressure[i] / (p.density[i] * p.density[i]))
        .collect();
    let (acc, drho, rates) = reference_rates(
        p,
        forces.kernel(),
        forces.viscosity(),
        forces.diffusion(),
        forces.gravity(),
        &p_over_rho2,
        formulation,
        Reference {
            rho0: forces.eos().reference_density(),
            c0: forces.eos().reference_sound_speed(),
            wall_viscosity,
        },
    );
    // The time step from the sweep's maxima against the one from the definition's.
    let (dt_reference, _) = sim.time_step_control().dt(&rates);
    assert!(
        (dt - dt_reference).abs() <= 1e-12 * dt_reference,
        "time step {dt} against {dt_reference}"
    );
    let acc_scale = acc.iter().map(|a| a.norm()).fold(0.0, Real::max);
    let drho_scale = drho.iter().map(|d| d.abs()).fold(0.0, Real::max);
    assert!(
        acc_scale > 1.0 && drho_scale > 1.0,
        "the flow is not disordered yet"
    );
    let walls = (0..p.len())
        .filter(|&i| p.kind[i] != ParticleKind::Fluid && acc[i].norm() > 0.0)
        .count();
    assert!(walls > 50, "only {walls} wall particles feel the fluid");
    for i in 0..p.len() {
        // Rounding only: one missing or doubled pair would be off by about
        // acc_scale / 25.
        let da = (state.acceleration[i] - acc[i]).norm();
        let dd = (state.density_rate[i] - drho[i]).abs();
        assert!(
            da <= 1e-10 * acc_scale && dd <= 1e-10 * drho_scale,
            "{formulation}: particle {i} ({:?}): acceleration {:?} against {:?}, density rate {} against {}",
            p.kind[i],
            state.acceleration[i],
            acc[i],
            state.density_rate[i],
            drho[i]
        );
    }
}
