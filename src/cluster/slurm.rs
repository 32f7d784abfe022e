//! A sweep handed to Slurm as one job array (`abq-bench slurm`).
//!
//! Task `i` of the array runs job `i` of the sweep file (`Sweep::jobs` order: env, then
//! algorithm, then seed; `--only` never renumbers) with `abq-bench run FILE --out DIR
//! --job-index i`, so a task writes exactly the files a local `run` writes and `report`,
//! `check` and `status` read the folder as they would any other. The array lists only
//! the jobs not done yet, so a resubmit skips finished ones.
//!
//! Written under `DIR/slurm/`: `sweep.sbatch` (the array), `jobs.tsv` (every job of the
//! file: index, key, env, algo, seed, config hash, memory, state) and `logs/`
//! (`%A_%a.out`, appended to across requeues).
//!
//! Stopping and resuming: `--signal=B:TERM@grace` makes Slurm send SIGTERM to the batch
//! shell `grace` seconds before the time limit. bash does not pass signals on to a child
//! it waits for, so the script runs abq-bench in the background, traps TERM and forwards
//! it, waits again for the real exit code, and when abq-bench says "stopped, resumable"
//! (exit 3: checkpoint written) requeues its own task with `scontrol requeue`: Slurm
//! requeues preempted jobs (`--requeue`) but never one that reached its time limit. On
//! `scancel`, `scontrol requeue` and preemption Slurm signals every process of the job
//! itself, so the trap forwards only while the job is still RUNNING (the time-limit
//! warning), and the script requeues only then: a cancelled task stays cancelled. A task
//! whose job made no progress in [`runner::STALL_LIMIT`] allocations in a row (each one
//! too short to load its checkpoint and finish an episode) gets exit 4 from abq-bench,
//! with the job named, and is not requeued again.

use crate::agent::memory::{job_memory, MemoryEstimate};
use crate::env::{self, ModelSource};
use crate::results::{write_atomic, ResultsError};
use crate::run::runner::{self, RunError, RunOptions};
use crate::sweep::{JobConfig, SelectError, Selection, Sweep};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Seconds before the time limit at which a task is told to stop (default of `--grace`):
/// the current episode, a checkpoint of up to a few GB, and Slurm's up to 60 s early
/// signal all have to fit.
pub const DEFAULT_GRACE_SECONDS: u64 = 300;

/// How to hand a sweep to Slurm.
#[derive(Debug, Clone)]
pub struct SlurmOptions {
    /// The experiment file (absolute).
    pub file: PathBuf,
    /// Results root (absolute).
    pub out: PathBuf,
    /// The abq-bench binary every task runs (absolute).
    pub binary: PathBuf,
    /// `--models DIR` to pass on to the tasks (absolute), if any.
    pub models_dir: Option<PathBuf>,
    /// Only jobs whose key matches (as `run --only`).
    pub only: Option<String>,
    /// What each task asks Slurm for.
    pub resources: Resources,
}

/// What each task of the array asks Slurm for: the `slurm` command's options as given
/// (the CLI maps its arguments onto this), checked by [`plan`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resources {
    /// Slurm partition.
    pub partition: Option<String>,
    /// Wall-time limit per task, `HH:MM:SS` or `D-HH:MM:SS` (default: the partition's).
    pub time: Option<String>,
    /// Memory per task in MiB (default: estimated from the largest job).
    pub mem_mib: Option<u64>,
    /// CPUs reserved per task (each job runs on one thread).
    pub cpus_per_task: usize,
    /// At most this many tasks at a time (`--array=...%N`).
    pub max_parallel: Option<usize>,
    /// Slurm account to charge.
    pub account: Option<String>,
    /// Extra `#SBATCH` lines, in order.
    pub sbatch_args: Vec<String>,
    /// Seconds before the time limit at which a task gets SIGTERM.
    pub grace_seconds: u64,
}

impl Default for Resources {
    /// Nothing asked for but one CPU and the default grace: the `slurm` command's defaults.
    fn default() -> Self {
        Resources {
            partition: None,
            time: None,
            mem_mib: None,
            cpus_per_task: 1,
            max_parallel: None,
            account: None,
            sbatch_args: Vec::new(),
            grace_seconds: DEFAULT_GRACE_SECONDS,
        }
    }
}

