//! What an integrator needs from the physics.

use crate::{BodyLoad, State};
use sphwave_core::{Real, Result, Vector};

/// The extreme values of one rate evaluation, from which the time step follows.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rates {
    /// max_i |a_i| over fluid particles, gravity left out (m/s^2).
    pub max_acceleration: Real,
    /// max_ij h |v_ij . r_ij| / (r_ij^2 + eta^2) over all pairs (m/s).
    pub max_convective: Real,
}

/// The physics as the integrators see it.
pub trait System<const D: usize> {
    /// Computes `state.acceleration` and `state.density_rate` at the current positions,
    /// velocities and densities, and the pressures. It may reorder the whole state
    /// (`State::permute`), for instance to keep particles sorted by cell.
    fn evaluate(&mut self, state: &mut State<D>) -> Result<Rates>;

    /// Sets the positions and velocities of prescribed (moving) boundary particles to
    /// their values at time `t`.
    fn prescribe(&self, state: &mut State<D>, t: Real);

    /// Called after every density update: applies constraints such as the DBC floor
    /// (boundary density never below rho0).
    fn constrain(&self, state: &mut State<D>);

    /// The acceleration of gravity (m/s^2), which acts on floating bodies at their
    /// centre of mass (`crate::FloatingBody`). None by default.
    fn gravity(&self) -> Vector<D> {
        Vector::zeros()
    }

    /// Every floating boundary particle's [`BodyLoad`] in the run, in particle order,
    /// from which the integrator sums the bodies' force and moment. By default
    /// [`crate::body_loads`] over the whole state; a system whose state is one rank's
    /// share of a decomposed run gathers every rank's own particles' loads in rank
    /// order (the single process's order), so that every rank sums the same terms in
    /// the same order.
    ///
    /// # Errors
    /// A failed exchange between ranks.
    fn body_loads(&self, state: &State<D>) -> Result<Vec<BodyLoad<D>>> {
        Ok(crate::body_loads(state, 0..state.len()))
    }
}
