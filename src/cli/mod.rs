//! The command line's own helpers (the binary's, not the library's).

#[macro_use]
pub mod output;
