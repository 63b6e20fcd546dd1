//! The discrete forms of the conservation laws, where the density diffusion acts and how
//! still water starts: the choices in which SPH codes that share a nominal model differ.
//!
//! sphwave's default ([`Formulation::default`]) writes the paper's eq. 3 and 4 as printed
//! and keeps the density diffusion on between every two fluid particles, walls or not;
//! [`Formulation::dualsphysics`]
//! is what DualSPHysics 5.4 does with dynamic boundary particles, so that a DualSPHysics
//! run can be reproduced and compared. docs/validation.md ("Formulation") gives the
//! measurements the default was chosen from.

use std::fmt;
use std::str::FromStr;

/// The pressure term of the momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PressureForm {
    /// -sum_j m_j (P_i / rho_i^2 + P_j / rho_j^2) grad_i W_ij: Lin et al. (2022), eq. 4
    /// (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, eq. 3.4).
    #[default]
    OverDensitySquared,
    /// -sum_j m_j (P_i + P_j) / (rho_i rho_j) grad_i W_ij: the form of DualSPHysics
    /// (Domínguez et al. 2022, "DualSPHysics: from fluid dynamics to multiphysics
    /// problems", Comp. Part. Mech. 9:867-895, its momentum equation; and its 5.4 source).
    OverDensityProduct,
    /// -sum_j m_j 2 P*_ij / (rho_i rho_j) grad_i W_ij, with P*_ij the pressure of the
    /// pair's Riemann problem and its low-dissipation limiter
    /// ([`crate::Zhang2017Riemann`]; Zhang, Hu & Adams 2017): DualSPHysics's form plus
    /// a pressure jump in compression, which does the artificial viscosity's work.
    Riemann,
}

/// The continuity equation's pair sum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ContinuityForm {
    /// drho_i/dt = sum_j m_j v_ij . grad_i W_ij: Lin et al. (2022), eq. 3.
    #[default]
    Mass,
    /// drho_i/dt = rho_i sum_j (m_j / rho_j) v_ij . grad_i W_ij: DualSPHysics
    /// (Domínguez et al. 2022, its continuity equation; and its 5.4 source).
    Volume,
    /// drho_i/dt = 2 rho_i sum_j V_j (v_i - v*_ij) . grad_i W_ij, with v*_ij the
    /// velocity of the pair's Riemann problem ([`crate::Zhang2017Riemann`]): the volume
    /// form plus a velocity jump (P_i - P_j) / (rho0 c0), which does the density
    /// diffusion's work, as Zhang, Hu & Adams (2017) publish it.
    Riemann,
    /// [`Self::Riemann`] with the velocity jump of the pressure less its hydrostatic
    /// part (`Zhang2017Riemann::hydrostatic_removed`), so that still water stays still
    /// under a free surface (the correction of Fourtakas et al. 2019, made to the
    /// Riemann solver's jump).
    RiemannHydrostaticRemoved,
}

impl ContinuityForm {
    /// Whether the form takes the velocity of the pair's Riemann problem.
    pub fn is_riemann(&self) -> bool {
        matches!(self, Self::Riemann | Self::RiemannHydrostaticRemoved)
    }
}

