//! Decay.fmu's shared library: `example_fmu`'s model behind the FMI 2.0 C ABI.

fmi_export::export_fmu!(example_fmu::Decay);
