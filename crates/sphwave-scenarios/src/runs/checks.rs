//! What `sphwave check` reports of a case before any step: its size, its first time
//! step, its cost and its memory; and how it would split over ranks.

use super::dispatches::{ModelJob, build};
use super::ranks::Ranks;
use crate::cases::{Case, ParticleCounts};
use crate::errors::Error;
use sphwave::core::{Particles, Real};
use sphwave::fluid::{DensityDiffusion, Tait, Viscosity};
use sphwave::kernels::Kernel;
use sphwave::models::FromParameters;

/// What `sphwave check` reports: the case's size and cost, before any step is run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckReport {
    /// Particle counts.
    pub counts: ParticleCounts,
    /// The smoothing length h (m).
    pub h: Real,
    /// The reference sound speed c0 (m/s).
    pub c0: Real,
    /// The first time step (s), from the initial state.
    pub first_dt: Real,
    /// The estimated number of steps, t_end over the first dt.
    pub steps: Real,
    /// The estimated cost in particle-steps.
    pub particle_steps: Real,
    /// The estimated peak memory (bytes): the program's own 4.2 MB and about 270 bytes a
    /// particle in 2D, 450 in 3D (docs/performance.md, "Memory": 245 and 420 measured
    /// on the dam break).
    pub memory: Real,
}

/// The measured 2-thread speed of docs/performance.md, used for the time estimates
/// (particle-steps per second): the whole 2D dam break on the 2-core development
/// machine runs at 5.0 x 10^6 with the AVX-512 build of the pair loop, and about 7 %
/// slower with the baseline build; the estimate takes 4.5 x 10^6.
pub const REFERENCE_SPEED: Real = 4.5e6;

/// The 2-thread speed of a 3D case, used for its time estimates (particle-steps per
/// second): `examples/still_tank_3d.toml` (coefh 1.2, about 300 neighbours in a
/// support, 63 % of the particles in walls) ran at 2.7 x 10^5 on the 2-core development
/// machine (2026-12-18); the 3D dam break with fewer neighbours at 1.2 x 10^6
/// (docs/performance.md).
pub const REFERENCE_SPEED_3D: Real = 3.0e5;

/// The reference speed of a `D`-dimensional case ([`REFERENCE_SPEED`],
/// [`REFERENCE_SPEED_3D`]).
pub fn reference_speed<const D: usize>() -> Real {
    if D == 3 {
        REFERENCE_SPEED_3D
    } else {
        REFERENCE_SPEED
    }
}

/// The job of [`plan`](super::plan): a case and a number of ranks.
pub(super) struct PlanJob<'a, const D: usize>(pub(super) &'a Case<D>, pub(super) usize);

impl<const D: usize> ModelJob<D> for PlanJob<'_, D> {
    type Output = Result<Vec<sphwave::decompositions::SlabShare>, Error>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let mut sim = build::<D, K, V, Df>(self.0, None, &Ranks(None))?;
        // The first evaluation builds the grid the plan reads.
        sim.first_time_step()?;
        Ok(sim.slab_plan(self.1)?)
    }
}

/// The job of [`check`](super::check) and [`check_owned`](super::check_owned).
pub(super) struct CheckJob<'a, const D: usize> {
    /// The case.
    pub(super) case: &'a Case<D>,
    /// The case's particles, taken out of it ([`check_owned`]), with their counts.
    pub(super) handed: Option<(Particles<D>, ParticleCounts)>,
}

impl<const D: usize> ModelJob<D> for CheckJob<'_, D> {
    type Output = Result<CheckReport, Error>;
    fn run<K, V, Df>(self) -> Self::Output
    where
        K: Kernel<D> + FromParameters<Tait>,
        V: Viscosity + FromParameters<Tait>,
        Df: DensityDiffusion + FromParameters<Tait>,
    {
        let case = self.case;
        let (particles, counts) = match self.handed {
            Some((p, counts)) => (Some(p), counts),
            None => (None, case.counts()),
        };
        let mut sim = build::<D, K, V, Df>(case, particles, &Ranks(None))?;
        let first_dt = sim.first_time_step()?;
        let steps = (case.output.t_end / first_dt).ceil();
        Ok(CheckReport {
            counts,
            h: sim.derived().h,
            c0: sim.derived().c0,
            first_dt,
            steps,
            particle_steps: steps * counts.total() as Real,
            memory: PROGRAM_BYTES + bytes_per_particle::<D>() * counts.total() as Real,
        })
    }
}

/// The program's own resident memory before its particles (binary, libraries, thread
/// stacks): the smallest dam break's peak, 4.2 MB (docs/performance.md, "Memory").
const PROGRAM_BYTES: Real = 4.2e6;

/// The peak resident memory a particle of a run holds: 245 bytes in 2D and 420 in 3D
/// above the program's own, measured on the dam break at 10^5 to 10^6 particles
/// (docs/performance.md, "Memory", commit ccb43b6), with a margin for the outputs'
/// buffers.
fn bytes_per_particle<const D: usize>() -> Real {
    if D == 3 { 450.0 } else { 270.0 }
}
