//! Issue 17's example: the paper's box of case B made to float (at the fixed box's
//! draft, [`BoxCase::floating_density`]), free to heave, surge and pitch or held to
//! heave only, struck by the H/d = 0.3 solitary wave in the main job's flume. Its motion
//! is written by the runner (`box_Hd0.300_box_motion.csv`); this module reduces it to a
//! summary row and draws heave, surge and pitch.

use crate::plots::{Curve, line_chart};
use crate::solitary_box::BoxCase;
use sphwave::core::Real;
use sphwave::integrators::Constraints;
use sphwave_outputs::Result;
use sphwave_scenarios::RunSummary;
use std::path::Path;

/// How the floating box may move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoxMotion {
    /// Surge, heave and pitch.
    Free,
    /// Heave only.
    Heave,
}

impl BoxMotion {
    /// Its name in file names and tables: `"free"`, `"heave"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Free => "free",
            Self::Heave => "heave",
        }
    }

    /// The constraints that hold the box to this motion.
    pub fn constraints(self) -> Constraints {
        match self {
            Self::Free => Constraints::free(),
            Self::Heave => Constraints::heave_only(),
        }
    }

    /// The main job's case with the box floating this way.
    pub fn case(self, base: &BoxCase) -> BoxCase {
        BoxCase {
            floating: Some(self.constraints()),
            ..*base
        }
    }
}

/// The extremes of one floating run: displacements of the box's centre from its start
/// and its pitch.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionResult {
    /// How the box could move.
    pub motion: BoxMotion,
    /// The particle spacing (m).
    pub dp: Real,
    /// The highest and lowest heave, z - z0 (m).
    pub heave: (Real, Real),
    /// The largest downstream and upstream surge, x - x0 (m).
    pub surge: (Real, Real),
    /// The largest pitch either way (degrees, about +y, from z towards x: positive
    /// while the box's upstream end is lifted and its downstream end lowered).
    pub pitch: (Real, Real),
    /// The surge at the end of the run (m).
    pub final_surge: Real,
    /// The run's summary.
    pub summary: RunSummary,
}

fn extremes(series: &[(Real, Real)], from: Real, scale: Real) -> (Real, Real) {
    let values = series.iter().map(|s| (s.1 - from) * scale);
    let high = values.clone().fold(Real::NEG_INFINITY, Real::max);
    (high, values.fold(Real::INFINITY, Real::min))
}

impl MotionResult {
    /// Reduces a floating run's summary.
    pub fn new(motion: BoxMotion, dp: Real, summary: RunSummary) -> Self {
        let column = |c: &str| summary.motion("box", c, 2).unwrap_or_default();
        let (x, z, pitch) = (column("x"), column("z"), column("pitch"));
        let first = |s: &[(Real, Real)]| s.first().map_or(0.0, |p| p.1);
        Self {
            motion,
            dp,
            heave: extremes(&z, first(&z), 1.0),
            surge: extremes(&x, first(&x), 1.0),
            pitch: extremes(&pitch, 0.0, 180.0 / std::f64::consts::PI),
            final_surge: x.last().map_or(0.0, |p| p.1) - first(&x),
            summary,
        }
    }
}

/// Writes `summary.csv`: one row per run.
///
/// # Errors
/// An I/O error naming the file.
pub fn write_motion_summary(path: &Path, results: &[MotionResult]) -> Result<()> {
    let mut text = String::from(
        "motion,dp,heave_up,heave_down,surge_downstream,surge_upstream,pitch_max_deg,pitch_min_deg,final_surge,steps,wall_time\n",
    );
    for r in results {
        text += &format!(
            "{},{},{:.6},{:.6},{:.6},{:.6},{:.4},{:.4},{:.6},{},{:.1}\n",
            r.motion.name(),
            r.dp,
            r.heave.0,
            r.heave.1,
            r.surge.0,
            r.surge.1,
            r.pitch.0,
            r.pitch.1,
            r.final_surge,
            r.summary.steps,
            r.summary.wall_time
        );
    }
    std::fs::write(path, text).map_err(|e| sphwave_outputs::Error::io(path, e))
}

/// Draws `floating_heave.png` (every run), `floating_surge.png` and
/// `floating_pitch.png` (the runs that may surge or pitch) in `out`.
///
/// # Errors
/// A plotting or I/O error naming the file.
pub fn write_motion_figures(out: &Path, results: &[MotionResult]) -> Result<()> {
    let series = |r: &MotionResult, c: &str, scale: Real| {
        let s = r.summary.motion("box", c, 2).unwrap_or_default();
        let from = if c == "pitch" {
            0.0
        } else {
            s.first().map_or(0.0, |p| p.1)
        };
        s.iter()
            .map(|p| (p.0, (p.1 - from) * scale))
            .collect::<Vec<_>>()
    };
    let degrees = 180.0 / std::f64::consts::PI;
    for (column, file, label, scale, all) in [
        ("z", "floating_heave.png", "heave z - z0 (m)", 1.0, true),
        ("x", "floating_surge.png", "surge x - x0 (m)", 1.0, false),
        ("pitch", "floating_pitch.png", "pitch (deg)", degrees, false),
    ] {
        let chosen: Vec<&MotionResult> = results
            .iter()
            .filter(|r| all || r.motion == BoxMotion::Free)
            .collect();
        if chosen.is_empty() {
            continue;
        }
        let points: Vec<Vec<(Real, Real)>> =
            chosen.iter().map(|r| series(r, column, scale)).collect();
        let labels: Vec<String> = chosen
            .iter()
            .map(|r| format!("{}, d0/dp = {:.0}", r.motion.name(), 1.0 / r.dp))
            .collect();
        let curves: Vec<Curve<'_>> = points
            .iter()
            .zip(&labels)
            .map(|(p, l)| Curve {
                label: l,
                points: p,
                markers: false,
            })
            .collect();
        line_chart(
            &out.join(file),
            "the paper's box floating in the H/d = 0.3 solitary wave",
            "t (s)",
            label,
            &curves,
        )?;
    }
    Ok(())
}
