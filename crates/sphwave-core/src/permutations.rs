//! Reordering of per-particle arrays.

/// Writes `src[order[k]]` into `dst[k]` for every `k`: the gather that puts an array
/// into the order of a sorted index list (for instance, the cell order of a grid).
///
/// `dst` is resized to `order.len()`; once its capacity suffices, no allocation
/// happens, so the call is safe inside a time-step loop.
///
/// ```
/// let src = [10, 20, 30];
/// let mut dst = Vec::new();
/// sphwave_core::permute_into(&src, &[2, 0, 1], &mut dst);
/// assert_eq!(dst, [30, 10, 20]);
/// ```
///
/// # Panics
/// Panics if an entry of `order` is not a valid index of `src`; the callers in sphwave
/// pass permutations that a grid built from `src` itself.
pub fn permute_into<T: Copy>(src: &[T], order: &[usize], dst: &mut Vec<T>) {
    dst.clear();
    dst.extend(order.iter().map(|&k| src[k]));
}

/// Reorders arrays in place, without a second copy of them: after
/// [`InPlacePermuter::apply`], `v[k]` holds what `v[order[k]]` held, as
/// [`permute_into`] would write into a new array. It follows each cycle of the
/// permutation once, marking the entries it has placed in a bit set (one bit a
/// particle, kept between calls), so reordering the particles at a grid rebuild needs
/// an eighth of a byte a particle instead of a copy of every array.
///
/// ```
/// let mut v = [10, 20, 30, 40];
/// let mut permuter = sphwave_core::InPlacePermuter::default();
/// permuter.apply(&mut v, &[2, 0, 3, 1]);
/// assert_eq!(v, [30, 10, 40, 20]);
/// ```
#[derive(Debug, Clone, Default)]
pub struct InPlacePermuter {
    placed: Vec<u64>,
}

impl InPlacePermuter {
    /// Puts `v[order[k]]` at `v[k]` for every `k`.
    ///
    /// # Panics
    /// Panics if `order` is not a permutation of `0..v.len()` (the callers pass a grid's
    /// order of the same particles).
    pub fn apply<T: Copy>(&mut self, v: &mut [T], order: &[usize]) {
        assert_eq!(v.len(), order.len(), "a permutation of another length");
        self.placed.clear();
        self.placed.resize(v.len().div_ceil(64), 0);
        for start in 0..v.len() {
            if self.is_placed(start) {
                continue;
            }
            // The cycle start -> order[start] -> ...: each entry takes its successor's
            // value, the last the start's.
            let first = v[start];
            let mut k = start;
            loop {
                self.place(k);
                let from = order[k];
                if from == start {
                    v[k] = first;
                    break;
                }
                assert!(!self.is_placed(from), "not a permutation");
                v[k] = v[from];
                k = from;
            }
        }
    }

    fn is_placed(&self, k: usize) -> bool {
        self.placed[k / 64] >> (k % 64) & 1 == 1
    }

    fn place(&mut self, k: usize) {
        self.placed[k / 64] |= 1 << (k % 64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The in-place reordering gives what the copying gather gives, for any
        /// permutation (shuffled by a seeded sort of random keys).
        #[test]
        fn in_place_is_the_gather(keys in proptest::collection::vec(any::<u32>(), 0..300)) {
            let mut order: Vec<usize> = (0..keys.len()).collect();
            order.sort_by_key(|&k| keys[k]);
            let src: Vec<u64> = (0..keys.len() as u64).map(|k| k * 7 + 1).collect();
            let mut expected = Vec::new();
            permute_into(&src, &order, &mut expected);
            let mut v = src.clone();
            let mut permuter = InPlacePermuter::default();
            permuter.apply(&mut v, &order);
            prop_assert_eq!(&v, &expected);
            // Reused, as at every rebuild.
            permuter.apply(&mut v, &order);
            let mut twice = Vec::new();
            permute_into(&expected, &order, &mut twice);
            prop_assert_eq!(v, twice);
        }
    }
}
