//! The particle-shifting pass: after a step, every fluid particle moves by the shift of
//! [`Lind2012Shifting`] from the concentration gradient over its neighbours.

use crate::decompositions::SlabDecomposition;
use rayon::prelude::*;
use sphwave_core::{ParticleKind, Particles, Real, Result, Vector};
use sphwave_fluid::Lind2012Shifting;
use sphwave_kernels::Kernel;
use sphwave_neighbours::{CellGrid, NO_SHIFT};
use std::ops::Range;

/// Particles below this count form one rayon task.
const CHUNK: usize = 512;

/// grad C_i = sum_j V_j grad_i W_ij and div r_i = -sum_j V_j r_ij . grad_i W_ij of
/// particle `k` over all its neighbours (fluid and boundary: a wall is part of the
/// concentration, so particles are not drawn into it), in the grid's fixed order
/// (Lind et al. 2012, eq. 12; the divergence as in DualSPHysics's free-surface test).
pub fn concentration_gradient<const D: usize, K: Kernel<D>>(
    particles: &Particles<D>,
    grid: &CellGrid<D>,
    kernel: &K,
    k: usize,
) -> (Vector<D>, Real) {
    let (mut grad, mut div) = (Vector::<D>::zeros(), 0.0);
    let (x, mass, rho) = (&particles.position, &particles.mass, &particles.density);
    let r2max = kernel.support_radius().powi(2);
    for (range, code) in grid.candidate_ranges(grid.cell_of(k)).iter() {
        let shift = grid.shift(code);
        for j in range {
            let r = if code == NO_SHIFT {
                x[k] - x[j]
            } else {
                (x[k] - x[j]) - shift
            };
            let r2 = r.norm_squared();
            if j == k || r2 >= r2max {
                continue;
            }
            let v = mass[j] / rho[j];
            let f = kernel.gradient_factor(r2.sqrt());
            grad += r * (v * f);
            div -= v * f * r2;
        }
    }
    (grad, div)
}

/// The particle-shifting pass with its scratch arrays.
///
/// Per step: (1) grad C_i and div r_i of every fluid particle; a particle with div r_i
/// below the threshold is a surface particle. (2) A fluid particle that is a surface
/// particle or has one within its support is in the surface layer: its shift loses its
/// part along the layer's normal n_i, the normalised sum of grad C over itself and the
/// surface particles around it (the direction into the fluid; Lind et al. 2012, eq. 14
/// with alpha = 0, applied over a support's depth as their "free-surface region"). The
/// other fluid particles take the full shift. (3) Every shift is applied at once.
///
/// Each particle's sums run in the grid's fixed order in one task, and all shifts are
/// applied after all are computed, so the result does not depend on the thread count.
#[derive(Debug, Clone, Default)]
pub struct ParticleShifter<const D: usize> {
    gradients: Vec<(Vector<D>, Real)>,
    shifts: Vec<Vector<D>>,
}

impl<const D: usize> ParticleShifter<D> {
    /// Empty scratch.
    pub fn new() -> Self {
        Self {
            gradients: Vec::new(),
            shifts: Vec::new(),
        }
    }

    /// The shifts of the last pass (zero for boundary particles), in the particles'
    /// order then.
    pub fn shifts(&self) -> &[Vector<D>] {
        &self.shifts
    }

    /// Shifts the fluid of `particles` for a step of `dt`. The grid must be exact for
    /// the particles' positions (in its sorted order).
    pub fn shift<K: Kernel<D>>(
        &mut self,
        particles: &mut Particles<D>,
        grid: &CellGrid<D>,
        kernel: &K,
        shifting: &Lind2012Shifting,
        dt: Real,
    ) {
        let own = 0..particles.len();
        self.gradients(particles, grid, kernel, own.clone());
        self.apply(particles, grid, kernel, shifting, dt, own);
    }

