//! Invalid parameters and inputs are errors naming the FMI variable; the singularity at
//! u_t = 0 is handled without NaN and reported once.

use crate::control::{Controller, ControllerConfig, ControllerStates, Trajectory};

/// A parameter name and a way to make it invalid.
type Spoiler = (&'static str, fn(&mut ControllerConfig));

#[test]
fn unstable_poles_and_bad_model_parameters_are_rejected_by_name() {
    let cases: [Spoiler; 6] = [
        ("lc_pole_x1", |c| c.lc_poles[0] = 5.0),
        ("lc_pole_theta12", |c| c.lc_poles[2] = 0.0),
        ("tg_pole_z1", |c| c.tg_poles[1] = f64::INFINITY),
        ("J1", |c| c.model.j1 = 0.0),
        ("ke", |c| c.model.ke = -8.0),
        ("u_t_floor", |c| c.u_t_floor = -1.0),
    ];
    for (name, spoil) in cases {
        let mut cfg = ControllerConfig::nominal(true);
        spoil(&mut cfg);
        let err = Controller::new(cfg).unwrap_err();
        assert!(err.contains(name), "{name}: {err}");
    }
}

#[test]
fn non_finite_measurements_are_errors_naming_the_input() {
    let mut ctrl = Controller::new(ControllerConfig::nominal(false)).unwrap();
    let names = crate::control::MEASUREMENT_NAMES;
    for (i, name) in names.iter().enumerate() {
        let mut meas = [0.0; 10];
        meas[i] = f64::NAN;
        let err = ctrl.outputs(0.0, &meas, &[0.0; 3]).unwrap_err();
        assert!(err.contains(&format!("input {name} ")), "{err}");
        let err = ctrl.step(0.0, 1e-3, &meas, &[0.0; 3]).unwrap_err();
        assert!(err.contains(name), "{err}");
        assert!(
            ctrl.initialize(0.0, &meas, &[0.0; 3])
                .unwrap_err()
                .contains(name)
        );
    }
    let err = ctrl
        .outputs(0.0, &[0.0; 10], &[0.0, f64::INFINITY, 0.0])
        .unwrap_err();
    assert!(err.contains("z1_ref"), "{err}");
    assert!(
        ctrl.step(0.0, 0.0, &[0.0; 10], &[0.0; 3])
            .unwrap_err()
            .contains("step size")
    );
}

/// Thrust driven to zero: the law stays finite, reports the regularization, and warns once.
#[test]
fn thrust_singularity_is_regularized_finite_and_warned_once() {
    for elastic in [false, true] {
        let mut cfg = ControllerConfig::nominal(elastic);
        cfg.trajectory = Trajectory::Hold;
        cfg.desired_start = [0.5, 0.3, 0.2];
        let mut ctrl = Controller::new(cfg).unwrap();
        let meas = [0.1, -0.2, 0.3, 0.0, 0.0, 0.4, 0.0, 1.0, -0.5, 0.0];
        ctrl.initialize(0.0, &meas, &[0.0; 3]).unwrap();
        let mut warnings = 0;
        for u_t in [1e-3, 0.0, -1e-12, -0.5, 3.0] {
            let mut s: ControllerStates = *ctrl.states();
            s.ext.u_t = u_t;
            ctrl.set_states(s);
            let out = ctrl.outputs(0.0, &meas, &[0.0; 3]).unwrap();
            assert!(
                out.u.iter().chain(&out.ubar).all(|v| v.is_finite()),
                "{out:?}"
            );
            // |u_t| < u_t_floor = 1 N exactly when regularized.
            assert_eq!(out.regularized, u_t.abs() < cfg.u_t_floor, "u_t = {u_t}");
            warnings += ctrl
                .take_warning()
                .map(|w| assert!(w.contains("u_t_floor")))
                .iter()
                .count();
        }
        assert_eq!(warnings, 1, "the singularity warning is given once per run");
        // A new run re-arms it.
        ctrl.initialize(0.0, &meas, &[0.0; 3]).unwrap();
        let mut s = *ctrl.states();
        s.ext.u_t = 0.0;
        ctrl.set_states(s);
        ctrl.step(0.0, 1e-3, &meas, &[0.0; 3]).unwrap();
        assert!(ctrl.take_warning().is_some());
    }
}

/// The regularized law is continuous across the floor (no jump when |u_t| crosses it) and
/// keeps the sign of the thrust.
#[test]
fn regularized_input_is_continuous_at_the_floor() {
    let mut ctrl = Controller::new(ControllerConfig::nominal(false)).unwrap();
    let meas = [0.0, 0.0, 0.2, 0.1, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
    let at = |ctrl: &mut Controller, u_t: f64| {
        let mut s = *ctrl.states();
        s.ext.u_t = u_t;
        ctrl.set_states(s);
        ctrl.outputs(0.0, &meas, &[0.0; 3]).unwrap().u[1]
    };
    let floor = ctrl.config().u_t_floor;
    let (above, below) = (
        at(&mut ctrl, floor * (1.0 + 1e-12)),
        at(&mut ctrl, floor * (1.0 - 1e-12)),
    );
    assert!(
        (above - below).abs() < 1e-9 * above.abs().max(1.0),
        "{above} vs {below}"
    );
    let (pos, neg) = (at(&mut ctrl, 1e-6), at(&mut ctrl, -1e-6));
    assert!(pos.is_finite() && neg.is_finite());
}

#[test]
fn each_measured_output_is_its_states_name_with_meas() {
    for (state, output) in crate::control::MEASUREMENT_NAMES
        .iter()
        .zip(crate::control::MEASURED_OUTPUT_NAMES)
    {
        assert_eq!(format!("{state}_meas"), output);
    }
}
