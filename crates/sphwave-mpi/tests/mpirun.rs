//! The decomposed dam break under `mpirun` on 2 and 3 ranks, with 1 and 2 threads per
//! rank, against one process, bit for bit (`sphwave-mpi-check`). Needs Open MPI's
//! `mpirun` on the PATH (Debian: `openmpi-bin`); `--oversubscribe` lets 3 ranks share
//! 2 cores.
#![cfg(feature = "mpi")]

use std::process::Command;

fn mpirun(ranks: usize, threads: usize) -> String {
    let out = Command::new("mpirun")
        .args(["--oversubscribe", "-np", &ranks.to_string()])
        .arg(env!("CARGO_BIN_EXE_sphwave-mpi-check"))
        .args(["--steps", "400"])
        .env("RAYON_NUM_THREADS", threads.to_string())
        // Open MPI refuses root without these (CI runs as root).
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .output()
        .expect("mpirun (Open MPI's, on the PATH) runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "mpirun -np {ranks} with {threads} threads: {}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn two_and_three_ranks_give_the_single_process_bits() {
    for (ranks, threads) in [(2, 1), (3, 1), (2, 2)] {
        let report = mpirun(ranks, threads);
        eprint!("{report}");
        assert!(report.contains(&format!("{ranks} ranks x {threads} threads")));
        assert!(report.contains("time steps bit-identical, particles bit-identical"));
        // The bounds moved to follow the water (the check rebalances at every rebuild
        // that improves the split).
        assert!(!report.contains(" 0 rebalances"), "{report}");
    }
}
