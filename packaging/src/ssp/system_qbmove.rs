//! `AerialArm3DQbmove.ssp`: the report's experimental joint in the 3D check. AerialArm3DPlant
//! in its external-joint mode, QbmoveVSA as the joint, TorqueToPositionBridge between the
//! controller's torque and the device, the planar AerialArmController unchanged (Case-E,
//! believing the identified ke = 7.789 N m/rad and Table I's Jm), and PlaneBHoverController
//! on Plane-B and yaw (as `AerialArm3D.ssp`). See docs/qbmove.md.
//!
//! The controller reads the plant's `*_meas` except the rotor's, `theta1m_meas` and
//! `theta1m_dot_meas`, which are the bridge's believed rotor; its `tau` and `u_r` go
//! through the bridge (the device's commands, and u_r − τ + τ_joint so the PVTOL feels the
//! model's reaction). The device reads the plant's true link angle and attitude (the
//! physical shaft) and returns the torque and stiffness to the plant.

use super::ssd::{Component, Connection, Connector, Kind, Parameter, System, Value};
use super::study::{DESIRED, STATE, controller_parameters, plant_parameters};
use super::system3d::{PLANE_B_CONTROL, PLANE_B_FMU, PLANE_B_MEASURED, PLANT_FMU};

pub const NAME: &str = "AerialArm3DQbmove";
pub const CONTROLLER_FMU: &str = "AerialArmController";
pub const QBMOVE_FMU: &str = "QbmoveVSA";
pub const BRIDGE_FMU: &str = "TorqueToPositionBridge";

const PLANT: &str = "plant";
const CONTROLLER: &str = "controller";
const PLANE_B: &str = "plane_b";
const QBMOVE: &str = "qbmove";
const BRIDGE: &str = "bridge";

/// The identified joint the controller believes (`aerialarm identify`, bridge default).
const KE_IDENTIFIED: f64 = 7.789;
/// The device's stiffness setting, 8 N m/rad, as the preset the firmware maps it to:
/// acosh(8 / (2 a k)) / a with the plugin's a = 8.9992, k = 0.0019. The system file sets
/// the preset (command_mode 1) rather than wiring the bridge's `stiffness_ref`: hosts that
/// start every connected input at zero (FMPy's SSP runner) would command a stiffness of 0,
/// which the device refuses, while an unconnected input keeps its bound value.
const PRESET_FOR_8: f64 = 0.6831943597061696;
/// The link and attitude the device and the bridge read (true for the device, measured for
/// the bridge).
const SHAFT: [&str; 4] = ["theta12", "theta1", "theta12_dot", "theta1_dot"];
/// The controller inputs the bridge provides instead of the plant.
const ROTOR: [&str; 2] = ["theta1m", "theta1m_dot"];

fn connector(name: &str, kind: Kind) -> Connector {
    Connector {
        name: name.to_string(),
        kind,
    }
}

fn wire(from: (&str, &str), to: (&str, &str)) -> Connection {
    Connection {
        start: (from.0.to_string(), from.1.to_string()),
        end: (to.0.to_string(), to.1.to_string()),
    }
}

fn meas(name: &str) -> String {
    format!("{name}_meas")
}

