//! Floating boxes in a 2D tank of still water (issue 17's checks): Archimedes'
//! equilibrium draft, free heave decay against potential theory's added mass and
//! damping, and the return upright (or capsize) of a heeled box by the sign of its
//! metacentric height.

use nalgebra::Rotation2;
use sphwave::boundary_models::{BoundaryVelocity, English2022Mdbc};
use sphwave::communicators::{Communicator, InProcessRanks};
use sphwave::parameters::SoundSpeed;
use sphwave::{SimulationBuilder, parameters::Parameters, parameters::SmoothingLength};
use sphwave_boundaries::{BodyShape, BoundaryShape, GhostNodes, Lattice, Polygon, TankFaces};
use sphwave_core::{BodyId, ParticleKind, Real, Vector2};
use sphwave_fluid::{EquationOfState, Tait};
use sphwave_integrators::{BodyMass, Constraints, FloatingBody};
use sphwave_kernels::WendlandC2;
use std::f64::consts::PI;
use std::sync::Arc;

const FLUID: BodyId = BodyId(0);
const WALLS: BodyId = BodyId(1);
const BOX: BodyId = BodyId(2);

/// A tank `width` wide with water `depth` deep, and a homogeneous box `breadth` x
/// `height` of density `relative_density` rho0 floating at its middle with its bottom
/// `draft` below the still water, heeled by `heel` (rad, about +y).
#[derive(Debug, Clone, Copy)]
struct FloatingTank {
    dp: Real,
    width: Real,
    depth: Real,
    breadth: Real,
    height: Real,
    relative_density: Real,
    draft: Real,
    heel: Real,
    mdbc: bool,
    constraints: Constraints,
    alpha: Real,
}

impl FloatingTank {
    /// The box's corners, anticlockwise in the x-z plane (x, z), heeled about its
    /// centre.
    fn corners(&self) -> Vec<Vector2> {
        let centre = self.centre();
        let (b, t) = (0.5 * self.breadth, 0.5 * self.height);
        // A turn about +y takes z towards x: clockwise in the x-z plane seen with x to the
        // right and z up.
        let turn = Rotation2::new(-self.heel);
        [(-b, -t), (b, -t), (b, t), (-b, t)]
            .iter()
            .map(|&(x, z)| centre + turn * Vector2::new(x, z))
            .collect()
    }

    fn centre(&self) -> Vector2 {
        Vector2::new(
            0.5 * self.width,
            self.depth - self.draft + 0.5 * self.height,
        )
    }

    fn build(
        &self,
    ) -> sphwave::Simulation<
        2,
        WendlandC2<2>,
        Tait,
        sphwave_fluid::MonaghanArtificial,
        sphwave_fluid::Fourtakas2019,
        sphwave_integrators::Symplectic,
    > {
        self.builder().build().unwrap()
    }

