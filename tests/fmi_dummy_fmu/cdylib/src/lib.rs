//! The test model `fmi_dummy_fmu::first_order` as a shared library: exporting is this
//! crate's only job, so the model itself links anywhere without `fmi2…` symbols.

fmi_export::export_fmu!(fmi_dummy_fmu::first_order::FirstOrder);
