//! What the suite covered in its last run, as a Markdown table: the cases each test
//! recorded as it ran them ([`crate::record`]), per category and FMU, with how many failed.
//! Nothing here knows a category or a count: a case that did not run is not in the table.

use crate::record::Record;
use std::collections::BTreeMap;

/// The table of `records`: one row per category (alphabetical), one column per FMU in
/// `fmus` order, then the total. A cell is the cases that ran, followed by `(k failed)`
/// when some failed; `-` where the category did not run on that FMU.
pub fn table(records: &[Record], fmus: &[&str]) -> String {
    let mut cells: BTreeMap<&str, BTreeMap<&str, (usize, usize)>> = BTreeMap::new();
    for r in records {
        let cell = cells
            .entry(&r.category)
            .or_default()
            .entry(&r.fmu)
            .or_default();
        cell.0 += r.cases;
        cell.1 += r.failed;
    }
    let mut out = String::from("| category |");
    for fmu in fmus {
        out.push_str(&format!(" {fmu} |"));
    }
    out.push_str(" total |\n|---|");
    out.push_str(&"---:|".repeat(fmus.len() + 1));
    out.push('\n');
    for (category, row) in &cells {
        out.push_str(&format!("| {category} |"));
        for fmu in fmus {
            out.push_str(&format!(" {} |", cell(row.get(fmu).copied())));
        }
        let total = row
            .values()
            .fold((0, 0), |(c, f), &(cases, failed)| (c + cases, f + failed));
        out.push_str(&format!(" {} |\n", cell(Some(total))));
    }
    out
}

fn cell(counts: Option<(usize, usize)>) -> String {
    match counts {
        None => "-".to_string(),
        Some((cases, 0)) => cases.to_string(),
        Some((cases, failed)) => format!("{cases} ({failed} failed)"),
    }
}

/// Records of an FMU the suite does not list (a target renamed or removed since the
/// records were written): the table has no column for them, so the caller reports them.
pub fn unlisted<'a>(records: &'a [Record], fmus: &[&str]) -> Vec<&'a str> {
    let mut names: Vec<&str> = records
        .iter()
        .map(|r| r.fmu.as_str())
        .filter(|f| !fmus.contains(f))
        .collect();
    names.sort_unstable();
    names.dedup();
    names
}
