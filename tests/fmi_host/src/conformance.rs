//! What every FMU's shared library must satisfy, whatever its model: the checks each FMU
//! crate's `tests/exports.rs` calls with its own library and declaration, so that the rule
//! is written once.

use crate::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use std::collections::BTreeSet;

/// The library of crate `library` (as Cargo builds it for the tests) exports exactly the
/// FMI 2.0 common and Co-Simulation functions: no helper of a dependency, no Rust symbol.
pub fn assert_exports_exactly_the_fmi_functions(library: &str) {
    let path = cdylib_path(library).expect("cargo builds the cdylib before the tests");
    let exported = exported_symbols(&path).unwrap();
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported, expected, "{}", path.display());
}

/// The library accepts the GUID that its modelDescription.xml (`xml`) carries, runs a step
/// with it, and refuses any other GUID: the library and the XML come from one declaration.
pub fn assert_accepts_the_guid_of_its_description_only(library: &str, xml: &str, guid: &str) {
    assert!(xml.contains(&format!("guid=\"{guid}\"")), "{library}");
    let fmu = Fmu::load(cdylib_path(library).unwrap()).unwrap();
    let mut instance = fmu.instantiate("conformance", guid).unwrap();
    assert_eq!(instance.initialize(0.0, Some(1.0)), Status::Ok, "{library}");
    assert_eq!(instance.do_step(0.0, 1e-3), Status::Ok, "{library}");
    let refused = fmu.instantiate("conformance", "{00000000-0000-0000-0000-000000000000}");
    assert!(refused.is_err(), "{library} accepted a foreign GUID");
}

/// A pass-through FMU's step (the host's floor) writes every Real output from the Real
/// inputs, output k from input k mod n, and changes no parameter. `vrs` are the Real inputs,
/// outputs and parameters.
pub fn assert_copies_inputs_to_outputs(library: &str, guid: &str, vrs: [Vec<u32>; 3]) {
    let [inputs, outputs, parameters] = vrs;
    let fmu = Fmu::load(cdylib_path(library).unwrap()).unwrap();
    let mut i = fmu.instantiate("floor", guid).unwrap();
    assert_eq!(
        i.initialize(0.0, Some(1.0)),
        Status::Ok,
        "{:?}",
        i.messages()
    );
    assert!(!inputs.is_empty() && !outputs.is_empty());
    let set: Vec<f64> = (0..inputs.len()).map(|k| 0.5 + k as f64).collect();
    let before = i.reals(&parameters);
    assert_eq!(i.set_real(&inputs, &set), Status::Ok);
    assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
    for (k, y) in i.reals(&outputs).iter().enumerate() {
        assert_eq!(*y, set[k % set.len()], "{library}: output {k}");
    }
    assert_eq!(
        i.reals(&parameters),
        before,
        "{library}: a step changed a parameter"
    );
    assert_eq!(i.terminate(), Status::Ok);
}
