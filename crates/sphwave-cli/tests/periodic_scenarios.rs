//! Periodic scenarios (`[domain] periodic`, issue 16): the 3D twin of case B is the 2D
//! case's lattice repeated across its width, with no wall across it; a layer of still
//! water periodic along x and y, over a bed only, has no ends and no side walls, so it
//! stays still and the bed carries its weight, with DBC and with mDBC (whose ghost
//! nodes are mirrored across the bed only).

use sphwave::core::{ParticleKind, Real};
use sphwave_scenarios::{Case, Scenario};

use crate::common;
use common::mean_from;

const TWIN_2D: &str = include_str!("../../../examples/periodic/box_2d.toml");
const TWIN_3D: &str = include_str!("../../../examples/periodic/box_3d.toml");
const TWIN_2D_H3D: &str = include_str!("../../../examples/periodic/box_2d_h3d.toml");

fn build<const D: usize>(text: &str, name: &str) -> Case<D> {
    Scenario::parse(text, name)
        .unwrap()
        .build_in::<D>(name, text)
        .unwrap()
}

/// The particles of each kind in a case.
fn counts<const D: usize>(case: &Case<D>) -> [usize; 3] {
    let p = &case.particles;
    let of = |kind| (0..p.len()).filter(|&i| p.kind[i] == kind).count();
    [
        of(ParticleKind::Fluid),
        of(ParticleKind::FixedBoundary),
        of(ParticleKind::MovingBoundary),
    ]
}

#[test]
fn the_3d_twin_is_the_2d_case_repeated_across_its_period() {
    let (flat, wide) = (
        build::<2>(TWIN_2D, "box_2d.toml"),
        build::<3>(TWIN_3D, "box_3d.toml"),
    );
    assert_eq!(wide.periodic, [false, true, false]);
    assert_eq!(flat.periodic, [false, false]);
    let width = 8;
    let [fluid2, ..] = counts(&flat);
    let [fluid3, fixed3, moving3] = counts(&wide);
    // The water: each 2D lattice point, 8 times across (the box cuts both alike).
    assert_eq!(fluid3, width * fluid2);
    // The paddle: its 4 layers (the 3D default) over its 20 dp height, across the width.
    assert_eq!(moving3, 4 * 20 * width);
    // No wall across the period: every boundary particle lies inside it, and the bed,
    // the far wall and the box fill each of the 8 columns alike.
    let p = &wide.particles;
    let mut per_column = vec![0usize; width];
    for i in (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::FixedBoundary) {
        let y = p.position[i].y;
        assert!((0.0..0.8).contains(&y), "a wall particle at y = {y}");
        per_column[(y / 0.1).floor() as usize] += 1;
    }
    assert!(
        per_column.iter().all(|&n| n == fixed3 / width),
        "{per_column:?}"
    );
}

/// The 2D twin at the 3D kernel (`box_2d_h3d.toml`) is one column of the 3D twin: the
/// same h in metres and every kind of particle 8 times across, the walls and paddle
/// 4 layers thick in both, so that only the dimension and the periodic boundary differ
/// between the two runs compared in docs/validation.md.
#[test]
fn the_2d_twin_at_the_3d_kernel_is_one_column_of_the_3d_twin() {
    let (flat, wide) = (
        build::<2>(TWIN_2D_H3D, "box_2d_h3d.toml"),
        build::<3>(TWIN_3D, "box_3d.toml"),
    );
    let h2 = flat.parameters.smoothing_length::<2>().unwrap();
    let h3 = wide.parameters.smoothing_length::<3>().unwrap();
    assert!((h2 - h3).abs() <= 1e-12 * h3, "h {h2} against {h3}");
    // The default 2D file's kernel is narrower: 1.70 dp against 2.08 dp.
    let h_default = build::<2>(TWIN_2D, "box_2d.toml")
        .parameters
        .smoothing_length::<2>()
        .unwrap();
    assert!(h_default < 0.85 * h3);
    let (column, across) = (counts(&flat), counts(&wide));
    for kind in 0..3 {
        assert_eq!(
            across[kind],
            8 * column[kind],
            "kind {kind}: {column:?} {across:?}"
        );
    }
}

