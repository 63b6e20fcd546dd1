//! Free-surface gauges.

use sphwave_core::{ParticleKind, Particles, Real, Vector};
use sphwave_kernels::Kernel;

/// A free-surface gauge on the vertical line through a point: it reports the highest
/// z on that line where the kernel-interpolated fluid fraction is at least one half.
///
/// Method. The fluid fraction phi(x) = sum_j V_j W(x - x_j), over fluid particles j with
/// V_j = m_j / rho_j, is the SPH interpolation of the indicator of the fluid: 1 inside,
/// and one half at a flat free surface, where half of the kernel's support is wet
/// (DualSPHysics's gauges use the same 0.5 threshold on the kernel sum). The gauge
/// samples phi on the line every `spacing` metres between `z_min` and `z_max`, takes the
/// highest sample with phi >= 0.5 whose upper neighbour has phi < 0.5, and refines the
/// crossing between the two by bisection to 1e-6 of the spacing.
///
/// Where a body spans the line (the box of case B at x = 52.5 m), boundary particles do
/// not count: with water on top of the body the gauge reports that water's surface;
/// without, the wetted level under the body (its bottom, once the water touches it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeSurfaceGauge<const D: usize> {
    /// A point on the gauge's vertical line (its last coordinate is ignored).
    pub position: Vector<D>,
    /// The lowest z sampled (m).
    pub z_min: Real,
    /// The highest z sampled (m).
    pub z_max: Real,
    /// The sampling spacing along the line (m); a quarter of dp is a good choice.
    pub spacing: Real,
}

impl<const D: usize> FreeSurfaceGauge<D> {
    /// A gauge through `position` sampling `z_min ..= z_max` every `spacing` metres.
    pub fn new(position: Vector<D>, z_min: Real, z_max: Real, spacing: Real) -> Self {
        Self {
            position,
            z_min,
            z_max,
            spacing,
        }
    }

    /// The surface elevation z on the gauge's line, or `None` if the line is dry.
    /// Returns `z_max` if the fluid reaches above it.
    pub fn measure<K: Kernel<D>>(&self, particles: &Particles<D>, kernel: &K) -> Option<Real> {
        let support = kernel.support_radius();
        let s2 = support * support;
        // The fluid particles within reach of the line: (z_j, V_j, horizontal r^2).
        let mut column: Vec<(Real, Real, Real)> = Vec::new();
        for j in 0..particles.len() {
            if particles.kind[j] != ParticleKind::Fluid {
                continue;
            }
            let x = &particles.position[j];
            let mut rh2 = 0.0;
            for a in 0..D - 1 {
                let d = x[a] - self.position[a];
                rh2 += d * d;
            }
            let z = x[D - 1];
            if rh2 < s2 && z > self.z_min - support && z < self.z_max + support {
                column.push((z, particles.mass[j] / particles.density[j], rh2));
            }
        }
        if column.is_empty() || !(self.spacing > 0.0) || !(self.z_max > self.z_min) {
            return None;
        }
        let phi = |z: Real| -> Real {
            column
                .iter()
                .map(|&(zj, v, rh2)| {
                    let dz = z - zj;
                    v * kernel.value((rh2 + dz * dz).sqrt())
                })
                .sum()
        };
        let n = ((self.z_max - self.z_min) / self.spacing).ceil() as usize;
        let z_at = |k: usize| (self.z_min + k as Real * self.spacing).min(self.z_max);
        if phi(z_at(n)) >= 0.5 {
            return Some(self.z_max);
        }
        // From the top down: the first wet sample, whose upper neighbour is dry.
        let k = (0..n).rev().find(|&k| phi(z_at(k)) >= 0.5)?;
        let (mut wet, mut dry) = (z_at(k), z_at(k + 1));
        let tolerance = 1e-6 * self.spacing;
        while dry - wet > tolerance {
            let mid = 0.5 * (wet + dry);
            if phi(mid) >= 0.5 {
                wet = mid;
            } else {
                dry = mid;
            }
        }
        Some(0.5 * (wet + dry))
    }
}

/// An observer that samples free-surface gauges at a fixed interval of simulated time
/// and streams the elevations to a CSV file, one column per gauge (see
/// [`crate::SampledSeries`] for the schedule).
#[derive(Debug)]
pub struct GaugeRecorder<const D: usize, K> {
    gauges: Vec<FreeSurfaceGauge<D>>,
    kernel: K,
    series: crate::SampledSeries,
}

impl<const D: usize, K: Kernel<D>> GaugeRecorder<D, K> {
    /// A recorder of `gauges` (named by `names`, the CSV's column headers), sampling
    /// every `interval` seconds (0: every step), writing to `path`.
    pub fn create(
        path: impl AsRef<std::path::Path>,
        names: &[&str],
        gauges: Vec<FreeSurfaceGauge<D>>,
        kernel: K,
        interval: Real,
    ) -> sphwave_core::Result<Self> {
        if names.len() != gauges.len() {
            return Err(sphwave_core::Error::LengthMismatch {
                what: "gauge names",
                found: names.len(),
                expected: gauges.len(),
            });
        }
        Ok(Self {
            series: crate::SampledSeries::create(path, names, interval)?,
            gauges,
            kernel,
        })
    }

    /// Samples now if the time has come.
    pub fn sample(&mut self, time: Real, particles: &Particles<D>) -> sphwave_core::Result<()> {
        if !self.series.is_due(time) {
            return Ok(());
        }
        let values = self
            .gauges
            .iter()
            .map(|g| g.measure(particles, &self.kernel))
            .collect();
        self.series.record(time, values)
    }

    /// The series: samples, CSV path, checkpoint state ([`crate::SampledSeries`]).
    pub fn series(&self) -> &crate::SampledSeries {
        &self.series
    }

    /// The series, to restore it from a checkpoint.
    pub fn series_mut(&mut self) -> &mut crate::SampledSeries {
        &mut self.series
    }

    /// The samples taken so far (also on disk).
    pub fn samples(&self) -> &[crate::SeriesRow] {
        self.series.samples()
    }

    /// The CSV file's path.
    pub fn path(&self) -> &std::path::Path {
        self.series.path()
    }
}

impl<const D: usize, K: Kernel<D>> crate::Observer<D> for GaugeRecorder<D, K> {
    fn observe(
        &mut self,
        report: &crate::StepReport,
        state: &sphwave_integrators::State<D>,
    ) -> sphwave_core::Result<()> {
        self.sample(report.time, &state.particles)
    }
}
