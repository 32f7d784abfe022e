//! The one serialisable table every exporter reads: Table 2's layout (environments as
//! rows, algorithms as columns) with per-cell statistics over seeds and test episodes,
//! the cross-env aggregates of normalised scores and the probabilities of improvement.

use super::intervals::{self, Intervals, Method};
use super::learning::Learning;
use super::normalize::{NormEntry, Normalization};
use super::paper::{paper_row, stated_order, PaperRow};
use super::stats::{self, Bootstrap, Estimate, Interval};
use crate::results::{Failure, JobEntry, JobStatus};
use serde::{Deserialize, Serialize};

/// Rows in the paper's order (its Figs. 3-7); other envs follow, sorted.
pub(crate) const ENV_ORDER: [&str; 5] = super::paper::FIGURE_ORDER;

/// Points of each performance profile.
pub const PROFILE_POINTS: usize = 101;

/// An algorithm's kind: what the report compares by, whatever the column is named (the
/// agent's own kind type, so that a new agent is a column with nothing written here).
pub use crate::agent::AgentKind as Kind;

/// One column: an algorithm as the experiment file names it, and its kind.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Column {
    /// Algorithm name (the results folder's second level).
    pub name: String,
    /// Its kind, when the result files record it (see `results::scan`).
    pub kind: Option<Kind>,
}

/// The report table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// Columns ordered by kind (abq, bdq, ddpg, td3, unknown), then by name.
    pub algos: Vec<Column>,
    /// The column pairs compared in every row: by default every (ABQ-kind, BDQ-kind)
    /// pair in column order, or the pairs `report --pair X:Y` names (the field keeps its
    /// name so that JSON readers do not change).
    pub abq_vs_bdq: Vec<[String; 2]>,
    /// One row per environment, in the paper's order, then others sorted.
    pub rows: Vec<EnvRow>,
    /// Cross-env aggregates of normalised scores.
    pub aggregate: Aggregate,
    /// P(X > Y) for every pair of columns, ABQ-kind vs BDQ-kind pairs first.
    pub improvement: Vec<Improvement>,
    /// Which intervals (calibrated by default, or rliable's percentile bootstrap).
    #[serde(default)]
    pub intervals: Method,
    /// The bootstrap settings (rliable's intervals, the calibrated cell mean's
    /// bootstrap-t part, the performance profiles).
    pub bootstrap: Bootstrap,
    /// Every failed job, with its reason.
    pub failed: Vec<Failure>,
    /// Every job folder with neither summary nor failure.
    pub unfinished: Vec<JobRef>,
    /// How early each cell's training return rises (filled by `report` from the
    /// training curves; empty from [`build_table`], which reads test returns only).
    #[serde(default)]
    pub learning: Learning,
    /// Per compared pair, the normalised difference on each env by its action dimensions
    /// and the slope against log2(dims) (the paper's thesis that ABQ's lead grows with the
    /// action space).
    #[serde(default)]
    pub dims: Vec<super::dims::DimsTrend>,
}

/// One job, by name.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct JobRef {
    /// Env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// Seed.
    pub seed: u64,
}

/// One environment's row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvRow {
    /// Env id.
    pub env: String,
    /// One cell per entry of `Table::algos`, same order.
    pub cells: Vec<Cell>,
    /// (ABQ − BDQ) / |BDQ| · 100 of the cell means, one per pair of `Table::abq_vs_bdq`.
    pub abq_vs_bdq_percent: Vec<Option<f64>>,
    /// ABQ − BDQ and P(ABQ > BDQ) on this env with their intervals, one per pair of
    /// `Table::abq_vs_bdq` (`None` where either has no finished seed).
    #[serde(default)]
    pub abq_vs_bdq_estimates: Vec<Option<PairOnEnv>>,
    /// Random-policy and reference scores of this env, if the normalisation has them.
    pub normalization: Option<NormEntry>,
    /// The paper's published numbers for this env, if it has any.
    pub paper: Option<PaperRow>,
    /// The paper's (ABQ − BDQ) / |BDQ| · 100.
    pub paper_abq_vs_bdq_percent: Option<f64>,
    /// Every pair of our columns whose kinds the paper's row has, ordered as the paper's
    /// values order them, with our difference; on an env without a Table 2 row, the pairs
    /// of the order the paper states in words ([`super::paper::stated_order`]); else empty.
    #[serde(default)]
    pub paper_order: Vec<PaperOrder>,
}

