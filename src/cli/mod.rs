//! The command line's own modules (the binary's, not the library's): one per command
//! group, each with its clap arguments and its handlers, and the output macros.

#[macro_use]
pub mod output;

pub mod bench;
pub mod env;
pub mod play;
pub mod report;
pub mod run;
pub mod slurm;
pub mod status;

use abq_bench::env::ModelSource;
use std::path::PathBuf;

/// Where the MuJoCo XML models come from: the global `--models DIR`, else the copies
/// embedded in the binary.
pub fn models(cli_models: &Option<PathBuf>) -> ModelSource {
    cli_models.clone().map(ModelSource::Dir).unwrap_or_default()
}