/// Still water 8 dp deep over a bed 16 dp x 8 dp, periodic along x and y.
fn layer(boundary: &str) -> Case<3> {
    let text = format!(
        r#"
name = "layer"
[domain]
min = [0.0, 0.0, -0.05]
max = [0.16, 0.08, 0.2]
periodic = ["x", "y"]
[physics]
dp = 0.01
coefsound = 20.0
boundary = "{boundary}"
[[fluid]]
min = [0.0, 0.0, 0.0]
max = [0.16, 0.08, 0.08]
[tank]
min = [0.0, 0.0, 0.0]
max = [0.16, 0.08, 0.12]
[[load]]
name = "bed"
body = "tank"
area = 1.0
[[gauge]]
name = "seam"
x = 0.0
y = 0.0
[[gauge]]
name = "middle"
x = 0.08
y = 0.04
[[pressure]]
name = "seam"
at = [0.0, 0.0, 0.04]
[[pressure]]
name = "middle"
at = [0.08, 0.04, 0.04]
[output]
t_end = 0.1
sample_interval = 0.005
frame_interval = 0.0
"#
    );
    build::<3>(&text, "layer.toml")
}

#[test]
fn a_layer_periodic_in_x_and_y_stays_still_on_its_bed() {
    for boundary in ["dbc", "mdbc"] {
        let case = layer(boundary);
        // Only the bed: 4 layers under 16 x 8 columns.
        assert_eq!(counts(&case), [16 * 8 * 8, 16 * 8 * 4, 0], "{boundary}");
        let dir = tempfile::tempdir().unwrap();
        let summary = common::run_quietly(&case, dir.path());
        assert_eq!(summary.excluded, 0, "{boundary}");
        let g = case.parameters.gravity;
        // No end and no side wall: no particle faster than 1 % of sqrt(g d) (an end
        // without its images would slump at about sqrt(g d)).
        let bound = 0.01 * (g * 0.08).sqrt();
        assert!(
            summary.max_speed < bound,
            "{boundary}: max speed {} m/s, bound {bound}",
            summary.max_speed
        );
        // The bed carries the water's weight within 1 %, and nothing sideways.
        let weight: Real = (0..case.particles.len())
            .filter(|&i| case.particles.kind[i] == ParticleKind::Fluid)
            .map(|i| case.particles.mass[i] * g)
            .sum();
        let load = |name: &str| mean_from(&summary.load(name).unwrap(), 0.03);
        let fz = -load("bed_Fz");
        eprintln!(
            "{boundary}: bed F_z {fz:.4} N, weight {weight:.4} N, max speed {} m/s",
            summary.max_speed
        );
        assert!(
            (fz / weight - 1.0).abs() < 0.01,
            "{boundary}: F_z {fz} N, weight {weight} N"
        );
        for name in ["bed_Fx", "bed_Fy"] {
            assert!(
                load(name).abs() < 1e-3 * weight,
                "{boundary}: {name} {}",
                load(name)
            );
        }
        // The probes at the corner of both seams read what those in the middle read
        // (without the images they would see a quarter of a kernel of water): the
        // level within a twentieth of dp, the pressure within 0.5 %.
        let level = |name: &str| mean_from(&summary.gauge(name).unwrap(), 0.03);
        let pressure = |name: &str| mean_from(&summary.pressure(name).unwrap(), 0.03);
        let (seam, middle) = (level("seam"), level("middle"));
        eprintln!(
            "{boundary}: levels {seam:.5} / {middle:.5} m, pressures {:.2} / {:.2} Pa",
            pressure("seam"),
            pressure("middle")
        );
        assert!(
            (seam - middle).abs() < 0.05 * 0.01 && (middle - 0.08).abs() < 0.1 * 0.01,
            "{boundary}: levels {seam} and {middle} m"
        );
        assert!(
            (pressure("seam") / pressure("middle") - 1.0).abs() < 5e-3,
            "{boundary}: pressures {} and {} Pa",
            pressure("seam"),
            pressure("middle")
        );
    }
}
