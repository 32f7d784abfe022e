//! Writing to stdout and stderr without panicking.
//!
//! `println!` panics when stdout is closed (`abq-bench report | head -1`) or full
//! (`> /dev/full`), and `eprintln!` likewise on stderr. Here a command's own output
//! (its table, its JSON) goes through [`out!`]/[`outln!`], which return a
//! [`StdoutError`] that `main` turns into a quiet exit 0 on a broken pipe and exit 1 with
//! a message otherwise; notes, progress and the summary of a running sweep go through
//! [`say`]/[`note`], which drop what cannot be written, since a log line must never end a
//! sweep (its jobs would lose what they did since their last checkpoint).

use std::fmt;
use std::io::{self, Write};

/// Stdout could not be written (closed pipe, full disk).
#[derive(Debug)]
pub struct StdoutError(pub io::Error);

impl fmt::Display for StdoutError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "writing to standard output: {}", self.0)
    }
}

impl std::error::Error for StdoutError {}

impl StdoutError {
    /// The reader went away (`| head`): not an error of ours, nothing to say.
    pub fn is_broken_pipe(&self) -> bool {
        self.0.kind() == io::ErrorKind::BrokenPipe
    }
}

/// Writes `args` to stdout and flushes, so a full disk is seen here and not lost at exit.
pub fn write_stdout(args: fmt::Arguments<'_>) -> Result<(), StdoutError> {
    let mut out = io::stdout().lock();
    out.write_fmt(args)
        .and_then(|()| out.flush())
        .map_err(StdoutError)
}

/// A line on stdout that may be lost (a running sweep's summary): never fails.
pub fn say(args: fmt::Arguments<'_>) {
    let mut out = io::stdout().lock();
    let _ = out.write_fmt(args).and_then(|()| out.write_all(b"\n"));
    let _ = out.flush();
}

/// A line on stderr (notes, warnings, progress): never fails.
pub fn note(args: fmt::Arguments<'_>) {
    let mut err = io::stderr().lock();
    let _ = err.write_fmt(args).and_then(|()| err.write_all(b"\n"));
}

/// `print!` that returns `Err(StdoutError)` instead of panicking (use with `?`).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::output::write_stdout(format_args!($($arg)*))
    };
}

/// `println!` that returns `Err(StdoutError)` instead of panicking (use with `?`).
macro_rules! outln {
    () => {
        $crate::cli::output::write_stdout(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::output::write_stdout(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `eprintln!` that never panics.
macro_rules! errln {
    ($($arg:tt)*) => {
        $crate::cli::output::note(format_args!($($arg)*))
    };
}

/// `println!` that never panics (output that may be lost).
macro_rules! sayln {
    ($($arg:tt)*) => {
        $crate::cli::output::say(format_args!($($arg)*))
    };
}
