//! Tests of the controller against the model it linearizes.

mod closed_loop;
mod closed_loop_sampled;
mod errors;
mod exactness;
mod hod_vs_simulation;
mod hold_shape;
mod sampled;
mod sim;