/// Why no array can be written.
#[derive(Debug, thiserror::Error)]
pub enum SlurmError {
    /// A value of an option is not usable; the message names the option.
    #[error("{0}")]
    Option(String),
    /// `--only` selects nothing, or an empty pattern.
    #[error(transparent)]
    Select(#[from] SelectError),
    /// The results folder holds jobs of another config (as `run` refuses them).
    #[error("cannot run into {dir}:\n{source}")]
    Plan {
        /// The results root.
        dir: String,
        /// The conflicts.
        source: RunError,
    },
    /// An env of the sweep cannot be made (to size its buffer).
    #[error("{env}: {message}")]
    Env {
        /// Env id.
        env: String,
        /// What went wrong.
        message: String,
    },
    /// Writing a file under `DIR/slurm/` failed.
    #[error(transparent)]
    Write(#[from] ResultsError),
}

/// Why `sbatch` did not take the array.
#[derive(Debug, thiserror::Error)]
pub enum SubmitError {
    /// No `sbatch` on PATH.
    #[error("`sbatch` was not found on PATH; run this on a machine with Slurm's client tools (a cluster's login node; Debian: apt-get install slurm-client), or start a local one-node cluster with scripts/slurm-local.sh start")]
    Missing,
    /// sbatch could not be started.
    #[error("cannot run sbatch: {0}")]
    Spawn(std::io::Error),
    /// sbatch ran and refused.
    #[error("sbatch refused {script} (exit {code}):\n{stderr}")]
    Refused {
        /// The script submitted.
        script: String,
        /// sbatch's exit code (-1: killed by a signal).
        code: i32,
        /// What sbatch said.
        stderr: String,
    },
    /// sbatch succeeded but printed no job id.
    #[error("sbatch printed no job id (stdout {stdout:?})")]
    NoId {
        /// What it printed.
        stdout: String,
    },
}

/// Where a job of the file stands for this submission.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskState {
    /// Not done: a task of the array.
    Queued,
    /// Done already (summary.json with the same config hash): skipped.
    Done,
    /// Left out by `--only`.
    NotSelected,
}

impl TaskState {
    fn name(self) -> &'static str {
        match self {
            TaskState::Queued => "queued",
            TaskState::Done => "done",
            TaskState::NotSelected => "not-selected",
        }
    }
}

/// One job of the sweep file, as the array sees it.
#[derive(Debug, Clone)]
pub struct JobRow {
    /// Index in the file's job list: the array task id.
    pub index: usize,
    /// The job.
    pub config: JobConfig,
    /// Its memory.
    pub memory: MemoryEstimate,
    /// Queued, done or not selected.
    pub state: TaskState,
}

/// A planned array.
#[derive(Debug, Clone)]
pub struct SlurmPlan {
    /// The sweep's name.
    pub sweep_name: String,
    /// sha256 of the experiment file's bytes: a task refuses to run if the file changed
    /// (its job indices could point elsewhere).
    pub file_sha256: String,
    /// Every job of the file, in index order.
    pub rows: Vec<JobRow>,
    /// The array's `--mem` in MiB: the option if given, else the largest queued job's.
    pub mem_mib: u64,
}

impl SlurmPlan {
    /// The jobs the array runs.
    pub fn queued(&self) -> impl Iterator<Item = &JobRow> {
        self.rows.iter().filter(|r| r.state == TaskState::Queued)
    }

    /// The queued job that needs the most memory.
    pub fn largest(&self) -> Option<&JobRow> {
        // The first of equals, so the message names seed 0 rather than the last seed.
        self.queued()
            .fold(None, |best: Option<&JobRow>, r| match best {
                Some(b) if b.memory.request_mib >= r.memory.request_mib => Some(b),
                _ => Some(r),
            })
    }
}

