//! A solitary wave running up a plane beach (issue 15), a coastal engineer's first case:
//! a Rayleigh piston makes a solitary wave of height H in water of depth d; the wave
//! crosses a flat bed to the toe of a beach of slope 1 : cot(beta) and runs up it. The
//! run-up probe along the beach gives the shoreline's elevation over time; its maximum
//! R is compared with the run-up law of Synolakis (1987) for non-breaking waves.
//!
//! The case is written as a scenario file ([`BeachCase::scenario_text`],
//! `examples/solitary_beach.toml` for the defaults) and built by the scenario reader,
//! so the example and a user's own file run the same code.

use crate::plots::{Curve, ParticlePicture, line_chart, particle_picture};
use sphwave::core::{ParticleKind, Real};
use sphwave::wavemakers::{Rayleigh, SolitaryLaw};
use sphwave_scenarios::cases::BoundaryChoice;
use sphwave_scenarios::runs::Frame;
use sphwave_scenarios::{Case, Error, RunSummary, Scenario};
use std::path::Path;

/// The run-up law of Synolakis (1987, J. Fluid Mech. 185, 523-545, from the
/// linear theory of the canonical problem: a plane beach joined to a flat bed):
/// R / d = 2.831 sqrt(cot beta) (H / d)^(5/4), for waves that do not break.
pub fn synolakis_run_up(ratio: Real, cot_slope: Real) -> Real {
    2.831 * cot_slope.sqrt() * ratio.powf(1.25)
}

/// The largest H / d that does not break on the run-down, by Synolakis's (1987)
/// criterion: H / d < 0.8183 (cot beta)^(-10/9).
pub fn breaking_limit(cot_slope: Real) -> Real {
    0.8183 * cot_slope.powf(-10.0 / 9.0)
}

/// The beach case's set-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeachCase {
    /// Wave height over depth, H / d.
    pub ratio: Real,
    /// Still depth d (m).
    pub depth: Real,
    /// The beach's slope as cot(beta): 3 for a 1:3 beach.
    pub cot_slope: Real,
    /// Particle layers in the depth, d / dp.
    pub layers_in_depth: usize,
    /// The distance from the paddle's face to the beach's toe (m; `None`: the wave's
    /// front-to-crest length 3.8 / k plus the stroke plus 5 d, rounded up to 0.5 m, so
    /// that the whole wave has formed before it reaches the beach).
    pub toe: Option<Real>,
    /// Simulated time (s; `None`: until 1.5 s after the crest would reach the still
    /// shoreline, [`BeachCase::arrival_time`]).
    pub t_end: Option<Real>,
    /// DualSPHysics's coefsound: c0 = coefsound sqrt(g d).
    pub coefsound: Real,
    /// The boundary model (default mDBC, from the study in docs/validation.md).
    pub boundary: BoundaryChoice,
    /// The interval between ParaView frames (s).
    pub frame_interval: Real,
}

impl Default for BeachCase {
    fn default() -> Self {
        Self {
            ratio: 0.15,
            depth: 0.2,
            cot_slope: 3.0,
            layers_in_depth: 20,
            toe: None,
            t_end: None,
            coefsound: 10.0,
            // mDBC: at d/dp = 20 its run-up is 20 % below Synolakis's law, DBC's 52 %
            // (docs/validation.md, "Run-up on a plane beach").
            boundary: BoundaryChoice::Mdbc,
            frame_interval: 0.1,
        }
    }
}

