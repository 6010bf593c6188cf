//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI), closed around the
//! plain-Rust plant.

use aerial_arm::control::{Controller, ControllerConfig};
use aerial_arm::dynamics::hover_inputs;
use aerial_arm::params::Params;
use aerial_arm::plant::{Plant, PlantConfig};
use fmi_export::{FmuModel, Severity, Values};
use fmu_controller::ControllerFmu;
use fmu_controller::variables::*;
use fmu_test_kit::Recorder;

fn start_values() -> Values {
    fmu_test_kit::start_values::<ControllerFmu>()
}

fn initialized(values: &mut Values, log: &mut Recorder) -> Result<ControllerFmu, String> {
    let mut fmu = ControllerFmu::new();
    fmu.initialize(values, 0.0, log)
        .map(|()| fmu)
        .map_err(|e| e.0)
}

#[test]
fn bad_parameters_are_refused_naming_the_variable() {
    type Edit = fn(&mut Values);
    let cases: [(&str, Edit); 9] = [
        ("lc_pole_x1", |v| v[LC_POLE_X1] = 2.0),
        ("lc_pole_theta12", |v| v[LC_POLE_THETA12] = 0.0),
        ("tg_pole_z1", |v| v[TG_POLE_Z1] = 1e-9),
        ("trajectory", |v| v[TRAJECTORY] = 7),
        ("m1", |v| v[M1] = 0.0),
        ("ke", |v| {
            v[ELASTIC_JOINT] = true;
            v[KE] = 0.0;
        }),
        ("osc_period", |v| {
            v[TRAJECTORY] = 2;
            v[OSC_PERIOD] = 0.0;
        }),
        ("u_t_floor", |v| v[U_T_FLOOR] = 0.0),
        ("m_o", |v| {
            v[KNOWN_OBJECT_MASS] = true;
            v[M_O] = -0.5;
        }),
    ];
    for (name, edit) in cases {
        let mut values = start_values();
        edit(&mut values);
        let error = initialized(&mut values, &mut Recorder::default())
            .err()
            .unwrap_or_else(|| panic!("{name} accepted"));
        assert!(error.starts_with(name), "{name}: {error}");
    }
}

#[test]
fn at_rest_the_outputs_are_hover() {
    for elastic in [false, true] {
        let p = Params::nominal(elastic);
        let (u, theta1m) = hover_inputs(&p, 0.4);
        let mut values = start_values();
        values[ELASTIC_JOINT] = elastic;
        values[THETA12_D0] = 0.4;
        values[MEASURED] = [0.0, 0.0, 0.0, 0.4, theta1m, 0.0, 0.0, 0.0, 0.0, 0.0];
        let _fmu = initialized(&mut values, &mut Recorder::default()).unwrap();
        let got = values[COMMANDS];
        for i in 0..3 {
            // The hover balance holds to rounding (a handful of flops on O(10) values).
            assert!(
                (got[i] - u[i]).abs() < 1e-12,
                "elastic={elastic}: {got:?} vs {u:?}"
            );
        }
        assert_eq!(values[THETA12_D], 0.4);
        assert!(!values[THRUST_FLOOR_ACTIVE]);
    }
}

/// The adaptor adds nothing: closed around the plant it reproduces the plain controller bit
/// for bit, with the zero-order-hold compensation (the default) or without it, and the loop
/// converges to the desired pose.
#[test]
fn closed_loop_through_the_adaptor_matches_the_plain_controller() {
    for (elastic, zoh) in [(false, true), (true, true), (false, false), (true, false)] {
        let h = 1e-3;
        let mut plant_cfg = PlantConfig::nominal(elastic);
        plant_cfg.limits.enabled = false;
        let mut plant = Plant::new(plant_cfg, 0.0).unwrap();
        let mut twin_plant = plant.clone();
        let mut values = start_values();
        values[ELASTIC_JOINT] = elastic;
        values[X1_D0] = 0.2;
        values[Z1_D0] = -0.1;
        values[THETA12_D0] = 0.3;
        values[ZOH_COMPENSATION] = zoh;
        values[MEASURED] = plant.measured();
        let mut log = Recorder::default();
        let mut fmu = initialized(&mut values, &mut log).unwrap();
        let mut cfg = ControllerConfig::nominal(elastic);
        cfg.desired_start = [0.2, -0.1, 0.3];
        let mut twin = Controller::new(cfg).unwrap().with_zoh_compensation(zoh);
        twin.initialize(0.0, &twin_plant.measured(), &[0.0; 3])
            .unwrap();
        for k in 0..6000 {
            let t = k as f64 * h;
            values[MEASURED] = plant.measured();
            fmu.update_outputs(&mut values).unwrap();
            let u = values[COMMANDS];
            let meas = twin_plant.measured();
            let out = twin.outputs(t, &meas, &[0.0; 3]).unwrap();
            assert_eq!(u, out.u, "step {k}");
            fmu.do_step(&mut values, t, h, &mut log).unwrap();
            twin.step(t, h, &meas, &[0.0; 3]).unwrap();
            plant.step(t, h, u).unwrap();
            twin_plant.step(t, h, out.u).unwrap();
        }
        let q = plant.q();
        // λ ≥ 5 rad/s for 6 s: e^{−30}(30³/6) ≈ 4e-10 of the initial offsets, plus the sampled
        // loop's residue at rest, which is zero.
        for (i, target) in [(0, 0.2), (1, -0.1), (3, 0.3)] {
            assert!(
                (q[i] - target).abs() < 1e-6,
                "elastic={elastic} zoh={zoh}: q = {q:?}"
            );
        }
        assert_eq!(log.warnings(), 0);
    }
}

