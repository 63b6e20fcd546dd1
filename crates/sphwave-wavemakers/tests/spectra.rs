//! JONSWAP's shape and normalisation, and the components that synthesise it.

use approx::assert_relative_eq;
use sphwave_wavemakers::spectra::{Discretization, Jonswap, components};

#[test]
fn jonswap_peaks_at_fp_and_its_gamma_sharpens_the_peak() {
    let pm = Jonswap::pierson_moskowitz(0.1, 2.0).unwrap();
    let j = Jonswap::new(0.1, 2.0, 3.3).unwrap();
    let fp = 0.5;
    // The peak is the largest density on a fine grid, within one grid step of fp.
    for s in [&pm, &j] {
        let peak = (1..2000)
            .map(|n| n as f64 * 1e-3)
            .max_by(|a, b| s.density(*a).total_cmp(&s.density(*b)))
            .unwrap();
        assert!((peak - fp).abs() <= 1e-3, "peak at {peak}");
    }
    // The same m0, a higher and narrower peak: the peak's density rises by about
    // gamma over the normalisation (Goda 1988: S_J(fp) / S_PM(fp) = 3.3 beta_J / beta_PM).
    let ratio = j.density(fp) / pm.density(fp);
    assert!(ratio > 1.8 && ratio < 2.3, "{ratio}");
    // Pierson-Moskowitz in closed form: (5/16) Hm0^2 fp^4 f^-5 exp(-1.25 (fp/f)^4).
    for f in [0.3f64, 0.5, 0.8, 1.5] {
        let closed = 5.0 / 16.0 * 0.01 * fp.powi(4) * f.powi(-5) * (-1.25 * (fp / f).powi(4)).exp();
        assert_relative_eq!(pm.density(f), closed, max_relative = 2e-3);
    }
    assert!(Jonswap::new(0.1, 2.0, 0.5).is_err());
    assert!(Jonswap::new(-0.1, 2.0, 3.3).is_err());
}

#[test]
fn the_components_hold_the_spectrum_and_a_seed_gives_the_same_record() {
    let s = Jonswap::new(0.08, 1.4, 3.3).unwrap();
    let cut = Discretization {
        f_min: 0.3,
        f_max: 3.0,
        count: 400,
        seed: 42,
        random_amplitudes: false,
    };
    let parts = components(&s, &cut).unwrap();
    // sum a^2 / 2 = m0 over the band, nearly all of Hm0^2 / 16.
    let m0: f64 = parts.iter().map(|c| 0.5 * c.amplitude.powi(2)).sum();
    assert_relative_eq!(4.0 * m0.sqrt(), 0.08, max_relative = 5e-3);
    assert_eq!(parts, components(&s, &cut).unwrap());
    let other = components(&s, &Discretization { seed: 43, ..cut }).unwrap();
    assert_ne!(parts[0].phase, other[0].phase);
    // Rayleigh amplitudes keep the mean square: within 10 % over 400 components.
    let random = components(
        &s,
        &Discretization {
            random_amplitudes: true,
            ..cut
        },
    )
    .unwrap();
    let m0_random: f64 = random.iter().map(|c| 0.5 * c.amplitude.powi(2)).sum();
    assert_relative_eq!(m0_random, m0, max_relative = 0.1);
    assert!(
        components(
            &s,
            &Discretization {
                f_min: 2.0,
                f_max: 1.0,
                ..cut
            }
        )
        .is_err()
    );
}

#[test]
fn a_focused_signal_puts_every_component_in_phase_at_the_focus() {
    use sphwave_wavemakers::linear::{Paddle, height_to_stroke, wavenumber};
    use sphwave_wavemakers::paddle_signals::PaddleSignal;
    // NewWave of crest 0.05 m focused 6 m from the paddle at 20 s, on d = 0.4 m.
    let (d, g) = (0.4, 9.81);
    let s = Jonswap::new(0.08, 1.4, 3.3).unwrap();
    let cut = Discretization {
        f_min: 0.35,
        f_max: 2.1,
        count: 120,
        seed: 5,
        random_amplitudes: true,
    };
    for paddle in [Paddle::Piston, Paddle::Flap { hinge: 0.0 }] {
        let signal =
            PaddleSignal::focused(&s, &cut, (d, g), paddle, (0.05, (6.0, 20.0)), (0.0, 2.8))
                .unwrap();
        // Each harmonic's wave a_n = (H/S)_n S_n / 2 travels as a_n cos(omega tau + phi
        // - k x): linear theory's surface from the signal alone.
        let surface = |x: f64, tau: f64| -> f64 {
            signal
                .harmonics()
                .iter()
                .map(|h| {
                    let k = wavenumber(h.omega, d, g).unwrap();
                    h.half_stroke
                        * height_to_stroke(paddle, k, d)
                        * (h.omega * tau + h.phase - k * x).cos()
                })
                .sum()
        };
        assert_relative_eq!(surface(6.0, 20.0), 0.05, max_relative = 1e-9);
        // Away from the focus the group is dispersed: well below the crest.
        assert!(surface(6.0, 14.0).abs() < 0.02, "{}", surface(6.0, 14.0));
        assert!(surface(0.0, 20.0).abs() < 0.03, "{}", surface(0.0, 20.0));
    }
}

#[test]
fn an_irregular_signal_makes_the_spectrums_hm0_at_the_paddle() {
    use sphwave_wavemakers::linear::{Paddle, height_to_stroke, wavenumber};
    use sphwave_wavemakers::paddle_signals::PaddleSignal;
    let (d, g) = (0.4, 9.81);
    let s = Jonswap::new(0.08, 1.4, 3.3).unwrap();
    let cut = Discretization {
        f_min: 0.3,
        f_max: 3.0,
        count: 300,
        seed: 9,
        random_amplitudes: false,
    };
    let signal = PaddleSignal::irregular(&s, &cut, (d, g), Paddle::Piston, (0.0, 2.8)).unwrap();
    let m0: f64 = signal
        .harmonics()
        .iter()
        .map(|h| {
            let k = wavenumber(h.omega, d, g).unwrap();
            0.5 * (h.half_stroke * height_to_stroke(Paddle::Piston, k, d)).powi(2)
        })
        .sum();
    assert_relative_eq!(4.0 * m0.sqrt(), 0.08, max_relative = 5e-3);
    // The paddle's largest excursion over 200 s is far below the sum of its strokes.
    let peak = signal.peak_excursion(200.0);
    assert!(
        peak > 0.0 && peak < 0.5 * signal.max_excursion(),
        "{peak} {}",
        signal.max_excursion()
    );
}
