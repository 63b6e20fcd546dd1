//! Equations of state: pressure as a function of density.

use sphwave_core::{Error, Real, Result, require_non_negative, require_positive};

/// A barotropic equation of state P(rho) of a weakly compressible fluid.
pub trait EquationOfState: Copy + Send + Sync + std::fmt::Debug {
    /// The reference density rho0, at which the pressure is zero (kg/m^3).
    fn reference_density(&self) -> Real;

    /// The reference sound speed c0 (m/s).
    fn reference_sound_speed(&self) -> Real;

    /// The pressure at density `rho` (Pa).
    fn pressure(&self, rho: Real) -> Real;

    /// The sound speed c(rho) = sqrt(dP/drho) (m/s).
    fn sound_speed(&self, rho: Real) -> Real;

    /// The density at which the pressure is `p`: the inverse of [`Self::pressure`].
    /// An error where no density gives that pressure (for instance a tension beyond -B
    /// for [`Tait`]).
    fn density(&self, p: Real) -> Result<Real>;

    /// The hydrostatic density at height `z` below a free surface at `level`, with
    /// gravity `g` (> 0): the density whose pressure is rho0 g (level - z).
    ///
    /// For [`Tait`] this is rho(z) = rho0 (1 + rho0 g (d - z) / B)^(1/gamma), the
    /// initial density of DualSPHysics's fluid blocks (Crespo et al. 2015, Comput. Phys.
    /// Commun. 187, sec. 3).
    fn hydrostatic_density(&self, g: Real, level: Real, z: Real) -> Result<Real> {
        self.density(self.reference_density() * g * (level - z))
    }

    /// The density at height `z` in a column of this fluid at rest under a free surface
    /// at `level` (gravity `g` >= 0), in exact balance: dP/dz = -rho g, so
    /// dP = c(rho)^2 drho gives drho/dz = -rho g / c(rho)^2 from rho0 at the surface.
    /// Its pressure exceeds [`Self::hydrostatic_density`]'s rho0 g (level - z) by the
    /// weight of the compression, about rho0 g^2 (level - z)^2 / (2 c0^2) (0.5 % at the
    /// bed with c0 = 10 sqrt(g d)). Points above `level` get rho0.
    ///
    /// This default integrates that equation with 64 fourth-order Runge-Kutta steps in
    /// the pressure, dP/d(level - z) = g rho(P) ([`Self::density`]); [`Tait`] and
    /// [`LinearEos`] give the closed forms.
    fn balanced_hydrostatic_density(&self, g: Real, level: Real, z: Real) -> Result<Real> {
        let depth = level - z;
        if depth <= 0.0 {
            return Ok(self.reference_density());
        }
        const STEPS: usize = 64;
        let step = depth / STEPS as Real;
        let rate = |p: Real| -> Result<Real> { Ok(g * self.density(p)?) };
        let mut p: Real = 0.0;
        for _ in 0..STEPS {
            let k1 = rate(p)?;
            let k2 = rate(p + 0.5 * step * k1)?;
            let k3 = rate(p + 0.5 * step * k2)?;
            let k4 = rate(p + step * k3)?;
            p += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        self.density(p)
    }
}

/// The closed form of [`EquationOfState::balanced_hydrostatic_density`] for a fluid
/// whose sound speed is c(rho) = c0 (rho / rho0)^((gamma - 1) / 2) (the Tait family;
/// gamma = 1 is the linear equation): integrating c0^2 (rho / rho0)^(gamma - 1) drho / rho
/// = -g dz from rho0 at the surface gives
/// rho = rho0 [1 + (gamma - 1) g (level - z) / c0^2]^(1 / (gamma - 1)) for gamma > 1 and
/// rho = rho0 exp(g (level - z) / c0^2) for gamma = 1.
fn balanced_power_law_density(rho0: Real, c0: Real, gamma: Real, g: Real, depth: Real) -> Real {
    if depth <= 0.0 {
        return rho0;
    }
    let x = g * depth / (c0 * c0);
    if gamma == 1.0 {
        rho0 * x.exp()
    } else {
        rho0 * (1.0 + (gamma - 1.0) * x).powf(1.0 / (gamma - 1.0))
    }
}

/// The Tait (Cole 1948; Batchelor 1967) equation of state used by the paper.
///
/// Lin et al. (2022), eq. 9 (after Monaghan 1994): P = B [(rho/rho0)^gamma - 1] with
/// B = c0^2 rho0 / gamma and gamma = 7, so that c^2 = dP/drho = c0^2 (rho/rho0)^(gamma-1).
///
/// The solver picks c0 at least ten times the largest flow speed, which keeps the
/// density within about 1 % of rho0 (Monaghan 1994).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tait {
    rho0: Real,
    c0: Real,
    gamma: Real,
    b: Real,
    /// gamma as an integer where it is one, so that the power is `powi`.
    gamma_int: Option<i32>,
}