/// Two of our columns in the order the paper's Table 2 (or its text) puts their kinds on
/// one env, and the difference of our cells in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperOrder {
    /// The column whose kind the paper has ahead (the larger published return).
    pub ahead: String,
    /// The column whose kind the paper has behind.
    pub behind: String,
    /// The paper's published difference, ahead − behind (0 or more); `None` where the
    /// paper states the order in words only.
    pub paper_difference: Option<f64>,
    /// Ours, ahead − behind, with its interval (the report's method over the test
    /// returns); `None` without a finished seed on a side.
    pub ours: Option<Estimate>,
    /// The one-sided 95% upper bound of ours (Welch over per-seed means): ahead is not
    /// ahead by more than this. `None` below two seeds a side.
    #[serde(default)]
    pub upper95: Option<f64>,
}

/// What our cells say about one pair of the paper's ordering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OrderVerdict {
    /// Our interval of ahead − behind lies above 0.
    Supported,
    /// Our interval lies below 0: the order is the other way round.
    Reversed,
    /// Our interval contains 0: undecided.
    #[serde(alias = "cannot_tell")]
    Undecided,
    /// A side has one seed (no interval); our means are in the paper's order.
    OneSeedSameOrder,
    /// A side has one seed; our means are in the other order.
    OneSeedReversed,
}

impl PaperOrder {
    /// The verdict, when both sides have a finished seed.
    pub fn verdict(&self) -> Option<OrderVerdict> {
        let ours = self.ours?;
        Some(match ours.ci95 {
            Some([lo, _]) if lo > 0.0 => OrderVerdict::Supported,
            Some([_, hi]) if hi < 0.0 => OrderVerdict::Reversed,
            Some(_) => OrderVerdict::Undecided,
            None if ours.value > 0.0 => OrderVerdict::OneSeedSameOrder,
            None => OrderVerdict::OneSeedReversed,
        })
    }

    /// Whether the paper's difference lies inside our interval (`None` without either).
    pub fn paper_gap_inside(&self) -> Option<bool> {
        let [lo, hi] = self.ours?.ci95?;
        Some((lo..=hi).contains(&self.paper_difference?))
    }

    /// The equivalence reading: whether our one-sided 95% upper bound lies below the
    /// paper's gap, i.e. "ahead is not ahead by as much as the paper says" is a test at
    /// level 5% (`None` without a bound or a published gap, or for a gap of 0).
    pub fn paper_gap_excluded(&self) -> Option<bool> {
        let gap = self.paper_difference.filter(|g| *g > 0.0)?;
        Some(self.upper95? < gap)
    }
}

impl OrderVerdict {
    /// As the report prints it.
    pub fn label(self) -> &'static str {
        match self {
            OrderVerdict::Supported => "supported",
            OrderVerdict::Reversed => "reversed",
            OrderVerdict::Undecided => "undecided",
            OrderVerdict::OneSeedSameOrder => "one seed: same order",
            OrderVerdict::OneSeedReversed => "one seed: reversed",
        }
    }
}

/// An ABQ-kind column against a BDQ-kind one on one env.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairOnEnv {
    /// Difference of the cell means (ABQ − BDQ) with its 95% interval (seeds × test
    /// episodes of each side resampled independently; with two or more seeds a side).
    pub difference: Estimate,
    /// P(ABQ > BDQ) on this env: that a seed of ABQ scores above a seed of BDQ, with its
    /// interval.
    pub probability: Estimate,
    /// The one-sided 95% upper bound of `difference` (Welch): ABQ is not ahead by more.
    #[serde(default)]
    pub upper95: Option<f64>,
    /// Seeds a side (ABQ, BDQ): with 3 v 3 only 20 splits exist, which bounds what any
    /// rank statement of P can say.
    #[serde(default)]
    pub seeds: [usize; 2],
}

