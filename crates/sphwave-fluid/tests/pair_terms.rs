//! Physical properties of the pair terms: momentum conservation, dissipation, and the
//! hydrostatic balance of the density diffusion.

use proptest::prelude::*;
use sphwave_core::{Real, Vector2};
use sphwave_fluid::{
    DensityDiffusion, EquationOfState, Fourtakas2019, Laminar, MolteniColagrossi2009,
    MonaghanArtificial, PairState, Tait, Viscosity, density_rate, density_rate_per_mass,
    pressure_acceleration, pressure_acceleration_per_mass,
};
use sphwave_kernels::{Kernel, WendlandC2};

const H: Real = 0.02;

fn pair(
    xi: Vector2,
    xj: Vector2,
    vi: Vector2,
    vj: Vector2,
    rho_i: Real,
    rho_j: Real,
    mj: Real,
) -> PairState<2> {
    let k = WendlandC2::<2>::new(H).unwrap();
    let r = xi - xj;
    PairState::new(r, vi - vj, k.gradient_factor(r.norm()), mj, rho_i, rho_j, H)
}

fn swapped(p: &PairState<2>, mi: Real) -> PairState<2> {
    PairState::new(-p.r, -p.v, p.grad_factor, mi, p.rho_j, p.rho_i, H)
}

fn v2() -> impl Strategy<Value = Vector2> {
    (-1.0f64..1.0, -1.0f64..1.0).prop_map(|(a, b)| Vector2::new(a, b))
}

