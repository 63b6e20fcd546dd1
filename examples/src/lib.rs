//! The cases of sphwave, as functions that build and run a [`sphwave::Simulation`], so
//! that the binaries, the tests and the benchmarks all run the same set-up.

pub mod box_in_waves;
pub mod dam_break;
pub mod floating_box;
pub mod plots;
pub mod records;
pub mod run_args;
pub mod solitary_beach;
pub mod solitary_box;
pub mod solitary_cylinder;
pub mod solitary_flume;
pub mod wave_tank;
