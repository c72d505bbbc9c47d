//! Stage separation: a body leaves its bottom stage behind as a body of its own.
//!
//! At the separation time the stack's mass is shared out exactly (the stage's vehicle and the one above it
//! were built so that their masses and first moments add up to the stack's: `mission` builds them from the same
//! parts). Each body starts at its own centre of mass, on the stack's axis, with the velocity of that point of the
//! rigid stack, v + w x d (the kinematics of a rigid body, e.g. Meriam & Kraige, Engineering Mechanics: Dynamics,
//! sec. 5/4): because the centres of mass of the parts average to the stack's, their linear momenta add up to
//! the stack's. The body flying on keeps the stack's attitude and rate; the spent stage flies on as a point mass
//! (3-DOF) with its own drag and recovery, the model in which apogee flies every descent.
//!
//! A set of N parallel boosters leaves as N bodies, each at its own centre of mass on the ring of radius R about
//! the stack's axis (at roll angles 2 pi k / N from the body y axis); their offsets sum to zero, so the momenta
//! still add up to the stack's.

use nalgebra::Vector3;

use std::sync::Arc;

use crate::body::{Body, FlightPhase, VehicleRef};
use crate::deployment::Deployments;
use crate::dynamics::rotation;
use crate::error::FlightError;
use crate::mission::Stage;
use crate::recorder::Recorder;

/// The positions and velocities of the bodies a separation makes.
#[derive(Debug, Clone)]
pub struct Parts {
    /// The body flying on: its centre of mass and velocity.
    pub upper: (Vector3<f64>, Vector3<f64>),
    /// The spent stage, or each of a set of boosters.
    pub spent: Vec<(Vector3<f64>, Vector3<f64>)>,
}

/// Where the two bodies of a separation at flight time `t` start, from the stack's centre of mass `r`, velocity
/// `v`, and (for a 6-DOF state) the body-to-world quaternion and body rates; a point-mass state separates in
/// place.
pub fn split(
    stack: &crate::mission::Vehicle,
    stage: &Stage,
    t: f64,
    r: Vector3<f64>,
    v: Vector3<f64>,
    attitude: Option<([f64; 4], [f64; 3])>,
) -> Parts {
    let n = stage.spent_count.max(1) as usize;
    let Some((q, w)) = attitude else {
        return Parts {
            upper: (r, v),
            spent: vec![(r, v); n],
        };
    };
    let mut y = [0.0; crate::dynamics::ASCENT_STATES];
    y[6..10].copy_from_slice(&q);
    let rot = rotation(&y);
    let axis = rot * Vector3::x();
    let w_world = rot * Vector3::new(w[0], w[1], w[2]);
    let cg = stack.mass_state(t).cg_m;
    // Airframe positions grow toward the tail, body x toward the nose.
    let d_upper = axis * (cg - stage.upper.mass_state(t).cg_m);
    let d_spent = axis * (cg - (stage.spent_offset_m + stage.spent.mass_state(t).cg_m));
    let spent = (0..n)
        .map(|k| {
            let phi = std::f64::consts::TAU * k as f64 / n as f64;
            let radial = rot * Vector3::new(0.0, phi.cos(), phi.sin()) * stage.spent_radius_m;
            let d = d_spent + radial;
            (r + d, v + w_world.cross(&d))
        })
        .collect();
    Parts {
        upper: (r + d_upper, v + w_world.cross(&d_upper)),
        spent,
    }
}

impl<'a> Body<'a> {
    /// Whether the next stage's separation has come by `t`.
    pub(crate) fn separation_due(&self, t: f64) -> bool {
        self.next_separation().is_some_and(|ts| ts <= t + 1e-9)
    }

    /// Separates the next stage at `t`: the body flies on as the vehicle above it, from the returned position
    /// and velocity; the spent stage is added to the bodies this one released. The motors lit on cues so far
    /// keep their times in both.
    pub(crate) fn separate(
        &mut self,
        t: f64,
        r: Vector3<f64>,
        v: Vector3<f64>,
        attitude: Option<([f64; 4], [f64; 3])>,
    ) -> Result<(Vector3<f64>, Vector3<f64>), FlightError> {
        let stages: &'a [Stage] = self.stages;
        let stage = &stages[0];
        let parts = split(&self.vehicle, stage, t, r, v, attitude);
        let (ru, vu) = parts.upper;
        self.rec
            .event(&format!("{}_separation", stage.name), t, &ru, &vu);
        let spent_vehicle = match stage.spent.with_ignitions(&self.lit)? {
            Some(v) => VehicleRef::Flight(Arc::new(v)),
            None => VehicleRef::Mission(&stage.spent),
        };
        // The stage's motor events so far are its own history too (its recovery may count from its burnout).
        let own = [
            stage.spent.motor_event("ignition"),
            stage.spent.motor_event("burnout"),
        ];
        for (name, (rs, vs)) in stage.body_names().into_iter().zip(parts.spent) {
            let mut spent = Body {
                m: self.m,
                name,
                vehicle: spent_vehicle.clone(),
                parachutes: &stage.spent_parachutes,
                stages: &[],
                released: Vec::new(),
                phase: FlightPhase::Canopy {
                    t,
                    y: [rs.x, rs.y, rs.z, vs.x, vs.y, vs.z],
                },
                rec: Recorder::new(self.m),
                chutes: Deployments::new(&stage.spent_parachutes),
                lit: self.lit.clone(),
                separation_at: None,
                apogee_reached: self.apogee_reached,
                h_next: 0.0,
                diag: self.diag,
            };
            spent.rec.events.extend(
                self.rec
                    .events
                    .iter()
                    .filter(|e| own.contains(&e.name))
                    .cloned(),
            );
            spent.rec.event("separation", t, &rs, &vs);
            self.released.push(spent);
        }
        self.vehicle = VehicleRef::Mission(&stage.upper);
        self.apply_ignitions()?;
        self.stages = &stages[1..];
        self.separation_at = None;
        // The motor above lights at its own time (recorded when it comes, see `motor_events_due`); a cue counting
        // from this separation is scheduled now.
        self.resolve_cues(t)?;
        Ok((ru, vu))
    }
}
