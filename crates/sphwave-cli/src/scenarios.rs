//! The TOML scenario format: a flume or tank in the x-z plane (2D) or in x, y, z with z
//! up (3D), with fluid blocks, tank walls, fixed bodies, a piston wave maker, gauges,
//! load probes, the physics and the outputs. [`Scenario::parse`] reads a file (a
//! malformed one gets an error with its line and column, from toml's spans);
//! [`Scenario::dimension`] takes the dimension from its vectors (`[x, z]` or
//! `[x, y, z]`, all of one length); [`Scenario::build_in`] checks every value before any
//! particle is made, then builds the [`Case`] in that dimension.
//!
//! `examples/solitary_box.toml` describes the paper's case B; `docs/scenarios.md`
//! lists every field.

use crate::cases::{
    BoundaryChoice, BoundaryVelocityChoice, Case, DiffusionChoice, FloatingSpec, GaugeSpec,
    IntegratorChoice, KernelChoice, OutputSpec, Physics, PistonSpec, PressureSpec, RunUpSpec,
    ViscosityChoice, start_lattice,
};
use crate::errors::CliError;
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use sphwave::boundaries::{
    Axis, Bed, BodyShape, BoundaryShape, Cylinder, Polygon, Polyline, Side, TankFaces, TriangleMesh,
};
use sphwave::core::{BodyId, ParticleKind, Particles, Real, Vector, Vector2, Vector3, from_xyz};
use sphwave::fluid::{EquationOfState, Tait};
use sphwave::integrators::{BodyMass, Constraints, FloatingBody};
use sphwave::wavemakers::{Goring1978, KdV, Rayleigh, SolitaryLaw, WaveLaw};
use sphwave::{parameters::Parameters, parameters::SmoothingLength, parameters::SoundSpeed};
use sphwave_outputs::loads::LoadProbe;

/// The fluid's body id.
pub const FLUID: BodyId = BodyId(0);
/// The tank walls' body id.
pub const WALLS: BodyId = BodyId(1);
/// The wave maker's body id.
pub const PADDLE: BodyId = BodyId(2);
/// The name by which a load probe takes the tank's walls (no body or wall may have it).
pub const RESERVED_TANK: &str = "tank";
/// The name by which a load probe takes the paddle (no body or wall may have it).
pub const RESERVED_WAVE_MAKER: &str = "wave_maker";
/// The first fixed body's id; body k (from 0, in file order) is `BodyId(3 + k)`.
pub const FIRST_BODY: u32 = 3;

/// The largest solitary wave: H/d of about 0.78 (McCowan 1891; Longuet-Higgins & Fenton
/// 1974 give 0.83 for the exact highest wave), above which no solitary wave exists.
pub const MAX_WAVE_RATIO: Real = 0.78;

/// The most particles a scenario may make (a guard against a mistyped dp).
pub const MAX_PARTICLES: Real = 2.0e8;

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The case's name (the prefix of its output files).
    pub name: String,
    /// The computational domain.
    pub domain: Domain,
    /// The physics.
    pub physics: PhysicsSection,
    /// Blocks of still water.
    #[serde(default)]
    pub fluid: Vec<FluidBlock>,
    /// The tank's walls.
    pub tank: Option<Tank>,
    /// A bed profile under the fluid (it replaces the tank's floor).
    pub bed: Option<BedSection>,
    /// Fixed bodies: rectangles or polygons.
    #[serde(default)]
    pub body: Vec<Body>,
    /// Walls along open polylines.
    #[serde(default)]
    pub wall: Vec<Wall>,
    /// A piston wave maker at the left end.
    pub wave_maker: Option<WaveMaker>,
    /// Free-surface gauges.
    #[serde(default)]
    pub gauge: Vec<Gauge>,
    /// Load probes on bodies.
    #[serde(default)]
    pub load: Vec<Load>,
    /// Pressure probes at points.
    #[serde(default)]
    pub pressure: Vec<Pressure>,
    /// Run-up probes along the bed or a polyline.
    #[serde(default)]
    pub run_up: Vec<RunUp>,
    /// Outputs and end time.
    pub output: Output,
}

/// `[domain]`: fluid particles that leave it are excluded.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// The lower corner (x, z) or (x, y, z), m.
    pub min: Coordinates,
    /// The upper corner, m.
    pub max: Coordinates,
    /// The periodic axes (default none): `["y"]` makes a 3D flume periodic across its
    /// width, the 3D twin of a 2D case (`x` or `z` in 2D). Along such an axis the
    /// domain's extent is one period (its ends whole numbers of dp, so that the lattice
    /// fills it evenly), a particle that crosses one end comes back at the other, the
    /// tank spans the period and has no walls across it, and mDBC ghost nodes are
    /// mirrored across the other faces only (`SimulationBuilder::periodic_axes`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub periodic: Vec<AxisName>,
}

/// The index of a named axis in `d` dimensions (z is the last; 2D has no y).
fn axis_index(axis: AxisName, d: usize) -> Option<usize> {
    match axis {
        AxisName::X => Some(0),
        AxisName::Y => (d == 3).then_some(1),
        AxisName::Z => Some(d - 1),
    }
}

/// A point or a corner of a scenario: (x, z) in 2D, (x, y, z) with z up in 3D. Every
/// such vector of one file has the same length, which is the scenario's dimension
/// ([`Scenario::dimension`]); any length but 2 or 3 is refused as the file is read.
///
/// ```
/// use sphwave_cli::scenarios::Coordinates;
///
/// let corner = Coordinates::try_from(vec![1.0, 2.0, 3.0]).unwrap();
/// assert_eq!(corner.dimension(), 3);
/// assert_eq!(corner.vertical(), 3.0);
/// assert_eq!(corner.vector::<3>(), sphwave::core::Vector3::new(1.0, 2.0, 3.0));
/// assert!(Coordinates::try_from(vec![1.0]).is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(try_from = "Vec<Real>", into = "Vec<Real>")]
pub struct Coordinates(Vec<Real>);

impl TryFrom<Vec<Real>> for Coordinates {
    type Error = String;

    fn try_from(v: Vec<Real>) -> Result<Self, String> {
        if v.len() == 2 || v.len() == 3 {
            Ok(Self(v))
        } else {
            Err(format!(
                "a vector of {} component(s): give 2, (x, z), for a 2D scenario or 3, (x, y, z) with z up, for a 3D one",
                v.len()
            ))
        }
    }
}

impl From<Coordinates> for Vec<Real> {
    fn from(c: Coordinates) -> Self {
        c.0
    }
}

impl From<[Real; 2]> for Coordinates {
    fn from(a: [Real; 2]) -> Self {
        Self(a.to_vec())
    }
}

impl From<[Real; 3]> for Coordinates {
    fn from(a: [Real; 3]) -> Self {
        Self(a.to_vec())
    }
}

impl Coordinates {
    /// 2 or 3.
    pub fn dimension(&self) -> usize {
        self.0.len()
    }

    /// The components.
    pub fn as_slice(&self) -> &[Real] {
        &self.0
    }

    /// x (m).
    pub fn x(&self) -> Real {
        self.0[0]
    }

    /// The vertical coordinate z, the last (m).
    pub fn vertical(&self) -> Real {
        self.0[self.0.len() - 1]
    }

    /// As a vector of `D` components: the scenario's own dimension, which
    /// [`Scenario::dimension`] has checked (missing components read 0).
    pub fn vector<const D: usize>(&self) -> Vector<D> {
        Vector::<D>::from_fn(|a, _| self.0.get(a).copied().unwrap_or(0.0))
    }
}

/// [`points2`] for an optional field.
fn optional_points<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<Vec<[Real; 2]>>, D::Error> {
    points2(d).map(Some)
}

