//! `[[wall]]`: walls of boundary particles along open polylines (2D); checked for
//! their names, thickness and place.

use super::Scenario;
use super::checker::Checker;
use super::coordinates::{points2, v2};
use super::{RESERVED_TANK, RESERVED_WAVE_MAKER};
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::boundaries::{Polyline, Side};
use sphwave::core::{Real, Vector2};

/// A side of a polyline, looking from its first point to its last.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SideName {
    /// To the left (above a polyline drawn left to right).
    Left,
    /// To the right.
    Right,
}

/// `[[wall]]`: a wall of boundary particles along an open polyline
/// (`sphwave::boundaries::Polyline`), `layers` thick on its dry side; fluid on the dry
/// side (not past its ends) is removed.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// Its name (for load probes; unique among bodies and walls).
    pub name: String,
    /// The points (x, z) (m).
    #[serde(deserialize_with = "points2")]
    pub points: Vec<[Real; 2]>,
    /// The fluid's side (default: the side of the first fluid block's centre).
    pub side: Option<SideName>,
    /// Its thickness in particle layers (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
}

impl Scenario {
    /// Every wall's polyline, its fluid side given or taken from the first fluid
    /// block's centre.
    ///
    /// # Errors
    /// Why a wall's polyline is refused, or its side cannot be inferred: the field,
    /// the wall's name and the reason.
    pub fn walls(&self) -> Result<Vec<Polyline>, (&'static str, String, String)> {
        let centre = self.fluid.first().map(|f| {
            Vector2::new(
                0.5 * (f.min.x() + f.max.x()),
                0.5 * (f.min.vertical() + f.max.vertical()),
            )
        });
        self.wall
            .iter()
            .map(|w| {
                let points: Vec<Vector2> = w.points.iter().map(|&p| v2(p)).collect();
                let side = match w.side {
                    Some(SideName::Left) => Side::Left,
                    Some(SideName::Right) => Side::Right,
                    None => {
                        let probe = Polyline::new(points.clone(), Side::Left)
                            .map_err(|e| ("points", w.name.clone(), e.to_string()))?;
                        centre.and_then(|c| probe.side_of(&c)).ok_or((
                            "side",
                            w.name.clone(),
                            String::from(
                                "the first fluid block's centre lies on the wall's line; give `side`",
                            ),
                        ))?
                    }
                };
                Polyline::new(points, side).map_err(|e| ("points", w.name.clone(), e.to_string()))
            })
            .collect()
    }

    /// Checks the walls: polylines that `Polyline::new` takes, names that no body or
    /// other wall has and no reserved one, a thickness of 1 to 10 layers, inside the
    /// domain.
    pub(super) fn check_walls(&self, c: &Checker<'_>) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        // The bodies' names, each once (`check_body_placement` has refused a repeat).
        let mut names: std::collections::HashSet<&str> =
            self.body.iter().map(|b| b.name.as_str()).collect();
        let walls = self
            .walls()
            .map_err(|(field, name, reason)| c.fail(&format!("wall.{field}"), name, &reason))?;
        for (w, line) in self.wall.iter().zip(&walls) {
            if !names.insert(w.name.as_str()) {
                return Err(c.fail("wall.name", &w.name, "a body or another wall has this name"));
            }
            if [RESERVED_TANK, RESERVED_WAVE_MAKER].contains(&w.name.as_str()) {
                return Err(c.fail(
                    "wall.name",
                    &w.name,
                    "a reserved name (a load probe's name for the tank or the paddle)",
                ));
            }
            if let Some(l) = w.layers
                && (l == 0 || l > 10)
            {
                return Err(c.fail("wall.layers", l, "must be 1 to 10"));
            }
            let (lo, hi) = line.bounds();
            if !(lo.x >= dmin[0] && lo.y >= dmin[1] && hi.x <= dmax[0] && hi.y <= dmax[1]) {
                return Err(c.fail(
                    "wall.points",
                    format!("{:?}", w.points),
                    &format!("wall `{}` lies (partly) outside the domain", w.name),
                ));
            }
        }
        Ok(())
    }
}
