//! The report's default intervals, chosen by their coverage at 3-10 seeds a side
//! (`super::coverage` measures it and holds the figures the footnote prints).
//!
//! The spread that matters is between seeds: a seed's 100 test episodes pin its own mean
//! down closely, and the seeds differ by far more. So every interval here is built from
//! one number per seed, as a t interval, whose width grows as 1/√n and by t's heavier
//! quantile at few seeds: a percentile bootstrap over three seeds is little more than
//! their range and covered 63-84% (issue 38).
//! - mean of a cell, learning speed: Student's t over the per-seed values, widened from
//!   5 seeds on to cover the studentized (bootstrap-t) interval too, which follows a
//!   skewed spread (one seed far above) where t's symmetric interval does not; below 5
//!   seeds the bootstrap-t is unbounded (1 resample in 9 of 3 seeds has no spread);
//! - difference of two cells' means: Welch's t (unequal spreads, Satterthwaite's df);
//! - IQM of a cell: the pooled-episode IQM ± t_{n−1} times its delete-one-seed jackknife
//!   standard error (the IQM has no closed-form variance; the jackknife over seeds
//!   measures the spread that matters), widened to the cell mean's interval, which sees
//!   the seeds the IQM's trimming hides ([`cell_iqm`]);
//! - P(X > Y) on one env: Newcombe's (2006) score interval for the Mann-Whitney
//!   probability ("method 5"), which stays inside [0, 1] and is not a point at complete
//!   separation (3 v 3 seeds have only 20 splits: a percentile bootstrap printed
//!   [1.00, 1.00] there); over several envs, the same score interval on the mean of the
//!   per-env probabilities, their variances averaged;
//! - the mean over envs of normalised per-env means: a stratified t (each env's variance
//!   of its mean, summed; Satterthwaite's df);
//! - the aggregate IQM and optimality gap: a stratified delete-one-seed jackknife standard
//!   error with t's quantile ([`stratified_jackknife`]), the IQM's widened to the aggregate
//!   mean's stratified t (as the cell IQM's to the cell mean's); the percentile bootstrap
//!   over three seeds an env covered 0.82-0.86 of them at 3 seeds a side;
//! - the median over envs of per-env means: the median of the envs' own [`cell_mean`]
//!   bounds (the median is monotone in each env's mean).
//!
//! With one seed on a side there is no interval: one seed says nothing about the spread.

use super::dist::{normal_quantile, t_quantile, welch_df};
use super::stats::{self, iqm, mean, percentile_interval, sample_std, Interval, CONFIDENCE};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Student's t interval of the mean of `values` (one per seed); `None` below two values.
pub fn student(values: &[f64]) -> Option<Interval> {
    let n = values.len();
    let s = sample_std(values)?;
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, n as f64 - 1.0) * s / (n as f64).sqrt();
    let m = mean(values);
    Some([m - half, m + half])
}

/// Resamples of the bootstrap-t part of [`cell_mean`].
pub const BOOTSTRAP_T_RESAMPLES: usize = 999;
/// Seeds from which [`cell_mean`] adds the bootstrap-t interval.
pub const BOOTSTRAP_T_FROM: usize = 5;

/// The studentized bootstrap interval of the mean of `values`: the quantiles of
/// (m* − m) / se* over resamples, `seed` starting the RNG; `None` below two values.
pub fn bootstrap_t(values: &[f64], resamples: usize, seed: u64) -> Option<Interval> {
    let n = values.len();
    let se = sample_std(values)? / (n as f64).sqrt();
    let m = mean(values);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut r = vec![0.0; n];
    let mut ts: Vec<f64> = (0..resamples)
        .map(|_| {
            for v in r.iter_mut() {
                *v = values[rng.gen_range(0..n)];
            }
            let (ms, ss) = (mean(&r), sample_std(&r).unwrap_or(0.0) / (n as f64).sqrt());
            // No spread in the resample: t is ±∞, or 0 on the mean itself.
            match (ss > 0.0, ms.total_cmp(&m)) {
                (true, _) => (ms - m) / ss,
                (false, std::cmp::Ordering::Greater) => f64::INFINITY,
                (false, std::cmp::Ordering::Less) => f64::NEG_INFINITY,
                (false, std::cmp::Ordering::Equal) => 0.0,
            }
        })
        .collect();
    let [lo, hi] = percentile_interval(&mut ts);
    Some([m - hi * se, m - lo * se])
}

