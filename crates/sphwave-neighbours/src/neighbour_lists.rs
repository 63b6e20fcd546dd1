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
/// 256 particles one after another in one array, with the start of each row. An entry
/// is the neighbour's offset from the block's first particle in 2 bytes where every
/// entry of the block fits (a half list's neighbours follow their row in the sorted
/// order, within two slabs, so they do unless a slab holds some 30,000 particles), its
/// index in 4 bytes otherwise: 4 bytes a particle and 2 (or 4) a stored neighbour, plus
/// at most an eighth spare. [`NeighbourList::candidates`] gives a row as indices
/// either way. The blocks keep their storage between builds.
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

/// One row of a [`NeighbourList`] as its block stores it ([`NeighbourList::stored_row`]).
#[derive(Debug, Clone, Copy)]
pub enum StoredRow<'a> {
    /// The candidates' indices j.
    Indices(&'a [u32]),
    /// The candidates as offsets j - `base`.
    Offsets {
        /// The block's first particle.
        base: usize,
        /// j - base of each candidate.
        offsets: &'a [u16],
    },
}

/// Calls its second argument with `(j, image code)` for every kept candidate of row k.
type Candidates<'a> = dyn Fn(usize, &mut dyn FnMut(usize, u8)) + Sync + 'a;

/// The rows of [`BLOCK`] consecutive particles.
#[derive(Debug, Clone, Default)]
struct Block {
    /// The first row's particle.
    base: usize,
    /// Row r's entries are `entries[starts[r] .. starts[r + 1]]` (of whichever of
    /// `offsets` and `indices` holds them).
    starts: Vec<u32>,
    /// The entries as offsets j - base, where all of them fit in 2 bytes ...
    offsets: Vec<u16>,
    /// ... or else as indices j (one of the two is empty).
    indices: Vec<u32>,
    /// The image code of each entry (empty without periodic axes).
    shifts: Vec<u8>,
}

impl Block {
    /// Refills the block with the rows `rows`, whose candidates `within` visits,
    /// gathering the entries in `scratch` first.
    fn fill(
        &mut self,
        rows: std::ops::Range<usize>,
        periodic: bool,
        within: &Candidates<'_>,
        scratch: &mut Vec<u32>,
    ) {
        self.base = rows.start;
        self.starts.clear();
        self.shifts.clear();
        scratch.clear();
        self.starts.reserve_exact(rows.len() + 1);
        self.starts.push(0);
        for k in rows {
            within(k, &mut |j, code| {
                scratch.push(j as u32);
                if periodic {
                    self.shifts.push(code);
                }
            });
            self.starts.push(scratch.len() as u32);
        }
        self.offsets.clear();
        self.indices.clear();
        let base = self.base as u32;
        // Entries below the base come only across a periodic seam (a row of the last
        // slab reaching the first): those blocks keep indices.
        if scratch
            .iter()
            .all(|&j| j >= base && j - base <= u16::MAX as u32)
        {
            self.offsets
                .extend(scratch.iter().map(|&j| (j - base) as u16));
        } else {
            self.indices.extend_from_slice(scratch);
        }
        // Growing by doubling may have left up to as much spare room as data.
        trim(&mut self.offsets);
        trim(&mut self.indices);
        trim(&mut self.shifts);
    }

    fn row(&self, r: usize) -> std::ops::Range<usize> {
        self.starts[r] as usize..self.starts[r + 1] as usize
    }

    fn len(&self) -> usize {
        self.offsets.len() + self.indices.len()
    }

