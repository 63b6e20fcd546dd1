//! Loads on bodies: the force of the fluid on a body of boundary particles, and its
//! dimensionless coefficients, streamed to CSV as the run goes.

use crate::series::{SampledSeries, SeriesRow};
use crate::{Error, Result};
use sphwave::observers::{Observer, StepReport};
use sphwave_core::{BodyId, Particles, Real, Vector, Vector3};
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

/// The moment of the fluid's force on `body` about the point `about` (N m, or N m/m in
/// 2D): M = sum_i (x_i - about) x m_i a_i over the body's boundary particles, the
/// particle forces of [`body_force`], summed in particle order. Always three
/// components, (x, y, z); in 2D, where positions and forces lie in the x-z plane, only
/// M_y = (z_i - z_p) F_x,i - (x_i - x_p) F_z,i is non-zero (the moment about the axis
/// normal to the plane, positive from z towards x).
///
/// ```
/// use sphwave_core::{BodyId, ParticleKind, Particles, Vector2};
/// use sphwave_outputs::loads::body_moment;
///
/// // One particle of 2 kg at (1, 0) pushed up at 3 m/s^2: M_y = -(1 m) (6 N) about 0.
/// let mut p = Particles::<2>::new();
/// p.push(Vector2::new(1.0, 0.0), Vector2::zeros(), 1000.0, 2.0, ParticleKind::FixedBoundary, BodyId(1));
/// let m = body_moment(&p, &[Vector2::new(0.0, 3.0)], BodyId(1), &Vector2::zeros());
/// assert_eq!((m.x, m.y, m.z), (0.0, -6.0, 0.0));
/// ```
pub fn body_moment<const D: usize>(
    particles: &Particles<D>,
    acceleration: &[Vector<D>],
    body: BodyId,
    about: &Vector<D>,
) -> Vector3 {
    let spatial = |v: Vector<D>| {
        if D == 2 {
            Vector3::new(v[0], 0.0, v[1])
        } else {
            Vector3::from_fn(|a, _| v[a])
        }
    };
    let mut m = Vector3::zeros();
    for i in 0..particles.len().min(acceleration.len()) {
        if particles.body[i] == body && particles.kind[i].is_boundary() {
            let r = spatial(particles.position[i] - about);
            m += r.cross(&spatial(acceleration[i] * particles.mass[i]));
        }
    }
    m
}

/// A load probe: a body, the reference area of its coefficients and, optionally, the
/// point its moment is taken about.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadProbe {
    /// The probe's name (the prefix of its CSV columns).
    pub name: String,
    /// The body whose load is measured.
    pub body: BodyId,
    /// The reference area A of the coefficients (m^2; in 2D, m^2 per metre of width
    /// times a metre: the paper's case B takes A = 0.6 m x 5 m = 3 m^2; in 3D a volume,
    /// m^3, so that C stays dimensionless).
    pub area: Real,
    /// The point (x, y, z) the moment is taken about ([`body_moment`]; y unused in 2D),
    /// or `None` for no moment columns.
    pub moment_about: Option<[Real; 3]>,
}

impl LoadProbe {
    /// A probe of `body`'s force, without a moment.
    pub fn new(name: impl Into<String>, body: BodyId, area: Real) -> Self {
        Self {
            name: name.into(),
            body,
            area,
            moment_about: None,
        }
    }

    /// The moment point as a vector of `D` components ((x, z) in 2D).
    fn moment_point<const D: usize>(&self) -> Option<Vector<D>> {
        self.moment_about
            .map(|[x, y, z]| Vector::<D>::from_fn(|a, _| [x, if D == 2 { z } else { y }, z][a]))
    }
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
/// `_Fy` too in 3D), the coefficients (`<name>_Cx`, ...) and, for a probe with a
/// moment point, the moment (`<name>_My` in 2D; `_Mx`, `_My`, `_Mz` in 3D).
#[derive(Debug)]
pub struct LoadRecorder {
    probes: Vec<LoadProbe>,
    rho0: Real,
    gravity: Real,
    series: SampledSeries,
}

fn axis_names(d: usize) -> &'static [&'static str] {
    if d == 2 {
        &["x", "z"]
    } else {
        &["x", "y", "z"]
    }
}

