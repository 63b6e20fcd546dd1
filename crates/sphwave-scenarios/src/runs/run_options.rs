//! How a run is saved and watched: checkpoints, the exclusion limit, chunks, resuming,
//! interruption and ranks ([`RunOptions`]); below both the runner and its checkpoint
//! policy.

use sphwave::communicators::Communicator;
use sphwave::core::Real;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// How a run is saved and watched.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Write a checkpoint every this many steps (0: not by count).
    pub checkpoint_steps: u64,
    /// Write a checkpoint every this many wall-clock seconds (0: not by time).
    pub checkpoint_seconds: Real,
    /// Stop with a diagnosis once more than this fraction of the fluid particles has
    /// been excluded (left the domain, non-finite, density out of limits).
    pub max_excluded_fraction: Real,
    /// Stop (after a checkpoint) once this call has taken this many steps; the run is
    /// then incomplete and goes on with `resume`.
    pub stop_after_steps: Option<u64>,
    /// Go on from the checkpoint in the output folder.
    pub resume: bool,
    /// Set (by a SIGINT or SIGTERM handler) to stop the run after a checkpoint.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Run as one rank of a run decomposed over this communicator's ranks
    /// ([`sphwave::SimulationBuilder::communicator`]): every rank calls [`run`](super::run) with the
    /// same case and options; rank 0 writes every file (from the whole run's state,
    /// gathered when a sample, a frame or a checkpoint is due) and reports progress,
    /// the others write nothing. The files are those of a run on one process, bit for
    /// bit. `None`: one process.
    pub communicator: Option<Arc<dyn Communicator>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            checkpoint_steps: 0,
            checkpoint_seconds: 600.0,
            max_excluded_fraction: 0.01,
            stop_after_steps: None,
            resume: false,
            interrupt: None,
            communicator: None,
        }
    }
}
