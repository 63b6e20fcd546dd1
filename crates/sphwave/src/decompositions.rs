//! Domain decomposition by slabs of the neighbour grid: each rank owns a contiguous
//! range of the grid's x-slabs and keeps, besides its own particles, copies of the
//! slabs on either side (its halo: one slab for the pair sweep, more where the
//! boundary model reads the fluid farther away, [`halo_slabs`]), so that the sweeps
//! over its slabs read every neighbour they need.
//!
//! # The same bits on any number of ranks
//!
//! The single-process run sorts its particles by cell (x slowest), stably in their
//! previous order, and sums each pair once from the particle of lower sorted index,
//! even slabs first, then odd ones (the slab sweep): a particle of slab s
//! receives its contributions from the rows of slabs s - 1 and s, in an order fixed by
//! the grid alone. A rank reproduces that order for the particles it owns if
//!
//! 1. its particles (halo included) stand in the order the global run gives them: then
//!    its lists are the global lists restricted to them, and its sweep over the same
//!    slabs visits the same rows in the same order;
//! 2. it sweeps the rows of the slab left of its own as well (its left halo, whose pairs
//!    reach into its first slab), with the same values as the owner has, and the same
//!    pure pair functions, so each such pair gives the same bits on both ranks.
//!
//! (1) holds by induction over the rebuilds. At the start each rank holds a
//! contiguous share of the run's particles, so their concatenation in rank order is
//! the run's order. The global order is the ranks' own
//! particles concatenated in rank order (ranks own increasing slabs, and x is the
//! slowest key). At a rebuild each rank sends every particle it owns to the rank that
//! owns its new slab, in its own order, and a rank's new set is what it receives
//! concatenated in the senders' rank order: the global previous order restricted to
//! it. Its stable sort by cell then gives the global new order restricted to it, since
//! a stable sort commutes with restriction. The halos come sorted from their owners and
//! lie in slabs of their own, before and after the rank's. Exclusions remove particles
//! without reordering the rest.
//!
//! A boundary model that sets boundary particles' values from sums over the fluid
//! (mDBC's ghost nodes) keeps the same argument: each rank sets its own boundary
//! particles' values, from the fluid within the kernel's support of their ghost nodes,
//! which [`halo_slabs`] keeps on the rank; those fluid particles stand in the global
//! order restricted to the rank, and the sum visits the grid's cells in the same order,
//! so each value is the single process's bit for bit. The halo copies' values come
//! from their owners.
//!
//! Everything a rank could decide alone is decided together: a rebuild happens when any
//! rank's own particles call for one ([`Communicator::any`]), which is exactly when the
//! single-process run rebuilds; the time step's rates are maxima, exact in any order
//! ([`Communicator::max`]); an error on one rank stops every rank.

use crate::communicators::{Communicator, neighbours};
use sphwave_core::{BodyId, Error, ParticleKind, Particles, Real, Result, Vector};
use sphwave_integrators::{BodyLoad, State};
use sphwave_neighbours::CellGrid;
use std::ops::Range;
use std::sync::Arc;

/// One rank's share of a run split by slabs ([`plan`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SlabShare {
    /// The grid's x-slabs the rank owns.
    pub slabs: Range<usize>,
    /// The x range of those slabs (m).
    pub x: (Real, Real),
    /// The particles in them.
    pub particles: usize,
    /// The halo copies the rank keeps: the particles of the halo's slabs on either
    /// side.
    pub halo: usize,
}

/// How many slabs deep a rank's halo must be for a boundary model that reads the fluid
/// up to `reach` (m) from a boundary particle beyond the kernel's support
/// ([`crate::boundary_models::BoundaryModel::reach`]; 0 for DBC): 1 + ceil(reach / w)
/// for slabs w = 2h + skin wide.
///
/// A particle of the rank's first slab and a fluid particle within reach + 2h of it
/// now were within reach + 2h + skin = reach + w of each other when the grid was built
/// (each has moved less than half the skin since, or the grid would have been rebuilt),
/// and slabs are assigned at the build: the fluid particle's slab is at most
/// 1 + ceil(reach / w) slabs away. The pair sweep itself (reach 0) needs one.
///
/// ```
/// use sphwave::decompositions::halo_slabs;
/// use sphwave::neighbours::CellGrid;
/// use sphwave::core::Vector2;
/// // Slabs 0.11 m wide (2h = 0.1 m, skin 0.01 m).
/// let grid = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(2.0, 1.0), 0.1, 0.01).unwrap();
/// assert_eq!(halo_slabs(&grid, 0.0), 1);
/// assert_eq!(halo_slabs(&grid, 0.1), 2);
/// assert_eq!(halo_slabs(&grid, 0.12), 3);
/// ```
pub fn halo_slabs<const D: usize>(grid: &CellGrid<D>, reach: Real) -> usize {
    // Along a periodic x the slabs are wider than 2h + skin (`slab_width`), which only
    // helps.
    1 + (reach.max(0.0) / grid.slab_width()).ceil() as usize
}

/// The slabs of rank `rank`'s halo copies from its left and from its right neighbour
/// (empty ranges where there is none), halos `halo` slabs deep, for slab bounds
/// `bounds` in a grid of `slabs`: along a periodic x (`cyclic`) the end ranks' halos
/// wrap across the seam.
fn halo_slab_ranges(
    bounds: &[usize],
    rank: usize,
    halo: usize,
    cyclic: bool,
    slabs: usize,
) -> [Range<usize>; 2] {
    let (to_left, to_right) = neighbours(rank, bounds.len() - 1, cyclic);
    let (first, end) = (bounds[rank], bounds[rank + 1]);
    let left = match to_left {
        Some(_) if first == 0 => slabs - halo..slabs,
        Some(_) => first - halo..first,
        None => 0..0,
    };
    let right = match to_right {
        Some(_) if end == slabs => 0..halo,
        Some(_) => end..end + halo,
        None => 0..0,
    };
    [left, right]
}

