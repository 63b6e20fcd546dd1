//! Running a [`Case`]: the models dispatched from the case's run-time choices to
//! monomorphised code, the gauges, load probes and ParaView frames as observers, a
//! progress report, and a summary.

use crate::cases::{
    Case, DiffusionChoice, IntegratorChoice, KernelChoice, ParticleCounts, ViscosityChoice,
};
use crate::errors::CliError;
use sphwave::core::{Particles, Real, Vector2};
use sphwave::fluid::{
    DensityDiffusion, Fourtakas2019, Laminar, MolteniColagrossi2009, MonaghanArtificial,
    NoDiffusion, Tait, Viscosity,
};
use sphwave::integrators::{
    Integrator, State, StepInfo, Symplectic, System, TimeStepControl, Verlet,
};
use sphwave::kernels::{CubicSpline, Kernel, WendlandC2};
use sphwave::wavemakers::Piston;
use sphwave::{
    FreeSurfaceGauge, FromParameters, GaugeRecorder, LoadRecorder, Observer, ScalarField,
    SeriesRow, SimulationBuilder, StepReport, VtkFrames,
};
use std::path::Path;
use std::time::Instant;

/// The integrator chosen at run time: one `match` per step, outside the pair loop.
#[derive(Debug, Clone, Copy)]
pub enum AnyIntegrator {
    /// [`Symplectic`].
    Symplectic(Symplectic),
    /// [`Verlet`].
    Verlet(Verlet),
}

impl From<IntegratorChoice> for AnyIntegrator {
    fn from(c: IntegratorChoice) -> Self {
        match c {
            IntegratorChoice::Symplectic => AnyIntegrator::Symplectic(Symplectic),
            IntegratorChoice::Verlet => AnyIntegrator::Verlet(Verlet::default()),
        }
    }
}

impl Integrator<2> for AnyIntegrator {
    fn step<S: System<2>>(
        &mut self,
        state: &mut State<2>,
        system: &mut S,
        control: &TimeStepControl,
    ) -> sphwave::core::Result<StepInfo> {
        match self {
            AnyIntegrator::Symplectic(i) => i.step(state, system, control),
            AnyIntegrator::Verlet(i) => i.step(state, system, control),
        }
    }

    fn evaluations_per_step(&self) -> usize {
        match self {
            AnyIntegrator::Symplectic(i) => Integrator::<2>::evaluations_per_step(i),
            AnyIntegrator::Verlet(i) => Integrator::<2>::evaluations_per_step(i),
        }
    }
}

/// Code generic over the models, run with the types a [`Case`] chose.
pub trait ModelJob {
    /// What the job returns.
    type Output;
    /// Runs with kernel `K`, viscosity `V` and diffusion `Df` (and the Tait EOS).
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<2> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>;
}

/// Calls `job` with the model types of `case.physics`.
pub fn dispatch<J: ModelJob>(case: &Case, job: J) -> J::Output {
    match case.physics.kernel {
        KernelChoice::WendlandC2 => dispatch_viscosity::<WendlandC2<2>, J>(case, job),
        KernelChoice::CubicSpline => dispatch_viscosity::<CubicSpline<2>, J>(case, job),
    }
}

fn dispatch_viscosity<K, J>(case: &Case, job: J) -> J::Output
where
    K: Kernel<2> + FromParameters<Tait>,
    J: ModelJob,
{
    match case.physics.viscosity {
        ViscosityChoice::Artificial => dispatch_diffusion::<K, MonaghanArtificial, J>(case, job),
        ViscosityChoice::Laminar => dispatch_diffusion::<K, Laminar, J>(case, job),
    }
}

fn dispatch_diffusion<K, V, J>(case: &Case, job: J) -> J::Output
where
    K: Kernel<2> + FromParameters<Tait>,
    V: Viscosity + FromParameters<Tait>,
    J: ModelJob,
{
    match case.physics.diffusion {
        DiffusionChoice::None => job.run::<K, V, NoDiffusion>(),
        DiffusionChoice::MolteniColagrossi => job.run::<K, V, MolteniColagrossi2009>(),
        DiffusionChoice::Fourtakas => job.run::<K, V, Fourtakas2019>(),
    }
}

