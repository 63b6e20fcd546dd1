//! `[physics]`: the particle spacing, the kernel and the smoothing length, the sound
//! speed, the viscosity, the density diffusion, the formulation, the boundary model,
//! shifting, the integrator and the fluid's constants; checked, and made the run's
//! [`Parameters`].

use super::checker::Checker;
use super::{Scenario, defaults};
use crate::cases::{
    BoundaryChoice, BoundaryVelocityChoice, DiffusionChoice, IntegratorChoice, KernelChoice,
    ViscosityChoice,
};
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::core::Real;
use sphwave::{parameters::Parameters, parameters::SmoothingLength, parameters::SoundSpeed};

/// The coefh of a scenario that gives neither `coefh` nor `h`: 1.2 (h = 1.70 dp), which
/// keeps a solitary wave's crest at d/dp = 20 where h = 1.41 dp loses a tenth of it in
/// ten depths (docs/validation.md, "Formulation and smoothing length").
pub const DEFAULT_COEFH: Real = 1.2;

/// A preset of `sphwave::fluid::Formulation`, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FormulationChoice {
    /// `Formulation::default()`: the paper's eq. 3-4, the diffusion on every fluid pair,
    /// the balanced start.
    #[default]
    Sphwave,
    /// `Formulation::dualsphysics()`.
    Dualsphysics,
    /// `Formulation::paper()`: the paper's eq. 3-5 as printed, diffusion on every fluid
    /// pair, DualSPHysics's start (masses rho0 dp^D).
    Paper,
    /// `Formulation::riemann()`: the low-dissipation Riemann solver of Zhang, Hu &
    /// Adams (2017) in both equations, the hydrostatic part of the pressure removed
    /// from its velocity jump.
    Riemann,
    /// `Formulation::zhang2017()`: the same with the jump of the whole pressure, as
    /// published.
    Zhang2017,
}

impl FormulationChoice {
    /// The formulation.
    pub fn formulation(self) -> sphwave::fluid::Formulation {
        use sphwave::fluid::Formulation;
        match self {
            Self::Sphwave => Formulation::default(),
            Self::Dualsphysics => Formulation::dualsphysics(),
            Self::Paper => Formulation::paper(),
            Self::Riemann => Formulation::riemann(),
            Self::Zhang2017 => Formulation::zhang2017(),
        }
    }
}

/// `[physics] start`: how still water is put on the lattice (`sphwave::fluid::HydrostaticStart`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartChoice {
    /// In the discrete balance of the kernel on the lattice, masses rho dp^D.
    Balanced,
    /// DualSPHysics's GenCase: pressure rho0 g (d - z), masses rho0 dp^D.
    ReferenceMass,
}

impl StartChoice {
    /// The start.
    pub fn start(self) -> sphwave::fluid::HydrostaticStart {
        use sphwave::fluid::HydrostaticStart;
        match self {
            Self::Balanced => HydrostaticStart::Balanced,
            Self::ReferenceMass => HydrostaticStart::ReferenceMass,
        }
    }
}

/// `[physics] diffusion_scope`: where the density diffusion acts
/// (`sphwave::fluid::DiffusionScope`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DiffusionScopeChoice {
    /// Between every two fluid particles, walls or not.
    FluidPairs,
    /// Off for a fluid particle with a DBC wall particle in reach (DualSPHysics 5.4's).
    AwayFromWalls,
}

impl DiffusionScopeChoice {
    /// The scope.
    pub fn scope(self) -> sphwave::fluid::DiffusionScope {
        use sphwave::fluid::DiffusionScope;
        match self {
            Self::FluidPairs => DiffusionScope::FluidPairs,
            Self::AwayFromWalls => DiffusionScope::AwayFromWalls,
        }
    }
}

