//! The exact-linearization controller of the report's Sec. I and Fig. 1, for both the rigid
//! (Case-R) and the elastic (Case-E) joint.
//!
//! Flat outputs y = (x1, z1, θ12). Blocks, one module each:
//! * [`hod`]: ÿ, y⁽³⁾ and the drift f̄ of y⁽⁴⁾ from the measured state, exactly, by Taylor jets
//!   ([`jet`]) through the model's own `dynamics::accelerations`.
//! * [`dfl`]: ū = Ḡ⁻¹(v − f̄) with the dynamic extension (u_t behind two integrators; in
//!   Case-R τ too), relative degrees (4, 4, 4), the singularity at u_t = 0 and its handling.
//! * [`reference`] and [`tg`]: the desired trajectories and the fourth-order filter that
//!   makes them C³.
//! * [`gains`]: the LC v = y_d⁽⁴⁾ + Σ k_i (y_d⁽ⁱ⁾ − y⁽ⁱ⁾) and the TG from pole locations.
//! * [`controller`]: the sampled-data block with its states; [`config`]: its parameters.
//! * [`zoh`]: the zero-order-hold compensation (on by default,
//!   [`Controller::with_zoh_compensation`]): a co-simulation plant holds the controller's
//!   outputs over each step while the law is continuous, which alone would delay every input
//!   by h/2 and leave a tracking error of first order in h on persistent motions (1.4 mm of
//!   z1 in Case-R on a 0.7 rad link oscillation at h = 0.1 ms). The controller instead outputs each
//!   input's mean over the coming step (taken as long as the last one) and advances its
//!   integrators along ū extrapolated from the last three points; what remains is the
//!   constant hold's own O(h²) position offset, (h²/12)·(input-driven acceleration): 3.6e-7
//!   at 0.1 ms on the same oscillation, 4e-5 at 1 ms (1.4e-2 without).
//!
//! # Default poles
//!
//! Each output's error obeys e⁽⁴⁾ + k3 e⁽³⁾ + k2 ë + k1 ė + k0 e = 0 with all four poles at
//! the configured value: x1 −5, z1 −10, θ12 −8 rad/s. Tuned in the report's realistic
//! setting (nominal model vs Table II plant, 30 Hz positions and 500 Hz angles with noise,
//! 1 ms control step, Table I limits, grasp with impact; `tests/tuning.rs`; measured on the
//! earlier grasp trajectory, fastest at t_g: the report's, now trajectory 1, keeps −5 stable
//! with the limits enforced, see docs/reproduction.md). Only the k0, k1
//! terms see the 30 Hz data — ÿ and y⁽³⁾ come from the fresh angles and the controller's own
//! states — so the limit is the ±3 N m PVTOL torque, not the sampling: in the Case-R grasp
//! with the mass known, x1 at −6 diverges through saturation while −5 keeps a margin. z1
//! acts through the thrust magnitude, costs no torque, and its pole sets the sag under an
//! unknown load (≈ 6 a / λ²). θ12 at −10 already saturates τ after the impact.
//!
//! ```text
//! cargo run --release -p aerial_arm --example pole_sweep
//! ```

pub mod config;
pub mod controller;
pub mod dfl;
pub mod gains;
pub mod hod;
pub mod jet;
pub mod reference;
pub mod tg;
pub mod zoh;

pub use config::{ControllerConfig, GraspShape, Oscillation, Trajectory};
pub use controller::{
    CONTROLLER_INPUT_NAMES, ControlOutputs, Controller, ControllerStates, MEASURED_OUTPUT_NAMES,
    MEASUREMENT_NAMES, REFERENCE_NAMES,
};
pub use hod::Extension;
pub use jet::Jet;

#[cfg(test)]
mod tests;
