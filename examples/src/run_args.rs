//! The run options every example shares: writing over a used output folder, threads,
//! resuming and checkpoints, as one clap group (`#[command(flatten)]`) with the code
//! that acts on them, so that each example's `main` holds only its own case.

use anyhow::{Context, Result, bail};
use sphwave_cli::signals::{CheckpointArgs, stop_on_signals};
use sphwave_scenarios::Case;
use sphwave_scenarios::launches::Launch;
use sphwave_scenarios::runs::{RunOptions, checkpoint_path};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// The flags of a run (`#[command(flatten)]` in an example's arguments).
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// Write into an output folder that already holds a run.
    #[arg(long, help_heading = "Output")]
    pub force: bool,
    /// Number of threads (0: all cores).
    #[arg(long, default_value_t = 0, help_heading = "Run")]
    pub threads: usize,
    /// Go on from the checkpoints in the output folder (a long run split across
    /// sittings; runs that finished before are not run again).
    #[arg(long, help_heading = "Checkpoints")]
    pub resume: bool,
    /// When to write checkpoints, and where to stop.
    #[command(flatten)]
    pub checkpoints: CheckpointArgs,
}

/// What a run needs once its flags are read: the thread pool and the interrupt flag
/// that Ctrl-C and SIGTERM set (the run stops at the next step with a checkpoint).
pub struct Started {
    /// The pool of `RunArgs::threads` threads the runs go in.
    pub pool: rayon::ThreadPool,
    /// Set on Ctrl-C or SIGTERM.
    pub interrupt: Arc<AtomicBool>,
    /// The ranks `mpirun` started this example among (one process without it).
    pub launch: Launch,
}

impl RunArgs {
    /// Opens the output folder `out` ([`open_output_folder`], which refuses a used one
    /// without `--force` or `--resume`), builds the thread pool and installs the signal
    /// handlers.
    ///
    /// # Errors
    /// A used folder without the flags, a folder that cannot be made, a pool or a
    /// handler that cannot be set up.
    ///
    /// An example started by `mpirun` on several ranks is refused here: only those
    /// that call [`RunArgs::start_on_ranks`] run decomposed.
    pub fn start(&self, out: &Path) -> Result<Started> {
        let started = self.start_on_ranks(out)?;
        let (_, ranks) = started.launch.rank_of();
        if ranks > 1 {
            bail!(
                "this example runs on one process; under mpirun run `sphwave run`, \
                 `solitary-box` or `dam-break` (built with --features mpi)"
            );
        }
        Ok(started)
    }

    /// [`RunArgs::start`] for an example that runs over the ranks `mpirun` started
    /// (`sphwave_scenarios::launches::launch`): rank 0 alone opens the output folder, and no
    /// rank goes on if it refused; pass [`Started::launch`]'s communicator to the runs.
    ///
    /// # Errors
    /// As [`RunArgs::start`], and a launch that cannot join its ranks.
    pub fn start_on_ranks(&self, out: &Path) -> Result<Started> {
        let launch = sphwave_scenarios::launches::launch()?;
        let opened = if launch.is_root() {
            open_output_folder(out, self.force, self.resume)
        } else {
            Ok(())
        };
        if let Some(comm) = &launch.communicator
            && comm.any(opened.is_err())
            && opened.is_ok()
        {
            bail!("rank 0 refused the output folder {}", out.display());
        }
        opened?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(self.threads)
            .build()?;
        Ok(Started {
            pool,
            interrupt: stop_on_signals()?,
            launch,
        })
    }

    /// The options of a run of `case` writing into `out`: the checkpoint flags, resumed
    /// where `--resume` is given and `out` holds the case's checkpoint, stopped by
    /// `interrupt`.
    pub fn options<const D: usize>(
        &self,
        out: &Path,
        case: &Case<D>,
        interrupt: &Arc<AtomicBool>,
    ) -> RunOptions {
        RunOptions {
            checkpoint_steps: self.checkpoints.checkpoint_steps,
            checkpoint_seconds: self.checkpoints.checkpoint_seconds,
            stop_after_steps: self.checkpoints.stop_after_steps,
            resume: self.resume && checkpoint_path(out, case).exists(),
            interrupt: Some(interrupt.clone()),
            ..RunOptions::default()
        }
    }
}

/// Creates the output folder `out` of an example, refusing one that already holds files
/// unless `force` (write over them) or `resume` (go on from its checkpoints) is given,
/// with a message that names the flags.
///
/// # Errors
/// A used folder without either flag, or one that cannot be read or made.
pub fn open_output_folder(out: &Path, force: bool, resume: bool) -> Result<()> {
    let used = out.exists()
        && std::fs::read_dir(out)
            .with_context(|| format!("reading {}", out.display()))?
            .next()
            .is_some();
    if used && !force && !resume {
        anyhow::bail!(
            "the output folder {} already holds files; pass --force to write over them, --resume to go on from its checkpoints, or --out to choose another",
            out.display()
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))
}

#[cfg(test)]
mod tests {
    use super::open_output_folder;

    #[test]
    fn a_used_output_folder_needs_force_or_resume() {
        let dir = std::env::temp_dir().join(format!("sphwave-run-args-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        // A new folder is made; an empty one is taken as it is.
        open_output_folder(&dir, false, false).unwrap();
        open_output_folder(&dir, false, false).unwrap();
        std::fs::write(dir.join("summary.csv"), "kept").unwrap();
        let refused = open_output_folder(&dir, false, false)
            .unwrap_err()
            .to_string();
        assert!(
            refused.contains("--force") && refused.contains("--resume"),
            "{refused}"
        );
        open_output_folder(&dir, true, false).unwrap();
        open_output_folder(&dir, false, true).unwrap();
        // Nothing already written is touched.
        assert_eq!(
            std::fs::read_to_string(dir.join("summary.csv")).unwrap(),
            "kept"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
