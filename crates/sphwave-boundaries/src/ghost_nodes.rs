//! Ghost nodes of modified dynamic boundary particles (mDBC): each boundary particle's
//! mirror image across the boundary interface, inside the fluid.
//!
//! English et al. (2022, Comp. Part. Mech. 9:1-15, sec. 2.2, fig. 1) place the ghost node
//! of a boundary particle at x_g = x_b + 2 (x_i - x_b), where x_i is the nearest point of
//! the boundary interface, half a dp beyond the last boundary layer: the mirror image
//! across the interface. The offset x_g - x_b is twice the particle's distance to the
//! interface along the wall's normal. At a corner the particle is mirrored across both
//! faces (its normal is the mean of its faces', its ghost on the diagonal).
//!
//! The offsets here are exact, from the geometry that placed the particles: the inside
//! of a tank ([`BoundaryShape::Container`]), a solid rectangle or cuboid
//! ([`BoundaryShape::Solid`]), a plane with the fluid on one side
//! ([`BoundaryShape::HalfSpace`], a paddle's face), or a solid of any outline in the
//! x-z plane ([`BoundaryShape::Polygon`]), a circular cylinder
//! ([`BoundaryShape::Cylinder`]), a closed triangle mesh ([`BoundaryShape::Mesh`]).

use crate::{Bed, Cylinder, Polygon, Polyline, TriangleMesh};
use sphwave_core::{BodyId, Error, ParticleKind, Particles, Real, Result, Vector, Vector2};

/// The geometry a body's boundary particles were placed from, which fixes their ghost
/// nodes.
#[derive(Debug, Clone, PartialEq)]
pub enum BoundaryShape<const D: usize> {
    /// Walls around the fluid region `min ..= max` (a tank's inside): a particle beyond
    /// a face is mirrored across it, across two or three faces at a corner.
    Container {
        /// The inside's lower corner (m).
        min: Vector<D>,
        /// The inside's upper corner (m).
        max: Vector<D>,
    },
    /// A solid filling `min ..= max` with the fluid outside (a fixed box): a particle is
    /// mirrored across its nearest face, across every face equally near at an edge or a
    /// corner.
    Solid {
        /// The solid's lower corner (m).
        min: Vector<D>,
        /// The solid's upper corner (m).
        max: Vector<D>,
    },
    /// The fluid on the side of the plane through `point` that `normal` points to (a
    /// piston's face): every particle behind the plane is mirrored across it.
    HalfSpace {
        /// A point of the plane (m).
        point: Vector<D>,
        /// The plane's normal, pointing into the fluid (any length but zero).
        normal: Vector<D>,
    },
    /// A solid filling a simple polygon in the x-z plane, the fluid outside (a
    /// breakwater, a bar): a particle is mirrored across the nearest part of the outline
    /// ([`Polygon::ghost_offset`]). 2D only.
    Polygon(Polygon),
    /// A bed under the fluid ([`Bed`]): a particle below it is mirrored across it
    /// ([`Bed::ghost_offset`]). 2D only.
    Bed(Bed),
    /// A wall along an open polyline ([`Polyline`]): a particle on its dry side is
    /// mirrored across it ([`Polyline::ghost_offset`]). 2D only.
    Polyline(Polyline),
    /// A solid circular cylinder, the fluid outside (a pile, a pipe; in 2D a circle):
    /// a particle is mirrored across the nearest part of its surface
    /// ([`Cylinder::ghost_offset`]).
    Cylinder(Cylinder<D>),
    /// A solid inside a closed triangle mesh, the fluid outside (an STL body): a
    /// particle is mirrored through the nearest point of the surface
    /// ([`TriangleMesh::ghost_offset`]). 3D only.
    Mesh(TriangleMesh),
}

/// `x` in the x-z plane (its first two components).
fn planar<const D: usize>(x: &Vector<D>) -> Option<Vector2> {
    (D == 2).then(|| Vector2::new(x[0], x[1]))
}