/// `[physics]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicsSection {
    /// The particle spacing dp (m).
    pub dp: Real,
    /// `"wendland-c2"` (default) or `"cubic-spline"`.
    #[serde(default)]
    pub kernel: KernelChoice,
    /// DualSPHysics's coefh, h = coefh sqrt(2) dp (default 1.2, h = 1.70 dp, from the
    /// study in docs/validation.md; DualSPHysics's own default is 1; ignored if `h` is
    /// given).
    pub coefh: Option<Real>,
    /// The smoothing length h (m), if given directly.
    pub h: Option<Real>,
    /// DualSPHysics's coefsound, c0 = coefsound sqrt(g d) (default 20; ignored if `c0`
    /// is given).
    pub coefsound: Option<Real>,
    /// The depth d of the coefsound rule (m; default: the fluid's own depth).
    pub sound_depth: Option<Real>,
    /// The reference sound speed c0 (m/s), if given directly.
    pub c0: Option<Real>,
    /// `"artificial"` (default) or `"laminar"`.
    #[serde(default)]
    pub viscosity: ViscosityChoice,
    /// The artificial viscosity's alpha (default 0.01).
    #[serde(default = "defaults::alpha")]
    pub alpha: Real,
    /// The laminar kinematic viscosity nu (m^2/s; default 1e-6).
    #[serde(default = "defaults::nu")]
    pub nu: Real,
    /// The factor on the viscous term between the fluid and the walls and bodies
    /// (DualSPHysics's ViscoBoundFactor; default 1, as between fluid particles; 0:
    /// walls without viscous friction).
    pub wall_viscosity: Option<Real>,
    /// `"fourtakas"` (default), `"molteni-colagrossi"` (the paper's) or `"none"`.
    #[serde(default)]
    pub diffusion: DiffusionChoice,
    /// The density diffusion's delta (default 0.1).
    #[serde(default = "defaults::delta")]
    pub delta: Real,
    /// The discrete forms of the equations and where the diffusion acts: `"sphwave"`
    /// (default), `"dualsphysics"` (to reproduce a DualSPHysics run), `"paper"`,
    /// `"riemann"` or `"zhang2017"` (the low-dissipation Riemann solver of Zhang, Hu &
    /// Adams 2017, with or without the hydrostatic part of its velocity jump;
    /// `sphwave::fluid::Formulation`).
    #[serde(default)]
    pub formulation: FormulationChoice,
    /// How still water starts: `"balanced"` (in the discrete balance of the kernel on
    /// the lattice, masses rho dp^D) or `"reference-mass"` (DualSPHysics's GenCase,
    /// masses rho0 dp^D); default: the formulation's (balanced for `"sphwave"`).
    pub start: Option<StartChoice>,
    /// Where the density diffusion acts: `"fluid-pairs"` (between every two fluid
    /// particles) or `"away-from-walls"` (off for a fluid particle with a DBC wall
    /// particle in reach, DualSPHysics 5.4's); default: the formulation's.
    pub diffusion_scope: Option<DiffusionScopeChoice>,
    /// The boundary model: `"dbc"` (default; dynamic boundary particles) or `"mdbc"`
    /// (modified dynamic boundary particles, English et al. 2022: densities from ghost
    /// nodes mirrored into the fluid across the tank's faces, the bodies' faces and the
    /// paddle's face).
    #[serde(default)]
    pub boundary: BoundaryChoice,
    /// The velocity mDBC particles show the fluid: `"wall"` (default, the wall's own),
    /// `"no-slip"` or `"free-slip"`.
    #[serde(default)]
    pub boundary_velocity: BoundaryVelocityChoice,
    /// Particle shifting: `"none"` (default) or `"lind2012"` (Lind et al. 2012, with
    /// the free-surface treatment; `sphwave::fluid::Lind2012Shifting`).
    #[serde(default)]
    pub shifting: ShiftingChoice,
    /// The shifting coefficient A of D = A h |v| dt (default 2).
    #[serde(default = "defaults::shifting_coefficient")]
    pub shifting_coefficient: Real,
    /// The divergence of position below which a particle is at the free surface
    /// (default 1.5, for 2D).
    #[serde(default = "defaults::shifting_threshold")]
    pub shifting_threshold: Real,
    /// `"symplectic"` (default) or `"verlet"`.
    #[serde(default)]
    pub integrator: IntegratorChoice,
    /// The Courant number (default 0.2).
    #[serde(default = "defaults::cfl")]
    pub cfl: Real,
    /// The reference density rho0 (kg/m^3; default 1000).
    #[serde(default = "defaults::rho0")]
    pub rho0: Real,
    /// The gravity g (m/s^2, downwards; default 9.81).
    #[serde(default = "defaults::gravity")]
    pub gravity: Real,
}
/// A particle-shifting model, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShiftingChoice {
    /// No shifting.
    #[default]
    None,
    /// `sphwave::fluid::Lind2012Shifting`.
    Lind2012,
}
impl Scenario {
    /// The run's parameters.
    pub fn parameters(&self) -> Parameters {
        let ph = &self.physics;
        let mut p = Parameters::new(ph.dp);
        p.smoothing = match ph.h {
            Some(h) => SmoothingLength::Given(h),
            None => SmoothingLength::Coefh(ph.coefh.unwrap_or(DEFAULT_COEFH)),
        };
        p.sound_speed = match ph.c0 {
            Some(c0) => SoundSpeed::Given(c0),
            None => SoundSpeed::Coefsound {
                coefsound: ph.coefsound.unwrap_or(20.0),
                depth: ph.sound_depth,
            },
        };
        p.alpha = ph.alpha;
        p.nu = ph.nu;
        p.delta = ph.delta;
        p.wall_viscosity = ph.wall_viscosity.unwrap_or(1.0);
        p.formulation = ph.formulation.formulation();
        if let Some(start) = ph.start {
            p.formulation.start = start.start();
        }
        if let Some(scope) = ph.diffusion_scope {
            p.formulation.diffusion_scope = scope.scope();
        }
        p.shifting = match ph.shifting {
            ShiftingChoice::None => None,
            ShiftingChoice::Lind2012 => Some(sphwave::fluid::Lind2012Shifting {
                coefficient: ph.shifting_coefficient,
                free_surface_threshold: ph.shifting_threshold,
            }),
        };
        p.cfl = ph.cfl;
        p.rho0 = ph.rho0;
        p.gravity = ph.gravity;
        p
    }

