//! `[bed]`: a piecewise-linear bed under the fluid; checked between the tank's floor
//! and top.

use super::Scenario;
use super::checker::Checker;
use super::coordinates::{points2, v2};
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::boundaries::Bed;
use sphwave::core::Real;

/// `[bed]`: a piecewise-linear bed z = z_b(x) through `points` of increasing x, flat
/// beyond its ends (`sphwave::boundaries::Bed`), `layers` particles deep; it replaces
/// the tank's floor, and fluid below it or within dp/2 of it is removed.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BedSection {
    /// The points (x, z) (m), x increasing.
    #[serde(deserialize_with = "points2")]
    pub points: Vec<[Real; 2]>,
    /// Its thickness in particle layers, normal to it (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
}

impl BedSection {
    /// The bed.
    ///
    /// # Errors
    /// The bed's points are refused (`sphwave::boundaries::Bed::new`).
    pub fn bed(&self) -> sphwave::core::Result<Bed> {
        Bed::new(self.points.iter().map(|&p| v2(p)).collect())
    }
}

impl Scenario {
    /// Checks the bed: points that `Bed::new` takes, a thickness of 1 to 10 layers,
    /// between the tank's floor and top (the domain's without a tank).
    pub(super) fn check_bed(&self, c: &Checker<'_>) -> Result<(), Error> {
        let Some(b) = &self.bed else {
            return Ok(());
        };
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let bed = b
            .bed()
            .map_err(|e| c.fail("bed.points", format!("{:?}", b.points), &e.to_string()))?;
        if let Some(l) = b.layers
            && (l == 0 || l > 10)
        {
            return Err(c.fail("bed.layers", l, "must be 1 to 10"));
        }
        let (lo, hi) = self
            .tank
            .as_ref()
            .map_or((dmin[1], dmax[1]), |t| (t.min.vertical(), t.max.vertical()));
        if let Some(p) = bed.points().iter().find(|p| p.y < lo || p.y > hi) {
            return Err(c.fail(
                "bed.points",
                format!("[{}, {}]", p.x, p.y),
                &format!("the bed must lie between the tank's floor and top (z = {lo} .. {hi})"),
            ));
        }
        Ok(())
    }
}
