//! Boundary models: how boundary particles get the density (hence pressure) and the
//! velocity that the fluid sees.
//!
//! Both models here use the same particles, the same pair loop and the same force on
//! the fluid; they differ in one step before the pair sweep of each stage:
//!
//! - [`Crespo2007Dbc`], dynamic boundary conditions (Crespo, Gómez-Gesteira & Dalrymple
//!   2007, CMC 5(3)): nothing; the boundary density follows the continuity equation
//!   over fluid neighbours, floored at rho0. The paper's and DualSPHysics's default.
//! - [`English2022Mdbc`], modified dynamic boundary conditions (English et al. 2022,
//!   Comp. Part. Mech. 9:1-15): each boundary particle's density is extrapolated from its
//!   ghost node in the fluid ([`GhostNodes`], [`GhostInterpolation`]); optionally the
//!   velocity it shows the fluid too ([`BoundaryVelocity`]).
//!
//! A model is chosen in [`crate::SimulationBuilder::boundary_model`]; a new one
//! implements [`BoundaryModel`].

use rayon::prelude::*;
use sphwave_boundaries::{GhostInterpolation, GhostNodes, dbc_density_floor};
use sphwave_core::{ParticleKind, Particles, Real, Vector};
use sphwave_integrators::FloatingBody;
use sphwave_neighbours::{CellGrid, NO_SHIFT};
use std::ops::Range;

/// Particles below this count form one rayon task.
const CHUNK: usize = 256;

/// What a boundary model reads at the start of a stage: the particles in the grid's
/// order, the grid, the kernel, and which particles' values it sets.
pub struct BoundaryInput<'a, const D: usize> {
    /// The particles (sorted in the grid's cell order).
    pub particles: &'a Particles<D>,
    /// The neighbour grid, exact for the particles' positions.
    pub grid: &'a CellGrid<D>,
    /// The kernel's support radius 2h (m).
    pub support: Real,
    /// The kernel at distance r: (W(r), (dW/dr) / r).
    pub kernel: &'a (dyn Fn(Real) -> (Real, Real) + Sync),
    /// The reference density rho0 (kg/m^3).
    pub rho0: Real,
    /// The floating bodies, whose particles' ghost offsets turn with them.
    pub bodies: &'a [FloatingBody],
    /// For sorted moving-boundary particle i, a vector fixed in its body (its ghost
    /// offset) turned as its prescribed motion has turned it (`Motion::turned`: a
    /// flap's rotation; a piston's translation leaves it).
    pub turn_moving: &'a (dyn Fn(usize, &Vector<D>) -> Vector<D> + Sync),
    /// The particles whose values to set: all of them in one process; on a rank of a
    /// decomposed run its own, whose halo copies then take them from the rank.
    pub owned: Range<usize>,
}

/// A boundary model: sets the boundary particles' density, and the velocity they show
/// the fluid, once per stage before the pair sweep.
pub trait BoundaryModel<const D: usize>: Send + Sync + std::fmt::Debug {
    /// Its name in scenario files and summaries ("dbc", "mdbc").
    fn name(&self) -> &'static str;

    /// Whether [`BoundaryModel::set_boundary_values`] sets anything (false: the step is
    /// exactly the DBC one, with no extra work).
    fn sets_densities(&self) -> bool;

    /// Whether the fluid sees boundary velocities other than the walls' own motion.
    fn sets_velocities(&self) -> bool;

    /// How far from a boundary particle (m) the sums of
    /// [`BoundaryModel::set_boundary_values`] read the fluid, beyond the kernel's
    /// support: 0 where it sets nothing; for a ghost node, the longest offset to it. A
    /// run decomposed over ranks keeps halos that deep
    /// ([`crate::decompositions::halo_slabs`]).
    fn reach(&self) -> Real;

    /// Writes, for the boundary particles it governs among `input.owned`, `density[i]`
    /// and, if [`BoundaryModel::sets_velocities`], `velocity[i]` (the velocity that the
    /// pair terms use for particle i; it starts as the particles' own). Entries of other
    /// particles are left as they are.
    fn set_boundary_values(
        &self,
        input: &BoundaryInput<'_, D>,
        density: &mut [Real],
        velocity: &mut [Vector<D>],
    );
}

/// Dynamic boundary conditions (Crespo et al. 2007): the boundary particles' density
/// comes from the continuity equation, floored at rho0 ([`dbc_density_floor`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Crespo2007Dbc;

impl<const D: usize> BoundaryModel<D> for Crespo2007Dbc {
    fn name(&self) -> &'static str {
        "dbc"
    }

    fn sets_densities(&self) -> bool {
        false
    }

    fn sets_velocities(&self) -> bool {
        false
    }

    fn reach(&self) -> Real {
        0.0
    }

    fn set_boundary_values(&self, _: &BoundaryInput<'_, D>, _: &mut [Real], _: &mut [Vector<D>]) {}
}

/// The velocity that a modified dynamic boundary particle shows the fluid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum BoundaryVelocity {
    /// The wall's own velocity (zero for a fixed wall, the motion's for a paddle): DBC's,
    /// and English et al. 2022's. With artificial viscosity the wall drags the fluid
    /// only through the viscous term's small coefficient.
    #[default]
    Wall,
    /// No slip: v_b = 2 v_wall - v_g, so that the velocity interpolated across the
    /// interface is the wall's (English et al. 2022, sec. 5; DualSPHysics 5.2's
    /// "no-slip" mDBC).
    NoSlip,
    /// Free slip: the ghost velocity with its normal component relative to the wall
    /// mirrored, v_b = v_g - 2 ((v_g - v_wall) . n) n: no tangential shear at the wall,
    /// no flow through it.
    FreeSlip,
}

