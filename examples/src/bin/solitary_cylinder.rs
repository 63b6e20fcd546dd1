//! A solitary wave against a vertical circular cylinder standing on the bed, in 3D
//! (sphwave_examples::solitary_cylinder): the run-up on its front, the inline force
//! and its peak, ParaView frames.

use anyhow::{Context, Result};
use clap::Parser;
use sphwave_examples::plots::{Curve, line_chart};
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::solitary_cylinder::{CylinderCase, CylinderResult};
use sphwave_scenarios::runs::{NoHook, ProgressBar, reference_speed};
use std::path::PathBuf;

/// A solitary wave from a Rayleigh piston strikes a vertical circular cylinder on the
/// bed of a 3D flume: the run-up on its front (a gauge 1.5 dp before its face), the
/// inline force series and its peak, ParaView frames. Writes the scenario file it ran
/// (`cylinder.toml`), the gauge and load series, two charts and `summary.csv`.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// The cylinder's diameter (m).
    #[arg(long, default_value_t = CylinderCase::default().diameter, help_heading = "Case")]
    diameter: f64,
    /// The cylinder axis's x (m; the paddle's face is at 0).
    #[arg(long, default_value_t = CylinderCase::default().x, help_heading = "Case")]
    x: f64,
    /// The cylinder axis's y (m; default: the middle of the width).
    #[arg(long, help_heading = "Case")]
    y: Option<f64>,
    /// Wave height H/d.
    #[arg(long, default_value_t = CylinderCase::default().ratio, help_heading = "Case")]
    ratio: f64,
    /// Still-water depth d (m).
    #[arg(long, default_value_t = CylinderCase::default().depth, help_heading = "Case")]
    depth: f64,
    /// The flume's width (m).
    #[arg(long, default_value_t = CylinderCase::default().width, help_heading = "Case")]
    width: f64,
    /// The far wall's x (m).
    #[arg(long, default_value_t = CylinderCase::default().length, help_heading = "Case")]
    length: f64,
    /// Particle spacing (m).
    #[arg(long, default_value_t = CylinderCase::default().dp, help_heading = "Case")]
    dp: f64,
    /// End time (s).
    #[arg(long, default_value_t = CylinderCase::default().t_end, help_heading = "Case")]
    t_end: f64,
    /// c0 = coefsound sqrt(g d).
    #[arg(long, default_value_t = CylinderCase::default().coefsound, help_heading = "Physics")]
    coefsound: f64,
    /// ParaView frame interval (s; 0: none).
    #[arg(long, default_value_t = CylinderCase::default().frame_interval, help_heading = "Output")]
    frame_interval: f64,
    /// Output folder.
    #[arg(long, default_value = "out/cylinder", help_heading = "Output")]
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
    let case = CylinderCase {
        depth: args.depth,
        ratio: args.ratio,
        diameter: args.diameter,
        x: args.x,
        y: args.y,
        width: args.width,
        length: args.length,
        dp: args.dp,
        coefsound: args.coefsound,
        t_end: args.t_end,
        frame_interval: args.frame_interval,
    };
    // The file is written first, so that an error names its line.
    let file = args.out.join("cylinder.toml");
    let text = case.scenario();
    std::fs::write(&file, &text).with_context(|| format!("writing {}", file.display()))?;
    let name = file.display().to_string();
    let built = sphwave_scenarios::Scenario::parse(&text, &name)?.build_in::<3>(&name, &text)?;
    let estimate = sphwave_scenarios::check(&built)?;
    sphwave_scenarios::say!(
        "solitary wave H/d = {} against a cylinder of diameter {} m at ({}, {}) m: d = {} m, dp = {} m (d/dp = {:.0}), {} particles, to t = {} s",
        case.ratio,
        case.diameter,
        case.x,
        case.axis_y(),
        case.depth,
        case.dp,
        case.depth / case.dp,
        built.counts().total(),
        case.t_end
    );
    sphwave_scenarios::say!(
        "  about {:.2e} particle-steps: {:.0} min at {:.0e} particle-steps/s (2 cores)",
        estimate.particle_steps,
        estimate.particle_steps / reference_speed::<3>() / 60.0,
        reference_speed::<3>()
    );
    let options = args.run.options(&args.out, &built, &started.interrupt);
    let mut bar = ProgressBar::new(case.t_end, "cylinder");
    let summary = started
        .pool
        .install(|| sphwave_scenarios::run(&built, &args.out, &options, &mut bar, &mut NoHook));
    bar.finish();
    let summary = summary.context("running the cylinder case")?;
    if !summary.complete {
        sphwave_scenarios::say!(
            "  stopped after {} steps with a checkpoint; go on with --resume",
            summary.steps
        );
        return Ok(());
    }
    let series = |name: &str| -> Result<Vec<(f64, f64)>> {
        summary
            .gauge(name)
            .or_else(|| summary.load(name))
            .with_context(|| format!("no series {name}"))
    };
    let (fx, front, upstream) = (
        series("cylinder_Fx")?,
        series("front")?,
        series("upstream")?,
    );
    let result = CylinderResult::from_series(&fx, &front, &upstream)
        .context("empty series: the run wrote no samples")?;
    let h = case.ratio * case.depth;
    sphwave_scenarios::say!(
        "  {} steps in {:.0} s ({:.2e} particle-steps/s): peak F_x {:.3} N at {:.2} s, run-up R = {:.4} m (R/H = {:.2}) at {:.2} s, upstream crest {:.4} m ({:.2} H)",
        summary.steps,
        summary.wall_time,
        summary.speed,
        result.peak_force.0,
        result.peak_force.1,
        result.run_up.0,
        result.run_up.0 / h,
        result.run_up.1,
        result.upstream_crest,
        result.upstream_crest / h
    );
    let csv = args.out.join("summary.csv");
    std::fs::write(
        &csv,
        format!(
            "diameter_m,x_m,y_m,ratio,depth_m,dp_m,particles,steps,wall_s,peak_fx_n,peak_fx_t_s,run_up_m,run_up_over_h,run_up_t_s,upstream_crest_m\n{},{},{},{},{},{},{},{},{:.1},{:.6e},{:.4},{:.6e},{:.4},{:.4},{:.6e}\n",
            case.diameter,
            case.x,
            case.axis_y(),
            case.ratio,
            case.depth,
            case.dp,
            built.counts().total(),
            summary.steps,
            summary.wall_time,
            result.peak_force.0,
            result.peak_force.1,
            result.run_up.0,
            result.run_up.0 / h,
            result.run_up.1,
            result.upstream_crest
        ),
    )
    .with_context(|| format!("writing {}", csv.display()))?;
    let above = |s: &[(f64, f64)]| -> Vec<(f64, f64)> {
        let base = s.first().map_or(0.0, |p| p.1);
        s.iter().map(|&(t, v)| (t, v - base)).collect()
    };
    line_chart(
        &args.out.join("inline_force.png"),
        "Inline force on the cylinder",
        "t (s)",
        "F_x (N)",
        &[Curve {
            label: "F_x",
            points: &fx,
            markers: false,
        }],
    )?;
    line_chart(
        &args.out.join("run_up.png"),
        "Free surface above still water: the pile's front and upstream",
        "t (s)",
        "eta (m)",
        &[
            Curve {
                label: "front (run-up)",
                points: &above(&front),
                markers: false,
            },
            Curve {
                label: "upstream (x / 2)",
                points: &above(&upstream),
                markers: false,
            },
        ],
    )?;
    Ok(())
}
