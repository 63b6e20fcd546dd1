//! Loads on a floating-height box in still water (buoyancy), the vorticity of simple
//! flows, and the ParaView frames read back.

#[path = "../../sphwave/tests/common/mod.rs"]
mod common;

use common::still_tank;
use sphwave::boundaries::Lattice;
use sphwave::core::{BodyId, ParticleKind, Vector2};
use sphwave::fluid::{EquationOfState, Tait};
use sphwave::kernels::WendlandC2;
use sphwave::{SimulationBuilder, fields::vorticity_2d};
use sphwave_outputs::{loads::LoadProbe, loads::LoadRecorder, loads::body_force, vtk::VtkFrames};

const BOX: BodyId = BodyId(7);

/// A fixed box pierces the surface of still water: the fluid's vertical force on it is
/// its buoyancy, rho0 g times the submerged area (Archimedes), and the horizontal force
/// vanishes by symmetry. A load summed with the wrong sign, without the particle masses
/// or with gravity in it would be off by far more than the 4 % allowed.
#[test]
fn a_box_in_still_water_feels_its_buoyancy() {
    let (dp, depth, width) = (0.01, 0.3, 1.0);
    let (mut particles, parameters, lo, mut hi) = still_tank::<2>(depth, width, dp, 3, 20.0);
    hi[1] = 0.6;
    // Box 0.3 m wide over x 0.35..0.65, from z = 0.2 (draft 0.1 m) to 0.4.
    let (box_lo, box_hi) = (Vector2::new(0.35, 0.2), Vector2::new(0.65, 0.4));
    let inside = |x: &Vector2| (0..2).all(|a| x[a] > box_lo[a] && x[a] < box_hi[a]);
    particles.retain_by_position(|x| !inside(x));
    let c0 = parameters.reference_sound_speed(depth).unwrap();
    let eos = Tait::new(parameters.rho0, c0).unwrap();
    let lattice = Lattice::new(dp).unwrap();
    let mut body = lattice.solid_box(
        box_lo,
        box_hi,
        ParticleKind::FixedBoundary,
        eos.reference_density(),
        BOX,
    );
    lattice
        .set_hydrostatic(&mut body, &eos, parameters.gravity, depth)
        .unwrap();
    particles.append(&body);
    let mut sim = SimulationBuilder::new(particles, parameters, lo, hi)
        .build()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let probe = LoadProbe::new("box", BOX, 0.3 * 0.1);
    // The moment about the box's lower left corner and about its centre line's point
    // at the waterline.
    let corner = LoadProbe {
        moment_about: Some([0.35, 0.0, 0.2]),
        ..LoadProbe::new("corner", BOX, 0.3 * 0.1)
    };
    let centre = LoadProbe {
        moment_about: Some([0.5, 0.0, 0.3]),
        ..LoadProbe::new("centre", BOX, 0.3 * 0.1)
    };
    let mut loads = LoadRecorder::create(
        dir.path().join("loads.csv"),
        2,
        vec![probe, corner, centre],
        1000.0,
        9.81,
        0.01,
    )
    .unwrap();
    sim.run_until(0.3, &mut loads).unwrap();
    let late: Vec<_> = loads.samples().iter().filter(|(t, _)| *t > 0.15).collect();
    let mean = |c: usize| late.iter().map(|(_, v)| v[c].unwrap()).sum::<f64>() / late.len() as f64;
    let (fx, fz, cz) = (mean(0), mean(1), mean(3));
    let buoyancy = 1000.0 * 9.81 * 0.3 * 0.1;
    eprintln!("F_x = {fx:.3} N/m, F_z = {fz:.3} N/m, buoyancy {buoyancy:.3} N/m");
    assert!(
        (fz / buoyancy - 1.0).abs() < 0.04,
        "F_z = {fz} N/m, buoyancy {buoyancy}"
    );
    assert!(fx.abs() < 0.01 * buoyancy, "F_x = {fx} N/m");
    // The coefficient with the submerged area as reference is 1.
    assert!((cz - 1.0).abs() < 0.04, "C_z = {cz}");
    // The buoyancy acts through the centre of buoyancy, under the box's centre x = 0.5;
    // the pressures on its two sides cancel in force and in moment. So about its lower
    // left corner M_y = -(0.15 m) F_z (M_y = (z - z_p) F_x - (x - x_p) F_z), and about a
    // point on the centre line it vanishes: a lever arm or a cross product the wrong
    // way round fails by the whole of it (measured on 2026-12-18: -44.185 N m/m against
    // -0.15 F_z = -44.185, and -1.5e-10 about the centre).
    let (m_corner, m_centre) = (mean(8), mean(13));
    eprintln!("M_y about the corner {m_corner:.4} N m/m, about the centre {m_centre:.2e}");
    assert!(
        (m_corner / (-0.15 * fz) - 1.0).abs() < 0.01,
        "M_y = {m_corner} N m/m against -0.15 F_z = {}",
        -0.15 * fz
    );
    assert!(
        m_centre.abs() < 0.01 * 0.15 * fz,
        "M_y about the centre {m_centre}"
    );
    // The recorder streamed what body_force gives.
    let f = body_force(&sim.state().particles, &sim.state().acceleration, BOX);
    let (names, rows) = sphwave_outputs::series::read_csv_series(loads.path().unwrap()).unwrap();
    assert_eq!(
        names,
        [
            "box_Fx",
            "box_Fz",
            "box_Cx",
            "box_Cz",
            "corner_Fx",
            "corner_Fz",
            "corner_Cx",
            "corner_Cz",
            "corner_My",
            "centre_Fx",
            "centre_Fz",
            "centre_Cx",
            "centre_Cz",
            "centre_My"
        ]
    );
    assert_eq!(rows.len(), loads.samples().len());
    assert!(f[1] > 0.5 * buoyancy);
}

