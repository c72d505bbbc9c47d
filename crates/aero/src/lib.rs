//! apogee-aero: airframe geometry and its aerodynamics for the flight simulator.
//!
//! * [`geometry`]: nose cones, body tubes, transitions and trapezoidal fin sets located from the
//!   nose tip, validated into an [`Airframe`] (reference area, body profile, planform, wetted area).
//! * [`barrowman`]: Barrowman's normal-force slopes and centres of pressure per component,
//!   Galejs' body-lift term, pitch damping and the roll forcing/damping of canted fins, after
//!   Barrowman (1967) and the OpenRocket technical documentation (Niskanen 2013, chapter 3).
//! * [`buildup`]: zero-lift drag build-up from the geometry (skin friction, nose, boattail, base,
//!   fin and launch-guide terms) after the OpenRocket technical documentation sec. 3.4.
//! * [`drag`]: axial drag coefficient tables over Mach, power off and on, and the Mach-Cd CSV
//!   reader.
//! * [`rasaero`]: the RASAero II aerodynamic export.
//! * [`table`]: the [`AeroTable`] over Mach and angle of attack (axial and normal force, centre of
//!   pressure, power off and on, damping and roll) that every source becomes and the flight consumes.
//!
//! Units are SI; angles in radians; positions in metres from the nose tip, positive aft.

// Negated comparisons such as `!(x > 0.0)` are used on purpose: they send NaN to the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod barrowman;
pub mod buildup;
pub mod drag;
mod error;
pub mod geometry;
mod interp;
mod quadrature;
pub mod rasaero;
pub mod table;
#[cfg(test)]
mod test_support;

pub use barrowman::{Barrowman, FinSetAero, LiftingSurface, SurfaceKind};
pub use buildup::{
    BoundaryLayerPlace, BuildupOptions, DragBreakdown, DragBuildup, FinProfile, Finish,
    FrictionModel, LaunchGuides,
};
pub use drag::{parse_mach_cd_csv, read_mach_cd_csv, DragTable};
pub use error::AeroError;
pub use geometry::{Airframe, Component, NoseShape, TrapezoidalFin};
pub use rasaero::{parse_rasaero_csv, RasAeroTable};
pub use table::{
    default_mach_grid, AeroPoint, AeroSample, AeroSource, AeroTable, AxialInput, DampingMoments,
    NormalInput, DEFAULT_ALPHA_DEG,
};
