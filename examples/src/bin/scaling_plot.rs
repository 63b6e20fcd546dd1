//! Plots a scaling study recorded by `dam-break --record FILE`: particle-steps per second
//! against the number of particles, one curve per dimension and thread count. Repeated
//! runs of one case are summarised by their median, and the medians are printed as a
//! Markdown table (with the speed-up from 1 to 2 threads) for docs/performance.md.

use anyhow::{Context, Result, bail};
use sphwave_examples::plots::{Curve, line_chart};
use std::collections::BTreeMap;

/// The runs of one case: (dimension, threads, particles).
type Key = (u32, u32, u64);

/// The median of `values` (not empty).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

/// Prints an error as its message and causes alone, whatever `RUST_BACKTRACE` says
/// (`sphwave_cli::reports`).
fn main() -> std::process::ExitCode {
    sphwave_cli::reports::exit_with(try_main())
}

/// The program.
fn try_main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let (Some(input), Some(output)) = (args.next(), args.next()) else {
        bail!("usage: scaling-plot RECORD.csv OUTPUT.png");
    };
    let text = std::fs::read_to_string(&input).with_context(|| format!("reading {input}"))?;
    // Speeds (particle-steps/s) and peak bytes per particle of every run of a case.
    let mut runs: BTreeMap<Key, (Vec<f64>, Vec<f64>)> = BTreeMap::new();
    for (k, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() < 7 {
            bail!("{input}, line {}: expected 7 fields", k + 1);
        }
        let parse = |i: usize| -> Result<f64> {
            f[i].parse()
                .with_context(|| format!("{input}, line {}: field {}", k + 1, i + 1))
        };
        let key = (parse(0)? as u32, parse(1)? as u32, parse(2)? as u64);
        let entry = runs.entry(key).or_default();
        entry.0.push(parse(5)?);
        entry.1.push(parse(6)?);
    }
    let mut medians: BTreeMap<Key, (f64, f64, usize)> = BTreeMap::new();
    for (key, (speeds, bytes)) in &mut runs {
        medians.insert(*key, (median(speeds), median(bytes), speeds.len()));
    }

    println!(
        "| dim | particles | runs | 1 thread (M particle-steps/s) | 2 threads | speed-up | peak bytes per particle |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for (&(dim, threads, particles), &(one, bytes, count)) in &medians {
        if threads != 1 {
            continue;
        }
        let two = medians.get(&(dim, 2, particles)).map(|m| m.0);
        let (two_text, ratio) = match two {
            Some(t) => (format!("{:.2}", t / 1e6), format!("{:.2}", t / one)),
            None => (String::from("-"), String::from("-")),
        };
        println!(
            "| {dim}D | {particles} | {count} | {:.2} | {two_text} | {ratio} | {bytes:.0} |",
            one / 1e6
        );
    }

    let mut curves: BTreeMap<(u32, u32), Vec<(f64, f64)>> = BTreeMap::new();
    for (&(dim, threads, particles), &(speed, _, _)) in &medians {
        curves
            .entry((dim, threads))
            .or_default()
            .push(((particles as f64).log10(), speed / 1e6));
    }
    let labels: Vec<String> = curves
        .keys()
        .map(|(d, t)| format!("{d}D, {t} thread(s)"))
        .collect();
    let series: Vec<Curve<'_>> = curves
        .values()
        .zip(&labels)
        .map(|(points, label)| Curve {
            label,
            points,
            markers: true,
        })
        .collect();
    line_chart(
        std::path::Path::new(&output),
        "sphwave dam break: speed against size (medians)",
        "log10(particles)",
        "million particle-steps / s",
        &series,
    )
    .with_context(|| format!("writing {output}"))?;
    Ok(())
}
