//! Floating bodies (issue 17): conservation laws of the fluid-body coupling, and the
//! builder's checks.

use nalgebra::Vector3;
use sphwave::{SimulationBuilder, parameters::Parameters, parameters::SoundSpeed};
use sphwave_core::{BodyId, Error, ParticleKind, Particles, Real, Vector};
use sphwave_integrators::{
    BodyMass, Constraints, FloatingBody, Integrator, Symplectic, Verlet, spatial,
};

const BODY: BodyId = BodyId(1);

/// A free blob of water `n` particles a side with no walls and no gravity, swirling,
/// with a square (cube) body of `m` particles a side at its middle in place of the
/// fluid there.
fn blob_with_body<const D: usize>(n: usize, m: usize) -> (Particles<D>, Parameters) {
    let dp = 0.01;
    let mut p = Particles::<D>::new();
    let middle = Vector::<D>::from_element(0.5 * n as Real * dp);
    let body_half = 0.5 * m as Real * dp;
    let count = n.pow(D as u32);
    for k in 0..count {
        let x = Vector::<D>::from_fn(|a, _| ((k / n.pow(a as u32)) % n) as Real * dp + 0.5 * dp);
        let c = x - middle;
        let inside = c.iter().all(|&ci| ci.abs() < body_half);
        let swirl = spatial(&c).cross(&Vector3::new(0.3, 1.0, -0.2)) * 4.0;
        let v = sphwave_integrators::planar::<D>(&swirl) + Vector::<D>::from_element(0.1);
        let (kind, body, v) = if inside {
            (ParticleKind::FloatingBoundary, BODY, Vector::zeros())
        } else {
            (ParticleKind::Fluid, BodyId(0), v)
        };
        let rho = 1000.0 + 2.0 * (-(c.norm_squared()) / 0.002).exp();
        p.push(x, v, rho, 1000.0 * dp.powi(D as i32), kind, body);
    }
    let mut parameters = Parameters::new(dp);
    parameters.gravity = 0.0;
    parameters.sound_speed = SoundSpeed::Given(20.0);
    (p, parameters)
}

/// The blob's body at 700 kg/m^3, free, moving with `velocity` and turning with `omega`.
fn moving_body<const D: usize>(
    particles: &Particles<D>,
    dp: Real,
    velocity: Vector3<Real>,
    omega: Vector3<Real>,
) -> FloatingBody {
    FloatingBody::from_particles(
        particles,
        BODY,
        BodyMass::Density(700.0),
        dp,
        Constraints::free(),
    )
    .unwrap()
    .with_velocity(velocity, omega)
}

/// The momentum and the angular momentum about the point `about` of fluid plus bodies,
/// and a scale for their round-off (sum of |m v| and of |m r x v|).
fn momenta<const D: usize>(
    p: &Particles<D>,
    bodies: &[FloatingBody],
    about: &Vector3<Real>,
) -> (Vector3<Real>, Vector3<Real>, Real) {
    let (mut linear, mut angular, mut scale) = (Vector3::zeros(), Vector3::zeros(), 0.0);
    for i in (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::Fluid) {
        let mv = spatial(&p.velocity[i]) * p.mass[i];
        let r = spatial(&p.position[i]) - about;
        linear += mv;
        angular += r.cross(&mv);
        scale += mv.norm() * (1.0 + r.norm());
    }
    for b in bodies {
        let mv = b.velocity * b.mass;
        let r = b.centre - about;
        linear += mv;
        angular += r.cross(&mv) + b.angular_momentum;
        scale += mv.norm() * (1.0 + r.norm()) + b.angular_momentum.norm();
    }
    (linear, angular, scale)
}

/// 200 steps of a body in a swirling blob with no walls and no gravity: the momentum and
/// the angular momentum (about a fixed point away from the body) of fluid plus body stay
/// as they were to round-off, while the body's own change by far more.
fn exchange<const D: usize, I: Integrator<D>>(integrator: I, n: usize, m: usize) {
    let (particles, parameters) = blob_with_body::<D>(n, m);
    let body = moving_body(
        &particles,
        parameters.dp,
        Vector3::new(0.2, 0.05, -0.1),
        Vector3::new(0.5, 2.0, -1.0),
    );
    let about = Vector3::new(-0.3, 0.2, 0.7);
    let (l0, a0, scale) = momenta(&particles, std::slice::from_ref(&body), &about);
    let (body_l0, body_a0) = (body.velocity * body.mass, body.angular_momentum);
    let lo = Vector::<D>::from_element(-1.0);
    let hi = Vector::<D>::from_element(1.5);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .integrator(integrator)
        .floating(body)
        .build()
        .unwrap();
    for _ in 0..200 {
        sim.step().unwrap();
    }
    let (l1, a1, _) = momenta(&sim.state().particles, sim.bodies(), &about);
    let b = &sim.bodies()[0];
    let (body_dl, body_da) = (
        (b.velocity * b.mass - body_l0).norm(),
        (b.angular_momentum - body_a0).norm(),
    );
    eprintln!(
        "{D}D: drift of the momentum {:.3e}, of the angular momentum {:.3e} (scale {scale:.3e}); \
         the body's own change {body_dl:.3e} and {body_da:.3e}",
        (l1 - l0).norm(),
        (a1 - a0).norm()
    );
    assert!(
        (l1 - l0).norm() < 1e-12 * scale,
        "momentum drift {:e}",
        (l1 - l0).norm()
    );
    assert!(
        (a1 - a0).norm() < 1e-12 * scale,
        "angular momentum drift {:e}",
        (a1 - a0).norm()
    );
    // Not vacuous: the fluid pushed the body, by a million times the round-off.
    assert!(body_dl > 1e-6 * scale && body_da > 1e-7 * scale);
    // The particles moved with the body: the farthest one is where the pose puts it.
    let p = &sim.state().particles;
    for i in (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::FloatingBoundary) {
        let (x, v) = b.particle_motion(&sim.state().origin[i]);
        assert_eq!((p.position[i], p.velocity[i]), (x, v));
    }
}

