//! QbmoveVSA's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`),
//! from bases that turn every switch a dependency can hide behind: each command mode, the
//! shaft off the equilibrium and moving (a spring on its stop in one), noise on.

use fmi_export::Values;
use fmi_export::initial_dependencies::base;
use fmu_qbmove::QbmoveFmu;
use fmu_qbmove::variables::*;
use fmu_test_kit::initial_dependencies::are_observed;

/// The link and the housing off the origin and moving, every command input off zero, in
/// `command_mode` `mode`, with the noise on if `noisy`, then `setup`.
fn moving(mode: i32, noisy: bool, setup: impl FnOnce(&mut Values)) -> Values {
    base::<QbmoveFmu>(|_, v| {
        v[PLANT_ANGLES] = [0.3, 0.1, 0.7, -0.2];
        v[THETA_EQ] = 0.15;
        v[PRESET] = 0.4;
        v[STIFFNESS_REF] = 5.0;
        v[MOTOR_REFS] = [0.5, -0.2];
        v[COMMAND_MODE] = mode;
        if noisy {
            v[NOISE_ENABLED] = true;
            v[NOISE_SEED] = 3;
        }
        setup(v);
    })
}

fn bases() -> Vec<Values> {
    vec![
        base::<QbmoveFmu>(|_, _| {}),
        moving(2, true, |_| {}),
        moving(1, true, |_| {}),
        moving(0, true, |_| {}),
        // Motor 1 0.85 rad ahead of the shaft: spring 1 past its 0.8 rad stop and within
        // the perturbed 0.88, so that the stop's position shows in torque and stiffness.
        moving(0, false, |v| v[MOTOR_REF_1] = 1.05),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    are_observed::<QbmoveFmu>(&bases());
}
