//! The plant run: state, event schedule and the communication step.
//!
//! The integrator walks a fixed grid of instants k · max_step counted from t = 0, and also
//! stops on every event instant (grasp, end of impact, sensor samples) and at the end of the
//! communication step. Because the grid does not depend on the host's step, communication
//! steps that are multiples of max_step produce the very same substeps and so the same
//! trajectory to rounding; any other step only adds short substeps, which RK4 handles at no
//! accuracy loss.

use serde::{Deserialize, Serialize};

use super::config::PlantConfig;
use super::joint::ExternalJoint;
use super::rk4;
use super::sensors::{SNAP, Sensors};
use crate::dynamics::{THETA1M, THETA12, end_effector, end_effector_velocity};
use crate::params::Params;

/// Where the run stands with respect to the grasp.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum GraspPhase {
    /// No grasp in this run.
    Never,
    Pending,
    /// Between t_g and t_g + T_i: the constant impact force at the end effector.
    Impact {
        force: [f64; 2],
    },
    Done,
}

/// The physical plant. Everything that shapes its future (including the noise generator and
/// the held samples) is in this struct, so a serde round trip continues bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    config: PlantConfig,
    /// The current true parameters (post-grasp after t_g).
    params: Params,
    q: [f64; 5],
    qd: [f64; 5],
    time: f64,
    applied: [f64; 3],
    grasp: GraspPhase,
    sensors: Sensors,
    /// `Some` in the external-joint mode ([`Plant::with_external_joint`]).
    external: Option<ExternalJoint>,
}

/// A step that would take more internal steps than this is refused rather than run for
/// hours: 1e8 RK4 steps are about a minute of work, 25 000 s of simulated time at the
/// default 0.25 ms.
pub const MAX_SUBSTEPS_PER_STEP: f64 = 1e8;

impl Plant {
    /// A plant at `start_time` in the configured initial state; the first sensor sample is
    /// taken here. A grasp instant before `start_time` counts as already happened: the run
    /// starts with the object held (post-grasp parameters) and no impact, and the configured
    /// initial state is taken as the post-grasp state. A grasp at `start_time` happens at
    /// the start, with its impact.
    pub fn new(config: PlantConfig, start_time: f64) -> Result<Plant, String> {
        config.validate()?;
        if !start_time.is_finite() {
            return Err(format!("start time = {start_time} must be finite"));
        }
        let (mut q, mut qd) = config.initial;
        if !config.params.elastic_joint {
            q[THETA1M] = q[THETA12];
            qd[THETA1M] = qd[THETA12];
        }
        let mut params = config.params;
        let grasp = match &config.grasp {
            None => GraspPhase::Never,
            Some(g) if g.t_g < start_time - SNAP => {
                params = params.after_grasp(g.m_o);
                GraspPhase::Done
            }
            Some(_) => GraspPhase::Pending,
        };
        let truth = join(&q, &qd);
        let sensors = Sensors::new(config.sensors, params.elastic_joint, start_time, &truth)?;
        let mut plant = Plant {
            config,
            params,
            q,
            qd,
            time: start_time,
            applied: config.limits.apply([0.0; 3]),
            grasp,
            sensors,
            external: None,
        };
        plant.fire_grasp(start_time);
        Ok(plant)
    }

    /// A plant in the external-joint mode (`joint_mode` = external): the joint torque is
    /// the third input, from a device simulated elsewhere (see [`super::joint`]). The
    /// device is the joint's elasticity, so Case-E (`elastic_joint` = true) is refused.
    pub fn with_external_joint(config: PlantConfig, start_time: f64) -> Result<Plant, String> {
        if config.params.elastic_joint {
            return Err(
                "elastic_joint = true is inconsistent with external_joint = true: the \
                        external device is the joint's elasticity (use elastic_joint = false)"
                    .to_string(),
            );
        }
        let mut plant = Plant::new(config, start_time)?;
        plant.external = Some(ExternalJoint {
            stiffness: 0.0,
            q_start: ExternalJoint::relative(&plant.q),
        });
        plant.applied[2] = 0.0;
        Ok(plant)
    }

    /// True in the external-joint mode.
    pub fn external_joint(&self) -> bool {
        self.external.is_some()
    }

