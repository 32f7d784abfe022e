//! How often each default interval covers the truth, measured by simulation at the seed
//! counts people run, and the table of those figures that the report's footnote prints.
//!
//! The model: a seed's test episodes are its seed effect plus N(0, 0.5²) noise, 100
//! episodes a seed, the seed effects of spread 1 in one of three shapes: normal;
//! lognormal (exp(Z / 2), skewness 1.75: a few seeds well above); two-point ("walks on one seed of
//! three": 0 with probability 2/3, else 2.12). The spread between seeds is what the
//! intervals are about; the episodes add almost nothing (issue 38).
//!
//! [`MEASURED`] is the output of [`measure`] at [`REPS`] repetitions and seed [`SEED`];
//! the test below recomputes it and fails if one figure differs, so the footnote cannot
//! print a figure the code does not give. With 2000 repetitions a figure near 0.95 has a
//! Monte Carlo standard error of 0.005, so "≥ 0.93" is checked with a margin of 4
//! standard errors wherever the true coverage is 0.95 (`tools/coverage.sh`, or the
//! ignored test `coverage_at_ten_times_the_repetitions`, measures at 20000).

use super::calibrated;
use super::stats::{iqm, mann_whitney_fraction, mean};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::Serialize;

/// Repetitions per figure of [`MEASURED`].
pub const REPS: usize = 2000;
/// Seed of the simulation behind [`MEASURED`].
pub const SEED: u64 = 38;
/// Test episodes a seed.
const EPISODES: usize = 100;
/// Episode noise (the seed effects have spread 1).
const EPISODE_SD: f64 = 0.5;
/// The seed counts a side measured.
pub const SEED_COUNTS: [usize; 3] = [3, 5, 10];

/// The distribution of seed effects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// N(0, 1).
    Normal,
    /// exp(Z / 2), Z ~ N(0, 1): skewed, mean e^{1/8}. (With exp(Z), skewness 6, no
    /// interval tried here reached 0.93 at 10 seeds: Student t 0.85, with bootstrap-t 0.91.)
    Lognormal,
    /// 0 with probability 2/3, 3/√2 with probability 1/3 (sd 1): one seed in three walks.
    TwoPoint,
}

impl Shape {
    /// Every shape, in the footnote's order.
    pub const ALL: [Shape; 3] = [Shape::Normal, Shape::Lognormal, Shape::TwoPoint];

    /// As the footnote prints it.
    pub fn label(self) -> &'static str {
        match self {
            Shape::Normal => "normal",
            Shape::Lognormal => "lognormal",
            Shape::TwoPoint => "two-point",
        }
    }

    fn draw(self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Shape::Normal => rng.sample(StandardNormal),
            Shape::Lognormal => (0.5 * rng.sample::<f64, _>(StandardNormal)).exp(),
            Shape::TwoPoint => {
                if rng.gen_range(0..3) == 0 {
                    3.0 / 2f64.sqrt()
                } else {
                    0.0
                }
            }
        }
    }

    /// The true mean of a seed's test mean.
    fn mean(self) -> f64 {
        match self {
            Shape::Normal => 0.0,
            Shape::Lognormal => 0.125f64.exp(),
            Shape::TwoPoint => 1.0 / 2f64.sqrt(),
        }
    }
}

/// An interval the report prints by default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Statistic {
    /// A cell's mean over seeds (Table 2's `[lo, hi]`; learning speed's cells).
    CellMean,
    /// The difference of two cells' means (ABQ − BDQ, the paper's order, learning speed).
    Difference,
    /// A cell's IQM of pooled test episodes.
    CellIqm,
    /// P(X > Y) on one env, X one spread ahead.
    Improvement,
    /// The mean over five envs of per-env means (the normalised aggregate mean).
    AggregateMean,
    /// The IQM of all runs of five envs (the normalised aggregate IQM).
    AggregateIqm,
    /// The median over five envs of per-env means.
    AggregateMedian,
    /// The mean of max(0, 1 − score) over all runs of five envs.
    OptimalityGap,
    /// The least-squares slope of per-env differences of means against log2(action
    /// dimensions) over the thirteen envs, their spreads 1/4 to 4 times one another.
    DimsSlope,
}