/// The default interval of a cell's mean over its per-seed values: Student's t, and from
/// [`BOOTSTRAP_T_FROM`] seeds the hull of it and [`bootstrap_t`].
pub fn cell_mean(values: &[f64], seed: u64) -> Option<Interval> {
    let t = student(values)?;
    if values.len() < BOOTSTRAP_T_FROM {
        return Some(t);
    }
    let b = bootstrap_t(values, BOOTSTRAP_T_RESAMPLES, seed)?;
    Some([t[0].min(b[0]), t[1].max(b[1])])
}

/// Welch's t for mean(x) − mean(y): the difference, its standard error and degrees of
/// freedom; `None` unless both sides have two values. With no spread on either side the
/// standard error is 0 and the df 1 (the narrowest honest statement: none).
pub fn welch(x: &[f64], y: &[f64]) -> Option<(f64, f64, f64)> {
    let (sx, sy) = (sample_std(x)?, sample_std(y)?);
    let (nx, ny) = (x.len() as f64, y.len() as f64);
    let se = (sx * sx / nx + sy * sy / ny).sqrt();
    let df = welch_df(sx * sx, nx, sy * sy, ny);
    let df = if df.is_finite() { df } else { nx.min(ny) - 1.0 };
    Some((mean(x) - mean(y), se, df))
}

/// Welch's two-sided interval of mean(x) − mean(y) at [`CONFIDENCE`].
pub fn welch_interval(x: &[f64], y: &[f64]) -> Option<Interval> {
    let (d, se, df) = welch(x, y)?;
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, df) * se;
    Some([d - half, d + half])
}

/// The one-sided upper bound of mean(x) − mean(y) at [`CONFIDENCE`]: "X is not ahead by
/// more than this", a test of level 1 − [`CONFIDENCE`] against every larger gap.
pub fn welch_upper(x: &[f64], y: &[f64]) -> Option<f64> {
    let (d, se, df) = welch(x, y)?;
    Some(d + t_quantile(CONFIDENCE, df) * se)
}

/// The pooled IQM of `seeds`' values with ± t_{n−1} times its delete-one-seed jackknife
/// standard error; `None` below two seeds.
pub fn iqm_jackknife(seeds: &[&[f64]]) -> Option<Interval> {
    let n = seeds.len();
    if n < 2 {
        return None;
    }
    let pooled: Vec<f64> = seeds.iter().flat_map(|s| s.iter().copied()).collect();
    let full = iqm(&pooled);
    let mut rest = Vec::with_capacity(pooled.len());
    let leave_out: Vec<f64> = (0..n)
        .map(|i| {
            rest.clear();
            for (_, s) in seeds.iter().enumerate().filter(|(j, _)| *j != i) {
                rest.extend_from_slice(s);
            }
            quick_iqm(&mut rest)
        })
        .collect();
    let m = mean(&leave_out);
    let var =
        (n as f64 - 1.0) / n as f64 * leave_out.iter().map(|v| (v - m) * (v - m)).sum::<f64>();
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, n as f64 - 1.0) * var.sqrt();
    Some([full - half, full + half])
}

