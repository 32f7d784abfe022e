//! The seed planner: per env, how many seeds a side a comparison of two columns needs to
//! decide the paper's gap (Table 2) and a stated gap, at a stated power, from the spread
//! the seeds so far show; and the extra seeds written as a sweep file.
//!
//! The test is the one the report's verdicts read: two-sided Welch t at 5% over per-seed
//! means ([`super::dist::welch_power`]). Three seeds estimate a spread poorly, so every
//! count comes with a range: the counts at the ends of the 80% chi-square interval of
//! the spread (Welch-Satterthwaite's df of the two sides' variances). At 3 v 3 that
//! interval is about 0.72-1.94 times the observed sd.

use super::dist::{chi2_quantile, welch_df, welch_power};
use super::paper::paper_row;
use super::table::Table;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// Level of the test the counts are for (two-sided).
pub const ALPHA: f64 = 0.05;
/// Coverage of the spread's interval behind each count's range.
pub const SPREAD_LEVEL: f64 = 0.80;

/// What to plan for.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOptions {
    /// The two columns compared, X − Y (e.g. abq, bdq).
    pub pair: [String; 2],
    /// The stated gap.
    pub gap: StatedGap,
    /// The power wanted (e.g. 0.8).
    pub power: f64,
    /// The most seeds a side worth proposing: a count above it is "not within".
    pub max_seeds: usize,
}

/// A gap stated in return units, or relative to |Y|'s mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StatedGap {
    /// Return units.
    Absolute(f64),
    /// Percent of |mean of Y|.
    Relative(f64),
}

/// Seeds a side needed for one gap.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Need {
    /// The gap in return units (its sign ignored: the test is two-sided).
    pub gap: f64,
    /// Power at the seeds there are now (the smaller side's count a side).
    pub power_now: f64,
    /// Seeds a side for the power wanted at the observed spread; `None`: more than
    /// [`CAP`].
    pub seeds: Option<usize>,
    /// Whether `seeds` is within the plan's `max_seeds` (what `--write` writes).
    pub within_max: bool,
    /// The same at the low and the high end of the spread's interval.
    pub range: [Option<usize>; 2],
}

/// One env's plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvPlan {
    /// Env id.
    pub env: String,
    /// Finished seeds of X and of Y.
    pub seeds: [Vec<u64>; 2],
    /// Sample sd of the per-seed means of X and of Y.
    pub sd: [f64; 2],
    /// Ours, mean X − mean Y.
    pub difference: f64,
    /// The paper's gap (Table 2, X − Y), if the paper has both.
    pub paper: Option<Need>,
    /// The stated gap.
    pub stated: Need,
}

/// The whole plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    /// X and Y.
    pub pair: [String; 2],
    /// Power wanted.
    pub power: f64,
    /// Test level, two-sided.
    pub alpha: f64,
    /// The stated gap as given.
    pub stated_gap: StatedGap,
    /// Most seeds a side proposed.
    pub max_seeds: usize,
    /// Envs where both columns have two or more finished seeds.
    pub envs: Vec<EnvPlan>,
    /// Envs left out, and why.
    pub skipped: Vec<(String, String)>,
}

/// The largest count the planner computes: beyond it, "more than" (a gap near 0).
pub const CAP: usize = 1_000_000;