/// Files written for a plan.
#[derive(Debug, Clone)]
pub struct Written {
    /// `DIR/slurm/sweep.sbatch`, or None when nothing is left to run.
    pub script: Option<PathBuf>,
    /// `DIR/slurm/jobs.tsv`.
    pub jobs_tsv: PathBuf,
    /// `DIR/slurm/logs/`.
    pub logs: PathBuf,
}

/// `DIR/slurm`.
pub fn slurm_dir(out: &Path) -> PathBuf {
    out.join("slurm")
}

/// The smallest `--mem`: abq-bench with MuJoCo and OpenBLAS loaded needs more than this
/// before any job allocates its buffer, so a smaller request is a typo (`1K` for `1G`).
pub const MIN_MEM_MIB: u64 = 64;
/// The largest `--mem` (64 TiB): past any node's memory, so a larger request is a typo.
pub const MAX_MEM_MIB: u64 = 64 << 20;
/// The largest `--time` (365 days): beyond it a typo, not a limit.
pub const MAX_TIME_SECONDS: u64 = 365 * 86_400;
/// The largest `--grace`: Slurm's `--signal=...@sig_time` takes at most 65535 seconds.
pub const MAX_GRACE_SECONDS: u64 = 65_535;

/// `--mem SIZE` in MiB: a number with an optional unit K, M, G or T (Slurm's: powers of
/// 1024; no unit is M), from [`MIN_MEM_MIB`] to [`MAX_MEM_MIB`].
pub fn parse_mem(s: &str) -> Result<u64, SlurmError> {
    let bad = || {
        SlurmError::Option(format!(
            "--mem {s:?}: expected a size such as 4G, 3500M or 3500 (MiB), from {MIN_MEM_MIB}M to {}T",
            MAX_MEM_MIB >> 20
        ))
    };
    let t = s.trim();
    let (num, unit) = match t.char_indices().find(|(_, c)| !c.is_ascii_digit()) {
        Some((i, _)) => (&t[..i], t[i..].to_ascii_uppercase()),
        None => (t, String::new()),
    };
    let n: u64 = num.parse().map_err(|_| bad())?;
    let mib = match unit.trim_end_matches('B') {
        "K" => n.div_ceil(1024),
        "" | "M" => n,
        "G" => n.checked_mul(1024).ok_or_else(bad)?,
        "T" => n.checked_mul(1 << 20).ok_or_else(bad)?,
        _ => return Err(bad()),
    };
    if !(MIN_MEM_MIB..=MAX_MEM_MIB).contains(&mib) {
        return Err(bad());
    }
    Ok(mib)
}

/// `--time [D-]HH:MM:SS` in seconds, at most [`MAX_TIME_SECONDS`].
pub fn parse_time(s: &str) -> Result<u64, SlurmError> {
    let bad = || {
        SlurmError::Option(format!(
            "--time {s:?}: expected HH:MM:SS or D-HH:MM:SS (e.g. 12:00:00 or 1-00:00:00), at most 365-00:00:00"
        ))
    };
    let (days, hms) = match s.split_once('-') {
        Some((d, rest)) if !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()) => {
            (d.parse::<u64>().map_err(|_| bad())?, rest)
        }
        Some(_) => return Err(bad()),
        None => (0, s),
    };
    let parts: Vec<&str> = hms.split(':').collect();
    if parts.len() != 3
        || parts
            .iter()
            .any(|p| p.is_empty() || !p.bytes().all(|b| b.is_ascii_digit()))
    {
        return Err(bad());
    }
    let v: Vec<u64> = parts
        .iter()
        .map(|p| p.parse::<u64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    if v[1] >= 60 || v[2] >= 60 || (days > 0 && v[0] >= 24) {
        return Err(bad());
    }
    // Checked: `213503982334602-00:00:00` must not wrap around to a few hours.
    let secs = days
        .checked_mul(86_400)
        .and_then(|d| v[0].checked_mul(3600).and_then(|h| d.checked_add(h)))
        .and_then(|t| t.checked_add(v[1] * 60 + v[2]))
        .ok_or_else(bad)?;
    if secs > MAX_TIME_SECONDS {
        return Err(bad());
    }
    Ok(secs)
}