proptest! {
    #[test]
    fn pair_forces_conserve_momentum(d in v2(), vi in v2(), vj in v2(), rho_i in 980.0f64..1020.0, rho_j in 980.0f64..1020.0,
                                     mi in 0.1f64..1.0, mj in 0.1f64..1.0) {
        let xi = Vector2::zeros();
        let xj = d * (1.9 * H / d.norm().max(1e-9)) * 0.9;
        let eos = Tait::new(1000.0, 30.0).unwrap();
        let p = pair(xi, xj, vi, vj, rho_i, rho_j, mj);
        let q = swapped(&p, mi);
        let (pi2, pj2) = (eos.pressure(rho_i) / (rho_i * rho_i), eos.pressure(rho_j) / (rho_j * rho_j));
        let f_ij = pressure_acceleration(&p, pi2, pj2) * mi;
        let f_ji = pressure_acceleration(&q, pj2, pi2) * mj;
        prop_assert!((f_ij + f_ji).norm() <= 1e-12 * f_ij.norm().max(1e-300));

        let visc = MonaghanArtificial::new(0.01, 30.0, H).unwrap();
        let lam = Laminar::new(1e-6, H).unwrap();
        for (a, b) in [(visc.acceleration(&p) * mi, visc.acceleration(&q) * mj), (lam.acceleration(&p) * mi, lam.acceleration(&q) * mj)] {
            prop_assert!((a + b).norm() <= 1e-12 * a.norm().max(1e-300));
            // Viscous forces never feed the pair's kinetic energy: power = F_ij . v_ij <= 0.
            prop_assert!(a.dot(&p.v) <= 1e-15);
        }
    }

    /// The forms a one-visit pair loop uses give what the two visits of the plain sums
    /// give: i gains m_j G_ij and j gains -m_i G_ij; the continuity term is m_j and m_i
    /// times one symmetric value; both diffusion rates of the pair are the two one-sided
    /// rates.
    #[test]
    fn one_visit_pair_terms_equal_both_visits(d in v2(), vi in v2(), vj in v2(), rho_i in 980.0f64..1020.0,
                                              rho_j in 980.0f64..1020.0, mi in 0.1f64..1.0, mj in 0.1f64..1.0,
                                              z in 0.0f64..1.0) {
        let xi = Vector2::new(0.3, z);
        let xj = xi + d * (1.9 * H / d.norm().max(1e-9)) * 0.9;
        let eos = Tait::new(1000.0, 30.0).unwrap();
        let p = pair(xi, xj, vi, vj, rho_i, rho_j, mj);
        let (vol_i, vol_j) = (mi / rho_i, mj / rho_j);
        let q = p.mirrored(mi, vol_i);
        prop_assert_eq!(q, swapped(&p, mi));
        let close = |a: Vector2, b: Vector2| (a - b).norm() <= 1e-12 * a.norm().max(b.norm()).max(1e-300);
        let (pi2, pj2) = (eos.pressure(rho_i) / (rho_i * rho_i), eos.pressure(rho_j) / (rho_j * rho_j));
        let g = pressure_acceleration_per_mass(&p, pi2, pj2);
        prop_assert!(close(g * mj, pressure_acceleration(&p, pi2, pj2)));
        prop_assert!(close(-g * mi, pressure_acceleration(&q, pj2, pi2)));
        let visc = MonaghanArtificial::new(0.01, 30.0, H).unwrap();
        let lam = Laminar::new(1e-6, H).unwrap();
        let (gv, gl) = (visc.acceleration_per_mass(&p), lam.acceleration_per_mass(&p));
        prop_assert!(close(-gv * mi, visc.acceleration(&q)));
        prop_assert!(close(-gl * mi, lam.acceleration(&q)));
        let c = density_rate_per_mass(&p);
        prop_assert!((c * mi - density_rate(&q)).abs() <= 1e-12 * c.abs() * mi + 1e-300);
        let dz = p.r.y;
        let mc = MolteniColagrossi2009::new(0.1, H, 30.0).unwrap();
        let ft = Fourtakas2019::new(0.1, H, 9.81, &eos).unwrap();
        for (both, one_i, one_j) in [
            (mc.density_rates(&p, dz, vol_i), mc.density_rate(&p, dz), mc.density_rate(&q, -dz)),
            (ft.density_rates(&p, dz, vol_i), ft.density_rate(&p, dz), ft.density_rate(&q, -dz)),
        ] {
            let scale = one_i.abs().max(one_j.abs()).max(1e-300);
            prop_assert!((both.0 - one_i).abs() <= 1e-12 * scale, "{} vs {}", both.0, one_i);
            prop_assert!((both.1 - one_j).abs() <= 1e-12 * scale, "{} vs {}", both.1, one_j);
        }
        prop_assert!(vol_j > 0.0);
    }

    #[test]
    fn continuity_compresses_approaching_pairs(d in v2(), speed in 0.01f64..1.0) {
        let xj = d * (1.5 * H / d.norm().max(1e-9));
        // i moves towards j: its density must grow.
        let p = pair(Vector2::zeros(), xj, xj / xj.norm() * speed, Vector2::zeros(), 1000.0, 1000.0, 0.4);
        prop_assert!(density_rate(&p) > 0.0);
    }

    #[test]
    fn diffusion_flows_from_dense_to_light(d in v2(), drho in 0.1f64..10.0) {
        let xj = d * (1.5 * H / d.norm().max(1e-9));
        let p = pair(Vector2::zeros(), xj, Vector2::zeros(), Vector2::zeros(), 1000.0, 1000.0 + drho, 0.4);
        let mc = MolteniColagrossi2009::new(0.1, H, 30.0).unwrap();
        prop_assert!(mc.density_rate(&p, p.r.y) > 0.0);
        let same = pair(Vector2::zeros(), xj, Vector2::zeros(), Vector2::zeros(), 1000.0, 1000.0, 0.4);
        prop_assert_eq!(mc.density_rate(&same, 0.0), 0.0);
    }

    /// At hydrostatic rest the Fourtakas term nearly vanishes while the Molteni-Colagrossi
    /// term does not. Its pair form takes the hydrostatic difference as if i were at the
    /// surface, so it cancels the true difference up to the Tait curvature: the left-over
    /// fraction is 1 - (1 + x)^(1/gamma - 1) ~ (gamma - 1) g (d - z) / c0^2, x = rho0 g (d - z) / B.
    #[test]
    fn fourtakas_vanishes_at_hydrostatic_rest(zi in 0.05f64..0.95, angle in 0.0f64..std::f64::consts::TAU, dist in 0.2f64..1.9) {
        let (g, depth) = (9.81, 1.0);
        let c0 = 20.0 * (g * depth as Real).sqrt();
        let eos = Tait::new(1000.0, c0).unwrap();
        let xi = Vector2::new(0.0, zi);
        let xj = xi + Vector2::new(angle.cos(), angle.sin()) * (dist * H);
        let rho_i = eos.hydrostatic_density(g, depth, xi.y).unwrap();
        let rho_j = eos.hydrostatic_density(g, depth, xj.y).unwrap();
        let p = pair(xi, xj, Vector2::zeros(), Vector2::zeros(), rho_i, rho_j, 1000.0 * H * H / 4.0);
        let dz = xi.y - xj.y;
        let ft = Fourtakas2019::new(0.1, H, g, &eos).unwrap().density_rate(&p, dz);
        let mc = MolteniColagrossi2009::new(0.1, H, eos.reference_sound_speed()).unwrap().density_rate(&p, dz);
        let curvature = 6.0 * g * (depth - xi.y.min(xj.y)) / (c0 * c0);
        prop_assert!(ft.abs() <= 1.2 * curvature * mc.abs() + 1e-9, "Fourtakas {ft} vs Molteni-Colagrossi {mc}");
        if dz.abs() > 0.1 * H {
            prop_assert!(mc.abs() > 0.0);
        }
    }
}

