//! Cues: motor ignitions and stage separations whose time the flight decides (an altitude climbed through, an
//! event such as apogee or another motor's ignition or burnout, plus a delay). A cue, once it has come, fixes a
//! time; from then on the ignition or separation is scheduled like one known before the flight.

use std::sync::Arc;

use nalgebra::Vector3;

use crate::body::{Body, VehicleRef};
use crate::error::FlightError;
use crate::mission::Cue;

/// What a climbing cue acts on.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum CueTarget {
    /// The mounts of a stage waiting for this cue.
    Ignition { stage: Option<String>, cue: Cue },
    /// The next stage's separation.
    Separation,
}

impl Body<'_> {
    /// The cues waiting for a height above the pad to be climbed through (they are located as events of free
    /// flight): what each acts on and its height.
    pub(crate) fn climbing_cues(&self) -> Vec<(CueTarget, f64)> {
        let mut out: Vec<(CueTarget, f64)> = Vec::new();
        for m in self
            .vehicle
            .mounts
            .iter()
            .filter(|m| !m.ignition_s.is_finite())
        {
            if let Some(cue @ Cue::Climbing { height_agl_m, .. }) = &m.cue {
                let target = CueTarget::Ignition {
                    stage: m.stage.clone(),
                    cue: cue.clone(),
                };
                if !out.iter().any(|(t, _)| *t == target) {
                    out.push((target, *height_agl_m));
                }
            }
        }
        if let (Some(stage), None) = (self.stages.first(), self.separation_at) {
            if let Some(Cue::Climbing { height_agl_m, .. }) = stage.separation_cue {
                out.push((CueTarget::Separation, height_agl_m));
            }
        }
        out
    }

    /// The climbing cue `target` has come at `t`: its ignition or separation is scheduled.
    pub(crate) fn climbed(&mut self, target: &CueTarget, t: f64) -> Result<(), FlightError> {
        match target {
            CueTarget::Ignition { stage, cue } => {
                let Cue::Climbing { delay_s, .. } = cue else {
                    return Ok(());
                };
                self.lit.push((stage.clone(), cue.clone(), t + delay_s));
                self.apply_ignitions()
            }
            CueTarget::Separation => {
                if let Some(Cue::Climbing { delay_s, .. }) = self.stages[0].separation_cue {
                    self.separation_at = Some(t + delay_s);
                }
                Ok(())
            }
        }
    }

    /// Climbing cues already passed at `t` (a height below the body's when free flight starts) come now.
    pub(crate) fn climbed_already(&mut self, t: f64, r: &Vector3<f64>) -> Result<(), FlightError> {
        let height = self.height_agl(r);
        for (target, h) in self.climbing_cues() {
            if height >= h {
                self.climbed(&target, t)?;
            }
        }
        Ok(())
    }

    /// Schedules the cues of the form "a delay after an event" whose event has been recorded by `t`.
    pub(crate) fn resolve_cues(&mut self, t: f64) -> Result<(), FlightError> {
        let mut changed = false;
        for m in self
            .vehicle
            .mounts
            .iter()
            .filter(|m| !m.ignition_s.is_finite())
        {
            let Some(cue @ Cue::After { event, delay_s }) = &m.cue else {
                continue;
            };
            if self.lit.iter().any(|(s, c, _)| *s == m.stage && c == cue) {
                continue;
            }
            if let Some(te) = self.rec.event_time(event) {
                self.lit
                    .push((m.stage.clone(), cue.clone(), (te + delay_s).max(t)));
                changed = true;
            }
        }
        if changed {
            self.apply_ignitions()?;
        }
        if let (Some(stage), None) = (self.stages.first(), self.separation_at) {
            if let Some(Cue::After { event, delay_s }) = &stage.separation_cue {
                if let Some(te) = self.rec.event_time(event) {
                    self.separation_at = Some((te + delay_s).max(t));
                }
            }
        }
        Ok(())
    }

    /// The body's vehicle with the motors lit on cues so far.
    pub(crate) fn apply_ignitions(&mut self) -> Result<(), FlightError> {
        if let Some(v) = self.vehicle.with_ignitions(&self.lit)? {
            self.vehicle = VehicleRef::Flight(Arc::new(v));
        }
        Ok(())
    }
}
