//! JSON: the [`Table`] serialised; without `paper`, the paper's numbers are left out.

use super::{Exporter, Table};

/// Pretty-printed JSON of the table.
pub struct JsonExporter;

impl Exporter for JsonExporter {
    fn render(&self, table: &Table, paper: bool) -> String {
        let t = if paper {
            table.clone()
        } else {
            table.clone().without_paper()
        };
        // A table of strings and numbers always serialises (non-finite floats become null).
        let mut s = serde_json::to_string_pretty(&t).expect("table serialises to JSON");
        s.push('\n');
        s
    }
}
