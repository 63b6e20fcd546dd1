//! `[output]`: the end time, the sampling and frame intervals; checked.

use super::checker::Checker;
use super::{Scenario, defaults};
use crate::errors::Error;
use serde::{Deserialize, Serialize};
use sphwave::core::Real;

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// The end time (s).
    pub t_end: Real,
    /// The gauge and load sampling interval (s; default 0.02).
    #[serde(default = "defaults::sample_interval")]
    pub sample_interval: Real,
    /// The interval between ParaView frames (s; default 0: only `frame_times`).
    #[serde(default)]
    pub frame_interval: Real,
    /// Extra frame times (s).
    #[serde(default)]
    pub frame_times: Vec<Real>,
    /// Load ranges are taken from this time on (s; default: the wave maker's start).
    pub ranges_from: Option<Real>,
}

impl Scenario {
    /// Checks the outputs: a positive end time, intervals and frame times 0 or above,
    /// at most 100,000 frames.
    pub(super) fn check_output(&self, c: &Checker<'_>) -> Result<(), Error> {
        let o = &self.output;
        c.positive("output.t_end", o.t_end)?;
        c.non_negative("output.sample_interval", o.sample_interval)?;
        c.non_negative("output.frame_interval", o.frame_interval)?;
        for t in &o.frame_times {
            c.non_negative("output.frame_times", *t)?;
        }
        if o.frame_interval > 0.0 && o.t_end / o.frame_interval > 1e5 {
            return Err(c.fail(
                "output.frame_interval",
                o.frame_interval,
                "more than 100,000 frames",
            ));
        }
        if let Some(t) = o.ranges_from {
            c.non_negative("output.ranges_from", t)?;
        }
        Ok(())
    }
}
