//! A solitary wave against a vertical circular cylinder standing on the bed (issue 16):
//! a 3D flume with a Rayleigh piston at x = 0, the pile at (x, y), gauges that read the
//! run-up on its front, beside it and behind it, and its load: the inline force F_x,
//! the side force F_y and the overturning moment about its foot.
//!
//! The case is written as a scenario file (`CylinderCase::scenario`) and built and run
//! by `sphwave-cli`, so that the file in the output folder is exactly what ran and
//! `sphwave run` can run it again.
//!
//! ```
//! use sphwave_examples::solitary_cylinder::CylinderCase;
//!
//! let case = CylinderCase { diameter: 0.12, ..CylinderCase::default() };
//! let text = case.scenario();
//! let built = sphwave_scenarios::Scenario::parse(&text, "cylinder.toml")
//!     .unwrap()
//!     .build_in::<3>("cylinder.toml", &text)
//!     .unwrap();
//! // The front gauge stands 1.5 dp before the pile's face, on its axis's y.
//! let front = built.gauges.iter().find(|g| g.name == "front").unwrap();
//! assert!((front.x - (case.x - 0.06 - 1.5 * case.dp)).abs() < 1e-12);
//! assert_eq!(front.y, case.axis_y());
//! ```

use sphwave::core::Real;

/// How far before the pile's face the run-up gauges stand, in dp: at the edge of the
/// gap that dynamic boundary particles keep between the fluid and a wall (about
/// 1.5 dp). Half a dp from the face, inside the gap, the fluid's share of the support
/// stays below 0.9 even under still water, and the gauge read a run-up of 0.27 H where
/// the particles 1.5 dp out stood 1.1 H up (the default case at 1.7 s, 2026-12-18).
pub const GAUGE_GAP: Real = 1.5;

/// A solitary wave against a vertical cylinder: the flume, the pile, the wave and the
/// model's few choices. The defaults run in under 15 minutes on 2 cores (d/dp = 10).
#[derive(Debug, Clone, PartialEq)]
pub struct CylinderCase {
    /// Still-water depth d (m).
    pub depth: Real,
    /// Wave height H / d (Rayleigh's solitary-wave law at the piston).
    pub ratio: Real,
    /// The cylinder's diameter (m).
    pub diameter: Real,
    /// Its axis's x (m; the paddle's face is at 0).
    pub x: Real,
    /// Its axis's y (m; default: the middle of the width).
    pub y: Option<Real>,
    /// The flume's width (m).
    pub width: Real,
    /// The far wall's x (m).
    pub length: Real,
    /// Particle spacing (m).
    pub dp: Real,
    /// c0 = coefsound sqrt(g d).
    pub coefsound: Real,
    /// End time (s).
    pub t_end: Real,
    /// ParaView frame interval (s; 0: none).
    pub frame_interval: Real,
}

impl Default for CylinderCase {
    /// d = 0.2 m, H/d = 0.3, a pile of diameter 0.16 m (0.8 d) at x = 1.2 m (6 d from
    /// the paddle) in a flume 0.4 m wide and 1.8 m long, dp = 0.02 m (d/dp = 10; the
    /// pile's radius 4 dp), coefsound 10, to 2.4 s (the peak force comes at about 1.7 s), frames every 0.1 s.
    fn default() -> Self {
        Self {
            depth: 0.2,
            ratio: 0.3,
            diameter: 0.16,
            x: 1.2,
            y: None,
            width: 0.4,
            length: 1.8,
            dp: 0.02,
            coefsound: 10.0,
            t_end: 2.4,
            frame_interval: 0.1,
        }
    }
}

impl CylinderCase {
    /// The axis's y.
    pub fn axis_y(&self) -> Real {
        self.y.unwrap_or(0.5 * self.width)
    }

