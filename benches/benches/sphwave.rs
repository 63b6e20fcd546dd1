//! The sphwave criterion harness.
//!
//! `cargo bench -p sphwave-benches` runs it; `-- neighbours` selects the grid group,
//! `-- pair-loop` the lane loop against the one-pair reference.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use sphwave_benches::square_lattice;
use sphwave_core::{Real, Vector2};
use sphwave_kernels::{Kernel, WendlandC2};
use sphwave_neighbours::CellGrid;
use std::hint::black_box;

/// Building the grid and one full neighbour sweep (a kernel sum over each particle's
/// neighbours, the shape of the SPH density summation) on a 2D lattice of spacing dp,
/// for h = sqrt(2) dp (DualSPHysics's coefh = 1 in 2D) and h = 2 dp (the paper's).
fn neighbours(c: &mut Criterion) {
    let dp: Real = 0.01;
    let mut group = c.benchmark_group("neighbours");
    group.sample_size(10);
    for n in [10_000usize, 100_000, 1_000_000] {
        let (points, side) = square_lattice(n, dp);
        group.throughput(Throughput::Elements(points.len() as u64));
        for (label, h) in [("h=sqrt2dp", Real::sqrt(2.0) * dp), ("h=2dp", 2.0 * dp)] {
            let kernel = WendlandC2::<2>::new(h).unwrap();
            let lo = Vector2::from_element(-dp);
            let hi = Vector2::from_element(side + dp);
            let mut grid = CellGrid::<2>::new(lo, hi, kernel.support_radius()).unwrap();
            let mut sums = vec![0.0; points.len()];
            group.bench_with_input(
                BenchmarkId::new(format!("build/{label}"), n),
                &points,
                |b, p| b.iter(|| grid.build(black_box(p), None).unwrap()),
            );
            grid.build(&points, None).unwrap();
            group.bench_with_input(
                BenchmarkId::new(format!("sweep/{label}"), n),
                &points,
                |b, _| {
                    b.iter(|| {
                        grid.par_for_each(&mut sums, |k, s| {
                            let mut acc = 0.0;
                            grid.for_each_neighbour(k, |_, _, r2| acc += kernel.value(r2.sqrt()));
                            *s = acc;
                        });
                        black_box(&sums);
                    })
                },
            );
        }
    }
    group.finish();
}

/// One symplectic step (two rate evaluations, the updates and the exclusion check) of
/// DualSPHysics's dam break (CaseDambreakVal2D geometry) at about 2 x 10^4 and 10^5
/// particles, at 2 x 10^4 with mDBC and with particle shifting (each model's cost
/// against the DBC step), and of its 3D extrusion: the solver's cost per particle-step.
fn steps(c: &mut Criterion) {
    use sphwave_examples::dam_break::{BoundaryChoice, DamBreakCase};
    let mut group = c.benchmark_group("step");
    group.sample_size(10);
    let case = |dp, boundary, shifting| DamBreakCase {
        dp,
        boundary,
        shifting,
        ..DamBreakCase::default()
    };
    let runs = [
        ("dam-break-2d", case(0.01, BoundaryChoice::Dbc, false)),
        ("dam-break-2d", case(0.0045, BoundaryChoice::Dbc, false)),
        ("dam-break-2d-mdbc", case(0.01, BoundaryChoice::Mdbc, false)),
        (
            "dam-break-2d-shifting",
            case(0.01, BoundaryChoice::Dbc, true),
        ),
    ];
    for (label, case) in runs {
        bench_steps(&mut group, label, case.build().unwrap());
    }
    bench_steps(
        &mut group,
        "dam-break-3d",
        case(0.02, BoundaryChoice::Dbc, false)
            .build_in::<3>(0.4)
            .unwrap(),
    );
    group.finish();
}

/// Steps `sim` 20 times (to start from a flowing state rather than from rest), then
/// times its steps.
fn bench_steps<const D: usize>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    label: &str,
    mut sim: sphwave_examples::dam_break::DamBreak<D>,
) {
    for _ in 0..20 {
        sim.step().unwrap();
    }
    let n = sim.state().len();
    group.throughput(Throughput::Elements(n as u64));
    group.bench_function(BenchmarkId::new(label, n), |b| {
        b.iter(|| black_box(sim.step().unwrap()))
    });
}

/// One symplectic step of the 2D dam break at 2 x 10^4 particles and of its 3D
/// extrusion with each pair loop ([`sphwave::PairLoop`]): the lane loop in the widest
/// instruction set the processor has, the lane loop in baseline instructions and the
/// one-pair reference, on the same particles (the loops give the same bits, so each
/// step leaves the state the others would).
fn pair_loops(c: &mut Criterion) {
    use sphwave_examples::dam_break::DamBreakCase;
    let mut group = c.benchmark_group("pair-loop");
    group.sample_size(10);
    let case = |dp| DamBreakCase {
        dp,
        ..DamBreakCase::default()
    };
    bench_pair_loops(&mut group, "dam-break-2d", case(0.01).build().unwrap());
    let sim = case(0.02).build_in::<3>(0.4).unwrap();
    bench_pair_loops(&mut group, "dam-break-3d", sim);
    group.finish();
}

/// Steps `sim` 20 times, then times its steps with each pair loop in turn.
fn bench_pair_loops<const D: usize>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    label: &str,
    mut sim: sphwave_examples::dam_break::DamBreak<D>,
) {
    use sphwave::PairLoop;
    for _ in 0..20 {
        sim.step().unwrap();
    }
    let loops = [
        ("lanes-avx512", PairLoop::LanesAvx512),
        ("lanes-avx2", PairLoop::LanesAvx2),
        ("lanes-baseline", PairLoop::LanesBaseline),
        ("one-pair", PairLoop::OnePair),
    ];
    for (name, pair_loop) in loops {
        sim.set_pair_loop(pair_loop);
        let n = sim.state().len();
        group.throughput(Throughput::Elements(n as u64));
        group.bench_function(BenchmarkId::new(format!("{label}/{name}"), n), |b| {
            b.iter(|| black_box(sim.step().unwrap()))
        });
    }
}

criterion_group! {
    name = benches;
    // Criterion's own HTML plots would need system fonts (the workspace's plotters is
    // built for embedded fonts); the medians are what docs/performance.md quotes.
    config = Criterion::default().without_plots();
    targets = neighbours, steps, pair_loops
}
criterion_main!(benches);
