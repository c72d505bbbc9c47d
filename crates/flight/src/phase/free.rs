//! Free flight: the 6-DOF rigid body on the core ([`crate::rigid_body`]) under the rocket's loads
//! ([`crate::dynamics::Ascent`]). Segments end at each motor's ignition and burnout, at the thrust curve's kinks,
//! at scheduled parachute openings and separations, and at the heights that cue an ignition or a separation. The
//! phase ends at apogee (located as the zero of the vertical speed), at the opening of a parachute triggered
//! before apogee, or at the ground.

use super::{integration_error, position_velocity};
use crate::body::{Body, FlightPhase};
use crate::dynamics::{Ascent, ASCENT_STATES};
use crate::error::FlightError;
use crate::rigid_body::normalise;
use crate::segment::{advance, Equations};
use crate::trajectory::Phase;
use apogee_numerics::Direction;

/// Event functions of free flight.
const APOGEE: usize = 0;
const GROUND: usize = 1;
/// The cues waiting for a height climbed through follow.
const CLIMBING: usize = 2;

/// Flies the body from (t, y) to the end of free flight.
pub(crate) fn run(
    body: &mut Body,
    mut t: f64,
    mut y: [f64; ASCENT_STATES],
    t_rail_exit: f64,
) -> Result<FlightPhase, FlightError> {
    let m = body.m;
    {
        let (r, _) = position_velocity(&y);
        body.climbed_already(t, &r)?;
    }
    let next = loop {
        if body.separation_due(t) {
            // A burnout at the separation's instant is the stack's (recorded before the vehicle changes).
            let (r, v) = position_velocity(&y);
            if body.motor_events_due(t, &r, &v) {
                body.chutes.resolve_after(body.parachutes, &body.rec);
            }
            // The stack's last row, then the body flies on as the vehicle above the stage.
            let vehicle = body.vehicle.clone();
            record_row(body, &Ascent::of(m, &vehicle), t, &y, false);
            let attitude = ([y[6], y[7], y[8], y[9]], [y[10], y[11], y[12]]);
            let (ru, vu) = body.separate(t, r, v, Some(attitude))?;
            y[..6].copy_from_slice(&[ru.x, ru.y, ru.z, vu.x, vu.y, vu.z]);
        }
        let parachutes = body.parachutes;
        let (r, v) = position_velocity(&y);
        if body.motor_events_due(t, &r, &v) {
            body.chutes.resolve_after(parachutes, &body.rec);
        }
        body.resolve_cues(t)?;
        if body.separation_due(t) {
            continue;
        }
        body.chutes
            .record_due_triggers(parachutes, &mut body.rec, t, &r, &v);
        if body.chutes.opening_due(parachutes, t) {
            break FlightPhase::Canopy {
                t,
                y: [y[0], y[1], y[2], y[3], y[4], y[5]],
            };
        }
        let mut t_end = m
            .options
            .max_time_s
            .min(body.next_thrust_break(t))
            .min(body.next_motor_event(t));
        t_end = body.chutes.next_opening(parachutes, t_end);
        t_end = body.chutes.next_trigger(t_end);
        if t >= m.options.max_time_s {
            return Err(FlightError::MaxTime {
                max_time_s: m.options.max_time_s,
                altitude_agl_m: body.height_agl(&r),
            });
        }
        let vehicle = body.vehicle.clone();
        let ascent = Ascent::of(m, &vehicle);
        let climbing = body.climbing_cues();
        let mut directions = vec![Direction::Falling, Direction::Falling];
        directions.extend(climbing.iter().map(|_| Direction::Rising));
        let elevation = m.site.elevation_m;
        let mut max = body.rec.max;
        let mut diag = body.diag;
        let stretch = advance(
            &m.options.solver,
            body.h_next,
            Equations {
                rhs: |tt, yy: &[f64; ASCENT_STATES]| ascent.derivative(tt, yy, None),
                events: |tt, yy: &[f64; ASCENT_STATES], g: &mut [f64]| {
                    let (r, v) = position_velocity(yy);
                    let loc = m.earth.local(&r);
                    g[APOGEE] = loc.up.dot(&v);
                    // The ground, once clear of the rail.
                    g[GROUND] = if tt > t_rail_exit + 1e-9 {
                        loc.height_m - elevation
                    } else {
                        1.0
                    };
                    for (k, (_, h)) in climbing.iter().enumerate() {
                        g[CLIMBING + k] = loc.height_m - elevation - h;
                    }
                },
                project: normalise,
            },
            t,
            y,
            t_end,
            &directions,
            &mut body.rec.grid,
            // The maxima at each step's end, from the step's own last evaluation when it was there (else one
            // evaluation more: a step cut at an event, or a method without FSAL).
            |ts, ys: &[f64; ASCENT_STATES]| {
                let (_, v) = position_velocity(ys);
                match ascent.evaluated_at(ts, [ys[3], ys[4], ys[5]]) {
                    Some(e) => max.track(ts, &v, e.mach, &e.accel_world, e.dynamic_pressure_pa),
                    None => {
                        ascent.derivative(ts, ys, Some(&mut diag));
                        max.track(
                            ts,
                            &v,
                            diag.mach,
                            &diag.accel_world,
                            diag.dynamic_pressure_pa,
                        );
                    }
                }
            },
        )
        .map_err(integration_error("ascent", t))?;
        body.rec.max = max;
        body.diag = diag;
        body.rec.add_stats(&stretch.out);
        for (ts, ys) in stretch.samples {
            record_row(body, &ascent, ts, &ys, true);
        }
        let out = stretch.out;
        t = out.t;
        y = out.y;
        body.h_next = out.h_next;
        let (r, v) = position_velocity(&y);
        match out.event {
            Some(APOGEE) => {
                body.chutes.on_apogee(parachutes, &mut body.rec, t, &r, &v);
                body.apogee_reached = true;
                body.chutes.resolve_after(parachutes, &body.rec);
                break FlightPhase::Canopy {
                    t,
                    y: [y[0], y[1], y[2], y[3], y[4], y[5]],
                };
            }
            Some(GROUND) => {
                body.rec.event("landing", t, &r, &v);
                break FlightPhase::Landed;
            }
            Some(k) => body.climbed(&climbing[k - CLIMBING].0, t)?,
            None => {}
        }
    };
    // The last row of free flight, at its end.
    let vehicle = body.vehicle.clone();
    record_row(body, &Ascent::of(m, &vehicle), t, &y, false);
    Ok(next)
}

/// Records the output row of the state (t, y) from the diagnostics of its derivative; `track` takes its
/// maxima too.
fn record_row(body: &mut Body, ascent: &Ascent, t: f64, y: &[f64; ASCENT_STATES], track: bool) {
    ascent.derivative(t, y, Some(&mut body.diag));
    let (r, v) = position_velocity(y);
    if track {
        body.rec.track_max(t, &body.diag, &v);
    }
    let s = body.rec.sample(
        t,
        Phase::Ascent,
        &r,
        &v,
        &body.diag,
        Some([y[6], y[7], y[8], y[9]]),
        [y[10], y[11], y[12]],
    );
    body.rec.samples.push(s);
}
