//! The pair loop over one slab of the grid: the pure pair terms of `sphwave-fluid`,
//! evaluated once per pair and added to both particles.

use crate::slab_sweeps::RateWindow;
use sphwave_core::{ParticleKind, Real, Vector};
use sphwave_fluid::{
    ContinuityForm, DensityDiffusion, Formulation, PairState, PressureForm, Viscosity,
    convective_rate, density_rate_per_mass, density_rates_volume_form,
    pressure_acceleration_per_mass, pressure_acceleration_per_mass_product,
};
use sphwave_kernels::Kernel;
use sphwave_neighbours::{CellGrid, NeighbourList};

/// What the pair loop reads: the particle arrays in sorted order, the per-stage
/// factors, the half neighbour lists and the models.
pub(crate) struct PairSweep<'a, const D: usize, K, V, Df> {
    /// Positions.
    pub x: &'a [Vector<D>],
    /// Velocities.
    pub v: &'a [Vector<D>],
    /// Densities.
    pub rho: &'a [Real],
    /// Masses.
    pub mass: &'a [Real],
    /// Kinds (fluid or boundary).
    pub kind: &'a [ParticleKind],
    /// P.
    pub pressure: &'a [Real],
    /// P / rho^2.
    pub p_over_rho2: &'a [Real],
    /// V = m / rho.
    pub volume: &'a [Real],
    /// 1 / rho.
    pub inv_rho: &'a [Real],
    /// The discrete forms of eq. 3-4 and the diffusion's scope.
    pub formulation: Formulation,
    /// Whether the diffusion rates go to the window's separate sums and wall marks (to
    /// be dropped next to walls) rather than straight into the density rates.
    pub diffusion_apart: bool,
    /// The grid the lists were built on (its slabs).
    pub grid: &'a CellGrid<D>,
    /// The half Verlet lists.
    pub list: &'a NeighbourList,
    /// The kernel.
    pub kernel: K,
    /// The viscosity model.
    pub viscosity: V,
    /// The density diffusion model.
    pub diffusion: Df,
    /// The smoothing length (for the convective time-step limit).
    pub h: Real,
    /// eta^2 = 0.01 h^2.
    pub eta2: Real,
}

