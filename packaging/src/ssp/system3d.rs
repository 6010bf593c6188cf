//! `AerialArm3D.ssp`: the report's 3D check as one system file. AerialArm3DPlant, the
//! planar AerialArmController wired to its Plane-A outputs exactly as to AerialArmPlant's
//! (the same connector names; the controller is not changed in any way), and
//! PlaneBHoverController on the out-of-plane outputs and the thrust.
//!
//! The default study is `AerialArm.ssp`'s (the Case-R aerial grasp, noise off) with a
//! Plane-B disturbance: the vehicle starts 0.5 m to the side and yawing at 0.5 rad/s.

use super::ssd::{Component, Connection, Connector, Kind, Parameter, System, Value};
use super::study::{CONTROL, DESIRED, STATE, controller_parameters, plant_parameters};

pub const NAME: &str = "AerialArm3D";
pub const PLANT_FMU: &str = "AerialArm3DPlant";
pub const CONTROLLER_FMU: &str = "AerialArmController";
pub const PLANE_B_FMU: &str = "PlaneBHoverController";

const PLANT: &str = "plant";
const CONTROLLER: &str = "controller";
const PLANE_B: &str = "plane_b";

/// The 3D plant's out-of-plane outputs the Plane-B controller reads (as `<name>_meas`) and
/// the Plane-A ones it needs for the arm's geometry.
pub const PLANE_B_MEASURED: [&str; 8] = [
    "y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12",
];
pub const PLANE_B_CONTROL: [&str; 2] = ["u_roll", "u_yaw"];
/// Recorded (unconnected) so hosts that record connectors only see the Plane-B motion.
const PLANT_EXTRA_OUTPUTS: [&str; 11] = [
    "u_t_applied",
    "u_r_applied",
    "tau_applied",
    "u_roll_applied",
    "u_yaw_applied",
    "xe",
    "ye",
    "ze",
    "y1",
    "roll",
    "yaw",
];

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

pub fn aerial_arm_3d() -> System {
    let mut plant = Vec::new();
    plant.extend(CONTROL.iter().map(|n| connector(n, Kind::Input)));
    plant.extend(PLANE_B_CONTROL.iter().map(|n| connector(n, Kind::Input)));
    plant.extend(STATE.iter().map(|n| connector(n, Kind::Output)));
    let measured: Vec<String> = STATE
        .iter()
        .chain(PLANE_B_MEASURED[..6].iter())
        .map(|n| format!("{n}_meas"))
        .collect();
    plant.extend(measured.iter().map(|n| connector(n, Kind::Output)));
    plant.extend(
        PLANT_EXTRA_OUTPUTS
            .iter()
            .map(|n| connector(n, Kind::Output)),
    );

    let mut controller: Vec<Connector> = STATE.iter().map(|n| connector(n, Kind::Input)).collect();
    controller.extend(CONTROL.iter().map(|n| connector(n, Kind::Output)));
    controller.extend(DESIRED.iter().map(|n| connector(n, Kind::Output)));

    let mut plane_b: Vec<Connector> = PLANE_B_MEASURED
        .iter()
        .map(|n| connector(n, Kind::Input))
        .collect();
    plane_b.push(connector("u_t", Kind::Input));
    plane_b.extend(PLANE_B_CONTROL.iter().map(|n| connector(n, Kind::Output)));

    let mut connections: Vec<Connection> = STATE
        .iter()
        .map(|n| wire((PLANT, &format!("{n}_meas")), (CONTROLLER, n)))
        .collect();
    connections.extend(CONTROL.iter().map(|n| wire((CONTROLLER, n), (PLANT, n))));
    connections.extend(
        PLANE_B_MEASURED
            .iter()
            .map(|n| wire((PLANT, &format!("{n}_meas")), (PLANE_B, n))),
    );
    // The thrust the actuators deliver (a plant output, so the Plane-B controller and the
    // planar one form no algebraic loop through each other).
    connections.push(wire((PLANT, "u_t_applied"), (PLANE_B, "u_t")));
    connections.extend(
        PLANE_B_CONTROL
            .iter()
            .map(|n| wire((PLANE_B, n), (PLANT, n))),
    );

    let mut plant_parameters = plant_parameters();
    plant_parameters.extend([
        Parameter {
            name: "y1_0".to_string(),
            value: Value::Real(0.5),
        },
        Parameter {
            name: "yaw_dot_0".to_string(),
            value: Value::Real(0.5),
        },
    ]);
    System {
        name: NAME.to_string(),
        description: format!(
            "AerialArm 3D check: {PLANT_FMU} with the planar {CONTROLLER_FMU} (unchanged) on \
             Plane-A and {PLANE_B_FMU} on Plane-B and yaw; the Case-R aerial grasp of a 0.5 kg \
             object at t = 2.67 s (noise off), starting 0.5 m to the side and yawing at \
             0.5 rad/s."
        ),
        parameter_set: "aerial_grasp_3d".to_string(),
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
                parameters: controller_parameters(),
            },
            Component {
                name: PLANE_B.to_string(),
                source: format!("resources/{PLANE_B_FMU}.fmu"),
                connectors: plane_b,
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
    use crate::ssp::to_xml;

    #[test]
    fn the_planar_controller_is_wired_exactly_as_in_the_planar_system() {
        let planar = crate::ssp::closed_loop("AerialArm", "AerialArmPlant", CONTROLLER_FMU);
        let full = aerial_arm_3d();
        let of = |s: &System, element: &str| -> Vec<Connection> {
            s.connections
                .iter()
                .filter(|c| c.start.0 == element || c.end.0 == element)
                .filter(|c| c.start.0 != PLANE_B && c.end.0 != PLANE_B)
                .cloned()
                .collect()
        };
        assert_eq!(of(&planar, CONTROLLER), of(&full, CONTROLLER));
        let controller = |s: &System| s.components[1].clone();
        assert_eq!(controller(&planar), controller(&full));
    }

    #[test]
    fn every_input_is_fed_once_and_the_omsimulator_master_is_declared() {
        let s = aerial_arm_3d();
        for c in &s.components {
            for input in c.connectors.iter().filter(|k| k.kind == Kind::Input) {
                let feeds = s
                    .connections
                    .iter()
                    .filter(|w| w.end == (c.name.clone(), input.name.clone()))
                    .count();
                assert_eq!(feeds, 1, "{}.{}", c.name, input.name);
            }
        }
        let xml = to_xml(&s);
        assert!(
            xml.contains("oms-ma"),
            "OMSimulator's fixed-step master annotation"
        );
        assert!(xml.contains(r#"source="resources/PlaneBHoverController.fmu""#));
    }
}
