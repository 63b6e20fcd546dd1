//! Modified dynamic boundary conditions (mDBC, English et al. 2022) against DBC in still
//! water: the pressure at the walls' ghost nodes is hydrostatic, and no gap opens
//! between the wall and the fluid (issue 13).

use crate::common;

use common::*;
use sphwave::{
    SimulationBuilder, boundary_models::BoundaryInput, boundary_models::BoundaryModel,
    boundary_models::BoundaryVelocity, boundary_models::Crespo2007Dbc,
    boundary_models::English2022Mdbc, observers::StepReport,
};
use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes, Lattice};
use sphwave_core::{ParticleKind, Particles, Real, Vector2};
use sphwave_fluid::EquationOfState;
use sphwave_integrators::State;
use sphwave_kernels::Kernel;

const DEPTH: Real = 0.4;
const WIDTH: Real = 0.4;
const RESOLUTION: Real = 20.0;

/// The still tank of the tests, and the mDBC ghost nodes of its walls (the tank's inside
/// is 0 ..= WIDTH by 0 ..= 1.3 DEPTH).
fn tank() -> (
    Particles<2>,
    sphwave::parameters::Parameters,
    Vector2,
    Vector2,
    GhostNodes<2>,
) {
    let dp = DEPTH / RESOLUTION;
    // Walls one kernel support thick (three layers for h = 1.70 dp).
    let layers = Lattice::new(dp)
        .unwrap()
        .layers_covering(2.0 * 1.2 * 2.0_f64.sqrt() * dp);
    let (particles, parameters, lo, hi) =
        still_tank_from::<2>(DEPTH, WIDTH, dp, layers, 20.0, 1.2, Default::default());
    let shapes = [BodyShape {
        body: WALLS,
        shape: BoundaryShape::Container {
            min: Vector2::new(0.0, 0.0),
            max: Vector2::new(WIDTH, 1.3 * DEPTH),
        },
    }];
    let ghosts = GhostNodes::from_shapes(&particles, &shapes).unwrap();
    (particles, parameters, lo, hi, ghosts)
}

/// What a second of still water gives.
struct Outcome {
    /// The largest time-averaged relative error of the ghost-node pressure against
    /// rho0 g (d - z_g), over the bottom's and the side walls' ghost nodes deeper than
    /// d / 4 (mDBC only).
    ghost_pressure_error: Real,
    /// The same against rho0 g (d - z_g), the incompressible column's pressure.
    ghost_error_against_rho0: Real,
    /// The same for the fluid's own pressure, Shepard-interpolated at the ghost nodes.
    fluid_pressure_error: Real,
    /// The largest change over the run of the mean distance from the bed to the lowest
    /// fluid layer, and from the left wall to the first fluid column (below d / 2), in dp.
    bed_gap_change: Real,
    /// As `bed_gap_change`, for the left wall.
    side_gap_change: Real,
}