impl<const D: usize, K, V, Df> PairSweep<'_, D, K, V, Df>
where
    K: Kernel<D>,
    V: Viscosity,
    Df: DensityDiffusion,
{
    /// Visits the pairs of the rows of slab `s`, adding each pair's terms to both of its
    /// particles in `window`, and raises the window's largest value to the largest
    /// convective rate of the pairs.
    ///
    /// On x86-64 processors with AVX-512 the same code runs compiled for AVX-512: its 32
    /// vector registers hold the loop's values where the baseline's 16 spill them to
    /// memory. Rust never fuses a multiply and an add on its own, and vectorisation
    /// keeps the order of every floating-point operation, so both builds give the same
    /// bits.
    #[inline]
    pub(crate) fn sweep_slab(&self, s: usize, window: &mut RateWindow<'_, D>) {
        #[cfg(target_arch = "x86_64")]
        if has_avx512() {
            #[allow(unsafe_code)]
            // SAFETY: the processor has the features `sweep_slab_avx512` is compiled for,
            // as just checked; its body is safe code.
            unsafe {
                self.sweep_slab_avx512(s, window)
            };
            return;
        }
        if self.list.has_shifts() {
            self.sweep_slab_portable::<true>(s, window);
        } else {
            self.sweep_slab_portable::<false>(s, window);
        }
    }

    /// [`Self::sweep_slab_portable`] compiled for AVX-512.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512vl,avx512dq")]
    fn sweep_slab_avx512(&self, s: usize, window: &mut RateWindow<'_, D>) {
        if self.list.has_shifts() {
            self.sweep_slab_portable::<true>(s, window);
        } else {
            self.sweep_slab_portable::<false>(s, window);
        }
    }

    /// The pair loop of slab `s`, in baseline instructions (inlined into the AVX-512
    /// entry point, it is compiled again there).
    ///
    /// For each row i of the slab and each listed j within the radius: G_ij, the
    /// pressure (paper eq. 4, in the [`PressureForm`] chosen) and viscous (eq. 7-8)
    /// acceleration per unit mass of j, goes to i as m_j G_ij and to j as -m_i G_ij; the
    /// continuity term (eq. 3, in the [`ContinuityForm`] chosen) to both; the density
    /// diffusion (eq. 5) between fluid particles only, each side its own term, either
    /// into the density rates or, with `diffusion_apart`, into separate sums, with a
    /// mark on every fluid particle that meets a boundary particle. i's sums are added
    /// after its row, so a particle receives its contributions in an order fixed by the
    /// lists alone.
    ///
    /// `PERIODIC`: the list carries image codes, and a pair's separation is taken to j's
    /// image, r = (x_i - x_j) - shift; without, the loop is compiled with no trace of it.
    #[inline(always)]
    pub(crate) fn sweep_slab_portable<const PERIODIC: bool>(
        &self,
        s: usize,
        window: &mut RateWindow<'_, D>,
    ) {
        let Self {
            x,
            v,
            rho,
            mass,
            kind,
            pressure,
            p_over_rho2,
            volume,
            inv_rho,
            formulation,
            diffusion_apart,
            grid,
            list,
            kernel,
            viscosity,
            diffusion,
            h,
            eta2,
        } = *self;
        let r2max = list.radius() * list.radius();
        let shifts = grid.shifts();
        // A row's candidates as indices (the list may store them as 2-byte offsets).
        let mut row = Vec::new();
        for i in grid.slab_particles(s) {
            let fluid_i = kind[i] == ParticleKind::Fluid;
            let (vi, rho_i, p2_i, m_i, vol_i) = (v[i], rho[i], p_over_rho2[i], mass[i], volume[i]);
            let (p_i, inv_rho_i) = (pressure[i], inv_rho[i]);
            let mut a = Vector::<D>::zeros();
            let mut d = 0.0;
            let mut d_diffusion = 0.0;
            let mut walled = false;
            let mut c: Real = 0.0;
            let xi = x[i];
            // The loop over the list is written out here, not taken from
            // `NeighbourList::for_each_neighbour_at`, so that the whole pair loop is one
            // function body: a callee the compiler chose not to inline would be compiled
            // for the baseline only, even when called from the AVX-512 build.
            let codes = list.candidate_shifts(i);
            for (m, &j) in list.candidates(i, &mut row).iter().enumerate() {
                let j = j as usize;
                let r = if PERIODIC {
                    (xi - x[j]) - shifts[codes[m] as usize]
                } else {
                    xi - x[j]
                };
                let r2 = r.norm_squared();
                // The list holds the candidates within the radius plus the skin.
                if r2 >= r2max {
                    continue;
                }
                let fluid_j = kind[j] == ParticleKind::Fluid;
                debug_assert!(fluid_i || fluid_j, "wall-wall pairs are not listed");
                let rho_j = rho[j];
                let pair = PairState {
                    r,
                    r2,
                    v: vi - v[j],
                    grad_factor: kernel.gradient_factor(r2.sqrt()),
                    mass_j: mass[j],
                    rho_i,
                    rho_j,
                    volume_j: volume[j],
                    inv_r2_eta2: 1.0 / (r2 + eta2),
                    inv_rho_mean: 2.0 / (rho_i + rho_j),
                };
                // G_ij, antisymmetric: i gains m_j G_ij, j gains -m_i G_ij.
                let g_pressure = match formulation.pressure {
                    PressureForm::OverDensitySquared => {
                        pressure_acceleration_per_mass(&pair, p2_i, p_over_rho2[j])
                    }
                    PressureForm::OverDensityProduct => pressure_acceleration_per_mass_product(
                        &pair,
                        p_i,
                        pressure[j],
                        inv_rho_i,
                        inv_rho[j],
                    ),
                };
                let g = g_pressure + viscosity.acceleration_per_mass(&pair);
                let (mut d_i, mut d_j) = match formulation.continuity {
                    ContinuityForm::Mass => {
                        let continuity = density_rate_per_mass(&pair);
                        (continuity * pair.mass_j, continuity * m_i)
                    }
                    ContinuityForm::Volume => density_rates_volume_form(&pair, vol_i),
                };
                if fluid_i && fluid_j {
                    let (di, dj) = diffusion.density_rates(&pair, r[D - 1], vol_i);
                    if diffusion_apart {
                        d_diffusion += di;
                        window.add_diffusion(j, dj);
                    } else {
                        d_i += di;
                        d_j += dj;
                    }
                } else if diffusion_apart {
                    // A fluid particle that meets a boundary particle gets no diffusion.
                    if fluid_i {
                        walled = true;
                    } else {
                        window.mark_walled(j);
                    }
                }
                a += g * pair.mass_j;
                d += d_i;
                c = c.max(convective_rate(&pair, h));
                window.add(j, g * -m_i, d_j);
            }
            window.add(i, a, d);
            if diffusion_apart {
                window.add_diffusion(i, d_diffusion);
                if walled {
                    window.mark_walled(i);
                }
            }
            window.raise(c);
        }
    }
}