fn block(dp: f64) -> sphwave::core::Particles<2> {
    let eos = Tait::new(1000.0, 20.0).unwrap();
    Lattice::new(dp)
        .unwrap()
        .fluid_block(
            Vector2::new(-0.3, -0.3),
            Vector2::new(0.3, 0.3),
            0.3,
            0.0,
            &eos,
            BodyId(0),
        )
        .unwrap()
}

/// The SPH curl of a linear field is exact where the kernel's support is full: a shear
/// flow u = gamma z has vorticity -gamma, a uniform flow none, away from the edges.
#[test]
fn the_vorticity_of_shear_and_uniform_flows() {
    let dp = 0.01;
    let kernel = WendlandC2::<2>::new(2f64.sqrt() * dp).unwrap();
    let (lo, hi) = (Vector2::new(-1.0, -1.0), Vector2::new(1.0, 1.0));
    let gamma = 3.0;
    let mut p = block(dp);
    for i in 0..p.len() {
        p.velocity[i] = Vector2::new(gamma * p.position[i][1] + 0.7, -0.2);
    }
    let w = vorticity_2d(&p, &kernel, lo, hi).unwrap();
    let interior: Vec<usize> = (0..p.len())
        .filter(|&i| p.position[i].abs().max() < 0.25)
        .collect();
    assert!(interior.len() > 1000);
    for &i in &interior {
        assert!(
            (w[i] / -gamma - 1.0).abs() < 1e-2,
            "omega = {} at {}",
            w[i],
            p.position[i]
        );
    }
    for i in 0..p.len() {
        p.velocity[i] = Vector2::new(0.7, -0.2);
    }
    let w = vorticity_2d(&p, &kernel, lo, hi).unwrap();
    assert!(w.iter().all(|w| w.abs() < 1e-9));
}

/// Frames read back by vtkio: every particle, with its fields, and a collection that
/// lists each frame with its time.
#[test]
fn frames_are_readable_paraview_files() {
    let p = block(0.05);
    let dir = tempfile::tempdir().unwrap();
    let mut frames = VtkFrames::create(dir.path().join("frames"), "case").unwrap();
    let speed = sphwave::fields::speeds(&p);
    let field = [sphwave_outputs::vtk::ScalarField {
        name: "speed",
        values: &speed,
    }];
    let first = frames.write(0.0, &p, &field).unwrap();
    frames.write(0.5, &p, &field).unwrap();
    let vtk = vtkio::Vtk::import(&first).unwrap();
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    let piece = pieces[0].load_piece_data(None).unwrap();
    assert_eq!(piece.num_points(), p.len());
    let names: Vec<&str> = piece.data.point.iter().map(|a| a.name()).collect();
    for name in ["id", "velocity", "density", "pressure", "speed"] {
        assert!(names.contains(&name), "{name} missing from {names:?}");
    }
    let pvd = std::fs::read_to_string(frames.collection_path()).unwrap();
    assert!(pvd.contains("timestep=\"0.500000\"") && pvd.contains("case_00001.vtu"));
    // No temporary file is left behind.
    let leftovers = std::fs::read_dir(dir.path().join("frames"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".tmp")
        })
        .count();
    assert_eq!(leftovers, 0);
}

