//! Placing particles on the dp lattice.

use sphwave_core::{
    BodyId, Error, ParticleKind, Particles, Real, Result, Vector, require_non_negative,
    require_positive,
};
use sphwave_fluid::{EquationOfState, HydrostaticStart};
use sphwave_kernels::{Kernel, lattice_gradient_factor};

/// The faces of a tank that carry walls, per axis (x, then y in 3D, then z last).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TankFaces {
    /// Walls on the lower face of each axis (index 0: x; the last used index: z).
    pub lower: [bool; 3],
    /// Walls on the upper face of each axis.
    pub upper: [bool; 3],
}

impl TankFaces {
    /// Walls on every face but the top (the usual open flume or tank).
    pub fn open_top() -> Self {
        Self {
            lower: [true; 3],
            upper: [true, true, false],
        }
    }

    /// Walls on every face.
    pub fn closed() -> Self {
        Self {
            lower: [true; 3],
            upper: [true; 3],
        }
    }

    fn top_axis_fixed<const D: usize>(mut self) -> Self {
        // `open_top` closes the upper face of every axis but the vertical one; in 2D the
        // vertical axis is index 1, so move the entry of index 2 there.
        if D == 2 {
            self.upper[1] = self.upper[2];
        }
        self
    }
}

/// A regular lattice of spacing dp: the points origin + (i + 1/2) dp on every axis, for
/// integer i. Fluid blocks, walls and bodies placed on one lattice fit together with the
/// particle spacing dp everywhere. Still water is put on it as its
/// [`HydrostaticStart`] says (default [`HydrostaticStart::Balanced`]), for the kernel
/// given by [`Lattice::with_kernel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lattice {
    dp: Real,
    origin: Real,
    start: HydrostaticStart,
    /// The kernel's [`lattice_gradient_factor`] on this lattice (1 until a kernel is
    /// given).
    gradient_factor: Real,
}

impl Lattice {
    /// The lattice of spacing `dp` anchored at 0.
    pub fn new(dp: Real) -> Result<Self> {
        Self::with_origin(dp, 0.0)
    }

    /// The lattice of spacing `dp` whose cells start at `origin` on every axis.
    pub fn with_origin(dp: Real, origin: Real) -> Result<Self> {
        require_positive("dp", dp)?;
        if !origin.is_finite() {
            return Err(Error::InvalidParameter {
                name: "origin",
                value: origin,
                reason: "the lattice origin must be finite",
            });
        }
        Ok(Self {
            dp,
            origin,
            start: HydrostaticStart::default(),
            gradient_factor: 1.0,
        })
    }

    /// This lattice, for the kernel the run will use: a balanced start then puts still
    /// water in the discrete balance of that kernel on this lattice, with the pressure
    /// gradient g / kappa (kappa = [`lattice_gradient_factor`], 0.9938 for Wendland C2
    /// with h = 1.70 dp), so that the SPH pressure gradient inside the water is rho g
    /// exactly. Without it the water starts (1 - kappa) g out of balance, which rings
    /// the paper's still box by about 1 % of its buoyancy (docs/validation.md, "A start
    /// in balance").
    pub fn with_kernel<const D: usize, K: Kernel<D>>(self, kernel: &K) -> Self {
        Self {
            gradient_factor: lattice_gradient_factor(kernel, self.dp),
            ..self
        }
    }

    /// The kernel's lattice gradient factor kappa ([`Lattice::with_kernel`]; 1 if no
    /// kernel was given).
    pub fn gradient_factor(&self) -> Real {
        self.gradient_factor
    }

    /// This lattice, putting still water on it as `start` says (a case takes it from its
    /// `Formulation`, so that the DualSPHysics preset starts as GenCase does).
    pub fn with_start(self, start: HydrostaticStart) -> Self {
        Self { start, ..self }
    }

    /// How still water is put on this lattice.
    pub fn start(&self) -> HydrostaticStart {
        self.start
    }

    /// The particle spacing.
    pub fn dp(&self) -> Real {
        self.dp
    }

