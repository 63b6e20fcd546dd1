//! Run-up probes: how high the water reaches along a bed or a wall.

use crate::Result;
use crate::kernel_samplers::KernelSampler;
use crate::probes::{Probe, ProbeRecorder};
use sphwave_core::{Real, Vector2};
use sphwave_kernels::Kernel;
use std::ops::RangeInclusive;

/// A run-up probe along a polyline on a boundary's face (a beach, a sloping wall): the
/// highest elevation z of the polyline's points where the water reaches, or `None`
/// where it reaches none.
///
/// Method. At points every `spacing` metres along the polyline, the fluid's share of the
/// support's non-solid part ([`crate::kernel_samplers::Fractions::wet_share`]) is sampled at four
/// distances off the polyline, to its left (the fluid's side: above a bed given by
/// increasing x): a quarter, a half, three quarters and the whole of `layer`. The point
/// is reached by the water where the largest of the four is at least `threshold`; the
/// run-up is the largest z, on the polyline, of a reached point. With a layer of 2 dp
/// and the threshold one half, a film one particle thick counts, also where the
/// boundary model holds it a dp or so off the face (dynamic boundary particles repel
/// the fluid to about 1.5 dp from their centres).
///
/// The polyline lies in the x-z plane; in 3D, in the vertical plane y = [`RunUpProbe::y`]
/// (a cross-section of the slope).
///
/// ```
/// use sphwave_outputs::run_up_probes::RunUpProbe;
/// use sphwave::core::Vector2;
///
/// // Along a 1:4 beach from (0, 0) to (2, 0.5), sampled every 5 mm, 2 cm into the water.
/// let probe = RunUpProbe::new(vec![Vector2::new(0.0, 0.0), Vector2::new(2.0, 0.5)], 0.02, 0.005).unwrap();
/// assert_eq!(probe.points().len(), 2);
/// assert!(RunUpProbe::new(vec![Vector2::new(0.0, 0.0)], 0.02, 0.005).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RunUpProbe {
    points: Vec<Vector2>,
    /// The thickness of the layer next to the polyline, on its left, where the water
    /// is looked for (m).
    pub layer: Real,
    /// The sampling spacing along the polyline (m).
    pub spacing: Real,
    /// The wet share at which a point counts as reached by the water.
    pub threshold: Real,
    /// In 3D, the y of the vertical plane the polyline lies in (m; unused in 2D).
    pub y: Real,
}

impl RunUpProbe {
    /// A probe along `points` (at least 2, finite, no two consecutive equal), sampled
    /// every `spacing` metres in a `layer` metres thick on its left; threshold one half.
    ///
    /// # Errors
    /// [`sphwave_core::Error::InvalidGeometry`] naming the fault; [`sphwave_core::Error::InvalidParameter`] for a
    /// spacing or a layer that is not positive and finite.
    pub fn new(points: Vec<Vector2>, layer: Real, spacing: Real) -> Result<Self> {
        if points.len() < 2 {
            return Err(sphwave_core::Error::InvalidGeometry {
                reason: format!(
                    "a run-up probe needs at least 2 points, not {}",
                    points.len()
                ),
            }
            .into());
        }
        for (k, p) in points.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(sphwave_core::Error::InvalidGeometry {
                    reason: format!("run-up point {k} is not finite"),
                }
                .into());
            }
            if k > 0 && (points[k - 1] - p).norm() == 0.0 {
                return Err(sphwave_core::Error::InvalidGeometry {
                    reason: format!("run-up points {} and {k} are the same point", k - 1),
                }
                .into());
            }
        }
        if !(spacing > 0.0 && spacing.is_finite()) {
            return Err(sphwave_core::Error::InvalidParameter {
                name: "spacing",
                value: spacing,
                reason: "the run-up probe's spacing must be positive",
            }
            .into());
        }
        if !(layer > 0.0 && layer.is_finite()) {
            return Err(sphwave_core::Error::InvalidParameter {
                name: "layer",
                value: layer,
                reason: "the run-up probe's layer must be positive",
            }
            .into());
        }
        Ok(Self {
            points,
            layer,
            spacing,
            threshold: 0.5,
            y: 0.0,
        })
    }

    /// The polyline's points.
    pub fn points(&self) -> &[Vector2] {
        &self.points
    }

    /// The sampled points: (the point on the polyline, the unit normal to its left).
    pub fn samples(&self) -> Vec<(Vector2, Vector2)> {
        let mut out = Vec::new();
        for (k, pair) in self.points.windows(2).enumerate() {
            let (a, b) = (pair[0], pair[1]);
            let length = (b - a).norm();
            let t = (b - a) / length;
            let left = Vector2::new(-t.y, t.x);
            let n = (length / self.spacing).ceil().max(1.0) as usize;
            // Every segment from its start; the last one to its end as well.
            let last = if k + 2 == self.points.len() { n } else { n - 1 };
            for i in 0..=last {
                let on = a + (b - a) * (i as Real / n as Real);
                out.push((on, left));
            }
        }
        out
    }
}

impl<const D: usize> Probe<D> for RunUpProbe {
    fn measure_in<K: Kernel<D>>(&self, sampler: &KernelSampler<D>, kernel: &K) -> Option<Real> {
        let reached = |on: &Vector2, left: &Vector2| {
            (1..=4).any(|k| {
                let p = self.off_face(on, left, k);
                let x = sphwave_core::from_xyz::<D>(p.x, self.y, p.y);
                sampler.fractions(&x, kernel).wet_share() >= self.threshold
            })
        };
        self.samples()
            .into_iter()
            .filter(|(on, left)| reached(on, left))
            .map(|(on, _)| on.y)
            .reduce(Real::max)
    }

    /// From the least to the greatest x of the points sampled off the face.
    fn x_span(&self) -> Option<RangeInclusive<Real>> {
        let xs = self
            .samples()
            .into_iter()
            .flat_map(|(on, left)| (1..=4).map(move |k| self.off_face(&on, &left, k).x));
        let (lo, hi) = xs.fold((Real::INFINITY, Real::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
        (lo <= hi).then_some(lo..=hi)
    }
}

impl RunUpProbe {
    /// The `k`th of the four points sampled off the face at `on` (k quarters of the
    /// layer along the normal `left`).
    fn off_face(&self, on: &Vector2, left: &Vector2, k: usize) -> Vector2 {
        on + left * (self.layer * k as Real / 4.0)
    }
}

/// A recorder of run-up probes ([`ProbeRecorder`]), in `D` dimensions.
pub type RunUpRecorder<K, const D: usize = 2> = ProbeRecorder<D, K, RunUpProbe>;
