//! The motion of a floating body, streamed to CSV as the run goes: its centre, its
//! orientation, its velocities, and the fluid's force and moment on it.

use crate::series::{SampledSeries, SeriesRow};
use crate::{Error, Result};
use sphwave_core::{BodyId, Real};
use sphwave_integrators::{FloatingBody, State};
use std::path::Path;

/// The columns of a body's motion series in `dim` dimensions.
///
/// 2D: the centre `x`, `z` (m), the `pitch` (rad, about +y), the centre's velocity
/// `u`, `w` (m/s), the angular velocity `omega_y` (rad/s), the fluid's force `Fx`, `Fz`
/// (N/m, its weight left out) and moment about the centre `My` (N m/m).
///
/// 3D: the centre `x`, `y`, `z`, the unit quaternion `qw`, `qx`, `qy`, `qz` of its
/// rotation from the start, and the same as Tait-Bryan angles `roll`, `pitch`, `yaw`
/// (rad; R = Rz(yaw) Ry(pitch) Rx(roll)), the velocities `u`, `v`, `w`, `omega_x`,
/// `omega_y`, `omega_z`, and `Fx`, `Fy`, `Fz`, `Mx`, `My`, `Mz`.
pub fn motion_columns(dim: usize) -> &'static [&'static str] {
    if dim == 2 {
        &["x", "z", "pitch", "u", "w", "omega_y", "Fx", "Fz", "My"]
    } else {
        &[
            "x", "y", "z", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "u", "v", "w",
            "omega_x", "omega_y", "omega_z", "Fx", "Fy", "Fz", "Mx", "My", "Mz",
        ]
    }
}

/// One row of [`motion_columns`] for `body` in `dim` dimensions.
pub fn motion_row(body: &FloatingBody, dim: usize) -> Vec<Option<Real>> {
    let (x, v, omega) = (body.centre, body.velocity, body.angular_velocity());
    let (f, m) = (body.force, body.moment);
    let values: Vec<Real> = if dim == 2 {
        vec![x.x, x.z, body.pitch(), v.x, v.z, omega.y, f.x, f.z, m.y]
    } else {
        let q = body.orientation.quaternion();
        let (roll, pitch, yaw) = body.orientation.euler_angles();
        let mut row = vec![x.x, x.y, x.z, q.w, q.i, q.j, q.k, roll, pitch, yaw];
        row.extend(v.iter().chain(omega.iter()).chain(f.iter()).chain(m.iter()));
        row
    };
    values.into_iter().map(Some).collect()
}

/// Records one floating body's motion ([`motion_columns`]) every `interval` seconds.
#[derive(Debug)]
pub struct MotionRecorder {
    body: BodyId,
    name: String,
    dim: usize,
    series: SampledSeries,
}

impl MotionRecorder {
    /// A recorder of the floating body `body`, called `name` in summaries, in
    /// dimension `dim` (2 or 3), sampling every `interval` seconds (0: every step), in
    /// memory only.
    ///
    /// # Errors
    /// A dimension other than 2 or 3.
    pub fn new(body: BodyId, name: impl Into<String>, dim: usize, interval: Real) -> Result<Self> {
        if dim != 2 && dim != 3 {
            return Err(Error::from(sphwave_core::Error::InvalidParameter {
                name: "dimension",
                value: dim as Real,
                reason: "floating bodies move in 2D or 3D",
            }));
        }
        Ok(Self {
            body,
            name: name.into(),
            dim,
            series: SampledSeries::new(motion_columns(dim), interval),
        })
    }

    /// The recorder, streaming its samples to the CSV file `path` too.
    ///
    /// # Errors
    /// An I/O error naming the file.
    pub fn writing_to(mut self, path: impl AsRef<Path>) -> Result<Self> {
        self.series.write_to(path)?;
        Ok(self)
    }

    /// Samples now if the time has come.
    ///
    /// # Errors
    /// [`sphwave_core::Error::InvalidParameter`] if the state has no floating body
    /// `body`, or an I/O error.
    pub fn sample<const D: usize>(&mut self, time: Real, state: &State<D>) -> Result<()> {
        if !self.series.is_due(time) {
            return Ok(());
        }
        let Some(body) = state.bodies.iter().find(|b| b.body == self.body) else {
            return Err(Error::from(sphwave_core::Error::InvalidParameter {
                name: "floating body",
                value: self.body.0 as Real,
                reason: "the run has no such floating body to record",
            }));
        };
        self.series.record(time, motion_row(body, self.dim))
    }

    /// The body's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The body recorded.
    pub fn body(&self) -> BodyId {
        self.body
    }

    /// The series: samples, columns, CSV path, checkpoint state.
    pub fn series(&self) -> &SampledSeries {
        &self.series
    }

    /// The series, to restore it from a checkpoint.
    pub fn series_mut(&mut self) -> &mut SampledSeries {
        &mut self.series
    }

    /// The samples taken so far (also on disk).
    pub fn samples(&self) -> &[SeriesRow] {
        self.series.samples()
    }
}
