//! Reading a user's input file within bounds: a regular file only, at most a stated size.
//!
//! `std::fs::read` of `/dev/zero`, a FIFO or a 50 GB file named by mistake would read
//! until memory runs out; every experiment file, baseline, normalisation file and trace
//! is a small regular file, so anything else is refused by type and size before (and
//! while) it is read, with a message that says what was found and the limit.

use std::io::Read;
use std::path::Path;

/// Limit of an experiment file (the paper's sweep is 5 kB).
pub const SWEEP_MAX_BYTES: u64 = 4 << 20;
/// Limit of a baseline or normalisation file (the paper's baseline is 5 kB).
pub const TABLE_MAX_BYTES: u64 = 16 << 20;
/// Limit of a conformance trace, on disk and once gunzipped (the largest is 2.3 MB).
pub const TRACE_MAX_BYTES: u64 = 256 << 20;

/// What a file is when it is not a regular one, for messages.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a directory"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

fn refused(message: String) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::InvalidData, message)
}

/// Checks that `meta` is a regular file of at most `max` bytes; the error says what it is.
pub fn check_regular(meta: &std::fs::Metadata, max: u64, what: &str) -> std::io::Result<()> {
    if !meta.is_file() {
        return Err(refused(format!(
            "{}, not a regular file: not {what}",
            kind_of(meta)
        )));
    }
    if meta.len() > max {
        return Err(refused(format!(
            "{} bytes, more than the {max} bytes {what} may have",
            meta.len()
        )));
    }
    Ok(())
}

/// The bytes of `path`, a regular file of at most `max` bytes (`what` names it in the
/// error: "an experiment file"). The type is checked on the opened file, and the read
/// stops past `max` (a file that grows while it is read).
pub fn read_bounded(path: &Path, max: u64, what: &str) -> std::io::Result<Vec<u8>> {
    use std::os::unix::fs::OpenOptionsExt;
    let file = std::fs::OpenOptions::new()
        .read(true)
        // A FIFO without a writer would block the open before its type can be checked;
        // O_NONBLOCK changes nothing for a regular file.
        .custom_flags(libc::O_NONBLOCK)
        .open(path)?;
    check_regular(&file.metadata()?, max, what)?;
    let mut bytes = Vec::new();
    file.take(max + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > max {
        return Err(refused(format!(
            "more than the {max} bytes {what} may have (it grew while read)"
        )));
    }
    Ok(bytes)
}

/// [`read_bounded`] as UTF-8 text.
pub fn read_text_bounded(path: &Path, max: u64, what: &str) -> std::io::Result<String> {
    String::from_utf8(read_bounded(path, max, what)?)
        .map_err(|e| refused(format!("not UTF-8 text: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_folders_and_big_files_are_refused_by_what_they_are() {
        let e = read_bounded(Path::new("/dev/zero"), 10, "a baseline").unwrap_err();
        assert!(e.to_string().contains("a character device"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let e = read_bounded(dir.path(), 10, "a baseline").unwrap_err();
        assert!(e.to_string().contains("a directory"), "{e}");
        let big = dir.path().join("big");
        std::fs::write(&big, [b'x'; 11]).unwrap();
        let e = read_bounded(&big, 10, "a baseline").unwrap_err();
        assert!(e.to_string().contains("more than the 10 bytes"), "{e}");
        assert_eq!(read_bounded(&big, 11, "a baseline").unwrap().len(), 11);
        let e = read_bounded(&dir.path().join("none"), 10, "x").unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::NotFound);
    }
}
