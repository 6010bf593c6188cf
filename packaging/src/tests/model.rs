//! A small but complete FMU declaration, and a fake describe executable that prints its
//! files the way a real describe binary does.
use std::path::PathBuf;

use model_description::{ModelDescription, ModelInfo};

use crate::fmus::Fmu;

static INFO: ModelInfo = fmi_export::project_info(
    "PackagingTest",
    "A mass on a spring, declared to test packaging",
    "0.1.0",
);

/// No model reads the handles: packaging needs the declaration only.
#[allow(dead_code)]
mod declared {
    use model_description::Variable;

    model_description::variables! {
        pub static VARIABLES;
        M: Real = Variable::real_parameter("m", 2.0).unit("kg").min(1e-3),
        K: Real = Variable::real_parameter("k", 40.0).unit("N/m").min(0.0),
        SEED: Integer = Variable::integer_parameter("seed", 7),
        DAMPED: Boolean = Variable::boolean_parameter("damped", false),
        F: Real = Variable::real_input("f", 0.0).unit("N"),
        X: Real = Variable::real_output("x").unit("m"),
        A: Real = Variable::real_output("a").unit("m/s2").depends_on(&["f"]),
    }
}

pub static TEST_FMU: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &declared::VARIABLES,
};

pub const TABLE_ENTRY: Fmu = Fmu {
    package: "packaging_test",
    describe_bin: "packaging_test_describe",
    model_identifier: "PackagingTest",
};

/// A fresh directory under the system temp dir, unique to this process and `tag`.
pub fn scratch_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("packaging-test-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A shell script standing in for a describe binary: prints `xml` or `html` and fails on
/// anything else, like `model_description::describe_main`.
pub fn fake_describe(tag: &str, xml: &str, html: &str) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch_dir(tag);
    std::fs::write(dir.join("md.xml"), xml).unwrap();
    std::fs::write(dir.join("index.html"), html).unwrap();
    let script = dir.join("describe");
    std::fs::write(
        &script,
        format!(
            "#!/bin/sh\ncase \"$1\" in\n  xml) cat '{0}/md.xml';;\n  html) cat '{0}/index.html';;\n  \
             *) echo 'usage: describe xml|html' >&2; exit 2;;\nesac\n",
            dir.display()
        ),
    )
    .unwrap();
    std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
    wait_until_executable(&script);
    script
}

/// A thread of the test process that forks while the script is open for writing passes
/// the open descriptor to its child until that child execs, and exec of a file open for
/// writing fails (ETXTBSY). One successful run proves no such descriptor is left.
pub fn wait_until_executable(script: &std::path::Path) {
    for _ in 0..1000 {
        match std::process::Command::new(script).arg("probe").output() {
            Ok(_) => return,
            Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy => {
                std::thread::sleep(std::time::Duration::from_millis(1))
            }
            Err(e) => panic!("cannot run {}: {e}", script.display()),
        }
    }
    panic!("{} stayed busy", script.display());
}