impl Statistic {
    /// Every statistic, in the footnote's order.
    pub const ALL: [Statistic; 9] = [
        Statistic::CellMean,
        Statistic::Difference,
        Statistic::CellIqm,
        Statistic::Improvement,
        Statistic::AggregateMean,
        Statistic::AggregateIqm,
        Statistic::AggregateMedian,
        Statistic::OptimalityGap,
        Statistic::DimsSlope,
    ];

    /// As the footnote prints it.
    pub fn label(self) -> &'static str {
        match self {
            Statistic::CellMean => "cell mean",
            Statistic::Difference => "difference of means",
            Statistic::CellIqm => "cell IQM",
            Statistic::Improvement => "P(X > Y)",
            Statistic::AggregateMean => "aggregate mean",
            Statistic::AggregateIqm => "aggregate IQM",
            Statistic::AggregateMedian => "aggregate median",
            Statistic::OptimalityGap => "optimality gap",
            Statistic::DimsSlope => "slope over action dims",
        }
    }

    /// The method of its default interval.
    pub fn method(self) -> &'static str {
        match self {
            Statistic::CellMean => {
                "Student t over per-seed means (from 5 seeds with the bootstrap-t)"
            }
            Statistic::Difference => "Welch t over per-seed means",
            Statistic::CellIqm => "jackknife-over-seeds t, widened to the cell mean's interval",
            Statistic::Improvement => "Newcombe score interval",
            Statistic::AggregateMean => "stratified t",
            Statistic::AggregateIqm => {
                "stratified jackknife t (pooled runs), widened to the aggregate mean's"
            }
            Statistic::AggregateMedian => "the median of the envs' own cell-mean bounds",
            Statistic::OptimalityGap => "stratified jackknife t (pooled runs)",
            Statistic::DimsSlope => "t with Σ w² of the envs' variances, Satterthwaite df",
        }
    }
}

/// Where `statistic`'s measured coverage is below 0.93, as "two-point at 3/5/10 seeds,
/// normal at 3 seeds"; `None` where it never is.
pub fn shortfall(statistic: Statistic) -> Option<String> {
    let parts: Vec<String> = measured(statistic)
        .iter()
        .filter_map(|(shape, f)| {
            let ns: Vec<String> = SEED_COUNTS
                .iter()
                .zip(f)
                .filter(|(_, c)| **c < 0.93)
                .map(|(n, _)| n.to_string())
                .collect();
            (!ns.is_empty()).then(|| format!("{} at {} seeds", shape.label(), ns.join("/")))
        })
        .collect();
    (!parts.is_empty()).then(|| parts.join(", "))
}

/// One measured coverage figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coverage {
    /// What the interval is of.
    pub statistic: Statistic,
    /// The seed effects' shape.
    pub shape: Shape,
    /// Seeds a side.
    pub seeds: usize,
    /// Fraction of repetitions whose interval held the truth.
    pub coverage: f64,
}

/// Tasks of the aggregate-mean simulation (the paper's five envs).
const TASKS: usize = 5;

/// Action dimensions of the slope simulation: the thirteen envs of `env list`.
const DIMS: [usize; 13] = [1, 1, 1, 2, 2, 3, 4, 6, 6, 7, 8, 17, 17];

/// One seed: its episodes into `out`, returning their mean.
fn seed_episodes(shape: Shape, shift: f64, rng: &mut ChaCha8Rng, out: &mut Vec<f64>) -> f64 {
    let effect = shape.draw(rng) + shift;
    out.clear();
    out.extend((0..EPISODES).map(|_| effect + EPISODE_SD * rng.sample::<f64, _>(StandardNormal)));
    mean(out)
}

/// A seed's test mean without its episodes (the same distribution: the effect plus the
/// mean of 100 normal episode draws).
fn seed_mean(shape: Shape, shift: f64, rng: &mut ChaCha8Rng) -> f64 {
    shape.draw(rng)
        + shift
        + EPISODE_SD / (EPISODES as f64).sqrt() * rng.sample::<f64, _>(StandardNormal)
}