/// Slurm's `--array` list for sorted task ids: runs of consecutive ids as ranges
/// (`0-3,7,9-11`), then `%N` for at most N at a time.
pub fn array_spec(indices: &[usize], max_parallel: Option<usize>) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            indices[i].to_string()
        } else {
            format!("{}-{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    let mut s = parts.join(",");
    if let Some(n) = max_parallel {
        s.push_str(&format!("%{n}"));
    }
    s
}

/// `s` as one word of a POSIX shell (quoted by `shlex` when it needs quoting). Every
/// value pasted into shell code goes through this; values that hold a control character
/// were refused before (see [`check_text`]), so a quoted word is also one line.
pub fn sh_quote(s: &str) -> String {
    // try_quote fails only on a NUL byte, which no path or option can hold.
    match shlex::try_quote(s) {
        Ok(q) => q.into_owned(),
        Err(_) => sh_quote(&s.replace('\0', "")),
    }
}

/// Refuses a value that cannot be written into the script or jobs.tsv as it is: not
/// UTF-8 (the script would name another path), or holding a control character (a
/// newline ends a comment or an `#SBATCH` line and starts a shell line; a tab splits a
/// TSV row). Quoting cannot repair either.
fn check_text<'a>(what: &str, v: &'a std::ffi::OsStr) -> Result<&'a str, SlurmError> {
    let s = v.to_str().ok_or_else(|| {
        SlurmError::Option(format!(
            "{what} {v:?}: not UTF-8; the Slurm script could not name it faithfully"
        ))
    })?;
    if let Some(c) = s.chars().find(|c| c.is_control()) {
        return Err(SlurmError::Option(format!(
            "{what} {s:?}: holds the control character {c:?}; a generated script cannot hold it safely (a newline would start a shell line), so rename it"
        )));
    }
    Ok(s)
}

/// A value of an `#SBATCH` line (partition, account): sbatch splits its lines on
/// whitespace and reads quotes and `#` itself, so only a plain set of characters passes.
fn check_sbatch_word(what: &str, v: &str) -> Result<(), SlurmError> {
    let ok = !v.is_empty()
        && v.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_.,:+@=/".contains(&b));
    if !ok {
        return Err(SlurmError::Option(format!(
            "{what} {v:?}: expected letters, digits and '-_.,:+@=/' only (it is written into an #SBATCH line)"
        )));
    }
    Ok(())
}

/// The results folder is named in `#SBATCH --output=`, where sbatch splits on
/// whitespace, reads quotes, and turns off every `%` pattern when the path holds a
/// backslash; `%` itself is escaped (`%%`, see [`sbatch_path`]).
fn check_out(out: &Path) -> Result<(), SlurmError> {
    let s = check_text("--out", out.as_os_str())?;
    if let Some(c) = s
        .chars()
        .find(|c| c.is_whitespace() || matches!(c, '\'' | '"' | '\\'))
    {
        return Err(SlurmError::Option(format!(
            "--out {s:?}: holds {c:?}, which an #SBATCH --output line cannot hold (sbatch splits on whitespace and reads quotes and backslashes); choose a folder without it"
        )));
    }
    Ok(())
}

/// `path` for an `#SBATCH` filename: Slurm expands `%A`, `%a`, `%j`, ... there, so a
/// literal `%` is written `%%`.
fn sbatch_path(path: &Path) -> String {
    path.display().to_string().replace('%', "%%")
}

