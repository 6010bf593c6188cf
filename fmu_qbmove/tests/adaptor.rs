//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI), and the
//! declaration.

use fmi_export::{FmuModel, Log, Severity, Values};
use fmu_qbmove::QbmoveFmu;
use model_description::VarType;

#[derive(Default)]
struct Recorder(Vec<(Severity, String)>);

impl Log for Recorder {
    fn log(&mut self, severity: Severity, message: &str) {
        self.0.push((severity, message.to_string()));
    }
}

fn vr(name: &str) -> usize {
    QbmoveFmu::description()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name} is declared"))
        .vr as usize
}

fn set(values: &mut Values, name: &str, x: f64) {
    values.reals[vr(name)] = x;
}

fn get(values: &Values, name: &str) -> f64 {
    values.reals[vr(name)]
}

fn start() -> Values {
    Values::from_start_values(QbmoveFmu::description())
}

fn initialized(values: &mut Values) -> Result<QbmoveFmu, String> {
    let mut fmu = QbmoveFmu::new();
    fmu.initialize(values, 0.0, &mut Recorder::default())
        .map(|()| fmu)
        .map_err(|e| e.0)
}

#[test]
fn declaration_is_valid_fmi() {
    let md = QbmoveFmu::description();
    if let Err(errors) = md.validate() {
        panic!("{errors:#?}");
    }
    assert_eq!(md.info.model_identifier, "QbmoveVSA");
    let tau = md.by_name("tau_joint").unwrap();
    assert_eq!(tau.depends_on, &["theta12", "theta1"]);
    assert_eq!(md.by_name("command_mode").unwrap().ty, VarType::Integer);
}

#[test]
fn bad_parameters_and_commands_are_refused_naming_the_variable() {
    type Edit = fn(&mut Values);
    let cases: [(&str, Edit); 9] = [
        ("spring_k1", |v| set(v, "spring_k1", 0.0)),
        ("spring_a2", |v| set(v, "spring_a2", 0.0)),
        ("motor_J", |v| set(v, "motor_J", 0.0)),
        ("preset_max", |v| set(v, "preset_max", 0.9)),
        ("stiffness_ref", |v| set(v, "stiffness_ref", 50.0)),
        ("stiffness_ref", |v| set(v, "stiffness_ref", 0.01)),
        ("preset", |v| {
            v.integers[0] = 1;
            set(v, "preset", 0.75);
        }),
        ("motor_ref_2", |v| {
            v.integers[0] = 1;
            set(v, "theta_eq", -3.0);
            set(v, "preset", 0.5);
        }),
        ("command_mode", |v| v.integers[0] = 3),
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
    set(&mut values, "stiffness_ref", 100.0);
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
    assert!(get(&values, "tau_joint").abs() < 1e-12);
    assert!((get(&values, "joint_stiffness") - 8.0).abs() < 1e-8);
    set(&mut values, "theta12", 0.01);
    fmu.update_outputs(&mut values).unwrap();
    let tau = get(&values, "tau_joint");
    // −2 k cosh(a p) sinh(a δ) = −8 sinh(a δ) / a at δ = 0.01: −0.0801 N m.
    let expected = -8.0 * (8.9992_f64 * 0.01).sinh() / 8.9992;
    assert!((tau - expected).abs() < 1e-8, "{tau} vs {expected}");
    set(&mut values, "theta1", 0.01);
    fmu.update_outputs(&mut values).unwrap();
    assert!(get(&values, "tau_joint").abs() < 1e-12);
}

#[test]
fn the_encoders_sample_at_500_hz() {
    let mut values = start();
    values.integers[0] = 1;
    set(&mut values, "preset", 0.3);
    let mut fmu = initialized(&mut values).unwrap();
    set(&mut values, "theta_eq", 0.1);
    let mut log = Recorder::default();
    let mut changed = Vec::new();
    let mut last = get(&values, "motor_1_meas");
    for k in 0..10 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
        let now = get(&values, "motor_1_meas");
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
    const MEAS: [&str; 6] = [
        "motor_1_meas",
        "motor_2_meas",
        "shaft_meas",
        "motor_1_dot_meas",
        "motor_2_dot_meas",
        "shaft_dot_meas",
    ];
    let mut values = start();
    if let Some(seed) = noise {
        values.booleans[vr("noise_enabled")] = true;
        values.integers[vr("noise_seed")] = seed;
    }
    let mut fmu = initialized(&mut values).unwrap();
    let mut log = Recorder::default();
    for k in 0..100 {
        let t = k as f64 * 1e-3;
        set(&mut values, "theta12", 0.05 * (20.0 * t).sin());
        set(&mut values, "theta12_dot", (20.0 * t).cos());
        fmu.do_step(&mut values, t, 1e-3, &mut log).unwrap();
    }
    (
        MEAS.map(|n| get(&values, n)),
        [
            "motor_1",
            "motor_2",
            "motor_1_dot",
            "motor_2_dot",
            "tau_joint",
            "deflection",
        ]
        .map(|n| get(&values, n)),
        get(&values, "joint_stiffness"),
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
