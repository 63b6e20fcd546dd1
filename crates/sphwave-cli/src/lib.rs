//! The sphwave command line: the `sphwave` binary (`src/bin/sphwave.rs`), which checks
//! and runs TOML scenario files, and what sphwave's binaries share on their command
//! lines: the checkpoint flags and the SIGINT/SIGTERM handler ([`signals`]) and the
//! report of an error that ends a binary ([`reports`]).
//!
//! The scenario format, the `Case` and the runner are `sphwave-scenarios`; a program
//! that embeds sphwave depends on that crate and compiles none of the command line's
//! (clap, anyhow, ctrlc).

pub mod reports;
pub mod signals;
