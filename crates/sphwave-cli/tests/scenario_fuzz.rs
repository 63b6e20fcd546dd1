//! Mutated scenario files (random bytes, deleted lines, wrong types, huge, negative and
//! NaN numbers, names and vectors of any kind) always give Ok or a clear error: never a
//! panic, never a hang; an accepted name is always a safe file stem.

use proptest::prelude::*;
use sphwave_scenarios::Scenario;

const CASE_B: &str = include_str!("../../../examples/solitary_box.toml");

/// Parses, validates and, when the case is small, builds. Builds of big cases (a
/// mutation can make millions of particles, which is valid) are skipped: only their
/// validation runs.
fn try_everything(text: &str) {
    let Ok(scenario) = Scenario::parse(text, "fuzz.toml") else {
        return;
    };
    if scenario.validate("fuzz.toml", text).is_err() {
        return;
    }
    let ph = &scenario.physics;
    let area: f64 = scenario
        .fluid
        .iter()
        .map(|f| {
            let (lo, hi) = (f.min.as_slice(), f.max.as_slice());
            lo.iter().zip(hi).map(|(a, b)| b - a).product::<f64>()
        })
        .sum();
    if area / (ph.dp * ph.dp) < 40_000.0 {
        let _ = scenario.build("fuzz.toml", text);
    }
}

/// The file's numbers, as (start, end) byte ranges.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !b[i - 1].is_ascii_alphanumeric()) {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.' || b[i] == b'e') {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(pos in 0usize..4000, bytes in proptest::collection::vec(any::<u8>(), 1..8)) {
        let mut b = CASE_B.as_bytes().to_vec();
        let at = pos % b.len();
        for (k, x) in bytes.iter().enumerate() {
            if at + k < b.len() {
                b[at + k] = *x;
            }
        }
        try_everything(&String::from_utf8_lossy(&b));
    }

    #[test]
    fn deleted_lines_never_panic(line in 0usize..200) {
        let lines: Vec<&str> = CASE_B.lines().collect();
        let k = line % lines.len();
        let text: String = lines.iter().enumerate().filter(|(i, _)| *i != k).map(|(_, l)| format!("{l}\n")).collect();
        try_everything(&text);
    }

    #[test]
    fn replaced_numbers_never_panic(which in 0usize..200, value in prop_oneof![
        Just("nan".to_string()), Just("inf".to_string()), Just("-inf".to_string()),
        Just("-1.0".to_string()), Just("0".to_string()), Just("1e308".to_string()),
        Just("-1e308".to_string()), Just("1e-300".to_string()), Just("\"text\"".to_string()),
        Just("[1.0]".to_string()), Just("true".to_string()), Just("99999999999999999999".to_string()),
        (-1e6f64..1e6).prop_map(|x| format!("{x:?}")),
    ]) {
        let spans = numbers(CASE_B);
        let (a, b) = spans[which % spans.len()];
        let text = format!("{}{}{}", &CASE_B[..a], value, &CASE_B[b..]);
        try_everything(&text);
    }

    /// Any string as the case's name or a gauge's: accepted only as a safe file stem.
    #[test]
    fn any_name_is_a_safe_stem_or_refused(name in any::<String>(), gauge in any::<bool>()) {
        let quoted = toml::Value::String(name.clone()).to_string();
        let from = if gauge { "name = \"x35\"" } else { "name = \"box_Hd0.300\"" };
        let text = CASE_B.replacen(from, &format!("name = {quoted}"), 1);
        let Ok(scenario) = Scenario::parse(&text, "fuzz.toml") else {
            return Ok(());
        };
        if scenario.validate("fuzz.toml", &text).is_ok() {
            prop_assert!(sphwave_outputs::output_folders::file_stem(&name).is_ok(), "{:?} accepted", name);
        }
    }

    /// A vector of any length in any place of a 2D file: a length other than 2 or 3 is
    /// refused as the file is read; 3 components are read, then refused for not being
    /// the length of domain.min's (or, put in domain.min, of the others').
    #[test]
    fn vectors_of_other_lengths_are_refused(which in 0usize..16, length in 0usize..5) {
        let at: Vec<usize> = CASE_B.match_indices("min = [").chain(CASE_B.match_indices("max = [")).map(|(i, _)| i).collect();
        let start = at[which % at.len()] + 6;
        let end = start + CASE_B[start..].find(']').unwrap() + 1;
        let vector = format!("[{}]", vec!["1.0"; length].join(", "));
        let text = format!("{}{}{}", &CASE_B[..start], vector, &CASE_B[end..]);
        let parsed = Scenario::parse(&text, "fuzz.toml");
        prop_assert_eq!(parsed.is_ok(), length == 2 || length == 3);
        match parsed {
            Err(e) => prop_assert!(e.to_string().contains(&format!("a vector of {length} component(s)")), "{}", e),
            Ok(s) if length == 3 => {
                let e = s.dimension("fuzz.toml", &text).unwrap_err().to_string();
                prop_assert!(e.contains("components where domain.min has"), "{}", e);
            }
            Ok(s) => prop_assert_eq!(s.dimension("fuzz.toml", &text).unwrap(), 2),
        }
    }
}
