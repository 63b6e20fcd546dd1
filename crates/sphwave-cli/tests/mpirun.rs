//! `mpirun -np N sphwave run` (issue 18): the small flume on 2 and 3 MPI ranks writes
//! the files of the run on one process, byte for byte, and a run stopped on 2 ranks
//! resumes on 3 to the same bytes (its checkpoint written in one piece per rank); a
//! floating box with particle shifting does too.
//! Needs the `mpi` feature and Open MPI's `mpirun` on the PATH (`--oversubscribe` lets
//! 3 ranks share 2 cores).
#![cfg(feature = "mpi")]

mod common;

use common::{assert_same, checkpoint_pieces, files};
use std::path::Path;
use std::process::Command;

const SMALL: &str = include_str!("restarts_small.toml");
const FLOATING: &str = include_str!("floating_small.toml");

/// `sphwave args...`, under `mpirun -np ranks` when ranks > 1; its stdout.
fn sphwave(ranks: usize, args: &[&str]) -> String {
    let bin = env!("CARGO_BIN_EXE_sphwave");
    let mut command = if ranks > 1 {
        let mut c = Command::new("mpirun");
        c.args(["--oversubscribe", "-np", &ranks.to_string(), bin]);
        c
    } else {
        Command::new(bin)
    };
    let out = command
        .args(args)
        .args(["--threads", "1"])
        // Open MPI refuses root without these (CI runs as root).
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .output()
        .expect("mpirun (Open MPI's, on the PATH) runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{ranks} ranks, {args:?}: {}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn mpirun_on_two_and_three_ranks_writes_the_one_process_bytes_and_resumes_across_counts() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("small.toml");
    std::fs::write(&case, SMALL.replace("t_end = 3.0", "t_end = 0.3")).unwrap();
    let case = case.display().to_string();
    let out = |name: &str| dir.path().join(name).display().to_string();
    let report = sphwave(1, &["run", &case, "--out", &out("one")]);
    assert!(report.contains("steps in"), "{report}");
    let expected = files(Path::new(&out("one")));
    for ranks in [2, 3] {
        let name = format!("ranks{ranks}");
        let printed = sphwave(ranks, &["run", &case, "--out", &out(&name)]);
        // Rank 0 alone reports.
        assert_eq!(printed.matches("steps in").count(), 1, "{printed}");
        assert_same(&expected, &files(Path::new(&out(&name))), &name);
        // The checkpoint in one piece per rank, beside its manifest.
        assert_eq!(checkpoint_pieces(Path::new(&out(&name))).len(), ranks);
    }
    let steps: u64 = report
        .split(" steps in")
        .next()
        .and_then(|s| s.rsplit(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap();
    let half = (steps / 2).to_string();
    let stopped = sphwave(
        2,
        &[
            "run",
            &case,
            "--out",
            &out("resumed"),
            "--stop-after-steps",
            &half,
        ],
    );
    assert!(stopped.contains("--resume"), "{stopped}");
    sphwave(3, &["run", &case, "--resume", &out("resumed")]);
    assert_same(
        &expected,
        &files(Path::new(&out("resumed"))),
        "2 ranks, then 3",
    );
}

/// A floating box with particle shifting on, and one with mDBC walls and box: on 2 and
/// 3 ranks the body's loads are gathered over the ranks, the shifting's gradients and
/// the mDBC boundary values cross them (mDBC's halos three slabs deep), and the files
/// are the one process's, byte for byte.
#[test]
fn mpirun_moves_a_floating_box_with_shifting_or_mdbc_as_one_process_does() {
    for (variant, physics) in [
        ("shifting", "shifting = \"lind2012\""),
        ("mdbc", "boundary = \"mdbc\""),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let case = dir.path().join("float.toml");
        let text = FLOATING.replace("coefsound = 10.0", &format!("coefsound = 10.0\n{physics}"));
        assert!(text.contains(physics));
        std::fs::write(&case, text).unwrap();
        let case = case.display().to_string();
        let out = |name: &str| dir.path().join(name).display().to_string();
        sphwave(1, &["run", &case, "--out", &out("one")]);
        let expected = files(Path::new(&out("one")));
        assert!(expected.keys().any(|k| k.ends_with("_motion.csv")));
        for ranks in [2, 3] {
            let name = format!("{variant}-ranks{ranks}");
            sphwave(ranks, &["run", &case, "--out", &out(&name)]);
            assert_same(&expected, &files(Path::new(&out(&name))), &name);
        }
    }
}

/// A column of water collapsing across the seam of a periodic x (a bed only): on 2 and
/// 3 ranks the end ranks' halos wrap across the seam (on 2 ranks each rank is the
/// other's neighbour on both sides, the two directions told apart by their tags), and
/// the files are the one process's, byte for byte.
#[test]
fn mpirun_runs_a_periodic_collapse_across_the_seam_as_one_process_does() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("seam.toml");
    std::fs::write(
        &case,
        r#"name = "seam"
[domain]
min = [0.0, -0.1]
max = [1.2, 0.6]
periodic = ["x"]
[physics]
dp = 0.01
coefsound = 20.0
[[fluid]]
min = [0.9, 0.0]
max = [1.2, 0.3]
[tank]
min = [0.0, 0.0]
max = [1.2, 0.5]
[[gauge]]
name = "seam"
x = 0.0
[[load]]
name = "bed"
body = "tank"
area = 1.2
[output]
t_end = 0.25
sample_interval = 0.01
frame_interval = 0.125
"#,
    )
    .unwrap();
    let case = case.display().to_string();
    let out = |name: &str| dir.path().join(name).display().to_string();
    sphwave(1, &["run", &case, "--out", &out("one")]);
    let expected = files(Path::new(&out("one")));
    assert!(expected.keys().any(|k| k.ends_with("_gauges.csv")));
    for ranks in [2, 3] {
        let name = format!("ranks{ranks}");
        sphwave(ranks, &["run", &case, "--out", &out(&name)]);
        assert_same(&expected, &files(Path::new(&out(&name))), &name);
    }
}
