//! Prescribed motions of boundary bodies.

use sphwave_core::{Error, Real, Result, Vector};

/// A rigid motion prescribed in time: the place and velocity at time `t` of each
/// particle of a moving body, from its initial position.
///
/// The solver sets every particle of a moving body that started at x0 to
/// x = [`Motion::position_of`]`(x0, t)` and v = [`Motion::velocity_of`]`(x0, t)`. A
/// translation gives only [`Motion::displacement`] and [`Motion::velocity`], the same
/// for every particle (the defaults: x0 + displacement(t) and velocity(t)); a rotation
/// (a flap paddle) overrides the two per-particle methods. The velocity must be the
/// time derivative of the position.
pub trait Motion<const D: usize>: Send + Sync + std::fmt::Debug {
    /// The displacement from the initial position at time `t` (m); for a rotation,
    /// that of the point the body is driven by (a flap's still-water level).
    fn displacement(&self, t: Real) -> Vector<D>;

    /// The velocity at time `t` (m/s); for a rotation, that of the point the body is
    /// driven by.
    fn velocity(&self, t: Real) -> Vector<D>;

    /// Where the particle that started at `origin` is at time `t` (m).
    fn position_of(&self, origin: &Vector<D>, t: Real) -> Vector<D> {
        origin + self.displacement(t)
    }

    /// The velocity at time `t` of the particle that started at `origin` (m/s).
    fn velocity_of(&self, _origin: &Vector<D>, t: Real) -> Vector<D> {
        self.velocity(t)
    }

    /// A vector fixed in the body (a boundary particle's normal or mDBC ghost offset)
    /// turned from its initial direction as the body has turned it, for the particle
    /// that started at `origin` and is now at `position`: unchanged (the default) for a
    /// translation.
    fn turned(&self, _origin: &Vector<D>, _position: &Vector<D>, v: &Vector<D>) -> Vector<D> {
        *v
    }

    /// For a motion that reads the flow (an absorbing paddle's controller): the
    /// vertical line on which the solver measures the free surface after the step that
    /// ended at `t` (before [`Motion::read_surface`] of that step); `None` (the default)
    /// for a motion prescribed in time.
    fn surface_line(&self, _t: Real) -> Option<SurfaceLine<D>> {
        None
    }

    /// After every step, at time `t` after a step of `dt`: the free surface's z on
    /// [`Motion::surface_line`]'s line (`None` where the line is dry). The motion may
    /// change its course from `t` on, never before: the positions it gave up to `t`
    /// stand. The solver calls it on every rank with the same reading, so the motion
    /// stays the same on all of them. The default ignores it.
    fn read_surface(&mut self, _t: Real, _dt: Real, _z: Option<Real>) {}

    /// What the readings have built up (for a checkpoint); empty (the default) for a
    /// motion prescribed in time.
    fn controller_state(&self) -> Vec<Real> {
        Vec::new()
    }

    /// Restores [`Motion::controller_state`]'s state.
    ///
    /// # Errors
    /// [`Error::StateMismatch`] for a state this motion cannot hold (the default takes
    /// only an empty one).
    fn restore_controller_state(&mut self, state: &[Real]) -> Result<()> {
        if state.is_empty() {
            Ok(())
        } else {
            Err(Error::StateMismatch {
                reason: format!(
                    "a prescribed motion holds no controller state, but the checkpoint gives {} value(s)",
                    state.len()
                ),
            })
        }
    }
}

/// The vertical line on which a motion that reads the flow has the free surface
/// measured ([`Motion::surface_line`]): through `position` (its last coordinate
/// ignored), sampled from `z_min` to `z_max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceLine<const D: usize> {
    /// A point of the line (m).
    pub position: Vector<D>,
    /// The lowest z looked at (m).
    pub z_min: Real,
    /// The highest z looked at (m).
    pub z_max: Real,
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
