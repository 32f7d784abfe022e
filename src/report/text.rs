//! The text pieces every exporter shares (labels, number formats, the paper's columns) and
//! the one-line reading of a table, so that md, csv and latex print a number the same way.

use super::{paper, Cell, Estimate, Kind, Table};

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