fn check_options(opts: &SlurmOptions) -> Result<(), SlurmError> {
    if let Some(p) = &opts.resources.partition {
        check_sbatch_word("--partition", p)?;
    }
    if let Some(a) = &opts.resources.account {
        check_sbatch_word("--account", a)?;
    }
    check_out(&opts.out)?;
    check_text("the experiment file", opts.file.as_os_str())?;
    check_text("the abq-bench binary", opts.binary.as_os_str())?;
    if let Some(m) = &opts.models_dir {
        check_text("--models", m.as_os_str())?;
    }
    if opts.resources.cpus_per_task == 0 {
        return Err(SlurmError::Option(
            "--cpus-per-task must be at least 1".into(),
        ));
    }
    if opts.resources.max_parallel == Some(0) {
        return Err(SlurmError::Option(
            "--max-parallel must be at least 1".into(),
        ));
    }
    if !(1..=MAX_GRACE_SECONDS).contains(&opts.resources.grace_seconds) {
        return Err(SlurmError::Option(format!(
            "--grace {}: expected 1 to {MAX_GRACE_SECONDS} seconds (time to write a checkpoint; Slurm's --signal takes at most {MAX_GRACE_SECONDS})",
            opts.resources.grace_seconds
        )));
    }
    if let Some(t) = &opts.resources.time {
        let secs = parse_time(t)?;
        if secs <= opts.resources.grace_seconds {
            return Err(SlurmError::Option(format!(
                "--time {t} is not longer than --grace {}s: every task would be told to stop as it starts",
                opts.resources.grace_seconds
            )));
        }
    }
    // Each becomes one `#SBATCH` line: one option, so no whitespace (sbatch would split
    // it) and no control character (a newline would start a shell line).
    for a in &opts.resources.sbatch_args {
        if a.chars().any(|c| c.is_whitespace() || c.is_control()) || !a.starts_with('-') {
            return Err(SlurmError::Option(format!(
                "--sbatch-arg {a:?}: expected one sbatch option on one line, without spaces, e.g. --sbatch-arg=--qos=long"
            )));
        }
    }
    Ok(())
}

/// Which jobs of the file `--only` selects (all without it); none is an error.
fn select(sweep: &Sweep, opts: &SlurmOptions) -> Result<Vec<bool>, SlurmError> {
    Ok(Selection::only(opts.only.as_deref()).mask(sweep, &opts.file)?)
}

/// Observation and action sizes per (env, kwargs), each env made once.
#[derive(Default)]
struct EnvDims(BTreeMap<(String, String), (usize, usize)>);

impl EnvDims {
    fn of(&mut self, job: &JobConfig, models: &ModelSource) -> Result<(usize, usize), SlurmError> {
        let key = (job.env.clone(), job.env_kwargs.to_string());
        if let Some(&d) = self.0.get(&key) {
            return Ok(d);
        }
        let e = env::make(&job.env, &job.env_kwargs, models).map_err(|e| SlurmError::Env {
            env: job.env.clone(),
            message: e.to_string(),
        })?;
        let d = (e.spec().obs_dim, e.spec().action_dim());
        self.0.insert(key, d);
        Ok(d)
    }
}

/// Decides which jobs of `sweep` the array runs: those selected by `--only` and not done
/// in `opts.out` (a folder made by another config is refused, as `run` refuses it).
pub fn plan(
    sweep: &Sweep,
    file_bytes: &[u8],
    opts: &SlurmOptions,
) -> Result<SlurmPlan, SlurmError> {
    check_options(opts)?;
    let selected = select(sweep, opts)?;
    let models = opts
        .models_dir
        .clone()
        .map(ModelSource::Dir)
        .unwrap_or_default();
    let run_opts = RunOptions::new(opts.out.clone(), models.clone());
    let chosen: Vec<JobConfig> = sweep
        .jobs
        .iter()
        .zip(&selected)
        .filter(|(_, &s)| s)
        .map(|(j, _)| j.clone())
        .collect();
    let planned = runner::plan(&chosen, &run_opts).map_err(|source| SlurmError::Plan {
        dir: opts.out.display().to_string(),
        source,
    })?;
    let mut done = planned.iter().map(|p| p.done.is_some());
    let mut dims = EnvDims::default();
    let mut rows = Vec::with_capacity(sweep.jobs.len());
    for (index, (job, &sel)) in sweep.jobs.iter().zip(&selected).enumerate() {
        let (obs_dim, action_dim) = dims.of(job, &models)?;
        // `planned` holds the selected jobs only, in the same order.
        let state = if !sel {
            TaskState::NotSelected
        } else if done.next().unwrap_or(false) {
            TaskState::Done
        } else {
            TaskState::Queued
        };
        rows.push(JobRow {
            index,
            config: job.clone(),
            memory: job_memory(&job.agent, obs_dim, action_dim),
            state,
        });
    }
    let largest = rows
        .iter()
        .filter(|r| r.state == TaskState::Queued)
        .map(|r| r.memory.request_mib)
        .max()
        .unwrap_or(0);
    Ok(SlurmPlan {
        sweep_name: sweep.name.clone(),
        file_sha256: Sha256::digest(file_bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect(),
        rows,
        mem_mib: opts.resources.mem_mib.unwrap_or(largest),
    })
}

/// `jobs.tsv`: every job of the file with its array index.
pub fn render_jobs_tsv(plan: &SlurmPlan) -> String {
    let mut s = String::from("index\tkey\tenv\talgo\tseed\tconfig_hash\tmem_mib\tstate\n");
    for r in &plan.rows {
        let c = &r.config;
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n",
            r.index,
            c.key(),
            c.env,
            c.algo,
            c.seed,
            c.hash(),
            r.memory.request_mib,
            r.state.name()
        ));
    }
    s
}

