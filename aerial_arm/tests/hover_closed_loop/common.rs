//! A closed loop of the plain-Rust plant and the hover controller, coupled the way the
//! Python master couples the FMUs (measure at t, command at t, both step to t + h).
#![allow(dead_code)]

use aerial_arm::control::{ControllerConfig, Trajectory};
use aerial_arm::hover::controller::{HoverConfig, HoverController};
use aerial_arm::hover::lqr::DEFAULT_WEIGHTS;
use aerial_arm::plant::{Grasp, Plant, PlantConfig};

/// Recorded signals of one run, one row per communication point.
pub struct Run {
    pub time: Vec<f64>,
    pub truth: Vec<[f64; 10]>,
    pub desired: Vec<[f64; 3]>,
    pub command: Vec<[f64; 3]>,
    pub applied: Vec<[f64; 3]>,
}

impl Run {
    /// Peak |y_d − y| of flat output `i` (0 x1, 1 z1, 2 θ12; state index 0, 1, 3) over
    /// `t ∈ [from, to)`.
    pub fn peak_error(&self, i: usize, from: f64, to: f64) -> f64 {
        let j = [0, 1, 3][i];
        self.time
            .iter()
            .enumerate()
            .filter(|(_, t)| **t >= from && **t < to)
            .map(|(k, _)| (self.desired[k][i] - self.truth[k][j]).abs())
            .fold(0.0, f64::max)
    }

    pub fn last(&self) -> [f64; 10] {
        *self.truth.last().unwrap()
    }
}

pub fn hover_config(elastic: bool, trajectory: Trajectory) -> HoverConfig {
    let mut base = ControllerConfig::nominal(elastic);
    base.trajectory = trajectory;
    HoverConfig {
        base,
        weights: DEFAULT_WEIGHTS,
    }
}

/// The report's sensors: Table II noise, 30 Hz positions, 500 Hz attitude.
pub fn realistic(mut plant: PlantConfig, seed: u64) -> PlantConfig {
    plant.sensors.noise_enabled = true;
    plant.sensors.sampling_enabled = true;
    plant.sensors.seed = seed;
    plant
}

pub fn with_grasp(mut plant: PlantConfig) -> PlantConfig {
    plant.grasp = Some(Grasp::table_one());
    plant
}

pub fn simulate(plant: PlantConfig, config: HoverConfig, duration: f64, h: f64) -> Run {
    let mut p = Plant::new(plant, 0.0).unwrap();
    let refs = [0.0; 3];
    let mut c = HoverController::new(config, 0.0, &refs).unwrap();
    let n = (duration / h).round() as usize;
    let mut run = Run {
        time: vec![],
        truth: vec![],
        desired: vec![],
        command: vec![],
        applied: vec![],
    };
    for k in 0..=n {
        let t = k as f64 * h;
        let out = c.outputs(t, &p.measured()).unwrap();
        run.time.push(t);
        run.truth.push(p.truth());
        run.desired.push(out.y_d);
        run.command.push(out.u);
        run.applied.push(p.apply_limits(out.u));
        if k == n {
            break;
        }
        p.step(t, h, out.u).unwrap();
        c.step(t, h, &refs).unwrap();
    }
    run
}
