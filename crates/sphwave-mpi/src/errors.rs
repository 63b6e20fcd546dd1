//! What can go wrong in setting up MPI.

/// An MPI set-up that a decomposed run cannot use.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum MpiError {
    /// MPI was initialized before (by this crate or by the program).
    #[error(
        "MPI is already initialized: build an MpiCommunicator from the program's own \
         communicator with MpiCommunicator::new"
    )]
    AlreadyInitialized,
    /// The MPI library gives less thread support than the communicator needs.
    #[error(
        "the MPI library provides thread support {provided}, and sphwave needs at least \
         MPI_THREAD_SERIALIZED (its calls may come from any thread, one at a time)"
    )]
    Threading {
        /// The level the library provides.
        provided: String,
    },
}
