//! The FMI adaptor through the FmuModel trait: start values in, hover commands out.

use aerial_arm::dynamics::hover_inputs;
use aerial_arm::params::Params;
use fmi_export::{FmuModel, Log, Severity, Values};
use fmu_hover_controller::HoverFmu;
use fmu_hover_controller::variables::*;

#[derive(Default)]
struct Collect(Vec<String>);

impl Log for Collect {
    fn log(&mut self, _: Severity, message: &str) {
        self.0.push(message.to_string());
    }
}

fn values() -> Values {
    Values::from_start_values(HoverFmu::description())
}

fn outputs(v: &Values) -> [f64; 3] {
    [v[U_T], v[U_R], v[TAU]]
}

#[test]
fn at_rest_on_the_desired_pose_it_commands_the_hover_inputs() {
    for elastic in [false, true] {
        let mut v = values();
        v[ELASTIC_JOINT] = elastic;
        let p = Params::nominal(elastic);
        let (u, theta1m) = hover_inputs(&p, 0.0);
        v[MEASURED.at(4)] = theta1m;
        let mut fmu = HoverFmu::new();
        let mut log = Collect::default();
        fmu.initialize(&mut v, 0.0, &mut log).unwrap();
        for (got, want) in outputs(&v).iter().zip(u) {
            assert!(
                (got - want).abs() < 1e-12,
                "elastic={elastic}: {got} vs {want}"
            );
        }
        assert!(log.0[0].contains("LQR about hover"), "{:?}", log.0);
        fmu.do_step(&mut v, 0.0, 1e-3, &mut log).unwrap();
        assert!(
            (outputs(&v)[0] - u[0]).abs() < 1e-12,
            "still at rest, still hovering"
        );
    }
}

#[test]
fn a_measured_offset_is_answered_through_update_outputs() {
    let mut v = values();
    let mut fmu = HoverFmu::new();
    fmu.initialize(&mut v, 0.0, &mut Collect::default())
        .unwrap();
    let hover = outputs(&v);
    v[MEASURED.at(1)] = 0.1; // 10 cm below the desired pose (z down)
    fmu.update_outputs(&mut v).unwrap();
    assert!(outputs(&v)[0] > hover[0] + 1.0, "more thrust to climb back");
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    let mut v = values();
    v[TRAJECTORY] = 7;
    let err = HoverFmu::new()
        .initialize(&mut v, 0.0, &mut Collect::default())
        .unwrap_err();
    assert!(err.0.contains("trajectory = 7"), "{err}");
    let mut v = values();
    v[LQR_INPUT.at(1)] = -1.0;
    let err = HoverFmu::new()
        .initialize(&mut v, 0.0, &mut Collect::default())
        .unwrap_err();
    assert!(err.0.contains("lqr_max_u_r"), "{err}");
}

#[test]
fn the_model_switch_at_t_g_is_logged() {
    let mut v = values();
    v[KNOWN_OBJECT_MASS] = true;
    v[T_G] = 0.0105;
    let mut fmu = HoverFmu::new();
    let mut log = Collect::default();
    fmu.initialize(&mut v, 0.0, &mut log).unwrap();
    for k in 0..20 {
        fmu.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    let switches: Vec<_> = log.0.iter().filter(|m| m.contains("switched")).collect();
    assert_eq!(switches.len(), 1, "{:?}", log.0);
}