/// A list of points (x, z) of the x-z plane: a bed, a wall, a polygonal body or a
/// run-up line, which are 2D only (a 3-component point is refused, not cut to two: the
/// case would silently be another one).
fn points2<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<[Real; 2]>, D::Error> {
    let points = Vec::<Vec<Real>>::deserialize(d)?;
    points
        .iter()
        .map(|p| {
            <[Real; 2]>::try_from(p.as_slice()).map_err(|_| {
                serde::de::Error::invalid_length(
                    p.len(),
                    &"2 components (x, z) in every point: beds, walls, polygons and run-up lines are 2D, in the x-z plane",
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()
}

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
}

impl FormulationChoice {
    /// The formulation.
    pub fn formulation(self) -> sphwave::fluid::Formulation {
        use sphwave::fluid::Formulation;
        match self {
            Self::Sphwave => Formulation::default(),
            Self::Dualsphysics => Formulation::dualsphysics(),
            Self::Paper => Formulation::paper(),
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
    /// `"fourtakas"` (default), `"molteni-colagrossi"` (the paper's) or `"none"`.
    #[serde(default)]
    pub diffusion: DiffusionChoice,
    /// The density diffusion's delta (default 0.1).
    #[serde(default = "defaults::delta")]
    pub delta: Real,
    /// The discrete forms of the equations and where the diffusion acts: `"sphwave"`
    /// (default), `"dualsphysics"` (to reproduce a DualSPHysics run) or `"paper"`
    /// (`sphwave::fluid::Formulation`).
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

mod defaults {
    use sphwave::core::Real;
    pub fn shifting_coefficient() -> Real {
        2.0
    }
    pub fn shifting_threshold() -> Real {
        1.5
    }
    pub fn alpha() -> Real {
        0.01
    }
    pub fn nu() -> Real {
        1e-6
    }
    pub fn delta() -> Real {
        0.1
    }
    pub fn cfl() -> Real {
        0.2
    }
    pub fn rho0() -> Real {
        1000.0
    }
    pub fn gravity() -> Real {
        9.81
    }
    pub fn half() -> Real {
        0.5
    }
    pub fn one() -> Real {
        1.0
    }
    pub fn sample_interval() -> Real {
        0.02
    }
}

/// `[[fluid]]`: a block of still water on the lattice, with hydrostatic densities.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FluidBlock {
    /// The lower corner (m).
    pub min: Coordinates,
    /// The upper corner (m).
    pub max: Coordinates,
    /// The still-water level of the hydrostatic pressure (m; default: the block's top).
    pub level: Option<Real>,
}

/// A face of the tank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Face {
    /// x = min.
    Left,
    /// x = max.
    Right,
    /// z = min.
    Bottom,
    /// z = max.
    Top,
    /// y = min (3D only).
    Front,
    /// y = max (3D only).
    Back,
}

/// `[tank]`: walls of boundary particles around the inner box `min .. max`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Tank {
    /// The inner lower corner (m).
    pub min: Coordinates,
    /// The inner upper corner (m).
    pub max: Coordinates,
    /// The walls' thickness in particle layers (default: as many as fill the kernel
    /// support, `Lattice::layers_covering`: 3 with coefh 1.2 in 2D, 4 in 3D).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
    /// The faces without a wall (default: the top). A wave maker closes the left one.
    #[serde(default = "open_top")]
    pub open: Vec<Face>,
}

fn open_top() -> Vec<Face> {
    vec![Face::Top]
}

/// `[bed]`: a piecewise-linear bed z = z_b(x) through `points` of increasing x, flat
/// beyond its ends (`sphwave::boundaries::Bed`), `layers` particles deep; it replaces
/// the tank's floor, and fluid below it or within dp/2 of it is removed.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BedSection {
    /// The points (x, z) (m), x increasing.
    #[serde(deserialize_with = "points2")]
    pub points: Vec<[Real; 2]>,
    /// Its thickness in particle layers, normal to it (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
}

impl BedSection {
    /// The bed.
    ///
    /// # Errors
    /// The bed's points are refused (`sphwave::boundaries::Bed::new`).
    pub fn bed(&self) -> sphwave::core::Result<Bed> {
        Bed::new(self.points.iter().map(|&p| v2(p)).collect())
    }
}

/// `[[body]]`: a fixed body of boundary particles filling the rectangle (in 3D the box)
/// `min .. max`, the polygon through `points` (2D only), or the circular cylinder of
/// `radius` from `base` along `axis` (`sphwave::boundaries::Cylinder`; in 2D the circle
/// of `radius` about `base`).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Its name (for load probes).
    pub name: String,
    /// The lower corner of a rectangular body (m), with `max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Coordinates>,
    /// The upper corner of a rectangular body (m), with `min`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Coordinates>,
    /// The vertices (x, z) of a polygonal body (m), in either orientation, the first not
    /// repeated at the end (`sphwave::boundaries::Polygon`); instead of `min` and `max`.
    #[serde(
        default,
        deserialize_with = "optional_points",
        skip_serializing_if = "Option::is_none"
    )]
    pub points: Option<Vec<[Real; 2]>>,
    /// A cylinder's radius (m), with `base`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<Real>,
    /// A cylinder's base (m): the centre of its lower end cap along the axis; in 2D the
    /// circle's centre.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<Coordinates>,
    /// A cylinder's axis: `"z"` (vertical, a pile), `"x"` or `"y"` (horizontal); in 2D
    /// only `"y"`, across the x-z plane (the default there).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<AxisName>,
    /// A cylinder's length along its axis (m; 3D only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<Real>,
    /// A closed triangle mesh's STL file (binary or ASCII; 3D only), its path relative
    /// to the scenario file's folder (`sphwave::boundaries::TriangleMesh`): refused
    /// unless watertight.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stl: Option<String>,
    /// The factor from the STL file's units to metres (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<Real>,
    /// Where the STL file's origin is placed (m; default the origin).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Coordinates>,
    /// Whether the body floats, moved by the fluid's force and gravity
    /// (`sphwave::integrators::FloatingBody`); default false, a fixed body. A floating
    /// body needs `density` or `mass`.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub floating: bool,
    /// A floating body's density (kg/m^3): its mass is this times its particles'
    /// volume, N dp^D (DualSPHysics's `rhopbody`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<Real>,
    /// A floating body's mass (kg; in 2D kg per metre of span), instead of `density`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<Real>,
    /// A floating body's centre of mass (m; default its particles' mean position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre: Option<Coordinates>,
    /// A floating body's inertia about its centre of mass: in 2D the number I_yy
    /// (kg m^2 per metre of span), in 3D `[I_xx, I_yy, I_zz]` or
    /// `[I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]` (kg m^2); default its particles', each a
    /// lattice cell of mass M / N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<InertiaField>,
    /// The degrees of freedom a floating body is held in: any of `"surge"`, `"sway"`,
    /// `"heave"` (translation along x, y, z), `"roll"`, `"pitch"`, `"yaw"` (rotation
    /// about x, y, z). In 2D only surge, heave and pitch exist.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constraints: Vec<Freedom>,
}

/// A floating body's inertia in a scenario file: one number (2D's I_yy) or a list.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(untagged)]
pub enum InertiaField {
    /// I_yy of a 2D body (kg m^2 per metre of span).
    Planar(Real),
    /// The three moments, or the three moments and the three products, of a 3D body.
    Tensor(Vec<Real>),
}

/// A rigid body's degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Freedom {
    /// Translation along x.
    Surge,
    /// Translation along y.
    Sway,
    /// Translation along z.
    Heave,
    /// Rotation about x.
    Roll,
    /// Rotation about y.
    Pitch,
    /// Rotation about z.
    Yaw,
}

/// What the scenario says of a floating body, checked: how its mass is given, its
/// centre, inertia and constraints.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatingFields {
    /// Its mass or density.
    pub mass: BodyMass,
    /// Its centre of mass, if given.
    pub centre: Option<Coordinates>,
    /// Its inertia tensor about the centre (kg m^2), if given.
    pub inertia: Option<Matrix3<Real>>,
    /// The fixed degrees of freedom.
    pub constraints: Constraints,
}

impl Body {
    /// The floating fields, checked (`None` for a fixed body), with the field at fault
    /// and why: floating fields on a fixed body, neither or both of `density` and
    /// `mass`, a value that is not positive, an inertia of the wrong size for the
    /// dimension `d`, a constraint that does not exist in 2D.
    pub fn floating_fields(
        &self,
        d: usize,
    ) -> Result<Option<FloatingFields>, (&'static str, String)> {
        if !self.floating {
            let stray = [
                ("density", self.density.is_some()),
                ("mass", self.mass.is_some()),
                ("centre", self.centre.is_some()),
                ("inertia", self.inertia.is_some()),
                ("constraints", !self.constraints.is_empty()),
            ];
            if let Some((field, _)) = stray.iter().find(|s| s.1) {
                return Err((
                    field,
                    String::from("only a floating body (`floating = true`) has this"),
                ));
            }
            return Ok(None);
        }
        let positive = |field: &'static str, v: Real| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err((field, format!("must be a finite number above 0, not {v}")))
            }
        };
        let mass = match (self.density, self.mass) {
            (Some(rho), None) => BodyMass::Density(positive("density", rho)?),
            (None, Some(m)) => BodyMass::Mass(positive("mass", m)?),
            _ => {
                return Err((
                    if self.mass.is_some() {
                        "mass"
                    } else {
                        "floating"
                    },
                    String::from("a floating body needs one of `density` and `mass`"),
                ));
            }
        };
        if let Some(c) = self.centre.as_ref().filter(|c| c.dimension() != d) {
            return Err((
                "centre",
                format!(
                    "a {d}D scenario's point has {d} components, not {}",
                    c.dimension()
                ),
            ));
        }
        let inertia = match &self.inertia {
            None => None,
            Some(field) => Some(inertia_tensor(field, d).map_err(|reason| ("inertia", reason))?),
        };
        let mut constraints = Constraints::free();
        for f in &self.constraints {
            let (translation, axis) = match f {
                Freedom::Surge => (true, 0),
                Freedom::Sway => (true, 1),
                Freedom::Heave => (true, 2),
                Freedom::Roll => (false, 0),
                Freedom::Pitch => (false, 1),
                Freedom::Yaw => (false, 2),
            };
            let in_plane = matches!(f, Freedom::Surge | Freedom::Heave | Freedom::Pitch);
            if d == 2 && !in_plane {
                return Err((
                    "constraints",
                    format!(
                        "\"{}\" is out of the x-z plane: a 2D body has \"surge\", \"heave\" and \"pitch\" only",
                        format!("{f:?}").to_lowercase()
                    ),
                ));
            }
            if translation {
                constraints.fixed_translation[axis] = true;
            } else {
                constraints.fixed_rotation[axis] = true;
            }
        }
        Ok(Some(FloatingFields {
            mass,
            centre: self.centre.clone(),
            inertia,
            constraints,
        }))
    }
}

/// The inertia tensor a scenario gives: I_yy in 2D (the other moments, which a 2D body
/// never uses, set to it), the diagonal or the six components in 3D; symmetric,
/// finite, with positive moments.
fn inertia_tensor(field: &InertiaField, d: usize) -> Result<Matrix3<Real>, String> {
    let m = match (field, d) {
        (InertiaField::Planar(iyy), 2) => Matrix3::from_diagonal_element(*iyy),
        (InertiaField::Tensor(c), 3) if c.len() == 3 => {
            Matrix3::from_diagonal(&Vector3::new(c[0], c[1], c[2]))
        }
        (InertiaField::Tensor(c), 3) if c.len() == 6 => Matrix3::new(
            c[0], c[3], c[4], //
            c[3], c[1], c[5], //
            c[4], c[5], c[2],
        ),
        (InertiaField::Planar(_), _) => {
            return Err(String::from(
                "a 3D body's inertia is [I_xx, I_yy, I_zz] or [I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]",
            ));
        }
        (InertiaField::Tensor(_), 2) => {
            return Err(String::from("a 2D body's inertia is one number, I_yy"));
        }
        (InertiaField::Tensor(c), _) => {
            return Err(format!(
                "give 3 moments or 3 moments and 3 products, not {} numbers",
                c.len()
            ));
        }
    };
    if m.iter().any(|c| !c.is_finite()) || (0..3).any(|a| m[(a, a)] <= 0.0) {
        return Err(String::from("the moments must be finite and above 0"));
    }
    Ok(m)
}

/// The direction of a cylinder's axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum AxisName {
    /// Along the flume.
    X,
    /// Across the flume.
    Y,
    /// Vertical.
    Z,
}

impl From<AxisName> for Axis {
    fn from(a: AxisName) -> Self {
        match a {
            AxisName::X => Axis::X,
            AxisName::Y => Axis::Y,
            AxisName::Z => Axis::Z,
        }
    }
}

impl Body {
    /// The body's outline: its rectangle, its polygon, its cylinder or its mesh (an STL
    /// file's path taken from `dir`, the scenario file's folder), with the field at fault
    /// and why if it has none, more than one, or an invalid one.
    pub fn outline(&self, dir: &std::path::Path) -> Result<Outline, (&'static str, String)> {
        let cylinder = self.radius.is_some() || self.base.is_some();
        let rectangle = self.min.is_some() || self.max.is_some();
        let given = [
            rectangle,
            self.points.is_some(),
            cylinder,
            self.stl.is_some(),
        ];
        if given.iter().filter(|&&g| g).count() > 1 {
            let field = if self.stl.is_some() {
                "stl"
            } else if cylinder {
                "radius"
            } else {
                "points"
            };
            return Err((
                field,
                String::from(
                    "give one shape: `min` and `max` (a box), `points` (a polygon), `radius` and `base` (a cylinder), or `stl` (a mesh)",
                ),
            ));
        }
        if !cylinder && (self.axis.is_some() || self.length.is_some()) {
            let field = if self.axis.is_some() {
                "axis"
            } else {
                "length"
            };
            return Err((
                field,
                String::from("only a cylinder (`radius` and `base`) has this"),
            ));
        }
        if self.stl.is_none() && (self.scale.is_some() || self.offset.is_some()) {
            let field = if self.scale.is_some() {
                "scale"
            } else {
                "offset"
            };
            return Err((field, String::from("only a mesh (`stl`) has this")));
        }
        if let Some(file) = &self.stl {
            return self.mesh(&dir.join(file));
        }
        match (&self.min, &self.max, &self.points) {
            (Some(min), Some(max), None) => Ok(Outline::Rectangle {
                min: min.clone(),
                max: max.clone(),
            }),
            (None, None, Some(points)) => {
                let vertices = points.iter().map(|&p| v2(p)).collect();
                Polygon::new(vertices)
                    .map(Outline::Polygon)
                    .map_err(|e| ("points", e.to_string()))
            }
            _ if cylinder => self.cylinder(),
            _ => Err((
                if self.min.is_some() { "max" } else { "min" },
                String::from(
                    "a body needs `min` and `max` (a box), `points` (a polygon), `radius` and `base` (a cylinder), or `stl` (a mesh)",
                ),
            )),
        }
    }

