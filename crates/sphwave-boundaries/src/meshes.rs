//! Closed triangle meshes: 3D bodies of any shape (a caisson with its openings, a
//! pier's pile cap, a ship's hull), read from STL files and filled with boundary
//! particles on the dp lattice, with mDBC ghost nodes mirrored across the nearest point
//! of the surface.
//!
//! A [`TriangleMesh`] is validated once: finite vertices, triangles of non-zero area,
//! and watertight: every edge shared by exactly two triangles, which run along it in
//! opposite directions (a consistently oriented closed surface). A mesh with holes is
//! refused with the count of its open edges, since an inside test has no meaning
//! there. The inside test is the generalised winding number (Jacobson, Kavan and
//! Sorkine-Hornung 2013, ACM TOG 32(4) 33): the sum of the solid angles the triangles
//! subtend at the point over 4 pi, 1 inside a closed surface and 0 outside, robust to
//! a ray's grazing of edges and vertices; each solid angle from Van Oosterom and
//! Strackee (1983, IEEE TBME 30(2) 125-126), tan(Omega / 2) =
//! a . (b x c) / (|a||b||c| + (a . b)|c| + (a . c)|b| + (b . c)|a|).

use sphwave_core::{Error, Real, Result, Vector3};
use std::collections::HashMap;

/// A closed, consistently oriented triangle mesh, outward normals.
///
/// ```
/// use sphwave_boundaries::{Lattice, TriangleMesh};
/// use sphwave_core::Vector3;
///
/// // The unit cube from (0, 0, 0) to (1, 1, 1), twelve triangles.
/// let cube = TriangleMesh::cuboid(Vector3::zeros(), Vector3::repeat(1.0)).unwrap();
/// assert!((cube.volume() - 1.0).abs() < 1e-12);
/// assert!(cube.contains(&Vector3::new(0.5, 0.5, 0.5)));
/// assert!(!cube.contains(&Vector3::new(1.5, 0.5, 0.5)));
/// // Filled on the lattice of dp = 0.1: the cube's 1,000 points.
/// assert_eq!(cube.lattice_points(&Lattice::new(0.1).unwrap()).len(), 1000);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    vertices: Vec<Vector3>,
    triangles: Vec<[usize; 3]>,
    /// The bounding box's lower and upper corners, kept for the inside test's early
    /// exit (called for every lattice point near the body).
    bounds: (Vector3, Vector3),
}

fn invalid(reason: String) -> Error {
    Error::InvalidGeometry { reason }
}

