//! Polygons (issue 15): validation with the fault named, either orientation, the
//! lattice fill, and mDBC ghost nodes that mirror each boundary particle across the
//! outline, the same as `BoundaryShape::Solid` for a rectangle.

use proptest::prelude::*;
use sphwave_boundaries::{BoundaryShape, Lattice, Polygon};
use sphwave_core::{Real, Vector2};

fn v(x: Real, z: Real) -> Vector2 {
    Vector2::new(x, z)
}

fn refusal(vertices: Vec<Vector2>) -> String {
    Polygon::new(vertices).unwrap_err().to_string()
}

#[test]
fn bad_polygons_are_refused_with_the_fault_named() {
    assert!(refusal(vec![v(0.0, 0.0), v(1.0, 0.0)]).contains("at least 3 vertices, not 2"));
    assert!(refusal(vec![v(0.0, 0.0), v(1.0, Real::NAN), v(0.0, 1.0)]).contains("vertex 1"));
    assert!(
        refusal(vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)])
            .contains("edge 1 has zero length")
    );
    // A bow tie: edges 0 and 2 cross.
    let bow = refusal(vec![v(0.0, 0.0), v(1.0, 1.0), v(1.0, 0.0), v(0.0, 1.0)]);
    assert!(bow.contains("edges 0 and 2 cross"), "{bow}");
    // Folded back along itself.
    assert!(refusal(vec![v(0.0, 0.0), v(2.0, 0.0), v(1.0, 0.0)]).contains("cross or touch"));
    // A vertex touching another edge (a pinched outline).
    let pinched = refusal(vec![
        v(0.0, 0.0),
        v(2.0, 0.0),
        v(2.0, 2.0),
        v(1.0, 0.0),
        v(0.0, 2.0),
    ]);
    assert!(pinched.contains("cross or touch"), "{pinched}");
}

#[test]
fn either_orientation_gives_the_same_polygon() {
    let ccw = vec![v(0.0, 0.0), v(4.0, 0.0), v(2.5, 0.3), v(1.5, 0.3)];
    let cw: Vec<Vector2> = ccw.iter().rev().copied().collect();
    let (a, b) = (Polygon::new(ccw).unwrap(), Polygon::new(cw).unwrap());
    assert!(a.area() > 0.0 && (a.area() - b.area()).abs() < 1e-12);
    for k in 0..4 {
        // Outward normals: the bed edge (0, 0)-(4, 0) faces down.
        let n = a.edge_normal(k);
        let (p, q) = (a.vertices()[k], a.vertices()[(k + 1) % 4]);
        let mid = 0.5 * (p + q);
        assert!(!a.contains(&(mid + 1e-3 * n)) && a.contains(&(mid - 1e-3 * n)));
    }
    assert!((a.edge_normal(0) - v(0.0, -1.0)).norm() < 1e-12);
}

#[test]
fn a_rectangle_matches_the_solid_box() {
    let lattice = Lattice::new(0.05).unwrap();
    let (min, max) = (v(50.0, 0.6), v(55.0, 1.2));
    let polygon = Polygon::rectangle(min, max).unwrap();
    let solid = BoundaryShape::Solid { min, max };
    let points = polygon.lattice_points(&lattice, None);
    assert_eq!(points, lattice.points_in(&min, &max));
    for x in &points {
        let (a, b) = (
            polygon.ghost_offset(x).unwrap(),
            solid.ghost_offset(x).unwrap(),
        );
        assert!((a - b).norm() < 1e-9, "at {x:?}: {a:?} against {b:?}");
    }
    // A shell three layers thick: all but the core.
    let shell = polygon.lattice_points(&lattice, Some(3));
    assert_eq!(shell.len(), 100 * 12 - 94 * 6);
}

