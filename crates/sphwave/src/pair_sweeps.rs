//! The pair loop over one slab of the grid: the pure pair terms of `sphwave-fluid`,
//! evaluated once per pair and added to both particles, either several pairs at once in
//! vector lanes (the default) or one pair at a time (the reference).

use crate::pair_lanes::{LANES, PairLanes, PairTerms};
use crate::slab_sweeps::RateWindow;
use sphwave_core::{ParticleKind, Real, Vector};
use sphwave_fluid::{
    ContinuityForm, DensityDiffusion, Formulation, PairState, PressureForm, Viscosity,
    Zhang2017Riemann, convective_rate, density_rate_per_mass, density_rates_volume_form,
    pressure_acceleration_per_mass, pressure_acceleration_per_mass_product,
};
use sphwave_kernels::Kernel;
use sphwave_neighbours::{CellGrid, NeighbourList, StoredRow};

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
    /// The pairs' Riemann problem, for the forms that take it (with the hydrostatic
    /// part removed from its velocity jump for
    /// [`ContinuityForm::RiemannHydrostaticRemoved`]).
    pub riemann: Zhang2017Riemann,
    /// The factor on the viscous term of a pair with a boundary particle
    /// (`Parameters::wall_viscosity`; 1: as between fluid particles).
    pub wall_viscosity: Real,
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
    /// Visits the pairs of the rows of slab `s` with the loop `how`, adding each pair's
    /// terms to both of its particles in `window`, and raises the window's largest value
    /// to the largest convective rate of the pairs. Every loop gives the same bits.
    ///
    /// The lane loop is one body of code compiled three times, for AVX-512, AVX2 and the
    /// baseline; its elementwise loops over [`LANES`] pairs become vector instructions
    /// of each set's width. Rust never fuses a multiply and an add on its own, and
    /// vectorisation keeps the order of every floating-point operation of each pair, so
    /// every build gives the same bits.
    #[inline]
    pub(crate) fn sweep_slab(&self, how: PairLoop, s: usize, window: &mut RateWindow<'_, D>) {
        match how {
            PairLoop::Auto if has_avx512() => self.sweep_slab(PairLoop::LanesAvx512, s, window),
            PairLoop::Auto if has_avx2() => self.sweep_slab(PairLoop::LanesAvx2, s, window),
            PairLoop::Auto | PairLoop::OnePair => {
                if self.list.has_shifts() {
                    self.sweep_slab_one_pair::<true>(s, window);
                } else {
                    self.sweep_slab_one_pair::<false>(s, window);
                }
            }
            #[cfg(target_arch = "x86_64")]
            PairLoop::LanesAvx512 if has_avx512() => {
                #[allow(unsafe_code)]
                // SAFETY: the processor has the features `sweep_slab_avx512` is compiled
                // for, as just checked; its body is safe code.
                unsafe {
                    self.sweep_slab_avx512(s, window)
                }
            }
            #[cfg(target_arch = "x86_64")]
            PairLoop::LanesAvx2 if has_avx2() => {
                #[allow(unsafe_code)]
                // SAFETY: as above, for `sweep_slab_avx2`.
                unsafe {
                    self.sweep_slab_avx2(s, window)
                }
            }
            PairLoop::LanesAvx512 | PairLoop::LanesAvx2 | PairLoop::LanesBaseline => {
                self.sweep_slab_lanes_any(s, window)
            }
        }
    }

    /// The lane loop in baseline instructions, with or without image shifts.
    #[inline(always)]
    fn sweep_slab_lanes_any(&self, s: usize, window: &mut RateWindow<'_, D>) {
        if self.list.has_shifts() {
            self.sweep_slab_lanes::<true>(s, window);
        } else {
            self.sweep_slab_lanes::<false>(s, window);
        }
    }

    /// [`Self::sweep_slab_lanes`] compiled for AVX-512.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512vl,avx512dq")]
    fn sweep_slab_avx512(&self, s: usize, window: &mut RateWindow<'_, D>) {
        self.sweep_slab_lanes_any(s, window);
    }

    /// [`Self::sweep_slab_lanes`] compiled for AVX2 (no FMA: the same bits).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sweep_slab_avx2(&self, s: usize, window: &mut RateWindow<'_, D>) {
        self.sweep_slab_lanes_any(s, window);
    }

    /// The lane loop of slab `s`: for each row i, its candidates within the radius are
    /// gathered into [`PairLanes`] (j's values and the pair's r and v_i - v_j), the
    /// terms of [`LANES`] pairs at a time are evaluated together
    /// ([`Self::evaluate_lanes`]), and added to the particles pair by pair in the list's
    /// order ([`Self::add_lanes`]): the same operations on each pair as
    /// [`Self::sweep_slab_one_pair`], and the same order of every sum, so the same bits.
    #[inline(always)]
    fn sweep_slab_lanes<const PERIODIC: bool>(&self, s: usize, window: &mut RateWindow<'_, D>) {
        let mut lanes = PairLanes::<D>::default();
        let mut terms = PairTerms::<D>::default();
        for i in self.grid.slab_particles(s) {
            let me = RowParticle::of(self, i);
            let mut sums = RowSums::<D>::default();
            // The row as stored: one body of the loop for each storage, with no copy.
            match self.list.stored_row(i) {
                StoredRow::Indices(indices) => self.row_lanes::<PERIODIC>(
                    i,
                    indices.iter().map(|&j| j as usize),
                    (&me, &mut sums, &mut lanes, &mut terms),
                    window,
                ),
                StoredRow::Offsets { base, offsets } => self.row_lanes::<PERIODIC>(
                    i,
                    offsets.iter().map(|&o| base + usize::from(o)),
                    (&me, &mut sums, &mut lanes, &mut terms),
                    window,
                ),
            }
            sums.add_to(i, self.diffusion_apart, window);
        }
    }

    /// The pairs of row i, whose candidates are `row`, through the lanes into `sums`
    /// and `window`.
    #[inline(always)]
    fn row_lanes<const PERIODIC: bool>(
        &self,
        i: usize,
        row: impl Iterator<Item = usize>,
        (me, sums, lanes, terms): (
            &RowParticle<D>,
            &mut RowSums<D>,
            &mut PairLanes<D>,
            &mut PairTerms<D>,
        ),
        window: &mut RateWindow<'_, D>,
    ) {
        let (x, v) = (self.x, self.v);
        let r2max = self.list.radius() * self.list.radius();
        let shifts = self.grid.shifts();
        let codes = self.list.candidate_shifts(i);
        for (m, j) in row.enumerate() {
            let r = if PERIODIC {
                (me.x - x[j]) - shifts[codes[m] as usize]
            } else {
                me.x - x[j]
            };
            let r2 = r.norm_squared();
            // The list holds the candidates within the radius plus the skin.
            if r2 >= r2max {
                continue;
            }
            self.gather(lanes, j, r, r2, me.v - v[j]);
            if lanes.is_full() {
                self.evaluate_lanes(lanes, me, terms);
                self.add_lanes(lanes, terms, me, sums, window);
                lanes.len = 0;
            }
        }
        if lanes.len > 0 {
            self.evaluate_lanes(lanes, me, terms);
            self.add_lanes(lanes, terms, me, sums, window);
            lanes.len = 0;
        }
    }

    /// Puts pair (i, j) with separation `r`, |r|^2 = `r2` and relative velocity `v` in
    /// the next free lane (with P_j and 1 / rho_j only for the pressure form that reads
    /// them).
    #[inline(always)]
    fn gather(&self, lanes: &mut PairLanes<D>, j: usize, r: Vector<D>, r2: Real, v: Vector<D>) {
        let l = lanes.len;
        assert!(l < LANES);
        lanes.j[l] = j;
        lanes.fluid[l] = self.kind[j] == ParticleKind::Fluid;
        for c in 0..D {
            lanes.r[c][l] = r[c];
            lanes.v[c][l] = v[c];
        }
        lanes.r2[l] = r2;
        lanes.rho[l] = self.rho[j];
        lanes.mass[l] = self.mass[j];
        lanes.volume[l] = self.volume[j];
        if self.formulation.pressure == PressureForm::OverDensitySquared {
            lanes.p_over_rho2[l] = self.p_over_rho2[j];
        }
        if self.reads_pressures() {
            lanes.pressure[l] = self.pressure[j];
            lanes.inv_rho[l] = self.inv_rho[j];
        }
        lanes.len = l + 1;
    }

    /// Whether the pair terms read P_j and 1 / rho_j: every form but the paper's
    /// pressure term with the paper's or DualSPHysics's continuity.
    #[inline(always)]
    fn reads_pressures(&self) -> bool {
        self.formulation.pressure != PressureForm::OverDensitySquared
            || self.formulation.continuity.is_riemann()
    }

    /// The terms of every lane (those past `lanes.len` too, whose values are never
    /// read): one loop over the lanes with no data-dependent branch, which the compiler
    /// evaluates in vector registers.
    #[inline(always)]
    fn evaluate_lanes(&self, lanes: &PairLanes<D>, me: &RowParticle<D>, terms: &mut PairTerms<D>) {
        for l in 0..LANES {
            let pair = lanes.pair(l, me.rho, &self.kernel, self.eta2);
            let g = self.momentum_per_mass(
                &pair,
                me,
                (lanes.p_over_rho2[l], lanes.pressure[l], lanes.inv_rho[l]),
                me.fluid && lanes.fluid[l],
            );
            let a_i = g * pair.mass_j;
            let a_j = g * -me.mass;
            for c in 0..D {
                terms.a_i[c][l] = a_i[c];
                terms.a_j[c][l] = a_j[c];
            }
            (terms.d_i[l], terms.d_j[l]) = self.continuity(&pair, me, lanes.pressure[l]);
            if Df::ACTIVE {
                let (di, dj, exact) =
                    self.diffusion
                        .density_rates_in_lanes(&pair, pair.r[D - 1], me.volume);
                (terms.diffusion_i[l], terms.diffusion_j[l], terms.exact[l]) = (di, dj, exact);
            }
            terms.convective[l] = convective_rate(&pair, self.h);
        }
    }

    /// Adds the terms of the first `lanes.len` lanes to the particles, pair by pair in
    /// the list's order: j's straight into the window, i's into the row's sums.
    #[inline(always)]
    fn add_lanes(
        &self,
        lanes: &PairLanes<D>,
        terms: &PairTerms<D>,
        me: &RowParticle<D>,
        sums: &mut RowSums<D>,
        window: &mut RateWindow<'_, D>,
    ) {
        for l in 0..lanes.len {
            let j = lanes.j[l];
            let (mut d_i, mut d_j) = (terms.d_i[l], terms.d_j[l]);
            if me.fluid && lanes.fluid[l] {
                let (di, dj) = if terms.exact[l] {
                    (terms.diffusion_i[l], terms.diffusion_j[l])
                } else {
                    let pair = lanes.pair(l, me.rho, &self.kernel, self.eta2);
                    self.diffusion
                        .density_rates(&pair, pair.r[D - 1], me.volume)
                };
                if self.diffusion_apart {
                    sums.diffusion += di;
                    window.add_diffusion(j, dj);
                } else {
                    d_i += di;
                    d_j += dj;
                }
            } else if self.diffusion_apart {
                // A fluid particle that meets a boundary particle gets no diffusion.
                if me.fluid {
                    sums.walled = true;
                } else {
                    window.mark_walled(j);
                }
            }
            sums.a += terms.a_i(l);
            sums.d += d_i;
            sums.c = sums.c.max(terms.convective[l]);
            window.add(j, terms.a_j(l), d_j);
        }
    }

    /// G_ij, the pressure (paper eq. 4, in the [`PressureForm`] chosen) and viscous
    /// (eq. 7-8) acceleration per unit mass of j, given j's P / rho^2, P and 1 / rho;
    /// the viscous part times the wall factor unless both are fluid.
    #[inline(always)]
    fn momentum_per_mass(
        &self,
        pair: &PairState<D>,
        me: &RowParticle<D>,
        (p_over_rho2_j, pressure_j, inv_rho_j): (Real, Real, Real),
        fluid_pair: bool,
    ) -> Vector<D> {
        let g_pressure = match self.formulation.pressure {
            PressureForm::OverDensitySquared => {
                pressure_acceleration_per_mass(pair, me.p_over_rho2, p_over_rho2_j)
            }
            PressureForm::OverDensityProduct => pressure_acceleration_per_mass_product(
                pair,
                me.pressure,
                pressure_j,
                me.inv_rho,
                inv_rho_j,
            ),
            PressureForm::Riemann => self.riemann.acceleration_per_mass(
                pair,
                me.pressure,
                pressure_j,
                me.inv_rho,
                inv_rho_j,
            ),
        };
        let viscous = self.viscosity.acceleration_per_mass(pair);
        let factor = if fluid_pair { 1.0 } else { self.wall_viscosity };
        g_pressure + viscous * factor
    }

    /// The continuity rates of i and j (eq. 3, in the [`ContinuityForm`] chosen), given
    /// P_j (read by the Riemann forms only).
    #[inline(always)]
    fn continuity(
        &self,
        pair: &PairState<D>,
        me: &RowParticle<D>,
        pressure_j: Real,
    ) -> (Real, Real) {
        match self.formulation.continuity {
            ContinuityForm::Mass => {
                let continuity = density_rate_per_mass(pair);
                (continuity * pair.mass_j, continuity * me.mass)
            }
            ContinuityForm::Volume => density_rates_volume_form(pair, me.volume),
            ContinuityForm::Riemann | ContinuityForm::RiemannHydrostaticRemoved => self
                .riemann
                .density_rates(pair, me.pressure, pressure_j, me.volume),
        }
    }

    /// The one-pair loop of slab `s` (the reference the lane loop is tested against).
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
    fn sweep_slab_one_pair<const PERIODIC: bool>(&self, s: usize, window: &mut RateWindow<'_, D>) {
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
            riemann,
            wall_viscosity,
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
            // The loop over the list is written out here, as in the lane loop, not taken
            // from `NeighbourList::for_each_neighbour_at`, so that the pair loop is one
            // function body (a callee the compiler chose not to inline into a
            // `target_feature` build would be compiled for the baseline only).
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
                    PressureForm::Riemann => riemann.acceleration_per_mass(
                        &pair,
                        p_i,
                        pressure[j],
                        inv_rho_i,
                        inv_rho[j],
                    ),
                };
                let factor = if fluid_i && fluid_j {
                    1.0
                } else {
                    wall_viscosity
                };
                let g = g_pressure + viscosity.acceleration_per_mass(&pair) * factor;
                let (mut d_i, mut d_j) = match formulation.continuity {
                    ContinuityForm::Mass => {
                        let continuity = density_rate_per_mass(&pair);
                        (continuity * pair.mass_j, continuity * m_i)
                    }
                    ContinuityForm::Volume => density_rates_volume_form(&pair, vol_i),
                    ContinuityForm::Riemann | ContinuityForm::RiemannHydrostaticRemoved => {
                        riemann.density_rates(&pair, p_i, pressure[j], vol_i)
                    }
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

/// Which pair loop a simulation runs. Every loop gives the same bits (tested); the
/// choice is for measuring one against another (`cargo bench -p sphwave-benches --
/// pair-loop`). A lane loop asked for an instruction set the processor lacks runs in
/// the baseline instructions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PairLoop {
    /// The fastest measured on this processor: the lane loop in AVX-512, else in AVX2,
    /// else the one-pair loop (in the baseline's SSE2 the lanes are slower than one
    /// pair at a time: docs/performance.md).
    #[default]
    Auto,
    /// Eight pairs at once in vector lanes, compiled for AVX-512.
    LanesAvx512,
    /// The lane loop compiled for AVX2 (no FMA).
    LanesAvx2,
    /// The lane loop in the baseline instructions (SSE2 on x86-64).
    LanesBaseline,
    /// One pair at a time, in the baseline instructions: the reference.
    OnePair,
}

