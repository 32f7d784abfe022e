//! The regression gate: every job of a baseline against the same job of a results folder.

use super::ReportError;
use crate::input;
use crate::results::{self, JobEntry, JobStatus};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashSet};
use std::path::Path;

/// One job's expected test mean (an item of the baseline YAML list).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineEntry {
    /// Gymnasium env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// Seed.
    pub seed: u64,
    /// Mean return of the job's greedy test episodes.
    pub test_mean: f64,
}

/// A baseline file: a YAML list of [`BaselineEntry`], one per seed, e.g.
///
/// ```yaml
/// - env: HalfCheetah-v4
///   algo: abq
///   seed: 0
///   test_mean: -12.5
/// ```
///
/// or a mapping that also sets the statistical gate's minimum effect and the random
/// policy's return per env (the 0 of its normalised score; default: the normalisation
/// file's, measured at default kwargs):
///
/// ```yaml
/// min_effect: 0.3
/// random: {HalfCheetah-v4: -261.5}
/// jobs:
///   - {env: HalfCheetah-v4, algo: abq, seed: 0, test_mean: -12.5}
/// ```
///
/// Unknown keys, missing keys, wrong types, non-finite means, duplicate jobs and an
/// empty list are errors.
#[derive(Debug, Clone, PartialEq)]
pub struct Baseline {
    /// The jobs, in file order.
    pub entries: Vec<BaselineEntry>,
    /// The minimum effect the statistical gate fails for (normalised score), if set.
    pub min_effect: Option<f64>,
    /// The random policy's mean return per env id, where the file sets it.
    pub random: BTreeMap<String, f64>,
}

/// The mapping form of a baseline file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BaselineMap {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    min_effect: Option<f64>,
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    random: BTreeMap<String, f64>,
    jobs: Vec<BaselineEntry>,
}

/// The largest minimum effect δ: normalised scores put the random policy at 0 and the
/// baseline's mean at 1, so a δ past 100 could never fail a cell: a typo, not a gate.
pub const MAX_MIN_EFFECT: f64 = 100.0;

/// Refuses a minimum effect δ that is not a number from 0 to [`MAX_MIN_EFFECT`] (NaN,
/// negative, infinite or absurd); `what` names where it comes from.
pub fn check_min_effect(what: &str, d: f64) -> Result<(), SettingError> {
    if d.is_finite() && (0.0..=MAX_MIN_EFFECT).contains(&d) {
        return Ok(());
    }
    // `{:e}` for the huge ones: 1e308 is not printed as 309 digits.
    let shown = if d.is_finite() && d.abs() >= 1e6 {
        format!("{d:e}")
    } else {
        d.to_string()
    };
    Err(SettingError::MinEffect {
        what: what.to_string(),
        shown,
    })
}