/// A number for a scenario file: rounded to 1e-9, shortest form (0.42, not
/// 0.42000000000000004).
fn num(x: Real) -> String {
    let r = (x * 1e9).round() / 1e9;
    let s = format!("{r}");
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

/// Rounds `x` up to a multiple of `step`.
fn round_up(x: Real, step: Real) -> Real {
    (x / step).ceil() * step
}

impl BeachCase {
    /// The particle spacing dp (m).
    pub fn dp(&self) -> Real {
        self.depth / self.layers_in_depth.max(1) as Real
    }

    /// The wave height H (m).
    pub fn height(&self) -> Real {
        self.ratio * self.depth
    }

    /// The paddle's law.
    ///
    /// # Errors
    /// The law refuses the height or depth.
    pub fn law(&self) -> sphwave::core::Result<Rayleigh> {
        Rayleigh::new(self.height(), self.depth, 9.81)
    }

    /// The toe's distance from the paddle (m).
    pub fn toe_x(&self) -> sphwave_outputs::Result<Real> {
        let law = self.law()?;
        Ok(self.toe.unwrap_or_else(|| {
            round_up(
                3.8 / law.wavenumber() + law.stroke() + 5.0 * self.depth,
                0.5,
            )
        }))
    }

    /// Where the still water meets the beach: x = toe + d cot(beta).
    pub fn shoreline_x(&self) -> sphwave_outputs::Result<Real> {
        Ok(self.toe_x()? + self.depth * self.cot_slope)
    }

    /// The beach's top: above the still level by three times Synolakis's run-up, and
    /// by at least half the depth.
    pub fn top(&self) -> Real {
        let r = synolakis_run_up(self.ratio, self.cot_slope) * self.depth;
        self.depth + round_up((3.0 * r).max(0.5 * self.depth), self.dp())
    }

    /// When the crest would reach the still shoreline (s): at the toe by the paddle
    /// law's crest time (`sphwave::wavemakers::theory::crest_time`), then across the
    /// beach at the linear long-wave speed sqrt(g h) of the local depth, which takes
    /// 2 d cot(beta) / sqrt(g d).
    pub fn arrival_time(&self) -> sphwave_outputs::Result<Real> {
        let law = self.law()?;
        let at_toe = sphwave::wavemakers::theory::crest_time(&law, 0.0, 0.0, self.toe_x()?);
        Ok(at_toe + 2.0 * self.depth * self.cot_slope / (9.81 * self.depth).sqrt())
    }

    /// The simulated time (s).
    pub fn end_time(&self) -> sphwave_outputs::Result<Real> {
        Ok(match self.t_end {
            Some(t) => t,
            None => round_up(self.arrival_time()? + 1.5, 0.5),
        })
    }

    /// The case's name, `beach_Hd<ratio>_cot<slope>`.
    pub fn name(&self) -> String {
        format!("beach_Hd{:.3}_cot{}", self.ratio, self.cot_slope)
    }

    /// The case as a scenario file (the format of docs/scenarios.md).
    ///
    /// # Errors
    /// The paddle law refuses the height or depth.
    pub fn scenario_text(&self) -> sphwave_outputs::Result<String> {
        let (d, dp) = (self.depth, self.dp());
        let layers = 3;
        let th = layers as Real * dp;
        let toe = self.toe_x()?;
        let top = self.top();
        let end = toe + top * self.cot_slope;
        let boundary = match self.boundary {
            BoundaryChoice::Dbc => "dbc",
            BoundaryChoice::Mdbc => "mdbc",
        };
        let offshore = num(0.5 * toe);
        let (dx0, dz0) = (num(-2.0 * th - 2.0 * dp), num(-th - 2.0 * dp));
        let (dx1, dz1) = (num(end + th + 2.0 * dp), num(top + d));
        let (toe, top, end, d, dp) = (num(toe), num(top), num(end), num(d), num(dp));
        Ok(format!(
            r#"# A solitary wave of H/d = {ratio} from a Rayleigh piston at x = 0 in water
# {d} m deep runs up a 1:{cot} beach whose toe is at x = {toe} m (the `solitary-beach`
# example, `BeachCase`): dp = {dp} m (d/dp = {n}). The run-up probe along the beach
# gives the shoreline's elevation; Synolakis (1987) predicts a largest run-up
# R/d = 2.831 sqrt(cot beta) (H/d)^(5/4) = {syn:.4} for a wave that does not break.
#
#   sphwave check examples/solitary_beach.toml
#   sphwave run examples/solitary_beach.toml --out out/beach-toml

name = "{name}"

[domain]
min = [{dx0}, {dz0}]
max = [{dx1}, {dz1}]

[physics]
dp = {dp}
coefh = 1.2
coefsound = {coefsound}
sound_depth = {d}
boundary = "{boundary}"

[[fluid]]
min = [0.0, 0.0]
max = [{shore}, {d}]
level = {d}

[tank]
min = [{tx0}, 0.0]
max = [{end}, {top}]
layers = {layers}
open = ["left", "top"]   # the paddle closes the left end

[bed]                    # flat to the toe, then the beach to the tank's top
points = [[{tx0}, 0.0], [{toe}, 0.0], [{end}, {top}]]
layers = {layers}

[wave_maker]
law = "rayleigh"
height = {h}
depth = {d}
start = 0.0
x = 0.0
layers = {layers}
top = {top}

[[gauge]]
name = "offshore"        # the incident wave, half way to the toe
x = {offshore}

[[gauge]]
name = "toe"
x = {toe}

[[pressure]]
name = "toe_bed"         # on the bed's face at the toe
at = [{toe}, 0.0]

[[run_up]]
name = "beach"           # along the bed (its points), in a layer 2 dp thick on it

[output]
t_end = {t_end}
sample_interval = 0.01
frame_interval = {frames}
"#,
            ratio = self.ratio,
            cot = self.cot_slope,
            n = self.layers_in_depth,
            syn = synolakis_run_up(self.ratio, self.cot_slope),
            name = self.name(),
            coefsound = num(self.coefsound),
            shore = num(self.shoreline_x()?),
            tx0 = num(-th),
            h = num(self.height()),
            t_end = num(self.end_time()?),
            frames = num(self.frame_interval),
        ))
    }

    /// The runnable case, built from [`BeachCase::scenario_text`].
    ///
    /// # Errors
    /// The scenario's checks, naming the field at fault.
    pub fn case(&self) -> Result<Case, Error> {
        let text = self.scenario_text()?;
        let path = format!("{}.toml", self.name());
        Scenario::parse(&text, &path)?.build(&path, &text)
    }
}

/// One frame's particles, kept for the pictures.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The simulated time (s).
    pub time: Real,
    /// The fluid particles' (x, z).
    pub fluid: Vec<(Real, Real)>,
    /// Their speeds (m/s).
    pub speed: Vec<Real>,
    /// The boundary particles' (x, z).
    pub boundary: Vec<(Real, Real)>,
}