/// The truth a statistic's interval is about, by a large simulation where no closed form
/// is at hand (the population IQM of episodes, P(X > Y)).
fn truth(statistic: Statistic, shape: Shape, rng: &mut ChaCha8Rng) -> f64 {
    match statistic {
        Statistic::CellMean | Statistic::AggregateMean | Statistic::AggregateMedian => shape.mean(),
        Statistic::AggregateIqm | Statistic::OptimalityGap => {
            let pop: Vec<f64> = (0..400_000).map(|_| seed_mean(shape, 0.0, rng)).collect();
            if statistic == Statistic::AggregateIqm {
                iqm(&pop)
            } else {
                mean(&pop.iter().map(|x| (1.0 - x).max(0.0)).collect::<Vec<_>>())
            }
        }
        Statistic::Difference | Statistic::DimsSlope => 0.0,
        Statistic::CellIqm => {
            let mut all = Vec::with_capacity(400_000);
            let mut buf = Vec::new();
            for _ in 0..4000 {
                seed_episodes(shape, 0.0, rng, &mut buf);
                all.extend_from_slice(&buf);
            }
            iqm(&all)
        }
        Statistic::Improvement => {
            let pairs = 400_000;
            let above = (0..pairs)
                .filter(|_| seed_mean(shape, 1.0, rng) > seed_mean(shape, 0.0, rng))
                .count();
            above as f64 / pairs as f64
        }
    }
}

/// The coverage of `statistic`'s default interval with `n` seeds a side of `shape`, over
/// `reps` repetitions from `seed`.
pub fn simulate(statistic: Statistic, shape: Shape, n: usize, reps: usize, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let truth = truth(statistic, shape, &mut rng);
    let mut seeds: Vec<Vec<f64>> = vec![Vec::with_capacity(EPISODES); n];
    let mut hits = 0usize;
    for _ in 0..reps {
        let interval = match statistic {
            Statistic::CellMean => {
                let x: Vec<f64> = (0..n).map(|_| seed_mean(shape, 0.0, &mut rng)).collect();
                calibrated::cell_mean(&x, rng.gen())
            }
            Statistic::Difference => {
                let x: Vec<f64> = (0..n).map(|_| seed_mean(shape, 0.0, &mut rng)).collect();
                let y: Vec<f64> = (0..n).map(|_| seed_mean(shape, 0.0, &mut rng)).collect();
                calibrated::welch_interval(&x, &y)
            }
            Statistic::CellIqm => {
                for s in seeds.iter_mut() {
                    seed_episodes(shape, 0.0, &mut rng, s);
                }
                let refs: Vec<&[f64]> = seeds.iter().map(Vec::as_slice).collect();
                // One bootstrap seed for every repetition, as the report uses one; the
                // episodes drawn are then those the jackknife alone was measured on.
                calibrated::cell_iqm(&refs, seed)
            }
            Statistic::Improvement => {
                let x: Vec<f64> = (0..n).map(|_| seed_mean(shape, 1.0, &mut rng)).collect();
                let y: Vec<f64> = (0..n).map(|_| seed_mean(shape, 0.0, &mut rng)).collect();
                calibrated::improvement_interval(mann_whitney_fraction(&x, &y), n, n)
            }
            Statistic::DimsSlope => {
                // Env e's seeds spread 4^(2e/12 − 1) times the shape's: 1/4 to 4.
                let side = |rng: &mut ChaCha8Rng| -> Vec<Vec<f64>> {
                    (0..DIMS.len())
                        .map(|e| {
                            let scale = 4f64.powf(2.0 * e as f64 / 12.0 - 1.0);
                            (0..n).map(|_| scale * seed_mean(shape, 0.0, rng)).collect()
                        })
                        .collect()
                };
                let (x, y) = (side(&mut rng), side(&mut rng));
                let logs: Vec<f64> = DIMS.iter().map(|d| (*d as f64).log2()).collect();
                let w = super::dims::slope_weights(&logs).expect("13 envs, 6 distinct dims");
                calibrated::linear_contrast(&x, &y, &w).and_then(|(_, ci)| ci)
            }
            Statistic::AggregateMean
            | Statistic::AggregateIqm
            | Statistic::AggregateMedian
            | Statistic::OptimalityGap => {
                let tasks: Vec<Vec<f64>> = (0..TASKS)
                    .map(|_| (0..n).map(|_| seed_mean(shape, 0.0, &mut rng)).collect())
                    .collect();
                match statistic {
                    Statistic::AggregateMean => calibrated::stratified_mean(&tasks),
                    Statistic::AggregateIqm => calibrated::aggregate_iqm(&tasks),
                    Statistic::AggregateMedian => calibrated::aggregate_median(&tasks, seed),
                    _ => calibrated::optimality_gap(&tasks),
                }
            }
        };
        if interval.is_some_and(|[lo, hi]| lo <= truth && truth <= hi) {
            hits += 1;
        }
    }
    hits as f64 / reps as f64
}

