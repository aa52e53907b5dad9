//! Output files: checked when the arguments are read, written whole or not at all.
//!
//! An output path must be new or a regular file: a directory, a symbolic link, a device, a FIFO
//! or a socket there is refused (exit 2) before any work starts, and again just before the file
//! replaces it. `-o -` writes to stdout instead ([`OutputFile::check_or_stdout`]). The bytes go to a temporary file created exclusively, with an unpredictable name,
//! in the target's directory (the `tempfile` crate), which is then renamed over the target; it
//! is removed on every error and, through [`remove_pending_on_signal`], on SIGINT, SIGTERM and
//! SIGHUP.

use super::Failure;
use luz::report::messages::io_problem;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The temporary file being written, if any, for the signal handler to remove.
static PENDING: Mutex<Option<PathBuf>> = Mutex::new(None);

/// Removes the temporary output file when the process is interrupted (SIGINT, SIGTERM, SIGHUP),
/// then exits with 128 + 2, as the shell reports an interrupted command. Call once, early.
pub fn remove_pending_on_signal() {
    // The handler runs on its own thread, so it may lock and touch the file system.
    let _ = ctrlc::set_handler(|| {
        if let Ok(mut pending) = PENDING.lock()
            && let Some(p) = pending.take()
        {
            let _ = std::fs::remove_file(p);
        }
        std::process::exit(130);
    });
}

/// A path an output file may be written to: new, or a regular file (see the module's doc).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputFile {
    flag: &'static str,
    path: PathBuf,
    /// `-`: the bytes go to stdout.
    stdout: bool,
}

impl OutputFile {
    /// Checks `path`, given with `flag` (`-o`, `--chart`), for writing. Errors name the flag,
    /// the path and what is there.
    pub fn check(flag: &'static str, path: &Path) -> Result<Self, Failure> {
        let out = Self {
            flag,
            path: path.to_path_buf(),
            stdout: false,
        };
        out.still_writable()?;
        Ok(out)
    }

    /// [`OutputFile::check`] for an SVG file (`--svg`, `--chart`): a path without the `.svg`
    /// extension is refused first, naming the flag.
    pub fn check_svg(flag: &'static str, path: &Path) -> Result<Self, Failure> {
        if !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
        {
            let p = path.display().to_string();
            return Err(Failure::new(
                format!("{flag} {p}: the figure is an SVG file (.svg)"),
                format!("{flag} {p}: a figura é um arquivo SVG (.svg)"),
            ));
        }
        Self::check(flag, path)
    }

    /// [`OutputFile::check`], or stdout for the path `-` (an image piped to another program).
    pub fn check_or_stdout(flag: &'static str, path: &Path) -> Result<Self, Failure> {
        if path.as_os_str() == "-" {
            return Ok(Self {
                flag,
                path: path.to_path_buf(),
                stdout: true,
            });
        }
        Self::check(flag, path)
    }

    /// Whether the bytes go to stdout (`-o -`): then the command's text goes to stderr.
    pub fn is_stdout(&self) -> bool {
        self.stdout
    }

    /// The path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the path is (still) new or a regular file, and its directory exists.
    fn still_writable(&self) -> Result<(), Failure> {
        let refuse = |en: &str, pt: &str| {
            let (flag, path) = (self.flag, self.path.display().to_string());
            let (en, pt) = (en.to_string(), pt.to_string());
            Failure::by(move |l| {
                format!(
                    "{flag} {path}: {} ({})",
                    l.pick(&en, &pt),
                    l.pick(
                        "luz writes only a new file or over a regular file",
                        "luz grava apenas um arquivo novo ou sobre um arquivo comum"
                    )
                )
            })
        };
        if self.path.file_name().is_none() {
            return Err(refuse("is not a file name", "não é um nome de arquivo"));
        }
        match std::fs::symlink_metadata(&self.path) {
            Ok(m) => {
                let t = m.file_type();
                if t.is_file() {
                    return Ok(());
                }
                let (en, pt) = if t.is_dir() {
                    ("is a directory", "é um diretório")
                } else if t.is_symlink() {
                    ("is a symbolic link", "é um link simbólico")
                } else {
                    kind_of_special(&t)
                };
                Err(refuse(en, pt))
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if self.dir().is_dir() {
                    Ok(())
                } else {
                    Err(refuse(
                        "its directory does not exist",
                        "seu diretório não existe",
                    ))
                }
            }
            Err(e) => {
                let why = io_problem(&e);
                let (flag, path) = (self.flag, self.path.display().to_string());
                Err(Failure::by(move |l| {
                    format!("{flag} {path}: {}", why.get(l))
                }))
            }
        }
    }

    fn dir(&self) -> &Path {
        self.path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
    }
}

#[cfg(unix)]
fn kind_of_special(t: &std::fs::FileType) -> (&'static str, &'static str) {
    use std::os::unix::fs::FileTypeExt;
    if t.is_char_device() || t.is_block_device() {
        ("is a device", "é um dispositivo")
    } else if t.is_fifo() {
        ("is a FIFO (named pipe)", "é um FIFO (pipe nomeado)")
    } else if t.is_socket() {
        ("is a socket", "é um soquete")
    } else {
        ("is not a regular file", "não é um arquivo comum")
    }
}

#[cfg(not(unix))]
fn kind_of_special(_: &std::fs::FileType) -> (&'static str, &'static str) {
    ("is not a regular file", "não é um arquivo comum")
}

/// Writes `bytes` to `out` atomically: to a new temporary file beside it (exclusive, random
/// name, mode 0644), then renamed over it, so an interrupted or failed write never leaves a
/// half-written file at the path, nor the temporary file.
pub fn write_atomically(out: &OutputFile, bytes: &[u8]) -> Result<(), Failure> {
    write_parts_atomically(out, &[bytes])
}

/// [`write_atomically`] for a file made of `parts`, one after the other.
pub fn write_parts_atomically(out: &OutputFile, parts: &[&[u8]]) -> Result<(), Failure> {
    let write_all = |w: &mut dyn Write| -> std::io::Result<()> {
        for p in parts {
            w.write_all(p)?;
        }
        w.flush()
    };
    if out.stdout {
        // A closed pipe ends quietly, as the text output does; any other failure is reported.
        let mut s = std::io::stdout().lock();
        return match write_all(&mut s) {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                let why = io_problem(&e);
                Err(Failure::by(move |l| {
                    format!(
                        "-o -: {}: {}",
                        l.pick(
                            "cannot write to stdout",
                            "não foi possível escrever na saída"
                        ),
                        why.get(l)
                    )
                }))
            }
            _ => Ok(()),
        };
    }
    out.still_writable()?;
    let name = out.path.file_name().unwrap_or_default().to_string_lossy();
    let failed = |e: std::io::Error| {
        let why = io_problem(&e);
        let path = out.path.display().to_string();
        Failure::by(move |l| {
            format!(
                "{} {path}: {}",
                l.pick("cannot write", "não foi possível gravar"),
                why.get(l)
            )
        })
    };
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let mut tmp = builder.tempfile_in(out.dir()).map_err(failed)?;
    if let Ok(mut pending) = PENDING.lock() {
        *pending = Some(tmp.path().to_path_buf());
    }
    let result = write_all(&mut tmp)
        .map_err(failed)
        .and_then(|_| out.still_writable())
        .and_then(|_| {
            tmp.persist(&out.path)
                .map(|_| ())
                .map_err(|e| failed(e.error))
        });
    // On an error the temporary file was removed when `tmp` was dropped.
    if let Ok(mut pending) = PENDING.lock() {
        *pending = None;
    }
    result
}
