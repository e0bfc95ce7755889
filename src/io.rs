//! Output files and text: atomic writes through temporaries beside the target, their clean-up
//! on a signal, and the shortest round-trip number format every CSV uses.

use std::io::Write;
use std::path::Path;

use crate::error::Error;

/// Every temporary output file created in this process (`temp_beside`), so a SIGINT/SIGTERM
/// handler can remove them; a path that was already moved into place is simply gone.
static TEMPORARIES: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Outputs complete as temporaries but not yet moved into place, while the process holds its
/// outputs back ([`hold_outputs`]): (temporary, target), in the order they were finished.
static HELD: std::sync::Mutex<Option<Vec<(tempfile::TempPath, std::path::PathBuf)>>> =
    std::sync::Mutex::new(None);

/// From now on every finished output waits as its temporary until [`commit_outputs`] (a
/// command that fails later, even on its last write to stdout, then leaves every file as it
/// was). Without it (a library user) each output moves into place when it is finished.
pub fn hold_outputs() {
    if let Ok(mut held) = HELD.lock() {
        held.get_or_insert_with(Vec::new);
    }
}

/// Moves every held output into place, in order, and stops holding. The first failure is the
/// error; the outputs after it are removed.
pub fn commit_outputs() -> Result<(), Error> {
    let held = HELD
        .lock()
        .ok()
        .and_then(|mut h| h.take())
        .unwrap_or_default();
    for (tmp, path) in held {
        rename_into_place(tmp, &path)?;
    }
    Ok(())
}

/// Removes every held output (their targets stay as they were) and stops holding.
pub fn discard_outputs() {
    let held = HELD.lock().ok().and_then(|mut h| h.take());
    drop(held);
}

/// Moves the finished temporary `tmp` into place at `path`, or holds it there until
/// [`commit_outputs`] while outputs are held.
pub fn persist(tmp: tempfile::TempPath, path: &Path) -> Result<(), Error> {
    if let Ok(mut held) = HELD.lock()
        && let Some(list) = held.as_mut()
    {
        list.push((tmp, path.to_path_buf()));
        return Ok(());
    }
    rename_into_place(tmp, path)
}

fn rename_into_place(tmp: tempfile::TempPath, path: &Path) -> Result<(), Error> {
    tmp.persist(path).map_err(|e| Error::Io {
        context: format!("cannot write {}", path.display()),
        source: e.error,
    })
}

/// Removes every temporary output file not yet moved into place (for a signal handler).
pub fn remove_temporaries() {
    if let Ok(list) = TEMPORARIES.lock() {
        for p in list.iter() {
            let _ = std::fs::remove_file(p);
        }
    }
}

/// A temporary file beside `path` (same directory, so the final rename is atomic), ending in
/// `suffix`: an unpredictable `.flexfly-XXXXXX` name created with O_EXCL (a planted symlink is
/// never followed), with the permissions of the file it will replace, or 0644 for a new one
/// (tempfile's default is 0600). Refuses (exit 2) to replace anything but a regular file: a
/// symlink, a directory or a device node stays as it is.
pub fn temp_beside(path: &Path, suffix: &str) -> Result<tempfile::NamedTempFile, Error> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let existing = std::fs::symlink_metadata(path).ok();
    if let Some(md) = &existing
        && !md.file_type().is_file()
    {
        return Err(Error::OutputPath {
            path: path.to_path_buf(),
            why: "not a regular file (a symlink, directory or device); refusing to replace it"
                .into(),
        });
    }
    let mut b = tempfile::Builder::new();
    b.prefix(".flexfly-").suffix(suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(existing.map_or_else(
            || std::fs::Permissions::from_mode(0o644),
            |md| md.permissions(),
        ));
    }
    if !dir.is_dir() {
        return Err(Error::OutputPath {
            path: path.to_path_buf(),
            why: format!("the directory {} does not exist", dir.display()),
        });
    }
    let f = b.tempfile_in(dir).map_err(|e| Error::Io {
        context: format!("cannot create a file beside {}", path.display()),
        source: e,
    })?;
    if let Ok(mut list) = TEMPORARIES.lock() {
        list.push(f.path().to_path_buf());
    }
    Ok(f)
}

