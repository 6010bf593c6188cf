//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI), and the
//! declaration.

use fmi_export::{FmuModel, Values};
use fmu_qbmove::QbmoveFmu;
use fmu_qbmove::variables::*;
use fmu_test_kit::Recorder;
use model_description::VarType;

fn start() -> Values {
    fmu_test_kit::start_values::<QbmoveFmu>()
}

fn initialized(values: &mut Values) -> Result<QbmoveFmu, String> {
    let mut fmu = QbmoveFmu::new();
    fmu.initialize(values, 0.0, &mut Recorder::default())
        .map(|()| fmu)
        .map_err(|e| e.0)
}

#[test]
fn declaration_is_valid_fmi() {
    fmu_test_kit::declaration::is_valid_fmi::<QbmoveFmu>("QbmoveVSA");
    let md = QbmoveFmu::description();
    let tau = md.by_name("tau_joint").unwrap();
    assert_eq!(tau.depends_on, &["theta12", "theta1"]);
    assert_eq!(md.by_name("command_mode").unwrap().ty, VarType::Integer);
}

#[test]
fn bad_parameters_and_commands_are_refused_naming_the_variable() {
    type Edit = fn(&mut Values);
    let cases: [(&str, Edit); 9] = [
        ("spring_k1", |v| v[SPRING_K1] = 0.0),
        ("spring_a2", |v| v[SPRING_A2] = 0.0),
        ("motor_J", |v| v[MOTOR_J] = 0.0),
        ("preset_max", |v| v[PRESET_MAX] = 0.9),
        ("stiffness_ref", |v| v[STIFFNESS_REF] = 50.0),
        ("stiffness_ref", |v| v[STIFFNESS_REF] = 0.01),
        ("preset", |v| {
            v[COMMAND_MODE] = 1;
            v[PRESET] = 0.75;
        }),
        ("motor_ref_2", |v| {
            v[COMMAND_MODE] = 1;
            v[THETA_EQ] = -3.0;
            v[PRESET] = 0.5;
        }),
        ("command_mode", |v| v[COMMAND_MODE] = 3),
    ];
    for (name, edit) in cases {
        let mut values = start();
        edit(&mut values);
        let error = initialized(&mut values)
            .err()
            .unwrap_or_else(|| panic!("{name} accepted"));
        assert!(error.starts_with(name), "{name}: {error}");
    }
    // A command that goes bad during the run is refused by the step, by name.
    let mut values = start();
    let mut fmu = initialized(&mut values).unwrap();
    values[STIFFNESS_REF] = 100.0;
    let error = fmu
        .do_step(&mut values, 0.0, 1e-3, &mut Recorder::default())
        .unwrap_err();
    assert!(error.0.starts_with("stiffness_ref"), "{error}");
}

#[test]
fn torque_and_stiffness_follow_the_shaft_input_at_once() {
    // Default: command_mode 2, theta_eq 0, stiffness_ref 8: the shaft at rest at 0 feels
    // no torque and a stiffness of 8; moving θ12 (or θ1) moves the torque before any step.
    let mut values = start();
    let mut fmu = initialized(&mut values).unwrap();
    assert!(values[TAU_JOINT].abs() < 1e-12);
    assert!((values[JOINT_STIFFNESS] - 8.0).abs() < 1e-8);
    values[THETA12] = 0.01;
    fmu.update_outputs(&mut values).unwrap();
    let tau = values[TAU_JOINT];
    // −2 k cosh(a p) sinh(a δ) = −8 sinh(a δ) / a at δ = 0.01: −0.0801 N m.
    let expected = -8.0 * (8.9992_f64 * 0.01).sinh() / 8.9992;
    assert!((tau - expected).abs() < 1e-8, "{tau} vs {expected}");
    values[THETA1] = 0.01;
    fmu.update_outputs(&mut values).unwrap();
    assert!(values[TAU_JOINT].abs() < 1e-12);
}

#[test]
fn the_encoders_sample_at_500_hz() {
    let mut values = start();
    values[COMMAND_MODE] = 1;
    values[PRESET] = 0.3;
    let mut fmu = initialized(&mut values).unwrap();
    values[THETA_EQ] = 0.1;
    let mut log = Recorder::default();
    let mut changed = Vec::new();
    let mut last = values[MOTOR_1_MEAS];
    for k in 0..10 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
        let now = values[MOTOR_1_MEAS];
        if now != last {
            changed.push(k + 1);
        }
        last = now;
    }
    assert_eq!(changed, vec![2, 4, 6, 8, 10]);
}

/// After 0.1 s of a moving link, with the noise off (`None`) or on with a seed: the six
/// encoders, the true motor state with the shaft's torque and deflection, the stiffness.
fn encoders_after_a_swing(noise: Option<i32>) -> ([f64; 6], [f64; 6], f64) {
    let mut values = start();
    if let Some(seed) = noise {
        values[NOISE_ENABLED] = true;
        values[NOISE_SEED] = seed;
    }
    let mut fmu = initialized(&mut values).unwrap();
    let mut log = Recorder::default();
    for k in 0..100 {
        let t = k as f64 * 1e-3;
        values[THETA12] = 0.05 * (20.0 * t).sin();
        values[THETA12_DOT] = (20.0 * t).cos();
        fmu.do_step(&mut values, t, 1e-3, &mut log).unwrap();
    }
    let ([m1, m2, q], [m1_dot, m2_dot, q_dot]) = (values[ANGLE_ENCODERS], values[RATE_ENCODERS]);
    let ([theta1, theta2], [omega1, omega2]) = (values[MOTOR_ANGLES], values[MOTOR_RATES]);
    (
        [m1, m2, q, m1_dot, m2_dot, q_dot],
        [
            theta1,
            theta2,
            omega1,
            omega2,
            values[TAU_JOINT],
            values[DEFLECTION],
        ],
        values[JOINT_STIFFNESS],
    )
}

#[test]
fn the_encoder_noise_is_switched_and_seeded_and_leaves_the_device_alone() {
    let (plain, truth, stiffness) = encoders_after_a_swing(None);
    let (a, truth_a, stiffness_a) = encoders_after_a_swing(Some(5));
    let (b, _, _) = encoders_after_a_swing(Some(5));
    let (c, _, _) = encoders_after_a_swing(Some(6));
    // Off (the default): the noiseless encoders, which sample the true motor state.
    assert_eq!(plain[3], truth[2]);
    // On: the device itself is untouched bit for bit, every encoder reads differently, by
    // a few σ at most (Table II: σ = 0.001/3 rad, 0.002/3 rad/s; 6σ is never reached in
    // practice: probability 2e-9 per draw).
    assert_eq!((truth, stiffness), (truth_a, stiffness_a));
    for i in 0..6 {
        let sigma = if i < 3 { 0.001 / 3.0 } else { 0.002 / 3.0 };
        assert!(
            a[i] != plain[i] && (a[i] - plain[i]).abs() < 6.0 * sigma,
            "{i}"
        );
    }
    // Same seed, same draws; another seed, other draws.
    assert_eq!(a, b);
    assert!(a.iter().zip(&c).all(|(x, y)| x != y));
}
