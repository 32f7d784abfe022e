//! The text tables of the env commands (`env list`, `env replay`, `env random-score`), as
//! `Display` values: the library renders, the CLI prints.

use super::conformance::{Tolerance, TraceReport};
use super::random_policy::RandomScore;
use super::EnvInfo;
use std::fmt;

/// The width of the env column: 18, or the longest id (`InvertedDoublePendulum-v4`).
fn id_width<'a>(ids: impl Iterator<Item = &'a str>) -> usize {
    ids.map(str::len).max().unwrap_or(0).max(18)
}

/// `env list`: one row per env, the joint action space at `bins` bins per dimension.
pub struct EnvList<'a> {
    /// The rows.
    pub rows: &'a [EnvInfo],
    /// Bins per action dimension.
    pub bins: usize,
}

impl fmt::Display for EnvList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let w = id_width(self.rows.iter().map(|r| r.id.as_str()));
        writeln!(
            f,
            "{:<w$} {:>5} {:>5} {:>10} {:>7} {:>6} {:>9}",
            "env",
            "n_S",
            "n_A",
            format!("|A|@{}", self.bins),
            "dt",
            "limit",
            "bounds"
        )?;
        for r in self.rows {
            let lo = r.action_low.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = r
                .action_high
                .iter()
                .cloned()
                .fold(f64::NEG_INFINITY, f64::max);
            writeln!(
                f,
                "{:<w$} {:>5} {:>5} {:>10} {:>7} {:>6} [{lo}, {hi}]",
                r.id,
                r.obs_dim,
                r.action_dim,
                format!("{:.1e}", r.joint_actions),
                r.dt,
                r.time_limit
            )?;
        }
        Ok(())
    }
}

/// `env replay`: the verdict and per-field deviations of every trace, then the count.
pub struct ReplayReports<'a> {
    /// The replayed traces.
    pub reports: &'a [TraceReport],
    /// The tolerances they were compared with.
    pub tol: Tolerance,
}

impl fmt::Display for ReplayReports<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for r in self.reports {
            let verdict = if r.conforms() { "CONFORMS" } else { "DIFFERS" };
            writeln!(f, "{} ({}, {} steps): {verdict}", r.file, r.env, r.steps)?;
            if let Some(s) = r.first_violation {
                writeln!(f, "  first step over tolerance: {s}")?;
            }
            if let Some(e) = &r.error {
                writeln!(f, "  env error: {e}")?;
            }
            for (name, s) in &r.fields {
                let mark = if s.first_violation.is_some() {
                    "  <-- over tolerance"
                } else {
                    ""
                };
                writeln!(
                    f,
                    "  {name:<28} n={:<7} max_abs={:<10.3e} max_rel={:<10.3e}{mark}",
                    s.count, s.max_abs, s.max_rel
                )?;
            }
        }
        writeln!(
            f,
            "{} of {} traces conform (state/obs tolerance {:e}, reward/info {:e})",
            self.reports.iter().filter(|r| r.conforms()).count(),
            self.reports.len(),
            self.tol.state,
            self.tol.reward
        )
    }
}

/// `env random-score`: the random policy's mean and spread per env.
pub struct RandomScores<'a>(pub &'a [RandomScore]);

impl fmt::Display for RandomScores<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let w = id_width(self.0.iter().map(|s| s.env.as_str()));
        writeln!(
            f,
            "{:<w$} {:>12} {:>10} {:>9}",
            "env", "random mean", "std", "episodes"
        )?;
        for s in self.0 {
            writeln!(
                f,
                "{:<w$} {:>12.3} {:>10.3} {:>9}",
                s.env,
                s.mean,
                s.std,
                s.returns.len()
            )?;
        }
        Ok(())
    }
}