/// At the start and after a few steps (when the zero-order-hold compensation has the
/// history it extrapolates from, and u_t is the mean over the coming step).
#[test]
fn declared_dependencies_are_the_real_ones() {
    for steps in [0, 3] {
        let mut values = start_values();
        values[ELASTIC_JOINT] = true;
        values[TRAJECTORY] = 3;
        values[X1_REF] = 0.5;
        let mut fmu = initialized(&mut values, &mut Recorder::default()).unwrap();
        for k in 0..steps {
            fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut Recorder::default())
                .unwrap();
        }
        fmu.update_outputs(&mut values).unwrap();
        let before = values[COMMANDS];
        let desired = values[X1_D];
        values[THETA1] = 0.1;
        values[X1_REF] = 1.0;
        fmu.update_outputs(&mut values).unwrap();
        let after = values[COMMANDS];
        assert_eq!(after[0], before[0], "u_t has no direct feedthrough");
        assert_ne!(after[1], before[1], "u_r depends on the inputs");
        assert_ne!(after[2], before[2], "Case-E τ depends on the inputs");
        assert_eq!(values[X1_D], desired, "x1_d is a TG state");
    }
}

#[test]
fn non_finite_inputs_are_errors_naming_the_input() {
    let mut values = start_values();
    let mut fmu = initialized(&mut values, &mut Recorder::default()).unwrap();
    values[THETA12_DOT] = f64::NAN;
    let err = fmu.update_outputs(&mut values).unwrap_err().0;
    assert!(err.contains("theta12_dot"), "{err}");
    let err = fmu
        .do_step(&mut values, 0.0, 1e-3, &mut Recorder::default())
        .unwrap_err()
        .0;
    assert!(err.contains("theta12_dot"), "{err}");
}

/// With g = 0 the hover thrust is 0: the DFL starts at its singularity, so the floor is
/// active, the outputs stay finite, and the warning is logged once however many steps run.
#[test]
fn singularity_warning_is_logged_once() {
    let mut values = start_values();
    values[G] = 0.0;
    let mut log = Recorder::default();
    let mut fmu = initialized(&mut values, &mut log).unwrap();
    assert!(values[THRUST_FLOOR_ACTIVE]);
    for k in 0..100 {
        fmu.update_outputs(&mut values).unwrap();
        assert!(values[COMMANDS].iter().all(|u| u.is_finite()));
        fmu.do_step(&mut values, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    let warnings: Vec<_> = log
        .0
        .iter()
        .filter(|(s, _)| *s == Severity::Warning)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].1.contains("u_t_floor"));
}

#[test]
fn case_e_grasp_with_unknown_mass_is_warned_about() {
    let mut values = start_values();
    values[ELASTIC_JOINT] = true;
    values[TRAJECTORY] = 1;
    let mut log = Recorder::default();
    initialized(&mut values, &mut log).unwrap();
    assert_eq!(log.warnings(), 1);
    values[KNOWN_OBJECT_MASS] = true;
    let mut log = Recorder::default();
    initialized(&mut values, &mut log).unwrap();
    assert_eq!(log.warnings(), 0);
}

/// The FMU state (what fmi2GetFMUstate serializes) carries everything: a restored copy
/// continues bit for bit, across the model switch at t_g.
#[test]
fn serialized_state_continues_identically() {
    let mut values = start_values();
    values[TRAJECTORY] = 1;
    values[KNOWN_OBJECT_MASS] = true;
    let mut log = Recorder::default();
    let mut fmu = initialized(&mut values, &mut log).unwrap();
    let h = 1e-3;
    let drive = |fmu: &mut ControllerFmu, values: &mut Values, from: usize, to: usize| {
        let mut trace = Vec::new();
        for k in from..to {
            let t = k as f64 * h;
            values[MEASURED] = [0.01 * t, 0.0, 0.0, 0.1, 0.1, 0.01, 0.0, 0.0, 0.0, 0.0];
            fmu.update_outputs(values).unwrap();
            trace.push(values[COMMANDS]);
            fmu.do_step(values, t, h, &mut Recorder::default()).unwrap();
        }
        trace
    };
    drive(&mut fmu, &mut values, 0, 2000);
    let bytes = postcard::to_allocvec(&fmu).unwrap();
    let mut copy: ControllerFmu = postcard::from_bytes(&bytes).unwrap();
    let mut copy_values = values.clone();
    let a = drive(&mut fmu, &mut values, 2000, 3000);
    let b = drive(&mut copy, &mut copy_values, 2000, 3000);
    assert_eq!(a, b);
}
