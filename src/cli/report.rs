//! `report`, `check` and `tensorboard`: what a results folder's finished jobs say, as
//! Table 2 and plots, as a regression verdict against a baseline, as TensorBoard files.

use crate::exit;
use abq_bench::report::{self, CheckOptions, Format, IntervalMethod, Normalization, ReportOptions};
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

/// `--format`: the library's [`Format`], named for the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormatArg {
    /// GitHub markdown: **best**, <u>second</u>.
    #[value(alias = "markdown")]
    Md,
    /// CSV, one row per environment, columns per algorithm.
    Csv,
    /// LaTeX booktabs tabular: \textbf best, \underline second.
    #[value(alias = "tex")]
    Latex,
    /// The table serialised as JSON.
    Json,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Format {
        match f {
            FormatArg::Md => Format::Md,
            FormatArg::Csv => Format::Csv,
            FormatArg::Latex => Format::Latex,
            FormatArg::Json => Format::Json,
        }
    }
}

/// `--intervals`: which intervals the report prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IntervalsArg {
    /// Chosen by measured coverage at 3-10 seeds (t intervals over per-seed values, score
    /// intervals for P(X > Y)).
    Calibrated,
    /// rliable's percentile stratified bootstrap (to compare with published rliable
    /// figures; undercovers at few seeds).
    Rliable,
}

impl From<IntervalsArg> for IntervalMethod {
    fn from(i: IntervalsArg) -> IntervalMethod {
        match i {
            IntervalsArg::Calibrated => IntervalMethod::Calibrated,
            IntervalsArg::Rliable => IntervalMethod::Rliable,
        }
    }
}

#[derive(Args)]
pub struct ReportArgs {
    /// Results folders (as written by `abq-bench run`); several are reported side by side
    /// in one table (e.g. `results/paper results/decqn`).
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// Table format.
    #[arg(long, value_enum, default_value = "md")]
    format: FormatArg,
    /// Which intervals: calibrated (default), or rliable's percentile bootstrap.
    #[arg(long, value_enum, default_value = "calibrated")]
    intervals: IntervalsArg,
    /// Also write one PNG per env (against episodes and against env steps) into DIR.
    #[arg(long, value_name = "DIR")]
    plots: Option<PathBuf>,
    /// Print the paper's published Table 2 numbers beside ours.
    #[arg(long)]
    paper: bool,
    /// Print only the paper's claims, one by one (each ordered pair's verdict, the paper's
    /// gap excluded or not), and the verdicts that differ under rliable's bootstrap.
    #[arg(long, conflicts_with = "readings")]
    claims: bool,
    /// Compare column X against column Y env by env (repeatable; default: every ABQ
    /// column against every BDQ column), e.g. `--pair abq:decqn-25`.
    #[arg(long = "pair", value_name = "X:Y")]
    pairs: Vec<String>,
    /// Print only the reading of each compared pair (see --pair), env by env: X − Y with
    /// its interval and verdict, P(X > Y), and the learning-speed difference.
    #[arg(long)]
    readings: bool,
    /// Moving-average window of the plots, in episodes.
    #[arg(long, default_value_t = 100)]
    window: usize,
    /// Random-policy and reference scores for the normalised aggregates (default: the
    /// embedded results/normalization.yaml).
    #[arg(long, value_name = "FILE")]
    normalization: Option<PathBuf>,
}

