//! CSV: one row per environment; per algorithm its mean, std, 95% interval, IQM and its
//! interval, rank and job counts. Empty fields are values that do not exist (no finished
//! seed, a single seed). Per pair of ABQ- and BDQ-kind columns, ABQ − BDQ with its interval
//! and one-sided upper bound and P(ABQ > BDQ) with its interval, as the markdown's pair
//! table. Per learning-speed window (`train25`, `train100`: the first 25% of the episodes,
//! the whole run): its episodes, per algorithm the mean over seeds with its interval, per
//! pair the difference and P with theirs. With `--paper`, per pair of the paper's order
//! (columns `order_<x>_<y>_…`, the two algorithms in column order): who the paper puts
//! ahead, its gap, ours in that order with its interval, the verdict, our one-sided upper
//! bound and whether the paper's gap is excluded. The aggregates are in the JSON format.

use super::{paper_after, Exporter, Table, LEARNING_WINDOWS};

/// The learning windows' column stems: `train25`, `train100`.
fn window_stems() -> Vec<String> {
    LEARNING_WINDOWS
        .iter()
        .map(|f| format!("train{:.0}", f * 100.0))
        .collect()
}

/// The distinct pairs of the paper's order over all rows, each as (first, second) in
/// the table's column order, in order of first appearance.
fn order_pairs(table: &Table) -> Vec<(String, String)> {
    let pos = |n: &str| {
        table
            .algos
            .iter()
            .position(|a| a.name == n)
            .unwrap_or(usize::MAX)
    };
    let mut pairs: Vec<(String, String)> = Vec::new();
    for row in &table.rows {
        for o in &row.paper_order {
            let (x, y) = if pos(&o.ahead) <= pos(&o.behind) {
                (o.ahead.clone(), o.behind.clone())
            } else {
                (o.behind.clone(), o.ahead.clone())
            };
            if !pairs.contains(&(x.clone(), y.clone())) {
                pairs.push((x, y));
            }
        }
    }
    pairs
}

/// Wide CSV with a header row.
pub struct CsvExporter;

fn num(x: Option<f64>) -> String {
    x.map(|v| v.to_string()).unwrap_or_default()
}

