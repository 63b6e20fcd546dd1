//! Periodic boundaries: a layer of water over a bed, periodic along its horizontal
//! axes, has no ends. Facts that a missing or doubled image at a seam would break:
//! every particle of a lattice row sees the same neighbourhood, so a flow uniform along
//! the periodic axis stays uniform to round-off (a particle at the seam without its
//! images would feel a free surface beside it: an O(g) acceleration); a flow shifted
//! along the axis by a fraction of the period evolves as the same flow, shifted; and
//! the run is bit-identical on one, two and three threads.

use crate::common;

use common::{FLUID, WALLS};
use sphwave::{SimulationBuilder, parameters::Parameters};
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{ParticleKind, Particles, Real, Vector};
use sphwave_fluid::{EquationOfState, Lind2012Shifting, Tait};

const DP: Real = 0.02;

/// Water `depth` deep over a bed three layers thick, `cells` dp long along each
/// horizontal axis (all of them periodic), with the velocity `flow(x)` given to the
/// fluid. Returns the particles, the parameters, the domain and the periodic axes.
fn layer<const D: usize>(
    cells: [usize; 2],
    depth: Real,
    flow: impl Fn(&Vector<D>) -> Vector<D>,
) -> (Particles<D>, Parameters, Vector<D>, Vector<D>) {
    let lattice = Lattice::new(DP).unwrap();
    let parameters = Parameters::new(DP);
    let c0 = parameters.reference_sound_speed(depth).unwrap();
    let eos = Tait::new(parameters.rho0, c0).unwrap();
    let g = parameters.gravity;
    let mut top = Vector::<D>::zeros();
    for a in 0..D - 1 {
        top[a] = cells[a] as Real * DP;
    }
    top[D - 1] = depth;
    let mut particles = lattice
        .fluid_block(Vector::<D>::zeros(), top, depth, g, &eos, FLUID)
        .unwrap();
    for i in 0..particles.len() {
        particles.velocity[i] = flow(&particles.position[i]);
    }
    // Only the bed: no wall across a periodic axis.
    let mut faces = TankFaces::open_top();
    faces.lower = [false, false, true];
    faces.upper = [false, false, false];
    let mut tank_top = top;
    tank_top[D - 1] = 1.5 * depth;
    let mut walls = lattice.tank_walls(
        Vector::<D>::zeros(),
        tank_top,
        3,
        faces,
        eos.reference_density(),
        WALLS,
    );
    lattice.set_hydrostatic(&mut walls, &eos, g, depth).unwrap();
    particles.append(&walls);
    let mut lo = Vector::<D>::zeros();
    let mut hi = top;
    lo[D - 1] = -0.2;
    hi[D - 1] = 2.0 * depth;
    (particles, parameters, lo, hi)
}

fn horizontal<const D: usize>() -> [bool; D] {
    std::array::from_fn(|a| a < D - 1)
}

/// Runs `steps` fixed steps of `dt` and returns the particles in id order.
fn run<const D: usize>(
    (particles, parameters, lo, hi): (Particles<D>, Parameters, Vector<D>, Vector<D>),
    steps: usize,
    dt: Real,
) -> Particles<D> {
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .periodic_axes(horizontal::<D>())
        .fixed_time_step(dt)
        .build()
        .unwrap();
    for _ in 0..steps {
        sim.step().unwrap();
    }
    assert_eq!(sim.exclusions().total(), 0);
    let p = &sim.state().particles;
    let mut by_id = Particles::new();
    let mut ids: Vec<usize> = (0..p.len()).collect();
    ids.sort_by_key(|&i| p.id[i]);
    for i in ids {
        p.copy_particle_to(i, &mut by_id);
    }
    by_id
}

/// The largest difference of velocity (m/s) and density (kg/m^3) between two fluid
/// particles of the same lattice row (the same z, in 3D the same x or y as well along
/// the non-varying axis `keep`), over rows.
fn row_spread<const D: usize>(p: &Particles<D>, keep: Option<usize>) -> (Real, Real) {
    let key = |x: &Vector<D>| {
        // Lattice points sit at (n + 1/2) dp, and move far less than dp / 2 here.
        let z = (x[D - 1] / DP).floor() as i64;
        let k = keep.map_or(0, |a| (x[a] / DP).floor() as i64);
        (z, k)
    };
    let mut rows: std::collections::BTreeMap<(i64, i64), Vec<usize>> = Default::default();
    for i in 0..p.len() {
        if p.kind[i] == ParticleKind::Fluid {
            rows.entry(key(&p.position[i])).or_default().push(i);
        }
    }
    let (mut dv, mut drho): (Real, Real) = (0.0, 0.0);
    for row in rows.values() {
        let first = row[0];
        for &i in row {
            dv = dv.max((p.velocity[i] - p.velocity[first]).norm());
            drho = drho.max((p.density[i] - p.density[first]).abs());
        }
    }
    (dv, drho)
}

