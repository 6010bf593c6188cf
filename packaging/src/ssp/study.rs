//! The closed loop the archives describe: the wiring of `docs/interface.md` and the
//! parameters of the default study.
//!
//! The default study is the report's aerial grasp with the rigid joint (Fig. 3, the
//! controller knows the object's mass), noise-free: the PVTOL travels 10 m, dives 0.5 m and
//! swings the arm to 0.5 rad while it catches 0.5 kg at t_g = 2.67 s, so a plot of any host's
//! result shows at a glance whether the loop tracks. Every parameter set here is part of the
//! controller contract, so a replacement controller accepts the same set and swapping it is a
//! change of the controller component's `source` alone.

use super::ssd::{Component, Connection, Connector, Kind, Parameter, System, Value};

/// The state in the contract's order; the plant outputs it as `<name>` (truth) and
/// `<name>_meas` (what a controller reads), the controller takes it as `<name>`.
pub const STATE: [&str; 10] = aerial_arm::control::MEASUREMENT_NAMES;
pub const CONTROL: [&str; 3] = ["u_t", "u_r", "tau"];
/// Outputs exposed (unconnected) so that hosts which record connectors only, like FMPy's
/// SSP runner, record everything the runner's metrics need.
pub const PLANT_EXTRA_OUTPUTS: [&str; 5] =
    ["u_t_applied", "u_r_applied", "tau_applied", "xe", "ze"];
pub const DESIRED: [&str; 3] = ["x1_d", "z1_d", "theta12_d"];

pub const PLANT: &str = "plant";
pub const CONTROLLER: &str = "controller";

/// Grasp instant and object mass of the report, shared by plant and controller.
const T_G: f64 = 2.67;
const M_O: f64 = 0.5;

fn connectors(names: &[&str], suffix: &str, kind: Kind) -> Vec<Connector> {
    names
        .iter()
        .map(|n| Connector {
            name: format!("{n}{suffix}"),
            kind,
        })
        .collect()
}

fn params(list: &[(&str, Value)]) -> Vec<Parameter> {
    list.iter()
        .map(|(name, value)| Parameter {
            name: name.to_string(),
            value: *value,
        })
        .collect()
}

pub fn plant_parameters() -> Vec<Parameter> {
    params(&[
        ("elastic_joint", Value::Boolean(false)),
        ("limits_enabled", Value::Boolean(true)),
        ("grasp_enabled", Value::Boolean(true)),
        ("t_g", Value::Real(T_G)),
        ("m_o", Value::Real(M_O)),
        ("T_i", Value::Real(0.01)),
    ])
}

/// Only names every controller of the contract has (interface.md), no gains.
pub fn controller_parameters() -> Vec<Parameter> {
    params(&[
        ("elastic_joint", Value::Boolean(false)),
        ("trajectory", Value::Integer(1)),
        ("t_g", Value::Real(T_G)),
        ("m_o", Value::Real(M_O)),
        ("known_object_mass", Value::Boolean(true)),
    ])
}

/// The closed loop with the plant FMU and the controller FMU `controller_identifier`.
pub fn closed_loop(name: &str, plant_identifier: &str, controller_identifier: &str) -> System {
    let mut plant_connectors = connectors(&CONTROL, "", Kind::Input);
    plant_connectors.extend(connectors(&STATE, "", Kind::Output));
    plant_connectors.extend(connectors(&STATE, "_meas", Kind::Output));
    plant_connectors.extend(connectors(&PLANT_EXTRA_OUTPUTS, "", Kind::Output));
    let mut controller_connectors = connectors(&STATE, "", Kind::Input);
    controller_connectors.extend(connectors(&CONTROL, "", Kind::Output));
    controller_connectors.extend(connectors(&DESIRED, "", Kind::Output));

    let wire = |from: (&str, String), to: (&str, String)| Connection {
        start: (from.0.to_string(), from.1),
        end: (to.0.to_string(), to.1),
    };
    let mut connections: Vec<Connection> = STATE
        .iter()
        .map(|n| wire((PLANT, format!("{n}_meas")), (CONTROLLER, n.to_string())))
        .collect();
    connections.extend(
        CONTROL
            .iter()
            .map(|n| wire((CONTROLLER, n.to_string()), (PLANT, n.to_string()))),
    );

    System {
        name: name.to_string(),
        description: format!(
            "AerialArm closed loop: {plant_identifier} with {controller_identifier}, the \
             Case-R aerial grasp of a 0.5 kg object at t = 2.67 s (noise off). Swap the \
             controller by changing the controller component's source."
        ),
        parameter_set: "aerial_grasp".to_string(),
        components: vec![
            Component {
                name: PLANT.to_string(),
                source: format!("resources/{plant_identifier}.fmu"),
                connectors: plant_connectors,
                parameters: plant_parameters(),
            },
            Component {
                name: CONTROLLER.to_string(),
                source: format!("resources/{controller_identifier}.fmu"),
                connectors: controller_connectors,
                parameters: controller_parameters(),
            },
        ],
        connections,
        stop_time: 10.0,
        step_size: 1e-3,
    }
}
