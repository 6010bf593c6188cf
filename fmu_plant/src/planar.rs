//! What the two plant FMUs share. AerialArm3DPlant declares the planar plant's variables
//! under the same names with the same meaning (so AerialArmController connects to either
//! plant unchanged); writing those entries and reading them back once, here, keeps the two
//! from drifting apart. Each plant's table takes the [`entries`], and its adaptor reads them
//! through the handles its own declaration gave ([`Planar`]).

pub mod entries;
mod handles;
pub mod report;

pub use handles::Planar;
