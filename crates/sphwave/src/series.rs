//! Time series streamed to CSV files as a run goes.

use sphwave_core::{Error, Real, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A CSV file of time series: a header, then one row per sample, each row flushed to
/// the file as it is written, so that a run stopped midway leaves every sample taken so
/// far on disk, whole.
#[derive(Debug)]
pub struct CsvSeries {
    path: PathBuf,
    writer: BufWriter<File>,
    columns: usize,
    rows: usize,
}

impl CsvSeries {
    /// Creates (or truncates) `path` and writes the header `time,<columns...>`.
    pub fn create(path: impl AsRef<Path>, columns: &[&str]) -> Result<Self> {
        let path = path.as_ref().to_path_buf();
        let file = File::create(&path).map_err(|e| Error::io(&path, &e))?;
        let mut series = Self {
            writer: BufWriter::new(file),
            path,
            columns: columns.len(),
            rows: 0,
        };
        let header = std::iter::once("time")
            .chain(columns.iter().copied())
            .collect::<Vec<_>>()
            .join(",");
        series.write_line(&header)?;
        Ok(series)
    }

    fn write_line(&mut self, line: &str) -> Result<()> {
        writeln!(self.writer, "{line}")
            .and_then(|_| self.writer.flush())
            .map_err(|e| Error::io(&self.path, &e))
    }

    /// Appends one row: the time and one value per column (an empty field for `None`).
    ///
    /// # Errors
    /// An I/O error, or a row with the wrong number of values.
    pub fn push(&mut self, time: Real, values: &[Option<Real>]) -> Result<()> {
        if values.len() != self.columns {
            return Err(Error::LengthMismatch {
                what: "CSV row",
                found: values.len(),
                expected: self.columns,
            });
        }
        let mut line = format!("{time:.6}");
        for v in values {
            line.push(',');
            if let Some(v) = v {
                line.push_str(&format!("{v:.8e}"));
            }
        }
        self.write_line(&line)?;
        self.rows += 1;
        Ok(())
    }

    /// The number of rows written, the header not counted.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// One row of a series: the time and the values (`None` for an empty field).
pub type SeriesRow = (Real, Vec<Option<Real>>);

/// Reads back a file written by [`CsvSeries`]: the column names (without `time`) and the
/// rows (time, values; `None` for empty fields).
pub fn read_csv_series(path: impl AsRef<Path>) -> Result<(Vec<String>, Vec<SeriesRow>)> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, &e))?;
    let mut lines = text.lines();
    let bad = |line: usize, what: &str| Error::Io {
        path: path.display().to_string(),
        message: format!("line {line}: {what}"),
    };
    let header = lines.next().ok_or_else(|| bad(1, "no header"))?;
    let mut names = header.split(',');
    if names.next() != Some("time") {
        return Err(bad(1, "the first column must be `time`"));
    }
    let names: Vec<String> = names.map(str::to_owned).collect();
    let mut rows = Vec::new();
    for (k, line) in lines.enumerate() {
        let mut fields = line.split(',');
        let t: Real = fields
            .next()
            .and_then(|f| f.parse().ok())
            .ok_or_else(|| bad(k + 2, "the time does not parse"))?;
        let values: Vec<Option<Real>> = fields
            .map(|f| {
                if f.is_empty() {
                    Ok(None)
                } else {
                    f.parse().map(Some)
                }
            })
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| bad(k + 2, "a value does not parse"))?;
        if values.len() != names.len() {
            return Err(bad(k + 2, "wrong number of fields"));
        }
        rows.push((t, values));
    }
    Ok((names, rows))
}
