//! The SPH density summation rho_i = sum_j m_j W_ij, computed through the grid, on a
//! regular lattice of spacing dp with m = rho0 dp^D, recovers rho0 in the interior:
//! the lattice sum is a quadrature of the kernel's unit integral. A wrong
//! normalisation, a missed neighbour cell or a wrong support radius fails it.

use sphwave_core::{Real, Vector};
use sphwave_kernels::{CubicSpline, Kernel, WendlandC2};
use sphwave_neighbours::CellGrid;

const RHO0: Real = 1000.0;

fn lattice<const D: usize>(side: usize, dp: Real) -> Vec<Vector<D>> {
    let n = side.pow(D as u32);
    (0..n)
        .map(|k| {
            let mut rest = k;
            Vector::<D>::from_fn(|_, _| {
                let c = rest % side;
                rest /= side;
                (c as Real + 0.5) * dp
            })
        })
        .collect()
}

/// The summed density of the particle nearest the lattice centre.
fn central_density<const D: usize, K: Kernel<D>>(kernel: K, side: usize, dp: Real) -> Real {
    let points = lattice::<D>(side, dp);
    let extent = side as Real * dp;
    let mut grid = CellGrid::<D>::new(
        Vector::<D>::zeros(),
        Vector::<D>::from_element(extent),
        kernel.support_radius(),
    )
    .unwrap();
    grid.build(&points, None).unwrap();
    let mass = RHO0 * dp.powi(D as i32);
    let mut rho = vec![0.0; grid.len()];
    grid.par_for_each(&mut rho, |k, r| {
        *r = mass * kernel.value(0.0);
        grid.for_each_neighbour(k, |_, _, r2| *r += mass * kernel.value(r2.sqrt()));
    });
    let centre = Vector::<D>::from_element(0.5 * extent);
    let k = (0..grid.len())
        .min_by(|&a, &b| {
            let da = (grid.sorted_positions()[a] - centre).norm();
            let db = (grid.sorted_positions()[b] - centre).norm();
            da.total_cmp(&db)
        })
        .unwrap();
    rho[k]
}

#[test]
fn wendland_density_sum_recovers_rho0() {
    let dp = 0.01;
    for (h, tol) in [(2.0 * dp, 3e-3), (Real::sqrt(2.0) * dp, 1e-2)] {
        let rho2 = central_density::<2, _>(WendlandC2::<2>::new(h).unwrap(), 20, dp);
        assert!((rho2 / RHO0 - 1.0).abs() < tol, "2D, h = {h}: rho = {rho2}");
        let rho3 = central_density::<3, _>(WendlandC2::<3>::new(h).unwrap(), 12, dp);
        assert!((rho3 / RHO0 - 1.0).abs() < tol, "3D, h = {h}: rho = {rho3}");
    }
}

#[test]
fn cubic_spline_density_sum_recovers_rho0() {
    let dp = 0.01;
    let h = 1.3 * dp;
    let rho2 = central_density::<2, _>(CubicSpline::<2>::new(h).unwrap(), 16, dp);
    assert!((rho2 / RHO0 - 1.0).abs() < 1e-2, "2D: rho = {rho2}");
    let rho3 = central_density::<3, _>(CubicSpline::<3>::new(h).unwrap(), 10, dp);
    assert!((rho3 / RHO0 - 1.0).abs() < 1e-2, "3D: rho = {rho3}");
}
