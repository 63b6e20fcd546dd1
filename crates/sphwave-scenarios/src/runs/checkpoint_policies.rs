//! When a run writes a checkpoint: every N steps, every T seconds of wall-clock time,
//! on an interruption, and at the end of a chunk of steps.

use super::run_options::RunOptions;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// What to do after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct CheckpointDecision {
    /// Write a checkpoint now.
    pub save: bool,
    /// Stop: the run was interrupted (after the checkpoint).
    pub interrupted: bool,
    /// Stop: this call's chunk of steps is done (after the checkpoint).
    pub chunk_done: bool,
}

/// [`RunOptions`]' checkpoint rules, with the clock of the last save.
#[derive(Debug)]
pub(crate) struct CheckpointPolicy<'a> {
    options: &'a RunOptions,
    first_step: u64,
    last_save: Instant,
}

impl<'a> CheckpointPolicy<'a> {
    /// The rules of `options` for a call that starts at step `first_step`.
    pub fn new(options: &'a RunOptions, first_step: u64) -> Self {
        Self {
            options,
            first_step,
            last_save: Instant::now(),
        }
    }

    /// The decision after step `step`, `since_save` after the last save.
    fn decide_at(&self, step: u64, since_save: Duration) -> CheckpointDecision {
        let o = self.options;
        let by_steps = o.checkpoint_steps > 0 && step.is_multiple_of(o.checkpoint_steps);
        let by_time =
            o.checkpoint_seconds > 0.0 && since_save.as_secs_f64() >= o.checkpoint_seconds;
        let interrupted = o
            .interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::SeqCst));
        let chunk_done = o
            .stop_after_steps
            .is_some_and(|n| step - self.first_step >= n);
        CheckpointDecision {
            save: by_steps || by_time || interrupted || chunk_done,
            interrupted,
            chunk_done,
        }
    }

    /// The decision after step `step`; a save restarts the wall clock.
    pub fn after_step(&mut self, step: u64) -> CheckpointDecision {
        let decision = self.decide_at(step, self.last_save.elapsed());
        if decision.save {
            self.last_save = Instant::now();
        }
        decision
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;

    fn options() -> RunOptions {
        RunOptions {
            checkpoint_steps: 0,
            checkpoint_seconds: 0.0,
            ..RunOptions::default()
        }
    }

    #[test]
    fn by_steps_every_n_steps_counted_from_the_run_start() {
        let o = RunOptions {
            checkpoint_steps: 10,
            ..options()
        };
        let policy = CheckpointPolicy::new(&o, 5);
        let saved: Vec<u64> = (6..=40)
            .filter(|&s| policy.decide_at(s, Duration::ZERO).save)
            .collect();
        assert_eq!(saved, vec![10, 20, 30, 40]);
    }

    #[test]
    fn by_wall_clock_time() {
        let o = RunOptions {
            checkpoint_seconds: 300.0,
            ..options()
        };
        let policy = CheckpointPolicy::new(&o, 0);
        assert!(!policy.decide_at(1, Duration::from_secs(299)).save);
        assert!(policy.decide_at(2, Duration::from_secs(300)).save);
    }

    #[test]
    fn an_interruption_saves_and_stops() {
        let flag = Arc::new(AtomicBool::new(false));
        let o = RunOptions {
            interrupt: Some(flag.clone()),
            ..options()
        };
        let mut policy = CheckpointPolicy::new(&o, 0);
        assert_eq!(policy.after_step(1), CheckpointDecision::default());
        flag.store(true, Ordering::SeqCst);
        let d = policy.after_step(2);
        assert!(d.save && d.interrupted && !d.chunk_done);
    }

    #[test]
    fn a_chunk_ends_after_its_steps_of_this_call() {
        let o = RunOptions {
            stop_after_steps: Some(3),
            ..options()
        };
        let policy = CheckpointPolicy::new(&o, 100);
        assert!(!policy.decide_at(102, Duration::ZERO).chunk_done);
        let d = policy.decide_at(103, Duration::ZERO);
        assert!(d.save && d.chunk_done && !d.interrupted);
    }
}