/// One (env, algorithm) cell: statistics over the seeds that finished.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Algorithm name.
    pub algo: String,
    /// Seeds that finished.
    pub seeds: Vec<u64>,
    /// Test mean of each finished seed (same order as `seeds`).
    pub seed_means: Vec<f64>,
    /// Test episodes over all finished seeds.
    pub test_episodes: usize,
    /// Mean of `seed_means`.
    pub mean: Option<f64>,
    /// Sample standard deviation (n − 1) of `seed_means`; with two or more seeds.
    pub std: Option<f64>,
    /// 95% interval of `mean` (the table's method, see `Intervals::cell`); with two or
    /// more seeds.
    pub ci95: Option<Interval>,
    /// IQM of all test episodes of the finished seeds.
    pub iqm: Option<f64>,
    /// 95% interval of `iqm`, from the same resamples as `ci95`.
    pub iqm_ci95: Option<Interval>,
    /// Jobs of this cell that failed.
    pub failed: usize,
    /// Jobs of this cell that have not finished.
    pub unfinished: usize,
    /// 1 for the best mean of the row, 2 for the second (ties share a rank).
    pub rank: Option<usize>,
}

/// What a cell shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CellState {
    /// At least one seed finished: a number.
    Value(f64),
    /// No seed finished and at least one failed.
    Failed,
    /// No seed finished, none failed (unfinished or never run).
    Missing,
}

/// Normalised scores aggregated over envs, one entry per column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Aggregate {
    /// The envs aggregated over: each has random and reference scores and a finished
    /// run of every column.
    pub envs: Vec<String>,
    /// Envs of the table left out, and why.
    pub excluded: Vec<Excluded>,
    /// Thresholds of the performance profiles (normalised score).
    pub profile_taus: Vec<f64>,
    /// One per column, same order as `Table::algos`; empty without envs.
    pub algos: Vec<AlgoAggregate>,
}

/// An env left out of the aggregates.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Excluded {
    /// Env id.
    pub env: String,
    /// Why.
    pub reason: String,
}

/// One column's aggregate statistics, with intervals by the table's method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgoAggregate {
    /// Algorithm name.
    pub algo: String,
    /// Normalised test mean of each finished seed, per env of `Aggregate::envs`.
    pub scores: Vec<Vec<f64>>,
    /// IQM over all runs of all envs.
    pub iqm: Estimate,
    /// Mean over envs of the per-env mean.
    pub mean: Estimate,
    /// Median over envs of the per-env mean.
    pub median: Estimate,
    /// Mean of max(0, 1 − score) over all runs.
    pub optimality_gap: Estimate,
    /// Fraction of runs above each of `Aggregate::profile_taus`.
    pub profile: Vec<f64>,
    /// 95% interval of each point of `profile` (none with one run per env).
    pub profile_ci95: Option<Vec<Interval>>,
}

/// P(X > Y): the probability that a run of X scores above a run of Y on the same env,
/// averaged over envs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Improvement {
    /// Algorithm X.
    pub x: String,
    /// Algorithm Y.
    pub y: String,
    /// The envs where both have a finished run (the test means compared as they are:
    /// P(X > Y) does not depend on the scale, so no normalisation is needed).
    pub envs: Vec<String>,
    /// P(X > Y) with its interval.
    pub probability: Estimate,
}

impl Cell {
    /// What the cell shows.
    pub fn state(&self) -> CellState {
        match self.mean {
            Some(m) => CellState::Value(m),
            None if self.failed > 0 => CellState::Failed,
            None => CellState::Missing,
        }
    }

    /// What did not finish: "1 failed, 2 unfinished" beside a value, "2 unfinished" beside
    /// "failed" or "—"; `None` when every job of the cell finished.
    pub fn note(&self) -> Option<String> {
        let mut parts = Vec::new();
        if self.failed > 0 && self.mean.is_some() {
            parts.push(format!("{} failed", self.failed));
        }
        if self.unfinished > 0 {
            parts.push(format!("{} unfinished", self.unfinished));
        }
        (!parts.is_empty()).then(|| parts.join(", "))
    }
}

