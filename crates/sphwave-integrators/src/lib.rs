//! Time integration for sphwave.
//!
//! An [`Integrator`] advances a [`State`] by one time step, asking a [`System`] for the
//! rates (accelerations and density rates) at the states it needs, and for the motion of
//! prescribed boundaries. The time step comes from [`TimeStepControl`], the variable step
//! of Monaghan & Kos (1999).
//!
//! - [`Symplectic`]: the paper's second-order position-Verlet scheme (two rate
//!   evaluations per step).
//! - [`Verlet`]: Monaghan's Verlet scheme with an Euler step every 40 steps (one rate
//!   evaluation per step).
//!
//! Both advance the floating bodies ([`FloatingBody`]) at the same stages as the fluid.
//!
//! The integrators know nothing of neighbours or pair terms: the solver in crate
//! `sphwave` implements [`System`].
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod floating_bodies;
mod integrator;
mod states;
mod symplectic;
mod systems;
mod time_steps;
mod verlet;

pub use floating_bodies::{
    BodyLoad, BodyMass, Constraints, FloatingBody, body_loads, planar, spatial,
};
pub use integrator::{Integrator, StepInfo};
pub use states::State;
pub use symplectic::Symplectic;
pub use systems::{Rates, System};
pub use time_steps::TimeStepControl;
pub use verlet::Verlet;
