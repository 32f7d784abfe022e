//! Which interval every number of the report gets: the calibrated ones by default
//! ([`super::calibrated`], coverage measured in [`super::coverage`]), or rliable's
//! percentile stratified bootstrap by name (`report --intervals rliable`), to compare with
//! published rliable figures.

use super::calibrated;
use super::stats::{self, Bootstrap, Estimate, Interval};
use serde::{Deserialize, Serialize};

/// How the report's intervals are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// t intervals over per-seed values, score intervals for P(X > Y): chosen by measured
    /// coverage at 3-10 seeds.
    #[default]
    Calibrated,
    /// rliable's percentile (stratified) bootstrap, seeds × test episodes for a cell.
    Rliable,
}

impl Method {
    /// As `--intervals` names it.
    pub fn name(self) -> &'static str {
        match self {
            Method::Calibrated => "calibrated",
            Method::Rliable => "rliable",
        }
    }
}

/// A method with the bootstrap settings it may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Intervals {
    /// Which intervals.
    pub method: Method,
    /// Resamples and seed of every bootstrap (rliable's, and the bootstrap-t part of the
    /// calibrated cell mean).
    pub bootstrap: Bootstrap,
}

fn seed_means(seeds: &[&[f64]]) -> Vec<f64> {
    seeds.iter().map(|s| stats::mean(s)).collect()
}

impl Intervals {
    /// The intervals of a cell's mean over seeds and of its pooled IQM, from each seed's
    /// test returns; `None` below two seeds.
    pub fn cell(&self, seeds: &[&[f64]]) -> Option<(Interval, Interval)> {
        match self.method {
            Method::Rliable => self.bootstrap.seeds_and_episodes(seeds),
            Method::Calibrated => {
                let mean = calibrated::cell_mean(&seed_means(seeds), self.bootstrap.seed)?;
                Some((mean, calibrated::cell_iqm(seeds, self.bootstrap.seed)?))
            }
        }
    }

    /// The interval of the mean of one value per seed (learning speed); `None` below two.
    pub fn mean_of_values(&self, values: &[f64]) -> Option<Interval> {
        let singletons: Vec<&[f64]> = values.iter().map(std::slice::from_ref).collect();
        match self.method {
            Method::Rliable => self.bootstrap.seeds_and_episodes(&singletons).map(|c| c.0),
            Method::Calibrated => calibrated::cell_mean(values, self.bootstrap.seed),
        }
    }

    /// The difference of two cells' means over seeds, X − Y, with its interval (both
    /// sides need two seeds for one); `None` without a seed on a side.
    pub fn difference(&self, x: &[&[f64]], y: &[&[f64]]) -> Option<Estimate> {
        match self.method {
            Method::Rliable => self.bootstrap.difference_of_means(x, y),
            Method::Calibrated => {
                if x.is_empty() || y.is_empty() || x.iter().chain(y).any(|s| s.is_empty()) {
                    return None;
                }
                let (mx, my) = (seed_means(x), seed_means(y));
                Some(Estimate {
                    value: stats::mean(&mx) - stats::mean(&my),
                    ci95: calibrated::welch_interval(&mx, &my),
                })
            }
        }
    }

    /// P(X > Y) over tasks (each task: the runs of X and of Y on one env), with its
    /// interval.
    pub fn improvement(&self, x: &[Vec<f64>], y: &[Vec<f64>]) -> Estimate {
        match self.method {
            Method::Rliable => self.bootstrap.improvement(x, y),
            Method::Calibrated => {
                let value = stats::probability_of_improvement(x, y);
                let sizes: Vec<(usize, usize)> =
                    x.iter().zip(y).map(|(a, b)| (a.len(), b.len())).collect();
                let ci95 = if sizes.len() == 1 {
                    calibrated::improvement_interval(value, sizes[0].0, sizes[0].1)
                } else {
                    calibrated::improvement_over_envs(value, &sizes)
                };
                Estimate { value, ci95 }
            }
        }
    }