impl<const D: usize> BoundaryShape<D> {
    /// The offset x_g - x_b from a boundary particle at `x` to its ghost node, or `None`
    /// where `x` is not on the solid side of the shape (inside a container, outside a
    /// solid, in front of a plane).
    ///
    /// ```
    /// use sphwave_boundaries::BoundaryShape;
    /// use sphwave_core::Vector2;
    ///
    /// let tank = BoundaryShape::Container { min: Vector2::new(0.0, 0.0), max: Vector2::new(1.0, 1.0) };
    /// // A bottom-wall particle 1.5 dp below the bed (dp = 0.01): its ghost 1.5 dp above it.
    /// let offset = tank.ghost_offset(&Vector2::new(0.5, -0.015)).unwrap();
    /// assert!((offset - Vector2::new(0.0, 0.03)).norm() < 1e-12);
    /// // A corner particle is mirrored through the corner.
    /// let offset = tank.ghost_offset(&Vector2::new(-0.005, -0.005)).unwrap();
    /// assert!((offset - Vector2::new(0.01, 0.01)).norm() < 1e-12);
    /// // A point inside the tank has no ghost.
    /// assert!(tank.ghost_offset(&Vector2::new(0.5, 0.5)).is_none());
    /// ```
    pub fn ghost_offset(&self, x: &Vector<D>) -> Option<Vector<D>> {
        match self {
            Self::Container { min, max } => {
                let offset = Vector::<D>::from_fn(|a, _| {
                    if x[a] < min[a] {
                        2.0 * (min[a] - x[a])
                    } else if x[a] > max[a] {
                        2.0 * (max[a] - x[a])
                    } else {
                        0.0
                    }
                });
                (offset != Vector::<D>::zeros()).then_some(offset)
            }
            Self::Solid { min, max } => {
                if (0..D).any(|a| x[a] < min[a] || x[a] > max[a]) {
                    return None;
                }
                // The distance to the nearest face, and every face that near (to a
                // round-off's tolerance, so that a corner particle takes both).
                let nearest = (0..D)
                    .map(|a| (x[a] - min[a]).min(max[a] - x[a]))
                    .fold(Real::INFINITY, Real::min);
                let tolerance = 1e-9 * (nearest.abs() + (max - min).norm());
                let offset = Vector::<D>::from_fn(|a, _| {
                    let (below, above) = (x[a] - min[a], max[a] - x[a]);
                    if below <= above && below - nearest <= tolerance {
                        -2.0 * below
                    } else if above < below && above - nearest <= tolerance {
                        2.0 * above
                    } else {
                        0.0
                    }
                });
                (offset != Vector::<D>::zeros()).then_some(offset)
            }
            Self::HalfSpace { point, normal } => {
                let n = normal.normalize();
                let depth = (point - x).dot(&n);
                (depth > 0.0 && n.iter().all(|c| c.is_finite())).then(|| n * (2.0 * depth))
            }
            Self::Polygon(polygon) => {
                let offset = polygon.ghost_offset(&planar(x)?)?;
                Some(Vector::<D>::from_fn(|a, _| offset[a]))
            }
            Self::Bed(bed) => {
                let offset = bed.ghost_offset(&planar(x)?)?;
                Some(Vector::<D>::from_fn(|a, _| offset[a]))
            }
            Self::Polyline(wall) => {
                let offset = wall.ghost_offset(&planar(x)?)?;
                Some(Vector::<D>::from_fn(|a, _| offset[a]))
            }
            Self::Cylinder(cylinder) => cylinder.ghost_offset(x),
            Self::Mesh(mesh) => {
                if D != 3 {
                    return None;
                }
                let offset = mesh.ghost_offset(&sphwave_core::Vector3::from_fn(|a, _| x[a]))?;
                Some(Vector::<D>::from_fn(|a, _| offset[a]))
            }
        }
    }

