//! The flight summary: the figures a team reports, with stable field names (summary.json).

use serde::Serialize;

use crate::error::FlightError;
use crate::mission::{Mission, Vehicle};
use crate::simulate::Maxima;
use crate::trajectory::EventRecord;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Apogee {
    pub time_s: f64,
    pub altitude_agl_m: f64,
    pub altitude_asl_m: f64,
    /// What a barometric altimeter zeroed on the pad reports at apogee: the difference of the standard
    /// atmosphere's geopotential pressure altitudes of the apogee and pad pressures (the altimeter formula
    /// of the U.S. Standard Atmosphere 1976, as flight computers use it).
    pub barometric_altitude_agl_m: f64,
    pub east_m: f64,
    pub north_m: f64,
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    /// Speed at apogee (horizontal, relative to the ground).
    pub speed_mps: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Liftoff {
    pub time_s: f64,
    /// Static margin at ignition (t = 0, Mach 0), calibres.
    pub static_margin_cal: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RailExit {
    /// Rail exit: the aft rail button leaves the rail (end of guidance).
    pub time_s: f64,
    pub speed_mps: f64,
    pub static_margin_cal: f64,
    /// The forward button leaves the rail's top (the definition RocketPy reports as rail exit).
    pub forward_button_time_s: f64,
    pub forward_button_speed_mps: f64,
    pub definition: &'static str,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Burnout {
    pub time_s: f64,
    pub altitude_agl_m: f64,
    pub speed_mps: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Max {
    pub speed_mps: f64,
    pub speed_time_s: f64,
    pub mach: f64,
    pub acceleration_mps2: f64,
    pub dynamic_pressure_pa: f64,
    pub note: &'static str,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Landing {
    pub time_s: f64,
    pub east_m: f64,
    pub north_m: f64,
    /// Horizontal distance from the pad.
    pub distance_m: f64,
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    pub speed_mps: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EventTime {
    pub name: String,
    pub time_s: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MotorInfo {
    pub name: String,
    pub classification: String,
    pub total_impulse_ns: f64,
    pub burn_time_s: f64,
    pub propellant_mass_kg: f64,
}

impl MotorInfo {
    /// The vehicle's motors: one motor as it is; several (a cluster, several mounts) as `3 x D12-5 + C6-0`,
    /// with their impulses and propellant summed and the main mount's burn time.
    pub fn of(vehicle: &Vehicle) -> Self {
        let motor = vehicle.motor();
        if let [m] = vehicle.mounts.as_slice() {
            if m.count == 1 {
                return MotorInfo {
                    name: motor.name().to_string(),
                    classification: motor.classification(),
                    total_impulse_ns: motor.total_impulse(),
                    burn_time_s: motor.burn_time(),
                    propellant_mass_kg: motor.initial_propellant_mass(),
                };
            }
        }
        let each = |f: &dyn Fn(&crate::mission::Mount) -> String| {
            vehicle
                .mounts
                .iter()
                .map(|m| match m.count {
                    1 => f(m),
                    n => format!("{n} x {}", f(m)),
                })
                .collect::<Vec<_>>()
                .join(" + ")
        };
        MotorInfo {
            name: each(&|m| m.motor.name().to_string()),
            classification: each(&|m| m.motor.classification()),
            total_impulse_ns: vehicle
                .mounts
                .iter()
                .map(|m| m.count as f64 * m.motor.total_impulse())
                .sum(),
            burn_time_s: motor.burn_time(),
            propellant_mass_kg: vehicle
                .mounts
                .iter()
                .map(|m| m.count as f64 * m.motor.initial_propellant_mass())
                .sum(),
        }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Summary {
    pub mission: String,
    pub apogee_version: &'static str,
    /// SHA-256 of the mission file's bytes (filled by the caller that read the file).
    pub mission_sha256: String,
    /// The mission file's path as given (filled by the caller that read the file).
    pub mission_file: String,
    pub apogee: Apogee,
    pub liftoff: Liftoff,
    pub rail_exit: RailExit,
    pub burnout: Burnout,
    pub max: Max,
    pub landing: Landing,
    pub motor: MotorInfo,
    pub events: Vec<EventTime>,
    /// The spent stages, in the order they separated (absent for a single-stage rocket).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub bodies: Vec<BodySummary>,
}

/// Where a body was at an event.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EventPoint {
    pub time_s: f64,
    pub altitude_agl_m: f64,
    pub speed_mps: f64,
}

/// A spent stage's flight, from its separation to its landing.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BodySummary {
    pub name: String,
    /// Its mass when it separated.
    pub mass_kg: f64,
    pub separation: EventPoint,
    /// Its highest point: its own apogee when it separated still climbing, else the separation.
    pub apogee: EventPoint,
    pub landing: Landing,
    pub events: Vec<EventTime>,
}

impl BodySummary {
    pub(crate) fn build(
        name: &str,
        vehicle: &Vehicle,
        events: &[EventRecord],
    ) -> Result<Self, FlightError> {
        let separation = find(events, "separation")?;
        let landing = find(events, "landing")?;
        let apogee = events
            .iter()
            .find(|e| e.name == "apogee")
            .unwrap_or(separation);
        let point = |e: &EventRecord| EventPoint {
            time_s: e.time_s,
            altitude_agl_m: e.altitude_agl_m,
            speed_mps: e.speed_mps,
        };
        Ok(BodySummary {
            name: name.to_string(),
            mass_kg: vehicle.mass_state(separation.time_s).mass_kg,
            separation: point(separation),
            apogee: point(apogee),
            landing: landing_of(landing),
            events: events
                .iter()
                .map(|e| EventTime {
                    name: e.name.clone(),
                    time_s: e.time_s,
                })
                .collect(),
        })
    }
}

fn landing_of(landing: &EventRecord) -> Landing {
    Landing {
        time_s: landing.time_s,
        east_m: landing.east_m,
        north_m: landing.north_m,
        distance_m: landing.east_m.hypot(landing.north_m),
        latitude_deg: landing.latitude_deg,
        longitude_deg: landing.longitude_deg,
        speed_mps: landing.speed_mps,
    }
}

fn find<'e>(events: &'e [EventRecord], name: &str) -> Result<&'e EventRecord, FlightError> {
    events
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| FlightError::Invalid(format!("the flight has no '{name}' event")))
}

/// Pressure altitude above the pad that a standard barometric altimeter zeroed on the pad reports at the
/// geometric altitude `altitude_asl_m` (in the mission's atmosphere).
pub fn barometric_agl(m: &Mission, altitude_asl_m: f64) -> f64 {
    use apogee_environment::atmosphere::ussa1976::geopotential_from_geometric;
    let std = apogee_environment::StandardAtmosphere;
    let h = |p: f64| {
        std.pressure_altitude(p)
            .map(geopotential_from_geometric)
            .unwrap_or(f64::NAN)
    };
    let p_pad = m.atmosphere.at(m.site.elevation_m).pressure_pa;
    let p_apo = m.atmosphere.at(altitude_asl_m).pressure_pa;
    h(p_apo) - h(p_pad)
}

impl Summary {
    /// The summary of the main body, whose vehicle at the end of its flight is `vehicle` (the top stage).
    pub(crate) fn build(
        m: &Mission,
        vehicle: &Vehicle,
        events: &[EventRecord],
        max: &Maxima,
    ) -> Result<Self, FlightError> {
        let liftoff = find(events, "liftoff")?;
        let rail = find(events, "rail_exit")?;
        let fwd = find(events, "rail_exit_forward_button")?;
        let landing = find(events, "landing")?;
        let apogee = events
            .iter()
            .find(|e| e.name == "apogee")
            .unwrap_or(landing);
        let burnout = events.iter().find(|e| e.name == "burnout");
        // The events' own positions, located exactly in time (not the nearest output row).
        let geo = |e: &EventRecord| (e.latitude_deg, e.longitude_deg);
        let (alat, alon) = geo(apogee);
        Ok(Summary {
            mission: m.name.clone(),
            apogee_version: env!("CARGO_PKG_VERSION"),
            mission_sha256: String::new(),
            mission_file: String::new(),
            apogee: Apogee {
                time_s: apogee.time_s,
                altitude_agl_m: apogee.altitude_agl_m,
                altitude_asl_m: apogee.altitude_agl_m + m.site.elevation_m,
                barometric_altitude_agl_m: barometric_agl(m, apogee.altitude_agl_m + m.site.elevation_m),
                east_m: apogee.east_m,
                north_m: apogee.north_m,
                latitude_deg: alat,
                longitude_deg: alon,
                speed_mps: apogee.speed_mps,
            },
            liftoff: Liftoff { time_s: liftoff.time_s, static_margin_cal: m.vehicle.static_margin(0.0, 0.0) },
            rail_exit: RailExit {
                time_s: rail.time_s,
                speed_mps: rail.speed_mps,
                static_margin_cal: m.vehicle.static_margin(rail.time_s, rail.mach),
                forward_button_time_s: fwd.time_s,
                forward_button_speed_mps: fwd.speed_mps,
                definition: "rail exit is when the aft button leaves the rail; forward_button_* is when the forward button leaves the rail's top",
            },
            burnout: match burnout {
                Some(b) => Burnout { time_s: b.time_s, altitude_agl_m: b.altitude_agl_m, speed_mps: b.speed_mps },
                None => Burnout { time_s: vehicle.burnout_s(), altitude_agl_m: f64::NAN, speed_mps: f64::NAN },
            },
            max: Max {
                speed_mps: max.speed_mps,
                speed_time_s: max.speed_time_s,
                mach: max.mach,
                acceleration_mps2: max.acceleration_mps2,
                dynamic_pressure_pa: max.dynamic_pressure_pa,
                note: "maxima from liftoff to apogee, over every integrator step and output sample",
            },
            landing: landing_of(landing),
            motor: MotorInfo::of(vehicle),
            events: events.iter().map(|e| EventTime { name: e.name.clone(), time_s: e.time_s }).collect(),
            bodies: Vec::new(),
        })
    }
}