#[test]
fn a_shear_flow_uniform_along_a_periodic_x_stays_uniform() {
    // A shear current u(z) over the bed, 48 dp long (an even number of slabs, the last
    // swept apart from the others), 12 dp deep.
    let depth = 12.0 * DP;
    let flow = |x: &Vector<2>| Vector::<2>::new(0.2 * (x[1] / depth), 0.0);
    let p = run(layer::<2>([48, 0], depth, flow), 60, 1e-4);
    let (dv, drho) = row_spread(&p, None);
    // A seam with a missing image gives O(g dt) = 1e-3 m/s at once, and a density far off.
    assert!(dv < 1e-9, "velocity spread along rows {dv:e} m/s");
    assert!(drho < 1e-8, "density spread along rows {drho:e}");
    // The current itself is still there, and the layer has not slumped at any end.
    let top = (0..p.len())
        .filter(|&i| p.kind[i] == ParticleKind::Fluid)
        .map(|i| p.velocity[i].x)
        .fold(0.0, Real::max);
    assert!(top > 0.18, "the current decayed to {top}");
}

#[test]
fn a_narrow_3d_channel_periodic_across_8_dp_stays_uniform_across() {
    // 8 dp across y: less than two supports (2h = 4.2 dp), so a pair is within reach
    // through two images at once; a wave along x, 16 dp long, periodic too (two slabs).
    let depth = 8.0 * DP;
    let length = 16.0 * DP;
    let flow = |x: &Vector<3>| {
        let k = 2.0 * std::f64::consts::PI / length;
        Vector::<3>::new(
            0.1 * (k * x[0]).sin(),
            0.0,
            0.05 * (k * x[0]).cos() * x[2] / depth,
        )
    };
    // With particle shifting, whose sums visit every neighbour from both sides.
    let mut case = layer::<3>([16, 8], depth, flow);
    case.1.shifting = Some(Lind2012Shifting::for_dimension::<3>());
    let p = run(case, 30, 1e-4);
    let (dv, drho) = row_spread(&p, Some(0));
    assert!(dv < 1e-9, "velocity spread across y {dv:e} m/s");
    assert!(drho < 1e-8, "density spread across y {drho:e}");
}

#[test]
fn a_wave_shifted_along_the_period_evolves_shifted() {
    // A current of 0.5 m/s carrying a wave, once as it is and once moved by 0.3 of the
    // period: after 120 steps (the current has carried the particles 0.6 dp, across the
    // seam for the last column) each particle of the second run sits 0.3 L from its
    // twin, with its velocity and density, to round-off.
    let depth = 10.0 * DP;
    let length = 40.0 * DP;
    let shift = 12.0 * DP;
    let k = 2.0 * std::f64::consts::PI / length;
    let plain = layer::<2>([40, 0], depth, |x| {
        Vector::<2>::new(
            0.5 + 0.1 * (k * x[0]).sin(),
            0.05 * (k * x[0]).cos() * x[1] / depth,
        )
    });
    let start: std::collections::HashMap<u32, Real> = (0..plain.0.len())
        .map(|i| (plain.0.id[i], plain.0.position[i].x))
        .collect();
    let mut moved = plain.clone();
    for i in 0..moved.0.len() {
        let x = &mut moved.0.position[i];
        x[0] = (x[0] + shift).rem_euclid(length);
    }
    let (a, b) = (run(plain, 120, 2e-4), run(moved, 120, 2e-4));
    let (mut dx, mut dv, mut drho): (Real, Real, Real) = (0.0, 0.0, 0.0);
    for i in 0..a.len() {
        assert_eq!(a.id[i], b.id[i]);
        let mut gap = b.position[i] - a.position[i];
        gap[0] = (gap[0] - shift + 0.5 * length).rem_euclid(length) - 0.5 * length;
        dx = dx.max(gap.norm());
        dv = dv.max((b.velocity[i] - a.velocity[i]).norm());
        drho = drho.max((b.density[i] - a.density[i]).abs());
    }
    assert!(dx < 1e-10, "positions differ by {dx:e} m");
    assert!(dv < 1e-8, "velocities differ by {dv:e} m/s");
    assert!(drho < 1e-7, "densities differ by {drho:e}");
    // Particles did cross the seam, and came back in at x = 0.
    let crossed = (0..a.len())
        .filter(|&i| {
            a.kind[i] == ParticleKind::Fluid && a.position[i].x < start[&a.id[i]] - 0.5 * length
        })
        .count();
    assert!(crossed >= 5, "{crossed} particles crossed the seam");
}

