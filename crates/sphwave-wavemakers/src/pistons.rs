//! The piston: a paddle translated along x by a solitary law.

use crate::SolitaryLaw;
use sphwave_boundaries::Motion;
use sphwave_core::{Real, Vector};

/// A piston paddle moved along x by `law`, starting at `start` (s): still before, one
/// stroke over [start, start + T_f], still after.
///
/// The displacement is x_s(tau(t)) - x_s(-T_f/2), tau(t) = min(t - t0, T_f) - T_f/2, so
/// that the paddle starts from where it stands (the laws' x_s(-T_f/2) is a fraction of a
/// millimetre, not exactly 0) and moves continuously; the velocity is dx_s/dtau inside
/// the stroke and zero outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piston<L> {
    law: L,
    start: Real,
}

impl<L: SolitaryLaw> Piston<L> {
    /// A piston driven by `law` from time `start`.
    pub fn new(law: L, start: Real) -> Self {
        Self { law, start }
    }

    /// The law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// When the stroke starts (s).
    pub fn start(&self) -> Real {
        self.start
    }

    /// tau(t), clamped to the stroke.
    pub fn tau(&self, t: Real) -> Real {
        let tf = self.law.duration();
        (t - self.start).clamp(0.0, tf) - 0.5 * tf
    }

    /// The paddle's displacement along x at time t (m).
    pub fn displacement_x(&self, t: Real) -> Real {
        let tf = self.law.duration();
        self.law.position(self.tau(t)) - self.law.position(-0.5 * tf)
    }

    /// The paddle's speed along x at time t (m/s).
    pub fn velocity_x(&self, t: Real) -> Real {
        let tf = self.law.duration();
        if t > self.start && t < self.start + tf {
            self.law.speed(self.tau(t))
        } else {
            0.0
        }
    }
}

impl<L: SolitaryLaw, const D: usize> Motion<D> for Piston<L> {
    fn displacement(&self, t: Real) -> Vector<D> {
        let mut v = Vector::<D>::zeros();
        v[0] = self.displacement_x(t);
        v
    }

    fn velocity(&self, t: Real) -> Vector<D> {
        let mut v = Vector::<D>::zeros();
        v[0] = self.velocity_x(t);
        v
    }
}
