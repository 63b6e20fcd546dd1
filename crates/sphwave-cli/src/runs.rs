//! Running a [`Case`]: the models dispatched from the case's run-time choices to
//! monomorphised code, the gauges, load probes and ParaView frames as observers, a
//! progress report, and a summary.

use crate::cases::{
    BoundaryChoice, Case, DiffusionChoice, IntegratorChoice, KernelChoice, ParticleCounts,
    ViscosityChoice,
};
use crate::checkpoint_policies::CheckpointPolicy;
use crate::diagnoses::{StepOutcome, diagnose};
use crate::errors::CliError;
use crate::frame_writers::FrameWriter;
use crate::ranks::{DUE, FAILED, INTERRUPT, Ranks, SAVE};
use crate::recorders::{Recorders, named};
use sphwave::boundaries::GhostNodes;
use sphwave::communicators::Communicator;
use sphwave::core::{Particles, Real};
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
    ExclusionCounts, SimulationBuilder, boundary_models::English2022Mdbc, checkpoints::Checkpoint,
    models::FromParameters, observers::StepReport,
};
use sphwave_outputs::{
    output_folders::OutputFolder, series::RecorderState, series::SeriesRow, vtk::VtkFrames,
};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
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

impl<const D: usize> Integrator<D> for AnyIntegrator {
    fn step<S: System<D>>(
        &mut self,
        state: &mut State<D>,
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
            AnyIntegrator::Symplectic(i) => Integrator::<D>::evaluations_per_step(i),
            AnyIntegrator::Verlet(i) => Integrator::<D>::evaluations_per_step(i),
        }
    }
}

/// Code generic over the models, run with the types a [`Case`] chose, in `D`
/// dimensions.
pub trait ModelJob<const D: usize = 2> {
    /// What the job returns.
    type Output;
    /// Runs with kernel `K`, viscosity `V` and diffusion `Df` (and the Tait EOS).
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>;
}

/// Calls `job` with the model types of `case.physics`.
pub fn dispatch<const D: usize, J: ModelJob<D>>(case: &Case<D>, job: J) -> J::Output {
    match case.physics.kernel {
        KernelChoice::WendlandC2 => dispatch_viscosity::<D, WendlandC2<D>, J>(case, job),
        KernelChoice::CubicSpline => dispatch_viscosity::<D, CubicSpline<D>, J>(case, job),
    }
}

fn dispatch_viscosity<const D: usize, K, J>(case: &Case<D>, job: J) -> J::Output
where
    K: Kernel<D> + FromParameters<Tait>,
    J: ModelJob<D>,
{
    match case.physics.viscosity {
        ViscosityChoice::Artificial => dispatch_diffusion::<D, K, MonaghanArtificial, J>(case, job),
        ViscosityChoice::Laminar => dispatch_diffusion::<D, K, Laminar, J>(case, job),
    }
}

fn dispatch_diffusion<const D: usize, K, V, J>(case: &Case<D>, job: J) -> J::Output
where
    K: Kernel<D> + FromParameters<Tait>,
    V: Viscosity + FromParameters<Tait>,
    J: ModelJob<D>,
{
    match case.physics.diffusion {
        DiffusionChoice::None => job.run::<K, V, NoDiffusion>(),
        DiffusionChoice::MolteniColagrossi => job.run::<K, V, MolteniColagrossi2009>(),
        DiffusionChoice::Fourtakas => job.run::<K, V, Fourtakas2019>(),
    }
}

/// Builds a case's simulation with the chosen models, from `particles` where the case's
/// own were handed over ([`run_owned`]; the case then holds none), else from a copy of
/// the case's.
fn build<const D: usize, K, V, Df>(
    case: &Case<D>,
    particles: Option<Particles<D>>,
    ranks: &Ranks,
) -> sphwave::core::Result<sphwave::Simulation<D, K, Tait, V, Df, AnyIntegrator>>
where
    K: Kernel<D> + FromParameters<Tait>,
    V: Viscosity + FromParameters<Tait>,
    Df: DensityDiffusion + FromParameters<Tait>,
{
    let (lo, hi) = case.domain;
    let particles = particles.unwrap_or_else(|| case.particles.clone());
    let ghosts = if case.physics.boundary == BoundaryChoice::Mdbc {
        Some(GhostNodes::from_shapes(&particles, &case.shapes)?)
    } else {
        None
    };
    let mut builder = SimulationBuilder::new(particles, case.parameters, lo, hi)
        .kernel::<K>()
        .viscosity::<V>()
        .diffusion::<Df>()
        .integrator(AnyIntegrator::from(case.physics.integrator))
        .periodic_axes(case.periodic);
    for p in &case.pistons {
        builder = builder.motion(p.body, Box::new(Piston::new(p.law, p.start)));
    }
    for f in &case.floating {
        builder = builder.floating(f.body.clone());
    }
    if let Some(ghosts) = ghosts {
        if ghosts.count() == 0 {
            return Err(sphwave::core::Error::InvalidParameter {
                name: "boundary",
                value: case.shapes.len() as Real,
                reason: "mdbc needs the shape of at least one boundary body (no particle has a ghost node)",
            });
        }
        let velocity = case.physics.boundary_velocity.velocity();
        builder = builder.boundary_model(English2022Mdbc::new(ghosts, velocity));
    }
    if let Some(comm) = &ranks.0 {
        builder = builder.communicator(Arc::clone(comm));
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
    /// The estimated peak memory (bytes): the program's own 4.2 MB and about 270 bytes a
    /// particle in 2D, 450 in 3D (docs/performance.md, "Memory": 245 and 420 measured
    /// on the dam break).
    pub memory: Real,
}

/// The measured 2-thread speed of docs/performance.md, used for the time estimates
/// (particle-steps per second): the whole 2D dam break on the 2-core development
/// machine runs at 5.0 x 10^6 with the AVX-512 build of the pair loop, and about 7 %
/// slower with the baseline build; the estimate takes 4.5 x 10^6.
pub const REFERENCE_SPEED: Real = 4.5e6;

/// The 2-thread speed of a 3D case, used for its time estimates (particle-steps per
/// second): `examples/still_tank_3d.toml` (coefh 1.2, about 300 neighbours in a
/// support, 63 % of the particles in walls) ran at 2.7 x 10^5 on the 2-core development
/// machine (2026-12-18); the 3D dam break with fewer neighbours at 1.2 x 10^6
/// (docs/performance.md).
pub const REFERENCE_SPEED_3D: Real = 3.0e5;

/// The reference speed of a `D`-dimensional case ([`REFERENCE_SPEED`],
/// [`REFERENCE_SPEED_3D`]).
pub fn reference_speed<const D: usize>() -> Real {
    if D == 3 {
        REFERENCE_SPEED_3D
    } else {
        REFERENCE_SPEED
    }
}

/// How `case` would be split over `ranks` ranks (`sphwave check --ranks N`): each
/// rank's slabs, x range, particles and halo copies, from the case's particles sorted
/// into the run's grid.
///
/// # Errors
/// The case's build fails, or the grid has fewer slabs than `ranks`.
pub fn plan<const D: usize>(
    case: &Case<D>,
    ranks: usize,
) -> Result<Vec<sphwave::decompositions::SlabShare>, CliError>
where
    Compiled: CompiledDimension<D>,
{
    Compiled::plan(case, ranks)
}

struct PlanJob<'a, const D: usize>(&'a Case<D>, usize);