/// The fewest slabs a rank may own with halos `halo` slabs deep: a rank's halo comes
/// from its neighbours' own slabs alone, so each owns at least `halo`; on two ranks
/// along a periodic x each neighbour is the other on both sides, and its two edges
/// must not overlap, so each owns twice as many.
fn fewest_slabs(ranks: usize, halo: usize, cyclic: bool) -> usize {
    if cyclic && ranks == 2 { 2 * halo } else { halo }
}

/// Errors unless the grid has `fewest` slabs for each of `ranks` ranks
/// ([`fewest_slabs`]).
fn check_slab_count<const D: usize>(
    grid: &CellGrid<D>,
    ranks: usize,
    fewest: usize,
    halo: usize,
) -> Result<()> {
    if grid.slab_count() < ranks * fewest {
        return Err(Error::Decomposition {
            reason: format!(
                "{ranks} ranks with halos {halo} slab(s) deep need {} slabs of the grid (at \
                 least {fewest} a rank); it has {}",
                ranks * fewest,
                grid.slab_count()
            ),
        });
    }
    Ok(())
}

/// How a run whose particles stand at `positions` in `grid` would be split over
/// `ranks` ranks with halos `halo` slabs deep ([`halo_slabs`]): the slab bounds that
/// balance the particle counts, as a decomposed run chooses them at its first rebuild
/// (`sphwave check --ranks N`).
///
/// # Errors
/// Fewer than `halo` slabs a rank, or a position outside the grid
/// ([`Error::Decomposition`]).
///
/// ```
/// use sphwave::decompositions::plan;
/// use sphwave::neighbours::CellGrid;
/// use sphwave::core::Vector2;
/// let grid = CellGrid::<2>::new(Vector2::zeros(), Vector2::new(1.0, 0.1), 0.1).unwrap();
/// // Particles crowded in the left half: the first rank gets fewer slabs.
/// let x: Vec<Vector2> = (0..100).map(|k| Vector2::new(0.005 * k as f64, 0.05)).collect();
/// let shares = plan(&grid, &x, 2, 1).unwrap();
/// assert_eq!(shares[0].particles + shares[1].particles, 100);
/// assert!(shares[0].slabs.len() < shares[1].slabs.len());
/// ```
pub fn plan<const D: usize>(
    grid: &CellGrid<D>,
    positions: &[Vector<D>],
    ranks: usize,
    halo: usize,
) -> Result<Vec<SlabShare>> {
    if ranks == 0 {
        return Err(Error::Decomposition {
            reason: String::from("a run needs at least one rank"),
        });
    }
    let cyclic = grid.periodic_axes()[0];
    let fewest = fewest_slabs(ranks, halo, cyclic);
    check_slab_count(grid, ranks, fewest, halo)?;
    let mut counts = vec![0u64; grid.slab_count()];
    for s in slabs_of(grid, positions)? {
        counts[s] += 1;
    }
    let bounds = balanced_bounds(&counts, ranks, fewest);
    let slabs = grid.slab_count();
    let at = |s: usize| grid.min()[0] + grid.slab_width() * s as Real;
    let sum = |r: Range<usize>| counts[r].iter().sum::<u64>() as usize;
    Ok((0..ranks)
        .map(|rank| {
            let (first, end) = (bounds[rank], bounds[rank + 1]);
            let [left, right] = halo_slab_ranges(&bounds, rank, halo, cyclic, slabs);
            SlabShare {
                slabs: first..end,
                x: (at(first), at(end)),
                particles: sum(first..end),
                halo: sum(left) + sum(right),
            }
        })
        .collect())
}

/// The default ratio of the largest rank's particle count to the mean above which a
/// rebuild moves the slab bounds: 10 % of waiting on the slowest rank.
pub const DEFAULT_REBALANCE_ABOVE: Real = 1.1;

/// A rank's share of a run decomposed by slabs: which slabs each rank owns, and where
/// its halo copies stand in its particle arrays ([`SlabDecomposition::layout`]).
#[derive(Clone)]
pub(crate) struct SlabDecomposition {
    comm: Arc<dyn Communicator>,
    /// Rank r owns slabs `bounds[r] .. bounds[r + 1]`.
    bounds: Vec<usize>,
    /// How many slabs deep the halos are ([`halo_slabs`]); every rank owns at least as
    /// many slabs (twice as many on two ranks along a periodic x).
    halo_slabs: usize,
    /// Whether x is periodic: the first and the last rank are then neighbours, each
    /// holding the other's edge slabs across the seam.
    cyclic: bool,
    /// The halo copies from the left neighbour (the slabs left of the rank's first).
    left_halo: usize,
    /// The halo copies from the right neighbour (the slabs right of its last).
    right_halo: usize,
    /// How many of the rank's own particles lie in its first and in its last
    /// `halo_slabs` slabs: the neighbours' halos, sent at every evaluation (0 towards
    /// an end, where there is no neighbour).
    first_slabs: usize,
    last_slabs: usize,
    /// The largest rank's particle count over the mean above which a rebuild moves the
    /// slab bounds.
    rebalance_above: Real,
    rebalances: u64,
}

