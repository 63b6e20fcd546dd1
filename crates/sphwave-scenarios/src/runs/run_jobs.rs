//! One run of a case with the models it chose ([`RunJob`]): the output folder opened,
//! the simulation built, the outputs started or restored from a checkpoint, the case
//! stepped to its end, the summary.

use super::dispatches::{ModelJob, RunSimulation, build};
use super::fingerprints::CaseFacts;
use super::frames::FrameHook;
use super::progress_reports::{Progress, Quiet};
use super::ranks::Ranks;
use super::run_options::RunOptions;
use super::run_outputs::{RunOutputs, RunnerState, open_folders};
use super::stepping::{Stepping, step_to_end};
use super::summaries::RunSummary;
use crate::cases::Case;
use crate::errors::Error;
use sphwave::checkpoints::Checkpoint;
use sphwave::core::Particles;
use sphwave::fluid::{DensityDiffusion, Tait, Viscosity};
use sphwave::kernels::Kernel;
use sphwave::models::FromParameters;
use std::path::Path;
use std::time::Instant;

/// name is not checked here; [`run`](super::run) refuses a name that is not a safe file stem).
pub fn checkpoint_path<const D: usize>(out: &Path, case: &Case<D>) -> std::path::PathBuf {
    out.join(format!("{}.checkpoint", case.name))
}

pub(super) struct RunJob<'a, const D: usize> {
    pub(super) case: &'a Case<D>,
    /// The case's particles where they were handed over (the case then holds none).
    pub(super) particles: Option<Particles<D>>,
    /// The case's particle counts and [`fingerprint`], taken before any hand-over.
    pub(super) facts: CaseFacts,
    pub(super) out: &'a Path,
    pub(super) options: &'a RunOptions,
    pub(super) progress: &'a mut dyn Progress,
    pub(super) hook: &'a mut dyn FrameHook<D>,
}

impl<const D: usize> ModelJob<D> for RunJob<'_, D> {
    type Output = Result<RunSummary, Error>;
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
        let mut sim =
            ranks.together(build::<D, K, V, Df>(case, particles, &ranks).map_err(Error::from))?;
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
) -> Result<(), Error>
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

/// Reads the checkpoint at `path`, which must be of the case of fingerprint `fp`; with
/// the runner's own state from it.
fn read_checkpoint<const D: usize>(
    path: &Path,
    fp: u32,
) -> Result<(Checkpoint<D>, RunnerState), Error> {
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
    sim: &mut RunSimulation<D, K, V, Df>,
    path: &Path,
    fp: u32,
    ranks: &Ranks,
) -> Result<RunnerState, Error>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let (checkpoint, runner) = ranks.together(read_checkpoint::<D>(path, fp))?;
    let restored = sim.restore(checkpoint).map_err(|e| match e {
        sphwave::core::Error::StateMismatch { reason } => refusal(path, &reason).into(),
        e => Error::from(e),
    });
    ranks.together(restored)?;
    Ok(runner)
}
