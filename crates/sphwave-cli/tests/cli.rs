//! The `sphwave` binary: exit codes and messages, `--force`, SIGINT with a checkpoint
//! and `--resume` to the same bytes, and I/O errors reported.

use std::path::Path;
use std::process::Command;

const SMALL: &str = include_str!("restarts_small.toml");

fn sphwave(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(args)
        .env("RUST_BACKTRACE", "0")
        .output()
        .unwrap()
}

fn write_case(dir: &Path, text: &str) -> String {
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// An input error is a message, not a crash: with `RUST_BACKTRACE=1`, as on many a Rust
/// developer's machine, `sphwave check` on a tank that does not fit its domain prints
/// the one-line error and no backtrace (anyhow's report from `main` added some twenty
/// frames); an error's backtrace comes only on request, with `RUST_LIB_BACKTRACE=1`.
#[test]
fn an_input_error_prints_no_backtrace_under_rust_backtrace() {
    let dir = tempfile::tempdir().unwrap();
    let bad = write_case(
        dir.path(),
        &SMALL.replace("[tank]\nmin = [-0.1", "[tank]\nmin = [-9.0"),
    );
    assert_ne!(
        std::fs::read_to_string(&bad).unwrap(),
        SMALL,
        "the test's edit took"
    );
    let check = |vars: &[(&str, &str)]| {
        let mut command = Command::new(env!("CARGO_BIN_EXE_sphwave"));
        command
            .args(["check", &bad])
            .env_remove("RUST_LIB_BACKTRACE");
        for (k, v) in vars {
            command.env(k, v);
        }
        command.output().unwrap()
    };
    let out = check(&[("RUST_BACKTRACE", "1")]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("Error: ") && err.contains("tank.max") && err.contains("case.toml:"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(!err.contains("backtrace"), "{err}");
    let asked = check(&[("RUST_BACKTRACE", "1"), ("RUST_LIB_BACKTRACE", "1")]);
    let err = String::from_utf8_lossy(&asked.stderr);
    assert!(err.contains("Stack backtrace:"), "{err}");
}

#[test]
fn check_reports_the_case_and_refuses_a_bad_file_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), SMALL);
    let ok = sphwave(&["check", &case]);
    assert!(ok.status.success());
    let text = String::from_utf8_lossy(&ok.stdout);
    assert!(
        text.contains("particles") && text.contains("first dt") && text.contains("memory"),
        "{text}"
    );
    let bad = write_case(dir.path(), &SMALL.replace("dp = 0.05", "dp = -0.05"));
    let out = sphwave(&["check", &bad]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("physics.dp") && err.contains("case.toml:"),
        "{err}"
    );
}

#[test]
fn an_existing_run_is_not_overwritten_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), &SMALL.replace("t_end = 3.0", "t_end = 0.1"));
    let out = dir.path().join("out").display().to_string();
    assert!(sphwave(&["run", &case, "--out", &out]).status.success());
    let again = sphwave(&["run", &case, "--out", &out]);
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    assert!(
        sphwave(&["run", &case, "--out", &out, "--force"])
            .status
            .success()
    );
}

#[test]
fn an_output_folder_that_cannot_be_made_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), &SMALL.replace("t_end = 3.0", "t_end = 0.1"));
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let out = blocker.join("out").display().to_string();
    let r = sphwave(&["run", &case, "--out", &out]);
    assert!(!r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("file/out"));
}

