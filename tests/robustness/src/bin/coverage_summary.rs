//! Prints what the last run of the robustness suite covered, per category and FMU, from the
//! records its tests wrote as they ran (`robustness::record`):
//! `cargo test -p robustness; cargo run -p robustness --bin coverage_summary`.
//! Exits with status 1 when a recorded case failed or no record is found.

use robustness::{TARGETS, record, summary};

fn main() {
    let records = record::read_all().unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1);
    });
    let fmus: Vec<&str> = TARGETS.iter().map(|t| t.name).collect();
    print!("{}", summary::table(&records, &fmus));
    for name in summary::unlisted(&records, &fmus) {
        eprintln!("records of {name}, which the suite no longer lists, are left out");
    }
    let failed: usize = records.iter().map(|r| r.failed).sum();
    if records.is_empty() || failed > 0 {
        eprintln!("{} records, {failed} failed cases", records.len());
        std::process::exit(1);
    }
}
