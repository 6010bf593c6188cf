//! The hover controller closing the loop on the plain-Rust plant with the report's sensors
//! (30 Hz positions, 500 Hz attitude, Table II noise).

mod common;

use aerial_arm::control::Trajectory;
use aerial_arm::hover::controller::HoverController;
use aerial_arm::plant::PlantConfig;
use common::{hover_config, realistic, simulate, with_grasp};

const H: f64 = 1e-3;

#[test]
fn holds_hover_with_noisy_sampled_sensors_in_both_cases() {
    for elastic in [false, true] {
        let run = simulate(
            realistic(PlantConfig::nominal(elastic), 7),
            hover_config(elastic, Trajectory::Hold),
            5.0,
            H,
        );
        // Position noise is 1 cm (3σ) held at 30 Hz; the loop must not amplify it into more
        // than a couple of centimetres of motion, nor the 1 mrad encoder noise into 1°.
        for i in 0..2 {
            assert!(
                run.peak_error(i, 0.0, 5.0) < 0.02,
                "elastic={elastic}, output {i}"
            );
        }
        assert!(run.peak_error(2, 0.0, 5.0) < 0.0175, "elastic={elastic}");
    }
}

#[test]
fn reaches_a_set_point_one_metre_ahead_and_half_a_metre_up() {
    for elastic in [false, true] {
        let mut config = hover_config(elastic, Trajectory::Hold);
        config.base.desired_start = [1.0, -0.5, 0.0];
        let run = simulate(realistic(PlantConfig::nominal(elastic), 3), config, 8.0, H);
        assert!(run.peak_error(0, 0.0, 0.01) > 0.99, "starts a metre away");
        // The slowest closed-loop pole is at about -3.2 rad/s: after 5 s the transient is
        // below e^-16 of the step; what is left is the sensor noise filtered by the loop.
        for i in 0..3 {
            let e = run.peak_error(i, 5.0, 8.1);
            assert!(e < 0.01, "elastic={elastic}, output {i}: {e}");
        }
    }
}

#[test]
fn tracks_the_case_r_grasp_and_switches_model_at_t_g() {
    let mut config = hover_config(false, Trajectory::Grasp);
    config.base.known_object_mass = true;
    let run = simulate(
        realistic(with_grasp(PlantConfig::nominal(false)), 1),
        config,
        10.0,
        H,
    );
    // A linear controller lags the report's 4.2 m/s pass (2.6 m/s at the catch) by its
    // feedback alone: decimetres in x1, a few centimetres in z1 and θ12.
    assert!(run.peak_error(0, 2.67, 10.1) < 0.4);
    assert!(run.peak_error(1, 2.67, 10.1) < 0.06);
    assert!(run.peak_error(2, 2.67, 10.1) < 0.1);
    let end = run.last();
    // At rest at the trajectory's end: x1 10 m on, z1 0.4 m up, θ12 on its 0.5 rad plateau.
    assert!(
        (end[0] - 10.0).abs() < 0.02 && (end[1] + 0.4).abs() < 0.02 && (end[3] - 0.5).abs() < 0.02,
        "{end:?}"
    );
    let c = HoverController::new(config, 0.0, &[0.0; 3]).unwrap();
    assert_ne!(
        c.gain_at(2.0),
        c.gain_at(3.0),
        "a different gain after the grasp"
    );
}

#[test]
fn a_serialized_controller_continues_bit_for_bit() {
    let config = hover_config(true, Trajectory::Oscillation);
    let mut a = HoverController::new(config, 0.0, &[0.0; 3]).unwrap();
    for k in 0..500 {
        a.step(k as f64 * H, H, &[0.0; 3]).unwrap();
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let mut b: HoverController = postcard::from_bytes(&bytes).unwrap();
    let meas = [0.01, -0.02, 0.003, 0.1, 0.12, 0.0, 0.1, 0.0, 1.0, 1.1];
    for k in 500..900 {
        let t = k as f64 * H;
        assert_eq!(a.outputs(t, &meas).unwrap(), b.outputs(t, &meas).unwrap());
        a.step(t, H, &[0.0; 3]).unwrap();
        b.step(t, H, &[0.0; 3]).unwrap();
    }
}