impl SlabDecomposition {
    /// Splits a run's particles, which every rank holds whole, among the ranks:
    /// `state` keeps this rank's contiguous share of them, in their order, so that the
    /// ranks' shares in rank order are the whole run in its order (what a frame of the
    /// start shows). The grid is not built yet, so the first evaluation moves every
    /// particle to the owner of its slab (bounds balanced here by slab counts). The
    /// halos are `halo_slabs` slabs deep ([`halo_slabs`]); along a periodic x they wrap
    /// across the seam.
    ///
    /// Errors: fewer than the halos' slabs a rank ([`fewest_slabs`]), a particle outside
    /// the grid.
    pub(crate) fn new<const D: usize>(
        comm: Arc<dyn Communicator>,
        grid: &CellGrid<D>,
        state: &mut State<D>,
        rebalance_above: Real,
        halo_slabs: usize,
    ) -> Result<Self> {
        let ranks = comm.size();
        let cyclic = grid.periodic_axes()[0];
        let fewest = fewest_slabs(ranks, halo_slabs, cyclic);
        check_slab_count(grid, ranks, fewest, halo_slabs)?;
        let slabs = slabs_of(grid, &state.particles.position)?;
        let mut counts = vec![0u64; grid.slab_count()];
        for &s in &slabs {
            counts[s] += 1;
        }
        let bounds = balanced_bounds(&counts, ranks, fewest);
        state.retain(&chunk_of(state.len(), comm.rank(), ranks));
        Ok(Self {
            comm,
            bounds,
            halo_slabs,
            cyclic,
            left_halo: 0,
            right_halo: 0,
            first_slabs: 0,
            last_slabs: 0,
            rebalance_above,
            rebalances: 0,
        })
    }

    /// The communicator.
    pub(crate) fn communicator(&self) -> &dyn Communicator {
        self.comm.as_ref()
    }

    /// The rank's own particles among `n` local ones ([`Self::layout`]).
    pub(crate) fn owned(&self, n: usize) -> Range<usize> {
        self.layout(n)[1].clone()
    }

    /// Where the copies from the left neighbour, the rank's own particles and the
    /// copies from the right neighbour stand among `n` local particles: in the global
    /// order restricted to the rank, which is by slab. Left, own, right, except along a
    /// periodic x at the ends: on the first rank the left copies are the last slabs
    /// (own, right, left), on the last rank the right copies are the first slabs
    /// (right, left, own).
    pub(crate) fn layout(&self, n: usize) -> [Range<usize>; 3] {
        let (l, r) = (self.left_halo, self.right_halo);
        let (me, ranks) = (self.comm.rank(), self.comm.size());
        if self.cyclic && me == 0 {
            let own_end = n.saturating_sub(l + r);
            [
                n.saturating_sub(l)..n,
                0..own_end,
                own_end..n.saturating_sub(l),
            ]
        } else if self.cyclic && me + 1 == ranks {
            [r..r + l, r + l..n, 0..r]
        } else {
            [0..l, l..n.saturating_sub(r), n.saturating_sub(r)..n]
        }
    }

    /// The slabs whose rows the rank's pair sweep visits: its own, and the slab left of
    /// its first (whose pairs reach into its first; the last slab on the first rank
    /// along a periodic x), or `None` at a closed left end. The rows of the other halo
    /// slabs reach only halo copies.
    pub(crate) fn swept_slabs(&self, slabs: usize) -> (Range<usize>, Option<usize>) {
        let me = self.comm.rank();
        let (first, end) = (self.bounds[me], self.bounds[me + 1]);
        let left = match first {
            0 if self.cyclic => Some(slabs - 1),
            0 => None,
            _ => Some(first - 1),
        };
        (first..end, left)
    }

    /// How many times the slab bounds have moved to rebalance the ranks.
    pub(crate) fn rebalances(&self) -> u64 {
        self.rebalances
    }

    /// Whether any rank needs a new grid: `valid` is this rank's answer for its own
    /// particles.
    pub(crate) fn any_rebuild(&self, valid: bool) -> bool {
        self.comm.any(!valid)
    }

    /// Stops every rank if any has failed: `Ok` where none has, this rank's own error
    /// where it failed, and a [`Error::Decomposition`] naming the first failed rank on
    /// the others.
    pub(crate) fn together<T, E: From<Error>>(
        &self,
        result: std::result::Result<T, E>,
    ) -> std::result::Result<T, E> {
        let failed = self.comm.all_gather(vec![u8::from(result.is_err())]);
        match failed.iter().position(|m| m.first() == Some(&1)) {
            None => result,
            Some(_) if result.is_err() => result,
            Some(rank) => Err(Error::Decomposition {
                reason: format!("rank {rank} failed (its own error is reported there)"),
            }
            .into()),
        }
    }

