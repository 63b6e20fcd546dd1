//! A solitary wave running up a plane beach, against the run-up law of Synolakis
//! (1987): the run-up probe's series and maximum, the gauges, a pressure probe on the
//! bed, pictures of the geometry and of the largest run-up, ParaView frames.

use anyhow::{Context, Result, bail};
use clap::Parser;
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::solitary_beach::{
    BeachCase, BeachResult, Snapshot, breaking_limit, synolakis_run_up,
};
use sphwave_scenarios::cases::BoundaryChoice;
use sphwave_scenarios::runs::{Frame, ProgressBar, REFERENCE_SPEED};
use std::path::PathBuf;

/// A solitary wave from a Rayleigh piston runs up a plane beach.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Wave height over depth, H/d.
    #[arg(long, default_value_t = 0.15, help_heading = "Case")]
    ratio: f64,
    /// Still depth d (m).
    #[arg(long, default_value_t = 0.2, help_heading = "Case")]
    depth: f64,
    /// The beach's slope as cot(beta): 3 for a 1:3 beach.
    #[arg(long, default_value_t = 3.0, help_heading = "Case")]
    cot_slope: f64,
    /// Particle layers in the depth, d/dp.
    #[arg(long, default_value_t = 20, help_heading = "Case")]
    d_over_dp: usize,
    /// The toe's distance from the paddle (m; default: the wave's length to its crest,
    /// plus the stroke, plus 5 d).
    #[arg(long, help_heading = "Case")]
    toe: Option<f64>,
    /// Simulated time (s; default: 1.5 s after the crest would reach the shoreline).
    #[arg(long, help_heading = "Case")]
    t_end: Option<f64>,
    /// DualSPHysics's coefsound: c0 = coefsound sqrt(g d).
    #[arg(long, default_value_t = 10.0, help_heading = "Physics")]
    coefsound: f64,
    /// The boundary model: "mdbc" (default: the study of docs/validation.md) or "dbc".
    #[arg(long, default_value_t = BoundaryChoice::Mdbc, help_heading = "Physics")]
    boundary: BoundaryChoice,
    /// Output folder.
    #[arg(long, default_value = "out/beach", help_heading = "Output")]
    out: PathBuf,
    /// Write the case's scenario file into the output folder and stop.
    #[arg(long, help_heading = "Run")]
    scenario_only: bool,
    #[command(flatten)]
    run: RunArgs,
}

/// Prints an error as its message and causes alone, whatever `RUST_BACKTRACE` says
/// (`sphwave_cli::reports`).
fn main() -> std::process::ExitCode {
    sphwave_cli::reports::exit_with(try_main())
}

/// The program.
fn try_main() -> Result<()> {
    let args = Args::parse();
    if args.d_over_dp == 0 {
        bail!("--d-over-dp 0: the depth needs at least one particle layer");
    }
    let case = BeachCase {
        ratio: args.ratio,
        depth: args.depth,
        cot_slope: args.cot_slope,
        layers_in_depth: args.d_over_dp,
        toe: args.toe,
        t_end: args.t_end,
        coefsound: args.coefsound,
        boundary: args.boundary,
        ..BeachCase::default()
    };
    let text = case.scenario_text()?;
    if args.scenario_only {
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("creating {}", args.out.display()))?;
        let path = args.out.join(format!("{}.toml", case.name()));
        sphwave::files::write_atomic(&path, text.as_bytes())?;
        sphwave_scenarios::say!("{}", path.display());
        return Ok(());
    }
    // The check takes its case's particles, and the run a case built again.
    let estimate = sphwave_scenarios::check_owned(case.case()?)?;
    let built = case.case()?;
    let limit = breaking_limit(case.cot_slope);
    sphwave_scenarios::say!(
        "beach: H/d = {}, d = {} m, 1:{} beach, toe at {:.2} m, dp = {:.4} m (d/dp = {}), {} particles, to t = {:.2} s",
        case.ratio,
        case.depth,
        case.cot_slope,
        case.toe_x()?,
        case.dp(),
        case.layers_in_depth,
        built.counts().total(),
        case.end_time()?
    );
    sphwave_scenarios::say!(
        "  Synolakis (1987): R/d = {:.4}{}; about {:.2e} particle-steps, {:.1} min at {:.0e} particle-steps/s (2 cores)",
        synolakis_run_up(case.ratio, case.cot_slope),
        if case.ratio < limit {
            String::new()
        } else {
            format!(
                " -- but H/d = {} breaks on this slope (limit {limit:.3}): the law does not apply",
                case.ratio
            )
        },
        estimate.particle_steps,
        estimate.particle_steps / REFERENCE_SPEED / 60.0,
        REFERENCE_SPEED
    );
    let started = args.run.start(&args.out)?;
    let options = args.run.options(&args.out, &built, &started.interrupt);
    let mut snapshots = Vec::new();
    let mut hook = |frame: &Frame<'_>| -> sphwave_outputs::Result<()> {
        snapshots.push(Snapshot::of(frame));
        Ok(())
    };
    let mut bar = ProgressBar::new(case.end_time()?, &case.name());
    let summary = started
        .pool
        .install(|| sphwave_scenarios::run_owned(built, &args.out, &options, &mut bar, &mut hook));
    bar.finish();
    let summary = summary.context("running the beach case")?;
    if !summary.complete {
        sphwave_scenarios::say!(
            "  stopped after {} steps with a checkpoint; go on with --resume",
            summary.steps
        );
        return Ok(());
    }
    let result = BeachResult::new(case, summary);
    sphwave_scenarios::say!(
        "  {} steps in {:.0} s ({:.2e} particle-steps/s)",
        result.summary.steps,
        result.summary.wall_time,
        result.summary.speed
    );
    match (result.max_run_up, result.against_synolakis()) {
        (Some((t, r)), Some(e)) => sphwave_scenarios::say!(
            "  largest run-up R = {r:.4} m at t = {t:.2} s: R/d = {:.4} (Synolakis {:.4}, {:+.1} %); offshore crest {:.4} m (H = {:.4} m)",
            r / case.depth,
            result.synolakis / case.depth,
            100.0 * e,
            result.offshore_crest.unwrap_or(f64::NAN),
            case.height()
        ),
        _ => sphwave_scenarios::say!("  the run-up probe found no water on the beach"),
    }
    result
        .write(&args.out, &snapshots)
        .context("writing the results")?;
    sphwave_scenarios::say!(
        "outputs in {}: summary.csv, {name}_run_up.png, {name}_gauges.png, {name}_geometry.png, {name}_run_up_max.png, *_run_ups.csv, *_gauges.csv, *_pressures.csv, frames/*.pvd",
        args.out.display(),
        name = case.name()
    );
    Ok(())
}
