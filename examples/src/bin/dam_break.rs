//! The DualSPHysics dam-break benchmark: runs CaseDambreakVal2D (or its 3D extrusion) and
//! prints the particle count, steps, wall time, particle-steps per second and peak memory.

use anyhow::{Context, Result};
use clap::Parser;
use sphwave::core::ParticleKind;
use sphwave::kernels::Kernel;
use sphwave::{Simulation, fluid, integrators};
use sphwave_examples::dam_break::DamBreakCase;
use sphwave_scenarios::cases::IntegratorChoice;
use std::time::Instant;

/// DualSPHysics's 2D dam break (CaseDambreakVal2D) as a speed benchmark.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Particle spacing dp (m).
    #[arg(long, default_value_t = 0.01, help_heading = "Case")]
    dp: f64,
    /// Simulated time (s).
    #[arg(long, default_value_t = 0.5, help_heading = "Case")]
    t_end: f64,
    /// Stop after this many steps instead (for scaling runs).
    #[arg(long, help_heading = "Case")]
    steps: Option<u64>,
    /// Wall thickness in particle layers.
    #[arg(long, default_value_t = 1, help_heading = "Case")]
    layers: usize,
    /// Dimension: 2, or 3 for the case extruded along y.
    #[arg(long, default_value_t = 2, help_heading = "Case")]
    dim: usize,
    /// The neighbour-grid skin as a fraction of 2h (rebuilds happen when a particle has
    /// moved half of it).
    #[arg(long, default_value_t = 0.1, help_heading = "Run")]
    skin: f64,
    /// The 3D case's width along y (m).
    #[arg(long, default_value_t = 0.2, help_heading = "Case")]
    span: f64,
    /// The boundary model: "dbc" (DualSPHysics's case's) or "mdbc".
    #[arg(long, default_value = "dbc", help_heading = "Physics")]
    boundary: sphwave_scenarios::cases::BoundaryChoice,
    /// Particle shifting (Lind et al. 2012).
    #[arg(long, help_heading = "Physics")]
    shifting: bool,
    /// The time integrator: "symplectic" (DualSPHysics's case's) or "verlet" (an Euler
    /// step every 40, as DualSPHysics's VerletSteps).
    #[arg(long, default_value = "symplectic", help_heading = "Physics")]
    integrator: IntegratorChoice,
    /// Number of threads (0: all cores).
    #[arg(long, default_value_t = 0, help_heading = "Run")]
    threads: usize,
    /// Append a line `dim,threads,particles,steps,wall_s,particle_steps_per_s,bytes_per_particle`
    /// to this CSV file (for scaling studies).
    #[arg(long, help_heading = "Run")]
    record: Option<std::path::PathBuf>,
}

/// Prints an error as its message and causes alone, whatever `RUST_BACKTRACE` says
/// (`sphwave_cli::reports`).
fn main() -> std::process::ExitCode {
    sphwave_cli::reports::exit_with(try_main())
}

/// The program.
fn try_main() -> Result<()> {
    let args = Args::parse();
    // Under `mpirun -np N` (built with `--features mpi`) the ranks share one run.
    let launch = sphwave_scenarios::launches::launch()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("creating the thread pool")?;
    pool.install(|| {
        let case = DamBreakCase {
            dp: args.dp,
            wall_layers: args.layers,
            skin_fraction: args.skin,
            boundary: args.boundary,
            shifting: args.shifting,
            ..DamBreakCase::default()
        };
        let comm = launch.communicator.clone();
        let building = "building the dam-break case";
        match (args.dim, args.integrator) {
            (2, IntegratorChoice::Symplectic) => run(
                &args,
                case.build_with::<2, _>(0.0, comm, integrators::Symplectic)
                    .context(building)?,
                &launch,
            ),
            (2, IntegratorChoice::Verlet) => run(
                &args,
                case.build_with::<2, _>(0.0, comm, integrators::Verlet::default())
                    .context(building)?,
                &launch,
            ),
            (3, IntegratorChoice::Symplectic) => run(
                &args,
                case.build_with::<3, _>(args.span, comm, integrators::Symplectic)
                    .context(building)?,
                &launch,
            ),
            (3, IntegratorChoice::Verlet) => run(
                &args,
                case.build_with::<3, _>(args.span, comm, integrators::Verlet::default())
                    .context(building)?,
                &launch,
            ),
            (d, _) => anyhow::bail!("--dim must be 2 or 3, not {d}"),
        }
    })
}

