//! The experiment that fixed the default LC poles: a tool, not a test. For each scenario and
//! candidate set of poles it prints the worst tracking error after the grasp instant over ten
//! noise seeds and the largest commanded inputs.
//!
//! ```text
//! cargo run --release -p aerial_arm --example pole_sweep -- [--x -5,-8] [--z -10] \
//!     [--theta -8] [--no-limits] [--late] [--no-zoh]
//! ```
//!
//! `--x`, `--z`, `--theta`: comma-separated pole lists (default: the controller's own);
//! `--no-limits`: the actuator limits off everywhere; `--late`: the two blocks coupled one
//! step late (as FMPy's SSP runner and libcosimpy couple them); `--no-zoh`: the controller's
//! zero-order-hold compensation off (as every study runs it).
//!
//! The setting is the report's (Sec. II): the controller on the nominal model, the plant with
//! the Table II deviations; positions and linear rates at 30 Hz, angles and rates at 500 Hz,
//! Table II noise; Table I limits; 1 ms control step; the grasp with its impact.

use aerial_arm::control::config::DEFAULT_LC_POLES;
use aerial_arm::control::{Controller, ControllerConfig, Trajectory};
use aerial_arm::dynamics::THETA12;
use aerial_arm::params::Params;
use aerial_arm::plant::{Grasp, Plant, PlantConfig};

/// Table II: masses +2 %, inertias +10 %, d2 and dG offset by [0, 0.01] m, ke +5 %.
fn deviated(p: &Params) -> Params {
    Params {
        m1: p.m1 * 1.02,
        mm: p.mm * 1.02,
        m2: p.m2 * 1.02,
        j1: p.j1 * 1.1,
        j2: p.j2 * 1.1,
        jm: p.jm * 1.1,
        d2z: p.d2z + 0.01,
        dgz: p.dgz + 0.01,
        ke: p.ke * 1.05,
        ..*p
    }
}

#[derive(Clone, Copy)]
struct Scenario {
    name: &'static str,
    elastic: bool,
    ke: f64,
    trajectory: Trajectory,
    known: bool,
    limits: bool,
    t_end: f64,
}

const fn scenario(
    name: &'static str,
    elastic: bool,
    ke: f64,
    trajectory: Trajectory,
    known: bool,
    limits: bool,
) -> Scenario {
    let t_end = match trajectory {
        Trajectory::Oscillation => 5.0,
        _ => 10.0,
    };
    Scenario {
        name,
        elastic,
        ke,
        trajectory,
        known,
        limits,
        t_end,
    }
}

const SCENARIOS: [Scenario; 6] = [
    scenario("R grasp u.m.", false, 8.0, Trajectory::Grasp, false, true),
    scenario("R grasp k.m.", false, 8.0, Trajectory::Grasp, true, true),
    scenario("E30 grasp k.m.", true, 30.0, Trajectory::Grasp, true, true),
    scenario("E8 grasp k.m.", true, 8.0, Trajectory::Grasp, true, true),
    scenario("E8 osc", true, 8.0, Trajectory::Oscillation, false, true),
    scenario(
        "R osc (no limits)",
        false,
        8.0,
        Trajectory::Oscillation,
        false,
        false,
    ),
];

/// The switches of one sweep.
struct Options {
    poles: [Vec<f64>; 3],
    limits: bool,
    late: bool,
    zoh: bool,
}

fn options() -> Options {
    let mut o = Options {
        poles: DEFAULT_LC_POLES.map(|p| vec![p]),
        limits: true,
        late: false,
        zoh: true,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let list = |args: &mut dyn Iterator<Item = String>| -> Vec<f64> {
            let text = args
                .next()
                .unwrap_or_else(|| panic!("{arg} needs a pole list"));
            text.split(',')
                .map(|x| x.trim().parse().expect("a pole"))
                .collect()
        };
        match arg.as_str() {
            "--x" => o.poles[0] = list(&mut args),
            "--z" => o.poles[1] = list(&mut args),
            "--theta" => o.poles[2] = list(&mut args),
            "--no-limits" => o.limits = false,
            "--late" => o.late = true,
            "--no-zoh" => o.zoh = false,
            other => panic!("unknown argument {other} (see the doc comment of pole_sweep.rs)"),
        }
    }
    o
}