impl std::fmt::Display for BoundaryVelocity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Wall => "wall",
            Self::NoSlip => "no-slip",
            Self::FreeSlip => "free-slip",
        })
    }
}

/// Modified dynamic boundary conditions (English et al. 2022, Comp. Part. Mech. 9:1-15).
///
/// For every boundary particle b with a ghost node g = x_b + offset (from
/// [`GhostNodes`]), at the start of each stage: the fluid's density and its gradient at
/// g from the first-order corrected interpolation over the fluid particles within 2h of
/// g, or their Shepard sum where the correction matrix is near singular (eq. 8-10); the
/// particle's density is then rho_b = rho_g + grad rho_g . (x_b - x_g) (eq. 11), floored
/// at rho0 as DBC's is (the wall never pulls fluid towards it; at a free surface the
/// extrapolation would otherwise dip below rho0). A ghost node with no fluid within 2h
/// leaves rho_b = rho0. Boundary particles with no ghost node stay DBC particles.
///
/// The sums run over the grid's candidate ranges in sorted order, and each boundary
/// particle is written by one task only, so the result does not depend on the thread
/// count.
#[derive(Debug, Clone, PartialEq)]
pub struct English2022Mdbc<const D: usize> {
    ghosts: GhostNodes<D>,
    velocity: BoundaryVelocity,
}

impl<const D: usize> English2022Mdbc<D> {
    /// mDBC with the given ghost nodes and boundary velocity.
    pub fn new(ghosts: GhostNodes<D>, velocity: BoundaryVelocity) -> Self {
        Self { ghosts, velocity }
    }

    /// The ghost nodes.
    pub fn ghosts(&self) -> &GhostNodes<D> {
        &self.ghosts
    }

    /// The boundary velocity rule.
    pub fn boundary_velocity(&self) -> BoundaryVelocity {
        self.velocity
    }

    /// The interpolation at the ghost node of sorted particle `i`, or `None` if it has
    /// no ghost node. Public for diagnostics: the pressure at the ghost nodes is what
    /// the hydrostatic test checks.
    pub fn ghost_sums(
        &self,
        input: &BoundaryInput<'_, D>,
        i: usize,
    ) -> Option<(Vector<D>, GhostInterpolation<D>)> {
        let p = input.particles;
        if p.kind[i] == ParticleKind::Fluid {
            return None;
        }
        let mut offset = self.ghosts.offset(p.id[i])?;
        match p.kind[i] {
            // A floating body's normals, hence its ghost nodes, turn with it.
            ParticleKind::FloatingBoundary => {
                if let Some(body) = input.bodies.iter().find(|b| b.body == p.body[i]) {
                    offset = body.rotate(&offset);
                }
            }
            // And a flap's with the flap.
            ParticleKind::MovingBoundary => offset = (input.turn_moving)(i, &offset),
            _ => {}
        }
        let mut ghost = p.position[i] + offset;
        // Across a periodic seam the ghost node is sampled where it lies in the period.
        input.grid.wrap_point(&mut ghost);
        let mut sums = GhostInterpolation::new();
        let r2max = input.support * input.support;
        if let Some(c) = input.grid.cell_index(&ghost) {
            for (range, code) in input.grid.candidate_ranges(c).iter() {
                let shift = input.grid.shift(code);
                for j in range {
                    if p.kind[j] != ParticleKind::Fluid {
                        continue;
                    }
                    let r = if code == NO_SHIFT {
                        p.position[j] - ghost
                    } else {
                        (p.position[j] - ghost) + shift
                    };
                    let r2 = r.norm_squared();
                    if r2 >= r2max {
                        continue;
                    }
                    let (w, f) = (input.kernel)(r2.sqrt());
                    let rho = p.density[j];
                    sums.add(&r, w, f, p.mass[j] / rho, rho, &p.velocity[j]);
                }
            }
        }
        Some((offset, sums))
    }
}

impl<const D: usize> BoundaryModel<D> for English2022Mdbc<D> {
    fn name(&self) -> &'static str {
        "mdbc"
    }

    fn sets_densities(&self) -> bool {
        true
    }

    fn sets_velocities(&self) -> bool {
        self.velocity != BoundaryVelocity::Wall
    }

    /// The longest ghost offset (a floating body's turn with it, keeping their length).
    fn reach(&self) -> Real {
        self.ghosts.largest_offset()
    }

    fn set_boundary_values(
        &self,
        input: &BoundaryInput<'_, D>,
        density: &mut [Real],
        velocity: &mut [Vector<D>],
    ) {
        let rho0 = input.rho0;
        let mode = self.velocity;
        let own = input.owned.clone();
        density[own.clone()]
            .par_iter_mut()
            .zip(velocity[own.clone()].par_iter_mut())
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(k, (rho, v))| {
                let i = own.start + k;
                let Some((offset, sums)) = self.ghost_sums(input, i) else {
                    return;
                };
                let Some(estimate) = sums.solve() else {
                    *rho = rho0;
                    return;
                };
                *rho = dbc_density_floor(estimate.extrapolated_density(&offset), rho0);
                let wall = *v;
                *v = match mode {
                    BoundaryVelocity::Wall => wall,
                    BoundaryVelocity::NoSlip => wall * 2.0 - estimate.velocity,
                    BoundaryVelocity::FreeSlip => {
                        let n = offset.normalize();
                        let g = estimate.velocity;
                        g - n * (2.0 * (g - wall).dot(&n))
                    }
                };
            });
    }
}
