//! Reports over a results folder: the paper's Table 2 (one [`Exporter`] per format, one file
//! each), learning-curve PNGs like the paper's Figs. 3-7, and the regression check against
//! a baseline.
//!
//! Reads only the result files (`crate::results`); prints nothing.

mod calibrated;
mod check;
mod claims;
pub mod coverage;
mod csv;
pub mod dims;
mod dist;
mod gate;
pub mod intervals;
mod json;
mod latex;
mod learning;
mod markdown;
pub mod normalize;
mod paper;
pub mod plan;
mod plot;
pub mod stats;
mod table;
mod text;

pub use check::{
    baseline_from, check, check_dir, check_exact, check_min_effect, Baseline, BaselineEntry,
    CheckOptions, CheckReport, CheckRow, SettingError, Verdict, MAX_MIN_EFFECT,
};
pub use gate::{gate, CellCheck, GateReport, DEFAULT_MIN_EFFECT};
pub use intervals::{Intervals, Method as IntervalMethod};
pub use learning::{Learning, LearningRow, LearningWindow, WINDOWS as LEARNING_WINDOWS};
pub use normalize::{NormEntry, Normalization};
pub use paper::{paper_row, stated_order, PaperRow, FIGURE_ORDER, PAPER_CITATION, PAPER_KINDS};
pub use plot::{aggregate_plot_names, dims_plot_name, plot_file_names, write_plots};
pub use stats::{Bootstrap, Estimate, Interval};
pub use table::{
    abq_vs_bdq_percent, build_table, build_table_of, build_table_with, Aggregate, AlgoAggregate,
    Cell, CellState, Column, EnvRow, Excluded, Improvement, JobRef, Kind, OrderVerdict, PairOnEnv,
    PaperOrder, Table,
};

pub use text::reading;
pub(crate) use text::{
    algo_label, fmt_estimate, fmt_mean, fmt_paper, fmt_percent, fmt_spread, pair_label, paper_after,
};

use crate::results::{self, ResultsError};
use std::path::{Path, PathBuf};

/// Errors of `report` and `check`; each names the file it is about.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A result file is missing, unreadable or corrupt.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// An I/O error on a file the report reads or writes.
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    /// A baseline file does not parse (position from serde_yaml, when it has one).
    #[error("{path}{}: {message}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
    BaselineParse {
        path: String,
        location: Option<(usize, usize)>,
        message: String,
    },
    /// A baseline file parses but its content is unusable.
    #[error("{path}: {message}")]
    BaselineInvalid { path: String, message: String },
    /// A normalisation file does not parse, or its content is unusable.
    #[error("{path}{}: {message}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
    Normalization {
        path: String,
        location: Option<(usize, usize)>,
        message: String,
    },
    /// Drawing or encoding a PNG failed.
    #[error("{path}: cannot draw plot: {message}")]
    Plot { path: String, message: String },
    /// No finished job has a training curve to plot.
    #[error("{path}: no finished jobs to plot")]
    NothingToPlot { path: String },
    /// `--pair X:Y` names a column the folders do not have.
    #[error("--pair {x}:{y}: no algorithm {missing} in {root} (found {found})")]
    UnknownPairColumn {
        x: String,
        y: String,
        missing: String,
        root: String,
        found: String,
    },
    /// `--pair X:X`.
    #[error("--pair {name}:{name}: a column against itself")]
    PairWithItself { name: String },
    /// Two result folders reported together hold the same job.
    #[error("{job} is in both {first} and {second}: report them together only when their algorithm names differ (or leave one folder out)")]
    DuplicateJob {
        job: String,
        first: String,
        second: String,
    },
}

/// Output format of the table (the CLI's `--format` maps onto it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// GitHub markdown: **best**, <u>second</u>.
    Md,
    /// CSV, one row per environment, columns per algorithm.
    Csv,
    /// LaTeX booktabs tabular: \textbf best, \underline second.
    Latex,
    /// The [`Table`] serialised as JSON.
    Json,
}

