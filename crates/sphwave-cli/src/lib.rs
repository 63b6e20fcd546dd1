//! The sphwave command line's library: TOML scenario files ([`scenarios`]), the
//! runnable [`Case`] they and Rust code build, and the runner ([`runs`]) that writes
//! gauge and load series, ParaView frames and a summary, with a progress bar.
//!
//! Scenarios are 2D (the x-z plane of a flume) or 3D (x, y, z with z up), their
//! dimension taken from their vectors (`Scenario::dimension`); the runner is one code
//! for both (`run::<D>`).
//!
//! The default feature `cli` adds the `sphwave` binary and [`signals`] (its flags and
//! a SIGINT/SIGTERM handler), with clap, anyhow and ctrlc; a program that embeds the
//! runner depends on `sphwave-cli` with `default-features = false` and compiles none
//! of them.

pub mod allocators;
pub mod cases;
mod checkpoint_policies;
mod diagnoses;
pub mod errors;
mod frame_writers;
pub mod launches;
mod ranks;
mod recorders;
pub mod runs;
pub mod scenarios;
#[cfg(feature = "cli")]
pub mod signals;

pub use cases::{
    Case, GaugeSpec, OutputSpec, ParticleCounts, Physics, PistonSpec, PressureSpec, RunUpSpec,
};
pub use errors::CliError;
pub use runs::{
    CaseFacts, CheckReport, Compiled, CompiledDimension, Progress, RunSummary, check, check_owned,
    run, run_owned,
};
pub use scenarios::Scenario;

/// `println!` that never panics: a run's report line to standard output, dropped if
/// the output is closed (a reader such as `| head` gone, a terminal hung up), so that a
/// long run keeps going and writing its files instead of panicking on `println!`'s
/// broken pipe.
///
/// ```
/// sphwave_cli::say!("{} steps", 3);
/// ```
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {{
        use ::std::io::Write as _;
        let _ = writeln!(::std::io::stdout(), $($arg)*);
    }};
}
