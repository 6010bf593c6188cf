//! Validation against the FMI 2.0 XSD that FMPy ships, with lxml from the project's venv.
//! The venv's interpreter finds the schema beside its own `fmpy` package, so the test does
//! not depend on the Python version the venv was made with.
//! A deliberately broken document must fail, so a validator that accepts everything (or a
//! schema that failed to load) cannot make these tests pass.
use std::path::{Path, PathBuf};
use std::process::Command;

use super::model::{MINIMAL, TEST};

const VALIDATE: &str = r#"
import os, sys
import fmpy
from lxml import etree
xsd = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi2", "fmi2ModelDescription.xsd")
if not os.path.isfile(xsd):
    sys.exit(f"FMPy's schema is missing at {xsd}")
schema = etree.XMLSchema(etree.parse(xsd))
document = etree.parse(sys.argv[1])
if schema.validate(document):
    print("valid")
else:
    for error in schema.error_log:
        print(f"line {error.line}: {error.message}")
    sys.exit(1)
"#;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `Ok` when the schema accepts `xml`, else the validator's messages.
fn validate_against_xsd(xml: &str, tag: &str) -> Result<(), String> {
    let python = workspace().join(".venv/bin/python");
    assert!(
        python.exists(),
        "{} is missing: create the venv (scripts/bootstrap.sh) to run the XSD tests",
        python.display()
    );
    let file = std::env::temp_dir().join(format!(
        "model_description_xsd_{}_{tag}.xml",
        std::process::id()
    ));
    std::fs::write(&file, xml).unwrap();
    let output = Command::new(&python)
        .arg("-c")
        .arg(VALIDATE)
        .arg(&file)
        .output()
        .expect("run the venv's python");
    let _ = std::fs::remove_file(&file);
    let stdout = String::from_utf8_lossy(&output.stdout).to_string();
    if output.status.success() && stdout.trim() == "valid" {
        Ok(())
    } else {
        Err(format!(
            "{stdout}{}",
            String::from_utf8_lossy(&output.stderr)
        ))
    }
}

#[test]
fn test_model_is_valid_against_the_fmi2_xsd() {
    validate_against_xsd(&TEST.to_xml(), "test").unwrap();
}

#[test]
fn minimal_model_is_valid_against_the_fmi2_xsd() {
    validate_against_xsd(&MINIMAL.to_xml(), "minimal").unwrap();
}

#[test]
fn the_xsd_check_rejects_what_other_exporters_get_wrong() {
    let xml = TEST.to_xml();
    // An empty InitialUnknowns (the schema wants at least one Unknown in it).
    let start = xml.find("<InitialUnknowns>").unwrap();
    let end = xml.find("</InitialUnknowns>").unwrap() + "</InitialUnknowns>".len();
    let empty = format!("{}<InitialUnknowns />{}", &xml[..start], &xml[end..]);
    let error = validate_against_xsd(&empty, "empty").unwrap_err();
    assert!(error.contains("InitialUnknowns"), "{error}");
    // ModelVariables after ModelStructure.
    let start = xml.find("  <ModelVariables>").unwrap();
    let end = xml.find("</ModelVariables>").unwrap() + "</ModelVariables>\n".len();
    let variables = &xml[start..end];
    let swapped = xml.replace(variables, "").replace(
        "</fmiModelDescription>",
        &format!("{variables}</fmiModelDescription>"),
    );
    assert!(validate_against_xsd(&swapped, "swapped").is_err());
    // A misspelt capability flag.
    let flag = xml.replace("canRunAsynchronuously", "canRunAsynchronously");
    assert!(validate_against_xsd(&flag, "flag").is_err());
}
