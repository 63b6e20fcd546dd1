//! The symplectic position-Verlet scheme.

use crate::floating_bodies::{apply_loads, correct, place, predict};
use crate::{Integrator, State, StepInfo, System, TimeStepControl};
use rayon::prelude::*;
use sphwave_core::{ParticleKind, Result};

const CHUNK: usize = 1024;

/// The second-order symplectic scheme of Leimkuhler, Reich & Skeel (1996), as used by
/// DualSPHysics (Crespo et al. 2015, Comput. Phys. Commun. 187, sec. 3.4) and the paper.
///
/// Predictor, from the rates a^n, D^n = (drho/dt)^n at time t:
/// x^(n+1/2) = x^n + dt/2 v^n, v^(n+1/2) = v^n + dt/2 a^n, rho^(n+1/2) = rho^n + dt/2 D^n.
///
/// Corrector, from the rates at the half step:
/// v^(n+1) = v^n + dt a^(n+1/2), x^(n+1) = x^n + dt (v^n + v^(n+1)) / 2,
/// rho^(n+1) = rho^n (2 - e) / (2 + e) with e = -D^(n+1/2) dt / rho^(n+1/2).
///
/// Boundary particles take only the density updates; moving ones follow their
/// prescribed motion at t + dt/2 and t + dt, floating ones their body, which takes the
/// same predictor and corrector ([`crate::FloatingBody`]). The time step comes from the
/// rates at t, the bodies' accelerations included.
#[derive(Debug, Clone, Copy, Default)]
pub struct Symplectic;

impl<const D: usize> Integrator<D> for Symplectic {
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
        let half = 0.5 * dt;

        // Predictor.
        {
            let p = &mut state.particles;
            let (acc, drho) = (&state.acceleration, &state.density_rate);
            state.stash_position.copy_from_slice(&p.position);
            state.stash_velocity.copy_from_slice(&p.velocity);
            state.stash_density.copy_from_slice(&p.density);
            p.position
                .par_iter_mut()
                .zip(p.velocity.par_iter_mut())
                .zip(p.density.par_iter_mut())
                .zip(p.kind.par_iter())
                .zip(acc.par_iter().zip(drho.par_iter()))
                .with_min_len(CHUNK)
                .for_each(|((((x, v), rho), kind), (a, d))| {
                    *rho += half * d;
                    if *kind == ParticleKind::Fluid {
                        *x += *v * half;
                        *v += a * half;
                    }
                });
        }
        predict(&mut state.bodies, half);
        system.prescribe(state, t + half);
        place(state);
        system.constrain(state);

        // Corrector.
        system.evaluate(state)?;
        let loads = system.body_loads(state)?;
        apply_loads(state, &loads, &gravity);
        {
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
                        .stash_position
                        .par_iter()
                        .zip(state.stash_velocity.par_iter())
                        .zip(state.stash_density.par_iter()),
                )
                .with_min_len(CHUNK)
                .for_each(|(((((x, v), rho), kind), (a, d)), ((x0, v0), rho0))| {
                    let e = -d * dt / *rho;
                    *rho = rho0 * (2.0 - e) / (2.0 + e);
                    if *kind == ParticleKind::Fluid {
                        let v_new = v0 + a * dt;
                        *x = x0 + (v0 + v_new) * half;
                        *v = v_new;
                    }
                });
        }
        correct(&mut state.bodies, dt);
        system.prescribe(state, t + dt);
        place(state);
        system.constrain(state);

        state.time = t + dt;
        state.step += 1;
        Ok(StepInfo { dt, clamped })
    }

    fn evaluations_per_step(&self) -> usize {
        2
    }
}
