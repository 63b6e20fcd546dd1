//! Case B at small resolutions: overtopping for H/d = 0.3 and none for 0.1, the series
//! written and parsed back, and the scenario file against the Rust-assembled case.

use sphwave::core::Real;
use sphwave_examples::solitary_box::{BoxCase, BoxResult};
use sphwave_scenarios::Scenario;
use sphwave_scenarios::runs::{Quiet, RunOptions};

/// A short flume (paddle at 30 m, far wall at 65 m) at d0/dp = 10, run until the crest
/// has passed the box.
///
/// In the paper's model (its eq. 3-5 as printed, Molteni-Colagrossi diffusion on every
/// fluid pair, h = 1.41 dp), not the main job's defaults: at d0/dp = 10 the freeboard
/// is two particles and the water that overtops the box one particle deep, and whether
/// the gauge on the box's top sees that layer depends on the model (with the defaults
/// it reads the box's bottom, measured 2026-12-16; issue 13 found the same margin with
/// the flume's length). The default model's overtopping is the main job's, at
/// d0/dp = 20 (0.156 m of water on the box's top; docs/solitary-box.md).
fn short_case(ratio: Real) -> BoxCase {
    let mut case = BoxCase {
        ratio,
        coefh: 1.0,
        diffusion: sphwave_scenarios::cases::DiffusionChoice::MolteniColagrossi,
        formulation: sphwave::fluid::Formulation::paper(),
        dp: 0.1,
        // The wave decides the overtopping, not the box's acoustic mode: coefsound 10
        // (the paper's) at half the steps of the main job's 20.
        coefsound: 10.0,
        paddle_x: 30.0,
        end_x: 65.0,
        settle: 0.5,
        frame_interval: 0.0,
        ..BoxCase::default()
    };
    let law = case.law().unwrap();
    use sphwave::wavemakers::SolitaryLaw;
    case.t_end =
        case.settle + 0.5 * law.duration() + (55.0 - case.paddle_x) / case.celerity() + 3.0;
    case
}

fn run(case: &BoxCase) -> (BoxResult, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    (case.run_in(dir.path()).unwrap(), dir)
}

/// The paper: overtopping at the box centre for H/d above 0.2 (freeboard 0.2 m), none
/// below. The wave of H/d = 0.3 is 0.1 m higher than the freeboard; that of 0.1 is
/// 0.1 m lower, and its run-up does not reach the box's centre.
#[test]
fn a_wave_of_0_3_overtops_the_box_and_one_of_0_1_does_not() {
    let (high, dir) = run(&short_case(0.3));
    let (low, _) = run(&short_case(0.1));
    eprintln!(
        "H/d 0.3: peaks {:?}, dCx {:.4}, dCz {:.4}; H/d 0.1: peaks {:?}, dCx {:.4}, dCz {:.4}",
        high.peaks, high.delta_cx, high.delta_cz, low.peaks, low.delta_cx, low.delta_cz
    );
    assert!(
        high.overtopped,
        "H/d = 0.3 did not overtop: {:?}",
        high.peaks
    );
    assert!(!low.overtopped, "H/d = 0.1 overtopped: {:?}", low.peaks);
    // The upstream gauge sees the incoming crest: within 30 % of H at this coarse
    // resolution for the higher wave (numerical damping lowers it).
    let up = high.peaks[0].1;
    assert!(up > 0.7 * 0.3 && up < 1.3 * 0.3, "peak at 35 m: {up}");
    // Loads grow with the wave, the vertical range more than the horizontal (paper fig. 7).
    assert!(high.delta_cz > low.delta_cz && high.delta_cx > low.delta_cx);
    assert!(high.delta_cz > high.delta_cx);
    // The series are on disk and parse back to what the run kept.
    let name = high.summary.gauge_names.clone();
    let (cols, rows) =
        sphwave_outputs::series::read_csv_series(dir.path().join("box_Hd0.300_gauges.csv"))
            .unwrap();
    assert_eq!(cols, name);
    assert_eq!(rows.len(), high.summary.gauges.len());
    let (cols, rows) =
        sphwave_outputs::series::read_csv_series(dir.path().join("box_Hd0.300_loads.csv")).unwrap();
    assert_eq!(cols, ["box_Fx", "box_Fz", "box_Cx", "box_Cz"]);
    assert_eq!(rows.len(), high.summary.loads.len());
    assert!(rows.len() as Real > 0.9 * high.summary.gauges.len() as Real);
}

