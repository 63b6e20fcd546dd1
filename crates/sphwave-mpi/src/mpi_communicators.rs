//! [`MpiCommunicator`]: the [`Communicator`] collectives as MPI's: `exchange` as
//! `MPI_Alltoall` and `MPI_Alltoallv`, `all_gather` as `MPI_Allgather` and
//! `MPI_Allgatherv`, and the halo exchange with the two neighbours as point-to-point
//! `MPI_Isend` and matched receives, so that neither of the last two costs a message to
//! every rank.

use crate::MpiError;
use mpi::Threading;
use mpi::datatype::{Partition, PartitionMut};
use mpi::environment::Universe;
use mpi::topology::SimpleCommunicator;
use mpi::traits::{Communicator as _, CommunicatorCollectives as _, Destination as _, Source as _};
use sphwave::communicators::{Communicator, neighbours};
use std::sync::{Mutex, PoisonError};

/// A [`Communicator`] over the ranks of an MPI communicator. Its collectives are
/// blocking and matched in call order, as MPI's are: every rank of the communicator
/// must make the same calls (a decomposed [`sphwave::Simulation`] does).
pub struct MpiCommunicator {
    comm: Mutex<Handle>,
    rank: usize,
    size: usize,
}

impl std::fmt::Debug for MpiCommunicator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MpiCommunicator")
            .field("rank", &self.rank)
            .field("size", &self.size)
            .finish_non_exhaustive()
    }
}

/// The MPI communicator, used only under the mutex.
struct Handle(SimpleCommunicator);

// SAFETY: an MPI communicator handle is a process-wide identifier that MPI accepts from
// any thread of the process once it is initialized at `Threading::Serialized` or above,
// provided no two calls are concurrent. `MpiCommunicator::new` refuses a lower level,
// and every use of the handle goes through the mutex, so calls are never concurrent.
#[allow(unsafe_code)]
unsafe impl Send for Handle {}

impl MpiCommunicator {
    /// A communicator over the ranks of `comm`. `threading` is the level that MPI's
    /// initialization provided (the second value of
    /// [`mpi::initialize_with_threading`]); below `Threading::Serialized` it is an
    /// [`MpiError::Threading`]. Passing a duplicate of the program's world
    /// (`world.duplicate()`) keeps sphwave's messages apart from the program's own.
    pub fn new(comm: SimpleCommunicator, threading: Threading) -> Result<Self, MpiError> {
        if threading < Threading::Serialized {
            return Err(MpiError::Threading {
                provided: format!("{threading:?}"),
            });
        }
        let rank = comm.rank() as usize;
        let size = comm.size() as usize;
        Ok(Self {
            comm: Mutex::new(Handle(comm)),
            rank,
            size,
        })
    }

    /// Sends every buffer's length, then the buffers themselves (`MPI_Alltoallv`).
    fn all_to_all(comm: &SimpleCommunicator, outgoing: &[Vec<u8>]) -> Vec<Vec<u8>> {
        let counts: Vec<i32> = outgoing.iter().map(|b| count(comm, b.len())).collect();
        let mut incoming = vec![0i32; counts.len()];
        comm.all_to_all_into(&counts[..], &mut incoming[..]);
        // Neither buffer may be empty: an empty Vec<u8>'s pointer is 1, which is Open
        // MPI's MPI_IN_PLACE, and MPI_Alltoallv refuses it. A spare byte past the
        // counts is never read or written.
        let mut flat = outgoing.concat();
        flat.push(0);
        let total: usize = incoming.iter().map(|&c| c as usize).sum();
        let mut received = vec![0u8; total + 1];
        {
            let (sent_at, displs) = (offsets(&counts), offsets(&incoming));
            let sent = Partition::new(&flat[..], &counts[..], &sent_at[..]);
            let mut into = PartitionMut::new(&mut received[..], &incoming[..], &displs[..]);
            comm.all_to_all_varcount_into(&sent, &mut into);
        }
        split_pieces(&received[..total], &incoming)
    }
}

/// The tags of the halo exchange's messages, by the way they travel: a rank receives
/// from its left neighbour what that one sent rightwards, and from its right neighbour
/// what it sent leftwards, so the two messages between a pair never match each other.
const RIGHTWARDS: i32 = 0x5370;
const LEFTWARDS: i32 = 0x5371;

impl MpiCommunicator {
    /// `MPI_Allgather` of the lengths, then `MPI_Allgatherv` of the buffers.
    fn gather_all(comm: &SimpleCommunicator, bytes: &[u8]) -> Vec<Vec<u8>> {
        let size = comm.size() as usize;
        let mine = count(comm, bytes.len());
        let mut counts = vec![0i32; size];
        comm.all_gather_into(&mine, &mut counts[..]);
        // Neither buffer may be empty (an empty Vec's pointer is Open MPI's
        // MPI_IN_PLACE): a spare byte past the counts, never sent or received.
        let mut sent = bytes.to_vec();
        sent.push(0);
        let total: usize = counts.iter().map(|&c| c as usize).sum();
        let mut received = vec![0u8; total + 1];
        {
            let displs = offsets(&counts);
            let mut into = PartitionMut::new(&mut received[..], &counts[..], &displs[..]);
            comm.all_gather_varcount_into(&sent[..bytes.len()], &mut into);
        }
        split_pieces(&received[..total], &counts)
    }

