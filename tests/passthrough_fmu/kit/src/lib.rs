//! The pass-through FMUs' shared parts: the model ([`pass_through`]) and [`pass_through_fmu!`],
//! which gives a pass-through crate its declaration (a real FMU's variables under its own
//! model identifier, and so its own GUID) in one invocation.

pub mod pass_through;

pub use pass_through::{Declaration, PassThrough, real_vrs};

/// Declares, in the invoking crate, `description()` and the model type `$model`: the
/// variables of `$variables::DESCRIPTION` under the model name and identifier `$name`, with
/// the project's model-level facts (`fmi_export::project_info`).
#[macro_export]
macro_rules! pass_through_fmu {
    ($model:ident, $variables:path, $name:literal, $what:literal) => {
        mod __pass_through {
            use model_description::{ModelDescription, ModelInfo};
            use $variables as declared;

            static INFO: ModelInfo =
                fmi_export::project_info($name, $what, env!("CARGO_PKG_VERSION"));

            pub static DESCRIPTION: ModelDescription = ModelDescription {
                info: &INFO,
                variables: declared::DESCRIPTION.variables,
            };

            pub struct Declared;

            impl $crate::Declaration for Declared {
                fn description() -> &'static ModelDescription {
                    &DESCRIPTION
                }
            }
        }

        pub fn description() -> &'static model_description::ModelDescription {
            &__pass_through::DESCRIPTION
        }

        pub type $model = $crate::PassThrough<__pass_through::Declared>;
    };
}