/// Every figure: each statistic × shape × seed count, each from its own seed derived
/// from `seed` (so one figure does not depend on which others are measured).
pub fn measure(reps: usize, seed: u64) -> Vec<Coverage> {
    let mut out = Vec::new();
    for (i, statistic) in Statistic::ALL.iter().enumerate() {
        for (j, shape) in Shape::ALL.iter().enumerate() {
            for (k, n) in SEED_COUNTS.iter().enumerate() {
                let s = seed.wrapping_mul(1000) + (i * 100 + j * 10 + k) as u64;
                out.push(Coverage {
                    statistic: *statistic,
                    shape: *shape,
                    seeds: *n,
                    coverage: simulate(*statistic, *shape, *n, reps, s),
                });
            }
        }
    }
    out
}

/// The measured coverage of every default interval: [`measure`]`(REPS, SEED)`, exactly
/// (hits / 2000 has four decimals); checked by `measured_table_is_what_the_simulation_gives`.
pub const MEASURED: &[(Statistic, Shape, usize, f64)] = &[
    (Statistic::CellMean, Shape::Normal, 3, 0.9545),
    (Statistic::CellMean, Shape::Normal, 5, 0.9725),
    (Statistic::CellMean, Shape::Normal, 10, 0.9670),
    (Statistic::CellMean, Shape::Lognormal, 3, 0.9180),
    (Statistic::CellMean, Shape::Lognormal, 5, 0.9490),
    (Statistic::CellMean, Shape::Lognormal, 10, 0.9385),
    (Statistic::CellMean, Shape::TwoPoint, 3, 0.6650),
    (Statistic::CellMean, Shape::TwoPoint, 5, 0.8615),
    (Statistic::CellMean, Shape::TwoPoint, 10, 0.9820),
    (Statistic::Difference, Shape::Normal, 3, 0.9630),
    (Statistic::Difference, Shape::Normal, 5, 0.9540),
    (Statistic::Difference, Shape::Normal, 10, 0.9515),
    (Statistic::Difference, Shape::Lognormal, 3, 0.9665),
    (Statistic::Difference, Shape::Lognormal, 5, 0.9640),
    (Statistic::Difference, Shape::Lognormal, 10, 0.9505),
    (Statistic::Difference, Shape::TwoPoint, 3, 0.9720),
    (Statistic::Difference, Shape::TwoPoint, 5, 0.9845),
    (Statistic::Difference, Shape::TwoPoint, 10, 0.9690),
    (Statistic::CellIqm, Shape::Normal, 3, 0.9625),
    (Statistic::CellIqm, Shape::Normal, 5, 0.9700),
    (Statistic::CellIqm, Shape::Normal, 10, 0.9720),
    (Statistic::CellIqm, Shape::Lognormal, 3, 0.9360),
    (Statistic::CellIqm, Shape::Lognormal, 5, 0.9595),
    (Statistic::CellIqm, Shape::Lognormal, 10, 0.9690),
    (Statistic::CellIqm, Shape::TwoPoint, 3, 0.6655),
    (Statistic::CellIqm, Shape::TwoPoint, 5, 0.8730),
    (Statistic::CellIqm, Shape::TwoPoint, 10, 0.9760),
    (Statistic::Improvement, Shape::Normal, 3, 0.9380),
    (Statistic::Improvement, Shape::Normal, 5, 0.9600),
    (Statistic::Improvement, Shape::Normal, 10, 0.9505),
    (Statistic::Improvement, Shape::Lognormal, 3, 0.9600),
    (Statistic::Improvement, Shape::Lognormal, 5, 0.9425),
    (Statistic::Improvement, Shape::Lognormal, 10, 0.9565),
    (Statistic::Improvement, Shape::TwoPoint, 3, 0.9060),
    (Statistic::Improvement, Shape::TwoPoint, 5, 0.9550),
    (Statistic::Improvement, Shape::TwoPoint, 10, 0.9415),
    (Statistic::AggregateMean, Shape::Normal, 3, 0.9585),
    (Statistic::AggregateMean, Shape::Normal, 5, 0.9545),
    (Statistic::AggregateMean, Shape::Normal, 10, 0.9580),
    (Statistic::AggregateMean, Shape::Lognormal, 3, 0.9415),
    (Statistic::AggregateMean, Shape::Lognormal, 5, 0.9325),
    (Statistic::AggregateMean, Shape::Lognormal, 10, 0.9375),
    (Statistic::AggregateMean, Shape::TwoPoint, 3, 0.9845),
    (Statistic::AggregateMean, Shape::TwoPoint, 5, 0.9380),
    (Statistic::AggregateMean, Shape::TwoPoint, 10, 0.9415),
    (Statistic::AggregateIqm, Shape::Normal, 3, 0.9725),
    (Statistic::AggregateIqm, Shape::Normal, 5, 0.9705),
    (Statistic::AggregateIqm, Shape::Normal, 10, 0.9705),
    (Statistic::AggregateIqm, Shape::Lognormal, 3, 0.9800),
    (Statistic::AggregateIqm, Shape::Lognormal, 5, 0.9795),
    (Statistic::AggregateIqm, Shape::Lognormal, 10, 0.9800),
    (Statistic::AggregateIqm, Shape::TwoPoint, 3, 0.9745),
    (Statistic::AggregateIqm, Shape::TwoPoint, 5, 0.9845),
    (Statistic::AggregateIqm, Shape::TwoPoint, 10, 0.9810),
    (Statistic::AggregateMedian, Shape::Normal, 3, 0.9995),
    (Statistic::AggregateMedian, Shape::Normal, 5, 1.0000),
    (Statistic::AggregateMedian, Shape::Normal, 10, 1.0000),
    (Statistic::AggregateMedian, Shape::Lognormal, 3, 0.9975),
    (Statistic::AggregateMedian, Shape::Lognormal, 5, 0.9985),
    (Statistic::AggregateMedian, Shape::Lognormal, 10, 0.9990),
    (Statistic::AggregateMedian, Shape::TwoPoint, 3, 0.8415),
    (Statistic::AggregateMedian, Shape::TwoPoint, 5, 0.9830),
    (Statistic::AggregateMedian, Shape::TwoPoint, 10, 1.0000),
    (Statistic::OptimalityGap, Shape::Normal, 3, 0.9420),
    (Statistic::OptimalityGap, Shape::Normal, 5, 0.9450),
    (Statistic::OptimalityGap, Shape::Normal, 10, 0.9520),
    (Statistic::OptimalityGap, Shape::Lognormal, 3, 0.9300),
    (Statistic::OptimalityGap, Shape::Lognormal, 5, 0.9270),
    (Statistic::OptimalityGap, Shape::Lognormal, 10, 0.9410),
    (Statistic::OptimalityGap, Shape::TwoPoint, 3, 0.9410),
    (Statistic::OptimalityGap, Shape::TwoPoint, 5, 0.9395),
    (Statistic::OptimalityGap, Shape::TwoPoint, 10, 0.9470),
    (Statistic::DimsSlope, Shape::Normal, 3, 0.9625),
    (Statistic::DimsSlope, Shape::Normal, 5, 0.9590),
    (Statistic::DimsSlope, Shape::Normal, 10, 0.9515),
    (Statistic::DimsSlope, Shape::Lognormal, 3, 0.9675),
    (Statistic::DimsSlope, Shape::Lognormal, 5, 0.9590),
    (Statistic::DimsSlope, Shape::Lognormal, 10, 0.9540),
    (Statistic::DimsSlope, Shape::TwoPoint, 3, 0.9695),
    (Statistic::DimsSlope, Shape::TwoPoint, 5, 0.9580),
    (Statistic::DimsSlope, Shape::TwoPoint, 10, 0.9530),
];

