//! The DualSPHysics dam-break benchmark: runs CaseDambreakVal2D and prints the particle
//! count, steps, wall time and particle-steps per second.

use anyhow::{Context, Result};
use clap::Parser;
use sphwave::core::ParticleKind;
use sphwave_examples::dam_break::DamBreakCase;
use std::time::Instant;

/// DualSPHysics's 2D dam break (CaseDambreakVal2D) as a speed benchmark.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Args {
    /// Particle spacing dp (m).
    #[arg(long, default_value_t = 0.01, help_heading = "Case")]
    dp: f64,
    /// Simulated time (s).
    #[arg(long, default_value_t = 0.5, help_heading = "Case")]
    t_end: f64,
    /// Wall thickness in particle layers.
    #[arg(long, default_value_t = 1, help_heading = "Case")]
    layers: usize,
    /// Number of threads (0: all cores).
    #[arg(long, default_value_t = 0, help_heading = "Run")]
    threads: usize,
}

fn main() -> Result<()> {
    let args = Args::parse();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("creating the thread pool")?;
    pool.install(|| run(&args))
}

fn run(args: &Args) -> Result<()> {
    let case = DamBreakCase {
        dp: args.dp,
        wall_layers: args.layers,
        ..DamBreakCase::default()
    };
    let mut sim = case.build().context("building the dam-break case")?;
    let p = &sim.state().particles;
    let (n, fluid) = (p.len(), p.count_kind(ParticleKind::Fluid));
    let d = sim.derived();
    println!(
        "dam-break: {n} particles ({fluid} fluid, {} boundary), dp = {} m, h = {:.5} m, c0 = {:.2} m/s, {} threads",
        n - fluid,
        case.dp,
        d.h,
        d.c0,
        rayon::current_num_threads()
    );
    let start = Instant::now();
    let mut particle_steps: u64 = 0;
    let mut next_report = 0.1;
    while sim.time() < args.t_end {
        let report = sim.step().context("stepping the dam break")?;
        particle_steps += sim.state().len() as u64;
        if report.time >= next_report {
            println!(
                "  t = {:.3} s, step {}, dt = {:.3e} s, excluded {}",
                report.time, report.step, report.dt, report.total_excluded
            );
            next_report += 0.1;
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = sim.state().step;
    println!(
        "steps: {steps}, wall time: {wall:.2} s, particle-steps/s: {:.3e} ({:.2} x DualSPHysics's 1.49e6), grid rebuilds: {}, excluded: {}",
        particle_steps as f64 / wall,
        particle_steps as f64 / wall / 1.49e6,
        sim.forces().rebuilds(),
        sim.exclusions().total()
    );
    Ok(())
}