    fn bytes(&self) -> usize {
        4 * (self.starts.capacity() + self.indices.capacity())
            + 2 * self.offsets.capacity()
            + self.shifts.capacity()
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
            .for_each_init(Vec::new, |scratch, (b, block)| {
                block.fill(
                    b * BLOCK..n.min((b + 1) * BLOCK),
                    periodic,
                    &within,
                    scratch,
                )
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

    /// The stored candidates of particle `k` (within radius + skin at the build), as
    /// indices: the stored ones where the block keeps indices, else its offsets turned
    /// into indices in `scratch` (a buffer the caller reuses from row to row, so that
    /// a loop over rows allocates nothing once it has grown).
    ///
    /// ```
    /// use sphwave_neighbours::{CellGrid, NeighbourList};
    /// use sphwave_core::Vector2;
    /// let points: Vec<Vector2> = (0..10).map(|k| Vector2::new(0.05 * k as f64, 0.5)).collect();
    /// let mut grid = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(1.0, 1.0), 0.12, 0.0).unwrap();
    /// grid.build(&points, None).unwrap();
    /// let mut list = NeighbourList::new();
    /// list.rebuild_half_with(&grid, |_, _| true);
    /// let mut scratch = Vec::new();
    /// // Particle 3's neighbours of higher index within 0.12 m: 4 and 5.
    /// assert_eq!(list.candidates(3, &mut scratch), &[4, 5]);
    /// ```
    #[inline(always)]
    pub fn candidates<'a>(&'a self, k: usize, scratch: &'a mut Vec<u32>) -> &'a [u32] {
        let block = &self.blocks[k / BLOCK];
        let row = block.row(k % BLOCK);
        if block.offsets.is_empty() {
            return &block.indices[row];
        }
        let base = block.base as u32;
        scratch.clear();
        scratch.extend(block.offsets[row].iter().map(|&o| base + u32::from(o)));
        scratch
    }

    /// The stored candidates of particle `k` as they are stored, for a loop that reads
    /// them without the copy [`NeighbourList::candidates`] makes of a block's offsets.
    ///
    /// ```
    /// use sphwave_neighbours::{CellGrid, NeighbourList, StoredRow};
    /// use sphwave_core::Vector2;
    /// let points: Vec<Vector2> = (0..10).map(|k| Vector2::new(0.05 * k as f64, 0.5)).collect();
    /// let mut grid = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(1.0, 1.0), 0.12, 0.0).unwrap();
    /// grid.build(&points, None).unwrap();
    /// let mut list = NeighbourList::new();
    /// list.rebuild_half_with(&grid, |_, _| true);
    /// let row: Vec<usize> = match list.stored_row(3) {
    ///     StoredRow::Indices(indices) => indices.iter().map(|&j| j as usize).collect(),
    ///     StoredRow::Offsets { base, offsets } => offsets.iter().map(|&o| base + o as usize).collect(),
    /// };
    /// assert_eq!(row, [4, 5]);
    /// ```
    #[inline(always)]
    pub fn stored_row(&self, k: usize) -> StoredRow<'_> {
        let block = &self.blocks[k / BLOCK];
        let row = block.row(k % BLOCK);
        if block.offsets.is_empty() {
            StoredRow::Indices(&block.indices[row])
        } else {
            StoredRow::Offsets {
                base: block.base,
                offsets: &block.offsets[row],
            }
        }
    }

    /// How many candidates particle `k` has.
    #[inline]
    pub fn candidate_count(&self, k: usize) -> usize {
        self.blocks[k / BLOCK].row(k % BLOCK).len()
    }

    /// The image codes of particle `k`'s candidates, one per entry of
    /// [`NeighbourList::candidates`]; empty if the grid had no periodic axis (every
    /// candidate is then seen where it is).
    #[inline(always)]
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
        self.blocks.iter().map(Block::len).sum()
    }

    /// The interaction radius the lists serve (the grid's, without the skin): the
    /// candidates of a row lie within the radius plus the skin, its neighbours within
    /// the radius.
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The bytes the lists hold allocated: 4 a particle and 2 an entry (4 in a block
    /// whose entries reach too far for 2 bytes; 1 more with image codes), and the spare
    /// room of each block's arrays (at most an eighth).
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
        let mut scratch = Vec::new();
        for (m, &j) in self.candidates(k, &mut scratch).iter().enumerate() {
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

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave_core::Vector2;

    /// Two columns of 70,000 points 0.01 m apart, one in each of two slabs: a point's
    /// neighbour across the slabs lies 70,000 places after it in the sorted order, past
    /// 2-byte offsets, so those blocks keep indices, the others offsets; both give the
    /// neighbours the grid itself finds, in its order.
    #[test]
    fn rows_beyond_two_byte_offsets_keep_indices_and_the_rest_offsets() {
        let column = 70_000;
        let points: Vec<Vector2> = (0..2 * column)
            .map(|k| {
                Vector2::new(
                    0.05 + 0.1 * (k / column) as Real,
                    0.01 * (k % column) as Real,
                )
            })
            .collect();
        let mut grid =
            CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(0.22, 700.0), 0.11, 0.0)
                .unwrap();
        grid.build(&points, None).unwrap();
        assert_eq!(grid.slab_count(), 2);
        let mut list = NeighbourList::new();
        list.rebuild_half_with(&grid, |_, _| true);
        let wide = list
            .blocks
            .iter()
            .filter(|b| b.offsets.is_empty() && !b.indices.is_empty());
        let narrow = list.blocks.iter().filter(|b| !b.offsets.is_empty());
        assert!(wide.count() > 0 && narrow.count() > 0);
        let mut scratch = Vec::new();
        for k in (0..grid.len()).step_by(997) {
            let mut expected = Vec::new();
            grid.for_each_neighbour_at(k, grid.sorted_positions(), |j, _, _| {
                if j > k {
                    expected.push(j as u32)
                }
            });
            let got = list.candidates(k, &mut scratch);
            // The list holds candidates within radius + skin (no skin here: the same).
            assert_eq!(got, &expected[..], "row {k}");
            assert_eq!(list.candidate_count(k), expected.len());
        }
    }
}
