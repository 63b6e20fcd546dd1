//! A corpus of hand-written bad scenario files (`tests/bad-scenarios/`), each a change
//! of one place in the valid `tests/small_tank.toml`, each with the message it must
//! give in its `# expect:` lines: a regression in an error message (its file, line,
//! field or reason) fails here.

use sphwave_scenarios::Scenario;
use std::path::Path;

/// Parses and builds `text` as the file `name`: the error's message, or `None` if the
/// case builds.
fn refusal(text: &str, name: &str) -> Option<String> {
    match Scenario::parse(text, name).and_then(|s| s.build(name, text)) {
        Ok(_) => None,
        Err(e) => Some(e.to_string()),
    }
}

#[test]
fn the_small_tank_is_valid() {
    let text = include_str!("small_tank.toml");
    assert_eq!(refusal(text, "small_tank.toml"), None);
}

#[test]
fn every_bad_file_gives_its_message() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad-scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 15, "the corpus has {} files", files.len());
    let mut failures = Vec::new();
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        let expects: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix("# expect: "))
            .collect();
        assert!(!expects.is_empty(), "{name} has no `# expect:` line");
        match refusal(&text, &name) {
            None => failures.push(format!("{name}: accepted")),
            Some(message) => {
                for e in expects.iter().filter(|e| !message.contains(*e)) {
                    failures.push(format!("{name}: {message:?} lacks {e:?}"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
