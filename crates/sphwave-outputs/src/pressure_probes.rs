//! Pressure probes at fixed points (as DualSPHysics's MeasureTool).

use crate::kernel_samplers::{KernelSampler, Reconstruction};
use crate::probes::{Probe, ProbeRecorder};
use sphwave_core::{Real, Vector};
use sphwave_kernels::Kernel;
use std::ops::RangeInclusive;

/// A pressure probe at a fixed point: the fluid's pressure interpolated there from the
/// fluid particles around it ([`KernelSampler::pressure`], by default first-order
/// corrected, [`Reconstruction::Linear`]); 0 (the gauge pressure of the air) where the
/// fluid does not cover the point ([`crate::kernel_samplers::Fractions::is_covered`]).
///
/// A probe for a wall's pressure goes on the wall's face: boundary particles do not
/// enter the interpolation (their pressures are the boundary model's, not the fluid's),
/// and the linear reconstruction reads the hydrostatic pressure on the face, where the
/// Shepard average of the one-sided support would belong to a point about h/2 inside
/// the fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureProbe<const D: usize> {
    /// The point (m).
    pub position: Vector<D>,
    /// How the pressure is interpolated.
    pub reconstruction: Reconstruction,
}

impl<const D: usize> PressureProbe<D> {
    /// A probe at `position`, first-order corrected.
    pub fn new(position: Vector<D>) -> Self {
        Self {
            position,
            reconstruction: Reconstruction::Linear,
        }
    }

    /// The same probe, interpolating by `reconstruction`.
    pub fn with_reconstruction(self, reconstruction: Reconstruction) -> Self {
        Self {
            reconstruction,
            ..self
        }
    }
}

impl<const D: usize> Probe<D> for PressureProbe<D> {
    fn measure_in<K: Kernel<D>>(&self, sampler: &KernelSampler<D>, kernel: &K) -> Option<Real> {
        if !sampler.fractions(&self.position, kernel).is_covered() {
            return Some(0.0);
        }
        sampler.pressure(&self.position, kernel, self.reconstruction)
    }

    /// The probe's point.
    fn x_span(&self) -> Option<RangeInclusive<Real>> {
        Some(self.position[0]..=self.position[0])
    }
}

/// A recorder of pressure probes ([`ProbeRecorder`]).
pub type PressureRecorder<const D: usize, K> = ProbeRecorder<D, K, PressureProbe<D>>;
