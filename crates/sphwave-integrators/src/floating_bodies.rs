//! Floating bodies: rigid bodies of boundary particles moved by the fluid's force.
//!
//! A floating body is a set of boundary particles ([`ParticleKind::FloatingBoundary`])
//! that moves rigidly. Each stage, the fluid's force and moment on it are summed over its
//! particles, F = sum_k m_k a_k and T = sum_k (x_k - X) x m_k a_k, where a_k is the force
//! per unit mass of the fluid on particle k (the pair terms from its fluid neighbours,
//! `State::acceleration`); gravity M g acts at the centre X. The rigid motion follows
//! Newton's and Euler's equations (Goldstein, Classical Mechanics, 3rd ed., sec. 5.5):
//!
//! M dV/dt = F + M g,  dL/dt = T,  omega = I_w^-1 L,  I_w = R I R^T,
//!
//! with L the angular momentum about the centre in the world frame, I the inertia tensor
//! about the centre in the body's initial frame and R its rotation (a unit quaternion).
//! This is the "SPH rigid" coupling of Monaghan et al. (2003, J. Waterway Port Coastal
//! Ocean Eng. 129(6)) and Canelas et al. (2015, Int. J. Numer. Meth. Fluids 78, eq. 9-12)
//! that DualSPHysics uses. The particles then move rigidly:
//! x_k = X + R (x_k^0 - X^0), v_k = V + omega x (x_k - X).
//!
//! Positions, forces and moments are held in three components in 2D too: the x-z plane
//! is embedded as (x, 0, z), and a 2D body turns about the y axis only (its angle is the
//! rotation about +y, right-handed: from z towards x).
//!
//! Since the pair terms are antisymmetric and central, the force on a body is minus the
//! force it exerts on the fluid, so the momentum and the angular momentum of fluid plus
//! bodies are conserved by the symplectic scheme to round-off (tested in
//! `crates/sphwave/tests/floating/bodies.rs`).

use crate::State;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use sphwave_core::{BodyId, Error, ParticleKind, Particles, Real, Result, Vector};
use std::ops::Range;

/// The point or vector `v` of D dimensions in three components: (x, 0, z) in 2D.
pub fn spatial<const D: usize>(v: &Vector<D>) -> Vector3<Real> {
    if D == 2 {
        Vector3::new(v[0], 0.0, v[1])
    } else {
        Vector3::new(v[0], v[1], v[2])
    }
}

/// The D components of a three-component `v`: (x, z) in 2D, dropping y.
pub fn planar<const D: usize>(v: &Vector3<Real>) -> Vector<D> {
    if D == 2 {
        Vector::<D>::from_fn(|a, _| if a == 0 { v.x } else { v.z })
    } else {
        Vector::<D>::from_fn(|a, _| v[a])
    }
}

/// Which of a body's six degrees of freedom are held fixed: translation along and
/// rotation about the world's x, y and z axes. In 2D the out-of-plane ones (translation
/// along y, rotation about x and z) are always fixed, whatever is set here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Constraints {
    /// Translation along x, y, z held fixed.
    pub fixed_translation: [bool; 3],
    /// Rotation about x, y, z held fixed.
    pub fixed_rotation: [bool; 3],
}

impl Constraints {
    /// A free body: six degrees of freedom in 3D, three (surge, heave, pitch) in 2D.
    pub fn free() -> Self {
        Self::default()
    }

    /// Heave only: the body moves along z and nothing else.
    pub fn heave_only() -> Self {
        Self {
            fixed_translation: [true, true, false],
            fixed_rotation: [true; 3],
        }
    }

    /// Heave and pitch: along z and about y only.
    pub fn heave_and_pitch() -> Self {
        Self {
            fixed_translation: [true, true, false],
            fixed_rotation: [true, false, true],
        }
    }

    /// These constraints with the out-of-plane freedoms of a `D`-dimensional body fixed.
    fn in_dimension<const D: usize>(mut self) -> Self {
        if D == 2 {
            self.fixed_translation[1] = true;
            self.fixed_rotation[0] = true;
            self.fixed_rotation[2] = true;
        }
        self
    }

