//! The state is bit-identical whatever the number of threads.

use crate::common;

use common::bits;
use sphwave::{
    SimulationBuilder, boundary_models::BoundaryVelocity, boundary_models::English2022Mdbc,
};
use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes};
use sphwave_core::{Particles, Vector2};

fn run(threads: usize, mdbc: bool) -> (Particles<2>, Vec<u64>, Vec<u64>) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        // About 4,000 particles: enough for the pair sweep to split its slabs into
        // several parallel tasks.
        let (particles, parameters, lo, hi) = common::dam_break(0.005, 0.2, 0.4, 0.8);
        let mut builder = SimulationBuilder::new(particles.clone(), parameters, lo, hi);
        if mdbc {
            // The dam break's tank: inside 0 ..= 0.8 by 0 ..= 0.6 (common::dam_break).
            let shapes = [BodyShape {
                body: common::WALLS,
                shape: BoundaryShape::Container {
                    min: Vector2::zeros(),
                    max: Vector2::new(0.8, 0.6),
                },
            }];
            let ghosts = GhostNodes::from_shapes(&particles, &shapes).unwrap();
            builder =
                builder.boundary_model(English2022Mdbc::new(ghosts, BoundaryVelocity::NoSlip));
        }
        let mut sim = builder.build().unwrap();
        let mut dts = Vec::new();
        for _ in 0..200 {
            dts.push(sim.step().unwrap().dt.to_bits());
        }
        let state = sim.state();
        let rates = state
            .acceleration
            .iter()
            .flat_map(|a| a.iter().map(|c| c.to_bits()))
            .collect();
        (state.particles.clone(), dts, rates)
    })
}

#[test]
fn two_hundred_steps_are_bit_identical_on_one_two_and_three_threads() {
    identical_on_one_two_and_three_threads(false);
}

/// mDBC's ghost-node sums (with no-slip velocities) too.
#[test]
fn mdbc_steps_are_bit_identical_on_one_two_and_three_threads() {
    identical_on_one_two_and_three_threads(true);
}

fn identical_on_one_two_and_three_threads(mdbc: bool) {
    let (p1, dt1, a1) = run(1, mdbc);
    for threads in [2, 3] {
        let (p2, dt2, a2) = run(threads, mdbc);
        assert_eq!(dt1, dt2, "time steps differ on {threads} threads");
        assert_eq!(p1.len(), p2.len());
        assert!(
            bits(&p1) == bits(&p2),
            "particle state differs between 1 and {threads} threads"
        );
        assert!(
            a1 == a2,
            "accelerations differ between 1 and {threads} threads"
        );
    }
}
