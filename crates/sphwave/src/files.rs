//! Atomic file writes: a run stopped at any instant leaves every output file either in
//! its previous state or whole in its new one, never half written.

use crate::{Error, Result};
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
/// The temporary file is made new (`create_new`, after removing one that a killed run
/// left behind), so that a symbolic link planted under its name is never followed; the
/// rename replaces a link at `path` itself rather than writing through it.
///
/// # Errors
/// [`Error::Io`] naming the file on any failure (a missing folder, no permission, a
/// full disk); the temporary file is removed and `path` is left as it was.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("summary.csv");
/// sphwave::files::write_atomic(&path, b"a,b\n1,2\n").unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n1,2\n");
/// ```
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    write_atomic_streamed(path, bytes.len() as u64, |w| w.write_all(bytes))
}

/// Writes the `len` bytes that `write` puts out to `path` atomically without holding
/// them in memory (what [`write_atomic`] does with bytes in hand): through a buffered
/// writer into the temporary file, which is then synced and renamed over `path`. A `write`
/// that puts out another number of bytes than `len` is an error (nothing replaces
/// `path`).
///
/// # Errors
/// [`Error::Io`] naming `path`; the temporary file is removed.
pub fn write_atomic_streamed(
    path: impl AsRef<Path>,
    len: u64,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let path = path.as_ref();
    let tmp = temporary_path(path);
    let written = remove_if_present(&tmp)
        .and_then(|_| {
            std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&tmp)
        })
        .and_then(|f| {
            let mut out = HalfwayPause {
                inner: std::io::BufWriter::new(f),
                path,
                written: 0,
                half: len / 2,
            };
            write(&mut out)?;
            if out.written != len {
                return Err(std::io::Error::other(format!(
                    "{} bytes written where {len} were announced",
                    out.written
                )));
            }
            let f = out.inner.into_inner().map_err(|e| e.into_error())?;
            f.sync_all()
        })
        .and_then(|_| std::fs::rename(&tmp, path));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, e)
    })
}

/// A writer that counts its bytes and, once half of them are in the file, gives the
/// crash tests their pause ([`crash_tests::pause_if_asked`]): a run killed there
/// leaves a half-written temporary file and the previous file whole.
struct HalfwayPause<'a> {
    inner: std::io::BufWriter<std::fs::File>,
    path: &'a Path,
    written: u64,
    half: u64,
}

impl Write for HalfwayPause<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let before = self.written;
        let take = if before < self.half {
            buf.len().min((self.half - before) as usize)
        } else {
            buf.len()
        };
        let n = self.inner.write(&buf[..take])?;
        self.written += n as u64;
        if before < self.half && self.written >= self.half {
            self.inner.flush()?;
            crash_tests::pause_if_asked(self.path, self.inner.get_mut())?;
        }
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

fn remove_if_present(path: &Path) -> std::io::Result<()> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        other => other,
    }
}

/// Instrumentation for the crash tests (`crates/sphwave-cli/tests/crashes.rs`), which
/// kill a run with SIGKILL in the middle of a write.
mod crash_tests {
    use std::io::Write;
    use std::path::Path;
    use std::sync::OnceLock;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// The environment variable: `PATTERN` or `PATTERN#N`.
    pub const VARIABLE: &str = "SPHWAVE_PAUSE_IN_WRITE";

    static ASKED: OnceLock<Option<(String, usize)>> = OnceLock::new();
    static SEEN: AtomicUsize = AtomicUsize::new(0);

    /// With `SPHWAVE_PAUSE_IN_WRITE=PATTERN[#N]` set, the N-th (default: first) atomic
    /// write to a path holding PATTERN stops with its temporary file half written and
    /// flushed, says so on stderr (`sphwave: paused writing PATH`) and waits to be
    /// killed. Read once; unset, it does nothing.
    pub fn pause_if_asked(path: &Path, file: &mut std::fs::File) -> std::io::Result<()> {
        let asked = ASKED.get_or_init(|| {
            let v = std::env::var(VARIABLE).ok()?;
            let (pattern, n) = match v.rsplit_once('#') {
                Some((p, n)) => (p.to_owned(), n.parse().ok()?),
                None => (v, 1),
            };
            Some((pattern, n))
        });
        let Some((pattern, n)) = asked else {
            return Ok(());
        };
        if !path.to_string_lossy().contains(pattern.as_str())
            || SEEN.fetch_add(1, Ordering::SeqCst) + 1 != *n
        {
            return Ok(());
        }
        file.flush()?;
        file.sync_all()?;
        eprintln!("sphwave: paused writing {}", path.display());
        loop {
            std::thread::sleep(std::time::Duration::from_secs(1));
        }
    }
}
