//! `[wave_maker]`: a piston paddle and its solitary-wave law; checked for the wave's
//! range, the paddle's place and its stroke's room.

use super::Scenario;
use super::checker::Checker;
use super::coordinates::overlaps;
use super::defaults;
use super::outlines::Outline;
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::core::Real;
use sphwave::wavemakers::{Goring1978, KdV, Rayleigh, SolitaryLaw, WaveLaw};

/// The largest solitary wave: H/d of about 0.78 (McCowan 1891; Longuet-Higgins & Fenton
/// 1974 give 0.83 for the exact highest wave), above which no solitary wave exists.
pub const MAX_WAVE_RATIO: Real = 0.78;

/// A solitary-wave law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LawName {
    /// `sphwave::wavemakers::Rayleigh`, the paper's.
    Rayleigh,
    /// `sphwave::wavemakers::Goring1978`.
    Goring1978,
    /// `sphwave::wavemakers::KdV`.
    Kdv,
}

/// `[wave_maker]`: a piston paddle whose face stands at `x` at rest, `layers` particles
/// thick behind it, from the tank's bottom to `top`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaveMaker {
    /// The law.
    pub law: LawName,
    /// The wave height H (m).
    pub height: Real,
    /// The still depth d (m).
    pub depth: Real,
    /// When the stroke starts (s): the settling time.
    pub start: Real,
    /// The paddle face's x at rest (m).
    pub x: Real,
    /// The paddle's thickness in particle layers (default: as the tank's walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
    /// The paddle's top z (m; default: the tank's top).
    pub top: Option<Real>,
    /// The duration coefficient C_d of the stroke (default 1).
    #[serde(default = "defaults::one")]
    pub duration_coefficient: Real,
}

impl Scenario {
    /// The wave maker's law.
    ///
    /// # Errors
    /// The law refuses its height, depth or duration coefficient.
    pub fn law(&self, w: &WaveMaker) -> sphwave::core::Result<WaveLaw> {
        let (h, d, g, cd) = (
            w.height,
            w.depth,
            self.physics.gravity,
            w.duration_coefficient,
        );
        Ok(match w.law {
            LawName::Rayleigh => {
                WaveLaw::Rayleigh(Rayleigh::with_duration_coefficient(h, d, g, cd)?)
            }
            LawName::Goring1978 => {
                WaveLaw::Goring1978(Goring1978::with_duration_coefficient(h, d, g, cd)?)
            }
            LawName::Kdv => WaveLaw::KdV(KdV::with_duration_coefficient(h, d, g, cd)?),
        })
    }

    /// The paddle's vertical span (m): from the tank's floor (the domain's bottom without
    /// a tank) to its `top` (default: the tank's top, or the domain's).
    pub fn paddle_span(&self, w: &WaveMaker) -> (Real, Real) {
        let bottom = self
            .tank
            .as_ref()
            .map_or(self.domain.min.vertical(), |t| t.min.vertical());
        let top = w.top.unwrap_or(
            self.tank
                .as_ref()
                .map_or(self.domain.max.vertical(), |t| t.max.vertical()),
        );
        (bottom, top)
    }

    /// Checks the wave maker: a wave its law can make (H/d below the solitary-wave
    /// limit), a paddle inside the domain, and no body within its stroke.
    pub(super) fn check_wave_maker(
        &self,
        c: &Checker<'_>,
        d: usize,
        outlines: &[Outline],
    ) -> Result<(), Error> {
        let Some(w) = &self.wave_maker else {
            return Ok(());
        };
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let (z, dp) = (d - 1, self.physics.dp);
        c.positive("wave_maker.height", w.height)?;
        c.positive("wave_maker.depth", w.depth)?;
        c.non_negative("wave_maker.start", w.start)?;
        c.finite("wave_maker.x", w.x)?;
        c.positive("wave_maker.duration_coefficient", w.duration_coefficient)?;
        let ratio = w.height / w.depth;
        if ratio > MAX_WAVE_RATIO {
            return Err(c.fail(
                "wave_maker.height",
                w.height,
                &format!(
                    "H/d = {ratio:.3} is above the solitary-wave limit of about {MAX_WAVE_RATIO}"
                ),
            ));
        }
        if let Some(l) = w.layers
            && (l == 0 || l > 10)
        {
            return Err(c.fail("wave_maker.layers", l, "must be 1 to 10"));
        }
        let law = self
            .law(w)
            .map_err(|e| c.fail("wave_maker.height", w.height, &e.to_string()))?;
        let th = self.wall_layers(w.layers) as Real * dp;
        if w.x - th < dmin[0] {
            return Err(c.fail("wave_maker.x", w.x, "the paddle lies outside the domain"));
        }
        let h = if d == 3 {
            self.parameters().smoothing_length::<3>()
        } else {
            self.parameters().smoothing_length::<2>()
        }
        .unwrap_or(dp);
        let reach = [w.x - th, w.x + law.stroke() + 2.0 * h];
        let (bottom, top) = self.paddle_span(w);
        if !(top > bottom && top <= dmax[z]) {
            return Err(c.fail(
                "wave_maker.top",
                top,
                "the paddle's top must lie above the bottom and inside the domain",
            ));
        }
        for (b, outline) in self.body.iter().zip(outlines) {
            let (lo, hi) = outline.bounds();
            // The stroke's box: its x, the whole width (3D), bottom to top.
            let mut sweep = (dmin.to_vec(), dmax.to_vec());
            (sweep.0[0], sweep.1[0], sweep.0[z], sweep.1[z]) = (reach[0], reach[1], bottom, top);
            if overlaps(&sweep.0, &sweep.1, &lo, &hi) {
                return Err(c.fail(
                    "wave_maker.x",
                    w.x,
                    &format!(
                        "body `{}` stands within the paddle's stroke ({:.3} m, to x = {:.3} m with 2h)",
                        b.name,
                        law.stroke(),
                        reach[1]
                    ),
                ));
            }
        }
        Ok(())
    }
}