impl<const D: usize> ModelJob<D> for PlanJob<'_, D> {
    type Output = Result<Vec<sphwave::decompositions::SlabShare>, CliError>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let mut sim = build::<D, K, V, Df>(self.0, None, &Ranks(None))?;
        // The first evaluation builds the grid the plan reads.
        sim.first_time_step()?;
        Ok(sim.slab_plan(self.1)?)
    }
}

struct CheckJob<'a, const D: usize> {
    case: &'a Case<D>,
    /// The case's particles, taken out of it ([`check_owned`]), with their counts.
    handed: Option<(Particles<D>, ParticleCounts)>,
}

impl<const D: usize> ModelJob<D> for CheckJob<'_, D> {
    type Output = Result<CheckReport, CliError>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let case = self.case;
        let (particles, counts) = match self.handed {
            Some((p, counts)) => (Some(p), counts),
            None => (None, case.counts()),
        };
        let mut sim = build::<D, K, V, Df>(case, particles, &Ranks(None))?;
        let first_dt = sim.first_time_step()?;
        let steps = (case.output.t_end / first_dt).ceil();
        Ok(CheckReport {
            counts,
            h: sim.derived().h,
            c0: sim.derived().c0,
            first_dt,
            steps,
            particle_steps: steps * counts.total() as Real,
            memory: PROGRAM_BYTES + bytes_per_particle::<D>() * counts.total() as Real,
        })
    }
}

/// Builds the case (every check of the builder runs) and reports its size and cost.
pub fn check<const D: usize>(case: &Case<D>) -> Result<CheckReport, CliError>
where
    Compiled: CompiledDimension<D>,
{
    Compiled::check(case, None)
}

/// [`check`] of a case that the caller no longer needs: its particles go into the
/// check's simulation instead of a copy of them, so that the check's peak memory is
/// its simulation's alone (a main job that checks a case, then builds it again for the
/// run, never holds the case's particles beside a simulation).
///
/// # Errors
/// As [`check`].
pub fn check_owned<const D: usize>(mut case: Case<D>) -> Result<CheckReport, CliError>
where
    Compiled: CompiledDimension<D>,
{
    let counts = case.counts();
    let particles = std::mem::take(&mut case.particles);
    Compiled::check(&case, Some((particles, counts)))
}

/// The program's own resident memory before its particles (binary, libraries, thread
/// stacks): the smallest dam break's peak, 4.2 MB (docs/performance.md, "Memory").
const PROGRAM_BYTES: Real = 4.2e6;

/// The peak resident memory a particle of a run holds: 245 bytes in 2D and 420 in 3D
/// above the program's own, measured on the dam break at 10^5 to 10^6 particles
/// (docs/performance.md, "Memory", commit ccb43b6), with a margin for the outputs'
/// buffers.
fn bytes_per_particle<const D: usize>() -> Real {
    if D == 3 { 450.0 } else { 270.0 }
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
pub struct Frame<'a, const D: usize = 2> {
    /// The simulated time (s).
    pub time: Real,
    /// The particles.
    pub particles: &'a Particles<D>,
    /// Each particle's speed (m/s).
    pub speed: &'a [Real],
    /// Each particle's vorticity (1/s): in 2D positive anticlockwise in the x-z plane,
    /// in 3D the magnitude of the curl (`sphwave::fields::vorticity`).
    pub vorticity: &'a [Real],
}

