//! The FMUs this workspace ships. Adding one is one line here (plus its crate, which must be
//! a cdylib with a describe binary calling `model_description::describe_main`).

/// One FMU: the crate that builds it and what its archive is called.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fmu {
    /// The Cargo package; its cdylib becomes `binaries/<platform>/<model_identifier>.so`.
    pub package: &'static str,
    /// The binary in that package that prints modelDescription.xml (`xml`) and
    /// documentation/index.html (`html`).
    pub describe_bin: &'static str,
    /// Must equal the `modelIdentifier` the XML declares: importers look for the shared
    /// library by that name. The archive is `<model_identifier>.fmu`.
    pub model_identifier: &'static str,
}

pub const FMUS: &[Fmu] = &[
    Fmu {
        package: "fmu_plant_cdylib",
        describe_bin: "aerial_arm_plant_describe",
        model_identifier: "AerialArmPlant",
    },
    Fmu {
        package: "fmu_controller_cdylib",
        describe_bin: "aerial_arm_controller_describe",
        model_identifier: "AerialArmController",
    },
    Fmu {
        package: "fmu_hover_controller_cdylib",
        describe_bin: "aerial_arm_hover_controller_describe",
        model_identifier: "AerialArmHoverController",
    },
    Fmu {
        package: "fmu_plant3d_cdylib",
        describe_bin: "aerial_arm_3d_plant_describe",
        model_identifier: "AerialArm3DPlant",
    },
    Fmu {
        package: "fmu_plane_b_cdylib",
        describe_bin: "plane_b_hover_controller_describe",
        model_identifier: "PlaneBHoverController",
    },
    Fmu {
        package: "fmu_qbmove_cdylib",
        describe_bin: "qbmove_vsa_describe",
        model_identifier: "QbmoveVSA",
    },
    Fmu {
        package: "fmu_bridge_cdylib",
        describe_bin: "torque_bridge_describe",
        model_identifier: "TorqueToPositionBridge",
    },
];

impl Fmu {
    /// The library target's name (Cargo turns `-` in a package name into `_`).
    pub fn lib_target(&self) -> String {
        self.package.replace('-', "_")
    }

    pub fn archive_name(&self) -> String {
        format!("{}.fmu", self.model_identifier)
    }
}
