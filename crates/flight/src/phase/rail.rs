//! The rail: one degree of freedom along the rail, the travel s of the nozzle exit from the foot of the rail and
//! its rate. The forces are the full 6-DOF ones projected on the rail (the rail carries the normal forces and
//! prevents rotation). The phase ends when the aft button leaves the rail; burnout on the rail ends a segment.

use apogee_numerics::Direction;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use super::integration_error;
use crate::body::{Body, FlightPhase};
use crate::dynamics::{Ascent, Diagnostics, ASCENT_STATES};
use crate::error::FlightError;
use crate::mission::{Mission, Vehicle};
use crate::segment::{advance, no_step_tap, Equations};
use crate::trajectory::{Phase, Sample};

/// Event functions of the rail: the next button's exit, and the return to the foot of the rail.
const EXIT: usize = 0;
const FOOT: usize = 1;

/// The rail's geometry and the rocket on it.
pub(crate) struct Guide<'a> {
    vehicle: &'a Vehicle,
    ascent: Ascent<'a>,
    /// The rail's direction in world axes.
    u: Vector3<f64>,
    /// The nozzle exit's position aft of the tip \[m\].
    x_nozzle: f64,
    /// The attitude on the rail (body -> world, w x y z).
    q_rail: [f64; 4],
    /// Rail travel at which the forward and aft buttons leave the rail \[m\].
    pub s_forward_exit: f64,
    pub s_exit: f64,
}

impl<'a> Guide<'a> {
    pub(crate) fn new(m: &'a Mission, vehicle: &'a Vehicle) -> Self {
        let x_nozzle = vehicle.aft_nozzle_m();
        Guide {
            vehicle,
            ascent: Ascent::of(m, vehicle),
            u: m.earth.world_from_pad_enu(&rail_direction_enu(m)),
            x_nozzle,
            q_rail: rail_attitude(m),
            s_forward_exit: (m.rail.length_m - (x_nozzle - m.rail.buttons_m[0])).max(0.0),
            s_exit: (m.rail.length_m - (x_nozzle - m.rail.buttons_m[1])).max(0.0),
        }
    }

    /// Position of the centre of mass for rail travel s (the nozzle exit starts at the foot of the rail).
    pub(crate) fn cg_position(&self, t: f64, s: f64) -> Vector3<f64> {
        self.u * (s + self.x_nozzle - self.vehicle.mass_state(t).cg_m)
    }

    /// Velocity for the rate of travel sd.
    pub(crate) fn velocity(&self, sd: f64) -> Vector3<f64> {
        self.u * sd
    }

    /// The 6-DOF state on the rail.
    pub(crate) fn full_state(&self, t: f64, s: f64, sd: f64) -> [f64; ASCENT_STATES] {
        let r = self.cg_position(t, s);
        let v = self.velocity(sd);
        let q = self.q_rail;
        [
            r.x, r.y, r.z, v.x, v.y, v.z, q[0], q[1], q[2], q[3], 0.0, 0.0, 0.0,
        ]
    }

    /// Acceleration along the rail.
    pub(crate) fn acceleration(&self, t: f64, s: f64, sd: f64) -> f64 {
        let y = self.full_state(t, s, sd);
        let dy = self.ascent.derivative(t, &y, None);
        Vector3::new(dy[3], dy[4], dy[5]).dot(&self.u)
    }

    /// Acceleration along the rail, zero while the rocket is held on the pad (until the thrust exceeds the
    /// weight component along the rail).
    fn held_acceleration(&self, t: f64, y: &[f64; 2]) -> f64 {
        let a = self.acceleration(t, y[0], y[1]);
        if y[0] <= 0.0 && y[1] <= 0.0 && a <= 0.0 {
            0.0
        } else {
            a
        }
    }

    fn rhs(&self, t: f64, y: &[f64; 2]) -> [f64; 2] {
        let a = self.acceleration(t, y[0], y[1]);
        if y[0] <= 0.0 && y[1] <= 0.0 && a <= 0.0 {
            [0.0, 0.0]
        } else {
            [y[1], a]
        }
    }

    /// The output row at travel y = (s, sd), with the diagnostics it was made from.
    pub(crate) fn record(
        &self,
        body: &mut Body,
        t: f64,
        y: &[f64; 2],
    ) -> (Sample, Diagnostics, Vector3<f64>) {
        let fs = self.full_state(t, y[0], y[1]);
        self.ascent.derivative(t, &fs, Some(&mut body.diag));
        let mut dd = body.diag;
        dd.accel_world = self.u * self.held_acceleration(t, y);
        let r = Vector3::new(fs[0], fs[1], fs[2]);
        let v = Vector3::new(fs[3], fs[4], fs[5]);
        let phase = if y[1] > 0.0 { Phase::Rail } else { Phase::Pad };
        let s = body.rec.sample(
            t,
            phase,
            &r,
            &v,
            &dd,
            Some([fs[6], fs[7], fs[8], fs[9]]),
            [0.0; 3],
        );
        (s, dd, v)
    }
}

