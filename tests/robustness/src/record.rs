//! What ran: each case of the suite, as it finishes, appends one record (category, FMU,
//! cases, how many failed) to a file of the test that ran it, so that the coverage summary
//! counts the cases that actually ran with their outcome, not the lists they were meant to
//! run from. The files are per test (its thread's name, in its binary), rewritten by the
//! test's next run, so a test that no longer runs a case no longer counts it.
//!
//! The directory is `$ROBUSTNESS_RECORDS`, or `target/robustness-records`: shared by the
//! build profiles, so that the release run of the clock test (`./test.sh`) replaces the
//! debug run's records of that test, and `coverage_summary` of any profile reads them all.

use crate::Target;
use std::collections::BTreeSet;
use std::io::Write;
use std::path::PathBuf;
use std::sync::Mutex;

/// Some cases of one category, run on one FMU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    pub category: String,
    pub fmu: String,
    pub cases: usize,
    pub failed: usize,
}

impl Record {
    fn line(&self) -> String {
        format!(
            "{}\t{}\t{}\t{}\n",
            self.category, self.fmu, self.cases, self.failed
        )
    }

    fn parse(line: &str) -> Option<Record> {
        let mut fields = line.split('\t');
        let record = Record {
            category: fields.next()?.to_string(),
            fmu: fields.next()?.to_string(),
            cases: fields.next()?.parse().ok()?,
            failed: fields.next()?.parse().ok()?,
        };
        fields.next().is_none().then_some(record)
    }
}

/// One case of `category` ran on `t`; `passed` is its outcome.
pub fn ran(category: &str, t: &Target, passed: bool) {
    ran_many(category, t, 1, usize::from(!passed));
}

/// `cases` cases of `category` ran on `t`, `failed` of them failed.
pub fn ran_many(category: &str, t: &Target, cases: usize, failed: usize) {
    assert!(
        !category.contains(['\t', '\n']),
        "a category is one field: {category:?}"
    );
    let record = Record {
        category: category.to_string(),
        fmu: t.name.to_string(),
        cases,
        failed,
    };
    append(&record).unwrap_or_else(|e| panic!("recording {record:?}: {e}"));
}

/// Runs `f` as one case of `category` on `t`, recording whether it returned (passed) or
/// panicked (failed, and the panic goes on to fail the test).
pub fn case<R>(category: &str, t: &Target, f: impl FnOnce() -> R) -> R {
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    ran(category, t, result.is_ok());
    result.unwrap_or_else(|panic| std::panic::resume_unwind(panic))
}

/// The records directory (see the module documentation).
pub fn directory() -> PathBuf {
    if let Some(dir) = std::env::var_os("ROBUSTNESS_RECORDS") {
        return PathBuf::from(dir);
    }
    let exe = std::env::current_exe().expect("the running binary's path");
    // target/<profile>/deps/<test> or target/<profile>/<bin>.
    let profile = exe
        .ancestors()
        .skip(1)
        .find(|d| d.file_name().is_some_and(|n| n == "deps"))
        .and_then(|deps| deps.parent())
        .or_else(|| exe.parent())
        .expect("a binary lives in a directory");
    profile
        .parent()
        .unwrap_or(profile)
        .join("robustness-records")
}

/// The file of the running test: its binary's name (without Cargo's hash) and the test's.
fn file() -> PathBuf {
    let exe = std::env::current_exe().expect("the running binary's path");
    let stem = exe.file_stem().unwrap_or_default().to_string_lossy();
    let binary = stem.rsplit_once('-').map_or(&*stem, |(name, _)| name);
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("main").replace("::", ".");
    directory().join(format!("{binary}.{test}.tsv"))
}

/// The files this process has written to (the first write of each truncates it).
static STARTED: Mutex<BTreeSet<PathBuf>> = Mutex::new(BTreeSet::new());

fn append(record: &Record) -> std::io::Result<()> {
    let path = file();
    let mut started = STARTED.lock().unwrap_or_else(|e| e.into_inner());
    std::fs::create_dir_all(directory())?;
    let first = started.insert(path.clone());
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(!first)
        .write(true)
        .truncate(first)
        .open(&path)?;
    f.write_all(record.line().as_bytes())
}

/// Every record in the directory, in no particular order; a line that is no record is an
/// error naming its file.
pub fn read_all() -> Result<Vec<Record>, String> {
    let dir = directory();
    let entries = match std::fs::read_dir(&dir) {
        Ok(e) => e,
        Err(e) => {
            return Err(format!(
                "{}: {e} (run `cargo test -p robustness` first)",
                dir.display()
            ));
        }
    };
    let mut records = Vec::new();
    for entry in entries {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.extension().is_none_or(|x| x != "tsv") {
            continue;
        }
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        for line in text.lines() {
            let r = Record::parse(line)
                .ok_or_else(|| format!("{}: not a record: {line:?}", path.display()))?;
            records.push(r);
        }
    }
    Ok(records)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_reads_back_as_written() {
        let r = Record {
            category: "numbers (with recovery)".into(),
            fmu: "QbmoveVSA".into(),
            cases: 12,
            failed: 1,
        };
        assert_eq!(Record::parse(r.line().trim_end()), Some(r));
        assert_eq!(Record::parse("a\tb\t1"), None);
        assert_eq!(Record::parse("a\tb\t1\tx"), None);
        assert_eq!(Record::parse("a\tb\t1\t0\textra"), None);
    }
}
