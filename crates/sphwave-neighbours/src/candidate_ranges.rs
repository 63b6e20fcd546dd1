//! The ranges of sorted particles that may hold a particle's neighbours.

use std::ops::Range;

/// Up to nine contiguous ranges of sorted particle indices (three in 2D, nine in 3D),
/// one per row of neighbouring cells, in a fixed order: increasing z, then y.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CandidateRanges {
    ranges: [Range<usize>; 9],
    len: usize,
}

impl CandidateRanges {
    pub(crate) fn new() -> Self {
        Self {
            ranges: std::array::from_fn(|_| 0..0),
            len: 0,
        }
    }

    pub(crate) fn push(&mut self, range: Range<usize>) {
        if !range.is_empty() && self.len < self.ranges.len() {
            self.ranges[self.len] = range;
            self.len += 1;
        }
    }

    /// The ranges, each non-empty.
    #[inline]
    pub fn as_slice(&self) -> &[Range<usize>] {
        &self.ranges[..self.len]
    }
}
