//! A body in flight: its models (the mission's vehicle, recovery and environment), the phase it is in with that
//! phase's state, its recovery sequence and its own recorder.

use nalgebra::Vector3;

use crate::deployment::Deployments;
use crate::dynamics::{Diagnostics, ASCENT_STATES, DESCENT_STATES};
use crate::mission::{Mission, Stage, Vehicle};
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

/// A body, the phase it is in, and what it has recorded.
#[derive(Clone)]
pub(crate) struct Body<'a> {
    /// The environment and options the body flies in.
    pub m: &'a Mission,
    /// The body's name: `main` for the top stage (and the stack it starts in), a stage's name for a spent stage.
    pub name: String,
    /// The body's vehicle now (the stack until its stages have gone).
    pub vehicle: &'a Vehicle,
    /// The body's recovery.
    pub parachutes: &'a [Parachute],
    /// The stages still attached below it, the next to separate first.
    pub stages: &'a [Stage],
    /// Bodies this one has released (spent stages), for the driver to fly.
    pub released: Vec<Body<'a>>,
    pub phase: FlightPhase,
    pub rec: Recorder<'a>,
    pub chutes: Deployments,
    pub burnout_done: bool,
    /// Whether the motor's ignition has been recorded.
    pub ignition_done: bool,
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
            vehicle: &m.vehicle,
            parachutes: &m.parachutes,
            stages: &m.stages,
            released: Vec::new(),
            phase: FlightPhase::Pad,
            rec: Recorder::new(m),
            chutes: Deployments::new(&m.parachutes),
            burnout_done: false,
            ignition_done: false,
            apogee_reached: false,
            h_next: 0.0,
            diag: blank_diagnostics(m),
        }
    }

    /// Flight time of the motor's burnout \[s\].
    pub(crate) fn burn_time(&self) -> f64 {
        self.vehicle.burnout_s()
    }

    /// Records burnout once its time has come; returns whether it was recorded now. An air-started motor's
    /// ignition is recorded here too when its time has come.
    pub(crate) fn burn_out_if_due(&mut self, t: f64, r: &Vector3<f64>, v: &Vector3<f64>) -> bool {
        if !self.ignition_done && t >= self.vehicle.ignition_s() - 1e-12 {
            self.ignition_done = true;
            let name = self.vehicle.motor_event("ignition");
            self.rec
                .event(&name, self.vehicle.ignition_s().max(t), r, v);
        }
        if self.burnout_done || t < self.burn_time() - 1e-12 {
            return false;
        }
        self.burnout_done = true;
        let name = self.vehicle.motor_event("burnout");
        self.rec.event(&name, t, r, v);
        true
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

    /// Flight time of the next stage separation, if a stage is still attached.
    pub(crate) fn next_separation(&self) -> Option<f64> {
        self.stages.first().map(|s| s.separation_s)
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
