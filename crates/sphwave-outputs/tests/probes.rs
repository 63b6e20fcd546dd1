//! Probes next to walls and beds (issue 15): free-surface gauges that read the level
//! right next to a wall and over a slope, pressure probes on a wall's face, and run-up
//! probes along a beach, each against a particle arrangement whose answer is known.

use sphwave_boundaries::{Bed, Lattice};
use sphwave_core::{BodyId, ParticleKind, Particles, Real, Vector2};
use sphwave_kernels::{Kernel, WendlandC2};
use sphwave_outputs::{
    gauges::FreeSurfaceGauge, kernel_samplers::KernelSampler, kernel_samplers::Period,
    kernel_samplers::Reconstruction, pressure_probes::PressureProbe, probes::Probe,
    run_up_probes::RunUpProbe,
};

const RHO0: Real = 1000.0;
const G: Real = 9.81;

fn push(p: &mut Particles<2>, x: Vector2, kind: ParticleKind, dp: Real) {
    p.push(x, Vector2::zeros(), RHO0, RHO0 * dp * dp, kind, BodyId(0));
}

/// A tank over x in 0..length with walls and floor three layers thick, holding fluid on
/// the lattice below `surface(x)` (a column's particles fill whole layers), each
/// particle with the hydrostatic pressure rho0 g (surface(x) - z) of its column.
fn tank(dp: Real, length: Real, surface: impl Fn(Real) -> Real) -> Particles<2> {
    let lattice = Lattice::new(dp).unwrap();
    let mut p = Particles::new();
    let walls = lattice.points_in(
        &Vector2::new(-3.0 * dp, -3.0 * dp),
        &Vector2::new(length + 3.0 * dp, 1.0),
    );
    for x in walls {
        if x.x < 0.0 || x.x > length || x.y < 0.0 {
            push(&mut p, x, ParticleKind::FixedBoundary, dp);
        } else if x.y < surface(x.x) {
            push(&mut p, x, ParticleKind::Fluid, dp);
            let last = p.len() - 1;
            p.pressure[last] = RHO0 * G * (surface(x.x) - x.y);
        }
    }
    p
}

/// The top of the lattice's fluid in the column through `x`: the level a gauge should
/// read.
fn column_top(p: &Particles<2>, x: Real, dp: Real) -> Real {
    let column = ((x / dp).floor() + 0.5) * dp;
    (0..p.len())
        .filter(|&i| {
            p.kind[i] == ParticleKind::Fluid && (p.position[i].x - column).abs() < 0.1 * dp
        })
        .map(|i| p.position[i].y + 0.5 * dp)
        .fold(Real::NEG_INFINITY, Real::max)
}

#[test]
fn a_gauge_next_to_a_wall_reads_the_still_level() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    let water = tank(dp, 1.0, |_| 0.2);
    let sampler = KernelSampler::new(&water, kernel.support_radius());
    for x in [0.5 * dp, dp, 2.0 * dp, 0.5, 1.0 - 0.5 * dp] {
        let z = FreeSurfaceGauge::new(Vector2::new(x, 0.0), 0.0, 0.5, dp / 4.0)
            .measure_in(&sampler, &kernel)
            .unwrap();
        assert!((z - 0.2).abs() < dp / 4.0, "x = {x}: gauge {z}, level 0.2");
    }
    // A gauge blind to the wall (the plain phi_f >= 0.5) would not.
    let mut blind = water.clone();
    blind.retain_indices(|i| water.kind[i] == ParticleKind::Fluid);
    let sampler = KernelSampler::new(&blind, kernel.support_radius());
    let z = FreeSurfaceGauge::new(Vector2::new(0.5 * dp, 0.0), 0.0, 0.5, dp / 4.0)
        .measure_in(&sampler, &kernel)
        .unwrap();
    assert!((z - 0.2).abs() > dp / 4.0, "a wall-blind gauge reads {z}");
}

/// The water's surface tilted by a known angle against the tank (the tank tilted
/// under still water): every gauge reads the tilted plane, also half a dp from either
/// end wall, where the water is deepest and shallowest.
#[test]
fn gauges_read_a_tilted_surface_up_to_the_walls() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    for degrees in [3.0, -6.0] {
        let slope = Real::tan(Real::to_radians(degrees));
        let plane = |x: Real| 0.2 + slope * (x - 0.5);
        let water = tank(dp, 1.0, plane);
        let sampler = KernelSampler::new(&water, kernel.support_radius());
        for x in [
            0.5 * dp,
            1.5 * dp,
            0.25,
            0.5,
            0.75,
            1.0 - 1.5 * dp,
            1.0 - 0.5 * dp,
        ] {
            let z = FreeSurfaceGauge::new(Vector2::new(x, 0.0), 0.0, 0.5, dp / 4.0)
                .measure_in(&sampler, &kernel)
                .unwrap();
            // The lattice makes the surface a staircase: the gauge reads within a
            // quarter dp of its own column's top, and within a dp of the plane.
            let top = column_top(&water, x, dp);
            assert!(
                (z - top).abs() < 0.3 * dp && (z - plane(x)).abs() < dp,
                "{degrees} degrees, x = {x}: gauge {z}, column top {top}, plane {}",
                plane(x)
            );
        }
    }
}