/// What `report` renders.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// Table format.
    pub format: Format,
    /// Print the paper's published Table 2 numbers beside ours.
    pub paper: bool,
    /// Write learning-curve PNGs into this folder.
    pub plots: Option<PathBuf>,
    /// Moving-average window of the plots, in episodes (the paper: 100).
    pub window: usize,
    /// Normalisation file (random and reference scores); `None`: the embedded
    /// `results/normalization.yaml`.
    pub normalization: Option<PathBuf>,
    /// Which intervals: the calibrated ones, or rliable's percentile bootstrap.
    pub intervals: IntervalMethod,
    /// Print only the paper's claims, one by one, with the verdicts that differ from
    /// rliable's bootstrap (what docs/reproduction.md's section of that name is).
    pub claims: bool,
    /// The column pairs compared env by env (X against Y, by name); `None`: every
    /// ABQ-kind column against every BDQ-kind one.
    pub pairs: Option<Vec<[String; 2]>>,
    /// Print only the reading of each compared pair, env by env, generated from the
    /// report's data (what docs/decqn.md's readings are).
    pub readings: bool,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            format: Format::Md,
            paper: false,
            plots: None,
            window: 100,
            normalization: None,
            intervals: IntervalMethod::Calibrated,
            claims: false,
            pairs: None,
            readings: false,
        }
    }
}

/// One output format of the table (hyperfine's `Exporter`).
pub trait Exporter {
    /// Renders the whole table; `paper` adds the paper's numbers beside ours.
    fn render(&self, table: &Table, paper: bool) -> String;
}

impl Format {
    /// The exporter of this format.
    pub fn exporter(self) -> Box<dyn Exporter> {
        match self {
            Format::Md => Box::new(markdown::MarkdownExporter),
            Format::Csv => Box::new(csv::CsvExporter),
            Format::Latex => Box::new(latex::LatexExporter),
            Format::Json => Box::new(json::JsonExporter),
        }
    }
}

/// Renders `table` in `opts.format`.
pub fn render(table: &Table, opts: &ReportOptions) -> String {
    opts.format.exporter().render(table, opts.paper)
}

/// What [`report`] produced: the table, its rendering and the PNGs written.
#[derive(Debug, Clone)]
pub struct ReportOutput {
    /// The table.
    pub table: Table,
    /// The table rendered in the requested format.
    pub text: String,
    /// PNG files written (empty without `opts.plots`).
    pub plots: Vec<PathBuf>,
    /// What was asked for and not drawn, and why (e.g. a train.csv without rows).
    pub notes: Vec<String>,
}

/// Scans `root`, builds the table, renders it and writes the plots `opts` asks for
/// (none when no job finished).
pub fn report(root: &Path, opts: &ReportOptions) -> Result<ReportOutput, ReportError> {
    report_many(&[root.to_path_buf()], opts)
}

