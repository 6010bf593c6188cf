//! The native closed loop: `aerial_arm::plant::Plant` and `aerial_arm::control::Controller`
//! coupled in plain Rust with the master algorithm of `python/aerialarm/master.py` (at each
//! communication point the controller reads the measurement, its output drives the plant,
//! then both step), so the native figure and the FMPy study do the same work.

use aerial_arm::control::Controller;
use aerial_arm::plant::Plant;

use crate::study::{STEP, STEPS, Study};

/// The signals a host exchanges at each communication point k = 0 … STEPS − 1.
pub struct Recording {
    /// The measurement the controller read at t_k.
    pub meas: Vec<[f64; 10]>,
    /// The command the plant integrated over [t_k, t_k+1].
    pub u: Vec<[f64; 3]>,
    /// The true state at the end of the run.
    pub final_truth: [f64; 10],
}

const NO_REFERENCE: [f64; 3] = [0.0; 3];

/// Runs `study` for [`STEPS`] steps, calling `record(k, meas, u)` at every point (the
/// benchmark passes a no-op, [`record`] stores the signals). Panics if the loop fails.
#[inline]
pub fn run(study: &Study, mut record: impl FnMut(usize, &[f64; 10], &[f64; 3])) -> [f64; 10] {
    let mut plant = Plant::new(study.plant_config(), 0.0).expect("valid plant config");
    let mut controller = Controller::new(study.controller_config()).expect("valid controller");
    controller
        .initialize(0.0, &plant.measured(), &NO_REFERENCE)
        .expect("finite start");
    for k in 0..STEPS {
        let t = k as f64 * STEP;
        let meas = plant.measured();
        let out = controller
            .outputs(t, &meas, &NO_REFERENCE)
            .unwrap_or_else(|e| panic!("{}: controller at t = {t}: {e}", study.label()));
        record(k, &meas, &out.u);
        controller
            .step(t, STEP, &meas, &NO_REFERENCE)
            .unwrap_or_else(|e| panic!("{}: controller at t = {t}: {e}", study.label()));
        plant
            .step(t, STEP, out.u)
            .unwrap_or_else(|e| panic!("{}: plant at t = {t}: {e}", study.label()));
    }
    plant.truth()
}

/// Runs `study` and keeps what each FMU saw, for replaying it through the C ABI.
pub fn record(study: &Study) -> Recording {
    let mut meas = Vec::with_capacity(STEPS);
    let mut u = Vec::with_capacity(STEPS);
    let final_truth = run(study, |_, m, c| {
        meas.push(*m);
        u.push(*c);
    });
    Recording {
        meas,
        u,
        final_truth,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::DURATION;
    use aerial_arm::control::reference::reference;

    #[test]
    fn every_study_tracks_its_reference() {
        // The benchmarks must time a working loop, not a diverged one. By 10 s the grasp
        // reference has come to rest (x1 = x_travel, z1 = z1_d0 + z_after, θ12 on its
        // plateau), seconds after its last change, so the plant must be there (the
        // reference is then the profile itself); 0.3 m and 0.2 rad allow for noise,
        // sampling and the grasp transient and are far below any diverged run.
        assert_eq!(STEPS as f64 * STEP, DURATION);
        for study in Study::ALL {
            let rec = record(&study);
            assert_eq!(rec.u.len(), STEPS);
            let cfg = study.controller_config();
            let r = reference(&cfg, DURATION, &NO_REFERENCE);
            let x = rec.final_truth;
            assert!(
                (x[0] - r[0]).abs() < 0.3 && (x[1] - r[1]).abs() < 0.3 && (x[3] - r[2]).abs() < 0.2,
                "{}: final state {x:?}, reference {r:?}",
                study.label()
            );
        }
    }
}
