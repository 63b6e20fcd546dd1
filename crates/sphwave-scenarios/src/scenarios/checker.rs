//! The checks of a scenario's values: each names its field and, where the file has it,
//! its line.

use super::coordinates::Coordinates;
use crate::errors::Error;
use sphwave::core::Real;

/// 1-based line and column of a byte offset.
pub(super) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset.min(text.len())).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before
        .rfind('\n')
        .map_or(before.len(), |n| before.len() - n - 1)
        + 1;
    (line, column)
}

/// Checks of values, each naming its field.
pub(super) struct Checker<'a> {
    /// The file, as errors name it.
    pub(super) path: &'a str,
    /// Its text, where a field's line is looked up.
    pub(super) text: &'a str,
}

impl Checker<'_> {
    /// The line of `key` in section `[section]` (the first after its header), if found.
    fn line_of(&self, field: &str) -> Option<usize> {
        let (section, key) = field.rsplit_once('.').unwrap_or(("", field));
        let section = section.split('[').next().unwrap_or("");
        let key = key.split('[').next().unwrap_or(key);
        let mut in_section = section.is_empty();
        for (n, line) in self.text.lines().enumerate() {
            let l = line.trim();
            if l.starts_with('[') {
                let name = l.trim_matches(|c| c == '[' || c == ']').trim();
                in_section = name == section;
                continue;
            }
            if in_section && l.split('=').next().map(str::trim) == Some(key) {
                return Some(n + 1);
            }
        }
        None
    }

    pub(super) fn fail(&self, field: &str, value: impl std::fmt::Display, reason: &str) -> Error {
        let path = match self.line_of(field) {
            Some(line) => format!("{}:{line}", self.path),
            None => self.path.to_owned(),
        };
        Error::Invalid {
            path,
            field: field.to_owned(),
            value: value.to_string(),
            reason: reason.to_owned(),
        }
    }

    /// A name that becomes part of a file name or a CSV column: a file stem
    /// (`sphwave_outputs::output_folders::file_stem`: letters, digits, `.`, `_`, `-`).
    pub(super) fn label(&self, field: &str, name: &str) -> Result<(), Error> {
        match sphwave_outputs::output_folders::file_stem(name) {
            Ok(_) => Ok(()),
            Err(sphwave_outputs::Error::UnsafeFileName { name, reason }) => {
                Err(self.fail(field, format!("{name:?}"), &reason))
            }
            Err(e) => Err(self.fail(field, format!("{name:?}"), &e.to_string())),
        }
    }

    pub(super) fn positive(&self, field: &str, v: Real) -> Result<Real, Error> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number above 0"))
        }
    }

    pub(super) fn non_negative(&self, field: &str, v: Real) -> Result<Real, Error> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number, 0 or above"))
        }
    }

    pub(super) fn finite(&self, field: &str, v: Real) -> Result<Real, Error> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }

    pub(super) fn rectangle(
        &self,
        field: &str,
        min: &Coordinates,
        max: &Coordinates,
    ) -> Result<(), Error> {
        for (lo, hi) in min.as_slice().iter().zip(max.as_slice()) {
            self.finite(&format!("{field}.min"), *lo)?;
            self.finite(&format!("{field}.max"), *hi)?;
            if !(hi > lo) {
                return Err(self.fail(
                    &format!("{field}.max"),
                    format!("{:?}", max.as_slice()),
                    "each coordinate of max must exceed that of min",
                ));
            }
        }
        Ok(())
    }
}