impl Table {
    /// The row of `env`.
    pub fn row(&self, env: &str) -> Option<&EnvRow> {
        self.rows.iter().find(|r| r.env == env)
    }

    /// The same table without the paper's numbers.
    pub fn without_paper(mut self) -> Table {
        for row in &mut self.rows {
            row.paper = None;
            row.paper_abq_vs_bdq_percent = None;
            row.paper_order.clear();
        }
        self
    }

    /// The cell of (`env`, `algo`).
    pub fn cell(&self, env: &str, algo: &str) -> Option<&Cell> {
        let i = self.algos.iter().position(|c| c.name == algo)?;
        self.row(env)?.cells.get(i)
    }

    /// The aggregate of `algo`.
    pub fn aggregate_of(&self, algo: &str) -> Option<&AlgoAggregate> {
        self.aggregate.algos.iter().find(|a| a.algo == algo)
    }

    /// P(`x` > `y`), in either order of the pair (the other order is 1 − P).
    pub fn improvement_of(&self, x: &str, y: &str) -> Option<Estimate> {
        self.improvement.iter().find_map(|i| {
            if i.x == x && i.y == y {
                Some(i.probability)
            } else if i.x == y && i.y == x {
                let p = i.probability;
                Some(Estimate {
                    value: 1.0 - p.value,
                    ci95: p.ci95.map(|[lo, hi]| [1.0 - hi, 1.0 - lo]),
                })
            } else {
                None
            }
        })
    }

    /// Names of the columns.
    pub fn algo_names(&self) -> Vec<&str> {
        self.algos.iter().map(|c| c.name.as_str()).collect()
    }
}

fn order_key<'a>(name: &'a str, order: &[&str]) -> (usize, &'a str) {
    let pos = order
        .iter()
        .position(|o| o.eq_ignore_ascii_case(name))
        .unwrap_or(order.len());
    (pos, name)
}

pub(crate) fn sorted_names<'a>(
    names: impl Iterator<Item = &'a str>,
    order: &[&str],
) -> Vec<String> {
    let mut v: Vec<&str> = names.collect();
    v.sort_by(|a, b| order_key(a, order).cmp(&order_key(b, order)));
    v.dedup();
    v.into_iter().map(str::to_string).collect()
}

/// The columns of `jobs`: each algorithm with the kind its jobs record (the first one
/// found), ordered by kind (unknown last), then name.
pub(crate) fn columns(jobs: &[JobEntry]) -> Vec<Column> {
    let mut cols: Vec<Column> = Vec::new();
    for j in jobs {
        let kind = j.kind;
        match cols.iter_mut().find(|c| c.name == j.algo) {
            Some(c) => c.kind = c.kind.or(kind),
            None => cols.push(Column {
                name: j.algo.clone(),
                kind,
            }),
        }
    }
    cols.sort_by(|a, b| {
        let key = |c: &Column| {
            (
                c.kind.map_or(Kind::ALL.len(), |k| k as usize),
                c.name.clone(),
            )
        };
        key(a).cmp(&key(b))
    });
    cols
}

/// Competition ranks (1 = best) of the finite values; only ranks 1 and 2 are kept.
pub(crate) fn top_two_ranks(values: &[Option<f64>]) -> Vec<Option<usize>> {
    values
        .iter()
        .map(|v| {
            let v = v.filter(|x| x.is_finite())?;
            let better = values
                .iter()
                .filter(|o| o.is_some_and(|o| o.is_finite() && o > v))
                .count();
            (better < 2).then_some(better + 1)
        })
        .collect()
}

/// (ABQ − BDQ) / |BDQ| · 100; `None` if BDQ is 0 or either is not finite.
pub fn abq_vs_bdq_percent(abq: f64, bdq: f64) -> Option<f64> {
    let p = (abq - bdq) / bdq.abs() * 100.0;
    (bdq != 0.0 && p.is_finite()).then_some(p)
}