/// Builds a case's simulation with the chosen models.
fn build<K, V, Df>(
    case: &Case,
) -> sphwave::core::Result<sphwave::Simulation<2, K, Tait, V, Df, AnyIntegrator>>
where
    K: Kernel<2> + FromParameters<Tait>,
    V: Viscosity + FromParameters<Tait>,
    Df: DensityDiffusion + FromParameters<Tait>,
{
    let (lo, hi) = case.domain;
    let mut builder = SimulationBuilder::new(case.particles.clone(), case.parameters, lo, hi)
        .kernel::<K>()
        .viscosity::<V>()
        .diffusion::<Df>()
        .integrator(AnyIntegrator::from(case.physics.integrator));
    for p in &case.pistons {
        builder = builder.motion(p.body, Box::new(Piston::new(p.law, p.start)));
    }
    builder.build()
}

/// What `sphwave check` reports: the case's size and cost, before any step is run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckReport {
    /// Particle counts.
    pub counts: ParticleCounts,
    /// The smoothing length h (m).
    pub h: Real,
    /// The reference sound speed c0 (m/s).
    pub c0: Real,
    /// The first time step (s), from the initial state.
    pub first_dt: Real,
    /// The estimated number of steps, t_end over the first dt.
    pub steps: Real,
    /// The estimated cost in particle-steps.
    pub particle_steps: Real,
    /// The estimated peak memory (bytes): about 650 bytes a particle in 2D, measured
    /// with the `dam-break` example (docs/performance.md).
    pub memory: Real,
}

/// The measured 2-thread speed of docs/performance.md, used for the time estimates
/// (particle-steps per second).
pub const REFERENCE_SPEED: Real = 2.0e6;

struct CheckJob<'a>(&'a Case);

impl ModelJob for CheckJob<'_> {
    type Output = Result<CheckReport, CliError>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<2> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let case = self.0;
        let mut sim = build::<K, V, Df>(case)?;
        let first_dt = sim.first_time_step()?;
        let counts = case.counts();
        let steps = (case.output.t_end / first_dt).ceil();
        Ok(CheckReport {
            counts,
            h: sim.derived().h,
            c0: sim.derived().c0,
            first_dt,
            steps,
            particle_steps: steps * counts.total() as Real,
            memory: 650.0 * counts.total() as Real,
        })
    }
}

/// Builds the case (every check of the builder runs) and reports its size and cost.
pub fn check(case: &Case) -> Result<CheckReport, CliError> {
    dispatch(case, CheckJob(case))
}

/// Receives the progress of a run.
pub trait Progress {
    /// After every step: the report and the mean speed so far (particle-steps/s).
    fn step(&mut self, report: &StepReport, speed: Real);
    /// A log line (the bar, if any, steps aside for it).
    fn log(&mut self, line: &str);
}

/// No progress report.
#[derive(Debug, Default, Clone, Copy)]
pub struct Quiet;

impl Progress for Quiet {
    fn step(&mut self, _report: &StepReport, _speed: Real) {}
    fn log(&mut self, _line: &str) {}
}

/// An indicatif progress bar over simulated time, with dt, particle-steps per second
/// and the ETA; log lines are printed above it.
#[derive(Debug)]
pub struct ProgressBar {
    bar: indicatif::ProgressBar,
    t_end: Real,
}

