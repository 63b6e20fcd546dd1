//! 3D scenario files (issue 16): the dimension comes from the vectors, a file that mixes
//! lengths is refused with the first mismatch named, 2D-only features are refused in
//! 3D, and a 3D flume with a piston runs through the same runner as in 2D: the paddle
//! spans the flume's width, and the wave it makes is the same across the width.

use sphwave::core::{ParticleKind, Real};
use sphwave_scenarios::scenarios::PADDLE;
use sphwave_scenarios::{Error, Scenario};

use crate::common;

/// A flume 1 m long and 0.12 m wide, 0.1 m deep, dp = 0.02 m (d/dp = 5), a Rayleigh
/// piston at x = 0 making H/d = 0.3, gauges at x = 0.45 m a quarter of the width from
/// each side wall and in the middle, to t = 1.3 s: the crest leaves the paddle half the
/// stroke's 1.42 s after the start and passes the gauges at about 1.1 s, half a second
/// before it would reach the far wall.
const FLUME: &str = r#"
name = "flume3d"

[domain]
min = [-0.2, -0.1, -0.1]
max = [1.2, 0.22, 0.3]

[physics]
dp = 0.02
coefh = 1.2
coefsound = 10.0
sound_depth = 0.1

[[fluid]]
min = [0.0, 0.0, 0.0]
max = [1.0, 0.12, 0.1]

[tank]
min = [-0.08, 0.0, 0.0]
max = [1.0, 0.12, 0.2]
open = ["left", "top"]

[wave_maker]
law = "rayleigh"
height = 0.03
depth = 0.1
start = 0.0
x = 0.0

[[gauge]]
name = "front"
x = 0.45
y = 0.03

[[gauge]]
name = "back"
x = 0.45
y = 0.09

[[gauge]]
name = "middle"
x = 0.45

[output]
t_end = 1.3
sample_interval = 0.01
"#;

/// The same flume's x-z section, a 2D scenario.
fn flume_2d() -> String {
    FLUME
        .replace("min = [-0.2, -0.1, -0.1]", "min = [-0.2, -0.1]")
        .replace("max = [1.2, 0.22, 0.3]", "max = [1.2, 0.3]")
        .replace("min = [0.0, 0.0, 0.0]", "min = [0.0, 0.0]")
        .replace("max = [1.0, 0.12, 0.1]", "max = [1.0, 0.1]")
        .replace("min = [-0.08, 0.0, 0.0]", "min = [-0.08, 0.0]")
        .replace("max = [1.0, 0.12, 0.2]", "max = [1.0, 0.2]")
        .replace("y = 0.03\n", "")
        .replace("y = 0.09\n", "")
}

/// A gauge's crest: its time and its height above the gauge's first (still) reading.
fn crest_of(series: &[(Real, Real)]) -> (Real, Real) {
    let (t, top) = series
        .iter()
        .copied()
        .fold((0.0, Real::MIN), |a, b| if b.1 > a.1 { b } else { a });
    (t, top - series[0].1)
}

fn build3(text: &str) -> Result<sphwave_scenarios::Case<3>, Error> {
    Scenario::parse(text, "flume3d.toml")?.build_in::<3>("flume3d.toml", text)
}