/// Which fluid particles the density diffusion term acts on.
///
/// With dynamic boundary particles the diffusion sums over fluid neighbours only, so at
/// a fluid particle within reach of a wall its kernel is cut by the wall. The term is a
/// Laplacian only over a full kernel: cut, its first-order part no longer cancels, and
/// it adds (delta h c0) grad(rho) . n times a moment of the cut kernel, a spurious
/// source that is largest where the density gradient meets the wall: at a moving
/// piston, whose pressure pulse it bleeds away (Antuono et al. 2010, Comput. Phys.
/// Commun. 181, sec. 3, on the same defect at a free surface).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum DiffusionScope {
    /// Off for every fluid particle with a boundary particle within its support; on
    /// between the other fluid particles. DualSPHysics 5.4's Molteni and Fourtakas
    /// variants with DBC do this.
    ///
    /// It concerns DBC walls only, whose density is not the fluid's: with modified
    /// dynamic boundary particles (`sphwave::boundary_models::English2022Mdbc`), whose density is the
    /// fluid's own extrapolated, the diffusion acts on every fluid pair. Switched off
    /// next to mDBC walls it lets an acoustic mode under a fixed box grow without bound
    /// (measured 2026-12-16: the still box's C_z oscillating by 100 % of its buoyancy
    /// within 3 s). Next to DBC walls it does the same at fine resolution: the paper's
    /// box in still water at d0/dp = 40 (coefsound 20) grows a 45.7 Hz oscillation of
    /// C_z from 6 s on, e-folding in 1.5 s (docs/solitary-box.md, "Convergence"), which
    /// [`FluidPairs`](Self::FluidPairs) does not; sphwave's default until 2026-12-22.
    ///
    /// Pair it with the Fourtakas et al. (2019) term. With Molteni & Colagrossi's, the
    /// cut kernel at the free surface (which at hydrostatic rest raises the top layer's
    /// density) is no longer balanced by the cut kernel at the bed, and the still water
    /// level creeps up (by 2 % of a wave's height in a second in the study of
    /// docs/validation.md).
    AwayFromWalls,
    /// Between every two fluid particles, walls or not (the paper's, and DualSPHysics's
    /// "Fourtakas full"): sphwave's default since 2026-12-22. Next to a DBC wall the cut
    /// kernel then adds the spurious source described above (about 0.7 points of a
    /// wave's crest over 2 m of flume with the Fourtakas term, docs/validation.md,
    /// "Formulation"), but the density noise of the fluid next to the wall stays damped:
    /// the box in still water at d0/dp = 40 keeps C_z within 1 % of its buoyancy over
    /// 8 s, its oscillation decaying from +-1 % at 1 s to +-0.2 %, where
    /// [`AwayFromWalls`](Self::AwayFromWalls) grows one from +-0.4 % at 5 s to +-1.4 % at
    /// 8 s and +-6 % at 10 s (docs/solitary-box.md, "Convergence").
    #[default]
    FluidPairs,
}

impl DiffusionScope {
    /// The name [`FromStr`] reads: `"away-from-walls"` or `"fluid-pairs"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::AwayFromWalls => "away-from-walls",
            Self::FluidPairs => "fluid-pairs",
        }
    }
}

/// An unknown diffusion scope name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown diffusion scope `{0}` (expected \"away-from-walls\" or \"fluid-pairs\")")]
pub struct UnknownDiffusionScope(pub String);

impl FromStr for DiffusionScope {
    type Err = UnknownDiffusionScope;

    /// `"fluid-pairs"` (the default) or `"away-from-walls"`.
    ///
    /// ```
    /// use sphwave_fluid::DiffusionScope;
    /// for scope in [DiffusionScope::AwayFromWalls, DiffusionScope::FluidPairs] {
    ///     assert_eq!(scope.name().parse::<DiffusionScope>(), Ok(scope));
    /// }
    /// assert!("walls".parse::<DiffusionScope>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "away-from-walls" => Ok(Self::AwayFromWalls),
            "fluid-pairs" => Ok(Self::FluidPairs),
            other => Err(UnknownDiffusionScope(other.to_string())),
        }
    }
}