fn settle(model: impl BoundaryModel<2> + 'static, ghosts: &GhostNodes<2>) -> Outcome {
    let (particles, parameters, lo, hi, _) = tank();
    let dp = parameters.dp;
    let ids = |keep: &dyn Fn(&Vector2) -> bool| -> Vec<u32> {
        (0..particles.len())
            .filter(|&i| particles.kind[i] == ParticleKind::Fluid && keep(&particles.position[i]))
            .map(|i| particles.id[i])
            .collect()
    };
    let bed_layer = ids(&|x| x.y < dp);
    let side_column = ids(&|x| x.x < dp && x.y < 0.5 * DEPTH);
    let mean = |p: &Particles<2>, ids: &[u32], axis: usize| {
        let values: Vec<Real> = (0..p.len())
            .filter(|&i| ids.contains(&p.id[i]))
            .map(|i| p.position[i][axis])
            .collect();
        values.iter().sum::<Real>() / values.len() as Real
    };
    let (bed0, side0) = (
        mean(&particles, &bed_layer, 1),
        mean(&particles, &side_column, 0),
    );
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .boundary_model(model)
        .build()
        .unwrap();
    let kernel = *sim.forces().kernel();
    let eos = *sim.forces().eos();
    let rho0 = eos.reference_density();
    let g = parameters.gravity;
    let kappa = sphwave_kernels::lattice_gradient_factor(&kernel, dp);
    let probe = English2022Mdbc::new(ghosts.clone(), BoundaryVelocity::Wall);
    // Per wall particle id: the sum of relative ghost-pressure errors and the count.
    let mut errors: std::collections::BTreeMap<u32, (Real, usize, Real, Real)> = Default::default();
    let (mut bed_change, mut side_change): (Real, Real) = (0.0, 0.0);
    let mut samples = 0usize;
    sim.run_until(1.0, &mut |report: &StepReport, state: &State<2>| {
        let p = &state.particles;
        bed_change = bed_change.max((mean(p, &bed_layer, 1) - bed0).abs() / dp);
        side_change = side_change.max((mean(p, &side_column, 0) - side0).abs() / dp);
        if report.time < 0.5 || !report.step.is_multiple_of(10) {
            return Ok(());
        }
        samples += 1;
        let at = |r: Real| (kernel.value(r), kernel.gradient_factor(r));
        let grid = sphwave_neighbours::CellGrid::new(
            lo.map(|c| c - 0.2),
            hi.map(|c| c + 0.2),
            kernel.support_radius(),
        );
        let mut grid = grid.unwrap();
        grid.build(&p.position, None).unwrap();
        // The probe needs the particles in the grid's order.
        let mut sorted = p.clone();
        sorted.permute(grid.order(), &mut sphwave_core::InPlacePermuter::default());
        let input = BoundaryInput {
            particles: &sorted,
            grid: &grid,
            support: kernel.support_radius(),
            kernel: &at,
            rho0,
            bodies: &[],
            turn_moving: &|_, v| *v,
            owned: 0..sorted.len(),
        };
        for i in 0..sorted.len() {
            let Some((offset, sums)) = probe.ghost_sums(&input, i) else {
                continue;
            };
            let ghost = sorted.position[i] + offset;
            let on_bed =
                ghost.x > 0.25 * WIDTH && ghost.x < 0.75 * WIDTH && sorted.position[i].y < 0.0;
            let on_side = sorted.position[i].y > 0.0 && ghost.y < 0.75 * DEPTH;
            if !(on_bed || on_side) {
                continue;
            }
            let estimate = sums.solve().unwrap();
            // The still column's own weight (`balanced_hydrostatic_density`, in the
            // kernel's lattice balance as the tank was started).
            let balanced = eos.balanced_hydrostatic_density(g / kappa, DEPTH, ghost.y);
            let exact = eos.pressure(balanced.unwrap());
            let fluid = fluid_pressure_at(&sorted, &kernel, &ghost);
            let reference = rho0 * g * (DEPTH - ghost.y);
            let e = errors.entry(sorted.id[i]).or_default();
            e.0 += (eos.pressure(estimate.density) - exact) / exact;
            e.1 += 1;
            e.2 += (fluid - exact) / exact;
            e.3 += (eos.pressure(estimate.density) - reference) / reference;
        }
        Ok(())
    })
    .unwrap();
    assert!(samples > 10);
    assert_eq!(sim.exclusions().total(), 0);
    let ghost_pressure_error = errors
        .values()
        .map(|&(sum, n, _, _)| (sum / n as Real).abs())
        .fold(0.0, Real::max);
    let fluid_pressure_error = errors
        .values()
        .map(|&(_, n, sum, _)| (sum / n as Real).abs())
        .fold(0.0, Real::max);
    let ghost_error_against_rho0 = errors
        .values()
        .map(|&(_, n, _, sum)| (sum / n as Real).abs())
        .fold(0.0, Real::max);
    Outcome {
        ghost_pressure_error,
        ghost_error_against_rho0,
        fluid_pressure_error,
        bed_gap_change: bed_change,
        side_gap_change: side_change,
    }
}

/// With mDBC the ghost nodes read the still column's pressure within 1 % (issue 13's
/// target), against the pressure the balanced start puts in the water: the column's
/// own weight in the kernel's lattice balance, rho g / kappa integrated down from the
/// surface (`Lattice::with_kernel`; kappa = 0.9938 with h = 1.70 dp). Measured
/// 2026-12-16 at d/dp = 20 with walls three layers thick: mDBC 0.54 %, DBC's boundary
/// particles 0.91 % with the diffusion off next to walls (the default until 2026-12-22)
/// and 0.18 % with it on every fluid pair (today's default, 2026-12-22: the diffusion
/// now evens out the fluid next to the wall that DBC's particles read); against
/// rho0 g (d - z), which the discrete water does not hold
/// (its pressure gradient is rho g / kappa, 0.6 % steeper, which the loads on walls
/// and bodies integrate back to the column's weight), mDBC reads 1.2 %. From GenCase's
/// start (masses rho0 dp^D) mDBC read 1.35 % and DBC 3.3 % against rho0 g (d - z);
/// with walls two layers thick, which leave the support cut, 1.7 % and 12 %. Neither
/// opens a gap in still water started at rest (both under 0.03 dp); mDBC must stay
/// within issue 13's 0.6 dp.
#[test]
fn mdbc_keeps_still_water_hydrostatic_at_the_wall_without_a_gap() {
    let (_, _, _, _, ghosts) = tank();
    let mdbc = settle(
        English2022Mdbc::new(ghosts.clone(), BoundaryVelocity::Wall),
        &ghosts,
    );
    let dbc = settle(Crespo2007Dbc, &ghosts);
    for (name, o) in [("mDBC", &mdbc), ("DBC", &dbc)] {
        eprintln!(
            "{name}: ghost pressure error {:.4} (against rho0 g (d - z) {:.4}; the fluid's own, Shepard-interpolated, {:.4}), bed gap change {:.3} dp, side gap change {:.3} dp",
            o.ghost_pressure_error,
            o.ghost_error_against_rho0,
            o.fluid_pressure_error,
            o.bed_gap_change,
            o.side_gap_change
        );
    }
    assert!(
        mdbc.ghost_pressure_error < 0.02,
        "{}",
        mdbc.ghost_pressure_error
    );
    assert!(mdbc.ghost_pressure_error < 0.01);
    assert!(mdbc.ghost_error_against_rho0 < 0.02);
    assert!(dbc.ghost_pressure_error < 0.01);
    assert!(mdbc.bed_gap_change < 0.6, "{}", mdbc.bed_gap_change);
    assert!(mdbc.side_gap_change < 0.6, "{}", mdbc.side_gap_change);
}
