//! The physical and numerical parameters of a run.

use sphwave_core::{Error, Real, Result, require_non_negative, require_positive};
use sphwave_fluid::{Formulation, Lind2012Shifting};

/// How the smoothing length h follows from the particle spacing dp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SmoothingLength {
    /// DualSPHysics's `coefh`: h = coefh sqrt(D) dp (sqrt(2 dp^2) in 2D, sqrt(3 dp^2) in 3D).
    Coefh(Real),
    /// h = hdp dp (the paper's "smoothing length 2": hdp = 2).
    Hdp(Real),
    /// h given in metres.
    Given(Real),
}

/// How the reference sound speed c0 is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SoundSpeed {
    /// DualSPHysics's `coefsound`: c0 = coefsound sqrt(g depth), where `depth` is the
    /// still-water depth; `None` takes it from the fluid particles (highest minus lowest
    /// fluid particle, plus dp).
    Coefsound {
        /// The coefficient (10 to 20 keeps the Mach number below 0.1 in most waves).
        coefsound: Real,
        /// The still-water depth (m), or `None` for the fluid's own.
        depth: Option<Real>,
    },
    /// c0 given in m/s.
    Given(Real),
}

/// The parameters of a run. [`Parameters::new`] gives DualSPHysics's usual values; the
/// paper's cases override what they need.
#[derive(Clone, Copy, PartialEq)]
pub struct Parameters {
    /// The initial particle spacing dp (m).
    pub dp: Real,
    /// The reference density rho0 (kg/m^3).
    pub rho0: Real,
    /// The magnitude of gravity g (m/s^2), acting along -z (the last axis).
    pub gravity: Real,
    /// The smoothing length rule.
    pub smoothing: SmoothingLength,
    /// The sound speed rule.
    pub sound_speed: SoundSpeed,
    /// The Courant number of the variable time step (0.2).
    pub cfl: Real,
    /// Monaghan's artificial viscosity coefficient alpha (0.01 in the paper).
    pub alpha: Real,
    /// The kinematic viscosity of the laminar model (m^2/s; 1e-6 for water).
    pub nu: Real,
    /// The delta-SPH coefficient delta (0.1).
    pub delta: Real,
    /// The factor on the viscous term between a fluid particle and a boundary particle
    /// (DualSPHysics's ViscoBoundFactor): 1 (the default) as between fluid particles,
    /// 0 for walls without viscous friction.
    pub wall_viscosity: Real,
    /// Fluid particles whose density leaves this range are excluded (kg/m^3).
    pub density_limits: (Real, Real),
    /// The neighbour-grid skin as a fraction of the support radius 2h: the grid is
    /// rebuilt only when a particle has moved half the skin.
    pub skin_fraction: Real,
    /// The discrete forms of the momentum and continuity equations and where the
    /// density diffusion acts ([`Formulation::default`]: the paper's eq. 3-4, the
    /// diffusion on every fluid pair; [`Formulation::dualsphysics`] reproduces
    /// DualSPHysics).
    pub formulation: Formulation,
    /// Particle shifting after every step ([`Lind2012Shifting`]; `None`, the default:
    /// none).
    pub shifting: Option<Lind2012Shifting>,
}

impl std::fmt::Debug for Parameters {
    /// As derived, with `wall_viscosity` only where it is not 1: a run's fingerprint
    /// (its case's description) stays what it was before the factor existed.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut d = f.debug_struct("Parameters");
        d.field("dp", &self.dp)
            .field("rho0", &self.rho0)
            .field("gravity", &self.gravity)
            .field("smoothing", &self.smoothing)
            .field("sound_speed", &self.sound_speed)
            .field("cfl", &self.cfl)
            .field("alpha", &self.alpha)
            .field("nu", &self.nu)
            .field("delta", &self.delta);
        if self.wall_viscosity != 1.0 {
            d.field("wall_viscosity", &self.wall_viscosity);
        }
        d.field("density_limits", &self.density_limits)
            .field("skin_fraction", &self.skin_fraction)
            .field("formulation", &self.formulation)
            .field("shifting", &self.shifting)
            .finish()
    }
}

