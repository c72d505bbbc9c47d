//! The mission file (TOML): spec types whose quantities carry units, validation that names the file, the field
//! path and the value, and the building of a spec into the models a flight needs.
//!
//! ```text
//! mission.toml --parse--> MissionSpec --build--> apogee_flight::Mission
//! ```

mod aero_build;
pub mod build;
mod cache;
pub mod engine;
pub mod error;
mod geometry;
mod motor_build;
pub mod ork;
pub mod parse;
mod parse_rocket;
pub mod paths;
mod pod_build;
mod pods;
pub mod propellants;
pub mod reader;
pub mod spec;
mod stages;
mod staging;
pub mod time;
pub mod units;

pub use build::{build, build_cached, BuildCache};
pub use error::MissionError;
pub use spec::MissionSpec;

/// Read, validate and build a mission file in one call.
pub fn load(path: &std::path::Path) -> Result<(MissionSpec, apogee_flight::Mission), MissionError> {
    let spec = MissionSpec::from_file(path)?;
    let mission = build(&spec)?;
    Ok((spec, mission))
}