/// The finished seeds of one (env, algo): (seed, test returns).
fn finished<'a>(jobs: &'a [JobEntry], env: &str, algo: &str) -> Vec<(u64, &'a [f64])> {
    jobs.iter()
        .filter(|j| j.env == env && j.algo == algo)
        .filter_map(|j| match &j.status {
            JobStatus::Done(s) => Some((j.seed, s.test_returns.as_slice())),
            _ => None,
        })
        .collect()
}

/// The test returns of each finished seed of one (env, algo).
fn finished_returns<'a>(jobs: &'a [JobEntry], env: &str, algo: &str) -> Vec<&'a [f64]> {
    finished(jobs, env, algo)
        .into_iter()
        .map(|(_, r)| r)
        .collect()
}

fn cell(jobs: &[JobEntry], env: &str, algo: &str, iv: &Intervals) -> Cell {
    let done = finished(jobs, env, algo);
    let (mut failed, mut unfinished) = (0, 0);
    for j in jobs.iter().filter(|j| j.env == env && j.algo == algo) {
        match &j.status {
            JobStatus::Failed(_) => failed += 1,
            JobStatus::Unfinished => unfinished += 1,
            JobStatus::Done(_) => {}
        }
    }
    let returns: Vec<&[f64]> = done.iter().map(|(_, r)| *r).collect();
    let s = stats::cell_stats(&returns, iv);
    Cell {
        algo: algo.to_string(),
        seeds: done.iter().map(|(seed, _)| *seed).collect(),
        test_episodes: returns.iter().map(|r| r.len()).sum(),
        mean: s.as_ref().map(|s| s.mean),
        std: s.as_ref().and_then(|s| s.std),
        ci95: s.as_ref().and_then(|s| s.mean_ci95),
        iqm: s.as_ref().map(|s| s.iqm),
        iqm_ci95: s.as_ref().and_then(|s| s.iqm_ci95),
        seed_means: s.map(|s| s.seed_means).unwrap_or_default(),
        failed,
        unfinished,
        rank: None,
    }
}

/// [`PairOnEnv`] of columns `a` and `b` on `env`, from their finished seeds.
fn pair_on_env(
    jobs: &[JobEntry],
    env: &str,
    a: &str,
    b: &str,
    iv: &Intervals,
) -> Option<PairOnEnv> {
    let returns = |algo| finished_returns(jobs, env, algo);
    pair_of_seeds(&returns(a), &returns(b), iv)
}

/// [`PairOnEnv`] of two sides' seeds (each seed: its values, e.g. test-episode returns);
/// `None` without a seed on either side.
pub(crate) fn pair_of_seeds(x: &[&[f64]], y: &[&[f64]], iv: &Intervals) -> Option<PairOnEnv> {
    let difference = iv.difference(x, y)?;
    let seed_means = |r: &[&[f64]]| vec![r.iter().map(|s| stats::mean(s)).collect::<Vec<f64>>()];
    Some(PairOnEnv {
        difference,
        probability: iv.improvement(&seed_means(x), &seed_means(y)),
        upper95: intervals::upper_bound(x, y),
        seeds: [x.len(), y.len()],
    })
}

/// [`PaperOrder`] of every pair of `algos` (two different kinds) that the paper orders on
/// `env`, in column order: by the values of its Table 2 row `paper`, or else by the order
/// its text states ([`stated_order`]).
fn paper_order(
    jobs: &[JobEntry],
    env: &str,
    algos: &[Column],
    paper: Option<&PaperRow>,
    iv: &Intervals,
) -> Vec<PaperOrder> {
    let stated = stated_order(env).map_or(&[][..], |(_, pairs)| pairs);
    // Whether `a` is ahead of `b`, and the published gap, if the paper orders their kinds.
    let ordered = |a: &Column, b: &Column| -> Option<(bool, Option<f64>)> {
        let (ka, kb) = (a.kind?, b.kind?);
        if ka == kb {
            return None;
        }
        match paper {
            Some(p) => {
                let (pa, pb) = (p.value(ka.name())?, p.value(kb.name())?);
                Some((pa >= pb, Some((pa - pb).abs())))
            }
            None if stated.contains(&(ka, kb)) => Some((true, None)),
            None if stated.contains(&(kb, ka)) => Some((false, None)),
            None => None,
        }
    };
    let returns = |algo: &str| finished_returns(jobs, env, algo);
    let mut out = Vec::new();
    for (i, a) in algos.iter().enumerate() {
        for b in &algos[i + 1..] {
            let Some((a_ahead, gap)) = ordered(a, b) else {
                continue;
            };
            let (ahead, behind) = if a_ahead { (a, b) } else { (b, a) };
            let (x, y) = (returns(&ahead.name), returns(&behind.name));
            out.push(PaperOrder {
                ahead: ahead.name.clone(),
                behind: behind.name.clone(),
                paper_difference: gap,
                ours: iv.difference(&x, &y),
                upper95: intervals::upper_bound(&x, &y),
            });
        }
    }
    out
}

