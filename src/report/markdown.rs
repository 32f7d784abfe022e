//! GitHub-flavoured markdown: Table 2 with **best**, <u>second</u> among our columns; the
//! per-env IQM; the aggregates of normalised scores; P(X > Y); a one-line reading.

use super::{
    algo_label, fmt_estimate, fmt_mean, fmt_paper, fmt_percent, fmt_spread, pair_label,
    paper_after, reading, stated_order, Cell, CellState, Exporter, Table, LEARNING_WINDOWS,
    PAPER_CITATION,
};

/// Markdown tables with legends, the failed/unfinished jobs, and the reading last.
pub struct MarkdownExporter;

const STYLE: super::text::Style = super::text::Style {
    text: str::to_string,
    estimate: fmt_estimate,
    dash: "—",
    range: "-",
    ahead_of: " > ",
};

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

fn iqm_text(c: &Cell) -> String {
    match (c.iqm, c.iqm_ci95) {
        (Some(v), Some([lo, hi])) => format!("{v:.1} [{lo:.1}, {hi:.1}]"),
        (Some(v), None) => format!("{v:.1}"),
        (None, _) => "—".to_string(),
    }
}

fn table_rows(out: &mut String, header: &[String], rows: &[Vec<String>]) {
    out.push_str(&format!("| {} |\n", header.join(" | ")));
    out.push_str(&format!(
        "|---|{}\n",
        "---:|".repeat(header.len().saturating_sub(1))
    ));
    for r in rows {
        out.push_str(&format!("| {} |\n", r.join(" | ")));
    }
}

fn table2(table: &Table, paper: bool, out: &mut String) {
    let mut header = vec!["Environment".to_string()];
    for (i, a) in table.algos.iter().enumerate() {
        header.push(algo_label(&a.name));
        if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
            header.push(format!("{} (paper)", k.label()));
        }
    }
    header.extend(table.abq_vs_bdq.iter().map(pair_label));
    if paper {
        header.push("ABQ vs BDQ (paper)".to_string());
    }
    let rows: Vec<Vec<String>> = table
        .rows
        .iter()
        .map(|row| {
            let mut cols = vec![row.env.clone()];
            for (i, c) in row.cells.iter().enumerate() {
                cols.push(cell_text(c));
                if let Some(k) = paper.then(|| paper_after(table, i)).flatten() {
                    let v = row.paper.as_ref().and_then(|p| p.value(k.name()));
                    cols.push(v.map_or("—".to_string(), fmt_paper));
                }
            }
            for p in &row.abq_vs_bdq_percent {
                cols.push(p.map_or("—".into(), fmt_percent));
            }
            if paper {
                cols.push(row.paper_abq_vs_bdq_percent.map_or("—".into(), fmt_percent));
            }
            cols
        })
        .collect();
    table_rows(out, &header, &rows);
    out.push_str(
        "\nMean test return over seeds (each seed: the mean of its greedy test episodes); \
         with several seeds ± the standard deviation across seeds and [a 95% interval of the \
         mean over seeds; method and coverage below]. **Best**, <u>second</u> among \
         this run's columns. ABQ vs BDQ = (ABQ − BDQ) / |BDQ|.\n",
    );
    if paper {
        out.push_str(&format!(
            "Columns marked (paper): {PAPER_CITATION}; not produced by this run, not ranked.\n"
        ));
    }
}

fn iqm_table(table: &Table, out: &mut String) {
    let mut header = vec!["IQM".to_string()];
    header.extend(table.algos.iter().map(|a| algo_label(&a.name)));
    let rows: Vec<Vec<String>> = table
        .rows
        .iter()
        .map(|row| {
            let mut cols = vec![row.env.clone()];
            cols.extend(row.cells.iter().map(iqm_text));
            cols
        })
        .collect();
    out.push('\n');
    table_rows(out, &header, &rows);
    out.push_str(
        "\nInterquartile mean of all test episodes of all seeds [95% interval; method and \
         coverage below].\n",
    );
}

