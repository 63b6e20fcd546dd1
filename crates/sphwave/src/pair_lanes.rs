//! The lanes of the pair loop: up to [`LANES`] pairs of one row, laid out field by field
//! (one array per quantity, one element per pair), so that the pair terms of all of them
//! are evaluated together in vector registers, and the terms they produce.

use sphwave_core::{Real, Vector};
use sphwave_fluid::PairState;
use sphwave_kernels::Kernel;

/// How many pairs are evaluated at once: a 512-bit register of f64, two 256-bit or four
/// 128-bit ones. The rows of the cases hold about 11 pairs in 2D and 40 in 3D.
pub(crate) const LANES: usize = 8;

/// One quantity over the lanes.
pub(crate) type Lane = [Real; LANES];

/// The pairs (i, j) of one row i within the radius, gathered from the particle arrays:
/// what the pair terms read of j, and the pair's separation and relative velocity.
///
/// Only the first `len` lanes hold pairs of the row; the others keep an earlier row's
/// values (or the initial ones), which are evaluated and never read.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairLanes<const D: usize> {
    /// How many lanes hold pairs.
    pub len: usize,
    /// The sorted index j of each pair.
    pub j: [usize; LANES],
    /// Whether j is a fluid particle.
    pub fluid: [bool; LANES],
    /// r = x_i - x_j (to j's image across a periodic seam), component by component.
    pub r: [Lane; D],
    /// |r|^2, as `r.norm_squared()` gives it.
    pub r2: Lane,
    /// v_i - v_j, component by component.
    pub v: [Lane; D],
    /// rho_j.
    pub rho: Lane,
    /// m_j.
    pub mass: Lane,
    /// V_j = m_j / rho_j.
    pub volume: Lane,
    /// P_j / rho_j^2.
    pub p_over_rho2: Lane,
    /// P_j.
    pub pressure: Lane,
    /// 1 / rho_j.
    pub inv_rho: Lane,
}

impl<const D: usize> Default for PairLanes<D> {
    /// No pairs; the unused lanes hold finite values (a unit density and separation), so
    /// that evaluating them raises no NaN.
    fn default() -> Self {
        let one = [1.0; LANES];
        Self {
            len: 0,
            j: [0; LANES],
            fluid: [false; LANES],
            r: [one; D],
            r2: one,
            v: [[0.0; LANES]; D],
            rho: one,
            mass: one,
            volume: one,
            p_over_rho2: one,
            pressure: one,
            inv_rho: one,
        }
    }
}

impl<const D: usize> PairLanes<D> {
    /// Whether every lane holds a pair.
    #[inline(always)]
    pub fn is_full(&self) -> bool {
        self.len == LANES
    }

    /// The [`PairState`] of lane `l` for particle i of density `rho_i`, with the
    /// kernel's gradient factor F(|r|), 1 / (r^2 + eta^2) and 2 / (rho_i + rho_j)
    /// computed as the one-pair loop computes them (the same operations in the same
    /// order, so the same bits).
    #[inline(always)]
    pub fn pair<K: Kernel<D>>(
        &self,
        l: usize,
        rho_i: Real,
        kernel: &K,
        eta2: Real,
    ) -> PairState<D> {
        let r2 = self.r2[l];
        let rho_j = self.rho[l];
        PairState {
            r: Vector::<D>::from_fn(|c, _| self.r[c][l]),
            r2,
            v: Vector::<D>::from_fn(|c, _| self.v[c][l]),
            grad_factor: kernel.gradient_factor(r2.sqrt()),
            mass_j: self.mass[l],
            rho_i,
            rho_j,
            volume_j: self.volume[l],
            inv_r2_eta2: 1.0 / (r2 + eta2),
            inv_rho_mean: 2.0 / (rho_i + rho_j),
        }
    }
}

/// The terms of the pairs of a [`PairLanes`], lane by lane, before they are added to
/// the particles.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairTerms<const D: usize> {
    /// m_j G_ij: i's acceleration due to j.
    pub a_i: [Lane; D],
    /// -m_i G_ij: j's acceleration due to i.
    pub a_j: [Lane; D],
    /// The continuity rate of i due to j.
    pub d_i: Lane,
    /// The continuity rate of j due to i.
    pub d_j: Lane,
    /// The density diffusion rate of i due to j (between fluid particles).
    pub diffusion_i: Lane,
    /// The density diffusion rate of j due to i.
    pub diffusion_j: Lane,
    /// Whether the diffusion rates hold: where not, the pair takes the model's one-pair
    /// form ([`sphwave_fluid::DensityDiffusion::density_rates_in_lanes`]).
    pub exact: [bool; LANES],
    /// The pair's convective rate (the time-step limit).
    pub convective: Lane,
}

impl<const D: usize> Default for PairTerms<D> {
    fn default() -> Self {
        let zero = [0.0; LANES];
        Self {
            a_i: [zero; D],
            a_j: [zero; D],
            d_i: zero,
            d_j: zero,
            diffusion_i: zero,
            diffusion_j: zero,
            exact: [true; LANES],
            convective: zero,
        }
    }
}

impl<const D: usize> PairTerms<D> {
    /// Lane `l`'s acceleration of i.
    #[inline(always)]
    pub fn a_i(&self, l: usize) -> Vector<D> {
        Vector::<D>::from_fn(|c, _| self.a_i[c][l])
    }

    /// Lane `l`'s acceleration of j.
    #[inline(always)]
    pub fn a_j(&self, l: usize) -> Vector<D> {
        Vector::<D>::from_fn(|c, _| self.a_j[c][l])
    }
}
