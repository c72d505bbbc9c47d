//! Monte Carlo engine: a mission flown many times with its dispersions drawn per flight, in parallel,
//! reproducible whatever the thread count, resumable and shardable; ensemble statistics over time and the
//! landing analysis.
//!
//! * [`dispersion`], [`distribution`], [`noise`]: what varies from flight to flight, read from the mission
//!   file's `[[dispersion]]` and `[[noise]]` entries.
//! * [`runner`]: the flights, their journal and blocks of statistics on disk.
//! * [`stats`]: streaming statistics over a common time grid.
//! * [`landing`]: CEP circles and covariance ellipses of landing (or apogee) points.

// Negated comparisons such as `!(x > 0.0)` are used on purpose: they send NaN to the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod dispersion;
pub mod distribution;
mod docpath;
pub mod hazard;
mod journal;
pub mod landing;
pub mod misfire;
pub mod noise;
mod progress;
pub mod runner;
pub mod stats;
pub mod sweep;
pub mod sweep_plan;
pub mod sweep_run;

pub use dispersion::{DispersionError, DispersionSet};
pub use landing::{analyse, Circle, Dispersion2d, Ellipse};
pub use runner::{
    collect, run, turbulence_seed, FlightRecord, Results, RunInfo, RunOptions, Study,
};
pub use stats::{GridStats, RunningStats};

/// Everything that can stop a Monte Carlo run (a failing flight does not: it is recorded).
#[derive(Debug, thiserror::Error)]
pub enum McError {
    #[error(transparent)]
    Mission(#[from] apogee_mission::MissionError),
    #[error(transparent)]
    Dispersion(#[from] DispersionError),
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    #[error("{}{message}", match index { Some(i) => format!("flight {i}: "), None => "nominal flight: ".to_string() })]
    Flight { index: Option<u64>, message: String },
    #[error("{0}")]
    Options(String),
}
