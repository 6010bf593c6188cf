//! What every FMU's declaration must satisfy.

use fmi_export::FmuModel;

/// The declaration of `M` passes the FMI 2.0 rules `model_description` checks (names, types,
/// causalities, start values, units, dependencies) and its modelIdentifier is `identifier`.
pub fn is_valid_fmi<M: FmuModel>(identifier: &str) {
    let md = M::description();
    if let Err(errors) = md.validate() {
        panic!("{identifier}: {errors:#?}");
    }
    assert_eq!(md.info.model_identifier, identifier);
}