    /// Checks that the shape is well formed: finite corners with `min < max`, a finite,
    /// non-zero normal.
    pub fn validate(&self) -> Result<()> {
        let bad = |reason: &'static str| Error::InvalidParameter {
            name: "boundary shape",
            value: Real::NAN,
            reason,
        };
        match self {
            Self::Container { min, max } | Self::Solid { min, max } => {
                if min.iter().chain(max.iter()).any(|c| !c.is_finite()) {
                    return Err(bad("a boundary shape's corners must be finite"));
                }
                if (0..D).any(|a| min[a] >= max[a]) {
                    return Err(bad(
                        "a boundary shape's min must lie below its max on every axis",
                    ));
                }
            }
            Self::HalfSpace { point, normal } => {
                if point.iter().chain(normal.iter()).any(|c| !c.is_finite()) {
                    return Err(bad("a half space's point and normal must be finite"));
                }
                if normal.norm() == 0.0 {
                    return Err(bad("a half space's normal must not be zero"));
                }
            }
            // A cylinder is validated when it is made, for its dimension.
            Self::Cylinder(_) => {}
            Self::Mesh(_) => {
                if D != 3 {
                    return Err(bad("a triangle mesh is a 3D shape"));
                }
            }
            // A polygon, a bed or a polyline is validated when it is made; it must be in
            // a 2D case.
            Self::Polygon(_) | Self::Bed(_) | Self::Polyline(_) => {
                if D != 2 {
                    return Err(bad(
                        "polygons, beds and polylines are 2D shapes, in the x-z plane",
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The shape of one body's boundary particles.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyShape<const D: usize> {
    /// The body.
    pub body: BodyId,
    /// Its shape.
    pub shape: BoundaryShape<D>,
}

/// The ghost-node offsets of every boundary particle, indexed by the particle's stable
/// id (its index when the case was assembled), so that they survive every reordering.
///
/// A boundary particle of a body without a shape has no ghost node, and stays a plain
/// dynamic boundary particle (its density from the continuity equation).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GhostNodes<const D: usize> {
    offsets: Vec<Option<Vector<D>>>,
}

impl<const D: usize> GhostNodes<D> {
    /// The ghost nodes of `particles` (in their creation order: the particle of index k
    /// has id k) from the shapes of their bodies.
    ///
    /// Errors: a malformed shape, two shapes for one body, or a boundary particle that
    /// is not on the solid side of its body's shape (the shape does not describe the
    /// body, and a ghost node would be meaningless).
    ///
    /// ```
    /// use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes, Lattice, TankFaces};
    /// use sphwave_core::{BodyId, Vector2};
    ///
    /// let lattice = Lattice::new(0.1).unwrap();
    /// let (min, max) = (Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0));
    /// let walls = lattice.tank_walls(min, max, 2, TankFaces::open_top(), 1000.0, BodyId(1));
    /// let shapes = [BodyShape { body: BodyId(1), shape: BoundaryShape::Container { min, max } }];
    /// let ghosts = GhostNodes::from_shapes(&walls, &shapes).unwrap();
    /// // Every wall particle has a ghost node inside the tank.
    /// for (k, x) in walls.position.iter().enumerate() {
    ///     let g = x + ghosts.offset(k as u32).unwrap();
    ///     assert!(g.x > 0.0 && g.x < 1.0 && g.y > 0.0);
    /// }
    /// ```
    pub fn from_shapes(particles: &Particles<D>, shapes: &[BodyShape<D>]) -> Result<Self> {
        for (k, s) in shapes.iter().enumerate() {
            s.shape.validate()?;
            if shapes[..k].iter().any(|other| other.body == s.body) {
                return Err(Error::InvalidParameter {
                    name: "boundary shape",
                    value: s.body.0 as Real,
                    reason: "a body has two boundary shapes",
                });
            }
        }
        let ids = particles
            .id
            .iter()
            .map(|&id| id as usize + 1)
            .max()
            .unwrap_or(0);
        let mut offsets = vec![None; ids];
        for i in 0..particles.len() {
            if particles.kind[i] == ParticleKind::Fluid {
                continue;
            }
            let Some(s) = shapes.iter().find(|s| s.body == particles.body[i]) else {
                continue;
            };
            let offset = s.shape.ghost_offset(&particles.position[i]).ok_or(
                Error::InvalidParameter {
                    name: "boundary shape",
                    value: particles.id[i] as Real,
                    reason: "a boundary particle (id in value) is not on the solid side of its body's shape",
                },
            )?;
            offsets[particles.id[i] as usize] = Some(offset);
        }
        Ok(Self { offsets })
    }

    /// The ghost offset x_g - x_b of the particle of stable id `id`, if it has one.
    #[inline]
    pub fn offset(&self, id: u32) -> Option<Vector<D>> {
        self.offsets.get(id as usize).copied().flatten()
    }

    /// The unit normal of the particle of stable id `id`, pointing into the fluid: the
    /// direction of its ghost offset (English et al. 2022, sec. 2.2: x_g - x_b lies
    /// along the wall's normal), so that it comes from the geometry that placed the
    /// particle: an edge's normal along a face, the mean of the faces' at a corner.
    ///
    /// ```
    /// use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes, Lattice, TankFaces};
    /// use sphwave_core::{BodyId, Vector2};
    ///
    /// let lattice = Lattice::new(0.1).unwrap();
    /// let (min, max) = (Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0));
    /// let walls = lattice.tank_walls(min, max, 2, TankFaces::open_top(), 1000.0, BodyId(1));
    /// let shapes = [BodyShape { body: BodyId(1), shape: BoundaryShape::Container { min, max } }];
    /// let ghosts = GhostNodes::from_shapes(&walls, &shapes).unwrap();
    /// for (k, x) in walls.position.iter().enumerate() {
    ///     let n = ghosts.normal(k as u32).unwrap();
    ///     let inward_x = if x.x < 0.0 { 1.0 } else { -1.0 };
    ///     match (x.x < 0.0 || x.x > 1.0, x.y < 0.0) {
    ///         (true, false) => assert!((n - Vector2::new(inward_x, 0.0)).norm() < 1e-12),
    ///         (false, true) => assert!((n - Vector2::new(0.0, 1.0)).norm() < 1e-12),
    ///         // A corner: mirrored through the corner, between its two faces' normals.
    ///         _ => assert!(n.x * inward_x > 0.0 && n.y > 0.0),
    ///     }
    /// }
    /// ```
    #[inline]
    pub fn normal(&self, id: u32) -> Option<Vector<D>> {
        self.offset(id).map(|o| o.normalize())
    }

    /// The length of the longest ghost offset |x_g - x_b| (0 with no ghost node): how
    /// far from its boundary particle a ghost node's interpolation is centred.
    ///
    /// ```
    /// use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes, Lattice, TankFaces};
    /// use sphwave_core::{BodyId, Vector2};
    ///
    /// let lattice = Lattice::new(0.1).unwrap();
    /// let (min, max) = (Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0));
    /// let walls = lattice.tank_walls(min, max, 3, TankFaces::open_top(), 1000.0, BodyId(1));
    /// let shapes = [BodyShape { body: BodyId(1), shape: BoundaryShape::Container { min, max } }];
    /// let ghosts = GhostNodes::from_shapes(&walls, &shapes).unwrap();
    /// // The outermost corner particle, 2.5 dp outside both faces, mirrored through
    /// // the corner: 5 dp along each axis.
    /// assert!((ghosts.largest_offset() - 0.5 * 2f64.sqrt()).abs() < 1e-12);
    /// ```
    pub fn largest_offset(&self) -> Real {
        self.offsets
            .iter()
            .flatten()
            .map(|o| o.norm())
            .fold(0.0, Real::max)
    }

    /// How many particles have a ghost node.
    pub fn count(&self) -> usize {
        self.offsets.iter().filter(|o| o.is_some()).count()
    }
}