impl TriangleMesh {
    /// The mesh of `triangles` (indices into `vertices`), flipped as a whole if it was
    /// given with inward normals.
    ///
    /// # Errors
    /// [`Error::InvalidGeometry`] naming the fault: no triangles, a vertex not finite, an
    /// index out of range, a triangle of zero area (its number), open edges (their
    /// count, and the first one's end points), an edge of more than two triangles, or
    /// two neighbours oriented against each other.
    pub fn new(vertices: Vec<Vector3>, mut triangles: Vec<[usize; 3]>) -> Result<Self> {
        if triangles.is_empty() {
            return Err(invalid(String::from("a mesh needs at least one triangle")));
        }
        if let Some(v) = vertices.iter().find(|v| v.iter().any(|c| !c.is_finite())) {
            return Err(invalid(format!(
                "a mesh vertex is not finite: {:?}",
                v.as_slice()
            )));
        }
        for (k, t) in triangles.iter().enumerate() {
            if t.iter().any(|&i| i >= vertices.len()) {
                return Err(invalid(format!(
                    "triangle {k} names a vertex beyond the {}",
                    vertices.len()
                )));
            }
            let [a, b, c] = t.map(|i| vertices[i]);
            if (b - a).cross(&(c - a)).norm() == 0.0 {
                return Err(invalid(format!("triangle {k} has zero area")));
            }
        }
        Self::check_closed(&vertices, &triangles)?;
        let mut lo = Vector3::repeat(Real::INFINITY);
        let mut hi = Vector3::repeat(Real::NEG_INFINITY);
        for v in &vertices {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        let mut mesh = Self {
            vertices,
            triangles: std::mem::take(&mut triangles),
            bounds: (lo, hi),
        };
        if mesh.signed_volume() < 0.0 {
            for t in &mut mesh.triangles {
                t.swap(1, 2);
            }
        }
        Ok(mesh)
    }

    /// Checks that every edge has two triangles, running along it in opposite
    /// directions.
    fn check_closed(vertices: &[Vector3], triangles: &[[usize; 3]]) -> Result<()> {
        // Each directed edge (from, to) and how often it appears.
        let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
        for t in triangles {
            for e in 0..3 {
                *directed.entry((t[e], t[(e + 1) % 3])).or_default() += 1;
            }
        }
        let mut edges: Vec<(usize, usize)> = directed.keys().copied().collect();
        edges.sort_unstable();
        if let Some(&(a, b)) = edges.iter().find(|e| directed[e] > 1) {
            let shared = directed.get(&(b, a)).copied().unwrap_or(0) + directed[&(a, b)];
            let reason = if shared > 2 {
                "is shared by more than two triangles (the surface is not a manifold)"
            } else {
                "runs the same way in two triangles (their normals disagree: orient them alike)"
            };
            return Err(invalid(format!(
                "the mesh's edge from {:?} to {:?} {reason}",
                vertices[a].as_slice(),
                vertices[b].as_slice()
            )));
        }
        let open: Vec<&(usize, usize)> = edges
            .iter()
            .filter(|(a, b)| !directed.contains_key(&(*b, *a)))
            .collect();
        if let Some(&&(a, b)) = open.first() {
            return Err(invalid(format!(
                "the mesh is not watertight: {} open edge(s), edges of one triangle only (the first from {:?} to {:?}); close its holes",
                open.len(),
                vertices[a].as_slice(),
                vertices[b].as_slice()
            )));
        }
        Ok(())
    }

    /// The closed box `min .. max` as a mesh of twelve triangles (outward normals).
    ///
    /// # Errors
    /// As [`TriangleMesh::new`]: a corner not finite, or `min` not below `max`.
    pub fn cuboid(min: Vector3, max: Vector3) -> Result<Self> {
        let corner = |k: usize| {
            Vector3::new(
                if k & 1 == 0 { min.x } else { max.x },
                if k & 2 == 0 { min.y } else { max.y },
                if k & 4 == 0 { min.z } else { max.z },
            )
        };
        let vertices = (0..8).map(corner).collect();
        // Two triangles a face, anticlockwise seen from outside.
        let triangles = vec![
            [0, 2, 1],
            [1, 2, 3], // z = min
            [4, 5, 6],
            [5, 7, 6], // z = max
            [0, 1, 4],
            [1, 5, 4], // y = min
            [2, 6, 3],
            [3, 6, 7], // y = max
            [0, 4, 2],
            [2, 4, 6], // x = min
            [1, 3, 5],
            [3, 7, 5], // x = max
        ];
        Self::new(vertices, triangles)
    }

    /// Reads an STL file's triangles (binary or ASCII, through `stl_io`), vertices
    /// that agree exactly merged, scaled by `scale` and moved by `offset` (m).
    ///
    /// # Errors
    /// [`Error::InvalidGeometry`] with the reader's fault, or as [`TriangleMesh::new`].
    pub fn read_stl<R: std::io::Read + std::io::Seek>(
        reader: &mut R,
        scale: Real,
        offset: Vector3,
    ) -> Result<Self> {
        let mesh = stl_io::read_stl(reader)
            .map_err(|e| invalid(format!("the STL file cannot be read: {e}")))?;
        let vertices = mesh
            .vertices
            .iter()
            .map(|v| Vector3::new(v[0] as Real, v[1] as Real, v[2] as Real) * scale + offset)
            .collect();
        let triangles = mesh.faces.iter().map(|f| f.vertices).collect();
        Self::new(vertices, triangles)
    }

    /// The triangles' corners.
    pub fn triangles(&self) -> impl Iterator<Item = [Vector3; 3]> + '_ {
        self.triangles.iter().map(|t| t.map(|i| self.vertices[i]))
    }

    /// How many triangles.
    pub fn len(&self) -> usize {
        self.triangles.len()
    }

