//! Descent: the 3-DOF point mass ([`crate::dynamics::Descent`]) with the body's drag and its open parachutes.
//! Parachutes open at their scheduled times (segments end there exactly) and those armed by an altitude trigger
//! when the body falls through it (located on the dense output); apogee is located here too when a parachute
//! opened before it. The phase ends at the ground.

use super::{integration_error, position_velocity};
use crate::body::{Body, FlightPhase};
use crate::dynamics::{Descent, DESCENT_STATES};
use crate::error::FlightError;
use crate::mission::{Mission, Vehicle};
use crate::segment::{advance, no_step_tap, Equations, OutputGrid};
use crate::trajectory::Phase;
use apogee_numerics::Direction;

/// Event functions of the descent; the altitude triggers follow.
const GROUND: usize = 0;
const APOGEE: usize = 1;
const ALTITUDE_TRIGGERS: usize = 2;

/// Flies the body from (t, y) to the ground.
pub(crate) fn run(
    body: &mut Body,
    mut t: f64,
    mut y: [f64; DESCENT_STATES],
) -> Result<FlightPhase, FlightError> {
    let m = body.m;
    let parachutes = body.parachutes;
    let mut chute_cds = 0.0;
    body.h_next = 0.0;
    body.rec.grid = OutputGrid::after(t, 1.0 / m.options.descent_output_rate_hz);
    loop {
        if body.separation_due(t) {
            // A burnout at the separation's instant is the stack's (recorded before the vehicle changes).
            let (r, v) = position_velocity(&y);
            body.motor_events_due(t, &r, &v);
            // A stage still attached after apogee: it separates in place (both bodies are point masses here).
            let vehicle = body.vehicle.clone();
            record_row(body, &descent_of(m, &vehicle, chute_cds), t, &y);
            body.separate(t, r, v, None)?;
        }
        let (r, v) = position_velocity(&y);
        // A motor still burning under canopy burns out here.
        body.motor_events_due(t, &r, &v);
        body.chutes
            .open_due(parachutes, &mut body.rec, &mut chute_cds, t, &r, &v);
        body.chutes.resolve_after(parachutes, &body.rec);
        body.resolve_cues(t)?;
        if body.separation_due(t) {
            continue;
        }
        body.chutes
            .record_due_triggers(parachutes, &mut body.rec, t, &r, &v);
        if t >= m.options.max_time_s - 1e-12 {
            return Err(FlightError::MaxTime {
                max_time_s: m.options.max_time_s,
                altitude_agl_m: body.height_agl(&r),
            });
        }
        let mut t_end = body.chutes.next_opening(parachutes, m.options.max_time_s);
        t_end = body.chutes.next_trigger(t_end);
        // Segments end at each motor's ignition and burnout and at the thrust curve's kinks, as in free flight.
        t_end = t_end
            .min(body.next_motor_event(t))
            .min(body.next_thrust_break(t));
        if let Some(ts) = body.next_separation() {
            t_end = t_end.min(ts.max(t));
        }
        let vehicle = body.vehicle.clone();
        let descent = descent_of(m, &vehicle, chute_cds);
        let armed = body.chutes.armed_by_altitude(parachutes);
        let mut directions = vec![Direction::Falling; ALTITUDE_TRIGGERS];
        directions.extend(armed.iter().map(|_| Direction::Falling));
        let elevation = m.site.elevation_m;
        let apogee_reached = body.apogee_reached;
        let stretch = advance(
            &m.options.descent_solver,
            body.h_next,
            Equations {
                rhs: |tt, yy: &[f64; DESCENT_STATES]| descent.derivative(tt, yy, None),
                events: |_tt, yy: &[f64; DESCENT_STATES], g: &mut [f64]| {
                    let (r, v) = position_velocity(yy);
                    let loc = m.earth.local(&r);
                    let agl = loc.height_m - elevation;
                    g[GROUND] = agl;
                    g[APOGEE] = if apogee_reached { -1.0 } else { loc.up.dot(&v) };
                    for (k, &(_, altitude_agl_m)) in armed.iter().enumerate() {
                        g[ALTITUDE_TRIGGERS + k] = agl - altitude_agl_m;
                    }
                },
                project: |_y: &mut [f64; DESCENT_STATES]| {},
            },
            t,
            y,
            t_end,
            &directions,
            &mut body.rec.grid,
            no_step_tap,
        )
        .map_err(integration_error("descent", t))?;
        body.rec.add_stats(&stretch.out);
        for (ts, ys) in stretch.samples {
            record_row(body, &descent, ts, &ys);
        }
        let out = stretch.out;
        t = out.t;
        y = out.y;
        body.h_next = out.h_next;
        let (r, v) = position_velocity(&y);
        match out.event {
            Some(GROUND) => {
                body.rec.event("landing", t, &r, &v);
                break;
            }
            Some(APOGEE) => {
                body.chutes.on_apogee(parachutes, &mut body.rec, t, &r, &v);
                body.apogee_reached = true;
            }
            Some(k) => {
                let (i, _) = armed[k - ALTITUDE_TRIGGERS];
                body.chutes.trigger(parachutes, i, &mut body.rec, t, &r, &v);
            }
            None => {}
        }
    }
    // The last row, on the ground.
    let vehicle = body.vehicle.clone();
    record_row(body, &descent_of(m, &vehicle, chute_cds), t, &y);
    Ok(FlightPhase::Landed)
}

/// The descent's equations for the vehicle with the open canopies' C_D S \[m^2\].
fn descent_of<'a>(m: &'a Mission, vehicle: &'a Vehicle, chute_cds: f64) -> Descent<'a> {
    let mut descent = Descent::of(m, vehicle);
    descent.chute_cds = chute_cds;
    descent
}

/// Records the output row of the state (t, y) from the diagnostics of its derivative.
fn record_row(body: &mut Body, descent: &Descent, t: f64, y: &[f64; DESCENT_STATES]) {
    descent.derivative(t, y, Some(&mut body.diag));
    let (r, v) = position_velocity(y);
    let s = body
        .rec
        .sample(t, Phase::Descent, &r, &v, &body.diag, None, [f64::NAN; 3]);
    body.rec.samples.push(s);
}
