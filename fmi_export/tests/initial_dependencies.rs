//! The dependency check finds what a declaration gets wrong: a known the model reads but the
//! list leaves out, a listed known the model never reads, an undeclared list; and it accepts
//! the true lists, including a dependency that only shows behind a switch in another base.

use fmi_export::initial_dependencies::{base, check, set};
use fmi_export::{FmuModel, Log, ModelError, Values};
use model_description::{Knowns, ModelDescription, ModelInfo, Start, Variable};

/// The tables are built per test (each with other dependency lists), so they are
/// `numbered` arrays rather than one `variables!` table.
static INFO: ModelInfo = fmi_export::project_info("Affine", "", "");

/// y = a u (+ b when `shifted`), z = b, w undeclared.
fn variables(y: Knowns, z: Knowns, w: Option<Knowns>) -> Vec<Variable> {
    let mut w_var = Variable::real_output("w");
    w_var.initial_depends_on = w;
    model_description::numbered([
        Variable::real_input("u", 2.0),
        Variable::real_output("y")
            .depends_on(&["u"])
            .initial_depends_on(y),
        Variable::real_output("z").initial_depends_on(z),
        w_var,
        Variable::real_parameter("a", 3.0),
        Variable::real_parameter("b", 5.0),
        Variable::boolean_parameter("shifted", false),
    ])
    .to_vec()
}

fn initialize(v: &mut Values) {
    let (u, a, b) = (v.reals[0], v.reals[4], v.reals[5]);
    v.reals[1] = a * u + if v.booleans[0] { b } else { 0.0 };
    v.reals[2] = b;
    v.reals[3] = 1.0;
}

macro_rules! affine {
    ($name:ident, $variables:expr) => {
        #[derive(serde::Serialize, serde::Deserialize)]
        struct $name;

        impl FmuModel for $name {
            fn description() -> &'static ModelDescription {
                static DESCRIPTION: std::sync::OnceLock<ModelDescription> =
                    std::sync::OnceLock::new();
                DESCRIPTION.get_or_init(|| ModelDescription {
                    info: &INFO,
                    variables: Vec::leak($variables),
                })
            }
            fn new() -> Self {
                $name
            }
            fn initialize(
                &mut self,
                v: &mut Values,
                _: f64,
                _: &mut dyn Log,
            ) -> Result<(), ModelError> {
                initialize(v);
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
    };
}

affine!(
    Right,
    variables(&[&["u", "a"], &["b", "shifted"]], &[&["b"]], Some(&[]))
);
affine!(
    Wrong,
    variables(&[&["u", "a", "shifted"]], &[&["a", "b"]], None)
);

fn bases<M: FmuModel>() -> Vec<Values> {
    vec![
        base::<M>(|_, _| {}),
        base::<M>(|md, v| set(md, v, "shifted", Start::Boolean(true))),
    ]
}

#[test]
fn the_true_lists_pass_with_a_switch_turned_in_the_second_base() {
    assert_eq!(check::<Right>(&bases::<Right>()), Ok(()));
    // From the first base alone (not shifted), b never changes y: the list looks too long.
    assert_eq!(
        check::<Right>(&bases::<Right>()[..1]),
        Err(vec![
            "y: lists b, which changes it from no base configuration".to_string()
        ])
    );
}

#[test]
fn a_missing_an_extra_and_an_undeclared_list_are_named() {
    let problems = check::<Wrong>(&bases::<Wrong>()).unwrap_err();
    assert_eq!(
        problems,
        [
            "y: changes with b, which it does not list",
            "z: lists a, which changes it from no base configuration",
            "w: declares no initial dependencies",
        ]
    );
}
