//! The paddles of a wave tank chosen at run time: one enum over the periodic paddle
//! motions, so that a case can hold any of them.

use crate::paddle_signals::PaddleSignal;
use crate::{AwasPiston, FlapPaddle, PistonPaddle};
use sphwave_boundaries::{Motion, SurfaceLine};
use sphwave_core::{Real, Result, Vector};

/// A wave tank's paddle and its signal, chosen at run time.
#[derive(Debug, Clone, PartialEq)]
pub enum WavePaddle {
    /// A piston ([`PistonPaddle`]).
    Piston(PistonPaddle),
    /// A flap ([`FlapPaddle`]).
    Flap(FlapPaddle),
    /// A piston with active absorption ([`AwasPiston`]).
    AwasPiston(AwasPiston),
}

/// Calls `$e` with `$m` bound to the paddle's motion.
macro_rules! each {
    ($self:ident, $m:ident => $e:expr) => {
        match $self {
            WavePaddle::Piston($m) => $e,
            WavePaddle::Flap($m) => $e,
            WavePaddle::AwasPiston($m) => $e,
        }
    };
}

impl WavePaddle {
    /// The paddle's signal.
    pub fn signal(&self) -> &PaddleSignal {
        each!(self, m => m.signal())
    }

    /// The paddle's stroke at the still water level, peak to peak (m): a regular
    /// signal's, or the bound of any other's ([`PaddleSignal::stroke`]).
    pub fn stroke(&self) -> Real {
        self.signal().stroke()
    }
}

impl<const D: usize> Motion<D> for WavePaddle {
    fn displacement(&self, t: Real) -> Vector<D> {
        each!(self, m => Motion::<D>::displacement(m, t))
    }

    fn velocity(&self, t: Real) -> Vector<D> {
        each!(self, m => Motion::<D>::velocity(m, t))
    }

    fn position_of(&self, origin: &Vector<D>, t: Real) -> Vector<D> {
        each!(self, m => m.position_of(origin, t))
    }

    fn velocity_of(&self, origin: &Vector<D>, t: Real) -> Vector<D> {
        each!(self, m => m.velocity_of(origin, t))
    }

    fn turned(&self, origin: &Vector<D>, position: &Vector<D>, v: &Vector<D>) -> Vector<D> {
        each!(self, m => m.turned(origin, position, v))
    }

    fn surface_line(&self, t: Real) -> Option<SurfaceLine<D>> {
        each!(self, m => m.surface_line(t))
    }

    fn read_surface(&mut self, t: Real, dt: Real, z: Option<Real>) {
        each!(self, m => Motion::<D>::read_surface(m, t, dt, z))
    }

    fn controller_state(&self) -> Vec<Real> {
        each!(self, m => Motion::<D>::controller_state(m))
    }

    fn restore_controller_state(&mut self, state: &[Real]) -> Result<()> {
        each!(self, m => Motion::<D>::restore_controller_state(m, state))
    }
}
