//! A body's outline (a box, a polygon, a cylinder or a mesh): its bounds, its measure,
//! and what it holds.

use super::Scenario;
use super::coordinates::{Coordinates, extent, inside};
use crate::errors::Error;
use sphwave::boundaries::{Axis, Cylinder, Polygon, TriangleMesh};
use sphwave::core::{Real, Vector, Vector2};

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
    pub(super) fn holds(&self, x: &[Real]) -> bool {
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
pub(super) fn folder_of(path: &str) -> std::path::PathBuf {
    std::path::Path::new(path).parent().map_or_else(
        || std::path::PathBuf::from("."),
        std::path::Path::to_path_buf,
    )
}

impl Scenario {
    /// Every body's outline, in file order.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a body with neither or both of a rectangle and
    /// polygon, or an invalid polygon.
    pub fn outlines(&self, path: &str) -> Result<Vec<Outline>, Error> {
        self.body
            .iter()
            .map(|b| {
                b.outline(&folder_of(path))
                    .map_err(|(field, reason)| Error::Invalid {
                        path: path.to_owned(),
                        field: format!("body.{field}"),
                        value: b.name.clone(),
                        reason,
                    })
            })
            .collect()
    }
}
