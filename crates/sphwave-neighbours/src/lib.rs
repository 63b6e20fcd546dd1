//! Neighbour search for SPH: a cell-linked-list grid whose cells have the side of the
//! kernel support, with the particles counting-sorted by cell so that each cell's
//! particles are contiguous in memory.
//!
//! Because cells are numbered with z fastest and x slowest, the three cells of a column
//! (z - 1, z, z + 1) are one contiguous range of sorted particles, so a particle's
//! candidates are 3 ranges in 2D and 9 in 3D ([`CellGrid::candidate_ranges`]), and each
//! layer of cells across x (a slab, [`CellGrid::slab_particles`]) is one range too: a
//! flume, long in x, has many slabs to sweep in parallel. Every visit runs through these
//! ranges in a fixed order, so any sum over neighbours is the same whatever the number
//! of threads.
//!
//! ```
//! use sphwave_core::Vector2;
//! use sphwave_neighbours::CellGrid;
//!
//! let positions = [Vector2::new(0.1, 0.1), Vector2::new(0.15, 0.1), Vector2::new(0.9, 0.9)];
//! let mut grid = CellGrid::<2>::new(Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0), 0.1).unwrap();
//! grid.build(&positions, None).unwrap();
//! // Neighbours are reported by sorted index; `order` maps them back.
//! let mut found = Vec::new();
//! let first = grid.sorted_index_of(0);
//! grid.for_each_neighbour(first, |j, _r, _r2| found.push(grid.order()[j]));
//! assert_eq!(found, [1]);
//! ```
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

pub mod brute_force;
mod candidate_ranges;
mod cell_grid;
mod neighbour_lists;

pub use candidate_ranges::{CandidateRanges, NO_SHIFT};
pub use cell_grid::CellGrid;
pub use neighbour_lists::{NeighbourList, StoredRow};
