//! The integrator trait.

use crate::{State, System, TimeStepControl};
use sphwave_core::{Real, Result};

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    /// The time step taken (s).
    pub dt: Real,
    /// Whether the step was held at its floor dt_min.
    pub clamped: bool,
}

/// A time-stepping scheme.
pub trait Integrator<const D: usize>: Send + std::fmt::Debug {
    /// Advances `state` by one step, updating `state.time` and `state.step`.
    fn step<S: System<D>>(
        &mut self,
        state: &mut State<D>,
        system: &mut S,
        control: &TimeStepControl,
    ) -> Result<StepInfo>;

    /// The number of rate evaluations per step (2 for the symplectic scheme, 1 for
    /// Verlet), for cost estimates.
    fn evaluations_per_step(&self) -> usize;
}
