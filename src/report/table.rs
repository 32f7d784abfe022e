//! The one serialisable table every exporter reads: Table 2's layout, environments as
//! rows and algorithms as columns, with statistics over seeds.

use super::paper::{paper_row, PaperRow, PAPER_ALGOS};
use crate::results::{mean_std, Failure, JobEntry, JobStatus};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

/// Rows in the paper's order (its Figs. 3-7); other envs follow, sorted.
pub(crate) const ENV_ORDER: [&str; 5] = [
    "Pendulum-v1",
    "BipedalWalker-v3",
    "HalfCheetah-v4",
    "Ant-v4",
    "Humanoid-v4",
];

/// Resamples of the percentile bootstrap.
pub const BOOTSTRAP_RESAMPLES: usize = 10_000;
/// Seed of the bootstrap's ChaCha RNG: the same results always give the same interval.
pub const BOOTSTRAP_SEED: u64 = 0x0AB0_B007;

/// The report table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// Column order: abq, bdq, ddpg, td3, then others sorted.
    pub algos: Vec<String>,
    /// One row per environment, in the paper's order, then others sorted.
    pub rows: Vec<EnvRow>,
    /// Every failed job, with its reason.
    pub failed: Vec<Failure>,
    /// Every job folder with neither summary nor failure.
    pub unfinished: Vec<JobRef>,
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
    /// (ABQ − BDQ) / |BDQ| · 100 of the cell means, when both exist.
    pub abq_vs_bdq_percent: Option<f64>,
    /// The paper's published numbers for this env, if it has any.
    pub paper: Option<PaperRow>,
    /// The same difference from the paper's numbers.
    pub paper_abq_vs_bdq_percent: Option<f64>,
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
    /// Mean of `seed_means`.
    pub mean: Option<f64>,
    /// Sample standard deviation (n − 1) of `seed_means`; with two or more seeds.
    pub std: Option<f64>,
    /// 95% percentile-bootstrap interval of the mean over seeds; with two or more seeds.
    pub ci95: Option<[f64; 2]>,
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
        }
        self
    }

    /// The cell of (`env`, `algo`).
    pub fn cell(&self, env: &str, algo: &str) -> Option<&Cell> {
        self.row(env)?.cells.iter().find(|c| c.algo == algo)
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

fn sample_std(x: &[f64]) -> f64 {
    let (mean, _) = mean_std(x);
    let ss: f64 = x.iter().map(|v| (v - mean) * (v - mean)).sum();
    (ss / (x.len() as f64 - 1.0)).sqrt()
}

/// 95% percentile-bootstrap interval of the mean of `x` (resampling `x` with
/// replacement); `None` for fewer than two values. Deterministic for a given `seed`.
pub fn bootstrap_ci95(x: &[f64], resamples: usize, seed: u64) -> Option<[f64; 2]> {
    if x.len() < 2 || resamples == 0 {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = x.len();
    let mut means: Vec<f64> = (0..resamples)
        .map(|_| (0..n).map(|_| x[rng.gen_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(|a, b| a.partial_cmp(b).unwrap_or(Ordering::Equal));
    let q = |p: f64| {
        let pos = p * (means.len() - 1) as f64;
        let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
        means[lo] + (means[hi] - means[lo]) * (pos - lo as f64)
    };
    Some([q(0.025), q(0.975)])
}

fn cell(jobs: &[&JobEntry], algo: &str) -> Cell {
    let mut seeds = Vec::new();
    let mut seed_means = Vec::new();
    let (mut failed, mut unfinished) = (0, 0);
    for j in jobs.iter().filter(|j| j.algo == algo) {
        match &j.status {
            JobStatus::Done(s) => {
                seeds.push(j.seed);
                seed_means.push(s.test_mean);
            }
            JobStatus::Failed(_) => failed += 1,
            JobStatus::Unfinished => unfinished += 1,
        }
    }
    let mean = (!seed_means.is_empty()).then(|| mean_std(&seed_means).0);
    let several = seed_means.len() >= 2;
    Cell {
        algo: algo.to_string(),
        std: several.then(|| sample_std(&seed_means)),
        ci95: bootstrap_ci95(&seed_means, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED),
        seeds,
        seed_means,
        mean,
        failed,
        unfinished,
        rank: None,
    }
}

fn percent_of(abq: Option<f64>, bdq: Option<f64>) -> Option<f64> {
    abq_vs_bdq_percent(abq?, bdq?)
}

/// Builds Table 2 from scanned jobs: per cell the mean over finished seeds of each
/// seed's test mean, its spread over seeds, and the best two per row ranked.
pub fn build_table(jobs: &[JobEntry]) -> Table {
    let envs = sorted_names(jobs.iter().map(|j| j.env.as_str()), &ENV_ORDER);
    let algos = sorted_names(jobs.iter().map(|j| j.algo.as_str()), &PAPER_ALGOS);
    let rows = envs
        .iter()
        .map(|env| {
            let env_jobs: Vec<&JobEntry> = jobs.iter().filter(|j| &j.env == env).collect();
            let mut cells: Vec<Cell> = algos.iter().map(|a| cell(&env_jobs, a)).collect();
            let ranks = top_two_ranks(&cells.iter().map(|c| c.mean).collect::<Vec<_>>());
            for (c, r) in cells.iter_mut().zip(ranks) {
                c.rank = r;
            }
            let mean_of = |name: &str| {
                cells
                    .iter()
                    .find(|c| c.algo.eq_ignore_ascii_case(name))
                    .and_then(|c| c.mean)
            };
            let abq_vs_bdq_percent = percent_of(mean_of("abq"), mean_of("bdq"));
            let paper = paper_row(env);
            let paper_abq_vs_bdq_percent = paper
                .as_ref()
                .and_then(|p| percent_of(p.value("abq"), p.value("bdq")));
            EnvRow {
                env: env.clone(),
                cells,
                abq_vs_bdq_percent,
                paper,
                paper_abq_vs_bdq_percent,
            }
        })
        .collect();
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
    Table {
        algos,
        rows,
        failed,
        unfinished,
    }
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
    fn bootstrap_is_deterministic_and_inside_the_range() {
        let x = [1.0, 2.0, 3.0, 10.0];
        let a = bootstrap_ci95(&x, 2000, 7).unwrap();
        assert_eq!(Some(a), bootstrap_ci95(&x, 2000, 7));
        assert!(
            a[0] >= 1.0 && a[0] < 4.0 && a[1] > 4.0 && a[1] <= 10.0,
            "{a:?}"
        );
        assert_eq!(bootstrap_ci95(&[1.0], 2000, 7), None);
        // Identical seeds: no spread.
        assert_eq!(bootstrap_ci95(&[5.0, 5.0], 100, 1), Some([5.0, 5.0]));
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
}