/// A frame reads back as it was written: every point, kind and field to the bit (the
/// XML is written in full precision), and a file that is not a frame is refused naming
/// it.
#[test]
fn frames_read_back_bit_for_bit() {
    let p = block(0.05);
    let dir = tempfile::tempdir().unwrap();
    let mut frames = VtkFrames::create(dir.path(), "case").unwrap();
    let speed = sphwave::fields::speeds(&p);
    let field = [sphwave_outputs::vtk::ScalarField {
        name: "speed",
        values: &speed,
    }];
    let path = frames.write(0.0, &p, &field).unwrap();
    let frame = sphwave_outputs::frame_readers::VtuFrame::read(&path).unwrap();
    let xz: Vec<(f64, f64)> = p.position.iter().map(|x| (x[0], x[1])).collect();
    assert_eq!(frame.xz(), xz);
    assert_eq!(frame.kinds().unwrap(), p.kind);
    assert_eq!(frame.scalar("speed").unwrap(), &speed[..]);
    assert_eq!(frame.scalar("density").unwrap(), &p.density[..]);
    assert!(frame.scalar("vorticity").is_none());
    let bad = dir.path().join("not_a_frame.vtu");
    std::fs::write(&bad, "hello").unwrap();
    let err = sphwave_outputs::frame_readers::VtuFrame::read(&bad)
        .unwrap_err()
        .to_string();
    assert!(err.contains("not_a_frame.vtu"), "{err}");
}

/// The load filter is the moving average its doc describes: its gain on a sinusoid of
/// frequency f, sampled densely, is sinc(pi f T) for a window T. A wave-scale signal
/// (f T = 0.05) keeps 99.6 % of its amplitude; one at f = 1 / T vanishes; one at
/// f T = 0.5 keeps 2 / pi. A filter that lagged, or averaged over a wrong width, fails.
#[test]
fn the_load_filter_has_the_gain_of_a_centred_moving_average() {
    use sphwave_outputs::loads::moving_average;
    let (window, dt) = (0.2, 0.001);
    let gain = |f_times_window: f64| {
        let f = f_times_window / window;
        let series: Vec<(f64, f64)> = (0..20_000)
            .map(|k| {
                let t = k as f64 * dt;
                (t, (2.0 * std::f64::consts::PI * f * t).sin())
            })
            .collect();
        let smooth = moving_average(&series, window);
        // Away from the ends: the filtered amplitude (the raw one is 1).
        let inner = &smooth[1000..19_000];
        inner.iter().map(|p| p.1.abs()).fold(0.0, f64::max)
    };
    let sinc = |x: f64| x.sin() / x;
    let pi = std::f64::consts::PI;
    // Dense samples: 201 per window, so the discrete average is within 0.5 % of sinc.
    assert!(
        (gain(0.05) - sinc(pi * 0.05)).abs() < 5e-3,
        "{}",
        gain(0.05)
    );
    assert!((gain(0.5) - 2.0 / pi).abs() < 5e-3, "{}", gain(0.5));
    assert!(gain(1.0) < 5e-3, "{}", gain(1.0));
    // Zero phase: the filtered slow signal peaks where the raw one does.
    let series: Vec<(f64, f64)> = (0..2001)
        .map(|k| {
            let t = k as f64 * dt;
            (t, (-((t - 1.0) / 0.3).powi(2)).exp())
        })
        .collect();
    let smooth = moving_average(&series, window);
    let peak = smooth.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap().0;
    assert!((peak - 1.0).abs() <= dt, "peak at {peak} s");
    // No window: the series unchanged.
    assert_eq!(moving_average(&series, 0.0), series);
}

/// Measuring needs no file: a series kept in memory takes the same samples as one that
/// writes, and one that starts writing part way ([`sphwave_outputs::series::SampledSeries::write_to`])
/// ends with the same bytes on disk as one that wrote from the start.
#[test]
fn a_series_measures_without_a_file_and_writes_the_same_bytes_when_asked() {
    use sphwave_outputs::series::SampledSeries;
    let dir = tempfile::tempdir().unwrap();
    let (early, late) = (dir.path().join("early.csv"), dir.path().join("late.csv"));
    let mut from_start = SampledSeries::create(&early, &["a", "b"], 0.1).unwrap();
    let mut in_memory = SampledSeries::new(&["a", "b"], 0.1);
    for k in 0..40 {
        let t = 0.0137 * k as f64;
        let values = vec![Some(t.sin()), (k % 3 != 0).then_some(t)];
        if k == 17 {
            in_memory.write_to(&late).unwrap();
        }
        for s in [&mut from_start, &mut in_memory] {
            if s.is_due(t) {
                s.record(t, values.clone()).unwrap();
            }
        }
    }
    assert_eq!(in_memory.samples(), from_start.samples());
    assert_eq!(in_memory.samples().len(), 6);
    assert_eq!(
        std::fs::read(&late).unwrap(),
        std::fs::read(&early).unwrap()
    );
    assert!(SampledSeries::new(&["a"], 0.1).path().is_none());
}
