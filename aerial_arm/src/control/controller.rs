//! The controller of the report's Fig. 1 as a sampled-data block: HOD, TG, LC and DFL around
//! the controller's own states (the dynamic extension and the TG filter).
//!
//! `outputs` is a pure function of the states, the last step's record and the inputs at t;
//! `step` advances the states over [t, t + h]. With the zero-order-hold compensation (on by
//! default, [`Controller::with_zoh_compensation`]) both treat ū over the coming step as the
//! quadratic extrapolated from the last three points and `outputs` gives each plant input's
//! mean over that step, so that a plant holding it sees the continuous law up to the constant
//! hold's own O(h²) (see [`super::zoh`]).
//! Without it, ū is held over the step (which the u_t and Case-R τ double integrators then
//! integrate exactly) and the outputs are the law's values at t: first order in h. For
//! analysis at the continuous-time limit, `derivative` gives the states' rates so that a
//! host can integrate controller and plant together.

use serde::{Deserialize, Serialize};

use super::config::{ControllerConfig, Trajectory};
use super::dfl::{consistent_extension, linearizing_input};
use super::gains::quadruple_pole;
use super::hod::{Extension, output_derivatives, split_state};
use super::reference::{initial_tg_state, reference};
use super::tg::{self, TgState, fourth_derivative};
use super::zoh::{
    COMPENSATION_BY_DEFAULT, Extrapolation, History, Point, advance_double_integrator, direct_mean,
    integrator_mean,
};
use crate::params::Params;

/// The FMI names of the measured-state inputs, in the order of the `meas` arrays.
pub const MEASUREMENT_NAMES: [&str; 10] = [
    "x1",
    "z1",
    "theta1",
    "theta12",
    "theta1m",
    "x1_dot",
    "z1_dot",
    "theta1_dot",
    "theta12_dot",
    "theta1m_dot",
];

/// The plant's measured outputs that carry [`MEASUREMENT_NAMES`] to a controller: each is
/// the state's name with `_meas` (checked by a test), in the same order.
pub const MEASURED_OUTPUT_NAMES: [&str; 10] = [
    "x1_meas",
    "z1_meas",
    "theta1_meas",
    "theta12_meas",
    "theta1m_meas",
    "x1_dot_meas",
    "z1_dot_meas",
    "theta1_dot_meas",
    "theta12_dot_meas",
    "theta1m_dot_meas",
];

/// The FMI names of the reference inputs, in the order of the `refs` arrays.
pub const REFERENCE_NAMES: [&str; 3] = ["x1_ref", "z1_ref", "theta12_ref"];

/// Every input of a controller of the contract: the measured state, then the references.
pub const CONTROLLER_INPUT_NAMES: [&str; 13] = {
    let mut all = [""; 13];
    let mut i = 0;
    while i < 13 {
        all[i] = if i < 10 {
            MEASUREMENT_NAMES[i]
        } else {
            REFERENCE_NAMES[i - 10]
        };
        i += 1;
    }
    all
};

/// Instants within this of t_g count as t_g (the plant uses the same tolerance), so that a
/// communication grid that reaches t_g up to rounding switches exactly there.
const TIME_SNAP: f64 = 1e-9;

/// The controller's continuous states.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerStates {
    pub ext: Extension,
    pub tg: TgState,
}

