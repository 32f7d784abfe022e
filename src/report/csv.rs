//! CSV: one row per environment; per algorithm its mean, std, 95% interval, rank and job
//! counts. Empty fields are values that do not exist (no finished seed, a single seed).

use super::{paper_cells, paper_has, Exporter, Table};

/// Wide CSV with a header row.
pub struct CsvExporter;

fn num(x: Option<f64>) -> String {
    x.map(|v| v.to_string()).unwrap_or_default()
}

impl Exporter for CsvExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut header = vec!["env".to_string()];
        for a in &table.algos {
            for field in [
                "mean",
                "std",
                "ci95_low",
                "ci95_high",
                "rank",
                "seeds",
                "failed",
                "unfinished",
            ] {
                header.push(format!("{a}_{field}"));
            }
            if paper && paper_has(a) {
                header.push(format!("{a}_paper"));
            }
        }
        header.push("abq_vs_bdq_percent".to_string());
        if paper {
            header.push("abq_vs_bdq_percent_paper".to_string());
        }
        let mut w = ::csv::Writer::from_writer(Vec::new());
        let mut records = vec![header];
        for row in &table.rows {
            let mut rec = vec![row.env.clone()];
            let papers = paper_cells(row, &table.algos);
            for ((a, c), (pv, _)) in table.algos.iter().zip(&row.cells).zip(papers) {
                rec.push(num(c.mean));
                rec.push(num(c.std));
                rec.push(num(c.ci95.map(|ci| ci[0])));
                rec.push(num(c.ci95.map(|ci| ci[1])));
                rec.push(c.rank.map(|r| r.to_string()).unwrap_or_default());
                rec.push(c.seeds.len().to_string());
                rec.push(c.failed.to_string());
                rec.push(c.unfinished.to_string());
                if paper && paper_has(a) {
                    rec.push(num(pv));
                }
            }
            rec.push(num(row.abq_vs_bdq_percent));
            if paper {
                rec.push(num(row.paper_abq_vs_bdq_percent));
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
