//! PlaneBHoverController's `InitialUnknowns` dependencies are what its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`)
//! from a base at rest and one off hover (every input non-zero, the arm swung).

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_plane_b::PlaneBFmu;
use model_description::Start;

fn bases() -> Vec<fmi_export::Values> {
    vec![
        base::<PlaneBFmu>(|md, v| set(md, v, "u_t", Start::Real(14.715))),
        base::<PlaneBFmu>(|md, v| {
            for (name, x) in [
                ("y1", 0.3),
                ("y1_dot", -0.2),
                ("roll", 0.1),
                ("yaw", 0.4),
                ("roll_dot", 0.5),
                ("yaw_dot", -0.3),
                ("theta1", 0.2),
                ("theta12", 0.7),
                ("u_t", 16.0),
                ("d2x", 0.05),
                ("dex", 0.03),
                ("J2a", 1e-4),
                ("y1_ref", 0.1),
                ("yaw_ref", 0.2),
            ] {
                set(md, v, name, Start::Real(x));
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
