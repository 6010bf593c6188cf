//! `cargo run --release -p packaging [-- --out DIR]`: builds every FMU of the workspace in
//! release mode and writes `<target>/fmu/<modelIdentifier>.fmu` (or `DIR/…`), each holding
//! modelDescription.xml, binaries/linux64/<modelIdentifier>.so and documentation/index.html.
mod archive;
mod cargo;
mod describe;
mod fmus;
mod native_master;
mod ssp;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use sha2::{Digest, Sha256};

use archive::{Entry, platform, write_atomically, zip_bytes};
use fmus::{FMUS, Fmu};

const USAGE: &str = "usage: cargo run --release -p packaging [-- --out DIR]";

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("packaging: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The output directory given with `--out`, if any.
fn parse_args(args: &[String]) -> Result<Option<PathBuf>, String> {
    match args {
        [] => Ok(None),
        [flag, dir] if flag == "--out" => Ok(Some(PathBuf::from(dir))),
        [flag] if flag == "--help" || flag == "-h" => Err(USAGE.to_string()),
        _ => Err(format!("unexpected arguments {args:?}\n{USAGE}")),
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = parse_args(&args)?;
    let (platform_dir, suffix) = platform()?;
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("packaging lives inside the workspace")
        .to_path_buf();
    let out = match out {
        Some(dir) => dir,
        None => cargo::target_directory(&workspace)?.join("fmu"),
    };
    let built = cargo::build_release(&workspace, FMUS)?;
    let extension = native_master::build(&workspace)?;
    println!("built the native master {}", extension.display());
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    // Everything is generated and checked before anything is written, so a failure in one
    // FMU leaves no mix of new and stale archives.
    let mut archives = Vec::new();
    for fmu in FMUS {
        let b = &built[fmu.package];
        let entries = package(
            fmu,
            &b.describe_executable,
            &b.shared_library,
            platform_dir,
            suffix,
        )?;
        let names: Vec<String> = entries.iter().map(|e| e.name.clone()).collect();
        archives.push((out.join(fmu.archive_name()), names, zip_bytes(entries)?));
    }
    // The SSP system files embed the FMU archives just made.
    archives.extend(ssp::systems(&archives)?);
    for (path, names, bytes) in archives {
        write_atomically(&path, &bytes)?;
        let digest: String = Sha256::digest(&bytes)[..8]
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        println!(
            "wrote {} ({} bytes, sha256 {digest}…)",
            path.display(),
            bytes.len()
        );
        for name in names {
            println!("    {name}");
        }
    }
    Ok(())
}

/// The archive entries of one FMU.
fn package(
    fmu: &Fmu,
    describe_executable: &Path,
    shared_library: &Path,
    platform_dir: &str,
    suffix: &str,
) -> Result<Vec<Entry>, String> {
    let described = describe::describe(fmu, describe_executable)?;
    let library = std::fs::read(shared_library)
        .map_err(|e| format!("cannot read {}: {e}", shared_library.display()))?;
    Ok(vec![
        Entry {
            name: "modelDescription.xml".to_string(),
            data: described.model_description.into_bytes(),
            executable: false,
        },
        Entry {
            name: format!("binaries/{platform_dir}/{}.{suffix}", fmu.model_identifier),
            data: library,
            executable: true,
        },
        Entry {
            name: "documentation/index.html".to_string(),
            data: described.documentation.into_bytes(),
            executable: false,
        },
    ])
}
