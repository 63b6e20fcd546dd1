//! Circular cylinders: piles and columns standing on the bed (axis z), pipes and
//! horizontal members lying across or along a flume (axis x or y), and in 2D the circle
//! that a cylinder lying across the x-z plane cuts from it. Filled with boundary
//! particles on the dp lattice, with mDBC ghost nodes and normals from the exact
//! surface.
//!
//! The surface is the cylinder itself: the lattice points strictly inside are the
//! body's particles, the fluid's lattice points there are removed, and a particle's
//! ghost node is its mirror image across the nearest part of the surface (English et
//! al. 2022, Comp. Part. Mech. 9:1-15, sec. 2.2, as [`crate::BoundaryShape::Solid`] for
//! a box): across the mantle along the radius, across an end cap along the axis, across
//! both at the rim.

use sphwave_core::{Error, Real, Result, Vector};

/// The direction of a cylinder's axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Along the flume (3D only).
    X,
    /// Across the flume: in 2D the axis normal to the x-z plane, the cylinder a circle.
    Y,
    /// Vertical: a pile or a column (3D only).
    Z,
}

impl Axis {
    /// The axis's index among a `D`-dimensional point's components (x, y, z in 3D; x, z
    /// in 2D), or `None` for y in 2D, where the axis stands out of the plane.
    pub fn index<const D: usize>(self) -> Option<usize> {
        match (self, D) {
            (Self::X, _) => Some(0),
            (Self::Y, 2) => None,
            (Self::Y, _) => Some(1),
            (Self::Z, _) => Some(D - 1),
        }
    }
}

/// A solid circular cylinder of radius `radius` whose axis runs from `base`, the centre
/// of its lower end cap, a `length` along `axis`; in 2D (axis y) the circle of that
/// radius about `base`.
///
/// ```
/// use sphwave_boundaries::{Axis, Cylinder, Lattice};
/// use sphwave_core::{Vector2, Vector3};
///
/// // A pile 0.2 m across standing 0.5 m tall on the bed at (1, 0.5).
/// let pile = Cylinder::new(Axis::Z, Vector3::new(1.0, 0.5, 0.0), 0.1, 0.5).unwrap();
/// assert!((pile.measure() - std::f64::consts::PI * 0.01 * 0.5).abs() < 1e-12);
/// assert!(pile.contains(&Vector3::new(1.05, 0.45, 0.3)));
/// assert!(!pile.contains(&Vector3::new(1.05, 0.45, 0.6)));
/// // Its particles at dp = 0.01 hold its volume to the lattice's resolution.
/// let points = pile.lattice_points(&Lattice::new(0.01).unwrap());
/// let volume = points.len() as f64 * 1e-6;
/// assert!((volume / pile.measure() - 1.0).abs() < 0.02);
/// // A 2D circle: the axis y stands out of the x-z plane.
/// let circle = Cylinder::circle(Vector2::new(1.0, 0.3), 0.1).unwrap();
/// assert!((circle.measure() - std::f64::consts::PI * 0.01).abs() < 1e-12);
/// assert!(Cylinder::new(Axis::Z, Vector2::new(1.0, 0.0), 0.1, 0.5).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Cylinder<const D: usize> {
    axis: Axis,
    base: Vector<D>,
    radius: Real,
    length: Real,
}

fn invalid(reason: String) -> Error {
    Error::InvalidGeometry { reason }
}

/// The relative tolerance of the surface: a point this close to it (relative to the
/// radius or the length) counts as on it, outside the solid.
const SURFACE_TOLERANCE: Real = 1e-9;

impl<const D: usize> Cylinder<D> {
    /// The cylinder about `axis` from `base` (the centre of its lower end cap), of
    /// `radius` and `length` (m). In 2D the axis must be y, `length` is not used, and
    /// the cylinder is the circle of `radius` about `base` ([`Cylinder::circle`]).
    ///
    /// # Errors
    /// [`Error::InvalidGeometry`] naming the fault: a non-finite `base`, a radius or (in
    /// 3D) a length not finite and above 0, an axis in the x-z plane in 2D.
    pub fn new(axis: Axis, base: Vector<D>, radius: Real, length: Real) -> Result<Self> {
        if base.iter().any(|c| !c.is_finite()) {
            return Err(invalid(format!(
                "a cylinder's base must be finite, not {:?}",
                base.as_slice()
            )));
        }
        if !(radius.is_finite() && radius > 0.0) {
            return Err(invalid(format!(
                "a cylinder's radius must be finite and above 0, not {radius}"
            )));
        }
        if D == 2 && axis != Axis::Y {
            return Err(invalid(String::from(
                "in 2D a cylinder's axis is y, across the x-z plane (a circle); a cylinder lying in the plane is a rectangle",
            )));
        }
        if D == 3 && !(length.is_finite() && length > 0.0) {
            return Err(invalid(format!(
                "a cylinder's length must be finite and above 0, not {length}"
            )));
        }
        Ok(Self {
            axis,
            base,
            radius,
            length: if D == 2 { Real::INFINITY } else { length },
        })
    }