    /// Checks `[physics]`: positive lengths, speeds and constants, coefficients of
    /// their ranges.
    pub(super) fn check_physics(&self, c: &Checker<'_>) -> Result<(), Error> {
        let ph = &self.physics;
        c.positive("physics.dp", ph.dp)?;
        for (f, v) in [("physics.coefh", ph.coefh), ("physics.h", ph.h)] {
            if let Some(v) = v {
                c.positive(f, v)?;
            }
        }
        for (f, v) in [
            ("physics.coefsound", ph.coefsound),
            ("physics.sound_depth", ph.sound_depth),
            ("physics.c0", ph.c0),
        ] {
            if let Some(v) = v {
                c.positive(f, v)?;
            }
        }
        c.non_negative("physics.alpha", ph.alpha)?;
        c.non_negative("physics.nu", ph.nu)?;
        c.non_negative("physics.delta", ph.delta)?;
        if let Some(v) = ph.wall_viscosity {
            c.non_negative("physics.wall_viscosity", v)?;
        }
        c.positive("physics.shifting_coefficient", ph.shifting_coefficient)?;
        if !(ph.shifting_threshold.is_finite() && (0.0..=3.0).contains(&ph.shifting_threshold)) {
            return Err(c.fail(
                "physics.shifting_threshold",
                ph.shifting_threshold,
                "the divergence-of-position threshold must be in [0, 3] (1.5 in 2D)",
            ));
        }
        c.positive("physics.rho0", ph.rho0)?;
        c.positive("physics.gravity", ph.gravity)?;
        if !(ph.cfl.is_finite() && ph.cfl > 0.0 && ph.cfl <= 1.0) {
            return Err(c.fail(
                "physics.cfl",
                ph.cfl,
                "the Courant number must be in (0, 1]",
            ));
        }
        Ok(())
    }
}
