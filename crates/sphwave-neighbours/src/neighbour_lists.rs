//! Verlet neighbour lists: each particle's neighbours within the radius plus the skin,
//! stored once per grid build and reused until the grid must be rebuilt.

use crate::{CellGrid, NO_SHIFT};
use rayon::prelude::*;
use sphwave_core::{Real, Vector};

/// Rows per block: each block is filled by one task, in row order, so the lists do not
/// depend on the thread count.
const BLOCK: usize = 256;

/// The neighbours of every particle within `radius + skin` of it at the last build, in
/// the grid's fixed visiting order, stored compactly: the rows of each block of
/// 256 particles one after another in one array of u32 indices, with the start of
/// each row (4 bytes a particle and 4 a stored neighbour, plus at most an eighth
/// spare). The blocks keep their storage between builds, so rebuilding allocates
/// nothing once it has grown to size.
///
/// While no particle has moved more than `skin / 2` since the build (the rule that
/// [`CellGrid::is_valid_for`] checks), two particles now closer than `radius` were closer
/// than `radius + skin` at the build, so they are in each other's lists: visiting a list
/// and keeping the entries closer than `radius` finds exactly the neighbours, in the same
/// order as [`CellGrid::for_each_neighbour_at`], but over about a third of the
/// candidates (in 2D, pi (2.2 h)^2 against 9 (2.2 h)^2).
///
/// A half list ([`NeighbourList::rebuild_half_with`]) keeps each pair once, in the row of
/// its particle of lower sorted index, for loops that evaluate a pair once and add its
/// terms to both particles.
///
/// On a grid with periodic axes each entry also has an image code
/// ([`NeighbourList::candidate_shifts`]): the neighbour is the image of j at
/// `x_j + grid.shift(code)`, and the pair's separation is `(x_k - x_j) - shift`.
#[derive(Debug, Clone, Default)]
pub struct NeighbourList {
    blocks: Vec<Block>,
    len: usize,
    /// Whether the entries carry image codes.
    periodic: bool,
    radius: Real,
    half: bool,
}

/// Calls its second argument with `(j, image code)` for every kept candidate of row k.
type Candidates<'a> = dyn Fn(usize, &mut dyn FnMut(usize, u8)) + Sync + 'a;

/// The rows of [`BLOCK`] consecutive particles.
#[derive(Debug, Clone, Default)]
struct Block {
    /// Row r's entries are `indices[starts[r] .. starts[r + 1]]`.
    starts: Vec<u32>,
    indices: Vec<u32>,
    /// The image code of each entry (empty without periodic axes).
    shifts: Vec<u8>,
}

impl Block {
    /// Refills the block with the rows `rows`, whose candidates `within` visits.
    fn fill(&mut self, rows: std::ops::Range<usize>, periodic: bool, within: &Candidates<'_>) {
        self.starts.clear();
        self.indices.clear();
        self.shifts.clear();
        self.starts.reserve_exact(rows.len() + 1);
        self.starts.push(0);
        for k in rows {
            within(k, &mut |j, code| {
                self.indices.push(j as u32);
                if periodic {
                    self.shifts.push(code);
                }
            });
            self.starts.push(self.indices.len() as u32);
        }
        // Growing by doubling may have left up to as much spare room as data.
        trim(&mut self.indices);
        trim(&mut self.shifts);
    }

    fn row(&self, r: usize) -> std::ops::Range<usize> {
        self.starts[r] as usize..self.starts[r + 1] as usize
    }

    fn bytes(&self) -> usize {
        4 * (self.starts.capacity() + self.indices.capacity()) + self.shifts.capacity()
    }
}

/// Shrinks `v`'s capacity to at most an eighth (and a few entries) above its length.
fn trim<T>(v: &mut Vec<T>) {
    let room = v.len() + v.len() / 8 + 16;
    if v.capacity() > room {
        v.shrink_to(room);
    }
}

impl NeighbourList {
    /// An empty list.
    pub fn new() -> Self {
        Self::default()
    }

    /// Rebuilds the lists from `grid` (just built) for neighbours closer than
    /// `grid.radius() + grid.skin()` at the grid's build positions. Each block of rows
    /// is filled by one task in the grid's order, so the result does not depend on the
    /// thread count.
    pub fn rebuild<const D: usize>(&mut self, grid: &CellGrid<D>) {
        self.rebuild_with(grid, |_, _| true);
    }

    /// As [`NeighbourList::rebuild`], keeping only the pairs (k, j) of sorted indices for
    /// which `keep(k, j)` holds: a solver that never lets two wall particles interact
    /// leaves those pairs out of the lists instead of skipping them at every visit.
    pub fn rebuild_with<const D: usize, P>(&mut self, grid: &CellGrid<D>, keep: P)
    where
        P: Fn(usize, usize) -> bool + Sync,
    {
        self.half = false;
        self.fill(grid, keep);
    }

