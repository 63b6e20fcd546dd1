//! Issue 17's example: the paper's box of case B floating at its draft, free to heave,
//! surge and pitch, and held to heave only, struck by the main job's H/d = 0.3 solitary
//! wave. Writes each run's series (with `box_Hd0.300_box_motion.csv`) in
//! `<out>/<motion>/`, and `summary.csv` and the heave, surge and pitch plots in `<out>`.

use anyhow::{Context, Result};
use clap::Parser;
use sphwave_examples::floating_box::{
    BoxMotion, MotionResult, write_motion_figures, write_motion_summary,
};
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::solitary_box::BoxCase;
use sphwave_scenarios::runs::{NoHook, ProgressBar};
use std::path::PathBuf;

/// The paper's box floating in the H/d = 0.3 solitary wave: free, and heave only.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Particle spacing dp (m); d0 = 1 m, so d0/dp = 1/dp (the main job's: 0.05).
    #[arg(long, default_value_t = 0.05, help_heading = "Case")]
    dp: f64,
    /// End time (s; default: the main job's, the crest past x = 60 m plus 4 s).
    #[arg(long, help_heading = "Case")]
    t_end: Option<f64>,
    /// Which runs: "free", "heave" or both (comma separated).
    #[arg(long, value_delimiter = ',', default_values_t = [String::from("free"), String::from("heave")], help_heading = "Case")]
    motions: Vec<String>,
    /// ParaView frame interval (s).
    #[arg(long, default_value_t = 0.5, help_heading = "Output")]
    frame_interval: f64,
    /// Output folder.
    #[arg(long, default_value = "out/floating-box", help_heading = "Output")]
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
    let mut results = Vec::new();
    for name in &args.motions {
        let motion = match name.as_str() {
            "free" => BoxMotion::Free,
            "heave" => BoxMotion::Heave,
            other => anyhow::bail!("--motions {other}: expected \"free\" or \"heave\""),
        };
        let mut case = motion.case(&BoxCase {
            dp: args.dp,
            frame_interval: args.frame_interval,
            ..BoxCase::default()
        });
        case.t_end = match args.t_end {
            Some(t) => t,
            None => case.suggested_t_end()?,
        };
        let built = case.case()?;
        let body = &built.floating[0].body;
        sphwave_scenarios::say!(
            "floating box ({}): dp = {} m (d0/dp = {:.0}), {} particles, density {:.1} kg/m^3 (mass {:.1} kg/m, I_yy {:.2} kg m^2/m), to t = {:.2} s",
            motion.name(),
            case.dp,
            case.depth / case.dp,
            built.counts().total(),
            case.floating_density(),
            body.mass,
            body.inertia[(1, 1)],
            case.t_end
        );
        let out = args.out.join(motion.name());
        std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
        let options = args.run.options(&out, &built, &started.interrupt);
        let mut bar = ProgressBar::new(case.t_end, motion.name());
        let summary = started
            .pool
            .install(|| sphwave_scenarios::run_owned(built, &out, &options, &mut bar, &mut NoHook));
        bar.finish();
        let summary = summary.with_context(|| format!("running the {} box", motion.name()))?;
        if !summary.complete {
            sphwave_scenarios::say!(
                "  stopped after {} steps with a checkpoint; go on with --resume",
                summary.steps
            );
            continue;
        }
        let r = MotionResult::new(motion, case.dp, summary);
        sphwave_scenarios::say!(
            "  {} steps in {:.0} s: heave {:+.3} / {:+.3} m, surge {:+.3} / {:+.3} m (at the end {:+.3} m), pitch {:+.2} / {:+.2} deg",
            r.summary.steps,
            r.summary.wall_time,
            r.heave.0,
            r.heave.1,
            r.surge.0,
            r.surge.1,
            r.final_surge,
            r.pitch.0,
            r.pitch.1
        );
        results.push(r);
        write_motion_summary(&args.out.join("summary.csv"), &results)?;
        write_motion_figures(&args.out, &results)?;
    }
    sphwave_scenarios::say!(
        "outputs in {}: summary.csv, floating_heave.png, floating_surge.png, floating_pitch.png, <motion>/*_box_motion.csv",
        args.out.display()
    );
    Ok(())
}
