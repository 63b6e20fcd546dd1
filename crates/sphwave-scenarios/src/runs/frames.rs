//! The ParaView frames a run hands to its caller as they are written ([`Frame`],
//! [`FrameHook`]): below both the runner and the frame writer.

use sphwave::core::{Particles, Real};

/// One ParaView frame, handed to a [`FrameHook`] as it is written.
#[derive(Debug)]
pub struct Frame<'a, const D: usize = 2> {
    /// The simulated time (s).
    pub time: Real,
    /// The particles.
    pub particles: &'a Particles<D>,
    /// Each particle's speed (m/s).
    pub speed: &'a [Real],
    /// Each particle's vorticity (1/s): in 2D positive anticlockwise in the x-z plane,
    /// in 3D the magnitude of the curl (`sphwave::fields::vorticity`).
    pub vorticity: &'a [Real],
}

/// Code that sees every frame (for pictures).
pub trait FrameHook<const D: usize = 2> {
    /// Called after a frame is written.
    fn frame(&mut self, frame: &Frame<'_, D>) -> sphwave_outputs::Result<()>;
}

impl<const D: usize, F: FnMut(&Frame<'_, D>) -> sphwave_outputs::Result<()>> FrameHook<D> for F {
    fn frame(&mut self, frame: &Frame<'_, D>) -> sphwave_outputs::Result<()> {
        self(frame)
    }
}

/// No frame hook.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHook;

impl<const D: usize> FrameHook<D> for NoHook {
    fn frame(&mut self, _frame: &Frame<'_, D>) -> sphwave_outputs::Result<()> {
        Ok(())
    }
}
