//! Cylinders in still water (issue 16). In 3D `examples/still_tank_3d.toml`, a tank with
//! a box standing through the free surface and a horizontal circular cylinder held
//! under water: the water stays still, the cylinder carries its buoyancy
//! rho0 g pi r^2 L, the box no vertical load, and the tank the water's weight plus the
//! cylinder's buoyancy. In 2D a circle held under water carries rho0 g pi r^2 per unit
//! width.

use sphwave::boundaries::{Axis, BoundaryShape};
use sphwave::core::{ParticleKind, Real};
use sphwave_scenarios::scenarios::FIRST_BODY;
use sphwave_scenarios::{Case, Scenario};

use crate::common;
use common::mean_from;

const FILE: &str = include_str!("../../../examples/still_tank_3d.toml");
/// The cylinder's radius and length (m), as in the file.
const RADIUS: Real = 0.06;
const LENGTH: Real = 0.06;

/// The example, run to `t_end`.
fn still_tank(t_end: Real) -> Case<3> {
    let text = FILE.replace("t_end = 0.5", &format!("t_end = {t_end}"));
    Scenario::parse(&text, "still_tank_3d.toml")
        .unwrap()
        .build_in::<3>("still_tank_3d.toml", &text)
        .unwrap()
}

#[test]
fn the_cylinder_is_filled_on_the_lattice_with_its_shape() {
    let case = still_tank(0.15);
    let cylinder = sphwave::core::BodyId(FIRST_BODY + 1);
    let count = (0..case.particles.len())
        .filter(|&i| case.particles.body[i] == cylinder)
        .count();
    // 112 lattice points inside a circle of 6 dp about a lattice line, 6 layers along y.
    assert_eq!(count, 112 * 6);
    let shape = case
        .shapes
        .iter()
        .find(|s| s.body == cylinder)
        .map(|s| &s.shape);
    let Some(BoundaryShape::Cylinder(c)) = shape else {
        panic!("the cylinder's shape is {shape:?}");
    };
    assert_eq!(c.axis(), Axis::Y);
    // No fluid particle stands inside the cylinder or the box.
    for i in 0..case.particles.len() {
        if case.particles.kind[i] == ParticleKind::Fluid {
            let x = case.particles.position[i];
            assert!(!c.contains(&x), "fluid at {x:?} inside the cylinder");
            assert!(
                !(x.x > 0.04 && x.x < 0.08 && x.y > 0.05 && x.y < 0.09),
                "fluid at {x:?} inside the box"
            );
        }
    }
}