    /// The circle of `radius` about `centre` in the x-z plane (2D): a cylinder across
    /// the plane.
    ///
    /// # Errors
    /// As [`Cylinder::new`].
    pub fn circle(centre: Vector<D>, radius: Real) -> Result<Self> {
        Self::new(Axis::Y, centre, radius, Real::INFINITY)
    }

    /// The axis's direction.
    pub fn axis(&self) -> Axis {
        self.axis
    }

    /// The radius (m).
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The length along the axis (m; infinite in 2D).
    pub fn length(&self) -> Real {
        self.length
    }

    /// The centre of the lower end cap (m; in 2D the circle's centre).
    pub fn base(&self) -> Vector<D> {
        self.base
    }

    /// The part of `x - base` across the axis, and its part along it (0 in 2D).
    fn split(&self, x: &Vector<D>) -> (Vector<D>, Real) {
        let mut radial = x - self.base;
        let along = match self.axis.index::<D>() {
            Some(a) => std::mem::replace(&mut radial[a], 0.0),
            None => 0.0,
        };
        (radial, along)
    }

    /// The unit vector along the axis (`None` in 2D).
    fn direction(&self) -> Option<Vector<D>> {
        self.axis.index::<D>().map(|a| {
            let mut e = Vector::<D>::zeros();
            e[a] = 1.0;
            e
        })
    }

    /// Its volume pi r^2 L in 3D (m^3), its area pi r^2 in 2D (m^2).
    pub fn measure(&self) -> Real {
        let area = std::f64::consts::PI as Real * self.radius * self.radius;
        if D == 2 { area } else { area * self.length }
    }

    /// The lower and upper corners of its bounding box.
    pub fn bounds(&self) -> (Vector<D>, Vector<D>) {
        let reach = Vector::<D>::repeat(self.radius);
        let (mut lo, mut hi) = (self.base - reach, self.base + reach);
        if let Some(a) = self.axis.index::<D>() {
            (lo[a], hi[a]) = (self.base[a], self.base[a] + self.length);
        }
        (lo, hi)
    }

    /// Whether `x` lies strictly inside (points on the surface, to a relative
    /// tolerance of 1e-9, count as outside): the lattice points that are the body's
    /// particles, and those where fluid is removed.
    pub fn contains(&self, x: &Vector<D>) -> bool {
        let (radial, along) = self.split(x);
        let (r, l) = (self.radius, self.length);
        let on_axis =
            D == 2 || (along > SURFACE_TOLERANCE * l && along < l * (1.0 - SURFACE_TOLERANCE));
        on_axis && radial.norm() < r * (1.0 - SURFACE_TOLERANCE)
    }

    /// The points of `lattice` inside.
    pub fn lattice_points(&self, lattice: &crate::Lattice) -> Vec<Vector<D>> {
        let (lo, hi) = self.bounds();
        lattice
            .points_in(&lo, &hi)
            .into_iter()
            .filter(|x| self.contains(x))
            .collect()
    }