/// Worst |y_d − y| after `t_g` and peak |u| of one run, or `None` if it diverged.
fn run(s: &Scenario, poles: [f64; 3], seed: u64, o: &Options, t_g: f64) -> Option<[[f64; 3]; 2]> {
    let mut nominal = Params::nominal(s.elastic);
    nominal.ke = s.ke;
    let mut plant_cfg = PlantConfig::nominal(s.elastic);
    plant_cfg.params = deviated(&nominal);
    plant_cfg.limits.enabled = s.limits && o.limits;
    plant_cfg.sensors.sampling_enabled = true;
    plant_cfg.sensors.noise_enabled = true;
    plant_cfg.sensors.seed = seed;
    if s.trajectory == Trajectory::Grasp {
        plant_cfg.grasp = Some(Grasp::table_one());
    }
    let mut cfg = ControllerConfig::nominal(s.elastic);
    cfg.model = nominal;
    cfg.trajectory = s.trajectory;
    cfg.known_object_mass = s.known;
    cfg.lc_poles = poles;
    let mut plant = Plant::new(plant_cfg, 0.0).ok()?;
    let mut ctrl = Controller::new(cfg).ok()?.with_zoh_compensation(o.zoh);
    let (h, refs) = (1e-3, [0.0; 3]);
    ctrl.initialize(0.0, &plant.measured(), &refs).ok()?;
    let (mut worst, mut peak) = ([0.0f64; 3], [0.0f64; 3]);
    // With `late`, each block sees the other's outputs of the previous point.
    let (mut late_meas, mut late_u) = (plant.measured(), None);
    for k in 0..(s.t_end / h).round() as usize {
        let t = k as f64 * h;
        let fresh = plant.measured();
        let meas = if o.late { late_meas } else { fresh };
        late_meas = fresh;
        let out = ctrl.outputs(t, &meas, &refs).ok()?;
        let truth = plant.truth();
        for i in 0..3 {
            if t >= t_g {
                worst[i] = worst[i].max((out.y_d[i] - truth[[0, 1, THETA12][i]]).abs());
            }
            peak[i] = peak[i].max(out.u[i].abs());
        }
        ctrl.step(t, h, &meas, &refs).ok()?;
        let u = if o.late {
            late_u.unwrap_or(out.u)
        } else {
            out.u
        };
        late_u = Some(out.u);
        plant.step(t, h, u).ok()?;
    }
    Some([worst, peak])
}

fn main() {
    let o = options();
    let t_g = Grasp::table_one().t_g;
    for s in &SCENARIOS {
        for &px in &o.poles[0] {
            for &pz in &o.poles[1] {
                for &pt in &o.poles[2] {
                    let mut failed = 0;
                    let (mut worst, mut peak) = ([0.0f64; 3], [0.0f64; 3]);
                    for seed in 0..10 {
                        let Some([w, p]) = run(s, [px, pz, pt], seed, &o, t_g) else {
                            failed += 1;
                            continue;
                        };
                        for i in 0..3 {
                            worst[i] = worst[i].max(w[i]);
                            peak[i] = peak[i].max(p[i]);
                        }
                    }
                    println!(
                        "{:18} limits {:5} poles ({px:5.1}, {pz:5.1}, {pt:5.1}): diverged {failed}/10, \
                         worst |e| after t_g ({:.3} m, {:.3} m, {:.3} rad), peak |u| ({:.1}, {:.1}, {:.1})",
                        s.name,
                        s.limits && o.limits,
                        worst[0],
                        worst[1],
                        worst[2],
                        peak[0],
                        peak[1],
                        peak[2]
                    );
                }
            }
        }
    }
}
