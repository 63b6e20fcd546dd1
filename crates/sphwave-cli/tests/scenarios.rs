//! Scenario files: malformed ones get an error with the line, impossible values are
//! refused before any particle is made, and valid ones build.

use sphwave_scenarios::{Error, Scenario};

const CASE_B: &str = include_str!("../../../examples/solitary_box.toml");

fn build(text: &str) -> Result<sphwave_scenarios::Case, Error> {
    Scenario::parse(text, "case.toml")?.build("case.toml", text)
}

fn replace(from: &str, to: &str) -> String {
    assert!(CASE_B.contains(from), "{from:?} is not in the file");
    CASE_B.replacen(from, to, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn case_b_builds_and_checks() {
    let case = build(CASE_B).unwrap();
    let counts = case.counts();
    assert!(counts.fluid > 20_000 && counts.moving > 0 && counts.fixed > 0);
    let report = sphwave_scenarios::check(&case).unwrap();
    // c0 = 20 sqrt(g d0), h = coefh sqrt(2) dp with the file's coefh 1.2.
    assert!((report.c0 - 20.0 * 9.81f64.sqrt()).abs() < 1e-9);
    assert!((report.h - 1.2 * 2f64.sqrt() * 0.05).abs() < 1e-12);
    assert!(report.first_dt > 0.0 && report.first_dt < 0.2 * report.h / report.c0 * 1.0001);
    // Checked with its particles handed over (the main job's way), the same report.
    let owned = sphwave_scenarios::check_owned(case.clone()).unwrap();
    assert_eq!(owned.first_dt.to_bits(), report.first_dt.to_bits());
    assert_eq!(
        (owned.counts, owned.steps, owned.memory),
        (report.counts, report.steps, report.memory)
    );
}

#[test]
fn a_wrong_type_names_its_line_and_what_was_expected() {
    let text = replace("\ndp = 0.05\n", "\ndp = \"fine\"\n");
    let Err(err) = Scenario::parse(&text, "case.toml") else {
        panic!("parsed")
    };
    let Error::Parse { line, message, .. } = &err else {
        panic!("{err}")
    };
    assert_eq!(*line, line_of(&text, "dp = \"fine\""));
    assert!(
        message.contains("float") || message.contains("expected"),
        "{message}"
    );
}

#[test]
fn an_unknown_or_missing_field_is_named() {
    let text = replace("cfl = 0.2", "cfl = 0.2\nclf = 0.3");
    let err = Scenario::parse(&text, "case.toml").unwrap_err().to_string();
    assert!(
        err.contains("clf") && err.contains(&format!(":{}:", line_of(&text, "clf"))),
        "{err}"
    );
    let text = replace("t_end = 17.0\n", "");
    let err = Scenario::parse(&text, "case.toml").unwrap_err().to_string();
    assert!(err.contains("t_end"), "{err}");
}

fn refused(text: &str, field: &str) -> String {
    match build(text) {
        Err(e @ Error::Invalid { .. }) => {
            let s = e.to_string();
            assert!(s.contains(field), "{s} does not name {field}");
            s
        }
        Err(e) => panic!("expected a refusal of {field}, got {e}"),
        Ok(_) => panic!("expected a refusal of {field}, the case built"),
    }
}

#[test]
fn impossible_values_are_refused_before_any_particle_is_made() {
    let s = refused(&replace("\ndp = 0.05\n", "\ndp = -0.05\n"), "physics.dp");
    assert!(
        s.contains(&format!(
            "case.toml:{}",
            CASE_B
                .lines()
                .position(|l| l.trim() == "dp = 0.05")
                .unwrap()
                + 1
        )),
        "{s}"
    );
    refused(&replace("\ndp = 0.05\n", "\ndp = 0.0\n"), "physics.dp");
    refused(&replace("\ndp = 0.05\n", "\ndp = nan\n"), "physics.dp");
    // So fine a spacing would make billions of particles.
    refused(&replace("\ndp = 0.05\n", "\ndp = 1e-5\n"), "physics.dp");
    // Fluid outside the domain.
    refused(
        &replace("max = [80.0, 1.0]", "max = [90.0, 1.0]"),
        "fluid[0].max",
    );
    // A body inside the paddle's stroke (1.44 m for H = 0.3 m).
    refused(
        &replace(
            "min = [50.0, 0.6]\nmax = [55.0, 1.2]",
            "min = [20.5, 0.6]\nmax = [25.0, 1.2]",
        ),
        "wave_maker.x",
    );
    // Above the solitary-wave limit.
    let s = refused(
        &replace("height = 0.3", "height = 0.8"),
        "wave_maker.height",
    );
    assert!(s.contains("0.78"), "{s}");
    refused(&replace("cfl = 0.2", "cfl = 1.5"), "physics.cfl");
    refused(&replace("area = 3.0", "area = -3.0"), "load.area");
    refused(&replace("body = \"box\"", "body = \"lid\""), "load.body");
    refused(&replace("t_end = 17.0", "t_end = 0.0"), "output.t_end");
}

#[test]
fn a_scenario_survives_a_round_trip_through_toml() {
    let s = Scenario::parse(CASE_B, "case.toml").unwrap();
    let again = Scenario::parse(&s.to_toml().unwrap(), "again.toml").unwrap();
    assert_eq!(s, again);
}

/// `boundary = "mdbc"` gives every wall, paddle and box particle a ghost node in the
/// fluid: the tank's inside, in front of the paddle, outside the box.
#[test]
fn an_mdbc_scenario_mirrors_every_boundary_particle_into_the_fluid() {
    use sphwave_scenarios::cases::BoundaryChoice;
    let text = replace("boundary = \"dbc\"", "boundary = \"mdbc\"");
    let case = build(&text).unwrap();
    assert_eq!(case.physics.boundary, BoundaryChoice::Mdbc);
    assert_eq!(case.shapes.len(), 3);
    let ghosts =
        sphwave::boundaries::GhostNodes::from_shapes(&case.particles, &case.shapes).unwrap();
    let p = &case.particles;
    let boundary = (0..p.len()).filter(|&i| p.kind[i].is_boundary()).count();
    assert_eq!(ghosts.count(), boundary);
    for i in (0..p.len()).filter(|&i| p.kind[i].is_boundary()) {
        let g = p.position[i] + ghosts.offset(p.id[i]).unwrap();
        // Every ghost node lies in the flume (right of the paddle's face at 20 m, above
        // the bed, left of the far wall) and outside the box.
        let in_box = g.x > 50.0 && g.x < 55.0 && g.y > 0.6 && g.y < 1.2;
        let behind_paddle = p.body[i] == sphwave_scenarios::scenarios::PADDLE && g.x < 20.0;
        assert!(
            g.y > 0.0 && g.x < 80.0 && !in_box && !behind_paddle,
            "{g:?}"
        );
    }
    let text = replace("boundary = \"dbc\"", "boundary = \"mbdc\"");
    let err = Scenario::parse(&text, "case.toml").unwrap_err().to_string();
    assert!(
        err.contains("mbdc") && err.contains(&format!(":{}:", line_of(&text, "mbdc"))),
        "{err}"
    );
}

/// `shifting = "lind2012"` reaches the parameters; an impossible threshold is refused
/// with its field and line.
#[test]
fn shifting_is_read_and_checked() {
    let text = replace(
        "shifting = \"none\"",
        "shifting = \"lind2012\"\nshifting_coefficient = 3.0",
    );
    let case = build(&text).unwrap();
    let s = case.parameters.shifting.unwrap();
    assert_eq!((s.coefficient, s.free_surface_threshold), (3.0, 1.5));
    assert!(build(CASE_B).unwrap().parameters.shifting.is_none());
    let text = replace(
        "shifting = \"none\"",
        "shifting = \"lind2012\"\nshifting_threshold = 7.0",
    );
    let err = build(&text).unwrap_err().to_string();
    assert!(err.contains("shifting_threshold"), "{err}");
}

/// `start` chooses how still water is put on the lattice: balanced by default (masses
/// rho dp^2, so each particle's volume is dp^2 and the bed's density is above rho0),
/// DualSPHysics's GenCase with `"reference-mass"` (masses rho0 dp^2).
#[test]
fn the_start_is_read_and_sets_the_masses() {
    let dp2 = 0.05 * 0.05;
    let balanced = build(CASE_B).unwrap();
    let p = &balanced.particles;
    let fluid = |i: usize| p.kind[i] == sphwave::core::ParticleKind::Fluid;
    let deepest = (0..p.len())
        .filter(|&i| fluid(i))
        .min_by(|&a, &b| p.position[a][1].total_cmp(&p.position[b][1]))
        .unwrap();
    // Tait's density under the column of about 1 m at c0 = 20 sqrt(g d0) (the file's):
    // rho0 (1 + rho0 g d / B)^(1/7), B = rho0 c0^2 / 7, 0.25 % above rho0 (half of it
    // asserted, the particle standing dp/2 above the bed).
    let c0 = 20.0 * 9.81f64.sqrt();
    let bed = (1.0 + 9.81 * 1.0 / (c0 * c0 / 7.0)).powf(1.0 / 7.0) - 1.0;
    assert!(
        p.mass[deepest] > 1000.0 * dp2 * (1.0 + 0.5 * bed),
        "{}",
        p.mass[deepest]
    );
    assert!((0..p.len()).all(|i| (p.mass[i] / p.density[i] - dp2).abs() < 1e-12));
    let text = replace(
        "formulation = \"sphwave\"",
        "formulation = \"sphwave\"\nstart = \"reference-mass\"",
    );
    let gencase = build(&text).unwrap();
    let q = &gencase.particles;
    assert!((0..q.len()).all(|i| (q.mass[i] - 1000.0 * dp2).abs() < 1e-9));
    assert!(q.density[deepest] > 1000.0 * (1.0 + 0.5 * bed));
    let text = replace(
        "formulation = \"sphwave\"",
        "formulation = \"sphwave\"\nstart = \"gencase\"",
    );
    let err = build(&text).unwrap_err().to_string();
    assert!(err.contains("start") || err.contains("gencase"), "{err}");
}

/// `diffusion_scope` overrides the formulation's: every fluid pair by default (and in
/// the file), off next to DBC walls with `"away-from-walls"`, DualSPHysics's default;
/// an unknown scope is refused by name.
#[test]
fn the_diffusion_scope_is_read_and_overrides_the_formulation() {
    use sphwave::fluid::{DiffusionScope, Formulation};
    let ours = build(CASE_B).unwrap();
    assert_eq!(ours.parameters.formulation, Formulation::default());
    assert_eq!(
        ours.parameters.formulation.diffusion_scope,
        DiffusionScope::FluidPairs
    );
    let text = replace(
        "diffusion_scope = \"fluid-pairs\"",
        "diffusion_scope = \"away-from-walls\"",
    );
    let away = build(&text).unwrap();
    assert_eq!(
        away.parameters.formulation,
        Formulation {
            diffusion_scope: DiffusionScope::AwayFromWalls,
            ..Formulation::default()
        }
    );
    let text = replace(
        "diffusion_scope = \"fluid-pairs\"",
        "diffusion_scope = \"walls\"",
    );
    let Err(Error::Parse { line, message, .. }) = Scenario::parse(&text, "case.toml") else {
        panic!("an unknown scope parsed")
    };
    assert_eq!(line, line_of(&text, "diffusion_scope"));
    assert!(message.contains("walls"), "{message}");
}

/// Issue 14: case B written with 3-component vectors everywhere was once reported valid
/// and run as a 2D case with its vectors cut to two. Since issue 16 such a file is a 3D
/// scenario ([`Scenario::dimension`]): built as a 2D case it is refused at its first
/// vector, with the dimension found, and never cut to two.
#[test]
fn three_component_vectors_make_a_3d_scenario_never_a_cut_2d_one() {
    let mut text = String::new();
    for line in CASE_B.lines() {
        let l = match (line.find("= ["), line.find(']')) {
            (Some(a), Some(b)) if line.starts_with("min") || line.starts_with("max") => {
                let inner = &line[a + 3..b];
                let (x, z) = inner.split_once(',').unwrap();
                format!("{}= [{x}, 0.0,{z}]{}", &line[..a], &line[b + 1..])
            }
            _ => line.to_owned(),
        };
        text.push_str(&l);
        text.push('\n');
    }
    assert!(text.contains("min = [19.65, 0.0, -0.35]"), "{text}");
    let scenario = Scenario::parse(&text, "case.toml").unwrap();
    assert_eq!(scenario.dimension("case.toml", &text).unwrap(), 3);
    let err = scenario.build("case.toml", &text).unwrap_err();
    let Error::Invalid { path, field, .. } = &err else {
        panic!("{err}")
    };
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("min = [19.65"))
        .unwrap();
    assert_eq!(
        (path.as_str(), field.as_str()),
        (format!("case.toml:{line}").as_str(), "domain.min"),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("a 3D scenario, built as a 2D case"),
        "{err}"
    );
}
