//! What a flight produces: the events, the resampled trajectory and the summary.

use serde::Serialize;

use crate::summary::{BodySummary, Summary};

/// An event located in time by root finding on the integrator's dense output (or a scheduled time).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EventRecord {
    pub name: String,
    pub time_s: f64,
    pub altitude_agl_m: f64,
    pub east_m: f64,
    pub north_m: f64,
    /// Geodetic position of the event (WGS84), degrees.
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    pub speed_mps: f64,
    /// Mach number of the air-relative speed at the event (the mean wind, turbulence and wind noise removed).
    pub mach: f64,
}

/// Flight phase of a trajectory sample.
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    Pad,
    Rail,
    Ascent,
    Descent,
}

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Phase::Pad => "pad",
            Phase::Rail => "rail",
            Phase::Ascent => "ascent",
            Phase::Descent => "descent",
        }
    }
}

/// One row of the trajectory. Positions in the pad's East-North-Up frame; velocities relative to the ground in
/// the same axes; attitude quaternion body -> local ENU at the pad (w, x, y, z); body rates in body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    pub phase: Phase,
    pub east_m: f64,
    pub north_m: f64,
    pub up_m: f64,
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    pub altitude_asl_m: f64,
    pub altitude_agl_m: f64,
    pub vel_east_mps: f64,
    pub vel_north_mps: f64,
    pub vel_up_mps: f64,
    pub speed_mps: f64,
    pub airspeed_mps: f64,
    pub mach: f64,
    pub angle_of_attack_deg: f64,
    pub dynamic_pressure_pa: f64,
    pub acceleration_mps2: f64,
    pub thrust_n: f64,
    pub drag_n: f64,
    pub mass_kg: f64,
    pub cg_m: f64,
    pub cp_m: f64,
    pub static_margin_cal: f64,
    pub quaternion: [f64; 4],
    pub body_rates_radps: [f64; 3],
}

/// Integrator work, for benchmarking and diagnosis.
#[derive(Debug, Clone, Copy, Default, Serialize, PartialEq)]
pub struct SolverStats {
    pub steps: usize,
    pub rejected: usize,
    pub evaluations: usize,
    /// With a fixed step: the largest local error estimate of a step, in units of the tolerances of an adaptive
    /// run (`apogee_numerics::ode::FIXED_STEP_CHECK_RTOL`); above 1 the step is too coarse for the flight.
    /// Zero with an adaptive step.
    pub fixed_step_error: f64,
}

impl SolverStats {
    /// Adds another body's work.
    pub fn add(&mut self, other: &SolverStats) {
        self.steps += other.steps;
        self.rejected += other.rejected;
        self.evaluations += other.evaluations;
        self.fixed_step_error = self.fixed_step_error.max(other.fixed_step_error);
    }
}

/// A flown mission: the main body's record (the top stage, and the stack it starts in), and the spent stages'.
#[derive(Debug, Clone)]
pub struct Flight {
    pub events: Vec<EventRecord>,
    pub trajectory: Vec<Sample>,
    pub summary: Summary,
    /// The solver's work over every body.
    pub stats: SolverStats,
    /// The spent stages, in the order they separated (empty for a single-stage rocket).
    pub bodies: Vec<BodyFlight>,
}

/// A spent stage's flight from its separation to its landing.
#[derive(Debug, Clone)]
pub struct BodyFlight {
    pub name: String,
    pub events: Vec<EventRecord>,
    pub trajectory: Vec<Sample>,
    pub summary: BodySummary,
}

impl Flight {
    pub fn event(&self, name: &str) -> Option<&EventRecord> {
        self.events.iter().find(|e| e.name == name)
    }
}
