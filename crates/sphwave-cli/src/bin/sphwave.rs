//! `sphwave`: check and run TOML scenario files.
//!
//! ```text
//! sphwave check examples/solitary_box.toml
//! sphwave run examples/solitary_box.toml --out out/box
//! mpirun -np 4 sphwave run examples/solitary_box.toml --out out/box   # built with --features mpi
//! ```

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use sphwave_cli::signals::{CheckpointArgs, stop_on_signals};
use sphwave_scenarios::runs::{NoHook, ProgressBar, Quiet, RunOptions, reference_speed};
use sphwave_scenarios::{Compiled, CompiledDimension, RunSummary, Scenario, check, run_owned};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Weakly compressible delta-SPH for free-surface flows: scenario files.
#[derive(Debug, Parser)]
#[command(version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a scenario and print its size and cost, without running it.
    Check {
        /// The scenario file (TOML).
        case: PathBuf,
        /// Also show how a run over this many MPI ranks would split the case.
        #[arg(long, value_name = "N")]
        ranks: Option<usize>,
    },
    /// Run a scenario: gauge and load series (CSV) and ParaView frames.
    Run {
        /// The scenario file (TOML).
        case: PathBuf,
        /// The output folder (default: out/NAME, NAME the case's name).
        #[arg(long, help_heading = "Output")]
        out: Option<PathBuf>,
        /// Write into an output folder that already holds a run.
        #[arg(long, help_heading = "Output")]
        force: bool,
        /// Go on from the checkpoint of an interrupted run in this output folder.
        #[arg(long, value_name = "DIR", help_heading = "Checkpoints")]
        resume: Option<PathBuf>,
        #[command(flatten)]
        checkpoints: CheckpointArgs,
        /// Stop with a diagnosis once more than this fraction of the fluid is excluded.
        #[arg(long, default_value_t = 0.01, help_heading = "Run")]
        max_excluded_fraction: f64,
        /// The number of threads (0: all cores).
        #[arg(long, default_value_t = 0, help_heading = "Run")]
        threads: usize,
    },
}

/// Reads a scenario file and takes its dimension from its vectors.
fn load(path: &Path) -> Result<(Scenario, String, usize)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let name = path.display().to_string();
    let scenario = Scenario::parse(&text, &name)?;
    let dimension = scenario.dimension(&name, &text)?;
    Ok((scenario, text, dimension))
}

/// The options of `sphwave run`.
struct RunArgs {
    out: Option<PathBuf>,
    force: bool,
    resume: Option<PathBuf>,
    checkpoints: CheckpointArgs,
    max_excluded_fraction: f64,
    threads: usize,
}

/// Prints an error as its message and causes alone, whatever `RUST_BACKTRACE` says
/// (`sphwave_cli::reports`).
fn main() -> ExitCode {
    // Before the case is built: its arrays are the run's.
    sphwave_scenarios::allocators::map_large_arrays();
    sphwave_cli::reports::exit_with(dispatch(Cli::parse()))
}

/// Runs the subcommand.
fn dispatch(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Check { case, ranks } => {
            let (scenario, text, dimension) = load(&case)?;
            let name = case.display().to_string();
            match dimension {
                3 => check_case(&scenario.build_in::<3>(&name, &text)?, ranks),
                _ => check_case(&scenario.build_in::<2>(&name, &text)?, ranks),
            }
        }
        Command::Run {
            case,
            out,
            force,
            resume,
            checkpoints,
            max_excluded_fraction,
            threads,
        } => {
            let (scenario, text, dimension) = load(&case)?;
            let name = case.display().to_string();
            let args = RunArgs {
                out,
                force,
                resume,
                checkpoints,
                max_excluded_fraction,
                threads,
            };
            match dimension {
                3 => run_case(scenario.build_in::<3>(&name, &text)?, args),
                _ => run_case(scenario.build_in::<2>(&name, &text)?, args),
            }
        }
    }
}

/// `sphwave check`: the case's size, time step, cost and memory.
fn check_case<const D: usize>(case: &sphwave_scenarios::Case<D>, ranks: Option<usize>) -> Result<()>
where
    Compiled: CompiledDimension<D>,
{
    let r = check(case)?;
    sphwave_scenarios::say!("{}: valid ({D}D)", case.name);
    sphwave_scenarios::say!(
        "  particles: {} ({} fluid, {} fixed boundary, {} moving boundary)",
        r.counts.total(),
        r.counts.fluid,
        r.counts.fixed,
        r.counts.moving
    );
    if case.periodic.iter().any(|&p| p) {
        let names = if D == 2 {
            ["x", "z", ""]
        } else {
            ["x", "y", "z"]
        };
        let axes: Vec<&str> = (0..D)
            .filter(|&a| case.periodic[a])
            .map(|a| names[a])
            .collect();
        let (lo, hi) = case.domain;
        let periods: Vec<String> = (0..D)
            .filter(|&a| case.periodic[a])
            .map(|a| format!("{} m", hi[a] - lo[a]))
            .collect();
        sphwave_scenarios::say!(
            "  periodic along {} (period {})",
            axes.join(", "),
            periods.join(", ")
        );
    }
    if case.crowded > 0 {
        sphwave_scenarios::say!(
            "  {} fluid particle(s) removed for crowding a boundary particle (nearer than dp/2)",
            case.crowded
        );
    }
    sphwave_scenarios::say!(
        "  dp = {} m, h = {:.5} m, c0 = {:.3} m/s",
        case.parameters.dp,
        r.h,
        r.c0
    );
    sphwave_scenarios::say!("  first dt = {:.3e} s", r.first_dt);
    sphwave_scenarios::say!(
        "  cost: about {:.3e} steps to t = {} s, {:.3e} particle-steps (about {:.1} min at {:.0e} particle-steps/s)",
        r.steps,
        case.output.t_end,
        r.particle_steps,
        r.particle_steps / reference_speed::<D>() / 60.0,
        reference_speed::<D>()
    );
    sphwave_scenarios::say!("  memory: about {:.0} MiB", r.memory / (1024.0 * 1024.0));
    if let Some(ranks) = ranks {
        let shares = sphwave_scenarios::runs::plan(case, ranks)?;
        let total: usize = shares.iter().map(|s| s.particles).sum();
        let largest = shares.iter().map(|s| s.particles).max().unwrap_or(0);
        sphwave_scenarios::say!(
            "  on {ranks} ranks (slabs of the grid along x; the largest rank {:.1} % above the mean):",
            100.0 * (largest as f64 * ranks as f64 / total.max(1) as f64 - 1.0)
        );
        for (r, s) in shares.iter().enumerate() {
            sphwave_scenarios::say!(
                "    rank {r}: slabs {}..{} (x {:.3} to {:.3} m), {} particles, {} halo copies",
                s.slabs.start,
                s.slabs.end,
                s.x.0,
                s.x.1,
                s.particles,
                s.halo
            );
        }
    }
    Ok(())
}

