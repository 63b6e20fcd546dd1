//! Fluid models for weakly compressible SPH.
//!
//! For now: the equations of state that close the system, pressure from density
//! ([`EquationOfState`], with [`Tait`] and [`LinearEos`]).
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

mod equations_of_state;

pub use equations_of_state::{EquationOfState, LinearEos, Tait};
