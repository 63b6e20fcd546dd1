//! Running a [`Case`]: the models dispatched from the case's run-time choices to
//! monomorphised code, the gauges, load probes and ParaView frames as observers, a
//! progress report, and a summary.
//!
//! The entry points are here ([`run`], [`run_owned`], [`check`], [`check_owned`],
//! [`plan`]), compiled once for 2D and 3D ([`Compiled`]). The step's data flow reads
//! top-down: `run_jobs` (the folder, the build, the start or the restart), `stepping`
//! (the loop: a step, what is due, a diagnosis, a checkpoint), `run_outputs` (the
//! recorders, the frames and the checkpoint on rank 0). Below them: `dispatches` (the
//! models as types), `checks`, `summaries`, `fingerprints`, `recorders`,
//! `frame_writers`, `checkpoint_policies`, `diagnoses`, `ranks`, and the types that
//! both the runner and its parts use, `run_options`, `frames` and `progress_reports`.

mod checkpoint_policies;
mod checks;
mod diagnoses;
mod dispatches;
mod fingerprints;
mod frame_writers;
mod frames;
mod progress_reports;
mod ranks;
mod recorders;
mod run_jobs;
mod run_options;
mod run_outputs;
mod stepping;
mod summaries;

pub use checks::{CheckReport, REFERENCE_SPEED, REFERENCE_SPEED_3D, reference_speed};
pub use dispatches::{AnyIntegrator, ModelJob, dispatch};
pub use fingerprints::{CaseFacts, fingerprint};
pub use frames::{Frame, FrameHook, NoHook};
pub use progress_reports::{Progress, ProgressBar, Quiet};
pub use run_jobs::checkpoint_path;
pub use run_options::RunOptions;
pub use summaries::RunSummary;

use crate::cases::{Case, ParticleCounts};
use crate::errors::Error;
use checks::{CheckJob, PlanJob};
use run_jobs::RunJob;
use sphwave::core::Particles;
use std::path::Path;

/// How `case` would be split over `ranks` ranks (`sphwave check --ranks N`): each
/// rank's slabs, x range, particles and halo copies, from the case's particles sorted
/// into the run's grid.
///
/// # Errors
/// The case's build fails, or the grid has fewer slabs than `ranks`.
pub fn plan<const D: usize>(
    case: &Case<D>,
    ranks: usize,
) -> Result<Vec<sphwave::decompositions::SlabShare>, Error>
where
    Compiled: CompiledDimension<D>,
{
    Compiled::plan(case, ranks)
}

/// Builds the case (every check of the builder runs) and reports its size and cost.
pub fn check<const D: usize>(case: &Case<D>) -> Result<CheckReport, Error>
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
pub fn check_owned<const D: usize>(mut case: Case<D>) -> Result<CheckReport, Error>
where
    Compiled: CompiledDimension<D>,
{
    let counts = case.counts();
    let particles = std::mem::take(&mut case.particles);
    Compiled::check(&case, Some((particles, counts)))
}

/// Runs `case`, writing `<name>_gauges.csv`, `<name>_loads.csv`, the ParaView frames
/// (`frames/<name>_NNNNN.vtu`, `frames/<name>.pvd`) and checkpoints
/// ([`checkpoint_path`]) into `out`, which must exist, and nowhere else: the case's
/// name must be a file stem ([`sphwave_outputs::output_folders::file_stem`]), and a symbolic link planted inside
/// `out` is refused ([`OutputFolder`](sphwave_outputs::output_folders::OutputFolder)); stale temporary files of a killed run are removed.
///
/// # Errors
/// Any error of the build or of a step, a failed diagnosis
/// ([`Error::RunFailed`]), an interruption ([`Error::Interrupted`]), or
/// an I/O error; what was written before stays on disk, whole.
pub fn run<const D: usize>(
    case: &Case<D>,
    out: &Path,
    options: &RunOptions,
    progress: &mut dyn Progress,
    hook: &mut dyn FrameHook<D>,
) -> Result<RunSummary, Error>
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
) -> Result<RunSummary, Error>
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
    ) -> Result<RunSummary, Error>;
    /// [`check`] in `D` dimensions, or [`check_owned`] where `handed` holds the case's
    /// particles (taken out of it) and their counts.
    ///
    /// # Errors
    /// As [`check`].
    fn check(
        case: &Case<D>,
        handed: Option<(Particles<D>, ParticleCounts)>,
    ) -> Result<CheckReport, Error>;
    /// [`plan`] in `D` dimensions.
    ///
    /// # Errors
    /// As [`plan`].
    fn plan(case: &Case<D>, ranks: usize)
    -> Result<Vec<sphwave::decompositions::SlabShare>, Error>;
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
            ) -> Result<RunSummary, Error> {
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
            ) -> Result<CheckReport, Error> {
                dispatch(case, CheckJob { case, handed })
            }

            fn plan(
                case: &Case<$d>,
                ranks: usize,
            ) -> Result<Vec<sphwave::decompositions::SlabShare>, Error> {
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
pub fn output_files(dir: &Path) -> Result<std::collections::BTreeMap<String, Vec<u8>>, Error> {
    let io = |p: &Path, e: std::io::Error| Error::from(sphwave::Error::io(p, e));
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
