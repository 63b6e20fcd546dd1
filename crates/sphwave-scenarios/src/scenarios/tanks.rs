//! `[[fluid]]` and `[tank]`: the blocks of still water and the walls around them;
//! checked against the domain.

use super::Scenario;
use super::checker::Checker;
use super::coordinates::Coordinates;
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::core::Real;

/// `[[fluid]]`: a block of still water on the lattice, with hydrostatic densities.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FluidBlock {
    /// The lower corner (m).
    pub min: Coordinates,
    /// The upper corner (m).
    pub max: Coordinates,
    /// The still-water level of the hydrostatic pressure (m; default: the block's top).
    pub level: Option<Real>,
}

/// A face of the tank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Face {
    /// x = min.
    Left,
    /// x = max.
    Right,
    /// z = min.
    Bottom,
    /// z = max.
    Top,
    /// y = min (3D only).
    Front,
    /// y = max (3D only).
    Back,
}

/// `[tank]`: walls of boundary particles around the inner box `min .. max`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Tank {
    /// The inner lower corner (m).
    pub min: Coordinates,
    /// The inner upper corner (m).
    pub max: Coordinates,
    /// The walls' thickness in particle layers (default: as many as fill the kernel
    /// support, `Lattice::layers_covering`: 3 with coefh 1.2 in 2D, 4 in 3D).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
    /// The faces without a wall (default: the top). A wave maker closes the left one.
    #[serde(default = "open_top")]
    pub open: Vec<Face>,
}

fn open_top() -> Vec<Face> {
    vec![Face::Top]
}

impl Scenario {
    /// Checks the fluid blocks: at least one, each a box inside the domain, its level
    /// finite.
    pub(super) fn check_fluid(&self, c: &Checker<'_>, d: usize) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        if self.fluid.is_empty() {
            return Err(c.fail(
                "fluid",
                "[]",
                "a scenario needs at least one [[fluid]] block",
            ));
        }
        for (k, f) in self.fluid.iter().enumerate() {
            let name = format!("fluid[{k}]");
            c.rectangle(&name, &f.min, &f.max)?;
            let (lo, hi) = (f.min.as_slice(), f.max.as_slice());
            if !(0..d).all(|a| lo[a] >= dmin[a] && hi[a] <= dmax[a]) {
                return Err(c.fail(
                    &format!("{name}.max"),
                    format!("{lo:?} .. {hi:?}"),
                    "the fluid block lies (partly) outside the domain",
                ));
            }
            if let Some(level) = f.level {
                c.finite(&format!("{name}.level"), level)?;
            }
        }
        Ok(())
    }

    /// Checks the tank: a box whose walls, `layers` thick, lie inside the domain, and
    /// that spans the domain's period along a periodic axis.
    pub(super) fn check_tank(
        &self,
        c: &Checker<'_>,
        d: usize,
        periodic: &[bool],
    ) -> Result<(), Error> {
        let Some(t) = &self.tank else {
            return Ok(());
        };
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let z = d - 1;
        c.rectangle("tank", &t.min, &t.max)?;
        if let Some(l) = t.layers
            && (l == 0 || l > 10)
        {
            return Err(c.fail("tank.layers", l, "must be 1 to 10"));
        }
        let layers = self.wall_layers(t.layers);
        let th = layers as Real * self.physics.dp;
        let (lo, hi) = (t.min.as_slice(), t.max.as_slice());
        let spans = |a: usize| {
            let tolerance = 1e-9 * (dmax[a] - dmin[a]);
            (lo[a] - dmin[a]).abs() <= tolerance && (hi[a] - dmax[a]).abs() <= tolerance
        };
        if let Some(a) = (0..d).find(|&a| periodic[a] && !spans(a)) {
            return Err(c.fail(
                "tank.max",
                format!("{lo:?} .. {hi:?}"),
                &format!(
                    "along the periodic axis {} the tank spans the domain's period exactly ({} .. {} m), with no walls across it",
                    ["x", "y", "z"][if d == 2 && a == 1 { 2 } else { a }],
                    dmin[a],
                    dmax[a]
                ),
            ));
        }
        if !((0..d).all(|a| periodic[a] || lo[a] - th >= dmin[a])
            && (0..z).all(|a| periodic[a] || hi[a] + th <= dmax[a])
            && hi[z] <= dmax[z])
        {
            return Err(c.fail(
                "tank.max",
                format!("{lo:?} .. {hi:?}"),
                "the tank and its walls must lie inside the domain",
            ));
        }
        Ok(())
    }
}
