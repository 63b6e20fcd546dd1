//! Fluid models for weakly compressible SPH: the physics of one pair of particles, as
//! small pure functions over particle data.
//!
//! - [`EquationOfState`]: pressure from density ([`Tait`], paper eq. 9; [`LinearEos`]).
//! - [`pressure_acceleration`] and [`density_rate`]: the momentum (eq. 4) and continuity
//!   (eq. 3) pair terms.
//! - [`Formulation`]: the discrete forms of eq. 3-4 ([`PressureForm`],
//!   [`ContinuityForm`]) and where the diffusion acts next to walls ([`DiffusionScope`]).
//! - [`Zhang2017Riemann`]: the pressure and velocity of each pair from a Riemann
//!   problem with a low-dissipation limiter ([`PressureForm::Riemann`],
//!   [`ContinuityForm::Riemann`]).
//! - [`Viscosity`]: [`MonaghanArtificial`] (eq. 7-8), [`Laminar`] (Lo & Shao 2002),
//!   [`Inviscid`].
//! - [`DensityDiffusion`]: [`MolteniColagrossi2009`] (eq. 5), [`Fourtakas2019`],
//!   [`NoDiffusion`].
//!
//! None of these functions loops over particles or knows about threads: the solver's
//! loop driver (crate `sphwave`) calls them for each neighbour pair, and a GPU or MPI back
//! end can call the same functions.
//!
//! ```
//! use sphwave_fluid::{EquationOfState, Tait};
//! // The paper's fluid: rho0 = 1000 kg/m^3, gamma = 7, with c0 = 10 sqrt(g d) for d = 1 m.
//! let eos = Tait::new(1000.0, 10.0 * (9.81f64).sqrt()).unwrap();
//! assert_eq!(eos.pressure(1000.0), 0.0);
//! // A 1 % compression gives about B * 7 % of pressure.
//! assert!(eos.pressure(1010.0) > 0.07 * eos.b());
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod density_diffusions;
mod equations_of_state;
mod formulations;
mod pairs;
mod riemann_solvers;
mod shiftings;
mod viscosities;

pub use density_diffusions::{DensityDiffusion, Fourtakas2019, MolteniColagrossi2009, NoDiffusion};
pub use equations_of_state::{EquationOfState, LinearEos, Tait};
pub use formulations::{
    ContinuityForm, DiffusionScope, Formulation, HydrostaticStart, PressureForm,
    UnknownDiffusionScope, UnknownFormulation, UnknownStart,
};
pub use pairs::{
    PairState, convective_rate, density_rate, density_rate_per_mass, density_rates_volume_form,
    pressure_acceleration, pressure_acceleration_per_mass, pressure_acceleration_per_mass_product,
};
pub use riemann_solvers::{ZHANG2017_LIMITER, Zhang2017Riemann};
pub use shiftings::Lind2012Shifting;
pub use viscosities::{Inviscid, Laminar, MonaghanArtificial, Viscosity};