    /// A mesh's outline, read from the STL file at `path`, scaled and placed.
    fn mesh(&self, path: &std::path::Path) -> Result<Outline, (&'static str, String)> {
        let scale = self.scale.unwrap_or(1.0);
        if !(scale.is_finite() && scale > 0.0) {
            return Err((
                "scale",
                format!("must be a finite number above 0, not {scale}"),
            ));
        }
        let offset = self
            .offset
            .as_ref()
            .map_or_else(sphwave::core::Vector3::zeros, |o| o.vector::<3>());
        if offset.iter().any(|c| !c.is_finite()) {
            return Err(("offset", String::from("must be finite")));
        }
        let file =
            std::fs::File::open(path).map_err(|e| ("stl", format!("{}: {e}", path.display())))?;
        TriangleMesh::read_stl(&mut std::io::BufReader::new(file), scale, offset)
            .map(Outline::Mesh)
            .map_err(|e| ("stl", format!("{}: {e}", path.display())))
    }

    /// A cylinder's outline, checked for the dimension of its base.
    fn cylinder(&self) -> Result<Outline, (&'static str, String)> {
        let (Some(radius), Some(base)) = (self.radius, &self.base) else {
            let field = if self.radius.is_some() {
                "base"
            } else {
                "radius"
            };
            return Err((
                field,
                String::from("a cylinder needs both `radius` and `base`"),
            ));
        };
        let d = base.dimension();
        let axis = match (self.axis, d) {
            (Some(a), _) => a,
            (None, 2) => AxisName::Y,
            (None, _) => {
                return Err((
                    "axis",
                    String::from("a 3D cylinder needs its `axis`: \"x\", \"y\" or \"z\""),
                ));
            }
        };
        let length = match (self.length, d) {
            (Some(_), 2) => {
                return Err((
                    "length",
                    String::from(
                        "a 2D cylinder is a circle across the x-z plane: it has no length",
                    ),
                ));
            }
            (Some(l), _) => l,
            (None, 2) => Real::INFINITY,
            (None, _) => return Err(("length", String::from("a 3D cylinder needs its `length`"))),
        };
        let outline = Outline::Cylinder {
            axis: axis.into(),
            base: base.clone(),
            radius,
            length,
        };
        // Checked now, for the base's dimension (a mismatch with the domain's is refused
        // by `Scenario::dimension`).
        let checked = match d {
            2 => outline.cylinder::<2>().map(|_| ()),
            _ => outline.cylinder::<3>().map(|_| ()),
        };
        let field = if d == 2 && axis != AxisName::Y {
            "axis"
        } else if !(radius.is_finite() && radius > 0.0) {
            "radius"
        } else if d == 3 && !(length.is_finite() && length > 0.0) {
            "length"
        } else {
            "base"
        };
        checked.map(|_| outline).map_err(|e| (field, e.to_string()))
    }
}

/// A side of a polyline, looking from its first point to its last.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SideName {
    /// To the left (above a polyline drawn left to right).
    Left,
    /// To the right.
    Right,
}

/// `[[wall]]`: a wall of boundary particles along an open polyline
/// (`sphwave::boundaries::Polyline`), `layers` thick on its dry side; fluid on the dry
/// side (not past its ends) is removed.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// Its name (for load probes; unique among bodies and walls).
    pub name: String,
    /// The points (x, z) (m).
    #[serde(deserialize_with = "points2")]
    pub points: Vec<[Real; 2]>,
    /// The fluid's side (default: the side of the first fluid block's centre).
    pub side: Option<SideName>,
    /// Its thickness in particle layers (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
}

/// A body's outline.
#[derive(Debug, Clone, PartialEq)]
pub enum Outline {
    /// The rectangle (in 3D the box) `min .. max` (m).
    Rectangle {
        /// The lower corner.
        min: Coordinates,
        /// The upper corner.
        max: Coordinates,
    },
    /// A simple polygon of the x-z plane (2D only).
    Polygon(Polygon),
    /// A closed triangle mesh (3D only).
    Mesh(TriangleMesh),
    /// A circular cylinder (`sphwave::boundaries::Cylinder`; in 2D a circle).
    Cylinder {
        /// Its axis.
        axis: Axis,
        /// The centre of its lower end cap (in 2D the circle's centre).
        base: Coordinates,
        /// Its radius (m).
        radius: Real,
        /// Its length along the axis (m; infinite in 2D).
        length: Real,
    },
}

impl Outline {
    /// The lower and upper corners of its bounding box.
    pub fn bounds(&self) -> (Vec<Real>, Vec<Real>) {
        match self {
            Self::Rectangle { min, max } => (min.as_slice().to_vec(), max.as_slice().to_vec()),
            Self::Polygon(p) => {
                let (lo, hi) = p.bounds();
                (vec![lo.x, lo.y], vec![hi.x, hi.y])
            }
            Self::Cylinder { base, .. } => match base.dimension() {
                2 => self.cylinder_bounds::<2>(),
                _ => self.cylinder_bounds::<3>(),
            },
            Self::Mesh(mesh) => {
                let (lo, hi) = mesh.bounds();
                (lo.as_slice().to_vec(), hi.as_slice().to_vec())
            }
        }
    }

    fn cylinder_bounds<const D: usize>(&self) -> (Vec<Real>, Vec<Real>) {
        match self.cylinder::<D>() {
            Ok(c) => {
                let (lo, hi) = c.bounds();
                (lo.as_slice().to_vec(), hi.as_slice().to_vec())
            }
            Err(_) => (vec![Real::NAN; D], vec![Real::NAN; D]),
        }
    }

    /// Its area in 2D (m^2), its volume in 3D (m^3).
    pub fn measure(&self) -> Real {
        match self {
            Self::Rectangle { min, max } => extent(min.as_slice(), max.as_slice()),
            Self::Polygon(p) => p.area(),
            Self::Cylinder {
                base,
                radius,
                length,
                ..
            } => {
                let area = std::f64::consts::PI as Real * radius * radius;
                if base.dimension() == 2 {
                    area
                } else {
                    area * length
                }
            }
            Self::Mesh(mesh) => mesh.volume(),
        }
    }

    /// The cylinder in `D` dimensions.
    ///
    /// # Errors
    /// Not a cylinder, or one that `Cylinder::new` refuses.
    pub fn cylinder<const D: usize>(&self) -> sphwave::core::Result<Cylinder<D>> {
        match self {
            Self::Cylinder {
                axis,
                base,
                radius,
                length,
            } => Cylinder::new(*axis, base.vector::<D>(), *radius, *length),
            _ => Err(sphwave::core::Error::InvalidGeometry {
                reason: String::from("this body is not a cylinder"),
            }),
        }
    }

    /// Whether a point lies strictly inside (fluid there is removed; boundary particles
    /// of the bed are not placed there).
    fn holds(&self, x: &[Real]) -> bool {
        match self {
            Self::Rectangle { min, max } => inside(x, min.as_slice(), max.as_slice(), &[]),
            Self::Polygon(p) => p.contains(&Vector2::new(x[0], x[x.len() - 1])),
            Self::Cylinder { .. } => match x.len() {
                2 => self
                    .cylinder::<2>()
                    .is_ok_and(|c| c.contains(&Vector2::new(x[0], x[1]))),
                _ => self
                    .cylinder::<3>()
                    .is_ok_and(|c| c.contains(&Vector::<3>::from_column_slice(x))),
            },
            Self::Mesh(mesh) => x.len() == 3 && mesh.contains(&Vector::<3>::from_column_slice(x)),
        }
    }
}

/// The folder of the scenario file at `path` (STL files are found from it).
fn folder_of(path: &str) -> std::path::PathBuf {
    std::path::Path::new(path).parent().map_or_else(
        || std::path::PathBuf::from("."),
        std::path::Path::to_path_buf,
    )
}

/// The product of a box's side lengths: its area in 2D, its volume in 3D.
fn extent(min: &[Real], max: &[Real]) -> Real {
    min.iter().zip(max).map(|(a, b)| (b - a).abs()).product()
}

/// A solitary-wave law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LawName {
    /// `sphwave::wavemakers::Rayleigh`, the paper's.
    Rayleigh,
    /// `sphwave::wavemakers::Goring1978`.
    Goring1978,
    /// `sphwave::wavemakers::KdV`.
    Kdv,
}

/// `[wave_maker]`: a piston paddle whose face stands at `x` at rest, `layers` particles
/// thick behind it, from the tank's bottom to `top`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaveMaker {
    /// The law.
    pub law: LawName,
    /// The wave height H (m).
    pub height: Real,
    /// The still depth d (m).
    pub depth: Real,
    /// When the stroke starts (s): the settling time.
    pub start: Real,
    /// The paddle face's x at rest (m).
    pub x: Real,
    /// The paddle's thickness in particle layers (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
    /// The paddle's top z (m; default: the tank's top).
    pub top: Option<Real>,
    /// The duration coefficient C_d of the stroke (default 1).
    #[serde(default = "defaults::one")]
    pub duration_coefficient: Real,
}

/// `[[gauge]]`: a free-surface gauge on the vertical line at `x` (in 3D at (x, y)).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Gauge {
    /// Its name (its CSV column).
    pub name: String,
    /// Its x (m).
    pub x: Real,
    /// Its y (m; 3D only; default: the middle of the tank's width, or the domain's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<Real>,
    /// The lowest z sampled (m; default: the domain's bottom).
    pub z_min: Option<Real>,
    /// The highest z sampled (m; default: the domain's top).
    pub z_max: Option<Real>,
}

/// `[[load]]`: a load probe on a body.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// Its name (the prefix of its CSV columns).
    pub name: String,
    /// The body's name: a `[[body]]`'s or a `[[wall]]`'s, or `"tank"` (the tank's walls)
    /// or `"wave_maker"` (the paddle), the two names no body or wall may take.
    pub body: String,
    /// The reference area A of C = F / (rho0 g A): m^2 in 2D, where F is per unit width
    /// (the paper's eq. 20); in 3D a volume (m^3), so that C stays dimensionless.
    pub area: Real,
    /// The point the moment is taken about (m; `[x, z]` or `[x, y, z]`): adds the
    /// columns `<name>_My` (2D, N m/m) or `_Mx`, `_My`, `_Mz` (3D, N m); none without.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moment_about: Option<Coordinates>,
}

