//! The statistical regression gate: per (env, algorithm), the seeds of the results against
//! the seeds of the baseline, as distributions.
//!
//! Each seed's score is its mean greedy test return, normalised so that 0 is the uniform
//! random policy (`results/normalization.yaml`) and 1 is the baseline's own mean for that
//! cell: a difference of −0.3 means "30% of the baseline's gain over random lost", the
//! same on Pendulum as on Humanoid. The statistic is the difference of IQMs (25% trimmed
//! means, robust to one chaotic seed) of the two seed sets, with the report's calibrated
//! interval: the difference ± t times each side's delete-one-seed jackknife standard
//! error (Welch's t exactly up to three seeds a side, whose coverage `coverage` measures);
//! with `Method::Rliable`, the old 95% percentile bootstrap resampling each side's seeds
//! independently. A cell regresses when the whole interval
//! lies below −δ, δ being the minimum effect worth failing for (`--min-effect`, or the
//! baseline file's `min_effect`). With one seed on each side there is no interval: the
//! point difference is compared with −δ instead.
//!
//! The seed sets need not be the same: a baseline of seeds 0-4 judges results of seeds
//! 10-14 (the false-alarm rate of the gate is measured that way, see docs/statistics.md).

use super::calibrated;
use super::check::Baseline;
use super::intervals::{Intervals, Method};
use super::normalize::Normalization;
use super::stats::{iqm, percentile_interval, Bootstrap, Interval};
use super::Verdict;
use crate::results::{JobEntry, JobStatus};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Minimum effect when neither the flag nor the baseline file sets one: a tenth of the
/// baseline's gain over the random policy. On the CI sweep (five seeds a side) it gave no
/// false alarm in 10 disjoint seed sets and caught every planted change that moves the
/// returns; 0 gave 2 false alarms in 10, 0.25 missed a 30% loss in 2 of 3 (docs/statistics.md,
/// "Regression check").
pub const DEFAULT_MIN_EFFECT: f64 = 0.1;

/// One (env, algorithm) cell of the gate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellCheck {
    /// Env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// Seeds of the baseline.
    pub baseline_seeds: Vec<u64>,
    /// Finished seeds of the results.
    pub result_seeds: Vec<u64>,
    /// IQM of the baseline seeds' test means (return units).
    pub baseline_iqm: f64,
    /// IQM of the results' seeds' test means (return units; none without a finished seed).
    pub ours_iqm: Option<f64>,
    /// The random policy's return (score 0).
    pub random: f64,
    /// Return units per 1.0 of normalised score (baseline mean − random, or the random
    /// policy's spread when the baseline does not beat random).
    pub scale: f64,
    /// Normalised IQM difference, ours − baseline.
    pub diff: Option<f64>,
    /// Its 95% interval (none with one seed on each side).
    pub ci95: Option<Interval>,
    /// The verdict.
    pub verdict: Verdict,
    /// Why a result job failed, from its `failure.json`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub error: Option<String>,
}

/// The statistical gate's whole answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GateReport {
    /// The minimum effect δ (normalised score).
    pub min_effect: f64,
    /// The cells of the baseline, in baseline order, then cells only in the results.
    pub cells: Vec<CellCheck>,
}

/// Test means of the done jobs of `jobs` in (env, algo), by seed.
fn finished(jobs: &[JobEntry], env: &str, algo: &str) -> Vec<(u64, f64)> {
    jobs.iter()
        .filter(|j| j.env == env && j.algo == algo)
        .filter_map(|j| match &j.status {
            JobStatus::Done(s) => Some((j.seed, s.test_mean)),
            _ => None,
        })
        .collect()
}

