//! A floating box in 3D (six degrees of freedom, a unit quaternion): a box of 0.625 times
//! the water's density floats at Archimedes' draft and stays level in a closed tank.

use sphwave::SimulationBuilder;
use sphwave::parameters::{Parameters, SmoothingLength, SoundSpeed};
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{BodyId, ParticleKind, Real, Vector3};
use sphwave_fluid::{EquationOfState, Tait};
use sphwave_integrators::{BodyMass, Constraints, FloatingBody};
use sphwave_kernels::WendlandC2;

const FLUID: BodyId = BodyId(0);
const WALLS: BodyId = BodyId(1);
const BOX: BodyId = BodyId(2);

/// A box of 0.625 times the water's density (0.1 m x 0.1 m across, 0.08 m high,
/// M = 0.5 kg; GM = B^2 / (12 T) - (H - T) / 2 = +1.7 mm by Rawson & Tupper's BM = I / V,
/// Basic Ship Theory, 5th ed., ch. 4, so upright is stable), started at
/// Archimedes' draft T = 0.05 m (5 dp) in the middle of a tank 0.2 m x 0.2 m with water
/// 0.08 m deep, free in all six degrees of freedom, DBC: its mean draft over 0.3 to
/// 0.8 s is within 2.5 % of Archimedes' (-2.29 % measured with the default diffusion on
/// every fluid pair, -1.87 % with it off next to walls, the default until 2026-12-22:
/// DBC's box floats high by a tenth of a dp; docs/validation.md, "Floating bodies"), it
/// turns less than 0.5 degrees and drifts less than 1 mm across. A box given the wrong
/// mass (a 3D volume taken as dp^2) or the wrong 3D force would sink or rise by its
/// draft's worth.
#[test]
fn a_3d_box_floats_at_its_archimedes_draft() {
    let dp = 0.01;
    let (width, depth) = (0.2, 0.08);
    let (breadth, height, relative_density) = (0.1, 0.08, 0.625);
    let draft = relative_density * height;
    let mut parameters = Parameters::new(dp);
    parameters.smoothing = SmoothingLength::Coefh(1.2);
    parameters.alpha = 0.1;
    parameters.sound_speed = SoundSpeed::Coefsound {
        coefsound: 10.0,
        depth: Some(depth),
    };
    let kernel = WendlandC2::<3>::new(parameters.smoothing_length::<3>().unwrap()).unwrap();
    let lattice = Lattice::new(dp).unwrap().with_kernel(&kernel);
    let c0 = parameters.reference_sound_speed(depth).unwrap();
    let eos = Tait::new(parameters.rho0, c0).unwrap();
    let g = parameters.gravity;
    let lo_box = Vector3::new(
        0.5 * (width - breadth),
        0.5 * (width - breadth),
        depth - draft,
    );
    let hi_box = lo_box + Vector3::new(breadth, breadth, height);
    let inside = |x: &Vector3| (0..3).all(|a| x[a] > lo_box[a] && x[a] < hi_box[a]);
    let mut particles = lattice
        .fluid_block(
            Vector3::zeros(),
            Vector3::new(width, width, depth),
            depth,
            g,
            &eos,
            FLUID,
        )
        .unwrap();
    particles.retain_by_position(|x| !inside(x));
    let layers = 4;
    let top = Vector3::new(width, width, 1.5 * depth);
    let mut walls = lattice.tank_walls(
        Vector3::zeros(),
        top,
        layers,
        TankFaces::open_top(),
        eos.reference_density(),
        WALLS,
    );
    lattice.set_hydrostatic(&mut walls, &eos, g, depth).unwrap();
    particles.append(&walls);
    let mut solid = lattice.solid_box(lo_box, hi_box, ParticleKind::FloatingBoundary, 1000.0, BOX);
    lattice.set_hydrostatic(&mut solid, &eos, g, depth).unwrap();
    let body = FloatingBody::from_particles(
        &solid,
        BOX,
        BodyMass::Density(relative_density * parameters.rho0),
        dp,
        Constraints::free(),
    )
    .unwrap();
    let mass = relative_density * parameters.rho0 * breadth * breadth * height;
    assert!(
        (body.mass / mass - 1.0).abs() < 1e-12,
        "{} against {mass}",
        body.mass
    );
    particles.append(&solid);
    let margin = (layers as Real + 2.0) * dp;
    let lo = Vector3::new(-margin, -margin, -margin);
    let hi = top + Vector3::new(margin, margin, margin);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .floating(body)
        .build()
        .unwrap();
    let start = sim.bodies()[0].centre;
    // The water's volume is fixed: as the box sinks by s the level rises by s A_b / (A_t - A_b).
    let ratio = breadth * breadth / (width * width);
    let mut drafts = Vec::new();
    let (mut tilt, mut drift): (Real, Real) = (0.0, 0.0);
    sim.run_until(
        0.8,
        &mut |report: &sphwave::observers::StepReport, state: &sphwave_integrators::State<3>| {
            let b = &state.bodies[0];
            let sink = start.z - b.centre.z;
            if report.time >= 0.3 {
                drafts.push(draft + sink + ratio * sink / (1.0 - ratio));
            }
            tilt = tilt.max(b.orientation.angle());
            drift = drift.max((b.centre.xy() - start.xy()).norm());
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(sim.exclusions().total(), 0);
    let mean = drafts.iter().sum::<Real>() / drafts.len() as Real;
    eprintln!(
        "3D box: mean draft {mean:.5} m over 0.3-0.8 s against Archimedes' {draft:.5} m ({:+.2} %), \
         largest turn {:.3} deg, largest drift {:.2e} m",
        100.0 * (mean / draft - 1.0),
        tilt.to_degrees(),
        drift
    );
    assert!((mean / draft - 1.0).abs() < 0.025);
    assert!(tilt.to_degrees() < 0.5);
    assert!(drift < 1e-3);
}