    fn free_translation(&self) -> Vector3<Real> {
        Vector3::from_fn(|a, _| if self.fixed_translation[a] { 0.0 } else { 1.0 })
    }

    fn free_rotation(&self) -> Vector3<Real> {
        Vector3::from_fn(|a, _| if self.fixed_rotation[a] { 0.0 } else { 1.0 })
    }
}

/// How a floating body's mass is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyMass {
    /// The total mass (kg; in 2D, kg per metre of span).
    Mass(Real),
    /// The body's density (kg/m^3): the mass is this times the particles' volume,
    /// N dp^D (each particle stands for one lattice cell, as in DualSPHysics's
    /// `rhopbody`).
    Density(Real),
}

/// The rigid state at the start of a step, which the integrators' corrector goes back
/// to.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct Stash {
    centre: Vector3<Real>,
    velocity: Vector3<Real>,
    orientation: UnitQuaternion<Real>,
    angular_momentum: Vector3<Real>,
}

/// A floating rigid body: its mass properties, constraints and rigid state.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FloatingBody {
    /// The body whose [`ParticleKind::FloatingBoundary`] particles move with it.
    pub body: BodyId,
    /// The mass M (kg; in 2D, kg per metre of span).
    pub mass: Real,
    /// The inertia tensor about the centre of mass, in the body's initial orientation
    /// (kg m^2; in 2D per metre of span, of which only I_yy acts).
    pub inertia: Matrix3<Real>,
    /// The fixed degrees of freedom.
    pub constraints: Constraints,
    /// The centre of mass at the start, X^0 (m), about which the particles' initial
    /// positions are taken.
    pub initial_centre: Vector3<Real>,
    /// The centre of mass X (m).
    pub centre: Vector3<Real>,
    /// The velocity of the centre V (m/s).
    pub velocity: Vector3<Real>,
    /// The rotation R from the initial orientation.
    pub orientation: UnitQuaternion<Real>,
    /// The angular momentum about the centre in the world frame, L = I_w omega (kg m^2/s).
    pub angular_momentum: Vector3<Real>,
    /// The fluid's force at the last evaluation (N; pressure and viscosity, without the
    /// body's weight).
    pub force: Vector3<Real>,
    /// The acceleration of gravity at the last evaluation (m/s^2).
    pub gravity: Vector3<Real>,
    /// The fluid's moment about the centre at the last evaluation (N m).
    pub moment: Vector3<Real>,
    stash: Stash,
}

impl FloatingBody {
    /// A body at rest with the given mass properties; `centre` is its centre of mass.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a mass that is not positive and finite, or an
    /// inertia tensor that is not symmetric, finite and positive definite on the free
    /// rotations.
    pub fn new<const D: usize>(
        body: BodyId,
        mass: Real,
        centre: Vector<D>,
        inertia: Matrix3<Real>,
        constraints: Constraints,
    ) -> Result<Self> {
        sphwave_core::require_positive("floating body mass", mass)?;
        let constraints = constraints.in_dimension::<D>();
        let symmetric = (inertia - inertia.transpose()).abs().max() <= 1e-12 * inertia.abs().max();
        let free = constraints.free_rotation();
        let positive = (0..3).all(|a| free[a] == 0.0 || inertia[(a, a)] > 0.0);
        if !(inertia.iter().all(|c| c.is_finite()) && symmetric && positive) {
            return Err(Error::InvalidParameter {
                name: "floating body inertia",
                value: inertia.max(),
                reason: "the inertia tensor must be finite, symmetric and positive on the free rotations",
            });
        }
        let centre = spatial(&centre);
        let stash = Stash {
            centre,
            velocity: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
            angular_momentum: Vector3::zeros(),
        };
        Ok(Self {
            body,
            mass,
            inertia,
            constraints,
            initial_centre: centre,
            centre,
            velocity: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
            angular_momentum: Vector3::zeros(),
            force: Vector3::zeros(),
            gravity: Vector3::zeros(),
            moment: Vector3::zeros(),
            stash,
        })
    }

