//! The 3D plant run: state, event schedule and the communication step, with the planar
//! plant's step policy (`plant::simulator::next_stop`: the fixed grid k · max_step from
//! t = 0, every event instant, the end of the step) and its grasp: at t_g the parameters
//! switch to `Params::after_grasp` and, for T_i, the force −m_o ṗ_e(t_g) / T_i (ṗ_e frozen
//! at t_g, model.md's choice) acts at P_E through J_eᵀ.

use serde::{Deserialize, Serialize};

use super::config::Plant3Config;
use super::dynamics::{end_effector, end_effector_velocity};
use super::rkmk;
use super::sensors::Sensors3;
use super::state::{ALPHA, BETA, State3};
use crate::params::Params;
use crate::plant::joint::ExternalJoint;
use crate::plant::sensors::SNAP;
use crate::plant::simulator::{check_step, next_stop};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum GraspPhase {
    Never,
    Pending,
    Impact { force: [f64; 3] },
    Done,
}

/// The 3D plant. Everything that shapes its future is in this struct, so a serde round trip
/// continues bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant3 {
    config: Plant3Config,
    params: Params,
    state: State3,
    time: f64,
    applied: [f64; 5],
    grasp: GraspPhase,
    sensors: Sensors3,
    /// `Some` in the external-joint mode ([`Plant3::with_external_joint`]).
    external: Option<ExternalJoint>,
}

impl Plant3 {
    /// For a plant restored from bytes: what [`Plant3::new`] and the steps could have
    /// produced, as the planar plant's `check_restored` asks of it.
    pub fn check_restored(&self) -> Result<(), String> {
        self.config.validate()?;
        self.params.validate()?;
        if !(self.time.is_finite()
            && self.state.is_finite()
            && self.applied.iter().all(|x| x.is_finite()))
        {
            return Err("the plant's time, state or applied inputs are not finite".to_string());
        }
        if let Some(joint) = &self.external {
            joint.check_restored()?;
        }
        self.sensors.check_restored(self.time)
    }

    /// A plant at `start_time` in the configured initial state, with the planar plant's
    /// conventions for a grasp instant at or before the start.
    pub fn new(config: Plant3Config, start_time: f64) -> Result<Plant3, String> {
        config.validate()?;
        if !start_time.is_finite() {
            return Err(format!("start time = {start_time} must be finite"));
        }
        let planar = &config.planar;
        let (q, mut qd) = planar.initial;
        let mut q = q;
        if !planar.params.elastic_joint {
            q[4] = q[3];
            qd[4] = qd[3];
        }
        let state = State3::from_plane_a(&q, &qd, &config.initial);
        let mut params = planar.params;
        let grasp = match &planar.grasp {
            None => GraspPhase::Never,
            Some(g) if g.t_g < start_time - SNAP => {
                params = params.after_grasp(g.m_o);
                GraspPhase::Done
            }
            Some(_) => GraspPhase::Pending,
        };
        let sensors = Sensors3::new(
            planar.sensors,
            params.elastic_joint,
            start_time,
            &state.plane_a(),
            &state.plane_b(),
        )?;
        let mut plant = Plant3 {
            config,
            params,
            state,
            time: start_time,
            applied: config.apply_limits([0.0; 5]),
            grasp,
            sensors,
            external: None,
        };
        plant.fire_grasp(start_time);
        Ok(plant)
    }

    /// The planar plant's external-joint mode (`plant::joint`): the joint torque is the
    /// third input, on the link and reversed on the body, with Case-R's equations and no
    /// rotor; Case-E is refused. Within a step the torque is extrapolated through the
    /// stiffness once per integration substep, at its midpoint (the 3D integrator takes
    /// held inputs).
    pub fn with_external_joint(config: Plant3Config, start_time: f64) -> Result<Plant3, String> {
        if config.planar.params.elastic_joint {
            return Err(
                "elastic_joint = true is inconsistent with external_joint = true: the \
                 external device is the joint's elasticity (use elastic_joint = false)"
                    .to_string(),
            );
        }
        let mut plant = Plant3::new(config, start_time)?;
        plant.external = Some(ExternalJoint {
            stiffness: 0.0,
            q_start: plant.state.joint[ALPHA],
        });
        plant.applied[2] = 0.0;
        Ok(plant)
    }

    /// True in the external-joint mode.
    pub fn external_joint(&self) -> bool {
        self.external.is_some()
    }

    /// A step of the external-joint mode: `u = [u_t, u_r, τ_joint, u_roll, u_yaw]` and the
    /// device's stiffness σ ≥ 0 at the step's start.
    pub fn step_joint(
        &mut self,
        t: f64,
        h: f64,
        u: [f64; 5],
        stiffness: f64,
    ) -> Result<(), String> {
        let Some(joint) = self.external.as_mut() else {
            return Err("step_joint needs the external-joint mode".to_string());
        };
        if !(stiffness >= 0.0 && stiffness.is_finite()) {
            return Err(format!(
                "joint_stiffness = {stiffness} must be non-negative and finite"
            ));
        }
        joint.stiffness = stiffness;
        joint.q_start = self.state.joint[ALPHA];
        self.step(t, h, u)
    }

    /// Advance from `t` to `t + h` with `u = [u_t, u_r, τ, u_roll, u_yaw]` held (after the
    /// limits). On a non-finite state the step stops and keeps the last finite state.
    pub fn step(&mut self, t: f64, h: f64, u: [f64; 5]) -> Result<(), String> {
        let max_step = self.config.planar.max_step;
        check_step(t, h, &u, max_step)?;
        let raw_joint_torque = u[2];
        let mut u = self.config.apply_limits(u);
        if self.external.is_some() {
            // The device limits its own torque.
            u[2] = raw_joint_torque;
        }
        self.applied = u;
        let t_end = t + h;
        let mut now = t;
        self.time = t;
        while now < t_end - SNAP {
            let next = next_stop(now, t_end, max_step, self.next_event());
            self.advance(now, next, &u)?;
            now = next;
            self.fire_events(now);
        }
        self.time = t_end;
        self.fire_events(t_end);
        Ok(())
    }

