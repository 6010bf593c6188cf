//! `fmi2DoStep` with step sizes that are zero, negative, NaN or infinite, and with
//! communication points that are not the FMU's current time (a skipped or repeated step, an
//! offset beyond the tolerance, NaN, infinity). The accepted near-misses (within the
//! tolerance, the final step at the stop time) are in `tests/step_sizes.rs`. Also
//! `fmi2SetupExperiment` with times that are not finite or in the wrong order.

use super::{Case, Phase};
use crate::recovery::FAULT_STEP;
use crate::targets::Target;

pub fn cases(t: &Target) -> Vec<Case> {
    let now = t.time(FAULT_STEP);
    let h = t.step;
    let f = "fmi2DoStep";
    let mut out = Vec::new();
    let size = "communicationStepSize";
    for (label, step) in [
        ("zero", 0.0),
        ("negative", -h),
        ("-0.0", -0.0),
        ("NaN", f64::NAN),
        ("+inf", f64::INFINITY),
        ("-inf", f64::NEG_INFINITY),
    ] {
        out.push(Case::error(
            format!("step size {label}"),
            Phase::StepComplete,
            &[f, size],
            move |i, _| i.do_step(now, step),
        ));
    }
    let point = "currentCommunicationPoint";
    for (label, at, why) in [
        ("NaN", f64::NAN, "not finite"),
        ("+inf", f64::INFINITY, "not finite"),
        ("-inf", f64::NEG_INFINITY, "not finite"),
        (
            "one step ahead (a skipped step)",
            now + h,
            "is not the FMU's current time",
        ),
        (
            "one step back (a repeated step)",
            now - h,
            "is not the FMU's current time",
        ),
        ("1e-6 s ahead", now + 1e-6, "is not the FMU's current time"),
        ("1e-8 s back", now - 1e-8, "is not the FMU's current time"),
        ("the start time", 0.0, "is not the FMU's current time"),
    ] {
        out.push(Case::error(
            format!("communication point {label}"),
            Phase::StepComplete,
            &[f, point, why],
            move |i, _| i.do_step(at, h),
        ));
    }
    let setup = "fmi2SetupExperiment";
    for (label, start, stop, why) in [
        (
            "startTime NaN",
            f64::NAN,
            None,
            "startTime NaN is not finite",
        ),
        (
            "startTime +inf",
            f64::INFINITY,
            None,
            "startTime inf is not finite",
        ),
        ("stopTime before startTime", 1.0, Some(0.5), "stopTime 0.5"),
        ("stopTime NaN", 0.0, Some(f64::NAN), "stopTime NaN"),
        ("stopTime +inf", 0.0, Some(f64::INFINITY), "stopTime inf"),
    ] {
        out.push(Case::error(
            label,
            Phase::Instantiated,
            &[setup, why],
            move |i, _| i.setup_experiment(start, stop),
        ));
    }
    out
}

/// Ends of a final step (for a stop time `stop`) that are the stop time within the
/// tolerance, and must be accepted.
pub fn final_ends_accepted(stop: f64) -> Vec<f64> {
    use fmi_export::TIME_REL_EPS;
    vec![
        stop,
        stop * (1.0 + 1e-15),
        stop + 0.5 * TIME_REL_EPS,
        stop + 0.99 * TIME_REL_EPS,
        stop - 1e-12,
    ]
}

/// Ends of a final step past the stop time by more than the tolerance: refused.
pub fn final_ends_refused(stop: f64, h: f64) -> Vec<f64> {
    vec![stop + 2.0 * fmi_export::TIME_REL_EPS, stop + 1e-6, stop + h]
}

/// `(offset from the current time, step size)` pairs a host may use: points within the
/// tolerance, and varying step sizes down to 1 ns.
pub fn near_points(h: f64) -> Vec<(f64, f64)> {
    use fmi_export::TIME_REL_EPS;
    vec![
        (0.0, h),
        (0.5 * TIME_REL_EPS, h),
        (-0.5 * TIME_REL_EPS, 0.5 * h),
        (0.0, 1e-9),
        (0.0, 2.0 * h),
    ]
}

/// Finite step sizes far beyond any run (`tests/step_sizes.rs`: known to hang both models).
pub const HUGE_STEPS: [f64; 2] = [1e300, f64::MAX];

// Both FMUs subdivide a communication step into internal steps (the plant's RK4 substeps of
// integration_step, the controller's trajectory-generator steps), so a finite h of 1e300 s
// asks for ~1e302 of them. This suite found that hang; both models now refuse a step needing
// more than 1e8 internal steps with an error, and `tests/step_sizes.rs` runs every FMU on
// them.