/// A setting of the check out of its range; the message names where it comes from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingError {
    /// A minimum effect δ that is not a number from 0 to [`MAX_MIN_EFFECT`].
    #[error("{what}: expected a number from 0 to {max} (a normalised score: 0 the random policy, 1 the baseline's mean), found {shown}", max = MAX_MIN_EFFECT)]
    MinEffect {
        /// Where δ comes from (`--min-effect`, the baseline's `min_effect`).
        what: String,
        /// The value as given.
        shown: String,
    },
    /// A tolerance that is not a finite number >= 0.
    #[error("--{name}: expected a finite number >= 0, found {value}")]
    Tolerance {
        /// `rel-tol` or `abs-tol`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}

/// serde_yaml ends most messages with the position; we print it as `file:line:column`.
fn yaml_error(origin: &str, e: &serde_yaml::Error) -> ReportError {
    let location = e.location().map(|l| (l.line(), l.column()));
    let mut message = e.to_string();
    if let Some((line, column)) = location {
        let suffix = format!(" at line {line} column {column}");
        if message.ends_with(&suffix) {
            message.truncate(message.len() - suffix.len());
        }
    }
    if message.ends_with("expected a sequence") {
        message.push_str(" (a baseline is a YAML list of {env, algo, seed, test_mean})");
    }
    ReportError::BaselineParse {
        path: origin.to_string(),
        location,
        message,
    }
}

impl Baseline {
    /// Reads and validates a baseline file.
    pub fn load(path: &Path) -> Result<Baseline, ReportError> {
        let text = input::read_text_bounded(path, input::TABLE_MAX_BYTES, "a baseline").map_err(
            |source| ReportError::Io {
                path: path.display().to_string(),
                source,
            },
        )?;
        Baseline::parse(&text, &path.display().to_string())
    }

    /// Parses and validates baseline YAML; `origin` names the file in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Baseline, ReportError> {
        // YAML that does not parse at all (`jobs: [` unterminated) is reported as such,
        // with its line, before the typed parse would name a type it half-read.
        let value: serde_yaml::Value =
            serde_yaml::from_str(text).map_err(|e| yaml_error(origin, &e))?;
        let is_map = matches!(value, serde_yaml::Value::Mapping(_));
        let baseline = if is_map {
            let m: BaselineMap = serde_yaml::from_str(text).map_err(|e| yaml_error(origin, &e))?;
            Baseline {
                entries: m.jobs,
                min_effect: m.min_effect,
                random: m.random,
            }
        } else {
            Baseline {
                entries: serde_yaml::from_str(text).map_err(|e| yaml_error(origin, &e))?,
                min_effect: None,
                random: BTreeMap::new(),
            }
        };
        let invalid = |message: String| ReportError::BaselineInvalid {
            path: origin.to_string(),
            message,
        };
        if let Some(d) = baseline.min_effect {
            check_min_effect("min_effect", d).map_err(|e| invalid(e.to_string()))?;
        }
        if let Some((env, r)) = baseline.random.iter().find(|(_, r)| !r.is_finite()) {
            return Err(invalid(format!(
                "random.{env} must be a finite number, found {r}"
            )));
        }
        if baseline.entries.is_empty() {
            return Err(invalid(
                "no entries; expected a list of {env, algo, seed, test_mean}".into(),
            ));
        }
        let mut seen = HashSet::new();
        for (i, e) in baseline.entries.iter().enumerate() {
            let name = format!("entry {} ({}/{}/seed-{})", i + 1, e.env, e.algo, e.seed);
            if !e.test_mean.is_finite() {
                return Err(invalid(format!(
                    "{name}: test_mean must be a finite number, found {}",
                    e.test_mean
                )));
            }
            if !seen.insert((&e.env, &e.algo, e.seed)) {
                return Err(invalid(format!("{name}: duplicate job")));
            }
        }
        Ok(baseline)
    }

    /// The YAML text of this baseline, with a comment saying what it is.
    pub fn to_yaml(&self) -> String {
        // Plain strings and numbers always serialise.
        let body = if self.min_effect.is_none() && self.random.is_empty() {
            serde_yaml::to_string(&self.entries)
        } else {
            serde_yaml::to_string(&BaselineMap {
                min_effect: self.min_effect,
                random: self.random.clone(),
                jobs: self.entries.clone(),
            })
        }
        .expect("baseline serialises to YAML");
        format!(
            "# abq-bench regression baseline: the mean greedy test return of each job (seed).\n\
             # `abq-bench check DIR --baseline FILE` compares each (env, algo)'s seeds with\n\
             # these as distributions (--exact: bit for bit; --rel-tol/--abs-tol: per job).\n{body}"
        )
    }

    /// Writes the baseline atomically; an empty one (no finished job) is refused, since
    /// it would check nothing.
    pub fn save(&self, path: &Path) -> Result<(), ReportError> {
        if self.entries.is_empty() {
            return Err(ReportError::BaselineInvalid {
                path: path.display().to_string(),
                message: "refusing to write an empty baseline: no finished jobs".into(),
            });
        }
        // What `check` would refuse to read is refused before anything is written.
        let text = self.to_yaml();
        Baseline::parse(&text, &path.display().to_string())?;
        Ok(results::write_atomic(path, text.as_bytes())?)
    }

    fn get(&self, env: &str, algo: &str, seed: u64) -> Option<&BaselineEntry> {
        self.entries
            .iter()
            .find(|e| e.env == env && e.algo == algo && e.seed == seed)
    }
}

/// The baseline of a results folder: the test mean of every finished job (failed and
/// unfinished jobs have none and are left out).
pub fn baseline_from(jobs: &[JobEntry]) -> Baseline {
    Baseline {
        min_effect: None,
        random: BTreeMap::new(),
        entries: jobs
            .iter()
            .filter_map(|j| match &j.status {
                JobStatus::Done(s) => Some(BaselineEntry {
                    env: j.env.clone(),
                    algo: j.algo.clone(),
                    seed: j.seed,
                    test_mean: s.test_mean,
                }),
                _ => None,
            })
            .collect(),
    }
}

/// Tolerances: a job regresses when `ours < baseline − max(abs_tol, rel_tol · |baseline|)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckOptions {
    /// Allowed drop as a fraction of |baseline|.
    pub rel_tol: f64,
    /// Allowed drop in return units.
    pub abs_tol: f64,
}

impl Default for CheckOptions {
    /// 5% of |baseline|, at least 1 return unit.
    fn default() -> Self {
        CheckOptions {
            rel_tol: 0.05,
            abs_tol: 1.0,
        }
    }
}