#[test]
fn a_body_in_a_free_blob_conserves_momentum_and_angular_momentum_in_2d() {
    exchange::<2, _>(Symplectic, 24, 6);
}

#[test]
fn a_body_in_a_free_blob_conserves_momentum_and_angular_momentum_in_3d() {
    exchange::<3, _>(Symplectic, 12, 4);
}

/// Verlet's leapfrog v^(n+1) = v^(n-1) + 2 dt a^n keeps the momentum too (its angular
/// momentum is not exactly conserved: x^(n+1) is not the midpoint rule's).
#[test]
fn verlet_moves_a_floating_body_and_keeps_the_momentum() {
    let (particles, parameters) = blob_with_body::<2>(24, 6);
    let body = moving_body(
        &particles,
        parameters.dp,
        Vector3::new(0.2, 0.0, -0.1),
        Vector3::new(0.0, 2.0, 0.0),
    );
    let about = Vector3::zeros();
    let (l0, _, scale) = momenta(&particles, std::slice::from_ref(&body), &about);
    let lo = Vector::<2>::from_element(-1.0);
    let hi = Vector::<2>::from_element(1.5);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .integrator(Verlet::default())
        .floating(body)
        .build()
        .unwrap();
    for _ in 0..200 {
        sim.step().unwrap();
    }
    let (l1, _, _) = momenta(&sim.state().particles, sim.bodies(), &about);
    assert!(
        (l1 - l0).norm() < 1e-12 * scale,
        "momentum drift {:e}",
        (l1 - l0).norm()
    );
    assert!(
        sim.bodies()[0].pitch().abs() > 1e-3,
        "the body did not turn"
    );
}

/// A filled rectangle's mass properties are the continuum's: M = rho B T,
/// I_yy = M (B^2 + T^2) / 12, its centre at its middle.
#[test]
fn a_rectangle_of_particles_has_the_continuum_mass_properties() {
    let dp = 0.01;
    let (b, t) = (0.2, 0.1);
    let mut p = Particles::<2>::new();
    for i in 0..20 {
        for k in 0..10 {
            let x = Vector::<2>::new(1.0 + (i as Real + 0.5) * dp, 2.0 + (k as Real + 0.5) * dp);
            p.push(
                x,
                Vector::zeros(),
                1000.0,
                0.1,
                ParticleKind::FloatingBoundary,
                BODY,
            );
        }
    }
    let body =
        FloatingBody::from_particles(&p, BODY, BodyMass::Density(500.0), dp, Constraints::free())
            .unwrap();
    let mass = 500.0 * b * t;
    approx::assert_relative_eq!(body.mass, mass, max_relative = 1e-12);
    approx::assert_relative_eq!(
        body.inertia[(1, 1)],
        mass * (b * b + t * t) / 12.0,
        max_relative = 1e-12
    );
    approx::assert_relative_eq!(body.centre, Vector3::new(1.1, 0.0, 2.05), epsilon = 1e-12);
    // In 2D only surge, heave and pitch are free.
    assert_eq!(body.constraints.fixed_translation, [false, true, false]);
    assert_eq!(body.constraints.fixed_rotation, [true, false, true]);
}

/// The builder refuses floating particles without a body, a body without particles,
/// and a body that is both floating and prescribed.
#[test]
fn the_builder_refuses_floating_bodies_that_do_not_match_their_particles() {
    let (particles, parameters) = blob_with_body::<2>(12, 4);
    let lo = Vector::<2>::from_element(-1.0);
    let hi = Vector::<2>::from_element(1.5);
    let body = || {
        FloatingBody::from_particles(
            &particles,
            BODY,
            BodyMass::Density(700.0),
            0.01,
            Constraints::free(),
        )
        .unwrap()
    };
    let reason = |r: Result<_, Error>| match r {
        Err(Error::InvalidParameter { reason, .. }) => reason,
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("accepted"),
    };
    let build = |b: SimulationBuilder<2>| b.build().map(|_| ());
    let plain = || SimulationBuilder::new(particles.clone(), parameters, lo, hi);
    assert!(reason(build(plain())).contains("not declared floating"));
    let mut other = body();
    other.body = BodyId(7);
    assert!(
        reason(build(plain().floating(body()).floating(other)))
            .contains("no floating boundary particle")
    );
    assert!(reason(build(plain().floating(body()).floating(body()))).contains("twice"));
    assert!(
        reason(build(plain().floating(body()).periodic_axes([true, false]))).contains("periodic")
    );
    assert!(build(plain().floating(body())).is_ok());
}
