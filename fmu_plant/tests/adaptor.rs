//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI).

use aerial_arm::dynamics::hover_inputs;
use aerial_arm::params::Params;
use fmi_export::{FmuModel, Severity, Values};
use fmu_plant::PlantFmu;
use fmu_plant::variables::*;
use fmu_test_kit::Recorder;

fn start_values() -> Values {
    fmu_test_kit::start_values::<PlantFmu>()
}

fn initialized(values: &mut Values) -> Result<PlantFmu, String> {
    let mut fmu = PlantFmu::new();
    fmu.initialize(values, 0.0, &mut Recorder::default())
        .map(|()| fmu)
        .map_err(|e| e.0)
}

#[test]
fn bad_parameters_are_refused_naming_the_variable() {
    type Edit = fn(&mut Values);
    let cases: [(&str, Edit); 10] = [
        ("m1", |v| v[M1] = 0.0),
        ("J1", |v| v[J1] = -1.0),
        ("ke", |v| {
            v[ELASTIC_JOINT] = true;
            v[KE] = 0.0;
        }),
        ("u_t_min", |v| v[U_T_MIN] = 200.0),
        ("rate_pos", |v| {
            v[SAMPLING_ENABLED] = true;
            v[RATE_POS] = 0.0;
        }),
        ("rate_att", |v| {
            v[SAMPLING_ENABLED] = true;
            v[RATE_ATT] = -5.0;
        }),
        ("T_i", |v| {
            v[GRASP_ENABLED] = true;
            v[T_I] = 0.0;
        }),
        ("m_o", |v| {
            v[GRASP_ENABLED] = true;
            v[M_O] = -1.0;
        }),
        ("noise_theta1_dot", |v| v[NOISE_THETA1_DOT] = -0.1),
        ("integration_step", |v| v[INTEGRATION_STEP] = 0.0),
    ];
    for (name, edit) in cases {
        let mut values = start_values();
        edit(&mut values);
        let error = initialized(&mut values)
            .err()
            .unwrap_or_else(|| panic!("{name} accepted"));
        assert!(error.starts_with(name), "{name}: {error}");
    }
    // What is switched off is not checked: ke in Case-R, rates without sampling.
    let mut values = start_values();
    values[KE] = 0.0;
    values[RATE_POS] = 0.0;
    values[T_I] = 0.0;
    assert!(initialized(&mut values).is_ok());
}

#[test]
fn outputs_are_right_at_the_start() {
    let mut values = start_values();
    values[PLANAR.initial] = [0.5, -2.0, 0.1, 0.3, 0.4, 0.2, -0.1, 0.05, 1.0, -1.0];
    values[U_T] = 500.0;
    values[TAU] = -7.0;
    let _fmu = initialized(&mut values).unwrap();
    // Case-R (the default): the motor is the link.
    let expected = [0.5, -2.0, 0.1, 0.3, 0.3, 0.2, -0.1, 0.05, 1.0, 1.0];
    assert_eq!(values[STATE], expected);
    assert_eq!(values[MEASURED], expected);
    // p_e = p_c1 + R(θ12)(d2 + de) with d2 + de = (0, 0.4): (0.4 sin θ12, 0.4 cos θ12).
    let (s, c) = 0.3f64.sin_cos();
    assert!((values[XE] - (0.5 + 0.4 * s)).abs() < 1e-15);
    assert!((values[ZE] - (-2.0 + 0.4 * c)).abs() < 1e-15);
    // ṗ_e = ṗ_c1 + R'(θ12)(d2 + de) θ̇12 = ṗ_c1 + 0.4 (cos θ12, −sin θ12) θ̇12.
    assert!((values[XE_DOT] - (0.2 + 0.4 * c)).abs() < 1e-15);
    assert!((values[ZE_DOT] - (-0.1 - 0.4 * s)).abs() < 1e-15);
    assert_eq!(values[APPLIED], [128.0, 0.0, -5.0]);
    assert!(!values[GRASPED]);
}

#[test]
fn update_outputs_follows_the_inputs_through_the_limits() {
    let mut values = start_values();
    let mut fmu = initialized(&mut values).unwrap();
    values[U_R] = -9.0;
    fmu.update_outputs(&mut values).unwrap();
    assert_eq!(values[U_R_APPLIED], -3.0);
    let mut free = start_values();
    free[LIMITS_ENABLED] = false;
    let mut fmu = initialized(&mut free).unwrap();
    free[U_R] = -9.0;
    fmu.update_outputs(&mut free).unwrap();
    assert_eq!(free[U_R_APPLIED], -9.0);
}

#[test]
fn hover_holds_and_the_grasp_is_logged() {
    let mut values = start_values();
    values[ELASTIC_JOINT] = true;
    values[GRASP_ENABLED] = true;
    values[T_G] = 0.05;
    let (u, theta1m) = hover_inputs(&Params::nominal(true), 0.0);
    values[THETA1M_0] = theta1m;
    values[INPUTS] = u;
    let mut fmu = initialized(&mut values).unwrap();
    let mut log = Recorder::default();
    for k in 0..40 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
        // Hover is exact to rounding until the object is caught.
        assert!(values[Z1].abs() < 1e-12, "step {k}");
    }
    assert!(!values[GRASPED]);
    for k in 40..100 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    assert!(values[GRASPED]);
    // 0.5 kg more with the hover thrust of the empty system: it sinks (z down).
    assert!(values[Z1_DOT] > 0.1);
    let events: Vec<_> = log
        .0
        .iter()
        .filter(|(s, m)| *s == Severity::Event && m.contains("grasp"))
        .collect();
    assert_eq!(events.len(), 1, "{:?}", log.0);
}

#[test]
fn fmu_state_round_trip_continues_bit_for_bit() {
    let mut values = start_values();
    values[ELASTIC_JOINT] = true;
    values[NOISE_ENABLED] = true;
    values[SAMPLING_ENABLED] = true;
    values[U_T] = 15.0;
    let mut fmu = initialized(&mut values).unwrap();
    let mut log = Recorder::default();
    for k in 0..333 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    let saved = postcard::to_allocvec(&fmu).unwrap();
    let (mut copy_values, mut copy): (Values, PlantFmu) =
        (values.clone(), postcard::from_bytes(&saved).unwrap());
    for k in 333..1000 {
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
        copy.do_step(&mut copy_values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
        assert_eq!(copy_values, values, "step {k}");
    }
}

#[test]
fn an_unstable_run_fails_and_keeps_finite_outputs() {
    let mut values = start_values();
    values[ELASTIC_JOINT] = true;
    values[KE] = 1e12;
    values[THETA1M_0] = 0.1;
    let mut log = Recorder::default();
    let mut fmu = PlantFmu::new();
    fmu.initialize(&mut values, 0.0, &mut log).unwrap();
    assert!(
        log.0
            .iter()
            .any(|(s, m)| *s == Severity::Warning && m.contains("integration_step")),
        "a stiffness the step cannot resolve is flagged: {:?}",
        log.0
    );
    let error = (0..1000)
        .find_map(|k| {
            fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
                .err()
        })
        .expect("diverges");
    assert!(error.0.contains("non-finite"), "{error}");
    assert!(values.reals.iter().all(|x| x.is_finite()));
}
