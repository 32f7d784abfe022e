//! GitHub-flavoured markdown: **best**, <u>second</u>.

use super::{
    algo_label, fmt_mean, fmt_percent, fmt_spread, paper_cells, paper_has, Cell, CellState,
    Exporter, Table, PAPER_CITATION,
};

/// Markdown table with a legend and the failed/unfinished jobs below it.
pub struct MarkdownExporter;

fn marked(value: &str, rank: Option<usize>) -> String {
    match rank {
        Some(1) => format!("**{value}**"),
        Some(2) => format!("<u>{value}</u>"),
        _ => value.to_string(),
    }
}

fn cell_text(c: &Cell) -> String {
    let mut s = match c.state() {
        CellState::Value(m) => marked(&fmt_mean(m), c.rank),
        CellState::Failed => "failed".to_string(),
        CellState::Missing => "—".to_string(),
    };
    if let Some(spread) = fmt_spread(c, "±") {
        s.push(' ');
        s.push_str(&spread);
    }
    if let Some(note) = c.note() {
        s.push_str(&format!(" ({note})"));
    }
    s
}

fn paper_text(value: Option<f64>, rank: Option<usize>) -> String {
    value.map_or("—".to_string(), |v| marked(&fmt_mean(v), rank))
}

impl Exporter for MarkdownExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut header = vec!["Environment".to_string()];
        for a in &table.algos {
            header.push(algo_label(a));
            if paper && paper_has(a) {
                header.push(format!("{} (paper)", algo_label(a)));
            }
        }
        header.push("ABQ vs BDQ".to_string());
        if paper {
            header.push("ABQ vs BDQ (paper)".to_string());
        }
        let mut out = format!("| {} |\n", header.join(" | "));
        out.push_str(&format!(
            "|---|{}\n",
            "---:|".repeat(header.len().saturating_sub(1))
        ));
        for row in &table.rows {
            let mut cols = vec![row.env.clone()];
            let papers = paper_cells(row, &table.algos);
            for ((a, c), (pv, pr)) in table.algos.iter().zip(&row.cells).zip(papers) {
                cols.push(cell_text(c));
                if paper && paper_has(a) {
                    cols.push(paper_text(pv, pr));
                }
            }
            cols.push(row.abq_vs_bdq_percent.map_or("—".into(), fmt_percent));
            if paper {
                cols.push(row.paper_abq_vs_bdq_percent.map_or("—".into(), fmt_percent));
            }
            out.push_str(&format!("| {} |\n", cols.join(" | ")));
        }
        out.push_str(
            "\nMean test return over seeds (each seed: the mean of its greedy test episodes); \
             with several seeds ± the standard deviation across seeds and [a 95% percentile \
             bootstrap interval over seeds]. **Best**, <u>second</u>. \
             ABQ vs BDQ = (ABQ − BDQ) / |BDQ|.\n",
        );
        if paper {
            out.push_str(&format!(
                "Columns marked (paper): {PAPER_CITATION}; not produced by this run.\n"
            ));
        }
        if !table.failed.is_empty() {
            out.push_str(&format!("\nFailed jobs ({}):\n", table.failed.len()));
            for f in &table.failed {
                let at = f
                    .episode
                    .map(|e| format!(" (training episode {e})"))
                    .unwrap_or_default();
                out.push_str(&format!(
                    "- {}/{}/seed-{}{at}: {}\n",
                    f.env, f.algo, f.seed, f.error
                ));
            }
        }
        if !table.unfinished.is_empty() {
            out.push_str(&format!(
                "\nUnfinished jobs ({}):\n",
                table.unfinished.len()
            ));
            for u in &table.unfinished {
                out.push_str(&format!("- {}/{}/seed-{}\n", u.env, u.algo, u.seed));
            }
        }
        out
    }
}