fn percent_of(abq: Option<f64>, bdq: Option<f64>) -> Option<f64> {
    abq_vs_bdq_percent(abq?, bdq?)
}

/// Whether kwargs are the env's defaults (null or an empty map).
fn default_kwargs(v: &serde_json::Value) -> bool {
    v.is_null() || v.as_object().is_some_and(|o| o.is_empty())
}

/// `n` evenly spaced points from `lo` to `hi`.
pub(crate) fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

/// Across envs: the normalised scores of every env that can be aggregated (see
/// [`why_excluded`]), with their rliable aggregates and performance profiles.
fn aggregate(jobs: &[JobEntry], algos: &[Column], rows: &[EnvRow], iv: &Intervals) -> Aggregate {
    let mut envs = Vec::new();
    let mut excluded = Vec::new();
    for row in rows {
        match why_excluded(jobs, row) {
            Some(reason) => excluded.push(Excluded {
                env: row.env.clone(),
                reason,
            }),
            None => envs.push(row),
        }
    }
    // scores[algo][env][seed]: each seed's normalised test mean.
    let scores: Vec<Vec<Vec<f64>>> = (0..algos.len())
        .map(|i| {
            envs.iter()
                .map(|row| {
                    let norm = row.normalization.as_ref();
                    row.cells[i]
                        .seed_means
                        .iter()
                        .filter_map(|m| norm.and_then(|n| n.normalize(*m)))
                        .collect()
                })
                .collect()
        })
        .collect();
    if envs.is_empty() {
        return Aggregate {
            envs: Vec::new(),
            excluded,
            profile_taus: Vec::new(),
            algos: Vec::new(),
        };
    }
    let all = scores.iter().flatten().flatten().copied();
    let (lo, hi) = all
        .filter(|s| s.is_finite())
        .fold((0.0f64, 1.0f64), |(lo, hi), s| (lo.min(s), hi.max(s)));
    let profile_taus = linspace(lo, hi, PROFILE_POINTS);
    let algos = algos
        .iter()
        .zip(scores)
        .map(|(col, s)| algo_aggregate(&col.name, s, &profile_taus, iv))
        .collect();
    Aggregate {
        envs: envs.iter().map(|r| r.env.clone()).collect(),
        excluded,
        profile_taus,
        algos,
    }
}

/// Why an env's row cannot join the aggregate, if it cannot: no normalisation, env
/// kwargs other than the defaults the normalisation is for, or an algorithm without a
/// finished run.
fn why_excluded(jobs: &[JobEntry], row: &EnvRow) -> Option<String> {
    let Some(norm) = &row.normalization else {
        return Some("no random-policy score in the normalisation file".into());
    };
    if norm.reference.is_none() {
        return Some("no reference score in the normalisation file".into());
    }
    if jobs
        .iter()
        .any(|j| j.env == row.env && !default_kwargs(&j.env_kwargs))
    {
        return Some("non-default env kwargs (the normalisation is for the defaults)".into());
    }
    let missing: Vec<&str> = row
        .cells
        .iter()
        .filter(|c| c.seeds.is_empty())
        .map(|c| c.algo.as_str())
        .collect();
    (!missing.is_empty()).then(|| format!("no finished run of {}", missing.join(", ")))
}

