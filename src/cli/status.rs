//! `status`: what every job of a results folder is doing, and what is left of the sweep.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct StatusArgs {
    /// Results folder (as written by `abq-bench run`).
    dir: PathBuf,
    /// Where the checkpoints are, if `run --checkpoint-dir` put them elsewhere.
    #[arg(long, value_name = "DIR")]
    checkpoint_dir: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn status(a: &StatusArgs) -> Result<ExitCode> {
    match abq_bench::run::status::status(&a.dir, a.checkpoint_dir.as_deref()) {
        Ok(r) => {
            if a.json {
                outln!("{}", serde_json::to_string_pretty(&r)?)?;
            } else {
                out!("{}", r.render())?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}
