//! The cell-linked-list grid.

use crate::CandidateRanges;
use crate::candidate_ranges::NO_SHIFT;
use rayon::prelude::*;
use sphwave_core::{Error, Real, Result, Vector, assert_supported_dimension};

/// The most cells a grid may have (the cell index is stored in a `u32`).
const MAX_CELLS: usize = (u32::MAX - 1) as usize;

/// Marks a particle whose position lies outside the grid (or is not finite).
const OUTSIDE: u32 = u32::MAX;

/// Particles below this count are processed in one rayon task.
const PARALLEL_CHUNK: usize = 1024;

/// A uniform grid of square (cubic) cells of side `radius + skin` over an axis-aligned
/// box, holding particles counting-sorted by cell.
///
/// Two particles are neighbours when they are closer than `radius` (strictly): with the
/// radius set to the kernel support 2h, the neighbours are exactly the particles with a
/// non-zero kernel weight.
///
/// With a skin, the grid stays exact while particles move: if no particle has moved more
/// than `skin / 2` since the build, two particles now closer than `radius` were closer
/// than `radius + skin` (one cell side) at the build, so they lie in the same or
/// adjacent cells. [`CellGrid::is_valid_for`] checks that rule and
/// [`CellGrid::for_each_neighbour_at`] visits neighbours at the current positions.
///
/// After [`CellGrid::build`], particle `k` in sorted order is particle `order()[k]` of
/// the input; all queries use sorted indices. A solver that also stores its particles in
/// this order (see `Particles::permute` in sphwave-core) reads each cell's particles as
/// one contiguous block.
#[derive(Debug, Clone)]
pub struct CellGrid<const D: usize> {
    min: Vector<D>,
    max: Vector<D>,
    radius: Real,
    skin: Real,
    /// 1 / the cell side along each axis (the side is `radius + skin`, or a little more
    /// along a periodic axis, so that a whole number of cells spans the period).
    inv_cell: [Real; D],
    dims: [usize; D],
    /// Whether each axis is periodic.
    periodic: [bool; D],
    /// The image shift of each image code (see [`CellGrid::shift`]).
    shifts: Vec<Vector<D>>,
    /// `cell_start[c] .. cell_start[c + 1]` are the sorted indices of cell `c`.
    cell_start: Vec<usize>,
    /// The cell of each sorted particle.
    sorted_cell: Vec<u32>,
    /// Sorted index -> input index.
    order: Vec<usize>,
    /// Input index -> sorted index (u32, as the neighbour lists' indices).
    rank: Vec<u32>,
    /// Positions in sorted order.
    sorted_positions: Vec<Vector<D>>,
    /// The cell of each input particle (scratch).
    keys: Vec<u32>,
}

impl<const D: usize> CellGrid<D> {
    /// An empty grid over the box `min .. max` with neighbour radius (and cell side)
    /// `radius`.
    ///
    /// Errors: a non-finite or non-positive radius, a box with `max <= min` on an axis,
    /// or a box that would need more than about 4 * 10^9 cells.
    pub fn new(min: Vector<D>, max: Vector<D>, radius: Real) -> Result<Self> {
        Self::with_skin(min, max, radius, 0.0)
    }

