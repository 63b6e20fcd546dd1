//! What stops a run after a step: a non-finite value, the time step held at its floor,
//! or too much of the fluid excluded; each named with the particles concerned.

use sphwave::core::{ParticleKind, Particles, Real};
use sphwave::integrators::State;
use sphwave::{ExclusionCounts, observers::StepReport};

/// The particles named in a diagnosis: at most five, as `id at (x, z)` in 2D and
/// `id at (x, y, z)` in 3D.
pub(crate) fn name_particles<const D: usize>(
    p: &Particles<D>,
    indices: impl Iterator<Item = usize>,
) -> String {
    let named: Vec<String> = indices
        .take(5)
        .map(|i| {
            let at: Vec<String> = p.position[i].iter().map(|x| format!("{x:.4}")).collect();
            format!("{} at ({})", p.id[i], at.join(", "))
        })
        .collect();
    named.join(", ")
}

/// What one step did, as the diagnosis sees it.
pub(crate) struct StepOutcome<'a, const D: usize> {
    /// The step's report.
    pub report: &'a StepReport,
    /// The state after it.
    pub state: &'a State<D>,
    /// Every fluid particle excluded so far, the newest last.
    pub excluded: &'a Particles<D>,
    /// The exclusion counts before the step.
    pub before: ExclusionCounts,
    /// The exclusion counts after it.
    pub after: ExclusionCounts,
}

/// Why the run must stop after this step, or `None`: a fluid particle took a
/// non-finite value (named), the time step fell to its floor (the largest
/// acceleration's and the fastest particle named), or more than
/// `max_excluded_fraction` of the `fluid` particles the run started with have been
/// excluded (the last five named).
pub(crate) fn diagnose<const D: usize>(
    outcome: &StepOutcome<'_, D>,
    max_excluded_fraction: Real,
    fluid: usize,
) -> Option<String> {
    let StepOutcome {
        report,
        state,
        excluded: ex,
        before,
        after,
    } = outcome;
    let newest = |n: usize| ex.len().saturating_sub(n)..ex.len();
    if after.non_finite > before.non_finite {
        let new = after.non_finite - before.non_finite;
        return Some(format!(
            "{new} fluid particle(s) took a non-finite position, velocity or density: {}",
            name_particles(ex, newest(report.newly_excluded))
        ));
    }
    if report.clamped {
        return Some(clamped(report, state));
    }
    if after.total() as Real > max_excluded_fraction * fluid.max(1) as Real {
        return Some(format!(
            "{} fluid particles excluded ({} left the domain, {} non-finite, {} with density out of limits), more than {} % of {}; the last: {}",
            after.total(),
            after.outside,
            after.non_finite,
            after.density,
            100.0 * max_excluded_fraction,
            fluid,
            name_particles(ex, newest(5))
        ));
    }
    None
}

/// The diagnosis of a step held at its floor: the fluid particle with the largest
/// acceleration and the fastest one.
fn clamped<const D: usize>(report: &StepReport, state: &State<D>) -> String {
    let p = &state.particles;
    let fluid = || (0..p.len()).filter(|&i| p.kind[i] == ParticleKind::Fluid);
    let worst = fluid().max_by(|&a, &b| {
        state.acceleration[a]
            .norm()
            .total_cmp(&state.acceleration[b].norm())
    });
    let fastest = fluid().max_by(|&a, &b| p.velocity[a].norm().total_cmp(&p.velocity[b].norm()));
    let named = |i: Option<usize>| {
        i.map_or(String::from("(none)"), |i| {
            name_particles(p, std::iter::once(i))
        })
    };
    format!(
        "the time step fell below its floor dt_min = {:.3e} s; the largest acceleration, {:.3e} m/s^2, is on particle {}; the fastest particle, at {:.3} m/s, is {}",
        report.dt,
        worst.map_or(0.0, |i| state.acceleration[i].norm()),
        named(worst),
        fastest.map_or(0.0, |i| p.velocity[i].norm()),
        named(fastest)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use sphwave::core::{BodyId, Vector2};

    fn state() -> State<2> {
        let mut p = Particles::<2>::new();
        for k in 0..4 {
            let x = Vector2::new(0.1 * k as Real, 0.0);
            let v = Vector2::new(k as Real, 0.0);
            p.push(x, v, 1000.0, 1.0, ParticleKind::Fluid, BodyId(0));
        }
        let mut s = State::new(p);
        s.acceleration[2] = Vector2::new(0.0, -50.0);
        s
    }

    fn report(clamped: bool, newly_excluded: usize) -> StepReport {
        StepReport {
            step: 7,
            time: 0.5,
            dt: 1e-7,
            clamped,
            newly_excluded,
            total_excluded: newly_excluded,
        }
    }

    /// The outcome of a step with exclusion counts `before` and `after`, each
    /// (outside, non-finite).
    fn outcome<'a>(
        report: &'a StepReport,
        state: &'a State<2>,
        excluded: &'a Particles<2>,
        before: (usize, usize),
        after: (usize, usize),
    ) -> StepOutcome<'a, 2> {
        StepOutcome {
            report,
            state,
            excluded,
            before: counts(before.0, before.1),
            after: counts(after.0, after.1),
        }
    }

    fn counts(outside: usize, non_finite: usize) -> ExclusionCounts {
        ExclusionCounts {
            outside,
            non_finite,
            density: 0,
        }
    }

    #[test]
    fn a_quiet_step_goes_on() {
        let (s, ex) = (state(), Particles::<2>::new());
        let r = report(false, 0);
        let outcome = outcome(&r, &s, &ex, (0, 0), (0, 0));
        assert_eq!(diagnose(&outcome, 0.01, 100), None);
    }

    #[test]
    fn a_clamped_step_names_the_largest_acceleration_and_the_fastest_particle() {
        let (s, ex) = (state(), Particles::<2>::new());
        let r = report(true, 0);
        let outcome = outcome(&r, &s, &ex, (0, 0), (0, 0));
        let d = diagnose(&outcome, 0.01, 100).unwrap();
        assert!(
            d.contains("5.000e1 m/s^2, is on particle 2 at (0.2000"),
            "{d}"
        );
        assert!(d.contains("at 3.000 m/s, is 3 at (0.3000"), "{d}");
    }

    #[test]
    fn non_finite_values_come_before_the_exclusion_count() {
        let s = state();
        let ex = s.particles.clone();
        let r = report(false, 2);
        let outcome = outcome(&r, &s, &ex, (0, 0), (50, 2));
        let d = diagnose(&outcome, 0.01, 100).unwrap();
        assert!(
            d.starts_with("2 fluid particle(s) took a non-finite"),
            "{d}"
        );
        assert!(
            d.ends_with("2 at (0.2000, 0.0000), 3 at (0.3000, 0.0000)"),
            "{d}"
        );
    }

    #[test]
    fn too_many_exclusions_stop_the_run_and_one_more_than_allowed_is_too_many() {
        let s = state();
        let ex = s.particles.clone();
        let r = report(false, 1);
        let at = |total: usize| outcome(&r, &s, &ex, (total - 1, 0), (total, 0));
        assert_eq!(diagnose(&at(1), 0.01, 100), None);
        let d = diagnose(&at(2), 0.01, 100).unwrap();
        assert!(
            d.starts_with("2 fluid particles excluded (2 left the domain"),
            "{d}"
        );
        assert!(d.contains("more than 1 % of 100"), "{d}");
    }
}