#[test]
fn the_dimension_comes_from_the_vectors() {
    let scenario = Scenario::parse(FLUME, "flume3d.toml").unwrap();
    assert_eq!(scenario.dimension("flume3d.toml", FLUME).unwrap(), 3);
    let two = include_str!("../../../examples/solitary_box.toml");
    let scenario = Scenario::parse(two, "solitary_box.toml").unwrap();
    assert_eq!(scenario.dimension("solitary_box.toml", two).unwrap(), 2);

    // One vector of another length: refused, naming it and its line.
    let mixed = FLUME.replace("max = [1.0, 0.12, 0.1]", "max = [1.0, 0.1]");
    let err = build3(&mixed).unwrap_err().to_string();
    assert!(err.contains("fluid[0].max"), "{err}");
    assert!(err.contains("flume3d.toml:"), "{err}");
    assert!(err.contains("2 components where domain.min has 3"), "{err}");
    // A 3D file built as 2D (the 2D `build`) is refused, not cut to the x-z plane.
    let err = Scenario::parse(FLUME, "flume3d.toml")
        .unwrap()
        .build("flume3d.toml", FLUME)
        .unwrap_err()
        .to_string();
    assert!(err.contains("a 3D scenario, built as a 2D case"), "{err}");
    // A vector of 4 components is refused as the file is read, with its line.
    let four = FLUME.replace("max = [1.0, 0.12, 0.1]", "max = [1.0, 0.12, 0.1, 0.0]");
    let err = Scenario::parse(&four, "flume3d.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("4 component(s)"), "{err}");
}

#[test]
fn features_of_the_other_dimension_are_refused() {
    // A 2D-only bed in a 3D file.
    let bed = format!("{FLUME}\n[bed]\npoints = [[0.0, 0.0], [1.0, 0.05]]\n");
    let err = build3(&bed).unwrap_err().to_string();
    assert!(
        err.contains("bed.points") && err.contains("2D feature"),
        "{err}"
    );
    // A polygonal body in a 3D file.
    let polygon = format!(
        "{FLUME}\n[[body]]\nname = \"bar\"\npoints = [[0.5, 0.0], [0.7, 0.0], [0.6, 0.05]]\n"
    );
    let err = build3(&polygon).unwrap_err().to_string();
    assert!(err.contains("body.points"), "{err}");
    // A gauge's y in a 2D file.
    let two = include_str!("../../../examples/solitary_box.toml").replace(
        "name = \"x35\"\nx = 35.0",
        "name = \"x35\"\nx = 35.0\ny = 0.1",
    );
    let err = Scenario::parse(&two, "box.toml")
        .unwrap()
        .build("box.toml", &two)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("gauge.y") && err.contains("3D feature"),
        "{err}"
    );
}

/// The paddle is a plane of moving boundary particles across the whole inner width, as
/// thick as the walls (4 layers with coefh 1.2 in 3D, h = 2.08 dp); the gauges stand
/// where they are asked to, the middle one at half the width.
#[test]
fn the_3d_flume_builds_its_paddle_across_the_width() {
    let case = build3(FLUME).unwrap();
    let p = &case.particles;
    let paddle: Vec<_> = (0..p.len()).filter(|&i| p.body[i] == PADDLE).collect();
    assert!(
        paddle
            .iter()
            .all(|&i| p.kind[i] == ParticleKind::MovingBoundary)
    );
    let ys: Vec<Real> = paddle.iter().map(|&i| p.position[i][1]).collect();
    let (lo, hi) = (
        ys.iter().copied().fold(Real::MAX, Real::min),
        ys.iter().copied().fold(Real::MIN, Real::max),
    );
    assert!(
        (lo - 0.01).abs() < 1e-9 && (hi - 0.11).abs() < 1e-9,
        "{lo} .. {hi}"
    );
    let xs: std::collections::BTreeSet<i64> = paddle
        .iter()
        .map(|&i| (p.position[i][0] / 1e-6).round() as i64)
        .collect();
    assert_eq!(xs.len(), 4, "paddle layers at x (um) {xs:?}");
    // 6 x 10 particles per layer across the width and up to the tank's top (0.12 m by
    // 0.2 m at 0.02 m).
    assert_eq!(paddle.len(), 4 * 6 * 10);
    let fluid = p.kind.iter().filter(|k| **k == ParticleKind::Fluid).count();
    assert_eq!(fluid, 50 * 6 * 5);
    let middle = case.gauges.iter().find(|g| g.name == "middle").unwrap();
    assert!((middle.y - 0.06).abs() < 1e-12 && (middle.z_max - 0.3).abs() < 1e-12);
}