/// SIGINT mid-run: a checkpoint, a non-zero exit that says how to go on; `--resume`
/// then ends with the same bytes as a run never interrupted.
#[cfg(unix)]
#[test]
fn sigint_checkpoints_and_resume_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), SMALL);
    let straight = dir.path().join("straight").display().to_string();
    assert!(
        sphwave(&["run", &case, "--out", &straight])
            .status
            .success()
    );
    let cut = dir.path().join("cut").display().to_string();
    let child = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", &case, "--out", &cut])
        .env("RUST_BACKTRACE", "0")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the run to be under way (its first frame), then interrupt it.
    let frame = Path::new(&cut).join("frames").join("small.pvd");
    for _ in 0..200 {
        if frame.exists() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    assert!(
        Command::new("kill")
            .args(["-INT", &child.id().to_string()])
            .status()
            .unwrap()
            .success()
    );
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "the run ended before the signal: {err}"
    );
    assert!(
        err.contains("interrupted") && err.contains("--resume"),
        "{err}"
    );
    assert!(Path::new(&cut).join("small.checkpoint").exists());
    assert!(sphwave(&["run", &case, "--resume", &cut]).status.success());
    for name in [
        "small_gauges.csv",
        "small_loads.csv",
        "small_pressures.csv",
        "small_run_ups.csv",
        "small.checkpoint",
        "frames/small.pvd",
    ] {
        let a = std::fs::read(Path::new(&straight).join(name)).unwrap();
        let b = std::fs::read(Path::new(&cut).join(name)).unwrap();
        assert!(a == b, "{name} differs after the resume");
    }
}

/// A scenario whose name is a path (issue 14: `../../bad/escaped` once wrote its series
/// two folders above the output folder) is refused at `check` and `run`, with the
/// field and its line, and nothing is written anywhere.
#[test]
fn a_name_that_is_a_path_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let text = SMALL.replace("name = \"small\"", "name = \"../../bad/escaped\"");
    let case = write_case(dir.path(), &text);
    let line = text.lines().position(|l| l.contains("escaped")).unwrap() + 1;
    let out = dir.path().join("a").join("b").join("out");
    for args in [
        vec!["check", &case],
        vec!["run", &case, "--out", out.to_str().unwrap()],
    ] {
        let r = sphwave(&args);
        assert!(!r.status.success());
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(
            err.contains(&format!("case.toml:{line}: `name`")) && err.contains("holds '/'"),
            "{err}"
        );
    }
    let left: Vec<_> = walk(dir.path());
    assert_eq!(
        left,
        vec![dir.path().join("case.toml")],
        "written: {left:?}"
    );
}

/// Every file and folder under `dir`.
fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            found.extend(walk(&p));
            found.push(p);
        } else {
            found.push(p);
        }
    }
    found
}

#[test]
fn check_reports_the_split_over_ranks() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), SMALL);
    let out = sphwave(&["check", &case, "--ranks", "3"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let total: usize = text
        .lines()
        .find(|l| l.contains("particles"))
        .and_then(|l| l.split_whitespace().find_map(|w| w.parse().ok()))
        .unwrap();
    let shares: Vec<usize> = text
        .lines()
        .filter(|l| l.trim_start().starts_with("rank "))
        .map(|l| {
            let before = l.split(" particles").next().unwrap();
            before.rsplit(' ').next().unwrap().parse().unwrap()
        })
        .collect();
    assert!(text.contains("on 3 ranks"), "{text}");
    assert_eq!(shares.len(), 3, "{text}");
    // Every particle in one share, and no share empty or more than twice the mean.
    assert_eq!(shares.iter().sum::<usize>(), total, "{text}");
    assert!(shares.iter().all(|&s| s > 0 && 3 * s < 2 * total), "{text}");
    let refused = sphwave(&["check", &case, "--ranks", "100000"]);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("slabs"));
}

/// A run whose standard output is closed (its reader gone, as with `| head -1`)
/// finishes and writes its files: the report lines are dropped, not a panic.
#[test]
fn a_run_with_its_standard_output_closed_still_finishes() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), SMALL);
    let out = dir.path().join("out");
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let status = Command::new(env!("CARGO_BIN_EXE_sphwave"))
        .args(["run", &case, "--out", &out.display().to_string()])
        .env("RUST_BACKTRACE", "0")
        .stdout(writer)
        .stderr(std::process::Stdio::piped())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&status.stderr);
    assert!(status.status.success(), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let series = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok())
        .any(|e| e.file_name().to_string_lossy().ends_with("_gauges.csv"));
    assert!(series, "no gauge series in {}", out.display());
}