impl Exporter for CsvExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut header = vec!["env".to_string()];
        for (i, a) in table.algos.iter().enumerate() {
            for field in [
                "mean",
                "std",
                "ci95_low",
                "ci95_high",
                "iqm",
                "iqm_ci95_low",
                "iqm_ci95_high",
                "rank",
                "seeds",
                "failed",
                "unfinished",
            ] {
                header.push(format!("{}_{field}", a.name));
            }
            if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
                header.push(format!("{}_paper", k.name()));
            }
        }
        for [a, b] in &table.abq_vs_bdq {
            header.push(if table.abq_vs_bdq.len() == 1 {
                "abq_vs_bdq_percent".to_string()
            } else {
                format!("{a}_vs_{b}_percent")
            });
        }
        if paper {
            header.push("abq_vs_bdq_percent_paper".to_string());
        }
        for [a, b] in &table.abq_vs_bdq {
            for field in [
                "diff",
                "diff_ci95_low",
                "diff_ci95_high",
                "diff_upper95",
                "p",
                "p_ci95_low",
                "p_ci95_high",
            ] {
                header.push(format!("{a}_vs_{b}_{field}"));
            }
        }
        let stems = window_stems();
        for stem in &stems {
            header.push(format!("{stem}_episodes"));
            for a in &table.algos {
                for field in ["mean", "ci95_low", "ci95_high"] {
                    header.push(format!("{}_{stem}_{field}", a.name));
                }
            }
            for [a, b] in &table.abq_vs_bdq {
                for field in [
                    "diff",
                    "diff_ci95_low",
                    "diff_ci95_high",
                    "p",
                    "p_ci95_low",
                    "p_ci95_high",
                ] {
                    header.push(format!("{a}_vs_{b}_{stem}_{field}"));
                }
            }
        }
        for [a, b] in &table.abq_vs_bdq {
            for field in [
                "action_dims",
                "norm_diff",
                "norm_diff_ci95_low",
                "norm_diff_ci95_high",
                "dims_slope",
                "dims_slope_ci95_low",
                "dims_slope_ci95_high",
            ] {
                header.push(format!("{a}_vs_{b}_{field}"));
            }
        }
        let pairs = if paper {
            order_pairs(table)
        } else {
            Vec::new()
        };
        for (x, y) in &pairs {
            for field in [
                "ahead",
                "paper_gap",
                "ours",
                "ours_ci95_low",
                "ours_ci95_high",
                "verdict",
                "upper95",
                "paper_gap_excluded",
            ] {
                header.push(format!("order_{x}_{y}_{field}"));
            }
        }
        let mut w = ::csv::Writer::from_writer(Vec::new());
        let mut records = vec![header];
        for row in &table.rows {
            let mut rec = vec![row.env.clone()];
            for (i, c) in row.cells.iter().enumerate() {
                rec.push(num(c.mean));
                rec.push(num(c.std));
                rec.push(num(c.ci95.map(|ci| ci[0])));
                rec.push(num(c.ci95.map(|ci| ci[1])));
                rec.push(num(c.iqm));
                rec.push(num(c.iqm_ci95.map(|ci| ci[0])));
                rec.push(num(c.iqm_ci95.map(|ci| ci[1])));
                rec.push(c.rank.map(|r| r.to_string()).unwrap_or_default());
                rec.push(c.seeds.len().to_string());
                rec.push(c.failed.to_string());
                rec.push(c.unfinished.to_string());
                if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
                    rec.push(num(row.paper.as_ref().and_then(|p| p.value(k.name()))));
                }
            }
            rec.extend(row.abq_vs_bdq_percent.iter().map(|p| num(*p)));
            if paper {
                rec.push(num(row.paper_abq_vs_bdq_percent));
            }
            for k in 0..table.abq_vs_bdq.len() {
                match row.abq_vs_bdq_estimates.get(k).and_then(Option::as_ref) {
                    Some(e) => {
                        rec.push(num(Some(e.difference.value)));
                        rec.push(num(e.difference.ci95.map(|c| c[0])));
                        rec.push(num(e.difference.ci95.map(|c| c[1])));
                        rec.push(num(e.upper95));
                        rec.push(num(Some(e.probability.value)));
                        rec.push(num(e.probability.ci95.map(|c| c[0])));
                        rec.push(num(e.probability.ci95.map(|c| c[1])));
                    }
                    None => rec.extend(std::iter::repeat_n(String::new(), 7)),
                }
            }
            let learning = table.learning.rows.iter().find(|l| l.env == row.env);
            for w in 0..stems.len() {
                let win = learning.and_then(|l| l.windows.get(w));
                rec.push(win.map(|x| x.episodes.to_string()).unwrap_or_default());
                for i in 0..table.algos.len() {
                    let e = win.and_then(|x| x.cells.get(i)).and_then(Option::as_ref);
                    rec.push(num(e.map(|e| e.value)));
                    rec.push(num(e.and_then(|e| e.ci95).map(|c| c[0])));
                    rec.push(num(e.and_then(|e| e.ci95).map(|c| c[1])));
                }
                for k in 0..table.abq_vs_bdq.len() {
                    match win
                        .and_then(|x| x.abq_vs_bdq.get(k))
                        .and_then(Option::as_ref)
                    {
                        Some(p) => {
                            rec.push(num(Some(p.difference.value)));
                            rec.push(num(p.difference.ci95.map(|c| c[0])));
                            rec.push(num(p.difference.ci95.map(|c| c[1])));
                            rec.push(num(Some(p.probability.value)));
                            rec.push(num(p.probability.ci95.map(|c| c[0])));
                            rec.push(num(p.probability.ci95.map(|c| c[1])));
                        }
                        None => rec.extend(std::iter::repeat_n(String::new(), 6)),
                    }
                }
            }
            for k in 0..table.abq_vs_bdq.len() {
                // The env's point, and the pair's slope on every row that has a point.
                let trend = table.dims.get(k);
                match trend.and_then(|t| t.points.iter().find(|p| p.env == row.env)) {
                    Some(p) => {
                        let slope = trend.and_then(|t| t.slope);
                        rec.push(p.action_dims.to_string());
                        rec.push(num(Some(p.difference.value)));
                        rec.push(num(p.difference.ci95.map(|c| c[0])));
                        rec.push(num(p.difference.ci95.map(|c| c[1])));
                        rec.push(num(slope.map(|s| s.value)));
                        rec.push(num(slope.and_then(|s| s.ci95).map(|c| c[0])));
                        rec.push(num(slope.and_then(|s| s.ci95).map(|c| c[1])));
                    }
                    None => rec.extend(std::iter::repeat_n(String::new(), 7)),
                }
            }
            for (x, y) in &pairs {
                let o = row.paper_order.iter().find(|o| {
                    (o.ahead == *x && o.behind == *y) || (o.ahead == *y && o.behind == *x)
                });
                match o {
                    Some(o) => {
                        rec.push(o.ahead.clone());
                        rec.push(num(o.paper_difference));
                        rec.push(num(o.ours.map(|e| e.value)));
                        rec.push(num(o.ours.and_then(|e| e.ci95).map(|c| c[0])));
                        rec.push(num(o.ours.and_then(|e| e.ci95).map(|c| c[1])));
                        rec.push(
                            o.verdict()
                                .map(|v| v.label().to_string())
                                .unwrap_or_default(),
                        );
                        rec.push(num(o.upper95));
                        rec.push(
                            o.paper_gap_excluded()
                                .map(|b| b.to_string())
                                .unwrap_or_default(),
                        );
                    }
                    None => rec.extend(std::iter::repeat_n(String::new(), 8)),
                }
            }
            records.push(rec);
        }
        for rec in &records {
            // Writing strings into memory cannot fail.
            w.write_record(rec).expect("CSV record into memory");
        }
        let bytes = w.into_inner().expect("CSV writer into memory");
        String::from_utf8_lossy(&bytes).into_owned()
    }
}