    /// Before a rebuild: drops the halos, moves each particle to the rank that owns its
    /// slab (moving the bounds first where the ranks are out of balance), sorts the
    /// rank's particles by cell, and brings in the new halos, so that the state is the
    /// left halo, the rank's own particles and the right halo, in the global run's order.
    pub(crate) fn redistribute<const D: usize>(
        &mut self,
        state: &mut State<D>,
        grid: &CellGrid<D>,
    ) -> Result<()> {
        let n = state.len();
        let own = self.owned(n);
        let keep: Vec<bool> = (0..n).map(|i| own.contains(&i)).collect();
        state.retain(&keep);
        let slabs = self.together(slabs_of(grid, &state.particles.position))?;
        self.rebalance(&slabs, grid.slab_count());

        // Every particle to the owner of its slab; this rank's own stay in place.
        let (me, ranks) = (self.comm.rank(), self.comm.size());
        let owners: Vec<usize> = slabs.iter().map(|&s| self.owner_of(s)).collect();
        let mut outgoing = vec![Vec::new(); ranks];
        for (r, message) in outgoing.iter_mut().enumerate() {
            if r != me {
                let picked: Vec<usize> = (0..owners.len()).filter(|&i| owners[i] == r).collect();
                *message = encode(state, &picked);
            }
        }
        let incoming = self.comm.exchange(outgoing);
        let stays: Vec<bool> = owners.iter().map(|&r| r == me).collect();
        state.retain(&stays);
        let mut before = State::default();
        let mut after = State::default();
        let decoded = incoming
            .iter()
            .enumerate()
            .try_for_each(|(r, message)| match r.cmp(&me) {
                std::cmp::Ordering::Less => decode(message, &mut before),
                std::cmp::Ordering::Greater => decode(message, &mut after),
                std::cmp::Ordering::Equal => Ok(()),
            });
        self.together(decoded)?;
        *state = concatenate([before, std::mem::take(state), after], 1);

        // By cell, stably: the global order restricted to this rank.
        let cells: Vec<usize> = state
            .particles
            .position
            .iter()
            .map(|x| grid.cell_index(x).unwrap_or(usize::MAX))
            .collect();
        let mut order: Vec<usize> = (0..cells.len()).collect();
        order.sort_by_key(|&i| cells[i]);
        state.permute(&order);

        // The halos: each rank's first `halo_slabs` slabs to its left neighbour, its
        // last ones to its right (the particles are sorted, x slowest); a closed end
        // has no neighbour.
        let slab = |i: usize| grid.slab_of(&state.particles.position[i]);
        let k = self.halo_slabs;
        let (first, end) = (self.bounds[me], self.bounds[me + 1]);
        let (left, right) = neighbours(me, ranks, self.cyclic);
        let (has_left, has_right) = (left.is_some(), right.is_some());
        let n = state.len();
        let first_slabs: Vec<usize> = (0..n)
            .take_while(|&i| has_left && slab(i).is_some_and(|s| s < first + k))
            .collect();
        let mut last_slabs: Vec<usize> = (0..n)
            .rev()
            .take_while(|&i| has_right && slab(i).is_some_and(|s| s + k >= end))
            .collect();
        last_slabs.reverse();
        self.first_slabs = first_slabs.len();
        self.last_slabs = last_slabs.len();
        let (from_left, from_right) = self.comm.exchange_with_neighbours(
            encode(state, &first_slabs),
            encode(state, &last_slabs),
            self.cyclic,
        );
        let mut left = State::default();
        let mut right = State::default();
        let decoded = decode(&from_left, &mut left).and_then(|()| decode(&from_right, &mut right));
        self.together(decoded)?;
        self.left_halo = left.len();
        self.right_halo = right.len();
        // In the order of `layout`.
        let own = std::mem::take(state);
        *state = if self.cyclic && me == 0 {
            concatenate([own, right, left], 0)
        } else if self.cyclic && me + 1 == ranks {
            concatenate([right, left, own], 2)
        } else {
            concatenate([left, own, right], 1)
        };
        Ok(())
    }

    /// Between rebuilds, before each evaluation: the halos' positions, velocities and
    /// densities from their owners (the particles and their order stay).
    pub(crate) fn refresh_halos<const D: usize>(&self, state: &mut State<D>) -> Result<()> {
        let n = state.len();
        let p = &state.particles;
        let outgoing = self.halo_messages(n, |w, i| {
            w.vector(&p.position[i]);
            w.vector(&p.velocity[i]);
            w.real(p.density[i]);
        });
        let p = &mut state.particles;
        self.read_halo_messages(n, outgoing, |r, i| {
            p.position[i] = r.vector()?;
            p.velocity[i] = r.vector()?;
            p.density[i] = r.real()?;
            Ok(())
        })
    }

    /// The halo copies' boundary values, the density and the velocity shown to the
    /// fluid that a boundary model set ([`crate::boundary_models::BoundaryModel`]), from
    /// their owners: a halo copy's own ghost node may reach past the halo. Fluid
    /// particles' entries are left as they are (`kind` marks them; it is the same on
    /// the owner and on the copy).
    pub(crate) fn refresh_halo_boundary_values<const D: usize>(
        &self,
        kind: &[ParticleKind],
        density: &mut [Real],
        velocity: &mut [Vector<D>],
    ) -> Result<()> {
        let n = density.len();
        let outgoing = self.halo_messages(n, |w, i| {
            if kind[i] != ParticleKind::Fluid {
                w.real(density[i]);
                w.vector(&velocity[i]);
            }
        });
        self.read_halo_messages(n, outgoing, |r, i| {
            if kind[i] != ParticleKind::Fluid {
                density[i] = r.real()?;
                velocity[i] = r.vector()?;
            }
            Ok(())
        })
    }

