//! STL bodies in scenario files (issue 16): a `[[body]]` read from a closed triangle
//! mesh, its path relative to the scenario file, scaled and placed; filled on the
//! lattice exactly as the same box given by its corners; a mesh with holes refused
//! with the count of its open edges; a 2D scenario refusing meshes.

use sphwave::boundaries::{BoundaryShape, TriangleMesh};
use sphwave::core::{BodyId, Vector3};
use sphwave_scenarios::Scenario;
use sphwave_scenarios::scenarios::FIRST_BODY;
use std::path::Path;

/// A closed 3D tank, 0.4 x 0.2 x 0.2 m of water at dp = 0.02 m, with one body.
fn scenario(body: &str) -> String {
    format!(
        r#"
name = "stl_tank"
[domain]
min = [-0.1, -0.1, -0.1]
max = [0.5, 0.3, 0.4]
[physics]
dp = 0.02
coefsound = 10.0
[[fluid]]
min = [0.0, 0.0, 0.0]
max = [0.4, 0.2, 0.2]
[tank]
min = [0.0, 0.0, 0.0]
max = [0.4, 0.2, 0.3]
[[body]]
name = "block"
{body}
[output]
t_end = 0.1
"#
    )
}

/// Writes `mesh`'s triangles as a binary STL file.
fn write_stl(path: &Path, triangles: impl Iterator<Item = [Vector3; 3]>) {
    let triangles: Vec<stl_io::Triangle> = triangles
        .map(|t| stl_io::Triangle {
            normal: stl_io::Normal::new([0.0; 3]),
            vertices: t.map(|p| stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32])),
        })
        .collect();
    let mut file = std::fs::File::create(path).unwrap();
    stl_io::write_stl(&mut file, triangles.iter()).unwrap();
}

fn build(dir: &Path, text: &str) -> Result<sphwave_scenarios::Case<3>, sphwave_scenarios::Error> {
    let path = dir.join("tank.toml");
    std::fs::write(&path, text).unwrap();
    let name = path.to_string_lossy().into_owned();
    Scenario::parse(text, &name)?.build_in::<3>(&name, text)
}

#[test]
fn an_stl_cube_is_the_box_of_its_corners() {
    let dir = tempfile::tempdir().unwrap();
    // A block 1 x 1 x 2 in units of 10 cm (scale 0.1), placed by the offset.
    let unit = TriangleMesh::cuboid(Vector3::zeros(), Vector3::new(1.0, 1.0, 2.0)).unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    write_stl(&dir.path().join("meshes/block.stl"), unit.triangles());
    let from_mesh = build(
        dir.path(),
        &scenario("stl = \"meshes/block.stl\"\nscale = 0.1\noffset = [0.1, 0.04, 0.0]"),
    )
    .unwrap();
    let from_box = build(
        dir.path(),
        &scenario("min = [0.1, 0.04, 0.0]\nmax = [0.2, 0.14, 0.2]"),
    )
    .unwrap();
    assert_eq!(from_mesh.particles.position, from_box.particles.position);
    assert_eq!(from_mesh.particles.kind, from_box.particles.kind);
    let block = BodyId(FIRST_BODY);
    let count = |case: &sphwave_scenarios::Case<3>| {
        (0..case.particles.len())
            .filter(|&i| case.particles.body[i] == block)
            .count()
    };
    assert_eq!(count(&from_mesh), 5 * 5 * 10);
    let shape = from_mesh.shapes.iter().find(|s| s.body == block).unwrap();
    assert!(matches!(shape.shape, BoundaryShape::Mesh(_)));
}

#[test]
fn a_mesh_with_holes_or_a_missing_file_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let cube = TriangleMesh::cuboid(Vector3::zeros(), Vector3::repeat(0.1)).unwrap();
    // Two triangles left out: a square hole of 4 open edges.
    write_stl(&dir.path().join("open.stl"), cube.triangles().skip(2));
    let err = build(dir.path(), &scenario("stl = \"open.stl\""))
        .unwrap_err()
        .to_string();
    assert!(err.contains("`body.stl`"), "{err}");
    assert!(err.contains("open.stl"), "{err}");
    assert!(err.contains("not watertight: 4 open edge(s)"), "{err}");

    let err = build(dir.path(), &scenario("stl = \"absent.stl\""))
        .unwrap_err()
        .to_string();
    assert!(err.contains("absent.stl"), "{err}");
    assert!(err.contains("`body.stl`"), "{err}");

    // A mesh with a box's corners, or a scale without a mesh.
    let err = build(
        dir.path(),
        &scenario("stl = \"open.stl\"\nmin = [0.1, 0.04, 0.0]\nmax = [0.2, 0.14, 0.2]"),
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("give one shape"), "{err}");
    let err = build(
        dir.path(),
        &scenario("min = [0.1, 0.04, 0.0]\nmax = [0.2, 0.14, 0.2]\nscale = 0.1"),
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("only a mesh (`stl`) has this"), "{err}");
}

#[test]
fn a_2d_scenario_refuses_a_mesh() {
    let text = include_str!("small_tank.toml")
        .replace("min = [0.8, 0.3]\nmax = [1.2, 0.6]", "stl = \"block.stl\"");
    let err = Scenario::parse(&text, "small_tank.toml")
        .unwrap()
        .build("small_tank.toml", &text)
        .unwrap_err()
        .to_string();
    assert!(err.contains("`body.stl`"), "{err}");
    assert!(err.contains("a 3D feature"), "{err}");
}