    /// An empty grid with neighbour radius `radius` and cells of side `radius + skin`,
    /// which stays valid until a particle has moved `skin / 2` from its position at the
    /// last build.
    ///
    /// Errors: as [`CellGrid::new`], and a negative or non-finite skin.
    pub fn with_skin(min: Vector<D>, max: Vector<D>, radius: Real, skin: Real) -> Result<Self> {
        assert_supported_dimension::<D>();
        if !(radius.is_finite() && radius > 0.0) {
            return Err(Error::InvalidParameter {
                name: "radius",
                value: radius,
                reason: "the neighbour radius must be positive and finite",
            });
        }
        if !(skin.is_finite() && skin >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "skin",
                value: skin,
                reason: "the skin must be zero or positive and finite",
            });
        }
        let cell_side = radius + skin;
        let mut dims = [1usize; D];
        let mut cells: u128 = 1;
        for a in 0..D {
            let extent = max[a] - min[a];
            if !(min[a].is_finite() && max[a].is_finite() && extent > 0.0) {
                return Err(Error::InvalidParameter {
                    name: "domain extent",
                    value: extent,
                    reason: "the grid's upper corner must exceed its lower corner on every axis",
                });
            }
            let n = (extent / cell_side).ceil().max(1.0);
            if n > MAX_CELLS as Real {
                return Err(Error::TooManyCells {
                    cells: u128::MAX,
                    limit: MAX_CELLS,
                });
            }
            dims[a] = n as usize;
            cells = cells.saturating_mul(n as u128);
        }
        if cells > MAX_CELLS as u128 {
            return Err(Error::TooManyCells {
                cells,
                limit: MAX_CELLS,
            });
        }
        Ok(Self {
            min,
            max,
            radius,
            skin,
            inv_cell: [1.0 / cell_side; D],
            dims,
            periodic: [false; D],
            shifts: vec![Vector::zeros(); 3usize.pow(D as u32)],
            cell_start: vec![0; cells as usize + 1],
            sorted_cell: Vec::new(),
            order: Vec::new(),
            rank: Vec::new(),
            sorted_positions: Vec::new(),
            keys: Vec::new(),
        })
    }

    /// The same grid with the given axes made periodic: along such an axis the box
    /// `min .. max` is one period, L = max - min, and a particle near one end has
    /// neighbours near the other, seen as their images one period away (the minimum
    /// image and, where the period is shorter than two supports, the other image too).
    ///
    /// A periodic axis has a whole number of cells across the period, each at least
    /// `radius + skin` wide, so that the skin rule of [`CellGrid::with_skin`] holds
    /// across the seam; along x (the slab axis) that number is even, or one, so that
    /// the slabs of one parity still never touch (see [`CellGrid::slab_count`]). A
    /// period is at least one cell wide, so a particle is never its own neighbour.
    ///
    /// Positions must lie in the box on every axis, as for any grid:
    /// [`CellGrid::wrap`] brings particles that crossed the seam back into the period.
    ///
    /// Errors: a period shorter than `radius + skin`.
    pub fn with_periodic_axes(mut self, periodic: [bool; D]) -> Result<Self> {
        let side = self.radius + self.skin;
        for a in (0..D).filter(|&a| periodic[a]) {
            let period = self.max[a] - self.min[a];
            let mut n = (period / side).floor();
            if n < 1.0 {
                return Err(Error::InvalidParameter {
                    name: "period",
                    value: period,
                    reason: "a periodic axis must be at least one cell (the neighbour radius plus the skin) long",
                });
            }
            if a == 0 && n > 1.0 && n % 2.0 == 1.0 {
                n -= 1.0;
            }
            self.dims[a] = n as usize;
            self.inv_cell[a] = n / period;
        }
        let cells: usize = self.dims.iter().product();
        self.cell_start = vec![0; cells + 1];
        self.periodic = periodic;
        // Image code: digit a (base 3) is 0 for no shift, 1 for +L_a, 2 for -L_a.
        for (code, shift) in self.shifts.iter_mut().enumerate() {
            for a in 0..D {
                let period = self.max[a] - self.min[a];
                shift[a] = match Self::digit(code, a) {
                    1 if periodic[a] => period,
                    2 if periodic[a] => -period,
                    _ => 0.0,
                };
            }
        }
        self.clear();
        Ok(self)
    }

    /// Digit `a` of an image code.
    #[inline]
    fn digit(code: usize, a: usize) -> usize {
        code / 3usize.pow(a as u32) % 3
    }

    /// Whether each axis is periodic.
    #[inline]
    pub fn periodic_axes(&self) -> [bool; D] {
        self.periodic
    }

    /// Whether any axis is periodic.
    #[inline]
    pub fn is_periodic(&self) -> bool {
        self.periodic.iter().any(|&p| p)
    }

    /// The shift of an image code (from [`CandidateRanges::iter`] or a neighbour list):
    /// the neighbour is the image of particle j at `x_j + shift(code)`. Zero for
    /// [`crate::NO_SHIFT`].
    #[inline]
    pub fn shift(&self, code: u8) -> Vector<D> {
        self.shifts[code as usize]
    }

    /// The shifts of all image codes, indexed by code.
    #[inline]
    pub fn shifts(&self) -> &[Vector<D>] {
        &self.shifts
    }

    /// The image's offset along `axis` in periods: +1, 0 or -1.
    #[inline]
    pub fn periods_along(code: u8, axis: usize) -> i8 {
        match Self::digit(code as usize, axis) {
            1 => 1,
            2 => -1,
            _ => 0,
        }
    }

    /// Brings every position that has crossed a periodic axis's seam back into the
    /// period (by adding or subtracting whole periods); other positions and other axes
    /// are left bit for bit as they are.
    pub fn wrap(&self, positions: &mut [Vector<D>]) {
        if !self.is_periodic() {
            return;
        }
        positions
            .par_iter_mut()
            .with_min_len(PARALLEL_CHUNK)
            .for_each(|x| self.wrap_point(x));
    }

    /// [`CellGrid::wrap`] for one point.
    #[inline]
    pub fn wrap_point(&self, x: &mut Vector<D>) {
        for a in (0..D).filter(|&a| self.periodic[a]) {
            // A non-finite coordinate is left as it is (and refused by `build`).
            x[a] = sphwave_core::wrap_into_period(x[a], self.min[a], self.max[a]);
        }
    }

    /// The neighbour radius.
    #[inline]
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The skin: cells have side `radius + skin`.
    #[inline]
    pub fn skin(&self) -> Real {
        self.skin
    }

    /// The grid's lower corner.
    #[inline]
    pub fn min(&self) -> Vector<D> {
        self.min
    }

    /// The grid's upper corner.
    #[inline]
    pub fn max(&self) -> Vector<D> {
        self.max
    }

    /// The number of cells along each axis.
    #[inline]
    pub fn dims(&self) -> [usize; D] {
        self.dims
    }

    /// The total number of cells.
    #[inline]
    pub fn cell_count(&self) -> usize {
        self.cell_start.len() - 1
    }

    /// The number of particles in the grid.
    #[inline]
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// Whether the grid holds no particle.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// Sorted index -> input index.
    #[inline]
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// The sorted index of input particle `i`.
    #[inline]
    pub fn sorted_index_of(&self, i: usize) -> usize {
        self.rank[i] as usize
    }

    /// The positions in sorted order.
    #[inline]
    pub fn sorted_positions(&self) -> &[Vector<D>] {
        &self.sorted_positions
    }

    /// The cell of sorted particle `k`.
    #[inline]
    pub fn cell_of(&self, k: usize) -> usize {
        self.sorted_cell[k] as usize
    }

    /// The sorted indices held by cell `c`.
    #[inline]
    pub fn cell_particles(&self, c: usize) -> std::ops::Range<usize> {
        self.cell_start[c]..self.cell_start[c + 1]
    }

    /// The cell of a position, or `None` outside the box or for a non-finite position.
    /// Points on the upper faces of the box belong to the last cell.
    #[inline]
    pub fn cell_index(&self, x: &Vector<D>) -> Option<usize> {
        let mut index = 0usize;
        let mut stride = 1usize;
        // The last axis (z) fastest, x slowest.
        for a in (0..D).rev() {
            // `!(a <= b)` rather than `a > b` so that NaN lands outside.
            if !(x[a] >= self.min[a] && x[a] <= self.max[a]) {
                return None;
            }
            let c = (((x[a] - self.min[a]) * self.inv_cell[a]) as usize).min(self.dims[a] - 1);
            index += c * stride;
            stride *= self.dims[a];
        }
        Some(index)
    }

    /// Sorts `positions` into the grid. `ids`, when given, are the particles' stable ids,
    /// used to name a particle in an error; otherwise the input index names it.
    ///
    /// The cell keys are computed in parallel; the stable counting sort then fixes the
    /// order uniquely (by cell, then by input index), whatever the number of threads.
    ///
    /// Errors: a particle outside the box or with a non-finite coordinate (the first such
    /// particle in input order is named), or `ids` of the wrong length. On error the grid
    /// is left empty.
    pub fn build(&mut self, positions: &[Vector<D>], ids: Option<&[u32]>) -> Result<()> {
        let n = positions.len();
        if let Some(ids) = ids
            && ids.len() != n
        {
            return Err(Error::LengthMismatch {
                what: "ids",
                found: ids.len(),
                expected: n,
            });
        }
        self.keys.resize(n, 0);
        {
            let mut keys = std::mem::take(&mut self.keys);
            let this = &*self;
            keys.par_iter_mut()
                .zip(positions.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .for_each(|(key, x)| {
                    *key = this.cell_index(x).map_or(OUTSIDE, |c| c as u32);
                });
            self.keys = keys;
        }
        if let Some(bad) = self.keys.iter().position(|&k| k == OUTSIDE) {
            self.clear();
            let x = &positions[bad];
            let id = ids.map_or(bad as u32, |ids| ids[bad]);
            if let Some(&value) = x.iter().find(|c| !c.is_finite()) {
                return Err(Error::NonFinite {
                    id,
                    quantity: "position",
                    value,
                });
            }
            return Err(Error::ParticleOutsideDomain {
                id,
                position: x.iter().copied().collect(),
                min: self.min.iter().copied().collect(),
                max: self.max.iter().copied().collect(),
            });
        }

        // Counting sort, stable in the input index.
        self.cell_start.fill(0);
        for &k in &self.keys {
            self.cell_start[k as usize + 1] += 1;
        }
        for c in 1..self.cell_start.len() {
            self.cell_start[c] += self.cell_start[c - 1];
        }
        self.order.resize(n, 0);
        self.rank.resize(n, 0);
        self.sorted_cell.resize(n, 0);
        // `cell_start[c]` is used as the insertion cursor of cell c, then restored.
        for (i, &k) in self.keys.iter().enumerate() {
            let slot = &mut self.cell_start[k as usize];
            self.order[*slot] = i;
            self.rank[i] = *slot as u32;
            self.sorted_cell[*slot] = k;
            *slot += 1;
        }
        for c in (1..self.cell_start.len()).rev() {
            self.cell_start[c] = self.cell_start[c - 1];
        }
        self.cell_start[0] = 0;

        self.sorted_positions.resize(n, Vector::zeros());
        let order = &self.order;
        self.sorted_positions
            .par_iter_mut()
            .with_min_len(PARALLEL_CHUNK)
            .enumerate()
            .for_each(|(k, x)| *x = positions[order[k]]);
        Ok(())
    }

    fn clear(&mut self) {
        self.order.clear();
        self.rank.clear();
        self.sorted_cell.clear();
        self.sorted_positions.clear();
        self.cell_start.fill(0);
    }

    /// The contiguous ranges of sorted indices that hold every particle of cell `c`'s
    /// block of 3^D cells, one range per column of cells along z (the fastest axis), in
    /// a fixed order: by column, then by z. Without periodic axes the ranges ascend in
    /// sorted index. Along a periodic axis the block wraps across the seam, and the
    /// cells it reaches there come as their own ranges with the image code of the
    /// shift that brings them next to `c` ([`CandidateRanges::iter`]).
    pub fn candidate_ranges(&self, c: usize) -> CandidateRanges {
        let coords = self.cell_coordinates(c);
        let last = D - 1;
        let mut ranges = CandidateRanges::new();
        // Offsets over the axes 0..D-1, each in -1, 0, 1, x slowest.
        let columns = 3usize.pow(D as u32 - 1);
        'columns: for column in 0..columns {
            let mut base = 0usize;
            let mut code = 0usize;
            let mut digits = column;
            let mut place = columns;
            for a in 0..last {
                place /= 3;
                let offset = (digits / place) as isize - 1;
                digits %= place;
                let Some((ca, digit)) = self.neighbour_coordinate(coords[a], offset, a) else {
                    continue 'columns;
                };
                base = base * self.dims[a] + ca;
                code += digit * 3usize.pow(a as u32);
            }
            let base = base * self.dims[last];
            let z_code = |digit: usize| code + digit * 3usize.pow(last as u32);
            // The column's cells along z, merged where they are contiguous with the same
            // shift (always, without a periodic z).
            let mut piece: Option<(usize, usize, usize)> = None;
            for offset in -1..=1 {
                let Some((cz, digit)) = self.neighbour_coordinate(coords[last], offset, last)
                else {
                    continue;
                };
                piece = match piece {
                    Some((lo, hi, d)) if d == digit && cz == hi + 1 => Some((lo, cz, d)),
                    Some((lo, hi, d)) => {
                        self.push_column(&mut ranges, base, lo, hi, z_code(d));
                        Some((cz, cz, digit))
                    }
                    None => Some((cz, cz, digit)),
                };
            }
            if let Some((lo, hi, d)) = piece {
                self.push_column(&mut ranges, base, lo, hi, z_code(d));
            }
        }
        ranges
    }

    /// The cells `lo ..= hi` along z of the column starting at cell `base`, as one range.
    #[inline]
    fn push_column(
        &self,
        ranges: &mut CandidateRanges,
        base: usize,
        lo: usize,
        hi: usize,
        code: usize,
    ) {
        ranges.push(
            self.cell_start[base + lo]..self.cell_start[base + hi + 1],
            code as u8,
        );
    }

    /// The coordinate along `axis` of the cell `offset` (-1, 0 or 1) from coordinate
    /// `c`, and the image digit that reaches it (0: none, 1: its particles shifted by
    /// +L, 2: by -L), or `None` past the end of a non-periodic axis.
    #[inline]
    fn neighbour_coordinate(&self, c: usize, offset: isize, axis: usize) -> Option<(usize, usize)> {
        let n = self.dims[axis] as isize;
        let ca = c as isize + offset;
        if (0..n).contains(&ca) {
            Some((ca as usize, NO_SHIFT as usize))
        } else if !self.periodic[axis] {
            None
        } else if ca < 0 {
            // The last cells, seen one period below.
            Some(((ca + n) as usize, 2))
        } else {
            // The first cells, seen one period above.
            Some(((ca - n) as usize, 1))
        }
    }

    /// The integer coordinates of cell `c` (x slowest, z fastest).
    fn cell_coordinates(&self, c: usize) -> [usize; D] {
        let mut coords = [0usize; D];
        let mut rest = c;
        for a in (0..D).rev() {
            coords[a] = rest % self.dims[a];
            rest /= self.dims[a];
        }
        coords
    }

    /// The width of a slab, the cells' side along x (m): the radius plus the skin, or
    /// along a periodic x the period over the slab count (at least that).
    ///
    /// ```
    /// use sphwave_neighbours::CellGrid;
    /// use sphwave_core::Vector2;
    /// let open = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(1.0, 1.0), 0.1, 0.01).unwrap();
    /// assert!((open.slab_width() - 0.11).abs() < 1e-12);
    /// // Nine whole cells of 0.11 m fit in 1 m; the slab sweep wants an even count
    /// // along a periodic x, so the period holds eight.
    /// let periodic = open.with_periodic_axes([true, false]).unwrap();
    /// assert!((periodic.slab_width() - 1.0 / 8.0).abs() < 1e-12);
    /// ```
    pub fn slab_width(&self) -> Real {
        1.0 / self.inv_cell[0]
    }

    /// The number of slabs: the layers of cells with the same x index.
    ///
    /// Cells are numbered with x slowest, so a slab's particles are one contiguous range
    /// of sorted indices ([`CellGrid::slab_particles`]), and a particle's neighbours lie
    /// in its own slab and the two beside it. A loop that visits each pair once, from
    /// the particle of lower sorted index, therefore writes only to its own slab and the
    /// next one: slabs of one parity can be swept in parallel without touching each
    /// other's particles, in an order that does not depend on the thread count.
    pub fn slab_count(&self) -> usize {
        self.dims[0]
    }

    /// The slab (x index of the cell) of a position, or `None` where
    /// [`CellGrid::cell_index`] gives none.
    #[inline]
    pub fn slab_of(&self, x: &Vector<D>) -> Option<usize> {
        let per_slab = self.cell_count() / self.dims[0];
        self.cell_index(x).map(|c| c / per_slab)
    }

    /// The sorted indices of slab `s` (cells with x index `s`).
    pub fn slab_particles(&self, s: usize) -> std::ops::Range<usize> {
        let per_slab = self.cell_count() / self.dims[0];
        self.cell_start[s * per_slab]..self.cell_start[(s + 1) * per_slab]
    }

    /// Calls `f(j, x_k - x_j, |x_k - x_j|^2)` for every neighbour `j` of sorted particle
    /// `k` (closer than the radius, `j != k`), in a fixed order: by candidate range, then
    /// by sorted index. Across a periodic seam, x_j is the image of j next to k, and a
    /// particle nearer than a period may be visited twice, once per image within reach.
    #[inline]
    pub fn for_each_neighbour<F>(&self, k: usize, f: F)
    where
        F: FnMut(usize, Vector<D>, Real),
    {
        self.for_each_neighbour_at(k, &self.sorted_positions, f);
    }

    /// Whether the grid is still exact for `positions` (in sorted order, one per
    /// particle): every particle lies inside the box, and none has moved more than
    /// `skin / 2` since the build. A non-finite position makes it invalid.
    pub fn is_valid_for(&self, positions: &[Vector<D>]) -> bool {
        self.is_valid_within(positions, 0..positions.len())
    }

    /// [`CellGrid::is_valid_for`] checked on the particles `range` (sorted indices) only:
    /// `positions` has one entry per particle, but only those of `range` are read (a
    /// rank of a decomposed run checks the particles it owns, not its copies of its
    /// neighbours').
    pub fn is_valid_within(&self, positions: &[Vector<D>], range: std::ops::Range<usize>) -> bool {
        if positions.len() != self.len() || range.end > positions.len() {
            return false;
        }
        let limit = 0.25 * self.skin * self.skin;
        positions[range.clone()]
            .par_iter()
            .zip(self.sorted_positions[range].par_iter())
            .with_min_len(PARALLEL_CHUNK)
            .all(|(x, x0)| {
                let d2 = (x - x0).norm_squared();
                // Written so that NaN fails every comparison and makes the grid invalid.
                d2 <= limit && (0..D).all(|a| x[a] >= self.min[a] && x[a] <= self.max[a])
            })
    }

    /// Calls `f(j, x_k - x_j, |x_k - x_j|^2)` for every neighbour `j` of sorted particle
    /// `k` at the current `positions` (in sorted order), in the same fixed order as
    /// [`CellGrid::for_each_neighbour`]. Exact while [`CellGrid::is_valid_for`] holds.
    #[inline]
    pub fn for_each_neighbour_at<F>(&self, k: usize, positions: &[Vector<D>], mut f: F)
    where
        F: FnMut(usize, Vector<D>, Real),
    {
        let xk = positions[k];
        let r2max = self.radius * self.radius;
        for (range, code) in self.candidate_ranges(self.cell_of(k)).iter() {
            let shift = self.shift(code);
            for (j, xj) in positions[range.clone()].iter().enumerate() {
                let j = j + range.start;
                // (x_k - x_j) - shift: the separation from j's image in this range, in
                // the order of operations every pair loop uses.
                let r = if code == NO_SHIFT {
                    xk - xj
                } else {
                    (xk - xj) - shift
                };
                let r2 = r.norm_squared();
                if r2 < r2max && j != k {
                    f(j, r, r2);
                }
            }
        }
    }

    /// Calls `per_particle(k, &mut out[k])` for every sorted particle `k`, in parallel
    /// over fixed-size chunks. Each entry is written by one call only, so results do not
    /// depend on the thread count as long as `per_particle` itself is deterministic.
    ///
    /// # Panics
    /// Panics if `out` does not have one entry per particle.
    pub fn par_for_each<T, F>(&self, out: &mut [T], per_particle: F)
    where
        T: Send,
        F: Fn(usize, &mut T) + Sync + Send,
    {
        assert_eq!(out.len(), self.len(), "one output entry per particle");
        out.par_iter_mut()
            .with_min_len(PARALLEL_CHUNK)
            .enumerate()
            .for_each(|(k, o)| per_particle(k, o));
    }

    /// Every particle's neighbours as input indices in increasing order, indexed by
    /// input index; a convenience for tests and diagnostics (it allocates).
    pub fn neighbour_lists(&self) -> Vec<Vec<usize>> {
        let mut sorted: Vec<Vec<usize>> = vec![Vec::new(); self.len()];
        self.par_for_each(&mut sorted, |k, list| {
            self.for_each_neighbour(k, |j, _, _| list.push(self.order[j]));
            list.sort_unstable();
        });
        let mut lists = vec![Vec::new(); self.len()];
        for (k, list) in sorted.into_iter().enumerate() {
            lists[self.order[k]] = list;
        }
        lists
    }
}
