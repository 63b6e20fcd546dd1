//! A picture of one ParaView frame of any run (`sphwave run`, the examples): the fluid
//! particles coloured by a field, the boundary particles grey. For the docs' pictures
//! of a scenario's geometry and flow, from the run's own frames.
//!
//! `frame-picture out/seawall_bar/frames/seawall_bar_00000.vtu --field speed --out geometry.png`

use anyhow::{Context, Result, bail};
use clap::Parser;
use sphwave::core::{ParticleKind, Real};
use sphwave_examples::plots::{ParticlePicture, particle_picture};
use sphwave_outputs::frame_readers::VtuFrame;
use std::path::PathBuf;

/// Draws one frame of a 2D run as a PNG.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// The frame (`.vtu`, from a run's `frames/` folder).
    frame: PathBuf,
    /// The picture to write (PNG).
    #[arg(long)]
    out: PathBuf,
    /// The field that colours the fluid (any one-component field of the frame:
    /// speed, pressure, density, vorticity, ...).
    #[arg(long, default_value = "speed")]
    field: String,
    /// The colour scale's ends, LOW,HIGH (default: the field's range over the fluid).
    #[arg(long, value_parser = pair, allow_hyphen_values = true)]
    range: Option<(Real, Real)>,
    /// The window X0,X1,Z0,Z1 in metres (default: every particle).
    #[arg(long, value_parser = window, allow_hyphen_values = true)]
    window: Option<(Real, Real, Real, Real)>,
    /// The title (default: the frame's file name and the field).
    #[arg(long)]
    title: Option<String>,
}

/// `LOW,HIGH`.
fn pair(s: &str) -> Result<(Real, Real), String> {
    match numbers(s)?.as_slice() {
        &[a, b] if a < b => Ok((a, b)),
        _ => Err(format!("expected LOW,HIGH with LOW < HIGH, got {s:?}")),
    }
}

/// `X0,X1,Z0,Z1`.
fn window(s: &str) -> Result<(Real, Real, Real, Real), String> {
    match numbers(s)?.as_slice() {
        &[x0, x1, z0, z1] if x0 < x1 && z0 < z1 => Ok((x0, x1, z0, z1)),
        _ => Err(format!(
            "expected X0,X1,Z0,Z1 with X0 < X1 and Z0 < Z1, got {s:?}"
        )),
    }
}

/// Comma-separated finite numbers.
fn numbers(s: &str) -> Result<Vec<Real>, String> {
    s.split(',')
        .map(|t| match t.trim().parse::<Real>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!("{t:?} is not a finite number")),
        })
        .collect()
}

/// Prints an error as its message and causes alone, whatever `RUST_BACKTRACE` says
/// (`sphwave_cli::reports`).
fn main() -> std::process::ExitCode {
    sphwave_cli::reports::exit_with(try_main())
}

/// The program.
fn try_main() -> Result<()> {
    let args = Args::parse();
    let frame = VtuFrame::read(&args.frame)?;
    let Some(values) = frame.scalar(&args.field) else {
        bail!(
            "{}: no field `{}` (the frame has: {})",
            args.frame.display(),
            args.field,
            frame.scalar_names().join(", ")
        );
    };
    let kinds = frame
        .kinds()
        .with_context(|| format!("{}: no valid `kind` field", args.frame.display()))?;
    let xz = frame.xz();
    let (mut fluid, mut fluid_values, mut boundary) = (Vec::new(), Vec::new(), Vec::new());
    for ((p, k), v) in xz.iter().zip(&kinds).zip(values) {
        if *k == ParticleKind::Fluid {
            fluid.push(*p);
            fluid_values.push(*v);
        } else {
            boundary.push(*p);
        }
    }
    let range = args.range.unwrap_or_else(|| {
        let lo = fluid_values.iter().copied().fold(Real::INFINITY, Real::min);
        let hi = fluid_values
            .iter()
            .copied()
            .fold(Real::NEG_INFINITY, Real::max);
        if lo < hi { (lo, hi) } else { (lo, lo + 1.0) }
    });
    let window = args.window.unwrap_or_else(|| {
        let fold = |f: fn(&(Real, Real)) -> Real, min: bool| {
            xz.iter().map(f).fold(
                if min {
                    Real::INFINITY
                } else {
                    Real::NEG_INFINITY
                },
                if min { Real::min } else { Real::max },
            )
        };
        let (x0, x1) = (fold(|p| p.0, true), fold(|p| p.0, false));
        let (z0, z1) = (fold(|p| p.1, true), fold(|p| p.1, false));
        let pad = 0.02 * (x1 - x0).max(z1 - z0);
        (x0 - pad, x1 + pad, z0 - pad, z1 + pad)
    });
    let name = args
        .frame
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let title = args
        .title
        .unwrap_or_else(|| format!("{name}: {}", args.field));
    particle_picture(
        &args.out,
        &ParticlePicture {
            title: &title,
            fluid: &fluid,
            values: &fluid_values,
            boundary: &boundary,
            range,
            window,
            label: &args.field,
        },
    )?;
    println!(
        "{}: {} fluid and {} boundary particles, {} from {:.4} to {:.4}",
        args.out.display(),
        fluid.len(),
        boundary.len(),
        args.field,
        range.0,
        range.1
    );
    Ok(())
}
