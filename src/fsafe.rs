//! Files written safely: no write follows a symlink it did not make, blocks on a FIFO, or
//! lands in a directory, whatever a hostile user left at the file's name.
//!
//! Every file the harness writes goes through here:
//! - a whole file ([`write_atomic`], [`AtomicFile`]) is written to a temp file in the same
//!   folder created with `O_CREAT | O_EXCL | O_NOFOLLOW` (a name planted in advance, link
//!   or not, is never opened: the next name is tried), synced, and renamed over the
//!   target. The target must be absent or a regular file, else the write is refused by
//!   name; `rename(2)` replaces a name and never writes through it, so the check is what
//!   makes the refusal clear rather than what makes it safe;
//! - a file kept open and written in place (a job's lock) is opened by [`open_regular`]
//!   with `O_NOFOLLOW | O_NONBLOCK` (no symlink at the last component, no wait for a
//!   FIFO's other end) and refused unless it is a regular file.
//!
//! Errors are `io::Error`s whose message says what is at the name; callers add the path.

use std::fs::{File, FileType, OpenOptions};
use std::io::{self, Write};
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// What a file type is, in words, when it is not a regular file.
fn what(ft: FileType) -> Option<&'static str> {
    if ft.is_file() {
        None
    } else if ft.is_symlink() {
        Some("a symbolic link")
    } else if ft.is_dir() {
        Some("a directory")
    } else if ft.is_fifo() {
        Some("a FIFO")
    } else if ft.is_socket() {
        Some("a socket")
    } else {
        Some("a device")
    }
}

/// The error of a name that holds something other than a regular file.
#[derive(Debug, thiserror::Error)]
#[error("is {0}, not a {1}; refusing to {2} it (remove it, and run again)")]
struct Refused(&'static str, &'static str, &'static str);

fn refusal(kind: &'static str) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidInput,
        Refused(kind, "regular file", "write through"),
    )
}

/// Whether `e` is a refusal of what was at a name (unusable input), not an I/O failure.
pub fn is_refusal(e: &io::Error) -> bool {
    e.get_ref().is_some_and(|r| r.is::<Refused>())
}

/// Whether `path` may be replaced by a file: absent, or a regular file. Whatever else is
/// there (a symlink, a FIFO, a directory, a device) is an error saying what it is.
pub fn check_target(path: &Path) -> io::Result<()> {
    match std::fs::symlink_metadata(path) {
        Ok(m) => match what(m.file_type()) {
            None => Ok(()),
            Some(kind) => Err(refusal(kind)),
        },
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
    }
}

/// Opens `path` for reading (a symlink is followed: reading through it writes nothing)
/// without blocking on a FIFO; anything but a regular file is refused, saying what it is,
/// so that a FIFO or a device in place of a result file never hangs a command.
pub fn open_to_read(path: &Path) -> io::Result<File> {
    let file = OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)?;
    match what(file.metadata()?.file_type()) {
        None => Ok(file),
        Some(kind) => Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            Refused(kind, "regular file", "read"),
        )),
    }
}

/// The whole content of the regular file `path` ([`open_to_read`]).
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut open_to_read(path)?, &mut bytes)?;
    Ok(bytes)
}

/// The whole content of the regular file `path` as text ([`open_to_read`]).
pub fn read_to_string(path: &Path) -> io::Result<String> {
    let mut text = String::new();
    std::io::Read::read_to_string(&mut open_to_read(path)?, &mut text)?;
    Ok(text)
}

/// Makes the folder `dir` (and its parents) unless it is there; a symlink or a file at its
/// own name is refused, so that files made "inside" it never land somewhere else.
pub fn ensure_dir(dir: &Path) -> io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let ft = std::fs::symlink_metadata(dir)?.file_type();
    if ft.is_dir() {
        return Ok(());
    }
    let kind = what(ft).unwrap_or("a regular file");
    Err(io::Error::new(
        io::ErrorKind::InvalidInput,
        Refused(kind, "directory", "write into"),
    ))
}