    /// The mean over tasks of each task's mean, with its interval.
    pub fn aggregate_mean(&self, tasks: &[Vec<f64>]) -> Estimate {
        match self.method {
            Method::Rliable => self.bootstrap.estimate(tasks, stats::aggregate_mean),
            Method::Calibrated => Estimate {
                value: stats::aggregate_mean(tasks),
                ci95: calibrated::stratified_mean(tasks),
            },
        }
    }

    /// The aggregate IQM, median over envs and optimality gap of normalised scores.
    pub fn aggregates(&self, tasks: &[Vec<f64>]) -> [Estimate; 3] {
        let seed = self.bootstrap.seed;
        let estimate = |value: f64, ci95: Option<Interval>| Estimate { value, ci95 };
        match self.method {
            Method::Rliable => [
                stats::aggregate_iqm,
                stats::aggregate_median,
                stats::optimality_gap,
            ]
            .map(|f| self.bootstrap.estimate(tasks, f)),
            Method::Calibrated => [
                estimate(
                    stats::aggregate_iqm(tasks),
                    calibrated::aggregate_iqm(tasks),
                ),
                estimate(
                    stats::aggregate_median(tasks),
                    calibrated::aggregate_median(tasks, seed),
                ),
                estimate(
                    stats::optimality_gap(tasks),
                    calibrated::optimality_gap(tasks),
                ),
            ],
        }
    }
}

/// The one-sided 95% upper bound of mean(x) − mean(y) over per-seed means (Welch): "X is
/// not ahead of Y by more than this", whichever intervals the report prints; `None`
/// below two seeds a side.
pub fn upper_bound(x: &[&[f64]], y: &[&[f64]]) -> Option<f64> {
    calibrated::welch_upper(&seed_means(x), &seed_means(y))
}

/// What the footnote says of the intervals: per statistic its method and measured
/// coverage (from [`super::coverage::MEASURED`]), or rliable's bootstrap settings; and how
/// the verdicts read them, with their error rates.
pub fn footnote(method: Method, bootstrap: &Bootstrap) -> Vec<String> {
    use super::coverage::{self, Statistic};
    let mut lines = Vec::new();
    match method {
        Method::Calibrated => {
            lines.push(
                "Intervals: 95%, chosen by their coverage simulated at 3/5/10 seeds a side \
                 (100 test episodes a seed; seed effects normal, lognormal (σ = 0.5) or two-point, \
                 \"one seed in three walks\")."
                    .to_string(),
            );
            for s in Statistic::ALL {
                let caveat = match coverage::shortfall(s) {
                    Some(at) => format!(" (below 0.93: {at})"),
                    None => String::new(),
                };
                lines.push(format!("- {}{caveat}.", coverage::footnote(s)));
            }
            lines.push(format!(
                "- the performance profiles: rliable's stratified percentile bootstrap, {} \
                 resamples, ChaCha8 seed {:#x} (not calibrated).",
                bootstrap.resamples, bootstrap.seed
            ));
            lines.push(
                "At 3 seeds a side no interval covers a two-point shape when all three seeds \
                 land on one point (1 draw in 3); 3 v 3 seeds split only 20 ways, so no rank \
                 test of them reaches two-sided 5%."
                    .to_string(),
            );
        }
        Method::Rliable => lines.push(format!(
            "Intervals: 95% percentile bootstrap (rliable), {} resamples, ChaCha8 seed {:#x}; \
             their coverage at 3 seeds a side measured 0.63-0.84 (issue 38): not calibrated.",
            bootstrap.resamples, bootstrap.seed
        )),
    }
    lines.push(
        "Verdicts: supported / reversed when the 95% interval of the difference lies above / \
         below 0 (each a test at 2.5% one-sided, at the interval's coverage), else undecided; \
         the paper's gap is excluded when the one-sided 95% Welch upper bound of ours lies \
         below it (a test at 5% that we are not ahead by as much as the paper)."
            .to_string(),
    );
    lines
}