    /// [`Self::shift`] on one rank of a decomposed run: the gradients of the rank's own
    /// particles, `own`, then its halo copies' from their owners (a copy lacks the
    /// neighbours beyond the halo), then the shifts of its own particles; the halo
    /// copies' positions come from their owners before the next evaluation. Each
    /// particle's sums are the single process's, in its order (the halo is a slab
    /// wide, no narrower than the support), so the shift is too.
    pub(crate) fn shift_on_rank<K: Kernel<D>>(
        &mut self,
        particles: &mut Particles<D>,
        grid: &CellGrid<D>,
        kernel: &K,
        shifting: &Lind2012Shifting,
        dt: Real,
        decomposition: &SlabDecomposition,
    ) -> Result<()> {
        let own = decomposition.owned(particles.len());
        self.gradients(particles, grid, kernel, own.clone());
        decomposition.refresh_halo_values(&mut self.gradients)?;
        self.apply(particles, grid, kernel, shifting, dt, own);
        Ok(())
    }

    /// Step (1): grad C and div r of the fluid particles in `rows` (boundary particles
    /// and the other rows: no gradient, never a surface particle).
    fn gradients<K: Kernel<D>>(
        &mut self,
        p: &Particles<D>,
        grid: &CellGrid<D>,
        kernel: &K,
        rows: Range<usize>,
    ) {
        self.gradients.resize(p.len(), (Vector::zeros(), 0.0));
        self.gradients
            .par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(k, g)| {
                *g = if rows.contains(&k) && p.kind[k] == ParticleKind::Fluid {
                    concentration_gradient(p, grid, kernel, k)
                } else {
                    (Vector::zeros(), Real::INFINITY)
                };
            });
    }

    /// Steps (2) and (3): the shifts of the fluid particles in `rows` (zero elsewhere)
    /// from the gradients, then all applied at once.
    fn apply<K: Kernel<D>>(
        &mut self,
        particles: &mut Particles<D>,
        grid: &CellGrid<D>,
        kernel: &K,
        shifting: &Lind2012Shifting,
        dt: Real,
        rows: Range<usize>,
    ) {
        let h = kernel.smoothing_length();
        let threshold = shifting.free_surface_threshold;
        self.shifts.resize(particles.len(), Vector::zeros());
        let p = &*particles;
        let gradients = &self.gradients;
        let r2max = kernel.support_radius().powi(2);
        self.shifts
            .par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(k, shift)| {
                *shift = Vector::zeros();
                if !rows.contains(&k) || p.kind[k] != ParticleKind::Fluid {
                    return;
                }
                let (grad, div) = gradients[k];
                let d = shifting.diffusion_coefficient(h, p.velocity[k].norm(), dt);
                let full = grad * -d;
                // The surface layer's normal: grad C summed over the surface particles
                // within the support (itself included).
                let mut normal = Vector::<D>::zeros();
                let mut near_surface = div < threshold;
                if near_surface {
                    normal += grad;
                }
                for (range, code) in grid.candidate_ranges(grid.cell_of(k)).iter() {
                    let shift = grid.shift(code);
                    for j in range {
                        if j != k
                            && gradients[j].1 < threshold
                            && ((p.position[k] - p.position[j]) - shift).norm_squared() < r2max
                        {
                            near_surface = true;
                            normal += gradients[j].0;
                        }
                    }
                }
                *shift = match (near_surface, normal.try_normalize(0.0)) {
                    (false, _) => full,
                    (true, Some(n)) => full - n * full.dot(&n),
                    (true, None) => Vector::zeros(),
                };
            });
        particles
            .position
            .par_iter_mut()
            .zip(self.shifts.par_iter())
            .with_min_len(CHUNK)
            .for_each(|(x, s)| *x += s);
    }
}

/// One shifting pass with fresh scratch ([`ParticleShifter::shift`]).
pub fn shift_particles<const D: usize, K: Kernel<D>>(
    particles: &mut Particles<D>,
    grid: &CellGrid<D>,
    kernel: &K,
    shifting: &Lind2012Shifting,
    dt: Real,
) {
    ParticleShifter::new().shift(particles, grid, kernel, shifting, dt);
}