/// How a fluid at rest is put on the lattice at the start: its densities, pressures and
/// particle masses (`sphwave_boundaries::Lattice::fluid_block` and
/// `Lattice::set_hydrostatic`).
///
/// SPH sums over a lattice of spacing dp weigh the neighbours by their volumes m_j /
/// rho_j, while the lattice holds one particle per dp^D. Where the two agree
/// (m_j = rho_j dp^D), both pressure forms are exact for a linear pressure away from
/// walls and the free surface: sum_j m_j (P_i / rho_i^2 + P_j / rho_j^2) grad W_ij tends
/// to (P / rho^2) grad rho + grad(P / rho) = grad P / rho, and
/// sum_j m_j (P_i + P_j) / (rho_i rho_j) grad W_ij to grad P / rho. Where they do not
/// (mass rho0 dp^D and a hydrostatic density rho0 (1 + delta)), the pressure gradient
/// reads low by about 4 delta with the first form: delta = g (d - z) / c0^2 is 1 % at the
/// bed with c0 = 10 sqrt(g d), so the column starts 1 % to 4 % of g out of balance, and
/// falls and rings (the acoustic mode under the paper's box, docs/validation.md,
/// "A start in balance").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum HydrostaticStart {
    /// Densities in exact balance with gravity for the equation of state
    /// (`EquationOfState::balanced_hydrostatic_density`, dP/dz = -rho g) and masses
    /// rho_i dp^D, so that the lattice's mass per volume is the density it carries.
    #[default]
    Balanced,
    /// Densities whose pressure is rho0 g (d - z) and masses rho0 dp^D: DualSPHysics's
    /// GenCase (Crespo et al. 2015, Comput. Phys. Commun. 187, sec. 3), and sphwave's
    /// start until 2026-12-16.
    ReferenceMass,
}

impl HydrostaticStart {
    /// The name [`FromStr`] reads: `"balanced"` or `"reference-mass"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Balanced => "balanced",
            Self::ReferenceMass => "reference-mass",
        }
    }
}

/// An unknown start name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown start `{0}` (expected \"balanced\" or \"reference-mass\")")]
pub struct UnknownStart(pub String);

impl FromStr for HydrostaticStart {
    type Err = UnknownStart;

    /// `"balanced"` (the default) or `"reference-mass"` (DualSPHysics's GenCase).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "balanced" => Ok(Self::Balanced),
            "reference-mass" => Ok(Self::ReferenceMass),
            other => Err(UnknownStart(other.to_string())),
        }
    }
}

/// The four choices together.
///
/// ```
/// use sphwave_fluid::{DiffusionScope, Formulation, PressureForm};
/// let ours = Formulation::default();
/// assert_eq!(ours.pressure, PressureForm::OverDensitySquared);
/// assert_eq!(ours.diffusion_scope, DiffusionScope::FluidPairs);
/// let theirs: Formulation = "dualsphysics".parse().unwrap();
/// assert_eq!(theirs, Formulation::dualsphysics());
/// assert_eq!(theirs.pressure, PressureForm::OverDensityProduct);
/// assert_eq!(theirs.diffusion_scope, DiffusionScope::AwayFromWalls);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Formulation {
    /// The momentum equation's pressure term.
    pub pressure: PressureForm,
    /// The continuity equation's sum.
    pub continuity: ContinuityForm,
    /// Where the density diffusion acts.
    pub diffusion_scope: DiffusionScope,
    /// How still water is put on the lattice at the start.
    pub start: HydrostaticStart,
}

impl Formulation {
    /// DualSPHysics 5.4 with dynamic boundary particles: (P_i + P_j) / (rho_i rho_j),
    /// rho_i sum_j V_j v_ij . grad W_ij, no diffusion next to walls, and GenCase's start
    /// (masses rho0 dp^D).
    pub const fn dualsphysics() -> Self {
        Self {
            pressure: PressureForm::OverDensityProduct,
            continuity: ContinuityForm::Volume,
            diffusion_scope: DiffusionScope::AwayFromWalls,
            start: HydrostaticStart::ReferenceMass,
        }
    }

    /// The paper's eq. 3-5 as printed, the diffusion between every two fluid particles
    /// and DualSPHysics's start, on which the paper's runs were made (sphwave's
    /// formulation before the measurements in docs/validation.md).
    pub const fn paper() -> Self {
        Self {
            pressure: PressureForm::OverDensitySquared,
            continuity: ContinuityForm::Mass,
            diffusion_scope: DiffusionScope::FluidPairs,
            start: HydrostaticStart::ReferenceMass,
        }
    }

    /// The low-dissipation Riemann formulation (Zhang, Hu & Adams 2017,
    /// [`crate::Zhang2017Riemann`]) for both equations, with the hydrostatic part of the
    /// pressure removed from the velocity jump, on sphwave's balanced start. Its jumps do
    /// the work of the artificial viscosity and of the density diffusion: pair it with
    /// no density diffusion and a laminar (or no) viscosity, as docs/validation.md
    /// ("What dissipates the wave") measures it.
    pub const fn riemann() -> Self {
        Self {
            pressure: PressureForm::Riemann,
            continuity: ContinuityForm::RiemannHydrostaticRemoved,
            diffusion_scope: DiffusionScope::FluidPairs,
            start: HydrostaticStart::Balanced,
        }
    }

