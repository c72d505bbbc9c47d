//! Flight: the vehicle (dry airframe plus motor), recovery (parachutes and their triggers), the launch rail,
//! the equations of motion (6-DOF rigid body with variable mass on ascent, 3-DOF point mass under parachutes),
//! the phases of a body's flight (pad, rail, free flight, descent) with their events, and the driver that
//! advances bodies through them.
//!
//! Entry point: [`simulate`], which takes a built [`Mission`] and returns a [`Flight`].

mod body;
pub mod checkcase;
mod cues;
mod deployment;
mod driver;
pub mod dynamics;
pub mod error;
pub mod mass;
pub mod mission;
pub mod perturbation;
mod phase;
pub mod recorder;
pub mod recovery;
pub mod rigid_body;
mod segment;
pub mod separation;
pub mod simulate;
pub mod summary;
pub mod trajectory;

pub use error::FlightError;
pub use mission::{Aerodynamics, Cue, Mission, Mount, Rail, SimOptions, Site, Stage, Vehicle};
pub use perturbation::{Perturbation, Series};
pub use recovery::{Parachute, Trigger};
pub use simulate::simulate;
pub use summary::Summary;
pub use trajectory::{EventRecord, Flight, Sample};