/// Code that sees every frame (for pictures).
pub trait FrameHook<const D: usize = 2> {
    /// Called after a frame is written.
    fn frame(&mut self, frame: &Frame<'_, D>) -> sphwave_outputs::Result<()>;
}

impl<const D: usize, F: FnMut(&Frame<'_, D>) -> sphwave_outputs::Result<()>> FrameHook<D> for F {
    fn frame(&mut self, frame: &Frame<'_, D>) -> sphwave_outputs::Result<()> {
        self(frame)
    }
}

/// No frame hook.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHook;

impl<const D: usize> FrameHook<D> for NoHook {
    fn frame(&mut self, _frame: &Frame<'_, D>) -> sphwave_outputs::Result<()> {
        Ok(())
    }
}

/// What a run measured ([`Default`]: nothing, an unfinished run of no particles).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    /// Particle counts at the start.
    pub counts: ParticleCounts,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock time (s) of this call: a run resumed from a checkpoint counts the time
    /// since it resumed (the checkpoint keeps no wall time, so that a resumed run writes
    /// the same bytes as one run straight through).
    pub wall_time: Real,
    /// Mean speed over this call (particle-steps per second): the steps taken since it
    /// started or resumed, over its wall time.
    pub speed: Real,
    /// Wall-clock time (s) of this call spent inside `Simulation::step`: what a bare
    /// loop over the same steps would take; the rest of `wall_time` is the runner's
    /// (the build, recording, frames, checkpoints, progress).
    pub step_time: Real,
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
    /// The pressure probes' names.
    pub pressure_names: Vec<String>,
    /// The pressure samples (Pa; also in `<name>_pressures.csv`).
    pub pressures: Vec<SeriesRow>,
    /// The run-up probes' names.
    pub run_up_names: Vec<String>,
    /// The run-up samples (elevation z, m; also in `<name>_run_ups.csv`).
    pub run_ups: Vec<SeriesRow>,
    /// Each floating body's name and motion samples (the columns of
    /// `sphwave_outputs::body_motions::motion_columns`; also in
    /// `<name>_<body>_motion.csv`).
    pub motions: Vec<(String, Vec<SeriesRow>)>,
    /// The largest fluid speed (m/s) at the frames and the gauges' sampling times.
    pub max_speed: Real,
    /// The frames written (time, file).
    pub frames: Vec<(Real, String)>,
    /// Whether the run reached its end time (false after `stop_after_steps`).
    pub complete: bool,
}

impl RunSummary {
    /// Counts, steps and times, no series: the summary on a rank other than 0 of a
    /// decomposed run (rank 0 holds the series), and the base of rank 0's.
    fn of_rank<const D: usize, K, V, Df>(
        counts: ParticleCounts,
        sim: &RunSimulation<D, K, V, Df>,
        first_step: u64,
        complete: bool,
        start: Instant,
        exclusions: ExclusionCounts,
    ) -> Self
    where
        K: Kernel<D>,
        V: Viscosity,
        Df: DensityDiffusion,
    {
        let wall_time = start.elapsed().as_secs_f64();
        let steps = sim.state().step;
        RunSummary {
            counts,
            steps,
            wall_time,
            speed: (steps - first_step) as Real * counts.total() as Real / wall_time.max(1e-9),
            step_time: 0.0,
            excluded: exclusions.total(),
            gauge_names: Vec::new(),
            gauges: Vec::new(),
            load_names: Vec::new(),
            loads: Vec::new(),
            pressure_names: Vec::new(),
            pressures: Vec::new(),
            run_up_names: Vec::new(),
            run_ups: Vec::new(),
            motions: Vec::new(),
            max_speed: 0.0,
            frames: Vec::new(),
            complete,
        }
    }

    /// The share of the wall time spent inside `Simulation::step` (0 to 1): one less
    /// the runner's overhead against a bare loop over the same steps, counting the build
    /// and the first outputs as overhead too.
    pub fn stepping_share(&self) -> Real {
        if self.wall_time > 0.0 {
            self.step_time / self.wall_time
        } else {
            0.0
        }
    }

    /// A gauge's series (t, z), by name; dry samples left out.
    pub fn gauge(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.gauge_names, &self.gauges, name)
    }

    /// A load column's series (t, value), by name (`<probe>_Cx`, ...).
    pub fn load(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.load_names, &self.loads, name)
    }

    /// A pressure probe's series (t, p), by name.
    pub fn pressure(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.pressure_names, &self.pressures, name)
    }

    /// A run-up probe's series (t, z), by name; samples with no water on the line left
    /// out.
    pub fn run_up(&self, name: &str) -> Option<Vec<(Real, Real)>> {
        column(&self.run_up_names, &self.run_ups, name)
    }

    /// A floating body's motion series (t, value) of one column (`"z"`, `"pitch"`,
    /// ...; `sphwave_outputs::body_motions::motion_columns`), by the body's name, in
    /// `dim` dimensions.
    pub fn motion(&self, body: &str, column_name: &str, dim: usize) -> Option<Vec<(Real, Real)>> {
        let (_, rows) = self.motions.iter().find(|m| m.0 == body)?;
        let names: Vec<String> = sphwave_outputs::body_motions::motion_columns(dim)
            .iter()
            .map(|c| c.to_string())
            .collect();
        column(&names, rows, column_name)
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

/// How a run is saved and watched.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Write a checkpoint every this many steps (0: not by count).
    pub checkpoint_steps: u64,
    /// Write a checkpoint every this many wall-clock seconds (0: not by time).
    pub checkpoint_seconds: Real,
    /// Stop with a diagnosis once more than this fraction of the fluid particles has
    /// been excluded (left the domain, non-finite, density out of limits).
    pub max_excluded_fraction: Real,
    /// Stop (after a checkpoint) once this call has taken this many steps; the run is
    /// then incomplete and goes on with `resume`.
    pub stop_after_steps: Option<u64>,
    /// Go on from the checkpoint in the output folder.
    pub resume: bool,
    /// Set (by a SIGINT or SIGTERM handler) to stop the run after a checkpoint.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Run as one rank of a run decomposed over this communicator's ranks
    /// ([`sphwave::SimulationBuilder::communicator`]): every rank calls [`run`] with the
    /// same case and options; rank 0 writes every file (from the whole run's state,
    /// gathered when a sample, a frame or a checkpoint is due) and reports progress,
    /// the others write nothing. The files are those of a run on one process, bit for
    /// bit. `None`: one process.
    pub communicator: Option<Arc<dyn Communicator>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            checkpoint_steps: 0,
            checkpoint_seconds: 600.0,
            max_excluded_fraction: 0.01,
            stop_after_steps: None,
            resume: false,
            interrupt: None,
            communicator: None,
        }
    }
}

