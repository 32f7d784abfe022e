//! Learning speed: how early each agent's training return rises, as the area under its
//! training curve (each run's mean training return over the first episodes), then the
//! mean over seeds with its interval, and ABQ − BDQ on it per env and over envs.
//!
//! The paper reads "ABQ converges much faster than BDQ" (its Fig. 4) and "ABQ learns faster"
//! (Fig. 7) off one training curve per agent; with several seeds the claim needs one
//! number per run, and the area under the curve needs no threshold to be chosen. The
//! training returns are what Figs. 3-7 plot: with exploration on (epsilon-greedy for the
//! branching agents, Gaussian noise and the first random steps for DDPG and TD3).
//!
//! Intervals are over seeds only (one value per run): one run's episodes follow one
//! another and are not independent draws, unlike its greedy test episodes.

use super::intervals::Intervals;
use super::stats::{self, Estimate};
use super::table::{pair_of_seeds, Improvement, PairOnEnv, Table};
use serde::{Deserialize, Serialize};

/// The windows, as fractions of a run's training episodes counted from its first: the
/// first quarter (where the paper's curves part) and the whole run.
pub const WINDOWS: [f64; 2] = [0.25, 1.0];

/// The learning-speed tables of a report; empty when no training curve was read.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Learning {
    /// One row per env of `Table::rows` with a training curve, same order.
    pub rows: Vec<LearningRow>,
    /// Per pair of `Table::abq_vs_bdq`, per window of [`WINDOWS`]: P(ABQ > BDQ) on the
    /// per-seed values, averaged over the envs both ran (`None` where they share none).
    pub over_envs: Vec<Vec<Option<Improvement>>>,
}

/// One env's learning speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearningRow {
    /// Env id.
    pub env: String,
    /// One per window of [`WINDOWS`], same order.
    pub windows: Vec<LearningWindow>,
}

/// The first `episodes` training episodes of every run of one env.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearningWindow {
    /// Training episodes covered, from the first: the same for every run of the env (the
    /// window's fraction of its shortest run, rounded up).
    pub episodes: usize,
    /// Per column of `Table::algos`: each finished seed's mean training return over the
    /// window (empty without a training curve).
    pub seed_values: Vec<Vec<f64>>,
    /// Per column: the mean of `seed_values` with its 95% interval (seeds resampled; with
    /// two or more seeds).
    pub cells: Vec<Option<Estimate>>,
    /// Per pair of `Table::abq_vs_bdq`: ABQ − BDQ of the cells and P(ABQ > BDQ) of the
    /// seeds, with their intervals (each side's seeds resampled independently).
    pub abq_vs_bdq: Vec<Option<PairOnEnv>>,
}

/// The learning speed of `table`'s cells from `curves(env, algo)`: the training returns
/// of each finished seed of that cell, one `Vec` per seed, in episode order (empty curves
/// are left out).
pub fn learning(
    table: &Table,
    curves: impl Fn(&str, &str) -> Vec<Vec<f64>>,
    iv: &Intervals,
) -> Learning {
    let column = |name: &str| table.algos.iter().position(|c| c.name == name);
    let pairs: Vec<Option<(usize, usize)>> = table
        .abq_vs_bdq
        .iter()
        .map(|[a, b]| Some((column(a)?, column(b)?)))
        .collect();
    let mut rows = Vec::new();
    for row in &table.rows {
        let runs: Vec<Vec<Vec<f64>>> = table
            .algos
            .iter()
            .map(|c| {
                let mut r = curves(&row.env, &c.name);
                r.retain(|curve| !curve.is_empty());
                r
            })
            .collect();
        let Some(shortest) = runs.iter().flatten().map(Vec::len).min() else {
            continue;
        };
        let windows = WINDOWS
            .iter()
            .map(|fraction| {
                let episodes = ((shortest as f64 * fraction).ceil() as usize).clamp(1, shortest);
                let seed_values: Vec<Vec<f64>> = runs
                    .iter()
                    .map(|seeds| seeds.iter().map(|r| stats::mean(&r[..episodes])).collect())
                    .collect();
                let cells = seed_values
                    .iter()
                    .map(|v| {
                        (!v.is_empty()).then(|| Estimate {
                            value: stats::mean(v),
                            ci95: iv.mean_of_values(v),
                        })
                    })
                    .collect();
                let abq_vs_bdq = pairs
                    .iter()
                    .map(|p| {
                        let (i, j) = (*p)?;
                        let (x, y) = (singletons(&seed_values[i]), singletons(&seed_values[j]));
                        pair_of_seeds(&x, &y, iv)
                    })
                    .collect();
                LearningWindow {
                    episodes,
                    seed_values,
                    cells,
                    abq_vs_bdq,
                }
            })
            .collect();
        rows.push(LearningRow {
            env: row.env.clone(),
            windows,
        });
    }
    let over_envs = pairs
        .iter()
        .map(|p| {
            (0..WINDOWS.len())
                .map(|w| over_envs(table, &rows, (*p)?, w, iv))
                .collect()
        })
        .collect();
    Learning { rows, over_envs }
}

/// Each value as a one-value "seed", so that the seeds-and-episodes bootstrap resamples
/// seeds only.
fn singletons(values: &[f64]) -> Vec<&[f64]> {
    values.iter().map(std::slice::from_ref).collect()
}

/// P(column `i` > column `j`) on window `w`'s per-seed values over the envs both ran.
fn over_envs(
    table: &Table,
    rows: &[LearningRow],
    (i, j): (usize, usize),
    w: usize,
    iv: &Intervals,
) -> Option<Improvement> {
    let shared: Vec<&LearningRow> = rows
        .iter()
        .filter(|r| {
            let v = &r.windows[w].seed_values;
            !v[i].is_empty() && !v[j].is_empty()
        })
        .collect();
    if shared.is_empty() {
        return None;
    }
    let side = |k: usize| -> Vec<Vec<f64>> {
        shared
            .iter()
            .map(|r| r.windows[w].seed_values[k].clone())
            .collect()
    };
    Some(Improvement {
        x: table.algos[i].name.clone(),
        y: table.algos[j].name.clone(),
        envs: shared.iter().map(|r| r.env.clone()).collect(),
        probability: iv.improvement(&side(i), &side(j)),
    })
}