/// A convex polygon of `n` vertices on the circle of radius `r` about `c`, at the
/// sorted `angles`.
fn on_circle(c: Vector2, r: Real, angles: &[Real]) -> Vec<Vector2> {
    let mut a = angles.to_vec();
    a.sort_by(Real::total_cmp);
    a.iter().map(|t| c + r * v(t.cos(), t.sin())).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A square turned by any angle: its lattice fill holds area / dp^2 points to
    /// within its perimeter's worth, and a particle near an edge's middle has its ghost
    /// at 2 d along the edge's outward normal, d outside.
    #[test]
    fn a_turned_square_fills_and_mirrors(theta in 0.0..std::f64::consts::FRAC_PI_2) {
        let (c, s, half) = (v(1.0, 1.0), v(theta.cos(), theta.sin()), 0.5);
        let t = v(-s.y, s.x);
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        let square = Polygon::new(corners.iter().map(|&(a, b)| c + half * (a * s + b * t)).collect()).unwrap();
        prop_assert!((square.area() - 1.0).abs() < 1e-12);
        let dp = 0.02;
        let lattice = Lattice::new(dp).unwrap();
        let n = square.lattice_points(&lattice, None).len() as Real;
        prop_assert!((n * dp * dp - 1.0).abs() < 4.0 * dp, "{} points", n);
        // A particle 0.7 dp inside the edge from corner 0 to corner 1, at its middle.
        let normal = square.edge_normal(0);
        let mid = c - half * t;
        prop_assert!((normal + t).norm() < 1e-12);
        let x = mid - 0.7 * dp * normal;
        let ghost = square.ghost_offset(&x).unwrap();
        prop_assert!((ghost - 1.4 * dp * normal).norm() < 1e-12);
        let image = x + ghost;
        prop_assert!(!square.contains(&image));
        prop_assert!((square.distance_to_outline(&image) - 0.7 * dp).abs() < 1e-12);
        prop_assert!((square.normal_at(&x) - normal).norm() < 1e-12);
    }

    /// Random convex polygons: valid in both orientations, and the ghost node of every
    /// particle of a three-layer shell lies outside the polygon, the particle's normal
    /// a unit vector.
    #[test]
    fn convex_polygons_mirror_their_shell(angles in prop::collection::vec(0.0..std::f64::consts::TAU, 3..9)) {
        let vertices = on_circle(v(0.0, 0.0), 1.0, &angles);
        let min_gap = {
            let mut a = angles.clone();
            a.sort_by(Real::total_cmp);
            let gaps = a.windows(2).map(|w| w[1] - w[0]).chain(std::iter::once(std::f64::consts::TAU - a[a.len() - 1] + a[0]));
            gaps.fold(Real::INFINITY, Real::min)
        };
        prop_assume!(min_gap > 0.05);
        let Ok(polygon) = Polygon::new(vertices.clone()) else {
            return Err(TestCaseError::fail("a convex polygon was refused"));
        };
        prop_assume!(polygon.area() > 0.05);
        let reversed = Polygon::new(vertices.into_iter().rev().collect()).unwrap();
        prop_assert!((polygon.area() - reversed.area()).abs() < 1e-12);
        let lattice = Lattice::new(0.05).unwrap();
        for x in polygon.lattice_points(&lattice, Some(3)) {
            let d = polygon.distance_to_outline(&x);
            prop_assert!(d <= 0.15 + 1e-12);
            let image = x + polygon.ghost_offset(&x).unwrap();
            prop_assert!(!polygon.contains(&image), "the ghost of {:?} is inside", x);
            let n = polygon.normal_at(&x);
            prop_assert!((n.norm() - 1.0).abs() < 1e-12);
        }
    }
}

/// A trapezoidal bar (a submerged breakwater) as a body of boundary particles: with its
/// polygon as its mDBC shape, every particle gets a ghost node outside the bar, in the
/// fluid, no farther from the outline than the bar's three layers reach.
#[test]
fn a_polygon_body_has_every_ghost_node_in_the_fluid() {
    use sphwave_boundaries::{BodyShape, GhostNodes};
    use sphwave_core::{BodyId, ParticleKind, Particles};
    let bar = Polygon::new(vec![v(1.0, 0.0), v(3.0, 0.0), v(2.4, 0.3), v(1.6, 0.3)]).unwrap();
    let lattice = Lattice::new(0.02).unwrap();
    let mut particles = Particles::<2>::new();
    for x in bar.lattice_points(&lattice, Some(3)) {
        particles.push(
            x,
            Vector2::zeros(),
            1000.0,
            0.4,
            ParticleKind::FixedBoundary,
            BodyId(3),
        );
    }
    assert!(particles.len() > 300);
    let shapes = [BodyShape {
        body: BodyId(3),
        shape: BoundaryShape::Polygon(bar.clone()),
    }];
    let ghosts = GhostNodes::from_shapes(&particles, &shapes).unwrap();
    assert_eq!(ghosts.count(), particles.len());
    for (k, x) in particles.position.iter().enumerate() {
        let g = x + ghosts.offset(k as u32).unwrap();
        assert!(!bar.contains(&g), "the ghost of {x:?} is inside the bar");
        assert!(bar.distance_to_outline(&g) <= 3.0 * 0.02 + 1e-9);
    }
    // A particle outside the bar is not on its solid side: refused.
    particles.push(
        v(0.5, 0.1),
        Vector2::zeros(),
        1000.0,
        0.4,
        ParticleKind::FixedBoundary,
        BodyId(3),
    );
    assert!(GhostNodes::from_shapes(&particles, &shapes).is_err());
    // A polygon in a 3D case is refused.
    let shape3 = BoundaryShape::<3>::Polygon(bar);
    assert!(
        shape3
            .validate()
            .unwrap_err()
            .to_string()
            .contains("2D shapes")
    );
}
