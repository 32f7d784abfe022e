//! Sweep files: the YAML schema, its validation and expansion into jobs, and the job
//! selection every command shares.

pub mod config;
