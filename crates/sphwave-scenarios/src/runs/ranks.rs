//! The runner on several ranks ([`Ranks`]): rank 0 writes every file and reports
//! progress from the whole run's state, gathered when something is due; every decision
//! that a rank could take alone (a sample, a checkpoint, a stop) is taken together, so
//! that the ranks make the same collective calls in the same order.

use crate::errors::Error;
use sphwave::ExclusionCounts;
use sphwave::communicators::Communicator;
use std::sync::Arc;

/// Where this run stands among its ranks: one process (`None`) or one rank of a
/// decomposed run.
#[derive(Debug, Clone)]
pub(crate) struct Ranks(pub Option<Arc<dyn Communicator>>);

/// What one rank asks of all after a step (OR-ed over the ranks): a sample or a frame
/// is due (rank 0), a checkpoint is due (rank 0), a stop is asked (any rank's signal).
pub(crate) const DUE: u8 = 1;
/// See [`DUE`].
pub(crate) const SAVE: u8 = 2;
/// See [`DUE`].
pub(crate) const INTERRUPT: u8 = 4;
/// See [`DUE`]: rank 0 diagnosed the run as failed.
pub(crate) const FAILED: u8 = 8;

impl Ranks {
    /// Whether this rank writes files and reports (rank 0, or the one process).
    pub fn is_root(&self) -> bool {
        self.0.as_ref().is_none_or(|c| c.rank() == 0)
    }

    /// Whether there are several ranks.
    pub fn is_decomposed(&self) -> bool {
        self.0.as_ref().is_some_and(|c| c.size() > 1)
    }

    /// The OR of every rank's `flags` (this rank's alone in one process).
    pub fn agree(&self, flags: u8) -> u8 {
        match &self.0 {
            Some(c) if c.size() > 1 => c
                .all_gather(vec![flags])
                .iter()
                .fold(0, |all, m| all | m.first().copied().unwrap_or(0)),
            _ => flags,
        }
    }

    /// `result` on every rank if it is `Ok` on all; an error on every rank where it
    /// failed on any (this rank's own where it failed here).
    pub fn together<T>(&self, result: Result<T, Error>) -> Result<T, Error> {
        let failed = self.agree(u8::from(result.is_err())) != 0;
        match result {
            Ok(_) if failed => Err(Error::from(sphwave::core::Error::Decomposition {
                reason: String::from("another rank failed (its error is reported there)"),
            })),
            r => r,
        }
    }

    /// Every rank's counts, summed.
    pub fn sum(&self, counts: ExclusionCounts) -> ExclusionCounts {
        let Some(c) = self.0.as_ref().filter(|c| c.size() > 1) else {
            return counts;
        };
        let mut bytes = Vec::with_capacity(24);
        for x in [counts.outside, counts.non_finite, counts.density] {
            bytes.extend_from_slice(&(x as u64).to_le_bytes());
        }
        let mut sum = ExclusionCounts::default();
        for m in c.all_gather(bytes) {
            let word = |k: usize| {
                m.get(8 * k..8 * k + 8)
                    .and_then(|b| b.try_into().ok())
                    .map_or(0, |b| u64::from_le_bytes(b) as usize)
            };
            sum.outside += word(0);
            sum.non_finite += word(1);
            sum.density += word(2);
        }
        sum
    }
}
