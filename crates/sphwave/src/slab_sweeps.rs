//! A parallel, deterministic sweep over pairs visited once each: the slabs of the grid
//! are swept in two passes (even slabs, then odd ones), so that the tasks of one pass
//! never write to the same particle.

use sphwave_core::{Real, Vector};
use sphwave_neighbours::CellGrid;
use std::ops::Range;

/// Windows with fewer particles than this are swept in one task.
const LEAF: usize = 1024;

/// The rates a pair sweep accumulates, over a contiguous window of sorted indices
/// starting at `offset`: a task may write only to the particles of its window. The
/// window also keeps the largest value its pairs have raised (the time-step limit's
/// convective rate): a maximum is exact whatever order it is taken in, so it needs no
/// per-particle storage to stay independent of the thread count.
pub(crate) struct RateWindow<'a, const D: usize> {
    offset: usize,
    acceleration: &'a mut [Vector<D>],
    density_rate: &'a mut [Real],
    /// The density diffusion rates, kept apart from `density_rate` until the particle is
    /// complete, for a loop that drops them next to walls (empty if not kept).
    diffusion: &'a mut [Real],
    /// Whether the particle has a boundary particle within its support (empty if not
    /// kept).
    walled: &'a mut [bool],
    largest: Real,
}

/// Splits a slice at `w`, or gives two empty ones if it is empty (an unused rate).
fn split_or_empty<T>(s: &mut [T], w: usize) -> (&mut [T], &mut [T]) {
    if s.is_empty() {
        (&mut [], &mut [])
    } else {
        s.split_at_mut(w)
    }
}

/// `range` of a slice, or the slice itself if it is empty (an unused rate).
fn range_or_empty<T>(s: &mut [T], range: Range<usize>) -> &mut [T] {
    if s.is_empty() { s } else { &mut s[range] }
}

impl<'a, const D: usize> RateWindow<'a, D> {
    /// The window over all particles, with no separate diffusion rates.
    pub(crate) fn new(acceleration: &'a mut [Vector<D>], density_rate: &'a mut [Real]) -> Self {
        Self::with_diffusion(acceleration, density_rate, &mut [], &mut [])
    }

    /// The window over all particles, with the diffusion rates and wall marks kept
    /// apart (slices as long as the others).
    pub(crate) fn with_diffusion(
        acceleration: &'a mut [Vector<D>],
        density_rate: &'a mut [Real],
        diffusion: &'a mut [Real],
        walled: &'a mut [bool],
    ) -> Self {
        Self {
            offset: 0,
            acceleration,
            density_rate,
            diffusion,
            walled,
            largest: 0.0,
        }
    }