/// Opens `path` with `opts` without following a symlink at its last component and
/// without blocking on a FIFO; anything but a regular file is refused, saying what it is.
pub fn open_regular(path: &Path, opts: &mut OpenOptions) -> io::Result<File> {
    let file = match opts
        .custom_flags(libc::O_NOFOLLOW | libc::O_NONBLOCK)
        .open(path)
    {
        Ok(f) => f,
        Err(e) => {
            // ELOOP, EISDIR, ENXIO...: name what is there rather than the errno.
            return Err(
                match std::fs::symlink_metadata(path).map(|m| what(m.file_type())) {
                    Ok(Some(kind)) => refusal(kind),
                    _ => e,
                },
            );
        }
    };
    if let Some(kind) = what(file.metadata()?.file_type()) {
        return Err(refusal(kind));
    }
    Ok(file)
}

/// Creates `path` new: never opens an existing name, and never follows a symlink.
fn create_new(path: &Path) -> io::Result<File> {
    OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(0o644)
        .custom_flags(libc::O_NOFOLLOW)
        .open(path)
}

/// Creates `path` as a new, empty file of this process: a regular file left there (by an
/// earlier attempt) is removed first, anything else at the name is refused.
pub fn create_fresh(path: &Path) -> io::Result<File> {
    check_target(path)?;
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(e),
        _ => {}
    }
    create_new(path)
}

/// Names tried for one temp file before giving up (each taken name is skipped).
const TEMP_TRIES: u32 = 64;

/// A file being written under a temp name beside its target; [`AtomicFile::commit`]
/// moves it into place, and dropping it uncommitted removes the temp file.
#[derive(Debug)]
pub struct AtomicFile {
    file: Option<File>,
    tmp: PathBuf,
    path: PathBuf,
}

impl AtomicFile {
    /// Starts writing `path` (its folder must exist). The temp file is
    /// `.<name>.<pid>.<n>.tmp`, created new: a name that is taken, by a planted link or a
    /// file left by a killed writer, is skipped.
    pub fn create(path: &Path) -> io::Result<AtomicFile> {
        Self::create_suffixed(path, "")
    }