    /// Sends `left` to the left neighbour and `right` to the right one (`to`, from
    /// [`neighbours`]) without blocking, then receives from both (probed for their
    /// length), then waits for the sends: no rank waits on another's receive, so the
    /// exchange cannot deadlock. The tags tell the two directions apart even where both
    /// neighbours are one rank (two cyclic ranks). Each buffer carries a spare last
    /// byte (an empty one would be MPI_IN_PLACE to Open MPI), dropped on arrival.
    fn with_neighbours(
        comm: &SimpleCommunicator,
        to: (Option<usize>, Option<usize>),
        left: Vec<u8>,
        right: Vec<u8>,
    ) -> (Vec<u8>, Vec<u8>) {
        let padded = |mut b: Vec<u8>| {
            count(comm, b.len() + 1);
            b.push(0);
            b
        };
        let (left, right) = (padded(left), padded(right));
        let (mut from_left, mut from_right) = (vec![0u8], vec![0u8]);
        let rank = |r: usize| comm.process_at_rank(r as i32);
        let (to_left, to_right) = to;
        mpi::request::scope(|scope| {
            let sent_left =
                to_left.map(|l| rank(l).immediate_send_with_tag(scope, &left[..], LEFTWARDS));
            let sent_right =
                to_right.map(|r| rank(r).immediate_send_with_tag(scope, &right[..], RIGHTWARDS));
            if let Some(l) = to_left {
                from_left = rank(l).receive_vec_with_tag::<u8>(RIGHTWARDS).0;
            }
            if let Some(r) = to_right {
                from_right = rank(r).receive_vec_with_tag::<u8>(LEFTWARDS).0;
            }
            for request in [sent_left, sent_right].into_iter().flatten() {
                request.wait();
            }
        });
        from_left.pop();
        from_right.pop();
        (from_left, from_right)
    }
}

/// A buffer's length as an MPI count; a message of 2 GiB or more stops every rank with
/// an explanation (MPI's counts are 32-bit; a halo that large is ~10^8 particles in
/// one slab).
fn count(comm: &SimpleCommunicator, len: usize) -> i32 {
    i32::try_from(len).unwrap_or_else(|_| {
        eprintln!(
            "sphwave-mpi: a message of {len} bytes exceeds MPI's 32-bit count; use more \
             ranks or a finer slab grid"
        );
        comm.abort(2)
    })
}

/// The buffers of lengths `counts` that `received` holds one after another.
fn split_pieces(received: &[u8], counts: &[i32]) -> Vec<Vec<u8>> {
    let mut pieces = Vec::with_capacity(counts.len());
    let mut rest = received;
    for &c in counts {
        let (piece, tail) = rest.split_at(c as usize);
        pieces.push(piece.to_vec());
        rest = tail;
    }
    pieces
}

/// Each buffer's offset in the concatenation of buffers of lengths `counts`.
fn offsets(counts: &[i32]) -> Vec<i32> {
    counts
        .iter()
        .scan(0i32, |at, &c| {
            let here = *at;
            *at += c;
            Some(here)
        })
        .collect()
}

impl Communicator for MpiCommunicator {
    fn rank(&self) -> usize {
        self.rank
    }

    fn size(&self) -> usize {
        self.size
    }

    fn exchange(&self, mut outgoing: Vec<Vec<u8>>) -> Vec<Vec<u8>> {
        outgoing.resize(self.size, Vec::new());
        let handle = self.comm.lock().unwrap_or_else(PoisonError::into_inner);
        Self::all_to_all(&handle.0, &outgoing)
    }

    fn exchange_with_neighbours(
        &self,
        left: Vec<u8>,
        right: Vec<u8>,
        cyclic: bool,
    ) -> (Vec<u8>, Vec<u8>) {
        let to = neighbours(self.rank, self.size, cyclic);
        let handle = self.comm.lock().unwrap_or_else(PoisonError::into_inner);
        Self::with_neighbours(&handle.0, to, left, right)
    }

    fn all_gather(&self, bytes: Vec<u8>) -> Vec<Vec<u8>> {
        let handle = self.comm.lock().unwrap_or_else(PoisonError::into_inner);
        Self::gather_all(&handle.0, &bytes)
    }
}

/// Initializes MPI for a program whose only MPI user is sphwave: the universe (keep it
/// alive until the last run has ended: dropping it finalizes MPI) and a communicator
/// over its world.
pub fn initialize() -> Result<(Universe, MpiCommunicator), MpiError> {
    let (universe, threading) = mpi::initialize_with_threading(Threading::Serialized)
        .ok_or(MpiError::AlreadyInitialized)?;
    let world = MpiCommunicator::new(universe.world(), threading)?;
    Ok((universe, world))
}