    /// The number of wall layers that fills the kernel support of every fluid particle
    /// next to a wall: a fluid particle dp/2 from the wall reaches layer l (at
    /// (l + 1/2) dp behind it) while (l + 1) dp < `support` (= 2h for Wendland C2), so it
    /// takes ceil(support / dp - 1) layers, at least one. Fewer leave the support
    /// truncated: a fluid particle by the wall then misses part of its pressure
    /// gradient and is pushed towards the wall (with h = 1.70 dp and two layers, by 9 %
    /// of g at the bed of a 20-particle-deep tank), and DBC and mDBC walls read the
    /// fluid's pressure wrong (docs/validation.md, "Wall layers"). DualSPHysics's rule
    /// is the same: walls at least one kernel support thick.
    ///
    /// ```
    /// use sphwave_boundaries::Lattice;
    /// let lattice = Lattice::new(0.01).unwrap();
    /// // h = sqrt(2) dp (coefh 1): 2 layers; h = 1.2 sqrt(2) dp (coefh 1.2): 3.
    /// assert_eq!(lattice.layers_covering(2.0 * 2.0_f64.sqrt() * 0.01), 2);
    /// assert_eq!(lattice.layers_covering(2.0 * 1.2 * 2.0_f64.sqrt() * 0.01), 3);
    /// ```
    pub fn layers_covering(&self, support: Real) -> usize {
        let layers = (support / self.dp - 1.0 - 1e-9).ceil();
        if layers.is_finite() && layers > 1.0 {
            layers as usize
        } else {
            1
        }
    }

    /// The mass of one particle of reference density `rho0`: rho0 dp^D.
    pub fn particle_mass<const D: usize>(&self, rho0: Real) -> Real {
        rho0 * self.dp.powi(D as i32)
    }

    fn index_range(&self, lo: Real, hi: Real) -> (i64, i64) {
        let eps = 1e-9;
        let first = ((lo - self.origin) / self.dp - 0.5 - eps).ceil() as i64;
        let last = ((hi - self.origin) / self.dp - 0.5 + eps).floor() as i64;
        (first, last)
    }

    fn coordinate(&self, i: i64) -> Real {
        self.origin + (i as Real + 0.5) * self.dp
    }

    /// Every lattice point in the box `min ..= max`, x fastest, z slowest.
    pub fn points_in<const D: usize>(&self, min: &Vector<D>, max: &Vector<D>) -> Vec<Vector<D>> {
        let ranges: [(i64, i64); D] = std::array::from_fn(|a| self.index_range(min[a], max[a]));
        if ranges.iter().any(|&(lo, hi)| hi < lo) {
            return Vec::new();
        }
        let mut points = Vec::new();
        let mut idx: [i64; D] = std::array::from_fn(|a| ranges[a].0);
        loop {
            points.push(Vector::<D>::from_fn(|a, _| self.coordinate(idx[a])));
            let mut a = 0;
            loop {
                if a == D {
                    return points;
                }
                idx[a] += 1;
                if idx[a] <= ranges[a].1 {
                    break;
                }
                idx[a] = ranges[a].0;
                a += 1;
            }
        }
    }

    /// A block of fluid filling `min ..= max`, at rest, with the hydrostatic state of a
    /// free surface at height `level` under gravity `g` (>= 0) for the equation of state
    /// `eos` ([`Lattice::set_hydrostatic`]). Points above `level` get rho0 and mass
    /// rho0 dp^D.
    pub fn fluid_block<const D: usize, E: EquationOfState>(
        &self,
        min: Vector<D>,
        max: Vector<D>,
        level: Real,
        g: Real,
        eos: &E,
        body: BodyId,
    ) -> Result<Particles<D>> {
        let rho0 = eos.reference_density();
        let mass = self.particle_mass::<D>(rho0);
        let points = self.points_in(&min, &max);
        let mut particles = Particles::with_capacity(points.len());
        for x in points {
            particles.push(x, Vector::zeros(), rho0, mass, ParticleKind::Fluid, body);
        }
        self.set_hydrostatic(&mut particles, eos, g, level)?;
        Ok(particles)
    }

