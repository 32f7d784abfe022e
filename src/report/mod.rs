//! Reports over a results folder: the paper's Table 2 (one [`Exporter`] per format, one file
//! each), learning-curve PNGs like the paper's Figs. 3-7, and the regression check against
//! a baseline.
//!
//! Reads only the result files (`crate::results`); prints nothing.

mod check;
mod csv;
mod gate;
mod json;
mod latex;
mod learning;
mod markdown;
pub mod normalize;
mod paper;
mod plot;
pub mod stats;
mod table;

pub use check::{
    baseline_from, check, check_dir, check_exact, check_min_effect, Baseline, BaselineEntry,
    CheckOptions, CheckReport, CheckRow, Verdict, MAX_MIN_EFFECT,
};
pub use gate::{gate, CellCheck, GateReport, DEFAULT_MIN_EFFECT};
pub use learning::{Learning, LearningRow, LearningWindow, WINDOWS as LEARNING_WINDOWS};
pub use normalize::{NormEntry, Normalization};
pub use paper::{paper_row, stated_order, PaperRow, FIGURE_ORDER, PAPER_CITATION, PAPER_KINDS};
pub use plot::{aggregate_plot_names, plot_file_names, write_plots};
pub use stats::{Bootstrap, Estimate, Interval};
pub use table::{
    abq_vs_bdq_percent, build_table, Aggregate, AlgoAggregate, Cell, CellState, Column, EnvRow,
    Excluded, Improvement, JobRef, Kind, OrderVerdict, PairOnEnv, PaperOrder, Table,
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
    /// Two result folders reported together hold the same job.
    #[error("{job} is in both {first} and {second}: report them together only when their algorithm names differ (or leave one folder out)")]
    DuplicateJob {
        job: String,
        first: String,
        second: String,
    },
}

/// Output format of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// GitHub markdown: **best**, <u>second</u>.
    #[value(alias = "markdown")]
    Md,
    /// CSV, one row per environment, columns per algorithm.
    Csv,
    /// LaTeX booktabs tabular: \textbf best, \underline second.
    #[value(alias = "tex")]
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
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            format: Format::Md,
            paper: false,
            plots: None,
            window: 100,
            normalization: None,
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
            let key = format!("{}/{}/seed-{}", j.env, j.algo, j.seed);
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
    let mut table = build_table(&jobs, &normalization);
    table.learning = learning_of(&jobs, &table)?;
    let text = render(&table, opts);
    let plots = match &opts.plots {
        // A folder where nothing finished still has a table (of "failed" and "—").
        Some(dir) => match write_plots(&root, &jobs, &table, dir, opts.window) {
            Err(ReportError::NothingToPlot { .. }) => Vec::new(),
            other => other?,
        },
        None => Vec::new(),
    };
    let notes = match opts.plots {
        Some(_) => plot_notes(&jobs, &table, &plots),
        None => Vec::new(),
    };
    Ok(ReportOutput {
        table,
        text,
        plots,
        notes,
    })
}

/// [`Learning`] of `table` from the finished jobs' `train.csv` (an unreadable one is an
/// error naming it).
fn learning_of(jobs: &[results::JobEntry], table: &Table) -> Result<Learning, ReportError> {
    let mut curves: std::collections::HashMap<(&str, &str), Vec<Vec<f64>>> = Default::default();
    for j in jobs
        .iter()
        .filter(|j| matches!(j.status, results::JobStatus::Done(_)))
    {
        let returns = j.train_rows()?.iter().map(|r| r.ret).collect();
        curves
            .entry((j.env.as_str(), j.algo.as_str()))
            .or_default()
            .push(returns);
    }
    Ok(learning::learning(
        table,
        |env, algo| curves.get(&(env, algo)).cloned().unwrap_or_default(),
        &table.bootstrap,
    ))
}