/// Bootstrap of `iqm(y*) − iqm(x*)`, each side resampled on its own.
fn diff_interval(x: &[f64], y: &[f64], b: &Bootstrap) -> Interval {
    let mut rng = ChaCha8Rng::seed_from_u64(b.seed);
    let (mut sx, mut sy) = (vec![0.0; x.len()], vec![0.0; y.len()]);
    let mut stats = Vec::with_capacity(b.resamples);
    for _ in 0..b.resamples {
        for v in sx.iter_mut() {
            *v = x[rng.gen_range(0..x.len())];
        }
        for v in sy.iter_mut() {
            *v = y[rng.gen_range(0..y.len())];
        }
        stats.push(iqm(&sy) - iqm(&sx));
    }
    percentile_interval(&mut stats)
}

/// Judges every (env, algo) cell of the baseline against the results' seeds.
pub fn gate(
    jobs: &[JobEntry],
    baseline: &Baseline,
    norm: &Normalization,
    min_effect: f64,
    iv: &Intervals,
) -> GateReport {
    let mut cells_seen: Vec<(String, String)> = Vec::new();
    for e in &baseline.entries {
        let k = (e.env.clone(), e.algo.clone());
        if !cells_seen.contains(&k) {
            cells_seen.push(k);
        }
    }
    let mut cells = Vec::new();
    for (env, algo) in &cells_seen {
        let base: Vec<(u64, f64)> = baseline
            .entries
            .iter()
            .filter(|e| &e.env == env && &e.algo == algo)
            .map(|e| (e.seed, e.test_mean))
            .collect();
        let ours = finished(jobs, env, algo);
        let random_entry = norm.envs.iter().find(|n| &n.env == env);
        let random = match baseline.random.get(env) {
            Some(&r) => r,
            None => random_entry.map_or(0.0, |n| n.random),
        };
        let base_means: Vec<f64> = base.iter().map(|b| b.1).collect();
        let base_mean = base_means.iter().sum::<f64>() / base_means.len() as f64;
        let spread = random_entry.map_or(1.0, |n| n.random_std.max(1e-9));
        let scale = if base_mean - random > spread {
            base_mean - random
        } else {
            spread
        };
        let score = |x: f64| (x - random) / scale;
        let bs: Vec<f64> = base_means.iter().map(|&x| score(x)).collect();
        let os: Vec<f64> = ours.iter().map(|o| score(o.1)).collect();
        let failed = jobs.iter().find_map(|j| match &j.status {
            JobStatus::Failed(f) if &j.env == env && &j.algo == algo => Some(f.error.clone()),
            _ => None,
        });
        let mut cell = CellCheck {
            env: env.clone(),
            algo: algo.clone(),
            baseline_seeds: base.iter().map(|b| b.0).collect(),
            result_seeds: ours.iter().map(|o| o.0).collect(),
            baseline_iqm: iqm(&base_means),
            ours_iqm: None,
            random,
            scale,
            diff: None,
            ci95: None,
            verdict: Verdict::Missing,
            error: failed.clone(),
        };
        if failed.is_some() {
            cell.verdict = Verdict::Failed;
        } else if !os.is_empty() {
            let means: Vec<f64> = ours.iter().map(|o| o.1).collect();
            cell.ours_iqm = Some(iqm(&means));
            let d = iqm(&os) - iqm(&bs);
            cell.diff = Some(d);
            let varies = os.len() >= 2 || bs.len() >= 2;
            cell.ci95 = match iv.method {
                Method::Calibrated => calibrated::iqm_difference(&bs, &os),
                Method::Rliable => varies.then(|| diff_interval(&bs, &os, &iv.bootstrap)),
            };
            // The interval's top (or the point) below −δ; NaN fails too.
            let top = cell.ci95.map_or(d, |[_, hi]| hi);
            cell.verdict = if top >= -min_effect {
                Verdict::Ok
            } else {
                Verdict::Regressed
            };
        }
        cells.push(cell);
    }
    for j in jobs {
        if cells_seen.iter().any(|(e, a)| e == &j.env && a == &j.algo)
            || cells.iter().any(|c| c.env == j.env && c.algo == j.algo)
        {
            continue;
        }
        let ours = finished(jobs, &j.env, &j.algo);
        let means: Vec<f64> = ours.iter().map(|o| o.1).collect();
        cells.push(CellCheck {
            env: j.env.clone(),
            algo: j.algo.clone(),
            baseline_seeds: Vec::new(),
            result_seeds: ours.iter().map(|o| o.0).collect(),
            baseline_iqm: f64::NAN,
            ours_iqm: (!means.is_empty()).then(|| iqm(&means)),
            random: f64::NAN,
            scale: f64::NAN,
            diff: None,
            ci95: None,
            verdict: Verdict::New,
            error: None,
        });
    }
    GateReport { min_effect, cells }
}

