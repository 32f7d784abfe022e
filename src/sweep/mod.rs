//! Sweep files: the YAML schema, its validation and expansion into jobs, and the job
//! selection every command shares.

pub mod config;
pub mod select;

pub use config::{matches_pattern, parse_duration, ConfigError, JobConfig, Sweep};
pub use select::{SelectError, Selection};
