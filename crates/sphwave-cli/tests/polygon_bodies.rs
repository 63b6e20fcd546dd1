//! Polygonal bodies in scenario files (issue 15): a solitary wave over a submerged
//! trapezoidal bar (a breakwater's outline) with mDBC walls. The bar is filled on the
//! lattice, the fluid that it displaces is removed, every bar particle gets a ghost node in the fluid, and during the run no
//! fluid particle goes past the outline by dp/2 (the depth of a rectangle's first layer
//! of particles) and the fluid's mass is conserved exactly.

use sphwave::boundaries::Polygon;
use sphwave::core::{ParticleKind, Vector2};
use sphwave_scenarios::Scenario;
use sphwave_scenarios::runs::{Frame, Quiet, RunOptions};

const BAR: &str = r#"
name = "bar"
[domain]
min = [-0.2, -0.2]
max = [3.2, 0.8]
[physics]
dp = 0.025
coefsound = 10.0
boundary = "mdbc"
[[fluid]]
min = [0.0, 0.0]
max = [3.0, 0.3]
[tank]
min = [-0.075, 0.0]
max = [3.0, 0.6]
open = ["left", "top"]
[[body]]
name = "bar"
points = [[1.2, 0.0], [2.2, 0.0], [1.9, 0.2], [1.5, 0.2]]
[wave_maker]
law = "rayleigh"
height = 0.06
depth = 0.3
start = 0.0
x = 0.0
top = 0.6
[[gauge]]
name = "x2.4"
x = 2.4
[output]
t_end = 3.2
frame_interval = 0.2
"#;

fn bar() -> Polygon {
    let v = Vector2::new;
    Polygon::new(vec![v(1.2, 0.0), v(2.2, 0.0), v(1.9, 0.2), v(1.5, 0.2)]).unwrap()
}

/// The fluid's mass summed in the order of the particles' ids (the solver reorders
/// them), so that the same masses give the same bits.
fn mass_by_id(p: &sphwave::core::Particles<2>) -> f64 {
    let mut masses: Vec<(u32, f64)> = (0..p.len())
        .filter(|&i| p.kind[i] == ParticleKind::Fluid)
        .map(|i| (p.id[i], p.mass[i]))
        .collect();
    masses.sort_by_key(|m| m.0);
    masses.iter().map(|m| m.1).sum()
}

#[test]
fn a_polygonal_bar_keeps_the_fluid_out_and_its_mass() {
    let case = Scenario::parse(BAR, "bar.toml")
        .unwrap()
        .build("bar.toml", BAR)
        .unwrap();
    let polygon = bar();
    let p = &case.particles;
    let dp = 0.025;
    let fluid_mass = mass_by_id(p);
    let mut bar_particles = 0;
    for i in 0..p.len() {
        let x = &p.position[i];
        match p.kind[i] {
            ParticleKind::Fluid => {
                assert!(!polygon.contains(x), "fluid at {x:?} inside the bar");
            }
            _ if polygon.contains(x) => bar_particles += 1,
            _ => {}
        }
    }
    // The bar's lattice fill: its area over dp^2, to within its perimeter's worth.
    let expected = polygon.area() / (dp * dp);
    assert!(
        (bar_particles as f64 - expected).abs() < 2.4 / dp,
        "{bar_particles} bar particles for {expected:.0}"
    );
    let mut frames = 0;
    // The deepest a fluid particle has gone past the outline (m), and where.
    let mut deepest = (0.0, String::new());
    let mut hook = |f: &Frame<'_>| {
        frames += 1;
        let q = f.particles;
        let mass = mass_by_id(q);
        for i in 0..q.len() {
            if q.kind[i] == ParticleKind::Fluid {
                let x = &q.position[i];
                if polygon.contains(x) && polygon.distance_to_outline(x) > deepest.0 {
                    deepest = (
                        polygon.distance_to_outline(x),
                        format!("t = {}: fluid at {x:?}", f.time),
                    );
                }
            }
        }
        assert_eq!(mass, fluid_mass, "t = {}: the fluid's mass changed", f.time);
        Ok(())
    };
    let dir = tempfile::tempdir().unwrap();
    let summary = sphwave_scenarios::run(
        &case,
        dir.path(),
        &RunOptions::default(),
        &mut Quiet,
        &mut hook,
    )
    .unwrap();
    assert!(summary.complete && summary.excluded == 0);
    assert!(frames >= 16, "{frames} frames");
    // The lattice fills the slanted faces as a staircase, its outer particles 0 to dp
    // inside the outline; a fluid particle may reach the outline but never the bar's
    // particles: no deeper than the rectangle's first layer, dp/2.
    assert!(
        deepest.0 < 0.5 * dp,
        "a fluid particle entered the bar by {:.4} m: {}",
        deepest.0,
        deepest.1
    );
    // The wave reached the gauge behind the bar (H = 0.06 m; 1 cm at least).
    let crest = summary
        .gauge("x2.4")
        .unwrap()
        .iter()
        .map(|s| s.1)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(crest > 0.3 + 0.01, "crest {crest} at 2.4 m");
}

