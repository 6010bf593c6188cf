//! The closed loop (plant + controller, 2 s, every state function and a recovery) under
//! valgrind memcheck: no error, no definitely lost byte. valgrind is part of the suite
//! (`scripts/bootstrap.sh` installs it), so a machine without it fails here, saying so,
//! rather than passing a check it never made.

use std::process::Command;

fn memcheck(args: &[&str]) -> (bool, String) {
    let out = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=97",
        ])
        .arg(env!("CARGO_BIN_EXE_closed_loop"))
        .args(args)
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot run valgrind ({e}): scripts/bootstrap.sh installs it (apt valgrind)")
        });
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

#[test]
fn the_closed_loop_is_clean_under_memcheck() {
    let (ok, log) = memcheck(&[]);
    let clean = ok
        && log.contains("closed loop ok")
        && log.contains("ERROR SUMMARY: 0 errors")
        && (log.contains("definitely lost: 0 bytes") || log.contains("All heap blocks were freed"));
    // The closed loop runs the plant and the controller (`robustness::closed_loop`).
    for t in [&robustness::PLANT, &robustness::CONTROLLER] {
        robustness::record::ran("valgrind memcheck: FMUs in the closed-loop run", t, clean);
    }
    assert!(clean, "memcheck failed or found errors:\n{log}");
}

#[test]
fn memcheck_would_see_a_leaked_state() {
    let (ok, log) = memcheck(&["0.05", "--leak-a-state"]);
    assert!(!ok, "a leaked FMU state went unnoticed:\n{log}");
    assert!(
        log.contains("definitely lost:") && !log.contains("definitely lost: 0 bytes"),
        "{log}"
    );
}
