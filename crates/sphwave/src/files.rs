//! Atomic file writes: a run stopped at any instant leaves every output file either in
//! its previous state or whole in its new one, never half written.

use sphwave_core::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The temporary name used while `path` is written: `.<name>.tmp` in the same folder,
/// so that the final rename stays on one file system (and so is atomic on POSIX).
pub fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp"))
}

/// Writes `bytes` to `path` atomically: to a temporary file in the same folder first,
/// flushed to disk, then renamed over `path`.
///
/// # Errors
/// [`Error::Io`] naming the file on any failure (a missing folder, no permission, a
/// full disk); the temporary file is removed and `path` is left as it was.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("summary.csv");
/// sphwave::write_atomic(&path, b"a,b\n1,2\n").unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n1,2\n");
/// ```
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    let path = path.as_ref();
    let tmp = temporary_path(path);
    let written = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|_| f.sync_all()))
        .and_then(|_| std::fs::rename(&tmp, path));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, &e)
    })
}