/// The tank from t = 0 to 0.15 s at dp = 0.01 m (d/dp = 21; about 1.2e7 particle-steps,
/// 22,896 particles), means over t >= 0.05 s.
#[test]
fn still_water_holds_the_bodies_with_their_hydrostatic_loads() {
    let case = still_tank(0.15);
    let dir = tempfile::tempdir().unwrap();
    let summary = common::run_quietly(&case, dir.path());
    assert!(summary.complete);
    assert_eq!(summary.excluded, 0);
    let (g, rho0) = (case.parameters.gravity, case.parameters.rho0);
    let depth = 0.21;

    // Still: no fluid particle faster than 3 % of the long-wave speed sqrt(g d). The
    // fastest are at the tank's vertical edges, where two walls meet the free surface:
    // 2.4 % at 0.1 s, falling to 0.6 % by 0.5 s (measured on 2026-12-18; with mDBC 10 %).
    let bound = 0.03 * (g * depth).sqrt();
    assert!(
        summary.max_speed < bound,
        "max speed {} m/s, bound {bound} m/s",
        summary.max_speed
    );
    let load = |name: &str| mean_from(&summary.load(name).unwrap(), 0.05);

    // The cylinder's buoyancy: rho0 g pi r^2 L within 2 % (-0.45 % measured on
    // 2026-12-18, where the lattice holds -1.0 % of its volume), no horizontal load
    // nor moment about its centre beyond 1 % of it.
    let buoyancy = rho0 * g * std::f64::consts::PI as Real * RADIUS * RADIUS * LENGTH;
    let fz = load("cylinder_Fz");
    eprintln!(
        "cylinder: F_z {fz:.4} N, buoyancy {buoyancy:.4} N ({:+.2} %)",
        100.0 * (fz / buoyancy - 1.0)
    );
    assert!(
        (fz / buoyancy - 1.0).abs() < 0.02,
        "F_z {fz} N, buoyancy {buoyancy} N"
    );
    for name in ["cylinder_Fx", "cylinder_Fy"] {
        assert!(load(name).abs() < 0.01 * buoyancy, "{name} {}", load(name));
    }
    for name in ["cylinder_Mx", "cylinder_My", "cylinder_Mz"] {
        let m = load(name);
        assert!(m.abs() < 0.01 * buoyancy * RADIUS, "{name} {m} N m");
    }

    // The box through the surface: its faces are vertical and its top dry, so no
    // vertical load beyond 2 % of the water it displaces.
    let box_fz = load("box_Fz");
    let displaced = rho0 * g * 0.04 * 0.04 * depth;
    assert!(
        box_fz.abs() < 0.02 * displaced,
        "box F_z {box_fz} N, displaced water's weight {displaced} N"
    );

    // The tank carries the water's weight and the cylinder's buoyancy (passed on
    // through the water), within 2 %; and nothing sideways.
    let weight: Real = (0..case.particles.len())
        .filter(|&i| case.particles.kind[i] == ParticleKind::Fluid)
        .map(|i| case.particles.mass[i] * g)
        .sum();
    let tank = load("tank_Fz");
    eprintln!(
        "tank: F_z {tank:.3} N, weight {weight:.3} N + buoyancy {buoyancy:.3} N; box F_z {box_fz:.4} N"
    );
    assert!(
        (-tank / (weight + buoyancy) - 1.0).abs() < 0.02,
        "tank F_z {tank} N, weight {weight} N, buoyancy {buoyancy} N"
    );
    for name in ["tank_Fx", "tank_Fy"] {
        assert!(load(name).abs() < 0.01 * weight, "{name} {}", load(name));
    }
}

/// A circle of radius 6 dp (0.06 m) about a lattice node, its top 0.12 m under still water 0.3 m
/// deep, dp = 0.01 m, to t = 0.3 s.
const CIRCLE: &str = r#"
name = "circle"
[domain]
min = [-0.06, -0.06]
max = [0.66, 0.4]
[physics]
dp = 0.01
coefsound = 10.0
[[fluid]]
min = [0.0, 0.0]
max = [0.6, 0.3]
[tank]
min = [0.0, 0.0]
max = [0.6, 0.34]
[[body]]
name = "circle"
base = [0.3, 0.12]
radius = 0.06
[[load]]
name = "circle"
body = "circle"
area = 0.011309733552923255
[output]
t_end = 0.3
sample_interval = 0.005
"#;

#[test]
fn a_circle_under_still_water_carries_its_buoyancy() {
    let case = Scenario::parse(CIRCLE, "circle.toml")
        .unwrap()
        .build("circle.toml", CIRCLE)
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let summary = common::run_quietly(&case, dir.path());
    // rho0 g pi r^2 per unit width within 2 % (-0.38 % measured on 2026-12-18, where the
    // lattice holds -1.0 % of its area),
    // and no horizontal load.
    let buoyancy = case.parameters.rho0
        * case.parameters.gravity
        * std::f64::consts::PI as Real
        * RADIUS
        * RADIUS;
    let fz = mean_from(&summary.load("circle_Fz").unwrap(), 0.05);
    let fx = mean_from(&summary.load("circle_Fx").unwrap(), 0.05);
    eprintln!(
        "circle: F_z {fz:.3} N/m, buoyancy {buoyancy:.3} N/m ({:+.2} %), F_x {fx:.2e} N/m",
        100.0 * (fz / buoyancy - 1.0)
    );
    assert!(
        (fz / buoyancy - 1.0).abs() < 0.02,
        "F_z {fz}, buoyancy {buoyancy}"
    );
    assert!(fx.abs() < 0.01 * buoyancy, "F_x {fx}");
}
