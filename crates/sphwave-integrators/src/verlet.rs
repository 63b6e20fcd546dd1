//! Monaghan's Verlet scheme.

use crate::floating_bodies::{apply_loads, place, verlet_step};
use crate::{Integrator, State, StepInfo, System, TimeStepControl};
use rayon::prelude::*;
use sphwave_core::{ParticleKind, Result};

const CHUNK: usize = 1024;

/// The Verlet scheme of Monaghan (1989) as in DualSPHysics (Crespo et al. 2015, sec. 3.4):
///
/// x^(n+1) = x^n + dt v^n + dt^2 a^n / 2, v^(n+1) = v^(n-1) + 2 dt a^n,
/// rho^(n+1) = rho^(n-1) + 2 dt D^n,
///
/// and, every `euler_every` steps (40 by default) and on the first step, the Euler step
/// v^(n+1) = v^n + dt a^n, rho^(n+1) = rho^n + dt D^n, which keeps the odd and even steps
/// from decoupling. One rate evaluation per step. Floating bodies take the same steps
/// ([`crate::FloatingBody`]).
#[derive(Debug, Clone, Copy)]
pub struct Verlet {
    /// How often the Euler step is taken.
    pub euler_every: u64,
    steps_since_euler: u64,
    started: bool,
}

impl Default for Verlet {
    fn default() -> Self {
        Self::new(40)
    }
}

impl Verlet {
    /// The scheme with an Euler step every `euler_every` steps (at least 1).
    pub fn new(euler_every: u64) -> Self {
        Self {
            euler_every: euler_every.max(1),
            steps_since_euler: 0,
            started: false,
        }
    }
}

impl<const D: usize> Integrator<D> for Verlet {
    fn step<S: System<D>>(
        &mut self,
        state: &mut State<D>,
        system: &mut S,
        control: &TimeStepControl,
    ) -> Result<StepInfo> {
        let gravity = system.gravity();
        let mut rates = system.evaluate(state)?;
        let loads = system.body_loads(state)?;
        let body_acceleration = apply_loads(state, &loads, &gravity);
        rates.max_acceleration = rates.max_acceleration.max(body_acceleration);
        let (dt, clamped) = control.dt(&rates);
        let t = state.time;
        self.steps_since_euler += 1;
        let euler = !self.started || self.steps_since_euler >= self.euler_every;
        if euler {
            self.steps_since_euler = 0;
        }
        self.started = true;
        let p = &mut state.particles;
        p.position
            .par_iter_mut()
            .zip(p.velocity.par_iter_mut())
            .zip(p.density.par_iter_mut())
            .zip(p.kind.par_iter())
            .zip(
                state
                    .acceleration
                    .par_iter()
                    .zip(state.density_rate.par_iter()),
            )
            .zip(
                state
                    .stash_velocity
                    .par_iter_mut()
                    .zip(state.stash_density.par_iter_mut()),
            )
            .with_min_len(CHUNK)
            .for_each(|(((((x, v), rho), kind), (a, d)), (v_prev, rho_prev))| {
                let rho_new = if euler {
                    *rho + dt * d
                } else {
                    *rho_prev + 2.0 * dt * d
                };
                *rho_prev = *rho;
                *rho = rho_new;
                if *kind == ParticleKind::Fluid {
                    let v_new = if euler {
                        *v + a * dt
                    } else {
                        *v_prev + a * (2.0 * dt)
                    };
                    *x += *v * dt + a * (0.5 * dt * dt);
                    *v_prev = *v;
                    *v = v_new;
                }
            });
        verlet_step(&mut state.bodies, dt, euler);
        system.prescribe(state, t + dt);
        place(state);
        system.constrain(state);
        state.time = t + dt;
        state.step += 1;
        Ok(StepInfo { dt, clamped })
    }

    fn evaluations_per_step(&self) -> usize {
        1
    }
}