/// `examples/solitary_box.toml` builds the same particles, parameters, wave maker,
/// gauges and probes as `BoxCase::default()`.
#[test]
fn the_scenario_file_builds_the_rust_case() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/solitary_box.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let from_file = Scenario::parse(&text, path)
        .unwrap()
        .build(path, &text)
        .unwrap();
    let rust = BoxCase::default().case().unwrap();
    assert_eq!(from_file.name, rust.name);
    assert_eq!(from_file.particles.len(), rust.particles.len());
    assert_eq!(from_file.particles, rust.particles);
    assert_eq!(from_file.parameters, rust.parameters);
    assert_eq!(from_file.physics, rust.physics);
    assert_eq!(from_file.pistons, rust.pistons);
    assert_eq!(from_file.probes, rust.probes);
    let close = |a: Real, b: Real| (a - b).abs() < 1e-9;
    for a in 0..2 {
        assert!(close(from_file.domain.0[a], rust.domain.0[a]));
        assert!(close(from_file.domain.1[a], rust.domain.1[a]));
    }
    assert_eq!(from_file.gauges.len(), rust.gauges.len());
    for (f, r) in from_file.gauges.iter().zip(&rust.gauges) {
        assert_eq!(f.name, r.name);
        assert!(close(f.x, r.x) && close(f.z_min, r.z_min) && close(f.z_max, r.z_max));
    }
    let (fo, ro) = (&from_file.output, &rust.output);
    assert!(close(fo.t_end, ro.t_end) && close(fo.sample_interval, ro.sample_interval));
    assert!(close(fo.frame_interval, ro.frame_interval) && close(fo.ranges_from, ro.ranges_from));
    assert_eq!(fo.frame_times.len(), ro.frame_times.len());
    for (a, b) in fo.frame_times.iter().zip(&ro.frame_times) {
        assert!((a - b).abs() < 1e-3, "frame time {a} against {b}");
    }
}

fn files(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    sphwave_scenarios::runs::output_files(dir).unwrap()
}

