//! The solver's integration tests, in one test binary: each module below was a binary of
//! its own, and every one of them compiled and linked the solver's generics again in
//! release, which made most of CI's build. `checkpoint_fuzz` stays a binary of its own:
//! it installs a global allocator to bound what a hostile checkpoint can make it allocate.

mod common;

mod checkpoints;
mod conservation;
mod decomposition;
mod determinism;
mod diffusion_at_walls;
mod exclusions;
mod floating;
mod hydrostatic_tank;
mod mdbc;
mod moving_boundary;
mod pair_loops;
mod pair_sweep;
mod periodic;
mod shifting;
mod still_tank_3d;
mod verlet_tank;
