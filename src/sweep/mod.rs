//! Sweep files: the YAML schema, its validation and expansion into jobs with errors at
//! their key's line, the machine preflight, and the job selection every command shares.

pub mod expand;
pub mod locate;
pub mod preflight;
pub mod schema;
pub mod select;

/// The sweep's names as `run`, `bench`, `play` and the CLI import them
/// (`sweep::config::JobConfig`), the path they had before the module was split in four.
pub mod config {
    pub use super::expand::Sweep;
    pub use super::preflight::{Dims, EnvDims, MemoryError};
    pub use super::schema::*;
    pub use super::select::matches_pattern;
}

pub use expand::Sweep;
pub use schema::{parse_duration, ConfigError, JobConfig, TrainBudget};
pub use select::{matches_pattern, SelectError, Selection};