impl Snapshot {
    /// The snapshot of a run's frame.
    pub fn of(frame: &Frame<'_>) -> Self {
        let p = frame.particles;
        let mut s = Self {
            time: frame.time,
            fluid: Vec::new(),
            speed: Vec::new(),
            boundary: Vec::new(),
        };
        for i in 0..p.len() {
            let x = (p.position[i][0], p.position[i][1]);
            if p.kind[i] == ParticleKind::Fluid {
                s.fluid.push(x);
                s.speed.push(frame.speed[i]);
            } else {
                s.boundary.push(x);
            }
        }
        s
    }
}

/// What a beach run measured.
#[derive(Debug, Clone, PartialEq)]
pub struct BeachResult {
    /// The case.
    pub case: BeachCase,
    /// The run's summary (series, counts, speed).
    pub summary: RunSummary,
    /// The shoreline's elevation above the still level, R(t) = z_run-up(t) - d (m).
    pub run_up: Vec<(Real, Real)>,
    /// The largest run-up and when (s, m).
    pub max_run_up: Option<(Real, Real)>,
    /// Synolakis's (1987) run-up law's R (m).
    pub synolakis: Real,
    /// The crest at the offshore gauge, above the still level (m).
    pub offshore_crest: Option<Real>,
    /// The largest pressure on the bed at the toe (Pa).
    pub toe_pressure: Option<Real>,
}

fn max_of(series: &[(Real, Real)]) -> Option<(Real, Real)> {
    series
        .iter()
        .copied()
        .reduce(|a, b| if b.1 > a.1 { b } else { a })
}

impl BeachResult {
    /// The results of `summary`, a run of `case`.
    pub fn new(case: BeachCase, summary: RunSummary) -> Self {
        let d = case.depth;
        let run_up: Vec<(Real, Real)> = summary
            .run_up("beach")
            .unwrap_or_default()
            .into_iter()
            .map(|(t, z)| (t, z - d))
            .collect();
        let offshore_crest = summary
            .gauge("offshore")
            .and_then(|s| max_of(&s))
            .map(|(_, z)| z - d);
        let toe_pressure = summary
            .pressure("toe_bed")
            .and_then(|s| max_of(&s))
            .map(|(_, p)| p);
        Self {
            max_run_up: max_of(&run_up),
            synolakis: synolakis_run_up(case.ratio, case.cot_slope) * d,
            run_up,
            offshore_crest,
            toe_pressure,
            case,
            summary,
        }
    }

    /// The largest run-up against Synolakis's law: R_SPH / R_Synolakis - 1.
    pub fn against_synolakis(&self) -> Option<Real> {
        self.max_run_up.map(|(_, r)| r / self.synolakis - 1.0)
    }

    /// The columns of `summary.csv`.
    pub const COLUMNS: &'static str = "name,H_over_d,depth_m,cot_slope,dp_m,d_over_dp,particles,steps,wall_time_s,particle_steps_per_s,max_run_up_m,max_run_up_time_s,R_over_d,synolakis_R_over_d,R_vs_synolakis_pct,breaking_limit_H_over_d,offshore_crest_m,toe_bed_pressure_max_Pa,boundary";