    /// Puts every particle of `particles` below `level` in the hydrostatic state of a
    /// free surface at `level` (gravity `g` >= 0) for `eos`, as this lattice's
    /// [`HydrostaticStart`] says, and every other particle at rho0 with mass rho0 dp^D;
    /// the pressures to match. Used for fluid blocks and, where wanted, for the walls
    /// below the water, so that the run starts at rest in balance.
    ///
    /// - [`HydrostaticStart::Balanced`]: rho from
    ///   `EquationOfState::balanced_hydrostatic_density` (dP/dz = -rho g / kappa, kappa
    ///   from [`Lattice::with_kernel`]) and mass rho dp^D, so that the lattice's mass per
    ///   volume is the density it carries and the SPH pressure gradient balances gravity
    ///   away from walls and surface.
    /// - [`HydrostaticStart::ReferenceMass`]: rho from
    ///   `EquationOfState::hydrostatic_density` (P = rho0 g (level - z)) and mass
    ///   rho0 dp^D (DualSPHysics's GenCase).
    ///
    /// ```
    /// use sphwave_boundaries::Lattice;
    /// use sphwave_core::{BodyId, Vector2};
    /// use sphwave_fluid::{EquationOfState, HydrostaticStart, Tait};
    ///
    /// let (dp, depth, g): (f64, f64, f64) = (0.1, 1.0, 9.81);
    /// let eos = Tait::new(1000.0, 10.0 * (g * depth).sqrt()).unwrap();
    /// let top = Vector2::new(1.0, depth);
    /// let water = Lattice::new(dp).unwrap()
    ///     .fluid_block(Vector2::zeros(), top, depth, g, &eos, BodyId(0)).unwrap();
    /// // Balanced: each particle's volume m / rho is the lattice's dp^2, and the
    /// // pressure at the bed is the column's weight, above rho0 g d by about 0.5 %.
    /// for i in 0..water.len() {
    ///     assert!((water.mass[i] / water.density[i] - dp * dp).abs() < 1e-15);
    /// }
    /// let bed = (0..water.len()).min_by(|&a, &b| {
    ///     water.position[a].y.total_cmp(&water.position[b].y)
    /// }).unwrap();
    /// let excess = water.pressure[bed] / (1000.0 * g * (depth - water.position[bed].y)) - 1.0;
    /// assert!(excess > 0.004 && excess < 0.006);
    /// // GenCase's start: masses rho0 dp^2, pressure rho0 g (d - z).
    /// let gencase = Lattice::new(dp).unwrap().with_start(HydrostaticStart::ReferenceMass)
    ///     .fluid_block(Vector2::zeros(), top, depth, g, &eos, BodyId(0)).unwrap();
    /// assert!((gencase.mass[bed] - 1000.0 * dp * dp).abs() < 1e-12);
    /// ```
    pub fn set_hydrostatic<const D: usize, E: EquationOfState>(
        &self,
        particles: &mut Particles<D>,
        eos: &E,
        g: Real,
        level: Real,
    ) -> Result<()> {
        for i in 0..particles.len() {
            let (rho, mass) =
                self.hydrostatic_state::<D, E>(eos, g, level, particles.position[i][D - 1])?;
            particles.density[i] = rho;
            particles.mass[i] = mass;
            particles.pressure[i] = eos.pressure(rho);
        }
        Ok(())
    }

    /// The density and the mass of one particle at height `z` in still water under a
    /// free surface at `level` ([`Lattice::set_hydrostatic`]).
    pub fn hydrostatic_state<const D: usize, E: EquationOfState>(
        &self,
        eos: &E,
        g: Real,
        level: Real,
        z: Real,
    ) -> Result<(Real, Real)> {
        require_non_negative("g", g)?;
        let rho0 = eos.reference_density();
        let volume = self.dp.powi(D as i32);
        if z >= level {
            return Ok((rho0, rho0 * volume));
        }
        Ok(match self.start {
            HydrostaticStart::Balanced => {
                let g = g / self.gradient_factor;
                let rho = eos.balanced_hydrostatic_density(g, level, z)?;
                (rho, rho * volume)
            }
            HydrostaticStart::ReferenceMass => {
                (eos.hydrostatic_density(g, level, z)?, rho0 * volume)
            }
        })
    }

    /// The walls of a tank whose inside is `min ..= max`: `layers` lattice layers on each
    /// face named in `faces`, corners included where both faces have walls. Fixed
    /// boundary particles of density `rho0` and mass rho0 dp^D.
    pub fn tank_walls<const D: usize>(
        &self,
        min: Vector<D>,
        max: Vector<D>,
        layers: usize,
        faces: TankFaces,
        rho0: Real,
        body: BodyId,
    ) -> Particles<D> {
        let faces = faces.top_axis_fixed::<D>();
        let thickness = layers as Real * self.dp;
        let outer_min = Vector::<D>::from_fn(|a, _| {
            if faces.lower[a] {
                min[a] - thickness
            } else {
                min[a]
            }
        });
        let outer_max = Vector::<D>::from_fn(|a, _| {
            if faces.upper[a] {
                max[a] + thickness
            } else {
                max[a]
            }
        });
        let mass = self.particle_mass::<D>(rho0);
        let mut walls = Particles::new();
        for x in self.points_in(&outer_min, &outer_max) {
            let outside = (0..D).any(|a| x[a] < min[a] || x[a] > max[a]);
            if outside {
                walls.push(
                    x,
                    Vector::zeros(),
                    rho0,
                    mass,
                    ParticleKind::FixedBoundary,
                    body,
                );
            }
        }
        walls
    }

    /// A solid body filling `min ..= max` with boundary particles of the given kind
    /// (fixed or moving), density `rho0` and mass rho0 dp^D.
    pub fn solid_box<const D: usize>(
        &self,
        min: Vector<D>,
        max: Vector<D>,
        kind: ParticleKind,
        rho0: Real,
        body: BodyId,
    ) -> Particles<D> {
        let mass = self.particle_mass::<D>(rho0);
        let mut solid = Particles::new();
        for x in self.points_in(&min, &max) {
            solid.push(x, Vector::zeros(), rho0, mass, kind, body);
        }
        solid
    }
}