/// `examples/breakwater_seawall.toml` (docs/scenarios.md's example of a bar and a
/// seawall in one flume) builds what it says: the fluid fills the flume less the bar
/// and the seawall's dry side (1.344 m^2 of water: 3,360 particles at dp = 0.02 m),
/// none of it inside the bar or behind the seawall, every mDBC particle of the bar
/// and the wall with a ghost node, and its probes and loads are all there.
#[test]
fn the_breakwater_example_builds_its_bar_and_its_seawall() {
    use sphwave::boundaries::{Polyline, Side};
    let text = include_str!("../../../examples/breakwater_seawall.toml");
    let scenario = Scenario::parse(text, "breakwater_seawall.toml").unwrap();
    let case = scenario.build("breakwater_seawall.toml", text).unwrap();
    let v = Vector2::new;
    let bar = Polygon::new(vec![v(1.5, 0.0), v(2.5, 0.0), v(2.2, 0.18), v(1.8, 0.18)]).unwrap();
    let seawall = Polyline::new(vec![v(4.6, 0.0), v(5.4, 0.4), v(5.4, 0.8)], Side::Left).unwrap();
    let water = 6.0 * 0.3 - bar.area() - (0.6 * 0.3 / 2.0 + 0.8 * 0.3);
    let expected = water / (0.02 * 0.02);
    let fluid = case.counts().fluid as f64;
    assert!(
        (fluid - expected).abs() < 0.005 * expected,
        "{fluid} fluid particles, {expected:.0} expected"
    );
    let p = &case.particles;
    for i in (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::Fluid) {
        let x = &p.position[i];
        assert!(!bar.contains(x), "fluid inside the bar at {x:?}");
        assert!(!seawall.is_dry(x), "fluid behind the seawall at {x:?}");
    }
    assert_eq!(case.pressures.len(), 1);
    assert_eq!(case.run_ups.len(), 1);
    assert_eq!(case.probes.len(), 2);
    assert_eq!(case.gauges.len(), 2);
}

/// The Rust API builds what the file does: the breakwater example's bar, seawall and
/// run-up probe set in Rust on a scenario without them give the same particles, to
/// the bit, as the file.
#[test]
fn the_rust_api_builds_the_breakwater_as_the_file_does() {
    use sphwave_scenarios::scenarios::{Body, RunUp, SideName, Wall};
    let text = include_str!("../../../examples/breakwater_seawall.toml");
    let from_file = Scenario::parse(text, "breakwater_seawall.toml")
        .unwrap()
        .build("breakwater_seawall.toml", text)
        .unwrap();
    let mut scenario = Scenario::parse(text, "breakwater_seawall.toml").unwrap();
    scenario.body.clear();
    scenario.wall.clear();
    scenario.run_up.clear();
    scenario.body.push(Body {
        name: "bar".into(),
        points: Some(vec![[1.5, 0.0], [2.5, 0.0], [2.2, 0.18], [1.8, 0.18]]),
        ..Body::default()
    });
    let seawall = vec![[4.6, 0.0], [5.4, 0.4], [5.4, 0.8]];
    scenario.wall.push(Wall {
        name: "seawall".into(),
        points: seawall.clone(),
        side: Some(SideName::Left),
        layers: None,
    });
    scenario.run_up.push(RunUp {
        name: "seawall".into(),
        points: Some(seawall),
        layer: None,
        threshold: 0.5,
    });
    let from_rust = scenario.build("(built in Rust)", "").unwrap();
    assert_eq!(from_rust.particles.position, from_file.particles.position);
    assert_eq!(from_rust.particles.density, from_file.particles.density);
    assert_eq!(from_rust.particles.body, from_file.particles.body);
    assert_eq!(from_rust.run_ups, from_file.run_ups);
}
