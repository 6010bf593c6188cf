//! Sample-and-hold at 30 Hz / 500 Hz on the fixed grid from t = 0, and state round trips.

use super::{max_diff, moving_state, plant, run};
use crate::plant::{Grasp, Plant, PlantConfig};

const POSITION_CHANNELS: [usize; 4] = [0, 1, 5, 6];
const ATTITUDE_CHANNELS: [usize; 6] = [2, 3, 4, 7, 8, 9];

fn sampled() -> PlantConfig {
    let mut config = PlantConfig::nominal(true);
    config.params.g = 0.0;
    config.initial = moving_state();
    config.sensors.sampling_enabled = true;
    config
}

/// Whether some instant k / rate lies in (t0, t1] (tolerant to the rounding of t0, t1).
fn instant_in(rate: f64, t0: f64, t1: f64) -> bool {
    let k = (t1 * rate + 1e-6).floor();
    k / rate > t0 + 1e-9
}

#[test]
fn measurements_change_only_at_their_sample_instants() {
    let mut p = plant(sampled());
    let h = 2.5e-4;
    let (mut position_updates, mut attitude_updates) = (0, 0);
    for k in 0..4000 {
        let before = p.measured();
        let t = k as f64 * h;
        p.step(t, h, [0.0, 0.1, 0.0]).unwrap();
        let after = p.measured();
        // Every channel moves continuously in this motion (u_r makes θ̇1 ramp), so a sample
        // always changes the held value and no sample never does.
        for (channels, rate, count) in [
            (&POSITION_CHANNELS[..], 30.0, &mut position_updates),
            (&ATTITUDE_CHANNELS[..], 500.0, &mut attitude_updates),
        ] {
            let due = instant_in(rate, t, t + h);
            for &i in channels {
                assert_eq!(before[i] != after[i], due, "channel {i}, step at t = {t}");
            }
            *count += usize::from(due);
        }
    }
    assert_eq!(position_updates, 30, "1 s at 30 Hz");
    assert_eq!(attitude_updates, 500, "1 s at 500 Hz");
}

#[test]
fn held_values_are_the_true_state_at_the_instants() {
    let mut sampled_plant = plant(sampled());
    let mut ideal = sampled();
    ideal.sensors.sampling_enabled = false;
    let mut truth_plant = plant(ideal);
    // 0.7 ms steps land on neither grid; the held values must still be the state at k/30.
    run(&mut sampled_plant, 7e-4, 50, [0.0; 3]); // to 35 ms: last position sample at 1/30 s
    truth_plant.step(0.0, 1.0 / 30.0, [0.0; 3]).unwrap();
    let held = sampled_plant.measured();
    let truth = truth_plant.truth();
    for i in POSITION_CHANNELS {
        // The two runs take different substeps: they agree to RK4's step sensitivity.
        assert!((held[i] - truth[i]).abs() < 1e-11, "channel {i}");
    }
    // The start is sampled: at t = 0 the measurement is the initial state.
    let fresh = plant(sampled());
    assert_eq!(fresh.measured(), fresh.truth());
}

#[test]
fn ideal_sensors_report_the_true_state() {
    for elastic in [false, true] {
        let mut config = PlantConfig::nominal(elastic);
        config.initial = moving_state();
        let mut p = plant(config);
        for k in 0..500 {
            p.step(k as f64 * 1e-3, 1e-3, [14.0, 0.1, 0.1]).unwrap();
            assert_eq!(p.measured(), p.truth());
        }
    }
}

#[test]
fn serde_round_trip_continues_bit_for_bit() {
    let mut config = sampled();
    config.params.g = 9.81;
    config.sensors.noise_enabled = true;
    config.sensors.seed = 42;
    config.grasp = Some(Grasp::table_one());
    let mut p = Plant::new(config, 0.0).unwrap();
    let u = |k: usize| [14.7 + (k as f64 * 1e-3).sin(), 0.0, 0.1];
    for k in 0..1234 {
        p.step(k as f64 * 1e-3, 1e-3, u(k)).unwrap();
    }
    let bytes = postcard::to_allocvec(&p).unwrap();
    let mut restored: Plant = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, p);
    for k in 1234..4000 {
        p.step(k as f64 * 1e-3, 1e-3, u(k)).unwrap();
        restored.step(k as f64 * 1e-3, 1e-3, u(k)).unwrap();
        assert_eq!(restored.truth(), p.truth());
        assert_eq!(restored.measured(), p.measured());
    }
    assert!(p.grasped());
    assert_eq!(restored, p);
    assert!(max_diff(&p.measured(), &p.truth()) > 0.0);
}

#[test]
fn a_start_beyond_the_clocks_exact_range_is_refused_not_overflowed() {
    // 1e15 s at 500 Hz is sample 5e17, past 2^52 (4.5e15): k + 1 would name instant k again
    // and the clock would spin; at 1e300 s the index would overflow u64.
    for start in [1e15, 1e300] {
        let err = Plant::new(sampled(), start).unwrap_err();
        assert!(err.contains("2^52"), "{err}");
    }
    // 1e9 s (32 years) is sample 5e11: fine, and sampled on the grid.
    let mut p = Plant::new(sampled(), 1e9).expect("a late start within range");
    run(&mut p, 1e-3, 40, [0.0; 3]);
    assert!(p.measured().iter().all(|x| x.is_finite()));
}
