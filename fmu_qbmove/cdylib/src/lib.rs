//! `fmu_qbmove`'s shared library: its model behind the FMI 2.0 C ABI. Exporting is this crate's
//! only job, so that tests and other FMUs link `fmu_qbmove` without a second copy of the
//! `fmi2…` symbols.

fmi_export::export_fmu!(fmu_qbmove::QbmoveFmu);
