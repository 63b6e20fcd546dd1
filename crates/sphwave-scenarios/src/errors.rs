//! The errors of scenario files and runs, the top layer: an [`Error`] holds the
//! outputs' errors, which hold the engine's, which hold the model's.

/// An error of a scenario or a run: a scenario that does not parse or cannot be built,
/// or a failed run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The scenario file is not valid TOML, or a field has the wrong type or is missing.
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        path: String,
        /// The line (1-based).
        line: usize,
        /// The column (1-based).
        column: usize,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A field has an impossible value.
    #[error("{path}: `{field}` = {value}: {reason}")]
    Invalid {
        /// The file (or `<rust>` for a case assembled in code).
        path: String,
        /// The field, as a TOML path (`wave_maker.height`).
        field: String,
        /// The value, as written.
        value: String,
        /// Why it is refused.
        reason: String,
    },
    /// The run was interrupted (SIGINT or SIGTERM) after writing a checkpoint.
    #[error(
        "interrupted at step {step}, t = {time} s; checkpoint written to {checkpoint} (go on with --resume)"
    )]
    Interrupted {
        /// The step.
        step: u64,
        /// The simulated time (s).
        time: f64,
        /// The checkpoint file.
        checkpoint: String,
    },
    /// The SIGINT/SIGTERM handler could not be installed (one already is, or the
    /// system refused it).
    #[error("the SIGINT/SIGTERM handler could not be installed: {message}")]
    SignalHandler {
        /// What ctrlc said.
        message: String,
    },
    /// A run stopped because its state failed a check; the diagnosis names the step,
    /// the time, the quantity and the particles.
    #[error("run stopped at step {step}, t = {time} s: {diagnosis}")]
    RunFailed {
        /// The step.
        step: u64,
        /// The simulated time (s).
        time: f64,
        /// What failed, and where.
        diagnosis: String,
    },
    /// The process was started by an MPI launcher (`mpirun -np N`, N > 1) and cannot
    /// join the other ranks: built without the `mpi` feature, or MPI refused.
    #[error("started as one of {ranks} MPI ranks, but {reason}")]
    Launch {
        /// The number of ranks the launcher started.
        ranks: usize,
        /// Why this process cannot be one of them.
        reason: String,
    },
    /// An error of the outputs, or of the engine and model below them (each with its
    /// own enum: [`sphwave_outputs::Error`], [`sphwave::Error`],
    /// [`sphwave::core::Error`]).
    #[error(transparent)]
    Outputs(#[from] sphwave_outputs::Error),
}

impl From<sphwave::Error> for Error {
    fn from(e: sphwave::Error) -> Self {
        Error::Outputs(e.into())
    }
}

impl From<sphwave::core::Error> for Error {
    fn from(e: sphwave::core::Error) -> Self {
        Error::Outputs(e.into())
    }
}

/// The name of [`Error`] in `sphwave-cli` 0.1, before the scenarios and the runner left
/// the command line's crate (issue 42): kept for one release.
#[deprecated(note = "renamed `sphwave_scenarios::Error`")]
pub type CliError = Error;
