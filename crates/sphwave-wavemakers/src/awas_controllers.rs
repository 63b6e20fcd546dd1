//! The controller of active wave absorption (AWAS): the correction of the paddle's displacement at the still water level from the free
//! surface measured at its face (the method: [`crate::AwasPiston`]).

use crate::linear::{Paddle, height_to_stroke};
use crate::paddle_signals::{PaddleSignal, along_x};
use sphwave_boundaries::SurfaceLine;
use sphwave_core::{Error, Real, Result, Vector};

/// Where an absorbing paddle ([`crate::AwasPiston`]) stands and reads: its face at rest, the water it stands in, its gauge and its controller's time
/// constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AwasSetup {
    /// The x of the paddle's face at rest (m).
    pub face: Real,
    /// The z of the tank's floor (m).
    pub floor: Real,
    /// The still depth d (m).
    pub depth: Real,
    /// The gravity g (m/s^2).
    pub gravity: Real,
    /// The gauge's distance ahead of the moving face (m); DualSPHysics reads 5 dp
    /// ahead.
    pub gauge_offset: Real,
    /// In 3D, the y of the gauge's line (m; ignored in 2D).
    pub gauge_y: Real,
    /// The drift correction's time constant tau (s): the correction's displacement
    /// relaxes towards zero at the rate 1 / tau.
    pub drift_time: Real,
    /// When the correction starts (s).
    pub start: Real,
}

/// What the readings have built: the time of the last one, the still-water reading,
/// the correction's displacement and velocity since then, the mean of the wave coming
/// back, and the recent readings of it, which reach the face later.
#[derive(Debug, Clone, PartialEq, Default)]
struct Correction {
    time: Real,
    /// The gauge's first reading (in still water), the zero of the measured elevation;
    /// NaN until the first reading.
    still: Real,
    offset: Real,
    velocity: Real,
    /// The running mean of the returning wave, and the running mean of that: their
    /// level 2 m1 - m2 (Brown's double exponential smoothing) is removed from it.
    mean: Real,
    /// The running mean of `mean`.
    mean_of_mean: Real,
    /// The returning wave eta_m - eta_t at the gauge: (time, value), oldest first, as
    /// far back as the delay from the gauge to the face.
    history: Vec<(Real, Real)>,
}

impl Correction {
    /// The returning wave at the gauge at time `t` (linear between readings); 0 before
    /// the first.
    fn returning_at(&self, t: Real) -> Real {
        let h = &self.history;
        let Some(k) = h.iter().rposition(|&(tk, _)| tk <= t) else {
            return 0.0;
        };
        match h.get(k + 1) {
            Some(&(t1, r1)) if t1 > h[k].0 => {
                let (t0, r0) = h[k];
                r0 + (r1 - r0) * (t - t0) / (t1 - t0)
            }
            _ => h[k].1,
        }
    }
}

/// The absorbing controller of a paddle of kind `paddle`: its signal, the linear waves
/// the signal aims at, the gain, the main celerity and the correction built so far
/// ([`crate::AwasPiston`] describes the method).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct AwasController {
    signal: PaddleSignal,
    setup: AwasSetup,
    /// Each harmonic's elevation amplitude a_n (m) and wavenumber k_n (1/m).
    waves: Vec<(Real, Real)>,
    gain: Real,
    /// The main frequency's celerity omega / k (m/s).
    celerity: Real,
    correction: Correction,
}

impl AwasController {
    /// The controller of `signal` (the strokes of `paddle`), absorbing as `setup` says;
    /// the gain omega / (H/S) at the main frequency through `paddle`'s transfer
    /// function.
    ///
    /// # Errors
    /// A depth, gravity, offset or drift time that is not finite and positive, a start
    /// or floor that is not finite, or a signal with no harmonic.
    pub(crate) fn new(signal: PaddleSignal, setup: AwasSetup, paddle: Paddle) -> Result<Self> {
        for (name, v) in [
            ("depth", setup.depth),
            ("gravity", setup.gravity),
            ("gauge_offset", setup.gauge_offset),
            ("drift_time", setup.drift_time),
        ] {
            sphwave_core::require_positive(name, v)?;
        }
        for (name, v) in [
            ("face", setup.face),
            ("floor", setup.floor),
            ("start", setup.start),
            ("gauge_y", setup.gauge_y),
        ] {
            sphwave_core::require_finite(name, v)?;
        }
        let d = setup.depth;
        let waves = signal.waves(paddle, d, setup.gravity)?;
        let main = signal
            .harmonics()
            .iter()
            .zip(&waves)
            .max_by(|a, b| a.0.half_stroke.abs().total_cmp(&b.0.half_stroke.abs()))
            .ok_or(Error::InvalidParameter {
                name: "harmonics",
                value: 0.0,
                reason: "an absorbing paddle needs a signal with at least one harmonic",
            })?;
        let gain = main.0.omega / height_to_stroke(paddle, main.1.1, d);
        let celerity = main.0.omega / main.1.1;
        let correction = Correction {
            still: Real::NAN,
            ..Correction::default()
        };
        Ok(Self {
            signal,
            setup,
            waves,
            gain,
            celerity,
            correction,
        })
    }