/// The array script (`sweep.sbatch`); None when no job is left to run.
pub fn render_script(plan: &SlurmPlan, opts: &SlurmOptions) -> Option<String> {
    let ids: Vec<usize> = plan.queued().map(|r| r.index).collect();
    if ids.is_empty() {
        return None;
    }
    let mut s = script_header(plan, opts, &ids);
    s.push_str(&script_body(plan, opts));
    Some(s)
}

/// The script's comment lines and `#SBATCH` directives for the array of `ids`.
fn script_header(plan: &SlurmPlan, opts: &SlurmOptions, ids: &[usize]) -> String {
    let logs = slurm_dir(&opts.out).join("logs");
    let mut s = String::new();
    let mut line = |l: &str| {
        s.push_str(l);
        s.push('\n');
    };
    line("#!/bin/bash");
    // The file's path is quoted here too: a comment ends at a newline, which
    // check_options refused, and a quoted path reads the same when copied.
    line(&format!(
        "# abq-bench sweep '{}' ({}) as a Slurm job array, written by `abq-bench slurm` {}.",
        plan.sweep_name,
        sh_quote(&opts.file.display().to_string()),
        env!("CARGO_PKG_VERSION")
    ));
    line("# Task i runs job i of the sweep file (jobs.tsv beside this script lists them);");
    line(&format!(
        "# {} of its {} jobs are left to run. Submit: sbatch {}",
        ids.len(),
        plan.rows.len(),
        sh_quote(
            &slurm_dir(&opts.out)
                .join("sweep.sbatch")
                .display()
                .to_string()
        )
    ));
    line(&format!("#SBATCH --job-name=abq-{}", plan.sweep_name));
    line(&format!(
        "#SBATCH --array={}",
        array_spec(ids, opts.resources.max_parallel)
    ));
    line("#SBATCH --ntasks=1");
    line(&format!(
        "#SBATCH --cpus-per-task={}",
        opts.resources.cpus_per_task
    ));
    line(&format!("#SBATCH --mem={}M", plan.mem_mib));
    if let Some(t) = &opts.resources.time {
        line(&format!("#SBATCH --time={t}"));
    }
    if let Some(p) = &opts.resources.partition {
        line(&format!("#SBATCH --partition={p}"));
    }
    if let Some(a) = &opts.resources.account {
        line(&format!("#SBATCH --account={a}"));
    }
    line(&format!(
        "#SBATCH --output={}/%A_%a.out",
        sbatch_path(&logs)
    ));
    line("#SBATCH --open-mode=append");
    line("#SBATCH --requeue");
    line(&format!(
        "#SBATCH --signal=B:TERM@{}",
        opts.resources.grace_seconds
    ));
    for a in &opts.resources.sbatch_args {
        line(&format!("#SBATCH {a}"));
    }
    s
}

