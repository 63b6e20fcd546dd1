//! Paper case A at CI-sized resolutions (d/dp = 20 for H/d = 0.4, 14 for 0.1): the
//! Rayleigh piston makes the right solitary wave, and the gauge sees it.
//!
//! Bounds. With the default model (h = 1.70 dp, Fourtakas diffusion on every fluid
//! pair; docs/validation.md, "Case A") the small wave meets the paper's own error at
//! d/dp = 20 already at d/dp = 14, at a third of the cost: L2 below its 0.005 (0.0033
//! measured here on 2026-12-22, crest +3.5 %, arrival +0.1 %; 0.0032 in the documented
//! run docs/data/case-a/d14, 0.0020 at d/dp = 20; 0.0028 here with the diffusion off
//! next to walls, the default until 2026-12-22; 0.0057 at d/dp = 20 with the earlier
//! h = 1.41 dp and Molteni-Colagrossi diffusion, which this bound fails). The high wave
//! is held to L2 below 0.02 (0.0147 over 4 s measured) and to the crest within 10 % of H
//! (+1.0 % measured; the paper's d/dp = 71 overshoots by 5.8 %); both to the arrival
//! within 3 % of theory. Each L2 bound
//! is checked against the L2 of two wrong answers computed from theory itself: no wave
//! at all (a paddle that does not move), and the right wave 10 % late (a wrong celerity
//! or a mis-timed paddle).

use sphwave::core::Real;
use sphwave_examples::solitary_flume::{FlumeCase, half_height_centre, l2_error};

fn case(ratio: Real, t_end: Real) -> FlumeCase {
    FlumeCase {
        ratio,
        // d/dp = 20 for the high wave, 14 for the small one (see the bounds above).
        dp_ratio: if ratio > 0.2 { 0.05 } else { 1.0 / 14.0 },
        // 4 m keeps the reflection from the gauge until after t_end (see FlumeCase).
        length: 4.0,
        t_end,
        // c0 = 10 sqrt(g d) = 11.8 m/s, 30 times the largest flow speed of the H/d = 0.4
        // wave (0.4 m/s), so Mach < 0.04; it halves the steps of coefsound 20.
        coefsound: 10.0,
        ..FlumeCase::default()
    }
}

fn check(ratio: Real, t_end: Real, l2_bound: Real) {
    let dir = tempfile::tempdir().unwrap();
    let c = case(ratio, t_end);
    let r = c.run(dir.path()).unwrap();
    r.write(dir.path()).unwrap();
    let h = c.height();
    eprintln!(
        "H/d = {ratio}: L2 {:.4}, crest {:.4} m vs H {h:.4} m, crest at {:.3} s vs {:.3} s",
        r.l2, r.crest, r.crest_time, r.theory_crest_time
    );
    // The series streamed to disk parses and holds every sample.
    let (_, rows) = sphwave_outputs::series::read_csv_series(
        dir.path().join(format!("flume_Hd{ratio:.2}_gauges.csv")),
    )
    .unwrap();
    assert_eq!(rows.len(), r.measured.len());
    assert!(r.measured.len() as Real >= t_end / 0.02 - 1.0);
    assert!(dir.path().join(format!("case_a_Hd{ratio:.2}.png")).exists());

    assert!(
        (r.crest / h - 1.0).abs() < 0.10,
        "crest {} m against H = {h} m",
        r.crest
    );
    // The theory's own half-height centre is its crest time: the estimator is unbiased.
    assert!((half_height_centre(&r.theory) - r.theory_crest_time).abs() < 0.01);
    assert!(
        (r.crest_time / r.theory_crest_time - 1.0).abs() < 0.03,
        "crest at {} s, theory {} s",
        r.crest_time,
        r.theory_crest_time
    );

    let flat: Vec<(Real, Real)> = r.theory.iter().map(|&(t, _)| (t, 0.0)).collect();
    let law = c.law().unwrap();
    let late: Vec<(Real, Real)> = r
        .theory
        .iter()
        .map(|&(t, _)| (t, c.theory(&law, t / 1.1)))
        .collect();
    let l2_flat = l2_error(c.depth, &flat, &r.theory);
    let l2_late = l2_error(c.depth, &late, &r.theory);
    eprintln!("  wrong answers: no wave L2 {l2_flat:.4}, 10 % late L2 {l2_late:.4}");
    assert!(
        l2_bound < 0.5 * l2_flat.min(l2_late),
        "the bound {l2_bound} would not catch a wrong wave"
    );
    assert!(r.l2 < l2_bound, "L2 = {} above {l2_bound}", r.l2);
}

#[test]
fn solitary_wave_h_over_d_0_4() {
    check(0.4, 3.0, 0.02);
}

#[test]
fn solitary_wave_h_over_d_0_1() {
    check(0.1, 4.0, 0.005);
}

/// `summary.csv` gathers one row per height across calls: a height run again replaces
/// its row, the others stay, sorted by H/d; a folder holding another kind of summary is
/// refused with the file's name.
#[test]
fn the_summary_keeps_one_row_per_height_across_calls() {
    use sphwave_examples::solitary_flume::{FlumeResult, SUMMARY_HEADER};
    let dir = tempfile::tempdir().unwrap();
    let result = |ratio: Real, l2: Real| FlumeResult {
        case: case(ratio, 1.0),
        measured: Vec::new(),
        theory: Vec::new(),
        l2,
        crest: 0.9 * case(ratio, 1.0).height(),
        crest_time: 2.0,
        theory_crest_time: 2.1,
        celerity: 1.3,
        particles: 100,
        steps: 10,
        wall_time: 1.0,
    };
    result(0.4, 0.02).record(dir.path()).unwrap();
    result(0.1, 0.01).record(dir.path()).unwrap();
    result(0.4, 0.03).record(dir.path()).unwrap();
    let text = std::fs::read_to_string(dir.path().join("summary.csv")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert_eq!(lines[0], SUMMARY_HEADER);
    let fields = |l: &str| l.split(',').map(String::from).collect::<Vec<_>>();
    assert_eq!(fields(lines[1])[0], "0.1");
    assert_eq!(
        (fields(lines[2])[0].as_str(), fields(lines[2])[4].as_str()),
        ("0.4", "0.030000")
    );
    assert_eq!(fields(lines[1])[5], "0.90000");
    assert_eq!(fields(lines[1]).len(), SUMMARY_HEADER.split(',').count());

    std::fs::write(dir.path().join("summary.csv"), "H/d,dp_m,configuration\n").unwrap();
    let e = result(0.1, 0.01)
        .record(dir.path())
        .unwrap_err()
        .to_string();
    assert!(e.contains("summary.csv") && e.contains("line 1"), "{e}");
}