    /// The signal.
    pub(crate) fn signal(&self) -> &PaddleSignal {
        &self.signal
    }

    /// The absorption gain G (1/s).
    pub(crate) fn gain(&self) -> Real {
        self.gain
    }

    /// The correction's displacement C now (m).
    pub(crate) fn correction(&self) -> Real {
        self.correction.offset
    }

    /// The elevation eta_t (m) the signal aims at `x` metres ahead of the face at rest,
    /// at time `t`.
    pub(crate) fn target_elevation(&self, x: Real, t: Real) -> Real {
        self.signal.elevation_of(&self.waves, x, t)
    }

    /// The face's displacement at the still water level (m) and its velocity (m/s) at
    /// `t`, from the last reading on.
    pub(crate) fn face(&self, t: Real) -> (Real, Real) {
        let (x, u) = self.signal.at(t);
        let c = &self.correction;
        (x + c.offset + c.velocity * (t - c.time), u + c.velocity)
    }

    /// The gauge's vertical line, fixed `gauge_offset` ahead of the face at rest.
    pub(crate) fn surface_line<const D: usize>(&self) -> SurfaceLine<D> {
        let s = &self.setup;
        let mut position: Vector<D> = along_x(s.face + s.gauge_offset);
        if D == 3 {
            position[1] = s.gauge_y;
        }
        SurfaceLine {
            position,
            z_min: s.floor,
            z_max: s.floor + 2.0 * s.depth,
        }
    }

    /// Takes the reading `z` (the free surface on the line; `None`: dry) after the step
    /// that ended at `t`, and sets the correction's velocity until the next one.
    pub(crate) fn read_surface(&mut self, t: Real, z: Option<Real>) {
        let x = self.setup.gauge_offset;
        let target = self.target_elevation(x, t);
        // The wave read at x (from the face at rest) reaches the face's mean place,
        // where linear theory applies the paddle's condition, x / c later.
        let tau = self.setup.drift_time;
        let delay = x.max(0.0) / self.celerity;
        let kept = (x.abs() + self.setup.gauge_offset) / self.celerity;
        let c = &mut self.correction;
        let elapsed = t - c.time;
        c.offset += c.velocity * elapsed;
        c.time = t;
        if c.still.is_nan() {
            // The first reading, less what the signal has made by then.
            c.still = z.map_or(self.setup.floor + self.setup.depth, |z| z - target);
        }
        // A dry line (never in a wave tank) reads as no wave coming back.
        let returning = z.map_or(0.0, |z| z - c.still - target);
        let alpha = (elapsed / tau).min(1.0);
        c.mean += (returning - c.mean) * alpha;
        c.mean_of_mean += (c.mean - c.mean_of_mean) * alpha;
        c.history
            .push((t, returning - (2.0 * c.mean - c.mean_of_mean)));
        let keep = c.history.iter().rposition(|&(tk, _)| tk <= t - kept);
        if let Some(k) = keep {
            c.history.drain(..k);
        }
        c.velocity = if t < self.setup.start {
            0.0
        } else {
            -self.gain * c.returning_at(t - delay) - c.offset / tau
        };
    }

    /// `[time, still, offset, velocity, mean, mean of mean, then (time, value) of each
    /// reading kept]`.
    pub(crate) fn controller_state(&self) -> Vec<Real> {
        let c = &self.correction;
        let mut state = vec![
            c.time,
            c.still,
            c.offset,
            c.velocity,
            c.mean,
            c.mean_of_mean,
        ];
        state.extend(c.history.iter().flat_map(|&(t, r)| [t, r]));
        state
    }

    /// Restores [`Self::controller_state`]'s state.
    pub(crate) fn restore_controller_state(&mut self, state: &[Real]) -> Result<()> {
        let refuse = |reason: String| Error::StateMismatch { reason };
        let [time, still, offset, velocity, mean, mean_of_mean, rest @ ..] = state else {
            return Err(refuse(format!(
                "an absorbing paddle's state is 6 values and its readings, the checkpoint gives {}",
                state.len()
            )));
        };
        if rest.len() % 2 != 0
            || !state
                .iter()
                .enumerate()
                .all(|(k, v)| k == 1 || v.is_finite())
        {
            return Err(refuse(String::from(
                "an absorbing paddle's state is not finite, or its readings are not pairs",
            )));
        }
        self.correction = Correction {
            time: *time,
            still: *still,
            offset: *offset,
            velocity: *velocity,
            mean: *mean,
            mean_of_mean: *mean_of_mean,
            history: rest.chunks_exact(2).map(|p| (p[0], p[1])).collect(),
        };
        Ok(())
    }
}