impl ProgressBar {
    /// A bar for a run to `t_end` seconds, labelled `label`.
    pub fn new(t_end: Real, label: &str) -> Self {
        let bar = indicatif::ProgressBar::new((t_end * 1000.0).round().max(1.0) as u64);
        let style =
            indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {msg} (ETA {eta})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> ");
        bar.set_style(style);
        bar.set_prefix(label.to_owned());
        Self { bar, t_end }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Progress for ProgressBar {
    fn step(&mut self, report: &StepReport, speed: Real) {
        if !report.step.is_multiple_of(20) {
            return;
        }
        self.bar
            .set_position((report.time.min(self.t_end) * 1000.0).round() as u64);
        self.bar.set_message(format!(
            "t = {:.3} / {:.1} s, dt = {:.2e} s, {:.2e} particle-steps/s",
            report.time, self.t_end, report.dt, speed
        ));
    }
    fn log(&mut self, line: &str) {
        self.bar.println(line);
    }
}

/// One ParaView frame, handed to a [`FrameHook`] as it is written.
#[derive(Debug)]
pub struct Frame<'a> {
    /// The simulated time (s).
    pub time: Real,
    /// The particles.
    pub particles: &'a Particles<2>,
    /// Each particle's speed (m/s).
    pub speed: &'a [Real],
    /// Each particle's vorticity (1/s, positive anticlockwise).
    pub vorticity: &'a [Real],
}

/// Code that sees every frame (for pictures).
pub trait FrameHook {
    /// Called after a frame is written.
    fn frame(&mut self, frame: &Frame<'_>) -> sphwave::core::Result<()>;
}

impl<F: FnMut(&Frame<'_>) -> sphwave::core::Result<()>> FrameHook for F {
    fn frame(&mut self, frame: &Frame<'_>) -> sphwave::core::Result<()> {
        self(frame)
    }
}

/// No frame hook.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHook;

impl FrameHook for NoHook {
    fn frame(&mut self, _frame: &Frame<'_>) -> sphwave::core::Result<()> {
        Ok(())
    }
}

/// What a run measured.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Particle counts at the start.
    pub counts: ParticleCounts,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock time (s).
    pub wall_time: Real,
    /// Mean speed (particle-steps per second).
    pub speed: Real,
    /// Fluid particles excluded (left the domain, non-finite, density out of limits).
    pub excluded: usize,
    /// The gauges' names.
    pub gauge_names: Vec<String>,
    /// The gauge samples (also in `<name>_gauges.csv`).
    pub gauges: Vec<SeriesRow>,
    /// The load columns' names.
    pub load_names: Vec<String>,
    /// The load samples (also in `<name>_loads.csv`).
    pub loads: Vec<SeriesRow>,
    /// The largest fluid speed seen at a frame (m/s).
    pub max_speed: Real,
    /// The frames written (time, file).
    pub frames: Vec<(Real, String)>,
}

impl RunSummary {
    /// A gauge's series (t, z), by name; dry samples left out.
    pub fn gauge(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.gauge_names, &self.gauges, name)
    }

    /// A load column's series (t, value), by name (`<probe>_Cx`, ...).
    pub fn load(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.load_names, &self.loads, name)
    }
}

fn column(names: &[String], rows: &[SeriesRow], name: &str) -> Option<Vec<(Real, Real)>> {
    let c = names.iter().position(|n| n == name)?;
    Some(
        rows.iter()
            .filter_map(|(t, v)| v.get(c).copied().flatten().map(|x| (*t, x)))
            .collect(),
    )
}

struct RunJob<'a> {
    case: &'a Case,
    out: &'a Path,
    progress: &'a mut dyn Progress,
    hook: &'a mut dyn FrameHook,
}

