//! Statistics for few-seed benchmarks, following rliable (Agarwal et al., "Deep RL at the
//! Edge of the Statistical Precipice", NeurIPS 2021; google-research/rliable,
//! `rliable/metrics.py` and `rliable/library.py`):
//!
//! - IQM: the 25% trimmed mean, `scipy.stats.trim_mean(x, 0.25)`: sort, drop
//!   `floor(0.25 n)` values at each end, average the rest (so fewer than 4 values are
//!   all kept).
//! - Aggregates over a score matrix (runs per task): mean and median of the per-task
//!   mean scores, IQM and optimality gap `mean(max(0, 1 - score))` over all runs of all
//!   tasks together.
//! - Probability of improvement: per task the Mann-Whitney U statistic of X over Y
//!   divided by `n m` (pairs with `x > y`, ties counted 1/2), averaged over tasks.
//! - Performance profile: the fraction of all runs whose score is above `tau`.
//! - Intervals: percentile bootstrap (numpy's linear interpolation), stratified: each
//!   task's runs are resampled with replacement, within the task, independently of the
//!   other tasks; for two algorithms (probability of improvement) each one's runs are
//!   resampled independently.
//!
//! Every interval starts a fresh ChaCha8 RNG from [`Bootstrap::seed`], so a number
//! depends only on its own data: adding an algorithm or an env to a report leaves every
//! other interval as it was. Runs may differ in number between tasks (a failed seed);
//! pooled statistics (IQM, optimality gap, profiles) then count every run once, which
//! is rliable's definition whenever the counts are equal.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Bootstrap resamples of every interval (rliable's default for profiles).
pub const RESAMPLES: usize = 2000;
/// Seed of the bootstrap RNG: the same result files always give the same intervals.
pub const SEED: u64 = 0x0AB0_B007;
/// Coverage of every interval.
pub const CONFIDENCE: f64 = 0.95;

/// A 95% interval `[low, high]`.
pub type Interval = [f64; 2];

/// A point estimate with its 95% bootstrap interval (none when nothing varies it, e.g.
/// a single seed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The statistic on the data as observed.
    pub value: f64,
    /// Its 95% percentile-bootstrap interval.
    pub ci95: Option<Interval>,
}

/// How intervals are drawn: resample count and RNG seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Bootstrap {
    /// Resamples per interval.
    pub resamples: usize,
    /// Seed of the ChaCha8 RNG each interval starts from.
    pub seed: u64,
}

impl Default for Bootstrap {
    fn default() -> Self {
        Bootstrap {
            resamples: RESAMPLES,
            seed: SEED,
        }
    }
}

/// Arithmetic mean (NaN for no values).
pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Sample standard deviation (n − 1); `None` for fewer than two values.
pub fn sample_std(x: &[f64]) -> Option<f64> {
    if x.len() < 2 {
        return None;
    }
    let m = mean(x);
    let ss: f64 = x.iter().map(|v| (v - m) * (v - m)).sum();
    Some((ss / (x.len() as f64 - 1.0)).sqrt())
}

