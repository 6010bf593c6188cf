//! The state-deserializer fuzz target of every FMU on stable Rust: mutants of real states (see
//! `robustness::fuzz`) through `fmi_export::decode_state::<Model>` and the FMU's
//! `fmi2DeSerializeFMUstate`, which must agree; accepted mutants are restored and stepped.
//! The FMU crates export no C symbols (their shared libraries are the `*_cdylib` crates), so
//! one binary names all the models.
//!
//! Longer runs: `ROBUSTNESS_FUZZ_ITERATIONS=1000000 ROBUSTNESS_FUZZ_SEED=7 cargo test
//! --release -p robustness --test fuzz_states -- --nocapture`.

use fmi_export::{FmuModel, decode_state};
use fmu_controller::ControllerFmu;
use fmu_hover_controller::HoverFmu;
use fmu_plant::PlantFmu;
use robustness::Target;
use robustness::fuzz::{both_decoders, iterations, seed};

fn fuzz<M: FmuModel>(t: &'static Target) {
    let n = iterations();
    let (tally, after) = both_decoders(t, n, seed(), |b| decode_state::<M>(b).is_ok());
    println!(
        "{}: {n} mutants: {tally:#?}\naccepted and stepped: {after:?}",
        t.name
    );
    assert_eq!(tally.total(), n);
    // The fuzzer reaches behind the checksum: some re-sealed mutants decode.
    assert!(
        tally.accepted() > 0,
        "{}: no mutant got past the checks; the fuzzer is too shallow",
        t.name
    );
}

#[test]
fn plant_states_never_crash_and_both_decoders_agree() {
    fuzz::<PlantFmu>(&robustness::PLANT);
}

#[test]
fn controller_states_never_crash_and_both_decoders_agree() {
    fuzz::<ControllerFmu>(&robustness::CONTROLLER);
}

#[test]
fn hover_controller_states_never_crash_and_both_decoders_agree() {
    fuzz::<HoverFmu>(&robustness::HOVER);
}