/// How a pressure probe interpolates (`sphwave_outputs::kernel_samplers::Reconstruction`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ReconstructionChoice {
    /// First-order corrected (moving least squares): right on a wall's face.
    #[default]
    Linear,
    /// Shepard-normalised (zeroth order).
    Shepard,
}

/// `[[pressure]]`: a pressure probe at a point (`sphwave_outputs::pressure_probes::PressureProbe`); on a wall's
/// or the bed's face for the pressure on it.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Pressure {
    /// Its name (its CSV column).
    pub name: String,
    /// The point (x, z) or (x, y, z) (m).
    pub at: Coordinates,
    /// The interpolation (default `linear`).
    #[serde(default)]
    pub reconstruction: ReconstructionChoice,
}

/// `[[run_up]]`: a run-up probe (`sphwave_outputs::run_up_probes::RunUpProbe`): the highest z the water
/// reaches along a polyline on a boundary's face, the fluid on its left.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunUp {
    /// Its name (its CSV column).
    pub name: String,
    /// The polyline (x, z) (m; default: the bed's points, from the tank's left wall to
    /// its right wall).
    #[serde(
        default,
        deserialize_with = "optional_points",
        skip_serializing_if = "Option::is_none"
    )]
    pub points: Option<Vec<[Real; 2]>>,
    /// The thickness of the layer next to the polyline where the water is looked for
    /// (m; default 2 dp).
    pub layer: Option<Real>,
    /// The wet share at which the water counts as arrived (default 0.5).
    #[serde(default = "defaults::half")]
    pub threshold: Real,
}

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// The end time (s).
    pub t_end: Real,
    /// The gauge and load sampling interval (s; default 0.02).
    #[serde(default = "defaults::sample_interval")]
    pub sample_interval: Real,
    /// The interval between ParaView frames (s; default 0: only `frame_times`).
    #[serde(default)]
    pub frame_interval: Real,
    /// Extra frame times (s).
    #[serde(default)]
    pub frame_times: Vec<Real>,
    /// Load ranges are taken from this time on (s; default: the wave maker's start).
    pub ranges_from: Option<Real>,
}

/// 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset.min(text.len())).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before
        .rfind('\n')
        .map_or(before.len(), |n| before.len() - n - 1)
        + 1;
    (line, column)
}

/// Checks of values, each naming its field.
struct Checker<'a> {
    path: &'a str,
    text: &'a str,
}

impl Checker<'_> {
    /// The line of `key` in section `[section]` (the first after its header), if found.
    fn line_of(&self, field: &str) -> Option<usize> {
        let (section, key) = field.rsplit_once('.').unwrap_or(("", field));
        let section = section.split('[').next().unwrap_or("");
        let key = key.split('[').next().unwrap_or(key);
        let mut in_section = section.is_empty();
        for (n, line) in self.text.lines().enumerate() {
            let l = line.trim();
            if l.starts_with('[') {
                let name = l.trim_matches(|c| c == '[' || c == ']').trim();
                in_section = name == section;
                continue;
            }
            if in_section && l.split('=').next().map(str::trim) == Some(key) {
                return Some(n + 1);
            }
        }
        None
    }

    fn fail(&self, field: &str, value: impl std::fmt::Display, reason: &str) -> CliError {
        let path = match self.line_of(field) {
            Some(line) => format!("{}:{line}", self.path),
            None => self.path.to_owned(),
        };
        CliError::Invalid {
            path,
            field: field.to_owned(),
            value: value.to_string(),
            reason: reason.to_owned(),
        }
    }

    /// A name that becomes part of a file name or a CSV column: a file stem
    /// (`sphwave_outputs::output_folders::file_stem`: letters, digits, `.`, `_`, `-`).
    fn label(&self, field: &str, name: &str) -> Result<(), CliError> {
        match sphwave_outputs::output_folders::file_stem(name) {
            Ok(_) => Ok(()),
            Err(sphwave_outputs::Error::UnsafeFileName { name, reason }) => {
                Err(self.fail(field, format!("{name:?}"), &reason))
            }
            Err(e) => Err(self.fail(field, format!("{name:?}"), &e.to_string())),
        }
    }

    fn positive(&self, field: &str, v: Real) -> Result<Real, CliError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number above 0"))
        }
    }

    fn non_negative(&self, field: &str, v: Real) -> Result<Real, CliError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number, 0 or above"))
        }
    }

    fn finite(&self, field: &str, v: Real) -> Result<Real, CliError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }

    fn rectangle(&self, field: &str, min: &Coordinates, max: &Coordinates) -> Result<(), CliError> {
        for (lo, hi) in min.as_slice().iter().zip(max.as_slice()) {
            self.finite(&format!("{field}.min"), *lo)?;
            self.finite(&format!("{field}.max"), *hi)?;
            if !(hi > lo) {
                return Err(self.fail(
                    &format!("{field}.max"),
                    format!("{:?}", max.as_slice()),
                    "each coordinate of max must exceed that of min",
                ));
            }
        }
        Ok(())
    }
}

/// The distance, in dp, below which a fluid particle crowds a boundary particle and is
/// removed when a case is built: half the lattice spacing.
pub const CROWDING: Real = 0.5;

/// Removes the fluid particles nearer than `radius` to a boundary particle (cells of
/// size `radius`, so each fluid particle checks its 3^D neighbouring cells); returns
/// how many.
fn crowded_fluid_removed<const D: usize>(particles: &mut Particles<D>, radius: Real) -> usize {
    use std::collections::HashMap;
    let cell =
        |x: &Vector<D>| -> [i64; D] { std::array::from_fn(|a| (x[a] / radius).floor() as i64) };
    let mut boundary: HashMap<[i64; D], Vec<Vector<D>>> = HashMap::new();
    for (x, k) in particles.position.iter().zip(&particles.kind) {
        if *k != ParticleKind::Fluid {
            boundary.entry(cell(x)).or_default().push(*x);
        }
    }
    let neighbours = 3_usize.pow(D as u32);
    let crowded = |x: &Vector<D>| {
        let home = cell(x);
        (0..neighbours).any(|n| {
            let key: [i64; D] =
                std::array::from_fn(|a| home[a] + (n / 3_usize.pow(a as u32) % 3) as i64 - 1);
            boundary
                .get(&key)
                .is_some_and(|v| v.iter().any(|y| (y - x).norm() < radius))
        })
    };
    let keep: Vec<bool> = (0..particles.len())
        .map(|i| particles.kind[i] != ParticleKind::Fluid || !crowded(&particles.position[i]))
        .collect();
    particles.retain_indices(|i| keep[i])
}

/// Whether no boundary particle of `particles` stands within `spacing` of `x`: a
/// lattice point that a wall, the paddle or a body has not already claimed.
fn unclaimed<const D: usize>(particles: &Particles<D>, x: &Vector<D>, spacing: Real) -> bool {
    !particles
        .position
        .iter()
        .zip(&particles.kind)
        .any(|(y, k)| *k != ParticleKind::Fluid && (y - x).norm() < spacing)
}

/// Fixed boundary particles of `body` at `points` (lattice points of an outline, a
/// bed or a wall), density rho0 and mass rho0 dp^D.
fn fixed_at<const D: usize>(
    lattice: &sphwave::boundaries::Lattice,
    points: impl IntoIterator<Item = Vector<D>>,
    rho0: Real,
    body: BodyId,
) -> Particles<D> {
    let mass = lattice.particle_mass::<D>(rho0);
    let mut solid = Particles::new();
    for x in points {
        solid.push(
            x,
            Vector::<D>::zeros(),
            rho0,
            mass,
            ParticleKind::FixedBoundary,
            body,
        );
    }
    solid
}

fn v2(a: [Real; 2]) -> Vector2 {
    Vector2::new(a[0], a[1])
}

/// A point (x, z) of the x-z plane in `D` dimensions (y = 0 in 3D): the 2D-only
/// geometry (beds, walls, polygons) placed in the case's own vector type.
fn from_xz<const D: usize>(p: &Vector2) -> Vector<D> {
    from_xyz::<D>(p.x, 0.0, p.y)
}

/// The point (x, z) of the x-z plane that `x` stands over (its first and last
/// components).
fn planar<const D: usize>(x: &Vector<D>) -> Vector2 {
    Vector2::new(x[0], x[D - 1])
}

/// Whether `x` lies strictly inside the box `min .. max`, component by component.
/// Whether a point lies inside the box `min .. max`; along an axis marked in `periodic`
/// the box's start (the seam) counts as inside.
fn inside(x: &[Real], min: &[Real], max: &[Real], periodic: &[bool]) -> bool {
    (0..x.len().min(min.len()).min(max.len())).all(|a| {
        (x[a] > min[a] || (periodic.get(a) == Some(&true) && x[a] == min[a])) && x[a] < max[a]
    })
}

/// Whether two boxes overlap.
fn overlaps(a_min: &[Real], a_max: &[Real], b_min: &[Real], b_max: &[Real]) -> bool {
    (0..a_min.len()).all(|k| a_min[k] < b_max[k] && b_min[k] < a_max[k])
}

impl Scenario {
    /// Parses a scenario from TOML text; `path` names the file in errors.
    ///
    /// # Errors
    /// [`CliError::Parse`] with the line and column of the fault and what was expected.
    pub fn parse(text: &str, path: &str) -> Result<Self, CliError> {
        toml::from_str(text).map_err(|e| {
            let (line, column) = e.span().map_or((1, 1), |s| line_column(text, s.start));
            CliError::Parse {
                path: path.to_owned(),
                line,
                column,
                message: e.message().trim().to_owned(),
            }
        })
    }