/// The IQM of per-seed values and its delete-one jackknife variance (0 below two values:
/// one seed says nothing of the spread). Up to three values the IQM is their mean and the
/// variance is exactly s² / n, so the gate's interval below is then Welch's.
fn iqm_and_variance(x: &[f64]) -> (f64, f64) {
    let n = x.len();
    if n < 2 {
        return (iqm(x), 0.0);
    }
    let mut rest = Vec::with_capacity(n - 1);
    let leave_out: Vec<f64> = (0..n)
        .map(|i| {
            rest.clear();
            rest.extend(
                x.iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(_, v)| *v),
            );
            quick_iqm(&mut rest)
        })
        .collect();
    let m = mean(&leave_out);
    let var =
        (n as f64 - 1.0) / n as f64 * leave_out.iter().map(|v| (v - m) * (v - m)).sum::<f64>();
    (iqm(x), var)
}

/// The gate's interval of iqm(y) − iqm(x) over per-seed scores: the difference ± t times
/// the root of the two jackknife variances, Satterthwaite's df (n − 1 a side). `None`
/// below two values on both sides.
pub fn iqm_difference(x: &[f64], y: &[f64]) -> Option<Interval> {
    if x.len() < 2 && y.len() < 2 {
        return None;
    }
    let ((ix, vx), (iy, vy)) = (iqm_and_variance(x), iqm_and_variance(y));
    let part = |v: f64, n: usize| {
        if n >= 2 {
            v * v / (n as f64 - 1.0)
        } else {
            0.0
        }
    };
    let denom = part(vx, x.len()) + part(vy, y.len());
    let df = if denom > 0.0 {
        (vx + vy) * (vx + vy) / denom
    } else {
        (x.len().max(y.len()) - 1) as f64
    };
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, df) * (vx + vy).sqrt();
    let d = iy - ix;
    Some([d - half, d + half])
}

/// The IQM by two partial selections instead of a sort (the jackknife takes n of them):
/// the same values as [`iqm`], summed in another order.
fn quick_iqm(v: &mut [f64]) -> f64 {
    let n = v.len();
    let cut = n / 4;
    if n == 0 || 2 * cut >= n {
        return f64::NAN;
    }
    if cut > 0 {
        v.select_nth_unstable_by(cut - 1, f64::total_cmp);
        let upper = &mut v[cut..];
        let keep = n - 2 * cut;
        upper.select_nth_unstable_by(keep, f64::total_cmp);
    }
    mean(&v[cut..n - cut])
}

/// Newcombe's variance of the Mann-Whitney probability θ between `m` and `n` runs, at θ.
fn newcombe_variance(theta: f64, m: f64, n: f64) -> f64 {
    let k = (m + n) / 2.0 - 1.0;
    theta * (1.0 - theta) / (m * n)
        * (1.0 + (k - 1.0) * (1.0 - theta) / (2.0 - theta) + (k - 1.0) * theta / (1.0 + theta))
}

/// The score interval of a probability estimated as `value`: every θ in [0, 1] with
/// (value − θ)² ≤ z² `variance(θ)`, by bisection on each side of `value`.
fn score_interval(value: f64, variance: impl Fn(f64) -> f64) -> Interval {
    let z = normal_quantile(0.5 + CONFIDENCE / 2.0);
    let outside = |t: f64| (value - t) * (value - t) > z * z * variance(t);
    let bisect = |mut inside: f64, mut out: f64| {
        if !outside(out) {
            return out;
        }
        for _ in 0..60 {
            let mid = 0.5 * (inside + out);
            if outside(mid) {
                out = mid;
            } else {
                inside = mid;
            }
        }
        inside
    };
    [bisect(value, 0.0), bisect(value, 1.0)]
}

/// Newcombe's score interval of P(X > Y) on one env from `m` and `n` seeds; `value` is the
/// Mann-Whitney fraction. `None` without two seeds on some side.
pub fn improvement_interval(value: f64, m: usize, n: usize) -> Option<Interval> {
    if m + n < 3 || m == 0 || n == 0 {
        return None;
    }
    Some(score_interval(value, |t| {
        newcombe_variance(t, m as f64, n as f64)
    }))
}

