//! Checks under `mpirun` that a decomposed run gives the single-process bits: every
//! rank steps a dam break (about 4,000 particles, its column thrown at the far wall at
//! 2 m/s so that particles migrate and the slab bounds move) over MPI's world, the
//! whole state is gathered, and rank 0 steps the same case alone and compares every
//! time step and every particle's position, velocity, density and pressure bit for
//! bit. Before that, every rank checks what MPI's halo exchange with the two
//! neighbours and its all-gather deliver against what each sender sent (empty buffers
//! and 100 kB ones among them). Exit status 0 when all agree, 1 when anything
//! differs, 2 on a bad argument or a failed run.
//!
//! `mpirun -np 3 sphwave-mpi-check [--steps 600] [--rebalance-above 1.0]`

use sphwave::SimulationBuilder;
use sphwave::communicators::{Communicator, neighbours};
use sphwave::parameters::Parameters;
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{BodyId, ParticleKind, Particles, Real, Vector};
use sphwave_fluid::{EquationOfState, Tait};
use std::process::ExitCode;
use std::sync::Arc;

/// The options: steps to run and the rebalancing ratio.
struct Options {
    steps: usize,
    rebalance_above: Real,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut options = Options {
        steps: 600,
        rebalance_above: 1.0,
    };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let value = it.next().ok_or(format!("{flag} needs a value"))?;
        let bad = |e: &dyn std::fmt::Display| format!("{flag} {value}: {e}");
        match flag.as_str() {
            "--steps" => options.steps = value.parse().map_err(|e| bad(&e))?,
            "--rebalance-above" => options.rebalance_above = value.parse().map_err(|e| bad(&e))?,
            _ => {
                return Err(format!(
                    "unknown option {flag} (--steps, --rebalance-above)"
                ));
            }
        }
    }
    Ok(options)
}

/// The dam break of `crates/sphwave/tests/decomposition.rs`: a 0.2 m x 0.4 m column
/// at dp = 5 mm in a 0.8 m tank with two wall layers, thrown at 2 m/s.
fn builder() -> Result<SimulationBuilder<2>, sphwave_core::Error> {
    let (dp, width, height, length) = (0.005, 0.2, 0.4, 0.8);
    let lattice = Lattice::new(dp)?;
    let parameters = Parameters::new(dp);
    let c0 = parameters.reference_sound_speed(height)?;
    let eos = Tait::new(parameters.rho0, c0)?;
    let mut particles = lattice.fluid_block(
        Vector::<2>::zeros(),
        Vector::<2>::new(width, height),
        height,
        parameters.gravity,
        &eos,
        BodyId(0),
    )?;
    for v in &mut particles.velocity {
        *v = Vector::<2>::new(2.0, 0.0);
    }
    particles.append(&lattice.tank_walls(
        Vector::<2>::zeros(),
        Vector::<2>::new(length, 1.5 * height),
        2,
        TankFaces::open_top(),
        eos.reference_density(),
        BodyId(1),
    ));
    let lo = Vector::<2>::new(-0.1, -0.1);
    let hi = Vector::<2>::new(length + 0.1, 3.0 * height);
    Ok(SimulationBuilder::new(particles, parameters, lo, hi))
}

/// The buffer rank `from` sends in round `round` towards `to` (an index: the rank, or
/// for the neighbour exchange the receiving side's rank): empty in one round of three,
/// 100 kB in another, a few bytes otherwise, its bytes naming sender and receiver.
fn message(round: usize, from: usize, to: usize) -> Vec<u8> {
    let len = match (round + from + to) % 3 {
        0 => 0,
        1 => 100_000,
        _ => 5,
    };
    (0..len).map(|k| (k + 7 * from + 13 * to) as u8).collect()
}