/// The checkpoint file of `case` in the output folder `out`: `<name>.checkpoint` (the
/// name is not checked here; [`run`] refuses a name that is not a safe file stem).
pub fn checkpoint_path<const D: usize>(out: &Path, case: &Case<D>) -> std::path::PathBuf {
    out.join(format!("{}.checkpoint", case.name))
}

struct RunJob<'a, const D: usize> {
    case: &'a Case<D>,
    /// The case's particles where they were handed over (the case then holds none).
    particles: Option<Particles<D>>,
    /// The case's particle counts and [`fingerprint`], taken before any hand-over.
    facts: CaseFacts,
    out: &'a Path,
    options: &'a RunOptions,
    progress: &'a mut dyn Progress,
    hook: &'a mut dyn FrameHook<D>,
}

/// What a run keeps of the case's particles once the simulation holds them: their
/// counts and the case's [`fingerprint`].
#[derive(Debug, Clone, Copy)]
pub struct CaseFacts {
    counts: ParticleCounts,
    fingerprint: u32,
}

impl CaseFacts {
    fn of<const D: usize>(case: &Case<D>) -> Self {
        Self {
            counts: case.counts(),
            fingerprint: fingerprint(case),
        }
    }
}

/// The frame schedule: every `interval` from 0, and the extra times, merged, sorted.
fn frame_schedule<const D: usize>(case: &Case<D>) -> Result<Vec<Real>, CliError> {
    let o = &case.output;
    let mut times = o.frame_times.clone();
    if o.frame_interval > 0.0 {
        let n = (o.t_end / o.frame_interval).floor();
        if !(n <= 1e6) {
            return Err(CliError::Invalid {
                path: String::from("<case>"),
                field: String::from("output.frame_interval"),
                value: o.frame_interval.to_string(),
                reason: String::from("more than a million frames"),
            });
        }
        let n = n as usize;
        times.extend((0..=n).map(|k| k as Real * o.frame_interval));
    }
    times.retain(|t| t.is_finite() && *t <= o.t_end);
    times.sort_by(Real::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    Ok(times)
}

/// A fingerprint of a case (CRC-32 of its description and initial particles), kept in
/// the checkpoint so that a checkpoint of another case is refused.
pub fn fingerprint<const D: usize>(case: &Case<D>) -> u32 {
    let mut h = crc32fast::Hasher::new();
    let description = format!(
        "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
        case.name,
        case.parameters,
        case.domain,
        case.physics,
        case.shapes,
        case.pistons,
        case.gauges,
        case.probes,
        case.pressures,
        case.run_ups,
        case.output
    );
    h.update(description.as_bytes());
    let p = &case.particles;
    for i in 0..p.len() {
        for a in 0..D {
            h.update(&p.position[i][a].to_le_bytes());
        }
        h.update(&p.mass[i].to_le_bytes());
        h.update(&p.density[i].to_le_bytes());
    }
    h.finalize()
}

/// The runner's own state in a checkpoint (its opaque block, through serde and
/// postcard like the rest of the file).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct RunnerState {
    fingerprint: u32,
    /// [`Recorders::snapshot`].
    recorders: Vec<RecorderState>,
    frames: Vec<(Real, String)>,
    next_frame: u64,
    max_speed: Real,
}

impl RunnerState {
    fn encode(&self) -> Result<Vec<u8>, CliError> {
        postcard::to_stdvec(self).map_err(|e| {
            CliError::from(sphwave::Error::Encode {
                what: "the runner's state",
                message: e.to_string(),
            })
        })
    }

    fn decode(bytes: &[u8]) -> Result<Self, String> {
        match postcard::from_bytes::<Self>(bytes) {
            Ok(state) if state.recorders.iter().all(|r| r.next.is_finite()) => Ok(state),
            Ok(_) => Err(String::from(
                "a recorder's next sampling time is not finite",
            )),
            Err(e) => Err(e.to_string()),
        }
    }
}