    /// Reads and parses a scenario file.
    ///
    /// # Errors
    /// The file cannot be read, or [`Scenario::parse`] fails.
    pub fn read(path: impl AsRef<std::path::Path>) -> Result<Self, CliError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| sphwave::Error::io(path, e))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The scenario as TOML text.
    ///
    /// # Errors
    /// A value TOML cannot hold.
    pub fn to_toml(&self) -> Result<String, CliError> {
        toml::to_string_pretty(self).map_err(|e| CliError::Invalid {
            path: String::from("<scenario>"),
            field: String::from("(all)"),
            value: String::new(),
            reason: e.to_string(),
        })
    }

    /// The scenario's dimension: the length of its vectors (2: `[x, z]`; 3: `[x, y, z]`,
    /// z up), `domain.min` first, then the others in file order.
    ///
    /// # Errors
    /// [`CliError::Invalid`] naming the first vector whose length differs from
    /// `domain.min`'s, with its line.
    pub fn dimension(&self, path: &str, text: &str) -> Result<usize, CliError> {
        let mut vectors: Vec<(String, &Coordinates)> = vec![
            ("domain.min".into(), &self.domain.min),
            ("domain.max".into(), &self.domain.max),
        ];
        for (k, f) in self.fluid.iter().enumerate() {
            vectors.push((format!("fluid[{k}].min"), &f.min));
            vectors.push((format!("fluid[{k}].max"), &f.max));
        }
        if let Some(t) = &self.tank {
            vectors.push(("tank.min".into(), &t.min));
            vectors.push(("tank.max".into(), &t.max));
        }
        for (k, b) in self.body.iter().enumerate() {
            for (name, v) in [
                ("min", &b.min),
                ("max", &b.max),
                ("base", &b.base),
                ("offset", &b.offset),
            ] {
                if let Some(v) = v {
                    vectors.push((format!("body[{k}].{name}"), v));
                }
            }
        }
        for (k, p) in self.pressure.iter().enumerate() {
            vectors.push((format!("pressure[{k}].at"), &p.at));
        }
        for (k, l) in self.load.iter().enumerate() {
            if let Some(v) = &l.moment_about {
                vectors.push((format!("load[{k}].moment_about"), v));
            }
        }
        let d = self.domain.min.dimension();
        match vectors.iter().find(|(_, v)| v.dimension() != d) {
            None => Ok(d),
            Some((field, v)) => Err(Checker { path, text }.fail(
                field,
                format!("{:?}", v.as_slice()),
                &format!(
                    "{} components where domain.min has {d}: every vector of a scenario has the same length, 2 (x, z) in 2D or 3 (x, y, z) in 3D",
                    v.dimension()
                ),
            )),
        }
    }

    /// The thickness in particle layers of a wall given `given` layers (`None`: as many
    /// as fill the kernel support 2h, `Lattice::layers_covering`).
    pub fn wall_layers(&self, given: Option<usize>) -> usize {
        let parameters = self.parameters();
        given.unwrap_or_else(|| match self.domain.min.dimension() {
            3 => crate::cases::covering_wall_layers::<3>(&parameters),
            _ => crate::cases::covering_wall_layers::<2>(&parameters),
        })
    }

    /// The bed's body id: after every `[[body]]`'s.
    pub fn bed_body(&self) -> BodyId {
        BodyId(FIRST_BODY + self.body.len() as u32)
    }

    /// The body id of `[[wall]]` k (from 0): after the bed's.
    pub fn wall_body(&self, k: usize) -> BodyId {
        BodyId(FIRST_BODY + self.body.len() as u32 + 1 + k as u32)
    }

    /// Every wall's polyline, its fluid side given or taken from the first fluid
    /// block's centre.
    ///
    /// # Errors
    /// Why a wall's polyline is refused, or its side cannot be inferred: the field,
    /// the wall's name and the reason.
    pub fn walls(&self) -> Result<Vec<Polyline>, (&'static str, String, String)> {
        let centre = self.fluid.first().map(|f| {
            Vector2::new(
                0.5 * (f.min.x() + f.max.x()),
                0.5 * (f.min.vertical() + f.max.vertical()),
            )
        });
        self.wall
            .iter()
            .map(|w| {
                let points: Vec<Vector2> = w.points.iter().map(|&p| v2(p)).collect();
                let side = match w.side {
                    Some(SideName::Left) => Side::Left,
                    Some(SideName::Right) => Side::Right,
                    None => {
                        let probe = Polyline::new(points.clone(), Side::Left)
                            .map_err(|e| ("points", w.name.clone(), e.to_string()))?;
                        centre.and_then(|c| probe.side_of(&c)).ok_or((
                            "side",
                            w.name.clone(),
                            String::from(
                                "the first fluid block's centre lies on the wall's line; give `side`",
                            ),
                        ))?
                    }
                };
                Polyline::new(points, side).map_err(|e| ("points", w.name.clone(), e.to_string()))
            })
            .collect()
    }

    /// Every body's outline, in file order.
    ///
    /// # Errors
    /// [`CliError::Invalid`] for a body with neither or both of a rectangle and
    /// polygon, or an invalid polygon.
    pub fn outlines(&self, path: &str) -> Result<Vec<Outline>, CliError> {
        self.body
            .iter()
            .map(|b| {
                b.outline(&folder_of(path))
                    .map_err(|(field, reason)| CliError::Invalid {
                        path: path.to_owned(),
                        field: format!("body.{field}"),
                        value: b.name.clone(),
                        reason,
                    })
            })
            .collect()
    }

    /// A run-up probe's polyline: its own points, or the bed's between the tank's
    /// side walls (the domain's ends without a tank), its ends extended flat.
    ///
    /// # Errors
    /// Why there is none: no points and no bed, fewer than 2 points, or two
    /// consecutive points the same.
    pub fn run_up_points(&self, r: &RunUp) -> Result<Vec<Vector2>, String> {
        let points: Vec<Vector2> = match (&r.points, &self.bed) {
            (Some(points), _) => points.iter().map(|&p| v2(p)).collect(),
            (None, Some(b)) => {
                let bed = b.bed().map_err(|e| e.to_string())?;
                let (x0, x1) = self
                    .tank
                    .as_ref()
                    .map_or((self.domain.min.x(), self.domain.max.x()), |t| {
                        (t.min.x(), t.max.x())
                    });
                let mut line = vec![Vector2::new(x0, bed.height_at(x0))];
                line.extend(bed.points().iter().filter(|p| p.x > x0 && p.x < x1));
                line.push(Vector2::new(x1, bed.height_at(x1)));
                line
            }
            (None, None) => {
                return Err(String::from(
                    "a run-up probe needs `points`, or a [bed] to run along",
                ));
            }
        };
        sphwave_outputs::run_up_probes::RunUpProbe::new(points.clone(), 1.0, 1.0)
            .map_err(|e| e.to_string())?;
        Ok(points)
    }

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

    /// The wave maker's law.
    ///
    /// # Errors
    /// The law refuses its height, depth or duration coefficient.
    pub fn law(&self, w: &WaveMaker) -> sphwave::core::Result<WaveLaw> {
        let (h, d, g, cd) = (
            w.height,
            w.depth,
            self.physics.gravity,
            w.duration_coefficient,
        );
        Ok(match w.law {
            LawName::Rayleigh => {
                WaveLaw::Rayleigh(Rayleigh::with_duration_coefficient(h, d, g, cd)?)
            }
            LawName::Goring1978 => {
                WaveLaw::Goring1978(Goring1978::with_duration_coefficient(h, d, g, cd)?)
            }
            LawName::Kdv => WaveLaw::KdV(KdV::with_duration_coefficient(h, d, g, cd)?),
        })
    }

    /// The paddle's vertical span (m): from the tank's floor (the domain's bottom without
    /// a tank) to its `top` (default: the tank's top, or the domain's).
    pub fn paddle_span(&self, w: &WaveMaker) -> (Real, Real) {
        let bottom = self
            .tank
            .as_ref()
            .map_or(self.domain.min.vertical(), |t| t.min.vertical());
        let top = w.top.unwrap_or(
            self.tank
                .as_ref()
                .map_or(self.domain.max.vertical(), |t| t.max.vertical()),
        );
        (bottom, top)
    }

    /// Refuses what a `d`-dimensional scenario cannot hold: in 3D a bed, walls,
    /// polygonal bodies and run-up probes (x-z plane geometry, 2D only for now); in 2D
    /// the tank faces `front` and `back` and a gauge's `y`.
    fn refuse_features_of_the_other_dimension(
        &self,
        c: &Checker,
        d: usize,
    ) -> Result<(), CliError> {
        if d == 3 {
            let only_2d = "a 2D feature (x-z plane geometry): a 3D scenario cannot hold it yet";
            if let Some(b) = &self.bed {
                return Err(c.fail("bed.points", format!("{:?}", b.points), only_2d));
            }
            if let Some(w) = self.wall.first() {
                return Err(c.fail("wall.points", &w.name, only_2d));
            }
            if let Some(b) = self.body.iter().find(|b| b.points.is_some()) {
                return Err(c.fail(
                    "body.points",
                    &b.name,
                    &format!("{only_2d}; give a box by `min` and `max`"),
                ));
            }
            if let Some(r) = self.run_up.first() {
                return Err(c.fail("run_up.name", &r.name, only_2d));
            }
        } else {
            let only_3d = "a 3D feature: a 2D scenario (vectors [x, z]) has no y";
            if let Some(t) = &self.tank
                && let Some(f) = t
                    .open
                    .iter()
                    .find(|f| matches!(f, Face::Front | Face::Back))
            {
                return Err(c.fail("tank.open", format!("{f:?}").to_lowercase(), only_3d));
            }
            if let Some(g) = self.gauge.iter().find(|g| g.y.is_some()) {
                return Err(c.fail("gauge.y", &g.name, only_3d));
            }
            if let Some(b) = self.body.iter().find(|b| b.stl.is_some()) {
                return Err(c.fail("body.stl", &b.name, only_3d));
            }
        }
        Ok(())
    }

    /// Whether each axis of a `D`-dimensional case is periodic (`domain.periodic`).
    pub fn periodic_axes<const D: usize>(&self) -> [bool; D] {
        std::array::from_fn(|a| {
            self.domain
                .periodic
                .iter()
                .any(|&axis| axis_index(axis, D) == Some(a))
        })
    }

    /// The periodic axes of a `d`-dimensional file, checked: an axis the dimension has,
    /// and a period whose ends are whole numbers of dp.
    fn periodic_in(&self, c: &Checker<'_>, d: usize) -> Result<Vec<bool>, CliError> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let mut periodic = vec![false; d];
        for &axis in &self.domain.periodic {
            let name = format!("{axis:?}").to_lowercase();
            let Some(a) = axis_index(axis, d) else {
                return Err(c.fail(
                    "domain.periodic",
                    name,
                    "a 2D scenario has no y axis (its vectors are x, z)",
                ));
            };
            for v in [dmin[a], dmax[a]] {
                let cells = v / self.physics.dp;
                if (cells - cells.round()).abs() > 1e-6 {
                    return Err(c.fail(
                        "domain.periodic",
                        &name,
                        &format!(
                            "along a periodic axis the domain's ends must be whole numbers of dp, so that the lattice fills the period evenly: {v} m is {cells} dp"
                        ),
                    ));
                }
            }
            periodic[a] = true;
        }
        Ok(periodic)
    }

    /// Checks every value; `path` names the file in errors. Nothing is built.
    ///
    /// # Errors
    /// [`CliError::Invalid`] naming the first field at fault, its line and why.
    pub fn validate(&self, path: &str, text: &str) -> Result<(), CliError> {
        let c = Checker { path, text };
        let d = self.dimension(path, text)?;
        self.refuse_features_of_the_other_dimension(&c, d)?;
        c.label("name", &self.name)?;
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
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let z = d - 1;
        c.rectangle("domain", &self.domain.min, &self.domain.max)?;
        let periodic = self.periodic_in(&c, d)?;
        if self.fluid.is_empty() {
            return Err(c.fail(
                "fluid",
                "[]",
                "a scenario needs at least one [[fluid]] block",
            ));
        }
        let mut particles = 0.0;
        for (k, f) in self.fluid.iter().enumerate() {
            let name = format!("fluid[{k}]");
            c.rectangle(&name, &f.min, &f.max)?;
            let (lo, hi) = (f.min.as_slice(), f.max.as_slice());
            if !(0..d).all(|a| lo[a] >= dmin[a] && hi[a] <= dmax[a]) {
                return Err(c.fail(
                    &format!("{name}.max"),
                    format!("{lo:?} .. {hi:?}"),
                    "the fluid block lies (partly) outside the domain",
                ));
            }
            if let Some(level) = f.level {
                c.finite(&format!("{name}.level"), level)?;
            }
            particles += extent(lo, hi) / ph.dp.powi(d as i32);
        }
        if let Some(t) = &self.tank {
            c.rectangle("tank", &t.min, &t.max)?;
            if let Some(l) = t.layers
                && (l == 0 || l > 10)
            {
                return Err(c.fail("tank.layers", l, "must be 1 to 10"));
            }
            let layers = self.wall_layers(t.layers);
            let th = layers as Real * ph.dp;
            let (lo, hi) = (t.min.as_slice(), t.max.as_slice());
            let spans = |a: usize| {
                let tolerance = 1e-9 * (dmax[a] - dmin[a]);
                (lo[a] - dmin[a]).abs() <= tolerance && (hi[a] - dmax[a]).abs() <= tolerance
            };
            if let Some(a) = (0..d).find(|&a| periodic[a] && !spans(a)) {
                return Err(c.fail(
                    "tank.max",
                    format!("{lo:?} .. {hi:?}"),
                    &format!(
                        "along the periodic axis {} the tank spans the domain's period exactly ({} .. {} m), with no walls across it",
                        ["x", "y", "z"][if d == 2 && a == 1 { 2 } else { a }],
                        dmin[a],
                        dmax[a]
                    ),
                ));
            }
            if !((0..d).all(|a| periodic[a] || lo[a] - th >= dmin[a])
                && (0..z).all(|a| periodic[a] || hi[a] + th <= dmax[a])
                && hi[z] <= dmax[z])
            {
                return Err(c.fail(
                    "tank.max",
                    format!("{lo:?} .. {hi:?}"),
                    "the tank and its walls must lie inside the domain",
                ));
            }
            // Its faces' area (in 2D their length), layers deep.
            let faces: Real = (0..d).map(|a| 2.0 * extent(lo, hi) / (hi[a] - lo[a])).sum();
            particles += faces * layers as Real / ph.dp.powi(z as i32);
        }
        let mut outlines = Vec::with_capacity(self.body.len());
        for (k, b) in self.body.iter().enumerate() {
            let outline = b
                .outline(&folder_of(path))
                .map_err(|(field, reason)| c.fail(&format!("body.{field}"), &b.name, &reason))?;
            if let Outline::Rectangle { min, max } = &outline {
                c.rectangle(&format!("body[{k}]"), min, max)?;
            }
            b.floating_fields(d)
                .map_err(|(field, reason)| c.fail(&format!("body.{field}"), &b.name, &reason))?;
            if b.floating && !self.domain.periodic.is_empty() {
                return Err(c.fail(
                    "body.floating",
                    &b.name,
                    "floating bodies are not supported across periodic boundaries",
                ));
            }
            particles += outline.measure() / ph.dp.powi(d as i32);
            outlines.push(outline);
        }
        if let Some(b) = &self.bed {
            particles +=
                self.wall_layers(b.layers) as Real * 2.0 * (dmax[0] - dmin[0]).abs() / ph.dp;
        }
        if let Some(w) = &self.wave_maker {
            // A plane across the domain, layers deep.
            let across = extent(&dmin[1..], &dmax[1..]);
            particles += self.wall_layers(w.layers) as Real * across / ph.dp.powi(z as i32);
        }
        if !(particles <= MAX_PARTICLES) {
            return Err(c.fail(
                "physics.dp",
                ph.dp,
                &format!("this dp would make about {particles:.3e} particles, more than the {MAX_PARTICLES:.0e} allowed"),
            ));
        }
        let mut names = std::collections::HashSet::new();
        for (b, outline) in self.body.iter().zip(&outlines) {
            if !names.insert(b.name.as_str()) {
                return Err(c.fail("body.name", &b.name, "two bodies share this name"));
            }
            if [RESERVED_TANK, RESERVED_WAVE_MAKER].contains(&b.name.as_str()) {
                return Err(c.fail(
                    "body.name",
                    &b.name,
                    "a reserved name (a load probe's name for the tank or the paddle)",
                ));
            }
            let (lo, hi) = outline.bounds();
            if !(0..d).all(|a| lo[a] >= dmin[a] && hi[a] <= dmax[a]) {
                let field = match outline {
                    Outline::Polygon(_) => "body.points",
                    Outline::Mesh(_) => "body.stl",
                    Outline::Cylinder { .. } => "body.base",
                    Outline::Rectangle { .. } => "body.max",
                };
                return Err(c.fail(
                    field,
                    format!("{lo:?} .. {hi:?}"),
                    &format!("body `{}` lies (partly) outside the domain", b.name),
                ));
            }
        }
        let walls = self
            .walls()
            .map_err(|(field, name, reason)| c.fail(&format!("wall.{field}"), name, &reason))?;
        for (w, line) in self.wall.iter().zip(&walls) {
            if !names.insert(w.name.as_str()) {
                return Err(c.fail("wall.name", &w.name, "a body or another wall has this name"));
            }
            if [RESERVED_TANK, RESERVED_WAVE_MAKER].contains(&w.name.as_str()) {
                return Err(c.fail(
                    "wall.name",
                    &w.name,
                    "a reserved name (a load probe's name for the tank or the paddle)",
                ));
            }
            if let Some(l) = w.layers
                && (l == 0 || l > 10)
            {
                return Err(c.fail("wall.layers", l, "must be 1 to 10"));
            }
            let (lo, hi) = line.bounds();
            if !(lo.x >= dmin[0] && lo.y >= dmin[1] && hi.x <= dmax[0] && hi.y <= dmax[1]) {
                return Err(c.fail(
                    "wall.points",
                    format!("{:?}", w.points),
                    &format!("wall `{}` lies (partly) outside the domain", w.name),
                ));
            }
        }
        if let Some(b) = &self.bed {
            let bed = b
                .bed()
                .map_err(|e| c.fail("bed.points", format!("{:?}", b.points), &e.to_string()))?;
            if let Some(l) = b.layers
                && (l == 0 || l > 10)
            {
                return Err(c.fail("bed.layers", l, "must be 1 to 10"));
            }
            let (lo, hi) = self
                .tank
                .as_ref()
                .map_or((dmin[1], dmax[1]), |t| (t.min.vertical(), t.max.vertical()));
            if let Some(p) = bed.points().iter().find(|p| p.y < lo || p.y > hi) {
                return Err(c.fail(
                    "bed.points",
                    format!("[{}, {}]", p.x, p.y),
                    &format!(
                        "the bed must lie between the tank's floor and top (z = {lo} .. {hi})"
                    ),
                ));
            }
        }
        if let Some(w) = &self.wave_maker {
            c.positive("wave_maker.height", w.height)?;
            c.positive("wave_maker.depth", w.depth)?;
            c.non_negative("wave_maker.start", w.start)?;
            c.finite("wave_maker.x", w.x)?;
            c.positive("wave_maker.duration_coefficient", w.duration_coefficient)?;
            let ratio = w.height / w.depth;
            if ratio > MAX_WAVE_RATIO {
                return Err(c.fail(
                    "wave_maker.height",
                    w.height,
                    &format!("H/d = {ratio:.3} is above the solitary-wave limit of about {MAX_WAVE_RATIO}"),
                ));
            }
            if let Some(l) = w.layers
                && (l == 0 || l > 10)
            {
                return Err(c.fail("wave_maker.layers", l, "must be 1 to 10"));
            }
            let law = self
                .law(w)
                .map_err(|e| c.fail("wave_maker.height", w.height, &e.to_string()))?;
            let th = self.wall_layers(w.layers) as Real * ph.dp;
            if w.x - th < dmin[0] {
                return Err(c.fail("wave_maker.x", w.x, "the paddle lies outside the domain"));
            }
            let h = if d == 3 {
                self.parameters().smoothing_length::<3>()
            } else {
                self.parameters().smoothing_length::<2>()
            }
            .unwrap_or(ph.dp);
            let reach = [w.x - th, w.x + law.stroke() + 2.0 * h];
            let (bottom, top) = self.paddle_span(w);
            if !(top > bottom && top <= dmax[z]) {
                return Err(c.fail(
                    "wave_maker.top",
                    top,
                    "the paddle's top must lie above the bottom and inside the domain",
                ));
            }
            for (b, outline) in self.body.iter().zip(&outlines) {
                let (lo, hi) = outline.bounds();
                // The stroke's box: its x, the whole width (3D), bottom to top.
                let mut sweep = (dmin.to_vec(), dmax.to_vec());
                (sweep.0[0], sweep.1[0], sweep.0[z], sweep.1[z]) =
                    (reach[0], reach[1], bottom, top);
                if overlaps(&sweep.0, &sweep.1, &lo, &hi) {
                    return Err(c.fail(
                        "wave_maker.x",
                        w.x,
                        &format!(
                            "body `{}` stands within the paddle's stroke ({:.3} m, to x = {:.3} m with 2h)",
                            b.name,
                            law.stroke(),
                            reach[1]
                        ),
                    ));
                }
            }
        }
        for g in &self.gauge {
            c.label("gauge.name", &g.name)?;
            c.finite("gauge.x", g.x)?;
            if !inside(&[g.x], &dmin[..1], &dmax[..1], &periodic[..1]) {
                return Err(c.fail("gauge.x", g.x, "the gauge lies outside the domain"));
            }
            if let Some(y) = g.y
                && !inside(&[y], &dmin[1..2], &dmax[1..2], &periodic[1..2])
            {
                return Err(c.fail("gauge.y", y, "the gauge lies outside the domain"));
            }
            let (lo, hi) = (g.z_min.unwrap_or(dmin[z]), g.z_max.unwrap_or(dmax[z]));
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return Err(c.fail("gauge.z_max", hi, "z_max must be finite and above z_min"));
            }
        }
        for l in &self.load {
            c.label("load.name", &l.name)?;
            c.positive("load.area", l.area)?;
            if let Some(p) = &l.moment_about {
                for v in p.as_slice() {
                    c.finite("load.moment_about", *v)?;
                }
            }
            if self.load_target(&l.body).is_none() {
                let reason = match l.body.as_str() {
                    "tank" => "the scenario has no [tank]",
                    "wave_maker" => "the scenario has no [wave_maker]",
                    _ => {
                        "no [[body]] or [[wall]] has this name (nor is it \"tank\" or \"wave_maker\")"
                    }
                };
                return Err(c.fail("load.body", &l.body, reason));
            }
        }
        for p in &self.pressure {
            c.label("pressure.name", &p.name)?;
            if !inside(p.at.as_slice(), dmin, dmax, &periodic) {
                return Err(c.fail(
                    "pressure.at",
                    format!("{:?}", p.at.as_slice()),
                    "the pressure probe lies outside the domain",
                ));
            }
        }
        for r in &self.run_up {
            c.label("run_up.name", &r.name)?;
            let points = self
                .run_up_points(r)
                .map_err(|reason| c.fail("run_up.points", &r.name, &reason))?;
            if let Some(p) = points
                .iter()
                .find(|p| !inside(&[p.x, p.y], dmin, dmax, &periodic))
            {
                return Err(c.fail(
                    "run_up.points",
                    format!("[{}, {}]", p.x, p.y),
                    "the run-up probe's point lies outside the domain",
                ));
            }
            if let Some(layer) = r.layer {
                c.positive("run_up.layer", layer)?;
            }
            if !(r.threshold > 0.0 && r.threshold <= 1.0) {
                return Err(c.fail(
                    "run_up.threshold",
                    r.threshold,
                    "the wet share must be in (0, 1]",
                ));
            }
        }
        for (field, names) in [
            (
                "gauge.name",
                self.gauge.iter().map(|g| &g.name).collect::<Vec<_>>(),
            ),
            (
                "pressure.name",
                self.pressure.iter().map(|p| &p.name).collect(),
            ),
            ("run_up.name", self.run_up.iter().map(|r| &r.name).collect()),
        ] {
            let mut seen = std::collections::HashSet::new();
            if let Some(twice) = names.into_iter().find(|n| !seen.insert(n.as_str())) {
                return Err(c.fail(
                    field,
                    twice,
                    "two probes of a kind share this name (a CSV column)",
                ));
            }
        }
        let o = &self.output;
        c.positive("output.t_end", o.t_end)?;
        c.non_negative("output.sample_interval", o.sample_interval)?;
        c.non_negative("output.frame_interval", o.frame_interval)?;
        for t in &o.frame_times {
            c.non_negative("output.frame_times", *t)?;
        }
        if o.frame_interval > 0.0 && o.t_end / o.frame_interval > 1e5 {
            return Err(c.fail(
                "output.frame_interval",
                o.frame_interval,
                "more than 100,000 frames",
            ));
        }
        if let Some(t) = o.ranges_from {
            c.non_negative("output.ranges_from", t)?;
        }
        self.parameters().validate()?;
        Ok(())
    }

    /// Validates a 2D scenario, then builds its particles and the [`Case`]
    /// ([`Scenario::build_in`] with D = 2).
    ///
    /// # Errors
    /// [`Scenario::build_in`]'s, and a 3D scenario, which names its first vector.
    pub fn build(&self, path: &str, text: &str) -> Result<Case, CliError> {
        self.build_in::<2>(path, text)
    }

    /// Validates the scenario, then builds its particles and the [`Case`] in `D`
    /// dimensions, which must be the file's ([`Scenario::dimension`]).
    ///
    /// The particles, in this order: the fluid blocks on the lattice of spacing dp (less
    /// the points inside bodies and behind the paddle's face), hydrostatic; the tank
    /// walls; the paddle; the bodies, each with the hydrostatic density of the highest
    /// still-water level; the bed and the walls (2D).
    ///
    /// # Errors
    /// [`Scenario::validate`]'s, a file of another dimension, or the builders'.
    pub fn build_in<const D: usize>(&self, path: &str, text: &str) -> Result<Case<D>, CliError> {
        if self.dimension(path, text)? != D {
            return Err(Checker { path, text }.fail(
                "domain.min",
                format!("{:?}", self.domain.min.as_slice()),
                &format!(
                    "a {}D scenario, built as a {D}D case (`sphwave` chooses from the vectors' length)",
                    self.domain.min.dimension()
                ),
            ));
        }
        self.validate(path, text)?;
        let parameters = self.parameters();
        let dp = parameters.dp;
        let lattice = start_lattice::<D>(&parameters, self.physics.kernel)?;
        let outlines = self.outlines(path)?;
        let planar = self.planar_boundaries(path)?;
        let (fluid, eos, level) = self.fluid_in::<D>(path, &lattice, &outlines, &planar)?;
        let mut particles = fluid;
        let mut shapes = Vec::new();
        let pistons = self.solid_boundaries(
            &lattice,
            &eos,
            level,
            &outlines,
            &mut particles,
            &mut shapes,
        )?;
        self.planar_boundaries_placed(
            &lattice,
            &eos,
            level,
            &outlines,
            &planar,
            &mut particles,
            &mut shapes,
        )?;
        let floating = self.floating_specs(path, &mut particles)?;
        // A fluid particle crowding a boundary particle (a lattice point both claim on
        // an outline, or an off-lattice shape) is removed; ids keep their values (gaps
        // are allowed, as where bodies cut the fluid blocks).
        let crowded = crowded_fluid_removed(&mut particles, CROWDING * dp);
        let (dmin, dmax) = (self.domain.min.vector::<D>(), self.domain.max.vector::<D>());
        let o = &self.output;
        Ok(Case {
            name: self.name.clone(),
            particles,
            parameters,
            domain: (dmin, dmax),
            periodic: self.periodic_axes::<D>(),
            physics: Physics {
                kernel: self.physics.kernel,
                viscosity: self.physics.viscosity,
                diffusion: self.physics.diffusion,
                integrator: self.physics.integrator,
                boundary: self.physics.boundary,
                boundary_velocity: self.physics.boundary_velocity,
            },
            shapes,
            pistons,
            floating,
            gauges: self.gauge_specs::<D>(),
            probes: self.load_probes(),
            crowded,
            pressures: self.pressure_specs::<D>(),
            run_ups: self.run_up_specs(path, dp)?,
            output: OutputSpec {
                t_end: o.t_end,
                sample_interval: o.sample_interval,
                frame_interval: o.frame_interval,
                frame_times: o.frame_times.clone(),
                ranges_from: o
                    .ranges_from
                    .unwrap_or(self.wave_maker.as_ref().map_or(0.0, |w| w.start)),
            },
        })
    }

    /// The floating bodies: their particles made `ParticleKind::FloatingBoundary`, their
    /// mass properties from those particles and the scenario's fields.
    fn floating_specs<const D: usize>(
        &self,
        path: &str,
        particles: &mut Particles<D>,
    ) -> Result<Vec<FloatingSpec>, CliError> {
        let mut specs = Vec::new();
        for (k, b) in self.body.iter().enumerate() {
            let invalid = |(field, reason): (&str, String)| CliError::Invalid {
                path: path.to_owned(),
                field: format!("body.{field}"),
                value: b.name.clone(),
                reason,
            };
            let Some(fields) = b.floating_fields(D).map_err(invalid)? else {
                continue;
            };
            let id = BodyId(FIRST_BODY + k as u32);
            for i in 0..particles.len() {
                if particles.body[i] == id {
                    particles.kind[i] = ParticleKind::FloatingBoundary;
                }
            }
            let dp = self.physics.dp;
            let mut body =
                FloatingBody::from_particles(particles, id, fields.mass, dp, fields.constraints)
                    .map_err(|e| invalid(("floating", e.to_string())))?;
            if let Some(c) = &fields.centre {
                body = body.with_centre(c.vector::<D>());
            }
            if let Some(inertia) = fields.inertia {
                body = body
                    .with_inertia::<D>(inertia)
                    .map_err(|e| invalid(("inertia", e.to_string())))?;
            }
            specs.push(FloatingSpec {
                name: b.name.clone(),
                body,
            });
        }
        Ok(specs)
    }

    /// The bed and the walls (2D only; none in 3D, where validation refuses them).
    fn planar_boundaries(&self, path: &str) -> Result<(Option<Bed>, Vec<Polyline>), CliError> {
        let bed = match &self.bed {
            Some(b) => Some(b.bed()?),
            None => None,
        };
        let walls = self
            .walls()
            .map_err(|(field, value, reason)| CliError::Invalid {
                path: path.to_owned(),
                field: format!("wall.{field}"),
                value,
                reason,
            })?;
        Ok((bed, walls))
    }

    /// The fluid blocks on the lattice, less the points behind the paddle, inside bodies,
    /// below the bed and on the walls' dry side, in hydrostatic balance with the c0 the
    /// run will derive from their depth; with that equation of state and the highest
    /// still-water level.
    fn fluid_in<const D: usize>(
        &self,
        path: &str,
        lattice: &sphwave::boundaries::Lattice,
        outlines: &[Outline],
        (bed, walls): &(Option<Bed>, Vec<Polyline>),
    ) -> Result<(Particles<D>, Tait, Real), CliError> {
        let parameters = self.parameters();
        let (dp, g) = (parameters.dp, parameters.gravity);
        let levels: Vec<Real> = self
            .fluid
            .iter()
            .map(|f| f.level.unwrap_or(f.max.vertical()))
            .collect();
        let level = levels.iter().copied().fold(Real::NEG_INFINITY, Real::max);
        // The EOS of the initial densities, with the c0 the simulation will derive.
        let mut fluid = Particles::<D>::new();
        let provisional = Tait::new(parameters.rho0, 1.0)?;
        for (f, l) in self.fluid.iter().zip(&levels) {
            let block = lattice.fluid_block(
                f.min.vector::<D>(),
                f.max.vector::<D>(),
                *l,
                g,
                &provisional,
                FLUID,
            )?;
            fluid.append(&block);
        }
        let paddle_x = self.wave_maker.as_ref().map(|w| w.x);
        fluid.retain_by_position(|x| {
            paddle_x.is_none_or(|px| x[0] > px)
                && !outlines.iter().any(|o| o.holds(x.as_slice()))
                && !bed.as_ref().is_some_and(|b| b.is_below(&planar(x)))
                && !walls.iter().any(|w| w.is_dry(&planar(x)))
        });
        if fluid.is_empty() {
            return Err(CliError::Invalid {
                path: path.to_owned(),
                field: String::from("fluid"),
                value: String::new(),
                reason: String::from("no fluid particle is left outside the bodies and the paddle"),
            });
        }
        let zs = fluid.position.iter().map(|x| x[D - 1]);
        let (zlo, zhi) = zs.fold((Real::INFINITY, Real::NEG_INFINITY), |(a, b), z| {
            (a.min(z), b.max(z))
        });
        let c0 = parameters.reference_sound_speed(zhi - zlo + dp)?;
        let eos = Tait::new(parameters.rho0, c0)?;
        for (f, l) in self.fluid.iter().zip(&levels) {
            let lo: Vec<Real> = f.min.as_slice().iter().map(|v| v - 1e-12).collect();
            let hi: Vec<Real> = f.max.as_slice().iter().map(|v| v + 1e-12).collect();
            for i in 0..fluid.len() {
                if inside(fluid.position[i].as_slice(), &lo, &hi, &[]) {
                    let (rho, mass) =
                        lattice.hydrostatic_state::<D, _>(&eos, g, *l, fluid.position[i][D - 1])?;
                    fluid.density[i] = rho;
                    fluid.mass[i] = mass;
                    fluid.pressure[i] = eos.pressure(rho);
                }
            }
        }
        Ok((fluid, eos, level))
    }

    /// Appends the tank's walls, the paddle and the bodies, with their shapes; returns
    /// the wave maker.
    fn solid_boundaries<const D: usize>(
        &self,
        lattice: &sphwave::boundaries::Lattice,
        eos: &Tait,
        level: Real,
        outlines: &[Outline],
        particles: &mut Particles<D>,
        shapes: &mut Vec<BodyShape<D>>,
    ) -> Result<Vec<PistonSpec>, CliError> {
        let (dp, g) = (self.physics.dp, self.physics.gravity);
        let rho0 = eos.reference_density();
        if let Some(t) = &self.tank {
            let (min, max) = (t.min.vector::<D>(), t.max.vector::<D>());
            // Along a periodic axis the tank has no faces: its ghost nodes are mirrored
            // across the others only, as by a container far wider there.
            let periodic = self.periodic_axes::<D>();
            let wide = |a: usize| {
                if periodic[a] {
                    1e3 * (max[a] - min[a])
                } else {
                    0.0
                }
            };
            shapes.push(BodyShape {
                body: WALLS,
                shape: BoundaryShape::Container {
                    min: Vector::<D>::from_fn(|a, _| min[a] - wide(a)),
                    max: Vector::<D>::from_fn(|a, _| max[a] + wide(a)),
                },
            });
            let across_period = |f: Face| {
                let axis = match f {
                    Face::Left | Face::Right => AxisName::X,
                    Face::Front | Face::Back => AxisName::Y,
                    Face::Bottom | Face::Top => AxisName::Z,
                };
                self.domain.periodic.contains(&axis)
            };
            // A bed replaces the floor.
            let open = |f: Face| {
                t.open.contains(&f) || across_period(f) || (f == Face::Bottom && self.bed.is_some())
            };
            let (front, back) = if D == 3 {
                (Face::Front, Face::Back)
            } else {
                (Face::Bottom, Face::Top)
            };
            let faces = TankFaces {
                lower: [!open(Face::Left), !open(front), !open(Face::Bottom)],
                upper: [!open(Face::Right), !open(back), !open(Face::Top)],
            };
            let layers = self.wall_layers(t.layers);
            let mut walls = lattice.tank_walls(min, max, layers, faces, rho0, WALLS);
            lattice.set_hydrostatic(&mut walls, eos, g, level)?;
            particles.append(&walls);
        }
        let mut pistons = Vec::new();
        if let Some(w) = &self.wave_maker {
            let th = self.wall_layers(w.layers) as Real * dp;
            let (bottom, top) = self.paddle_span(w);
            // Across the tank's width in 3D (the domain's without a tank).
            let (y0, y1) = match (&self.tank, D) {
                (_, 2) => (0.0, 0.0),
                (Some(t), _) => (t.min.as_slice()[1], t.max.as_slice()[1]),
                (None, _) => (self.domain.min.as_slice()[1], self.domain.max.as_slice()[1]),
            };
            let mut paddle = lattice.solid_box(
                from_xyz::<D>(w.x - th, y0, bottom),
                from_xyz::<D>(w.x, y1, top),
                ParticleKind::MovingBoundary,
                rho0,
                PADDLE,
            );
            lattice.set_hydrostatic(&mut paddle, eos, g, level)?;
            particles.append(&paddle);
            shapes.push(BodyShape {
                body: PADDLE,
                shape: BoundaryShape::HalfSpace {
                    point: from_xyz::<D>(w.x, y0, bottom),
                    normal: from_xyz::<D>(1.0, 0.0, 0.0),
                },
            });
            pistons.push(PistonSpec {
                body: PADDLE,
                law: self.law(w)?,
                start: w.start,
                x: w.x,
            });
        }
        for (k, outline) in outlines.iter().enumerate() {
            let id = BodyId(FIRST_BODY + k as u32);
            let (mut body, shape) = match outline {
                Outline::Rectangle { min, max } => {
                    let (min, max) = (min.vector::<D>(), max.vector::<D>());
                    (
                        lattice.solid_box(min, max, ParticleKind::FixedBoundary, rho0, id),
                        BoundaryShape::Solid { min, max },
                    )
                }
                Outline::Polygon(polygon) => (
                    fixed_at(
                        lattice,
                        polygon
                            .lattice_points(lattice, None)
                            .iter()
                            .map(from_xz::<D>),
                        rho0,
                        id,
                    ),
                    BoundaryShape::Polygon(polygon.clone()),
                ),
                Outline::Cylinder { .. } => {
                    let cylinder = outline.cylinder::<D>()?;
                    (
                        fixed_at(lattice, cylinder.lattice_points(lattice), rho0, id),
                        BoundaryShape::Cylinder(cylinder),
                    )
                }
                // 3D only (refused in 2D by `refuse_features_of_the_other_dimension`).
                Outline::Mesh(mesh) => (
                    fixed_at(
                        lattice,
                        mesh.lattice_points(lattice)
                            .iter()
                            .map(|x| Vector::<D>::from_fn(|a, _| x[a])),
                        rho0,
                        id,
                    ),
                    BoundaryShape::Mesh(mesh.clone()),
                ),
            };
            shapes.push(BodyShape { body: id, shape });
            lattice.set_hydrostatic(&mut body, eos, g, level)?;
            particles.append(&body);
        }
        Ok(pistons)
    }

    /// Appends the bed's and the walls' particles, with their shapes (2D only).
    #[allow(clippy::too_many_arguments)]
    fn planar_boundaries_placed<const D: usize>(
        &self,
        lattice: &sphwave::boundaries::Lattice,
        eos: &Tait,
        level: Real,
        outlines: &[Outline],
        (bed, walls): &(Option<Bed>, Vec<Polyline>),
        particles: &mut Particles<D>,
        shapes: &mut Vec<BodyShape<D>>,
    ) -> Result<(), CliError> {
        let (dp, g) = (self.physics.dp, self.physics.gravity);
        let rho0 = eos.reference_density();
        if let (Some(b), Some(section)) = (bed, &self.bed) {
            let id = self.bed_body();
            let layers = self.wall_layers(section.layers);
            // Under the side walls too, so that the corners are filled.
            let (x_min, x_max) =
                self.tank
                    .as_ref()
                    .map_or((self.domain.min.x(), self.domain.max.x()), |t| {
                        let th = self.wall_layers(t.layers) as Real * dp;
                        let open = |f: Face| t.open.contains(&f);
                        (
                            t.min.x() - if open(Face::Left) { 0.0 } else { th },
                            t.max.x() + if open(Face::Right) { 0.0 } else { th },
                        )
                    });
            let points = b.lattice_points(lattice, layers, x_min, x_max);
            // Not inside a body, nor where a wall, the paddle or a body already has a
            // particle (under the paddle the bed goes on: nothing leaks below it).
            let free = |x: &Vector<D>| {
                !outlines.iter().any(|o| o.holds(x.as_slice())) && unclaimed(particles, x, 0.5 * dp)
            };
            let points: Vec<Vector<D>> = points.iter().map(from_xz::<D>).filter(free).collect();
            let mut solid = fixed_at(lattice, points, rho0, id);
            lattice.set_hydrostatic(&mut solid, eos, g, level)?;
            particles.append(&solid);
            shapes.push(BodyShape {
                body: id,
                shape: BoundaryShape::Bed(b.clone()),
            });
        }
        for (k, (wall, section)) in walls.iter().zip(&self.wall).enumerate() {
            let id = self.wall_body(k);
            let points = wall.lattice_points(lattice, self.wall_layers(section.layers));
            // Not where another boundary particle already stands.
            let free = |x: &Vector<D>| unclaimed(particles, x, 0.5 * dp);
            let points: Vec<Vector<D>> = points.iter().map(from_xz::<D>).filter(free).collect();
            let mut solid = fixed_at(lattice, points, rho0, id);
            lattice.set_hydrostatic(&mut solid, eos, g, level)?;
            particles.append(&solid);
            shapes.push(BodyShape {
                body: id,
                shape: BoundaryShape::Polyline(wall.clone()),
            });
        }
        Ok(())
    }

    /// The body a load probe's `body` names: a `[[body]]`, a `[[wall]]`, the tank's
    /// walls (`"tank"`) or the paddle (`"wave_maker"`), if the scenario has it.
    fn load_target(&self, name: &str) -> Option<BodyId> {
        match name {
            RESERVED_TANK => self.tank.as_ref().map(|_| WALLS),
            RESERVED_WAVE_MAKER => self.wave_maker.as_ref().map(|_| PADDLE),
            _ => self
                .body
                .iter()
                .position(|b| b.name == name)
                .map(|k| BodyId(FIRST_BODY + k as u32))
                .or_else(|| {
                    self.wall
                        .iter()
                        .position(|w| w.name == name)
                        .map(|k| self.wall_body(k))
                }),
        }
    }

    /// The load probes, each on its body or wall.
    fn load_probes(&self) -> Vec<LoadProbe> {
        self.load
            .iter()
            .filter_map(|l| {
                self.load_target(&l.body).map(|body| LoadProbe {
                    moment_about: l.moment_about.as_ref().map(|c| {
                        let v = c.as_slice();
                        let y = if v.len() == 3 { v[1] } else { 0.0 };
                        [v[0], y, c.vertical()]
                    }),
                    ..LoadProbe::new(l.name.clone(), body, l.area)
                })
            })
            .collect()
    }

    /// The gauges; in 3D a gauge without `y` stands in the middle of the tank's width
    /// (the domain's without a tank).
    fn gauge_specs<const D: usize>(&self) -> Vec<GaugeSpec> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let middle = match (&self.tank, D) {
            (_, 2) => 0.0,
            (Some(t), _) => 0.5 * (t.min.as_slice()[1] + t.max.as_slice()[1]),
            (None, _) => 0.5 * (dmin[1] + dmax[1]),
        };
        self.gauge
            .iter()
            .map(|g| GaugeSpec {
                name: g.name.clone(),
                x: g.x,
                y: g.y.unwrap_or(middle),
                z_min: g.z_min.unwrap_or(dmin[D - 1]),
                z_max: g.z_max.unwrap_or(dmax[D - 1]),
            })
            .collect()
    }

    /// The pressure probes.
    fn pressure_specs<const D: usize>(&self) -> Vec<PressureSpec<D>> {
        use sphwave_outputs::kernel_samplers::Reconstruction;
        self.pressure
            .iter()
            .map(|p| PressureSpec {
                name: p.name.clone(),
                at: p.at.vector::<D>(),
                reconstruction: match p.reconstruction {
                    ReconstructionChoice::Linear => Reconstruction::Linear,
                    ReconstructionChoice::Shepard => Reconstruction::Shepard,
                },
            })
            .collect()
    }

    /// The run-up probes (2D only).
    fn run_up_specs(&self, path: &str, dp: Real) -> Result<Vec<RunUpSpec>, CliError> {
        self.run_up
            .iter()
            .map(|r| {
                Ok(RunUpSpec {
                    name: r.name.clone(),
                    points: self.run_up_points(r).map_err(|reason| CliError::Invalid {
                        path: path.to_owned(),
                        field: String::from("run_up.points"),
                        value: r.name.clone(),
                        reason,
                    })?,
                    layer: r.layer.unwrap_or(2.0 * dp),
                    threshold: r.threshold,
                    y: 0.0,
                })
            })
            .collect()
    }
}
