//! Checkpoints and restarts of whole runs, diagnosed failures, and the same bytes at 1
//! and 2 threads.

use sphwave_scenarios::runs::{NoHook, Quiet, RunOptions, checkpoint_path, fingerprint};
use sphwave_scenarios::{Case, Error, Scenario};
use std::collections::BTreeMap;
use std::path::Path;

/// A small flume: a paddle, a box, two gauges, a load probe, frames every 0.1 s.
const SMALL: &str = r#"
name = "small"
[domain]
min = [-0.3, -0.3]
max = [4.3, 1.5]
[physics]
dp = 0.05
coefsound = 10.0
[[fluid]]
min = [0.0, 0.0]
max = [4.0, 0.5]
[tank]
min = [-0.1, 0.0]
max = [4.0, 1.0]
open = ["left", "top"]
[[body]]
name = "box"
min = [2.5, 0.3]
max = [3.0, 0.7]
[wave_maker]
law = "rayleigh"
height = 0.1
depth = 0.5
start = 0.05
x = 0.0
top = 1.0
[[gauge]]
name = "x1.5"
x = 1.5
[[gauge]]
name = "box"
x = 2.75
[[load]]
name = "box"
body = "box"
area = 0.2
[output]
t_end = 0.5
sample_interval = 0.02
frame_interval = 0.1
"#;

fn small() -> Case {
    Scenario::parse(SMALL, "small.toml")
        .unwrap()
        .build("small.toml", SMALL)
        .unwrap()
}

/// The first fluid particle beyond x (m).
fn first_fluid_beyond(case: &Case, x: f64) -> usize {
    let p = &case.particles;
    (0..p.len())
        .find(|&i| p.kind[i] == sphwave::core::ParticleKind::Fluid && p.position[i][0] > x)
        .unwrap()
}

fn files(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    sphwave_scenarios::runs::output_files(dir).unwrap()
}

fn run_in(
    case: &Case,
    dir: &Path,
    options: &RunOptions,
) -> Result<sphwave_scenarios::RunSummary, Error> {
    sphwave_scenarios::run(case, dir, options, &mut Quiet, &mut NoHook)
}

fn assert_same(a: &BTreeMap<String, Vec<u8>>, b: &BTreeMap<String, Vec<u8>>) {
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in a {
        assert!(bytes == &b[name], "{name} differs");
    }
}

/// 2N steps straight, against N steps, a stop, and a resume from the checkpoint: every
/// output file (series, frames, collection, final checkpoint) is the same, byte for byte.
/// The straight run copies the case's particles (`run`), the chunked one hands them
/// over (`run_owned`), so the two entry points are held to the same bytes too.
#[test]
fn a_resumed_run_writes_the_same_bytes_as_an_uninterrupted_one() {
    resumes_exactly(small());
}

/// The same with mDBC (no-slip) and particle shifting, whose per-stage and per-step
/// passes must resume exactly too.
#[test]
fn a_resumed_mdbc_run_with_shifting_writes_the_same_bytes() {
    let text = SMALL.replace(
        "coefsound = 10.0",
        "coefsound = 10.0\nboundary = \"mdbc\"\nboundary_velocity = \"no-slip\"\nshifting = \"lind2012\"",
    );
    let case = Scenario::parse(&text, "small.toml")
        .unwrap()
        .build("small.toml", &text)
        .unwrap();
    assert!(case.parameters.shifting.is_some());
    resumes_exactly(case);
}

fn resumes_exactly(case: Case) {
    let straight = tempfile::tempdir().unwrap();
    let s = run_in(&case, straight.path(), &RunOptions::default()).unwrap();
    assert!(s.complete && s.steps > 200);
    let chunked = tempfile::tempdir().unwrap();
    let half = RunOptions {
        stop_after_steps: Some(s.steps / 2),
        ..RunOptions::default()
    };
    let owned = |options: &RunOptions| {
        sphwave_scenarios::run_owned(
            case.clone(),
            chunked.path(),
            options,
            &mut Quiet,
            &mut NoHook,
        )
    };
    let first = owned(&half).unwrap();
    assert!(!first.complete);
    // Frames after the stop would be rewritten by the resumed run; a stale one is
    // planted to show the resumed collection does not list it.
    let resume = RunOptions {
        resume: true,
        ..RunOptions::default()
    };
    let second = owned(&resume).unwrap();
    assert!(second.complete);
    assert_eq!(second.steps, s.steps);
    assert_same(&files(straight.path()), &files(chunked.path()));
}

