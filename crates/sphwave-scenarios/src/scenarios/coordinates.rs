//! The vectors and points of a scenario file: [`Coordinates`] (2 or 3 components, the
//! file's dimension), the x-z points of its 2D-only geometry, the axes by name, and
//! the box arithmetic that the checks and the building share.

use serde::{Deserialize, Serialize};
use sphwave::boundaries::Axis;
use sphwave::core::{Real, Vector, Vector2, from_xyz};

/// A point or a corner of a scenario: (x, z) in 2D, (x, y, z) with z up in 3D. Every
/// such vector of one file has the same length, which is the scenario's dimension
/// ([`Scenario::dimension`](super::Scenario::dimension)); any length but 2 or 3 is refused as the file is read.
///
/// ```
/// use sphwave_scenarios::scenarios::Coordinates;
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
    /// [`Scenario::dimension`](super::Scenario::dimension) has checked (missing components read 0).
    pub fn vector<const D: usize>(&self) -> Vector<D> {
        Vector::<D>::from_fn(|a, _| self.0.get(a).copied().unwrap_or(0.0))
    }
}

/// [`points2`] for an optional field.
pub(super) fn optional_points<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<Vec<[Real; 2]>>, D::Error> {
    points2(d).map(Some)
}

/// A list of points (x, z) of the x-z plane: a bed, a wall, a polygonal body or a
/// run-up line, which are 2D only (a 3-component point is refused, not cut to two: the
/// case would silently be another one).
pub(super) fn points2<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<[Real; 2]>, D::Error> {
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

/// An axis by name: a cylinder's axis, or a periodic axis of the domain.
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

/// The index of a named axis in `d` dimensions (z is the last; 2D has no y).
pub(super) fn axis_index(axis: AxisName, d: usize) -> Option<usize> {
    match axis {
        AxisName::X => Some(0),
        AxisName::Y => (d == 3).then_some(1),
        AxisName::Z => Some(d - 1),
    }
}
/// A point (x, z) of a scenario file as a vector.
pub(super) fn v2(a: [Real; 2]) -> Vector2 {
    Vector2::new(a[0], a[1])
}

/// A point (x, z) of the x-z plane in `D` dimensions (y = 0 in 3D): the 2D-only
/// geometry (beds, walls, polygons) placed in the case's own vector type.
pub(super) fn from_xz<const D: usize>(p: &Vector2) -> Vector<D> {
    from_xyz::<D>(p.x, 0.0, p.y)
}

/// The point (x, z) of the x-z plane that `x` stands over (its first and last
/// components).
pub(super) fn planar<const D: usize>(x: &Vector<D>) -> Vector2 {
    Vector2::new(x[0], x[D - 1])
}

/// Whether a point lies inside the box `min .. max`; along an axis marked in `periodic`
/// the box's start (the seam) counts as inside.
pub(super) fn inside(x: &[Real], min: &[Real], max: &[Real], periodic: &[bool]) -> bool {
    (0..x.len().min(min.len()).min(max.len())).all(|a| {
        (x[a] > min[a] || (periodic.get(a) == Some(&true) && x[a] == min[a])) && x[a] < max[a]
    })
}

/// Whether two boxes overlap.
pub(super) fn overlaps(a_min: &[Real], a_max: &[Real], b_min: &[Real], b_max: &[Real]) -> bool {
    (0..a_min.len()).all(|k| a_min[k] < b_max[k] && b_min[k] < a_max[k])
}

/// The product of a box's side lengths: its area in 2D, its volume in 3D.
pub(super) fn extent(min: &[Real], max: &[Real]) -> Real {
    min.iter().zip(max).map(|(a, b)| (b - a).abs()).product()
}
