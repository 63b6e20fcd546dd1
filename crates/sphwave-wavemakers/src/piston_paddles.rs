//! A wave tank's piston: the paddle translated along x by a [`PaddleSignal`].

use crate::paddle_signals::{PaddleSignal, along_x};
use sphwave_boundaries::Motion;
use sphwave_core::{Real, Vector};

/// A piston paddle moved along x by `signal`: every particle displaced by X(t).
///
/// ```
/// use sphwave_boundaries::Motion;
/// use sphwave_wavemakers::PistonPaddle;
/// use sphwave_wavemakers::linear::{LinearWave, Paddle};
/// use sphwave_wavemakers::paddle_signals::PaddleSignal;
/// let wave = LinearWave::new(0.08, 1.4, 0.4, 9.81).unwrap();
/// let piston = PistonPaddle::new(PaddleSignal::regular(&wave, Paddle::Piston, 0.0, 2.8).unwrap());
/// assert_eq!(Motion::<2>::displacement(&piston, 0.0).x, 0.0);
/// // After the ramp, a full stroke S = H / 1.0275 peak to peak.
/// let peak = Motion::<2>::displacement(&piston, 2.8 + 0.35).x;
/// approx::assert_relative_eq!(2.0 * peak, 0.08 / 1.0275, epsilon = 1e-4);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PistonPaddle {
    signal: PaddleSignal,
}

impl PistonPaddle {
    /// The piston of `signal` (its strokes a piston's: `Paddle::Piston`).
    pub fn new(signal: PaddleSignal) -> Self {
        Self { signal }
    }

    /// The signal.
    pub fn signal(&self) -> &PaddleSignal {
        &self.signal
    }
}

impl<const D: usize> Motion<D> for PistonPaddle {
    fn displacement(&self, t: Real) -> Vector<D> {
        along_x(self.signal.at(t).0)
    }

    fn velocity(&self, t: Real) -> Vector<D> {
        along_x(self.signal.at(t).1)
    }
}
