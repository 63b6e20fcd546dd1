//! DualSPHysics's 2D dam-break validation case (CaseDambreakVal2D), the benchmark that
//! sphwave's speed is measured against.
//!
//! A water column 1 m wide and 2 m high at the left of a tank 4 m long and 3 m high
//! (bottom, left and right walls), dp = 0.01 m (20,000 fluid particles), coefh 1.0,
//! Wendland C2, artificial viscosity alpha = 0.02, Fourtakas et al. (2019) density
//! diffusion delta = 0.1, coefsound 20, CFL 0.2, symplectic, 0.5 s simulated.

use sphwave::boundaries::{BodyShape, BoundaryShape, GhostNodes, TankFaces};
use sphwave::core::{BodyId, Real, from_xyz};
use sphwave::fluid::{EquationOfState, Fourtakas2019, Lind2012Shifting, MonaghanArtificial, Tait};
use sphwave::integrators::{Integrator, Symplectic};
use sphwave::kernels::WendlandC2;
use sphwave::{
    Simulation, SimulationBuilder, boundary_models::BoundaryVelocity,
    boundary_models::English2022Mdbc, parameters::Parameters, parameters::SmoothingLength,
    parameters::SoundSpeed,
};
use sphwave_outputs::Result;
pub use sphwave_scenarios::cases::BoundaryChoice;
use sphwave_scenarios::cases::{KernelChoice, start_lattice};

/// The dam-break simulation type: Wendland C2, Tait, artificial viscosity, Fourtakas
/// diffusion, symplectic.
pub type DamBreak<const D: usize = 2> = DamBreakWith<D, Symplectic>;

/// The dam-break simulation type with the integrator `I`.
pub type DamBreakWith<const D: usize, I> =
    Simulation<D, WendlandC2<D>, Tait, MonaghanArtificial, Fourtakas2019, I>;

/// The case's geometry and resolution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamBreakCase {
    /// The particle spacing (m); 0.01 in DualSPHysics's case.
    pub dp: Real,
    /// Width of the water column (m).
    pub column_width: Real,
    /// Height of the water column (m).
    pub column_height: Real,
    /// Length of the tank (m).
    pub tank_length: Real,
    /// Height of the tank walls (m).
    pub tank_height: Real,
    /// Wall thickness in particle layers.
    pub wall_layers: usize,
    /// The neighbour-grid skin as a fraction of 2h.
    pub skin_fraction: Real,
    /// The boundary model (DBC, DualSPHysics's case's; or mDBC).
    pub boundary: BoundaryChoice,
    /// Particle shifting (Lind et al. 2012), or none (DualSPHysics's case has none).
    pub shifting: bool,
}

impl Default for DamBreakCase {
    fn default() -> Self {
        Self {
            dp: 0.01,
            column_width: 1.0,
            column_height: 2.0,
            tank_length: 4.0,
            tank_height: 3.0,
            wall_layers: 1,
            skin_fraction: 0.1,
            boundary: BoundaryChoice::Dbc,
            shifting: false,
        }
    }
}

impl DamBreakCase {
    /// The parameters of DualSPHysics's case at this spacing.
    pub fn parameters(&self) -> Parameters {
        let mut p = Parameters::new(self.dp);
        p.smoothing = SmoothingLength::Coefh(1.0);
        p.sound_speed = SoundSpeed::Coefsound {
            coefsound: 20.0,
            depth: Some(self.column_height),
        };
        p.alpha = 0.02;
        p.delta = 0.1;
        p.cfl = 0.2;
        p.skin_fraction = self.skin_fraction;
        p.shifting = self.shifting.then(Lind2012Shifting::for_dimension::<2>);
        p
    }

    /// Builds the 2D simulation.
    pub fn build(&self) -> Result<DamBreak> {
        self.build_in::<2>(0.0)
    }

    /// Builds the case in `D` dimensions; in 3D the column and the tank are `span` metres
    /// wide along y (with walls on both sides).
    pub fn build_in<const D: usize>(&self, span: Real) -> Result<DamBreak<D>> {
        self.build_on::<D>(span, None)
    }

    /// [`DamBreakCase::build_in`] as one rank of a run decomposed over `communicator`'s
    /// ranks (`None`: one process).
    pub fn build_on<const D: usize>(
        &self,
        span: Real,
        communicator: Option<std::sync::Arc<dyn sphwave::communicators::Communicator>>,
    ) -> Result<DamBreak<D>> {
        self.build_with::<D, _>(span, communicator, Symplectic)
    }

    /// [`DamBreakCase::build_on`] with another integrator (DualSPHysics's case runs
    /// with either: `Symplectic`, or `Verlet` with an Euler step every 40).
    pub fn build_with<const D: usize, I: Integrator<D>>(
        &self,
        span: Real,
        communicator: Option<std::sync::Arc<dyn sphwave::communicators::Communicator>>,
        integrator: I,
    ) -> Result<DamBreakWith<D, I>> {
        let mut parameters = self.parameters();
        parameters.shifting = self.shifting.then(Lind2012Shifting::for_dimension::<D>);
        let lattice = start_lattice::<D>(&parameters, KernelChoice::WendlandC2)?;
        let c0 = parameters.reference_sound_speed(self.column_height)?;
        let eos = Tait::new(parameters.rho0, c0)?;
        let g = parameters.gravity;
        let mut particles = lattice.fluid_block(
            from_xyz::<D>(0.0, 0.0, 0.0),
            from_xyz::<D>(self.column_width, span, self.column_height),
            self.column_height,
            g,
            &eos,
            BodyId(0),
        )?;
        let mut walls = lattice.tank_walls(
            from_xyz::<D>(0.0, 0.0, 0.0),
            from_xyz::<D>(self.tank_length, span, self.tank_height),
            self.wall_layers,
            TankFaces::open_top(),
            eos.reference_density(),
            BodyId(1),
        );
        lattice.set_hydrostatic(&mut walls, &eos, g, self.column_height)?;
        particles.append(&walls);
        let shapes = [BodyShape {
            body: BodyId(1),
            shape: BoundaryShape::Container {
                min: from_xyz::<D>(0.0, 0.0, 0.0),
                max: from_xyz::<D>(self.tank_length, span, self.tank_height),
            },
        }];
        let ghosts = match self.boundary {
            BoundaryChoice::Dbc => None,
            BoundaryChoice::Mdbc => Some(GhostNodes::from_shapes(&particles, &shapes)?),
        };
        let margin = (self.wall_layers as Real + 1.0) * self.dp;
        let mut builder = SimulationBuilder::new(
            particles,
            parameters,
            from_xyz::<D>(-margin, -margin, -margin),
            from_xyz::<D>(
                self.tank_length + margin,
                span + margin,
                self.tank_height + 1.0,
            ),
        )
        .integrator(integrator);
        if let Some(comm) = communicator {
            builder = builder.communicator(comm);
        }
        Ok(match ghosts {
            Some(g) => builder
                .boundary_model(English2022Mdbc::new(g, BoundaryVelocity::Wall))
                .build()?,
            None => builder.build()?,
        })
    }
}
