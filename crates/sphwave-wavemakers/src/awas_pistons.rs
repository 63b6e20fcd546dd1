//! Active wave absorption at a piston (AWAS): the paddle's motion corrected from the
//! free surface measured at its face, so that a wave reflected back to the paddle is
//! absorbed there instead of reflected again.

use crate::awas_controllers::{AwasController, AwasSetup};
use crate::linear::Paddle;
use crate::paddle_signals::{PaddleSignal, along_x};
use sphwave_boundaries::{Motion, SurfaceLine};
use sphwave_core::{Real, Result, Vector};

/// A piston that follows a first-order signal and absorbs the waves that come back to
/// it: active absorption after Schäffer & Klopman (2000, J. Waterway Port Coastal Ocean
/// Eng. 126(2), 88-97), as DualSPHysics's AWAS (Altomare et al. 2017, Coastal Eng. 127,
/// sec. 2.3).
///
/// Its face is at X(t) = X_s(t) + C(t): the signal's displacement plus a correction.
/// After every step the solver measures the free surface eta_m on a line x_g ahead of
/// the face ([`Motion::surface_line`]; its first reading, in still water, is the zero).
/// Less eta_t, the elevation the signal aims at there (each harmonic a_n cos(omega_n
/// tau + phi_n - k_n x), ramped as the signal, a_n = (S_n / 2) (H/S)_n by Biesel's
/// transfer function), it is the wave coming back, R = eta_m - eta_t, less its slow
/// level (Brown's double exponential smoothing with time constant tau, which follows a
/// steady drift of the reading without lag). That wave reaches the face's mean place x / c later (x the
/// line's distance from the face at rest, c = omega / k at the main frequency), so the
/// correction's velocity over the next step is
///
/// dC/dt = -G R(t - x / c) - C / tau.
///
/// The gain G is Schäffer & Klopman's absorption filter omega / (H/S)(k d) at the
/// signal's main frequency: exact for a linear wave there, sqrt(g / d) in shallow
/// water (the long-wave limit DualSPHysics uses at every frequency, 13 % too strong at
/// k d = 1.05). The delay matters: read 0.2 m ahead of the face (5 dp at d/dp = 10)
/// without it, a wave of L = 2.4 m would be met 30 degrees early and half of it sent
/// back. The last term, the drift correction, pulls the face back towards the signal's
/// path with the time constant tau (ten main periods by default), and the slow level
/// removed from R keeps a reading's slow bias (the mean level near the paddle, which
/// creeps up by a few mm over tens of periods in a coarse SPH tank) from pushing it; so
/// the paddle's mean position stays bounded. Each weakens the absorption by about
/// 1 / (omega tau) (1.6 % at ten periods; the level twice that).
///
/// The correction velocity is held over each step (the position its integral, so the
/// particles' velocity is their position's rate); its state is checkpointed
/// ([`Motion::controller_state`]), and the reading is the same on any thread or rank
/// count, so a run with AWAS gives the same bits on any of them and after a restart.
#[derive(Debug, Clone, PartialEq)]
pub struct AwasPiston {
    controller: AwasController,
}

impl AwasPiston {
    /// The piston of `signal` (a piston's strokes), absorbing as `setup` says.
    ///
    /// # Errors
    /// A depth, gravity, offset or drift time that is not finite and positive, a start
    /// or floor that is not finite, or a signal with no harmonic.
    pub fn new(signal: PaddleSignal, setup: AwasSetup) -> Result<Self> {
        Ok(Self {
            controller: AwasController::new(signal, setup, Paddle::Piston)?,
        })
    }

    /// The signal.
    pub fn signal(&self) -> &PaddleSignal {
        self.controller.signal()
    }

    /// The absorption gain G (1/s): omega / (H/S) at the signal's main frequency.
    pub fn gain(&self) -> Real {
        self.controller.gain()
    }

    /// The correction's displacement C now (m): the face's distance from the signal's
    /// path.
    pub fn correction(&self) -> Real {
        self.controller.correction()
    }

    /// The elevation eta_t (m) the signal aims at `x` metres ahead of the face at rest,
    /// at time `t`: linear theory's, ramped as the signal.
    pub fn target_elevation(&self, x: Real, t: Real) -> Real {
        self.controller.target_elevation(x, t)
    }
}

impl<const D: usize> Motion<D> for AwasPiston {
    fn displacement(&self, t: Real) -> Vector<D> {
        along_x(self.controller.face(t).0)
    }

    fn velocity(&self, t: Real) -> Vector<D> {
        along_x(self.controller.face(t).1)
    }

    fn surface_line(&self, _t: Real) -> Option<SurfaceLine<D>> {
        Some(self.controller.surface_line())
    }

    fn read_surface(&mut self, t: Real, _dt: Real, z: Option<Real>) {
        self.controller.read_surface(t, z);
    }

    /// `[time, still, offset, velocity, mean, mean of mean, then (time, value) of each
    /// reading kept]`.
    fn controller_state(&self) -> Vec<Real> {
        self.controller.controller_state()
    }

    fn restore_controller_state(&mut self, state: &[Real]) -> Result<()> {
        self.controller.restore_controller_state(state)
    }
}