impl<const D: usize> ModelJob<D> for RunJob<'_, D> {
    type Output = Result<RunSummary, CliError>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let RunJob {
            case,
            particles,
            facts,
            out,
            options,
            progress,
            hook,
        } = self;
        let start = Instant::now();
        let ranks = Ranks(options.communicator.clone());
        let mut quiet = Quiet;
        let progress: &mut dyn Progress = if ranks.is_root() {
            progress
        } else {
            &mut quiet
        };
        // Every file lies inside `out`: the name is a label, each path is checked;
        // before the build, so that a bad folder costs nothing. Only rank 0 writes.
        let stem = sphwave_outputs::output_folders::file_stem(&case.name)?;
        let folder = ranks.together(if ranks.is_root() {
            open_folders(out).map(Some)
        } else {
            Ok(None)
        })?;
        let mut sim = ranks
            .together(build::<D, K, V, Df>(case, particles, &ranks).map_err(CliError::from))?;
        let kernel = *sim.forces().kernel();
        let outputs = folder
            .map(|(folder, frames)| {
                RunOutputs::create(case, facts, &folder, &frames, stem, kernel, hook)
            })
            .transpose();
        let mut outputs = ranks.together(outputs)?;
        let checkpoint = checkpoint_path(out, case);
        start_outputs(
            &mut sim,
            outputs.as_mut(),
            case,
            facts.fingerprint,
            options.resume.then_some(checkpoint.as_path()),
            &ranks,
            progress,
        )?;
        let first_step = sim.state().step;
        let stepping = Stepping {
            case,
            counts: facts.counts,
            options,
            ranks: &ranks,
            checkpoint: &checkpoint,
            start,
        };
        let (complete, step_time) = step_to_end(&mut sim, outputs.as_mut(), &stepping, progress)?;
        let (_, exclusions) = sim.gather_exclusions()?;
        let summary = match outputs {
            Some(outputs) => {
                outputs.summary(case, facts, &sim, first_step, complete, start, exclusions)
            }
            None => {
                RunSummary::of_rank(facts.counts, &sim, first_step, complete, start, exclusions)
            }
        };
        Ok(RunSummary {
            step_time,
            ..summary
        })
    }
}

/// Opens the output folder and its `frames` folder, removing a killed run's stale
/// temporary files.
fn open_folders(out: &Path) -> Result<(OutputFolder, OutputFolder), CliError> {
    let folder = OutputFolder::open(out)?;
    let frames_folder = folder.folder("frames")?;
    for f in [&folder, &frames_folder] {
        f.remove_stale_temporaries()?;
    }
    Ok((folder, frames_folder))
}

/// Records the initial state (rank 0, from the whole run's), or (with `resume_from`)
/// restores the simulation on every rank and, on rank 0, the recorders and the frames
/// from the checkpoint at that path, which must be of the case of `fingerprint`.
fn start_outputs<const D: usize, K, V, Df>(
    sim: &mut RunSimulation<D, K, V, Df>,
    outputs: Option<&mut RunOutputs<'_, D, K>>,
    case: &Case<D>,
    fingerprint: u32,
    resume_from: Option<&Path>,
    ranks: &Ranks,
    progress: &mut dyn Progress,
) -> Result<(), CliError>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let Some(checkpoint) = resume_from else {
        let state = if ranks.is_decomposed() {
            std::borrow::Cow::Owned(sim.gather_state()?)
        } else {
            std::borrow::Cow::Borrowed(sim.state())
        };
        let started = outputs.map_or(Ok(()), |o| o.start(&state));
        return ranks.together(started);
    };
    // Every rank reads the checkpoint (a shared folder) and restores its share.
    let runner = self::resume(sim, checkpoint, fingerprint, ranks)?;
    let restored = outputs.map_or(Ok(()), |o| o.restore(runner, case));
    ranks.together(restored)?;
    progress.log(&format!(
        "resumed from {} at step {}, t = {:.4} s",
        checkpoint.display(),
        sim.state().step,
        sim.time()
    ));
    Ok(())
}

/// The simulation a run steps: the models chosen by the case, Tait, either integrator.
type RunSimulation<const D: usize, K, V, Df> =
    sphwave::Simulation<D, K, Tait, V, Df, AnyIntegrator>;

/// What a run writes: the gauge, load, pressure and run-up series, the ParaView frames
/// and the checkpoint (with the runner's own state: the recorders and the frames so far).
struct RunOutputs<'h, const D: usize, K> {
    recorders: Recorders<D, K>,
    frames: FrameWriter<'h, D, K>,
    frames_dir: std::path::PathBuf,
    checkpoint: std::path::PathBuf,
    fingerprint: u32,
}

impl<'h, const D: usize, K: Kernel<D>> RunOutputs<'h, D, K> {
    /// The recorders and the frame writer of `case` in `folder` (frames in
    /// `frames_folder`), with files named from `stem`.
    fn create(
        case: &Case<D>,
        facts: CaseFacts,
        folder: &OutputFolder,
        frames_folder: &OutputFolder,
        stem: &str,
        kernel: K,
        hook: &'h mut dyn FrameHook<D>,
    ) -> Result<Self, CliError> {
        let frames_dir = frames_folder.path().to_path_buf();
        Ok(Self {
            recorders: Recorders::create(case, folder, stem, kernel)?,
            frames: FrameWriter::new(
                VtkFrames::create(&frames_dir, stem)?,
                frame_schedule(case)?,
                kernel,
                (case.domain, case.periodic),
                hook,
            ),
            frames_dir,
            checkpoint: folder.file(format!("{stem}.checkpoint"))?,
            fingerprint: facts.fingerprint,
        })
    }

    /// Records the initial state (the whole run's).
    fn start(&mut self, state: &State<D>) -> Result<(), CliError> {
        self.recorders.start(state)?;
        self.frames.start(state)
    }

    /// Goes on from a checkpoint's runner state: the recorders and the frames so far.
    fn restore(&mut self, runner: RunnerState, case: &Case<D>) -> Result<(), CliError> {
        self.recorders.restore(runner.recorders)?;
        self.frames.resume(
            VtkFrames::resume(&self.frames_dir, &case.name, runner.frames)?,
            runner.next_frame as usize,
            runner.max_speed,
        );
        Ok(())
    }

