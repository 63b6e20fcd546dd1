//! A small 3D tank of still water stays still.

use crate::common;

use sphwave::SimulationBuilder;
use sphwave_core::{ParticleKind, Real};

#[test]
fn small_3d_tank_stays_still() {
    let depth = 0.2;
    let dp = depth / 10.0;
    let (particles, parameters, lo, hi) = common::still_tank::<3>(depth, 0.2, dp, 2, 20.0);
    let n_fluid = particles.count_kind(ParticleKind::Fluid);
    assert_eq!(n_fluid, 1000);
    let top0 = common::top_fluid_height(&particles);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    let mut max_speed: Real = 0.0;
    sim.run_until(
        0.3,
        &mut |r: &sphwave::observers::StepReport, s: &sphwave_integrators::State<3>| {
            if r.time > 0.15 {
                max_speed = max_speed.max(common::max_fluid_speed(&s.particles));
            }
            Ok(())
        },
    )
    .unwrap();
    let p = &sim.state().particles;
    assert_eq!(sim.exclusions().total(), 0);
    let bound = 0.02 * (9.81 * depth).sqrt();
    assert!(
        max_speed < bound,
        "3D tank: max speed {max_speed} m/s, bound {bound}"
    );
    let top = common::top_fluid_height(p);
    assert!(
        (top - top0).abs() < 0.5 * dp,
        "3D tank: the surface moved {} dp",
        (top - top0) / dp
    );
    // The weight of the water rests on the bottom.
    let g = parameters.gravity;
    let mut bottom = 0.0;
    let mut weight = 0.0;
    for i in 0..p.len() {
        if p.kind[i] == ParticleKind::Fluid {
            weight += p.mass[i] * g;
        } else if p.position[i].z < 0.0 {
            bottom -= p.mass[i] * sim.state().acceleration[i].z;
        }
    }
    assert!(
        (bottom / weight - 1.0).abs() < 0.05,
        "3D tank: bottom force / weight = {}",
        bottom / weight
    );
}
