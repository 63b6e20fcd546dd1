//! A run decomposed over several ranks gives the single-process bits (issue 18): the
//! ranks here are threads of one process ([`InProcessRanks`]), the same code that runs
//! over MPI in `sphwave-mpi`.

use crate::common;

use common::{bits, step_to};
use sphwave::SimulationBuilder;
use sphwave::boundary_models::{BoundaryVelocity, English2022Mdbc};
use sphwave::communicators::{Communicator, InProcessRanks};
use sphwave::fluid::Lind2012Shifting;
use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes};
use sphwave_core::{BodyId, ParticleKind, Particles, Vector};
use std::sync::Arc;

/// About 4,000 particles of a dam break in a 0.8 m tank, 55 slabs across, its column
/// thrown at the far wall at 2 m/s, so that a few hundred steps move it across slabs
/// and ranks.
fn builder() -> SimulationBuilder<2> {
    builder_with(Variant::default())
}

/// The models a test's dam break runs with besides the builder's defaults.
#[derive(Debug, Clone, Copy, Default)]
struct Variant {
    /// Particle shifting.
    shifting: Option<Lind2012Shifting>,
    /// mDBC walls (no-slip) instead of DBC.
    mdbc: bool,
}

/// [`builder`] with the models of `variant`.
fn builder_with(variant: Variant) -> SimulationBuilder<2> {
    let (length, height) = (0.8, 0.4);
    let (mut particles, mut parameters, lo, hi) = common::dam_break(0.005, 0.2, height, length);
    parameters.shifting = variant.shifting;
    for i in 0..particles.len() {
        if particles.kind[i] == ParticleKind::Fluid {
            particles.velocity[i] = Vector::<2>::new(2.0, 0.0);
        }
    }
    let builder = SimulationBuilder::new(particles.clone(), parameters, lo, hi);
    if !variant.mdbc {
        return builder;
    }
    // The tank of `common::dam_break`: its walls are body 1.
    let shapes = [BodyShape {
        body: BodyId(1),
        shape: BoundaryShape::Container {
            min: Vector::<2>::zeros(),
            max: Vector::<2>::new(length, 1.5 * height),
        },
    }];
    let ghosts = GhostNodes::from_shapes(&particles, &shapes).unwrap();
    builder.boundary_model(English2022Mdbc::new(ghosts, BoundaryVelocity::NoSlip))
}

/// What one run gives: every step's dt bits and the final particles in the
/// single-process order, with each rank's count of own particles at the start and at
/// the end, and how often its slab bounds moved.
struct Outcome {
    dts: Vec<u64>,
    particles: Particles<2>,
    owned: Vec<(usize, usize)>,
    rebalances: u64,
}

const STEPS: usize = 600;

fn run_single() -> Outcome {
    run_single_with(Variant::default(), STEPS)
}

fn run_single_with(variant: Variant, steps: usize) -> Outcome {
    let mut sim = builder_with(variant).build().unwrap();
    let dts = (0..steps)
        .map(|_| sim.step().unwrap().dt.to_bits())
        .collect();
    Outcome {
        dts,
        particles: sim.gather_particles().unwrap(),
        owned: Vec::new(),
        rebalances: 0,
    }
}

fn run_ranks(size: usize) -> Outcome {
    run_ranks_with(size, Variant::default(), STEPS)
}