/// Per pair of ABQ- and BDQ-kind columns: on each env the difference of their means and
/// P(ABQ > BDQ), each with its interval, then P over all the envs both ran.
fn pair_tables(table: &Table, out: &mut String) {
    for (k, pair) in table.abq_vs_bdq.iter().enumerate() {
        let (a, b) = (algo_label(&pair[0]), algo_label(&pair[1]));
        let header = vec![
            pair_label(pair),
            format!("{a} − {b}"),
            format!("{a} ahead by at most"),
            "Relative".to_string(),
            format!("P({a} > {b})"),
            "Seeds".to_string(),
        ];
        let mut rows: Vec<Vec<String>> = table
            .rows
            .iter()
            .filter_map(|row| {
                let e = row.abq_vs_bdq_estimates.get(k)?.as_ref()?;
                let relative = row.abq_vs_bdq_percent.get(k).copied().flatten();
                Some(vec![
                    row.env.clone(),
                    fmt_estimate(&e.difference, 1),
                    e.upper95.map_or("—".into(), |u| format!("{u:.1}")),
                    relative.map_or("—".into(), fmt_percent),
                    fmt_estimate(&e.probability, 2),
                    format!(
                        "{} v {} ({} splits)",
                        e.seeds[0],
                        e.seeds[1],
                        super::calibrated::splits(e.seeds[0], e.seeds[1])
                    ),
                ])
            })
            .collect();
        if rows.is_empty() {
            continue;
        }
        if let Some(i) = table
            .improvement
            .iter()
            .find(|i| i.x == pair[0] && i.y == pair[1])
        {
            rows.push(vec![
                format!("over {} envs", i.envs.len()),
                "—".into(),
                "—".into(),
                "—".into(),
                fmt_estimate(&i.probability, 2),
                "—".into(),
            ]);
        }
        out.push('\n');
        table_rows(out, &header, &rows);
        out.push_str(&format!(
            "\n{a} − {b}: the difference of the mean test returns over seeds [95% interval; with \
             two or more seeds a side]; ahead by at most: its one-sided 95% upper bound. \
             P({a} > {b}): that a seed of {a} scores above a seed of {b} on that env, ties 1/2 \
             [95% interval]. Splits: the ways the seeds of both sides can be split into the two \
             sides' counts; with fewer than 40 no rank test of them reaches two-sided 5% (3 v 3: \
             20). Methods and coverage below.\n"
        ));
    }
}

/// Per compared pair with a slope: the normalised difference on each env by its action
/// dimensions, and the slope against log2(dims) with its verdict.
fn dims_tables(table: &Table, out: &mut String) {
    for trend in &table.dims {
        let Some(sentence) = trend.sentence() else {
            continue;
        };
        let (a, b) = (algo_label(&trend.pair[0]), algo_label(&trend.pair[1]));
        let header = vec![
            format!("{} by action dimensions", pair_label(&trend.pair)),
            "Action dims".to_string(),
            format!("{a} − {b} (normalised)"),
            "Seeds".to_string(),
        ];
        out.push('\n');
        table_rows(out, &header, &trend.rows());
        let left_out = if trend.left_out.is_empty() {
            String::new()
        } else {
            let names: Vec<String> = trend
                .left_out
                .iter()
                .map(|(env, why)| format!("{env} ({why})"))
                .collect();
            format!(" Left out: {}.", names.join(", "))
        };
        out.push_str(&format!(
            "\n{a} − {b}: the difference of the normalised mean test returns over seeds \
             (0: random policy, 1: the reference; Welch 95% interval). {sentence} The slope's \
             interval: Σ w² Var of the envs' differences, Satterthwaite's df (coverage below).\
             {left_out}\n"
        ));
    }
}