    /// The halo copies' entries of `values`, one per local particle, from their owners:
    /// for a quantity each rank computes for its own particles only, because a halo
    /// copy lacks the neighbours beyond the halo (the shifting pass's concentration
    /// gradients, [`crate::particle_shifts`]).
    pub(crate) fn refresh_halo_values<const D: usize>(
        &self,
        values: &mut [(Vector<D>, Real)],
    ) -> Result<()> {
        let n = values.len();
        let outgoing = self.halo_messages(n, |w, i| {
            w.vector(&values[i].0);
            w.real(values[i].1);
        });
        self.read_halo_messages(n, outgoing, |r, i| {
            values[i] = (r.vector()?, r.real()?);
            Ok(())
        })
    }

    /// The two neighbours' messages, (left, right): what `write` puts out for the
    /// rank's own particles in its first halo-deep slabs (to the left neighbour) and in
    /// its last ones (to the right one), among `n` local particles.
    fn halo_messages(
        &self,
        n: usize,
        mut write: impl FnMut(&mut Writer, usize),
    ) -> (Vec<u8>, Vec<u8>) {
        let own = self.owned(n);
        let mut message = |range: Range<usize>| {
            let mut w = Writer::default();
            range.for_each(|i| write(&mut w, i));
            w.0
        };
        // Nothing towards a closed end (no neighbour there: first_slabs or last_slabs
        // is 0).
        let left = message(own.start..own.start + self.first_slabs);
        let right = message(own.end - self.last_slabs..own.end);
        (left, right)
    }

