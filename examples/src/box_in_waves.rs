//! The paper's box (case B) in regular waves (issue 43, `examples/box_regular_waves.toml`):
//! what a run's own series say of the box's loads in a wave train, read as a
//! laboratory reads its records. The incident and reflected waves ahead of the box from
//! its three gauges by Mansard & Funke (1980); the load coefficients C = F / (rho0 g A)
//! (Lin et al. 2022, eq. 20) as their mean and the amplitudes of their first and second
//! harmonics at the wave's frequency (Fourier coefficients over whole periods,
//! `sphwave_analysis::harmonics`, which the load's particle noise does not bias as a
//! range from its largest and smallest values would); the first harmonic also per unit
//! incident wave height, C_1 / (H_i / d), the transfer function a design reads.
//!
//! A row per run, one run a period:
//! `sphwave run examples/box_regular_waves.toml --out OUT` with `period` changed
//! (`scripts/box-waves-study.sh`), then `results-table box-waves PICTURE T=DIR...`.

use crate::plots::{Curve, line_chart};
use crate::records::{resampled, run_columns};
use anyhow::{Result, bail};
use sphwave::core::Real;
use sphwave::wavemakers::linear::LinearWave;
use sphwave_analysis::harmonics::fourier_coefficient;
use sphwave_analysis::reflections::{GaugeArray, mansard_funke};
use std::f64::consts::PI;
use std::path::Path;

/// The scenario's still depth (m).
pub const DEPTH: Real = 1.0;
/// Its paddle's face at rest (m).
pub const PADDLE_X: Real = 20.0;
/// The box's front face (m).
pub const BOX_FRONT: Real = 50.0;
/// Its three gauges for Mansard & Funke (name, x in m), ahead of the box.
pub const GAUGES: [(&str, Real); 3] = [("x35", 35.0), ("x35.72", 35.72), ("x36.8", 36.8)];
/// Its load probe.
pub const PROBE: &str = "box";
/// The interval the records are resampled to (s): the scenario's sample interval.
const DT: Real = 0.02;

/// What one run says of the box in its wave train.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxInWaves {
    /// The wave's period T (s).
    pub period: Real,
    /// The window analysed (s): whole periods from the waves' arrival at the box.
    pub window: (Real, Real),
    /// The incident wave's height from its Hm0, H_i = Hm0 / sqrt(2) (m).
    pub incident_height: Real,
    /// The reflected wave's Hm0 over the incident's.
    pub reflection: Real,
    /// C_x's and C_z's means over the window.
    pub mean: [Real; 2],
    /// C_x's and C_z's first-harmonic amplitudes.
    pub first: [Real; 2],
    /// C_x's and C_z's second-harmonic amplitudes.
    pub second: [Real; 2],
}

impl BoxInWaves {
    /// When the waves at the box are whole: the paddle's two-period ramp, the front's
    /// travel from the paddle to the box at the group velocity, then two periods.
    ///
    /// # Errors
    /// A period that linear theory refuses on the scenario's depth.
    pub fn settled(period: Real) -> Result<Real> {
        let wave = LinearWave::new(0.01, period, DEPTH, 9.81)?;
        Ok(4.0 * period + (BOX_FRONT - PADDLE_X) / wave.group_velocity())
    }

    /// Reads the run folder `dir` of the scenario at `period`: its `*_gauges.csv` and
    /// `*_loads.csv`, over the whole periods from [`BoxInWaves::settled`] to the end.
    ///
    /// # Errors
    /// A file, gauge or probe missing, or fewer than three whole periods to read.
    pub fn read(dir: &Path, period: Real) -> Result<Self> {
        // On the sampling grid, where the resampling interpolates nothing.
        let from = (Self::settled(period)? / DT).ceil() * DT;
        let gauges = columns(dir, "_gauges.csv", &GAUGES.map(|g| g.0), from)?;
        let loads = columns(
            dir,
            "_loads.csv",
            &[&format!("{PROBE}_Cx"), &format!("{PROBE}_Cz")],
            from,
        )?;
        let per_period = (period / DT).round() as usize;
        let length = gauges.iter().chain(&loads).map(Vec::len).min().unwrap_or(0);
        let periods = length / per_period;
        if periods < 3 {
            bail!(
                "{}: {periods} whole periods after the waves reach the box at {from:.1} s; at least 3 are needed",
                dir.display()
            );
        }
        let n = periods * per_period;
        let eta: Vec<Vec<Real>> = gauges
            .iter()
            .map(|g| g[..n].iter().map(|z| z - DEPTH).collect())
            .collect();
        let array = GaugeArray {
            x: GAUGES.map(|g| g.1),
            depth: DEPTH,
            gravity: 9.81,
        };
        let band = (0.8 / period, 1.2 / period);
        let split = mansard_funke([&eta[0], &eta[1], &eta[2]], DT, &array, band)?;
        let omega = 2.0 * PI / period;
        let harmonic =
            |k: usize, m: Real| fourier_coefficient(&loads[k][..n], DT, m * omega).norm();
        let mean = |k: usize| loads[k][..n].iter().sum::<Real>() / n as Real;
        Ok(Self {
            period,
            window: (from, from + n as Real * DT),
            incident_height: split.incident_hm0() / 2f64.sqrt(),
            reflection: split.reflected_hm0() / split.incident_hm0(),
            mean: [mean(0), mean(1)],
            first: [harmonic(0, 1.0), harmonic(1, 1.0)],
            second: [harmonic(0, 2.0), harmonic(1, 2.0)],
        })
    }