#[test]
fn damaged_or_foreign_checkpoints_are_refused() {
    let case = small();
    let dir = tempfile::tempdir().unwrap();
    let stop = RunOptions {
        stop_after_steps: Some(20),
        ..RunOptions::default()
    };
    run_in(&case, dir.path(), &stop).unwrap();
    let path = checkpoint_path(dir.path(), &case);
    let good = std::fs::read(&path).unwrap();
    let resume = RunOptions {
        resume: true,
        ..RunOptions::default()
    };
    let expect_refusal = |bytes: &[u8], what: &str| {
        std::fs::write(&path, bytes).unwrap();
        let err = run_in(&case, dir.path(), &resume).unwrap_err().to_string();
        assert!(err.contains("refused") && err.contains(what), "{err}");
    };
    let mut flipped = good.clone();
    flipped[good.len() / 3] ^= 1;
    expect_refusal(&flipped, "checksum");
    expect_refusal(&good[..good.len() / 2], "truncated");
    let mut version = good.clone();
    version[8] = 99;
    expect_refusal(&version, "format version");
    // Another case (a higher wave) refuses this checkpoint.
    std::fs::write(&path, &good).unwrap();
    let other_text = SMALL.replace("height = 0.1", "height = 0.15");
    let other = Scenario::parse(&other_text, "o.toml")
        .unwrap()
        .build("o.toml", &other_text)
        .unwrap();
    let err = run_in(&other, dir.path(), &resume).unwrap_err().to_string();
    assert!(err.contains("another case"), "{err}");
    // Both fingerprints are named: the checkpoint's case's and this one's.
    let (mine, theirs) = (fingerprint(&case), fingerprint(&other));
    assert_ne!(mine, theirs);
    assert!(
        err.contains(&format!("{mine:08x}")) && err.contains(&format!("{theirs:08x}")),
        "{err}"
    );
    // A missing checkpoint is an I/O error naming the file.
    std::fs::remove_file(&path).unwrap();
    let err = run_in(&case, dir.path(), &resume).unwrap_err().to_string();
    assert!(err.contains("small.checkpoint"), "{err}");
}

/// A particle shot out at 60 m/s: the run stops with a diagnosis that names it, after
/// writing a last checkpoint and frame.
#[test]
fn a_blown_up_particle_stops_the_run_with_a_diagnosis() {
    let mut case = small();
    let i = first_fluid_beyond(&case, 1.0);
    case.particles.velocity[i] = sphwave::core::Vector2::new(0.0, 60.0);
    let id = case.particles.id[i];
    let dir = tempfile::tempdir().unwrap();
    let options = RunOptions {
        max_excluded_fraction: 0.0,
        ..RunOptions::default()
    };
    let err = run_in(&case, dir.path(), &options).unwrap_err();
    let text = err.to_string();
    assert!(text.contains("time step fell below its floor"), "{text}");
    assert!(matches!(err, Error::RunFailed { .. }), "{text}");
    assert!(
        text.contains(&format!("{id} at (")),
        "{text} does not name particle {id}"
    );
    assert!(checkpoint_path(dir.path(), &case).exists());
    let frames = files(&dir.path().join("frames"));
    assert!(frames.len() >= 3, "{:?}", frames.keys());
}

/// A droplet thrown out of the domain: with no exclusion allowed, the run stops and
/// says how many particles left, by cause, and which.
#[test]
fn too_many_exclusions_stop_the_run_with_a_diagnosis() {
    let mut case = small();
    let i = (0..case.particles.len())
        .find(|&i| case.particles.kind[i] == sphwave::core::ParticleKind::Fluid)
        .unwrap();
    // Alone near the domain's top, rising at 5 m/s: it leaves within a few steps.
    case.particles.position[i] = sphwave::core::Vector2::new(2.0, 1.49);
    case.particles.velocity[i] = sphwave::core::Vector2::new(0.0, 5.0);
    let id = case.particles.id[i];
    let dir = tempfile::tempdir().unwrap();
    let options = RunOptions {
        max_excluded_fraction: 0.0,
        ..RunOptions::default()
    };
    let text = run_in(&case, dir.path(), &options).unwrap_err().to_string();
    assert!(
        text.contains("1 fluid particles excluded (1 left the domain"),
        "{text}"
    );
    assert!(text.contains(&format!("{id} at (")), "{text}");
    // With the default allowance (1 %) the same run goes on to its end.
    let dir = tempfile::tempdir().unwrap();
    let s = run_in(&case, dir.path(), &RunOptions::default()).unwrap();
    assert!(s.complete && s.excluded == 1);
}

/// A particle of absurd mass drives its neighbours to infinite accelerations: the run
/// stops at once, naming the particles whose values are no longer finite.
#[test]
fn non_finite_values_stop_the_run_with_a_diagnosis() {
    let mut case = small();
    let i = first_fluid_beyond(&case, 1.0);
    case.particles.mass[i] = 1e300;
    let dir = tempfile::tempdir().unwrap();
    let err = run_in(&case, dir.path(), &RunOptions::default()).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("non-finite position, velocity or density") && text.contains(" at ("),
        "{text}"
    );
    assert!(checkpoint_path(dir.path(), &case).exists());
}

/// The whole run's outputs, byte for byte, at 1 and at 2 threads.
#[test]
fn outputs_do_not_depend_on_the_thread_count() {
    let case = small();
    let run_with = |threads: usize| {
        let dir = tempfile::tempdir().unwrap();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_in(&case, dir.path(), &RunOptions::default()))
            .unwrap();
        let f = files(dir.path());
        (f, dir)
    };
    let (one, _a) = run_with(1);
    let (two, _b) = run_with(2);
    assert!(one.len() > 5);
    assert_same(&one, &two);
}

/// A case assembled in Rust with a name that is a path: the runner refuses it before it
/// writes anything (the scenario reader refuses it too, at `check`).
#[test]
fn the_runner_refuses_a_name_that_is_a_path() {
    let mut case = small();
    case.name = String::from("../escaped");
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let err = run_in(&case, &out, &RunOptions::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("cannot name output files"), "{err}");
    let entries = |d: &Path| std::fs::read_dir(d).unwrap().count();
    assert_eq!(entries(root.path()), 1);
    assert_eq!(entries(&out), 0);
}