    /// For a plant restored from bytes: what [`Plant::new`] and the steps could have produced
    /// (a valid configuration and parameters, a finite state and time, sensor clocks that
    /// belong to that time), naming what is not. See `FmuModel::check_restored`.
    pub fn check_restored(&self) -> Result<(), String> {
        self.config.validate()?;
        self.params.validate()?;
        let numbers = self.q.iter().chain(&self.qd).chain(&self.applied);
        if !(self.time.is_finite() && numbers.copied().all(f64::is_finite)) {
            return Err("the plant's time, state or applied inputs are not finite".to_string());
        }
        if let Some(joint) = &self.external {
            joint.check_restored()?;
        }
        self.sensors.check_restored(self.time)
    }

    /// The parameters the equations of motion use now: [`Plant::params`], or in the
    /// external-joint mode the same with no rotor (Case-R, Jm = 0).
    pub fn dynamics_params(&self) -> Params {
        match self.external {
            Some(_) => ExternalJoint::dynamics_params(&self.params),
            None => self.params,
        }
    }

    /// A step of the external-joint mode: `u = [u_t, u_r, τ_joint]` and the device's
    /// stiffness σ ≥ 0 at the step's start, through which τ_joint is extrapolated over
    /// the step (0: held).
    pub fn step_joint(
        &mut self,
        t: f64,
        h: f64,
        u: [f64; 3],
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
        joint.q_start = ExternalJoint::relative(&self.q);
        self.step(t, h, u)
    }

    /// Advance from `t` to `t + h` with the inputs `u = [u_t, u_r, τ]` held (after the
    /// limits). On a non-finite state the step stops, keeps the last finite state and
    /// reports the time; the plant never exposes NaN.
    pub fn step(&mut self, t: f64, h: f64, u: [f64; 3]) -> Result<(), String> {
        check_step(t, h, &u, self.config.max_step)?;
        // In the external-joint mode the device limits its own torque.
        let u = self.apply_limits(u);
        self.applied = u;
        let t_end = t + h;
        let mut now = t;
        self.time = t;
        while now < t_end - SNAP {
            let next = next_stop(now, t_end, self.config.max_step, self.next_event());
            self.advance(now, next, &u)?;
            now = next;
            self.fire_events(now);
        }
        self.time = t_end;
        self.fire_events(t_end);
        Ok(())
    }

    /// The inputs the actuators deliver for the commanded `u` (what `step` would apply).
    pub fn apply_limits(&self, u: [f64; 3]) -> [f64; 3] {
        let mut applied = self.config.limits.apply(u);
        if self.external.is_some() {
            applied[2] = u[2];
        }
        applied
    }

    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// The true parameters now (post-grasp from t_g on).
    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// True q = [x1, z1, θ1, θ12, θ1m] (θ1m = θ12 in Case-R).
    pub fn q(&self) -> [f64; 5] {
        self.q
    }

    /// True q̇, same order.
    pub fn qd(&self) -> [f64; 5] {
        self.qd
    }

    /// True state in the measured order x1, z1, θ1, θ12, θ1m, ẋ1, …, θ̇1m.
    pub fn truth(&self) -> [f64; 10] {
        join(&self.q, &self.qd)
    }

    /// What the sensors report now, in the order of [`Plant::truth`].
    pub fn measured(&self) -> [f64; 10] {
        self.sensors.measured(&self.truth())
    }

    /// The inputs applied during the last step (after the limits).
    pub fn applied(&self) -> [f64; 3] {
        self.applied
    }

    pub fn end_effector(&self) -> [f64; 2] {
        end_effector(&self.params, &self.q)
    }

    pub fn end_effector_velocity(&self) -> [f64; 2] {
        end_effector_velocity(&self.params, &self.q, &self.qd)
    }

    /// True from the grasp instant on.
    pub fn grasped(&self) -> bool {
        matches!(self.grasp, GraspPhase::Impact { .. } | GraspPhase::Done)
    }

    /// The world-frame impact force acting at the end effector now (zero outside the
    /// impact interval).
    pub fn impact_force(&self) -> [f64; 2] {
        match self.grasp {
            GraspPhase::Impact { force } => force,
            _ => [0.0; 2],
        }
    }

    /// The earliest pending event instant, or +∞.
    #[inline]
    fn next_event(&self) -> f64 {
        let grasp = match (self.grasp, &self.config.grasp) {
            (GraspPhase::Pending, Some(g)) => g.t_g,
            (GraspPhase::Impact { .. }, Some(g)) => g.t_g + g.t_i,
            _ => f64::INFINITY,
        };
        grasp.min(self.sensors.next_instant())
    }

