//! `[[gauge]]`, `[[load]]`, `[[pressure]]` and `[[run_up]]`: the probes a run records;
//! checked for their names (file stems and CSV columns), their place in the domain and
//! their targets.

use super::FIRST_BODY;
use super::checker::Checker;
use super::coordinates::{Coordinates, inside, optional_points, v2};
use super::{PADDLE, RESERVED_TANK, RESERVED_WAVE_MAKER, Scenario, WALLS, defaults};
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::core::{BodyId, Real, Vector2};

/// `[[gauge]]`: a free-surface gauge on the vertical line at `x` (in 3D at (x, y)).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Gauge {
    /// Its name (its CSV column).
    pub name: String,
    /// Its x (m).
    pub x: Real,
    /// Its y (m; 3D only; default: the middle of the tank's width, or the domain's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<Real>,
    /// The lowest z sampled (m; default: the domain's bottom).
    pub z_min: Option<Real>,
    /// The highest z sampled (m; default: the domain's top).
    pub z_max: Option<Real>,
}

/// `[[load]]`: a load probe on a body.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// Its name (the prefix of its CSV columns).
    pub name: String,
    /// The body's name: a `[[body]]`'s or a `[[wall]]`'s, or `"tank"` (the tank's walls)
    /// or `"wave_maker"` (the paddle), the two names no body or wall may take.
    pub body: String,
    /// The reference area A of C = F / (rho0 g A): m^2 in 2D, where F is per unit width
    /// (the paper's eq. 20); in 3D a volume (m^3), so that C stays dimensionless.
    pub area: Real,
    /// The point the moment is taken about (m; `[x, z]` or `[x, y, z]`): adds the
    /// columns `<name>_My` (2D, N m/m) or `_Mx`, `_My`, `_Mz` (3D, N m); none without.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moment_about: Option<Coordinates>,
}

/// How a pressure probe interpolates (`sphwave_outputs::kernel_samplers::Reconstruction`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ReconstructionChoice {
    /// First-order corrected (moving least squares): right on a wall's face.
    #[default]
    Linear,
    /// Shepard-normalised (zeroth order).
    Shepard,
}

/// `[[pressure]]`: a pressure probe at a point (`sphwave_outputs::pressure_probes::PressureProbe`); on a wall's
/// or the bed's face for the pressure on it.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Pressure {
    /// Its name (its CSV column).
    pub name: String,
    /// The point (x, z) or (x, y, z) (m).
    pub at: Coordinates,
    /// The interpolation (default `linear`).
    #[serde(default)]
    pub reconstruction: ReconstructionChoice,
}

/// `[[run_up]]`: a run-up probe (`sphwave_outputs::run_up_probes::RunUpProbe`): the highest z the water
/// reaches along a polyline on a boundary's face, the fluid on its left.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunUp {
    /// Its name (its CSV column).
    pub name: String,
    /// The polyline (x, z) (m; default: the bed's points, from the tank's left wall to
    /// its right wall).
    #[serde(
        default,
        deserialize_with = "optional_points",
        skip_serializing_if = "Option::is_none"
    )]
    pub points: Option<Vec<[Real; 2]>>,
    /// The thickness of the layer next to the polyline where the water is looked for
    /// (m; default 2 dp).
    pub layer: Option<Real>,
    /// The wet share at which the water counts as arrived (default 0.5).
    #[serde(default = "defaults::half")]
    pub threshold: Real,
}

impl Scenario {
    /// A run-up probe's polyline: its own points, or the bed's between the tank's
    /// side walls (the domain's ends without a tank), its ends extended flat.
    ///
    /// # Errors
    /// Why there is none: no points and no bed, fewer than 2 points, or two
    /// consecutive points the same.
    pub fn run_up_points(&self, r: &RunUp) -> Result<Vec<Vector2>, String> {
        let points: Vec<Vector2> = match (&r.points, &self.bed) {
            (Some(points), _) => points.iter().map(|&p| v2(p)).collect(),
            (None, Some(b)) => {
                let bed = b.bed().map_err(|e| e.to_string())?;
                let (x0, x1) = self
                    .tank
                    .as_ref()
                    .map_or((self.domain.min.x(), self.domain.max.x()), |t| {
                        (t.min.x(), t.max.x())
                    });
                let mut line = vec![Vector2::new(x0, bed.height_at(x0))];
                line.extend(bed.points().iter().filter(|p| p.x > x0 && p.x < x1));
                line.push(Vector2::new(x1, bed.height_at(x1)));
                line
            }
            (None, None) => {
                return Err(String::from(
                    "a run-up probe needs `points`, or a [bed] to run along",
                ));
            }
        };
        sphwave_outputs::run_up_probes::RunUpProbe::new(points.clone(), 1.0, 1.0)
            .map_err(|e| e.to_string())?;
        Ok(points)
    }