/// What the controller computes at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutputs {
    /// The plant inputs [u_t, u_r, τ] to hold over the coming step: with the zero-order-hold
    /// compensation their means over it, else (and in `derivative`) `u_continuous`.
    pub u: [f64; 3],
    /// The continuous law's plant inputs at t.
    pub u_continuous: [f64; 3],
    /// The desired flat outputs (x1_d, z1_d, θ12_d).
    pub y_d: [f64; 3],
    /// The DFL's new inputs: (ü_t, u_r, τ̈) in Case-R, (ü_t, u_r, τ) in Case-E.
    pub ubar: [f64; 3],
    /// The virtual input v = the y⁽⁴⁾ the loop asks for.
    pub v: [f64; 3],
    /// True when |u_t| was below `u_t_floor` and Ḡ was regularized.
    pub regularized: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    config: ControllerConfig,
    /// The model from t_g on: `after_grasp(m_o)` if the object mass is known, else the
    /// pre-grasp model.
    model_after: Params,
    lc_gains: [[f64; 4]; 3],
    tg_coefficients: [[f64; 4]; 3],
    tg_lambda_max: f64,
    states: ControllerStates,
    /// See [`super::zoh`]; true unless switched off.
    zoh_compensation: bool,
    /// The last steps, for the compensation's extrapolation.
    history: History,
    warned: bool,
    pending_warning: Option<String>,
}

impl Controller {
    /// A validated controller, initialized as if at rest at the origin at t = 0.
    pub fn new(config: ControllerConfig) -> Result<Self, String> {
        config.validate()?;
        let model_after = if config.known_object_mass {
            config.model.after_grasp(config.m_o)
        } else {
            config.model
        };
        let mut controller = Controller {
            config,
            model_after,
            lc_gains: config.lc_poles.map(quadruple_pole),
            tg_coefficients: config.tg_poles.map(quadruple_pole),
            tg_lambda_max: config.tg_poles.iter().fold(0.0, |m, p| m.max(-p)),
            states: ControllerStates {
                ext: Extension::default(),
                tg: [[0.0; 4]; 3],
            },
            zoh_compensation: COMPENSATION_BY_DEFAULT,
            history: History::default(),
            warned: false,
            pending_warning: None,
        };
        controller.initialize(0.0, &[0.0; 10], &[0.0; 3])?;
        Ok(controller)
    }

    /// Set the states for a run starting at `t0` from the measured state: the extension at
    /// the values consistent with the controller's model (hover at rest), the TG at the
    /// desired start with zero derivatives (trajectory 1: on its profile at t0).
    pub fn initialize(&mut self, t0: f64, meas: &[f64; 10], refs: &[f64; 3]) -> Result<(), String> {
        check_inputs(t0, meas, refs)?;
        let p = *self.model_at(t0);
        let (q, qd) = split_state(&p, meas);
        let ext = consistent_extension(&p, &q, &qd);
        self.states = ControllerStates {
            ext,
            tg: initial_tg_state(&self.config, t0),
        };
        self.history = History::default();
        self.warned = false;
        self.pending_warning = None;
        Ok(())
    }

    /// Switch the sampled-data compensation of [`super::zoh`] on (the default) or off (the
    /// outputs are then the continuous law's values at t, held by the plant: the loop's error
    /// is first order in the communication step).
    pub fn with_zoh_compensation(mut self, on: bool) -> Self {
        self.zoh_compensation = on;
        self
    }

    pub fn zoh_compensation(&self) -> bool {
        self.zoh_compensation
    }

    /// The plant inputs and desired outputs at `t` for the measured state `meas` and the
    /// reference inputs `refs`.
    pub fn outputs(
        &mut self,
        t: f64,
        meas: &[f64; 10],
        refs: &[f64; 3],
    ) -> Result<ControlOutputs, String> {
        let mut out = self.law(t, meas, refs)?;
        self.note_singularity(t, &out);
        if self.zoh_compensation {
            self.compensate(t, meas, refs, &mut out);
        }
        Ok(out)
    }

    /// The plant inputs' means over the coming step, taken as long as the last one.
    #[inline]
    fn compensate(&self, t: f64, meas: &[f64; 10], refs: &[f64; 3], out: &mut ControlOutputs) {
        let Some(x) = self.extrapolation(t, meas, refs, &out.ubar) else {
            return;
        };
        let (ext, h) = (&self.states.ext, x.h);
        let (a, b) = (&x.predicted, &x.predicted_rate);
        out.u[0] = integrator_mean(ext.u_t, ext.u_t_dot, a[0], b[0], h);
        out.u[1] = direct_mean(out.ubar[1], x.d1[1], x.d2[1], h);
        out.u[2] = if self.config.model.elastic_joint {
            direct_mean(out.ubar[2], x.d1[2], x.d2[2], h)
        } else {
            integrator_mean(ext.tau, ext.tau_dot, a[2], b[2], h)
        };
    }