fn run_ranks_with(size: usize, variant: Variant, steps: usize) -> Outcome {
    let ranks = InProcessRanks::new(size);
    let outcomes: Vec<Outcome> = std::thread::scope(|s| {
        let handles: Vec<_> = ranks
            .into_iter()
            .map(|comm| {
                s.spawn(move || {
                    let comm: Arc<dyn Communicator> = Arc::new(comm);
                    let mut sim = builder_with(variant)
                        .communicator(comm)
                        .rebalance_above(1.0)
                        .build()
                        .unwrap();
                    sim.step().unwrap();
                    let first = sim.owned().len();
                    let mut dts = vec![sim.state().time.to_bits()];
                    for _ in 1..steps {
                        dts.push(sim.step().unwrap().dt.to_bits());
                    }
                    let last = sim.owned().len();
                    Outcome {
                        dts,
                        particles: sim.gather_particles().unwrap(),
                        owned: vec![(first, last)],
                        rebalances: sim.rebalances(),
                    }
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut whole = outcomes.into_iter();
    let mut first = whole.next().unwrap();
    for other in whole {
        assert_eq!(other.dts, first.dts, "the ranks took different time steps");
        assert!(bits(&other.particles) == bits(&first.particles));
        first.owned.extend(other.owned);
        first.rebalances = first.rebalances.max(other.rebalances);
    }
    first
}

#[test]
fn a_dam_break_on_two_and_three_ranks_gives_the_single_process_bits() {
    let one = run_single();
    for size in [2, 3] {
        let many = run_ranks(size);
        // The first dt is the first step's (time = dt after one step).
        assert_eq!(many.dts[0], one.dts[0]);
        assert_eq!(many.dts, one.dts, "time steps differ on {size} ranks");
        assert_eq!(many.particles.len(), one.particles.len());
        assert!(
            bits(&many.particles) == bits(&one.particles),
            "the particles differ between 1 and {size} ranks"
        );
        // The run did exercise the decomposition: every rank owned particles, the
        // water moved between ranks, and the bounds moved to follow it.
        eprintln!(
            "{size} ranks: own particles (first step, last) {:?}, rebalances {}",
            many.owned, many.rebalances
        );
        assert!(many.owned.iter().all(|&(a, b)| a > 0 && b > 0));
        assert!(many.owned.iter().any(|&(a, b)| a != b));
        assert!(many.rebalances > 0);
    }
}

/// Particle shifting on ranks: each rank shifts its own particles from gradients that
/// its halo copies take from their owners, so the run is the single process's, bit for
/// bit; and the shifting did move particles (the run differs from one without it).
#[test]
fn a_dam_break_with_particle_shifting_on_two_and_three_ranks_gives_the_single_process_bits() {
    const SHIFTED_STEPS: usize = 300;
    let shifted = Variant {
        shifting: Some(Lind2012Shifting::for_dimension::<2>()),
        ..Variant::default()
    };
    let one = run_single_with(shifted, SHIFTED_STEPS);
    let plain = run_single_with(Variant::default(), SHIFTED_STEPS);
    assert!(
        bits(&one.particles) != bits(&plain.particles),
        "shifting changed nothing"
    );
    for size in [2, 3] {
        let many = run_ranks_with(size, shifted, SHIFTED_STEPS);
        assert_eq!(many.dts, one.dts, "time steps differ on {size} ranks");
        assert!(
            bits(&many.particles) == bits(&one.particles),
            "the shifted particles differ between 1 and {size} ranks"
        );
        assert!(many.owned.iter().any(|&(a, b)| a != b));
    }
}

/// mDBC on ranks (no-slip walls, so the velocities the walls show the fluid cross the
/// ranks too): each rank sets its own wall particles' densities and velocities from
/// their ghost nodes, whose fluid its halos, three slabs deep here, hold; the halo
/// copies take their owners' values; the run is the single process's, bit for bit,
/// and differs from the DBC run.
#[test]
fn a_dam_break_with_mdbc_walls_on_two_and_three_ranks_gives_the_single_process_bits() {
    const MDBC_STEPS: usize = 300;
    let mdbc = Variant {
        mdbc: true,
        ..Variant::default()
    };
    let one = run_single_with(mdbc, MDBC_STEPS);
    let dbc = run_single_with(Variant::default(), MDBC_STEPS);
    assert!(
        bits(&one.particles) != bits(&dbc.particles),
        "mDBC changed nothing"
    );
    let sim = builder_with(mdbc).build().unwrap();
    let reach = sim.forces().boundary_model().reach();
    let halo = sphwave::decompositions::halo_slabs(sim.forces().grid(), reach);
    assert_eq!(halo, 3, "the ghost nodes reach {reach} m");
    for size in [2, 3] {
        let many = run_ranks_with(size, mdbc, MDBC_STEPS);
        assert_eq!(many.dts, one.dts, "time steps differ on {size} ranks");
        assert!(
            bits(&many.particles) == bits(&one.particles),
            "the mDBC particles differ between 1 and {size} ranks"
        );
        assert!(many.owned.iter().any(|&(a, b)| a != b));
    }
}

/// The files in `dir`, by name.
fn names_in(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn a_checkpoint_written_in_pieces_on_two_ranks_resumes_bit_for_bit_on_one_and_on_three() {
    use sphwave::checkpoints::Checkpoint;
    const HALF: u64 = (STEPS / 2) as u64;
    let one = run_single();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dam.checkpoint");
    let checkpoint_at_half = |size: usize| {
        common::on_ranks(size, builder, |mut sim| {
            step_to(&mut sim, HALF);
            if size == 2 {
                sim.write_checkpoint(&path, b"runner".to_vec()).unwrap();
            }
            sim.checkpoint(b"runner".to_vec())
                .unwrap()
                .to_bytes()
                .unwrap()
        })
    };
    // The gathered checkpoint is the one process's, byte for byte, and so is the one
    // assembled from the two ranks' pieces, which no rank gathered.
    let bytes = checkpoint_at_half(2);
    assert!(
        bytes == checkpoint_at_half(1),
        "2 ranks' checkpoint differs from 1's"
    );
    assert_eq!(
        names_in(dir.path()),
        [
            "dam.checkpoint",
            "dam.checkpoint.step300.rank0-of-2",
            "dam.checkpoint.step300.rank1-of-2"
        ]
    );
    let manifest = std::fs::read_to_string(&path).unwrap();
    assert!(
        manifest.contains("sphwave checkpoint manifest"),
        "{manifest}"
    );
    let assembled = Checkpoint::<2>::read(&path).unwrap();
    assert!(
        assembled.to_bytes().unwrap() == bytes,
        "the pieces assembled differ from the one process's checkpoint"
    );
    for size in [1, 3] {
        let (dts, particles) = common::on_ranks(size, builder, |mut sim| {
            sim.restore(Checkpoint::read(&path).unwrap()).unwrap();
            let dts = step_to(&mut sim, STEPS as u64);
            (dts, sim.gather_particles().unwrap())
        });
        assert_eq!(
            dts,
            one.dts[HALF as usize..],
            "time steps after resuming on {size}"
        );
        assert!(
            bits(&particles) == bits(&one.particles),
            "the particles after resuming on {size} rank(s) differ from the uninterrupted run's"
        );
    }
    // A later checkpoint on 3 ranks replaces the 2 ranks' pieces; one process's, all.
    common::on_ranks(3, builder, |mut sim| {
        sim.restore(Checkpoint::read(&path).unwrap()).unwrap();
        step_to(&mut sim, HALF + 1);
        sim.write_checkpoint(&path, Vec::new()).unwrap();
    });
    assert_eq!(names_in(dir.path()).len(), 4, "{:?}", names_in(dir.path()));
    assert!(names_in(dir.path()).iter().all(|n| !n.contains("of-2")));
    common::on_ranks(1, builder, |mut sim| {
        sim.restore(Checkpoint::read(&path).unwrap()).unwrap();
        sim.write_checkpoint(&path, Vec::new()).unwrap();
    });
    assert_eq!(names_in(dir.path()), ["dam.checkpoint"]);
    assert_eq!(
        Checkpoint::<2>::read(&path).unwrap().state.step,
        HALF + 1,
        "the one process's file holds the 3 ranks' step"
    );
}