/// The score interval of the mean over envs of per-env P(X > Y), each env's variance from
/// its own seed counts `sizes` (m, n) at the common θ, averaged: Var = Σ V_t(θ) / T².
pub fn improvement_over_envs(value: f64, sizes: &[(usize, usize)]) -> Option<Interval> {
    if sizes.is_empty() || sizes.iter().all(|&(m, n)| m + n < 3 || m == 0 || n == 0) {
        return None;
    }
    let t = sizes.len() as f64;
    Some(score_interval(value, |th| {
        sizes
            .iter()
            .map(|&(m, n)| newcombe_variance(th, m as f64, n as f64))
            .sum::<f64>()
            / (t * t)
    }))
}

/// How many ways `m` and `n` seeds split: C(m + n, m). With 3 v 3 there are 20, so the
/// most extreme split has probability 1/20 under "no difference", and no rank test of
/// those seeds can be significant two-sided at 5%.
pub fn splits(m: usize, n: usize) -> u64 {
    let (mut c, k) = (1u64, m.min(n) as u64);
    let total = (m + n) as u64;
    for i in 0..k {
        c = c * (total - i) / (i + 1);
    }
    c
}

/// The stratified t interval of the mean over tasks of each task's mean (tasks: the
/// per-seed values of each env): variance Σ s_t² / (n_t T²), Satterthwaite's df. `None`
/// when no task has two values; a task with one value adds no variance (as the
/// stratified bootstrap treats it).
pub fn stratified_mean(tasks: &[Vec<f64>]) -> Option<Interval> {
    let t = tasks.len() as f64;
    let parts: Vec<(f64, f64)> = tasks
        .iter()
        .filter_map(|x| {
            let s = sample_std(x)?;
            let n = x.len() as f64;
            Some((s * s / (n * t * t), n - 1.0))
        })
        .collect();
    if parts.is_empty() {
        return None;
    }
    let var: f64 = parts.iter().map(|p| p.0).sum();
    let denom: f64 = parts.iter().map(|(v, df)| v * v / df).sum();
    let df = if denom > 0.0 {
        var * var / denom
    } else {
        parts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)
    };
    let m = mean(&tasks.iter().map(|x| mean(x)).collect::<Vec<_>>());
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, df) * var.sqrt();
    Some([m - half, m + half])
}

/// A linear combination Σ_t w_t (mean(x_t) − mean(y_t)) of per-task differences of means
/// (the slope of the gap against action dimensions, [`super::dims`]), with its t interval:
/// variance Σ_t w_t² (s²_x,t / n_x,t + s²_y,t / n_y,t), Satterthwaite's df over those
/// parts (as [`stratified_mean`], which is the case w_t = 1/T with no y). `None` when a
/// task has no seed on a side or the lengths differ; the interval is `None` unless every
/// side of every task with a weight has two seeds (a side of one seed says nothing of its
/// spread, and counting it as none would narrow the interval).
pub fn linear_contrast(
    x: &[Vec<f64>],
    y: &[Vec<f64>],
    w: &[f64],
) -> Option<(f64, Option<Interval>)> {
    if x.len() != w.len() || y.len() != w.len() || x.iter().chain(y).any(|v| v.is_empty()) {
        return None;
    }
    let value: f64 = w
        .iter()
        .zip(x.iter().zip(y))
        .map(|(w, (a, b))| w * (mean(a) - mean(b)))
        .sum();
    if w.iter()
        .zip(x.iter().zip(y))
        .any(|(w, (a, b))| *w != 0.0 && (a.len() < 2 || b.len() < 2))
    {
        return Some((value, None));
    }
    // (w² s² / n, n − 1) of every side.
    let parts: Vec<(f64, f64)> = w
        .iter()
        .zip(x.iter().zip(y))
        .flat_map(|(w, (a, b))| [(w, a), (w, b)])
        .filter_map(|(w, v)| {
            let s = sample_std(v)?;
            let n = v.len() as f64;
            Some((w * w * s * s / n, n - 1.0))
        })
        .collect();
    if parts.is_empty() {
        return Some((value, None));
    }
    let var: f64 = parts.iter().map(|p| p.0).sum();
    let denom: f64 = parts.iter().map(|(v, df)| v * v / df).sum();
    let df = if denom > 0.0 {
        var * var / denom
    } else {
        parts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)
    };
    Some((value, Some(t_interval(value, var, df))))
}

