//! The coverage table is built from what ran: a case counts once per record, failures show,
//! a category that did not run on an FMU shows as not run, and nothing else appears.

use robustness::record::Record;
use robustness::summary::{table, unlisted};

fn record(category: &str, fmu: &str, cases: usize, failed: usize) -> Record {
    Record {
        category: category.into(),
        fmu: fmu.into(),
        cases,
        failed,
    }
}

#[test]
fn the_table_counts_the_records_and_only_them() {
    let records = [
        record("matrix", "A", 3, 0),
        record("matrix", "A", 2, 1),
        record("memory", "B", 10, 0),
        record("matrix", "B", 4, 0),
        record("gone", "C", 1, 0),
    ];
    let t = table(&records, &["A", "B"]);
    assert_eq!(
        t,
        "| category | A | B | total |\n|---|---:|---:|---:|\n\
         | gone | - | - | 1 |\n\
         | matrix | 5 (1 failed) | 4 | 9 (1 failed) |\n\
         | memory | - | 10 | 10 |\n"
    );
    assert_eq!(unlisted(&records, &["A", "B"]), ["C"]);
    assert_eq!(
        table(&[], &["A"]),
        "| category | A | total |\n|---|---:|---:|\n"
    );
}
