//! TorqueToPositionBridge's `InitialUnknowns` dependencies are the knowns its initial
//! outputs are computed from, observed by perturbing each known alone
//! (`fmi_export::initial_dependencies`), from bases with every input off zero and the
//! believed rotor off the link and moving, so that no product with a zero hides a
//! dependency.

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_bridge::BridgeFmu;
use model_description::{ModelDescription, Start};

fn reals(md: &ModelDescription, v: &mut fmi_export::Values, pairs: &[(&str, f64)]) {
    for &(name, x) in pairs {
        set(md, v, name, Start::Real(x));
    }
}

const OFF_ZERO: [(&str, f64); 10] = [
    ("tau", 0.8),
    ("theta12", 0.3),
    ("theta1", 0.1),
    ("theta12_dot", 0.7),
    ("theta1_dot", -0.2),
    ("u_r", -0.5),
    ("tau_joint", 0.6),
    ("theta1m_0", 0.35),
    ("theta1m_dot_0", 0.9),
    ("c", 0.01),
];

fn bases() -> Vec<fmi_export::Values> {
    vec![
        base::<BridgeFmu>(|_, _| {}),
        base::<BridgeFmu>(|md, v| reals(md, v, &OFF_ZERO)),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    if std::env::var("PRINT_OBSERVED").is_ok() {
        let mut seen = std::collections::BTreeMap::new();
        for b in bases() {
            for (u, ks) in observe::<BridgeFmu>(&b) {
                seen.entry(u)
                    .or_insert_with(std::collections::BTreeSet::new)
                    .extend(ks);
            }
        }
        for (u, ks) in seen {
            println!("{u}: {ks:?}");
        }
    }
    if let Err(problems) = check::<BridgeFmu>(&bases()) {
        panic!("{}", problems.join("\n"));
    }
}
