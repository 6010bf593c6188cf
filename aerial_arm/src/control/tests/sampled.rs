//! A sampled-data closed-loop runner: the controller through its public `outputs`/`step`
//! API at a fixed control step, the plant holding the inputs over each step, as a
//! co-simulation master would run the two FMUs.

use super::sim::rk4;
use crate::control::{Controller, ControllerConfig};
use crate::dynamics::{THETA1M, THETA12, accelerations};
use crate::params::Params;
use crate::plant::Plant;

/// What the runner needs from a plant.
pub trait SampledPlant {
    fn measured(&self) -> [f64; 10];
    fn truth(&self) -> [f64; 10];
    fn step(&mut self, t: f64, h: f64, u: [f64; 3]) -> Result<(), String>;
}

/// The bare model: RK4 of `dynamics::accelerations` at a fixed step, no limits, no sensors.
pub struct SimpleRk4 {
    pub params: Params,
    pub x: [f64; 10],
    pub max_step: f64,
}

impl SampledPlant for SimpleRk4 {
    fn measured(&self) -> [f64; 10] {
        self.x
    }
    fn truth(&self) -> [f64; 10] {
        self.x
    }
    fn step(&mut self, _t: f64, h: f64, u: [f64; 3]) -> Result<(), String> {
        let n = (h / self.max_step).round().max(1.0) as usize;
        let p = self.params;
        for _ in 0..n {
            self.x = rk4(&self.x, h / n as f64, |x| {
                let q = std::array::from_fn(|i| x[i]);
                let qd: [f64; 5] = std::array::from_fn(|i| x[5 + i]);
                let qdd = accelerations(&p, &q, &qd, &u, &[0.0; 2]);
                std::array::from_fn(|i| if i < 5 { qd[i] } else { qdd[i - 5] })
            });
            if !p.elastic_joint {
                self.x[THETA1M] = self.x[THETA12];
                self.x[5 + THETA1M] = self.x[5 + THETA12];
            }
        }
        Ok(())
    }
}

/// The bare model receiving, instead of a constant, the ramp through the value it is given
/// with the slope from the previous one (same mean over the step): what a plant would see
/// if the hold had the shape of the continuous input. A diagnostic of what the constant
/// hold itself costs.
pub struct RampRk4 {
    pub plant: SimpleRk4,
    pub previous: Option<[f64; 3]>,
}

impl SampledPlant for RampRk4 {
    fn measured(&self) -> [f64; 10] {
        self.plant.x
    }
    fn truth(&self) -> [f64; 10] {
        self.plant.x
    }
    fn step(&mut self, _t: f64, h: f64, u: [f64; 3]) -> Result<(), String> {
        let slope: [f64; 3] = match self.previous.replace(u) {
            Some(before) => std::array::from_fn(|i| (u[i] - before[i]) / h),
            None => [0.0; 3],
        };
        let p = self.plant.params;
        let mut stage = 0;
        self.plant.x = rk4(&self.plant.x, h, |x| {
            let sigma = [0.0, 0.5, 0.5, 1.0][stage] * h;
            stage += 1;
            let u: [f64; 3] = std::array::from_fn(|i| u[i] + slope[i] * (sigma - 0.5 * h));
            let q = std::array::from_fn(|i| x[i]);
            let qd: [f64; 5] = std::array::from_fn(|i| x[5 + i]);
            let qdd = accelerations(&p, &q, &qd, &u, &[0.0; 2]);
            std::array::from_fn(|i| if i < 5 { qd[i] } else { qdd[i - 5] })
        });
        if !p.elastic_joint {
            let x = &mut self.plant.x;
            x[THETA1M] = x[THETA12];
            x[5 + THETA1M] = x[5 + THETA12];
        }
        Ok(())
    }
}

impl SampledPlant for Plant {
    fn measured(&self) -> [f64; 10] {
        Plant::measured(self)
    }
    fn truth(&self) -> [f64; 10] {
        Plant::truth(self)
    }
    fn step(&mut self, t: f64, h: f64, u: [f64; 3]) -> Result<(), String> {
        Plant::step(self, t, h, u)
    }
}

/// The record of a run: time, true tracking error y_d − y, and the commanded inputs.
pub struct Record {
    pub t: Vec<f64>,
    pub e: Vec<[f64; 3]>,
    pub u: Vec<[f64; 3]>,
    pub warnings: Vec<String>,
    /// Why the run stopped early (a diverged loop), if it did.
    pub failed: Option<String>,
}

impl Record {
    /// Largest |e_i| over t ∈ [from, to].
    pub fn max_error(&self, i: usize, from: f64, to: f64) -> f64 {
        self.t
            .iter()
            .zip(&self.e)
            .filter(|(t, _)| **t >= from && **t <= to)
            .map(|(_, e)| e[i].abs())
            .fold(0.0, f64::max)
    }
}

/// Run the loop from t = 0 to `t_end` with control step `h` and the default controller
/// (zero-order-hold compensation on).
pub fn run(
    cfg: ControllerConfig,
    plant: &mut impl SampledPlant,
    h: f64,
    t_end: f64,
    refs: impl Fn(f64) -> [f64; 3],
) -> Record {
    run_coupled(Controller::new(cfg).unwrap(), plant, h, t_end, refs, false)
}

/// As [`run`] with the compensation switched on or off.
pub fn run_zoh(
    cfg: ControllerConfig,
    zoh_compensation: bool,
    plant: &mut impl SampledPlant,
    h: f64,
    t_end: f64,
    refs: impl Fn(f64) -> [f64; 3],
) -> Record {
    let ctrl = Controller::new(cfg)
        .unwrap()
        .with_zoh_compensation(zoh_compensation);
    run_coupled(ctrl, plant, h, t_end, refs, false)
}

/// As [`run`] with a given controller; with `one_step_late` each FMU sees the other's
/// outputs of the previous communication point, as FMPy's SSP runner and libcosimpy couple
/// them.
pub fn run_coupled(
    mut ctrl: Controller,
    plant: &mut impl SampledPlant,
    h: f64,
    t_end: f64,
    refs: impl Fn(f64) -> [f64; 3],
    one_step_late: bool,
) -> Record {
    ctrl.initialize(0.0, &plant.measured(), &refs(0.0)).unwrap();
    let steps = (t_end / h).round() as usize;
    let mut rec = Record {
        t: Vec::with_capacity(steps),
        e: Vec::with_capacity(steps),
        u: Vec::with_capacity(steps),
        warnings: Vec::new(),
        failed: None,
    };
    let mut late_meas = plant.measured();
    let mut late_u: Option<[f64; 3]> = None;
    for k in 0..steps {
        let t = k as f64 * h;
        let fresh = plant.measured();
        let meas = if one_step_late { late_meas } else { fresh };
        late_meas = fresh;
        let r = refs(t);
        let out = match ctrl.outputs(t, &meas, &r) {
            Ok(out) => out,
            Err(e) => {
                rec.failed = Some(e);
                break;
            }
        };
        let truth = plant.truth();
        rec.t.push(t);
        rec.e.push(std::array::from_fn(|i| {
            out.y_d[i] - truth[[0, 1, THETA12][i]]
        }));
        rec.u.push(out.u);
        ctrl.step(t, h, &meas, &r).unwrap();
        rec.warnings.extend(ctrl.take_warning());
        let u = if one_step_late {
            late_u.unwrap_or(out.u)
        } else {
            out.u
        };
        late_u = Some(out.u);
        if let Err(e) = plant.step(t, h, u) {
            rec.failed = Some(e);
            break;
        }
    }
    rec
}