/// With `--paper`: every pair of the paper's Table 2 ordering per env (or of the order its
/// text states, where Table 2 has no row), the paper's gap, ours with its interval, and what
/// ours says about the paper's order.
fn paper_order_table(table: &Table, out: &mut String) {
    let rows = super::text::paper_order_rows(table, &STYLE);
    if rows.is_empty() {
        return;
    }
    let header: Vec<String> = [
        "The paper's order",
        "Pair (paper)",
        "Paper's gap",
        "Ours [95%]",
        "Ours says",
        "Ahead by at most",
        "Paper's gap",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    out.push('\n');
    table_rows(out, &header, &rows);
    out.push_str(
        "\nEach pair of the paper's Table 2 row, ahead first; ours: the difference of our mean \
         test returns in the same order [95% interval as for ABQ − BDQ]. Supported: our \
         interval lies above 0; reversed: below 0; undecided: it contains 0; with one seed \
         on a side only the order of our means is given. Ahead by at most: the one-sided 95% \
         upper bound of ours; the paper's gap is excluded when it lies above that bound.\n",
    );
    for row in table
        .rows
        .iter()
        .filter(|r| r.paper.is_none() && !r.paper_order.is_empty())
    {
        if let Some((words, _)) = stated_order(&row.env) {
            out.push_str(&format!(
                "{}: not in Table 2; the pairs (gap \"in words\") are the order the paper's \
                 text states, {words}.\n",
                row.env
            ));
        }
    }
}

/// Per window of the learning speed: each cell's mean training return over the window's
/// first episodes, then per ABQ/BDQ pair the difference and P(ABQ > BDQ), with "over N
/// envs" last.
fn learning_tables(table: &Table, out: &mut String) {
    for (w, fraction) in LEARNING_WINDOWS.iter().enumerate() {
        let title = if *fraction >= 1.0 {
            "Training return, whole run".to_string()
        } else {
            format!("Training return, first {:.0}%", fraction * 100.0)
        };
        let mut header = vec![title, "Episodes".to_string()];
        header.extend(table.algos.iter().map(|a| algo_label(&a.name)));
        for pair in &table.abq_vs_bdq {
            let (a, b) = (algo_label(&pair[0]), algo_label(&pair[1]));
            header.push(format!("{a} − {b}"));
            header.push(format!("P({a} > {b})"));
        }
        let rows = super::text::learning_rows(table, w, &STYLE);
        out.push('\n');
        table_rows(out, &header, &rows);
    }
    out.push_str(
        "\nLearning speed: each seed's mean training return over the episodes named (the area \
         under its training curve, exploration on, as the paper's figures plot it), then the \
         mean over seeds [95% interval over seeds, as a cell's mean; with two or more seeds]. The differences and P(ABQ > BDQ) are taken on \
         these per-seed values as above; over envs, P is averaged over the envs both ran.\n",
    );
}

/// The normalised aggregates, the probabilities of improvement and how the intervals
/// were made.
fn aggregate_tables(table: &Table, out: &mut String) {
    let agg = &table.aggregate;
    out.push('\n');
    if agg.envs.is_empty() {
        out.push_str("No aggregate over environments: no env has random and reference scores and a finished run of every algorithm.\n");
    } else {
        normalised_table(table, out);
    }
    for e in &agg.excluded {
        out.push_str(&format!("Not aggregated: {}: {}.\n", e.env, e.reason));
    }
    if !table.improvement.is_empty() {
        improvement_table(table, out);
    }
    for line in super::intervals::footnote(table.intervals, &table.bootstrap) {
        out.push_str(&line);
        out.push('\n');
    }
}

/// IQM, mean, median and optimality gap of the normalised scores, and what 0 and 1 are.
fn normalised_table(table: &Table, out: &mut String) {
    let agg = &table.aggregate;
    let header: Vec<String> = [
        "Normalised score",
        "IQM",
        "Mean",
        "Median",
        "Optimality gap",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let rows: Vec<Vec<String>> = agg
        .algos
        .iter()
        .map(|a| {
            vec![
                algo_label(&a.algo),
                fmt_estimate(&a.iqm, 3),
                fmt_estimate(&a.mean, 3),
                fmt_estimate(&a.median, 3),
                fmt_estimate(&a.optimality_gap, 3),
            ]
        })
        .collect();
    table_rows(out, &header, &rows);
    let refs: Vec<String> = table
        .rows
        .iter()
        .filter(|r| agg.envs.contains(&r.env))
        .filter_map(|r| {
            let n = r.normalization.as_ref()?;
            Some(format!(
                "{}: 0 = {:.1}, 1 = {} ({})",
                r.env,
                n.random,
                n.reference?,
                n.reference_source.as_deref().unwrap_or("")
            ))
        })
        .collect();
    out.push_str(&format!(
        "\nOver {} (seeds within each env). Normalised \
         score = (return − random) / (reference − random), each seed's test mean; \
         0 = the uniform random policy, 1 = the reference. {}.\n",
        agg.envs.join(", "),
        refs.join("; ")
    ));
}

/// P(X > Y) for every pair of algorithms, with its interval.
fn improvement_table(table: &Table, out: &mut String) {
    let header = vec![
        "P(X > Y)".to_string(),
        "Probability".to_string(),
        "Envs".to_string(),
    ];
    let rows: Vec<Vec<String>> = table
        .improvement
        .iter()
        .map(|i| {
            vec![
                format!("{} > {}", algo_label(&i.x), algo_label(&i.y)),
                fmt_estimate(&i.probability, 2),
                i.envs.join(", "),
            ]
        })
        .collect();
    out.push('\n');
    table_rows(out, &header, &rows);
    out.push_str(
        "\nProbability that a seed of X scores above a seed of Y on the same env (Mann-Whitney \
         U / (n m), ties 1/2), averaged over the envs both ran [95% interval].\n",
    );
}

impl Exporter for MarkdownExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let mut out = String::new();
        table2(table, paper, &mut out);
        if table
            .rows
            .iter()
            .any(|r| r.cells.iter().any(|c| c.iqm.is_some()))
        {
            iqm_table(table, &mut out);
            pair_tables(table, &mut out);
            dims_tables(table, &mut out);
            if paper {
                paper_order_table(table, &mut out);
            }
            if !table.learning.rows.is_empty() {
                learning_tables(table, &mut out);
            }
            aggregate_tables(table, &mut out);
        }
        if !table.failed.is_empty() {
            out.push_str(&format!("\nFailed jobs ({}):\n", table.failed.len()));
            for f in &table.failed {
                let at = f
                    .episode
                    .map(|e| format!(" (training episode {e})"))
                    .unwrap_or_default();
                let key = crate::results::JobKey::new(&f.env, &f.algo, f.seed);
                out.push_str(&format!("- {key}{at}: {}\n", f.error));
            }
        }
        if !table.unfinished.is_empty() {
            out.push_str(&format!(
                "\nUnfinished jobs ({}):\n",
                table.unfinished.len()
            ));
            for u in &table.unfinished {
                out.push_str(&format!(
                    "- {}\n",
                    crate::results::JobKey::new(&u.env, &u.algo, u.seed)
                ));
            }
        }
        out.push('\n');
        out.push_str(&reading(table));
        out.push('\n');
        out
    }
}
