//! The C library's allocator, set for long runs that hold large arrays.

/// The size from which an array gets its own mapping: 256 KiB, the arrays of a case
/// from about 33,000 particles up (8 bytes each). Measured on case B at d0/dp = 50
/// (`sphwave run`, peak resident memory): 56.3 MB with glibc's own rule, 51.0 with
/// 1 MiB, 49.7 with 256 KiB, 49.4 with 64 KiB.
pub const MAPPED_ARRAY_BYTES: usize = 1 << 18;

/// Has glibc's allocator give every allocation of at least [`MAPPED_ARRAY_BYTES`] its
/// own memory mapping, returned to the system when it is freed, for the rest of the
/// process (on other C libraries, nothing).
///
/// Without it, glibc raises its mapping threshold to the size of each mapped block
/// freed (up to 32 MiB), and then serves arrays of that size from its heaps, where
/// memory freed is kept for reuse: a case built (its arrays grown by doubling) and
/// checked before the run left 10 to 15 MB of such memory resident beside the run's own
/// on case B at d0/dp = 50 (docs/performance.md, "Memory": 319 bytes a particle above
/// the program against 271 with the threshold fixed). The arrays keep their size for a
/// whole run, so mapping them costs one system call each.
pub fn map_large_arrays() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    #[allow(unsafe_code)]
    // SAFETY: mallopt only sets a parameter of glibc's allocator, which it reads under
    // its own lock; it takes no pointer, and any value is valid (a refusal returns 0,
    // leaving the allocator as it was).
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, MAPPED_ARRAY_BYTES as libc::c_int);
    }
}
