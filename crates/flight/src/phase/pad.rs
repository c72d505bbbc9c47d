//! The pad: from ignition to liftoff, the first instant the net force along the rail is positive.

use nalgebra::Vector3;

use super::rail::Guide;
use crate::body::{Body, FlightPhase};
use crate::error::FlightError;

/// Records ignition and the first output row, and finds liftoff.
pub(crate) fn run(body: &mut Body) -> Result<FlightPhase, FlightError> {
    let vehicle = body.vehicle.clone();
    let guide = Guide::new(body.m, &vehicle);
    let burn_time = vehicle.burnout_s();
    body.motor_events_due(0.0, &guide.cg_position(0.0, 0.0), &Vector3::zeros());
    let (s0, _, _) = guide.record(body, 0.0, &[0.0, 0.0]);
    body.rec.samples.push(s0);
    body.rec.grid.next += body.rec.grid.dt;
    let t_liftoff = liftoff_time(|t| guide.acceleration(t, 0.0, 0.0), burn_time)
        .ok_or(FlightError::NoLiftoff { t_max: burn_time })?;
    body.rec.event(
        "liftoff",
        t_liftoff,
        &guide.cg_position(t_liftoff, 0.0),
        &Vector3::zeros(),
    );
    Ok(FlightPhase::Rail { t_liftoff })
}

/// First time in [0, t_max] at which `accel(t)` becomes positive, found by scanning then bisection.
fn liftoff_time(accel: impl Fn(f64) -> f64, t_max: f64) -> Option<f64> {
    if accel(0.0) > 0.0 {
        return Some(0.0);
    }
    let n = 2000;
    let dt = t_max / n as f64;
    let mut a = 0.0;
    for k in 1..=n {
        let b = k as f64 * dt;
        if accel(b) > 0.0 {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if accel(mid) > 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(hi);
        }
        a = b;
    }
    None
}
