//! How the ranks of a run decomposed in space talk to each other: the [`Communicator`]
//! trait, one process ([`SingleProcess`]), and ranks as threads of one process
//! ([`InProcessRanks`]), which the tests use to check a decomposition without MPI. The
//! `sphwave-mpi` crate implements the same trait over MPI.
//!
//! Every method is collective: each rank of the communicator calls it, in the same
//! order, or the run deadlocks. A decomposed run keeps to that by deciding everything
//! that could differ between ranks (a rebuild, an error) with [`Communicator::any`]
//! first.

use sphwave_core::Real;
use std::sync::{Arc, Barrier, Mutex, PoisonError};

/// The messages between the ranks of a decomposed run.
///
/// ```
/// use sphwave::communicators::{Communicator, InProcessRanks};
/// let ranks = InProcessRanks::new(3);
/// let maxima: Vec<f64> = std::thread::scope(|s| {
///     let handles: Vec<_> = ranks
///         .iter()
///         .map(|c| s.spawn(move || c.max(c.rank() as f64)))
///         .collect();
///     handles.into_iter().map(|h| h.join().unwrap()).collect()
/// });
/// assert_eq!(maxima, [2.0, 2.0, 2.0]);
/// ```
pub trait Communicator: Send + Sync + std::fmt::Debug {
    /// This rank, 0 .. [`Communicator::size`].
    fn rank(&self) -> usize;

    /// The number of ranks.
    fn size(&self) -> usize;

    /// Sends `outgoing[r]` to rank r (one buffer per rank, this rank's own and empty ones
    /// included) and returns what each rank sent to this one, indexed by the sender.
    fn exchange(&self, outgoing: Vec<Vec<u8>>) -> Vec<Vec<u8>>;

    /// Sends `left` to the left neighbour and `right` to the right one and returns what
    /// they sent to this rank, (from the left, from the right): the halo exchange, in
    /// which only neighbours have data. The neighbours of rank r are r - 1 and r + 1;
    /// at the ends there is none (the buffer is dropped, an empty one comes back),
    /// unless `cyclic` (a periodic x axis), where rank 0's left neighbour is the last
    /// rank and the last rank's right one is rank 0 (on two ranks each is the other's
    /// left and right neighbour at once). The default sends through
    /// [`Communicator::exchange`]; over MPI it is point-to-point with the two
    /// neighbours, so that its cost does not grow with the number of ranks.
    ///
    /// ```
    /// use sphwave::communicators::{Communicator, InProcessRanks};
    /// let on = |size: usize, cyclic: bool| -> Vec<(Vec<u8>, Vec<u8>)> {
    ///     let ranks = InProcessRanks::new(size);
    ///     std::thread::scope(|s| {
    ///         let handles: Vec<_> = ranks
    ///             .iter()
    ///             .map(|c| {
    ///                 let r = c.rank() as u8;
    ///                 s.spawn(move || c.exchange_with_neighbours(vec![r, 0], vec![r, 1], cyclic))
    ///             })
    ///             .collect();
    ///         handles.into_iter().map(|h| h.join().unwrap()).collect()
    ///     })
    /// };
    /// // Rank 1 hears rank 0's rightward buffer and rank 2's leftward one.
    /// let got = on(3, false);
    /// assert_eq!(got[1], (vec![0, 1], vec![2, 0]));
    /// assert_eq!(got[0], (vec![], vec![1, 0]));
    /// assert_eq!(got[2], (vec![1, 1], vec![]));
    /// // Cyclic: the ends hear each other; on two ranks both buffers come from the other.
    /// assert_eq!(on(3, true)[0], (vec![2, 1], vec![1, 0]));
    /// assert_eq!(on(2, true)[0], (vec![1, 1], vec![1, 0]));
    /// ```
    fn exchange_with_neighbours(
        &self,
        left: Vec<u8>,
        right: Vec<u8>,
        cyclic: bool,
    ) -> (Vec<u8>, Vec<u8>) {
        let (me, size) = (self.rank(), self.size());
        let (to_left, to_right) = neighbours(me, size, cyclic);
        // One buffer a rank: the part for a rank that is this one's left neighbour,
        // then the part for its right neighbour, each after its length.
        let mut outgoing = vec![Vec::new(); size];
        for (to, part) in [(to_left, left), (to_right, right)] {
            if let Some(r) = to {
                let (l, rest) = (part.len() as u64, &mut outgoing[r]);
                rest.extend_from_slice(&l.to_le_bytes());
                rest.extend_from_slice(&part);
            }
        }
        // From the left neighbour its rightward part, from the right one its leftward
        // part; on two cyclic ranks both come from the other, leftward part first.
        let incoming = self.exchange(outgoing);
        let parts = |m: &[u8]| -> [Vec<u8>; 2] {
            let mut out = [Vec::new(), Vec::new()];
            let mut rest = m;
            for slot in &mut out {
                if rest.len() < 8 {
                    break;
                }
                let (len, tail) = rest.split_at(8);
                let len = u64::from_le_bytes(len.try_into().unwrap_or([0; 8])) as usize;
                let (part, tail) = tail.split_at(len.min(tail.len()));
                *slot = part.to_vec();
                rest = tail;
            }
            out
        };
        let mut from_left = Vec::new();
        let mut from_right = Vec::new();
        match (to_left, to_right) {
            (Some(l), Some(r)) if l == r => {
                // The other rank sent its part for its left neighbour (us, on our
                // right) first, then its part for its right neighbour (us, on our left).
                let [leftward, rightward] = parts(&incoming[l]);
                from_right = leftward;
                from_left = rightward;
            }
            _ => {
                if let Some(l) = to_left {
                    let [only, _] = parts(&incoming[l]);
                    from_left = only;
                }
                if let Some(r) = to_right {
                    let [only, _] = parts(&incoming[r]);
                    from_right = only;
                }
            }
        }
        (from_left, from_right)
    }

