//! Checkpoints: a run of 2N steps straight and one of N steps, a checkpoint written and
//! read back into a freshly built simulation, and N more give the same bits; damaged
//! checkpoints are refused, and so are manifests of damaged, missing or misplaced
//! pieces.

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
    builder().build().unwrap()
}

fn builder() -> SimulationBuilder<2> {
    let (particles, parameters, lo, hi) = common::dam_break(0.02, 0.2, 0.3, 0.8);
    SimulationBuilder::new(particles, parameters, lo, hi)
}

#[test]
fn a_manifest_of_damaged_missing_or_misplaced_pieces_is_refused() {
    use sphwave::communicators::{Communicator, InProcessRanks};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.checkpoint");
    std::thread::scope(|s| {
        for comm in InProcessRanks::new(2) {
            let path = &path;
            s.spawn(move || {
                let comm: std::sync::Arc<dyn Communicator> = std::sync::Arc::new(comm);
                let mut sim = builder().communicator(comm).build().unwrap();
                for _ in 0..5 {
                    sim.step().unwrap();
                }
                sim.write_checkpoint(path, Vec::new()).unwrap();
            });
        }
    });
    // A piece of a later write that stopped before its manifest changes nothing.
    let orphan = dir.path().join("run.checkpoint.step9.rank0-of-2");
    std::fs::write(&orphan, b"half a piece").unwrap();
    assert_eq!(Checkpoint::<2>::read(&path).unwrap().state.step, 5);
    let refused = |what: &str| {
        let err = Checkpoint::<2>::read(&path).unwrap_err().to_string();
        assert!(err.contains(what), "{err} does not say {what}");
        err
    };
    let piece = dir.path().join("run.checkpoint.step5.rank1-of-2");
    let good = std::fs::read(&piece).unwrap();
    let mut flipped = good.clone();
    flipped[40] ^= 1;
    std::fs::write(&piece, &flipped).unwrap();
    let err = refused("is not the piece that");
    assert!(err.contains("rank1-of-2"), "{err}");
    std::fs::remove_file(&piece).unwrap();
    let err = refused("rank1-of-2");
    assert!(err.contains("I/O error"), "{err}");
    std::fs::write(&piece, &good).unwrap();
    let manifest = std::fs::read_to_string(&path).unwrap();
    let edit = |from: &str, to: &str| {
        assert!(manifest.contains(from), "{manifest}");
        std::fs::write(&path, manifest.replace(from, to)).unwrap();
    };
    edit(
        "\"run.checkpoint.step5.rank1",
        "\"../run.checkpoint.step5.rank1",
    );
    refused("is not a plain file name");
    edit("pieces", "parts");
    refused("its manifest does not parse");
    edit("dimension = 2", "dimension = 3");
    refused("a 3D checkpoint, not 2D");
    std::fs::write(&path, &manifest).unwrap();
    let err = Checkpoint::<3>::read(&path).unwrap_err().to_string();
    assert!(err.contains("a 2D checkpoint, not 3D"), "{err}");
    assert_eq!(Checkpoint::<2>::read(&path).unwrap().state.step, 5);
    // One process's checkpoint at the same path removes every piece, and only pieces.
    let notes = dir.path().join("run.checkpoint.step-notes.txt");
    std::fs::write(&notes, b"mine").unwrap();
    build().write_checkpoint(&path, Vec::new()).unwrap();
    assert!(!orphan.exists() && !piece.exists() && notes.exists());
    assert_eq!(Checkpoint::<2>::read(&path).unwrap().state.step, 0);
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

/// The checkpoint a run streams to its file from its own arrays
/// (`Simulation::write_checkpoint`, no copy of the state) is, byte for byte, the one
/// built as a copy (`Simulation::checkpoint`), and reads back to it.
#[test]
fn a_streamed_checkpoint_is_the_copied_one_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.checkpoint");
    let mut sim = build();
    for _ in 0..30 {
        sim.step().unwrap();
    }
    sim.write_checkpoint(&path, b"the runner's own".to_vec())
        .unwrap();
    let copied = sim.checkpoint(b"the runner's own".to_vec()).unwrap();
    let written = std::fs::read(&path).unwrap();
    assert!(written == copied.to_bytes().unwrap());
    let back = Checkpoint::<2>::read(&path).unwrap();
    assert_eq!(back.state.particles, copied.state.particles);
    assert_eq!(back.extra, copied.extra);
}
