//! Still water on a polyline wall (issue 15): the floor of a tank, then a seawall (a
//! 1:2 slope with a vertical crest wall) at its right end, one polyline. The water
//! stays, none of it behind the wall; the load on the wall is the hydrostatic one (the
//! thrust on the slope, the water's weight), and the pressure on its face the
//! hydrostatic pressure.

use sphwave::boundaries::{Polyline, Side};
use sphwave::core::{ParticleKind, Vector2};
use sphwave_scenarios::Scenario;
use sphwave_scenarios::runs::{Frame, Quiet, RunOptions};

const DEPTH: f64 = 0.3;

fn tank(boundary: &str) -> String {
    format!(
        r#"
name = "seawall"
[domain]
min = [-0.2, -0.2]
max = [2.2, 0.8]
[physics]
dp = 0.02
coefsound = 10.0
boundary = "{boundary}"
[[fluid]]
min = [0.0, 0.0]
max = [2.0, {DEPTH}]
[tank]
min = [0.0, 0.0]
max = [2.0, 0.6]
open = ["bottom", "top"] # the wall is the floor
[[wall]]
name = "seawall"         # the water on its left, inferred; from under the left wall
points = [[-0.06, 0.0], [1.2, 0.0], [1.8, 0.3], [1.8, 0.6]]
[[pressure]]
name = "face"            # on the slope's face, half way up the water
at = [1.5, 0.15]
[[load]]
name = "seawall"
body = "seawall"
area = 1.0
[output]
t_end = 1.0
frame_interval = 0.25
"#
    )
}

fn mean_after(series: Vec<(f64, f64)>, t0: f64) -> f64 {
    let v: Vec<f64> = series
        .into_iter()
        .filter(|(t, _)| *t >= t0)
        .map(|s| s.1)
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn still_water_against_a_seawall() {
    let wall = Polyline::new(
        vec![
            Vector2::new(-0.06, 0.0),
            Vector2::new(1.2, 0.0),
            Vector2::new(1.8, 0.3),
            Vector2::new(1.8, 0.6),
        ],
        Side::Left,
    )
    .unwrap();
    let (rho_g, dp) = (1000.0 * 9.81, 0.02);
    for boundary in ["dbc", "mdbc"] {
        let text = tank(boundary);
        let case = Scenario::parse(&text, "seawall.toml")
            .unwrap()
            .build("seawall.toml", &text)
            .unwrap();
        let fluid = case.counts().fluid;
        let mut behind = 0;
        let mut hook = |f: &Frame<'_>| {
            let p = f.particles;
            behind += (0..p.len())
                .filter(|&i| p.kind[i] == ParticleKind::Fluid && wall.is_dry(&p.position[i]))
                .count();
            Ok(())
        };
        let dir = tempfile::tempdir().unwrap();
        let s = sphwave_scenarios::run(
            &case,
            dir.path(),
            &RunOptions::default(),
            &mut Quiet,
            &mut hook,
        )
        .unwrap();
        assert!(
            s.complete && s.excluded == 0,
            "{boundary}: {} excluded",
            s.excluded
        );
        assert_eq!(behind, 0, "{boundary}: fluid behind the seawall");
        // The water held in front of the wall: 2 m x 0.3 m less the triangle under
        // the slope, on the lattice.
        let area = 2.0 * DEPTH - 0.5 * 0.6 * DEPTH - 0.2 * DEPTH;
        assert!(
            ((fluid as f64) * dp * dp / area - 1.0).abs() < 0.05,
            "{boundary}: {fluid} particles for {area} m^2"
        );
        // The load of still water, per metre: horizontally the thrust on the slope,
        // rho g d^2 / 2 (towards +x), vertically the water's weight, within 5 %.
        let (fx, fz) = (
            mean_after(s.load("seawall_Fx").unwrap(), 0.5),
            mean_after(s.load("seawall_Fz").unwrap(), 0.5),
        );
        let weight = -9.81
            * case
                .particles
                .mass
                .iter()
                .zip(&case.particles.kind)
                .filter(|(_, k)| **k == ParticleKind::Fluid)
                .map(|(m, _)| m)
                .sum::<f64>();
        let (fx0, fz0) = (0.5 * rho_g * DEPTH * DEPTH, weight);
        eprintln!("{boundary}: Fx {fx:.1} N/m ({fx0:.1}), Fz {fz:.1} N/m ({fz0:.1})");
        assert!(
            (fx / fx0 - 1.0).abs() < 0.05,
            "{boundary}: Fx {fx:.1}, thrust {fx0:.1}"
        );
        assert!(
            (fz / fz0 - 1.0).abs() < 0.05,
            "{boundary}: Fz {fz:.1}, weight {fz0:.1}"
        );
        let p = mean_after(s.pressure("face").unwrap(), 0.5);
        let p0 = rho_g * (DEPTH - 0.15);
        eprintln!("{boundary}: face {p:.1} Pa ({p0:.1})");
        assert!(
            (p / p0 - 1.0).abs() < 0.025,
            "{boundary}: {p:.1} Pa on the face, {p0:.1}"
        );
    }
}

/// A fluid block that runs into the tank's left wall: the fluid on the wall's lattice
/// points is removed and counted (`sphwave check` prints the count).
#[test]
fn fluid_crowding_a_wall_is_removed_and_counted() {
    let text = include_str!("small_tank.toml");
    let into_wall = text.replace(
        "[[fluid]]\nmin = [0.0, 0.0]",
        "[[fluid]]\nmin = [-0.1, 0.0]",
    );
    assert_ne!(into_wall, text);
    let build = |t: &str| {
        Scenario::parse(t, "tank.toml")
            .unwrap()
            .build("tank.toml", t)
            .unwrap()
    };
    let (plain, crowded) = (build(text), build(&into_wall));
    assert_eq!(plain.crowded, 0);
    // Two columns of 0.05 m into the wall, ten rows of water: 20 particles.
    assert_eq!(crowded.crowded, 20);
    assert_eq!(crowded.counts(), plain.counts());
}
