//! sphwave's scenarios: the TOML scenario format ([`scenarios`]), the runnable [`Case`]
//! that a scenario file or Rust code builds ([`cases`]), and the runner ([`runs`]) that
//! steps a case and writes its gauge and load series, ParaView frames, checkpoints and
//! a summary, with a progress report.
//!
//! Scenarios are 2D (the x-z plane of a flume) or 3D (x, y, z with z up), their
//! dimension taken from their vectors (`Scenario::dimension`); the runner is one code
//! for both (`run::<D>`).
//!
//! This crate has no command line: a program that embeds sphwave depends on it alone.
//! The `sphwave` binary and the command-line flags that the binaries share are in
//! `sphwave-cli`.
//!
//! ```
//! use sphwave_scenarios::Scenario;
//!
//! let text = std::fs::read_to_string(concat!(
//!     env!("CARGO_MANIFEST_DIR"),
//!     "/../../examples/solitary_box.toml"
//! ))
//! .unwrap();
//! let scenario = Scenario::parse(&text, "solitary_box.toml").unwrap();
//! assert_eq!(scenario.dimension("solitary_box.toml", &text).unwrap(), 2);
//! let case = scenario.build("solitary_box.toml", &text).unwrap();
//! assert!(case.particles.len() > 1000);
//! ```

pub mod allocators;
pub mod cases;
pub mod errors;
pub mod launches;
pub mod runs;
pub mod scenarios;

pub use cases::{
    Case, GaugeSpec, OutputSpec, ParticleCounts, Physics, PistonSpec, PressureSpec, RunUpSpec,
    WavePaddleSpec,
};
#[allow(deprecated)]
pub use errors::CliError;
pub use errors::Error;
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
/// sphwave_scenarios::say!("{} steps", 3);
/// ```
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {{
        use ::std::io::Write as _;
        let _ = writeln!(::std::io::stdout(), $($arg)*);
    }};
}