    /// The runner's own state, for a checkpoint.
    fn runner_state(&self) -> RunnerState {
        RunnerState {
            fingerprint: self.fingerprint,
            recorders: self.recorders.snapshot(),
            frames: self.frames.frames().to_vec(),
            next_frame: self.frames.next() as u64,
            max_speed: self.frames.max_speed(),
        }
    }

    /// Whether a series sample or a frame is due at `time`.
    fn is_due(&self, time: Real) -> bool {
        self.recorders.is_due(time) || self.frames.is_due(time)
    }

    /// Samples the series due at this step, and writes the frame due.
    fn record(&mut self, report: &StepReport, state: &State<D>) -> Result<(), CliError> {
        if self.recorders.observe(report, state)? {
            self.frames.note_speeds(&state.particles);
        }
        self.frames.write_if_due(report.time, state)
    }

    /// The run's summary, its series in memory.
    #[allow(clippy::too_many_arguments)]
    fn summary<V, Df>(
        self,
        case: &Case<D>,
        facts: CaseFacts,
        sim: &RunSimulation<D, K, V, Df>,
        first_step: u64,
        complete: bool,
        start: Instant,
        exclusions: ExclusionCounts,
    ) -> RunSummary
    where
        V: Viscosity,
        Df: DensityDiffusion,
    {
        let recorders = &self.recorders;
        let (pressure_names, pressures) = recorders
            .pressures
            .as_ref()
            .map_or_else(Default::default, |p| named(p.series()));
        let (run_up_names, run_ups) = recorders
            .run_ups
            .as_ref()
            .map_or_else(Default::default, |r| named(r.series()));
        RunSummary {
            gauge_names: case.gauges.iter().map(|g| g.name.clone()).collect(),
            gauges: recorders.gauges.samples().to_vec(),
            load_names: recorders.loads.columns().to_vec(),
            loads: recorders.loads.samples().to_vec(),
            pressure_names,
            pressures,
            run_up_names,
            run_ups,
            motions: recorders
                .motions
                .iter()
                .map(|m| (m.name().to_owned(), m.samples().to_vec()))
                .collect(),
            max_speed: self.frames.max_speed(),
            frames: self.frames.frames().to_vec(),
            ..RunSummary::of_rank(facts.counts, sim, first_step, complete, start, exclusions)
        }
    }
}

/// Writes a checkpoint of the whole run, with the runner's state, at `checkpoint`: a
/// collective call ([`sphwave::Simulation::write_checkpoint`]: one file in one process;
/// on several ranks each rank's piece, then rank 0's manifest).
fn save<const D: usize, K, V, Df>(
    sim: &RunSimulation<D, K, V, Df>,
    outputs: Option<&RunOutputs<'_, D, K>>,
    checkpoint: &Path,
    ranks: &Ranks,
) -> Result<(), CliError>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let extra = match outputs {
        Some(o) => o.runner_state().encode(),
        None => Ok(Vec::new()),
    };
    let extra = ranks.together(extra)?;
    // Rank 0's path went through the output folder's checks.
    let path = outputs.map_or(checkpoint, |o| o.checkpoint.as_path());
    Ok(sim.write_checkpoint(path, extra)?)
}

/// What [`step_to_end`] steps by: the case, the options, the ranks, the checkpoint's
/// path (every rank's) and the wall-clock start of this call.
struct Stepping<'a, const D: usize> {
    case: &'a Case<D>,
    counts: ParticleCounts,
    options: &'a RunOptions,
    ranks: &'a Ranks,
    checkpoint: &'a Path,
    start: Instant,
}