/// Slides the body along the rail from liftoff until the aft button leaves it.
pub(crate) fn run(body: &mut Body, t_liftoff: f64) -> Result<FlightPhase, FlightError> {
    let m = body.m;
    let mut vehicle = body.vehicle.clone();
    let mut guide = Guide::new(m, &vehicle);
    let parachutes = body.parachutes;
    let mut t = t_liftoff;
    let mut y = [0.0f64, 0.0];
    let mut highest = 0.0f64;
    let mut pending: Vec<(&str, f64)> = vec![
        ("rail_exit_forward_button", guide.s_forward_exit),
        ("rail_exit", guide.s_exit),
    ];
    pending.retain(|(_, s)| *s > 0.0);
    if pending.is_empty() {
        // A rail shorter than the distance from the nozzle to the buttons: off the rail at liftoff.
        let r = guide.cg_position(t, 0.0);
        body.rec
            .event("rail_exit_forward_button", t, &r, &Vector3::zeros());
        body.rec.event("rail_exit", t, &r, &Vector3::zeros());
    }
    while let Some(&(name, s_target)) = pending.first() {
        if body.separation_due(t) {
            return Err(FlightError::SeparationOnRail {
                stage: body.stages[0].name.clone(),
                t,
            });
        }
        if y[0] >= s_target {
            body.rec
                .event(name, t, &guide.cg_position(t, y[0]), &guide.velocity(y[1]));
            pending.remove(0);
            continue;
        }
        let t_end = body
            .next_motor_event(t)
            .min(m.options.max_time_s)
            .min(body.next_thrust_break(t))
            .min(body.chutes.next_trigger(f64::INFINITY));
        let stretch = advance(
            &m.options.solver,
            body.h_next,
            Equations {
                rhs: |tt, yy: &[f64; 2]| guide.rhs(tt, yy),
                events: |_t, yy: &[f64; 2], g: &mut [f64]| {
                    g[EXIT] = yy[0] - s_target;
                    g[FOOT] = yy[0];
                },
                project: |_y: &mut [f64; 2]| {},
            },
            t,
            y,
            t_end,
            &[Direction::Rising, Direction::Falling],
            &mut body.rec.grid,
            no_step_tap,
        )
        .map_err(integration_error("rail", t))?;
        body.rec.add_stats(&stretch.out);
        for (ts, ys) in stretch.samples {
            let (s, dd, v) = guide.record(body, ts, &ys);
            body.rec.track_max(ts, &dd, &v);
            body.rec.samples.push(s);
        }
        let out = stretch.out;
        t = out.t;
        y = out.y;
        body.h_next = out.h_next;
        highest = highest.max(
            stretch
                .step_ends
                .iter()
                .map(|(_, ys)| ys[0])
                .fold(y[0], f64::max),
        );
        let (r, v) = (guide.cg_position(t, y[0]), guide.velocity(y[1]));
        let slid_back = || FlightError::SlidBack {
            t,
            highest_m: highest,
            travel_m: guide.s_exit,
        };
        if out.event == Some(FOOT) {
            // Back at the foot of the rail: held there while the motor burns, for good once it has burnt out.
            y = [0.0, 0.0];
            if body.burnt_out(t) {
                return Err(slid_back());
            }
        } else if out.event == Some(EXIT) {
            body.rec.event(name, t, &r, &v);
            pending.remove(0);
        } else {
            let burnt_out_now = body.motor_events_due(t, &r, &v);
            if body.burnt_out(t) && y[0] <= 0.0 && y[1] <= 0.0 {
                return Err(slid_back());
            }
            if !burnt_out_now && t >= m.options.max_time_s - 1e-12 {
                return Err(FlightError::MaxTime {
                    max_time_s: m.options.max_time_s,
                    altitude_agl_m: 0.0,
                });
            }
        }
        // A trigger delayed from liftoff (or from an event on the rail) may come due on the rail, and a motor
        // may be lit on a cue there (the rocket on the rail is then the vehicle with it).
        body.chutes.resolve_after(parachutes, &body.rec);
        body.chutes
            .record_due_triggers(parachutes, &mut body.rec, t, &r, &v);
        body.resolve_cues(t)?;
        if !std::ptr::eq(&*vehicle, &*body.vehicle) {
            vehicle = body.vehicle.clone();
            guide = Guide::new(m, &vehicle);
        }
    }
    body.chutes.resolve_after(parachutes, &body.rec);
    Ok(FlightPhase::Free {
        t,
        y: guide.full_state(t, y[0], y[1]),
        t_rail_exit: t,
    })
}

/// Unit vector of the rail's launch direction in the pad's ENU frame.
fn rail_direction_enu(m: &Mission) -> Vector3<f64> {
    let el = m.rail.elevation_deg.to_radians();
    let az = m.rail.azimuth_deg.to_radians();
    Vector3::new(el.cos() * az.sin(), el.cos() * az.cos(), el.sin())
}

/// Attitude on the rail: body x along the rail, body y horizontal (to the left of the heading), body z completes
/// the right-handed frame. Returned as a body -> world quaternion (w, x, y, z).
fn rail_attitude(m: &Mission) -> [f64; 4] {
    let x = rail_direction_enu(m);
    let az = m.rail.azimuth_deg.to_radians();
    let y = Vector3::new(-az.cos(), az.sin(), 0.0);
    let z = x.cross(&y);
    let cols = [
        m.earth.world_from_pad_enu(&x),
        m.earth.world_from_pad_enu(&y),
        m.earth.world_from_pad_enu(&z),
    ];
    let rot = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&cols));
    let q = UnitQuaternion::from_rotation_matrix(&rot);
    [q.w, q.i, q.j, q.k]
}
