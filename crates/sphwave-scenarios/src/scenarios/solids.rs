//! A case's boundary particles: the tank's walls, the paddle, the bodies, the bed and
//! the walls, each with its shape and hydrostatic densities; and the fluid particles
//! that crowd them, removed.

use super::coordinates::{AxisName, from_xz};
use super::outlines::Outline;
use super::tanks::Face;
use super::{FIRST_BODY, PADDLE, Scenario, WALLS};
use crate::cases::{PistonSpec, WavePaddleSpec};
use crate::errors::Error;
use sphwave::boundaries::{Bed, BodyShape, BoundaryShape, Lattice, Polyline, TankFaces};
use sphwave::core::{BodyId, ParticleKind, Particles, Real, Vector, from_xyz};
use sphwave::fluid::{EquationOfState, Tait};

/// The distance, in dp, below which a fluid particle crowds a boundary particle and is
/// removed when a case is built: half the lattice spacing.
pub const CROWDING: Real = 0.5;

/// Removes the fluid particles nearer than `radius` to a boundary particle (cells of
/// size `radius`, so each fluid particle checks its 3^D neighbouring cells); returns
/// how many.
pub(super) fn crowded_fluid_removed<const D: usize>(
    particles: &mut Particles<D>,
    radius: Real,
) -> usize {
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
    lattice: &Lattice,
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

/// The boundary particles of a case as they are placed: the lattice they stand on, the
/// equation of state and still-water level of their hydrostatic densities, and the
/// particles (the fluid first) and shapes placed so far.
pub(super) struct Placement<'a, const D: usize> {
    /// The lattice.
    pub(super) lattice: &'a Lattice,
    /// The equation of state of the hydrostatic densities.
    pub(super) eos: &'a Tait,
    /// The highest still-water level (m).
    pub(super) level: Real,
    /// The gravity (m/s^2).
    pub(super) gravity: Real,
    /// The particles placed so far.
    pub(super) particles: Particles<D>,
    /// The boundary shapes placed so far.
    pub(super) shapes: Vec<BodyShape<D>>,
}

impl<const D: usize> Placement<'_, D> {
    /// The reference density rho0 (kg/m^3).
    fn rho0(&self) -> Real {
        self.eos.reference_density()
    }

    /// Appends `solid` with hydrostatic densities below the still-water level, and its
    /// shape.
    fn place(&mut self, mut solid: Particles<D>, shape: BodyShape<D>) -> Result<(), Error> {
        self.lattice
            .set_hydrostatic(&mut solid, self.eos, self.gravity, self.level)?;
        self.particles.append(&solid);
        self.shapes.push(shape);
        Ok(())
    }
}

/// A case's wave makers: solitary pistons and wave tank paddles.
#[derive(Debug, Default)]
pub(super) struct Paddles {
    /// The solitary pistons.
    pub(super) pistons: Vec<PistonSpec>,
    /// The wave tank's paddles.
    pub(super) wave_paddles: Vec<WavePaddleSpec>,
}

impl Scenario {
    /// Appends the tank's walls, the paddle and the bodies, with their shapes; returns
    /// the wave maker: a solitary piston or a wave tank's paddle.
    pub(super) fn solid_boundaries<const D: usize>(
        &self,
        at: &mut Placement<'_, D>,
        outlines: &[Outline],
    ) -> Result<Paddles, Error> {
        self.tank_walls_placed(at)?;
        let paddles = self.paddle_placed(at)?;
        self.bodies_placed(at, outlines)?;
        Ok(paddles)
    }

    /// Appends the tank's walls (none across a periodic axis, none under a bed), with
    /// their container shape.
    fn tank_walls_placed<const D: usize>(&self, at: &mut Placement<'_, D>) -> Result<(), Error> {
        let Some(t) = &self.tank else {
            return Ok(());
        };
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
        let container = BodyShape {
            body: WALLS,
            shape: BoundaryShape::Container {
                min: Vector::<D>::from_fn(|a, _| min[a] - wide(a)),
                max: Vector::<D>::from_fn(|a, _| max[a] + wide(a)),
            },
        };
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
        let walls = at
            .lattice
            .tank_walls(min, max, layers, faces, at.rho0(), WALLS);
        at.place(walls, container)
    }

