//! The paper's claims, one by one, as sentences generated from the report's data (the
//! "The paper's claims, one by one" in docs/reproduction.md is this text, refreshed by
//! `tools/readme_report.sh`, so its numbers and verdict words cannot go stale), and the
//! verdicts that differ between the calibrated intervals and rliable's bootstrap.

use super::calibrated::welch_interval;
use super::{algo_label, fmt_estimate, OrderVerdict, PaperOrder, Table};

/// "A", "A and B", "A, B and C".
fn and_list(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => one.to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// The headline reading, generated: the paper's central claim (the first ABQ-BDQ pair of
/// the table) env by env with its verdicts and exclusions, P(ABQ > BDQ) over envs, and per
/// env the column with the highest mean, with the Welch 95% interval of its lead over the
/// second and what that interval decides.
pub fn headline(table: &Table) -> String {
    let mut parts = Vec::new();
    if let Some([a, b]) = table.abq_vs_bdq.first() {
        let orders: Vec<(&str, &PaperOrder)> = table
            .rows
            .iter()
            .filter_map(|r| {
                let o = r.paper_order.iter().find(|o| {
                    (o.ahead == *a && o.behind == *b) || (o.ahead == *b && o.behind == *a)
                })?;
                Some((r.env.as_str(), o))
            })
            .filter(|(_, o)| o.paper_difference.is_some())
            .collect();
        if !orders.is_empty() {
            let by = |v: OrderVerdict| -> Vec<&str> {
                orders
                    .iter()
                    .filter(|(_, o)| o.verdict() == Some(v))
                    .map(|(e, _)| *e)
                    .collect()
            };
            let mut said = Vec::new();
            for v in [
                OrderVerdict::Supported,
                OrderVerdict::Reversed,
                OrderVerdict::Undecided,
            ] {
                let envs = by(v);
                if !envs.is_empty() {
                    said.push(format!("{} on {}", v.label(), and_list(&envs)));
                }
            }
            let excluded: Vec<&str> = orders
                .iter()
                .filter(|(_, o)| o.paper_gap_excluded() == Some(true))
                .map(|(e, _)| *e)
                .collect();
            let mut s = format!(
                "The paper's order of {} and {} (Table 2): {}",
                algo_label(&orders[0].1.ahead),
                algo_label(&orders[0].1.behind),
                said.join(", ")
            );
            if excluded.is_empty() {
                s.push_str("; the paper's gap is excluded on no env");
            } else {
                s.push_str(&format!(
                    "; the paper's gap is excluded on {}",
                    and_list(&excluded)
                ));
            }
            s.push('.');
            parts.push(s);
        }
        if let Some(p) = table.improvement_of(a, b) {
            parts.push(format!(
                "P({} > {}) over the envs both ran: {}.",
                algo_label(a),
                algo_label(b),
                fmt_estimate(&p, 2)
            ));
        }
    }
    let leads: Vec<String> = table
        .rows
        .iter()
        .filter_map(|row| {
            let mut ranked: Vec<(usize, &super::Cell)> = row
                .cells
                .iter()
                .enumerate()
                .filter(|(_, c)| c.mean.is_some())
                .collect();
            ranked.sort_by(|x, y| y.1.mean.partial_cmp(&x.1.mean).expect("finite means"));
            let (i, best) = *ranked.first()?;
            let name = algo_label(&table.algos[i].name);
            let Some(&(j, second)) = ranked.get(1) else {
                return Some(format!("{} {name}", row.env));
            };
            let lead = match welch_interval(&best.seed_means, &second.seed_means) {
                Some([lo, hi]) => {
                    let d = best.mean? - second.mean?;
                    let word = if lo > 0.0 { "decided" } else { "undecided" };
                    format!(
                        " (over {} by {d:.1} [{lo:.1}, {hi:.1}]: {word})",
                        algo_label(&table.algos[j].name)
                    )
                }
                None => String::new(),
            };
            Some(format!("{} {name}{lead}", row.env))
        })
        .collect();
    if !leads.is_empty() {
        parts.push(format!(
            "Highest mean test return per env, with its lead over the second (Welch 95%): {}.",
            leads.join("; ")
        ));
    }
    parts.join(" ")
}

fn pair_text(o: &PaperOrder) -> String {
    let ours = o.ours.map_or("—".into(), |e| fmt_estimate(&e, 1));
    let verdict = o.verdict().map_or("no seeds", |v| v.label());
    let mut s = format!(
        "{} > {}: *{verdict}* (ours {ours}",
        algo_label(&o.ahead),
        algo_label(&o.behind)
    );
    match (o.paper_difference, o.upper95) {
        (Some(g), Some(u)) => s.push_str(&format!(
            "; paper's gap {g:+.1}, {} ahead by at most {u:.1}: the paper's gap is {}",
            algo_label(&o.ahead),
            if o.paper_gap_excluded() == Some(true) {
                "**excluded**"
            } else {
                "not excluded"
            }
        )),
        (Some(g), None) => s.push_str(&format!("; paper's gap {g:+.1}")),
        (None, _) => s.push_str("; the paper's order in words"),
    }
    s.push(')');
    s
}

/// The claims section: per env every pair of the paper's order with its verdict, ours
/// with its interval, the one-sided bound and whether the paper's gap is excluded; then
/// the count of each verdict, and, given `rliable` (the same jobs with rliable's
/// intervals), every verdict that differs between the two and why.
pub fn claims(table: &Table, rliable: Option<&Table>) -> String {
    let mut out = String::new();
    let all: Vec<(&str, &PaperOrder)> = table
        .rows
        .iter()
        .flat_map(|r| r.paper_order.iter().map(move |o| (r.env.as_str(), o)))
        .collect();
    let count = |v: OrderVerdict| all.iter().filter(|(_, o)| o.verdict() == Some(v)).count();
    let excluded = all
        .iter()
        .filter(|(_, o)| o.paper_gap_excluded() == Some(true))
        .count();
    out.push_str(&format!(
        "Of the paper's {} ordered pairs: {} supported, {} reversed, {} undecided; the \
         paper's gap excluded on {} (95% intervals and one-sided bounds as the report's \
         footnote states).\n\n",
        all.len(),
        count(OrderVerdict::Supported),
        count(OrderVerdict::Reversed),
        count(OrderVerdict::Undecided),
        excluded
    ));
    let head = headline(table);
    if !head.is_empty() {
        out.push_str(&head);
        out.push_str("\n\n");
    }
    for row in table.rows.iter().filter(|r| !r.paper_order.is_empty()) {
        out.push_str(&format!("- **{}**:", row.env));
        let pairs: Vec<String> = row.paper_order.iter().map(pair_text).collect();
        out.push_str(&format!(" {}.\n", pairs.join("; ")));
    }
    if let Some([a, b]) = table.abq_vs_bdq.first() {
        if let Some(p) = table.improvement_of(a, b) {
            out.push_str(&format!(
                "- **Over envs**: P({} > {}) = {}.\n",
                algo_label(a),
                algo_label(b),
                fmt_estimate(&p, 2)
            ));
        }
    }
    if let Some(old) = rliable {
        let changed: Vec<String> = all
            .iter()
            .filter_map(|(env, o)| {
                let before = old
                    .row(env)?
                    .paper_order
                    .iter()
                    .find(|p| p.ahead == o.ahead && p.behind == o.behind)?;
                let (v0, v1) = (before.verdict()?, o.verdict()?);
                (v0 != v1).then(|| {
                    format!(
                        "{env} {} > {}: {} under rliable's bootstrap {}, {} under the \
                         calibrated interval {}",
                        algo_label(&o.ahead),
                        algo_label(&o.behind),
                        v0.label(),
                        before.ours.map_or("—".into(), |e| fmt_estimate(&e, 1)),
                        v1.label(),
                        o.ours.map_or("—".into(), |e| fmt_estimate(&e, 1)),
                    )
                })
            })
            .collect();
        if changed.is_empty() {
            out.push_str(
                "\nNo verdict differs between the calibrated intervals and rliable's bootstrap.\n",
            );
        } else {
            out.push_str(&format!(
                "\nVerdicts that changed from rliable's percentile bootstrap (which covered 63-84% \
                 at three seeds) to the calibrated intervals ({}): the bootstrap's interval is \
                 about the range of three seeds, a t interval over them is wider by t's \
                 quantile at 2 df and by √(n/(n−1)):\n",
                changed.len()
            ));
            for c in changed {
                out.push_str(&format!("- {c}.\n"));
            }
        }
    }
    out
}

/// What one pair's interval of X − Y says on one env.
#[derive(Clone, Copy, PartialEq, Eq)]
enum PairVerdict {
    XAhead,
    YAhead,
    Undecided,
    /// One seed on a side: no interval, only which mean is above (X's: `true`).
    OneSeed(bool),
}

impl PairVerdict {
    fn of(d: &super::Estimate) -> PairVerdict {
        match d.ci95 {
            Some([lo, _]) if lo > 0.0 => PairVerdict::XAhead,
            Some([_, hi]) if hi < 0.0 => PairVerdict::YAhead,
            Some(_) => PairVerdict::Undecided,
            None => PairVerdict::OneSeed(d.value > 0.0),
        }
    }

    fn words(self, x: &str, y: &str) -> String {
        match self {
            PairVerdict::XAhead => format!("*{x} ahead*"),
            PairVerdict::YAhead => format!("*{y} ahead*"),
            PairVerdict::Undecided => "*undecided*".to_string(),
            PairVerdict::OneSeed(above) => format!(
                "one seed on a side, no interval: {}'s mean above",
                if above { x } else { y }
            ),
        }
    }
}

/// The reading of each compared pair of `table` (`report --pair X:Y --readings`), env by
/// env: the difference of the mean test returns with its interval and what it decides,
/// the one-sided bound, P(X > Y), and the same difference on the learning-speed windows;
/// then over envs P(X > Y) and the envs each verdict holds on. Every number and verdict
/// word is the report's own (docs/decqn.md pastes this text, refreshed by
/// `tools/readme_report.sh`).
pub fn pair_readings(table: &Table) -> String {
    let mut out = String::new();
    for (k, [xn, yn]) in table.abq_vs_bdq.iter().enumerate() {
        let (x, y) = (algo_label(xn), algo_label(yn));
        out.push_str(&format!(
            "**{x} against {y}** ({x} − {y}: the difference of the mean test returns over \
             seeds, [95% interval], as the report's footnote states its method and measured \
             coverage):\n\n"
        ));
        let mut ahead: Vec<&str> = Vec::new();
        let mut behind: Vec<&str> = Vec::new();
        let mut undecided: Vec<&str> = Vec::new();
        let mut one_seed: Vec<&str> = Vec::new();
        for row in &table.rows {
            let Some(e) = row.abq_vs_bdq_estimates.get(k).and_then(Option::as_ref) else {
                continue;
            };
            let d = &e.difference;
            let verdict = PairVerdict::of(d);
            match verdict {
                PairVerdict::XAhead => ahead.push(&row.env),
                PairVerdict::YAhead => behind.push(&row.env),
                PairVerdict::Undecided => undecided.push(&row.env),
                PairVerdict::OneSeed(_) => one_seed.push(&row.env),
            }
            let mut s = format!(
                "- **{}** ({} v {} seeds): {} ({})",
                row.env,
                e.seeds[0],
                e.seeds[1],
                fmt_estimate(d, 1),
                verdict.words(&x, &y)
            );
            if let Some(u) = e.upper95 {
                s.push_str(&format!("; {x} ahead by at most {u:.1}"));
            }
            s.push_str(&format!(
                "; P({x} > {y}) = {}",
                fmt_estimate(&e.probability, 2)
            ));
            let windows: Vec<String> = table
                .learning
                .rows
                .iter()
                .find(|l| l.env == row.env)
                .map(|l| {
                    l.windows
                        .iter()
                        .filter_map(|w| {
                            let p = w.abq_vs_bdq.get(k)?.as_ref()?;
                            Some(format!(
                                "episodes 1-{}: {}",
                                w.episodes,
                                fmt_estimate(&p.difference, 1)
                            ))
                        })
                        .collect()
                })
                .unwrap_or_default();
            if !windows.is_empty() {
                s.push_str(&format!(
                    "; mean training return, {x} − {y}, {}",
                    windows.join(", ")
                ));
            }
            s.push_str(".\n");
            out.push_str(&s);
        }
        let mut said = Vec::new();
        for (envs, what) in [
            (&ahead, format!("{x} ahead on")),
            (&behind, format!("{y} ahead on")),
            (&undecided, "undecided on".to_string()),
            (&one_seed, "one seed on a side (no verdict) on".to_string()),
        ] {
            if !envs.is_empty() {
                said.push(format!("{what} {}", and_list(envs)));
            }
        }
        if !said.is_empty() {
            out.push_str(&format!("- **Over envs**: {}", said.join("; ")));
            if let Some(p) = table.improvement_of(xn, yn) {
                let envs = table
                    .improvement
                    .iter()
                    .find(|i| (i.x == *xn && i.y == *yn) || (i.x == *yn && i.y == *xn))
                    .map_or(0, |i| i.envs.len());
                out.push_str(&format!(
                    "; P({x} > {y}) over the {envs} envs both ran: {}",
                    fmt_estimate(&p, 2)
                ));
            }
            out.push_str(".\n");
        }
        out.push('\n');
    }
    if out.is_empty() {
        out.push_str("No pair of columns to compare (give --pair X:Y).\n");
    }
    out
}