/// The script's shell part: checks, one thread, the run of task `$SLURM_ARRAY_TASK_ID`'s
/// job with SIGTERM forwarded, and the requeue of a task stopped with a checkpoint.
fn script_body(plan: &SlurmPlan, opts: &SlurmOptions) -> String {
    let mut cmd = vec![
        "\"$BIN\"".to_string(),
        "run".into(),
        "\"$FILE\"".into(),
        "--out".into(),
        "\"$OUT\"".into(),
        "--job-index".into(),
        "\"$task\"".into(),
    ];
    if let Some(m) = &opts.models_dir {
        cmd.insert(1, sh_quote(&m.display().to_string()));
        cmd.insert(1, "--models".into());
    }
    format!(
        r#"
set -u
BIN={bin}
FILE={file}
OUT={out}
FILE_SHA256={sha}
# One thread per job: results are reproducible from the seed, parallelism is across tasks.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1

task=${{SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is a job array}}
echo "abq-bench slurm: task $task, job ${{SLURM_JOB_ID:-?}}, restart ${{SLURM_RESTART_COUNT:-0}}, on $(hostname) at $(date '+%F %T')"
[ -x "$BIN" ] || {{ echo "abq-bench slurm: $BIN is missing or not executable" >&2; exit 2; }}
# Task ids are indices into FILE's job list: an edited file could map them elsewhere.
if [ "$(sha256sum < "$FILE" | cut -d' ' -f1)" != "$FILE_SHA256" ]; then
  echo "abq-bench slurm: $FILE changed since this script was written; run abq-bench slurm again" >&2
  exit 2
fi

job_running() {{ scontrol show job "$SLURM_JOB_ID" 2>/dev/null | grep -q 'JobState=RUNNING'; }}
# --signal=B:TERM reaches this shell only, near the time limit; bash does not pass it on
# to the child it waits for, so forward it. scancel, requeue and preemption signal every
# process of the job already (and the job is no longer RUNNING then).
forward_term() {{ job_running && kill -TERM "$child" 2>/dev/null; }}

{cmd} &
child=$!
trap forward_term TERM
# A trapped TERM ends `wait` early while the child still runs (writing its checkpoint):
# wait until it is gone; then `wait` gives its exit code (bash keeps it for the pid).
wait "$child"
while kill -0 "$child" 2>/dev/null; do
  wait "$child"
done
wait "$child"
rc=$?
echo "abq-bench slurm: task $task: abq-bench exited $rc at $(date '+%F %T')"
if [ "$rc" -eq 3 ] && job_running; then
  # Stopped on purpose with a checkpoint (time limit near): resume in a new allocation.
  # Slurm requeues preempted jobs itself, but never one that ran out of time.
  echo "abq-bench slurm: task $task: requeueing to resume from the checkpoint"
  scontrol requeue "$SLURM_JOB_ID" && exit 0
fi
if [ "$rc" -eq 4 ]; then
  echo "abq-bench slurm: task $task: not requeued: its job cannot progress as it is (see above; raise --time)" >&2
fi
exit "$rc"
"#,
        bin = sh_quote(&opts.binary.display().to_string()),
        file = sh_quote(&opts.file.display().to_string()),
        out = sh_quote(&opts.out.display().to_string()),
        sha = plan.file_sha256,
        cmd = cmd.join(" "),
    )
}

/// Writes `DIR/slurm/jobs.tsv`, `DIR/slurm/logs/` and `DIR/slurm/sweep.sbatch` (removed
/// when nothing is left to run, so that a stale array is not submitted by mistake).
pub fn write(plan: &SlurmPlan, opts: &SlurmOptions) -> Result<Written, SlurmError> {
    let dir = slurm_dir(&opts.out);
    let logs = dir.join("logs");
    std::fs::create_dir_all(&logs).map_err(|source| ResultsError::Io {
        path: logs.display().to_string(),
        source,
    })?;
    let jobs_tsv = dir.join("jobs.tsv");
    write_atomic(&jobs_tsv, render_jobs_tsv(plan).as_bytes())?;
    let path = dir.join("sweep.sbatch");
    let script = match render_script(plan, opts) {
        Some(text) => {
            write_atomic(&path, text.as_bytes())?;
            Some(path)
        }
        None => {
            let _ = std::fs::remove_file(&path);
            None
        }
    };
    Ok(Written {
        script,
        jobs_tsv,
        logs,
    })
}

