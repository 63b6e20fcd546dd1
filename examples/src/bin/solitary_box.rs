//! Paper case B, the main job: a solitary wave against a fixed, partially submerged box
//! (Lin et al. 2022, sec. 4). `cargo run --release` runs it on the defaults.

use anyhow::{Context, Result, bail};
use clap::Parser;
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::solitary_box::{
    BoxCase, BoxResult, PAPER_RATIOS, REFERENCE_SPEED, RecordedRun, write_figures, write_pictures,
    write_summary,
};
use sphwave_scenarios::cases::DiffusionChoice;
use sphwave_scenarios::runs::{Frame, ProgressBar};
use std::path::PathBuf;

/// A solitary wave from a Rayleigh piston strikes a fixed box: gauges, loads C_x and
/// C_z, speed and vorticity, ParaView frames and the paper's figures.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Wave heights H/d, comma separated.
    #[arg(long, value_delimiter = ',', default_values_t = [0.3], help_heading = "Case")]
    ratios: Vec<f64>,
    /// Particle spacing dp (m); d0 = 1 m, so d0/dp = 1/dp (the paper's: 0.01).
    #[arg(long, default_value_t = 0.05, help_heading = "Case")]
    dp: f64,
    /// End time (s; default: the crest passes x = 60 m, plus 4 s).
    #[arg(long, help_heading = "Case")]
    t_end: Option<f64>,
    /// Settling time before the paddle starts (s; none is needed from the balanced
    /// start, docs/solitary-box.md "Settling").
    #[arg(long, default_value_t = 0.0, help_heading = "Case")]
    settle: f64,
    /// The paddle's x at rest (m; the paper's flume: 0).
    #[arg(long, default_value_t = 20.0, help_heading = "Case")]
    paddle_x: f64,
    /// The far wall's x (m; the paper's flume: 100).
    #[arg(long, default_value_t = 80.0, help_heading = "Case")]
    end_x: f64,
    /// Wall and paddle thickness in particle layers (default: as many as fill the kernel
    /// support, 3 with the main job's h = 1.70 dp).
    #[arg(long, help_heading = "Case")]
    layers: Option<usize>,
    /// The paper's full set: dp = 0.01 m, 100 m flume, all seven H/d, 15 s settling, 55 s.
    #[arg(long, help_heading = "Case")]
    paper: bool,
    /// The discrete forms of the equations: "sphwave" (default), "dualsphysics" or
    /// "paper" (sphwave::fluid::Formulation).
    #[arg(long, default_value = "sphwave", help_heading = "Physics")]
    formulation: sphwave::fluid::Formulation,
    /// How still water starts: "balanced" (in the discrete balance of the kernel on the
    /// lattice, masses rho dp^2) or "reference-mass" (DualSPHysics's GenCase, masses
    /// rho0 dp^2); default: the formulation's.
    #[arg(long, help_heading = "Physics")]
    start: Option<sphwave::fluid::HydrostaticStart>,
    /// Where the density diffusion acts: "away-from-walls" (off for a fluid particle
    /// with a DBC wall particle in reach) or "fluid-pairs" (every fluid pair); default:
    /// the formulation's.
    #[arg(long, help_heading = "Physics")]
    diffusion_scope: Option<sphwave::fluid::DiffusionScope>,
    /// The density diffusion: "molteni-colagrossi", "fourtakas" or "none" (default: the
    /// main job's, chosen from docs/validation.md).
    #[arg(long, help_heading = "Physics")]
    diffusion: Option<DiffusionChoice>,
    /// The boundary model: "dbc" or "mdbc" (default: the main job's).
    #[arg(long, help_heading = "Physics")]
    boundary: Option<sphwave_scenarios::cases::BoundaryChoice>,
    /// Particle shifting (Lind et al. 2012, DualSPHysics's defaults).
    #[arg(long, help_heading = "Physics")]
    shifting: bool,
    /// DualSPHysics's coefh, h = coefh sqrt(2) dp (default: the main job's).
    #[arg(long, help_heading = "Physics")]
    coefh: Option<f64>,
    /// DualSPHysics's coefsound, c0 = coefsound sqrt(g d0) (default: the main job's, 20);
    /// a larger one lifts the box's acoustic mode away from the wave's time scale
    /// (docs/solitary-box.md, "Sensitivity to round-off"), at a proportional cost.
    #[arg(long, help_heading = "Physics")]
    coefsound: Option<f64>,
    /// Move every fluid particle's initial position by up to this fraction of dp (a
    /// fixed pseudo-random pattern), to measure the results' sensitivity to round-off.
    #[arg(long, default_value_t = 0.0, help_heading = "Case")]
    perturb: f64,
    /// ParaView frame interval (s).
    #[arg(long, default_value_t = 0.5, help_heading = "Output")]
    frame_interval: f64,
    /// Gauge and load sampling interval (s; default: the paper's 0.02 s).
    #[arg(long, help_heading = "Output")]
    sample_interval: Option<f64>,
    /// Output folder.
    #[arg(long, default_value = "out/case-b", help_heading = "Output")]
    out: PathBuf,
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
    // Under `mpirun -np N` (built with `--features mpi`) each run is shared by the
    // ranks; rank 0 writes and reports.
    let started = args.run.start_on_ranks(&args.out)?;
    let root = started.launch.is_root();
    let ratios = if args.paper {
        PAPER_RATIOS.to_vec()
    } else {
        args.ratios.clone()
    };
    let mut results = Vec::new();
    for &ratio in &ratios {
        let mut case = if args.paper {
            BoxCase::paper(ratio)
        } else {
            BoxCase {
                ratio,
                dp: args.dp,
                settle: args.settle,
                paddle_x: args.paddle_x,
                end_x: args.end_x,
                frame_interval: args.frame_interval,
                ..BoxCase::default()
            }
        };
        case.formulation = args.formulation;
        if let Some(start) = args.start {
            case.formulation.start = start;
        }
        if let Some(scope) = args.diffusion_scope {
            case.formulation.diffusion_scope = scope;
        }
        case.perturbation = args.perturb;
        if let Some(d) = args.diffusion {
            case.diffusion = d;
        }
        if let Some(c) = args.coefh {
            case.coefh = c;
        }
        if let Some(c) = args.coefsound {
            case.coefsound = c;
        }
        if let Some(b) = args.boundary {
            case.boundary = b;
        }
        case.shifting = args.shifting;
        if args.layers.is_some() {
            case.layers = args.layers;
        }
        if let Some(s) = args.sample_interval {
            if !(s.is_finite() && s >= 0.0) {
                bail!("--sample-interval {s}: a time in seconds, 0 or more (0: every step)");
            }
            case.sample_interval = s;
        }
        case.t_end = match args.t_end {
            Some(t) if !args.paper => t,
            _ if args.paper => case.t_end,
            _ => case.suggested_t_end()?,
        };
        // The check takes its case's particles, and the run a case built again: the
        // run never holds the case's particles beside the check's simulation.
        let estimate = sphwave_scenarios::check_owned(case.case()?)?;
        let built = case.case()?;
        let n = built.counts().total();
        let options = sphwave_scenarios::runs::RunOptions {
            communicator: started.launch.communicator.clone(),
            ..args.run.options(&args.out, &built, &started.interrupt)
        };
        if !root {
            let summary = started.pool.install(|| {
                let mut quiet = sphwave_scenarios::runs::Quiet;
                let mut none = sphwave_scenarios::runs::NoHook;
                sphwave_scenarios::run_owned(built, &args.out, &options, &mut quiet, &mut none)
            });
            summary.with_context(|| format!("running H/d = {ratio}"))?;
            continue;
        }
        sphwave_scenarios::say!(
            "case B: H/d = {ratio}, dp = {} m (d0/dp = {:.0}), {} particles, flume {} to {} m, paddle starts at {} s, to t = {:.2} s",
            case.dp,
            case.depth / case.dp,
            n,
            case.paddle_x,
            case.end_x,
            case.settle,
            case.t_end
        );
        sphwave_scenarios::say!(
            "  model: Wendland C2 with h = {:.3} dp (coefh {}), c0 = {} sqrt(g d0), alpha {}, diffusion {:?} delta 0.1, formulation {}, boundaries {} ({} layers), {}",
            case.coefh * 2.0_f64.sqrt(),
            case.coefh,
            case.coefsound,
            case.alpha,
            case.diffusion,
            case.formulation,
            case.boundary,
            case.layer_count(),
            if case.shifting {
                "shifting"
            } else {
                "no shifting"
            }
        );
        sphwave_scenarios::say!(
            "  about {:.2e} particle-steps: {:.0} min at {:.0e} particle-steps/s (2 cores){}",
            estimate.particle_steps,
            estimate.particle_steps / REFERENCE_SPEED / 60.0,
            REFERENCE_SPEED,
            if args.paper {
                " -- the paper's case takes hours to days; a many-core machine is advised"
                    .to_string()
            } else {
                format!(
                    "; finer: --dp {} (4x the particles, 8x the time), the paper's --paper",
                    args.dp / 2.0
                )
            }
        );
        let tag = built.name.clone();
        let pictures = case.picture_times();
        let out = args.out.clone();
        let mut drawn = 0usize;
        let mut hook = |frame: &Frame<'_>| -> sphwave_outputs::Result<()> {
            // Frames land on the first step at or after each scheduled time.
            if pictures
                .iter()
                .any(|t| frame.time >= *t && frame.time - t < 1e-2)
            {
                write_pictures(&out, &tag, frame)?;
                drawn += 1;
            }
            Ok(())
        };
        let mut bar = ProgressBar::new(case.t_end, &format!("H/d = {ratio}"));
        let summary = started.pool.install(|| {
            sphwave_scenarios::run_owned(built, &args.out, &options, &mut bar, &mut hook)
        });
        bar.finish();
        let summary = summary.with_context(|| format!("running H/d = {ratio}"))?;
        if !summary.complete {
            sphwave_scenarios::say!(
                "  stopped after {} steps with a checkpoint; go on with --resume",
                summary.steps
            );
            continue;
        }
        let result = BoxResult::new(&case, summary);
        sphwave_scenarios::say!(
            "  {} steps in {:.0} s ({:.2e} particle-steps/s, {:.1} % in the solver's steps): Delta C_x = {:.4}, Delta C_z = {:.4}, peaks {}, overtopping {}, max speed {:.2} m/s, {} pictures",
            result.summary.steps,
            result.summary.wall_time,
            result.summary.speed,
            100.0 * result.summary.stepping_share(),
            result.delta_cx,
            result.delta_cz,
            result
                .peaks
                .iter()
                .map(|(n, p)| format!("{n} {p:+.3} m"))
                .collect::<Vec<_>>()
                .join(", "),
            if result.overtopped { "yes" } else { "no" },
            result.max_speed,
            drawn
        );
        if let Some((_, up)) = result.peaks.first() {
            sphwave_scenarios::say!(
                "  crest at 35 m {:.0} % of H; load ranges over the wave's passage ({:.1} to {:.1} s) after a {:.2} s moving average (raw: Delta C_x {:.4}, Delta C_z {:.4}); resolution and convergence: docs/solitary-box.md",
                100.0 * up / case.wave_height(),
                result.event_window.0,
                result.event_window.1,
                result.filter_window,
                result.delta_cx_raw,
                result.delta_cz_raw
            );
        }
        print_distance_from_finest(&result);
        results.push(result);
        write_summary(&args.out.join("summary.csv"), &results)?;
        write_figures(&args.out, &results)?;
    }
    if !root {
        return Ok(());
    }
    sphwave_scenarios::say!(
        "outputs in {}: summary.csv, *_gauges.csv, *_loads.csv, fig*.png, pictures, frames/*.pvd",
        args.out.display()
    );
    Ok(())
}

/// Says how far a finished run is from the finest run of its configuration on record
/// (the convergence study's, [`sphwave_examples::solitary_box::FINEST_ON_RECORD`]).
fn print_distance_from_finest(result: &BoxResult) {
    let this = RecordedRun::from_result(result);
    match this.finest_on_record() {
        Some(finer) => sphwave_scenarios::say!(
            "  against the finest run of this model on record (d0/dp = {:.0}, docs/solitary-box.md \"Convergence\"): {}",
            1.0 / finer.dp,
            this.distance_from(&finer)
                .iter()
                .map(|(name, d)| format!("{name} {:+.1} %", 100.0 * d))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None => sphwave_scenarios::say!(
            "  no finer run of this model and H/d on record: its distance from converged is unmeasured (docs/solitary-box.md \"Convergence\")"
        ),
    }
}