pub fn aerial_arm_3d_qbmove() -> System {
    let inputs = |names: &[&str]| -> Vec<Connector> {
        names.iter().map(|n| connector(n, Kind::Input)).collect()
    };
    let outputs = |names: &[&str]| -> Vec<Connector> {
        names.iter().map(|n| connector(n, Kind::Output)).collect()
    };

    let mut plant = inputs(&["u_t", "u_r", "tau_joint", "joint_stiffness"]);
    plant.extend(inputs(&PLANE_B_CONTROL));
    plant.extend(outputs(&STATE));
    let measured: Vec<String> = STATE
        .iter()
        .chain(PLANE_B_MEASURED[..6].iter())
        .map(|n| meas(n))
        .collect();
    plant.extend(measured.iter().map(|n| connector(n, Kind::Output)));
    plant.extend(outputs(&["u_t_applied", "xe", "ye", "ze"]));

    let mut controller = inputs(&STATE);
    controller.extend(outputs(&["u_t", "u_r", "tau"]));
    controller.extend(outputs(&DESIRED));

    let mut plane_b = inputs(&PLANE_B_MEASURED);
    plane_b.push(connector("u_t", Kind::Input));
    plane_b.extend(outputs(&PLANE_B_CONTROL));

    let mut qbmove = inputs(&SHAFT);
    qbmove.extend(inputs(&["theta_eq"]));
    qbmove.extend(outputs(&[
        "tau_joint",
        "joint_stiffness",
        "motor_1_meas",
        "motor_2_meas",
        "shaft_meas",
    ]));

    let mut bridge = inputs(&SHAFT);
    bridge.extend(inputs(&["tau", "u_r", "tau_joint"]));
    bridge.extend(outputs(&[
        "theta_eq",
        "stiffness_ref",
        "theta1m_meas",
        "theta1m_dot_meas",
        "u_r_plant",
        "tau_model",
    ]));

    let mut connections: Vec<Connection> = STATE
        .iter()
        .filter(|n| !ROTOR.contains(n))
        .map(|n| wire((PLANT, &meas(n)), (CONTROLLER, n)))
        .collect();
    connections.extend(
        ROTOR
            .iter()
            .map(|n| wire((BRIDGE, &meas(n)), (CONTROLLER, n))),
    );
    connections.push(wire((CONTROLLER, "u_t"), (PLANT, "u_t")));
    connections.push(wire((CONTROLLER, "u_r"), (BRIDGE, "u_r")));
    connections.push(wire((CONTROLLER, "tau"), (BRIDGE, "tau")));
    connections.push(wire((BRIDGE, "u_r_plant"), (PLANT, "u_r")));
    connections.extend(SHAFT.iter().map(|n| wire((PLANT, &meas(n)), (BRIDGE, n))));
    connections.extend(SHAFT.iter().map(|n| wire((PLANT, n), (QBMOVE, n))));
    connections.push(wire((BRIDGE, "theta_eq"), (QBMOVE, "theta_eq")));
    connections.push(wire((QBMOVE, "tau_joint"), (PLANT, "tau_joint")));
    connections.push(wire((QBMOVE, "tau_joint"), (BRIDGE, "tau_joint")));
    connections.push(wire(
        (QBMOVE, "joint_stiffness"),
        (PLANT, "joint_stiffness"),
    ));
    connections.extend(
        PLANE_B_MEASURED
            .iter()
            .map(|n| wire((PLANT, &meas(n)), (PLANE_B, n))),
    );
    connections.push(wire((PLANT, "u_t_applied"), (PLANE_B, "u_t")));
    connections.extend(
        PLANE_B_CONTROL
            .iter()
            .map(|n| wire((PLANE_B, n), (PLANT, n))),
    );

    let mut plant_parameters = plant_parameters();
    plant_parameters.push(Parameter {
        name: "external_joint".to_string(),
        value: Value::Boolean(true),
    });
    let mut controller_parameters = controller_parameters();
    for p in &mut controller_parameters {
        if p.name == "elastic_joint" {
            p.value = Value::Boolean(true);
        }
    }
    controller_parameters.push(Parameter {
        name: "ke".to_string(),
        value: Value::Real(KE_IDENTIFIED),
    });
    System {
        name: NAME.to_string(),
        description: format!(
            "AerialArm with the Qbmove VSA: {PLANT_FMU} (external joint), {QBMOVE_FMU} as the \
             joint, {BRIDGE_FMU} from the torque to the device, the planar {CONTROLLER_FMU} \
             unchanged (Case-E, ke = {KE_IDENTIFIED} identified) and {PLANE_B_FMU}; the aerial \
             grasp of a 0.5 kg object at t = 2.67 s (noise off)."
        ),
        parameter_set: "aerial_grasp_qbmove".to_string(),
        components: vec![
            Component {
                name: PLANT.to_string(),
                source: format!("resources/{PLANT_FMU}.fmu"),
                connectors: plant,
                parameters: plant_parameters,
            },
            Component {
                name: CONTROLLER.to_string(),
                source: format!("resources/{CONTROLLER_FMU}.fmu"),
                connectors: controller,
                parameters: controller_parameters,
            },
            Component {
                name: PLANE_B.to_string(),
                source: format!("resources/{PLANE_B_FMU}.fmu"),
                connectors: plane_b,
                parameters: Vec::new(),
            },
            Component {
                name: QBMOVE.to_string(),
                source: format!("resources/{QBMOVE_FMU}.fmu"),
                connectors: qbmove,
                parameters: vec![
                    Parameter {
                        name: "command_mode".to_string(),
                        value: Value::Integer(1),
                    },
                    Parameter {
                        name: "preset".to_string(),
                        value: Value::Real(PRESET_FOR_8),
                    },
                ],
            },
            Component {
                name: BRIDGE.to_string(),
                source: format!("resources/{BRIDGE_FMU}.fmu"),
                connectors: bridge,
                parameters: Vec::new(),
            },
        ],
        connections,
        stop_time: 10.0,
        step_size: 1e-3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_input_is_fed_once_and_the_rotor_comes_from_the_bridge() {
        let s = aerial_arm_3d_qbmove();
        for c in &s.components {
            for input in c.connectors.iter().filter(|k| k.kind == Kind::Input) {
                let feeds: Vec<_> = s
                    .connections
                    .iter()
                    .filter(|w| w.end == (c.name.clone(), input.name.clone()))
                    .collect();
                assert_eq!(feeds.len(), 1, "{}.{}", c.name, input.name);
                if c.name == CONTROLLER {
                    let from = if ROTOR.contains(&input.name.as_str()) {
                        BRIDGE
                    } else {
                        PLANT
                    };
                    assert_eq!(feeds[0].start.0, from, "{}", input.name);
                }
            }
        }
        let controller = &s.components[1];
        let value = |name: &str| {
            controller
                .parameters
                .iter()
                .find(|p| p.name == name)
                .map(|p| p.value)
        };
        assert_eq!(value("elastic_joint"), Some(Value::Boolean(true)));
        assert_eq!(value("ke"), Some(Value::Real(KE_IDENTIFIED)));
    }
}