    /// As [`NeighbourList::rebuild_with`], but each pair is stored once, in the row of
    /// its lower sorted index: row k holds the kept neighbours j > k. Because the grid
    /// numbers cells with x slowest, every j in row k lies in k's slab or the next one
    /// ([`CellGrid::slab_count`]).
    ///
    /// Across a periodic x seam the next slab of the last one is the first: such a pair
    /// (its image one period up or down along x) is stored in the row of its particle in
    /// the last slab, whose neighbour is then the image one period up. Pairs across
    /// other seams follow the rule j > k, as pairs that cross none.
    pub fn rebuild_half_with<const D: usize, P>(&mut self, grid: &CellGrid<D>, keep: P)
    where
        P: Fn(usize, usize) -> bool + Sync,
    {
        self.half = true;
        self.fill(grid, keep);
    }

    /// Whether each pair is stored once (a half list) rather than in both rows.
    pub fn is_half(&self) -> bool {
        self.half
    }

    /// Fills the rows (a half list when `self.half` is set: see
    /// [`NeighbourList::rebuild_half_with`]).
    fn fill<const D: usize, P>(&mut self, grid: &CellGrid<D>, keep: P)
    where
        P: Fn(usize, usize) -> bool + Sync,
    {
        let half = self.half;
        let periodic = grid.is_periodic();
        let n = grid.len();
        let cutoff = grid.radius() + grid.skin();
        let c2 = cutoff * cutoff;
        let x = grid.sorted_positions();
        let within = |k: usize, f: &mut dyn FnMut(usize, u8)| {
            let xk = x[k];
            for (range, code) in grid.candidate_ranges(grid.cell_of(k)).iter() {
                let start = if !half {
                    range.start
                } else if CellGrid::<D>::periods_along(code, 0) == 0 {
                    // Ranges that cross no x seam hold j > k from past k (they ascend).
                    range.start.max(k + 1)
                } else if CellGrid::<D>::periods_along(code, 0) == 1 {
                    // k is in the last slab and these j in the first, one period up.
                    range.start
                } else {
                    continue;
                };
                let shift = grid.shift(code);
                for j in start..range.end {
                    let r = if code == NO_SHIFT {
                        xk - x[j]
                    } else {
                        (xk - x[j]) - shift
                    };
                    if j != k && r.norm_squared() < c2 && keep(k, j) {
                        f(j, code);
                    }
                }
            }
        };
        self.blocks.resize_with(n.div_ceil(BLOCK), Block::default);
        self.blocks
            .par_iter_mut()
            .enumerate()
            .for_each(|(b, block)| {
                block.fill(b * BLOCK..n.min((b + 1) * BLOCK), periodic, &within)
            });
        self.len = n;
        self.periodic = periodic;
        self.radius = grid.radius();
    }

    /// The number of particles.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the list is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The stored candidates of particle `k` (within radius + skin at the build).
    #[inline]
    pub fn candidates(&self, k: usize) -> &[u32] {
        let block = &self.blocks[k / BLOCK];
        &block.indices[block.row(k % BLOCK)]
    }

    /// The image codes of particle `k`'s candidates, one per entry of
    /// [`NeighbourList::candidates`]; empty if the grid had no periodic axis (every
    /// candidate is then seen where it is).
    #[inline]
    pub fn candidate_shifts(&self, k: usize) -> &[u8] {
        if !self.periodic {
            return &[];
        }
        let block = &self.blocks[k / BLOCK];
        &block.shifts[block.row(k % BLOCK)]
    }

    /// Whether the entries carry image codes (the grid had a periodic axis).
    #[inline]
    pub fn has_shifts(&self) -> bool {
        self.periodic
    }

    /// The total number of stored entries: the number of pairs in a half list, twice
    /// it in a full one.
    pub fn pairs(&self) -> usize {
        self.blocks.iter().map(|b| b.indices.len()).sum()
    }

    /// The interaction radius the lists serve (the grid's, without the skin): the
    /// candidates of a row lie within the radius plus the skin, its neighbours within
    /// the radius.
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The bytes the lists hold allocated: 4 a particle and 4 an entry (5 with image
    /// codes), and the spare room of each block's arrays (at most an eighth).
    pub fn heap_bytes(&self) -> usize {
        self.blocks.iter().map(Block::bytes).sum::<usize>()
            + self.blocks.capacity() * std::mem::size_of::<Block>()
    }

    /// Calls `f(j, x_k - x_j, |x_k - x_j|^2)` for every neighbour `j` of particle `k`
    /// closer than the grid's radius at the current `positions`, in the list's order
    /// (with x_j the image of j next to k across a periodic seam; `grid` is the grid
    /// the list was built on, for its image shifts).
    #[inline]
    pub fn for_each_neighbour_at<const D: usize, F>(
        &self,
        k: usize,
        positions: &[Vector<D>],
        grid: &CellGrid<D>,
        mut f: F,
    ) where
        F: FnMut(usize, Vector<D>, Real),
    {
        let xk = positions[k];
        let r2max = self.radius * self.radius;
        let codes = self.candidate_shifts(k);
        for (m, &j) in self.candidates(k).iter().enumerate() {
            let j = j as usize;
            let r = match codes.get(m) {
                Some(&code) if code != NO_SHIFT => (xk - positions[j]) - grid.shift(code),
                _ => xk - positions[j],
            };
            let r2 = r.norm_squared();
            if r2 < r2max {
                f(j, r, r2);
            }
        }
    }
}