/// [`report`] over several results folders side by side (e.g. `results/paper` and
/// `results/decqn`): their jobs form one table, so the columns of both sit in one row per
/// env. A job (env, algorithm, seed) found in two of them is refused.
pub fn report_many(roots: &[PathBuf], opts: &ReportOptions) -> Result<ReportOutput, ReportError> {
    let normalization = match &opts.normalization {
        Some(path) => Normalization::load(path)?,
        None => Normalization::embedded()?,
    };
    let mut jobs: Vec<results::JobEntry> = Vec::new();
    let mut from = std::collections::HashMap::new();
    for root in roots {
        for j in results::scan(root)? {
            let key = j.key().to_string();
            if let Some(first) = from.insert(key.clone(), root) {
                return Err(ReportError::DuplicateJob {
                    job: key,
                    first: first.display().to_string(),
                    second: root.display().to_string(),
                });
            }
            jobs.push(j);
        }
    }
    // What errors name: the folder, or the folders joined by " + ".
    let root = PathBuf::from(
        roots
            .iter()
            .map(|r| r.display().to_string())
            .collect::<Vec<_>>()
            .join(" + "),
    );
    let iv = Intervals {
        method: opts.intervals,
        bootstrap: Bootstrap::default(),
    };
    if let Some(pairs) = &opts.pairs {
        let names = table::columns(&jobs);
        for [x, y] in pairs {
            if x == y {
                return Err(ReportError::PairWithItself { name: x.clone() });
            }
            for name in [x, y] {
                if !names.iter().any(|c| &c.name == name) {
                    return Err(ReportError::UnknownPairColumn {
                        x: x.clone(),
                        y: y.clone(),
                        missing: name.clone(),
                        root: root.display().to_string(),
                        found: names
                            .iter()
                            .map(|c| c.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                    });
                }
            }
        }
    }
    let mut table = build_table_of(&jobs, &normalization, &iv, opts.pairs.as_deref());
    let curves = TrainCurves::read(&jobs)?;
    table.learning = learning_of(&jobs, &curves, &table);
    let text = if opts.readings {
        claims::pair_readings(&table)
    } else if opts.claims {
        let other = Intervals {
            method: IntervalMethod::Rliable,
            ..iv
        };
        let rliable = build_table_of(&jobs, &normalization, &other, opts.pairs.as_deref());
        claims::claims(&table, Some(&rliable))
    } else {
        render(&table, opts)
    };
    let plots = match &opts.plots {
        // A folder where nothing finished still has a table (of "failed" and "—").
        Some(dir) => {
            match plot::write_plots_from(&root, &jobs, &curves, &table, dir, opts.window) {
                Err(ReportError::NothingToPlot { .. }) => Vec::new(),
                other => other?,
            }
        }
        None => Vec::new(),
    };
    let notes = match opts.plots {
        Some(_) => plot_notes(&jobs, &curves, &table, &plots),
        None => Vec::new(),
    };
    Ok(ReportOutput {
        table,
        text,
        plots,
        notes,
    })
}

/// The training curves of the finished jobs, each `train.csv` read once per report.
pub(crate) struct TrainCurves(std::collections::HashMap<PathBuf, Vec<results::TrainRow>>);

impl TrainCurves {
    /// Reads every finished job's `train.csv` (an unreadable one is an error naming it).
    pub(crate) fn read(jobs: &[results::JobEntry]) -> Result<TrainCurves, ReportError> {
        let mut map = std::collections::HashMap::new();
        for j in jobs
            .iter()
            .filter(|j| matches!(j.status, results::JobStatus::Done(_)))
        {
            map.insert(j.dir.clone(), j.train_rows()?);
        }
        Ok(TrainCurves(map))
    }

    /// The rows of `job` (none for a job that did not finish).
    pub(crate) fn of(&self, job: &results::JobEntry) -> &[results::TrainRow] {
        self.0.get(&job.dir).map_or(&[], Vec::as_slice)
    }
}

/// [`Learning`] of `table` from the finished jobs' training curves.
fn learning_of(jobs: &[results::JobEntry], train: &TrainCurves, table: &Table) -> Learning {
    let mut curves: std::collections::HashMap<(&str, &str), Vec<Vec<f64>>> = Default::default();
    for j in jobs
        .iter()
        .filter(|j| matches!(j.status, results::JobStatus::Done(_)))
    {
        let returns = train.of(j).iter().map(|r| r.ret).collect();
        curves
            .entry((j.env.as_str(), j.algo.as_str()))
            .or_default()
            .push(returns);
    }
    learning::learning(
        table,
        |env, algo| curves.get(&(env, algo)).cloned().unwrap_or_default(),
        &Intervals {
            method: table.intervals,
            bootstrap: table.bootstrap,
        },
    )
}

/// Says which plots were not drawn and why, so `--plots` never stays silent.
fn plot_notes(
    jobs: &[results::JobEntry],
    curves: &TrainCurves,
    table: &Table,
    plots: &[PathBuf],
) -> Vec<String> {
    let mut notes = Vec::new();
    for j in jobs
        .iter()
        .filter(|j| matches!(j.status, results::JobStatus::Done(_)))
    {
        if curves.of(j).is_empty() {
            notes.push(format!(
                "{}: train.csv has no rows; left out of the curves",
                j.dir.join("train.csv").display()
            ));
        }
    }
    for row in &table.rows {
        let (name, _) = plot_file_names(&row.env);
        if !plots
            .iter()
            .any(|p| p.file_name().is_some_and(|f| f == name.as_str()))
        {
            notes.push(format!(
                "{}: no learning curve to draw (no finished job with train.csv rows); no {name} written",
                row.env
            ));
        }
    }
    if plots.is_empty() {
        notes.push("no finished job: no plots written".into());
    }
    notes
}