/// The peak resident memory of this process (VmHWM), in bytes, where Linux tells it.
fn peak_memory() -> Option<u64> {
    memory_line("VmHWM:")
}

/// The resident memory of this process now (VmRSS), in bytes, where Linux tells it.
fn resident_memory() -> Option<u64> {
    memory_line("VmRSS:")
}

/// A `/proc/self/status` line's value in bytes.
fn memory_line(key: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

type Case<const D: usize, K, I> =
    Simulation<D, K, fluid::Tait, fluid::MonaghanArtificial, fluid::Fourtakas2019, I>;

fn run<const D: usize, K: Kernel<D>, I: integrators::Integrator<D>>(
    args: &Args,
    mut sim: Case<D, K, I>,
    launch: &sphwave_scenarios::launches::Launch,
) -> Result<()> {
    // Counted from a gathered copy, dropped at once so that it does not count in the
    // peak memory reported below.
    let (n, fluid) = {
        let p = sim.gather_particles()?;
        (p.len(), p.count_kind(ParticleKind::Fluid))
    };
    let d = sim.derived();
    let (root, ranks) = (launch.is_root(), launch.rank_of().1);
    if root {
        sphwave_scenarios::say!(
            "dam-break {D}D: {n} particles ({fluid} fluid, {} boundary), dp = {} m, h = {:.5} m, c0 = {:.2} m/s, {}, {} ranks x {} threads",
            n - fluid,
            args.dp,
            d.h,
            d.c0,
            args.integrator,
            ranks,
            rayon::current_num_threads()
        );
    }
    let start = Instant::now();
    let mut particle_steps: u64 = 0;
    let mut next_report = 0.1;
    let mut excluded = 0;
    let done = |sim: &Case<D, K, I>| match args.steps {
        Some(s) => sim.state().step >= s,
        None => sim.time() >= args.t_end,
    };
    while !done(&sim) {
        let report = sim.step().context("stepping the dam break")?;
        particle_steps += (n - report.total_excluded) as u64;
        excluded = report.total_excluded;
        if report.time >= next_report && root {
            sphwave_scenarios::say!(
                "  t = {:.3} s, step {}, dt = {:.3e} s, excluded {}",
                report.time,
                report.step,
                report.dt,
                report.total_excluded
            );
            next_report += 0.1;
        }
    }
    let wall = start.elapsed().as_secs_f64();
    if !root {
        return Ok(());
    }
    let steps = sim.state().step;
    let rate = particle_steps as f64 / wall;
    sphwave_scenarios::say!(
        "steps: {steps}, wall time: {wall:.2} s, particle-steps/s: {rate:.3e} ({:.2} x DualSPHysics's 1.49e6), grid rebuilds: {}, excluded: {}",
        rate / 1.49e6,
        sim.forces().rebuilds(),
        excluded
    );
    // Neighbours listed per particle: a half list stores each pair once.
    let list = sim.forces().neighbour_list();
    let pairs = list.pairs() * if list.is_half() { 2 } else { 1 };
    if let Some(path) = &args.record {
        use std::io::Write;
        let new = !path.exists();
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("opening {}", path.display()))?;
        if new {
            writeln!(
                f,
                "dim,threads,particles,steps,wall_s,particle_steps_per_s,bytes_per_particle"
            )?;
        }
        let bytes = peak_memory().map_or(0.0, |b| b as f64 / n as f64);
        writeln!(
            f,
            "{D},{},{n},{steps},{wall:.3},{rate:.0},{bytes:.0}",
            rayon::current_num_threads()
        )
        .with_context(|| format!("writing {}", path.display()))?;
    }
    match peak_memory() {
        Some(bytes) => sphwave_scenarios::say!(
            "neighbours per particle (within 2h + skin): {:.1}, peak memory: {:.1} MB, {:.0} bytes per particle (at the end {:.1} MB)",
            pairs as f64 / n as f64,
            bytes as f64 / 1e6,
            bytes as f64 / n as f64,
            resident_memory().unwrap_or(0) as f64 / 1e6
        ),
        None => sphwave_scenarios::say!(
            "neighbours per particle (within 2h + skin): {:.1}",
            pairs as f64 / n as f64
        ),
    }
    Ok(())
}
