//! A body in flight: its models (the mission's vehicle, recovery and environment), the phase it is in with that
//! phase's state, its recovery sequence and its own recorder.

use std::ops::Deref;
use std::sync::Arc;

use nalgebra::Vector3;

use crate::deployment::Deployments;
use crate::dynamics::{Diagnostics, ASCENT_STATES, DESCENT_STATES};
use crate::mission::{Cue, Mission, Stage, Vehicle};
use crate::recorder::Recorder;
use crate::recovery::Parachute;

/// The phase a body is in, with the state the phase starts from.
#[derive(Debug, Clone, Copy)]
pub(crate) enum FlightPhase {
    /// On the pad at ignition, waiting for the thrust to exceed the weight along the rail.
    Pad,
    /// Sliding along the rail from liftoff.
    Rail { t_liftoff: f64 },
    /// Free 6-DOF flight from the given time and state.
    Free {
        t: f64,
        y: [f64; ASCENT_STATES],
        /// When the body left the rail (the ground is an event only after it).
        t_rail_exit: f64,
    },
    /// 3-DOF descent from the given time and state (under canopy once a parachute opens).
    Canopy { t: f64, y: [f64; DESCENT_STATES] },
    /// On the ground.
    Landed,
}

/// A body's vehicle: the mission's own, or one the flight made (its motors lit at times the flight decided).
#[derive(Debug, Clone)]
pub(crate) enum VehicleRef<'a> {
    Mission(&'a Vehicle),
    Flight(Arc<Vehicle>),
}

impl Deref for VehicleRef<'_> {
    type Target = Vehicle;
    fn deref(&self) -> &Vehicle {
        match self {
            VehicleRef::Mission(v) => v,
            VehicleRef::Flight(v) => v,
        }
    }
}

/// A body, the phase it is in, and what it has recorded.
#[derive(Clone)]
pub(crate) struct Body<'a> {
    /// The environment and options the body flies in.
    pub m: &'a Mission,
    /// The body's name: `main` for the top stage (and the stack it starts in), a stage's name for a spent stage.
    pub name: String,
    /// The body's vehicle now (the stack until its stages have gone).
    pub vehicle: VehicleRef<'a>,
    /// The body's recovery.
    pub parachutes: &'a [Parachute],
    /// The stages still attached below it, the next to separate first.
    pub stages: &'a [Stage],
    /// Bodies this one has released (spent stages), for the driver to fly.
    pub released: Vec<Body<'a>>,
    pub phase: FlightPhase,
    pub rec: Recorder<'a>,
    pub chutes: Deployments,
    /// The motors lit on a cue so far (stage, cue, ignition time), for every vehicle the body becomes.
    pub lit: Vec<(Option<String>, Cue, f64)>,
    /// The time the flight gave the next stage's separation cue, once it has come.
    pub separation_at: Option<f64>,
    pub apogee_reached: bool,
    /// The step size the last segment ended with (the next segment starts from it).
    pub h_next: f64,
    /// The diagnostics of the last evaluation recorded.
    pub diag: Diagnostics,
}

impl<'a> Body<'a> {
    /// The mission's rocket on the pad at ignition.
    pub(crate) fn on_the_pad(m: &'a Mission) -> Self {
        Body {
            m,
            name: "main".to_string(),
            vehicle: VehicleRef::Mission(&m.vehicle),
            parachutes: &m.parachutes,
            stages: &m.stages,
            released: Vec::new(),
            phase: FlightPhase::Pad,
            rec: Recorder::new(m),
            chutes: Deployments::new(&m.parachutes),
            lit: Vec::new(),
            separation_at: None,
            apogee_reached: false,
            h_next: 0.0,
            diag: blank_diagnostics(m),
        }
    }

    /// Records each stage's motor ignition and burnout in the vehicle once its time has come; returns whether
    /// one was recorded now (a parachute or a cue may count from it).
    pub(crate) fn motor_events_due(&mut self, t: f64, r: &Vector3<f64>, v: &Vector3<f64>) -> bool {
        let mut any = false;
        let vehicle = self.vehicle.clone();
        for (stage, ignition, burnout) in vehicle.motor_groups() {
            for (what, at) in [("ignition", ignition), ("burnout", burnout)] {
                if t < at - 1e-12 {
                    break;
                }
                let name = crate::mission::motor_event(stage, what);
                if self.rec.event_time(&name).is_none() {
                    // An ignition passed inside a step (never here: segments end there) is recorded at its time.
                    let at = if what == "ignition" { at.max(t) } else { t };
                    self.rec.event(&name, at, r, v);
                    any = true;
                }
            }
        }
        any
    }

    /// Whether every motor lit so far has burnt out by `t` (one waiting for its cue is not counted).
    pub(crate) fn burnt_out(&self, t: f64) -> bool {
        self.vehicle
            .mounts
            .iter()
            .filter(|m| m.ignition_s.is_finite())
            .all(|m| t >= m.burnout_s() - 1e-12)
    }

    /// The next motor ignition or burnout after `t` still to be recorded (segments end there), or infinity.
    pub(crate) fn next_motor_event(&self, t: f64) -> f64 {
        self.vehicle
            .motor_groups()
            .into_iter()
            .flat_map(|(_, ignition, burnout)| [ignition, burnout])
            .filter(|&at| at > t + 1e-12)
            .fold(f64::INFINITY, f64::min)
    }

    /// The first thrust-curve kink after t (segments end there, so that no step straddles a kink), or the next
    /// separation if it comes first.
    pub(crate) fn next_thrust_break(&self, t: f64) -> f64 {
        let separation = self.next_separation().unwrap_or(f64::INFINITY);
        self.vehicle
            .next_thrust_break(t)
            .min(if separation > t + 1e-9 {
                separation
            } else {
                f64::INFINITY
            })
    }

    /// Flight time of the next stage separation, if a stage is still attached and its time is known (before
    /// the flight, or since its cue came).
    pub(crate) fn next_separation(&self) -> Option<f64> {
        let stage = self.stages.first()?;
        match stage.separation_cue {
            None => Some(stage.separation_s),
            Some(_) => self.separation_at,
        }
    }

    /// Height above the pad of a world position \[m\].
    pub(crate) fn height_agl(&self, r: &Vector3<f64>) -> f64 {
        self.m.earth.local(r).height_m - self.m.site.elevation_m
    }
}

fn blank_diagnostics(m: &Mission) -> Diagnostics {
    let r = Vector3::zeros();
    Diagnostics {
        mass: m.vehicle.mass_state(0.0),
        local: m.earth.local(&r),
        air: m.atmosphere.at(m.site.elevation_m),
        thrust_n: 0.0,
        drag_n: 0.0,
        airspeed_mps: 0.0,
        mach: 0.0,
        alpha_rad: 0.0,
        dynamic_pressure_pa: 0.0,
        accel_world: Vector3::zeros(),
        cp_m: f64::NAN,
        static_margin_cal: f64::NAN,
    }
}
