//! Every pair loop (the lane loop in each instruction set, the one-pair reference) gives
//! the same bits, in every formulation, in 2D and 3D.

use crate::common;

use sphwave::{PairLoop, SimulationBuilder};
use sphwave_core::{Particles, Real};
use sphwave_fluid::Formulation;

/// Every bit of the particles' positions, velocities and densities.
fn all_bits<const D: usize>(p: &Particles<D>) -> Vec<u64> {
    p.position
        .iter()
        .chain(&p.velocity)
        .flat_map(|x| x.iter().map(|c| c.to_bits()).collect::<Vec<_>>())
        .chain(p.density.iter().map(|d| d.to_bits()))
        .collect()
}

/// A 2D dam break of about 1,000 particles after 100 steps with `pair_loop`.
fn dam_break(formulation: Formulation, pair_loop: PairLoop) -> (Vec<u64>, Real) {
    let (particles, mut parameters, lo, hi) = common::dam_break(0.01, 0.2, 0.4, 0.8);
    parameters.formulation = formulation;
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    sim.set_pair_loop(pair_loop);
    for _ in 0..100 {
        sim.step().unwrap();
    }
    let p = &sim.state().particles;
    (all_bits(p), common::max_fluid_speed(p))
}

#[test]
fn the_lane_loops_give_the_one_pair_loops_bits_in_every_formulation() {
    for formulation in [
        Formulation::default(),
        Formulation::paper(),
        Formulation::dualsphysics(),
        Formulation::riemann(),
    ] {
        let (reference, speed) = dam_break(formulation, PairLoop::OnePair);
        // The column has started to collapse: the pairs' terms are far from rest.
        assert!(speed > 0.1, "{formulation}: fluid speed {speed} m/s");
        for pair_loop in [
            PairLoop::Auto,
            PairLoop::LanesAvx512,
            PairLoop::LanesAvx2,
            PairLoop::LanesBaseline,
        ] {
            assert!(
                reference == dam_break(formulation, pair_loop).0,
                "{formulation}: {pair_loop:?} differs from the one-pair loop"
            );
        }
    }
}

#[test]
fn the_lane_loop_gives_the_one_pair_loops_bits_in_3d() {
    let run = |pair_loop| {
        let (particles, parameters, lo, hi) = common::still_tank::<3>(0.1, 0.1, 0.01, 2, 20.0);
        let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
            .build()
            .unwrap();
        sim.set_pair_loop(pair_loop);
        for _ in 0..30 {
            sim.step().unwrap();
        }
        all_bits(&sim.state().particles)
    };
    let reference = run(PairLoop::OnePair);
    for pair_loop in [PairLoop::LanesAvx512, PairLoop::LanesAvx2] {
        assert!(reference == run(pair_loop), "{pair_loop:?}");
    }
    assert!(reference == run(PairLoop::LanesBaseline));
}