    /// The offset x_g - x from a boundary particle at `x` inside to its mDBC ghost node
    /// (English et al. 2022, sec. 2.2): its mirror image across the nearest part of the
    /// surface, 2 (r - rho) along the outward radius across the mantle (rho the distance
    /// from the axis), 2 s or 2 (L - s) along the axis across an end cap (s the distance
    /// from the base along the axis); across every part as near (to round-off) at the
    /// rim, the offsets summed. `None` outside. A particle on the axis itself, its
    /// mantle the nearest part, is mirrored along the first axis across the cylinder's.
    ///
    /// ```
    /// use sphwave_boundaries::{Axis, Cylinder};
    /// use sphwave_core::Vector3;
    ///
    /// let pile = Cylinder::new(Axis::Z, Vector3::new(0.0, 0.0, 0.0), 0.1, 0.5).unwrap();
    /// // Half a dp (0.005 m) inside the mantle, facing +x: mirrored 0.01 m out along x.
    /// let g = pile.ghost_offset(&Vector3::new(0.095, 0.0, 0.25)).unwrap();
    /// assert!((g - Vector3::new(0.01, 0.0, 0.0)).norm() < 1e-12);
    /// // Under the top cap: mirrored up.
    /// let g = pile.ghost_offset(&Vector3::new(0.0, 0.02, 0.495)).unwrap();
    /// assert!((g - Vector3::new(0.0, 0.0, 0.01)).norm() < 1e-12);
    /// assert!(pile.ghost_offset(&Vector3::new(0.2, 0.0, 0.25)).is_none());
    /// ```
    pub fn ghost_offset(&self, x: &Vector<D>) -> Option<Vector<D>> {
        if !self.contains(x) {
            return None;
        }
        let (radial, along) = self.split(x);
        let rho = radial.norm();
        let outward = if rho > 0.0 {
            radial / rho
        } else {
            // On the axis: any direction across it; the first such axis, for determinism.
            let a = usize::from(self.axis.index::<D>() == Some(0));
            Vector::<D>::from_fn(|k, _| if k == a { 1.0 } else { 0.0 })
        };
        // Each part of the surface: its distance and the direction from x towards it.
        let mut parts = vec![(self.radius - rho, outward)];
        if let Some(e) = self.direction() {
            parts.push((along, -e));
            parts.push((self.length - along, e));
        }
        let nearest = parts.iter().map(|p| p.0).fold(Real::INFINITY, Real::min);
        let tolerance = 1e-9 * (nearest + self.radius);
        let offset = parts
            .iter()
            .filter(|(d, _)| *d - nearest <= tolerance)
            .fold(Vector::<D>::zeros(), |sum, (d, n)| sum + n * (2.0 * d));
        Some(offset)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Lattice;
    use sphwave_core::{Vector2, Vector3};

    #[test]
    fn a_horizontal_cylinder_along_y_holds_its_volume_on_the_lattice() {
        let pipe = Cylinder::new(Axis::Y, Vector3::new(0.5, 0.0, 0.3), 0.05, 0.2).unwrap();
        let (lo, hi) = pipe.bounds();
        assert!((lo - Vector3::new(0.45, 0.0, 0.25)).norm() < 1e-12);
        assert!((hi - Vector3::new(0.55, 0.2, 0.35)).norm() < 1e-12);
        let dp = 0.005;
        let n = pipe.lattice_points(&Lattice::new(dp).unwrap()).len();
        let volume = n as Real * dp.powi(3);
        assert!((volume / pipe.measure() - 1.0).abs() < 0.02, "{volume}");
    }

    #[test]
    fn every_particle_is_mirrored_out_of_the_solid_along_the_surface_normal() {
        let lattice = Lattice::new(0.01).unwrap();
        let pile = Cylinder::new(Axis::Z, Vector3::new(0.5, 0.5, 0.0), 0.1, 0.3).unwrap();
        for x in pile.lattice_points(&lattice) {
            let g = x + pile.ghost_offset(&x).unwrap();
            assert!(!pile.contains(&g), "{x:?} mirrored to {g:?}, inside");
            // The ghost's distance outside equals the particle's inside, where the
            // mantle is the nearest part.
            let (radial, along) = pile.split(&x);
            if 0.1 - radial.norm() < along.min(0.3 - along) - 1e-9 {
                let (gr, _) = pile.split(&g);
                assert!((gr.norm() - 0.1 - (0.1 - radial.norm())).abs() < 1e-12);
            }
        }
        // A rim particle takes both the mantle's and the cap's mirror.
        let x = Vector3::new(0.595, 0.5, 0.005);
        let g = pile.ghost_offset(&x).unwrap();
        assert!((g - Vector3::new(0.01, 0.0, -0.01)).norm() < 1e-9, "{g:?}");
    }

    #[test]
    fn a_circle_mirrors_along_its_radius() {
        let c = Cylinder::circle(Vector2::new(0.0, 0.0), 0.1).unwrap();
        let x = Vector2::new(0.06, 0.08 * 0.9);
        let rho = x.norm();
        let g = c.ghost_offset(&x).unwrap();
        assert!((g - x / rho * 2.0 * (0.1 - rho)).norm() < 1e-12);
        assert!(c.contains(&Vector2::new(0.0, 0.0)));
        // The centre, mirrored along x across the whole radius.
        let g = c.ghost_offset(&Vector2::zeros()).unwrap();
        assert!((g - Vector2::new(0.2, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn bad_cylinders_are_refused_with_the_fault_named() {
        let z = Vector3::zeros();
        for (c, what) in [
            (Cylinder::new(Axis::Z, z, 0.0, 1.0), "radius"),
            (Cylinder::new(Axis::Z, z, 0.1, -1.0), "length"),
            (Cylinder::new(Axis::Z, z, 0.1, Real::INFINITY), "length"),
            (
                Cylinder::new(Axis::X, Vector3::new(Real::NAN, 0.0, 0.0), 0.1, 1.0),
                "base",
            ),
        ] {
            let e = c.unwrap_err().to_string();
            assert!(e.contains(what), "{e}");
        }
        let e = Cylinder::new(Axis::X, Vector2::zeros(), 0.1, 1.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("in 2D a cylinder's axis is y"), "{e}");
    }
}
