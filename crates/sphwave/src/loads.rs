//! Loads on bodies: the force of the fluid on a body of boundary particles, and its
//! dimensionless coefficients, streamed to CSV as the run goes.

use crate::{CsvSeries, Observer, SeriesRow, StepReport};
use sphwave_core::{BodyId, Error, Particles, Real, Result, Vector};
use sphwave_integrators::State;
use std::path::Path;

/// The force of the fluid on `body` (N, or N/m in 2D): F = sum_i m_i a_i over the
/// body's boundary particles, a_i being the pressure and viscous acceleration that the
/// fluid gives particle i (Lin et al. 2022, eq. 21-22; gravity is left out, so a body
/// in still water feels its buoyancy).
///
/// `acceleration` is the solver's (`State::acceleration`), which for boundary particles
/// holds exactly that fluid force per unit mass; by the antisymmetry of the pair terms
/// it is minus the force those particles exert on the fluid.
pub fn body_force<const D: usize>(
    particles: &Particles<D>,
    acceleration: &[Vector<D>],
    body: BodyId,
) -> Vector<D> {
    let mut f = Vector::<D>::zeros();
    for i in 0..particles.len().min(acceleration.len()) {
        if particles.body[i] == body && particles.kind[i].is_boundary() {
            f += acceleration[i] * particles.mass[i];
        }
    }
    f
}

/// A load probe: a body and the reference area of its coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadProbe {
    /// The probe's name (the prefix of its CSV columns).
    pub name: String,
    /// The body whose load is measured.
    pub body: BodyId,
    /// The reference area A of the coefficients (m^2; in 2D, m^2 per metre of width
    /// times a metre: the paper's case B takes A = 0.6 m x 5 m = 3 m^2).
    pub area: Real,
}

/// Load coefficients C = F / (rho0 g A) (Lin et al. 2022, eq. 20), one per axis.
pub fn load_coefficients<const D: usize>(
    force: &Vector<D>,
    rho0: Real,
    gravity: Real,
    area: Real,
) -> Vector<D> {
    force / (rho0 * gravity * area)
}

/// An observer that samples the loads on bodies at a fixed interval of simulated time
/// and streams them to CSV: per probe the force components (`<name>_Fx`, `<name>_Fz`;
/// `_Fy` too in 3D) and the coefficients (`<name>_Cx`, ...).
#[derive(Debug)]
pub struct LoadRecorder {
    probes: Vec<LoadProbe>,
    rho0: Real,
    gravity: Real,
    interval: Real,
    next: Real,
    csv: CsvSeries,
    samples: Vec<SeriesRow>,
    columns: Vec<String>,
}

fn axis_names(d: usize) -> &'static [&'static str] {
    if d == 2 {
        &["x", "z"]
    } else {
        &["x", "y", "z"]
    }
}

impl LoadRecorder {
    /// A recorder of `probes` in dimension `dim` (2 or 3), sampling every `interval`
    /// seconds (0: every step), writing to `path`.
    ///
    /// # Errors
    /// A non-positive area or reference value, or an I/O error.
    pub fn create(
        path: impl AsRef<Path>,
        dim: usize,
        probes: Vec<LoadProbe>,
        rho0: Real,
        gravity: Real,
        interval: Real,
    ) -> Result<Self> {
        for p in &probes {
            sphwave_core::require_positive("load probe area", p.area)?;
        }
        sphwave_core::require_positive("rho0", rho0)?;
        sphwave_core::require_positive("gravity", gravity)?;
        if dim != 2 && dim != 3 {
            return Err(Error::InvalidParameter {
                name: "dimension",
                value: dim as Real,
                reason: "load probes work in 2D or 3D",
            });
        }
        let mut columns = Vec::new();
        for p in &probes {
            for q in ["F", "C"] {
                for a in axis_names(dim) {
                    columns.push(format!("{}_{q}{a}", p.name));
                }
            }
        }
        let names: Vec<&str> = columns.iter().map(String::as_str).collect();
        Ok(Self {
            csv: CsvSeries::create(path, &names)?,
            columns,
            probes,
            rho0,
            gravity,
            interval: interval.max(0.0),
            next: 0.0,
            samples: Vec::new(),
        })
    }

    /// Samples now if the time has come.
    pub fn sample<const D: usize>(&mut self, time: Real, state: &State<D>) -> Result<()> {
        if time + 1e-12 < self.next {
            return Ok(());
        }
        let mut values = Vec::with_capacity(self.probes.len() * 2 * D);
        for p in &self.probes {
            let f = body_force(&state.particles, &state.acceleration, p.body);
            let c = load_coefficients(&f, self.rho0, self.gravity, p.area);
            values.extend(f.iter().map(|&v| Some(v)));
            values.extend(c.iter().map(|&v| Some(v)));
        }
        self.csv.push(time, &values)?;
        self.samples.push((time, values));
        if self.interval > 0.0 {
            while self.next <= time + 1e-12 {
                self.next += self.interval;
            }
        }
        Ok(())
    }

    /// Where the recorder stands, for a checkpoint.
    pub fn snapshot(&self) -> crate::RecorderState {
        crate::RecorderState {
            next: self.next,
            samples: self.samples.clone(),
        }
    }

    /// Goes on from a checkpoint's [`crate::RecorderState`]: the CSV file is rewritten with
    /// the state's samples ([`crate::CsvSeries::rewrite`]) and appended to from there, so
    /// it ends byte for byte as the uninterrupted run's.
    ///
    /// # Errors
    /// An I/O error.
    pub fn restore(&mut self, state: crate::RecorderState) -> sphwave_core::Result<()> {
        let columns: Vec<&str> = self.columns.iter().map(String::as_str).collect();
        self.csv = crate::CsvSeries::rewrite(self.csv.path(), &columns, &state.samples)?;
        self.next = state.next;
        self.samples = state.samples;
        Ok(())
    }

    /// The samples taken so far (also on disk).
    pub fn samples(&self) -> &[SeriesRow] {
        &self.samples
    }

    /// The CSV's column names (without `time`).
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// The probes.
    pub fn probes(&self) -> &[LoadProbe] {
        &self.probes
    }

    /// The CSV file's path.
    pub fn path(&self) -> &Path {
        self.csv.path()
    }
}

impl<const D: usize> Observer<D> for LoadRecorder {
    fn observe(&mut self, report: &StepReport, state: &State<D>) -> Result<()> {
        self.sample(report.time, state)
    }
}

/// The range max - min of a series' values at times t >= `from` (the paper's
/// Delta C = |C_max - C_min|, fig. 7); `None` if no value lies there.
pub fn series_range(series: &[(Real, Real)], from: Real) -> Option<Real> {
    let mut it = series.iter().filter(|(t, _)| *t >= from).map(|&(_, v)| v);
    let first = it.next()?;
    let (lo, hi) = it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v)));
    Some(hi - lo)
}