/// Still water over a 1:4 beach: the gauges over the slope read the still level down
/// to a water depth of a dp, and the run-up probe along the beach finds the shoreline.
#[test]
fn gauges_and_run_up_over_a_slope() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    let lattice = Lattice::new(dp).unwrap();
    let beach = vec![
        Vector2::new(0.0, 0.0),
        Vector2::new(0.4, 0.0),
        Vector2::new(1.2, 0.2),
    ];
    let bed = Bed::new(beach.clone()).unwrap();
    let level = 0.1;
    let mut p = Particles::new();
    for x in bed.lattice_points(&lattice, 3, 0.0, 1.2) {
        push(&mut p, x, ParticleKind::FixedBoundary, dp);
    }
    // Fluid above the bed, no nearer than dp / 2 to a bed particle.
    for x in lattice.points_in(&Vector2::new(0.0, 0.0), &Vector2::new(1.2, level)) {
        let crowded = (0..p.len()).any(|j| (p.position[j] - x).norm() < 0.5 * dp);
        if !bed.is_below(&x) && !crowded {
            push(&mut p, x, ParticleKind::Fluid, dp);
            let last = p.len() - 1;
            p.pressure[last] = RHO0 * G * (level - x.y);
        }
    }
    let sampler = KernelSampler::new(&p, kernel.support_radius());
    // The shoreline: where the bed reaches the still level, x = 0.8.
    for depth_in_dp in [1.0, 2.0, 4.0, 8.0] {
        let x = 0.4 + 4.0 * (level - depth_in_dp * dp);
        let z = FreeSurfaceGauge::new(Vector2::new(x, 0.0), 0.0, 0.5, dp / 4.0)
            .measure_in(&sampler, &kernel)
            .unwrap_or(Real::NAN);
        assert!(
            (z - level).abs() < 0.3 * dp,
            "{depth_in_dp} dp of water at x = {x:.3}: gauge {z}"
        );
    }
    let run_up = RunUpProbe::new(beach, 2.0 * dp, dp / 4.0).unwrap();
    // The lattice's wedge of water ends where the bed rises above its particles'
    // centres, up to a dp below the still level.
    let r = run_up.measure_in(&sampler, &kernel).unwrap();
    assert!(
        r > level - dp && r < level + 0.25 * dp,
        "run-up {r} at the still level {level}"
    );
    // A film one particle thick up the beach to z = 0.15 counts as wet.
    let mut film = p.clone();
    for x in lattice.points_in(&Vector2::new(0.8, level), &Vector2::new(1.2, 0.15)) {
        let crowded = (0..p.len()).any(|j| (p.position[j] - x).norm() < 0.5 * dp);
        if !bed.is_below(&x) && !crowded && bed.distance(&x) < 1.2 * dp {
            push(&mut film, x, ParticleKind::Fluid, dp);
        }
    }
    let wetted = RunUpProbe::new(run_up.points().to_vec(), 2.0 * dp, dp / 4.0)
        .unwrap()
        .measure_in(&KernelSampler::new(&film, kernel.support_radius()), &kernel)
        .unwrap();
    assert!(
        (wetted - 0.15).abs() < dp,
        "a film to 0.15: run-up {wetted}"
    );
    // A dry beach: no reading.
    let dry: Particles<2> = {
        let mut d = p.clone();
        d.retain_indices(|i| p.kind[i] != ParticleKind::Fluid);
        d
    };
    assert_eq!(
        run_up.measure_in(&KernelSampler::new(&dry, kernel.support_radius()), &kernel),
        None
    );
}