impl Tait {
    /// The paper's Tait equation, gamma = 7, for reference density `rho0` and sound
    /// speed `c0`.
    pub fn new(rho0: Real, c0: Real) -> Result<Self> {
        Self::with_gamma(rho0, c0, 7.0)
    }

    /// A Tait equation with polytropic exponent `gamma` (>= 1).
    pub fn with_gamma(rho0: Real, c0: Real, gamma: Real) -> Result<Self> {
        let rho0 = require_positive("rho0", rho0)?;
        let c0 = require_positive("c0", c0)?;
        if !(gamma.is_finite() && gamma >= 1.0) {
            return Err(Error::InvalidParameter {
                name: "gamma",
                value: gamma,
                reason: "the Tait exponent must be finite and at least 1",
            });
        }
        let gamma_int = (gamma.fract() == 0.0 && gamma <= 64.0).then_some(gamma as i32);
        Ok(Self {
            rho0,
            c0,
            gamma,
            b: c0 * c0 * rho0 / gamma,
            gamma_int,
        })
    }

    /// The stiffness B = c0^2 rho0 / gamma (Pa).
    pub fn b(&self) -> Real {
        self.b
    }

    /// The exponent gamma.
    pub fn gamma(&self) -> Real {
        self.gamma
    }

    #[inline]
    fn ratio_pow(&self, ratio: Real, exponent_minus: i32) -> Real {
        match self.gamma_int {
            Some(g) => ratio.powi(g - exponent_minus),
            None => ratio.powf(self.gamma - exponent_minus as Real),
        }
    }
}

impl EquationOfState for Tait {
    #[inline]
    fn reference_density(&self) -> Real {
        self.rho0
    }

    #[inline]
    fn reference_sound_speed(&self) -> Real {
        self.c0
    }

    #[inline]
    fn pressure(&self, rho: Real) -> Real {
        self.b * (self.ratio_pow(rho / self.rho0, 0) - 1.0)
    }

    #[inline]
    fn sound_speed(&self, rho: Real) -> Real {
        self.c0 * self.ratio_pow(rho / self.rho0, 1).sqrt()
    }

    fn density(&self, p: Real) -> Result<Real> {
        let base = 1.0 + p / self.b;
        if !(base.is_finite() && base > 0.0) {
            return Err(Error::InvalidParameter {
                name: "pressure",
                value: p,
                reason: "no density gives this pressure: the Tait equation needs p > -B",
            });
        }
        Ok(self.rho0 * base.powf(1.0 / self.gamma))
    }

    fn balanced_hydrostatic_density(&self, g: Real, level: Real, z: Real) -> Result<Real> {
        require_non_negative("g", g)?;
        Ok(balanced_power_law_density(
            self.rho0,
            self.c0,
            self.gamma,
            g,
            level - z,
        ))
    }
}

/// The linear (isothermal) equation of state P = c0^2 (rho - rho0), with constant sound
/// speed c0 (Monaghan 1994, sec. 2; Morris et al. 1997).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearEos {
    rho0: Real,
    c0: Real,
}

impl LinearEos {
    /// The linear equation for reference density `rho0` and sound speed `c0`.
    pub fn new(rho0: Real, c0: Real) -> Result<Self> {
        Ok(Self {
            rho0: require_positive("rho0", rho0)?,
            c0: require_positive("c0", c0)?,
        })
    }
}

impl EquationOfState for LinearEos {
    #[inline]
    fn reference_density(&self) -> Real {
        self.rho0
    }

    #[inline]
    fn reference_sound_speed(&self) -> Real {
        self.c0
    }

    #[inline]
    fn pressure(&self, rho: Real) -> Real {
        self.c0 * self.c0 * (rho - self.rho0)
    }

    #[inline]
    fn sound_speed(&self, _rho: Real) -> Real {
        self.c0
    }

    fn density(&self, p: Real) -> Result<Real> {
        let rho = self.rho0 + p / (self.c0 * self.c0);
        if rho.is_finite() && rho > 0.0 {
            Ok(rho)
        } else {
            Err(Error::InvalidParameter {
                name: "pressure",
                value: p,
                reason: "no positive density gives this pressure: the linear equation needs p > -rho0 c0^2",
            })
        }
    }

    fn balanced_hydrostatic_density(&self, g: Real, level: Real, z: Real) -> Result<Real> {
        require_non_negative("g", g)?;
        Ok(balanced_power_law_density(
            self.rho0,
            self.c0,
            1.0,
            g,
            level - z,
        ))
    }
}
