//! What a run writes, on rank 0: the recorders' series, the ParaView frames and the
//! checkpoints with the runner's own state in them.

use super::dispatches::RunSimulation;
use super::fingerprints::CaseFacts;
use super::frame_writers::FrameWriter;
use super::frames::FrameHook;
use super::ranks::Ranks;
use super::recorders::{Recorders, named};
use super::summaries::RunSummary;
use crate::cases::Case;
use crate::errors::Error;
use sphwave::ExclusionCounts;
use sphwave::core::Real;
use sphwave::fluid::{DensityDiffusion, Viscosity};
use sphwave::integrators::State;
use sphwave::kernels::Kernel;
use sphwave::observers::StepReport;
use sphwave_outputs::{output_folders::OutputFolder, series::RecorderState, vtk::VtkFrames};
use std::path::Path;
use std::time::Instant;

/// The frame schedule: every `interval` from 0, and the extra times, merged, sorted.
fn frame_schedule<const D: usize>(case: &Case<D>) -> Result<Vec<Real>, Error> {
    let o = &case.output;
    let mut times = o.frame_times.clone();
    if o.frame_interval > 0.0 {
        let n = (o.t_end / o.frame_interval).floor();
        if !(n <= 1e6) {
            return Err(Error::Invalid {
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

/// The runner's own state in a checkpoint (its opaque block, through serde and
/// postcard like the rest of the file).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct RunnerState {
    pub(super) fingerprint: u32,
    /// [`Recorders::snapshot`].
    recorders: Vec<RecorderState>,
    frames: Vec<(Real, String)>,
    next_frame: u64,
    max_speed: Real,
}

impl RunnerState {
    fn encode(&self) -> Result<Vec<u8>, Error> {
        postcard::to_stdvec(self).map_err(|e| {
            Error::from(sphwave::Error::Encode {
                what: "the runner's state",
                message: e.to_string(),
            })
        })
    }

    pub(super) fn decode(bytes: &[u8]) -> Result<Self, String> {
        match postcard::from_bytes::<Self>(bytes) {
            Ok(state) if state.recorders.iter().all(|r| r.next.is_finite()) => Ok(state),
            Ok(_) => Err(String::from(
                "a recorder's next sampling time is not finite",
            )),
            Err(e) => Err(e.to_string()),
        }
    }
}

/// Opens the output folder and its `frames` folder, removing a killed run's stale
/// temporary files.
pub(super) fn open_folders(out: &Path) -> Result<(OutputFolder, OutputFolder), Error> {
    let folder = OutputFolder::open(out)?;
    let frames_folder = folder.folder("frames")?;
    for f in [&folder, &frames_folder] {
        f.remove_stale_temporaries()?;
    }
    Ok((folder, frames_folder))
}

/// What a run writes: the gauge, load, pressure and run-up series, the ParaView frames
/// and the checkpoint (with the runner's own state: the recorders and the frames so far).
pub(super) struct RunOutputs<'h, const D: usize, K> {
    recorders: Recorders<D, K>,
    pub(super) frames: FrameWriter<'h, D, K>,
    frames_dir: std::path::PathBuf,
    pub(super) checkpoint: std::path::PathBuf,
    pub(super) fingerprint: u32,
}

impl<'h, const D: usize, K: Kernel<D>> RunOutputs<'h, D, K> {
    /// The recorders and the frame writer of `case` in `folder` (frames in
    /// `frames_folder`), with files named from `stem`.
    pub(super) fn create(
        case: &Case<D>,
        facts: CaseFacts,
        folder: &OutputFolder,
        frames_folder: &OutputFolder,
        stem: &str,
        kernel: K,
        hook: &'h mut dyn FrameHook<D>,
    ) -> Result<Self, Error> {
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
    pub(super) fn start(&mut self, state: &State<D>) -> Result<(), Error> {
        self.recorders.start(state)?;
        self.frames.start(state)
    }

    /// Goes on from a checkpoint's runner state: the recorders and the frames so far.
    pub(super) fn restore(&mut self, runner: RunnerState, case: &Case<D>) -> Result<(), Error> {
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
    pub(super) fn is_due(&self, time: Real) -> bool {
        self.recorders.is_due(time) || self.frames.is_due(time)
    }

    /// Samples the series due at this step, and writes the frame due.
    pub(super) fn record(&mut self, report: &StepReport, state: &State<D>) -> Result<(), Error> {
        if self.recorders.observe(report, state)? {
            self.frames.note_speeds(&state.particles);
        }
        self.frames.write_if_due(report.time, state)
    }

    /// The run's summary, its series in memory.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn summary<V, Df>(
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
pub(super) fn save<const D: usize, K, V, Df>(
    sim: &RunSimulation<D, K, V, Df>,
    outputs: Option<&RunOutputs<'_, D, K>>,
    checkpoint: &Path,
    ranks: &Ranks,
) -> Result<(), Error>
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
