//! Verification of the equations of motion against the atmospheric check-cases 1-10 and 17 of
//! NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
//! Simulations" (Murri, Jackson, Shelton 2015): dropped sphere and tumbling brick over a
//! rotating WGS84 Earth with J2 gravitation, a round Earth with and without rotation, steady wind
//! and wind shear, eastward and northward cannonballs, and the two-stage rocket to orbit ([`twostage`]).
//!
//! The check-case vehicles fly on the rocket's own rigid-body core ([`crate::rigid_body`]): only their
//! force-and-moment models, Earth models and initial states are theirs ([`vehicle`]), so the cases verify the
//! equations of motion the rocket's ascent integrates, the Earth-rate terms included.
//!
//! * [`run_case`] integrates a case and samples it at 10 Hz ([`CaseRun`]).
//! * [`nasa_reference`] reads the NASA tools' trajectories of a case.
//! * [`compare`] gives, per column, apogee's largest difference from the NASA mean and the
//!   NASA tools' own spread about it ([`ColumnDiff`]).
//! * [`judge`] decides each column's pass or fail against that spread ([`ColumnVerdict`]).

pub mod daveml;
pub mod planet;
pub mod reference;
pub mod run;
pub mod scenario;
pub mod twostage;
pub mod units;
pub mod vehicle;
pub mod verdict;

pub use reference::{compare, nasa_reference, ColumnDiff, ReferenceTable};
pub use run::{run_case, CaseRun, CaseSample, NASA_COLUMNS};
pub use scenario::{scenario, Scenario};
pub use twostage::run_two_stage;
pub use verdict::{judge, judge_case, ColumnVerdict};

/// Errors of the check-case runner and reference reader.
#[derive(Debug, thiserror::Error)]
pub enum CheckCaseError {
    /// The case number is not one of the atmospheric cases 1-10 and 17.
    #[error("unknown check-case {0}; accepted: 1 to 10, and 17 (which needs the reference folder's DAVE-ML models)")]
    UnknownCase(u32),
    /// A DAVE-ML model file is malformed or lacks a value.
    #[error("{file}: {message}")]
    Model {
        /// File.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Integration(#[from] apogee_numerics::NumericsError),
    /// A reference file or folder could not be read.
    #[error("{path}: {message}")]
    Io {
        /// File or folder.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A reference file is malformed.
    #[error("{file}, line {line}: {message}")]
    Parse {
        /// File.
        file: String,
        /// Line number (1-based).
        line: usize,
        /// What is wrong and what is accepted.
        message: String,
    },
}
