//! Fields derived from the particles for output: speed and vorticity.

use sphwave_core::{ParticleKind, Particles, Real, Result, Vector, Vector2};
use sphwave_kernels::Kernel;
use sphwave_neighbours::CellGrid;

/// The speed |v| of every particle (m/s).
pub fn speeds<const D: usize>(particles: &Particles<D>) -> Vec<Real> {
    particles.velocity.iter().map(|v| v.norm()).collect()
}

/// The SPH 2D cross product a x b = a_x b_z - a_z b_x of two vectors of the x-z plane.
#[inline]
pub fn cross_2d(a: &Vector2, b: &Vector2) -> Real {
    a[0] * b[1] - a[1] * b[0]
}

/// The vorticity pair term of particle i from neighbour j:
/// V_j (grad_i W_ij) x (v_j - v_i), with grad_i W_ij = F(r) r_ij and r_ij = x_i - x_j.
///
/// Summed over j it is the SPH curl (Monaghan 1992, Annu. Rev. Astron. Astrophys.
/// 30:543, sec. 2: the gradient of a field f by sum_j V_j (f_j - f_i) grad_i W_ij, which
/// is exact for a linear field where the kernel's support is full).
#[inline]
pub fn vorticity_term(volume_j: Real, grad_factor: Real, r_ij: &Vector2, v_ji: &Vector2) -> Real {
    volume_j * grad_factor * cross_2d(r_ij, v_ji)
}

/// The vorticity of every particle of a 2D (x-z) flow: omega = dw/dx - du/dz, positive
/// anticlockwise with x to the right and z up (that is, minus the y component of the
/// curl in a right-handed x-y-z frame), by the SPH curl of [`vorticity_term`] summed over
/// all neighbours within the kernel's support, fluid and boundary (the walls' velocity
/// makes the shear of a no-slip layer). Boundary particles get 0.
///
/// The sums run over a cell grid built here, in its fixed order, one particle per task,
/// so the result does not depend on the number of threads.
///
/// # Errors
/// A particle outside `min..max`, or too many cells.
///
/// ```
/// use sphwave::boundaries::Lattice;
/// use sphwave::core::{BodyId, Vector2};
/// use sphwave::fluid::Tait;
/// use sphwave::kernels::{Kernel, WendlandC2};
///
/// // Solid rotation v = Omega (-z, x): its vorticity is 2 Omega everywhere.
/// let dp = 0.01;
/// let eos = Tait::new(1000.0, 20.0).unwrap();
/// let mut p = Lattice::new(dp).unwrap().fluid_block(
///     Vector2::new(-0.2, -0.2), Vector2::new(0.2, 0.2), 0.2, 0.0, &eos, BodyId(0)).unwrap();
/// let omega = 1.5;
/// for i in 0..p.len() {
///     let x = p.position[i];
///     p.velocity[i] = Vector2::new(-omega * x[1], omega * x[0]);
/// }
/// let kernel = WendlandC2::<2>::new(2.0f64.sqrt() * dp).unwrap();
/// let w = sphwave::fields::vorticity_2d(&p, &kernel, Vector2::new(-1.0, -1.0), Vector2::new(1.0, 1.0)).unwrap();
/// let centre = (0..p.len()).find(|&i| p.position[i].norm() < dp).unwrap();
/// assert!((w[centre] / (2.0 * omega) - 1.0).abs() < 1e-2);
/// ```
pub fn vorticity_2d<K: Kernel<2>>(
    particles: &Particles<2>,
    kernel: &K,
    min: Vector<2>,
    max: Vector<2>,
) -> Result<Vec<Real>> {
    vorticity(particles, kernel, min, max)
}

/// The curl c = sum_j V_j (grad_i W_ij) x (v_j - v_i) of one pair, added to `sum`: in
/// 2D its one component ([`vorticity_term`]), in 3D its three (x, y, z).
#[inline]
fn add_curl<const D: usize>(sum: &mut [Real; 3], factor: Real, r: &Vector<D>, v: &Vector<D>) {
    if D == 2 {
        sum[0] += factor * (r[0] * v[1] - r[1] * v[0]);
    } else {
        sum[0] += factor * (r[1] * v[2] - r[2] * v[1]);
        sum[1] += factor * (r[2] * v[0] - r[0] * v[2]);
        sum[2] += factor * (r[0] * v[1] - r[1] * v[0]);
    }
}

