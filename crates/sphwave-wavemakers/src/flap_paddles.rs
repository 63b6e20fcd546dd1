//! A wave tank's flap: the paddle rotated about a horizontal hinge by a
//! [`PaddleSignal`].

use crate::paddle_signals::{PaddleSignal, along_x};
use sphwave_boundaries::Motion;
use sphwave_core::{Error, Real, Result, Vector};

/// A flap paddle: a rigid rotation about the horizontal line (along y) through `hinge`
/// = (x_h, z_h), below the still water level, by the angle
///
/// theta(t) = atan(X(t) / l),
///
/// X(t) the signal at the still water level and l its height above the hinge, so that
/// the paddle's face crosses the still water level X(t) ahead of its rest; the
/// signal's strokes a flap's (`Paddle::Flap` with the hinge's elevation above the bed).
/// Particles that start below the hinge do not move (the paddle's fixed part). A
/// positive angle tips the top towards +x.
///
/// ```
/// use sphwave_boundaries::Motion;
/// use sphwave_core::Vector2;
/// use sphwave_wavemakers::FlapPaddle;
/// use sphwave_wavemakers::linear::{LinearWave, Paddle};
/// use sphwave_wavemakers::paddle_signals::PaddleSignal;
/// let wave = LinearWave::new(0.08, 1.4, 0.4, 9.81).unwrap();
/// // Hinged at the bed (z = 0) below a face at x = 0; the still water level at 0.4 m.
/// let signal = PaddleSignal::regular(&wave, Paddle::Flap { hinge: 0.0 }, 0.0, 2.8).unwrap();
/// approx::assert_relative_eq!(signal.stroke(), 0.08 / 0.5563, epsilon = 2e-4);
/// let flap = FlapPaddle::new(signal.clone(), [0.0, 0.0], 0.4).unwrap();
/// // At the crest of the signal the face crosses the still water level S/2 ahead.
/// let (theta, _) = flap.angle(2.8 + 0.35);
/// approx::assert_relative_eq!(0.4 * theta.tan(), 0.5 * signal.stroke(), epsilon = 1e-12);
/// // A vector fixed in the flap (its face's normal, -x) turns with it.
/// let top = Vector2::new(0.0, 0.4);
/// let normal = flap.turned(&top, &flap.position_of(&top, 3.15), &Vector2::new(-1.0, 0.0));
/// approx::assert_relative_eq!(normal, Vector2::new(-theta.cos(), theta.sin()), epsilon = 1e-12);
/// // A particle below the hinge's level does not move.
/// let below = Vector2::new(-0.05, -0.02);
/// assert_eq!(flap.position_of(&below, 3.0), below);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FlapPaddle {
    signal: PaddleSignal,
    hinge: Hinge,
}

impl FlapPaddle {
    /// The flap of `signal` hinged at `hinge` = (x_h, z_h), the still water level at
    /// z = `still_water` (its lever l = still_water - z_h).
    ///
    /// # Errors
    /// A hinge that is not finite or not below the still water level.
    pub fn new(signal: PaddleSignal, hinge: [Real; 2], still_water: Real) -> Result<Self> {
        Ok(Self {
            signal,
            hinge: Hinge::new(hinge, still_water)?,
        })
    }

    /// The signal.
    pub fn signal(&self) -> &PaddleSignal {
        &self.signal
    }

    /// The hinge's height below the still water level l (m).
    pub fn lever(&self) -> Real {
        self.hinge.lever
    }

    /// The angle theta(t) (rad) and its rate (rad/s).
    pub fn angle(&self, t: Real) -> (Real, Real) {
        self.hinge.angle(self.signal.at(t))
    }
}

impl<const D: usize> Motion<D> for FlapPaddle {
    /// The still-water point's horizontal displacement X(t).
    fn displacement(&self, t: Real) -> Vector<D> {
        along_x(self.signal.at(t).0)
    }

    /// The still-water point's horizontal velocity dX/dt.
    fn velocity(&self, t: Real) -> Vector<D> {
        along_x(self.signal.at(t).1)
    }

    fn position_of(&self, origin: &Vector<D>, t: Real) -> Vector<D> {
        self.hinge.position_of(origin, self.signal.at(t))
    }

    fn velocity_of(&self, origin: &Vector<D>, t: Real) -> Vector<D> {
        self.hinge.velocity_of(origin, self.signal.at(t))
    }

