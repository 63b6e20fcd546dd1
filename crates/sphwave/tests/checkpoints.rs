//! Checkpoints: a run of 2N steps straight and one of N steps, a checkpoint written and
//! read back into a freshly built simulation, and N more give the same bits; damaged
//! checkpoints are refused.

use crate::common;

use sphwave::{SimulationBuilder, checkpoints::Checkpoint};

fn build() -> sphwave::Simulation<
    2,
    sphwave::kernels::WendlandC2<2>,
    sphwave::fluid::Tait,
    sphwave::fluid::MonaghanArtificial,
    sphwave::fluid::Fourtakas2019,
    sphwave::integrators::Symplectic,
> {
    let (particles, parameters, lo, hi) = common::dam_break(0.02, 0.2, 0.3, 0.8);
    SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap()
}

#[test]
fn a_restored_run_is_bit_identical_to_an_uninterrupted_one() {
    let n = 150;
    let mut straight = build();
    for _ in 0..2 * n {
        straight.step().unwrap();
    }
    let mut first = build();
    for _ in 0..n {
        first.step().unwrap();
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.ckpt");
    first
        .checkpoint(b"observers".to_vec())
        .unwrap()
        .write(&path)
        .unwrap();
    drop(first);
    let checkpoint = Checkpoint::<2>::read(&path).unwrap();
    assert_eq!(checkpoint.extra, b"observers");
    let mut resumed = build();
    resumed.restore(checkpoint).unwrap();
    for _ in 0..n {
        resumed.step().unwrap();
    }
    let (a, b) = (straight.state(), resumed.state());
    assert!(
        straight.forces().rebuilds() > 2,
        "the grid must have been rebuilt on the way"
    );
    assert_eq!(a.step, b.step);
    assert_eq!(a.time.to_bits(), b.time.to_bits());
    assert_eq!(a.particles, b.particles);
    assert_eq!(a.acceleration, b.acceleration);
    assert_eq!(a.density_rate, b.density_rate);
    assert_eq!(straight.forces().rebuilds(), resumed.forces().rebuilds());
}

#[test]
fn damaged_checkpoints_are_refused() {
    let mut sim = build();
    for _ in 0..5 {
        sim.step().unwrap();
    }
    let bytes = sim.checkpoint(Vec::new()).unwrap().to_bytes().unwrap();
    let refused = |b: &[u8], what: &str| {
        let err = Checkpoint::<2>::from_bytes(b, "x.ckpt")
            .unwrap_err()
            .to_string();
        assert!(err.contains(what), "{err} does not say {what}");
    };
    // Truncated anywhere.
    for cut in [0, 7, 20, 100, bytes.len() / 2, bytes.len() - 1] {
        assert!(Checkpoint::<2>::from_bytes(&bytes[..cut], "x.ckpt").is_err());
    }
    refused(&bytes[..bytes.len() - 9], "truncated");
    // A flipped bit in the payload.
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x10;
    refused(&flipped, "checksum");
    // Another format version.
    let mut other = bytes.clone();
    other[8] = other[8].wrapping_add(1);
    refused(&other, "format version");
    // Another dimension.
    assert!(
        Checkpoint::<3>::from_bytes(&bytes, "x.ckpt")
            .unwrap_err()
            .to_string()
            .contains("2D")
    );
    refused(
        b"not a checkpoint at all, just some text here",
        "not a sphwave checkpoint",
    );
    // A checkpoint of another case is refused by the simulation.
    let (particles, parameters, lo, hi) = common::dam_break(0.02, 0.3, 0.3, 0.8);
    let mut other_case = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    let ck = Checkpoint::<2>::from_bytes(&bytes, "x.ckpt").unwrap();
    assert!(other_case.restore(ck).is_err());
}