/// Whether this processor has the AVX-512 features the pair loop's second build needs
/// (the answer is detected once and cached by the standard library).
#[cfg(target_arch = "x86_64")]
#[inline]
fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && std::arch::is_x86_feature_detected!("avx512dq")
}

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave_core::Vector2;
    use sphwave_fluid::{EquationOfState, Fourtakas2019, MonaghanArtificial, Tait};
    use sphwave_kernels::WendlandC2;

    /// The rates of a jittered, moving block of fluid over a row of wall particles,
    /// summed by one pair loop (AVX-512 or baseline) over every slab in turn.
    fn rates(avx512: bool) -> (Vec<Vector2>, Vec<Real>, Real) {
        let (dp, h) = (0.01, 0.0141);
        let mut x = Vec::new();
        let mut kind = Vec::new();
        for k in 0..60 {
            x.push(Vector2::new(k as Real * dp, 0.0));
            kind.push(ParticleKind::FixedBoundary);
        }
        for a in 0..40 {
            for b in 1..25 {
                let jitter = ((a * 31 + b * 17) % 13) as Real / 13.0 - 0.5;
                x.push(Vector2::new(
                    (a as Real + 0.5 + 0.2 * jitter) * dp,
                    (b as Real - 0.1 * jitter) * dp,
                ));
                kind.push(ParticleKind::Fluid);
            }
        }
        let mut grid = CellGrid::<2>::with_skin(
            Vector2::new(-0.05, -0.05),
            Vector2::new(0.65, 0.3),
            2.0 * h,
            0.2 * h,
        )
        .unwrap();
        grid.build(&x, None).unwrap();
        let order = grid.order().to_vec();
        let x: Vec<Vector2> = grid.sorted_positions().to_vec();
        let kind: Vec<ParticleKind> = order.iter().map(|&i| kind[i]).collect();
        let eos = Tait::new(1000.0, 30.0).unwrap();
        let n = x.len();
        let v: Vec<Vector2> = (0..n)
            .map(|k| Vector2::new((k as Real * 0.37).sin(), (k as Real * 0.11).cos()))
            .collect();
        let rho: Vec<Real> = (0..n).map(|k| 1000.0 + (k as Real * 0.7).sin()).collect();
        let mass = vec![0.1; n];
        let pressure: Vec<Real> = rho.iter().map(|&r| eos.pressure(r)).collect();
        let p_over_rho2: Vec<Real> = rho
            .iter()
            .zip(&pressure)
            .map(|(&r, &p)| p / (r * r))
            .collect();
        let volume: Vec<Real> = rho.iter().zip(&mass).map(|(r, m)| m / r).collect();
        let inv_rho: Vec<Real> = rho.iter().map(|&r| 1.0 / r).collect();
        let mut list = NeighbourList::new();
        list.rebuild_half_with(&grid, |k, j| {
            kind[k] == ParticleKind::Fluid || kind[j] == ParticleKind::Fluid
        });
        let pairs = PairSweep {
            x: &x,
            v: &v,
            rho: &rho,
            mass: &mass,
            kind: &kind,
            pressure: &pressure,
            p_over_rho2: &p_over_rho2,
            volume: &volume,
            inv_rho: &inv_rho,
            formulation: Formulation::paper(),
            diffusion_apart: false,
            grid: &grid,
            list: &list,
            kernel: WendlandC2::<2>::new(h).unwrap(),
            viscosity: MonaghanArtificial::new(0.02, 30.0, h).unwrap(),
            diffusion: Fourtakas2019::new(0.1, h, 9.81, &eos).unwrap(),
            h,
            eta2: 0.01 * h * h,
        };
        let (mut acc, mut drho) = (vec![Vector2::zeros(); n], vec![0.0; n]);
        let mut window = RateWindow::new(&mut acc, &mut drho);
        for s in 0..grid.slab_count() {
            if avx512 {
                #[cfg(target_arch = "x86_64")]
                #[allow(unsafe_code)]
                // SAFETY: only called where the processor has AVX-512 (see the test).
                unsafe {
                    pairs.sweep_slab_avx512(s, &mut window)
                };
            } else {
                pairs.sweep_slab_portable::<false>(s, &mut window);
            }
        }
        let largest = window.largest();
        (acc, drho, largest)
    }

    #[test]
    fn the_avx512_build_of_the_pair_loop_gives_the_same_bits() {
        let portable = rates(false);
        assert!(portable.0.iter().any(|a| a.norm() > 1.0));
        assert!(portable.2 > 0.0);
        #[cfg(target_arch = "x86_64")]
        if has_avx512() {
            let avx512 = rates(true);
            let bits = |r: &(Vec<Vector2>, Vec<Real>, Real)| -> Vec<u64> {
                let mut out: Vec<u64> =
                    r.0.iter()
                        .flat_map(|a| [a.x, a.y])
                        .map(Real::to_bits)
                        .collect();
                out.extend(r.1.iter().map(|d| d.to_bits()));
                out.push(r.2.to_bits());
                out
            };
            assert_eq!(bits(&portable), bits(&avx512));
            return;
        }
        eprintln!("this processor has no AVX-512: only the baseline build ran");
    }
}
