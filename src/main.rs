//! The abq-bench command line: parses arguments and hands each command to its module
//! under `cli/`, which calls the library and maps outcomes to the exit codes of [`exit`];
//! every unusable input becomes exit 2 once, in `main`.

#![deny(unsafe_code)]

#[macro_use]
mod cli;

use anyhow::Result;
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// The exit codes of every command, in one place.
mod exit {
    /// Something ran and failed: a job, a regression check, a trace that does not conform.
    pub const FAILED: u8 = 1;
    /// Unusable input (file, option, folder): nothing ran.
    pub const UNUSABLE: u8 = 2;
    /// Stopped on purpose with work left, resumable (time budget, SIGTERM, --max-episodes).
    pub const STOPPED: u8 = 3;
    /// Stopped with work left that re-running as is will not resume: a checkpoint could
    /// not be written, or a job made no progress in several runs in a row.
    pub const STUCK: u8 = 4;
    /// Interrupted by Ctrl-C (128 + SIGINT, the shell's convention).
    pub const INTERRUPTED: u8 = 130;
}

#[derive(Parser)]
#[command(
    name = "abq-bench",
    version,
    about = "Benchmark harness for RL in large action spaces (ABQ, BDQ, DDPG, TD3 on Gymnasium v4)"
)]
struct Cli {
    /// Load the MuJoCo XML models from DIR instead of the copies embedded in the binary.
    #[arg(long, global = true, value_name = "DIR")]
    models: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Environments: list them, replay Gymnasium traces, score the random policy.
    #[command(subcommand)]
    Env(cli::env::EnvCommand),
    /// Throughput benchmarks.
    #[command(subcommand)]
    Bench(cli::bench::BenchCommand),
    /// Run a YAML sweep: train and test every (env, algorithm, seed) job.
    Run(cli::run::RunArgs),
    /// Check an experiment file without running it.
    Validate(cli::run::ValidateArgs),
    /// The paper's Table 2 from a results folder, and its learning-curve plots.
    Report(cli::report::ReportArgs),
    /// Seeds a side a comparison needs, per env, to decide the paper's gap and a stated
    /// one; --write writes the extra seeds as a sweep.
    Plan(cli::report::PlanArgs),
    /// Regression gate: compare final test returns with a stored baseline.
    Check(cli::report::CheckArgs),
    /// What every job of a results folder is doing, and what is left of the sweep.
    Status(cli::status::StatusArgs),
    /// Load a finished job's agent and run greedy episodes (by default its own test
    /// episodes, which reproduce test.csv); optionally record a video.
    Play(cli::play::PlayArgs),
    /// Write TensorBoard event files (`<job>/tb/`) for the finished jobs of a results
    /// folder from their train.csv and test.csv (e.g. the committed results/paper).
    Tensorboard(cli::report::TensorboardArgs),
    /// Write (and with --submit, submit) a Slurm job array running the sweep's jobs not
    /// done yet, one job per task, into the same results folder as `run`.
    Slurm(cli::slurm::SlurmArgs),
}

/// Hands the command to its module under `cli/`.
fn run(cli: Cli) -> Result<ExitCode> {
    let models = cli::models(&cli.models);
    match cli.command {
        Command::Env(c) => cli::env::run(&models, c),
        Command::Bench(c) => cli::bench::run(&models, c),
        Command::Run(a) => cli::run::run_sweep(models, &a),
        Command::Validate(a) => cli::run::validate(&models, &a),
        Command::Report(a) => cli::report::report(&a),
        Command::Plan(a) => cli::report::plan(&a),
        Command::Check(a) => cli::report::check(&a),
        Command::Status(a) => cli::status::status(&a),
        Command::Slurm(a) => cli::slurm::slurm(&cli.models, &a),
        Command::Play(a) => cli::play::play(&models, &a),
        Command::Tensorboard(a) => cli::report::tensorboard(&a),
    }
}

/// The error and the causes its message does not already contain (library errors print
/// their source themselves; anyhow contexts do not).
fn describe(e: &anyhow::Error) -> String {
    let mut out = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !out.contains(&c) {
            out.push_str(": ");
            out.push_str(&c);
        }
    }
    out
}

/// Every unusable input comes back here as an error: exit 2, said once. Outcomes (a
/// failed check 1, stopped 3, interrupted 130) are exit codes the commands return.
/// Output errors are the exception: a closed stdout (`| head`) ends the command quietly
/// with 0, a full one with 1.
fn main() -> ExitCode {
    let cli = Cli::parse();
    // A sweep's own lines may be lost (its exit code says how it went); any other
    // command's output is what it is for.
    let lossy = matches!(cli.command, Command::Run(_));
    let result = run(cli);
    // Whatever is still buffered is written now, where a full disk can be reported; a
    // command that already chose its exit code keeps it.
    let flushed = match std::io::Write::flush(&mut std::io::stdout()) {
        Err(_) if lossy => Ok(()),
        f => f,
    };
    match result {
        Ok(code) => match flushed {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe && code == ExitCode::SUCCESS => {
                errln!("error: {}", cli::output::StdoutError(e));
                ExitCode::from(exit::FAILED)
            }
            _ => code,
        },
        Err(e) => match e.downcast_ref::<cli::output::StdoutError>() {
            Some(out) if out.is_broken_pipe() => ExitCode::SUCCESS,
            Some(out) => {
                errln!("error: {out}");
                ExitCode::from(exit::FAILED)
            }
            None => {
                errln!("error: {}", describe(&e));
                ExitCode::from(exit::UNUSABLE)
            }
        },
    }
}
