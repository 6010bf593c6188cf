//! The state-deserializer fuzz target of every FMU on stable Rust: mutants of real states (see
//! `robustness::fuzz`) through `fmi_export::decode_state::<Model>` and the FMU's
//! `fmi2DeSerializeFMUstate`, which must agree; accepted mutants are restored and stepped.
//! The FMU crates export no C symbols (their shared libraries are the `*_cdylib` crates), so
//! one binary names all the models.
//!
//! Longer runs: `ROBUSTNESS_FUZZ_ITERATIONS=1000000 ROBUSTNESS_FUZZ_SEED=7 cargo test
//! --release -p robustness --test fuzz_states -- --nocapture`.

use fmi_export::{FmuModel, decode_state};
use fmu_bridge::BridgeFmu;
use fmu_controller::ControllerFmu;
use fmu_hover_controller::HoverFmu;
use fmu_plane_b::PlaneBFmu;
use fmu_plant::PlantFmu;
use fmu_plant3d::Plant3Fmu;
use fmu_qbmove::QbmoveFmu;
use robustness::Target;
use robustness::fuzz::{both_decoders, iterations, seed};

const FUZZED: &str = "fuzzed serialized states (both decoders)";

fn fuzz<M: FmuModel>(t: &'static Target) {
    let n = iterations();
    // A panic stops the fuzzer at the mutant that caused it: recorded as one failed case.
    let (tally, after) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        both_decoders(t, n, seed(), |b| decode_state::<M>(b).is_ok())
    }))
    .unwrap_or_else(|panic| {
        robustness::record::ran(FUZZED, t, false);
        std::panic::resume_unwind(panic)
    });
    println!(
        "{}: {n} mutants: {tally:#?}\naccepted and stepped: {after:?}",
        t.name
    );
    assert_eq!(tally.total(), n);
    // The fuzzer reaches behind the checksum: some re-sealed mutants decode.
    let deep = tally.accepted() > 0;
    robustness::record::ran_many(FUZZED, t, n, usize::from(!deep));
    assert!(
        deep,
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

#[test]
fn plant_3d_states_never_crash_and_both_decoders_agree() {
    fuzz::<Plant3Fmu>(&robustness::PLANT_3D);
}

#[test]
fn plane_b_states_never_crash_and_both_decoders_agree() {
    fuzz::<PlaneBFmu>(&robustness::PLANE_B);
}

#[test]
fn qbmove_states_never_crash_and_both_decoders_agree() {
    fuzz::<QbmoveFmu>(&robustness::QBMOVE);
}

#[test]
fn bridge_states_never_crash_and_both_decoders_agree() {
    fuzz::<BridgeFmu>(&robustness::BRIDGE);
}
