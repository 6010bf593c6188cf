//! Exit status 0 and the library's path when clang-sys (the loader bindgen uses) finds and
//! opens a libclang it can call; status 1 and clang-sys's own reason otherwise.
//!
//! A file-name test such as `ldconfig -p | grep libclang` is fooled by `libclang-cpp.so`,
//! which Debian installs without libclang; asking the loader itself cannot be.

fn main() {
    match clang_sys::load() {
        Ok(()) => {
            let library = clang_sys::get_library().expect("loaded just above");
            let version = library
                .version()
                .map(|v| format!("{v:?}"))
                .unwrap_or_else(|| "unknown version".into());
            println!("{} ({version})", library.path().display());
        }
        Err(reason) => {
            eprintln!("{reason}");
            std::process::exit(1);
        }
    }
}
