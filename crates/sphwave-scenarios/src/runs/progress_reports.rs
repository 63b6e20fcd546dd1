//! A run's progress report: none ([`Quiet`]) or an indicatif bar ([`ProgressBar`]).

use sphwave::core::Real;
use sphwave::observers::StepReport;

/// Receives the progress of a run.
pub trait Progress {
    /// After every step: the report and the mean speed so far (particle-steps/s).
    fn step(&mut self, report: &StepReport, speed: Real);
    /// A log line (the bar, if any, steps aside for it).
    fn log(&mut self, line: &str);
}

/// No progress report.
#[derive(Debug, Default, Clone, Copy)]
pub struct Quiet;

impl Progress for Quiet {
    fn step(&mut self, _report: &StepReport, _speed: Real) {}
    fn log(&mut self, _line: &str) {}
}

/// An indicatif progress bar over simulated time, with dt, particle-steps per second
/// and the ETA; log lines are printed above it.
#[derive(Debug)]
pub struct ProgressBar {
    bar: indicatif::ProgressBar,
    t_end: Real,
}

impl ProgressBar {
    /// A bar for a run to `t_end` seconds, labelled `label`.
    pub fn new(t_end: Real, label: &str) -> Self {
        let bar = indicatif::ProgressBar::new((t_end * 1000.0).round().max(1.0) as u64);
        let style =
            indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {msg} (ETA {eta})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> ");
        bar.set_style(style);
        bar.set_prefix(label.to_owned());
        Self { bar, t_end }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Progress for ProgressBar {
    fn step(&mut self, report: &StepReport, speed: Real) {
        if !report.step.is_multiple_of(20) {
            return;
        }
        self.bar
            .set_position((report.time.min(self.t_end) * 1000.0).round() as u64);
        self.bar.set_message(format!(
            "t = {:.3} / {:.1} s, dt = {:.2e} s, {:.2e} particle-steps/s",
            report.time, self.t_end, report.dt, speed
        ));
    }
    fn log(&mut self, line: &str) {
        self.bar.println(line);
    }
}
