//! Paper case A: solitary waves in an empty flume against theory (Lin et al. 2022,
//! table 1).

use anyhow::{Context, Result};
use clap::Parser;
use sphwave::wavemakers::SolitaryLaw;
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::solitary_flume::{FlumeCase, FlumeRun};
use sphwave_scenarios::runs::ProgressBar;
use std::path::PathBuf;

/// Solitary waves from a Rayleigh piston in an empty flume, checked against theory.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Wave heights H/d, comma separated.
    #[arg(long, value_delimiter = ',', default_values_t = [0.1, 0.4], help_heading = "Case")]
    ratios: Vec<f64>,
    /// Particle spacing over depth, dp/d0 (the paper's: 0.014).
    #[arg(long, default_value_t = 0.05, help_heading = "Case")]
    dp_ratio: f64,
    /// Still depth d0 (m; the paper's 0.143).
    #[arg(long, default_value_t = 0.143, help_heading = "Case")]
    depth: f64,
    /// Flume length (m); 5 m keeps the reflection away from the gauge for 4 s.
    #[arg(long, default_value_t = 5.0, help_heading = "Case")]
    length: f64,
    /// Simulated time (s).
    #[arg(long, default_value_t = 4.0, help_heading = "Case")]
    t_end: f64,
    /// Gauge position (m); a second gauge stands 1 m upstream of it.
    #[arg(long, default_value_t = 2.0, help_heading = "Case")]
    gauge_x: f64,
    /// DualSPHysics's coefsound.
    #[arg(long, default_value_t = 20.0, help_heading = "Physics")]
    coefsound: f64,
    /// The artificial viscosity's alpha (the paper's 0.01).
    #[arg(long, default_value_t = 0.01, help_heading = "Physics")]
    alpha: f64,
    /// The density diffusion's delta (the paper's 0.1).
    #[arg(long, default_value_t = 0.1, help_heading = "Physics")]
    delta: f64,
    /// DualSPHysics's coefh (h = coefh sqrt(2) dp).
    #[arg(long, default_value_t = sphwave_examples::solitary_box::DEFAULT_COEFH, help_heading = "Physics")]
    coefh: f64,
    /// The discrete forms of the equations: "sphwave" (default), "dualsphysics" or
    /// "paper" (see sphwave_fluid::Formulation).
    #[arg(long, default_value = "sphwave", help_heading = "Physics")]
    formulation: sphwave::fluid::Formulation,
    /// Where the density diffusion acts: "fluid-pairs" (every fluid pair) or
    /// "away-from-walls" (off for a fluid particle with a DBC wall particle in reach,
    /// DualSPHysics's); default: the formulation's.
    #[arg(long, help_heading = "Physics")]
    diffusion_scope: Option<sphwave::fluid::DiffusionScope>,
    /// The density diffusion: "fourtakas" (default), "molteni-colagrossi" (the paper's)
    /// or "none".
    #[arg(long, default_value = "fourtakas", help_heading = "Physics")]
    diffusion: sphwave_scenarios::cases::DiffusionChoice,
    /// The boundary model: "dbc" or "mdbc" (default: the main job's).
    #[arg(long, default_value_t = sphwave_examples::solitary_box::DEFAULT_BOUNDARY, help_heading = "Physics")]
    boundary: sphwave_scenarios::cases::BoundaryChoice,
    /// Particle shifting (Lind et al. 2012, DualSPHysics's defaults).
    #[arg(long, help_heading = "Physics")]
    shifting: bool,
    /// Output folder.
    #[arg(long, default_value = "out/case-a", help_heading = "Run")]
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
    let started = args.run.start(&args.out)?;
    let mut formulation = args.formulation;
    if let Some(scope) = args.diffusion_scope {
        formulation.diffusion_scope = scope;
    }
    started.pool.install(|| {
        for &ratio in &args.ratios {
            let case = FlumeCase {
                ratio,
                depth: args.depth,
                // The paper's 0.25 m over 0.143 m, and as high relative to any other depth.
                wall_height: (args.depth * 1.75).max(0.25),
                dp_ratio: args.dp_ratio,
                length: args.length,
                t_end: args.t_end,
                gauge_x: args.gauge_x,
                coefsound: args.coefsound,
                coefh: args.coefh,
                alpha: args.alpha,
                delta: args.delta,
                formulation,
                diffusion: args.diffusion,
                boundary: args.boundary,
                shifting: args.shifting,
                ..FlumeCase::default()
            };
            sphwave_scenarios::say!(
                "case A: H/d = {ratio}, d/dp = {} (dp = {:.5} m), flume {} m, {} s ...",
                case.layers_in_depth(),
                case.dp(),
                args.length,
                args.t_end
            );
            let tag = format!("Hd{:.2}", ratio);
            if args.run.resume && args.out.join(format!("case_a_{tag}.png")).exists() {
                sphwave_scenarios::say!("  done before (case_a_{tag}.csv); skipped");
                continue;
            }
            let options = args.run.options(&args.out, &case.case()?, &started.interrupt);
            let mut bar = ProgressBar::new(args.t_end, &format!("H/d = {ratio}"));
            let run = case.run_with(&args.out, &options, &mut bar);
            bar.finish();
            let result = match run.with_context(|| format!("running H/d = {ratio}"))? {
                FlumeRun::Done(r) => *r,
                FlumeRun::Stopped => {
                    sphwave_scenarios::say!("  stopped with a checkpoint; go on with --resume");
                    continue;
                }
            };
            result.write(&args.out).context("writing the results")?;
            result.record(&args.out).context("writing summary.csv")?;
            let grimshaw = sphwave::wavemakers::theory::Grimshaw1971::new(case.height(), case.depth, 9.81);
            sphwave_scenarios::say!(
                "  celerity {:.4} m/s (first-order theory {:.4} m/s, {:+.2} %; Grimshaw 1971 {:.4} m/s)",
                result.celerity,
                case.law()?.celerity(),
                100.0 * (result.celerity / case.law()?.celerity() - 1.0),
                grimshaw.c
            );
            sphwave_scenarios::say!(
                "  {} particles, {} steps, {:.1} s: L2 = {:.4}, crest {:.4} m (H = {:.4} m, {:+.1} %), crest (half-height centre) at {:.3} s (theory {:.3} s, {:+.2} %)",
                result.particles,
                result.steps,
                result.wall_time,
                result.l2,
                result.crest,
                case.height(),
                100.0 * (result.crest / case.height() - 1.0),
                result.crest_time,
                result.theory_crest_time,
                100.0 * (result.crest_time / result.theory_crest_time - 1.0)
            );
        }
        Ok(())
    })
}
