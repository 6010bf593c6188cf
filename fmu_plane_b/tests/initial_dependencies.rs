//! PlaneBHoverController's `InitialUnknowns` dependencies are what its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`)
//! from a base at rest and one off hover (every input non-zero, the arm swung).

use fmi_export::initial_dependencies::{base, check, observe};
use fmu_plane_b::PlaneBFmu;
use fmu_plane_b::variables::*;

fn bases() -> Vec<fmi_export::Values> {
    vec![
        base::<PlaneBFmu>(|_, v| v[U_T] = 14.715),
        base::<PlaneBFmu>(|_, v| {
            v[MEASURED] = [0.3, -0.2, 0.1, 0.4, 0.5, -0.3, 0.2, 0.7, 16.0];
            for (handle, x) in [
                (D2X, 0.05),
                (DEX, 0.03),
                (J2A, 1e-4),
                (Y1_REF, 0.1),
                (YAW_REF, 0.2),
            ] {
                v[handle] = x;
            }
        }),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    if std::env::var("PRINT_OBSERVED").is_ok() {
        for b in bases() {
            for (u, ks) in observe::<PlaneBFmu>(&b) {
                println!("{u}: {ks:?}");
            }
        }
    }
    if let Err(problems) = check::<PlaneBFmu>(&bases()) {
        panic!("{}", problems.join("\n"));
    }
}