    /// One RK4 substep from `now` to `next`, rejecting a non-finite result.
    #[inline]
    fn advance(&mut self, now: f64, next: f64, u: &[f64; 3]) -> Result<(), String> {
        let f_ext = self.impact_force();
        let (mut q, mut qd) = match &self.external {
            None => rk4::step(&self.params, &self.q, &self.qd, u, &f_ext, next - now),
            Some(joint) => rk4::step_with(
                &ExternalJoint::dynamics_params(&self.params),
                &self.q,
                &self.qd,
                |q| joint.inputs(u, q),
                &f_ext,
                next - now,
            ),
        };
        if !self.params.elastic_joint {
            q[THETA1M] = q[THETA12];
            qd[THETA1M] = qd[THETA12];
        }
        if q.iter().chain(qd.iter()).any(|v| !v.is_finite()) {
            self.time = now;
            return Err(format!(
                "state became non-finite at t = {next} (unstable closed loop?); \
                 the plant keeps its last finite state, at t = {now}"
            ));
        }
        self.q = q;
        self.qd = qd;
        self.time = next;
        Ok(())
    }

    /// Everything due at `t`: the grasp first (it changes no state), then the samples.
    #[inline]
    fn fire_events(&mut self, t: f64) {
        self.fire_grasp(t);
        let truth = self.truth();
        self.sensors.fire(t, &truth);
    }

    fn fire_grasp(&mut self, t: f64) {
        let Some(g) = self.config.grasp else {
            return;
        };
        if self.grasp == GraspPhase::Pending && g.t_g <= t + SNAP {
            // ṗ_e frozen at t_g (model.md choice); d2 + de is unchanged by the grasp, so the
            // pre- and post-grasp parameters give the same ṗ_e.
            let v = end_effector_velocity(&self.params, &self.q, &self.qd);
            let k = -g.m_o / g.t_i;
            self.grasp = GraspPhase::Impact {
                force: [k * v[0], k * v[1]],
            };
            self.params = self.params.after_grasp(g.m_o);
        }
        if matches!(self.grasp, GraspPhase::Impact { .. }) && g.t_g + g.t_i <= t + SNAP {
            self.grasp = GraspPhase::Done;
        }
    }
}

/// The arguments of a communication step are usable: finite, a positive step, and not more
/// than [`MAX_SUBSTEPS_PER_STEP`] integration steps of `max_step` (shared by the 3D plant).
pub(crate) fn check_step(t: f64, h: f64, u: &[f64], max_step: f64) -> Result<(), String> {
    if !(t.is_finite() && h.is_finite() && h > 0.0) {
        return Err(format!("invalid step from t = {t} by h = {h}"));
    }
    if let Some(bad) = u.iter().find(|v| !v.is_finite()) {
        return Err(format!("non-finite input {bad} at t = {t}"));
    }
    let substeps = h / max_step;
    if substeps > MAX_SUBSTEPS_PER_STEP {
        return Err(format!(
            "a communication step of h = {h} s needs {substeps:.3e} integration steps of \
             {max_step} s; at most {MAX_SUBSTEPS_PER_STEP:e} are allowed per call (use shorter \
             communication steps)"
        ));
    }
    Ok(())
}

/// The end of the integration substep that starts at `now` in a communication step ending
/// at `t_end`: the first point of the fixed grid k · `max_step` after `now` (ignoring any
/// closer than [`SNAP`]), or the next event, or `t_end`, whichever comes first. The step
/// policy of both plants, planar and 3D, so that they take the very same substeps.
#[inline]
pub(crate) fn next_stop(now: f64, t_end: f64, max_step: f64, next_event: f64) -> f64 {
    let grid = (((now + SNAP) / max_step).floor() + 1.0) * max_step;
    let next = grid.min(next_event);
    if next >= t_end - SNAP {
        t_end
    } else if next <= now {
        // Only where |t| is so large that its rounding exceeds SNAP: make progress.
        (now + max_step).min(t_end)
    } else {
        next
    }
}

fn join(q: &[f64; 5], qd: &[f64; 5]) -> [f64; 10] {
    std::array::from_fn(|i| if i < 5 { q[i] } else { qd[i - 5] })
}