impl LoadRecorder {
    /// [`LoadRecorder::new`] writing to `path` too ([`LoadRecorder::writing_to`]).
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
        Self::new(dim, probes, rho0, gravity, interval)?.writing_to(path)
    }

    /// The recorder, streaming its samples to the CSV file `path` too.
    ///
    /// # Errors
    /// An I/O error naming the file.
    pub fn writing_to(mut self, path: impl AsRef<Path>) -> Result<Self> {
        self.series.write_to(path)?;
        Ok(self)
    }

    /// A recorder of `probes` in dimension `dim` (2 or 3), sampling every `interval`
    /// seconds (0: every step), in memory only.
    ///
    /// # Errors
    /// A non-positive area or reference value, or a dimension other than 2 or 3.
    pub fn new(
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
            return Err(sphwave_core::Error::InvalidParameter {
                name: "dimension",
                value: dim as Real,
                reason: "load probes work in 2D or 3D",
            }
            .into());
        }
        let mut columns = Vec::new();
        for p in &probes {
            for q in ["F", "C"] {
                for a in axis_names(dim) {
                    columns.push(format!("{}_{q}{a}", p.name));
                }
            }
            if p.moment_about.is_some() {
                let axes: &[&str] = if dim == 2 { &["y"] } else { &["x", "y", "z"] };
                for a in axes {
                    columns.push(format!("{}_M{a}", p.name));
                }
            }
        }
        let names: Vec<&str> = columns.iter().map(String::as_str).collect();
        Ok(Self {
            series: SampledSeries::new(&names, interval),
            probes,
            rho0,
            gravity,
        })
    }

    /// Samples now if the time has come.
    pub fn sample<const D: usize>(&mut self, time: Real, state: &State<D>) -> Result<()> {
        if !self.series.is_due(time) {
            return Ok(());
        }
        let mut values = Vec::with_capacity(self.probes.len() * 2 * D);
        for p in &self.probes {
            let f = body_force(&state.particles, &state.acceleration, p.body);
            let c = load_coefficients(&f, self.rho0, self.gravity, p.area);
            values.extend(f.iter().map(|&v| Some(v)));
            values.extend(c.iter().map(|&v| Some(v)));
            if let Some(about) = p.moment_point::<D>() {
                let m = body_moment(&state.particles, &state.acceleration, p.body, &about);
                if D == 2 {
                    values.push(Some(m.y));
                } else {
                    values.extend(m.iter().map(|&v| Some(v)));
                }
            }
        }
        self.series.record(time, values)
    }

    /// The series: samples, columns, CSV path, checkpoint state.
    pub fn series(&self) -> &SampledSeries {
        &self.series
    }

    /// The series, to restore it from a checkpoint.
    pub fn series_mut(&mut self) -> &mut SampledSeries {
        &mut self.series
    }

    /// The samples taken so far (also on disk).
    pub fn samples(&self) -> &[SeriesRow] {
        self.series.samples()
    }

    /// The CSV's column names (without `time`).
    pub fn columns(&self) -> &[String] {
        self.series.columns()
    }

    /// The CSV file's path, if the recorder writes one.
    pub fn path(&self) -> Option<&Path> {
        self.series.path()
    }

    /// The probes.
    pub fn probes(&self) -> &[LoadProbe] {
        &self.probes
    }
}

impl<const D: usize> Observer<D> for LoadRecorder {
    type Error = Error;

    fn observe(&mut self, report: &StepReport, state: &State<D>) -> Result<()> {
        self.sample(report.time, state)
    }
}

/// The range max - min of a series' values at the times in `times` (the paper's
/// Delta C = |C_max - C_min|, fig. 7); `None` if no value lies there.
///
/// ```
/// use sphwave_outputs::loads::series_range;
/// let series = [(0.0, 5.0), (1.0, 1.0), (2.0, 3.0), (3.0, -4.0)];
/// assert_eq!(series_range(&series, 1.0..=2.0), Some(2.0));
/// assert_eq!(series_range(&series, 0.0..=f64::INFINITY), Some(9.0));
/// assert_eq!(series_range(&series, 4.0..=5.0), None);
/// ```
pub fn series_range(
    series: &[(Real, Real)],
    times: std::ops::RangeInclusive<Real>,
) -> Option<Real> {
    let mut it = series
        .iter()
        .filter(|(t, _)| times.contains(t))
        .map(|&(_, v)| v);
    let first = it.next()?;
    let (lo, hi) = it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v)));
    Some(hi - lo)
}

/// A centred moving average of a sampled series over a window `window` seconds wide:
/// each sample becomes the mean of the samples within +-window/2 of it (fewer at the
/// ends of the series). A zero-phase low-pass filter: its response to a sinusoid of
/// frequency f is sinc(pi f window), so it keeps a signal slower than 1/(4 window)
/// within 10 % and removes one at f = 1/window and its multiples (for samples dense
/// against the window). A `window` of zero or less returns the series as it is.
///
/// The load series of SPH are spiky: particles striking a body give pulses much
/// shorter than the wave's time scale, which a sampled series picks up at random
/// instants. Their max - min (Lin et al. 2022's Delta C) then measures noise; that of
/// the filtered series measures the wave (see `docs/solitary-box.md`).
///
/// ```
/// use sphwave_outputs::loads::moving_average;
/// // A slow ramp with a spike on every other sample: the average keeps the ramp.
/// let series: Vec<(f64, f64)> = (0..101)
///     .map(|k| (k as f64 * 0.01, k as f64 * 0.01 + if k % 2 == 0 { 0.5 } else { -0.5 }))
///     .collect();
/// let smooth = moving_average(&series, 0.1);
/// assert_eq!(smooth.len(), series.len());
/// // Eleven samples per window (0.45 to 0.55 s): five spikes up, six down.
/// assert!((smooth[50].1 - (0.5 - 0.5 / 11.0)).abs() < 1e-12);
/// ```
pub fn moving_average(series: &[(Real, Real)], window: Real) -> Vec<(Real, Real)> {
    if !(window > 0.0) {
        return series.to_vec();
    }
    let half = 0.5 * window;
    // The window [lo, hi) slides with the sample; the times ascend. A small tolerance
    // keeps samples on the window's edge despite the rounding of their times.
    let slack = 1e-9 * window;
    let (mut lo, mut hi, mut sum) = (0usize, 0usize, 0.0);
    let mut out = Vec::with_capacity(series.len());
    for &(t, _) in series {
        while hi < series.len() && series[hi].0 <= t + half + slack {
            sum += series[hi].1;
            hi += 1;
        }
        while series[lo].0 < t - half - slack {
            sum -= series[lo].1;
            lo += 1;
        }
        out.push((t, sum / (hi - lo) as Real));
    }
    out
}