/// The stratified delete-one jackknife variance of a statistic `f` of all runs of a score
/// matrix pooled (the per-seed values of each env; the IQM, the optimality gap):
/// Σ_t c_t Σ_i (θ_(t,i) − θ̄_t)², where θ_(t,i) is `f` with seed i of env t left out.
/// Leaving a run out also shrinks the pool from N to N − 1, so the factor is
/// c_t = n_t (N − 1)² / ((n_t − 1) N²), which makes the variance of a pooled mean exactly
/// Σ_t n_t s_t² / N². Returns the variance and the
/// run counts of the envs that have two or more (the others add nothing); `None` when
/// none has.
pub fn stratified_jackknife(
    tasks: &[Vec<f64>],
    f: impl Fn(&[Vec<f64>]) -> f64,
) -> Option<(f64, Vec<usize>)> {
    let total = tasks.iter().map(Vec::len).sum::<usize>() as f64;
    let mut var = 0.0;
    let mut sizes = Vec::new();
    let mut rest: Vec<Vec<f64>> = tasks.to_vec();
    for (t, task) in tasks.iter().enumerate() {
        let n = task.len();
        if n < 2 {
            continue;
        }
        let leave_out: Vec<f64> = (0..n)
            .map(|i| {
                rest[t].clear();
                rest[t].extend(
                    task.iter()
                        .enumerate()
                        .filter(|(j, _)| *j != i)
                        .map(|(_, v)| *v),
                );
                f(&rest)
            })
            .collect();
        rest[t].clone_from(task);
        let m = mean(&leave_out);
        let nf = n as f64;
        let factor = nf * (total - 1.0) * (total - 1.0) / ((nf - 1.0) * total * total);
        var += factor * leave_out.iter().map(|v| (v - m) * (v - m)).sum::<f64>();
        sizes.push(n);
    }
    (!sizes.is_empty()).then_some((var, sizes))
}

fn t_interval(value: f64, var: f64, df: f64) -> Interval {
    let half = t_quantile(0.5 + CONFIDENCE / 2.0, df) * var.sqrt();
    [value - half, value + half]
}

/// The hull of two intervals.
fn hull(a: Interval, b: Interval) -> Interval {
    [a[0].min(b[0]), a[1].max(b[1])]
}

/// The default interval of a cell's IQM of pooled test episodes: [`iqm_jackknife`],
/// widened to the [`cell_mean`] interval of the per-seed means where that reaches further.
/// The IQM trims away the episodes of a seed that walks far from the others, so at up to
/// ten seeds its jackknife does not see that seed, while the IQM of the population does
/// count such seeds (one in three): the jackknife alone covered 0.83 at 10 seeds with
/// two-point seed effects, the Tukey-McLaughlin (winsorized) interval as little; the mean
/// sees every seed. `None` below two seeds.
pub fn cell_iqm(seeds: &[&[f64]], seed: u64) -> Option<Interval> {
    let means: Vec<f64> = seeds.iter().map(|s| mean(s)).collect();
    Some(hull(iqm_jackknife(seeds)?, cell_mean(&means, seed)?))
}