#[derive(Args)]
pub struct CheckArgs {
    /// Results folder.
    dir: PathBuf,
    /// Baseline file (YAML list of {env, algo, seed, test_mean}, one per seed).
    #[arg(long, required_unless_present = "write_baseline")]
    baseline: Option<PathBuf>,
    /// The statistical gate's minimum effect δ: a cell regresses when the 95% interval of
    /// its normalised IQM difference lies below −δ (0: random policy, 1: the baseline's
    /// mean). Default: the baseline file's `min_effect`, else 0.1.
    #[arg(long, value_name = "DELTA", conflicts_with_all = ["exact", "rel_tol", "abs_tol"])]
    min_effect: Option<f64>,
    /// Random-policy scores for the normalisation (default: the embedded
    /// results/normalization.yaml).
    #[arg(long, value_name = "FILE")]
    normalization: Option<PathBuf>,
    /// Bit-for-bit equality of every baseline job's test mean (same binary, same machine
    /// kind) instead of the statistical gate.
    #[arg(long, conflicts_with_all = ["rel_tol", "abs_tol"])]
    exact: bool,
    /// Per-job tolerance mode: allowed drop relative to |baseline| (default 0 when only
    /// --abs-tol is given).
    #[arg(long)]
    rel_tol: Option<f64>,
    /// Per-job tolerance mode: allowed absolute drop (the larger of the two applies;
    /// default 0 when only --rel-tol is given).
    #[arg(long)]
    abs_tol: Option<f64>,
    /// Write a baseline from DIR's finished jobs to FILE instead of checking (with the
    /// random policy's return per env from the normalisation, and --min-effect if given).
    #[arg(long, value_name = "FILE")]
    write_baseline: Option<PathBuf>,
    /// Only jobs whose `env/algo/seed-k` matches, in the results and in the baseline
    /// (`*` wildcards, else substring; as `run --only`).
    #[arg(long, value_name = "PATTERN")]
    only: Option<String>,
    /// Print the verdicts as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
pub struct PlanArgs {
    /// Results folder (or several, reported together as `report` does).
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// The two algorithms compared, X:Y.
    #[arg(long, default_value = "abq:bdq", value_name = "X:Y")]
    pair: String,
    /// The stated gap in return units.
    #[arg(long, value_name = "X", conflicts_with = "relative")]
    effect: Option<f64>,
    /// The stated gap relative to |mean of Y| (e.g. 10%).
    #[arg(long, value_name = "P%", default_value = "10%")]
    relative: String,
    /// Power wanted.
    #[arg(long, default_value_t = 0.8)]
    power: f64,
    /// The most seeds a side worth proposing.
    #[arg(long, default_value_t = 20)]
    max_seeds: usize,
    /// Write the extra seeds (up to the count the paper's gap needs, within --max-seeds)
    /// as a sweep file with the same job configurations as DIR's jobs.
    #[arg(long, value_name = "FILE")]
    write: Option<PathBuf>,
    /// Print the plan as JSON.
    #[arg(long)]
    json: bool,
}

pub fn plan(a: &PlanArgs) -> Result<ExitCode> {
    use report::plan::{PlanOptions, StatedGap};
    let Some((x, y)) = a
        .pair
        .split_once(':')
        .filter(|(x, y)| !x.is_empty() && !y.is_empty())
    else {
        anyhow::bail!("--pair {:?}: expected X:Y, e.g. abq:bdq", a.pair);
    };
    let gap = match a.effect {
        Some(e) if e.is_finite() && e > 0.0 => StatedGap::Absolute(e),
        Some(e) => anyhow::bail!("--effect: expected a positive number, found {e}"),
        None => {
            let p = a.relative.trim().trim_end_matches('%').trim();
            match p.parse::<f64>() {
                Ok(p) if p.is_finite() && p > 0.0 => StatedGap::Relative(p),
                _ => anyhow::bail!(
                    "--relative {:?}: expected a positive percentage such as 10%",
                    a.relative
                ),
            }
        }
    };
    if !(a.power > 0.05 && a.power < 1.0) {
        anyhow::bail!(
            "--power: expected a number between 0.05 and 1, found {}",
            a.power
        );
    }
    if a.max_seeds < 2 {
        anyhow::bail!("--max-seeds: expected 2 or more, found {}", a.max_seeds);
    }
    let out = report::report_many(&a.dirs, &ReportOptions::default())?;
    for name in [x, y] {
        if !out.table.algos.iter().any(|c| c.name == name) {
            anyhow::bail!(
                "--pair: no algorithm {name} in {} (found {})",
                a.dirs[0].display(),
                out.table.algo_names().join(", ")
            );
        }
    }
    let opts = PlanOptions {
        pair: [x.to_string(), y.to_string()],
        gap,
        power: a.power,
        max_seeds: a.max_seeds,
    };
    let plan = report::plan::plan(&out.table, &opts);
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&plan)?)?;
    } else {
        out!("{}", plan.render())?;
    }
    if let Some(file) = &a.write {
        if a.dirs.len() != 1 {
            anyhow::bail!("--write: give one results folder (the jobs' configs come from it)");
        }
        match report::plan::write_sweep(&a.dirs[0], &plan)? {
            Some(yaml) => {
                std::fs::write(file, yaml)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", file.display()))?;
                errln!(
                    "wrote {}: the extra seeds; run it with --out {}",
                    file.display(),
                    a.dirs[0].display()
                );
            }
            None => errln!(
                "no seeds to add within --max-seeds {}: {} not written",
                a.max_seeds,
                file.display()
            ),
        }
    }
    Ok(ExitCode::SUCCESS)
}

#[derive(Args)]
pub struct TensorboardArgs {
    /// Results folder.
    dir: PathBuf,
}