/// Checks `exchange_with_neighbours` (open and cyclic) and `all_gather` over three
/// rounds: every rank receives exactly what its neighbours, and every rank, sent it.
fn check_primitives(comm: &dyn Communicator) -> Result<(), String> {
    let (me, size) = (comm.rank(), comm.size());
    for round in 0..3 {
        for cyclic in [false, true] {
            let (to_left, to_right) = neighbours(me, size, cyclic);
            // Addressed by the receiving side: `2 r` from r's right, `2 r + 1` from its left.
            let (left, right) = comm.exchange_with_neighbours(
                message(round, me, to_left.map_or(0, |l| 2 * l)),
                message(round, me, to_right.map_or(0, |r| 2 * r + 1)),
                cyclic,
            );
            let from_left = to_left.map_or(Vec::new(), |l| message(round, l, 2 * me + 1));
            let from_right = to_right.map_or(Vec::new(), |r| message(round, r, 2 * me));
            if left != from_left || right != from_right {
                return Err(format!(
                    "round {round} (cyclic {cyclic}): the neighbour exchange delivered {} and \
                     {} bytes, not {} and {}",
                    left.len(),
                    right.len(),
                    from_left.len(),
                    from_right.len()
                ));
            }
        }
        let all = comm.all_gather(message(round, me, size));
        let expected: Vec<Vec<u8>> = (0..size).map(|r| message(round, r, size)).collect();
        if all != expected {
            return Err(format!(
                "round {round}: the all-gather delivered other bytes"
            ));
        }
    }
    Ok(())
}

/// Every step's dt bits and the final particles, in the single-process order.
fn run(
    comm: Option<Arc<dyn Communicator>>,
    options: &Options,
) -> Result<(Vec<u64>, Particles<2>, u64), sphwave_core::Error> {
    let mut builder = builder()?.rebalance_above(options.rebalance_above);
    if let Some(comm) = comm {
        builder = builder.communicator(comm);
    }
    let mut sim = builder.build()?;
    let mut dts = Vec::with_capacity(options.steps);
    for _ in 0..options.steps {
        dts.push(sim.step()?.dt.to_bits());
    }
    Ok((dts, sim.gather_particles()?, sim.rebalances()))
}

/// The bits of every particle's position, velocity, density, pressure and id.
fn bits(p: &Particles<2>) -> Vec<u64> {
    (0..p.len())
        .flat_map(|i| {
            let x = p.position[i].iter().chain(p.velocity[i].iter());
            x.map(|c| c.to_bits())
                .chain([p.density[i].to_bits(), p.pressure[i].to_bits()])
                .chain([u64::from(p.id[i])])
                .collect::<Vec<_>>()
        })
        .collect()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let options = match parse(&args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("sphwave-mpi-check: {e}");
            return ExitCode::from(2);
        }
    };
    let (_universe, world) = match sphwave_mpi::initialize() {
        Ok(w) => w,
        Err(e) => {
            eprintln!("sphwave-mpi-check: {e}");
            return ExitCode::from(2);
        }
    };
    let world: Arc<dyn Communicator> = Arc::new(world);
    let (rank, size) = (world.rank(), world.size());
    if let Err(e) = check_primitives(world.as_ref()) {
        eprintln!("sphwave-mpi-check: rank {rank}: {e}");
        return ExitCode::from(1);
    }
    let threads = rayon::current_num_threads();
    let many = match run(Some(world), &options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("sphwave-mpi-check: rank {rank}: {e}");
            return ExitCode::from(2);
        }
    };
    if rank != 0 {
        return ExitCode::SUCCESS;
    }
    let one = match run(None, &options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("sphwave-mpi-check: the single-process run: {e}");
            return ExitCode::from(2);
        }
    };
    let fluid = one
        .1
        .kind
        .iter()
        .filter(|&&k| k == ParticleKind::Fluid)
        .count();
    let same_dt = many.0 == one.0;
    let same_particles = bits(&many.1) == bits(&one.1);
    println!(
        "{size} ranks x {threads} threads, {} steps, {} particles ({fluid} fluid), \
         {} rebalances: time steps {}, particles {}",
        options.steps,
        one.1.len(),
        many.2,
        if same_dt { "bit-identical" } else { "DIFFER" },
        if same_particles {
            "bit-identical"
        } else {
            "DIFFER"
        },
    );
    if same_dt && same_particles {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