/// The aggregate IQM (all runs of all envs pooled) ± t times its stratified jackknife
/// standard error, df Σ_t (n_t − 1), widened to the [`stratified_mean`] interval where that
/// reaches further (as [`cell_iqm`], and for the same reason: with two-point seed effects
/// the trimming hides the walking runs whenever fewer than a quarter walk, and the
/// jackknife alone covered 0.78-0.88; the Tukey-McLaughlin interval of the pooled runs
/// 0.76-0.88).
pub fn aggregate_iqm(tasks: &[Vec<f64>]) -> Option<Interval> {
    let (var, sizes) = stratified_jackknife(tasks, stats::aggregate_iqm)?;
    let df = sizes.iter().map(|n| *n as f64 - 1.0).sum();
    let jackknife = t_interval(stats::aggregate_iqm(tasks), var, df);
    Some(hull(jackknife, stratified_mean(tasks)?))
}

/// The median over envs of per-env means: from the median over envs of each env's
/// [`cell_mean`] bounds, [median of lower bounds, median of upper bounds]. The median is
/// non-decreasing in every env's mean, so it lies in that interval whenever the envs that
/// decide it hold their means: with envs far apart it is the middle env's interval, and
/// with envs alike the median of their bounds is narrower than any one's. An env with one
/// seed adds its mean as both bounds. `None` unless some env has two seeds. (A stratified
/// jackknife t covered 0.80-0.84 with two-point seed effects: the jackknife of a median is
/// inconsistent.) `seed` starts the bootstrap-t part of [`cell_mean`].
pub fn aggregate_median(tasks: &[Vec<f64>], seed: u64) -> Option<Interval> {
    if tasks.iter().all(|t| t.len() < 2) {
        return None;
    }
    let (lo, hi): (Vec<f64>, Vec<f64>) = tasks
        .iter()
        .map(|t| {
            let [lo, hi] = cell_mean(t, seed).unwrap_or([mean(t), mean(t)]);
            (lo, hi)
        })
        .unzip();
    Some([stats::median(&lo), stats::median(&hi)])
}