    /// The body made of the `body` particles of `particles`, each standing for one
    /// lattice cell of side `dp`: its centre is their mean position, its mass from
    /// `mass`, and its inertia the sum of the cells' (each a square or cube of side dp
    /// and mass M / N: its own dp^2 / 12 per axis across it, plus M / N r^2 by the
    /// parallel-axis theorem), so a filled rectangle's is the continuum's exactly.
    ///
    /// ```
    /// use sphwave_core::{BodyId, ParticleKind, Particles, Vector2};
    /// use sphwave_integrators::{BodyMass, Constraints, FloatingBody};
    ///
    /// // A box 0.2 m x 0.1 m of lattice cells (dp = 0.05 m) at half the water's density.
    /// let mut p = Particles::<2>::new();
    /// for k in 0..8 {
    ///     let x = Vector2::new(0.025 + 0.05 * (k % 4) as f64, 0.025 + 0.05 * (k / 4) as f64);
    ///     p.push(x, Vector2::zeros(), 1000.0, 2.5, ParticleKind::FloatingBoundary, BodyId(1));
    /// }
    /// let body = FloatingBody::from_particles(
    ///     &p, BodyId(1), BodyMass::Density(500.0), 0.05, Constraints::free(),
    /// )?;
    /// assert!((body.mass - 500.0 * 0.2 * 0.1).abs() < 1e-12);
    /// // The continuum's I_yy = M (B^2 + H^2) / 12 about the middle.
    /// assert!((body.inertia[(1, 1)] - body.mass * (0.04 + 0.01) / 12.0).abs() < 1e-12);
    /// assert!((body.centre - nalgebra::Vector3::new(0.1, 0.0, 0.05)).norm() < 1e-12);
    /// // At rest, a particle moves with it: x = X + R (x0 - X0), v = V + omega x r.
    /// let moving = body.with_velocity(nalgebra::Vector3::new(0.5, 0.0, 0.0), nalgebra::Vector3::new(0.0, 2.0, 0.0));
    /// let (x, v) = moving.particle_motion(&Vector2::new(0.2, 0.05));
    /// assert_eq!(x, Vector2::new(0.2, 0.05));
    /// // omega = 2 rad/s about +y at r = (0.1, 0, 0): omega x r = (0, 0, -0.2).
    /// assert!((v - Vector2::new(0.5, -0.2)).norm() < 1e-12);
    /// # Ok::<(), sphwave_core::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if `body` has no particles, or for a mass or density
    /// that is not positive and finite.
    pub fn from_particles<const D: usize>(
        particles: &Particles<D>,
        body: BodyId,
        mass: BodyMass,
        dp: Real,
        constraints: Constraints,
    ) -> Result<Self> {
        sphwave_core::require_positive("dp", dp)?;
        let members: Vec<Vector3<Real>> = (0..particles.len())
            .filter(|&i| particles.body[i] == body)
            .map(|i| spatial(&particles.position[i]))
            .collect();
        if members.is_empty() {
            return Err(Error::InvalidParameter {
                name: "floating body",
                value: body.0 as Real,
                reason: "no particle belongs to this body",
            });
        }
        let n = members.len() as Real;
        let mass = match mass {
            BodyMass::Mass(m) => m,
            BodyMass::Density(rho) => rho * n * dp.powi(D as i32),
        };
        sphwave_core::require_positive("floating body mass", mass)?;
        let centre = members.iter().sum::<Vector3<Real>>() / n;
        let cell = mass / n;
        // A cell's own inertia: dp^2 / 12 for each of its extents across the axis (in
        // 2D the cell has no extent along y).
        let extent = Vector3::from_fn(|a, _| if D == 2 && a == 1 { 0.0 } else { 1.0 });
        let own = Matrix3::from_fn(|a, b| {
            if a == b {
                cell * dp * dp / 12.0 * (extent.sum() - extent[a])
            } else {
                0.0
            }
        });
        let mut inertia = Matrix3::zeros();
        for x in &members {
            let r = x - centre;
            inertia += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * cell + own;
        }
        Self::new::<D>(body, mass, planar::<D>(&centre), inertia, constraints)
    }