    /// The first harmonics per unit incident wave height, C_1 / (H_i / d).
    pub fn transfer(&self) -> [Real; 2] {
        self.first.map(|c| c / (self.incident_height / DEPTH))
    }
}

/// The columns `names` of the run folder's file ending in `suffix`, from `from` s on,
/// resampled every [`DT`] s by linear interpolation.
fn columns(dir: &Path, suffix: &str, names: &[&str], from: Real) -> Result<Vec<Vec<Real>>> {
    Ok(run_columns(dir, suffix, names)?
        .iter()
        .map(|samples| resampled(samples, Some(from), DT))
        .collect())
}

/// Prints the rows as a Markdown table.
pub fn print_table(rows: &[(String, BoxInWaves)]) {
    println!(
        "| run | T (s) | window (s) | H_i (m) | K_r | mean C_x | mean C_z | C_x1 | C_z1 | C_x2 | C_z2 | C_x1 / (H_i / d) | C_z1 / (H_i / d) |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for (name, r) in rows {
        let t = r.transfer();
        println!(
            "| {name} | {:.2} | {:.1}-{:.1} | {:.4} | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.3} | {:.3} |",
            r.period,
            r.window.0,
            r.window.1,
            r.incident_height,
            r.reflection,
            r.mean[0],
            r.mean[1],
            r.first[0],
            r.first[1],
            r.second[0],
            r.second[1],
            t[0],
            t[1]
        );
    }
}

/// Draws C_x1 / (H_i / d) and C_z1 / (H_i / d) against the period as a PNG at `path`.
///
/// # Errors
/// The picture cannot be written.
pub fn figure(rows: &[(String, BoxInWaves)], path: &Path) -> Result<()> {
    let mut sorted: Vec<&BoxInWaves> = rows.iter().map(|r| &r.1).collect();
    sorted.sort_by(|a, b| a.period.total_cmp(&b.period));
    let cx: Vec<(Real, Real)> = sorted.iter().map(|r| (r.period, r.transfer()[0])).collect();
    let cz: Vec<(Real, Real)> = sorted.iter().map(|r| (r.period, r.transfer()[1])).collect();
    let curves = [
        Curve {
            label: "C_x1 / (H_i / d)",
            points: &cx,
            markers: true,
        },
        Curve {
            label: "C_z1 / (H_i / d)",
            points: &cz,
            markers: true,
        },
    ];
    line_chart(
        path,
        "the box's first-harmonic loads per unit incident height",
        "T (s)",
        "C_1 / (H_i / d)",
        &curves,
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run folder of synthetic records: an incident wave of height `h` at the
    /// gauges (linear theory's wavenumber), C_x = a cos(omega t) + b cos(2 omega t)
    /// and C_z = 0.4 + c sin(omega t).
    fn synthetic(dir: &Path, period: Real, h: Real, [a, b, c]: [Real; 3]) {
        let k = LinearWave::new(h, period, DEPTH, 9.81)
            .unwrap()
            .wavenumber();
        let omega = 2.0 * PI / period;
        let (mut gauges, mut loads) = (
            String::from("time,x35,x35.72,x36.8\n"),
            String::from("time,box_Fx,box_Fz,box_Cx,box_Cz\n"),
        );
        for j in 0..3000 {
            let t = j as Real * DT;
            let eta = GAUGES.map(|g| DEPTH + 0.5 * h * (omega * t - k * g.1).cos());
            gauges += &format!("{t},{},{},{}\n", eta[0], eta[1], eta[2]);
            let cx = a * (omega * t).cos() + b * (2.0 * omega * t).cos();
            let cz = 0.4 + c * (omega * t).sin();
            loads += &format!("{t},0,0,{cx},{cz}\n");
        }
        std::fs::write(dir.join("box_regular_gauges.csv"), gauges).unwrap();
        std::fs::write(dir.join("box_regular_loads.csv"), loads).unwrap();
    }

    #[test]
    fn a_synthetic_run_reads_its_wave_and_its_harmonics() {
        let dir = tempfile::tempdir().unwrap();
        synthetic(dir.path(), 2.5, 0.1, [0.05, 0.01, 0.03]);
        let r = BoxInWaves::read(dir.path(), 2.5).unwrap();
        approx::assert_relative_eq!(r.incident_height, 0.1, max_relative = 1e-3);
        assert!(r.reflection < 1e-3, "{r:?}");
        approx::assert_relative_eq!(r.first[0], 0.05, max_relative = 1e-6);
        approx::assert_relative_eq!(r.second[0], 0.01, max_relative = 1e-6);
        approx::assert_relative_eq!(r.first[1], 0.03, max_relative = 1e-6);
        approx::assert_relative_eq!(r.mean[1], 0.4, max_relative = 1e-9);
        approx::assert_relative_eq!(r.transfer()[0], 0.5, max_relative = 1e-3);
        assert!(r.window.0 > BoxInWaves::settled(2.5).unwrap() - 1e-9);
        // A record that ends before three whole periods at the box is refused.
        let short = tempfile::tempdir().unwrap();
        synthetic(short.path(), 2.5, 0.1, [0.05, 0.01, 0.03]);
        let cut = |name: &str| {
            let path = short.path().join(name);
            let text = std::fs::read_to_string(&path).unwrap();
            let lines: Vec<&str> = text.lines().take(1200).collect();
            std::fs::write(&path, lines.join("\n")).unwrap();
        };
        cut("box_regular_gauges.csv");
        cut("box_regular_loads.csv");
        let refused = BoxInWaves::read(short.path(), 2.5).unwrap_err().to_string();
        assert!(refused.contains("whole periods"), "{refused}");
    }
}
