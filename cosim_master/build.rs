//! Compiles `src/logger.c`: FMI 2.0's logger callback is variadic (printf-style), and Rust
//! cannot define a variadic function on stable, so the formatting is done by C's vsnprintf.
fn main() {
    println!("cargo::rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("cosim_master_logger");
}