    /// The same body with its centre of mass at `centre` (a body whose mass is not
    /// spread as its particles are) and, unless [`Self::with_inertia`] follows, its
    /// inertia moved there by the parallel-axis theorem, I + M (|d|^2 1 - d d^T) with d
    /// the shift.
    pub fn with_centre<const D: usize>(mut self, centre: Vector<D>) -> Self {
        let centre = spatial(&centre);
        let d = centre - self.centre;
        self.inertia += (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * self.mass;
        self.initial_centre = centre;
        self.centre = centre;
        self.stash.centre = centre;
        self
    }

    /// The same body with the inertia tensor `inertia` about its centre (kg m^2).
    ///
    /// # Errors
    /// As [`Self::new`]'s.
    pub fn with_inertia<const D: usize>(self, inertia: Matrix3<Real>) -> Result<Self> {
        let moving = (self.velocity, self.angular_velocity());
        let body = Self::new::<D>(
            self.body,
            self.mass,
            planar::<D>(&self.centre),
            inertia,
            self.constraints,
        )?;
        Ok(body.with_velocity(moving.0, moving.1))
    }

    /// The same body moving with centre velocity `velocity` (its fixed components
    /// dropped) and angular velocity `omega` about the world's axes (likewise).
    pub fn with_velocity(mut self, velocity: Vector3<Real>, omega: Vector3<Real>) -> Self {
        self.velocity = velocity.component_mul(&self.constraints.free_translation());
        let omega = omega.component_mul(&self.constraints.free_rotation());
        self.angular_momentum = self.world_inertia() * omega;
        self
    }

    /// The inertia tensor in the world frame, I_w = R I R^T.
    pub fn world_inertia(&self) -> Matrix3<Real> {
        let r = self.orientation.to_rotation_matrix();
        r.matrix() * self.inertia * r.matrix().transpose()
    }

    /// The angular velocity omega about the world's axes: I_w omega = L on the free
    /// rotations, zero on the fixed ones.
    pub fn angular_velocity(&self) -> Vector3<Real> {
        self.angular_velocity_for(&self.angular_momentum)
    }

    fn angular_velocity_for(&self, momentum: &Vector3<Real>) -> Vector3<Real> {
        let free = self.constraints.free_rotation();
        if free == Vector3::zeros() {
            return Vector3::zeros();
        }
        // The free block of I_w, with ones on the fixed diagonal, so that its inverse is
        // the free block's inverse there and zero coupling elsewhere.
        let iw = self.world_inertia();
        let reduced = Matrix3::from_fn(|a, b| {
            if free[a] * free[b] == 1.0 {
                iw[(a, b)]
            } else if a == b {
                1.0
            } else {
                0.0
            }
        });
        let inverse = reduced.try_inverse().unwrap_or_else(Matrix3::zeros);
        (inverse * momentum.component_mul(&free)).component_mul(&free)
    }

    /// The acceleration of the centre, P (F / M + g), with P zero on the fixed
    /// translations.
    pub fn acceleration(&self) -> Vector3<Real> {
        (self.force / self.mass + self.gravity).component_mul(&self.constraints.free_translation())
    }

    /// The angular acceleration from Euler's equations in the world frame,
    /// d omega/dt = I_w^-1 (T - omega x I_w omega), on the free rotations.
    pub fn angular_acceleration(&self) -> Vector3<Real> {
        let omega = self.angular_velocity();
        let gyroscopic = omega.cross(&(self.world_inertia() * omega));
        self.angular_velocity_for(&(self.moment - gyroscopic))
    }

    /// The position and velocity of a particle of this body whose initial position was
    /// `origin`: x = X + R (x^0 - X^0), v = V + omega x (x - X).
    pub fn particle_motion<const D: usize>(&self, origin: &Vector<D>) -> (Vector<D>, Vector<D>) {
        let r = self.orientation * (spatial(origin) - self.initial_centre);
        let v = self.velocity + self.angular_velocity().cross(&r);
        (planar(&(self.centre + r)), planar(&v))
    }

    /// The rotation of a vector fixed in the body (a boundary particle's normal or ghost
    /// offset) from its initial direction.
    pub fn rotate<const D: usize>(&self, v: &Vector<D>) -> Vector<D> {
        planar(&(self.orientation * spatial(v)))
    }

    /// The rotation angle about the y axis (rad), the pitch of a 2D body: 2 atan2(q_y,
    /// q_w) of its quaternion, exact while it turns about y alone.
    pub fn pitch(&self) -> Real {
        let q = self.orientation.quaternion();
        2.0 * q.j.atan2(q.w)
    }

    /// The kinetic energy, M |V|^2 / 2 + omega . L / 2 (J, or J/m in 2D).
    pub fn kinetic_energy(&self) -> Real {
        0.5 * self.mass * self.velocity.norm_squared()
            + 0.5 * self.angular_velocity().dot(&self.angular_momentum)
    }
}

/// The index of `body` among `bodies`.
fn index_of(bodies: &[FloatingBody], body: BodyId) -> Option<usize> {
    bodies.iter().position(|b| b.body == body)
}

/// One floating boundary particle's part in its body's load: its body, m_i a_i from
/// the current rates, and its position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyLoad<const D: usize> {
    /// The body the particle belongs to.
    pub body: BodyId,
    /// m_i a_i (N, or N/m in 2D).
    pub force: Vector<D>,
    /// The particle's position (m).
    pub position: Vector<D>,
}