impl Parameters {
    /// Parameters for spacing `dp`: rho0 = 1000, g = 9.81, coefh = 1, coefsound = 20 on
    /// the fluid's own depth, CFL 0.2, alpha = 0.01, nu = 1e-6, delta = 0.1, density
    /// limits 700 and 1300, skin 10 % of 2h, sphwave's default [`Formulation`].
    pub fn new(dp: Real) -> Self {
        Self {
            dp,
            rho0: 1000.0,
            gravity: 9.81,
            smoothing: SmoothingLength::Coefh(1.0),
            sound_speed: SoundSpeed::Coefsound {
                coefsound: 20.0,
                depth: None,
            },
            cfl: 0.2,
            alpha: 0.01,
            nu: 1e-6,
            delta: 0.1,
            wall_viscosity: 1.0,
            density_limits: (700.0, 1300.0),
            skin_fraction: 0.1,
            formulation: Formulation::default(),
            shifting: None,
        }
    }

    /// The smoothing length for dimension `D`.
    pub fn smoothing_length<const D: usize>(&self) -> Result<Real> {
        let h = match self.smoothing {
            SmoothingLength::Coefh(c) => c * (D as Real).sqrt() * self.dp,
            SmoothingLength::Hdp(x) => x * self.dp,
            SmoothingLength::Given(h) => h,
        };
        require_positive("h", h)
    }

    /// The reference sound speed, given the fluid's own still-water depth.
    pub fn reference_sound_speed(&self, fluid_depth: Real) -> Result<Real> {
        let c0 = match self.sound_speed {
            SoundSpeed::Coefsound { coefsound, depth } => {
                let d = require_positive("depth", depth.unwrap_or(fluid_depth))?;
                require_positive("coefsound", coefsound)? * (self.gravity * d).sqrt()
            }
            SoundSpeed::Given(c0) => c0,
        };
        require_positive("c0", c0)
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        require_positive("dp", self.dp)?;
        require_positive("rho0", self.rho0)?;
        require_non_negative("gravity", self.gravity)?;
        if !(self.cfl.is_finite() && self.cfl > 0.0 && self.cfl <= 1.0) {
            return Err(Error::InvalidParameter {
                name: "cfl",
                value: self.cfl,
                reason: "the Courant number must be in (0, 1]",
            });
        }
        require_non_negative("alpha", self.alpha)?;
        require_non_negative("nu", self.nu)?;
        require_non_negative("delta", self.delta)?;
        require_non_negative("wall_viscosity", self.wall_viscosity)?;
        require_non_negative("skin_fraction", self.skin_fraction)?;
        if let Some(s) = &self.shifting {
            s.validate()?;
        }
        let (lo, hi) = self.density_limits;
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < self.rho0 && hi > self.rho0) {
            return Err(Error::InvalidParameter {
                name: "density_limits",
                value: if lo >= self.rho0 { lo } else { hi },
                reason: "the density limits must bracket rho0 (0 < low < rho0 < high)",
            });
        }
        Ok(())
    }
}

/// The values that the models are built from, derived once from [`Parameters`] and the
/// particles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derived {
    /// The parameters they came from.
    pub parameters: Parameters,
    /// The smoothing length h (m).
    pub h: Real,
    /// The reference sound speed c0 (m/s).
    pub c0: Real,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wall_factor_shows_in_the_description_only_where_it_acts() {
        let mut p = Parameters::new(0.01);
        let plain = format!("{p:?}");
        assert!(plain.starts_with("Parameters { dp: 0.01, rho0: 1000.0,"));
        assert!(!plain.contains("wall_viscosity"));
        p.wall_viscosity = 0.0;
        assert!(format!("{p:?}").contains("delta: 0.1, wall_viscosity: 0.0, density_limits"));
        assert!(p.validate().is_ok());
        p.wall_viscosity = -1.0;
        assert!(p.validate().is_err());
    }
}