    /// [`Self::riemann`] with the velocity jump of the whole pressure, as Zhang, Hu &
    /// Adams (2017) publish it.
    pub const fn zhang2017() -> Self {
        Self {
            continuity: ContinuityForm::Riemann,
            ..Self::riemann()
        }
    }

    /// Whether either equation takes the pair's Riemann problem.
    pub fn uses_riemann(&self) -> bool {
        self.pressure == PressureForm::Riemann || self.continuity.is_riemann()
    }

    /// The preset's name, as [`FromStr`] reads it, if this is one of the presets.
    pub fn preset_name(&self) -> Option<&'static str> {
        [
            ("sphwave", Self::default()),
            ("dualsphysics", Self::dualsphysics()),
            ("paper", Self::paper()),
            ("riemann", Self::riemann()),
            ("zhang2017", Self::zhang2017()),
        ]
        .into_iter()
        .find(|(_, f)| f == self)
        .map(|(name, _)| name)
    }
}

impl fmt::Display for Formulation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let pressure = match self.pressure {
            PressureForm::OverDensitySquared => "P/rho^2",
            PressureForm::OverDensityProduct => "(Pi+Pj)/(rhoi rhoj)",
            PressureForm::Riemann => "2 P*/(rhoi rhoj)",
        };
        let continuity = match self.continuity {
            ContinuityForm::Mass => "sum m_j",
            ContinuityForm::Volume => "rho_i sum V_j",
            ContinuityForm::Riemann => "2 rho_i sum V_j (v_i - v*)",
            ContinuityForm::RiemannHydrostaticRemoved => {
                "2 rho_i sum V_j (v_i - v*), hydrostatic jump removed"
            }
        };
        let scope = match self.diffusion_scope {
            DiffusionScope::AwayFromWalls => "diffusion off next to walls",
            DiffusionScope::FluidPairs => "diffusion on every fluid pair",
        };
        let start = match self.start {
            HydrostaticStart::Balanced => "balanced start",
            HydrostaticStart::ReferenceMass => "masses rho0 dp^D",
        };
        match self.preset_name() {
            Some(name) => write!(f, "{name} ({pressure}, {continuity}, {scope}, {start})"),
            None => write!(f, "{pressure}, {continuity}, {scope}, {start}"),
        }
    }
}

/// An unknown preset name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown formulation `{0}` (expected \"sphwave\", \"dualsphysics\", \"paper\", \"riemann\" or \"zhang2017\")"
)]
pub struct UnknownFormulation(pub String);

impl FromStr for Formulation {
    type Err = UnknownFormulation;

    /// `"sphwave"` (the default), `"dualsphysics"`, `"paper"`, `"riemann"` or
    /// `"zhang2017"`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "sphwave" => Ok(Self::default()),
            "dualsphysics" => Ok(Self::dualsphysics()),
            "paper" => Ok(Self::paper()),
            "riemann" => Ok(Self::riemann()),
            "zhang2017" => Ok(Self::zhang2017()),
            other => Err(UnknownFormulation(other.to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_reads_back_from_its_name() {
        for f in [
            Formulation::default(),
            Formulation::dualsphysics(),
            Formulation::paper(),
            Formulation::riemann(),
            Formulation::zhang2017(),
        ] {
            let name = f.preset_name().unwrap();
            assert_eq!(name.parse::<Formulation>().unwrap(), f);
            assert!(f.to_string().starts_with(name));
        }
        assert!("dsph".parse::<Formulation>().is_err());
        for start in [HydrostaticStart::Balanced, HydrostaticStart::ReferenceMass] {
            assert_eq!(start.name().parse::<HydrostaticStart>().unwrap(), start);
        }
        assert!("gencase".parse::<HydrostaticStart>().is_err());
    }
}