/// The [`BodyLoad`]s of the floating boundary particles among `rows` of `state`, in
/// particle order (none when the state has no floating body).
pub fn body_loads<const D: usize>(state: &State<D>, rows: Range<usize>) -> Vec<BodyLoad<D>> {
    if state.bodies.is_empty() {
        return Vec::new();
    }
    let p = &state.particles;
    rows.filter(|&i| p.kind[i] == ParticleKind::FloatingBoundary)
        .map(|i| BodyLoad {
            body: p.body[i],
            force: state.acceleration[i] * p.mass[i],
            position: p.position[i],
        })
        .collect()
}

/// Sums the fluid's force and moment on every floating body from `loads` (every
/// floating boundary particle's [`BodyLoad`] of the run, in particle order), adds
/// gravity, stores them in the bodies, and returns the largest acceleration of a body's
/// particle, |A| + |d omega/dt| r + |omega|^2 r with r the farthest particle's distance
/// from the centre, for the time step.
pub(crate) fn apply_loads<const D: usize>(
    state: &mut State<D>,
    loads: &[BodyLoad<D>],
    gravity: &Vector<D>,
) -> Real {
    if state.bodies.is_empty() {
        return 0.0;
    }
    let count = state.bodies.len();
    let mut force = vec![Vector3::zeros(); count];
    let mut moment = vec![Vector3::zeros(); count];
    let mut reach: Vec<Real> = vec![0.0; count];
    for load in loads {
        let Some(b) = index_of(&state.bodies, load.body) else {
            continue;
        };
        let f = spatial(&load.force);
        let r = spatial(&load.position) - state.bodies[b].centre;
        force[b] += f;
        moment[b] += r.cross(&f);
        reach[b] = reach[b].max(r.norm());
    }
    let g = spatial(gravity);
    let mut largest: Real = 0.0;
    for (b, body) in state.bodies.iter_mut().enumerate() {
        body.force = force[b];
        body.gravity = g;
        body.moment = moment[b];
        let omega = body.angular_velocity();
        let a = body.acceleration().norm()
            + (body.angular_acceleration().norm() + omega.norm_squared()) * reach[b];
        largest = largest.max(a);
    }
    largest
}

/// The exponential map: the rotation by the rotation vector `theta` (rad) applied after
/// `q`.
fn turned(q: &UnitQuaternion<Real>, theta: Vector3<Real>) -> UnitQuaternion<Real> {
    UnitQuaternion::from_scaled_axis(theta) * q
}

