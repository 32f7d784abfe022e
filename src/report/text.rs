//! The text pieces every exporter shares (labels, number formats, the paper's columns) and
//! the one-line reading of a table, so that md, csv and latex print a number the same way.

use super::{paper, Cell, Estimate, Improvement, Kind, Table};

/// Display name of an algorithm in table headers: the paper's four in capitals.
pub(crate) fn algo_label(algo: &str) -> String {
    match Kind::parse(algo) {
        Some(k) => k.label().to_string(),
        None => algo.to_string(),
    }
}

/// The paper's published value as the paper prints it (three decimals).
pub(crate) fn fmt_paper(x: f64) -> String {
    format!("{x:.3}")
}

/// Our mean test return, with the precision of its spread (one decimal), so a cell never
/// mixes precisions.
pub(crate) fn fmt_mean(x: f64) -> String {
    format!("{x:.1}")
}

/// "± std [lo, hi]" of a cell with several seeds (one decimal).
pub(crate) fn fmt_spread(cell: &Cell, pm: &str) -> Option<String> {
    let std = cell.std?;
    let mut s = format!("{pm} {std:.1}");
    if let Some([lo, hi]) = cell.ci95 {
        s.push_str(&format!(" [{lo:.1}, {hi:.1}]"));
    }
    Some(s)
}

/// "+3.5%" (one decimal, signed).
pub(crate) fn fmt_percent(p: f64) -> String {
    format!("{p:+.1}%")
}

/// "0.62 [0.40, 0.85]" with `decimals` decimals.
pub(crate) fn fmt_estimate(e: &Estimate, decimals: usize) -> String {
    let mut s = format!("{:.decimals$}", e.value);
    if let Some([lo, hi]) = e.ci95 {
        s.push_str(&format!(" [{lo:.decimals$}, {hi:.decimals$}]"));
    }
    s
}

/// The paper column printed after column `i`, if any: the paper's value for the kind of
/// column `i`, after the last of our columns of that kind.
pub(crate) fn paper_after(table: &Table, i: usize) -> Option<Kind> {
    let kind = table.algos.get(i)?.kind?;
    // Only the kinds the paper's Table 2 has (DecQN has none).
    if !paper::PAPER_KINDS.contains(&kind) {
        return None;
    }
    let last = table.algos.iter().rposition(|c| c.kind == Some(kind))?;
    (last == i).then_some(kind)
}

/// Header of the i-th ABQ-vs-BDQ column: "ABQ vs BDQ" for the usual pair.
pub(crate) fn pair_label(pair: &[String; 2]) -> String {
    format!("{} vs {}", algo_label(&pair[0]), algo_label(&pair[1]))
}

/// A one-line reading of the table: per env, the columns whose 95% interval of the mean
/// (or, with one seed, whose mean) lies above the random policy's score, and ABQ vs BDQ
/// as P(ABQ > BDQ) with its interval.
pub fn reading(table: &Table) -> String {
    let mut parts = Vec::new();
    let mut beat = Vec::new();
    for row in &table.rows {
        let Some(norm) = &row.normalization else {
            continue;
        };
        let (mut yes, mut no) = (Vec::new(), Vec::new());
        for c in &row.cells {
            let Some(mean) = c.mean else { continue };
            let low = c.ci95.map_or(mean, |ci| ci[0]);
            let name = algo_label(&c.algo);
            if low > norm.random {
                yes.push(name);
            } else {
                no.push(name);
            }
        }
        if yes.is_empty() && no.is_empty() {
            continue;
        }
        let mut s = format!(
            "{} {}",
            row.env,
            if yes.is_empty() {
                "none".to_string()
            } else {
                yes.join(", ")
            }
        );
        if !no.is_empty() && !yes.is_empty() {
            s.push_str(&format!(" (not {})", no.join(", ")));
        }
        beat.push(s);
    }
    if !beat.is_empty() {
        parts.push(format!(
            "beat the random policy (95% interval of the mean above its score): {}",
            beat.join("; ")
        ));
    }
    if let Some([a, b]) = table.abq_vs_bdq.first() {
        if let Some(imp) = table.improvement.iter().find(|i| &i.x == a && &i.y == b) {
            parts.push(format!(
                "P({} > {}) = {} over {} env{}",
                algo_label(a),
                algo_label(b),
                fmt_estimate(&imp.probability, 2),
                imp.envs.len(),
                if imp.envs.len() == 1 { "" } else { "s" }
            ));
        }
    }
    if parts.is_empty() {
        return "Reading: no finished job to read.".to_string();
    }
    format!("Reading: {}.", parts.join(". "))
}

