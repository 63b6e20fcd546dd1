//! Plots a scaling study recorded by `dam-break --record FILE`: particle-steps per second
//! against the number of particles, one curve per dimension and thread count.

use anyhow::{Context, Result, bail};
use sphwave_examples::plots::{Curve, line_chart};
use std::collections::BTreeMap;

fn main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let (Some(input), Some(output)) = (args.next(), args.next()) else {
        bail!("usage: scaling-plot RECORD.csv OUTPUT.png");
    };
    let text = std::fs::read_to_string(&input).with_context(|| format!("reading {input}"))?;
    let mut curves: BTreeMap<(u32, u32), Vec<(f64, f64)>> = BTreeMap::new();
    for (k, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() < 6 {
            bail!("{input}, line {}: expected 7 fields", k + 1);
        }
        let parse = |i: usize| -> Result<f64> {
            f[i].parse()
                .with_context(|| format!("{input}, line {}: field {}", k + 1, i + 1))
        };
        let key = (parse(0)? as u32, parse(1)? as u32);
        curves
            .entry(key)
            .or_default()
            .push((parse(2)?.log10(), parse(5)? / 1e6));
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
        "sphwave dam break: speed against size",
        "log10(particles)",
        "million particle-steps / s",
        &series,
    )
    .with_context(|| format!("writing {output}"))?;
    Ok(())
}