    /// Whether it has no triangles (never, once made).
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The volume enclosed with its sign: positive for outward normals (the divergence
    /// theorem: the sum of a . (b x c) / 6 over the triangles).
    fn signed_volume(&self) -> Real {
        self.triangles()
            .map(|[a, b, c]| a.dot(&b.cross(&c)))
            .sum::<Real>()
            / 6.0
    }

    /// The volume enclosed (m^3).
    pub fn volume(&self) -> Real {
        self.signed_volume().abs()
    }

    /// The lower and upper corners of its bounding box.
    pub fn bounds(&self) -> (Vector3, Vector3) {
        self.bounds
    }

    /// The generalised winding number at `x`: 1 inside, 0 outside, 1/2 on a face.
    pub fn winding_number(&self, x: &Vector3) -> Real {
        let total: Real = self
            .triangles()
            .map(|[a, b, c]| {
                let (a, b, c) = (a - x, b - x, c - x);
                let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
                let numerator = a.dot(&b.cross(&c));
                let denominator = la * lb * lc + a.dot(&b) * lc + a.dot(&c) * lb + b.dot(&c) * la;
                2.0 * numerator.atan2(denominator)
            })
            .sum();
        total / (4.0 * std::f64::consts::PI as Real)
    }

    /// Whether `x` lies strictly inside: a winding number above 1/2 and not on the
    /// surface (to 1e-9 of the mesh's size).
    pub fn contains(&self, x: &Vector3) -> bool {
        let (lo, hi) = self.bounds();
        if (0..3).any(|a| x[a] <= lo[a] || x[a] >= hi[a]) {
            return false;
        }
        self.winding_number(x) > 0.5 && (self.nearest_point(x) - x).norm() > 1e-9 * (hi - lo).norm()
    }

    /// The point of the surface nearest to `x`.
    pub fn nearest_point(&self, x: &Vector3) -> Vector3 {
        self.triangles()
            .map(|[a, b, c]| nearest_on_triangle(x, &a, &b, &c))
            .min_by(|p, q| (p - x).norm_squared().total_cmp(&(q - x).norm_squared()))
            .unwrap_or(*x)
    }

    /// The points of `lattice` inside. The cost is the bounding box's lattice points
    /// times the triangles.
    pub fn lattice_points(&self, lattice: &crate::Lattice) -> Vec<Vector3> {
        let (lo, hi) = self.bounds();
        lattice
            .points_in(&lo, &hi)
            .into_iter()
            .filter(|x| self.contains(x))
            .collect()
    }

    /// The offset x_g - x from a boundary particle at `x` inside to its mDBC ghost node
    /// (English et al. 2022, sec. 2.2): its mirror image through the nearest point p of
    /// the surface, 2 (p - x); where several faces of different planes are as near (to
    /// round-off: a particle on a box's diagonal plane at an edge or a corner), the
    /// mirrors across each summed, as [`crate::BoundaryShape::Solid`] does for a box.
    /// Facets within 8 degrees of each other count as one plane (a curved surface's).
    /// `None` outside.
    ///
    /// ```
    /// use sphwave_boundaries::TriangleMesh;
    /// use sphwave_core::Vector3;
    ///
    /// let cube = TriangleMesh::cuboid(Vector3::zeros(), Vector3::repeat(1.0)).unwrap();
    /// let g = cube.ghost_offset(&Vector3::new(0.5, 0.5, 0.95)).unwrap();
    /// assert!((g - Vector3::new(0.0, 0.0, 0.1)).norm() < 1e-12);
    /// // A corner particle, mirrored through the corner.
    /// let g = cube.ghost_offset(&Vector3::new(0.95, 0.95, 0.95)).unwrap();
    /// assert!((g - Vector3::repeat(0.1)).norm() < 1e-12);
    /// ```
    pub fn ghost_offset(&self, x: &Vector3) -> Option<Vector3> {
        if !self.contains(x) {
            return None;
        }
        let nearest: Vec<(Real, Vector3, Vector3)> = self
            .triangles()
            .map(|[a, b, c]| {
                let p = nearest_on_triangle(x, &a, &b, &c);
                ((p - x).norm(), p, (b - a).cross(&(c - a)).normalize())
            })
            .collect();
        let d = nearest.iter().map(|n| n.0).fold(Real::INFINITY, Real::min);
        let (lo, hi) = self.bounds();
        let tolerance = 1e-9 * (hi - lo).norm();
        let mut planes: Vec<(Vector3, Vector3)> = Vec::new();
        for (_, p, n) in nearest.iter().filter(|t| t.0 - d <= tolerance) {
            if !planes.iter().any(|(m, _)| m.dot(n) > SAME_PLANE) {
                planes.push((*n, *p));
            }
        }
        Some(planes.iter().map(|(_, p)| 2.0 * (p - x)).sum())
    }
}

/// The cosine below which two facets' normals are different planes (8 degrees).
const SAME_PLANE: Real = 0.99;

/// The point of the triangle (a, b, c) nearest to `p` (Ericson 2005, Real-Time
/// Collision Detection, sec. 5.1.5: the Voronoi regions of the vertices, then of the
/// edges, then the face).
fn nearest_on_triangle(p: &Vector3, a: &Vector3, b: &Vector3, c: &Vector3) -> Vector3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BoundaryShape, Lattice};

    /// A closed polyhedral approximation of a vertical cylinder: `n` sides, radius
    /// `r`, from z = 0 to `l`, about (0, 0).
    fn prism(n: usize, r: Real, l: Real) -> (Vec<Vector3>, Vec<[usize; 3]>) {
        let mut v = Vec::new();
        for k in 0..n {
            let t = 2.0 * std::f64::consts::PI as Real * k as Real / n as Real;
            v.push(Vector3::new(r * t.cos(), r * t.sin(), 0.0));
            v.push(Vector3::new(r * t.cos(), r * t.sin(), l));
        }
        let (bottom, top) = (v.len(), v.len() + 1);
        v.push(Vector3::zeros());
        v.push(Vector3::new(0.0, 0.0, l));
        let mut t = Vec::new();
        for k in 0..n {
            let (a0, a1) = (2 * k, 2 * k + 1);
            let (b0, b1) = (2 * ((k + 1) % n), 2 * ((k + 1) % n) + 1);
            t.push([a0, b0, a1]);
            t.push([b0, b1, a1]);
            t.push([bottom, b0, a0]);
            t.push([top, a1, b1]);
        }
        (v, t)
    }

    #[test]
    fn a_cube_fills_the_lattice_as_the_box_does_and_mirrors_as_it() {
        let (min, max) = (Vector3::new(0.1, 0.2, 0.0), Vector3::new(0.5, 0.4, 0.3));
        let cube = TriangleMesh::cuboid(min, max).unwrap();
        let lattice = Lattice::new(0.05).unwrap();
        let mesh_points = cube.lattice_points(&lattice);
        let box_points = lattice.points_in(&min, &max);
        assert_eq!(mesh_points, box_points);
        let solid = BoundaryShape::Solid { min, max };
        for x in &mesh_points {
            let (a, b) = (
                cube.ghost_offset(x).unwrap(),
                solid.ghost_offset(x).unwrap(),
            );
            // The same mirror wherever one face is the nearest; through the edge or
            // corner where several are (the box sums the faces' mirrors: the same).
            assert!((a - b).norm() < 1e-12, "{x:?}: mesh {a:?}, box {b:?}");
        }
    }

    #[test]
    fn a_prism_holds_its_volume_and_inward_normals_are_flipped() {
        let (v, t) = prism(64, 0.1, 0.5);
        let mesh = TriangleMesh::new(v.clone(), t.clone()).unwrap();
        let exact = 0.5 * 64.0 * 0.01 * (2.0 * std::f64::consts::PI / 64.0).sin() * 0.5;
        assert!((mesh.volume() - exact).abs() < 1e-12);
        assert!((mesh.winding_number(&Vector3::new(0.02, 0.03, 0.2)) - 1.0).abs() < 1e-9);
        assert!(mesh.winding_number(&Vector3::new(0.2, 0.0, 0.2)).abs() < 1e-9);
        let flipped: Vec<[usize; 3]> = t.iter().map(|&[a, b, c]| [a, c, b]).collect();
        let inward = TriangleMesh::new(v, flipped).unwrap();
        assert_eq!(inward, mesh);
        let dp = 0.01;
        let n = mesh.lattice_points(&Lattice::new(dp).unwrap()).len();
        assert!(((n as Real * dp.powi(3)) / exact - 1.0).abs() < 0.03, "{n}");
    }

    #[test]
    fn open_and_inconsistent_meshes_are_refused_with_the_fault_counted() {
        let (v, mut t) = prism(8, 0.1, 0.5);
        // Drop the top's fan: 8 triangles, 8 open edges on the rim.
        t.retain(|tri| tri[0] != v.len() - 1);
        let e = TriangleMesh::new(v.clone(), t.clone())
            .unwrap_err()
            .to_string();
        assert!(e.contains("not watertight: 8 open edge(s)"), "{e}");
        let (v, mut t) = prism(8, 0.1, 0.5);
        t[0].swap(1, 2);
        let e = TriangleMesh::new(v, t).unwrap_err().to_string();
        assert!(e.contains("runs the same way in two triangles"), "{e}");
        let e = TriangleMesh::new(vec![Vector3::zeros(); 3], vec![[0, 1, 2]])
            .unwrap_err()
            .to_string();
        assert!(e.contains("triangle 0 has zero area"), "{e}");
    }

    #[test]
    fn an_stl_file_is_read_scaled_and_moved() {
        let cube = TriangleMesh::cuboid(Vector3::zeros(), Vector3::repeat(1.0)).unwrap();
        let triangles: Vec<stl_io::Triangle> = cube
            .triangles()
            .map(|[a, b, c]| stl_io::Triangle {
                normal: stl_io::Normal::new([0.0; 3]),
                vertices: [a, b, c]
                    .map(|p| stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32])),
            })
            .collect();
        let mut bytes = Vec::new();
        stl_io::write_stl(&mut bytes, triangles.iter()).unwrap();
        let read = TriangleMesh::read_stl(
            &mut std::io::Cursor::new(&bytes),
            0.5,
            Vector3::new(1.0, 0.0, 0.0),
        )
        .unwrap();
        assert_eq!(read.len(), 12);
        assert!((read.volume() - 0.125).abs() < 1e-12);
        let (lo, hi) = read.bounds();
        assert!((lo - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
        assert!((hi - Vector3::new(1.5, 0.5, 0.5)).norm() < 1e-12);
        let e = TriangleMesh::read_stl(
            &mut std::io::Cursor::new(b"solid x\nfacet"),
            1.0,
            Vector3::zeros(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("cannot be read"), "{e}");
    }
}
