//! The planar plant's configuration read from one FMU's values, through that FMU's handles.

use aerial_arm::params::Params;
use aerial_arm::plant::{Grasp, Limits, NoiseLevels, PlantConfig, SensorConfig};
use fmi_export::Values;
use model_description::{Boolean, Integer, Real, Reals};

/// Where one FMU's table holds the planar plant's variables: each plant FMU fills this with
/// the handles (and blocks, checked against [`super::entries`]' names) of its own table.
#[derive(Clone, Copy, Debug)]
pub struct Planar {
    pub elastic_joint: Boolean,
    /// In `MODEL_PARAMETER_NAMES` order.
    pub model: Reals<14>,
    pub limits_enabled: Boolean,
    /// u_t_min, u_t_max, u_r_max, tau_max.
    pub limits: Reals<4>,
    pub grasp_enabled: Boolean,
    /// t_g, m_o, T_i.
    pub grasp: Reals<3>,
    pub noise_enabled: Boolean,
    pub noise_seed: Integer,
    pub sampling_enabled: Boolean,
    /// rate_pos, rate_att.
    pub rates: Reals<2>,
    /// In `NoiseLevels` field order.
    pub noise: Reals<6>,
    /// The initial state, q then q̇.
    pub initial: Reals<10>,
    pub integration_step: Real,
}

impl Planar {
    pub fn limits(&self, values: &Values) -> Limits {
        let [u_t_min, u_t_max, u_r_max, tau_max] = values[self.limits];
        Limits {
            enabled: values[self.limits_enabled],
            u_t_min,
            u_t_max,
            u_r_max,
            tau_max,
        }
    }

    /// The planar run the parameters in `values` describe.
    pub fn config(&self, values: &Values) -> PlantConfig {
        let [t_g, m_o, t_i] = values[self.grasp];
        let [rate_pos, rate_att] = values[self.rates];
        let [pos, vel, theta1, theta1_dot, joint, joint_dot] = values[self.noise];
        let levels = NoiseLevels {
            pos,
            vel,
            theta1,
            theta1_dot,
            joint,
            joint_dot,
        };
        let sensors = SensorConfig {
            noise_enabled: values[self.noise_enabled],
            // The Integer's two's-complement bits: every seed, negative ones included, is a
            // distinct generator.
            seed: u64::from(values[self.noise_seed] as u32),
            sampling_enabled: values[self.sampling_enabled],
            rate_pos,
            rate_att,
            sigma: levels.sigma(),
        };
        let initial = values[self.initial];
        PlantConfig {
            params: Params::from_array(values[self.elastic_joint], values[self.model]),
            limits: self.limits(values),
            grasp: values[self.grasp_enabled].then_some(Grasp { t_g, m_o, t_i }),
            sensors,
            initial: (
                std::array::from_fn(|i| initial[i]),
                std::array::from_fn(|i| initial[5 + i]),
            ),
            max_step: values[self.integration_step],
        }
    }
}
