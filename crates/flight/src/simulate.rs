//! Flying a mission: the rocket as one body on the pad, flown by the driver ([`crate::driver`]) through its
//! phases (pad, rail, free 6-DOF flight, descent), and its record made into a [`Flight`].

use crate::body::Body;
use crate::driver;
use crate::error::FlightError;
use crate::mission::Mission;
pub use crate::recorder::Maxima;
use crate::summary::{BodySummary, Summary};
use crate::trajectory::{BodyFlight, Flight, SolverStats};

/// Fly the mission once.
pub fn simulate(m: &Mission) -> Result<Flight, FlightError> {
    m.options
        .solver
        .validate()
        .map_err(|e| FlightError::Invalid(e.to_string()))?;
    let mut flown = driver::fly(vec![Body::on_the_pad(m)])?.into_iter();
    let Some(main) = flown.next() else {
        return Err(FlightError::Invalid("the driver returned no body".into()));
    };
    let mut flight = flight_of(main)?;
    for body in flown {
        let spent = spent_flight_of(body)?;
        flight.stats.add(&spent.1);
        flight.summary.bodies.push(spent.0.summary.clone());
        flight.bodies.push(spent.0);
    }
    Ok(flight)
}

/// The flight a body recorded: its events in time order, its trajectory, its summary.
pub(crate) fn flight_of(body: Body) -> Result<Flight, FlightError> {
    let mut rec = body.rec;
    rec.events.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let summary = Summary::build(body.m, &body.vehicle, &rec.events, &rec.max)?;
    Ok(Flight {
        events: rec.events,
        trajectory: rec.samples,
        summary,
        stats: rec.stats,
        bodies: Vec::new(),
    })
}

/// A spent stage's record, with the solver's work on it.
fn spent_flight_of(body: Body) -> Result<(BodyFlight, SolverStats), FlightError> {
    let mut rec = body.rec;
    rec.events.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let summary = BodySummary::build(&body.name, &body.vehicle, &rec.events)?;
    Ok((
        BodyFlight {
            name: body.name,
            events: rec.events,
            trajectory: rec.samples,
            summary,
        },
        rec.stats,
    ))
}
