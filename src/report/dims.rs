//! The paper's thesis as a number: does ABQ's lead over BDQ grow with the number of
//! action dimensions? Per compared pair, each env's difference of normalised test means
//! (so that envs of different reward scales sit on one axis), the envs ordered by their
//! action dimensions, and the least-squares slope of those differences against
//! log2(action dimensions) with its interval.
//!
//! The slope is a fixed linear combination of the per-env differences, Σ_e w_e d_e with
//! w_e = (x_e − x̄) / Σ (x − x̄)², x = log2(dims): what it estimates is the slope through
//! the envs' true gaps, and its variance is Σ w_e² Var(d_e), each env's from its own seeds
//! (as the stratified t of the aggregate mean), with Satterthwaite's df
//! ([`super::calibrated::linear_contrast`]; coverage in [`super::coverage`]). A slope
//! interval above 0 says the gap grows with the action space across these envs.

use super::calibrated;
use super::stats::{self, Estimate};
use super::table::{EnvRow, Table};
use serde::{Deserialize, Serialize};

/// One env of a [`DimsTrend`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DimsPoint {
    /// Env id.
    pub env: String,
    /// Its action dimensions.
    pub action_dims: usize,
    /// X − Y of the normalised test means over seeds, with its Welch 95% interval (two
    /// seeds a side or more).
    pub difference: Estimate,
    /// Seeds a side (X, Y).
    pub seeds: [usize; 2],
}

/// Whether the slope says the gap grows, shrinks or cannot tell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trend {
    /// The slope's 95% interval lies above 0.
    Grows,
    /// It lies below 0.
    Shrinks,
    /// It contains 0.
    Undecided,
}

impl Trend {
    /// As the report prints it.
    pub fn label(self) -> &'static str {
        match self {
            Trend::Grows => "grows with the action dimensions",
            Trend::Shrinks => "shrinks with the action dimensions",
            Trend::Undecided => "undecided",
        }
    }
}

/// One compared pair (X, Y) across envs by action dimensions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DimsTrend {
    /// The columns compared, X then Y.
    pub pair: [String; 2],
    /// The envs where both have a finished seed and a normalised score, by action
    /// dimensions (then by id).
    pub points: Vec<DimsPoint>,
    /// Normalised X − Y per doubling of the action dimensions (the least-squares slope
    /// against log2 dims) with its 95% interval; `None` below three envs or two distinct
    /// dimension counts.
    pub slope: Option<Estimate>,
    /// The slope's verdict, where it has an interval.
    pub trend: Option<Trend>,
    /// Envs that ran both but are left out, with why.
    pub left_out: Vec<(String, String)>,
}

/// The action dimensions of `env` (any kwargs: none changes them), if it is registered.
fn action_dims(env: &str) -> Option<usize> {
    crate::env::registry::find(env).map(|e| e.action_dim)
}

/// The normalised per-seed means of column `algo` on `row`.
fn normalised(table: &Table, row: &EnvRow, algo: &str) -> Option<Vec<f64>> {
    let i = table.algos.iter().position(|a| a.name == algo)?;
    let norm = row.normalization.as_ref()?;
    row.cells[i]
        .seed_means
        .iter()
        .map(|m| norm.normalize(*m))
        .collect()
}

/// The [`DimsTrend`] of every pair the table compares. `excluded` names the envs the
/// aggregates leave out and why (no normalisation, non-default kwargs); they are left out
/// here too, except for "no finished run" of a column this pair does not compare.
pub fn dims_trends(table: &Table, excluded: &[(String, String)]) -> Vec<DimsTrend> {
    table
        .abq_vs_bdq
        .iter()
        .map(|pair| trend_of(table, pair, excluded))
        .collect()
}

