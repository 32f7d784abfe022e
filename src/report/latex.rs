//! LaTeX booktabs tabulars: Table 2 like the paper's (\textbf best, \underline second among
//! our columns), then the aggregates and the probabilities of improvement.

use super::{
    algo_label, fmt_mean, fmt_paper, fmt_percent, fmt_spread, pair_label, paper_after,
    stated_order, Cell, CellState, Estimate, Exporter, Table, LEARNING_WINDOWS, PAPER_CITATION,
};

/// A `tabular` (needs `booktabs`) preceded by a comment saying what the numbers are.
pub struct LatexExporter;

const STYLE: super::text::Style = super::text::Style {
    text: escape,
    estimate: estimate_at,
    dash: "--",
    range: "--",
    ahead_of: " $>$ ",
};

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

fn estimate(e: &Estimate) -> String {
    let mut s = format!("{:.3}", e.value);
    if let Some([lo, hi]) = e.ci95 {
        s.push_str(&format!(" {{\\scriptsize [{lo:.3}, {hi:.3}]}}"));
    }
    s
}

/// Per pair of ABQ- and BDQ-kind columns: per env the difference with its interval, its
/// one-sided upper bound and P(ABQ > BDQ), the markdown's pair table entry for entry.
fn pair_tabulars(table: &Table, out: &mut String) {
    for (k, pair) in table.abq_vs_bdq.iter().enumerate() {
        let rows: Vec<String> = table
            .rows
            .iter()
            .filter_map(|row| {
                let e = row.abq_vs_bdq_estimates.get(k)?.as_ref()?;
                Some(format!(
                    "{} & {} & {} & {} \\\\\n",
                    escape(&row.env),
                    estimate_at(&e.difference, 1),
                    e.upper95.map_or("--".into(), |u| format!("{u:.1}")),
                    estimate_at(&e.probability, 2)
                ))
            })
            .collect();
        if rows.is_empty() {
            continue;
        }
        let (a, b) = (escape(&algo_label(&pair[0])), escape(&algo_label(&pair[1])));
        out.push_str(&format!(
            "\n% {a} - {b}: difference of the mean test returns over seeds [95% interval], its\n\
             % one-sided 95% upper bound, and P({a} > {b}) on that env [95% interval].\n\
             \\begin{{tabular}}{{lrrr}}\n\\toprule\n\
             Environment & {a} $-$ {b} & {a} ahead by at most & $P({a} > {b})$ \\\\\n\\midrule\n"
        ));
        for r in rows {
            out.push_str(&r);
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
    }
}

/// Per compared pair with a slope: the normalised difference by action dimensions, then
/// the slope as a last row, the markdown's table entry for entry.
fn dims_tabulars(table: &Table, out: &mut String) {
    for trend in &table.dims {
        let (Some(sentence), Some(slope)) = (trend.sentence(), trend.slope) else {
            continue;
        };
        let (a, b) = (
            escape(&algo_label(&trend.pair[0])),
            escape(&algo_label(&trend.pair[1])),
        );
        let mut rows: Vec<Vec<String>> = trend
            .points
            .iter()
            .map(|p| {
                vec![
                    escape(&p.env),
                    p.action_dims.to_string(),
                    estimate(&p.difference),
                    format!("{} v {}", p.seeds[0], p.seeds[1]),
                ]
            })
            .collect();
        rows.push(vec![
            "slope per doubling".into(),
            "--".into(),
            estimate(&slope),
            trend.trend.map_or("--".into(), |t| t.label().to_string()),
        ]);
        let header = [
            "Environment".to_string(),
            "Action dims".to_string(),
            format!("{a} $-$ {b} (normalised)"),
            "Seeds".to_string(),
        ];
        tabular(out, &sentence.replace('−', "-"), &header, &rows);
    }
}

/// A booktabs tabular: a comment, the header, the rows (nothing without rows).
fn tabular(out: &mut String, comment: &str, header: &[String], rows: &[Vec<String>]) {
    if rows.is_empty() {
        return;
    }
    out.push('\n');
    for line in comment.lines() {
        out.push_str(&format!("% {line}\n"));
    }
    out.push_str(&format!(
        "\\begin{{tabular}}{{l{}}}\n\\toprule\n{} \\\\\n\\midrule\n",
        "r".repeat(header.len() - 1),
        header.join(" & ")
    ));
    for r in rows {
        out.push_str(&format!("{} \\\\\n", r.join(" & ")));
    }
    out.push_str("\\bottomrule\n\\end{tabular}\n");
}

/// The per-env IQM of all test episodes, the markdown's IQM table entry for entry.
fn iqm_tabular(table: &Table, out: &mut String) {
    let mut header = vec!["IQM".to_string()];
    header.extend(table.algos.iter().map(|a| escape(&algo_label(&a.name))));
    let rows: Vec<Vec<String>> = table
        .rows
        .iter()
        .map(|row| {
            let mut cols = vec![escape(&row.env)];
            cols.extend(row.cells.iter().map(|c| match c.iqm {
                Some(value) => estimate_at(
                    &Estimate {
                        value,
                        ci95: c.iqm_ci95,
                    },
                    1,
                ),
                None => "--".to_string(),
            }));
            cols
        })
        .collect();
    tabular(
        out,
        "Interquartile mean of all test episodes of all seeds [95% interval; methods below].",
        &header,
        &rows,
    );
}

/// With `--paper`: every pair of the paper's order per env, the markdown's table entry for
/// entry.
fn paper_order_tabular(table: &Table, out: &mut String) {
    let rows = super::text::paper_order_rows(table, &STYLE);
    let header: Vec<String> = [
        "Environment",
        "Pair (paper)",
        "Paper's gap",
        "Ours [95\\%]",
        "Ours says",
        "Ahead by at most",
        "Paper's gap",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut comment = String::from(
        "The paper's order: each pair of its Table 2 row, ahead first; ours: the difference\n\
         of our mean test returns in that order [95% interval]; supported / reversed: our\n\
         interval above / below 0, else undecided; ahead by at most: our one-sided 95% upper\n\
         bound; the paper's gap is excluded when it lies above that bound.",
    );
    for row in table
        .rows
        .iter()
        .filter(|r| r.paper.is_none() && !r.paper_order.is_empty())
    {
        if let Some((words, _)) = stated_order(&row.env) {
            comment.push_str(&format!(
                "\n{}: not in Table 2; the pairs are the order the paper's text states, {words}.",
                row.env
            ));
        }
    }
    tabular(out, &comment, &header, &rows);
}

/// Per window of the learning speed, the markdown's learning table entry for entry.
fn learning_tabulars(table: &Table, out: &mut String) {
    for (w, fraction) in LEARNING_WINDOWS.iter().enumerate() {
        let title = if *fraction >= 1.0 {
            "Training return, whole run".to_string()
        } else {
            format!("Training return, first {:.0}\\%", fraction * 100.0)
        };
        let mut header = vec![title, "Episodes".to_string()];
        header.extend(table.algos.iter().map(|a| escape(&algo_label(&a.name))));
        for pair in &table.abq_vs_bdq {
            let (a, b) = (escape(&algo_label(&pair[0])), escape(&algo_label(&pair[1])));
            header.push(format!("{a} $-$ {b}"));
            header.push(format!("$P({a} > {b})$"));
        }
        let rows = super::text::learning_rows(table, w, &STYLE);
        let comment = if w == 0 {
            "Learning speed: each seed's mean training return over the episodes named (the area\n\
             under its training curve, exploration on), then the mean over seeds [95% interval];\n\
             differences and P on these per-seed values; over envs, P averaged over the envs both ran."
        } else {
            "Learning speed, as above."
        };
        tabular(out, comment, &header, &rows);
    }
}

/// "value {\scriptsize [lo, hi]}" with `decimals` decimals.
fn estimate_at(e: &Estimate, decimals: usize) -> String {
    let mut s = format!("{:.decimals$}", e.value);
    if let Some([lo, hi]) = e.ci95 {
        s.push_str(&format!(
            " {{\\scriptsize [{lo:.decimals$}, {hi:.decimals$}]}}"
        ));
    }
    s
}

/// The aggregate and probability-of-improvement tabulars (nothing without them).
fn aggregate_tabulars(table: &Table, out: &mut String) {
    let agg = &table.aggregate;
    if !agg.algos.is_empty() {
        out.push_str(&format!(
            "\n% Normalised scores (0 = random policy, 1 = reference) over {}; 95% intervals\n\
             % (each by the report's method, below; the profiles a stratified bootstrap, {} resamples, seed {:#x}).\n\
             \\begin{{tabular}}{{lrrrr}}\n\\toprule\n\
             Algorithm & IQM & Mean & Median & Optimality gap \\\\\n\\midrule\n",
            escape(&agg.envs.join(", ")),
            table.bootstrap.resamples,
            table.bootstrap.seed
        ));
        for a in &agg.algos {
            out.push_str(&format!(
                "{} & {} & {} & {} & {} \\\\\n",
                escape(&algo_label(&a.algo)),
                estimate(&a.iqm),
                estimate(&a.mean),
                estimate(&a.median),
                estimate(&a.optimality_gap)
            ));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
    }
    if !table.improvement.is_empty() {
        out.push_str(
            "\n% P(X > Y): Mann-Whitney U / (n m) per env, averaged over the envs both ran.\n\
             \\begin{tabular}{lrl}\n\\toprule\n$X > Y$ & $P(X > Y)$ & Envs \\\\\n\\midrule\n",
        );
        for i in &table.improvement {
            out.push_str(&format!(
                "{} $>$ {} & {} & {} \\\\\n",
                escape(&algo_label(&i.x)),
                escape(&algo_label(&i.y)),
                estimate(&i.probability),
                escape(&i.envs.join(", "))
            ));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
    }
}

impl Exporter for LatexExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut header = vec!["Environment".to_string()];
        for (i, a) in table.algos.iter().enumerate() {
            header.push(escape(&algo_label(&a.name)));
            if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
                header.push(format!("{} (paper)", k.label()));
            }
        }
        header.extend(table.abq_vs_bdq.iter().map(|p| escape(&pair_label(p))));
        if paper {
            header.push("ABQ vs BDQ (paper)".to_string());
        }
        let mut out = String::from(
            "% Mean test return over seeds (each seed: mean of its greedy test episodes);\n\
             % with several seeds, $\\pm$ std across seeds and [95% interval of the mean over\n\
             % seeds; methods below]. Bold best, underlined second among this run's columns.\n",
        );
        if paper {
            out.push_str(&format!(
                "% Columns marked (paper): {PAPER_CITATION}; not ranked.\n"
            ));
        }
        out.push_str(&format!(
            "\\begin{{tabular}}{{l{}}}\n\\toprule\n{} \\\\\n\\midrule\n",
            "r".repeat(header.len() - 1),
            header.join(" & ")
        ));
        for row in &table.rows {
            let mut cols = vec![escape(&row.env)];
            for (i, c) in row.cells.iter().enumerate() {
                cols.push(cell_text(c));
                if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
                    let v = row.paper.as_ref().and_then(|p| p.value(k.name()));
                    cols.push(v.map_or("--".to_string(), fmt_paper));
                }
            }
            cols.extend(row.abq_vs_bdq_percent.iter().map(|p| percent(*p)));
            if paper {
                cols.push(percent(row.paper_abq_vs_bdq_percent));
            }
            out.push_str(&format!("{} \\\\\n", cols.join(" & ")));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
        iqm_tabular(table, &mut out);
        pair_tabulars(table, &mut out);
        dims_tabulars(table, &mut out);
        if paper {
            paper_order_tabular(table, &mut out);
        }
        learning_tabulars(table, &mut out);
        aggregate_tabulars(table, &mut out);
        for line in super::intervals::footnote(table.intervals, &table.bootstrap) {
            out.push_str(&format!("% {line}\n"));
        }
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