fn num(x: Option<f64>) -> String {
    x.filter(|v| v.is_finite())
        .map_or("—".to_string(), |v| format!("{v:.1}"))
}

fn seeds(s: &[u64]) -> String {
    match s {
        [] => "—".into(),
        [one] => one.to_string(),
        _ if s.windows(2).all(|w| w[1] == w[0] + 1) => {
            format!("{}-{}", s[0], s[s.len() - 1])
        }
        _ => s.iter().map(u64::to_string).collect::<Vec<_>>().join(","),
    }
}

impl GateReport {
    /// Whether any cell regressed, is missing or failed.
    pub fn regressed(&self) -> bool {
        self.cells.iter().any(|c| c.verdict.is_regression())
    }

    /// How many cells have `verdict`.
    pub fn count(&self, verdict: Verdict) -> usize {
        self.cells.iter().filter(|c| c.verdict == verdict).count()
    }

    /// A plain-text table, one cell per line, and the rule and count last.
    pub fn render_table(&self) -> String {
        let header = [
            "env",
            "algo",
            "baseline seeds",
            "our seeds",
            "baseline IQM",
            "our IQM",
            "diff (normalised)",
            "95% interval",
            "verdict",
        ];
        let mut lines: Vec<Vec<String>> = vec![header.iter().map(|s| s.to_string()).collect()];
        for c in &self.cells {
            let mut verdict = c.verdict.to_string();
            if let Some(e) = &c.error {
                verdict.push_str(&format!(" ({e})"));
            }
            lines.push(vec![
                c.env.clone(),
                c.algo.clone(),
                seeds(&c.baseline_seeds),
                seeds(&c.result_seeds),
                num(Some(c.baseline_iqm)),
                num(c.ours_iqm),
                c.diff.map_or("—".into(), |d| format!("{d:+.3}")),
                c.ci95
                    .map_or("—".into(), |[lo, hi]| format!("[{lo:+.3}, {hi:+.3}]")),
                verdict,
            ]);
        }
        let mut out = super::check::align(&lines, 2..=7);
        out.push_str(&format!(
            "\n{} cells: {} ok, {} REGRESSED, {} missing, {} failed, {} new (not in baseline); \
             a cell regresses when its 95% interval of the IQM difference lies below -{} \
             (score 0: random policy, 1: the baseline's mean): {}\n",
            self.cells.len(),
            self.count(Verdict::Ok),
            self.count(Verdict::Regressed),
            self.count(Verdict::Missing),
            self.count(Verdict::Failed),
            self.count(Verdict::New),
            self.min_effect,
            if self.regressed() { "FAIL" } else { "pass" }
        ));
        out
    }

    /// The report as pretty JSON (with `regressed` at the top level).
    pub fn to_json(&self) -> String {
        #[derive(Serialize)]
        struct Out<'a> {
            mode: &'static str,
            regressed: bool,
            #[serde(flatten)]
            report: &'a GateReport,
        }
        let out = Out {
            mode: "statistical",
            regressed: self.regressed(),
            report: self,
        };
        let mut s = serde_json::to_string_pretty(&out).expect("gate report serialises");
        s.push('\n');
        s
    }
}