    /// The case as a scenario file: the flume (4 wall layers, the 3D default for
    /// coefh 1.2), the piston, the pile from the bed to the tank's top, its load probe
    /// (C = F / (rho0 g V) with V the pile's submerged volume, the moment about the
    /// foot of its axis), and gauges upstream (x / 2), [`GAUGE_GAP`] dp before the pile's
    /// face (`front`: the run-up), beside it (`side`) and behind it (`back`).
    pub fn scenario(&self) -> String {
        let (d, dp, r) = (self.depth, self.dp, 0.5 * self.diameter);
        let (x, y) = (self.x, self.axis_y());
        let layers = 4.0;
        // Walls to 1.5 d (a run-up of 2.5 H at H/d = 0.3); the domain reaches 3 d, so
        // that the splash above them stays in it.
        let top = 1.5 * d;
        let behind = layers * dp;
        let volume = std::f64::consts::PI * r * r * d;
        format!(
            r#"# A solitary wave against a vertical cylinder on the bed, written by
# `solitary-cylinder` (sphwave_examples::solitary_cylinder::CylinderCase): run it again
# with `sphwave run` on this file.
name = "cylinder"

[domain]
min = [{dmin_x}, {dmin_y}, {dmin_z}]
max = [{dmax_x}, {dmax_y}, {dmax_z}]

[physics]
dp = {dp}
coefsound = {coefsound}
sound_depth = {d}

[[fluid]]
min = [0.0, 0.0, 0.0]
max = [{length}, {width}, {d}]
level = {d}

[tank]
min = [{tank_x}, 0.0, 0.0]   # the paddle's layers stand behind its face at x = 0
max = [{length}, {width}, {top}]
open = ["left", "top"]

[[body]]
name = "cylinder"
radius = {r}
base = [{x}, {y}, 0.0]
axis = "z"
length = {top}

[wave_maker]
law = "rayleigh"
height = {height}
depth = {d}
start = 0.0
x = 0.0
top = {top}

[[gauge]]
name = "upstream"
x = {upstream}
y = {y}

[[gauge]]
name = "front"             # the run-up: 1.5 dp before the pile's face (the DBC gap's edge), on its axis
x = {front}
y = {y}

[[gauge]]
name = "side"
x = {x}
y = {side}

[[gauge]]
name = "back"
x = {back}
y = {y}

[[load]]
name = "cylinder"
body = "cylinder"
area = {volume}            # C = F / (rho0 g V), V the pile's submerged volume (m^3)
moment_about = [{x}, {y}, 0.0]  # the foot of its axis: M_y is the overturning moment

[output]
t_end = {t_end}
sample_interval = 0.01
frame_interval = {frame_interval}
"#,
            dmin_x = -behind - 2.0 * dp - layers * dp,
            dmin_y = -(layers + 2.0) * dp,
            dmin_z = -(layers + 2.0) * dp,
            dmax_x = self.length + (layers + 2.0) * dp,
            dmax_y = self.width + (layers + 2.0) * dp,
            dmax_z = 3.0 * d,
            coefsound = self.coefsound,
            length = self.length,
            width = self.width,
            tank_x = -behind,
            height = self.ratio * d,
            upstream = 0.5 * x,
            front = x - r - GAUGE_GAP * dp,
            side = y + r + GAUGE_GAP * dp,
            back = x + r + GAUGE_GAP * dp,
            t_end = self.t_end,
            frame_interval = self.frame_interval,
        )
    }
}

/// What a run gives: the peak inline force and when, the largest run-up on the front.
#[derive(Debug, Clone, PartialEq)]
pub struct CylinderResult {
    /// The largest F_x (N) and its time (s).
    pub peak_force: (Real, Real),
    /// The largest run-up on the front above still water, R (m), and its time (s).
    pub run_up: (Real, Real),
    /// The largest crest at the upstream gauge above still water (m).
    pub upstream_crest: Real,
}

impl CylinderResult {
    /// The results from a run's series: the load `cylinder_Fx` and the gauges `front`
    /// and `upstream`, each level over its first reading (the still water there).
    pub fn from_series(
        fx: &[(Real, Real)],
        front: &[(Real, Real)],
        upstream: &[(Real, Real)],
    ) -> Option<Self> {
        let peak = |s: &[(Real, Real)], base: Real| {
            s.iter()
                .map(|&(t, v)| (v - base, t))
                .max_by(|a, b| a.0.total_cmp(&b.0))
        };
        let (f, tf) = peak(fx, 0.0)?;
        let (r, tr) = peak(front, front.first()?.1)?;
        let (u, _) = peak(upstream, upstream.first()?.1)?;
        Some(Self {
            peak_force: (f, tf),
            run_up: (r, tr),
            upstream_crest: u,
        })
    }
}