/// Submits `script` with `sbatch --parsable`; returns the array's job id.
pub fn submit(script: &Path) -> Result<String, SubmitError> {
    let out = std::process::Command::new("sbatch")
        .arg("--parsable")
        .arg(script)
        .stdin(std::process::Stdio::null())
        .output()
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => SubmitError::Missing,
            _ => SubmitError::Spawn(e),
        })?;
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    if !out.status.success() {
        return Err(SubmitError::Refused {
            script: script.display().to_string(),
            code: out.status.code().unwrap_or(-1),
            stderr: String::from_utf8_lossy(&out.stderr).trim_end().to_string(),
        });
    }
    // --parsable prints `jobid` or `jobid;cluster`.
    let id = stdout
        .lines()
        .last()
        .unwrap_or("")
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_string();
    if id.is_empty() || !id.bytes().all(|b| b.is_ascii_digit()) {
        return Err(SubmitError::NoId { stdout });
    }
    Ok(id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_specs_compress_runs() {
        assert_eq!(array_spec(&[0, 1, 2, 3], None), "0-3");
        assert_eq!(
            array_spec(&[0, 1, 2, 3, 7, 9, 10, 11], Some(4)),
            "0-3,7,9-11%4"
        );
        assert_eq!(array_spec(&[5], None), "5");
    }

    #[test]
    fn sizes_and_times() {
        assert_eq!(parse_mem("4G").unwrap(), 4096);
        assert_eq!(parse_mem("3500").unwrap(), 3500);
        assert_eq!(parse_mem("3500M").unwrap(), 3500);
        assert_eq!(parse_mem("65536k").unwrap(), 64);
        assert_eq!(parse_mem("1T").unwrap(), 1 << 20);
        assert_eq!(parse_mem("64T").unwrap(), MAX_MEM_MIB);
        for bad in [
            "", "G", "4X", "-1G", "0", "1.5G", "1K", "2048k", "63M", "65T",
        ] {
            assert!(parse_mem(bad).is_err(), "{bad}");
        }
        assert!(parse_mem("99999999999T").is_err());
        assert_eq!(parse_time("12:00:00").unwrap(), 43_200);
        assert_eq!(parse_time("1-02:03:04").unwrap(), 93_784);
        assert_eq!(parse_time("100:00:00").unwrap(), 360_000);
        assert_eq!(parse_time("365-00:00:00").unwrap(), MAX_TIME_SECONDS);
        for bad in [
            "12:00",
            "60",
            "1:60:00",
            "1-24:00:00",
            "a:b:c",
            "1::00",
            "-1:00:00",
        ] {
            assert!(parse_time(bad).is_err(), "{bad}");
        }
        // Past the bound, and past u64 (it wrapped around to 61184 s before).
        for bad in [
            "366-00:00:00",
            "213503982334602-00:00:00",
            "99999999999999999999-00:00:00",
        ] {
            assert!(parse_time(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn quoting() {
        assert_eq!(sh_quote("/a/b-c_d.yaml"), "/a/b-c_d.yaml");
        // Each is one word again when a shell splits it, whatever it holds.
        for s in [
            "/a b/it's",
            "$(touch x)",
            "`id`",
            "a\"b\\c",
            "%a;rm",
            "",
            "-x",
        ] {
            assert_eq!(shlex::split(&sh_quote(s)), Some(vec![s.to_string()]), "{s}");
        }
    }

    #[test]
    fn values_a_script_cannot_hold_are_refused() {
        use std::ffi::OsStr;
        assert!(check_text("--out", OsStr::new("/a/b\nc")).is_err());
        assert!(check_text("--out", OsStr::new("/a/b\rc")).is_err());
        assert!(check_text("--out", OsStr::new("/a/b$(x)c")).is_ok());
        assert!(check_out(Path::new("/a/b c")).is_err());
        assert!(check_out(Path::new("/a/b'c")).is_err());
        assert!(check_out(Path::new("/a/b\\c")).is_err());
        assert_eq!(sbatch_path(Path::new("/r/%a")), "/r/%%a");
        assert!(check_sbatch_word("--partition", "gpu,long").is_ok());
        assert!(check_sbatch_word("--partition", "$(id)").is_err());
    }
}
