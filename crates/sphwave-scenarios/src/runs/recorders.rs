//! The series a run streams to CSV, together: free-surface gauges, loads, and (where the
//! case has any) pressure and run-up probes and floating bodies' motions, with their
//! checkpoint state.

use crate::cases::Case;
use crate::errors::Error;
use sphwave::core::{Real, from_xyz};
use sphwave::integrators::State;
use sphwave::kernels::Kernel;
use sphwave::{observers::Observer, observers::StepReport};
use sphwave_outputs::{
    body_motions::MotionRecorder, gauges::FreeSurfaceGauge, gauges::GaugeRecorder,
    kernel_samplers::Period, loads::LoadRecorder, output_folders::OutputFolder,
    pressure_probes::PressureProbe, pressure_probes::PressureRecorder, run_up_probes::RunUpProbe,
    run_up_probes::RunUpRecorder, series::RecorderState, series::SampledSeries, series::SeriesRow,
};

/// Every recorder of a run.
#[derive(Debug)]
pub(crate) struct Recorders<const D: usize, K> {
    /// `<name>_gauges.csv`.
    pub gauges: GaugeRecorder<D, K>,
    /// `<name>_loads.csv`.
    pub loads: LoadRecorder,
    /// `<name>_pressures.csv`, if the case has pressure probes.
    pub pressures: Option<PressureRecorder<D, K>>,
    /// `<name>_run_ups.csv`, if the case has run-up probes.
    pub run_ups: Option<RunUpRecorder<K, D>>,
    /// `<name>_<body>_motion.csv` for each floating body.
    pub motions: Vec<MotionRecorder>,
}

/// A series' names and samples, as a run's summary keeps them.
pub(crate) fn named(series: &SampledSeries) -> (Vec<String>, Vec<SeriesRow>) {
    (series.columns().to_vec(), series.samples().to_vec())
}

impl<const D: usize, K: Kernel<D>> Recorders<D, K> {
    /// The recorders of `case`, writing `<stem>_*.csv` in `folder`.
    pub fn create(
        case: &Case<D>,
        folder: &OutputFolder,
        stem: &str,
        kernel: K,
    ) -> Result<Self, Error> {
        let dp = case.parameters.dp;
        let interval = case.output.sample_interval;
        // Probes at a periodic seam see the particles beyond it.
        let periods = Period::of_domain(&case.domain.0, &case.domain.1, case.periodic);
        let gauges = case
            .gauges
            .iter()
            .map(|g| {
                FreeSurfaceGauge::new(from_xyz::<D>(g.x, g.y, 0.0), g.z_min, g.z_max, dp / 4.0)
            })
            .collect();
        let names: Vec<&str> = case.gauges.iter().map(|g| g.name.as_str()).collect();
        let gauges = GaugeRecorder::create(
            folder.file(format!("{stem}_gauges.csv"))?,
            &names,
            gauges,
            kernel,
            interval,
        )?
        .with_periods(periods);
        let (rho0, g) = (case.parameters.rho0, case.parameters.gravity);
        let loads = LoadRecorder::create(
            folder.file(format!("{stem}_loads.csv"))?,
            D,
            case.probes.clone(),
            rho0,
            g.max(Real::MIN_POSITIVE),
            interval,
        )?;
        let pressures = if case.pressures.is_empty() {
            None
        } else {
            let probes = case
                .pressures
                .iter()
                .map(|p| PressureProbe::new(p.at).with_reconstruction(p.reconstruction))
                .collect();
            let names: Vec<&str> = case.pressures.iter().map(|p| p.name.as_str()).collect();
            let path = folder.file(format!("{stem}_pressures.csv"))?;
            Some(
                PressureRecorder::create(path, &names, probes, kernel, interval)?
                    .with_periods(periods),
            )
        };
        let run_ups = if case.run_ups.is_empty() {
            None
        } else {
            let mut probes = Vec::new();
            for r in &case.run_ups {
                let mut probe = RunUpProbe::new(r.points.clone(), r.layer, dp / 4.0)?;
                probe.threshold = r.threshold;
                probe.y = r.y;
                probes.push(probe);
            }
            let names: Vec<&str> = case.run_ups.iter().map(|r| r.name.as_str()).collect();
            let path = folder.file(format!("{stem}_run_ups.csv"))?;
            Some(
                RunUpRecorder::create(path, &names, probes, kernel, interval)?
                    .with_periods(periods),
            )
        };
        let mut motions = Vec::new();
        for f in &case.floating {
            let path = folder.file(format!("{stem}_{}_motion.csv", f.name))?;
            motions.push(MotionRecorder::new(f.body.body, &f.name, D, interval)?.writing_to(path)?);
        }
        Ok(Self {
            gauges,
            loads,
            pressures,
            run_ups,
            motions,
        })
    }

