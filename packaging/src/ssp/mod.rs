//! The SSP 1.0 archives (`.ssp`) of the closed loop: `SystemStructure.ssd` plus the FMUs it
//! names under `resources/`, so that any SSP host (FMPy's `simulate_ssp`, libcosim, ecos) runs
//! plant and controller together from one file.
//!
//! One archive per controller. They differ in the controller component's `source` line
//! alone (a test checks it), which is the one-line change a user makes to run the loop with
//! a controller of their own.

mod check;
mod ssd;
mod study;
mod system3d;
mod system_qbmove;

#[cfg(test)]
mod tests;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::archive::{Entry, zip_bytes};

pub use ssd::{System, to_xml};
pub use study::closed_loop;

/// One system archive: its file name and the controller FMU it wires to the plant.
#[derive(Clone, Copy, Debug)]
pub struct SystemArchive {
    pub name: &'static str,
    pub controller: &'static str,
}

pub const PLANT: &str = "AerialArmPlant";

pub const SYSTEMS: &[SystemArchive] = &[
    SystemArchive {
        name: "AerialArm",
        controller: "AerialArmController",
    },
    SystemArchive {
        name: "AerialArmHover",
        controller: "AerialArmHoverController",
    },
];

impl SystemArchive {
    pub fn file_name(&self) -> String {
        format!("{}.ssp", self.name)
    }

    pub fn system(&self) -> System {
        closed_loop(self.name, PLANT, self.controller)
    }
}

/// A finished archive: where it goes, its entry names, its bytes (the shape the packaging
/// flow writes).
pub type Archive = (PathBuf, Vec<String>, Vec<u8>);

/// The `.ssp` archives for the FMU archives just built (`<dir>/<modelIdentifier>.fmu`),
/// written next to them. Every name in each system file is checked against the FMU's own
/// modelDescription.xml first.
pub fn systems(fmu_archives: &[Archive]) -> Result<Vec<Archive>, String> {
    let mut by_source = HashMap::new();
    let mut variables = HashMap::new();
    let mut dir = None;
    for (path, _, bytes) in fmu_archives {
        let file = path
            .file_name()
            .and_then(|f| f.to_str())
            .ok_or_else(|| format!("{}: not a file name", path.display()))?;
        let source = format!("resources/{file}");
        let xml = check::model_description_of(bytes).map_err(|e| format!("{file}: {e}"))?;
        let (_, vars) = check::variables(&xml).map_err(|e| format!("{file}: {e}"))?;
        variables.insert(source.clone(), vars);
        by_source.insert(source, bytes.as_slice());
        dir = path.parent().map(Path::to_path_buf);
    }
    let dir = dir.ok_or("no FMU archives to build the system files from")?;
    // The 3D system is written whenever its three FMUs were built (packaging builds every
    // FMU; a build of a subset, like the unit tests' catalogues, leaves it out).
    let three_d = system3d::aerial_arm_3d();
    let three_d = three_d
        .components
        .iter()
        .all(|c| by_source.contains_key(&c.source))
        .then(|| (format!("{}.ssp", system3d::NAME), three_d));
    // Likewise the Qbmove system (docs/qbmove.md), with its five FMUs.
    let qbmove = system_qbmove::aerial_arm_3d_qbmove();
    let qbmove = qbmove
        .components
        .iter()
        .all(|c| by_source.contains_key(&c.source))
        .then(|| (format!("{}.ssp", system_qbmove::NAME), qbmove));
    SYSTEMS
        .iter()
        .map(|s| (s.file_name(), s.system()))
        .chain(three_d)
        .chain(qbmove)
        .map(|(file_name, system)| {
            check::check(&system, &variables)?;
            let mut entries = vec![Entry {
                name: "SystemStructure.ssd".to_string(),
                data: to_xml(&system).into_bytes(),
                executable: false,
            }];
            for c in &system.components {
                entries.push(Entry {
                    name: c.source.clone(),
                    data: by_source[&c.source].to_vec(),
                    executable: false,
                });
            }
            let names = entries.iter().map(|e| e.name.clone()).collect();
            Ok((dir.join(file_name), names, zip_bytes(entries)?))
        })
        .collect()
}