impl CheckOptions {
    /// Tolerances, both finite and non-negative.
    pub fn new(rel_tol: f64, abs_tol: f64) -> Result<CheckOptions, SettingError> {
        for (name, value) in [("rel-tol", rel_tol), ("abs-tol", abs_tol)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SettingError::Tolerance { name, value });
            }
        }
        Ok(CheckOptions { rel_tol, abs_tol })
    }

    /// The lowest test mean that is not a regression.
    pub fn lowest_ok(&self, baseline: f64) -> f64 {
        baseline - self.abs_tol.max(self.rel_tol * baseline.abs())
    }
}

/// A job's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Verdict {
    /// At or above the tolerance.
    #[serde(rename = "ok")]
    Ok,
    /// Below it (or not a finite number).
    #[serde(rename = "REGRESSED")]
    Regressed,
    /// `--exact`: not the baseline's value bit for bit.
    #[serde(rename = "DIFFERS")]
    Differs,
    /// In the baseline, but not finished in the results (no folder or unfinished).
    #[serde(rename = "missing")]
    Missing,
    /// The job failed.
    #[serde(rename = "failed")]
    Failed,
    /// Finished or unfinished in the results but not in the baseline: not judged.
    #[serde(rename = "new")]
    New,
}

impl Verdict {
    /// Whether this verdict fails the gate.
    pub fn is_regression(self) -> bool {
        matches!(
            self,
            Verdict::Regressed | Verdict::Differs | Verdict::Missing | Verdict::Failed
        )
    }

    /// The word printed for it.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Ok => "ok",
            Verdict::Regressed => "REGRESSED",
            Verdict::Differs => "DIFFERS",
            Verdict::Missing => "missing",
            Verdict::Failed => "failed",
            Verdict::New => "new",
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One job of the check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckRow {
    /// Env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// Seed.
    pub seed: u64,
    /// The baseline's test mean (none for a job not in the baseline).
    pub baseline: Option<f64>,
    /// Our test mean (none unless the job finished).
    pub ours: Option<f64>,
    /// `ours − baseline`.
    pub diff: Option<f64>,
    /// The lowest test mean that passes.
    pub lowest_ok: Option<f64>,
    /// The verdict.
    pub verdict: Verdict,
    /// Why a job failed, from its `failure.json`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub error: Option<String>,
}

/// The result of a check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckReport {
    /// `--exact`: bit-for-bit equality instead of tolerances.
    #[serde(default)]
    pub exact: bool,
    /// Relative tolerance used.
    pub rel_tol: f64,
    /// Absolute tolerance used.
    pub abs_tol: f64,
    /// Baseline jobs in baseline order, then jobs only in the results.
    pub rows: Vec<CheckRow>,
}

/// Judges every baseline job against the results, and lists the results' other jobs.
pub fn check(jobs: &[JobEntry], baseline: &Baseline, opts: &CheckOptions) -> CheckReport {
    check_jobs(jobs, baseline, opts, false)
}

/// `--exact`: every baseline job must have the same test mean bit for bit (the same
/// binary on the same kind of machine reproduces its results exactly).
pub fn check_exact(jobs: &[JobEntry], baseline: &Baseline) -> CheckReport {
    check_jobs(
        jobs,
        baseline,
        &CheckOptions::new(0.0, 0.0).unwrap_or_default(),
        true,
    )
}

fn check_jobs(
    jobs: &[JobEntry],
    baseline: &Baseline,
    opts: &CheckOptions,
    exact: bool,
) -> CheckReport {
    let find = |env: &str, algo: &str, seed: u64| {
        jobs.iter()
            .find(|j| j.env == env && j.algo == algo && j.seed == seed)
    };
    let mut rows: Vec<CheckRow> = baseline
        .entries
        .iter()
        .map(|b| {
            let lowest = opts.lowest_ok(b.test_mean);
            let mut row = CheckRow {
                env: b.env.clone(),
                algo: b.algo.clone(),
                seed: b.seed,
                baseline: Some(b.test_mean),
                ours: None,
                diff: None,
                lowest_ok: Some(lowest),
                verdict: Verdict::Missing,
                error: None,
            };
            match find(&b.env, &b.algo, b.seed).map(|j| &j.status) {
                Some(JobStatus::Done(s)) => {
                    row.ours = Some(s.test_mean);
                    row.diff = Some(s.test_mean - b.test_mean);
                    // Written so that a NaN test mean regresses.
                    row.verdict = if exact {
                        if s.test_mean.to_bits() == b.test_mean.to_bits() {
                            Verdict::Ok
                        } else {
                            Verdict::Differs
                        }
                    } else if s.test_mean >= lowest {
                        Verdict::Ok
                    } else {
                        Verdict::Regressed
                    };
                }
                Some(JobStatus::Failed(f)) => {
                    row.verdict = Verdict::Failed;
                    row.error = Some(f.error.clone());
                }
                Some(JobStatus::Unfinished) | None => {}
            }
            row
        })
        .collect();
    for j in jobs {
        if baseline.get(&j.env, &j.algo, j.seed).is_some() {
            continue;
        }
        let (ours, verdict, error) = match &j.status {
            JobStatus::Done(s) => (Some(s.test_mean), Verdict::New, None),
            JobStatus::Failed(f) => (None, Verdict::Failed, Some(f.error.clone())),
            JobStatus::Unfinished => (None, Verdict::New, None),
        };
        rows.push(CheckRow {
            env: j.env.clone(),
            algo: j.algo.clone(),
            seed: j.seed,
            baseline: None,
            ours,
            diff: None,
            lowest_ok: None,
            verdict,
            error,
        });
    }
    CheckReport {
        exact,
        rel_tol: opts.rel_tol,
        abs_tol: opts.abs_tol,
        rows,
    }
}