/// One algorithm's aggregates over its normalised `scores[env][seed]`: the intervals by
/// the table's method, the profile's by the stratified percentile bootstrap (only when
/// some env has two or more seeds).
fn algo_aggregate(
    algo: &str,
    scores: Vec<Vec<f64>>,
    profile_taus: &[f64],
    iv: &Intervals,
) -> AlgoAggregate {
    let bootstrap = &iv.bootstrap;
    let s = scores;
    let varies = s.iter().any(|t| t.len() >= 2);
    let profile_ci95 =
        varies.then(|| bootstrap.stratified(&s, |t| stats::performance_profile(t, profile_taus)));
    let [iqm, median, optimality_gap] = iv.aggregates(&s);
    AlgoAggregate {
        algo: algo.to_string(),
        iqm,
        mean: iv.aggregate_mean(&s),
        median,
        optimality_gap,
        profile: stats::performance_profile(&s, profile_taus),
        profile_ci95,
        scores: s,
    }
}

/// Column index pairs for P(X > Y): ABQ-kind vs BDQ-kind first, then every other pair
/// in column order.
fn improvement_pairs(algos: &[Column]) -> Vec<(usize, usize)> {
    let mut first = Vec::new();
    let mut rest = Vec::new();
    for i in 0..algos.len() {
        for j in i + 1..algos.len() {
            if algos[i].kind == Some(Kind::Abq) && algos[j].kind == Some(Kind::Bdq) {
                first.push((i, j));
            } else {
                rest.push((i, j));
            }
        }
    }
    first.extend(rest);
    first
}

fn improvements(algos: &[Column], rows: &[EnvRow], iv: &Intervals) -> Vec<Improvement> {
    improvement_pairs(algos)
        .into_iter()
        .filter_map(|(i, j)| {
            let shared: Vec<&EnvRow> = rows
                .iter()
                .filter(|r| !r.cells[i].seeds.is_empty() && !r.cells[j].seeds.is_empty())
                .collect();
            if shared.is_empty() {
                return None;
            }
            let x: Vec<Vec<f64>> = shared
                .iter()
                .map(|r| r.cells[i].seed_means.clone())
                .collect();
            let y: Vec<Vec<f64>> = shared
                .iter()
                .map(|r| r.cells[j].seed_means.clone())
                .collect();
            Some(Improvement {
                x: algos[i].name.clone(),
                y: algos[j].name.clone(),
                envs: shared.iter().map(|r| r.env.clone()).collect(),
                probability: iv.improvement(&x, &y),
            })
        })
        .collect()
}

/// Builds the table from scanned jobs: per cell the mean over finished seeds of each
/// seed's test mean, its spread, the IQM of the test episodes and their intervals, the
/// best two per row ranked; the aggregates over the envs `normalization` covers; P(X > Y)
/// for every pair. Intervals: the calibrated ones, [`Bootstrap::default`].
pub fn build_table(jobs: &[JobEntry], normalization: &Normalization) -> Table {
    build_table_with(jobs, normalization, &Intervals::default())
}

/// [`build_table`] with the intervals of `iv`.
pub fn build_table_with(jobs: &[JobEntry], normalization: &Normalization, iv: &Intervals) -> Table {
    build_table_of(jobs, normalization, iv, None)
}

