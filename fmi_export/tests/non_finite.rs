//! A model that computes a NaN or an infinity: the layer reports it as the call's failure
//! (`fmi2Error`, naming the variable) instead of handing it to the host as a value, in each
//! of the three places a model computes values.

use fmi_export::{FmuModel, Log, ModelError, Values};
use fmi_host::{Fmu, Status};
use model_description::{ModelDescription, ModelInfo, Variable};

static INFO: ModelInfo = fmi_export::project_info("divider", "", "");
model_description::variables! {
    static VARIABLES;
    U: Real = Variable::real_input("u", 1.0),
    Y: Real = Variable::real_output("y").depends_on(&["u"]),
    Z: Real = Variable::real_output("z"),
}
static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

/// y = 1/u (direct feedthrough), z = 1/u after each step: u = 0 gives infinity.
#[derive(serde::Serialize, serde::Deserialize)]
struct Divider;

impl FmuModel for Divider {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
    fn new() -> Self {
        Divider
    }
    fn initialize(&mut self, v: &mut Values, _: f64, _: &mut dyn Log) -> Result<(), ModelError> {
        v[Y] = 1.0 / v[U];
        v[Z] = 0.0;
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        v[Y] = 1.0 / v[U];
        Ok(())
    }
    fn do_step(
        &mut self,
        v: &mut Values,
        _: f64,
        _: f64,
        _: &mut dyn Log,
    ) -> Result<(), ModelError> {
        v[Z] = 1.0 / v[U];
        Ok(())
    }
}

fmi_export::export_fmu!(Divider);

fn last_error(i: &fmi_host::Instance<'_>) -> String {
    i.messages()
        .last()
        .map(|m| m.message.clone())
        .unwrap_or_default()
}

#[test]
fn non_finite_values_computed_by_the_model_are_errors() {
    let fmu = Fmu::from_api(fmi_host::in_process_api!());
    let guid = DESCRIPTION.guid();

    // In initialization.
    let mut i = fmu.instantiate("init", &guid).unwrap();
    assert_eq!(i.set_real(&[U.0], &[0.0]), Status::Ok);
    assert_eq!(i.initialize(0.0, None), Status::Error);
    assert!(
        last_error(&i).contains("fmi2ExitInitializationMode: the model computed y (vr 1) = inf"),
        "{}",
        last_error(&i)
    );

    // In the output update after a Set.
    let mut i = fmu.instantiate("update", &guid).unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(i.set_real(&[U.0], &[0.0]), Status::Ok);
    assert_eq!(i.get_real(&[Y.0], &mut [0.0]), Status::Error);
    assert!(
        last_error(&i).contains("fmi2GetReal: the model computed y (vr 1) = inf"),
        "{}",
        last_error(&i)
    );

    // In a step (z), with a state saved before it to recover from.
    let mut i = fmu.instantiate("step", &guid).unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    let saved = i.get_state().unwrap();
    assert_eq!(i.set_real(&[U.0], &[-0.0]), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert!(
        last_error(&i).contains("the model computed"),
        "{}",
        last_error(&i)
    );
    assert_eq!(i.set_state(&saved), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    assert_eq!(i.reals(&[Z.0]), [1.0]);
    assert_eq!(i.free_state(saved), Status::Ok);
}
