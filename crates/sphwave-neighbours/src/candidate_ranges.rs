//! The ranges of sorted particles that may hold a particle's neighbours.

use std::ops::Range;

/// The most ranges: nine columns of cells in 3D, each cut in up to three pieces where a
/// periodic z axis wraps (see [`crate::CellGrid::with_periodic_axes`]).
const MAX_RANGES: usize = 27;

/// The image code of a particle seen where it is, with no periodic shift.
pub const NO_SHIFT: u8 = 0;

/// Contiguous ranges of sorted particle indices, one per column of neighbouring cells
/// along z (three in 2D, nine in 3D), in a fixed order: by column (x slowest), then by
/// increasing z. Each range comes with the image code of its particles: where an axis
/// is periodic, a column (or a piece of one) across the seam holds particles whose
/// neighbour is their image one period away, at `x_j + CellGrid::shift(code)`
/// ([`NO_SHIFT`] for the particles themselves).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CandidateRanges {
    ranges: [Range<usize>; MAX_RANGES],
    shifts: [u8; MAX_RANGES],
    len: usize,
}

impl CandidateRanges {
    pub(crate) fn new() -> Self {
        Self {
            ranges: std::array::from_fn(|_| 0..0),
            shifts: [NO_SHIFT; MAX_RANGES],
            len: 0,
        }
    }

    pub(crate) fn push(&mut self, range: Range<usize>, shift: u8) {
        if !range.is_empty() && self.len < MAX_RANGES {
            self.ranges[self.len] = range;
            self.shifts[self.len] = shift;
            self.len += 1;
        }
    }

    /// The ranges, each non-empty.
    #[inline]
    pub fn as_slice(&self) -> &[Range<usize>] {
        &self.ranges[..self.len]
    }

    /// The image code of each range, in the same order ([`NO_SHIFT`] for all of them
    /// on a grid with no periodic axis).
    #[inline]
    pub fn shifts(&self) -> &[u8] {
        &self.shifts[..self.len]
    }

    /// The ranges with their image codes.
    #[inline]
    pub fn iter(&self) -> impl Iterator<Item = (Range<usize>, u8)> + '_ {
        self.as_slice()
            .iter()
            .cloned()
            .zip(self.shifts().iter().copied())
    }
}
