//! Prescribed motions of boundary bodies.

use sphwave_core::{Real, Vector};

/// A rigid translation prescribed in time: the displacement of a body from its initial
/// position, and its velocity, at time `t`.
///
/// The solver sets every particle of a moving body to x = x_initial + displacement(t)
/// and v = velocity(t); the velocity must be the time derivative of the displacement.
pub trait Motion<const D: usize>: Send + Sync + std::fmt::Debug {
    /// The displacement from the initial position at time `t` (m).
    fn displacement(&self, t: Real) -> Vector<D>;

    /// The velocity at time `t` (m/s).
    fn velocity(&self, t: Real) -> Vector<D>;
}

/// No motion at all.
#[derive(Debug, Clone, Copy, Default)]
pub struct Stationary;

impl<const D: usize> Motion<D> for Stationary {
    fn displacement(&self, _t: Real) -> Vector<D> {
        Vector::zeros()
    }

    fn velocity(&self, _t: Real) -> Vector<D> {
        Vector::zeros()
    }
}

/// A constant velocity between `start` and `stop`, at rest before and after.
///
/// ```
/// use sphwave_boundaries::{ConstantVelocity, Motion};
/// use sphwave_core::Vector2;
/// let m = ConstantVelocity { velocity: Vector2::new(0.5, 0.0), start: 1.0, stop: 3.0 };
/// assert_eq!(m.displacement(0.0), Vector2::zeros());
/// assert_eq!(m.displacement(2.0), Vector2::new(0.5, 0.0));
/// assert_eq!(m.displacement(10.0), Vector2::new(1.0, 0.0));
/// assert_eq!(m.velocity(10.0), Vector2::zeros());
/// ```
#[derive(Debug, Clone, Copy)]
pub struct ConstantVelocity<const D: usize> {
    /// The velocity while moving (m/s).
    pub velocity: Vector<D>,
    /// When the motion starts (s).
    pub start: Real,
    /// When it stops (s).
    pub stop: Real,
}

impl<const D: usize> Motion<D> for ConstantVelocity<D> {
    fn displacement(&self, t: Real) -> Vector<D> {
        self.velocity * (t.clamp(self.start, self.stop) - self.start)
    }

    fn velocity(&self, t: Real) -> Vector<D> {
        if t >= self.start && t < self.stop {
            self.velocity
        } else {
            Vector::zeros()
        }
    }
}
