//! A parallel, deterministic sweep over pairs visited once each: the slabs of the grid
//! are swept in two passes (even slabs, then odd ones), so that the tasks of one pass
//! never write to the same particle.

use sphwave_core::{Real, Vector};
use sphwave_neighbours::CellGrid;
use std::ops::Range;

/// Windows with fewer particles than this are swept in one task.
const LEAF: usize = 1024;

/// The rates a pair sweep accumulates, over a contiguous window of sorted indices
/// starting at `offset`: a task may write only to the particles of its window.
pub(crate) struct RateWindow<'a, const D: usize> {
    offset: usize,
    acceleration: &'a mut [Vector<D>],
    density_rate: &'a mut [Real],
    convective: &'a mut [Real],
}

impl<'a, const D: usize> RateWindow<'a, D> {
    /// The window over all particles.
    pub(crate) fn new(
        acceleration: &'a mut [Vector<D>],
        density_rate: &'a mut [Real],
        convective: &'a mut [Real],
    ) -> Self {
        Self {
            offset: 0,
            acceleration,
            density_rate,
            convective,
        }
    }

    /// Adds a pair's contribution to particle `k` (a sorted index inside the window):
    /// `a` to its acceleration and `drho` to its density rate, and raises its
    /// convective rate to at least `c`.
    #[inline]
    pub(crate) fn add(&mut self, k: usize, a: Vector<D>, drho: Real, c: Real) {
        let w = k - self.offset;
        self.acceleration[w] += a;
        self.density_rate[w] += drho;
        self.convective[w] = self.convective[w].max(c);
    }

    /// Splits the window at sorted index `k`: particles before k, and from k on.
    fn split_at(self, k: usize) -> (Self, Self) {
        let w = k - self.offset;
        let (a0, a1) = self.acceleration.split_at_mut(w);
        let (d0, d1) = self.density_rate.split_at_mut(w);
        let (c0, c1) = self.convective.split_at_mut(w);
        (
            Self {
                offset: self.offset,
                acceleration: a0,
                density_rate: d0,
                convective: c0,
            },
            Self {
                offset: k,
                acceleration: a1,
                density_rate: d1,
                convective: c1,
            },
        )
    }

    fn len(&self) -> usize {
        self.acceleration.len()
    }
}

/// Calls `sweep(s, window)` once for every slab s of `grid`, where the window holds (at
/// least) slabs s and s + 1: all even slabs first, in parallel, then all odd ones.
///
/// A sweep that visits the pairs of a half neighbour list from the particles of slab s
/// writes only to slabs s and s + 1 (see [`CellGrid::slab_count`]), so the tasks of a
/// pass write to disjoint particles, and each particle receives its contributions in an
/// order fixed by the grid alone: the result does not depend on the number of threads.
pub(crate) fn sweep_slabs<const D: usize, F>(
    grid: &CellGrid<D>,
    window: RateWindow<'_, D>,
    sweep: &F,
) where
    F: Fn(usize, &mut RateWindow<'_, D>) + Sync,
{
    let slabs = grid.slab_count();
    // The window is re-borrowed for each pass through a fresh split of the same slices.
    let RateWindow {
        acceleration,
        density_rate,
        convective,
        ..
    } = window;
    for parity in 0..2 {
        // Unit u holds slabs 2u + parity and 2u + parity + 1.
        let units = (slabs + 1 - parity) / 2;
        let window = RateWindow::new(
            &mut acceleration[..],
            &mut density_rate[..],
            &mut convective[..],
        );
        sweep_units(grid, parity, 0..units, window, sweep);
    }
}

fn sweep_units<const D: usize, F>(
    grid: &CellGrid<D>,
    parity: usize,
    units: Range<usize>,
    mut window: RateWindow<'_, D>,
    sweep: &F,
) where
    F: Fn(usize, &mut RateWindow<'_, D>) + Sync,
{
    if units.len() <= 1 || window.len() < LEAF {
        for u in units {
            sweep(2 * u + parity, &mut window);
        }
        return;
    }
    let mid = units.start + units.len() / 2;
    let split = grid.slab_particles(2 * mid + parity).start;
    let (left, right) = window.split_at(split);
    rayon::join(
        || sweep_units(grid, parity, units.start..mid, left, sweep),
        || sweep_units(grid, parity, mid..units.end, right, sweep),
    );
}
