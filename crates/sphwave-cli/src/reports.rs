//! How a binary ends on an error: its message and its causes, as `main` returning
//! `anyhow::Result` prints them, but without the backtrace that anyhow adds whenever
//! `RUST_BACKTRACE` is set. An error that a binary returns is a reported condition (a
//! scenario, an argument or an output folder refused, a run stopped with a diagnosis),
//! not a crash: a developer's `RUST_BACKTRACE=1` asks for the backtraces of panics,
//! which Rust still prints. An error's own backtrace is printed on request, with
//! `RUST_LIB_BACKTRACE=1` (the standard variable for backtraces of library errors,
//! which takes precedence over `RUST_BACKTRACE` for them).
//!
//! ```
//! let error = anyhow::anyhow!("domain.max: outside").context("reading case.toml");
//! assert_eq!(
//!     sphwave_cli::reports::report(&error),
//!     "Error: reading case.toml\n\nCaused by:\n    domain.max: outside"
//! );
//! ```

use std::backtrace::BacktraceStatus;
use std::fmt::Write as _;
use std::process::ExitCode;

/// Ends `main` on `result`: nothing and success for `Ok`; for an error, its
/// [`report`] on standard error and exit status 1, as Rust's own `Termination` for a
/// `Result`.
pub fn exit_with(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("{}", report(&error));
            ExitCode::FAILURE
        }
    }
}

/// The text of an error as anyhow's `Debug` writes it (`Error: ` and the message, then
/// `Caused by:` and each cause, numbered when there are several, a cause's further
/// lines indented under it), with the error's backtrace only under
/// `RUST_LIB_BACKTRACE=1`.
pub fn report(error: &anyhow::Error) -> String {
    let mut text = format!("Error: {error}");
    let causes: Vec<String> = error.chain().skip(1).map(|c| c.to_string()).collect();
    if !causes.is_empty() {
        text.push_str("\n\nCaused by:");
        let numbered = causes.len() > 1;
        for (n, cause) in causes.iter().enumerate() {
            text.push('\n');
            for (i, line) in cause.split('\n').enumerate() {
                match (i, numbered) {
                    (0, true) => {
                        let _ = write!(text, "{n:>5}: ");
                    }
                    (0, false) => text.push_str("    "),
                    (_, true) => text.push_str("\n       "),
                    (_, false) => text.push_str("\n    "),
                }
                text.push_str(line);
            }
        }
    }
    let requested = std::env::var_os("RUST_LIB_BACKTRACE").is_some_and(|v| v == "1");
    let backtrace = error.backtrace();
    if requested && backtrace.status() == BacktraceStatus::Captured {
        let _ = write!(
            text,
            "\n\nStack backtrace:\n{}",
            backtrace.to_string().trim_end()
        );
    }
    text
}

#[cfg(test)]
mod tests {
    use super::report;

    #[test]
    fn several_causes_are_numbered_and_their_lines_indented() {
        let error = anyhow::anyhow!("inner\nsecond line")
            .context("middle")
            .context("outer");
        assert_eq!(
            report(&error),
            "Error: outer\n\nCaused by:\n    0: middle\n    1: inner\n       second line"
        );
    }

    #[test]
    fn an_error_alone_is_its_message() {
        assert_eq!(
            report(&anyhow::anyhow!("no such file")),
            "Error: no such file"
        );
    }

    #[test]
    fn the_report_is_what_anyhow_prints_without_a_backtrace() {
        // anyhow's Debug is the reference wherever it captured no backtrace.
        let error = anyhow::anyhow!("a\nb").context("c").context("d");
        if error.backtrace().status() != std::backtrace::BacktraceStatus::Captured {
            assert_eq!(report(&error), format!("Error: {error:?}"));
        }
    }
}
