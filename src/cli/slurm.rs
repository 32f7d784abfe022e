//! `slurm`: write (and with --submit, submit) a Slurm job array running a sweep's jobs
//! not done yet.

use crate::exit;
use abq_bench::cluster::slurm::{self, SlurmOptions, SubmitError};
use abq_bench::sweep::config::Sweep;
use anyhow::{Context, Result};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct SlurmArgs {
    /// The experiment file.
    file: PathBuf,
    /// Results folder (default: results/<name of the sweep>); the array is written to
    /// DIR/slurm/.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Only jobs whose `env/algo/seed-k` matches (as `run --only`).
    #[arg(long, value_name = "PATTERN")]
    only: Option<String>,
    #[command(flatten)]
    resources: ResourceArgs,
    /// Submit the array with sbatch and print its job id.
    #[arg(long)]
    submit: bool,
}

/// What each task asks Slurm for (the library's [`slurm::Resources`], as options).
#[derive(Args)]
struct ResourceArgs {
    /// Slurm partition.
    #[arg(long, value_name = "P")]
    partition: Option<String>,
    /// Wall-time limit per task, HH:MM:SS or D-HH:MM:SS (default: the partition's).
    #[arg(long, value_name = "HH:MM:SS")]
    time: Option<String>,
    /// Memory per task, e.g. 4G (default: estimated from the largest job's replay buffer
    /// and networks).
    #[arg(long = "mem", value_name = "SIZE", value_parser = slurm::parse_mem)]
    mem_mib: Option<u64>,
    /// CPUs reserved per task (each job runs on one thread).
    #[arg(long, value_name = "N", default_value_t = slurm::Resources::default().cpus_per_task)]
    cpus_per_task: usize,
    /// At most N tasks at a time (`--array=...%N`).
    #[arg(long, value_name = "N")]
    max_parallel: Option<usize>,
    /// Slurm account to charge.
    #[arg(long, value_name = "A")]
    account: Option<String>,
    /// One more #SBATCH line (repeatable), e.g. --sbatch-arg=--qos=long.
    #[arg(long = "sbatch-arg", value_name = "ARG", allow_hyphen_values = true)]
    sbatch_args: Vec<String>,
    /// Seconds before the time limit at which a task gets SIGTERM to checkpoint and
    /// requeue itself.
    #[arg(long = "grace", value_name = "SECONDS", default_value_t = slurm::Resources::default().grace_seconds)]
    grace_seconds: u64,
}

impl ResourceArgs {
    /// The library's resources, as given.
    fn resources(&self) -> slurm::Resources {
        slurm::Resources {
            partition: self.partition.clone(),
            time: self.time.clone(),
            mem_mib: self.mem_mib,
            cpus_per_task: self.cpus_per_task,
            max_parallel: self.max_parallel,
            account: self.account.clone(),
            sbatch_args: self.sbatch_args.clone(),
            grace_seconds: self.grace_seconds,
        }
    }
}

/// An absolute form of `p` (made absolute against the working directory; not resolved).
fn absolute(p: &std::path::Path) -> Result<PathBuf> {
    std::path::absolute(p).with_context(|| format!("making {} absolute", p.display()))
}

pub fn slurm(cli_models: &Option<PathBuf>, a: &SlurmArgs) -> Result<ExitCode> {
    let bytes = match abq_bench::input::read_bounded(
        &a.file,
        abq_bench::input::SWEEP_MAX_BYTES,
        "an experiment file",
    ) {
        Ok(b) => b,
        Err(e) => {
            anyhow::bail!("{}: cannot read: {e}", a.file.display());
        }
    };
    // Parsed only: the memory of this machine (a login node, perhaps) does not decide
    // what the compute nodes can run; --mem sizes the tasks.
    let sweep = Sweep::load(&a.file)?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(&sweep.name));
    let opts = SlurmOptions {
        file: std::fs::canonicalize(&a.file)
            .with_context(|| format!("resolving {}", a.file.display()))?,
        out: absolute(&out)?,
        binary: std::env::current_exe().context("finding the abq-bench binary")?,
        models_dir: cli_models.as_deref().map(absolute).transpose()?,
        only: a.only.clone(),
        resources: a.resources.resources(),
    };
    let plan = slurm::plan(&sweep, &bytes, &opts)?;
    let written = slurm::write(&plan, &opts)?;
    let queued = plan.queued().count();
    let done = plan
        .rows
        .iter()
        .filter(|r| r.state == slurm::TaskState::Done)
        .count();
    outln!(
        "{}: {} jobs in the file, {done} done, {queued} to run; task index -> job in {}",
        sweep.name,
        plan.rows.len(),
        written.jobs_tsv.display()
    )?;
    let Some(script) = written.script else {
        outln!("nothing to submit: every selected job is done")?;
        return Ok(ExitCode::SUCCESS);
    };
    if let Some(big) = plan.largest() {
        let explained = if a.resources.mem_mib.is_some() {
            "as given".to_string()
        } else {
            format!(
                "the largest job, {}: {} replay buffer + {} networks + base and margin",
                big.config.key(),
                abq_bench::agent::memory::human_bytes(big.memory.buffer_bytes),
                abq_bench::agent::memory::human_bytes(big.memory.nets_bytes)
            )
        };
        outln!("memory per task: {}M ({explained})", plan.mem_mib)?;
    }
    outln!("wrote {}", script.display())?;
    if !a.submit {
        // Quoted, so that copying the line runs sbatch and nothing else.
        outln!(
            "submit with: sbatch {}",
            slurm::sh_quote(&script.display().to_string())
        )?;
        return Ok(ExitCode::SUCCESS);
    }
    match slurm::submit(&script) {
        Ok(id) => {
            outln!(
                "submitted array {id} ({queued} tasks); logs in {}",
                written.logs.display()
            )?;
            outln!(
                "watch with: squeue -j {id}   or   abq-bench status {}",
                slurm::sh_quote(&opts.out.display().to_string())
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e @ SubmitError::Missing) => Err(e.into()),
        Err(e) => {
            errln!("error: {e}");
            Ok(ExitCode::from(exit::FAILED))
        }
    }
}