pub fn report(a: &ReportArgs) -> Result<ExitCode> {
    if a.window == 0 {
        anyhow::bail!("--window must be at least 1");
    }
    let mut pairs = Vec::new();
    for p in &a.pairs {
        match p.split_once(':') {
            Some((x, y)) if !x.is_empty() && !y.is_empty() => {
                pairs.push([x.to_string(), y.to_string()])
            }
            _ => anyhow::bail!("--pair {p:?}: expected X:Y, e.g. abq:decqn-25"),
        }
    }
    let opts = ReportOptions {
        format: a.format.into(),
        intervals: a.intervals.into(),
        claims: a.claims,
        pairs: (!pairs.is_empty()).then_some(pairs),
        readings: a.readings,
        paper: a.paper,
        plots: a.plots.clone(),
        window: a.window,
        normalization: a.normalization.clone(),
    };
    match report::report_many(&a.dirs, &opts) {
        Ok(out) => {
            out!("{}", out.text)?;
            for p in &out.plots {
                errln!("plot: {}", p.display());
            }
            for n in &out.notes {
                errln!("note: {n}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Err(e.into()),
    }
}

pub fn check(a: &CheckArgs) -> Result<ExitCode> {
    use abq_bench::sweep::config::matches_pattern;
    if a.only.as_deref().is_some_and(|p| p.trim().is_empty()) {
        anyhow::bail!("--only '': empty pattern (give a pattern such as 'Pendulum-v1/*', or leave --only out to check every job)");
    }
    let selected = |env: &str, algo: &str, seed: u64| {
        a.only.as_deref().is_none_or(|p| {
            matches_pattern(
                &abq_bench::results::JobKey::new(env, algo, seed).to_string(),
                p,
            )
        })
    };
    let norm = match &a.normalization {
        Some(p) => Normalization::load(p)?,
        None => Normalization::embedded()?,
    };
    if let Some(d) = a.min_effect {
        report::check_min_effect("--min-effect", d)?;
    }
    let mut jobs = abq_bench::results::scan(&a.dir)?;
    jobs.retain(|j| selected(&j.env, &j.algo, j.seed));
    if let Some(out) = &a.write_baseline {
        let mut baseline = report::baseline_from(&jobs);
        baseline.min_effect = a.min_effect;
        for e in &baseline.entries {
            if let Some(n) = norm.envs.iter().find(|n| n.env == e.env) {
                baseline.random.insert(e.env.clone(), n.random);
            }
        }
        return match baseline.save(out) {
            Ok(()) => {
                outln!("wrote baseline {} from {}", out.display(), a.dir.display())?;
                Ok(ExitCode::SUCCESS)
            }
            Err(e) => Err(e.into()),
        };
    }
    let Some(baseline_path) = &a.baseline else {
        anyhow::bail!("--baseline FILE is required");
    };
    let mut baseline = report::Baseline::load(baseline_path)?;
    baseline
        .entries
        .retain(|e| selected(&e.env, &e.algo, e.seed));
    if baseline.entries.is_empty() {
        anyhow::bail!(
            "--only {:?}: no job of the baseline {} matches",
            a.only.as_deref().unwrap_or(""),
            baseline_path.display()
        );
    }
    let (regressed, table, json) = if a.exact {
        let r = report::check_exact(&jobs, &baseline);
        (r.regressed(), r.render_table(), r.to_json())
    } else if a.rel_tol.is_some() || a.abs_tol.is_some() {
        let opts = CheckOptions::new(a.rel_tol.unwrap_or(0.0), a.abs_tol.unwrap_or(0.0))?;
        let r = report::check(&jobs, &baseline, &opts);
        (r.regressed(), r.render_table(), r.to_json())
    } else {
        let delta = a
            .min_effect
            .or(baseline.min_effect)
            .unwrap_or(report::DEFAULT_MIN_EFFECT);
        report::check_min_effect("--min-effect", delta)?;
        let r = report::gate(
            &jobs,
            &baseline,
            &norm,
            delta,
            &report::Intervals::default(),
        );
        (r.regressed(), r.render_table(), r.to_json())
    };
    if a.json {
        out!("{json}")?;
    } else {
        out!("{table}")?;
    }
    Ok(if regressed {
        ExitCode::from(exit::FAILED)
    } else {
        ExitCode::SUCCESS
    })
}

pub fn tensorboard(a: &TensorboardArgs) -> Result<ExitCode> {
    let dir = &a.dir;
    let files = abq_bench::run::tensorboard::write_from_results(dir)?;
    if files.is_empty() {
        anyhow::bail!("{}: no finished job", dir.display());
    }
    outln!(
        "wrote {} event files; watch them with `tensorboard --logdir {}`",
        files.len(),
        dir.display()
    )?;
    Ok(ExitCode::SUCCESS)
}
