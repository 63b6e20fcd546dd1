//! Crash safety (issue 14): a `sphwave run` child killed with SIGKILL at any instant
//! (during the run, in the middle of a frame's write, in the middle of a checkpoint's
//! write) and then resumed with `--resume` ends with every output file equal, byte for
//! byte, to an uninterrupted run's, and no half-written file left behind. A write that
//! fails mid-run stops the run and keeps the last good checkpoint.
//!
//! The kills in the middle of a write use `SPHWAVE_PAUSE_IN_WRITE` (`sphwave::files::write_atomic`):
//! the child stops half way through the named write and waits; the test then kills it.
#![cfg(unix)]

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The small flume of `restarts_small.toml`, shortened: frames every 0.1 s.
fn case_text() -> String {
    include_str!("restarts_small.toml").replace("t_end = 3.0", "t_end = 0.6")
}

fn sphwave() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphwave"));
    c.env("RUST_BACKTRACE", "0")
        .env_remove("SPHWAVE_PAUSE_IN_WRITE");
    c
}

fn run_args<'a>(case: &'a str, out: &'a str) -> Vec<&'a str> {
    vec!["run", case, "--out", out, "--checkpoint-steps", "40"]
}

fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    sphwave_scenarios::runs::output_files(dir).unwrap()
}

/// Waits (at most five minutes) for the child to print `sphwave: paused writing ...` on stderr.
fn wait_for_pause(child: &mut Child) -> String {
    let stderr = child.stderr.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if line.starts_with("sphwave: paused writing") {
                let _ = tx.send(line);
                return;
            }
        }
    });
    rx.recv_timeout(Duration::from_secs(300))
        .expect("the child never reached the write")
}

fn kill(mut child: Child) {
    child.kill().unwrap(); // SIGKILL on Unix
    let status = child.wait().unwrap();
    assert!(!status.success());
}

/// Resumes `cut` to the end and compares every file with `straight`'s.
fn resume_and_compare(case: &str, cut: &Path, straight: &Path) {
    let r = sphwave()
        .args(["run", case, "--resume", &cut.display().to_string()])
        .args(["--checkpoint-steps", "40"])
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let (a, b) = (files(straight), files(cut));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        assert!(
            bytes == &b[name],
            "{name} differs after the kill and the resume"
        );
    }
    let temporaries: Vec<_> = b.keys().filter(|k| k.contains(".tmp")).collect();
    assert!(temporaries.is_empty(), "left behind: {temporaries:?}");
}

#[test]
fn a_run_killed_at_any_instant_resumes_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, case_text()).unwrap();
    let case = case.display().to_string();
    let straight = dir.path().join("straight");
    let s = straight.display().to_string();
    assert!(
        sphwave()
            .args(run_args(&case, &s))
            .status()
            .unwrap()
            .success()
    );

    // In the middle of a frame's write, of a checkpoint's (its second: the first leaves
    // none to resume from), and of the collection's.
    for (k, pattern) in ["small_00003.vtu", "small.checkpoint#2", "small.pvd#4"]
        .iter()
        .enumerate()
    {
        let cut = dir.path().join(format!("cut{k}"));
        let c = cut.display().to_string();
        let mut child = sphwave()
            .args(run_args(&case, &c))
            .env("SPHWAVE_PAUSE_IN_WRITE", pattern)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let paused = wait_for_pause(&mut child);
        kill(child);
        let tmp = files(&cut)
            .into_keys()
            .filter(|k| k.contains(".tmp"))
            .count();
        assert_eq!(tmp, 1, "{paused}: the half-written file is not there");
        resume_and_compare(&case, &cut, &straight);
    }

    // At instants during the run: once the first checkpoint is there, then after each
    // resume, until the run ends.
    let cut = dir.path().join("cut-timed");
    let c = cut.display().to_string();
    let mut args = run_args(&case, &c);
    let checkpoint = cut.join("small.checkpoint");
    let mut kills = 0;
    for delay in [0, 150, 300, 450] {
        let mut child = sphwave()
            .args(&args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let start = Instant::now();
        while !checkpoint.exists() && start.elapsed() < Duration::from_secs(300) {
            std::thread::sleep(Duration::from_millis(5));
        }
        std::thread::sleep(Duration::from_millis(delay));
        if child.try_wait().unwrap().is_none() {
            kill(child);
            kills += 1;
        }
        args = vec!["run", &case, "--resume", &c, "--checkpoint-steps", "40"];
    }
    assert!(kills >= 2, "the run ended before it could be killed twice");
    resume_and_compare(&case, &cut, &straight);
}

