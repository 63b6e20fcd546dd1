//! sphwave over MPI: [`MpiCommunicator`] implements [`sphwave::communicators::Communicator`]
//! on an MPI communicator (rsmpi over the system's MPI library), so that a
//! [`sphwave::SimulationBuilder::communicator`] run spans several processes, on one
//! machine or several, and gives the bits of the same run on one process
//! ([`sphwave::decompositions`]).
//!
//! Everything that needs MPI is behind this crate's `mpi` feature (Debian:
//! `apt-get install libopenmpi-dev openmpi-bin libclang-dev`); without it the crate
//! holds only its error type, so that `cargo build --workspace` needs no MPI (and
//! these docs' links to the MPI items resolve only with the feature on).
//!
//! ```no_run
//! # #[cfg(feature = "mpi")] {
//! use std::sync::Arc;
//! // Once per process, before any run (`mpirun -np 4 my-program`):
//! let (_universe, world) = sphwave_mpi::initialize().unwrap();
//! let world = Arc::new(world);
//! // Every rank builds the same case and steps it; each keeps its own slabs:
//! // let mut sim = builder.communicator(world.clone()).build()?;
//! # }
//! ```
#![cfg_attr(not(feature = "mpi"), allow(rustdoc::broken_intra_doc_links))]

mod errors;
#[cfg(feature = "mpi")]
mod mpi_communicators;

pub use errors::MpiError;
/// rsmpi, for a program that sets MPI up itself.
#[cfg(feature = "mpi")]
pub use mpi;
#[cfg(feature = "mpi")]
pub use mpi_communicators::{MpiCommunicator, initialize};