    pub fn config(&self) -> &Plant3Config {
        &self.config
    }

    /// The true parameters now (post-grasp from t_g on).
    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn state(&self) -> &State3 {
        &self.state
    }

    /// The true Plane-A state, in the planar plant's order (`Plant::truth`).
    pub fn plane_a(&self) -> [f64; 10] {
        self.state.plane_a()
    }

    /// The true y, ẏ, roll, yaw, roll rate, yaw rate.
    pub fn plane_b(&self) -> [f64; 6] {
        self.state.plane_b()
    }

    /// What the sensors report now: Plane-A (planar order) and out of plane.
    pub fn measured(&self) -> ([f64; 10], [f64; 6]) {
        self.sensors
            .measured(&self.state.plane_a(), &self.state.plane_b())
    }

    /// The inputs applied during the last step (after the limits).
    pub fn applied(&self) -> [f64; 5] {
        self.applied
    }

    pub fn apply_limits(&self, u: [f64; 5]) -> [f64; 5] {
        self.config.apply_limits(u)
    }

    pub fn end_effector(&self) -> [f64; 3] {
        end_effector(&self.params, &self.config.out_of_plane, &self.state)
    }

    pub fn end_effector_velocity(&self) -> [f64; 3] {
        end_effector_velocity(&self.params, &self.config.out_of_plane, &self.state)
    }

    pub fn grasped(&self) -> bool {
        matches!(self.grasp, GraspPhase::Impact { .. } | GraspPhase::Done)
    }

    /// The world-frame impact force at the end effector now (zero outside the impact).
    pub fn impact_force(&self) -> [f64; 3] {
        match self.grasp {
            GraspPhase::Impact { force } => force,
            _ => [0.0; 3],
        }
    }

    fn next_event(&self) -> f64 {
        let grasp = match (self.grasp, &self.config.planar.grasp) {
            (GraspPhase::Pending, Some(g)) => g.t_g,
            (GraspPhase::Impact { .. }, Some(g)) => g.t_g + g.t_i,
            _ => f64::INFINITY,
        };
        grasp.min(self.sensors.next_instant())
    }

    fn advance(&mut self, now: f64, next: f64, u: &[f64; 5]) -> Result<(), String> {
        let f_ext = self.impact_force();
        let o = &self.config.out_of_plane;
        let mut s = match &self.external {
            None => rkmk::step(&self.params, o, &self.state, u, &f_ext, next - now),
            Some(joint) => {
                // The torque at the substep's midpoint (the relative angle advanced along
                // its rate): second order in the substep, as the held inputs allow.
                let mid =
                    self.state.joint[ALPHA] + 0.5 * (next - now) * self.state.joint_rate[ALPHA];
                let mut v = *u;
                v[2] -= joint.stiffness * (mid - joint.q_start);
                let p = ExternalJoint::dynamics_params(&self.params);
                rkmk::step(&p, o, &self.state, &v, &f_ext, next - now)
            }
        };
        if !self.params.elastic_joint {
            s.joint[BETA] = s.joint[ALPHA];
            s.joint_rate[BETA] = s.joint_rate[ALPHA];
        }
        if !s.is_finite() {
            self.time = now;
            return Err(format!(
                "state became non-finite at t = {next} (unstable closed loop?); \
                 the plant keeps its last finite state, at t = {now}"
            ));
        }
        self.state = s;
        self.time = next;
        Ok(())
    }

    fn fire_events(&mut self, t: f64) {
        self.fire_grasp(t);
        let (a, b) = (self.state.plane_a(), self.state.plane_b());
        self.sensors.fire(t, &a, &b);
    }

    fn fire_grasp(&mut self, t: f64) {
        let Some(g) = self.config.planar.grasp else {
            return;
        };
        if self.grasp == GraspPhase::Pending && g.t_g <= t + SNAP {
            // ṗ_e frozen at t_g; d2 + de is unchanged by the grasp.
            let v = self.end_effector_velocity();
            let k = -g.m_o / g.t_i;
            self.grasp = GraspPhase::Impact {
                force: v.map(|x| k * x),
            };
            self.params = self.params.after_grasp(g.m_o);
        }
        if matches!(self.grasp, GraspPhase::Impact { .. }) && g.t_g + g.t_i <= t + SNAP {
            self.grasp = GraspPhase::Done;
        }
    }
}

#[cfg(test)]
mod restored_tests {
    use super::*;

    #[test]
    fn a_real_plant_passes_and_a_doctored_one_is_refused() {
        let plant = Plant3::new(Plant3Config::nominal(true), 0.0).unwrap();
        assert_eq!(plant.check_restored(), Ok(()));
        let mut time = plant.clone();
        time.time = f64::NAN;
        assert!(time.check_restored().is_err());
        let mut state = plant.clone();
        state.applied[4] = f64::INFINITY;
        assert!(state.check_restored().is_err());
        // The sensors belong to t = 0: the same plant claiming t = 100 s is refused once
        // its clocks run (noise on redraws on the 1 kHz grid).
        let mut config = Plant3Config::nominal(true);
        config.planar.sensors.noise_enabled = true;
        let mut late = Plant3::new(config, 0.0).unwrap();
        assert_eq!(late.check_restored(), Ok(()));
        late.time = 100.0;
        assert!(late.check_restored().unwrap_err().contains("clock"));
    }
}
