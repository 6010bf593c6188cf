//! The modelIdentifier check between the XML and the packaging table.
use super::model::{TABLE_ENTRY, TEST_FMU, fake_describe, scratch_dir};
use crate::describe::check_identity;
use crate::fmus::{FMUS, Fmu};
use crate::package;

#[test]
fn matching_identifier_passes() {
    assert_eq!(check_identity(&TABLE_ENTRY, &TEST_FMU.to_xml()), Ok(()));
}

#[test]
fn mismatched_identifier_fails_naming_both() {
    let wrong = Fmu {
        model_identifier: "Other",
        ..TABLE_ENTRY
    };
    let error = check_identity(&wrong, &TEST_FMU.to_xml()).unwrap_err();
    assert!(
        error.contains("\"PackagingTest\"") && error.contains("\"Other\""),
        "{error}"
    );
    assert!(error.contains("fmus.rs"), "{error}");
}

#[test]
fn non_fmi2_or_non_xml_fails() {
    let fmi3 = TEST_FMU
        .to_xml()
        .replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    assert!(
        check_identity(&TABLE_ENTRY, &fmi3)
            .unwrap_err()
            .contains("not 2.0")
    );
    assert!(check_identity(&TABLE_ENTRY, "not xml").is_err());
    let no_cs = TEST_FMU.to_xml().replace("<CoSimulation", "<ModelExchange");
    assert!(
        check_identity(&TABLE_ENTRY, &no_cs)
            .unwrap_err()
            .contains("CoSimulation")
    );
}

#[test]
fn package_collects_the_three_files_under_the_identifier() {
    let script = fake_describe("package", &TEST_FMU.to_xml(), "<html></html>");
    let so = scratch_dir("package-so").join("libpackaging_test.so");
    std::fs::write(&so, b"\x7fELF fake").unwrap();
    let entries = package(&TABLE_ENTRY, &script, &so, "linux64", "so").unwrap();
    let names: Vec<&str> = entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/linux64/PackagingTest.so",
            "documentation/index.html"
        ]
    );
    assert_eq!(entries[0].data, TEST_FMU.to_xml().into_bytes());
    assert_eq!(entries[1].data, b"\x7fELF fake");
    assert!(entries[1].executable && !entries[0].executable);

    let wrong = Fmu {
        model_identifier: "Other",
        ..TABLE_ENTRY
    };
    assert!(package(&wrong, &script, &so, "linux64", "so").is_err());
}

#[test]
fn a_failing_describe_binary_stops_packaging_with_its_message() {
    let script = fake_describe("failing", "", "");
    std::fs::write(
        &script,
        "#!/bin/sh\necho 'declaration invalid: x' >&2\nexit 2\n",
    )
    .unwrap();
    super::model::wait_until_executable(&script);
    let so = scratch_dir("failing-so").join("lib.so");
    std::fs::write(&so, b"").unwrap();
    let error = package(&TABLE_ENTRY, &script, &so, "linux64", "so").unwrap_err();
    assert!(error.contains("declaration invalid: x"), "{error}");
}

#[test]
fn the_table_is_consistent() {
    for fmu in FMUS {
        assert!(
            fmu.model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        );
        assert_eq!(fmu.archive_name(), format!("{}.fmu", fmu.model_identifier));
    }
    let ids: std::collections::HashSet<_> = FMUS.iter().map(|f| f.model_identifier).collect();
    assert_eq!(ids.len(), FMUS.len());
    assert_eq!(FMUS[0].lib_target(), "fmu_plant_cdylib");
}