/// Lines of cells as a table: columns padded to their widest cell, those in `numeric`
/// right-aligned, the last one unpadded.
pub(crate) fn align(lines: &[Vec<String>], numeric: std::ops::RangeInclusive<usize>) -> String {
    let n = lines.first().map_or(0, Vec::len);
    let widths: Vec<usize> = (0..n)
        .map(|i| {
            lines
                .iter()
                .map(|l| l[i].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for l in lines {
        let cells: Vec<String> = l
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(i, (c, w))| {
                let pad = w.saturating_sub(c.chars().count());
                if numeric.contains(&i) {
                    format!("{}{c}", " ".repeat(pad))
                } else if i + 1 == l.len() {
                    c.clone()
                } else {
                    format!("{c}{}", " ".repeat(pad))
                }
            })
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}

/// Scans `root`, loads the baseline at `baseline`, and checks.
pub fn check_dir(
    root: &Path,
    baseline: &Path,
    opts: &CheckOptions,
) -> Result<CheckReport, ReportError> {
    let baseline = Baseline::load(baseline)?;
    let jobs = results::scan(root)?;
    Ok(check(&jobs, &baseline, opts))
}

fn opt(x: Option<f64>) -> String {
    x.map_or("—".to_string(), |v| format!("{v:.3}"))
}

impl CheckReport {
    /// Whether any job regressed, is missing or failed.
    pub fn regressed(&self) -> bool {
        self.rows.iter().any(|r| r.verdict.is_regression())
    }

    /// How many rows have `verdict`.
    pub fn count(&self, verdict: Verdict) -> usize {
        self.rows.iter().filter(|r| r.verdict == verdict).count()
    }

    /// A plain-text table, one job per line, and a closing count.
    pub fn render_table(&self) -> String {
        let header = [
            "env",
            "algo",
            "seed",
            "baseline",
            "ours",
            "diff",
            "lowest ok",
            "verdict",
        ];
        let mut lines: Vec<Vec<String>> = vec![header.iter().map(|s| s.to_string()).collect()];
        for r in &self.rows {
            let mut verdict = r.verdict.to_string();
            if let Some(e) = &r.error {
                verdict.push_str(&format!(" ({e})"));
            }
            lines.push(vec![
                r.env.clone(),
                r.algo.clone(),
                r.seed.to_string(),
                opt(r.baseline),
                opt(r.ours),
                r.diff.map_or("—".to_string(), |d| format!("{d:+.3}")),
                opt(r.lowest_ok),
                verdict,
            ]);
        }
        let mut out = align(&lines, 2..=6);
        out.push_str(&format!(
            "\n{} jobs: {} ok, {} {}, {} missing, {} failed, {} new (not in baseline); {}: {}\n",
            self.rows.len(),
            self.count(Verdict::Ok),
            self.count(Verdict::Regressed) + self.count(Verdict::Differs),
            if self.exact { "DIFFERS" } else { "REGRESSED" },
            self.count(Verdict::Missing),
            self.count(Verdict::Failed),
            self.count(Verdict::New),
            if self.exact {
                "exact: the same test mean bit for bit".to_string()
            } else {
                format!(
                    "tolerance max({}, {}·|baseline|)",
                    self.abs_tol, self.rel_tol
                )
            },
            if self.regressed() { "FAIL" } else { "pass" }
        ));
        out
    }

    /// The report as pretty JSON (with `regressed` at the top level).
    pub fn to_json(&self) -> String {
        #[derive(Serialize)]
        struct Out<'a> {
            regressed: bool,
            #[serde(flatten)]
            report: &'a CheckReport,
        }
        let out = Out {
            regressed: self.regressed(),
            report: self,
        };
        // Strings and numbers always serialise (non-finite floats become null).
        let mut s = serde_json::to_string_pretty(&out).expect("check report serialises");
        s.push('\n');
        s
    }
}