    /// Advance the controller states from `t` to `t + h`, ū computed at `t` and, with the
    /// compensation, extrapolated from the last points over the step, else held.
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        meas: &[f64; 10],
        refs: &[f64; 3],
    ) -> Result<(), String> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("step size h = {h} s must be positive and finite"));
        }
        tg::check_substeps(h, self.tg_lambda_max)?;
        let out = self.law(t, meas, refs)?;
        self.note_singularity(t, &out);
        let post_grasp = self.post_grasp(t);
        let extrapolated = self
            .zoh_compensation
            .then(|| self.extrapolation(t, meas, refs, &out.ubar))
            .flatten();
        let (d1, d2) = extrapolated.map_or(([0.0; 3], [0.0; 3]), |x| (x.d1, x.d2));
        let (a, ext) = (&out.ubar, &mut self.states.ext);
        advance_double_integrator(&mut ext.u_t, &mut ext.u_t_dot, a[0], d1[0], d2[0], h);
        if !self.config.model.elastic_joint {
            advance_double_integrator(&mut ext.tau, &mut ext.tau_dot, a[2], d1[2], d2[2], h);
        }
        self.history.push(Point {
            t,
            h,
            ubar: out.ubar,
            post_grasp,
            refs: *refs,
        });
        let config = &self.config;
        tg::advance(
            &self.tg_coefficients,
            self.tg_lambda_max,
            &mut self.states.tg,
            t,
            h,
            |s| reference(config, s, refs),
        );
        Ok(())
    }

    /// The rates of the controller states at `t` (the continuous-time controller), with the
    /// outputs at `t`.
    pub fn derivative(
        &self,
        t: f64,
        meas: &[f64; 10],
        refs: &[f64; 3],
    ) -> Result<(ControllerStates, ControlOutputs), String> {
        let out = self.law(t, meas, refs)?;
        let ext = &self.states.ext;
        let tau_rates = if self.config.model.elastic_joint {
            (0.0, 0.0)
        } else {
            (ext.tau_dot, out.ubar[2])
        };
        let rates = ControllerStates {
            ext: Extension {
                u_t: ext.u_t_dot,
                u_t_dot: out.ubar[0],
                tau: tau_rates.0,
                tau_dot: tau_rates.1,
            },
            tg: tg::rates(
                &self.tg_coefficients,
                &self.states.tg,
                &reference(&self.config, t, refs),
            ),
        };
        Ok((rates, out))
    }

    /// The first singularity warning of the run, once; the FMU adaptor logs it.
    pub fn take_warning(&mut self) -> Option<String> {
        self.pending_warning.take()
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    pub fn states(&self) -> &ControllerStates {
        &self.states
    }

    /// Overwrite the continuous states (for hosts that integrate `derivative` themselves).
    /// The compensation's history no longer belongs to them and is dropped.
    pub fn set_states(&mut self, states: ControllerStates) {
        self.states = states;
        self.history = History::default();
    }

    /// The model the controller uses at `t`: pre-grasp before t_g, and from t_g on the
    /// post-grasp model if `known_object_mass`.
    pub fn model_at(&self, t: f64) -> &Params {
        if self.post_grasp(t) {
            &self.model_after
        } else {
            &self.config.model
        }
    }

    /// ū over the coming step from the history (`zoh`), with the jumps of the `*_ref` inputs
    /// of trajectory 3 discounted: a jump Δr moves v by c0 Δr (the TG's y_d⁽⁴⁾ =
    /// c0 (r − y_d) − …), hence ū by Ḡ⁻¹ c0 Δr. The other trajectories' references are
    /// functions of time, whose variation is part of the smooth ū to extrapolate.
    #[inline]
    fn extrapolation(
        &self,
        t: f64,
        meas: &[f64; 10],
        refs: &[f64; 3],
        ubar: &[f64; 3],
    ) -> Option<Extrapolation> {
        let post_grasp = self.post_grasp(t);
        if self.config.trajectory != Trajectory::External {
            return self
                .history
                .extrapolation(t, ubar, post_grasp, |_| [0.0; 3]);
        }
        let p = self.model_at(t);
        let (q, _) = split_state(p, meas);
        let jump = |before: &[f64; 3]| -> [f64; 3] {
            if before == refs {
                return [0.0; 3];
            }
            let dv = std::array::from_fn(|i| self.tg_coefficients[i][0] * (refs[i] - before[i]));
            let (u_t, floor) = (self.states.ext.u_t, self.config.u_t_floor);
            linearizing_input(p, &q, u_t, &[0.0; 3], &dv, floor).ubar
        };
        self.history.extrapolation(t, ubar, post_grasp, jump)
    }

    /// Whether the post-grasp model is in use at `t`.
    #[inline]
    fn post_grasp(&self, t: f64) -> bool {
        self.config.known_object_mass && t >= self.config.t_g - TIME_SNAP
    }

    /// HOD → LC → DFL at `t`.
    #[inline]
    fn law(&self, t: f64, meas: &[f64; 10], refs: &[f64; 3]) -> Result<ControlOutputs, String> {
        check_inputs(t, meas, refs)?;
        let p = self.model_at(t);
        let (q, qd) = split_state(p, meas);
        let ext = &self.states.ext;
        let d = output_derivatives(p, &q, &qd, ext);
        let r = reference(&self.config, t, refs);
        let tgs = &self.states.tg;
        let v: [f64; 3] = std::array::from_fn(|i| {
            let (x, k) = (&tgs[i], &self.lc_gains[i]);
            let feedback: f64 = (0..4).map(|j| k[j] * (x[j] - d.y[j][i])).sum();
            fourth_derivative(&self.tg_coefficients[i], x, r[i]) + feedback
        });
        let lin = linearizing_input(p, &q, ext.u_t, &d.f_bar, &v, self.config.u_t_floor);
        let u = if p.elastic_joint {
            [ext.u_t, lin.ubar[1], lin.ubar[2]]
        } else {
            [ext.u_t, lin.ubar[1], ext.tau]
        };
        let named = [
            ("u_t", u[0]),
            ("u_r", u[1]),
            ("tau", u[2]),
            ("new input", lin.ubar[0]),
        ];
        if let Some((name, value)) = named.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!(
                "the control law gave {name} = {value} at t = {t} s (the closed loop has \
                 diverged); the controller emits no non-finite values"
            ));
        }
        Ok(ControlOutputs {
            u,
            u_continuous: u,
            y_d: tgs.map(|x| x[0]),
            ubar: lin.ubar,
            v,
            regularized: lin.regularized,
        })
    }

    fn note_singularity(&mut self, t: f64, out: &ControlOutputs) {
        if out.regularized && !self.warned {
            self.warned = true;
            self.pending_warning = Some(format!(
                "thrust u_t = {:.4} N is below u_t_floor = {} N at t = {t} s: the decoupling \
                 matrix (det ∝ u_t) is near-singular, so u_r is computed with |u_t| = \
                 u_t_floor and the linearization is not exact while this lasts (reported \
                 once per run)",
                out.u[0], self.config.u_t_floor
            ));
        }
    }
}

fn check_inputs(t: f64, meas: &[f64; 10], refs: &[f64; 3]) -> Result<(), String> {
    if !t.is_finite() {
        return Err(format!("time t = {t} must be finite"));
    }
    let named = MEASUREMENT_NAMES
        .iter()
        .zip(meas)
        .chain(REFERENCE_NAMES.iter().zip(refs));
    for (name, value) in named {
        if !value.is_finite() {
            return Err(format!("input {name} = {value} is not finite"));
        }
    }
    Ok(())
}