/// Seeds a side (2..=max) for `power` to detect `gap` with true sds `s`; `None` above max.
/// Power grows with n, so doubling then halving finds it in a few dozen evaluations.
pub fn seeds_needed(gap: f64, s: [f64; 2], power: f64, max: usize) -> Option<usize> {
    let enough = |n: usize| welch_power(gap, s[0], n as f64, s[1], n as f64, ALPHA) >= power;
    if max < 2 {
        return None;
    }
    if enough(2) {
        return Some(2);
    }
    // Invariant: not enough at lo, enough at hi.
    let (mut lo, mut hi) = (2, 4.min(max));
    while !enough(hi) {
        if hi >= max {
            return None;
        }
        lo = hi;
        hi = (hi * 2).min(max);
    }
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if enough(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// The factors of the sds at the ends of the [`SPREAD_LEVEL`] chi-square interval, for
/// sample variances `v` from `n` seeds a side.
pub fn spread_factors(v: [f64; 2], n: [usize; 2]) -> [f64; 2] {
    let df = welch_df(v[0], n[0] as f64, v[1], n[1] as f64);
    let df = if df.is_finite() && df > 0.0 {
        df
    } else {
        (n[0].min(n[1]) - 1) as f64
    };
    let tail = (1.0 - SPREAD_LEVEL) / 2.0;
    [
        (df / chi2_quantile(1.0 - tail, df)).sqrt(),
        (df / chi2_quantile(tail, df)).sqrt(),
    ]
}

/// [`Need`] of `gap` from sds `s` of `n` seeds a side.
pub fn need(gap: f64, s: [f64; 2], n: [usize; 2], power: f64, max: usize) -> Need {
    let f = spread_factors([s[0] * s[0], s[1] * s[1]], n);
    let at = |k: f64| seeds_needed(gap, [s[0] * k, s[1] * k], power, CAP);
    let seeds = at(1.0);
    Need {
        gap: gap.abs(),
        power_now: welch_power(gap, s[0], n[0] as f64, s[1], n[1] as f64, ALPHA),
        within_max: seeds.is_some_and(|k| k <= max),
        seeds,
        range: [at(f[0]), at(f[1])],
    }
}

/// The plan of `table`'s envs for `opts.pair`.
pub fn plan(table: &Table, opts: &PlanOptions) -> Plan {
    let [x, y] = &opts.pair;
    let kind = |name: &str| {
        table
            .algos
            .iter()
            .find(|c| c.name == name)
            .and_then(|c| c.kind)
    };
    let mut envs = Vec::new();
    let mut skipped = Vec::new();
    for row in &table.rows {
        let (Some(cx), Some(cy)) = (table.cell(&row.env, x), table.cell(&row.env, y)) else {
            skipped.push((row.env.clone(), format!("no column {x} or {y}")));
            continue;
        };
        let (Some(sx), Some(sy)) = (cx.std, cy.std) else {
            skipped.push((
                row.env.clone(),
                "fewer than two finished seeds on a side".into(),
            ));
            continue;
        };
        let (mx, my) = (cx.mean.unwrap_or(f64::NAN), cy.mean.unwrap_or(f64::NAN));
        let s = [sx, sy];
        let n = [cx.seeds.len(), cy.seeds.len()];
        let paper_gap = match (kind(x), kind(y)) {
            (Some(kx), Some(ky)) => {
                paper_row(&row.env).and_then(|p| Some(p.value(kx.name())? - p.value(ky.name())?))
            }
            _ => None,
        };
        let stated = match opts.gap {
            StatedGap::Absolute(g) => g,
            StatedGap::Relative(p) => my.abs() * p / 100.0,
        };
        envs.push(EnvPlan {
            env: row.env.clone(),
            seeds: [cx.seeds.clone(), cy.seeds.clone()],
            sd: s,
            difference: mx - my,
            paper: paper_gap.map(|g| need(g, s, n, opts.power, opts.max_seeds)),
            stated: need(stated, s, n, opts.power, opts.max_seeds),
        });
    }
    Plan {
        pair: opts.pair.clone(),
        power: opts.power,
        alpha: ALPHA,
        stated_gap: opts.gap,
        max_seeds: opts.max_seeds,
        envs,
        skipped,
    }
}

fn count(n: Option<usize>) -> String {
    n.map_or(format!(">{CAP}"), |n| n.to_string())
}

fn need_text(n: &Need) -> String {
    format!(
        "{}{} ({} to {}), power now {:.2}",
        count(n.seeds),
        if n.within_max { "" } else { "*" },
        count(n.range[0]),
        count(n.range[1]),
        n.power_now
    )
}

impl Plan {
    /// The plan as a markdown table with its legend.
    pub fn render(&self) -> String {
        let [x, y] = &self.pair;
        let stated = match self.stated_gap {
            StatedGap::Absolute(g) => format!("a gap of {g}"),
            StatedGap::Relative(p) => format!("a gap of {p}% of |{y}|"),
        };
        let mut out = format!(
            "| Env | Seeds {x} v {y} | sd {x} / {y} | Ours {x} − {y} | Paper's gap | Seeds a side for it | Stated gap | Seeds a side for it |\n|---|---:|---:|---:|---:|---:|---:|---:|\n"
        );
        for e in &self.envs {
            let (pg, pn) = match &e.paper {
                Some(n) => (format!("{:.1}", n.gap), need_text(n)),
                None => ("—".into(), "—".into()),
            };
            out.push_str(&format!(
                "| {} | {} v {} | {:.1} / {:.1} | {:+.1} | {} | {} | {:.1} | {} |\n",
                e.env,
                e.seeds[0].len(),
                e.seeds[1].len(),
                e.sd[0],
                e.sd[1],
                e.difference,
                pg,
                pn,
                e.stated.gap,
                need_text(&e.stated)
            ));
        }
        out.push_str(&format!(
            "\nSeeds a side for a two-sided Welch t test at {} to detect the gap with power {}, \
             at the observed sd of the per-seed means (range: at the ends of its {:.0}% \
             chi-square interval); *: more than --max-seeds {}, so --write leaves it out. \
             Stated gap: {stated}.\n",
            self.alpha,
            self.power,
            SPREAD_LEVEL * 100.0,
            self.max_seeds
        ));
        for (env, why) in &self.skipped {
            out.push_str(&format!("{env}: not planned: {why}.\n"));
        }
        out
    }

    /// The extra seeds per env and column: up to the count the paper's gap needs at the
    /// observed spread, the next unused seeds; envs without a paper gap, or whose count is
    /// above `max_seeds`, get none (the stated gap is for reading, not for running).
    pub fn extra_seeds(&self) -> Vec<(String, [Vec<u64>; 2])> {
        self.envs
            .iter()
            .filter_map(|e| {
                let need = e.paper.as_ref()?;
                let n = need.seeds.filter(|_| need.within_max)?;
                let more = |have: &[u64]| -> Vec<u64> {
                    let mut next = have.iter().max().map_or(0, |m| m + 1);
                    let mut v = Vec::new();
                    while have.len() + v.len() < n {
                        v.push(next);
                        next += 1;
                    }
                    v
                };
                let add = [more(&e.seeds[0]), more(&e.seeds[1])];
                (!add[0].is_empty() || !add[1].is_empty()).then(|| (e.env.clone(), add))
            })
            .collect()
    }
}

/// Errors of [`write_sweep`].
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// A job's config.yaml is missing or does not parse.
    #[error("{path}: {message}")]
    Config { path: String, message: String },
    /// The jobs of one column differ in configuration between envs in a way a sweep file
    /// cannot say without per-env overrides.
    #[error("{0}")]
    Inconsistent(String),
}

/// The job config of (env, algo)'s first finished seed under `root`, as YAML.
fn job_config(
    root: &Path,
    env: &str,
    algo: &str,
    seed: u64,
) -> Result<serde_yaml::Mapping, PlanError> {
    let path = crate::results::job_dir(root, env, algo, seed).join("config.yaml");
    let err = |message: String| PlanError::Config {
        path: path.display().to_string(),
        message,
    };
    let text = std::fs::read_to_string(&path).map_err(|e| err(e.to_string()))?;
    match serde_yaml::from_str(&text).map_err(|e| err(e.to_string()))? {
        serde_yaml::Value::Mapping(m) => Ok(m),
        _ => Err(err("expected a mapping".into())),
    }
}

/// A sweep file running `plan`'s extra seeds (see [`Plan::extra_seeds`]) with the very
/// configuration of the jobs under `root` (their `config.yaml`), so that every job it
/// makes has the hash the same seed would have in the original sweep and lands in the
/// same results folder. `None` when no seed is to be added.
pub fn write_sweep(root: &Path, plan: &Plan) -> Result<Option<String>, PlanError> {
    let extra = plan.extra_seeds();
    if extra.is_empty() {
        return Ok(None);
    }
    let key = |k: &str| serde_yaml::Value::String(k.to_string());
    // (experiment, (budget key, its value), test episodes) of the first job.
    type Top = (
        serde_yaml::Value,
        (&'static str, serde_yaml::Value),
        serde_yaml::Value,
    );
    let mut top: Option<Top> = None;
    let mut algorithms: BTreeMap<String, serde_yaml::Value> = BTreeMap::new();
    let mut envs = Vec::new();
    for (env, add) in &extra {
        let e = plan
            .envs
            .iter()
            .find(|e| &e.env == env)
            .expect("planned env");
        let mut entry = serde_yaml::Mapping::new();
        entry.insert(key("id"), key(env));
        let mut seeds = serde_yaml::Mapping::new();
        for (side, algo) in plan.pair.iter().enumerate() {
            let cfg = job_config(root, env, algo, e.seeds[side][0])?;
            let get = |k: &str| cfg.get(key(k)).cloned().unwrap_or(serde_yaml::Value::Null);
            // The training budget as the job has it: a step budget, else episodes.
            let budget = match get("train_steps") {
                serde_yaml::Value::Null => ("train_episodes", get("train_episodes")),
                steps => ("train_steps", steps),
            };
            let this = (get("experiment"), budget, get("test_episodes"));
            match &top {
                None => top = Some(this),
                Some(t) if t.0 != this.0 => {
                    return Err(PlanError::Inconsistent(format!(
                        "{env}/{algo}: experiment {:?}, not {:?} as the other jobs",
                        this.0, t.0
                    )))
                }
                Some(t) if (&t.1, &t.2) != (&this.1, &this.2) => {
                    entry.insert(key(this.1 .0), this.1 .1.clone());
                    entry.insert(key("test_episodes"), this.2.clone());
                }
                _ => {}
            }
            let kwargs = get("env_kwargs");
            if !kwargs.is_null() {
                entry.insert(key("kwargs"), kwargs);
            }
            let agent = get("agent");
            match algorithms.get(algo) {
                None => {
                    algorithms.insert(algo.clone(), agent);
                }
                Some(a) if *a != agent => {
                    return Err(PlanError::Inconsistent(format!(
                        "{algo}: its jobs' agent configs differ between envs ({env} and an \
                         earlier one); write the seeds into the sweep file by hand"
                    )))
                }
                _ => {}
            }
            seeds.insert(
                key(algo),
                serde_yaml::Value::Sequence(add[side].iter().map(|s| (*s).into()).collect()),
            );
        }
        entry.insert(
            key("algorithms"),
            serde_yaml::Value::Sequence(plan.pair.iter().map(|a| key(a)).collect()),
        );
        entry.insert(key("seeds"), serde_yaml::Value::Mapping(seeds));
        envs.push(serde_yaml::Value::Mapping(entry));
    }
    let (experiment, train, test) = top.expect("one env at least");
    let first = &extra[0].1;
    let mut file = serde_yaml::Mapping::new();
    file.insert(key("name"), experiment);
    file.insert(
        key("description"),
        key(&format!(
            "extra seeds of {} v {} written by `abq-bench plan --write` (power {}, two-sided {}); the jobs' configs are those of the results folder's jobs",
            plan.pair[0], plan.pair[1], plan.power, plan.alpha
        )),
    );
    // Every env names its seeds per algorithm; the file's own list is never used alone.
    file.insert(
        key("seeds"),
        serde_yaml::Value::Sequence(first[0].iter().map(|s| (*s).into()).collect()),
    );
    file.insert(key(train.0), train.1);
    file.insert(key("test_episodes"), test);
    file.insert(
        key("algorithms"),
        serde_yaml::Value::Mapping(algorithms.into_iter().map(|(k, v)| (key(&k), v)).collect()),
    );
    file.insert(key("envs"), serde_yaml::Value::Sequence(envs));
    let yaml = serde_yaml::to_string(&serde_yaml::Value::Mapping(file))
        .map_err(|e| PlanError::Inconsistent(e.to_string()))?;
    Ok(Some(format!(
        "# Written by `abq-bench plan`: run it into the same results folder\n# (`abq-bench run FILE --out <results folder>`).\n{yaml}"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_the_reference_counts_of_issue_39() {
        // sd of ABQ/BDQ seeds in results/paper at 3 v 3, the paper's ABQ − BDQ, 80% power.
        let n = [3, 3];
        let hc = need(250.8, [941.0, 1032.0], n, 0.8, 1000);
        assert!((240..=250).contains(&hc.seeds.unwrap()), "{hc:?}");
        assert!(hc.power_now < 0.1, "{hc:?}");
        let ant = need(1651.7, [591.0, 540.0], n, 0.8, 1000);
        assert_eq!(ant.seeds, Some(4), "{ant:?}");
        assert_eq!(ant.range, [Some(3), Some(9)], "{ant:?}");
        assert!((ant.power_now - 0.76).abs() < 0.02, "{ant:?}");
        let hum = need(189.6, [94.0, 95.0], n, 0.8, 1000);
        assert_eq!(hum.seeds, Some(6), "{hum:?}");
        assert_eq!(hum.range, [Some(4), Some(16)], "{hum:?}");
        assert!((hum.power_now - 0.46).abs() < 0.02, "{hum:?}");
        // Above --max-seeds: counted, and marked.
        let capped = need(250.8, [941.0, 1032.0], n, 0.8, 20);
        assert_eq!(capped.seeds, hc.seeds);
        assert!(hc.within_max && !capped.within_max);
        // Binary search and a linear scan agree.
        for (gap, sd) in [(1.0, 1.0), (0.3, 2.0), (5.0, 1.0), (2.0, 1.5)] {
            let scan =
                (2..100_000).find(|&k| welch_power(gap, sd, k as f64, sd, k as f64, ALPHA) >= 0.8);
            assert_eq!(seeds_needed(gap, [sd, sd], 0.8, CAP), scan, "{gap} {sd}");
        }
    }

    #[test]
    fn more_spread_or_less_gap_needs_more_seeds() {
        let base = seeds_needed(1.0, [1.0, 1.0], 0.8, 1000).unwrap();
        assert!(seeds_needed(1.0, [2.0, 2.0], 0.8, 1000).unwrap() > base);
        assert!(seeds_needed(0.5, [1.0, 1.0], 0.8, 1000).unwrap() > base);
        assert!(seeds_needed(1.0, [1.0, 1.0], 0.9, 1000).unwrap() > base);
        // 1 sd at 80%: the textbook 17 a side (power.t.test gives 16.7).
        assert!((16..=18).contains(&base), "{base}");
        let [lo, hi] = spread_factors([1.0, 1.0], [3, 3]);
        assert!(
            lo < 1.0 && hi > 1.0 && (lo - 0.72).abs() < 0.02 && (hi - 1.94).abs() < 0.02,
            "{lo} {hi}"
        );
    }
}