/// [`build_table_with`] comparing the column pairs `pairs` (by name, each X against Y)
/// in every row instead of every ABQ-kind column against every BDQ-kind one. A name
/// that is not a column is the caller's to refuse (`report` does, naming the columns).
pub fn build_table_of(
    jobs: &[JobEntry],
    normalization: &Normalization,
    iv: &Intervals,
    pairs: Option<&[[String; 2]]>,
) -> Table {
    let bootstrap = iv.bootstrap;
    let envs = sorted_names(jobs.iter().map(|j| j.env.as_str()), &ENV_ORDER);
    let algos = columns(jobs);
    let abq_vs_bdq: Vec<[String; 2]> = match pairs {
        Some(p) => p.to_vec(),
        None => algos
            .iter()
            .filter(|a| a.kind == Some(Kind::Abq))
            .flat_map(|a| {
                algos
                    .iter()
                    .filter(|b| b.kind == Some(Kind::Bdq))
                    .map(|b| [a.name.clone(), b.name.clone()])
            })
            .collect(),
    };
    let rows: Vec<EnvRow> = envs
        .iter()
        .map(|env| {
            let mut cells: Vec<Cell> = algos.iter().map(|a| cell(jobs, env, &a.name, iv)).collect();
            let ranks = top_two_ranks(&cells.iter().map(|c| c.mean).collect::<Vec<_>>());
            for (c, r) in cells.iter_mut().zip(ranks) {
                c.rank = r;
            }
            let mean_of = |name: &str| cells.iter().find(|c| c.algo == name).and_then(|c| c.mean);
            let abq_vs_bdq_percent = abq_vs_bdq
                .iter()
                .map(|[a, b]| percent_of(mean_of(a), mean_of(b)))
                .collect();
            let abq_vs_bdq_estimates = abq_vs_bdq
                .iter()
                .map(|[a, b]| pair_on_env(jobs, env, a, b, iv))
                .collect();
            let paper = paper_row(env);
            let paper_abq_vs_bdq_percent = paper
                .as_ref()
                .and_then(|p| percent_of(p.value("abq"), p.value("bdq")));
            let paper_order = paper_order(jobs, env, &algos, paper.as_ref(), iv);
            EnvRow {
                env: env.clone(),
                cells,
                abq_vs_bdq_percent,
                abq_vs_bdq_estimates,
                normalization: normalization.get(env).cloned(),
                paper,
                paper_abq_vs_bdq_percent,
                paper_order,
            }
        })
        .collect();
    let aggregate = aggregate(jobs, &algos, &rows, iv);
    let improvement = improvements(&algos, &rows, iv);
    let failed = jobs
        .iter()
        .filter_map(|j| match &j.status {
            JobStatus::Failed(f) => Some(f.clone()),
            _ => None,
        })
        .collect();
    let unfinished = jobs
        .iter()
        .filter(|j| matches!(j.status, JobStatus::Unfinished))
        .map(|j| JobRef {
            env: j.env.clone(),
            algo: j.algo.clone(),
            seed: j.seed,
        })
        .collect();
    let mut table = Table {
        algos,
        abq_vs_bdq,
        rows,
        aggregate,
        improvement,
        intervals: iv.method,
        bootstrap,
        failed,
        unfinished,
        learning: Learning::default(),
        dims: Vec::new(),
    };
    let excluded: Vec<(String, String)> = table
        .aggregate
        .excluded
        .iter()
        .map(|e| (e.env.clone(), e.reason.clone()))
        .collect();
    table.dims = super::dims::dims_trends(&table, &excluded);
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_best_two_and_share_ties() {
        let r = top_two_ranks(&[Some(1.0), Some(3.0), None, Some(2.0), Some(f64::NAN)]);
        assert_eq!(r, vec![None, Some(1), None, Some(2), None]);
        let r = top_two_ranks(&[Some(3.0), Some(3.0), Some(1.0)]);
        assert_eq!(r, vec![Some(1), Some(1), None]);
    }

    #[test]
    fn the_papers_percentages() {
        let p = |a, b| abq_vs_bdq_percent(a, b).unwrap().round();
        assert_eq!(p(7476.495, 7225.685), 3.0);
        assert_eq!(p(2616.607, 964.881), 171.0);
        assert_eq!(p(415.080, 225.523), 84.0);
        assert_eq!(abq_vs_bdq_percent(1.0, 0.0), None);
        // A negative BDQ return: a higher ABQ is a positive difference.
        assert_eq!(abq_vs_bdq_percent(-100.0, -200.0), Some(50.0));
    }

    #[test]
    fn kinds_parse_and_order() {
        assert_eq!(Kind::parse("TD3"), Some(Kind::Td3));
        assert_eq!(Kind::parse("sac"), Some(Kind::Sac));
        assert_eq!(Kind::parse("ppo"), None);
        assert!(Kind::Abq < Kind::Bdq && Kind::Ddpg < Kind::Td3);
        assert_eq!(linspace(0.0, 1.0, 3), [0.0, 0.5, 1.0]);
    }
}