    /// The tank with its box, ready to build.
    fn builder(&self) -> SimulationBuilder<2> {
        let dp = self.dp;
        let mut parameters = Parameters::new(dp);
        parameters.smoothing = SmoothingLength::Coefh(1.2);
        parameters.alpha = self.alpha;
        parameters.sound_speed = SoundSpeed::Coefsound {
            coefsound: 10.0,
            depth: Some(self.depth),
        };
        let kernel = WendlandC2::<2>::new(parameters.smoothing_length::<2>().unwrap()).unwrap();
        let lattice = Lattice::new(dp).unwrap().with_kernel(&kernel);
        let c0 = parameters.reference_sound_speed(self.depth).unwrap();
        let eos = Tait::new(parameters.rho0, c0).unwrap();
        let g = parameters.gravity;
        let outline = Polygon::new(self.corners()).unwrap();
        let mut particles = lattice
            .fluid_block(
                Vector2::zeros(),
                Vector2::new(self.width, self.depth),
                self.depth,
                g,
                &eos,
                FLUID,
            )
            .unwrap();
        particles.retain_by_position(|x| !outline.contains(x));
        let tank_top = Vector2::new(self.width, 2.0 * self.depth);
        let layers = 3;
        let mut walls = lattice.tank_walls(
            Vector2::zeros(),
            tank_top,
            layers,
            TankFaces::open_top(),
            eos.reference_density(),
            WALLS,
        );
        lattice
            .set_hydrostatic(&mut walls, &eos, g, self.depth)
            .unwrap();
        particles.append(&walls);
        // The upright box's lattice, turned about its centre.
        let upright = FloatingTank { heel: 0.0, ..*self };
        let (lo_box, hi_box) = (upright.corners()[0], upright.corners()[2]);
        let mut solid =
            lattice.solid_box(lo_box, hi_box, ParticleKind::FloatingBoundary, 1000.0, BOX);
        let (centre, turn) = (self.centre(), Rotation2::new(-self.heel));
        for x in solid.position.iter_mut() {
            *x = centre + turn * (*x - centre);
        }
        lattice
            .set_hydrostatic(&mut solid, &eos, g, self.depth)
            .unwrap();
        let body = FloatingBody::from_particles(
            &solid,
            BOX,
            BodyMass::Density(self.relative_density * parameters.rho0),
            dp,
            self.constraints,
        )
        .unwrap();
        particles.append(&solid);
        let margin = (layers as Real + 2.0) * dp;
        let lo = Vector2::new(-margin, -margin);
        let hi = Vector2::new(self.width + margin, 2.0 * self.depth + margin);
        let mut builder =
            SimulationBuilder::new(particles.clone(), parameters, lo, hi).floating(body);
        if self.mdbc {
            let shapes = [
                BodyShape {
                    body: WALLS,
                    shape: BoundaryShape::Container {
                        min: Vector2::zeros(),
                        max: tank_top,
                    },
                },
                BodyShape {
                    body: BOX,
                    shape: BoundaryShape::Polygon(outline),
                },
            ];
            let ghosts = GhostNodes::from_shapes(&particles, &shapes).unwrap();
            builder = builder.boundary_model(English2022Mdbc::new(ghosts, BoundaryVelocity::Wall));
        }
        builder
    }

    /// The draft at equilibrium by Archimedes, T = (rho_b / rho0) H.
    fn archimedes_draft(&self) -> Real {
        self.relative_density * self.height
    }

    /// The box's draft below the free surface when its bottom is at `bottom`: the water's
    /// volume is fixed, so the level rises by B (T - T0) / W as the box sinks from its
    /// initial draft T0 to T.
    fn draft_at(&self, bottom: Real) -> Real {
        let ratio = self.breadth / self.width;
        (self.depth - bottom - ratio * self.draft) / (1.0 - ratio)
    }
}

/// One sample of a floating box: time, draft, pitch and heave velocity.
type Sample = (Real, Real, Real, Real);