/// Pressure probes on a wall's and the floor's face read the hydrostatic pressure
/// there with the linear reconstruction (exactly, for a linear field); the Shepard
/// average, fine inside the water, misses it on the floor by the rise over h/2.
#[test]
fn pressure_probes_on_wall_faces_read_the_hydrostatic_pressure() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    let level = 0.2;
    let water = tank(dp, 1.0, |_| level);
    let sampler = KernelSampler::new(&water, kernel.support_radius());
    let hydrostatic = |z: Real| RHO0 * G * (level - z);
    for (x, z) in [(0.5, 0.0), (0.0, 0.1), (0.0, 0.0), (1.0, 0.05), (0.5, 0.1)] {
        let point = Vector2::new(x, z);
        let linear = PressureProbe::new(point)
            .measure_in(&sampler, &kernel)
            .unwrap();
        assert!(
            (linear - hydrostatic(z)).abs() < 1e-6 * hydrostatic(0.0),
            "({x}, {z}): {linear} Pa, hydrostatic {}",
            hydrostatic(z)
        );
    }
    let shepard = |x: Real, z: Real| {
        PressureProbe::new(Vector2::new(x, z))
            .with_reconstruction(Reconstruction::Shepard)
            .measure_in(&sampler, &kernel)
            .unwrap()
    };
    // Inside the water, and on a vertical wall (symmetric in z), Shepard is right ...
    assert!((shepard(0.5, 0.1) - hydrostatic(0.1)).abs() < 1e-6 * hydrostatic(0.0));
    assert!((shepard(0.0, 0.1) - hydrostatic(0.1)).abs() < 0.01 * hydrostatic(0.1));
    // ... on the floor it reads the pressure of a point above it: more than 2 % low.
    let floor = shepard(0.5, 0.0);
    assert!(
        floor < 0.98 * hydrostatic(0.0),
        "Shepard on the floor: {floor}"
    );
    // Above the water: the air's gauge pressure.
    let above = PressureProbe::new(Vector2::new(0.5, 0.3));
    assert_eq!(above.measure_in(&sampler, &kernel), Some(0.0));
}

/// Still water over a bed, periodic in x over `period` (whole dp; particles at
/// (i + 1/2) dp), 0.2 m deep, hydrostatic pressures.
fn periodic_layer(dp: Real, period: Real) -> Particles<2> {
    let lattice = Lattice::new(dp).unwrap();
    let mut p = Particles::new();
    for x in lattice.points_in(&Vector2::new(0.0, -3.0 * dp), &Vector2::new(period, 0.2)) {
        if x.y < 0.0 {
            push(&mut p, x, ParticleKind::FixedBoundary, dp);
        } else {
            push(&mut p, x, ParticleKind::Fluid, dp);
            let last = p.len() - 1;
            p.pressure[last] = RHO0 * G * (0.2 - x.y);
        }
    }
    p
}

/// Across a periodic seam the probes read what they read anywhere else (issue 16): the
/// gauge the still level, the pressure probe the hydrostatic pressure, the fractions
/// those of the wide layer, for periods from 40 dp down to 2 dp (where a point sees a
/// particle through several images). Without the periods the same probes at the seam
/// see half a kernel of water.
#[test]
fn probes_at_a_periodic_seam_see_across_it() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    let wide = periodic_layer(dp, 1.0);
    let open = KernelSampler::new(&wide, kernel.support_radius());
    // The same point of the lattice's pattern in the middle of the wide layer.
    let middle =
        |x: Real, z: Real| open.fractions(&Vector2::new(0.5 + x.rem_euclid(dp), z), &kernel);
    for cells in [40.0, 8.0, 4.0, 2.0] {
        let period = cells * dp;
        let layer = periodic_layer(dp, period);
        let sampler = KernelSampler::new(&layer, kernel.support_radius()).with_periods([
            Some(Period {
                start: 0.0,
                length: period,
            }),
            None,
        ]);
        // At the seam, on either side of it, beyond the period, and inside.
        for x in [
            0.0,
            0.3 * dp,
            period - 0.2 * dp,
            period + 0.6 * dp,
            -1.4 * dp,
            0.5 * period,
        ] {
            for z in [0.5 * dp, 0.1, 0.2 - 0.5 * dp, 0.2] {
                let (f, m) = (
                    sampler.fractions(&Vector2::new(x, z), &kernel),
                    middle(x, z),
                );
                assert!(
                    (f.fluid - m.fluid).abs() < 1e-9 && (f.solid - m.solid).abs() < 1e-9,
                    "period {cells} dp, x = {x}, z = {z}: {f:?} against {m:?}"
                );
            }
            let gauge = FreeSurfaceGauge::new(Vector2::new(x, 0.0), 0.0, 0.4, dp / 4.0);
            let level = gauge.measure_in(&sampler, &kernel).unwrap();
            assert!(
                (level - 0.2).abs() < 0.1 * dp,
                "period {cells} dp, x = {x}: level {level}"
            );
            let probe = PressureProbe::new(Vector2::new(x, 0.1));
            let p = probe.measure_in(&sampler, &kernel).unwrap();
            assert!(
                (p / (RHO0 * G * 0.1) - 1.0).abs() < 1e-6,
                "period {cells} dp, x = {x}: p = {p}"
            );
        }
    }
    // The open sampler of a 40 dp layer at its end: half the water.
    let layer = periodic_layer(dp, 0.4);
    let blind = KernelSampler::new(&layer, kernel.support_radius());
    let f = blind.fractions(&Vector2::new(0.0, 0.1), &kernel);
    assert!((f.fluid - 0.5).abs() < 0.02, "{f:?}");
}

