//! A run's ParaView frames: written on a schedule of times, with the speed and the
//! vorticity (and, where bodies float, each floating particle's body rotation), each
//! handed to the caller's [`FrameHook`]; and the largest fluid speed
//! seen.

use super::frames::{Frame, FrameHook};
use crate::errors::Error;
use sphwave::core::{ParticleKind, Particles, Real, Vector};
use sphwave::integrators::State;
use sphwave::kernels::Kernel;
use sphwave_outputs::{vtk::ScalarField, vtk::VtkFrames};

/// The frames of one run, the schedule's next time, and the largest fluid speed.
pub(crate) struct FrameWriter<'h, const D: usize, K> {
    frames: VtkFrames,
    schedule: Vec<Real>,
    next: usize,
    max_speed: Real,
    kernel: K,
    domain: (Vector<D>, Vector<D>),
    /// The domain's periodic axes (the vorticity sums across their seams).
    periodic: [bool; D],
    hook: &'h mut dyn FrameHook<D>,
}

/// A frame is due at a scheduled time t once the run's time reaches t - 1e-12 s.
const SLACK: Real = 1e-12;

impl<'h, const D: usize, K: Kernel<D>> FrameWriter<'h, D, K> {
    /// A writer of `frames` at the times of `schedule` (sorted), from the first, for
    /// a run in `domain`, periodic along the axes marked `periodic`.
    pub fn new(
        frames: VtkFrames,
        schedule: Vec<Real>,
        kernel: K,
        (domain, periodic): ((Vector<D>, Vector<D>), [bool; D]),
        hook: &'h mut dyn FrameHook<D>,
    ) -> Self {
        Self {
            frames,
            schedule,
            next: 0,
            max_speed: 0.0,
            kernel,
            domain,
            periodic,
            hook,
        }
    }

    /// Goes on after a restart: the frames already written, the next scheduled one,
    /// the largest speed so far (from the checkpoint).
    pub fn resume(&mut self, frames: VtkFrames, next: usize, max_speed: Real) {
        self.frames = frames;
        self.next = next;
        self.max_speed = max_speed;
    }

    /// The first frame, at t = 0, if the schedule has one there.
    pub fn start(&mut self, state: &State<D>) -> Result<(), Error> {
        if self.schedule.first().is_some_and(|t| *t <= 0.0) {
            self.write(0.0, state)?;
            self.next = 1;
        }
        Ok(())
    }

    /// Writes a frame at `time` if one is due, and steps the schedule past every time
    /// that `time` has reached (a long step writes one frame for several).
    pub fn write_if_due(&mut self, time: Real, state: &State<D>) -> Result<(), Error> {
        if self.is_due(time) {
            self.write(time, state)?;
            while self.next < self.schedule.len() && self.schedule[self.next] <= time + SLACK {
                self.next += 1;
            }
        }
        Ok(())
    }

    /// Whether a frame is due at `time`.
    pub fn is_due(&self, time: Real) -> bool {
        self.next < self.schedule.len() && time + SLACK >= self.schedule[self.next]
    }

    /// Writes a frame at `time` now, off the schedule (the last state of a failed run).
    pub fn write(&mut self, time: Real, state: &State<D>) -> Result<(), Error> {
        let p = &state.particles;
        let speed = sphwave::fields::speeds(p);
        let vorticity = sphwave::fields::vorticity_with_periodic_axes(
            p,
            &self.kernel,
            self.domain.0,
            self.domain.1,
            self.periodic,
        )?;
        self.note_speeds(p);
        let mut fields = vec![
            ScalarField {
                name: "speed",
                values: &speed,
            },
            ScalarField {
                name: "vorticity",
                values: &vorticity,
            },
        ];
        let rotation = body_rotations(state);
        if !state.bodies.is_empty() {
            fields.push(ScalarField {
                name: "body_rotation",
                values: &rotation,
            });
        }
        self.frames.write(time, p, &fields)?;
        self.hook.frame(&Frame {
            time,
            particles: p,
            speed: &speed,
            vorticity: &vorticity,
        })?;
        Ok(())
    }

    /// Takes the fluid's speeds into the largest speed (also at the gauges' times).
    pub fn note_speeds(&mut self, p: &Particles<D>) {
        for (v, k) in p.velocity.iter().zip(&p.kind) {
            if *k == ParticleKind::Fluid {
                self.max_speed = self.max_speed.max(v.norm());
            }
        }
    }

    /// The frames written: (time, file name).
    pub fn frames(&self) -> &[(Real, String)] {
        self.frames.frames()
    }

    /// The index of the next scheduled frame.
    pub fn next(&self) -> usize {
        self.next
    }

    /// The largest fluid speed seen (m/s).
    pub fn max_speed(&self) -> Real {
        self.max_speed
    }
}

/// Each particle's body rotation from the start (rad): for a floating body's particles
/// its pitch in 2D (about +y) and the angle of its rotation in 3D; 0 for every other
/// particle. Empty when no body floats.
fn body_rotations<const D: usize>(state: &State<D>) -> Vec<Real> {
    if state.bodies.is_empty() {
        return Vec::new();
    }
    let angles: Vec<(sphwave::core::BodyId, Real)> = state
        .bodies
        .iter()
        .map(|b| {
            (
                b.body,
                if D == 2 {
                    b.pitch()
                } else {
                    b.orientation.angle()
                },
            )
        })
        .collect();
    let p = &state.particles;
    (0..p.len())
        .map(|i| {
            if p.kind[i] != ParticleKind::FloatingBoundary {
                return 0.0;
            }
            angles
                .iter()
                .find(|a| a.0 == p.body[i])
                .map_or(0.0, |a| a.1)
        })
        .collect()
}