    /// The row of `summary.csv` (empty fields where a series had no reading).
    pub fn summary_row(&self) -> String {
        let c = &self.case;
        let opt = |v: Option<Real>| v.map_or_else(String::new, |v| format!("{v:.6}"));
        format!(
            "{},{},{},{},{},{},{},{},{:.1},{:.4e},{},{},{},{:.6},{},{:.6},{},{},{}",
            c.name(),
            c.ratio,
            c.depth,
            c.cot_slope,
            c.dp(),
            c.layers_in_depth,
            self.summary.counts.total(),
            self.summary.steps,
            self.summary.wall_time,
            self.summary.speed,
            opt(self.max_run_up.map(|m| m.1)),
            opt(self.max_run_up.map(|m| m.0)),
            opt(self.max_run_up.map(|m| m.1 / c.depth)),
            self.synolakis / c.depth,
            opt(self.against_synolakis().map(|e| 100.0 * e)),
            breaking_limit(c.cot_slope),
            opt(self.offshore_crest),
            opt(self.toe_pressure),
            c.boundary,
        )
    }

    /// Writes `summary.csv`, the run-up and gauge figures and, from `snapshots`, the
    /// pictures of the geometry (the first frame) and of the largest run-up (the frame
    /// nearest it) into `out`.
    ///
    /// # Errors
    /// An I/O or plotting error naming the file.
    pub fn write(&self, out: &Path, snapshots: &[Snapshot]) -> sphwave_outputs::Result<()> {
        let csv = format!("{}\n{}\n", Self::COLUMNS, self.summary_row());
        sphwave::files::write_atomic(out.join("summary.csv"), csv.as_bytes())?;
        let c = &self.case;
        let law: Vec<(Real, Real)> = match (self.run_up.first(), self.run_up.last()) {
            (Some(a), Some(b)) => vec![(a.0, self.synolakis), (b.0, self.synolakis)],
            _ => Vec::new(),
        };
        line_chart(
            &out.join(format!("{}_run_up.png", c.name())),
            &format!(
                "Run-up on a 1:{} beach, H/d = {}, d/dp = {}",
                c.cot_slope, c.ratio, c.layers_in_depth
            ),
            "t (s)",
            "shoreline above still level (m)",
            &[
                Curve {
                    label: "SPH: run-up probe along the beach",
                    points: &self.run_up,
                    markers: false,
                },
                Curve {
                    label: "Synolakis (1987): largest run-up",
                    points: &law,
                    markers: false,
                },
            ],
        )?;
        let eta = |name: &str| -> Vec<(Real, Real)> {
            self.summary
                .gauge(name)
                .unwrap_or_default()
                .into_iter()
                .map(|(t, z)| (t, z - c.depth))
                .collect()
        };
        let (offshore, toe) = (eta("offshore"), eta("toe"));
        line_chart(
            &out.join(format!("{}_gauges.png", c.name())),
            "Free-surface elevation",
            "t (s)",
            "eta (m)",
            &[
                Curve {
                    label: "offshore gauge (half way to the toe)",
                    points: &offshore,
                    markers: false,
                },
                Curve {
                    label: "gauge at the toe",
                    points: &toe,
                    markers: false,
                },
            ],
        )?;
        let Ok(toe_x) = c.toe_x() else {
            return Ok(());
        };
        let end = toe_x + c.top() * c.cot_slope;
        if let Some(first) = snapshots.first() {
            let picture = ParticlePicture {
                title: &format!("{}: the geometry at t = {:.2} s", c.name(), first.time),
                fluid: &first.fluid,
                values: &first.speed,
                boundary: &first.boundary,
                range: (0.0, 1.0),
                window: (-0.1, end + 0.1, -0.1, c.top() + 0.05),
                label: "speed (m/s)",
            };
            particle_picture(&out.join(format!("{}_geometry.png", c.name())), &picture)?;
        }
        let nearest = self.max_run_up.and_then(|(t, _)| {
            snapshots
                .iter()
                .min_by(|a, b| (a.time - t).abs().total_cmp(&(b.time - t).abs()))
        });
        if let Some(s) = nearest {
            let shore = toe_x + c.depth * c.cot_slope;
            let reach = 2.0 * self.synolakis.max(0.5 * c.depth) * c.cot_slope;
            let picture = ParticlePicture {
                title: &format!("{}: the run-up at t = {:.2} s", c.name(), s.time),
                fluid: &s.fluid,
                values: &s.speed,
                boundary: &s.boundary,
                range: (0.0, 1.2 * (9.81 * c.depth).sqrt()),
                window: (
                    shore - 2.0 * reach,
                    shore + reach,
                    c.depth - 0.6 * reach / c.cot_slope - 0.05,
                    c.depth + 0.6 * reach / c.cot_slope + 0.02,
                ),
                label: "speed (m/s)",
            };
            particle_picture(&out.join(format!("{}_run_up_max.png", c.name())), &picture)?;
        }
        Ok(())
    }
}