    /// The same window, borrowed again (a whole window, offset 0, only).
    fn reborrow(&mut self) -> RateWindow<'_, D> {
        debug_assert_eq!(self.offset, 0);
        RateWindow {
            offset: 0,
            acceleration: &mut self.acceleration[..],
            density_rate: &mut self.density_rate[..],
            diffusion: &mut self.diffusion[..],
            walled: &mut self.walled[..],
            largest: 0.0,
        }
    }

    /// Adds a pair's contribution to particle `k` (a sorted index inside the window):
    /// `a` to its acceleration and `drho` to its density rate.
    #[inline]
    pub(crate) fn add(&mut self, k: usize, a: Vector<D>, drho: Real) {
        let w = k - self.offset;
        self.acceleration[w] += a;
        self.density_rate[w] += drho;
    }

    /// Adds a pair's density diffusion rate to particle `k` (kept apart; see
    /// [`RateWindow::with_diffusion`]).
    #[inline]
    pub(crate) fn add_diffusion(&mut self, k: usize, drho: Real) {
        self.diffusion[k - self.offset] += drho;
    }

    /// Marks particle `k` as having a boundary particle within its support.
    #[inline]
    pub(crate) fn mark_walled(&mut self, k: usize) {
        self.walled[k - self.offset] = true;
    }

    /// The largest value the window's pairs have raised.
    #[cfg(test)]
    pub(crate) fn largest(&self) -> Real {
        self.largest
    }

    /// Raises the window's largest pair value to at least `c`.
    #[inline]
    pub(crate) fn raise(&mut self, c: Real) {
        self.largest = self.largest.max(c);
    }

    /// Splits the window at sorted index `k`: particles before k, and from k on.
    fn split_at(self, k: usize) -> (Self, Self) {
        let w = k - self.offset;
        let (a0, a1) = self.acceleration.split_at_mut(w);
        let (d0, d1) = self.density_rate.split_at_mut(w);
        let (f0, f1) = split_or_empty(self.diffusion, w);
        let (m0, m1) = split_or_empty(self.walled, w);
        (
            Self {
                offset: self.offset,
                acceleration: a0,
                density_rate: d0,
                diffusion: f0,
                walled: m0,
                largest: 0.0,
            },
            Self {
                offset: k,
                acceleration: a1,
                density_rate: d1,
                diffusion: f1,
                walled: m1,
                largest: 0.0,
            },
        )
    }

    /// The rates of the particles `range` (sorted indices inside the window):
    /// acceleration and density rate.
    #[inline]
    pub(crate) fn rates_mut(&mut self, range: Range<usize>) -> (&mut [Vector<D>], &mut [Real]) {
        let local = range.start - self.offset..range.end - self.offset;
        (
            &mut self.acceleration[local.clone()],
            &mut self.density_rate[local],
        )
    }

    /// The separate diffusion rates, the wall marks and the density rates of the
    /// particles `range` (the first two empty if not kept).
    #[inline]
    pub(crate) fn diffusion_mut(
        &mut self,
        range: Range<usize>,
    ) -> (&mut [Real], &mut [bool], &mut [Real]) {
        let local = range.start - self.offset..range.end - self.offset;
        (
            range_or_empty(self.diffusion, local.clone()),
            range_or_empty(self.walled, local.clone()),
            &mut self.density_rate[local],
        )
    }

    fn len(&self) -> usize {
        self.acceleration.len()
    }
}

/// The three parts of a slab sweep: `start` on a range of particles before any pair
/// adds to it (it zeroes the rates), `sweep` on a slab (it visits the pairs of the
/// slab's rows and may raise the window's largest pair value), and `finish` on a range
/// of particles once all their pairs are in (it completes the rates and returns their
/// largest value).
pub(crate) struct SlabSweep<S, P, F> {
    /// Prepares a range of particles.
    pub start: S,
    /// Visits the pairs of one slab's rows.
    pub sweep: P,
    /// Completes a range of particles and returns its largest value.
    pub finish: F,
}

