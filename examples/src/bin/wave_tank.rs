//! The numerical wave tank (issue 43): regular waves from a piston by default,
//! `--irregular` for a JONSWAP sea, `--flap` for a flap; a damping zone at the far end.
//! Writes the gauges' series, the wave height along the tank against the target, the
//! reflection coefficient one wavelength out, the spectrum there (against JONSWAP's for
//! an irregular sea), the paddle's motion, PNG pictures and ParaView frames.

use anyhow::{Context, Result, bail};
use clap::Parser;
use sphwave_examples::run_args::RunArgs;
use sphwave_examples::wave_tank::{TankModel, WaveTankCase, WaveTankResult};
use sphwave_scenarios::runs::{NoHook, ProgressBar, REFERENCE_SPEED};
use std::path::PathBuf;

/// A wave tank: a paddle, gauges along the tank, a damping zone at its end.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// An irregular sea (JONSWAP, gamma 3.3): --height is then Hm0, --period Tp.
    #[arg(long, help_heading = "Case")]
    irregular: bool,
    /// A flap hinged at the floor instead of a piston.
    #[arg(long, help_heading = "Case")]
    flap: bool,
    /// Wave height H, or Hm0 (m).
    #[arg(long, default_value_t = 0.08, help_heading = "Case")]
    height: f64,
    /// Period T, or Tp (s).
    #[arg(long, default_value_t = 1.4, help_heading = "Case")]
    period: f64,
    /// Still depth d (m).
    #[arg(long, default_value_t = 0.4, help_heading = "Case")]
    depth: f64,
    /// Particle layers in the depth, d/dp.
    #[arg(long, default_value_t = 20, help_heading = "Case")]
    d_over_dp: usize,
    /// The tank's length before its damping zone (two wavelengths long), in wavelengths.
    #[arg(long, default_value_t = 8, help_heading = "Case")]
    wavelengths: usize,
    /// Simulated time (s; default: the front past the last gauge, then 20 periods, or
    /// 100 peak periods for a sea).
    #[arg(long, help_heading = "Case")]
    t_end: Option<f64>,
    /// DualSPHysics's coefsound: c0 = coefsound sqrt(g d).
    #[arg(long, default_value_t = 20.0, help_heading = "Physics")]
    coefsound: f64,
    /// The fluid's and the walls' model (docs/validation.md, "What dissipates the wave":
    /// low-dissipation carries the wave furthest).
    #[arg(
        long,
        value_enum,
        default_value = "low-dissipation",
        help_heading = "Physics"
    )]
    model: TankModel,
    /// Output folder.
    #[arg(long, default_value = "out/wave-tank", help_heading = "Output")]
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
    if args.d_over_dp == 0 || args.wavelengths == 0 {
        bail!("--d-over-dp and --wavelengths must be at least 1");
    }
    let case = WaveTankCase {
        height: args.height,
        period: args.period,
        depth: args.depth,
        layers_in_depth: args.d_over_dp,
        wavelengths: args.wavelengths,
        irregular: args.irregular,
        flap: args.flap,
        t_end: args.t_end,
        coefsound: args.coefsound,
        model: args.model,
    };
    if args.scenario_only {
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("creating {}", args.out.display()))?;
        let path = args.out.join(format!("{}.toml", case.name()));
        sphwave::files::write_atomic(&path, case.scenario_text()?.as_bytes())?;
        sphwave_scenarios::say!("{}", path.display());
        return Ok(());
    }
    let estimate = sphwave_scenarios::check_owned(case.case()?)?;
    let built = case.case()?;
    let wave = case.wave()?;
    let t_end = case.end_time()?;
    sphwave_scenarios::say!(
        "wave tank: {} {} of {} = {} m, {} = {} s on d = {} m (L = {:.3} m, kd = {:.3}), dp = {:.4} m, {} particles, to t = {t_end:.1} s; about {:.2e} particle-steps, {:.1} min at {REFERENCE_SPEED:.0e}/s",
        if case.irregular {
            "a JONSWAP sea"
        } else {
            "regular waves"
        },
        if case.flap {
            "from a flap"
        } else {
            "from a piston"
        },
        if case.irregular { "Hm0" } else { "H" },
        case.height,
        if case.irregular { "Tp" } else { "T" },
        case.period,
        case.depth,
        wave.wavelength(),
        wave.wavenumber() * case.depth,
        case.dp(),
        built.counts().total(),
        estimate.particle_steps,
        estimate.particle_steps / REFERENCE_SPEED / 60.0,
    );
    let signal = built
        .wave_paddles
        .first()
        .context("the case has no paddle")?
        .paddle
        .signal()
        .clone();
    let paddle: Vec<(f64, f64)> = (0..=(t_end / 0.02) as usize)
        .map(|k| (k as f64 * 0.02, signal.at(k as f64 * 0.02).0))
        .collect();
    let started = args.run.start(&args.out)?;
    let options = args.run.options(&args.out, &built, &started.interrupt);
    let mut bar = ProgressBar::new(t_end, &case.name());
    let summary = started.pool.install(|| {
        sphwave_scenarios::run_owned(built, &args.out, &options, &mut bar, &mut NoHook)
    });
    bar.finish();
    let summary = summary.context("running the wave tank")?;
    if !summary.complete {
        sphwave_scenarios::say!(
            "  stopped after {} steps with a checkpoint; go on with --resume",
            summary.steps
        );
        return Ok(());
    }
    let result = WaveTankResult::new(case, summary, paddle)?;
    sphwave_scenarios::say!(
        "  {} steps in {:.0} s ({:.2e} particle-steps/s); reflection coefficient at 1 L: {:.3}",
        result.summary.steps,
        result.summary.wall_time,
        result.summary.speed,
        result.reflection
    );
    for g in &result.gauges {
        sphwave_scenarios::say!(
            "  {:>7} (x = {:6.3} m): H_mean / H = {:.3}, Hm0 / target = {:.3}, Tp = {:.3} s",
            g.name,
            g.x,
            g.mean_height,
            g.hm0,
            g.peak_period
        );
    }
    result.write(&args.out).context("writing the results")?;
    sphwave_scenarios::say!(
        "outputs in {}: summary.csv, {name}_heights.png, {name}_gauges.png, {name}_spectrum.png, {name}_paddle.png, {name}_gauges.csv, frames/*.pvd",
        args.out.display(),
        name = result.case.name()
    );
    Ok(())
}
