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
