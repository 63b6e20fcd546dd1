//! The placement helpers put particles where a DualSPHysics user expects them.

use sphwave_boundaries::{Lattice, TankFaces, dbc_density_floor};
use sphwave_core::{BodyId, ParticleKind, Real, Vector2, Vector3};
use sphwave_fluid::{EquationOfState, HydrostaticStart, Tait};

fn block(start: HydrostaticStart) -> sphwave_core::Particles<2> {
    let eos = Tait::new(1000.0, 30.0).unwrap();
    Lattice::new(0.05)
        .unwrap()
        .with_start(start)
        .fluid_block(
            Vector2::new(0.0, 0.0),
            Vector2::new(2.0, 1.0),
            1.0,
            9.81,
            &eos,
            BodyId(3),
        )
        .unwrap()
}

/// The balanced start: each particle's volume m / rho is dp^2, the pressure falls by
/// rho g dp from layer to layer (dP/dz = -rho g), and the water weighs what the
/// pressure at the bed carries.
#[test]
fn a_balanced_fluid_block_is_in_balance_and_fills_its_lattice() {
    let dp = 0.05;
    let eos = Tait::new(1000.0, 30.0).unwrap();
    let block = block(HydrostaticStart::Balanced);
    assert_eq!(block.len(), 40 * 20);
    for i in 0..block.len() {
        approx::assert_relative_eq!(
            block.mass[i] / block.density[i],
            dp * dp,
            max_relative = 1e-12
        );
        assert_eq!(eos.pressure(block.density[i]), block.pressure[i]);
        assert_eq!(block.body[i], BodyId(3));
    }
    // Two particles a layer apart in one column: P_lower - P_upper = rho_mean g dp.
    let at = |z: Real| {
        (0..block.len())
            .find(|&i| block.position[i].x < dp && (block.position[i].y - z).abs() < 1e-9)
            .unwrap()
    };
    for k in 0..19 {
        let (lower, upper) = (at((k as Real + 0.5) * dp), at((k as Real + 1.5) * dp));
        let rho_mean = 0.5 * (block.density[lower] + block.density[upper]);
        approx::assert_relative_eq!(
            block.pressure[lower] - block.pressure[upper],
            rho_mean * 9.81 * dp,
            max_relative = 1e-4
        );
    }
    // The weight over the 2 m width is the pressure at the bed, above rho0 g d.
    let bed = eos.pressure(eos.balanced_hydrostatic_density(9.81, 1.0, 0.0).unwrap());
    approx::assert_relative_eq!(block.total_mass() * 9.81 / 2.0, bed, max_relative = 1e-4);
    assert!(bed > 1000.0 * 9.81 * 1.004);
    let zmin = block
        .position
        .iter()
        .map(|x| x.y)
        .fold(Real::INFINITY, Real::min);
    approx::assert_relative_eq!(zmin, dp / 2.0, max_relative = 1e-12);
}

/// DualSPHysics's GenCase start: rho0 dp^2 per particle, pressure rho0 g (d - z).
#[test]
fn a_reference_mass_fluid_block_weighs_rho0_dp2_per_particle() {
    let eos = Tait::new(1000.0, 30.0).unwrap();
    let block = block(HydrostaticStart::ReferenceMass);
    approx::assert_relative_eq!(block.total_mass(), 1000.0 * 2.0, max_relative = 1e-12);
    for i in 0..block.len() {
        let z = block.position[i].y;
        approx::assert_relative_eq!(
            block.pressure[i],
            1000.0 * 9.81 * (1.0 - z),
            max_relative = 1e-9
        );
        assert_eq!(eos.pressure(block.density[i]), block.pressure[i]);
    }
}

#[test]
fn walls_have_the_requested_layers_and_spacing() {
    let dp = 0.1;
    let lattice = Lattice::new(dp).unwrap();
    let walls = lattice.tank_walls(
        Vector2::new(0.0, 0.0),
        Vector2::new(1.0, 1.0),
        3,
        TankFaces::open_top(),
        1000.0,
        BodyId(1),
    );
    // Bottom (16 x 3, corners included) and two sides of 10 x 3, nothing above z = 1.
    assert_eq!(walls.len(), 16 * 3 + 2 * 30);
    assert!(
        walls
            .position
            .iter()
            .all(|x| x.y < 1.0 && x.y > -0.3 && x.x > -0.3 && x.x < 1.3)
    );
    assert!(walls.kind.iter().all(|&k| k == ParticleKind::FixedBoundary));
    // Every wall particle lies on the lattice: (i + 1/2) dp.
    for x in &walls.position {
        for c in [x.x, x.y] {
            let i = c / dp - 0.5;
            assert!((i - i.round()).abs() < 1e-9);
        }
    }
    let closed = lattice.tank_walls(
        Vector2::new(0.0, 0.0),
        Vector2::new(1.0, 1.0),
        1,
        TankFaces::closed(),
        1000.0,
        BodyId(1),
    );
    assert_eq!(closed.len(), 12 * 12 - 100);
    let box3 = lattice.tank_walls(
        Vector3::zeros(),
        Vector3::new(1.0, 1.0, 1.0),
        1,
        TankFaces::open_top(),
        1000.0,
        BodyId(1),
    );
    // A 12 x 12 x 11 shell minus the 10 x 10 x 10 inside and the open top layer above.
    assert_eq!(box3.len(), 12 * 12 * 11 - 1000);
}

#[test]
fn solid_box_fills_its_rectangle() {
    let lattice = Lattice::new(0.1).unwrap();
    let body = lattice.solid_box(
        Vector2::new(5.0, 0.6),
        Vector2::new(5.5, 1.2),
        ParticleKind::FixedBoundary,
        1000.0,
        BodyId(2),
    );
    assert_eq!(body.len(), 5 * 6);
    assert!(
        body.position
            .iter()
            .all(|x| x.x > 5.0 && x.x < 5.5 && x.y > 0.6 && x.y < 1.2)
    );
}

#[test]
fn bad_spacing_is_refused_and_dbc_floor_holds() {
    assert!(Lattice::new(0.0).is_err());
    assert!(Lattice::new(Real::NAN).is_err());
    assert_eq!(dbc_density_floor(990.0, 1000.0), 1000.0);
    assert_eq!(dbc_density_floor(1010.0, 1000.0), 1010.0);
}
