//! The integrators against problems with exact solutions: a harmonic oscillator
//! (x'' = -omega^2 x) and exponential density decay (rho' = -k rho).

use sphwave_core::{BodyId, ParticleKind, Particles, Real, Result, Vector2};
use sphwave_integrators::{Integrator, Rates, State, Symplectic, System, TimeStepControl, Verlet};
use std::f64::consts::PI;

const OMEGA: Real = 2.0 * PI;
const DECAY: Real = 0.7;

struct Oscillator {
    evaluations: usize,
}

impl System<2> for Oscillator {
    fn evaluate(&mut self, state: &mut State<2>) -> Result<Rates> {
        self.evaluations += 1;
        for i in 0..state.len() {
            state.acceleration[i] = -OMEGA * OMEGA * state.particles.position[i];
            state.density_rate[i] = -DECAY * state.particles.density[i];
        }
        Ok(Rates::default())
    }
    fn prescribe(&self, _state: &mut State<2>, _t: Real) {}
    fn constrain(&self, _state: &mut State<2>) {}
}

fn one_particle() -> State<2> {
    let mut p = Particles::<2>::new();
    p.push(
        Vector2::new(1.0, 0.0),
        Vector2::new(0.0, 0.0),
        1000.0,
        1.0,
        ParticleKind::Fluid,
        BodyId(0),
    );
    State::new(p)
}

/// Runs to t = `periods` periods with a fixed step; returns (position error, energy
/// error, density error, evaluations).
fn run<I: Integrator<2>>(mut integrator: I, dt: Real, periods: Real) -> (Real, Real, Real, usize) {
    let mut state = one_particle();
    let mut system = Oscillator { evaluations: 0 };
    let mut control = TimeStepControl::new(1.0, 1.0).unwrap();
    control.fixed = Some(dt);
    let steps = (periods / dt).round() as usize;
    for _ in 0..steps {
        integrator.step(&mut state, &mut system, &control).unwrap();
    }
    let t = state.time;
    let x = state.particles.position[0];
    let v = state.particles.velocity[0];
    let exact = Vector2::new((OMEGA * t).cos(), 0.0);
    let energy = 0.5 * v.norm_squared() + 0.5 * OMEGA * OMEGA * x.norm_squared();
    let energy0 = 0.5 * OMEGA * OMEGA;
    let rho_exact = 1000.0 * (-DECAY * t).exp();
    (
        (x - exact).norm(),
        (energy / energy0 - 1.0).abs(),
        (state.particles.density[0] / rho_exact - 1.0).abs(),
        system.evaluations,
    )
}

#[test]
fn symplectic_is_second_order_and_keeps_energy() {
    // At 1.25 periods, where x = cos(omega t) is most sensitive to a phase error.
    let (e1, _, r1, evals) = run(Symplectic, 1e-3, 1.25);
    let (e2, _, r2, _) = run(Symplectic, 5e-4, 1.25);
    assert_eq!(evals, 2500, "two rate evaluations per step");
    let order = (e1 / e2).log2();
    assert!(
        (order - 2.0).abs() < 0.15,
        "position order {order} ({e1}, {e2})"
    );
    let density_order = (r1 / r2).log2();
    assert!(
        (density_order - 2.0).abs() < 0.15,
        "density order {density_order}"
    );
    // Bounded energy error over 200 periods: no secular drift for a symplectic scheme.
    let (_, energy_long, _, _) = run(Symplectic, 1e-2, 200.0);
    let (_, energy_short, _, _) = run(Symplectic, 1e-2, 2.0);
    assert!(
        energy_long < 3e-3,
        "energy error after 200 periods {energy_long}"
    );
    assert!(
        energy_long < 2.0 * energy_short.max(1e-3),
        "energy drifts: {energy_short} -> {energy_long}"
    );
}

#[test]
fn verlet_converges_and_evaluates_once_per_step() {
    let (e1, _, r1, evals) = run(Verlet::default(), 1e-3, 1.25);
    let (e2, _, r2, _) = run(Verlet::default(), 5e-4, 1.25);
    assert_eq!(evals, 1250);
    assert!(e1 < 1e-2 && e2 < e1 / 1.8, "Verlet errors {e1}, {e2}");
    assert!(
        r1 < 1e-3 && r2 < r1 / 1.8,
        "Verlet density errors {r1}, {r2}"
    );
}

#[test]
fn time_step_follows_monaghan_kos() {
    let control = TimeStepControl::new(0.01, 20.0).unwrap();
    let rates = Rates {
        max_acceleration: 100.0,
        max_convective: 5.0,
    };
    let (dt, clamped) = control.dt(&rates);
    let expected = 0.2 * (0.01f64 / 100.0).sqrt().min(0.01 / (20.0 + 5.0));
    approx::assert_relative_eq!(dt, expected, max_relative = 1e-14);
    assert!(!clamped);
    // A violent acceleration collapses the step: it is held at 0.05 h / c0 and reported.
    let (dt, clamped) = control.dt(&Rates {
        max_acceleration: 1e12,
        max_convective: 0.0,
    });
    approx::assert_relative_eq!(dt, 0.05 * 0.01 / 20.0);
    assert!(clamped);
    let (_, clamped) = control.dt(&Rates {
        max_acceleration: Real::NAN,
        max_convective: 0.0,
    });
    assert!(clamped);
    assert!(control.with_cfl(1.5).is_err());
    assert!(TimeStepControl::new(0.0, 20.0).is_err());
}
