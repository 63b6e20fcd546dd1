//! Verlet neighbour lists: each particle's neighbours within the radius plus the skin,
//! stored once per grid build and reused until the grid must be rebuilt.

use crate::{CellGrid, NO_SHIFT};
use rayon::prelude::*;
use sphwave_core::{Real, Vector};

const CHUNK: usize = 1024;

/// The neighbours of every particle within `radius + skin` of it at the last build, in
/// the grid's fixed visiting order, stored as rows of a fixed stride (the longest row
/// with some room to spare), so that rebuilding allocates nothing once the storage has
/// grown to size.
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
    stride: usize,
    indices: Vec<u32>,
    /// The image code of each entry (empty without periodic axes).
    shifts: Vec<u8>,
    counts: Vec<u32>,
    radius: Real,
    half: bool,
}

impl NeighbourList {
    /// An empty list.
    pub fn new() -> Self {
        Self::default()
    }

    /// Rebuilds the lists from `grid` (just built) for neighbours closer than
    /// `grid.radius() + grid.skin()` at the grid's build positions. Each row is filled by
    /// one task in the grid's order, so the result does not depend on the thread count.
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
        self.counts.resize(n, 0);
        // One pass fills rows of the last build's capacity and counts every row; only if
        // a row outgrew it (rare: particles move little between builds) is the pass
        // repeated with the capacity the counts call for.
        let mut stride = self.stride.max(1);
        loop {
            self.indices.resize(n * stride, 0);
            self.shifts
                .resize(if periodic { n * stride } else { 0 }, NO_SHIFT);
            let rows = self.indices.par_chunks_mut(stride);
            let counts = self.counts.par_iter_mut();
            let fill_row = |k: usize, row: &mut [u32], codes: &mut [u8], count: &mut u32| {
                let mut m = 0;
                within(k, &mut |j, code| {
                    if let Some(slot) = row.get_mut(m) {
                        *slot = j as u32;
                        if let Some(c) = codes.get_mut(m) {
                            *c = code;
                        }
                    }
                    m += 1;
                });
                *count = m as u32;
            };
            if periodic {
                rows.zip(self.shifts.par_chunks_mut(stride))
                    .zip(counts)
                    .enumerate()
                    .with_min_len(CHUNK / 8)
                    .for_each(|(k, ((row, codes), count))| fill_row(k, row, codes, count));
            } else {
                rows.zip(counts)
                    .enumerate()
                    .with_min_len(CHUNK / 8)
                    .for_each(|(k, (row, count))| fill_row(k, row, &mut [], count));
            }
            let longest = self.counts.par_iter().copied().max().unwrap_or(0) as usize;
            if longest <= stride {
                break;
            }
            // Room for a few more neighbours than now, so that the next build fits.
            stride = longest + longest / 8 + 1;
        }
        self.stride = stride;
        self.radius = grid.radius();
    }

    /// The number of particles.
    pub fn len(&self) -> usize {
        self.counts.len()
    }

    /// Whether the list is empty.
    pub fn is_empty(&self) -> bool {
        self.counts.is_empty()
    }

    /// The stored candidates of particle `k` (within radius + skin at the build).
    #[inline]
    pub fn candidates(&self, k: usize) -> &[u32] {
        let start = k * self.stride;
        &self.indices[start..start + self.counts[k] as usize]
    }

    /// The image codes of particle `k`'s candidates, one per entry of
    /// [`NeighbourList::candidates`]; empty if the grid had no periodic axis (every
    /// candidate is then seen where it is).
    #[inline]
    pub fn candidate_shifts(&self, k: usize) -> &[u8] {
        if self.shifts.is_empty() {
            return &[];
        }
        let start = k * self.stride;
        &self.shifts[start..start + self.counts[k] as usize]
    }

    /// Whether the entries carry image codes (the grid had a periodic axis).
    #[inline]
    pub fn has_shifts(&self) -> bool {
        !self.shifts.is_empty()
    }

    /// The total number of stored entries: the number of pairs in a half list, twice
    /// it in a full one.
    pub fn pairs(&self) -> usize {
        self.counts.iter().map(|&c| c as usize).sum()
    }

    /// The interaction radius the lists serve (the grid's, without the skin): the
    /// candidates of a row lie within the radius plus the skin, its neighbours within
    /// the radius.
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The row capacity: at least the most neighbours within radius + skin of any
    /// particle (a little more once the lists have grown, so that the next build fits).
    pub fn stride(&self) -> usize {
        self.stride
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