/// The recorders copy only the particles their probes can see (each probe's span of
/// x, `Probe::x_span`, widened by the support): over a wavy surface and a beach,
/// gauges, pressure probes and a run-up probe read through their recorders the same
/// bits as from a sampler of every particle, from a small part of the copy.
#[test]
fn recorders_read_from_their_probes_strips_what_the_whole_sampler_reads() {
    use sphwave_outputs::{
        gauges::GaugeRecorder, pressure_probes::PressureRecorder, run_up_probes::RunUpRecorder,
    };
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
    let beach = vec![
        Vector2::new(0.0, 0.0),
        Vector2::new(1.0, 0.0),
        Vector2::new(2.0, 0.4),
    ];
    let bed = Bed::new(beach.clone()).unwrap();
    let lattice = Lattice::new(dp).unwrap();
    let mut p = Particles::new();
    for x in bed.lattice_points(&lattice, 3, 0.0, 2.0) {
        push(&mut p, x, ParticleKind::FixedBoundary, dp);
    }
    // A wavy surface, every particle nudged off the lattice by a fixed pattern.
    let surface = |x: Real| 0.25 + 0.03 * (9.0 * x).sin();
    for (k, x) in lattice
        .points_in(&Vector2::new(0.0, 0.0), &Vector2::new(2.0, 0.4))
        .into_iter()
        .enumerate()
    {
        let nudge = 0.2 * dp * Vector2::new((k as Real * 0.7).sin(), (k as Real * 1.3).cos());
        let x = x + nudge;
        if !bed.is_below(&x) && bed.distance(&x) > 0.6 * dp && x.y < surface(x.x) {
            push(&mut p, x, ParticleKind::Fluid, dp);
            let last = p.len() - 1;
            p.pressure[last] = RHO0 * G * (surface(x.x) - x.y);
        }
    }
    let all = KernelSampler::new(&p, kernel.support_radius());
    let support = kernel.support_radius();
    let bits = |v: &[Option<Real>]| v.iter().map(|r| r.map(Real::to_bits)).collect::<Vec<_>>();

    let gauges: Vec<_> = [0.31, 0.77, 1.2, 1.613]
        .iter()
        .map(|&x| FreeSurfaceGauge::new(Vector2::new(x, 0.0), 0.0, 0.6, dp / 4.0))
        .collect();
    let whole: Vec<_> = gauges.iter().map(|g| g.measure_in(&all, &kernel)).collect();
    let mut recorder =
        GaugeRecorder::new(&["a", "b", "c", "d"], gauges.clone(), kernel, 0.0).unwrap();
    recorder.sample(0.0, &p).unwrap();
    assert_eq!(bits(&recorder.samples()[0].1), bits(&whole));
    assert!(whole.iter().all(Option::is_some), "{whole:?}");
    let spans: Vec<_> = gauges.iter().map(|g| g.x_span().unwrap()).collect();
    let strips = KernelSampler::within_spans(&p, support, &spans);
    // Four strips 4h wide, of a flume 2 m long: 14 % of the particles.
    assert!(
        strips.len() * 5 < all.len(),
        "{} of {}",
        strips.len(),
        all.len()
    );

    let probes: Vec<_> = [(0.5, 0.0), (0.5, 0.1), (1.25, 0.12), (1.5, 0.3)]
        .iter()
        .map(|&(x, z)| PressureProbe::new(Vector2::new(x, z)))
        .collect();
    let whole: Vec<_> = probes.iter().map(|q| q.measure_in(&all, &kernel)).collect();
    let mut recorder = PressureRecorder::new(&["a", "b", "c", "d"], probes, kernel, 0.0).unwrap();
    recorder.sample(0.0, &p).unwrap();
    assert_eq!(bits(&recorder.samples()[0].1), bits(&whole));
    assert!(whole[1].unwrap() > 1000.0, "{whole:?}");

    let run_up = RunUpProbe::new(beach, 2.0 * dp, dp / 4.0).unwrap();
    let whole = [run_up.measure_in(&all, &kernel)];
    let mut recorder = RunUpRecorder::new(&["beach"], vec![run_up.clone()], kernel, 0.0).unwrap();
    recorder.sample(0.0, &p).unwrap();
    assert_eq!(bits(&recorder.samples()[0].1), bits(&whole));
    let span = Probe::<2>::x_span(&run_up).unwrap();
    // Its points off the slope's face lie left of the polyline's end: the nearest, a
    // quarter of the layer off, by a quarter of the layer's x part, 2 dp 0.4 / sqrt(1.16).
    let inward = 2.0 * dp * 0.4 / (1.16 as Real).sqrt();
    assert_eq!(*span.start(), 0.0);
    assert!(
        (*span.end() - (2.0 - inward / 4.0)).abs() < 1e-12,
        "{span:?}"
    );
}