#[test]
fn periodic_runs_are_bit_identical_on_one_two_and_three_threads() {
    let depth = 10.0 * DP;
    let length = 40.0 * DP;
    let k = 2.0 * std::f64::consts::PI / length;
    let case = || {
        layer::<2>([40, 0], depth, |x| {
            Vector::<2>::new(0.3 * (k * x[0]).sin() + 0.2, 0.05 * (k * x[0]).cos())
        })
    };
    let bits = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let p = pool.install(|| run(case(), 100, 1e-4));
        let mut out: Vec<u64> = Vec::new();
        for i in 0..p.len() {
            out.extend(p.position[i].iter().map(|c| c.to_bits()));
            out.extend(p.velocity[i].iter().map(|c| c.to_bits()));
            out.push(p.density[i].to_bits());
        }
        out
    };
    let one = bits(1);
    assert_eq!(one, bits(2));
    assert_eq!(one, bits(3));
}

/// A current of 1.5 m/s with a wave on it over a bed, 120 dp along a periodic x.
fn periodic_current() -> SimulationBuilder<2> {
    let depth = 10.0 * DP;
    let k = 2.0 * std::f64::consts::PI / (120.0 * DP);
    let (particles, parameters, lo, hi) = layer::<2>([120, 0], depth, |x| {
        Vector::<2>::new(
            1.5 + 0.3 * (k * x[0]).sin(),
            0.1 * (k * x[0]).cos() * x[1] / depth,
        )
    });
    SimulationBuilder::new(particles, parameters, lo, hi)
        .periodic_axes(horizontal::<2>())
        .rebalance_above(1.0)
}

/// The periodic current on 2 and 3 ranks: the ends' halos wrap across the seam (the
/// first rank holds the last slabs, the last rank the first ones; on two ranks each is
/// the other's neighbour on both sides), the first rank sweeps the last slab's rows,
/// particles cross the seam and the ranks' bounds, and the run is the single
/// process's, bit for bit; so is a run checkpointed halfway on 2 ranks and resumed on 3.
#[test]
fn a_periodic_current_on_two_and_three_ranks_gives_the_single_process_bits() {
    use sphwave::checkpoints::Checkpoint;
    const STEPS: u64 = 400;
    let length = 120.0 * DP;
    let mut one = periodic_current().build().unwrap();
    let start: std::collections::HashMap<u32, Real> = (0..one.state().len())
        .map(|i| {
            (
                one.state().particles.id[i],
                one.state().particles.position[i].x,
            )
        })
        .collect();
    let dts = common::step_to(&mut one, STEPS);
    let expected = common::bits(&one.gather_particles().unwrap());
    // The current carried the water past the seam.
    let p = &one.state().particles;
    let crossed = (0..p.len())
        .filter(|&i| {
            p.kind[i] == ParticleKind::Fluid && p.position[i].x < start[&p.id[i]] - 0.5 * length
        })
        .count();
    assert!(crossed >= 10, "{crossed} particles crossed the seam");
    for size in [2, 3] {
        let (many_dts, bits) = common::on_ranks(size, periodic_current, |mut sim| {
            let dts = common::step_to(&mut sim, STEPS);
            (dts, common::bits(&sim.gather_particles().unwrap()))
        });
        assert_eq!(many_dts, dts, "time steps differ on {size} ranks");
        assert!(
            bits == expected,
            "the particles differ between 1 and {size} ranks"
        );
    }
    let half = common::on_ranks(2, periodic_current, |mut sim| {
        common::step_to(&mut sim, STEPS / 2);
        sim.checkpoint(Vec::new()).unwrap().to_bytes().unwrap()
    });
    let (resumed_dts, bits) = common::on_ranks(3, periodic_current, |mut sim| {
        sim.restore(Checkpoint::<2>::from_bytes(&half, "half").unwrap())
            .unwrap();
        let dts = common::step_to(&mut sim, STEPS);
        (dts, common::bits(&sim.gather_particles().unwrap()))
    });
    assert_eq!(
        resumed_dts,
        dts[STEPS as usize / 2..],
        "after resuming on 3"
    );
    assert!(
        bits == expected,
        "the particles after resuming on 3 ranks differ"
    );
}

/// The lane loop reads the rows across the seam (stored as 4-byte indices with image
/// codes) and gives the one-pair loop's bits there too.
#[test]
fn the_lane_loop_gives_the_one_pair_bits_across_the_seam() {
    let run = |pair_loop| {
        let mut sim = periodic_current().build().unwrap();
        sim.set_pair_loop(pair_loop);
        for _ in 0..60 {
            sim.step().unwrap();
        }
        common::bits(&sim.state().particles)
    };
    let reference = run(sphwave::PairLoop::OnePair);
    for pair_loop in [
        sphwave::PairLoop::LanesAvx512,
        sphwave::PairLoop::LanesAvx2,
        sphwave::PairLoop::LanesBaseline,
    ] {
        assert!(reference == run(pair_loop), "{pair_loop:?}");
    }
}
