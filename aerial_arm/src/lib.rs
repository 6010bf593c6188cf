//! Physics and control of a planar VTOL (PVTOL) carrying a one-link arm on a rigid (Case-R) or
//! elastic (Case-E) joint, after Yüksel, Staub and Franchi (2016).
//!
//! Everything here is plain Rust with no FFI, so that it can be tested and reused on its own;
//! the FMUs in `fmu_plant` and `fmu_controller` are thin adaptors over this crate. The
//! conventions (z down, R(θ) = [[cos, sin], [−sin, cos]], absolute link and motor angles) are
//! those of `docs/model.md` and are restated in each module that depends on them.

pub mod control;
pub mod dynamics;
pub mod hover;
pub mod params;
pub mod plane_b;
pub mod plant;
pub mod plant3d;
pub mod qbmove;
pub mod scalar;

pub use params::Params;
