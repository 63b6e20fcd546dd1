//! The run's loop: a step, what is due after it (samples, frames, checkpoints, on every
//! rank together), a diagnosis when particles are excluded or the step clamped, and
//! the stops (the end, a chunk's end, an interruption, a failure).

use super::checkpoint_policies::CheckpointPolicy;
use super::diagnoses::{StepOutcome, diagnose};
use super::dispatches::RunSimulation;
use super::progress_reports::Progress;
use super::ranks::{DUE, FAILED, INTERRUPT, Ranks, SAVE};
use super::run_options::RunOptions;
use super::run_outputs::{RunOutputs, save};
use crate::cases::{Case, ParticleCounts};
use crate::errors::Error;
use sphwave::ExclusionCounts;
use sphwave::core::Real;
use sphwave::fluid::{DensityDiffusion, Viscosity};
use sphwave::integrators::State;
use sphwave::kernels::Kernel;
use sphwave::observers::StepReport;
use std::path::Path;
use std::time::Instant;

/// What [`step_to_end`] steps by: the case, the options, the ranks, the checkpoint's
/// path (every rank's) and the wall-clock start of this call.
pub(super) struct Stepping<'a, const D: usize> {
    /// The case.
    pub(super) case: &'a Case<D>,
    /// Its particle counts at the start.
    pub(super) counts: ParticleCounts,
    /// The run's options.
    pub(super) options: &'a RunOptions,
    /// The ranks.
    pub(super) ranks: &'a Ranks,
    /// The checkpoint's path.
    pub(super) checkpoint: &'a Path,
    /// The wall-clock start of this call.
    pub(super) start: Instant,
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
pub(super) fn step_to_end<const D: usize, K, V, Df>(
    sim: &mut RunSimulation<D, K, V, Df>,
    mut outputs: Option<&mut RunOutputs<'_, D, K>>,
    stepping: &Stepping<'_, D>,
    progress: &mut dyn Progress,
) -> Result<(bool, Real), Error>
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
        let step_start = Instant::now();
        let stepped = sim.step();
        step_time += step_start.elapsed().as_secs_f64();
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
        let due = outputs.as_deref().is_some_and(|o| o.is_due(report.time));
        let flag = |on: bool, bit: u8| if on { bit } else { 0 };
        let flags = ranks.agree(
            flag(due, DUE)
                | flag(decision.save && ranks.is_root(), SAVE)
                | flag(decision.interrupted, INTERRUPT),
        );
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
            stop_if_diagnosed(
                sim,
                outputs.as_deref_mut(),
                stepping,
                &report,
                state,
                before,
            )?;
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
            return Err(Error::Interrupted {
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

/// After a step with exclusions or a clamped time step: its diagnosis, and where the
/// run fails, a last frame of the failed state and a checkpoint, then
/// [`Error::RunFailed`] on every rank.
fn stop_if_diagnosed<const D: usize, K, V, Df>(
    sim: &RunSimulation<D, K, V, Df>,
    mut outputs: Option<&mut RunOutputs<'_, D, K>>,
    stepping: &Stepping<'_, D>,
    report: &StepReport,
    state: &State<D>,
    before: ExclusionCounts,
) -> Result<(), Error>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    let ranks = stepping.ranks;
    let fluid = stepping.counts.fluid;
    let diagnosis = diagnose_step(sim, report, state, before, stepping.options, ranks, fluid)?;
    if ranks.agree(if diagnosis.is_some() { FAILED } else { 0 }) == 0 {
        return Ok(());
    }
    let framed = match outputs.as_deref_mut() {
        Some(o) => o.frames.write(report.time, state),
        None => Ok(()),
    };
    ranks.together(framed)?;
    save(sim, outputs.as_deref(), stepping.checkpoint, ranks)?;
    Err(Error::RunFailed {
        step: report.step,
        time: report.time,
        diagnosis: diagnosis
            .unwrap_or_else(|| String::from("diagnosed on rank 0 (reported there)")),
    })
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
) -> Result<Option<String>, Error>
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
