//! LaTeX booktabs tabular, like the paper's Table 2: \textbf best, \underline second.

use super::{
    algo_label, fmt_mean, fmt_percent, fmt_spread, paper_cells, paper_has, Cell, CellState,
    Exporter, Table, PAPER_CITATION,
};

/// A `tabular` (needs `booktabs`) preceded by a comment saying what the numbers are.
pub struct LatexExporter;

/// Escapes LaTeX's special characters in free text (env ids, algorithm names).
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(ch);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            _ => out.push(ch),
        }
    }
    out
}

fn marked(value: &str, rank: Option<usize>) -> String {
    match rank {
        Some(1) => format!("\\textbf{{{value}}}"),
        Some(2) => format!("\\underline{{{value}}}"),
        _ => value.to_string(),
    }
}

fn cell_text(c: &Cell) -> String {
    let mut s = match c.state() {
        CellState::Value(m) => marked(&fmt_mean(m), c.rank),
        CellState::Failed => "failed".to_string(),
        CellState::Missing => "--".to_string(),
    };
    if let Some(spread) = fmt_spread(c, "$\\pm$") {
        s.push_str(&format!(" {{\\scriptsize {spread}}}"));
    }
    if let Some(note) = c.note() {
        s.push_str(&format!(" {{\\scriptsize ({note})}}"));
    }
    s
}

fn percent(p: Option<f64>) -> String {
    p.map_or("--".to_string(), |p| fmt_percent(p).replace('%', "\\%"))
}

impl Exporter for LatexExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut header = vec!["Environment".to_string()];
        for a in &table.algos {
            header.push(escape(&algo_label(a)));
            if paper && paper_has(a) {
                header.push(format!("{} (paper)", escape(&algo_label(a))));
            }
        }
        header.push("ABQ vs BDQ".to_string());
        if paper {
            header.push("ABQ vs BDQ (paper)".to_string());
        }
        let mut out = String::from(
            "% Mean test return over seeds (each seed: mean of its greedy test episodes);\n\
             % with several seeds, $\\pm$ std across seeds and [95% percentile bootstrap interval].\n",
        );
        if paper {
            out.push_str(&format!("% Columns marked (paper): {PAPER_CITATION}.\n"));
        }
        out.push_str(&format!(
            "\\begin{{tabular}}{{l{}}}\n\\toprule\n{} \\\\\n\\midrule\n",
            "r".repeat(header.len() - 1),
            header.join(" & ")
        ));
        for row in &table.rows {
            let mut cols = vec![escape(&row.env)];
            let papers = paper_cells(row, &table.algos);
            for ((a, c), (pv, pr)) in table.algos.iter().zip(&row.cells).zip(papers) {
                cols.push(cell_text(c));
                if paper && paper_has(a) {
                    cols.push(pv.map_or("--".to_string(), |v| marked(&fmt_mean(v), pr)));
                }
            }
            cols.push(percent(row.abq_vs_bdq_percent));
            if paper {
                cols.push(percent(row.paper_abq_vs_bdq_percent));
            }
            out.push_str(&format!("{} \\\\\n", cols.join(" & ")));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
        if !table.failed.is_empty() || !table.unfinished.is_empty() {
            out.push_str(&format!(
                "% {} failed and {} unfinished jobs are not in the means.\n",
                table.failed.len(),
                table.unfinished.len()
            ));
        }
        out
    }
}