/// The piston's wave is the same across the flume: the gauges a quarter of the width
/// from each side wall read the same surface (the case is symmetric about y = 0.06 m,
/// up to the order of the sums) to within a tenth of dp. And it is the wave of the same
/// flume's x-z section run in 2D through the same scenario code: it reaches the middle
/// gauge at the same time within 5 % (measured on 2026-12-18: 1.121 s against 1.161 s;
/// the paddle law and sqrt(g (d + H)) give 1.200 s), and its crest is no lower and at
/// most 40 % higher. Higher, because the side walls' boundary particles hold the fluid
/// off by a gap, so that the channel the paddle pushes into is narrower than the paddle:
/// measured 0.0380 m in 3D against 0.0304 m in 2D (H = 0.03 m) with the width 6 dp, and
/// 0.0330 m with the width 12 dp, an excess falling as 1 / width (about 0.7 dp of gap at
/// each wall). A paddle that left the side strips open, or a 3D kernel or gravity wrong,
/// would fail one of these.
#[test]
fn the_3d_piston_makes_a_wave_uniform_across_the_flume() {
    use sphwave::wavemakers::SolitaryLaw;
    let case = build3(FLUME).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let summary = common::run_quietly(&case, dir.path());
    assert!(summary.complete);
    assert_eq!(summary.excluded, 0);
    let (front, back, middle) = (
        summary.gauge("front").unwrap(),
        summary.gauge("back").unwrap(),
        summary.gauge("middle").unwrap(),
    );
    let dp = case.parameters.dp;
    let spread = front
        .iter()
        .zip(&back)
        .map(|(a, b)| (a.1 - b.1).abs())
        .fold(0.0, Real::max);
    assert!(spread < 0.1 * dp, "front and back differ by {spread} m");

    let (h, d): (Real, Real) = (0.03, 0.1);
    let (crest_time, crest) = crest_of(&middle);
    // The same flume's x-z section in 2D, through the same scenario code.
    let section = flume_2d();
    let case2 = Scenario::parse(&section, "flume2d.toml")
        .unwrap()
        .build("flume2d.toml", &section)
        .unwrap();
    let dir2 = tempfile::tempdir().unwrap();
    let summary2 = common::run_quietly(&case2, dir2.path());
    let (crest_time2, crest2) = crest_of(&summary2.gauge("middle").unwrap());
    let law = case.pistons[0].law;
    let expected = 0.5 * law.duration() + (0.45 - 0.5 * law.stroke()) / (9.81 * (d + h)).sqrt();
    eprintln!(
        "crest at 0.45 m: 3D {crest:.4} m at {crest_time:.3} s, 2D {crest2:.4} m at {crest_time2:.3} s (H = {h} m; paddle law and celerity: {expected:.3} s); front-back spread {spread:.2e} m"
    );
    assert!(
        (crest_time / crest_time2 - 1.0).abs() < 0.05,
        "3D crest at {crest_time} s, 2D at {crest_time2} s"
    );
    assert!(
        crest >= crest2 && crest < 1.4 * crest2,
        "3D crest {crest} m, 2D {crest2} m"
    );
}

/// `examples/box_3d.toml`, the 3D version of case B, builds at its own resolution: the
/// fluid is the flume's water less the box's submerged part (lattice points strictly
/// inside it), exactly; the box is a solid of boundary particles with its load probe;
/// `check` reports it in 3D.
#[test]
fn the_3d_box_example_builds() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/box_3d.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let scenario = Scenario::parse(&text, path).unwrap();
    assert_eq!(scenario.dimension(path, &text).unwrap(), 3);
    let case = scenario.build_in::<3>(path, &text).unwrap();
    let p = &case.particles;
    let fluid = p.kind.iter().filter(|k| **k == ParticleKind::Fluid).count();
    // 500 x 40 x 20 lattice points of water, less the box's 100 x 20 x 8 below z = 0.2.
    assert_eq!(fluid, 500 * 40 * 20 - 100 * 20 * 8);
    assert_eq!(case.crowded, 0);
    let box_id = sphwave::core::BodyId(sphwave_scenarios::scenarios::FIRST_BODY);
    let solid = (0..p.len()).filter(|&i| p.body[i] == box_id).count();
    assert_eq!(solid, 100 * 20 * 12);
    assert_eq!(case.probes.len(), 1);
    assert_eq!(case.probes[0].body, box_id);
    assert_eq!(case.probes[0].moment_about, Some([2.5, 0.2, 0.12]));
    let beside = case
        .gauges
        .iter()
        .find(|g| g.name == "x2.5_beside")
        .unwrap();
    assert_eq!((beside.x, beside.y), (2.5, 0.05));
    let report = sphwave_scenarios::check(&case).unwrap();
    assert_eq!(report.counts.total(), p.len());
    assert!(
        (report.h / (1.2 * 3.0_f64.sqrt() * 0.01) - 1.0).abs() < 1e-12,
        "h = {}",
        report.h
    );
}
