//! Stopping runs cleanly on SIGINT and SIGTERM, and the command-line flags of
//! checkpoints shared by the binaries.

use sphwave_scenarios::Error;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Installs a SIGINT/SIGTERM handler (ctrlc) that sets the returned flag; a run given
/// it in `RunOptions::interrupt` then stops after writing a checkpoint.
///
/// # Errors
/// A handler is already installed, or the system refused it.
pub fn stop_on_signals() -> Result<Arc<AtomicBool>, Error> {
    let flag = Arc::new(AtomicBool::new(false));
    let set = flag.clone();
    ctrlc::set_handler(move || set.store(true, Ordering::SeqCst)).map_err(|e| {
        Error::SignalHandler {
            message: e.to_string(),
        }
    })?;
    Ok(flag)
}

/// The checkpoint flags of a binary (`#[command(flatten)]`).
#[derive(Debug, Clone, clap::Args)]
pub struct CheckpointArgs {
    /// Write a checkpoint every N steps (0: not by count).
    #[arg(
        long,
        default_value_t = 0,
        value_name = "N",
        help_heading = "Checkpoints"
    )]
    pub checkpoint_steps: u64,
    /// Write a checkpoint every T seconds of wall-clock time (0: not by time).
    #[arg(
        long,
        default_value_t = 600.0,
        value_name = "T",
        help_heading = "Checkpoints"
    )]
    pub checkpoint_seconds: f64,
    /// Stop after N steps of this call, with a checkpoint (go on with --resume).
    #[arg(long, value_name = "N", help_heading = "Checkpoints")]
    pub stop_after_steps: Option<u64>,
}
