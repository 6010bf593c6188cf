//! What every FMU's shared library must do for a host, whatever its model: accept the GUID
//! of the modelDescription.xml generated from its declaration (and no other) and run a
//! step, so that an archive whose library and XML come from different builds is refused.

use fmi_export::FmuModel;

/// The library of crate `library` is `M` behind the C ABI: it accepts the GUID of `M`'s
/// declaration, initializes and steps with its start values, and refuses a foreign GUID.
pub fn runs_its_declaration<M: FmuModel>(library: &str) {
    let description = M::description();
    fmi_host::conformance::assert_accepts_the_guid_of_its_description_only(
        library,
        &description.to_xml(),
        &description.guid(),
    );
}
