//! Build script shared by every FMU crate (`build = "../fmi_export/cdylib_build.rs"`):
//! keeps the FMU's dynamic symbol table to the FMI functions.
//!
//! `fmi-sys` (the FMI headers' bindings) also defines `#[no_mangle] callback_log`, the Rust
//! half of its C logger helper. rustc exports every upstream `#[no_mangle]` symbol from a
//! cdylib, so without this the FMU would export `callback_log` too. This adds a second
//! version script that makes it local; rust-lld (rustc's default linker on
//! x86_64-unknown-linux-gnu since Rust 1.90) merges it with rustc's own script, local
//! patterns first. GNU ld refuses two version scripts, so on other targets only
//! `--exclude-libs=ALL` is added, which hides symbols coming from rlibs in builds without
//! LTO. The test `exports_exactly_the_fmi_functions` checks the result.
use std::path::PathBuf;

fn main() {
    let target = std::env::var("TARGET").unwrap_or_default();
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    if target == "x86_64-unknown-linux-gnu" {
        let script = out.join("hide_foreign_symbols.map");
        std::fs::write(&script, "{ local: callback_log; };\n").expect("write version script");
        println!(
            "cargo::rustc-cdylib-link-arg=-Wl,--version-script={}",
            script.display()
        );
    } else if target.contains("linux") {
        println!("cargo::rustc-cdylib-link-arg=-Wl,--exclude-libs=ALL");
    }
    // The script reads nothing but TARGET (a change of which rebuilds everything anyway), and
    // cargo recompiles and reruns it when its own source changes. Naming one file that every
    // crate has turns off cargo's default of rerunning on any change in the package; the
    // script's own path cannot be named here because it differs per crate (a name of a file
    // that does not exist, such as `build.rs`, would rerun the script on every build).
    println!("cargo::rerun-if-changed=Cargo.toml");
}
