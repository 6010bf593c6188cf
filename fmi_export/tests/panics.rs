//! Panics where no instance exists yet (`fmi2Instantiate`) or any more (`fmi2FreeInstance`)
//! are caught too. A model that panics on demand, exported into this test binary.

use fmi_export::{FmuModel, Log, ModelError, Values};
use fmi_host::{Fmu, Status};
use model_description::{ModelDescription, ModelInfo, Variable};
use std::sync::atomic::{AtomicBool, Ordering};

static PANIC_IN_NEW: AtomicBool = AtomicBool::new(false);
static PANIC_IN_DROP: AtomicBool = AtomicBool::new(false);

static INFO: ModelInfo = fmi_export::project_info("panicky", "", "");
model_description::variables! {
    static VARIABLES;
    /// Never read or written: the model only panics, but a table needs a variable.
    #[allow(dead_code)]
    Y: Real = Variable::real_output("y"),
}
static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

#[derive(serde::Serialize, serde::Deserialize)]
struct Panicky;

impl Drop for Panicky {
    fn drop(&mut self) {
        if PANIC_IN_DROP.load(Ordering::SeqCst) {
            panic!("panic in drop");
        }
    }
}

impl FmuModel for Panicky {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
    fn new() -> Self {
        if PANIC_IN_NEW.load(Ordering::SeqCst) {
            panic!("panic in new");
        }
        Panicky
    }
    fn initialize(&mut self, _: &mut Values, _: f64, _: &mut dyn Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_outputs(&mut self, _: &mut Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(
        &mut self,
        _: &mut Values,
        _: f64,
        _: f64,
        _: &mut dyn Log,
    ) -> Result<(), ModelError> {
        Ok(())
    }
}

fmi_export::export_fmu!(Panicky);

// One test, so the two flags are never raced by parallel tests.
#[test]
fn panics_in_instantiate_and_free_instance_do_not_reach_the_host() {
    let fmu = Fmu::from_api(fmi_host::in_process_api!());
    let guid = DESCRIPTION.guid();

    PANIC_IN_NEW.store(true, Ordering::SeqCst);
    let log = fmu.instantiate("new", &guid).err().expect("NULL");
    PANIC_IN_NEW.store(false, Ordering::SeqCst);
    assert_eq!(log.len(), 1);
    // The message and where the panic happened (the hook records it instead of printing).
    let m = &log[0].message;
    assert!(
        m.starts_with("fmi2Instantiate: panic: panic in new (at "),
        "{m}"
    );
    assert!(m.contains("tests/panics.rs:"), "{m}");

    let mut i = fmu.instantiate("drop", &guid).unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    PANIC_IN_DROP.store(true, Ordering::SeqCst);
    drop(i); // fmi2FreeInstance: the model's Drop panics inside the FMU
    PANIC_IN_DROP.store(false, Ordering::SeqCst);
}
