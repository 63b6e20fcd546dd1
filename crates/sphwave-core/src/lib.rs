//! Core types of sphwave: the scalar and vector types, structure-of-arrays particle
//! storage and the error type shared by every crate of the workspace.
//!
//! Every other sphwave crate builds on these few items:
//!
//! - [`Real`] (`f64`) and [`Vector<D>`] (a nalgebra `SVector<Real, D>`), where the
//!   spatial dimension `D` is a const generic, 2 or 3;
//! - [`Particles`], the particle state as a structure of arrays;
//! - [`Error`], the typed error of the library crates.
//!
//! ```
//! use sphwave_core::{Vector2, Particles, ParticleKind, BodyId};
//!
//! let mut particles = Particles::<2>::new();
//! particles.push(Vector2::new(0.0, 0.0), Vector2::zeros(), 1000.0, 0.1, ParticleKind::Fluid, BodyId(0));
//! particles.push(Vector2::new(1.0, 0.0), Vector2::zeros(), 1000.0, 0.1, ParticleKind::FixedBoundary, BodyId(1));
//! assert_eq!(particles.len(), 2);
//! assert_eq!(particles.count_kind(ParticleKind::Fluid), 1);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod checks;
mod dimensions;
mod errors;
mod particles;
mod periods;
mod permutations;
mod pseudo_randoms;

pub use checks::{require_finite, require_non_negative, require_positive};
pub use dimensions::{Real, Vector, Vector2, Vector3, assert_supported_dimension, from_xyz};
pub use errors::{Error, Result};
pub use particles::{BodyId, ParticleKind, Particles, retain_by_mask};
pub use periods::wrap_into_period;
pub use permutations::{InPlacePermuter, permute_into};
pub use pseudo_randoms::SplitMix64;