/// A write that fails mid-run (the frames folder replaced by a file, as a full or
/// vanished disk would do) stops the run with the file named; the checkpoint on disk
/// is the last good one, and the run goes on from it to the same bytes.
#[test]
fn a_failed_write_stops_the_run_and_keeps_the_last_good_checkpoint() {
    use sphwave_scenarios::runs::{NoHook, Quiet, RunOptions};
    let text = case_text();
    let case = sphwave_scenarios::Scenario::parse(&text, "small.toml")
        .unwrap()
        .build("small.toml", &text)
        .unwrap();
    let options = RunOptions {
        checkpoint_steps: 40,
        ..RunOptions::default()
    };
    let straight = tempfile::tempdir().unwrap();
    sphwave_scenarios::run(&case, straight.path(), &options, &mut Quiet, &mut NoHook).unwrap();

    let cut = tempfile::tempdir().unwrap();
    let frames = cut.path().join("frames");
    let moved = cut.path().join("frames-moved");
    let mut sabotage = |f: &sphwave_scenarios::runs::Frame<'_>| {
        if f.time > 0.25 && !moved.exists() {
            std::fs::rename(&frames, &moved).unwrap();
            std::fs::write(&frames, b"a file where the frames folder was").unwrap();
        }
        Ok(())
    };
    let err = sphwave_scenarios::run(&case, cut.path(), &options, &mut Quiet, &mut sabotage)
        .unwrap_err()
        .to_string();
    assert!(err.contains("frames"), "{err}");
    let checkpoint =
        sphwave::checkpoints::Checkpoint::<2>::read(cut.path().join("small.checkpoint"));
    assert!(checkpoint.is_ok(), "the last checkpoint is damaged");
    std::fs::remove_file(&frames).unwrap();
    std::fs::rename(&moved, &frames).unwrap();
    let resume = RunOptions {
        resume: true,
        ..options
    };
    sphwave_scenarios::run(&case, cut.path(), &resume, &mut Quiet, &mut NoHook).unwrap();
    let (a, b) = (files(straight.path()), files(cut.path()));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        assert!(
            bytes == &b[name],
            "{name} differs after the failure and the resume"
        );
    }
}

/// Counts the steps a run reports.
struct Steps(usize);

impl sphwave_scenarios::runs::Progress for Steps {
    fn step(&mut self, _report: &sphwave::observers::StepReport, _speed: f64) {
        self.0 += 1;
    }
    fn log(&mut self, _line: &str) {}
}

/// Output folders that cannot be written stop the run before its first step, naming
/// the path: a folder that is not there, a file where the folder should be, and a
/// read-only folder (`/proc`, read-only even for root, who ignores permissions).
#[test]
fn an_output_folder_that_cannot_be_written_stops_the_run_before_any_step() {
    use sphwave_scenarios::runs::{NoHook, RunOptions};
    let text = case_text();
    let case = sphwave_scenarios::Scenario::parse(&text, "small.toml")
        .unwrap()
        .build("small.toml", &text)
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a_file");
    std::fs::write(&file, b"x").unwrap();
    let mut folders = vec![dir.path().join("missing"), file.clone()];
    if cfg!(target_os = "linux") && Path::new("/proc/self").exists() {
        folders.push(Path::new("/proc").to_path_buf());
    }
    for out in &folders {
        let mut steps = Steps(0);
        let err =
            sphwave_scenarios::run(&case, out, &RunOptions::default(), &mut steps, &mut NoHook)
                .unwrap_err()
                .to_string();
        assert!(err.contains(&out.display().to_string()), "{err}");
        assert_eq!(steps.0, 0, "{} steps ran before: {err}", steps.0);
    }
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}