    fn turned(&self, origin: &Vector<D>, position: &Vector<D>, v: &Vector<D>) -> Vector<D> {
        self.hinge.turned(origin, position, v)
    }
}

/// A flap's hinge: the horizontal line (along y) through (x, z) about which the paddle
/// turns, `lever` below the still water level, and the rigid rotation that puts the
/// still-water point of the face X ahead of its rest (theta = atan(X / l)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Hinge {
    x: Real,
    z: Real,
    pub(crate) lever: Real,
}

impl Hinge {
    /// The hinge at `hinge` = (x_h, z_h) under a still water level at `still_water`.
    ///
    /// # Errors
    /// A hinge that is not finite or not below the still water level.
    pub(crate) fn new(hinge: [Real; 2], still_water: Real) -> Result<Self> {
        let lever = still_water - hinge[1];
        if !(hinge[0].is_finite() && lever.is_finite() && lever > 0.0) {
            return Err(Error::InvalidParameter {
                name: "hinge",
                value: hinge[1],
                reason: "the hinge must lie below the still water level",
            });
        }
        Ok(Self {
            x: hinge[0],
            z: hinge[1],
            lever,
        })
    }

    /// The angle theta (rad) and its rate (rad/s) for the still-water point's
    /// displacement and velocity (X, dX/dt): d/dt atan(X / l) = l X' / (l^2 + X^2).
    pub(crate) fn angle(&self, (x, dx): (Real, Real)) -> (Real, Real) {
        let l = self.lever;
        ((x / l).atan(), l * dx / (l * l + x * x))
    }

    /// The origin rotated by theta about the hinge in the x-z plane (z the last axis):
    /// x' = x_h + r_x cos theta + r_z sin theta, z' = z_h - r_x sin theta + r_z cos
    /// theta, r = origin - hinge; unmoved below the hinge.
    pub(crate) fn position_of<const D: usize>(
        &self,
        origin: &Vector<D>,
        face: (Real, Real),
    ) -> Vector<D> {
        let (rx, rz) = (origin[0] - self.x, origin[D - 1] - self.z);
        if rz < 0.0 {
            return *origin;
        }
        let (s, c) = self.angle(face).0.sin_cos();
        let mut p = *origin;
        p[0] = self.x + rx * c + rz * s;
        p[D - 1] = self.z - rx * s + rz * c;
        p
    }

    /// The time derivative of [`Self::position_of`]: theta' (-r_x sin theta + r_z cos
    /// theta, -r_x cos theta - r_z sin theta).
    pub(crate) fn velocity_of<const D: usize>(
        &self,
        origin: &Vector<D>,
        face: (Real, Real),
    ) -> Vector<D> {
        let (rx, rz) = (origin[0] - self.x, origin[D - 1] - self.z);
        let mut v = Vector::<D>::zeros();
        if rz < 0.0 {
            return v;
        }
        let (theta, rate) = self.angle(face);
        let (s, c) = theta.sin_cos();
        v[0] = rate * (-rx * s + rz * c);
        v[D - 1] = rate * (-rx * c - rz * s);
        v
    }

    /// `v` turned by the rotation that took the particle from `origin` to `position`
    /// about the hinge, the rotation of [`Self::position_of`]: with a = origin - hinge
    /// and b = position - hinge in the x-z plane, cos theta = a . b / (|a| |b|) and
    /// sin theta = (a_z b_x - a_x b_z) / (|a| |b|); unturned below the hinge (and at it).
    pub(crate) fn turned<const D: usize>(
        &self,
        origin: &Vector<D>,
        position: &Vector<D>,
        v: &Vector<D>,
    ) -> Vector<D> {
        let (ax, az) = (origin[0] - self.x, origin[D - 1] - self.z);
        let (bx, bz) = (position[0] - self.x, position[D - 1] - self.z);
        let norms = (ax * ax + az * az).sqrt() * (bx * bx + bz * bz).sqrt();
        if az < 0.0 || norms == 0.0 {
            return *v;
        }
        let (c, s) = ((ax * bx + az * bz) / norms, (az * bx - ax * bz) / norms);
        let mut turned = *v;
        turned[0] = v[0] * c + v[D - 1] * s;
        turned[D - 1] = -v[0] * s + v[D - 1] * c;
        turned
    }
}
