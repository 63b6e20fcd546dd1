//! The full per-particle state that a time step reads and writes.

use crate::FloatingBody;
use sphwave_core::{InPlacePermuter, Particles, Real, Vector, retain_by_mask};

/// The particles, their rates, and the per-particle data the integrators keep between
/// stages and steps. Every array follows the particles through reorderings
/// ([`State::permute`]) and removals ([`State::retain`]).
#[derive(Debug, Clone, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct State<const D: usize> {
    /// The particles.
    pub particles: Particles<D>,
    /// Fluid particles: dv/dt from all forces, gravity included. Boundary particles: the
    /// force per unit mass that the fluid exerts on them (pressure and viscosity, no
    /// gravity), which the integrators do not apply but load probes read.
    pub acceleration: Vec<Vector<D>>,
    /// drho/dt.
    pub density_rate: Vec<Real>,
    /// Positions saved by the integrator (the symplectic scheme's x^n).
    pub stash_position: Vec<Vector<D>>,
    /// Velocities saved by the integrator (x^n's v^n, or Verlet's v^(n-1)).
    pub stash_velocity: Vec<Vector<D>>,
    /// Densities saved by the integrator (rho^n, or Verlet's rho^(n-1)).
    pub stash_density: Vec<Real>,
    /// The initial position of every particle, from which prescribed motions displace
    /// moving boundaries.
    pub origin: Vec<Vector<D>>,
    /// The floating bodies, whose rigid state the integrators advance with the fluid
    /// ([`FloatingBody`]).
    pub bodies: Vec<FloatingBody>,
    /// The simulated time (s).
    pub time: Real,
    /// The number of steps taken.
    pub step: u64,
    #[cfg_attr(feature = "serde", serde(skip))]
    permuter: InPlacePermuter,
}

impl<const D: usize> State<D> {
    /// A state at time 0 with zero rates; the origins are the current positions.
    pub fn new(particles: Particles<D>) -> Self {
        let n = particles.len();
        Self {
            acceleration: vec![Vector::zeros(); n],
            density_rate: vec![0.0; n],
            stash_position: particles.position.clone(),
            stash_velocity: particles.velocity.clone(),
            stash_density: particles.density.clone(),
            origin: particles.position.clone(),
            particles,
            bodies: Vec::new(),
            time: 0.0,
            step: 0,
            permuter: InPlacePermuter::default(),
        }
    }

    /// The number of particles.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// Reorders every per-particle array in place: entry k becomes entry `order[k]`.
    /// Needs no copy of the arrays ([`InPlacePermuter`]: one bit a particle), and no
    /// allocation once that has grown to size.
    pub fn permute(&mut self, order: &[usize]) {
        let permuter = &mut self.permuter;
        self.particles.permute(order, permuter);
        for v in [
            &mut self.acceleration,
            &mut self.stash_position,
            &mut self.stash_velocity,
            &mut self.origin,
        ] {
            permuter.apply(v, order);
        }
        for v in [&mut self.density_rate, &mut self.stash_density] {
            permuter.apply(v, order);
        }
    }

    /// Keeps the particles where `mask` is true, in order, in every array.
    pub fn retain(&mut self, mask: &[bool]) {
        let keep = |i: usize| mask[i];
        self.particles.retain_indices(keep);
        retain_by_mask(&mut self.acceleration, mask);
        retain_by_mask(&mut self.density_rate, mask);
        retain_by_mask(&mut self.stash_position, mask);
        retain_by_mask(&mut self.stash_velocity, mask);
        retain_by_mask(&mut self.stash_density, mask);
        retain_by_mask(&mut self.origin, mask);
    }
}