/// The vorticity of every fluid particle in `D` dimensions by the SPH curl (Monaghan
/// 1992, as [`vorticity_2d`]): in 2D the signed scalar of [`vorticity_2d`] (the same
/// bits), in 3D the magnitude |curl v| (1/s). Boundary particles get 0; the sums run in
/// the grid's fixed order, so the result does not depend on the number of threads.
///
/// # Errors
/// A particle outside `min..max`, or too many cells.
///
/// ```
/// use sphwave::boundaries::Lattice;
/// use sphwave::core::{BodyId, Vector3};
/// use sphwave::fluid::Tait;
/// use sphwave::kernels::{Kernel, WendlandC2};
///
/// // Solid rotation about z, v = Omega (-y, x, 0): |curl v| = 2 Omega.
/// let dp = 0.02;
/// let eos = Tait::new(1000.0, 20.0).unwrap();
/// let mut p = Lattice::new(dp).unwrap().fluid_block(
///     Vector3::new(-0.15, -0.15, -0.15), Vector3::new(0.15, 0.15, 0.15), 0.15, 0.0, &eos, BodyId(0)).unwrap();
/// let omega = 1.5;
/// for i in 0..p.len() {
///     let x = p.position[i];
///     p.velocity[i] = Vector3::new(-omega * x[1], omega * x[0], 0.0);
/// }
/// let kernel = WendlandC2::<3>::new(3.0f64.sqrt() * dp).unwrap();
/// let w = sphwave::fields::vorticity(&p, &kernel, Vector3::repeat(-1.0), Vector3::repeat(1.0)).unwrap();
/// let centre = (0..p.len()).find(|&i| p.position[i].norm() < dp).unwrap();
/// assert!((w[centre] / (2.0 * omega) - 1.0).abs() < 1e-2);
/// ```
pub fn vorticity<const D: usize, K: Kernel<D>>(
    particles: &Particles<D>,
    kernel: &K,
    min: Vector<D>,
    max: Vector<D>,
) -> Result<Vec<Real>> {
    vorticity_with_periodic_axes(particles, kernel, min, max, [false; D])
}

/// [`vorticity`] in a domain periodic along the axes marked `periodic` (as
/// [`crate::SimulationBuilder::periodic_axes`] makes it: `min .. max` is one period), so
/// that a particle next to a seam sums its neighbours beyond it, as the pair loop does.
///
/// ```
/// use sphwave::boundaries::Lattice;
/// use sphwave::core::{BodyId, Vector2};
/// use sphwave::fluid::Tait;
/// use sphwave::kernels::{Kernel, WendlandC2};
///
/// // A shear current u = s z, uniform along x and periodic in x over 0.4 m: the
/// // vorticity is -s everywhere inside the water, at the seam too.
/// let dp = 0.01;
/// let eos = Tait::new(1000.0, 20.0).unwrap();
/// let mut p = Lattice::new(dp).unwrap().fluid_block(
///     Vector2::new(0.0, 0.0), Vector2::new(0.4, 0.3), 0.3, 0.0, &eos, BodyId(0)).unwrap();
/// let s = 2.0;
/// for i in 0..p.len() {
///     p.velocity[i] = Vector2::new(s * p.position[i][1], 0.0);
/// }
/// let kernel = WendlandC2::<2>::new(1.7 * dp).unwrap();
/// let (min, max) = (Vector2::new(0.0, -0.1), Vector2::new(0.4, 0.4));
/// let w = sphwave::fields::vorticity_with_periodic_axes(&p, &kernel, min, max, [true, false]).unwrap();
/// let open = sphwave::fields::vorticity(&p, &kernel, min, max).unwrap();
/// let at = |x: f64| {
///     (0..p.len())
///         .find(|&i| (p.position[i][0] - x).abs() < 0.5 * dp && (p.position[i][1] - 0.155).abs() < 0.5 * dp)
///         .unwrap()
/// };
/// let (seam, middle) = (at(0.005), at(0.205));
/// // At the seam what it is in the middle, and -s there to the lattice's accuracy.
/// assert!((w[seam] - w[middle]).abs() < 1e-9 * s);
/// assert!((w[middle] / -s - 1.0).abs() < 1e-2);
/// assert!((open[seam] / -s - 1.0).abs() > 0.1);
/// ```
pub fn vorticity_with_periodic_axes<const D: usize, K: Kernel<D>>(
    particles: &Particles<D>,
    kernel: &K,
    min: Vector<D>,
    max: Vector<D>,
    periodic: [bool; D],
) -> Result<Vec<Real>> {
    let mut grid = CellGrid::new(min, max, kernel.support_radius())?;
    if periodic.iter().any(|&p| p) {
        grid = grid.with_periodic_axes(periodic)?;
        let mut positions = particles.position.clone();
        grid.wrap(&mut positions);
        grid.build(&positions, None)?;
    } else {
        grid.build(&particles.position, None)?;
    }
    let order = grid.order();
    let mut sorted = vec![0.0; particles.len()];
    grid.par_for_each(&mut sorted, |k, w| {
        let i = order[k];
        if particles.kind[i] != ParticleKind::Fluid {
            return;
        }
        let vi = particles.velocity[i];
        let mut sum = [0.0; 3];
        grid.for_each_neighbour(k, |j, r, r2| {
            let j = order[j];
            let volume = particles.mass[j] / particles.density[j];
            let f = kernel.gradient_factor(r2.sqrt());
            add_curl(&mut sum, volume * f, &r, &(particles.velocity[j] - vi));
        });
        *w = if D == 2 {
            sum[0]
        } else {
            (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]).sqrt()
        };
    });
    let mut out = vec![0.0; particles.len()];
    for (k, &w) in sorted.iter().enumerate() {
        out[order[k]] = w;
    }
    Ok(out)
}