/// The three parts of a slab sweep as the driver calls them (implemented by
/// [`SlabSweep`] for its three closures).
pub(crate) trait SweepParts<const D: usize>: Sync {
    /// Prepares a range of particles.
    fn start(&self, range: Range<usize>, window: &mut RateWindow<'_, D>);
    /// Visits the pairs of one slab's rows.
    fn sweep(&self, slab: usize, window: &mut RateWindow<'_, D>);
    /// Completes a range of particles and returns its largest value.
    fn finish(&self, range: Range<usize>, window: &mut RateWindow<'_, D>) -> Real;
}

impl<const D: usize, S, P, F> SweepParts<D> for SlabSweep<S, P, F>
where
    S: Fn(Range<usize>, &mut RateWindow<'_, D>) + Sync,
    P: Fn(usize, &mut RateWindow<'_, D>) + Sync,
    F: Fn(Range<usize>, &mut RateWindow<'_, D>) -> Real + Sync,
{
    #[inline]
    fn start(&self, range: Range<usize>, window: &mut RateWindow<'_, D>) {
        (self.start)(range, window)
    }

    #[inline]
    fn sweep(&self, slab: usize, window: &mut RateWindow<'_, D>) {
        (self.sweep)(slab, window)
    }

    #[inline]
    fn finish(&self, range: Range<usize>, window: &mut RateWindow<'_, D>) -> Real {
        (self.finish)(range, window)
    }
}

/// Runs `parts` over every slab of `grid` and returns the largest value of `finish`
/// and the largest value the pairs raised.
///
/// Unit u of a pass holds slabs 2u + parity and 2u + parity + 1: all even units first,
/// in parallel, then all odd ones. A sweep that visits the pairs of a half neighbour
/// list from the particles of slab s writes only to slabs s and s + 1 (see
/// [`CellGrid::slab_count`]), so the tasks of a pass write to disjoint particles, and
/// each particle receives its contributions in an order fixed by the grid alone: the
/// result does not depend on the number of threads. The even units cover every slab, so
/// each calls `start` on its two slabs before sweeping; the odd units are the last to
/// write to their slabs, so each calls `finish` on them after sweeping, and slab 0 (in
/// no odd unit) is finished at the end.
///
/// With a periodic x axis the last slab's rows also write to the first slab; the grid
/// then has an even number of slabs (or one), and the last odd unit, the only one that
/// reaches both ends, is swept after the others of its pass, before slab 0 is finished.
pub(crate) fn sweep_slabs<const D: usize, T: SweepParts<D>>(
    grid: &CellGrid<D>,
    window: RateWindow<'_, D>,
    parts: &T,
) -> [Real; 2] {
    let slabs = grid.slab_count();
    // Along a periodic x the last slab's rows reach the first slab, one period up (the
    // grid then has an even number of slabs, or one): the last odd unit writes to slabs
    // at both ends and is swept alone, after the others of its pass.
    let wraps = grid.periodic_axes()[0] && slabs > 1;
    let mut window = window;
    let mut maxima: [Real; 2] = [0.0; 2];
    for parity in 0..2 {
        let mut units = (slabs + 1 - parity) / 2;
        if wraps && parity == 1 {
            units -= 1;
        }
        maxima = combine(
            maxima,
            sweep_units(grid, parity, 0..units, window.reborrow(), parts),
        );
    }
    if wraps {
        let last = slabs - 1;
        let mut whole = window.reborrow();
        parts.sweep(last, &mut whole);
        let done = parts.finish(grid.slab_particles(last), &mut whole);
        maxima = combine(maxima, [done, whole.largest]);
    }
    let first = parts.finish(grid.slab_particles(0), &mut window);
    combine(maxima, [first, 0.0])
}

fn combine(a: [Real; 2], b: [Real; 2]) -> [Real; 2] {
    [a[0].max(b[0]), a[1].max(b[1])]
}

/// The particles of slabs s and s + 1 (or s alone for the last slab).
fn unit_particles<const D: usize>(grid: &CellGrid<D>, s: usize) -> Range<usize> {
    let last = (s + 1).min(grid.slab_count() - 1);
    grid.slab_particles(s).start..grid.slab_particles(last).end
}

fn sweep_units<const D: usize, T: SweepParts<D>>(
    grid: &CellGrid<D>,
    parity: usize,
    units: Range<usize>,
    mut window: RateWindow<'_, D>,
    parts: &T,
) -> [Real; 2] {
    if units.len() <= 1 || window.len() < LEAF {
        let mut maxima: [Real; 2] = [0.0; 2];
        for u in units {
            let s = 2 * u + parity;
            if parity == 0 {
                parts.start(unit_particles(grid, s), &mut window);
                parts.sweep(s, &mut window);
            } else {
                parts.sweep(s, &mut window);
                let done = parts.finish(unit_particles(grid, s), &mut window);
                maxima[0] = maxima[0].max(done);
            }
        }
        maxima[1] = window.largest;
        return maxima;
    }
    // Split where the particles (the work) halve, not the units: the fluid may fill a
    // few of the slabs only.
    let first = |u: usize| grid.slab_particles(2 * u + parity).start;
    let target = window.offset + window.len() / 2;
    // The first unit past units.start whose particles start at or after the target (the
    // starts ascend with u), keeping at least one unit on each side.
    let (mut lo, mut hi) = (units.start + 1, units.end - 1);
    while lo < hi {
        let u = lo + (hi - lo) / 2;
        if first(u) < target {
            lo = u + 1;
        } else {
            hi = u;
        }
    }
    let mid = lo;
    let split = first(mid);
    let (left, right) = window.split_at(split);
    let (a, b) = rayon::join(
        || sweep_units(grid, parity, units.start..mid, left, parts),
        || sweep_units(grid, parity, mid..units.end, right, parts),
    );
    combine(a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave_core::Vector2;
    use sphwave_neighbours::NeighbourList;

    /// Every particle is started once before any pair adds to it and finished once after
    /// all its pairs are in (the first slab included), whatever the thread count: the
    /// sweep counts each particle's pairs, and the finish marks it.
    fn counts(points: &[Vector2], threads: usize) -> (Vec<Vector2>, [Real; 2]) {
        let mut grid =
            CellGrid::<2>::with_skin(Vector2::new(0.0, 0.0), Vector2::new(3.0, 1.0), 0.1, 0.01)
                .unwrap();
        grid.build(points, None).unwrap();
        let mut list = NeighbourList::new();
        list.rebuild_half_with(&grid, |_, _| true);
        let n = points.len();
        let (mut acc, mut drho) = (vec![Vector2::new(-7.0, -7.0); n], vec![-7.0; n]);
        let parts = SlabSweep {
            start: |range: Range<usize>, w: &mut RateWindow<'_, 2>| {
                let (a, d) = w.rates_mut(range);
                a.fill(Vector2::zeros());
                d.fill(0.0);
            },
            sweep: |s: usize, w: &mut RateWindow<'_, 2>| {
                let mut row = Vec::new();
                for i in grid.slab_particles(s) {
                    for &j in list.candidates(i, &mut row) {
                        w.add(j as usize, Vector2::new(1.0, 0.0), 1.0);
                        w.add(i, Vector2::new(1.0, 0.0), 1.0);
                    }
                    w.raise(list.candidate_count(i) as Real);
                }
            },
            finish: |range: Range<usize>, w: &mut RateWindow<'_, 2>| {
                let (a, _) = w.rates_mut(range);
                let mut largest: Real = 0.0;
                for a in a.iter_mut() {
                    a.y += 1000.0;
                    largest = largest.max(a.x);
                }
                largest
            },
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let maxima =
            pool.install(|| sweep_slabs(&grid, RateWindow::new(&mut acc, &mut drho), &parts));
        // Every row raised its length: the largest is the longest half row.
        let longest = (0..n).map(|k| list.candidate_count(k)).max().unwrap();
        assert_eq!(maxima[1], longest as Real);
        // Back to input order, with the full neighbour count for comparison.
        let mut full = NeighbourList::new();
        full.rebuild(&grid);
        let mut out = vec![Vector2::zeros(); n];
        for k in 0..n {
            assert_eq!(acc[k].x, full.candidate_count(k) as Real, "particle {k}");
            out[grid.order()[k]] = acc[k];
        }
        (out, maxima)
    }

    #[test]
    fn every_particle_is_started_swept_and_finished_once() {
        // A dense strip from x = 0 (the first slab) to x = 3 (the last), 3,000 points.
        let points: Vec<Vector2> = (0..3000)
            .map(|k| {
                let a = (k as Real * 0.618_033_988_75).fract();
                let b = (k as Real * 0.414_213_562_37).fract();
                Vector2::new(3.0 * a, 0.3 * b)
            })
            .collect();
        let (one, maxima) = counts(&points, 1);
        assert!(
            one.iter().all(|a| a.y == 1000.0),
            "a particle was not finished once"
        );
        let most = one.iter().map(|a| a.x).fold(0.0, Real::max);
        assert!(most > 5.0);
        assert_eq!(maxima[0], most);
        for threads in [2, 3] {
            assert_eq!(counts(&points, threads), (one.clone(), maxima));
        }
    }
}
