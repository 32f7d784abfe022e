//! The paper's claims, one by one, as sentences generated from the report's data (the
//! "The paper's claims, one by one" in docs/reproduction.md is this text, refreshed by
//! `tools/readme_report.sh`, so its numbers and verdict words cannot go stale), and the
//! verdicts that differ between the calibrated intervals and rliable's bootstrap.

use super::{algo_label, fmt_estimate, OrderVerdict, PaperOrder, Table};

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