/// The frame schedule: every `interval` from 0, and the extra times, merged, sorted.
fn frame_schedule(case: &Case) -> Vec<Real> {
    let o = &case.output;
    let mut times = o.frame_times.clone();
    if o.frame_interval > 0.0 {
        let n = (o.t_end / o.frame_interval).floor() as usize;
        times.extend((0..=n).map(|k| k as Real * o.frame_interval));
    }
    times.retain(|t| t.is_finite() && *t <= o.t_end);
    times.sort_by(Real::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    times
}

impl ModelJob for RunJob<'_> {
    type Output = Result<RunSummary, CliError>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<2> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let RunJob {
            case,
            out,
            progress,
            hook,
        } = self;
        let start = Instant::now();
        let counts = case.counts();
        let mut sim = build::<K, V, Df>(case)?;
        let kernel = *sim.forces().kernel();
        let dp = case.parameters.dp;
        let (lo, hi) = case.domain;
        let gauges: Vec<FreeSurfaceGauge<2>> = case
            .gauges
            .iter()
            .map(|g| FreeSurfaceGauge::new(Vector2::new(g.x, 0.0), g.z_min, g.z_max, dp / 4.0))
            .collect();
        let names: Vec<&str> = case.gauges.iter().map(|g| g.name.as_str()).collect();
        let interval = case.output.sample_interval;
        let mut gauge_rec = GaugeRecorder::create(
            out.join(format!("{}_gauges.csv", case.name)),
            &names,
            gauges,
            kernel,
            interval,
        )?;
        let (rho0, g) = (case.parameters.rho0, case.parameters.gravity);
        let mut load_rec = LoadRecorder::create(
            out.join(format!("{}_loads.csv", case.name)),
            2,
            case.probes.clone(),
            rho0,
            g.max(Real::MIN_POSITIVE),
            interval,
        )?;
        let mut frames = VtkFrames::create(out.join("frames"), &case.name)?;
        let schedule = frame_schedule(case);
        let mut next_frame = 0;
        let mut max_speed: Real = 0.0;
        let mut write_frame =
            |time: Real, state: &State<2>, frames: &mut VtkFrames| -> Result<(), CliError> {
                let p = &state.particles;
                let speed = sphwave::speeds(p);
                let vorticity = sphwave::vorticity_2d(p, &kernel, lo, hi)?;
                for (s, k) in speed.iter().zip(&p.kind) {
                    if *k == sphwave::core::ParticleKind::Fluid {
                        max_speed = max_speed.max(*s);
                    }
                }
                let fields = [
                    ScalarField {
                        name: "speed",
                        values: &speed,
                    },
                    ScalarField {
                        name: "vorticity",
                        values: &vorticity,
                    },
                ];
                frames.write(time, p, &fields)?;
                hook.frame(&Frame {
                    time,
                    particles: p,
                    speed: &speed,
                    vorticity: &vorticity,
                })?;
                Ok(())
            };
        // The initial state.
        Observer::<2>::observe(&mut gauge_rec, &StepReport::default(), sim.state())?;
        if schedule.first().is_some_and(|t| *t <= 0.0) {
            write_frame(0.0, sim.state(), &mut frames)?;
            next_frame = 1;
        }
        let n_particles = counts.total() as Real;
        let t_end = case.output.t_end;
        while sim.time() < t_end {
            let report = sim.step()?;
            let state = sim.state();
            gauge_rec.observe(&report, state)?;
            Observer::<2>::observe(&mut load_rec, &report, state)?;
            if next_frame < schedule.len() && report.time + 1e-12 >= schedule[next_frame] {
                write_frame(report.time, state, &mut frames)?;
                while next_frame < schedule.len() && schedule[next_frame] <= report.time + 1e-12 {
                    next_frame += 1;
                }
            }
            if report.newly_excluded > 0 {
                progress.log(&format!(
                    "t = {:.4} s: {} fluid particle(s) excluded ({} in all)",
                    report.time, report.newly_excluded, report.total_excluded
                ));
            }
            let elapsed = start.elapsed().as_secs_f64().max(1e-9);
            progress.step(&report, report.step as Real * n_particles / elapsed);
        }
        let wall_time = start.elapsed().as_secs_f64();
        let steps = sim.state().step;
        let load_names = {
            let (names, _) = sphwave::read_csv_series(load_rec.path())?;
            names
        };
        Ok(RunSummary {
            counts,
            steps,
            wall_time,
            speed: steps as Real * n_particles / wall_time.max(1e-9),
            excluded: sim.exclusions().total(),
            gauge_names: case.gauges.iter().map(|g| g.name.clone()).collect(),
            gauges: gauge_rec.samples().to_vec(),
            load_names,
            loads: load_rec.samples().to_vec(),
            max_speed,
            frames: frames.frames().to_vec(),
        })
    }
}

/// Runs `case`, writing `<name>_gauges.csv`, `<name>_loads.csv` and the ParaView frames
/// (`frames/<name>_NNNNN.vtu`, `frames/<name>.pvd`) into `out`, which must exist.
///
/// # Errors
/// Any error of the build or of a step, or an I/O error; what was written before stays
/// on disk, whole.
pub fn run(
    case: &Case,
    out: &Path,
    progress: &mut dyn Progress,
    hook: &mut dyn FrameHook,
) -> Result<RunSummary, CliError> {
    dispatch(
        case,
        RunJob {
            case,
            out,
            progress,
            hook,
        },
    )
}