    /// Whether any series has a sample due at `time`.
    pub fn is_due(&self, time: Real) -> bool {
        self.gauges.series().is_due(time)
            || self.loads.series().is_due(time)
            || self
                .pressures
                .as_ref()
                .is_some_and(|p| p.series().is_due(time))
            || self
                .run_ups
                .as_ref()
                .is_some_and(|r| r.series().is_due(time))
            || self.motions.iter().any(|m| m.series().is_due(time))
    }

    /// Samples what is due after a step (`report`); true if the gauges sampled.
    pub fn observe(&mut self, report: &StepReport, state: &State<D>) -> Result<bool, Error> {
        let sampled = self.gauges.samples().len();
        self.gauges.observe(report, state)?;
        Observer::<D>::observe(&mut self.loads, report, state)?;
        if let Some(p) = &mut self.pressures {
            p.observe(report, state)?;
        }
        if let Some(r) = &mut self.run_ups {
            r.observe(report, state)?;
        }
        for m in &mut self.motions {
            m.sample(report.time, state)?;
        }
        Ok(self.gauges.samples().len() > sampled)
    }

    /// The first samples, of the initial state (t = 0): the probes that read the
    /// particles alone (the loads need a step's accelerations).
    pub fn start(&mut self, state: &State<D>) -> Result<(), Error> {
        let report = StepReport::default();
        self.gauges.observe(&report, state)?;
        if let Some(p) = &mut self.pressures {
            p.observe(&report, state)?;
        }
        if let Some(r) = &mut self.run_ups {
            r.observe(&report, state)?;
        }
        Ok(())
    }

    /// The recorders' states, for a checkpoint: gauges, loads, pressures, run-ups (an
    /// empty state for a recorder the case has not), then each floating body's motion.
    pub fn snapshot(&self) -> Vec<RecorderState> {
        let empty = || RecorderState {
            next: 0.0,
            samples: Vec::new(),
        };
        let mut states = vec![
            self.gauges.series().snapshot(),
            self.loads.series().snapshot(),
            self.pressures
                .as_ref()
                .map_or_else(empty, |p| p.series().snapshot()),
            self.run_ups
                .as_ref()
                .map_or_else(empty, |r| r.series().snapshot()),
        ];
        states.extend(self.motions.iter().map(|m| m.series().snapshot()));
        states
    }

    /// Goes on from a checkpoint's states ([`Recorders::snapshot`]'s order).
    ///
    /// # Errors
    /// `StateMismatch` if the checkpoint holds another number of series than this case
    /// records.
    pub fn restore(&mut self, states: Vec<RecorderState>) -> Result<(), Error> {
        if states.len() != 4 + self.motions.len() {
            return Err(Error::from(sphwave::core::Error::StateMismatch {
                reason: format!(
                    "the checkpoint holds {} series, this case records {}",
                    states.len(),
                    4 + self.motions.len()
                ),
            }));
        }
        let mut states = states.into_iter();
        let mut next = || {
            states.next().unwrap_or(RecorderState {
                next: 0.0,
                samples: Vec::new(),
            })
        };
        let (gauges, loads, pressures, run_ups) = (next(), next(), next(), next());
        for m in &mut self.motions {
            m.series_mut().restore(next())?;
        }
        self.gauges.series_mut().restore(gauges)?;
        self.loads.series_mut().restore(loads)?;
        if let Some(p) = &mut self.pressures {
            p.series_mut().restore(pressures)?;
        }
        if let Some(r) = &mut self.run_ups {
            r.series_mut().restore(run_ups)?;
        }
        Ok(())
    }
}
