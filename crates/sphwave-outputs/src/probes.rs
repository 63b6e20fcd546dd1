//! Probes that read one number from the particles (a water level, a pressure, a run-up),
//! and the observer that samples a set of them (in memory, and to CSV if asked).

use crate::kernel_samplers::{KernelSampler, Period};
use crate::series::{SampledSeries, SeriesRow};
use crate::{Error, Result};
use sphwave_core::{Particles, Real};
use sphwave_kernels::Kernel;
use std::ops::RangeInclusive;
use std::path::Path;

/// A probe: one number from the particles at an instant, or `None` where there is
/// nothing to read (a dry gauge).
pub trait Probe<const D: usize> {
    /// The probe's reading from a sampler of the particles ([`KernelSampler`]).
    fn measure_in<K: Kernel<D>>(&self, sampler: &KernelSampler<D>, kernel: &K) -> Option<Real>;

    /// The span of the first coordinate of the points at which the probe queries the
    /// sampler, or `None` where it cannot say (the default). When every probe of a
    /// recorder gives its span, the recorder's sampler copies only the particles those
    /// points can see ([`KernelSampler::within_spans`]) instead of all of them, with the
    /// same readings.
    fn x_span(&self) -> Option<RangeInclusive<Real>> {
        None
    }
}

/// An observer that samples probes of one kind at a fixed interval of simulated time
/// and streams their readings to a CSV file, one column per probe (see
/// [`SampledSeries`] for the schedule): [`crate::gauges::GaugeRecorder`] for free-surface
/// gauges, and the same for pressure and run-up probes.
#[derive(Debug)]
pub struct ProbeRecorder<const D: usize, K, P> {
    probes: Vec<P>,
    kernel: K,
    periods: [Option<Period>; D],
    series: SampledSeries,
}

impl<const D: usize, K: Kernel<D>, P: Probe<D>> ProbeRecorder<D, K, P> {
    /// A recorder of `probes` (named by `names`, the columns), sampling every
    /// `interval` seconds (0: every step), in memory only
    /// ([`ProbeRecorder::writing_to`] adds a CSV file).
    ///
    /// # Errors
    /// [`sphwave_core::Error::LengthMismatch`] if `names` and `probes` differ in length.
    pub fn new(names: &[&str], probes: Vec<P>, kernel: K, interval: Real) -> Result<Self> {
        if names.len() != probes.len() {
            return Err(sphwave_core::Error::LengthMismatch {
                what: "probe names",
                found: names.len(),
                expected: probes.len(),
            }
            .into());
        }
        Ok(Self {
            series: SampledSeries::new(names, interval),
            probes,
            kernel,
            periods: [None; D],
        })
    }

    /// The recorder, its probes seeing across the periodic axes of `periods`
    /// ([`KernelSampler::with_periods`]; [`Period::of_domain`] gives a simulation's).
    pub fn with_periods(mut self, periods: [Option<Period>; D]) -> Self {
        self.periods = periods;
        self
    }

    /// The recorder, streaming its samples to the CSV file `path` too.
    ///
    /// # Errors
    /// An I/O error naming the file.
    pub fn writing_to(mut self, path: impl AsRef<Path>) -> Result<Self> {
        self.series.write_to(path)?;
        Ok(self)
    }

    /// [`ProbeRecorder::new`] writing to `path` ([`ProbeRecorder::writing_to`]).
    ///
    /// # Errors
    /// [`sphwave_core::Error::LengthMismatch`] if `names` and `probes` differ in length; an I/O error.
    pub fn create(
        path: impl AsRef<Path>,
        names: &[&str],
        probes: Vec<P>,
        kernel: K,
        interval: Real,
    ) -> Result<Self> {
        Self::new(names, probes, kernel, interval)?.writing_to(path)
    }

    /// Samples now if the time has come.
    ///
    /// # Errors
    /// An I/O error of the CSV file.
    pub fn sample(&mut self, time: Real, particles: &Particles<D>) -> Result<()> {
        if !self.series.is_due(time) {
            return Ok(());
        }
        let values = if self.probes.is_empty() {
            Vec::new()
        } else {
            let sampler = self.sampler(particles);
            self.probes
                .iter()
                .map(|p| p.measure_in(&sampler, &self.kernel))
                .collect()
        };
        self.series.record(time, values)
    }

    /// The sampler the probes read: of the particles their spans can see where each
    /// gives one and no axis is periodic (where images from the far end count too),
    /// else of all the particles.
    fn sampler(&self, particles: &Particles<D>) -> KernelSampler<D> {
        let support = self.kernel.support_radius();
        let spans: Option<Vec<_>> = self.probes.iter().map(Probe::x_span).collect();
        match spans {
            Some(spans) if self.periods.iter().all(Option::is_none) => {
                KernelSampler::within_spans(particles, support, &spans)
            }
            _ => KernelSampler::new(particles, support).with_periods(self.periods),
        }
    }

    /// The probes.
    pub fn probes(&self) -> &[P] {
        &self.probes
    }

    /// The series: samples, CSV path, checkpoint state ([`SampledSeries`]).
    pub fn series(&self) -> &SampledSeries {
        &self.series
    }

    /// The series, to restore it from a checkpoint.
    pub fn series_mut(&mut self) -> &mut SampledSeries {
        &mut self.series
    }

    /// The samples taken so far (also on disk, if the recorder writes a file).
    pub fn samples(&self) -> &[SeriesRow] {
        self.series.samples()
    }

    /// The CSV file's path, if the recorder writes one.
    pub fn path(&self) -> Option<&Path> {
        self.series.path()
    }
}

impl<const D: usize, K: Kernel<D>, P: Probe<D>> sphwave::observers::Observer<D>
    for ProbeRecorder<D, K, P>
{
    type Error = Error;

    fn observe(
        &mut self,
        report: &sphwave::observers::StepReport,
        state: &sphwave_integrators::State<D>,
    ) -> Result<()> {
        self.sample(report.time, &state.particles)
    }
}