/// Steps `sim` to the case's end time, recording every step: true at the end (with a
/// last checkpoint), false where a chunk of `options.stop_after_steps` ends first, with
/// the wall-clock seconds spent inside `Simulation::step`. A
/// step that fails (after a frame of the failed state, in one process), a run
/// diagnosed as failing (non-finite values, the time step at its floor, too many
/// exclusions: after a last frame and checkpoint) and an interruption (after a
/// checkpoint) stop it with an error.
///
/// On several ranks ([`Ranks`]) the ranks agree after every step on what is due (one
/// small collective), and gather the whole run's state only for a sample, a frame or a
/// diagnosis; rank 0 holds `outputs`, the others `None`.
fn step_to_end<const D: usize, K, V, Df>(
    sim: &mut RunSimulation<D, K, V, Df>,
    mut outputs: Option<&mut RunOutputs<'_, D, K>>,
    stepping: &Stepping<'_, D>,
    progress: &mut dyn Progress,
) -> Result<(bool, Real), CliError>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let &Stepping {
        case,
        counts,
        options,
        ranks,
        checkpoint,
        start,
    } = stepping;
    let t_end = case.output.t_end;
    let first_step = sim.state().step;
    let mut policy = CheckpointPolicy::new(options, first_step);
    let mut step_time = 0.0;
    while sim.time() < t_end {
        let before = sim.exclusions();
        let stepping = Instant::now();
        let stepped = sim.step();
        step_time += stepping.elapsed().as_secs_f64();
        let report = match stepped {
            Ok(r) => r,
            Err(e) => {
                // The failed state, for a look in ParaView; no checkpoint of it.
                if let (Some(o), false) = (outputs.as_deref_mut(), ranks.is_decomposed()) {
                    let _ = o.frames.write(sim.time(), sim.state());
                }
                return Err(e.into());
            }
        };
        // Exclusions and a clamped step are the only ways to a diagnosis.
        let trouble = report.clamped || report.newly_excluded > 0;
        let decision = policy.after_step(report.step);
        let mut flags = 0;
        if outputs.as_deref().is_some_and(|o| o.is_due(report.time)) {
            flags |= DUE;
        }
        if decision.save && ranks.is_root() {
            flags |= SAVE;
        }
        if decision.interrupted {
            flags |= INTERRUPT;
        }
        let flags = ranks.agree(flags);
        let whole = if ranks.is_decomposed() && (flags & DUE != 0 || trouble) {
            Some(sim.gather_state()?)
        } else {
            None
        };
        let state = whole.as_ref().unwrap_or(sim.state());
        let recorded = match outputs.as_deref_mut() {
            Some(o) if flags & DUE != 0 => o.record(&report, state),
            _ => Ok(()),
        };
        ranks.together(recorded)?;
        if trouble {
            let diagnosis =
                diagnose_step(sim, &report, state, before, options, ranks, counts.fluid)?;
            if ranks.agree(if diagnosis.is_some() { FAILED } else { 0 }) != 0 {
                let framed = match outputs.as_deref_mut() {
                    Some(o) => o.frames.write(report.time, state),
                    None => Ok(()),
                };
                ranks.together(framed)?;
                save(sim, outputs.as_deref(), checkpoint, ranks)?;
                return Err(CliError::RunFailed {
                    step: report.step,
                    time: report.time,
                    diagnosis: diagnosis
                        .unwrap_or_else(|| String::from("diagnosed on rank 0 (reported there)")),
                });
            }
        }
        if report.newly_excluded > 0 {
            progress.log(&format!(
                "t = {:.4} s: {} fluid particle(s) excluded ({} in all)",
                report.time, report.newly_excluded, report.total_excluded
            ));
        }
        let elapsed = start.elapsed().as_secs_f64().max(1e-9);
        let speed = (report.step - first_step) as Real * counts.total() as Real / elapsed;
        progress.step(&report, speed);
        if flags & (SAVE | INTERRUPT) != 0 {
            save(sim, outputs.as_deref(), checkpoint, ranks)?;
        }
        if flags & INTERRUPT != 0 {
            return Err(CliError::Interrupted {
                step: report.step,
                time: report.time,
                checkpoint: outputs.as_deref().map_or_else(
                    || String::from("(rank 0's)"),
                    |o| o.checkpoint.display().to_string(),
                ),
            });
        }
        if decision.chunk_done && sim.time() < t_end {
            return Ok((false, step_time));
        }
    }
    // The final state, for a later look or a longer run.
    save(sim, outputs.as_deref(), checkpoint, ranks)?;
    Ok((true, step_time))
}

/// The diagnosis of a step with exclusions or a clamped time step
/// ([`diagnose`]), from the whole run's state, excluded particles and counts (on
/// rank 0; `None` on the others).
fn diagnose_step<const D: usize, K, V, Df>(
    sim: &RunSimulation<D, K, V, Df>,
    report: &StepReport,
    state: &State<D>,
    before: ExclusionCounts,
    options: &RunOptions,
    ranks: &Ranks,
    fluid: usize,
) -> Result<Option<String>, CliError>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let before = ranks.sum(before);
    let (excluded, after) = sim.gather_exclusions()?;
    if !ranks.is_root() {
        return Ok(None);
    }
    let outcome = StepOutcome {
        report,
        state,
        excluded: &excluded,
        before,
        after,
    };
    Ok(diagnose(&outcome, options.max_excluded_fraction, fluid))
}

/// Reads the checkpoint at `path`, which must be of the case of fingerprint `fp`; with
/// the runner's own state from it.
fn read_checkpoint<const D: usize>(
    path: &Path,
    fp: u32,
) -> Result<(Checkpoint<D>, RunnerState), CliError> {
    let checkpoint = Checkpoint::<D>::read(path)?;
    let runner = RunnerState::decode(&checkpoint.extra)
        .map_err(|why| refusal(path, &format!("its run state does not decode: {why}")))?;
    if runner.fingerprint != fp {
        return Err(refusal(
            path,
            &format!(
                "it belongs to another case (or another version of this one): its case's \
                 fingerprint is {:08x}, this case's {fp:08x}",
                runner.fingerprint
            ),
        )
        .into());
    }
    Ok((checkpoint, runner))
}

/// The refusal of the checkpoint at `path`, for `reason`.
fn refusal(path: &Path, reason: &str) -> sphwave::Error {
    sphwave::Error::Checkpoint {
        path: path.to_path_buf(),
        reason: reason.to_owned(),
    }
}

/// Restores `sim` from the checkpoint at `path`, which must be of the case of
/// fingerprint `fp`; returns the runner's own state from it. On several ranks every
/// rank reads the file, the ranks agree that all could, and restore together.
fn resume<const D: usize, K, V, Df>(
    sim: &mut sphwave::Simulation<D, K, Tait, V, Df, AnyIntegrator>,
    path: &Path,
    fp: u32,
    ranks: &Ranks,
) -> Result<RunnerState, CliError>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let (checkpoint, runner) = ranks.together(read_checkpoint::<D>(path, fp))?;
    let restored = sim.restore(checkpoint).map_err(|e| match e {
        sphwave::core::Error::StateMismatch { reason } => refusal(path, &reason).into(),
        e => CliError::from(e),
    });
    ranks.together(restored)?;
    Ok(runner)
}

