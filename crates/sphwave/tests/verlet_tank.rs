//! The Verlet scheme runs the full solver too: a tank stays still.

use crate::common;

use sphwave::SimulationBuilder;
use sphwave_integrators::Verlet;

#[test]
fn still_tank_with_verlet() {
    let depth = 0.3;
    let (particles, parameters, lo, hi) =
        common::still_tank::<2>(depth, 0.3, depth / 15.0, 2, 20.0);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .integrator(Verlet::default())
        .build()
        .unwrap();
    sim.run_to(0.3).unwrap();
    let p = &sim.state().particles;
    let fastest = common::max_fluid_speed(p);
    assert!(
        fastest < 0.02 * (9.81 * depth).sqrt(),
        "Verlet tank: {fastest} m/s"
    );
    assert_eq!(sim.exclusions().total(), 0);
}