/// Case B at d0/dp = 10 on a short flume for 1.5 s, through the main job's whole
/// pipeline (series, loads, frames, pictures, figures, summary), at 1 and 2 threads:
/// the same bytes in every file. The summary's wall-time and speed columns are the one
/// exception, and are cut before the comparison.
#[test]
fn case_b_outputs_do_not_depend_on_the_thread_count() {
    use sphwave_examples::solitary_box::{write_figures, write_pictures, write_summary};
    let case = BoxCase {
        dp: 0.1,
        paddle_x: 40.0,
        end_x: 65.0,
        settle: 0.2,
        t_end: 1.5,
        frame_interval: 0.5,
        ..BoxCase::default()
    };
    let run_with = |threads: usize| {
        let dir = tempfile::tempdir().unwrap();
        let built = case.case().unwrap();
        let out = dir.path().to_path_buf();
        let mut hook =
            |frame: &sphwave_scenarios::runs::Frame<'_>| write_pictures(&out, "pic", frame);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let summary = pool
            .install(|| {
                sphwave_scenarios::run(
                    &built,
                    dir.path(),
                    &RunOptions::default(),
                    &mut Quiet,
                    &mut hook,
                )
            })
            .unwrap();
        let results = [BoxResult::new(&case, summary)];
        write_summary(&dir.path().join("summary.csv"), &results).unwrap();
        write_figures(dir.path(), &results).unwrap();
        // The folder reads back (`results-table box-figures`): the ranges and the filter
        // as written (6 and 4 decimals) and the series to the CSV's 9 digits.
        let back = BoxResult::read_all(dir.path()).unwrap();
        assert_eq!(back.len(), 1);
        let (r, b) = (&results[0], &back[0]);
        // (The short run ends before the wave's passage: its ranges are NaN.)
        let same = |x: f64, y: f64| (x.is_nan() && y.is_nan()) || (x - y).abs() < 1e-6;
        assert!(
            same(b.delta_cx, r.delta_cx) && same(b.delta_cz, r.delta_cz),
            "ranges {:?} read back as {:?}",
            (r.delta_cx, r.delta_cz),
            (b.delta_cx, b.delta_cz)
        );
        assert!(
            (b.filter_window - r.filter_window).abs() <= 5e-5,
            "written to 4 decimals"
        );
        for name in ["x35", "x60", "box_Cz"] {
            let pick = |s: &sphwave_scenarios::RunSummary| {
                if name.starts_with("box") {
                    s.load(name)
                } else {
                    s.gauge(name)
                }
                .unwrap()
            };
            let (written, read) = (pick(&r.summary), pick(&b.summary));
            assert_eq!(written.len(), read.len(), "{name}");
            for (w, q) in written.iter().zip(&read) {
                assert!(
                    (w.0 - q.0).abs() < 1e-6 && (w.1 - q.1).abs() <= 1e-8 * w.1.abs().max(1e-3),
                    "{name}: {w:?} read back as {q:?}"
                );
            }
        }
        let mut f = files(dir.path());
        let summary = String::from_utf8(f["summary.csv"].clone()).unwrap();
        let cut: String = summary
            .lines()
            .map(|l| l.rsplitn(3, ',').nth(2).unwrap_or(l).to_owned() + "\n")
            .collect();
        f.insert("summary.csv".into(), cut.into_bytes());
        (f, dir)
    };
    let (one, _a) = run_with(1);
    let (two, _b) = run_with(2);
    assert!(one.keys().any(|k| k.ends_with(".png")) && one.keys().any(|k| k.ends_with(".vtu")));
    assert_eq!(
        one.keys().collect::<Vec<_>>(),
        two.keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &one {
        assert!(
            bytes == &two[name],
            "{name} differs between 1 and 2 threads"
        );
    }
}

/// The main job compares itself with the finest run on record: the record parses, holds
/// the main job's own model (so a change of the defaults that leaves the convergence
/// study behind fails here), and a coarser run's distance is its relative difference.
#[test]
fn the_main_job_measures_its_distance_from_the_finest_run_on_record() {
    use sphwave_examples::solitary_box::{FINEST_ON_RECORD, RecordedRun};
    let record = RecordedRun::parse_all(FINEST_ON_RECORD, std::path::Path::new("record")).unwrap();
    assert_eq!(record.len(), 1);
    let finest = &record[0];
    let main = BoxCase::default();
    assert_eq!(
        finest.configuration,
        main.configuration(),
        "the main job's defaults changed: rerun its convergence study (scripts/convergence-study.sh) and update FINEST_ON_RECORD"
    );
    assert_eq!(finest.ratio, main.ratio);
    assert!(
        finest.dp < main.dp,
        "the record at dp {} is no finer",
        finest.dp
    );
    let window = main.load_filter_window().unwrap();
    assert!(
        (finest.filter_window - window).abs() < 1e-4,
        "{} against {window}",
        finest.filter_window
    );

    let coarse = RecordedRun {
        dp: main.dp,
        values: finest.values.map(|v| 1.1 * v),
        ..finest.clone()
    };
    assert_eq!(coarse.finest_on_record().as_ref(), Some(finest));
    for (_, d) in coarse.distance_from(finest) {
        approx::assert_relative_eq!(d, 0.1, epsilon = 1e-12);
    }
    // Only a finer run of the same model and height counts.
    assert_eq!(finest.finest_on_record(), None);
    let other_model = RecordedRun {
        configuration: coarse.configuration.replace("dbc", "mdbc"),
        ..coarse.clone()
    };
    assert_eq!(other_model.finest_on_record(), None);
    let other_filter = RecordedRun {
        filter_window: 2.0 * coarse.filter_window,
        ..coarse.clone()
    };
    assert_eq!(other_filter.finest_on_record(), None);
    let other_height = RecordedRun {
        ratio: 0.1,
        ..coarse
    };
    assert_eq!(other_height.finest_on_record(), None);
}

/// A damaged summary names its line and field.
#[test]
fn a_damaged_summary_names_the_line_and_the_field() {
    use sphwave_examples::solitary_box::RecordedRun;
    let path = std::path::Path::new("summary.csv");
    let header = FINEST_HEADER;
    let bad = format!("{header}\n0.3,0.05,model,x,0.4,0,0,0,0,0,0,0,0.3,0.3,0.1,yes,1,1,1,1,1\n");
    let e = RecordedRun::parse_all(&bad, path).unwrap_err().to_string();
    assert!(
        e.contains("summary.csv") && e.contains("line 2") && e.contains("Delta C_x"),
        "{e}"
    );
    let e = RecordedRun::parse_all("H/d,dp_m\n", path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("configuration"), "{e}");
}

const FINEST_HEADER: &str = "H/d,dp_m,configuration,delta_Cx,delta_Cz,delta_Cx_raw,delta_Cz_raw,delta_Cx_run,delta_Cz_run,filter_window_s,event_from_s,event_to_s,peak_x35_m,peak_x52.5_m,peak_x60_m,overtopping,max_speed_m_s,particles,steps,wall_time_s,particle_steps_per_s";