/// Median (the mean of the middle two for an even count), numpy's `median`.
pub fn median(x: &[f64]) -> f64 {
    if x.is_empty() {
        return f64::NAN;
    }
    let mut v = x.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// `scipy.stats.trim_mean(x, cut)`: drops `floor(cut n)` sorted values at each end.
pub fn trim_mean(x: &[f64], cut: f64) -> f64 {
    let mut v = x.to_vec();
    trim_mean_in_place(&mut v, cut)
}

fn trim_mean_in_place(v: &mut [f64], cut: f64) -> f64 {
    let n = v.len();
    let lo = (cut * n as f64).floor() as usize;
    if n == 0 || 2 * lo >= n {
        return f64::NAN;
    }
    v.sort_unstable_by(f64::total_cmp);
    mean(&v[lo..n - lo])
}

/// Interquartile mean: the mean of the middle 50% (rliable's `aggregate_iqm`).
pub fn iqm(x: &[f64]) -> f64 {
    trim_mean(x, 0.25)
}

/// numpy's `percentile` (linear interpolation) of sorted values, `q` in [0, 1].
pub fn percentile_sorted(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

/// The central [`CONFIDENCE`] interval of bootstrap statistics.
pub fn percentile_interval(stats: &mut [f64]) -> Interval {
    stats.sort_unstable_by(f64::total_cmp);
    let tail = (1.0 - CONFIDENCE) / 2.0;
    [
        percentile_sorted(stats, tail),
        percentile_sorted(stats, 1.0 - tail),
    ]
}

/// Flattens runs of all tasks.
fn pooled(tasks: &[Vec<f64>]) -> Vec<f64> {
    tasks.iter().flatten().copied().collect()
}

/// rliable `aggregate_mean`: the mean over tasks of each task's mean score.
pub fn aggregate_mean(tasks: &[Vec<f64>]) -> f64 {
    mean(&tasks.iter().map(|t| mean(t)).collect::<Vec<_>>())
}

/// rliable `aggregate_median`: the median over tasks of each task's mean score.
pub fn aggregate_median(tasks: &[Vec<f64>]) -> f64 {
    median(&tasks.iter().map(|t| mean(t)).collect::<Vec<_>>())
}

/// rliable `aggregate_iqm`: the IQM of all runs of all tasks.
pub fn aggregate_iqm(tasks: &[Vec<f64>]) -> f64 {
    iqm(&pooled(tasks))
}

/// rliable `aggregate_optimality_gap` (gamma 1): `mean(max(0, 1 - score))` over all runs.
pub fn optimality_gap(tasks: &[Vec<f64>]) -> f64 {
    mean(
        &pooled(tasks)
            .iter()
            .map(|s| (1.0 - s).max(0.0))
            .collect::<Vec<_>>(),
    )
}

/// `P(X > Y)` on one task: the Mann-Whitney U statistic of `x` over `y` divided by
/// `n m`, i.e. the fraction of (x, y) pairs with `x > y`, ties counted 1/2.
pub fn mann_whitney_fraction(x: &[f64], y: &[f64]) -> f64 {
    let mut u = 0.0;
    for a in x {
        for b in y {
            if a > b {
                u += 1.0;
            } else if a == b {
                u += 0.5;
            }
        }
    }
    u / (x.len() * y.len()) as f64
}

/// rliable `probability_of_improvement`: [`mann_whitney_fraction`] per task (same task
/// order in `x` and `y`), averaged over tasks.
pub fn probability_of_improvement(x: &[Vec<f64>], y: &[Vec<f64>]) -> f64 {
    mean(
        &x.iter()
            .zip(y)
            .map(|(a, b)| mann_whitney_fraction(a, b))
            .collect::<Vec<_>>(),
    )
}

/// Performance profile (rliable's run-score distribution): for each `tau`, the fraction
/// of all runs of all tasks whose score is above it.
pub fn performance_profile(tasks: &[Vec<f64>], taus: &[f64]) -> Vec<f64> {
    let all = pooled(tasks);
    taus.iter()
        .map(|tau| all.iter().filter(|s| *s > tau).count() as f64 / all.len() as f64)
        .collect()
}

/// Replaces `out[t]` with `tasks[t].len()` draws with replacement from `tasks[t]`.
fn resample_into<T: Copy>(rng: &mut ChaCha8Rng, tasks: &[Vec<T>], out: &mut [Vec<T>]) {
    for (task, o) in tasks.iter().zip(out.iter_mut()) {
        o.clear();
        let n = task.len();
        o.extend((0..n).map(|_| task[rng.gen_range(0..n)]));
    }
}

impl Bootstrap {
    fn rng(&self) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(self.seed)
    }

    /// Stratified bootstrap of a vector-valued statistic `f` of a score matrix (runs of
    /// each task): every resample draws each task's runs with replacement from that
    /// task alone. One interval per component of `f`. `T` is a run: a score, or a
    /// whole curve (so that one resample keeps the same runs at every point of it).
    pub fn stratified<T: Copy>(
        &self,
        tasks: &[Vec<T>],
        f: impl Fn(&[Vec<T>]) -> Vec<f64>,
    ) -> Vec<Interval> {
        let mut rng = self.rng();
        let mut sample: Vec<Vec<T>> = tasks.iter().map(|t| Vec::with_capacity(t.len())).collect();
        let mut stats: Vec<Vec<f64>> = Vec::new();
        for _ in 0..self.resamples {
            resample_into(&mut rng, tasks, &mut sample);
            let v = f(&sample);
            if stats.is_empty() {
                stats = vec![Vec::with_capacity(self.resamples); v.len()];
            }
            for (s, x) in stats.iter_mut().zip(v) {
                s.push(x);
            }
        }
        stats.iter_mut().map(|s| percentile_interval(s)).collect()
    }

    /// [`Bootstrap::stratified`] of a scalar statistic, with its point estimate; the
    /// interval only when some task has two or more runs (else nothing resamples).
    pub fn estimate(&self, tasks: &[Vec<f64>], f: impl Fn(&[Vec<f64>]) -> f64) -> Estimate {
        let value = f(tasks);
        let varies = tasks.iter().any(|t| t.len() >= 2);
        let ci95 = varies
            .then(|| self.stratified(tasks, |s| vec![f(s)]).pop())
            .flatten();
        Estimate { value, ci95 }
    }

    /// Probability of improvement of X over Y with its interval: each resample draws X's
    /// runs and Y's runs independently, each within its task (rliable's
    /// `StratifiedIndependentBootstrap`).
    pub fn improvement(&self, x: &[Vec<f64>], y: &[Vec<f64>]) -> Estimate {
        let value = probability_of_improvement(x, y);
        let varies = x.iter().chain(y).any(|t| t.len() >= 2);
        if !varies {
            return Estimate { value, ci95: None };
        }
        let mut rng = self.rng();
        let mut sx: Vec<Vec<f64>> = vec![Vec::new(); x.len()];
        let mut sy: Vec<Vec<f64>> = vec![Vec::new(); y.len()];
        let mut stats = Vec::with_capacity(self.resamples);
        for _ in 0..self.resamples {
            resample_into(&mut rng, x, &mut sx);
            resample_into(&mut rng, y, &mut sy);
            stats.push(probability_of_improvement(&sx, &sy));
        }
        Estimate {
            value,
            ci95: Some(percentile_interval(&mut stats)),
        }
    }

    /// Intervals of one (env, algorithm) cell from each seed's test-episode returns, by
    /// a two-level bootstrap ("seeds × test episodes"): each resample draws as many seeds
    /// as there are, with replacement, and then for each drawn seed as many of its test
    /// episodes as it has, with replacement from that seed's own episodes. On that
    /// resample it computes the mean over the drawn seeds of each one's episode mean
    /// (interval of [`CellStats::mean`]) and the IQM of all drawn episodes pooled
    /// (interval of [`CellStats::iqm`]). `None` for fewer than two seeds: one seed says
    /// nothing about the spread across seeds, which is what the interval is about.
    pub fn seeds_and_episodes(&self, seeds: &[&[f64]]) -> Option<(Interval, Interval)> {
        if seeds.len() < 2 || seeds.iter().any(|s| s.is_empty()) {
            return None;
        }
        let mut rng = self.rng();
        let n = seeds.len();
        let mut means = Vec::with_capacity(self.resamples);
        let mut iqms = Vec::with_capacity(self.resamples);
        let mut pool = Vec::new();
        for _ in 0..self.resamples {
            pool.clear();
            let mut sum_of_means = 0.0;
            for _ in 0..n {
                sum_of_means += draw_seed(&mut rng, seeds, &mut pool);
            }
            means.push(sum_of_means / n as f64);
            iqms.push(trim_mean_in_place(&mut pool, 0.25));
        }
        Some((
            percentile_interval(&mut means),
            percentile_interval(&mut iqms),
        ))
    }
    /// The difference of two cells' means over seeds, X − Y (each seed: the mean of its
    /// test episodes), with its interval: each resample draws X's seeds and their episodes
    /// and, independently, Y's, as [`Bootstrap::seeds_and_episodes`] does for one cell.
    /// `None` without a seed on either side; the interval only when both have two or
    /// more seeds (the spread across seeds is what it is about).
    pub fn difference_of_means(&self, x: &[&[f64]], y: &[&[f64]]) -> Option<Estimate> {
        if x.is_empty() || y.is_empty() || x.iter().chain(y).any(|s| s.is_empty()) {
            return None;
        }
        let mean_of_means =
            |seeds: &[&[f64]]| mean(&seeds.iter().map(|s| mean(s)).collect::<Vec<_>>());
        let value = mean_of_means(x) - mean_of_means(y);
        if x.len() < 2 || y.len() < 2 {
            return Some(Estimate { value, ci95: None });
        }
        let mut rng = self.rng();
        let mut pool = Vec::new();
        let mut side = |rng: &mut ChaCha8Rng, seeds: &[&[f64]]| {
            pool.clear();
            (0..seeds.len())
                .map(|_| draw_seed(rng, seeds, &mut pool))
                .sum::<f64>()
                / seeds.len() as f64
        };
        let mut stats = Vec::with_capacity(self.resamples);
        for _ in 0..self.resamples {
            let mx = side(&mut rng, x);
            stats.push(mx - side(&mut rng, y));
        }
        Some(Estimate {
            value,
            ci95: Some(percentile_interval(&mut stats)),
        })
    }
}

/// Draws one of `seeds` with replacement, then as many of its episodes as it has, with
/// replacement, onto the end of `pool`; returns their mean.
fn draw_seed(rng: &mut ChaCha8Rng, seeds: &[&[f64]], pool: &mut Vec<f64>) -> f64 {
    let s = seeds[rng.gen_range(0..seeds.len())];
    let start = pool.len();
    pool.extend((0..s.len()).map(|_| s[rng.gen_range(0..s.len())]));
    mean(&pool[start..])
}

/// Per-cell statistics over seeds (each seed: its greedy test-episode returns).
#[derive(Debug, Clone, PartialEq)]
pub struct CellStats {
    /// Each seed's mean test return.
    pub seed_means: Vec<f64>,
    /// Mean of the seed means.
    pub mean: f64,
    /// Sample standard deviation of the seed means (two or more seeds).
    pub std: Option<f64>,
    /// IQM of every test episode of every seed, pooled.
    pub iqm: f64,
    /// Interval of `mean` (see [`super::intervals::Intervals::cell`]).
    pub mean_ci95: Option<Interval>,
    /// Interval of `iqm`.
    pub iqm_ci95: Option<Interval>,
}

/// [`CellStats`] of the seeds' test returns, intervals by `iv`; `None` without seeds.
pub fn cell_stats(seeds: &[&[f64]], iv: &super::intervals::Intervals) -> Option<CellStats> {
    if seeds.is_empty() {
        return None;
    }
    let seed_means: Vec<f64> = seeds.iter().map(|s| mean(s)).collect();
    let all: Vec<f64> = seeds.iter().flat_map(|s| s.iter().copied()).collect();
    let cis = iv.cell(seeds);
    Some(CellStats {
        mean: mean(&seed_means),
        std: sample_std(&seed_means),
        iqm: iqm(&all),
        mean_ci95: cis.map(|c| c.0),
        iqm_ci95: cis.map(|c| c.1),
        seed_means,
    })
}

#[cfg(test)]
mod tests {
    use super::super::intervals::{Intervals, Method};
    use super::*;

    fn rliable() -> Intervals {
        Intervals {
            method: Method::Rliable,
            bootstrap: Bootstrap::default(),
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn iqm_is_scipys_trim_mean_at_a_quarter() {
        // n = 4: floor(1.0) = 1 cut each end -> mean(2, 3).
        assert_eq!(iqm(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        // n = 5: floor(1.25) = 1 -> mean(2, 3, 4); the outlier 100 is gone.
        assert_eq!(iqm(&[100.0, 2.0, 3.0, 4.0, 1.0]), 3.0);
        // n = 8: 2 cut each end -> mean(2, 3, 4, 5) whatever the extremes are.
        assert_eq!(iqm(&[-1000.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 1000.0]), 3.5);
        // n = 10: floor(2.5) = 2 -> mean(3..=8) = 5.5 (scipy.stats.trim_mean(range(1, 11), 0.25)).
        let x: Vec<f64> = (1..=10).map(f64::from).collect();
        assert_eq!(iqm(&x), 5.5);
        // n = 6: floor(1.5) = 1 cut -> mean(1, 2, 4, 20) (cutting 2 would give 3).
        assert_eq!(iqm(&[100.0, 0.0, 20.0, 1.0, 4.0, 2.0]), 6.75);
        // Fewer than four values: nothing is cut, the IQM is the mean.
        assert_eq!(iqm(&[1.0, 2.0, 9.0]), 4.0);
        assert_eq!(iqm(&[7.0]), 7.0);
        assert!(iqm(&[]).is_nan());
    }

    #[test]
    fn medians_percentiles_and_aggregates() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        // numpy.percentile([1, 2, 3, 4], 2.5) = 1 + 0.025 * 3.
        assert!(close(
            percentile_sorted(&[1.0, 2.0, 3.0, 4.0], 0.025),
            1.075
        ));
        assert!(close(
            percentile_sorted(&[1.0, 2.0, 3.0, 4.0], 0.975),
            3.925
        ));
        // Task means 2, 10, 6: mean 6, median 6.
        let tasks = vec![vec![1.0, 3.0], vec![10.0], vec![4.0, 6.0, 8.0]];
        assert_eq!(aggregate_mean(&tasks), 6.0);
        assert_eq!(aggregate_median(&tasks), 6.0);
        // Pooled 1, 3, 10, 4, 6, 8: floor(1.5) = 1 cut -> mean(3, 4, 6, 8) = 5.25.
        assert_eq!(aggregate_iqm(&tasks), 5.25);
        // Gaps 0.5, 0, 0.1 (a score above 1 counts as 1).
        assert!(close(optimality_gap(&[vec![0.5, 1.2], vec![0.9]]), 0.2));
        assert_eq!(sample_std(&[1.0, 3.0]), Some(2f64.sqrt()));
        assert_eq!(sample_std(&[1.0]), None);
    }

    #[test]
    fn probability_of_improvement_by_hand() {
        // Pairs: 3>1, 3<4, 4>1, 4=4 (1/2), 5>1, 5>4 -> 4.5 of 6.
        assert_eq!(mann_whitney_fraction(&[3.0, 4.0, 5.0], &[1.0, 4.0]), 0.75);
        assert_eq!(mann_whitney_fraction(&[1.0, 4.0], &[3.0, 4.0, 5.0]), 0.25);
        // Averaged over tasks: (0.75 + 1) / 2.
        let x = vec![vec![3.0, 4.0, 5.0], vec![10.0, 11.0]];
        let y = vec![vec![1.0, 4.0], vec![0.0, 2.0, 9.0]];
        assert_eq!(probability_of_improvement(&x, &y), 0.875);
        // Identical runs: 1/2 exactly, and P(X>Y) + P(Y>X) = 1 in general.
        assert_eq!(probability_of_improvement(&x, &x), 0.5);
        assert_eq!(
            probability_of_improvement(&x, &y) + probability_of_improvement(&y, &x),
            1.0
        );
    }

    #[test]
    fn improvement_intervals_dominated_and_identical() {
        let b = Bootstrap::default();
        let x = vec![vec![5.0, 6.0, 7.0], vec![1.0, 2.0]];
        let y = vec![vec![1.0, 2.0, 3.0], vec![-5.0, -4.0, -3.0]];
        // Every run of X beats every run of Y on each task: 1 in every resample.
        assert_eq!(
            b.improvement(&x, &y),
            Estimate {
                value: 1.0,
                ci95: Some([1.0, 1.0])
            }
        );
        assert_eq!(b.improvement(&y, &x).ci95, Some([0.0, 0.0]));
        // X against itself: 1/2, with an interval on both sides of it.
        let e = b.improvement(&x, &x);
        assert_eq!(e.value, 0.5);
        let [lo, hi] = e.ci95.unwrap();
        assert!(lo < 0.5 && hi > 0.5, "{lo} {hi}");
        // One run each: nothing to resample.
        assert_eq!(b.improvement(&[vec![1.0]], &[vec![0.0]]).ci95, None);
    }

    #[test]
    fn two_seeds_give_the_range_of_their_means() {
        // Two seeds with constant episodes: the resampled mean is a (p 1/4), (a+b)/2 or b
        // (p 1/4); with 2000 resamples both ends hold far more than 2.5% of the mass, so
        // the interval is exactly [a, b], for the mean and for the IQM alike.
        let a = [10.0; 5];
        let b = [20.0; 5];
        let s = cell_stats(&[&a, &b], &rliable()).unwrap();
        assert_eq!(s.mean, 15.0);
        assert_eq!(s.iqm, 15.0);
        assert_eq!(s.mean_ci95, Some([10.0, 20.0]));
        assert_eq!(s.iqm_ci95, Some([10.0, 20.0]));
        assert!(close(s.std.unwrap(), 50f64.sqrt()));
        // One seed: no spread, no interval.
        let one = cell_stats(&[&a], &rliable()).unwrap();
        assert_eq!((one.std, one.mean_ci95, one.iqm_ci95), (None, None, None));
    }

    #[test]
    fn cell_iqm_pools_episodes_and_drops_outliers() {
        // Pooled 8 episodes: 2 cut each end -> mean(1, 2, 3, 4) of the middle four.
        let a = [1.0, 2.0, -500.0, 3.0];
        let b = [4.0, 900.0, 2.0, 3.0];
        let s = cell_stats(&[&a, &b], &rliable()).unwrap();
        assert_eq!(s.iqm, 2.5);
        assert_eq!(s.seed_means, [-123.5, 227.25]);
        let [lo, hi] = s.iqm_ci95.unwrap();
        assert!(
            lo <= 2.5 && hi >= 2.5 && lo >= -500.0 && hi <= 900.0,
            "{lo} {hi}"
        );
    }

    #[test]
    fn intervals_shrink_with_more_seeds_and_are_reproducible() {
        // Seed means spread over 0..100 in the same pattern; 4, 16, 64 seeds.
        let b = Bootstrap::default();
        let width = |n: usize| {
            let seeds: Vec<Vec<f64>> = (0..n)
                .map(|i| {
                    let m = ((i * 37) % 101) as f64;
                    vec![m - 1.0, m, m + 1.0]
                })
                .collect();
            let refs: Vec<&[f64]> = seeds.iter().map(Vec::as_slice).collect();
            let (mean_ci, iqm_ci) = b.seeds_and_episodes(&refs).unwrap();
            (mean_ci[1] - mean_ci[0], iqm_ci[1] - iqm_ci[0])
        };
        let (w4, w16, w64) = (width(4), width(16), width(64));
        assert!(w4.0 > w16.0 && w16.0 > w64.0, "{w4:?} {w16:?} {w64:?}");
        assert!(w4.1 > w16.1 && w16.1 > w64.1, "{w4:?} {w16:?} {w64:?}");
        // With 4x the seeds, roughly half the width (1/sqrt n).
        assert!(
            w64.0 / w16.0 > 0.35 && w64.0 / w16.0 < 0.65,
            "{w16:?} {w64:?}"
        );
        assert_eq!(width(16), width(16));
        // The stratified aggregate interval shrinks the same way with more runs per task.
        let agg = |n: usize| {
            let tasks: Vec<Vec<f64>> = (0..2)
                .map(|t| (0..n).map(|i| ((i * 37 + t) % 11) as f64 / 10.0).collect())
                .collect();
            let [lo, hi] = b.estimate(&tasks, aggregate_iqm).ci95.unwrap();
            hi - lo
        };
        assert!(agg(5) > agg(20) && agg(20) > agg(80));
    }

    #[test]
    fn stratified_resampling_stays_within_each_task() {
        // Task A's runs are all 0, task B's all 1: any resample keeps three of each, so
        // the pooled mean is 1/2 in every resample, and the task means never mix.
        let tasks = vec![vec![0.0; 3], vec![1.0; 3]];
        let b = Bootstrap::default();
        assert_eq!(
            b.estimate(&tasks, |t| mean(&pooled(t))),
            Estimate {
                value: 0.5,
                ci95: Some([0.5, 0.5])
            }
        );
        let ci = b.stratified(&tasks, |t| vec![mean(&t[0]), mean(&t[1])]);
        assert_eq!(ci, vec![[0.0, 0.0], [1.0, 1.0]]);
        // Single runs: a point estimate only.
        assert_eq!(
            b.estimate(&[vec![0.3], vec![0.9]], aggregate_iqm).ci95,
            None
        );
    }

    #[test]
    fn profiles_count_runs_strictly_above_tau() {
        let tasks = vec![vec![0.1, 0.5], vec![0.9, 1.3]];
        assert_eq!(
            performance_profile(&tasks, &[0.0, 0.5, 1.0, 2.0]),
            [1.0, 0.5, 0.25, 0.0]
        );
    }
}
