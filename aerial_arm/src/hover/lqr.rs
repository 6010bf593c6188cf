//! The LQR gain about hover, weighted by Bryson's rule.
//!
//! Bryson's rule sets Q = diag(1 / x_max²) and R = diag(1 / u_max²): each weight is the
//! deviation of one state or input the designer is willing to accept, in that variable's own
//! unit. That makes the gains tunable by someone who has never seen a Riccati equation, which
//! is what a baseline controller a user may swap in needs.

use crate::params::Params;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::linearize::{equilibrium, linearize};
use super::riccati::care;

/// The FMI parameters of [`Weights::state`], in the order of the controller's state inputs.
pub const STATE_WEIGHT_NAMES: [&str; 10] = [
    "lqr_max_x1",
    "lqr_max_z1",
    "lqr_max_theta1",
    "lqr_max_theta12",
    "lqr_max_theta1m",
    "lqr_max_x1_dot",
    "lqr_max_z1_dot",
    "lqr_max_theta1_dot",
    "lqr_max_theta12_dot",
    "lqr_max_theta1m_dot",
];
/// The FMI parameters of [`Weights::input`].
pub const INPUT_WEIGHT_NAMES: [&str; 3] = ["lqr_max_u_t", "lqr_max_u_r", "lqr_max_tau"];

/// Acceptable deviations [m, rad, m/s, rad/s; N, N.m] (θ1m and its rate apply in Case-E only).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Weights {
    pub state: [f64; 10],
    pub input: [f64; 3],
}

/// Defaults; why these values: see `documentation/body.html` ("Tuning"). In short: positions
/// to a decimetre, the link to 3°, the attitude loose; velocities loose enough that the held
/// 30 Hz position and velocity samples do not drive the loop; inputs well inside the limits.
pub const DEFAULT_WEIGHTS: Weights = Weights {
    state: [0.1, 0.1, 0.5, 0.05, 0.2, 0.5, 0.5, 2.0, 0.5, 2.0],
    input: [5.0, 0.5, 1.0],
};

impl Weights {
    pub fn validate(&self) -> Result<(), String> {
        let named = STATE_WEIGHT_NAMES
            .iter()
            .zip(self.state)
            .chain(INPUT_WEIGHT_NAMES.iter().zip(self.input));
        for (name, value) in named {
            if !(value > 0.0 && value.is_finite()) {
                return Err(format!(
                    "{name} = {value} must be positive and finite (it is the deviation the \
                     LQR accepts; its weight is 1/{name}²)"
                ));
            }
        }
        Ok(())
    }
}

/// δu = −K δx with δx in the order of the controller's ten state inputs (in Case-R the θ1m
/// columns are zero).
pub type Gain = [[f64; 10]; 3];

/// The LQR design about hover with the link at `theta12`: the gain and the closed-loop
/// eigenvalues (all in the open left half-plane, or an error).
pub fn design(p: &Params, theta12: f64, w: &Weights) -> Result<(Gain, Vec<(f64, f64)>), String> {
    w.validate()?;
    let lin = linearize(p, &equilibrium(p, theta12));
    let m = lin.coords.len();
    let state_max: Vec<f64> = lin
        .coords
        .iter()
        .map(|&j| w.state[j])
        .chain(lin.coords.iter().map(|&j| w.state[5 + j]))
        .collect();
    let q = DMatrix::from_diagonal(&DVector::from_iterator(
        2 * m,
        state_max.iter().map(|x| 1.0 / (x * x)),
    ));
    let r = DMatrix::from_diagonal(&DVector::from_iterator(
        3,
        w.input.iter().map(|u| 1.0 / (u * u)),
    ));
    let p_care = care(&lin.a, &lin.b, &q, &r)?;
    let k = r.clone().try_inverse().ok_or("singular R")? * lin.b.transpose() * p_care;
    let closed = &lin.a - &lin.b * &k;
    let eigen: Vec<(f64, f64)> = closed
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    if let Some(bad) = eigen.iter().find(|(re, _)| *re >= 0.0 || re.is_nan()) {
        return Err(format!(
            "the LQR closed loop about hover is not stable (eigenvalue {:.3} + {:.3}i)",
            bad.0, bad.1
        ));
    }
    let mut gain = [[0.0; 10]; 3];
    for (row, out) in gain.iter_mut().enumerate() {
        for (j, &c) in lin.coords.iter().enumerate() {
            out[c] = k[(row, j)];
            out[5 + c] = k[(row, m + j)];
        }
    }
    Ok((gain, eigen))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_design_is_stable_in_both_cases_and_at_a_raised_link() {
        for elastic in [false, true] {
            for theta12 in [0.0, 0.5] {
                let p = Params::nominal(elastic);
                let (gain, eigen) = design(&p, theta12, &DEFAULT_WEIGHTS).unwrap();
                assert_eq!(eigen.len(), if elastic { 10 } else { 8 });
                let slowest = eigen.iter().map(|e| e.0).fold(f64::NEG_INFINITY, f64::max);
                // Slower than 0.3 rad/s would take over 10 s to settle a step: no use for
                // the report's manoeuvres.
                assert!(slowest < -0.3, "elastic={elastic}: {eigen:?}");
                if !elastic {
                    assert!(gain.iter().all(|row| row[4] == 0.0 && row[9] == 0.0));
                }
                // Thrust answers a downward (+z) error by pushing harder.
                assert!(gain[0][1] < 0.0, "{gain:?}");
            }
        }
    }

    #[test]
    fn a_bad_weight_is_named() {
        let mut w = DEFAULT_WEIGHTS;
        w.input[2] = 0.0;
        let err = design(&Params::nominal(true), 0.0, &w).unwrap_err();
        assert!(err.contains("lqr_max_tau"), "{err}");
    }
}
