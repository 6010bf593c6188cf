//! The initial-dependency check every FMU's tests run, from bases of the FMU's own switches
//! (`fmi_export::initial_dependencies`): the same call for a plant as for a controller.

use fmi_export::initial_dependencies::{check, observe};
use fmi_export::{FmuModel, Values};

/// `M`'s declared initial dependencies are what its initial outputs are observed to be
/// computed from across `bases`; with `SHOW_OBSERVED` set, what each base shows is printed.
pub fn are_observed<M: FmuModel>(bases: &[Values]) {
    if std::env::var_os("SHOW_OBSERVED").is_some() {
        for b in bases {
            for (u, ks) in observe::<M>(b) {
                eprintln!("{u}: {ks:?}");
            }
            eprintln!("--");
        }
    }
    if let Err(problems) = check::<M>(bases) {
        panic!("{problems:#?}");
    }
}