/// What the pair terms read of particle i, the row's owner.
struct RowParticle<const D: usize> {
    x: Vector<D>,
    v: Vector<D>,
    rho: Real,
    mass: Real,
    volume: Real,
    p_over_rho2: Real,
    pressure: Real,
    inv_rho: Real,
    fluid: bool,
}

impl<const D: usize> RowParticle<D> {
    /// Particle `i` of the sweep's arrays.
    #[inline(always)]
    fn of<K, V, Df>(sweep: &PairSweep<'_, D, K, V, Df>, i: usize) -> Self {
        Self {
            x: sweep.x[i],
            v: sweep.v[i],
            rho: sweep.rho[i],
            mass: sweep.mass[i],
            volume: sweep.volume[i],
            p_over_rho2: sweep.p_over_rho2[i],
            pressure: sweep.pressure[i],
            inv_rho: sweep.inv_rho[i],
            fluid: sweep.kind[i] == ParticleKind::Fluid,
        }
    }
}

/// The sums of row i's pairs that go to i, added once the row is complete.
struct RowSums<const D: usize> {
    /// The acceleration.
    a: Vector<D>,
    /// The density rate.
    d: Real,
    /// The density diffusion rate (kept apart).
    diffusion: Real,
    /// Whether a boundary particle was met.
    walled: bool,
    /// The largest convective rate.
    c: Real,
}