/// Runs `case`, writing `<name>_gauges.csv`, `<name>_loads.csv`, the ParaView frames
/// (`frames/<name>_NNNNN.vtu`, `frames/<name>.pvd`) and checkpoints
/// ([`checkpoint_path`]) into `out`, which must exist, and nowhere else: the case's
/// name must be a file stem ([`sphwave_outputs::output_folders::file_stem`]), and a symbolic link planted inside
/// `out` is refused ([`OutputFolder`]); stale temporary files of a killed run are removed.
///
/// # Errors
/// Any error of the build or of a step, a failed diagnosis
/// ([`CliError::RunFailed`]), an interruption ([`CliError::Interrupted`]), or
/// an I/O error; what was written before stays on disk, whole.
pub fn run<const D: usize>(
    case: &Case<D>,
    out: &Path,
    options: &RunOptions,
    progress: &mut dyn Progress,
    hook: &mut dyn FrameHook<D>,
) -> Result<RunSummary, CliError>
where
    Compiled: CompiledDimension<D>,
{
    Compiled::run(case, None, out, options, progress, hook)
}

/// [`run`], handing the case's particles over to the simulation instead of copying
/// them, so that the run holds one set of particles rather than two (about 100 bytes a
/// particle less at its peak: docs/performance.md, "Memory"); what it writes is the
/// same, byte for byte. The main job and `sphwave run` run this way.
///
/// # Errors
/// As [`run`].
pub fn run_owned<const D: usize>(
    mut case: Case<D>,
    out: &Path,
    options: &RunOptions,
    progress: &mut dyn Progress,
    hook: &mut dyn FrameHook<D>,
) -> Result<RunSummary, CliError>
where
    Compiled: CompiledDimension<D>,
{
    let facts = CaseFacts::of(&case);
    let particles = std::mem::take(&mut case.particles);
    Compiled::run(
        &case,
        Some((particles, facts)),
        out,
        options,
        progress,
        hook,
    )
}

/// The dimensions the runner is compiled for: 2 and 3, the two impls of
/// [`CompiledDimension`] on [`Compiled`].
///
/// [`run`], [`check`] and [`plan`] reach the whole solver, once for each kernel,
/// viscosity and diffusion that [`dispatch`] can choose. In a release build generic
/// code is compiled in every crate that names its type arguments, so when these were
/// plain generic functions every binary and test binary that called them compiled the
/// solver again (a minute of CPU each). Through these two non-generic impls it is
/// compiled once, here, and callers link it.
#[derive(Debug, Clone, Copy)]
pub struct Compiled;

/// The runner's entry points in `D` dimensions, compiled in this crate (see
/// [`Compiled`]); implemented for `D` = 2 and 3 only.
pub trait CompiledDimension<const D: usize> {
    /// [`run`] in `D` dimensions, or [`run_owned`] where `handed` holds the case's
    /// particles (taken out of it) and their facts.
    ///
    /// # Errors
    /// As [`run`].
    fn run(
        case: &Case<D>,
        handed: Option<(Particles<D>, CaseFacts)>,
        out: &Path,
        options: &RunOptions,
        progress: &mut dyn Progress,
        hook: &mut dyn FrameHook<D>,
    ) -> Result<RunSummary, CliError>;
    /// [`check`] in `D` dimensions, or [`check_owned`] where `handed` holds the case's
    /// particles (taken out of it) and their counts.
    ///
    /// # Errors
    /// As [`check`].
    fn check(
        case: &Case<D>,
        handed: Option<(Particles<D>, ParticleCounts)>,
    ) -> Result<CheckReport, CliError>;
    /// [`plan`] in `D` dimensions.
    ///
    /// # Errors
    /// As [`plan`].
    fn plan(
        case: &Case<D>,
        ranks: usize,
    ) -> Result<Vec<sphwave::decompositions::SlabShare>, CliError>;
}

/// Implements [`CompiledDimension`] for one dimension by [`dispatch`]ing the jobs.
macro_rules! compiled_dimension {
    ($d:literal) => {
        impl CompiledDimension<$d> for Compiled {
            fn run(
                case: &Case<$d>,
                handed: Option<(Particles<$d>, CaseFacts)>,
                out: &Path,
                options: &RunOptions,
                progress: &mut dyn Progress,
                hook: &mut dyn FrameHook<$d>,
            ) -> Result<RunSummary, CliError> {
                let (particles, facts) = match handed {
                    Some((p, facts)) => (Some(p), facts),
                    None => (None, CaseFacts::of(case)),
                };
                let job = RunJob {
                    case,
                    particles,
                    facts,
                    out,
                    options,
                    progress,
                    hook,
                };
                dispatch(case, job)
            }

            fn check(
                case: &Case<$d>,
                handed: Option<(Particles<$d>, ParticleCounts)>,
            ) -> Result<CheckReport, CliError> {
                dispatch(case, CheckJob { case, handed })
            }

            fn plan(
                case: &Case<$d>,
                ranks: usize,
            ) -> Result<Vec<sphwave::decompositions::SlabShare>, CliError> {
                dispatch(case, PlanJob(case, ranks))
            }
        }
    };
}

compiled_dimension!(2);
compiled_dimension!(3);

/// Every file under an output folder, by path relative to it, with its bytes: to
/// compare two runs byte for byte (a restart against an uninterrupted run, 1 thread
/// against 2).
///
/// # Errors
/// An I/O error naming the file or folder.
pub fn output_files(dir: &Path) -> Result<std::collections::BTreeMap<String, Vec<u8>>, CliError> {
    let io = |p: &Path, e: std::io::Error| CliError::from(sphwave::Error::io(p, e));
    let mut out = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).map_err(|e| io(&d, e))? {
            let p = entry.map_err(|e| io(&d, e))?.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap_or(&p).display().to_string();
                let bytes = std::fs::read(&p).map_err(|e| io(&p, e))?;
                out.insert(rel, bytes);
            }
        }
    }
    Ok(out)
}