fn trend_of(table: &Table, pair: &[String; 2], excluded: &[(String, String)]) -> DimsTrend {
    let mut points = Vec::new();
    let mut left_out = Vec::new();
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for row in &table.rows {
        let (Some(x), Some(y)) = (
            table.cell(&row.env, &pair[0]),
            table.cell(&row.env, &pair[1]),
        ) else {
            continue;
        };
        if x.seed_means.is_empty() || y.seed_means.is_empty() {
            continue;
        }
        let why = excluded
            .iter()
            .find(|(env, why)| *env == row.env && !why.starts_with("no finished run"));
        if let Some((_, why)) = why {
            left_out.push((row.env.clone(), why.clone()));
            continue;
        }
        let Some(dims) = action_dims(&row.env) else {
            left_out.push((row.env.clone(), "not a registered env".into()));
            continue;
        };
        let (Some(nx), Some(ny)) = (
            normalised(table, row, &pair[0]),
            normalised(table, row, &pair[1]),
        ) else {
            left_out.push((row.env.clone(), "no normalised score".into()));
            continue;
        };
        points.push(DimsPoint {
            env: row.env.clone(),
            action_dims: dims,
            difference: Estimate {
                value: stats::mean(&nx) - stats::mean(&ny),
                ci95: calibrated::welch_interval(&nx, &ny),
            },
            seeds: [nx.len(), ny.len()],
        });
        xs.push((dims, nx));
        ys.push(ny);
    }
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        (points[a].action_dims, &points[a].env).cmp(&(points[b].action_dims, &points[b].env))
    });
    let points: Vec<DimsPoint> = order.iter().map(|&i| points[i].clone()).collect();
    let dims: Vec<f64> = xs.iter().map(|(d, _)| (*d as f64).log2()).collect();
    let x_sides: Vec<Vec<f64>> = xs.into_iter().map(|(_, v)| v).collect();
    let slope = slope_weights(&dims).and_then(|w| {
        let (value, ci95) = calibrated::linear_contrast(&x_sides, &ys, &w)?;
        Some(Estimate { value, ci95 })
    });
    let trend = slope.and_then(|s| s.ci95).map(|[lo, hi]| {
        if lo > 0.0 {
            Trend::Grows
        } else if hi < 0.0 {
            Trend::Shrinks
        } else {
            Trend::Undecided
        }
    });
    DimsTrend {
        pair: pair.clone(),
        points,
        slope,
        trend,
        left_out,
    }
}

/// The least-squares slope's weights w_e = (x_e − x̄) / Σ (x − x̄)²: slope = Σ w_e d_e.
/// `None` below three points or with one distinct x.
pub fn slope_weights(x: &[f64]) -> Option<Vec<f64>> {
    if x.len() < 3 {
        return None;
    }
    let m = stats::mean(x);
    let sxx: f64 = x.iter().map(|v| (v - m) * (v - m)).sum();
    (sxx > 1e-12).then(|| x.iter().map(|v| (v - m) / sxx).collect())
}

impl DimsTrend {
    /// The table's rows: env, action dims, X − Y normalised [interval], seeds.
    pub fn rows(&self) -> Vec<Vec<String>> {
        self.points
            .iter()
            .map(|p| {
                vec![
                    p.env.clone(),
                    p.action_dims.to_string(),
                    super::text::fmt_estimate(&p.difference, 3),
                    format!("{} v {}", p.seeds[0], p.seeds[1]),
                ]
            })
            .collect()
    }

    /// The slope as a sentence, e.g. "ABQ − BDQ per doubling of the action dimensions
    /// (5 envs, 1-17 dims): 0.021 [−0.102, 0.144], undecided."; `None` without a slope.
    pub fn sentence(&self) -> Option<String> {
        let slope = self.slope?;
        let (a, b) = (
            super::text::algo_label(&self.pair[0]),
            super::text::algo_label(&self.pair[1]),
        );
        let lo = self.points.iter().map(|p| p.action_dims).min()?;
        let hi = self.points.iter().map(|p| p.action_dims).max()?;
        let verdict = self
            .trend
            .map_or("no interval (one seed a side)", Trend::label);
        Some(format!(
            "{a} − {b} (normalised) per doubling of the action dimensions, the least-squares \
             slope over {} envs of {lo}-{hi} dims: {}, {verdict}.",
            self.points.len(),
            super::text::fmt_estimate(&slope, 3)
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_weights_give_the_least_squares_slope() {
        // y = 2 + 3x exactly: slope 3, whatever the spacing.
        let x = [0.0, 1.0, 2.5, 4.087];
        let w = slope_weights(&x).unwrap();
        let slope: f64 = w.iter().zip(x).map(|(w, x)| w * (2.0 + 3.0 * x)).sum();
        assert!((slope - 3.0).abs() < 1e-12, "{slope}");
        // The weights sum to 0: a common shift of every gap leaves the slope.
        assert!(w.iter().sum::<f64>().abs() < 1e-12);
        assert_eq!(slope_weights(&[1.0, 1.0, 1.0]), None);
        assert_eq!(slope_weights(&[0.0, 1.0]), None);
    }
}
