//! Errors of a flight simulation.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum FlightError {
    #[error("integration failed during {phase} at t = {t:.4} s: {source}")]
    Integration {
        phase: &'static str,
        t: f64,
        source: apogee_numerics::NumericsError,
    },
    #[error("the rocket never leaves the pad: thrust never exceeds the weight component along the rail within {t_max} s")]
    NoLiftoff { t_max: f64 },
    #[error("the rocket never leaves the rail: it slid back to the foot of the rail at t = {t:.2} s, after rising {highest_m:.2} m of the {travel_m:.2} m to the rail's end, with its motor burnt out; it needs more thrust, less mass or a steeper rail")]
    SlidBack {
        t: f64,
        highest_m: f64,
        travel_m: f64,
    },
    #[error("the flight did not land within the maximum time of {max_time_s} s (last altitude above the pad {altitude_agl_m:.1} m); raise simulation.max_time")]
    MaxTime {
        max_time_s: f64,
        altitude_agl_m: f64,
    },
    #[error("the stage '{stage}' separates at t = {t:.3} s, while the rocket is still on the rail; separate it later (stages.separation)")]
    SeparationOnRail { stage: String, t: f64 },
    #[error("invalid mission: {0}")]
    Invalid(String),
}
