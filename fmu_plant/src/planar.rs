//! What the two plant FMUs share. AerialArm3DPlant declares the planar plant's variables
//! under the same names with the same meaning (so AerialArmController connects to either
//! plant unchanged); writing those entries and reading them back once, here, keeps the two
//! from drifting apart. Each plant's table takes the [`entries`], and its adaptor reads them
//! through the handles its own declaration gave ([`Planar`]).

pub mod entries;
mod handles;
pub mod report;

pub use handles::Planar;

/// The [`Planar`] of the variable table in scope: its handles carry the planar names
/// (`ELASTIC_JOINT`, `G`…`KE`, `U_T_MIN`…`TAU_MAX`, …) as both plant tables declare them, and
/// each block is checked against the entries' names at compile time. Written once so that
/// the two plants cannot bind their blocks differently.
#[macro_export]
macro_rules! planar_handles {
    ($table:ident) => {
        $crate::planar::Planar {
            elastic_joint: ELASTIC_JOINT,
            model: ::model_description::Reals::span(G, KE)
                .named(&$table, ::aerial_arm::params::MODEL_PARAMETER_NAMES),
            limits_enabled: LIMITS_ENABLED,
            limits: ::model_description::Reals::span(U_T_MIN, TAU_MAX)
                .named(&$table, $crate::planar::entries::LIMIT_NAMES),
            grasp_enabled: GRASP_ENABLED,
            grasp: ::model_description::Reals::span(T_G, T_I)
                .named(&$table, $crate::planar::entries::GRASP_NAMES),
            noise_enabled: NOISE_ENABLED,
            noise_seed: NOISE_SEED,
            sampling_enabled: SAMPLING_ENABLED,
            rates: ::model_description::Reals::span(RATE_POS, RATE_ATT)
                .named(&$table, $crate::planar::entries::RATE_NAMES),
            noise: ::model_description::Reals::span(NOISE_POS, NOISE_JOINT_DOT)
                .named(&$table, $crate::planar::entries::NOISE_NAMES),
            initial: ::model_description::Reals::span(X1_0, THETA1M_DOT_0)
                .named(&$table, $crate::planar::entries::INITIAL_NAMES),
            integration_step: INTEGRATION_STEP,
        }
    };
}