/// The optimality gap (a mean over all runs of max(0, 1 − score)) ± t times its
/// stratified jackknife standard error, df Σ_t (n_t − 1).
pub fn optimality_gap(tasks: &[Vec<f64>]) -> Option<Interval> {
    let (var, sizes) = stratified_jackknife(tasks, stats::optimality_gap)?;
    let df = sizes.iter().map(|n| *n as f64 - 1.0).sum();
    Some(t_interval(stats::optimality_gap(tasks), var, df))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn t_intervals_by_hand() {
        // 1, 2, 3: mean 2, sd 1, t(0.975, 2) = 4.3027 -> 2 ± 2.4841.
        let [lo, hi] = student(&[1.0, 2.0, 3.0]).unwrap();
        assert!(
            near(lo, 2.0 - 2.4841, 1e-3) && near(hi, 2.0 + 2.4841, 1e-3),
            "{lo} {hi}"
        );
        assert_eq!(student(&[1.0]), None);
        // Equal spreads and counts: Welch's df is 2(n − 1) = 4, se = sqrt(2/3).
        let (d, se, df) = welch(&[1.0, 2.0, 3.0], &[0.0, 1.0, 2.0]).unwrap();
        assert!(
            near(d, 1.0, 1e-12) && near(se, (2.0f64 / 3.0).sqrt(), 1e-12) && near(df, 4.0, 1e-12)
        );
        let [lo, hi] = welch_interval(&[1.0, 2.0, 3.0], &[0.0, 1.0, 2.0]).unwrap();
        assert!(near(hi - 1.0, 2.7764 * se, 1e-3) && near(1.0 - lo, hi - 1.0, 1e-9));
        // The one-sided bound sits inside the two-sided one (t 0.95 < t 0.975).
        let up = welch_upper(&[1.0, 2.0, 3.0], &[0.0, 1.0, 2.0]).unwrap();
        assert!(up < hi && up > 1.0 && near(up - 1.0, 2.1318 * se, 1e-3));
    }

    #[test]
    fn improvement_at_complete_separation_is_not_a_point() {
        // 3 v 3, every X above every Y: a percentile bootstrap says [1, 1]; the score
        // interval reaches well below 1 and stays inside [0, 1].
        let [lo, hi] = improvement_interval(1.0, 3, 3).unwrap();
        assert!(lo > 0.4 && lo < 0.9 && hi == 1.0, "{lo} {hi}");
        let [lo, hi] = improvement_interval(0.5, 3, 3).unwrap();
        assert!(
            lo < 0.2 && hi > 0.8 && near(lo, 1.0 - hi, 1e-9),
            "{lo} {hi}"
        );
        // Ten seeds a side pin it down more.
        let [lo10, _] = improvement_interval(1.0, 10, 10).unwrap();
        assert!(lo10 > lo.max(0.8), "{lo10}");
        assert_eq!(splits(3, 3), 20);
        assert_eq!(splits(10, 10), 184_756);
        // Over envs: narrower than one env's at the same value.
        let [lo5, _] = improvement_over_envs(1.0, &[(3, 3); 5]).unwrap();
        assert!(lo5 > improvement_interval(1.0, 3, 3).unwrap()[0]);
    }

    #[test]
    fn the_gates_interval_is_welchs_up_to_three_seeds() {
        let (x, y) = ([1.0, 2.0, 4.0], [0.0, 3.0, 3.5]);
        let [lo, hi] = iqm_difference(&x, &y).unwrap();
        let [wlo, whi] = welch_interval(&y, &x).unwrap();
        assert!(
            near(lo, wlo, 1e-9) && near(hi, whi, 1e-9),
            "{lo} {hi} vs {wlo} {whi}"
        );
        // One seed on a side: only the other's spread, its n − 1 df.
        let [lo, hi] = iqm_difference(&[1.0], &[1.0, 2.0, 3.0]).unwrap();
        let half = 4.3027 / 3f64.sqrt();
        assert!(
            near(lo, 1.0 - half, 1e-3) && near(hi, 1.0 + half, 1e-3),
            "{lo} {hi}"
        );
        assert_eq!(iqm_difference(&[1.0], &[2.0]), None);
        // Five seeds: the trimmed mean drops the outlier from the point and the spread.
        let [lo, hi] =
            iqm_difference(&[1.0, 1.1, 0.9, 1.0, 1.05], &[1.0, 1.1, 0.9, 1.0, 40.0]).unwrap();
        assert!(lo < 0.0 && hi < 1.0, "{lo} {hi}");
    }

    #[test]
    fn jackknife_and_stratified_intervals() {
        // Seeds with constant episodes 0, 1, 2: the IQM of 300 pooled values is 1 (the
        // middle 150 are the middle seed's 100 and 25 of each other), and leaving a seed
        // out moves it, so the interval has width.
        let (a, b, c) = ([0.0; 100], [1.0; 100], [2.0; 100]);
        let [lo, hi] = iqm_jackknife(&[&a, &b, &c]).unwrap();
        assert!(lo < 1.0 && hi > 1.0, "{lo} {hi}");
        assert_eq!(iqm_jackknife(&[&a]), None);
        let mut v: Vec<f64> = (0..37).map(|i| ((i * 17) % 37) as f64).collect();
        assert_eq!(quick_iqm(&mut v.clone()), iqm(&v));
        v.truncate(3);
        assert_eq!(quick_iqm(&mut v), iqm(&v));
        // Two tasks, one of which has no spread: only the other's variance counts.
        let [lo, hi] = stratified_mean(&[vec![1.0, 2.0, 3.0], vec![5.0, 5.0, 5.0]]).unwrap();
        let half = 4.3027 * (1.0f64 / 3.0).sqrt() / 2.0;
        assert!(
            near(lo, 3.5 - half, 1e-3) && near(hi, 3.5 + half, 1e-3),
            "{lo} {hi}"
        );
        assert_eq!(stratified_mean(&[vec![1.0], vec![2.0]]), None);
    }

    #[test]
    fn a_linear_contrast_by_hand() {
        // Two tasks, weights 1 and −1: (mean 2 − mean 1) − (mean 5 − mean 5) = 1; variance
        // 1/3 + 1/3 (the y side of task 1 and the x of task 2 have no spread: 0).
        let x = vec![vec![1.0, 2.0, 3.0], vec![5.0, 5.0]];
        let y = vec![vec![0.0, 1.0, 2.0], vec![4.0, 6.0]];
        let (v, ci) = linear_contrast(&x, &y, &[1.0, -1.0]).unwrap();
        assert!(near(v, 1.0 - 0.0, 1e-12), "{v}");
        let [lo, hi] = ci.unwrap();
        let var = 1.0 / 3.0 + 1.0 / 3.0 + 0.0 + 2.0 / 2.0;
        // Satterthwaite: parts 1/3 (df 2), 1/3 (df 2), 0 (df 1), 1 (df 1).
        let df = var * var / ((1.0f64 / 9.0) / 2.0 * 2.0 + 1.0);
        let half = t_quantile(0.975, df) * var.sqrt();
        assert!(
            near(hi - v, half, 1e-9) && near(v - lo, half, 1e-9),
            "{lo} {hi}"
        );
        // With one weight it is Welch's interval of that task.
        let (v, ci) = linear_contrast(&x[..1], &y[..1], &[1.0]).unwrap();
        let welch = welch_interval(&x[0], &y[0]).unwrap();
        assert!(near(v, 1.0, 1e-12) && near(ci.unwrap()[0], welch[0], 1e-9));
        // One seed on a side: a value, no interval; a side without seeds: none.
        assert_eq!(
            linear_contrast(&[vec![1.0]], &[vec![0.5, 0.5]], &[2.0]),
            Some((1.0, None))
        );
        assert_eq!(linear_contrast(&[vec![]], &[vec![0.5]], &[2.0]), None);
    }

    #[test]
    fn stratified_jackknife_of_a_mean_is_the_classic_variance() {
        let tasks = vec![vec![1.0, 2.0, 4.0], vec![0.5, 3.0], vec![7.0]];
        // Pooled mean of 6 runs: Σ_t n_t s_t² / N² (the single-run env adds nothing).
        let pooled_mean = |t: &[Vec<f64>]| mean(&t.iter().flatten().copied().collect::<Vec<_>>());
        let (var, sizes) = stratified_jackknife(&tasks, pooled_mean).unwrap();
        let s2 = |x: &[f64]| sample_std(x).unwrap().powi(2);
        let want = (3.0 * s2(&tasks[0]) + 2.0 * s2(&tasks[1])) / 36.0;
        assert!(near(var, want, 1e-12), "{var} {want}");
        assert_eq!(sizes, vec![3, 2]);
        assert_eq!(
            stratified_jackknife(&[vec![1.0], vec![2.0]], pooled_mean),
            None
        );
        // Envs far apart: the median is the middle env's mean, its interval that env's t.
        let far = vec![
            vec![0.0, 0.1, 0.2],
            vec![10.0, 10.5, 11.5],
            vec![20.0, 20.1, 20.3],
        ];
        let [lo, hi] = aggregate_median(&far, 1).unwrap();
        let [slo, shi] = student(&far[1]).unwrap();
        assert!(
            near(lo, slo, 1e-9) && near(hi, shi, 1e-9),
            "{lo} {hi} vs {slo} {shi}"
        );
        // The IQM and the optimality gap have width, and hold their point.
        let [lo, hi] = aggregate_iqm(&far).unwrap();
        let v = stats::aggregate_iqm(&far);
        assert!(lo < v && v < hi);
        let scores = [vec![0.2, 0.5, 0.9], vec![0.1, 1.2, 0.4]];
        let [lo, hi] = optimality_gap(&scores).unwrap();
        let v = stats::optimality_gap(&scores);
        assert!(
            near(v, 2.9 / 6.0, 1e-12) && lo < v && v < hi && hi - lo < 2.0,
            "{lo} {hi}"
        );
    }
}
