//! Reports over a results folder: the paper's Table 2 (one [`Exporter`] per format, one file
//! each), learning-curve PNGs like the paper's Figs. 3-7, and the regression check against
//! a baseline.
//!
//! Reads only the result files (`crate::results`); prints nothing.

mod check;
mod csv;
mod json;
mod latex;
mod markdown;
pub mod normalize;
mod paper;
mod plot;
pub mod stats;
mod table;

pub use check::{
    baseline_from, check, check_dir, Baseline, BaselineEntry, CheckOptions, CheckReport, CheckRow,
    Verdict,
};
pub use normalize::{NormEntry, Normalization};
pub use paper::{paper_row, PaperRow, PAPER_CITATION};
pub use plot::{plot_file_names, write_plots};
pub use table::{
    abq_vs_bdq_percent, bootstrap_ci95, build_table, Cell, CellState, EnvRow, JobRef, Table,
    BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED,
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
}

/// Output format of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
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

impl std::str::FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "md" | "markdown" => Ok(Format::Md),
            "csv" => Ok(Format::Csv),
            "latex" | "tex" => Ok(Format::Latex),
            "json" => Ok(Format::Json),
            other => Err(format!(
                "unknown report format `{other}`, expected one of md, csv, latex, json"
            )),
        }
    }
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
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            format: Format::Md,
            paper: false,
            plots: None,
            window: 100,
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
}

/// Scans `root`, builds the table, renders it and writes the plots `opts` asks for
/// (none when no job finished).
pub fn report(root: &Path, opts: &ReportOptions) -> Result<ReportOutput, ReportError> {
    let jobs = results::scan(root)?;
    let table = build_table(&jobs);
    let text = render(&table, opts);
    let plots = match &opts.plots {
        // A folder where nothing finished still has a table (of "failed" and "—").
        Some(dir) => match write_plots(root, &jobs, dir, opts.window) {
            Err(ReportError::NothingToPlot { .. }) => Vec::new(),
            other => other?,
        },
        None => Vec::new(),
    };
    Ok(ReportOutput { table, text, plots })
}

/// Display name of an algorithm in table headers: the paper's four in capitals.
pub(crate) fn algo_label(algo: &str) -> String {
    match algo.to_ascii_lowercase().as_str() {
        "abq" | "bdq" | "ddpg" | "td3" => algo.to_ascii_uppercase(),
        _ => algo.to_string(),
    }
}

/// The mean as the paper prints it (three decimals).
pub(crate) fn fmt_mean(x: f64) -> String {
    format!("{x:.3}")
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

/// The paper's value of each of `algos` in a row, with its rank among all the paper's
/// values of that row (so the paper's own bold/underline is reproduced).
pub(crate) fn paper_cells(row: &EnvRow, algos: &[String]) -> Vec<(Option<f64>, Option<usize>)> {
    let Some(paper) = &row.paper else {
        return vec![(None, None); algos.len()];
    };
    let all: Vec<Option<f64>> = paper.values.iter().map(|(_, v)| Some(*v)).collect();
    let ranks = table::top_two_ranks(&all);
    algos
        .iter()
        .map(|a| {
            paper
                .values
                .iter()
                .position(|(name, _)| name.eq_ignore_ascii_case(a))
                .map_or((None, None), |i| (Some(paper.values[i].1), ranks[i]))
        })
        .collect()
}

/// Whether the paper has a column for `algo`.
pub(crate) fn paper_has(algo: &str) -> bool {
    paper::PAPER_ALGOS
        .iter()
        .any(|a| a.eq_ignore_ascii_case(algo))
}