/// `sphwave run`: runs the case to its end or to a checkpoint (the case's particles
/// handed over to the simulation).
fn run_case<const D: usize>(case: sphwave_scenarios::Case<D>, args: RunArgs) -> Result<()>
where
    Compiled: CompiledDimension<D>,
{
    let RunArgs {
        out,
        force,
        resume,
        checkpoints,
        max_excluded_fraction,
        threads,
    } = args;
    let out = match (&resume, out) {
        (Some(dir), _) => dir.clone(),
        (None, Some(dir)) => dir,
        (None, None) => PathBuf::from("out").join(&case.name),
    };
    // Under mpirun every rank runs this; rank 0 alone writes and reports.
    let launch = sphwave_scenarios::launches::launch()?;
    let root = launch.is_root();
    let prepared = if resume.is_none() && root {
        prepare_output(&out, force)
    } else {
        Ok(())
    };
    if let Some(comm) = &launch.communicator {
        // No rank starts a run that rank 0 refused.
        if comm.any(prepared.is_err()) && prepared.is_ok() {
            bail!("rank 0 refused the output folder {}", out.display());
        }
    }
    prepared?;
    let interrupt = stop_on_signals()?;
    let options = RunOptions {
        checkpoint_steps: checkpoints.checkpoint_steps,
        checkpoint_seconds: checkpoints.checkpoint_seconds,
        max_excluded_fraction,
        stop_after_steps: checkpoints.stop_after_steps,
        resume: resume.is_some(),
        interrupt: Some(interrupt),
        communicator: launch.communicator.clone(),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let name = case.name.clone();
    let summary = if root {
        let mut bar = ProgressBar::new(case.output.t_end, &case.name);
        let summary = pool.install(|| run_owned(case, &out, &options, &mut bar, &mut NoHook));
        bar.finish();
        summary
    } else {
        pool.install(|| run_owned(case, &out, &options, &mut Quiet, &mut NoHook))
    };
    let (rank, ranks) = launch.rank_of();
    let summary = summary.with_context(|| format!("running {} (rank {rank} of {ranks})", name))?;
    if !root {
        return Ok(());
    }
    if !summary.complete {
        sphwave_scenarios::say!(
            "{}: stopped after step {} with a checkpoint; go on with --resume {}",
            name,
            summary.steps,
            out.display()
        );
        return Ok(());
    }
    report_summary::<D>(&name, &summary, &out);
    Ok(())
}

/// The report of a finished run: its size, steps and speed, each run-up probe's
/// highest point and each floating body's last place.
fn report_summary<const D: usize>(name: &str, summary: &RunSummary, out: &Path) {
    sphwave_scenarios::say!(
        "{}: {} particles, {} steps in {:.1} s ({:.3e} particle-steps/s, {:.1} % of the time in the solver's steps), {} excluded; outputs in {}",
        name,
        summary.counts.total(),
        summary.steps,
        summary.wall_time,
        summary.speed,
        100.0 * summary.stepping_share(),
        summary.excluded,
        out.display()
    );
    for name in &summary.run_up_names {
        let highest = summary
            .run_up(name)
            .unwrap_or_default()
            .into_iter()
            .reduce(|a, b| if b.1 > a.1 { b } else { a });
        match highest {
            Some((t, z)) => {
                sphwave_scenarios::say!("  run-up `{name}`: highest z = {z:.4} m at t = {t:.3} s")
            }
            None => sphwave_scenarios::say!("  run-up `{name}`: no water reached it"),
        }
    }
    for (name, rows) in &summary.motions {
        if let (Some(first), Some(last)) = (rows.first(), rows.last()) {
            let value =
                |row: &sphwave_outputs::series::SeriesRow, k: usize| row.1[k].unwrap_or(f64::NAN);
            let vertical = if D == 2 { 1 } else { 2 };
            sphwave_scenarios::say!(
                "  floating `{name}`: centre at z = {:.4} m at t = {:.3} s (from {:.4} m); motion in {}_{name}_motion.csv",
                value(last, vertical),
                last.0,
                value(first, vertical),
                name
            );
        }
    }
}

/// Creates the output folder; refuses one that holds a run unless `force`.
fn prepare_output(out: &Path, force: bool) -> Result<()> {
    if out.exists() {
        let used = std::fs::read_dir(out)
            .with_context(|| format!("reading {}", out.display()))?
            .next()
            .is_some();
        if used && !force {
            bail!(
                "the output folder {} already holds files; pass --force to write over them",
                out.display()
            );
        }
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))
}