    /// [`AtomicFile::create`] with `suffix` after `.tmp` (an encoder that picks its format
    /// from the name, like `.png`, writes the temp file by name).
    pub fn create_suffixed(path: &Path, suffix: &str) -> io::Result<AtomicFile> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        check_target(path)?;
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        let pid = std::process::id();
        let mut last = None;
        for _ in 0..TEMP_TRIES {
            let n = NEXT.fetch_add(1, Ordering::Relaxed);
            let tmp = dir.join(format!(".{name}.{pid}.{n}.tmp{suffix}"));
            match create_new(&tmp) {
                Ok(file) => return Ok(Self::new(file, tmp, path)),
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last = Some(e),
                Err(e) => return Err(e),
            }
        }
        Err(last.unwrap_or_else(|| io::Error::other("no temp name free")))
    }

    /// Starts writing `path` through the fixed temp name `tmp` (a name users see, like a
    /// video's `.partial`): a regular file left there by an earlier attempt is replaced,
    /// anything else at that name is refused.
    pub fn create_at(path: &Path, tmp: &Path) -> io::Result<AtomicFile> {
        check_target(path)?;
        Ok(Self::new(create_fresh(tmp)?, tmp.to_path_buf(), path))
    }

    fn new(file: File, tmp: PathBuf, path: &Path) -> AtomicFile {
        AtomicFile {
            file: Some(file),
            tmp,
            path: path.to_path_buf(),
        }
    }

    /// The temp file's path.
    pub fn temp_path(&self) -> &Path {
        &self.tmp
    }

    fn file(&mut self) -> io::Result<&mut File> {
        self.file
            .as_mut()
            .ok_or_else(|| io::Error::other("file already committed"))
    }

    /// Syncs the temp file and renames it over the target (refused if the target has
    /// meanwhile become something other than a regular file); returns the open file, which
    /// is now the target's (an appender keeps writing it without opening the name again).
    pub fn commit(mut self) -> io::Result<File> {
        let file = self.file()?;
        file.flush()?;
        file.sync_all()?;
        check_target(&self.path)?;
        std::fs::rename(&self.tmp, &self.path)?;
        Ok(self.file.take().expect("checked above"))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.file()?.write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.file()?.flush()
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            // Not committed: a failed write leaves no temp file behind.
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Writes `bytes` to `path` atomically (temp file, fsync, rename), creating its folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)?;
    f.commit().map(drop)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    fn mkfifo(p: &Path) {
        let s = std::process::Command::new("mkfifo")
            .arg(p)
            .status()
            .unwrap();
        assert!(s.success());
    }

    #[test]
    fn a_write_replaces_a_regular_file_and_leaves_no_temp_file() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.txt");
        std::fs::write(&p, "old").unwrap();
        write_atomic(&p, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "new");
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_symlink_fifo_or_directory_at_the_name_is_refused_and_left_alone() {
        let d = tempfile::tempdir().unwrap();
        let victim = d.path().join("victim");
        std::fs::write(&victim, "keep").unwrap();
        let link = d.path().join("link");
        symlink(&victim, &link).unwrap();
        let fifo = d.path().join("fifo");
        mkfifo(&fifo);
        let dir = d.path().join("dir");
        std::fs::create_dir(&dir).unwrap();
        for (p, kind) in [
            (&link, "symbolic link"),
            (&fifo, "FIFO"),
            (&dir, "directory"),
        ] {
            let e = write_atomic(p, b"x").unwrap_err();
            assert!(e.to_string().contains(kind), "{p:?}: {e}");
            let e = open_regular(p, OpenOptions::new().read(true).write(true)).unwrap_err();
            assert!(e.to_string().contains(kind), "{p:?}: {e}");
        }
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
        assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
        // Nothing but the four names.
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 4);
    }

    #[test]
    fn a_planted_temp_name_is_skipped_not_followed() {
        let d = tempfile::tempdir().unwrap();
        let victim = d.path().join("victim");
        std::fs::write(&victim, "keep").unwrap();
        let p = d.path().join("out.csv");
        // Every name the next writes of this process could pick, as a link to the victim.
        let pid = std::process::id();
        for n in 0..TEMP_TRIES as u64 / 2 {
            let _ = symlink(&victim, d.path().join(format!(".out.csv.{pid}.{n}.tmp")));
        }
        write_atomic(&p, b"data").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "data");
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
    }

    #[test]
    fn an_uncommitted_file_is_removed_and_a_committed_one_stays_open() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("f");
        let mut a = AtomicFile::create(&p).unwrap();
        a.write_all(b"x").unwrap();
        let tmp = a.temp_path().to_path_buf();
        drop(a);
        assert!(!tmp.exists() && !p.exists());
        let mut a = AtomicFile::create(&p).unwrap();
        a.write_all(b"1").unwrap();
        let mut f = a.commit().unwrap();
        f.write_all(b"2").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "12");
    }

    #[test]
    fn a_fixed_temp_name_replaces_a_stale_file_but_not_a_link() {
        let d = tempfile::tempdir().unwrap();
        let (p, tmp) = (d.path().join("v.gif"), d.path().join("v.gif.partial"));
        std::fs::write(&tmp, "stale").unwrap();
        let mut a = AtomicFile::create_at(&p, &tmp).unwrap();
        a.write_all(b"gif").unwrap();
        a.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "gif");
        let victim = d.path().join("victim");
        std::fs::write(&victim, "keep").unwrap();
        symlink(&victim, &tmp).unwrap();
        assert!(AtomicFile::create_at(&p, &tmp).is_err());
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
    }
}
