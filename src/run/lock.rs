//! One writer per job: an advisory lock (`flock`) on `<job>/.lock`, held while a run
//! trains the job. The kernel drops it when the process ends, however it ends, so a
//! lock is never left behind; the file's content (pid, host, start time) says who holds
//! it, and content left by a process that died names the run whose lock is taken over.
//! The file is never deleted: deleting a lock file races with a second opener. It is
//! opened without following a symlink and without waiting on a FIFO, and anything but a
//! regular file at its name is refused ([`LockError::NotAFile`]): a lock that is a link
//! to a victim file would be truncated, one to /dev/zero read for ever.

use serde::{Deserialize, Serialize};
use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// File name of a job's lock.
pub const LOCK_FILE: &str = ".lock";

/// Who holds (or held) a lock.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Holder {
    /// Process id.
    pub pid: u32,
    /// Host name.
    pub host: String,
    /// When the lock was taken (seconds since the Unix epoch).
    pub since_unix: u64,
}

impl std::fmt::Display for Holder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "pid {} on {}, since {}",
            self.pid,
            self.host,
            crate::run::status::ago(self.since_unix)
        )
    }
}

/// This machine's host name.
pub fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|s| s.trim().to_string())
        .ok()
        .filter(|s| !s.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown-host".into())
}

fn now_unix() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0)
}

/// Why a lock was not taken.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another live process holds it.
    #[error("busy: being run by {}", .0.as_ref().map_or("another process".to_string(), |h| h.to_string()))]
    Busy(Option<Holder>),
    /// Something other than a regular file is at the lock's name (a symlink, a FIFO, a
    /// folder): unusable input, left as it is.
    #[error("{path}: {source}")]
    NotAFile {
        /// The lock file.
        path: String,
        /// What is there.
        source: std::io::Error,
    },
    /// The lock file could not be opened or written.
    #[error("{path}: {source}")]
    Io {
        /// The lock file.
        path: String,
        /// The OS error.
        source: std::io::Error,
    },
}

/// A held job lock; released on drop.
#[derive(Debug)]
pub struct JobLock {
    file: File,
    path: PathBuf,
    /// The previous holder, when it died holding the job (its lock is taken over).
    pub stale: Option<Holder>,
}

fn read_holder(file: &mut File) -> Option<Holder> {
    let mut text = String::new();
    file.seek(SeekFrom::Start(0)).ok()?;
    file.read_to_string(&mut text).ok()?;
    serde_json::from_str(&text).ok()
}

impl JobLock {
    /// Takes the lock of the job folder `dir` (created if missing).
    pub fn acquire(dir: &Path) -> Result<JobLock, LockError> {
        let path = dir.join(LOCK_FILE);
        let io = |source| LockError::Io {
            path: path.display().to_string(),
            source,
        };
        std::fs::create_dir_all(dir).map_err(io)?;
        let opened = crate::fsafe::open_regular(
            &path,
            OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false),
        );
        let mut file = match opened {
            Ok(f) => f,
            Err(source) if crate::fsafe::is_refusal(&source) => {
                return Err(LockError::NotAFile {
                    path: path.display().to_string(),
                    source,
                })
            }
            Err(e) => return Err(io(e)),
        };
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => return Err(LockError::Busy(read_holder(&mut file))),
            Err(TryLockError::Error(e)) => return Err(io(e)),
        }
        let stale = read_holder(&mut file);
        let me = Holder {
            pid: std::process::id(),
            host: host_name(),
            since_unix: now_unix(),
        };
        let json = serde_json::to_vec(&me).unwrap_or_default();
        file.set_len(0).map_err(io)?;
        file.seek(SeekFrom::Start(0)).map_err(io)?;
        file.write_all(&json).map_err(io)?;
        file.sync_data().map_err(io)?;
        Ok(JobLock { file, path, stale })
    }

    /// Whether someone holds the lock of `dir` now, and who: `Some` while held.
    pub fn holder(dir: &Path) -> Option<Option<Holder>> {
        let mut file =
            crate::fsafe::open_regular(&dir.join(LOCK_FILE), File::options().read(true)).ok()?;
        match file.try_lock_shared() {
            Ok(()) => {
                let _ = file.unlock();
                None
            }
            Err(_) => Some(read_holder(&mut file)),
        }
    }
}

impl Drop for JobLock {
    fn drop(&mut self) {
        // Empty content: released cleanly (no stale holder to report next time).
        let _ = self.file.set_len(0);
        let _ = self.file.unlock();
        let _ = &self.path;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_taker_is_told_who_holds_the_job() {
        let dir = tempfile::tempdir().unwrap();
        let a = JobLock::acquire(dir.path()).unwrap();
        assert!(a.stale.is_none());
        match JobLock::acquire(dir.path()) {
            Err(LockError::Busy(Some(h))) => assert_eq!(h.pid, std::process::id()),
            other => panic!("expected busy, got {other:?}"),
        }
        assert!(JobLock::holder(dir.path()).is_some());
        drop(a);
        assert!(JobLock::holder(dir.path()).is_none());
        let b = JobLock::acquire(dir.path()).unwrap();
        assert!(b.stale.is_none(), "a clean release leaves no stale holder");
    }

    #[test]
    fn the_lock_of_a_dead_process_is_taken_over_with_its_holder() {
        let dir = tempfile::tempdir().unwrap();
        let dead = Holder {
            pid: 999_999,
            host: "elsewhere".into(),
            since_unix: 1,
        };
        std::fs::write(
            dir.path().join(LOCK_FILE),
            serde_json::to_vec(&dead).unwrap(),
        )
        .unwrap();
        let l = JobLock::acquire(dir.path()).unwrap();
        assert_eq!(l.stale, Some(dead));
    }

    #[test]
    fn a_lock_that_is_not_a_regular_file_is_refused_and_left_alone() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim.txt");
        std::fs::write(&victim, "precious").unwrap();
        let lock = dir.path().join(LOCK_FILE);
        for target in [victim.as_path(), Path::new("/dev/zero")] {
            let _ = std::fs::remove_file(&lock);
            std::os::unix::fs::symlink(target, &lock).unwrap();
            match JobLock::acquire(dir.path()) {
                Err(e @ LockError::NotAFile { .. }) => {
                    assert!(e.to_string().contains("symbolic link"), "{e}")
                }
                other => panic!("expected a refusal, got {other:?}"),
            }
            assert!(JobLock::holder(dir.path()).is_none());
        }
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    }
}