    /// Appends the paddle, a moving box behind its face, with its half-space shape;
    /// returns its law.
    fn paddle_placed<const D: usize>(&self, at: &mut Placement<'_, D>) -> Result<Paddles, Error> {
        let Some(w) = &self.wave_maker else {
            return Ok(Paddles::default());
        };
        let th = self.wall_layers(w.layers) as Real * self.physics.dp;
        let (bottom, top) = self.paddle_span(w);
        // Across the tank's width in 3D (the domain's without a tank).
        let (y0, y1) = match (&self.tank, D) {
            (_, 2) => (0.0, 0.0),
            (Some(t), _) => (t.min.as_slice()[1], t.max.as_slice()[1]),
            (None, _) => (self.domain.min.as_slice()[1], self.domain.max.as_slice()[1]),
        };
        let paddle = at.lattice.solid_box(
            from_xyz::<D>(w.x - th, y0, bottom),
            from_xyz::<D>(w.x, y1, top),
            ParticleKind::MovingBoundary,
            at.rho0(),
            PADDLE,
        );
        let face = BodyShape {
            body: PADDLE,
            shape: BoundaryShape::HalfSpace {
                point: from_xyz::<D>(w.x, y0, bottom),
                normal: from_xyz::<D>(1.0, 0.0, 0.0),
            },
        };
        at.place(paddle, face)?;
        if !w.law.is_solitary() {
            let paddle = self.paddle(w)?;
            return Ok(Paddles {
                wave_paddles: vec![WavePaddleSpec {
                    body: PADDLE,
                    paddle,
                }],
                ..Paddles::default()
            });
        }
        Ok(Paddles {
            pistons: vec![PistonSpec {
                body: PADDLE,
                law: self.law(w)?,
                start: w.start,
                x: w.x,
            }],
            ..Paddles::default()
        })
    }

    /// Appends the bodies, each on the lattice points of its outline, with its shape.
    fn bodies_placed<const D: usize>(
        &self,
        at: &mut Placement<'_, D>,
        outlines: &[Outline],
    ) -> Result<(), Error> {
        let (lattice, rho0) = (at.lattice, at.rho0());
        for (k, outline) in outlines.iter().enumerate() {
            let id = BodyId(FIRST_BODY + k as u32);
            let (body, shape) = match outline {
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
            at.place(body, BodyShape { body: id, shape })?;
        }
        Ok(())
    }

    /// Appends the bed's and the walls' particles, with their shapes (2D only).
    pub(super) fn planar_boundaries_placed<const D: usize>(
        &self,
        at: &mut Placement<'_, D>,
        outlines: &[Outline],
        (bed, walls): &(Option<Bed>, Vec<Polyline>),
    ) -> Result<(), Error> {
        let dp = self.physics.dp;
        let (lattice, rho0) = (at.lattice, at.rho0());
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
                !outlines.iter().any(|o| o.holds(x.as_slice()))
                    && unclaimed(&at.particles, x, 0.5 * dp)
            };
            let points: Vec<Vector<D>> = points.iter().map(from_xz::<D>).filter(free).collect();
            let shape = BoundaryShape::Bed(b.clone());
            at.place(
                fixed_at(lattice, points, rho0, id),
                BodyShape { body: id, shape },
            )?;
        }
        for (k, (wall, section)) in walls.iter().zip(&self.wall).enumerate() {
            let id = self.wall_body(k);
            let points = wall.lattice_points(lattice, self.wall_layers(section.layers));
            // Not where another boundary particle already stands.
            let free = |x: &Vector<D>| unclaimed(&at.particles, x, 0.5 * dp);
            let points: Vec<Vector<D>> = points.iter().map(from_xz::<D>).filter(free).collect();
            let shape = BoundaryShape::Polyline(wall.clone());
            at.place(
                fixed_at(lattice, points, rho0, id),
                BodyShape { body: id, shape },
            )?;
        }
        Ok(())
    }
}