    /// Exchanges the [`Self::halo_messages`] with the neighbours
    /// ([`Communicator::exchange_with_neighbours`]) and lets `read` take each halo
    /// copy's values, left halo then right, in order; every rank goes on, or none.
    fn read_halo_messages(
        &self,
        n: usize,
        (left, right): (Vec<u8>, Vec<u8>),
        mut read: impl FnMut(&mut Reader<'_>, usize) -> Result<()>,
    ) -> Result<()> {
        let (from_left, from_right) = self.comm.exchange_with_neighbours(left, right, self.cyclic);
        let mut take = |message: &[u8], range: Range<usize>| -> Result<()> {
            let mut r = Reader::new(message);
            for i in range {
                read(&mut r, i)?;
            }
            r.finish()
        };
        let [left_copies, _, right_copies] = self.layout(n);
        let result = take(&from_left, left_copies).and_then(|()| take(&from_right, right_copies));
        self.together(result)
    }

    /// Every rank's own particles, in rank order (the single-process order), on every
    /// rank.
    pub(crate) fn gather<const D: usize>(&self, state: &State<D>) -> Result<Particles<D>> {
        let own: Vec<usize> = self.owned(state.len()).collect();
        Ok(self.gather_rows(state, &own)?.particles)
    }

    /// `state`'s particles at `rows` on every rank, concatenated in rank order on every
    /// rank (a collective call); time, step and bodies are left at their defaults.
    fn gather_rows<const D: usize>(&self, state: &State<D>, rows: &[usize]) -> Result<State<D>> {
        let mut all = State::default();
        let decoded = self
            .comm
            .all_gather(encode(state, rows))
            .iter()
            .try_for_each(|message| decode(message, &mut all));
        self.together(decoded)?;
        Ok(all)
    }

    /// The whole run's state in the single-process order (every rank's own particles
    /// in rank order; time, step and bodies this rank's, which are every rank's), on
    /// every rank (a collective call).
    pub(crate) fn gather_state<const D: usize>(&self, state: &State<D>) -> Result<State<D>> {
        let own: Vec<usize> = self.owned(state.len()).collect();
        let mut all = self.gather_rows(state, &own)?;
        all.time = state.time;
        all.step = state.step;
        all.bodies = state.bodies.clone();
        Ok(all)
    }

    /// This rank's own particles of `state` (with their rates), and its time, step and
    /// bodies: its piece of the whole run's state ([`Self::gather_state`] concatenates
    /// every rank's). Not a collective call.
    pub(crate) fn own_state<const D: usize>(&self, state: &State<D>) -> Result<State<D>> {
        let own: Vec<usize> = self.owned(state.len()).collect();
        let mut mine = State::default();
        decode(&encode(state, &own), &mut mine)?;
        mine.time = state.time;
        mine.step = state.step;
        mine.bodies = state.bodies.clone();
        Ok(mine)
    }

    /// `local[own]` of every rank, concatenated in rank order on every rank (the grid's
    /// build positions, for a checkpoint), or empty where any rank's is empty (a grid
    /// that must be rebuilt).
    pub(crate) fn gather_vectors<const D: usize>(
        &self,
        local: &[Vector<D>],
        own: Range<usize>,
    ) -> Result<Vec<Vector<D>>> {
        let mut w = Writer::default();
        let present = local.len() >= own.end;
        w.0.push(u8::from(present));
        if present {
            for x in &local[own] {
                w.vector(x);
            }
        }
        let mut all = Vec::new();
        let mut missing = false;
        let decoded = self.comm.all_gather(w.0).iter().try_for_each(|message| {
            let mut r = Reader::new(message);
            missing |= r.byte()? == 0;
            while !r.is_empty() {
                all.push(r.vector()?);
            }
            Ok(())
        });
        self.together(decoded)?;
        if missing {
            all.clear();
        }
        Ok(all)
    }

    /// Every rank's floating-body loads ([`BodyLoad`], this rank's from its own
    /// particles, in their order), concatenated in rank order on every rank: the single
    /// process's particle order, so that each rank sums a body's load as it would.
    pub(crate) fn gather_body_loads<const D: usize>(
        &self,
        local: &[BodyLoad<D>],
    ) -> Result<Vec<BodyLoad<D>>> {
        let mut w = Writer::default();
        for load in local {
            w.0.extend_from_slice(&load.body.0.to_le_bytes());
            w.vector(&load.force);
            w.vector(&load.position);
        }
        let mut all = Vec::new();
        let decoded = self.comm.all_gather(w.0).iter().try_for_each(|message| {
            let mut r = Reader::new(message);
            while !r.is_empty() {
                let body = BodyId(r.word()?);
                let (force, position) = (r.vector()?, r.vector()?);
                all.push(BodyLoad {
                    body,
                    force,
                    position,
                });
            }
            Ok(())
        });
        self.together(decoded)?;
        Ok(all)
    }

    /// Every rank's `particles`, concatenated in rank order on every rank.
    pub(crate) fn gather_particles_of<const D: usize>(
        &self,
        particles: &Particles<D>,
    ) -> Result<Particles<D>> {
        let state = State::new(particles.clone());
        let all: Vec<usize> = (0..state.len()).collect();
        Ok(self.gather_rows(&state, &all)?.particles)
    }

    /// Splits a whole run's `state` (a checkpoint's, in the single-process order) as the
    /// decomposed run had it just after the grid's last build: each rank keeps the
    /// particles whose slab at `grid_positions` (that build's positions) it owns, and
    /// its halos, the halo-deep slabs on either side. Returns this rank's share of
    /// `grid_positions`; with none (a grid to rebuild), the split goes by the current
    /// positions, without halos, as at the start.
    pub(crate) fn split<const D: usize>(
        &self,
        state: &mut State<D>,
        grid_positions: &[Vector<D>],
        grid: &CellGrid<D>,
    ) -> Result<(Self, Vec<Vector<D>>)> {
        let mut split = self.clone();
        let by_build = grid_positions.len() == state.len() && !grid_positions.is_empty();
        let at = if by_build {
            grid_positions
        } else {
            &state.particles.position[..]
        };
        let slabs = self.together(slabs_of(grid, at))?;
        let mut counts = vec![0u64; grid.slab_count()];
        for &s in &slabs {
            counts[s] += 1;
        }
        let ranks = self.comm.size();
        let k = self.halo_slabs;
        split.bounds = balanced_bounds(&counts, ranks, fewest_slabs(ranks, k, self.cyclic));
        let me = self.comm.rank();
        let (first, end) = (split.bounds[me], split.bounds[me + 1]);
        let [left, right] = halo_slab_ranges(&split.bounds, me, k, self.cyclic, grid.slab_count());
        // Kept in the checkpoint's order, the single process's: the order of `layout`.
        // Without build positions the first evaluation rebuilds: a contiguous share, as
        // at the start, keeps the ranks' shares in the run's order.
        let keep: Vec<bool> = if by_build {
            slabs
                .iter()
                .map(|s| (first..end).contains(s) || left.contains(s) || right.contains(s))
                .collect()
        } else {
            chunk_of(slabs.len(), me, ranks)
        };
        let count = |range: Range<usize>| slabs.iter().filter(|&s| range.contains(s)).count();
        (split.left_halo, split.right_halo) = if by_build {
            (count(left.clone()), count(right.clone()))
        } else {
            (0, 0)
        };
        // What the neighbours' halos hold (none towards a closed end).
        split.first_slabs = if left.is_empty() {
            0
        } else {
            count(first..first + k)
        };
        split.last_slabs = if right.is_empty() {
            0
        } else {
            count(end - k..end)
        };
        let positions = if by_build {
            (0..slabs.len())
                .filter(|&i| keep[i])
                .map(|i| grid_positions[i])
                .collect()
        } else {
            Vec::new()
        };
        state.retain(&keep);
        Ok((split, positions))
    }

    /// The sum of the ranks' `x` (exact: integers).
    pub(crate) fn sum(&self, x: u64) -> u64 {
        self.comm
            .all_gather(x.to_le_bytes().to_vec())
            .iter()
            .map(|b| u64::from_le_bytes(b[..8].try_into().unwrap_or([0; 8])))
            .sum()
    }

    /// The rank that owns slab `s`.
    fn owner_of(&self, s: usize) -> usize {
        // bounds[0] = 0 <= s: the last bound at or below s.
        self.bounds.partition_point(|&b| b <= s) - 1
    }

    /// Moves the slab bounds to balance the ranks' particle counts, if the largest
    /// count exceeds the mean by more than `rebalance_above`.
    fn rebalance(&mut self, slabs: &[usize], slab_count: usize) {
        let mut local = vec![0u64; slab_count];
        for &s in slabs {
            local[s] += 1;
        }
        let mut w = Writer::default();
        for &c in &local {
            w.0.extend_from_slice(&c.to_le_bytes());
        }
        let mut counts = vec![0u64; slab_count];
        for message in self.comm.all_gather(w.0) {
            for (c, bytes) in counts.iter_mut().zip(message.chunks_exact(8)) {
                *c += u64::from_le_bytes(bytes.try_into().unwrap_or([0; 8]));
            }
        }
        let ranks = self.comm.size();
        let total: u64 = counts.iter().sum();
        let largest = (0..ranks)
            .map(|r| {
                counts[self.bounds[r]..self.bounds[r + 1]]
                    .iter()
                    .sum::<u64>()
            })
            .max()
            .unwrap_or(0);
        if largest as Real > self.rebalance_above * total as Real / ranks as Real {
            let fewest = fewest_slabs(ranks, self.halo_slabs, self.cyclic);
            let bounds = balanced_bounds(&counts, ranks, fewest);
            if bounds != self.bounds {
                self.bounds = bounds;
                self.rebalances += 1;
            }
        }
    }
}

/// Which of `n` particles in order are rank `rank`'s contiguous share of `ranks`.
fn chunk_of(n: usize, rank: usize, ranks: usize) -> Vec<bool> {
    let share = |r: usize| r * n / ranks;
    let mine = share(rank)..share(rank + 1);
    (0..n).map(|i| mine.contains(&i)).collect()
}

/// The slab of every position (an error for one outside the grid).
fn slabs_of<const D: usize>(grid: &CellGrid<D>, positions: &[Vector<D>]) -> Result<Vec<usize>> {
    positions
        .iter()
        .map(|x| {
            grid.slab_of(x).ok_or_else(|| Error::Decomposition {
                reason: format!("a particle at {:?} lies outside the grid", x.as_slice()),
            })
        })
        .collect()
}

/// Slab bounds for `ranks` ranks (`ranks + 1` of them, from 0 to the slab count), each
/// rank at least `fewest` slabs (at least `ranks * fewest` of them), that split the
/// particle `counts` per slab as evenly as contiguous ranges allow: rank r's range ends
/// where the running count comes nearest (r + 1) / ranks of the total (at the first
/// slab that reaches it, or the one before).
fn balanced_bounds(counts: &[u64], ranks: usize, fewest: usize) -> Vec<usize> {
    let total: u64 = counts.iter().sum();
    let slabs = counts.len();
    let mut bounds = vec![0usize];
    let mut running = 0u64;
    let mut s = 0usize;
    for r in 1..ranks {
        let target = (total as u128 * r as u128).div_ceil(ranks as u128) as u64;
        // At least `fewest` slabs for this rank, and as many left for each rank after it.
        let lowest = bounds[r - 1] + fewest;
        let highest = slabs - (ranks - r) * fewest;
        while s < lowest || (s < highest && running < target) {
            running += counts[s];
            s += 1;
        }
        let before = running - counts[s - 1];
        if s > lowest && running >= target && running - target > target - before {
            s -= 1;
            running = before;
        }
        bounds.push(s);
    }
    bounds.push(slabs);
    bounds
}

/// Three states' particles one after the other (their times and bodies are those of
/// `parts[main]`, the rank's own).
fn concatenate<const D: usize>(parts: [State<D>; 3], main: usize) -> State<D> {
    if (0..3).all(|k| k == main || parts[k].is_empty()) {
        return parts.into_iter().nth(main).unwrap_or_default();
    }
    let mut out = State::default();
    out.time = parts[main].time;
    out.step = parts[main].step;
    out.bodies = parts[main].bodies.clone();
    for part in &parts {
        append(&mut out, part);
    }
    out
}

/// Appends every per-particle array of `other` to `state`.
fn append<const D: usize>(state: &mut State<D>, other: &State<D>) {
    let (p, q) = (&mut state.particles, &other.particles);
    p.position.extend_from_slice(&q.position);
    p.velocity.extend_from_slice(&q.velocity);
    p.density.extend_from_slice(&q.density);
    p.pressure.extend_from_slice(&q.pressure);
    p.mass.extend_from_slice(&q.mass);
    p.kind.extend_from_slice(&q.kind);
    p.body.extend_from_slice(&q.body);
    p.id.extend_from_slice(&q.id);
    state.acceleration.extend_from_slice(&other.acceleration);
    state.density_rate.extend_from_slice(&other.density_rate);
    state
        .stash_position
        .extend_from_slice(&other.stash_position);
    state
        .stash_velocity
        .extend_from_slice(&other.stash_velocity);
    state.stash_density.extend_from_slice(&other.stash_density);
    state.origin.extend_from_slice(&other.origin);
}

/// The particles `picked` of `state`, every per-particle array, as bytes.
fn encode<const D: usize>(state: &State<D>, picked: &[usize]) -> Vec<u8> {
    let mut w = Writer::default();
    let p = &state.particles;
    for &i in picked {
        w.vector(&p.position[i]);
        w.vector(&p.velocity[i]);
        w.real(p.density[i]);
        w.real(p.pressure[i]);
        w.real(p.mass[i]);
        w.0.push(kind_code(p.kind[i]));
        w.0.extend_from_slice(&p.body[i].0.to_le_bytes());
        w.0.extend_from_slice(&p.id[i].to_le_bytes());
        w.vector(&state.acceleration[i]);
        w.real(state.density_rate[i]);
        w.vector(&state.stash_position[i]);
        w.vector(&state.stash_velocity[i]);
        w.real(state.stash_density[i]);
        w.vector(&state.origin[i]);
    }
    w.0
}

/// Appends the particles of an [`encode`]d message to `state`.
fn decode<const D: usize>(message: &[u8], state: &mut State<D>) -> Result<()> {
    let mut r = Reader::new(message);
    while !r.is_empty() {
        let p = &mut state.particles;
        p.position.push(r.vector()?);
        p.velocity.push(r.vector()?);
        p.density.push(r.real()?);
        p.pressure.push(r.real()?);
        p.mass.push(r.real()?);
        p.kind.push(kind_of(r.byte()?)?);
        p.body.push(sphwave_core::BodyId(r.word()?));
        p.id.push(r.word()?);
        state.acceleration.push(r.vector()?);
        state.density_rate.push(r.real()?);
        state.stash_position.push(r.vector()?);
        state.stash_velocity.push(r.vector()?);
        state.stash_density.push(r.real()?);
        state.origin.push(r.vector()?);
    }
    Ok(())
}

fn kind_code(kind: ParticleKind) -> u8 {
    match kind {
        ParticleKind::Fluid => 0,
        ParticleKind::FixedBoundary => 1,
        ParticleKind::MovingBoundary => 2,
        ParticleKind::FloatingBoundary => 3,
    }
}

fn kind_of(code: u8) -> Result<ParticleKind> {
    Ok(match code {
        0 => ParticleKind::Fluid,
        1 => ParticleKind::FixedBoundary,
        2 => ParticleKind::MovingBoundary,
        3 => ParticleKind::FloatingBoundary,
        _ => return Err(malformed("an unknown particle kind")),
    })
}

fn malformed(what: &str) -> Error {
    Error::Decomposition {
        reason: format!("a message between ranks was malformed: {what}"),
    }
}

/// Little-endian bytes of reals, vectors and words.
#[derive(Default)]
struct Writer(Vec<u8>);

impl Writer {
    fn real(&mut self, x: Real) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }

    fn vector<const D: usize>(&mut self, v: &Vector<D>) {
        for &c in v.iter() {
            self.real(c);
        }
    }
}

/// Reads what a [`Writer`] wrote, in the same order.
struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    fn new(bytes: &'a [u8]) -> Self {
        Self { bytes }
    }

    fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    fn take<const N: usize>(&mut self) -> Result<[u8; N]> {
        let Some((head, rest)) = self.bytes.split_first_chunk::<N>() else {
            return Err(malformed("it ended inside a value"));
        };
        self.bytes = rest;
        Ok(*head)
    }

    fn real(&mut self) -> Result<Real> {
        Ok(Real::from_le_bytes(self.take()?))
    }

    fn vector<const D: usize>(&mut self) -> Result<Vector<D>> {
        let mut v = Vector::<D>::zeros();
        for c in v.iter_mut() {
            *c = self.real()?;
        }
        Ok(v)
    }

    fn byte(&mut self) -> Result<u8> {
        Ok(self.take::<1>()?[0])
    }

    fn word(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.take()?))
    }

    /// Checks that nothing is left over.
    fn finish(self) -> Result<()> {
        if self.bytes.is_empty() {
            Ok(())
        } else {
            Err(malformed("it is longer than its particles"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balanced_bounds_give_every_rank_a_slab_and_split_the_count() {
        assert_eq!(balanced_bounds(&[10, 10, 10, 10], 2, 1), vec![0, 2, 4]);
        assert_eq!(
            balanced_bounds(&[10, 10, 10, 10], 4, 1),
            vec![0, 1, 2, 3, 4]
        );
        // All particles in the first slab: the others still get one slab each.
        assert_eq!(balanced_bounds(&[40, 0, 0, 0], 3, 1), vec![0, 1, 2, 4]);
        assert_eq!(balanced_bounds(&[0, 0, 0, 40], 3, 1), vec![0, 2, 3, 4]);
        // 6, 9, 6 rather than the first-to-reach split's 10, 5, 6.
        assert_eq!(balanced_bounds(&[1, 2, 3, 4, 5, 6], 3, 1), vec![0, 3, 5, 6]);
        assert_eq!(balanced_bounds(&[5, 1, 1, 5], 2, 1), vec![0, 2, 4]);
    }

    #[test]
    fn balanced_bounds_give_every_rank_its_halos_depth_in_slabs() {
        // Halos two slabs deep: each rank owns two slabs at least, even where the
        // count alone would give it fewer.
        assert_eq!(
            balanced_bounds(&[40, 0, 0, 0, 0, 0], 3, 2),
            vec![0, 2, 4, 6]
        );
        assert_eq!(
            balanced_bounds(&[0, 0, 0, 0, 0, 40], 3, 2),
            vec![0, 2, 4, 6]
        );
        assert_eq!(balanced_bounds(&[1; 9], 3, 2), vec![0, 3, 6, 9]);
        assert_eq!(
            balanced_bounds(&[9, 1, 1, 1, 1, 1, 1, 9], 2, 3),
            vec![0, 4, 8]
        );
        for bounds in [
            balanced_bounds(&[5, 0, 7, 1, 0, 0, 3, 2, 8, 0], 3, 3),
            balanced_bounds(&[0, 0, 0, 0, 0, 0, 0, 0, 0, 50], 3, 3),
        ] {
            assert!(bounds.windows(2).all(|w| w[1] - w[0] >= 3), "{bounds:?}");
        }
    }

    #[test]
    fn a_message_round_trips_and_a_cut_one_is_an_error() {
        let mut p = sphwave_core::Particles::<2>::new();
        for k in 0..3 {
            p.push(
                Vector::<2>::new(k as Real, 0.5),
                Vector::<2>::new(0.1, -0.2 * k as Real),
                1000.0 + k as Real,
                0.02,
                if k == 1 {
                    ParticleKind::MovingBoundary
                } else {
                    ParticleKind::Fluid
                },
                sphwave_core::BodyId(k),
            );
        }
        let mut state = State::new(p);
        state.density_rate[2] = -3.5;
        let bytes = encode(&state, &[2, 0, 1]);
        let mut back = State::default();
        decode(&bytes, &mut back).unwrap();
        state.permute(&[2, 0, 1]);
        assert_eq!(back.particles, state.particles);
        assert_eq!(back.density_rate, state.density_rate);
        assert_eq!(back.origin, state.origin);
        assert!(decode::<2>(&bytes[..bytes.len() - 1], &mut State::default()).is_err());
    }
}
