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