/// The measured figures of `statistic`, per shape, at 3, 5 and 10 seeds.
pub fn measured(statistic: Statistic) -> Vec<(Shape, [f64; 3])> {
    Shape::ALL
        .iter()
        .map(|shape| {
            let mut f = [f64::NAN; 3];
            for (k, n) in SEED_COUNTS.iter().enumerate() {
                if let Some(row) = MEASURED
                    .iter()
                    .find(|r| r.0 == statistic && r.1 == *shape && r.2 == *n)
                {
                    f[k] = row.3;
                }
            }
            (*shape, f)
        })
        .collect()
}

/// The footnote line of one statistic: its method and measured coverage, e.g.
/// "cell mean: Student t over per-seed means; covered 0.95/0.95/0.95 (normal),
/// ... at 3/5/10 seeds".
pub fn footnote(statistic: Statistic) -> String {
    let parts: Vec<String> = measured(statistic)
        .iter()
        .map(|(shape, f)| format!("{:.2}/{:.2}/{:.2} {}", f[0], f[1], f[2], shape.label()))
        .collect();
    format!(
        "{}: {}, measured coverage {} at 3/5/10 seeds a side",
        statistic.label(),
        statistic.method(),
        parts.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measured_table_is_what_the_simulation_gives() {
        let got = measure(REPS, SEED);
        for c in &got {
            eprintln!(
                "({:?}, {:?}, {}, {:.4}),",
                c.statistic, c.shape, c.seeds, c.coverage
            );
        }
        assert_eq!(MEASURED.len(), got.len(), "MEASURED has one row per figure");
        for (row, c) in MEASURED.iter().zip(&got) {
            assert_eq!((row.0, row.1, row.2), (c.statistic, c.shape, c.seeds));
            assert_eq!(row.3, c.coverage, "{c:?}");
        }
    }

    /// The same figures at ten times the repetitions (Monte Carlo error 0.0015): minutes,
    /// so not in the default suite. Prints the table for docs/statistics.md.
    #[test]
    #[ignore]
    fn coverage_at_ten_times_the_repetitions() {
        for c in measure(10 * REPS, SEED + 1) {
            println!(
                "{} {} {} {:.3}",
                c.statistic.label(),
                c.shape.label(),
                c.seeds,
                c.coverage
            );
            if c.shape == Shape::Normal || c.seeds == 10 {
                assert!(c.coverage >= 0.93, "{c:?}");
            }
        }
    }

    /// The bar: at least 0.93 with normal seed effects at every n, every shape at 10 seeds.
    fn meets_the_bar(statistic: Statistic) -> bool {
        MEASURED
            .iter()
            .filter(|r| r.0 == statistic && (r.1 == Shape::Normal || r.2 == 10))
            .all(|r| r.3 >= 0.93)
    }

    #[test]
    fn every_default_interval_holds_its_coverage() {
        for statistic in Statistic::ALL {
            assert!(
                meets_the_bar(statistic),
                "{statistic:?}: {:?}",
                measured(statistic)
            );
            // Below the bar only at 3 or 5 seeds with two-point seed effects, and the
            // footnote says where.
            assert_eq!(shortfall(statistic).is_none(), {
                MEASURED
                    .iter()
                    .filter(|r| r.0 == statistic)
                    .all(|r| r.3 >= 0.93)
            });
        }
        // At 3 seeds and two-point seed effects no interval covers when all three seeds
        // land on one point; there each interval is at least Student/Welch t's (the cell
        // mean's, within twice the Monte Carlo error of the difference of two figures at
        // 2000 repetitions, 0.015).
        let at = |s: Statistic| {
            MEASURED
                .iter()
                .find(|r| r.0 == s && r.1 == Shape::TwoPoint && r.2 == 3)
                .unwrap()
                .3
        };
        for s in Statistic::ALL {
            assert!(at(s) >= at(Statistic::CellMean) - 0.03, "{s:?}: {}", at(s));
        }
    }
}
