//! CSV: one row per environment; per algorithm its mean, std, 95% interval, IQM and its
//! interval, rank and job counts. Empty fields are values that do not exist (no finished
//! seed, a single seed). Per pair of ABQ- and BDQ-kind columns, ABQ − BDQ with its interval
//! and one-sided upper bound and P(ABQ > BDQ) with its interval, as the markdown's pair
//! table. The aggregates are in the JSON format.

use super::{paper_after, Exporter, Table};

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