    /// The body a load probe's `body` names: a `[[body]]`, a `[[wall]]`, the tank's
    /// walls (`"tank"`) or the paddle (`"wave_maker"`), if the scenario has it.
    pub(super) fn load_target(&self, name: &str) -> Option<BodyId> {
        match name {
            RESERVED_TANK => self.tank.as_ref().map(|_| WALLS),
            RESERVED_WAVE_MAKER => self.wave_maker.as_ref().map(|_| PADDLE),
            _ => self
                .body
                .iter()
                .position(|b| b.name == name)
                .map(|k| BodyId(FIRST_BODY + k as u32))
                .or_else(|| {
                    self.wall
                        .iter()
                        .position(|w| w.name == name)
                        .map(|k| self.wall_body(k))
                }),
        }
    }

    /// Checks the probes: gauges, loads, pressure probes and run-up probes, in that
    /// order, then that no two probes of a kind share a name.
    pub(super) fn check_probes(
        &self,
        c: &Checker<'_>,
        d: usize,
        periodic: &[bool],
    ) -> Result<(), Error> {
        self.check_gauges(c, d, periodic)?;
        self.check_loads(c)?;
        self.check_pressures(c, periodic)?;
        self.check_run_ups(c, periodic)?;
        self.check_probe_names(c)
    }

    /// Each gauge: a label, inside the domain, its z range finite and increasing.
    fn check_gauges(&self, c: &Checker<'_>, d: usize, periodic: &[bool]) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let z = d - 1;
        for g in &self.gauge {
            c.label("gauge.name", &g.name)?;
            c.finite("gauge.x", g.x)?;
            if !inside(&[g.x], &dmin[..1], &dmax[..1], &periodic[..1]) {
                return Err(c.fail("gauge.x", g.x, "the gauge lies outside the domain"));
            }
            if let Some(y) = g.y
                && !inside(&[y], &dmin[1..2], &dmax[1..2], &periodic[1..2])
            {
                return Err(c.fail("gauge.y", y, "the gauge lies outside the domain"));
            }
            let (lo, hi) = (g.z_min.unwrap_or(dmin[z]), g.z_max.unwrap_or(dmax[z]));
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return Err(c.fail("gauge.z_max", hi, "z_max must be finite and above z_min"));
            }
        }
        Ok(())
    }

    /// Each load probe: a label, a positive area, a finite moment point, a body the
    /// scenario has.
    fn check_loads(&self, c: &Checker<'_>) -> Result<(), Error> {
        for l in &self.load {
            c.label("load.name", &l.name)?;
            c.positive("load.area", l.area)?;
            if let Some(p) = &l.moment_about {
                for v in p.as_slice() {
                    c.finite("load.moment_about", *v)?;
                }
            }
            if self.load_target(&l.body).is_none() {
                let reason = match l.body.as_str() {
                    "tank" => "the scenario has no [tank]",
                    "wave_maker" => "the scenario has no [wave_maker]",
                    _ => {
                        "no [[body]] or [[wall]] has this name (nor is it \"tank\" or \"wave_maker\")"
                    }
                };
                return Err(c.fail("load.body", &l.body, reason));
            }
        }
        Ok(())
    }

    /// Each pressure probe: a label, inside the domain.
    fn check_pressures(&self, c: &Checker<'_>, periodic: &[bool]) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        for p in &self.pressure {
            c.label("pressure.name", &p.name)?;
            if !inside(p.at.as_slice(), dmin, dmax, periodic) {
                return Err(c.fail(
                    "pressure.at",
                    format!("{:?}", p.at.as_slice()),
                    "the pressure probe lies outside the domain",
                ));
            }
        }
        Ok(())
    }

    /// Each run-up probe: a label, a polyline inside the domain, a positive layer, a
    /// wet share in (0, 1].
    fn check_run_ups(&self, c: &Checker<'_>, periodic: &[bool]) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        for r in &self.run_up {
            c.label("run_up.name", &r.name)?;
            let points = self
                .run_up_points(r)
                .map_err(|reason| c.fail("run_up.points", &r.name, &reason))?;
            if let Some(p) = points
                .iter()
                .find(|p| !inside(&[p.x, p.y], dmin, dmax, periodic))
            {
                return Err(c.fail(
                    "run_up.points",
                    format!("[{}, {}]", p.x, p.y),
                    "the run-up probe's point lies outside the domain",
                ));
            }
            if let Some(layer) = r.layer {
                c.positive("run_up.layer", layer)?;
            }
            if !(r.threshold > 0.0 && r.threshold <= 1.0) {
                return Err(c.fail(
                    "run_up.threshold",
                    r.threshold,
                    "the wet share must be in (0, 1]",
                ));
            }
        }
        Ok(())
    }

    /// No two probes of a kind share a name (their CSV column).
    fn check_probe_names(&self, c: &Checker<'_>) -> Result<(), Error> {
        for (field, names) in [
            (
                "gauge.name",
                self.gauge.iter().map(|g| &g.name).collect::<Vec<_>>(),
            ),
            (
                "pressure.name",
                self.pressure.iter().map(|p| &p.name).collect(),
            ),
            ("run_up.name", self.run_up.iter().map(|r| &r.name).collect()),
        ] {
            let mut seen = std::collections::HashSet::new();
            if let Some(twice) = names.into_iter().find(|n| !seen.insert(n.as_str())) {
                return Err(c.fail(
                    field,
                    twice,
                    "two probes of a kind share this name (a CSV column)",
                ));
            }
        }
        Ok(())
    }
}