/// The series (t, draft, pitch, heave velocity) of a run to `t_end`, every 0.01 s.
fn heave_series(tank: &FloatingTank, t_end: Real) -> Vec<Sample> {
    let mut sim = tank.build();
    let mut series = Vec::new();
    let mut next = 0.0;
    sim.run_until(
        t_end,
        &mut |report: &sphwave::observers::StepReport, state: &sphwave_integrators::State<2>| {
            if report.time >= next {
                let b = &state.bodies[0];
                series.push((
                    report.time,
                    tank.draft_at(b.centre.z - 0.5 * tank.height),
                    b.pitch(),
                    b.velocity.z,
                ));
                next += 0.01;
            }
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(sim.exclusions().total(), 0);
    series
}

/// The mean of the series' values from `from` on.
fn mean_from(series: &[Sample], from: Real, pick: impl Fn(&Sample) -> Real) -> Real {
    let tail: Vec<Real> = series.iter().filter(|s| s.0 >= from).map(pick).collect();
    tail.iter().sum::<Real>() / tail.len() as Real
}

fn half_density_box(mdbc: bool) -> FloatingTank {
    let dp = 0.01;
    FloatingTank {
        dp,
        width: 0.6,
        depth: 0.2,
        breadth: 0.3,
        height: 0.1,
        relative_density: 0.5,
        draft: 0.05 - dp,
        heel: 0.0,
        mdbc,
        constraints: Constraints::free(),
        // Ten times the main job's artificial viscosity, so that the heave and the
        // sloshing of the narrow tank die down within the test's 2.5 s; the equilibrium
        // does not depend on it.
        alpha: 0.1,
    }
}

/// The box's heave energy at a sample, M w^2 / 2 + rho0 g B (T - T_eq)^2 / 2 (its
/// kinetic energy and the hydrostatic restoring's potential, the fluid's share left
/// out), about the draft `equilibrium`.
fn heave_energy(tank: &FloatingTank, s: &Sample, equilibrium: Real) -> Real {
    let mass = tank.relative_density * 1000.0 * tank.breadth * tank.height;
    0.5 * mass * s.3 * s.3 + 0.5 * 1000.0 * 9.81 * tank.breadth * (s.1 - equilibrium).powi(2)
}

/// The mean time between successive upward crossings of the draft's mean.
fn heave_period(series: &[Sample], mean: Real) -> Real {
    let ups: Vec<Real> = series
        .windows(2)
        .filter(|w| w[0].1 < mean && w[1].1 >= mean)
        .map(|w| w[0].0 + (mean - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
        .collect();
    (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as Real
}

/// A box of relative density 0.5 (B = 0.3 m, H = 0.1 m) released 1 dp above its
/// equilibrium sinks, heaves and settles at Archimedes' draft within 2.5 % (DBC -2.03 %
/// with the default diffusion on every fluid pair, -1.52 % with it off next to walls,
/// the default until 2026-12-22; mDBC -1.05 %: docs/validation.md, "Floating bodies"),
/// stays level, and its heave energy, the largest over each 0.5 s, never grows.
#[test]
fn a_half_density_box_settles_at_its_archimedes_draft() {
    for mdbc in [false, true] {
        let tank = half_density_box(mdbc);
        let t_end = 2.5;
        let series = heave_series(&tank, t_end);
        let draft = mean_from(&series, t_end - 1.0, |s| s.1);
        let worst_pitch = series.iter().map(|s| s.2.abs()).fold(0.0, Real::max);
        let expected = tank.archimedes_draft();
        let energy: Vec<Real> = (0..5)
            .map(|k| {
                series
                    .iter()
                    .filter(|s| s.0 >= 0.5 * k as Real && s.0 < 0.5 * (k + 1) as Real)
                    .map(|s| heave_energy(&tank, s, draft))
                    .fold(0.0, Real::max)
            })
            .collect();
        // The hydrostatic estimate without added mass, 2 pi sqrt(M / (rho0 g B)).
        let bare = 2.0 * std::f64::consts::PI * (0.5 * tank.height / 9.81).sqrt();
        eprintln!(
            "mdbc {mdbc}: draft {draft:.5} m over {:.1}-{t_end} s against Archimedes' {expected:.5} m ({:+.2} %), \
             largest pitch {:.3} deg; heave period {:.3} s (2 pi sqrt(M / (rho g B)) = {bare:.3} s); \
             heave energy's largest per 0.5 s {energy:.3?} J/m",
            t_end - 1.0,
            100.0 * (draft / expected - 1.0),
            worst_pitch.to_degrees(),
            heave_period(&series, draft),
        );
        assert!((draft / expected - 1.0).abs() < 0.025);
        assert!(worst_pitch.to_degrees() < 0.5);
        assert!(
            energy.windows(2).all(|w| w[1] <= w[0]),
            "the heave energy grew: {energy:?}"
        );
    }
}

/// The times (s) and drafts (m) of the draft's successive extrema, each refined by the
/// parabola through its sample and the two beside it.
fn heave_extrema(series: &[Sample]) -> Vec<(Real, Real)> {
    series
        .windows(3)
        .filter(|w| (w[1].1 - w[0].1) * (w[2].1 - w[1].1) < 0.0)
        .map(|w| {
            let (y0, y1, y2) = (w[0].1, w[1].1, w[2].1);
            let dt = w[1].0 - w[0].0;
            let curvature = y0 - 2.0 * y1 + y2;
            let shift = 0.5 * (y0 - y2) / curvature;
            (w[1].0 + shift * dt, y1 - 0.25 * (y0 - y2) * shift)
        })
        .collect()
}

/// Free heave decay in open water against linear potential theory. The half-density box
/// (B = 0.3 m, T = 0.05 m, M = 15 kg/m) is released from rest 1 dp above its draft in
/// water 0.3 m deep, 1.2 m of it on either side, so that its radiated waves come back
/// only after the first cycle. Its frequency-dependent added mass and radiation damping
/// by eigenfunction matching (`Zheng2004RectangleHeave`: a = 0.335 rho B^2 at its
/// natural frequency, twice M) give the damped period 2 pi sqrt((M + a) / (rho g B))
/// / sqrt(1 - zeta^2) = 0.799 s and the damping ratio zeta = 0.227; without added mass
/// the period would be 0.449 s. The SPH box's first cycle (from its release, the first
/// trough of its draft, to the second) lasts within 5 % of theory's period, and its
/// first overshoot past Archimedes' draft, A_1 / A_0 = exp(-pi zeta / sqrt(1 - zeta^2))
/// (the half-cycle logarithmic decrement of a damped oscillator; Thomson, Theory of
/// Vibration with Applications, sec. 2.6),
/// gives a damping ratio within 25 % of theory's, with DBC and with mDBC.
#[test]
fn a_box_heaves_with_the_added_mass_and_damping_of_potential_theory() {
    for mdbc in [false, true] {
        let dp = 0.01;
        let tank = FloatingTank {
            width: 2.7,
            depth: 0.3,
            draft: 0.05 - dp,
            alpha: 0.01,
            mdbc,
            constraints: Constraints::heave_only(),
            ..half_density_box(false)
        };
        let mass = tank.relative_density * 1000.0 * tank.breadth * tank.height;
        let equilibrium = tank.archimedes_draft();
        let theory = sphwave::wavemakers::radiation::Zheng2004RectangleHeave::new(
            tank.breadth,
            equilibrium,
            tank.depth,
            9.81,
        )
        .unwrap()
        .resonance(mass)
        .unwrap();
        let series = heave_series(&tank, 1.0);
        // The release from rest is the first trough; then a crest and a trough.
        let extrema = heave_extrema(&series);
        assert!(extrema.len() >= 2, "{extrema:?}");
        let (crest, trough) = (extrema[0], extrema[1]);
        assert!(crest.1 > equilibrium && trough.1 < crest.1, "{extrema:?}");
        let period = trough.0 - series[0].0;
        let ratio = (crest.1 - equilibrium) / (equilibrium - series[0].1);
        let log_decrement = -ratio.ln();
        let zeta = log_decrement / (PI * PI + log_decrement * log_decrement).sqrt();
        eprintln!(
            "heave decay (mdbc {mdbc}): crest {crest:.4?}, trough {trough:.4?}; first cycle \
             {period:.4} s against theory's damped period {:.4} s (undamped {:.4} s, \
             a = {:.3} rho B^2, zeta {:.3}; without added mass {:.4} s); first overshoot \
             {ratio:.3}: damping ratio {zeta:.3}",
            theory.damped_period,
            theory.period,
            theory.coefficients.added_mass / (1000.0 * tank.breadth * tank.breadth),
            theory.damping_ratio,
            2.0 * PI * (mass / (1000.0 * 9.81 * tank.breadth)).sqrt(),
        );
        assert!((period / theory.damped_period - 1.0).abs() < 0.05);
        assert!((zeta / theory.damping_ratio - 1.0).abs() < 0.25);
    }
}

/// The metacentric height of a homogeneous box floating upright, GM = B^2 / (12 T) -
/// (KG - T / 2) with T its draft and KG = H / 2 (Rawson & Tupper, Basic Ship Theory,
/// 5th ed., ch. 4: BM = I / V = B^2 / (12 T) for a rectangular waterplane).
fn metacentric_height(tank: &FloatingTank) -> Real {
    let t = tank.archimedes_draft();
    tank.breadth * tank.breadth / (12.0 * t) - (0.5 * tank.height - 0.5 * t)
}

/// The heel (rad) through a run heeled by 10 degrees at the start, every 0.01 s.
fn heel_series(tank: &FloatingTank, t_end: Real) -> Vec<(Real, Real)> {
    heave_series(tank, t_end)
        .iter()
        .map(|s| (s.0, tank.heel + s.2))
        .collect()
}

fn heeled_box(breadth: Real, height: Real) -> FloatingTank {
    FloatingTank {
        breadth,
        height,
        draft: 0.5 * height,
        heel: 10.0_f64.to_radians(),
        depth: 0.25,
        ..half_density_box(false)
    }
}

/// A wide box (B = 0.3 m, H = 0.1 m, half the water's density: GM = +0.125 m) heeled by
/// 10 degrees rights itself: its heel swings through upright and dies away about it.
#[test]
fn a_box_with_a_positive_metacentric_height_returns_upright() {
    let tank = heeled_box(0.3, 0.1);
    assert!(metacentric_height(&tank) > 0.1);
    let series = heel_series(&tank, 2.0);
    let first_upright = series.iter().find(|s| s.1 <= 0.0).map(|s| s.0);
    let late = series
        .iter()
        .filter(|s| s.0 >= 1.5)
        .map(|s| s.1.abs())
        .fold(0.0, Real::max);
    eprintln!(
        "GM {:+.3} m: upright first at {first_upright:?} s, largest heel over 1.5-2 s {:.2} deg",
        metacentric_height(&tank),
        late.to_degrees()
    );
    assert!(first_upright.is_some_and(|t| t < 0.5));
    assert!(late.to_degrees() < 3.0);
}

/// A tall box (B = 0.1 m, H = 0.2 m, half the water's density: GM = -0.042 m) heeled by
/// 10 degrees capsizes: its heel grows past 45 degrees.
#[test]
fn a_box_with_a_negative_metacentric_height_capsizes() {
    let tank = heeled_box(0.1, 0.2);
    assert!(metacentric_height(&tank) < -0.04);
    let series = heel_series(&tank, 1.0);
    let capsized = series
        .iter()
        .find(|s| s.1.abs() > 45.0_f64.to_radians())
        .map(|s| s.0);
    let largest = series.iter().map(|s| s.1.abs()).fold(0.0, Real::max);
    eprintln!(
        "GM {:+.3} m: heel past 45 deg at {capsized:?} s, largest {:.1} deg",
        metacentric_height(&tank),
        largest.to_degrees()
    );
    assert!(capsized.is_some());
}

/// A heeled floating box with mDBC (its ghost nodes turning with it): `steps` steps on
/// `threads` threads, optionally through a checkpoint written and read back halfway.
fn heeled_run(
    threads: usize,
    steps: usize,
    through_checkpoint: bool,
) -> sphwave_integrators::State<2> {
    // The box's faces on the coarser lattice's cell faces.
    let tank = FloatingTank {
        dp: 0.02,
        width: 0.62,
        mdbc: true,
        ..heeled_box(0.3, 0.1)
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = tank.build();
        for _ in 0..steps / 2 {
            sim.step().unwrap();
        }
        if through_checkpoint {
            let bytes = sim.checkpoint(Vec::new()).unwrap().to_bytes().unwrap();
            drop(sim);
            sim = tank.build();
            sim.restore(sphwave::checkpoints::Checkpoint::from_bytes(&bytes, "memory").unwrap())
                .unwrap();
        }
        for _ in steps / 2..steps {
            sim.step().unwrap();
        }
        sim.state().clone()
    })
}

/// The bodies' state and the particles are bit-identical on one and three threads, and
/// through a checkpoint.
#[test]
fn a_floating_body_is_bit_identical_across_threads_and_checkpoints() {
    let one = heeled_run(1, 300, false);
    assert!(one.bodies[0].pitch().abs() > 1e-3, "the box did not turn");
    for other in [heeled_run(3, 300, false), heeled_run(1, 300, true)] {
        assert_eq!(one.particles, other.particles);
        assert_eq!(one.bodies, other.bodies);
        assert_eq!(one.time.to_bits(), other.time.to_bits());
    }
}

/// The heeled box on 2 and 3 ranks (threads of one process, [`InProcessRanks`]; the box
/// spans more than one rank's slabs): each rank sums its own particles' part of the
/// box's load, gathered in rank order, so every rank moves the box as one process does,
/// and the run is the single process's, bit for bit. With mDBC the ghost nodes of the
/// box's sides and the tank's walls lie up to 7 dp from their particles along x, past
/// a one-slab halo: the halos are three slabs deep, the ghost nodes turn with the box
/// on every rank, and the halo copies take their boundary values from their owners.
#[test]
fn a_floating_box_on_two_and_three_ranks_gives_the_single_process_bits() {
    for mdbc in [false, true] {
        let tank = FloatingTank {
            dp: 0.02,
            width: 0.62,
            mdbc,
            ..heeled_box(0.3, 0.1)
        };
        a_run_on_ranks_gives_the_single_process_bits(&tank);
    }
}

fn a_run_on_ranks_gives_the_single_process_bits(tank: &FloatingTank) {
    const STEPS: usize = 300;
    let mut one = tank.build();
    for _ in 0..STEPS {
        one.step().unwrap();
    }
    let (particles, bodies) = (one.gather_particles().unwrap(), one.state().bodies.clone());
    assert!(bodies[0].pitch().abs() > 1e-3, "the box did not turn");
    let mdbc = tank.mdbc;
    for size in [2, 3] {
        let runs: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = InProcessRanks::new(size)
                .into_iter()
                .map(|comm| {
                    s.spawn(move || {
                        let comm: Arc<dyn Communicator> = Arc::new(comm);
                        let mut sim = tank.builder().communicator(comm).build().unwrap();
                        let mut floating = false;
                        for _ in 0..STEPS {
                            sim.step().unwrap();
                            let p = &sim.state().particles;
                            floating |= sim
                                .owned()
                                .any(|i| p.kind[i] == ParticleKind::FloatingBoundary);
                        }
                        (
                            sim.gather_particles().unwrap(),
                            sim.state().bodies.clone(),
                            floating,
                        )
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let holding = runs.iter().filter(|r| r.2).count();
        assert!(holding >= 2, "the box lay on {holding} of {size} ranks");
        for (p, b, _) in &runs {
            assert_eq!(
                b, &bodies,
                "the box differs between 1 and {size} ranks (mdbc {mdbc})"
            );
            assert_eq!(
                p, &particles,
                "the particles differ between 1 and {size} ranks (mdbc {mdbc})"
            );
        }
    }
}

/// A box dropped through the air onto a fixed platform stops the run as it lands, with
/// a diagnosis naming the box and the platform (there is no contact model): after a
/// free fall of 0.1 m, at t = sqrt(2 x 0.1 m / g) = 0.143 s.
#[test]
fn a_box_that_lands_on_a_platform_stops_the_run() {
    let dp = 0.02;
    let lattice = Lattice::new(dp).unwrap();
    let mut parameters = Parameters::new(dp);
    parameters.sound_speed = SoundSpeed::Given(20.0);
    let eos = Tait::new(parameters.rho0, 20.0).unwrap();
    // A puddle far away (a run needs fluid), the platform, the box above it.
    let mut particles = lattice
        .fluid_block(
            Vector2::new(1.0, 0.0),
            Vector2::new(1.1, 0.1),
            0.1,
            9.81,
            &eos,
            FLUID,
        )
        .unwrap();
    let platform = lattice.solid_box(
        Vector2::new(0.0, 0.0),
        Vector2::new(0.3, 0.1),
        ParticleKind::FixedBoundary,
        1000.0,
        WALLS,
    );
    let falling = lattice.solid_box(
        Vector2::new(0.06, 0.2),
        Vector2::new(0.24, 0.3),
        ParticleKind::FloatingBoundary,
        1000.0,
        BOX,
    );
    let body = FloatingBody::from_particles(
        &falling,
        BOX,
        BodyMass::Density(500.0),
        dp,
        Constraints::free(),
    )
    .unwrap();
    particles.append(&platform);
    particles.append(&falling);
    let mut sim = SimulationBuilder::new(
        particles,
        parameters,
        Vector2::new(-0.5, -0.5),
        Vector2::new(1.5, 1.0),
    )
    .floating(body)
    .build()
    .unwrap();
    let err = sim.run_to(1.0).unwrap_err();
    eprintln!("{err}");
    match err {
        sphwave_core::Error::FloatingBodyContact {
            body, other, time, ..
        } => {
            assert_eq!((body, other), (BOX.0, WALLS.0));
            let fall = (2.0 * 0.1 / 9.81 as Real).sqrt();
            assert!(
                (time - fall).abs() < 0.01,
                "landed at {time} s, free fall {fall} s"
            );
        }
        e => panic!("another error: {e}"),
    }
    // Its bottom stopped at the platform's top face (z = 0.1 m), not through it.
    let bottom = sim.bodies()[0].centre.z - 0.05;
    assert!((bottom - 0.1).abs() < 0.1 * dp, "bottom at {bottom}");
}