/// The symplectic scheme's predictor for the bodies (Leimkuhler et al. 1996, as the
/// fluid's): X^(n+1/2) = X^n + dt/2 V^n, V^(n+1/2) = V^n + dt/2 A^n,
/// L^(n+1/2) = L^n + dt/2 T^n, R^(n+1/2) = exp(dt/2 omega^n) R^n.
pub(crate) fn predict(bodies: &mut [FloatingBody], half: Real) {
    for b in bodies {
        b.stash = Stash {
            centre: b.centre,
            velocity: b.velocity,
            orientation: b.orientation,
            angular_momentum: b.angular_momentum,
        };
        let (a, omega) = (b.acceleration(), b.angular_velocity());
        b.centre += b.velocity * half;
        b.velocity += a * half;
        b.angular_momentum += b.moment * half;
        b.orientation = turned(&b.orientation, omega * half);
    }
}

/// The symplectic scheme's corrector for the bodies, from the loads at the half step:
/// V^(n+1) = V^n + dt A, X^(n+1) = X^n + dt (V^n + V^(n+1)) / 2, L^(n+1) = L^n + dt T,
/// R^(n+1) = exp(dt omega-bar) R^n with omega-bar = I_w^-1 (L^n + L^(n+1)) / 2 at
/// R^(n+1/2) (in 2D, where I_w is constant, the mean of omega^n and omega^(n+1), as the
/// fluid's positions).
pub(crate) fn correct(bodies: &mut [FloatingBody], dt: Real) {
    for b in bodies {
        let s = b.stash;
        let a = b.acceleration();
        b.velocity = s.velocity + a * dt;
        b.centre = s.centre + (s.velocity + b.velocity) * (0.5 * dt);
        b.angular_momentum = s.angular_momentum + b.moment * dt;
        let mean = b.angular_velocity_for(&((s.angular_momentum + b.angular_momentum) * 0.5));
        b.orientation = turned(&s.orientation, mean * dt);
    }
}

/// Monaghan's Verlet step for the bodies, as the fluid's: X^(n+1) = X^n + dt V^n +
/// dt^2/2 A^n; V^(n+1) = V^(n-1) + 2 dt A^n and L^(n+1) = L^(n-1) + 2 dt T^n (or, on an
/// Euler step, V^n + dt A^n and L^n + dt T^n); R^(n+1) = exp(dt omega^n + dt^2/2
/// d omega/dt) R^n.
pub(crate) fn verlet_step(bodies: &mut [FloatingBody], dt: Real, euler: bool) {
    for b in bodies {
        let (a, omega, alpha) = (
            b.acceleration(),
            b.angular_velocity(),
            b.angular_acceleration(),
        );
        let (v_prev, l_prev) = if euler {
            (b.velocity, b.angular_momentum)
        } else {
            (b.stash.velocity, b.stash.angular_momentum)
        };
        let step = if euler { dt } else { 2.0 * dt };
        b.stash.velocity = b.velocity;
        b.stash.angular_momentum = b.angular_momentum;
        b.centre += b.velocity * dt + a * (0.5 * dt * dt);
        b.velocity = v_prev + a * step;
        b.angular_momentum = l_prev + b.moment * step;
        b.orientation = turned(&b.orientation, omega * dt + alpha * (0.5 * dt * dt));
    }
}

/// Moves every floating body's particles rigidly with it ([`FloatingBody::particle_motion`]).
pub(crate) fn place<const D: usize>(state: &mut State<D>) {
    if state.bodies.is_empty() {
        return;
    }
    let p = &mut state.particles;
    for i in 0..p.len() {
        if p.kind[i] != ParticleKind::FloatingBoundary {
            continue;
        }
        if let Some(b) = index_of(&state.bodies, p.body[i]) {
            let (x, v) = state.bodies[b].particle_motion(&state.origin[i]);
            p.position[i] = x;
            p.velocity[i] = v;
        }
    }
}