impl<const D: usize> Default for RowSums<D> {
    fn default() -> Self {
        Self {
            a: Vector::zeros(),
            d: 0.0,
            diffusion: 0.0,
            walled: false,
            c: 0.0,
        }
    }
}

impl<const D: usize> RowSums<D> {
    /// Adds the sums to particle `i` of `window`, with the diffusion and wall mark
    /// kept apart if `apart`, and raises its largest value.
    #[inline(always)]
    fn add_to(self, i: usize, apart: bool, window: &mut RateWindow<'_, D>) {
        window.add(i, self.a, self.d);
        if apart {
            window.add_diffusion(i, self.diffusion);
            if self.walled {
                window.mark_walled(i);
            }
        }
        window.raise(self.c);
    }
}

/// Whether this processor has AVX2 (the lane loop's second build); detected once and
/// cached by the standard library.
#[inline]
fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Whether this processor has the AVX-512 features the lane loop's first build needs.
#[inline]
fn has_avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && std::arch::is_x86_feature_detected!("avx512dq");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave_core::Vector2;
    use sphwave_fluid::{EquationOfState, Fourtakas2019, MonaghanArtificial, Tait};
    use sphwave_kernels::WendlandC2;

    /// The rates of a jittered, moving block of fluid over a row of wall particles,
    /// summed by one build of the pair loop over every slab in turn, with the diffusion
    /// kept apart next to walls or not, and with the diffusion's hydrostatic term taken
    /// by its series for every pair (gravity 9.81) or, with `steep`, by `powf` for
    /// most (a gravity a thousand times stronger, so the lane loop's fallback runs).
    fn rates(
        how: PairLoop,
        apart: bool,
        steep: bool,
        formulation: Formulation,
    ) -> (Vec<Vector2>, Vec<Real>, Real) {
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
            formulation,
            riemann: Zhang2017Riemann::new(1000.0, 30.0)
                .unwrap()
                .hydrostatic_removed(-9.81)
                .unwrap(),
            wall_viscosity: 0.5,
            diffusion_apart: apart,
            grid: &grid,
            list: &list,
            kernel: WendlandC2::<2>::new(h).unwrap(),
            viscosity: MonaghanArtificial::new(0.02, 30.0, h).unwrap(),
            diffusion: Fourtakas2019::new(0.1, h, if steep { 9810.0 } else { 9.81 }, &eos).unwrap(),
            h,
            eta2: 0.01 * h * h,
        };
        let (mut acc, mut drho) = (vec![Vector2::zeros(); n], vec![0.0; n]);
        let (mut diffusion, mut walled) = (vec![0.0; n], vec![false; n]);
        let mut window = if apart {
            RateWindow::with_diffusion(&mut acc, &mut drho, &mut diffusion, &mut walled)
        } else {
            RateWindow::new(&mut acc, &mut drho)
        };
        for s in 0..grid.slab_count() {
            pairs.sweep_slab(how, s, &mut window);
        }
        let largest = window.largest();
        (acc, drho, largest)
    }

    fn bits(r: &(Vec<Vector2>, Vec<Real>, Real)) -> Vec<u64> {
        let mut out: Vec<u64> =
            r.0.iter()
                .flat_map(|a| [a.x, a.y])
                .map(Real::to_bits)
                .collect();
        out.extend(r.1.iter().map(|d| d.to_bits()));
        out.push(r.2.to_bits());
        out
    }

    /// The lane loops this processor can run.
    fn builds() -> Vec<PairLoop> {
        let mut builds = vec![PairLoop::LanesBaseline];
        if has_avx2() {
            builds.push(PairLoop::LanesAvx2);
        }
        if has_avx512() {
            builds.push(PairLoop::LanesAvx512);
        }
        builds
    }

    #[test]
    fn every_build_of_the_lane_loop_gives_the_one_pair_loops_bits() {
        let formulations = [
            Formulation::paper(),
            Formulation::dualsphysics(),
            Formulation::riemann(),
            Formulation::zhang2017(),
        ];
        for formulation in formulations {
            for apart in [false, true] {
                for steep in [false, true] {
                    let reference = rates(PairLoop::OnePair, apart, steep, formulation);
                    assert!(reference.0.iter().any(|a| a.norm() > 1.0));
                    assert!(reference.2 > 0.0);
                    for how in builds() {
                        assert_eq!(
                            bits(&reference),
                            bits(&rates(how, apart, steep, formulation)),
                            "{how:?}, {formulation}, diffusion apart: {apart}, steep: {steep}"
                        );
                    }
                }
            }
        }
        if builds().len() < 3 {
            eprintln!(
                "this processor lacks AVX2 or AVX-512: only {:?} ran",
                builds()
            );
        }
    }

    #[test]
    fn the_steep_case_takes_the_fallback_and_changes_the_rates() {
        // A test of the test: with gravity 1000 times stronger the hydrostatic term is
        // out of the series' range for most pairs, and the rates differ.
        let (mild, steep) = (
            rates(PairLoop::OnePair, false, false, Formulation::paper()),
            rates(PairLoop::OnePair, false, true, Formulation::paper()),
        );
        assert_ne!(bits(&mild), bits(&steep));
    }
}