/// How an exporter writes the pieces of a row that md and latex share: free text (an env
/// id, a label), an estimate with its interval, "no value", the "1-500" of a window, ">".
pub(crate) struct Style {
    /// Free text as the format needs it (LaTeX escapes it).
    pub text: fn(&str) -> String,
    /// An estimate at some decimals.
    pub estimate: fn(&Estimate, usize) -> String,
    /// What stands for no value.
    pub dash: &'static str,
    /// Between the first and last episode of a window.
    pub range: &'static str,
    /// Between the two algorithms of an ordered pair.
    pub ahead_of: &'static str,
}

/// The rows of the paper's order: per env every pair with the paper's gap, ours, the
/// verdict, the one-sided bound and whether the paper's gap is excluded.
pub(crate) fn paper_order_rows(table: &Table, st: &Style) -> Vec<Vec<String>> {
    let dash = || st.dash.to_string();
    table
        .rows
        .iter()
        .flat_map(|row| {
            row.paper_order.iter().map(move |o| {
                vec![
                    (st.text)(&row.env),
                    format!(
                        "{}{}{}",
                        (st.text)(&algo_label(&o.ahead)),
                        st.ahead_of,
                        (st.text)(&algo_label(&o.behind))
                    ),
                    o.paper_difference
                        .map_or("in words".into(), |d| format!("{d:+.1}")),
                    o.ours.map_or_else(dash, |e| (st.estimate)(&e, 1)),
                    o.verdict().map_or_else(dash, |v| v.label().to_string()),
                    o.upper95.map_or_else(dash, |u| format!("{u:.1}")),
                    match o.paper_gap_excluded() {
                        Some(true) => "excluded".to_string(),
                        Some(false) => "not excluded".to_string(),
                        None => dash(),
                    },
                ]
            })
        })
        .collect()
}

/// The rows of learning-speed window `w`: per env its episodes, each column's cell, each
/// pair's difference and P; then P over the envs both ran, where there is one.
pub(crate) fn learning_rows(table: &Table, w: usize, st: &Style) -> Vec<Vec<String>> {
    let learning = &table.learning;
    let dash = || st.dash.to_string();
    let mut rows: Vec<Vec<String>> = learning
        .rows
        .iter()
        .map(|row| {
            let win = &row.windows[w];
            let mut cols = vec![
                (st.text)(&row.env),
                format!("1{}{}", st.range, win.episodes),
            ];
            cols.extend(
                win.cells
                    .iter()
                    .map(|c| c.as_ref().map_or_else(dash, |e| (st.estimate)(e, 1))),
            );
            for p in &win.abq_vs_bdq {
                match p {
                    Some(p) => {
                        cols.push((st.estimate)(&p.difference, 1));
                        cols.push((st.estimate)(&p.probability, 2));
                    }
                    None => cols.extend([dash(), dash()]),
                }
            }
            cols
        })
        .collect();
    let over: Vec<Option<&Improvement>> = learning
        .over_envs
        .iter()
        .map(|per_window| per_window.get(w).and_then(Option::as_ref))
        .collect();
    if let Some(n) = over.iter().flatten().map(|i| i.envs.len()).max() {
        let mut cols = vec![format!("over {n} envs"), dash()];
        cols.extend(table.algos.iter().map(|_| dash()));
        for i in &over {
            cols.push(dash());
            cols.push(i.map_or_else(dash, |i| (st.estimate)(&i.probability, 2)));
        }
        rows.push(cols);
    }
    rows
}