#[test]
fn bad_coefficients_are_refused() {
    let eos = Tait::new(1000.0, 30.0).unwrap();
    assert!(MonaghanArtificial::new(-0.1, 30.0, H).is_err());
    assert!(MonaghanArtificial::new(0.01, 30.0, Real::NAN).is_err());
    assert!(Laminar::new(-1e-6, H).is_err());
    assert!(MolteniColagrossi2009::new(Real::INFINITY, H, 30.0).is_err());
    assert!(Fourtakas2019::new(0.1, H, -9.81, &eos).is_err());
}

#[test]
fn hydrostatic_difference_series_matches_the_power() {
    let eos = Tait::new(1000.0, 20.0).unwrap();
    let ft = Fourtakas2019::new(0.1, H, 9.81, &eos).unwrap();
    // dz up to 3 m at c0 = 20 m/s takes x = rho0 g dz / B (up to 0.5) past the series'
    // range, so both branches are checked.
    // x = 0.17 dz here, so the series (|x| < 0.03) covers |dz| < 0.18 m: 0.001 m
    // steps there, 0.01 m beyond. The reference is exp(ln(1 + x) / 7) - 1 through
    // expm1 and ln_1p, exact to round-off for small x.
    let near = (-180..=180).map(|k| k as Real * 0.001);
    let far = (-300..=300).map(|k| k as Real * 0.01);
    for dz in near.chain(far) {
        let x = 1000.0 * 9.81 * dz / eos.b();
        let exact = 1000.0 * (x.ln_1p() / 7.0).exp_m1();
        let got = ft.hydrostatic_difference(dz);
        let (up, down) = ft.hydrostatic_differences(dz);
        let mirror = ft.hydrostatic_difference(-dz);
        assert!(
            (up - got).abs() <= 1e-14 * got.abs() + 1e-15
                && (down - mirror).abs() <= 1e-14 * mirror.abs() + 1e-15,
            "dz {dz}: pair ({up}, {down}) vs ({got}, {mirror})"
        );
        assert!(
            (got - exact).abs() <= 1e-12 * exact.abs().max(1e-300) + 1e-15,
            "dz {dz}: {got} vs {exact}"
        );
    }
}

proptest! {
    /// The lane form of each diffusion gives `density_rates`'s bits wherever it says it
    /// holds, and holds for every pair whose hydrostatic term is within the series'
    /// range (x = rho0 g dz / B below 0.03, |dz| < 0.18 m here).
    #[test]
    fn the_lane_form_of_the_diffusion_gives_the_one_pair_bits(
        d in v2(), vi in v2(), vj in v2(), rho_i in 980.0f64..1020.0,
        rho_j in 980.0f64..1020.0, mj in 0.1f64..1.0, vol_i in 1e-4f64..1e-3,
        dz in -3.0f64..3.0,
    ) {
        let eos = Tait::new(1000.0, 20.0).unwrap();
        let p = pair(Vector2::zeros(), d * H, vi, vj, rho_i, rho_j, mj);
        let fourtakas = Fourtakas2019::new(0.1, H, 9.81, &eos).unwrap();
        let (i, j, holds) = fourtakas.density_rates_in_lanes(&p, dz, vol_i);
        let x: Real = 1000.0 * 9.81 * dz / eos.b();
        prop_assert_eq!(holds, x.abs() < 3e-2);
        if holds {
            let (ri, rj) = fourtakas.density_rates(&p, dz, vol_i);
            prop_assert_eq!((i.to_bits(), j.to_bits()), (ri.to_bits(), rj.to_bits()));
        }
        let molteni = MolteniColagrossi2009::new(0.1, H, 20.0).unwrap();
        let (i, j, holds) = molteni.density_rates_in_lanes(&p, dz, vol_i);
        let (ri, rj) = molteni.density_rates(&p, dz, vol_i);
        prop_assert!(holds);
        prop_assert_eq!((i.to_bits(), j.to_bits()), (ri.to_bits(), rj.to_bits()));
    }
}