/// Writes a file atomically: into a temporary file beside it, renamed on success (or held,
/// [`persist`]), so an existing file is never left half-written.
pub fn write_atomic(
    path: &Path,
    f: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Error> {
    let ctx = |what: &str| format!("{what} {}", path.display());
    if is_stdout(path) {
        let mut w = std::io::BufWriter::new(std::io::stdout().lock());
        return f(&mut w).and_then(|_| w.flush()).map_err(|e| Error::Io {
            context: "cannot write to stdout".into(),
            source: e,
        });
    }
    let mut tmp = temp_beside(path, ".tmp")?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        f(&mut w).map_err(|e| Error::Io {
            context: ctx("cannot write"),
            source: e,
        })?;
        w.flush().map_err(|e| Error::Io {
            context: ctx("cannot write"),
            source: e,
        })?;
    }
    persist(tmp.into_temp_path(), path)
}

/// Refuses an input that is not a regular file (a FIFO, socket or device would block or never
/// end) before it is opened: the reason, for the caller's message naming the file.
pub fn check_regular_input(path: &Path) -> Result<(), String> {
    let md = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if md.is_file() {
        Ok(())
    } else if md.is_dir() {
        Err("a directory, not a file".into())
    } else {
        Err("not a regular file (a FIFO, socket or device); refusing to read it".into())
    }
}

/// `x` for a table, to `sig` significant digits (>= 1): plain decimals from 1e-3 to 1e6
/// ("5.536704", "173586.8"), scientific beyond ("1.301901e6", "2.5e-5"), "0" for zero, never
/// a mantissa with "e0".
pub fn eng(x: f64, sig: usize) -> String {
    let sig = sig.max(1);
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let mag = x.abs().log10().floor();
    if (1e-3..1e6).contains(&x.abs()) {
        let decimals = (sig as f64 - 1.0 - mag).max(0.0) as usize;
        return format!("{x:.decimals$}");
    }
    format!("{x:.*e}", sig - 1)
}

pub use crate::error::{range_text, short_number};

/// Shortest round-trip text of `v` (zmij), "0" for either zero: what every CSV writes.
pub fn fmt_f64(buf: &mut zmij::Buffer, v: f64) -> &str {
    if v == 0.0 { "0" } else { buf.format(v) }
}

/// A CSV streamed into a temporary file beside its target and moved into place only by
/// [`finish`](Self::finish), so an existing file is never left half-written.
pub struct AtomicCsv {
    path: std::path::PathBuf,
    tmp: Option<tempfile::NamedTempFile>,
    writer: std::io::BufWriter<Box<dyn Write + Send>>,
}

/// `-` as an output path: standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

impl AtomicCsv {
    /// Creates the temporary file (or, for `-`, writes to stdout) and writes the header row.
    pub fn create(path: &Path, header: &[String]) -> Result<Self, Error> {
        let (tmp, sink): (Option<tempfile::NamedTempFile>, Box<dyn Write + Send>) =
            if is_stdout(path) {
                (None, Box::new(std::io::stdout()))
            } else {
                let tmp = temp_beside(path, ".csv.tmp")?;
                let file = tmp.reopen().map_err(|e| Error::Io {
                    context: format!("cannot write {}", path.display()),
                    source: e,
                })?;
                (Some(tmp), Box::new(file))
            };
        let mut out = AtomicCsv {
            path: path.to_path_buf(),
            tmp,
            writer: std::io::BufWriter::with_capacity(1 << 16, sink),
        };
        out.write_line(format!("{}\n", header.join(",")).as_bytes())?;
        Ok(out)
    }

    /// Writes one line (with its newline).
    pub fn write_line(&mut self, line: &[u8]) -> Result<(), Error> {
        self.writer.write_all(line).map_err(|e| Error::Io {
            context: format!("cannot write {}", self.path.display()),
            source: e,
        })
    }

    /// Flushes and moves the file into place ([`persist`]).
    pub fn finish(mut self) -> Result<(), Error> {
        self.writer.flush().map_err(|e| Error::Io {
            context: format!("cannot write {}", self.path.display()),
            source: e,
        })?;
        if let Some(tmp) = self.tmp.take() {
            persist(tmp.into_temp_path(), &self.path)?;
        }
        Ok(())
    }
}
