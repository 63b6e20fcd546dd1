//! How a program finds the ranks it was started among: under an MPI launcher
//! (`mpirun -np N program`) every copy of the program is one rank of one run, and
//! [`launch`] connects them (with the `mpi` feature); started alone, it is one process.

use crate::errors::Error;
use sphwave::communicators::Communicator;
use std::sync::Arc;

/// The ranks this process runs among: give [`Launch::communicator`] to
/// [`crate::runs::RunOptions::communicator`]. Keep it alive until the run has ended
/// (with MPI, dropping it finalizes MPI).
#[derive(Debug, Default)]
pub struct Launch {
    /// The communicator over the launcher's ranks; `None` for one process.
    pub communicator: Option<Arc<dyn Communicator>>,
    #[cfg(feature = "mpi")]
    _universe: Option<UniverseGuard>,
}

/// MPI's universe, kept so that MPI is finalized only when the launch is dropped.
#[cfg(feature = "mpi")]
struct UniverseGuard(#[allow(dead_code)] sphwave_mpi::mpi::environment::Universe);

#[cfg(feature = "mpi")]
impl std::fmt::Debug for UniverseGuard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Universe")
    }
}

impl Launch {
    /// Whether this process writes the run's files and reports (rank 0, or alone).
    pub fn is_root(&self) -> bool {
        self.communicator.as_ref().is_none_or(|c| c.rank() == 0)
    }

    /// This rank and the number of ranks (0 of 1 alone).
    pub fn rank_of(&self) -> (usize, usize) {
        self.communicator
            .as_ref()
            .map_or((0, 1), |c| (c.rank(), c.size()))
    }
}

/// The number of ranks an MPI launcher started, from its environment (Open MPI's
/// `OMPI_COMM_WORLD_SIZE`, PMIx's `PMIX_SIZE` is not standard, MPICH's and Intel
/// MPI's `PMI_SIZE`); `None` when no launcher started this process.
pub fn launcher_ranks() -> Option<usize> {
    ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE"]
        .iter()
        .find_map(|v| std::env::var(v).ok()?.parse().ok())
}

/// Connects this process to the other ranks its launcher started, or returns a
/// one-process launch when there are none; first sets the allocator for a long run
/// ([`crate::allocators::map_large_arrays`]).
///
/// # Errors
/// [`Error::Launch`] when started as one of several ranks by a build without the
/// `mpi` feature (each copy would run the whole case and write the same files), or
/// when MPI refuses to initialize.
pub fn launch() -> Result<Launch, Error> {
    crate::allocators::map_large_arrays();
    let ranks = launcher_ranks().unwrap_or(1);
    if ranks <= 1 {
        return Ok(Launch::default());
    }
    connect(ranks)
}

#[cfg(feature = "mpi")]
fn connect(ranks: usize) -> Result<Launch, Error> {
    let (universe, world) = sphwave_mpi::initialize().map_err(|e| Error::Launch {
        ranks,
        reason: e.to_string(),
    })?;
    Ok(Launch {
        communicator: Some(Arc::new(world)),
        _universe: Some(UniverseGuard(universe)),
    })
}

#[cfg(not(feature = "mpi"))]
fn connect(ranks: usize) -> Result<Launch, Error> {
    Err(Error::Launch {
        ranks,
        reason: String::from(
            "this build has no MPI: build with `--features mpi` (it needs Open MPI, \
             libopenmpi-dev, and libclang-dev), or run it without mpirun",
        ),
    })
}
