//! What a run measured ([`RunSummary`]): its counts, steps and times, and its series in
//! memory.

use super::dispatches::RunSimulation;
use crate::cases::ParticleCounts;
use sphwave::ExclusionCounts;
use sphwave::core::Real;
use sphwave::fluid::{DensityDiffusion, Viscosity};
use sphwave::kernels::Kernel;
use sphwave_outputs::series::SeriesRow;
use std::time::Instant;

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
    pub(super) fn of_rank<const D: usize, K, V, Df>(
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