    /// Every rank's `bytes`, indexed by rank, on every rank.
    fn all_gather(&self, bytes: Vec<u8>) -> Vec<Vec<u8>> {
        self.exchange(vec![bytes; self.size()])
    }

    /// The largest of the ranks' `x`. A maximum is exact in any order, so the result
    /// does not depend on how the values are split among ranks (NaN is ignored, as
    /// [`Real::max`] does).
    fn max(&self, x: Real) -> Real {
        self.all_gather(x.to_le_bytes().to_vec())
            .iter()
            .map(|b| Real::from_le_bytes(b[..8].try_into().unwrap_or([0; 8])))
            .fold(Real::NEG_INFINITY, Real::max)
    }

    /// Whether any rank's `b` is true.
    fn any(&self, b: bool) -> bool {
        self.all_gather(vec![u8::from(b)])
            .iter()
            .any(|m| m.first() == Some(&1))
    }
}

/// The left and right neighbours of rank `me` of `size` (`cyclic`: the ends are each
/// other's neighbours).
pub fn neighbours(me: usize, size: usize, cyclic: bool) -> (Option<usize>, Option<usize>) {
    let left = if me > 0 {
        Some(me - 1)
    } else if cyclic && size > 1 {
        Some(size - 1)
    } else {
        None
    };
    let right = if me + 1 < size {
        Some(me + 1)
    } else if cyclic && size > 1 {
        Some(0)
    } else {
        None
    };
    (left, right)
}

/// One process, one rank: every collective is the identity.
#[derive(Debug, Clone, Copy, Default)]
pub struct SingleProcess;

impl Communicator for SingleProcess {
    fn rank(&self) -> usize {
        0
    }

    fn size(&self) -> usize {
        1
    }

    fn exchange(&self, outgoing: Vec<Vec<u8>>) -> Vec<Vec<u8>> {
        outgoing
    }

    fn max(&self, x: Real) -> Real {
        x
    }

    fn any(&self, b: bool) -> bool {
        b
    }
}

/// Ranks as threads of one process, for tests of a decomposition without MPI: the
/// communicators of [`InProcessRanks::new`] share one mailbox, and each must be used
/// from its own thread.
#[derive(Debug, Clone)]
pub struct InProcessRanks {
    rank: usize,
    shared: Arc<Mailbox>,
}

/// The shared mailbox: `slots[to][from]`, and a barrier that every exchange passes
/// twice (after posting, after collecting), so that no rank posts the next message
/// before every rank has collected this one.
#[derive(Debug)]
struct Mailbox {
    slots: Mutex<Vec<Vec<Vec<u8>>>>,
    barrier: Barrier,
    size: usize,
}

impl InProcessRanks {
    /// `size` connected communicators, rank 0 first.
    pub fn new(size: usize) -> Vec<Self> {
        let shared = Arc::new(Mailbox {
            slots: Mutex::new(vec![vec![Vec::new(); size]; size]),
            barrier: Barrier::new(size),
            size,
        });
        (0..size)
            .map(|rank| Self {
                rank,
                shared: Arc::clone(&shared),
            })
            .collect()
    }
}

impl Communicator for InProcessRanks {
    fn rank(&self) -> usize {
        self.rank
    }

    fn size(&self) -> usize {
        self.shared.size
    }

    fn exchange(&self, outgoing: Vec<Vec<u8>>) -> Vec<Vec<u8>> {
        let lock = || {
            self.shared
                .slots
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
        };
        {
            let mut slots = lock();
            for (to, message) in outgoing.into_iter().enumerate().take(self.shared.size) {
                slots[to][self.rank] = message;
            }
        }
        self.shared.barrier.wait();
        let incoming = std::mem::take(&mut lock()[self.rank]);
        lock()[self.rank] = vec![Vec::new(); self.shared.size];
        self.shared.barrier.wait();
        incoming
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rank_receives_what_each_sender_addressed_to_it() {
        let ranks = InProcessRanks::new(3);
        let received: Vec<Vec<Vec<u8>>> = std::thread::scope(|s| {
            let handles: Vec<_> = ranks
                .iter()
                .map(|c| {
                    s.spawn(move || {
                        // Two rounds, to check that the second does not mix with the first.
                        let first =
                            c.exchange((0..3).map(|to| vec![c.rank() as u8, to as u8]).collect());
                        let second = c.exchange(vec![vec![9]; 3]);
                        assert_eq!(second, vec![vec![9]; 3]);
                        assert!(c.any(c.rank() == 2));
                        assert!(!c.any(false));
                        first
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for (to, incoming) in received.iter().enumerate() {
            for (from, m) in incoming.iter().enumerate() {
                assert_eq!(m, &vec![from as u8, to as u8]);
            }
        }
    }
}
