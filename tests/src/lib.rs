//! Tests of sphwave that cross crate boundaries live in `tests/`; this library is empty.