/// Says which plots were not drawn and why, so `--plots` never stays silent.
fn plot_notes(jobs: &[results::JobEntry], table: &Table, plots: &[PathBuf]) -> Vec<String> {
    let mut notes = Vec::new();
    for j in jobs
        .iter()
        .filter(|j| matches!(j.status, results::JobStatus::Done(_)))
    {
        if j.train_rows().is_ok_and(|r| r.is_empty()) {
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

/// Display name of an algorithm in table headers: the paper's four in capitals.
pub(crate) fn algo_label(algo: &str) -> String {
    match Kind::parse(algo) {
        Some(k) => k.label().to_string(),
        None => algo.to_string(),
    }
}

/// The paper's published value as the paper prints it (three decimals).
pub(crate) fn fmt_paper(x: f64) -> String {
    format!("{x:.3}")
}

/// Our mean test return, with the precision of its spread (one decimal), so a cell never
/// mixes precisions.
pub(crate) fn fmt_mean(x: f64) -> String {
    format!("{x:.1}")
}

/// "± std [lo, hi]" of a cell with several seeds (one decimal).
pub(crate) fn fmt_spread(cell: &Cell, pm: &str) -> Option<String> {
    let std = cell.std?;
    let mut s = format!("{pm} {std:.1}");
    if let Some([lo, hi]) = cell.ci95 {
        s.push_str(&format!(" [{lo:.1}, {hi:.1}]"));
    }
    Some(s)
}

/// "+3.5%" (one decimal, signed).
pub(crate) fn fmt_percent(p: f64) -> String {
    format!("{p:+.1}%")
}

/// "0.62 [0.40, 0.85]" with `decimals` decimals.
pub(crate) fn fmt_estimate(e: &Estimate, decimals: usize) -> String {
    let mut s = format!("{:.decimals$}", e.value);
    if let Some([lo, hi]) = e.ci95 {
        s.push_str(&format!(" [{lo:.decimals$}, {hi:.decimals$}]"));
    }
    s
}

/// The paper column printed after column `i`, if any: the paper's value for the kind of
/// column `i`, after the last of our columns of that kind.
pub(crate) fn paper_after(table: &Table, i: usize) -> Option<Kind> {
    let kind = table.algos.get(i)?.kind?;
    // Only the kinds the paper's Table 2 has (DecQN has none).
    if !paper::PAPER_KINDS.contains(&kind) {
        return None;
    }
    let last = table.algos.iter().rposition(|c| c.kind == Some(kind))?;
    (last == i).then_some(kind)
}

/// Header of the i-th ABQ-vs-BDQ column: "ABQ vs BDQ" for the usual pair.
pub(crate) fn pair_label(pair: &[String; 2]) -> String {
    format!("{} vs {}", algo_label(&pair[0]), algo_label(&pair[1]))
}

/// A one-line reading of the table: per env, the columns whose 95% interval of the mean
/// (or, with one seed, whose mean) lies above the random policy's score, and ABQ vs BDQ
/// as P(ABQ > BDQ) with its interval.
pub fn reading(table: &Table) -> String {
    let mut parts = Vec::new();
    let mut beat = Vec::new();
    for row in &table.rows {
        let Some(norm) = &row.normalization else {
            continue;
        };
        let (mut yes, mut no) = (Vec::new(), Vec::new());
        for c in &row.cells {
            let Some(mean) = c.mean else { continue };
            let low = c.ci95.map_or(mean, |ci| ci[0]);
            let name = algo_label(&c.algo);
            if low > norm.random {
                yes.push(name);
            } else {
                no.push(name);
            }
        }
        if yes.is_empty() && no.is_empty() {
            continue;
        }
        let mut s = format!(
            "{} {}",
            row.env,
            if yes.is_empty() {
                "none".to_string()
            } else {
                yes.join(", ")
            }
        );
        if !no.is_empty() && !yes.is_empty() {
            s.push_str(&format!(" (not {})", no.join(", ")));
        }
        beat.push(s);
    }
    if !beat.is_empty() {
        parts.push(format!(
            "beat the random policy (95% interval of the mean above its score): {}",
            beat.join("; ")
        ));
    }
    if let Some([a, b]) = table.abq_vs_bdq.first() {
        if let Some(imp) = table.improvement.iter().find(|i| &i.x == a && &i.y == b) {
            parts.push(format!(
                "P({} > {}) = {} over {} env{}",
                algo_label(a),
                algo_label(b),
                fmt_estimate(&imp.probability, 2),
                imp.envs.len(),
                if imp.envs.len() == 1 { "" } else { "s" }
            ));
        }
    }
    if parts.is_empty() {
        return "Reading: no finished job to read.".to_string();
    }
    format!("Reading: {}.", parts.join(". "))
}
