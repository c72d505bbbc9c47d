//! The driver: advances each body of a flight through its phases ([`crate::phase`]) to the ground. Bodies fly
//! independently once apart, so each is advanced in turn, and each records into its own recorder.

use crate::body::{Body, FlightPhase};
use crate::error::FlightError;
use crate::phase;

/// Flies every body to the ground and returns them with what each recorded: those given, in their order, then
/// the bodies they released (spent stages) in the order they were released.
pub(crate) fn fly(mut bodies: Vec<Body<'_>>) -> Result<Vec<Body<'_>>, FlightError> {
    let mut i = 0;
    while i < bodies.len() {
        while !matches!(bodies[i].phase, FlightPhase::Landed) {
            phase::run(&mut bodies[i])?;
            let released = std::mem::take(&mut bodies[i].released);
            bodies.extend(released);
        }
        i += 1;
    }
    Ok(bodies)
}

#[cfg(test)]
mod tests;
