//! A mission built into models, ready to fly: site, environment, rail, vehicle, recovery and options.

use std::sync::Arc;

use apogee_aero::AeroTable;
use apogee_environment::{Atmosphere, DrydenField, Earth, Wind};
use apogee_numerics::Solver;
use apogee_propulsion::MotorCurve;

use crate::recovery::Parachute;

/// The launch site.
#[derive(Debug, Clone)]
pub struct Site {
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    /// Pad elevation above mean sea level.
    pub elevation_m: f64,
    /// Launch date and time as written in the mission (ISO 8601), if given.
    pub launch_time: Option<String>,
}

/// The launch rail. The rocket starts with its nozzle exit at the foot of the rail.
#[derive(Debug, Clone)]
pub struct Rail {
    pub length_m: f64,
    /// Angle of the rail above the horizon.
    pub elevation_deg: f64,
    /// Heading of the rail's direction of launch, clockwise from north.
    pub azimuth_deg: f64,
    /// The rail buttons' positions from the nose tip, [forward, aft].
    pub buttons_m: [f64; 2],
}

/// Aerodynamics of the airframe: one table over Mach and angle of attack, whatever its source (estimated from
/// the geometry, a drag curve, a RASAero II export), shared between the flights of a Monte Carlo run.
#[derive(Debug, Clone)]
pub struct Aerodynamics {
    pub table: Arc<AeroTable>,
    pub reference_area_m2: f64,
    pub reference_diameter_m: f64,
    /// Factor on the axial (drag) force of the airframe, 1 for the table as it is.
    pub drag_scale: f64,
}

impl Aerodynamics {
    /// A table shared with other missions; the reference area and diameter are the table's.
    pub fn from_shared(table: Arc<AeroTable>) -> Self {
        Aerodynamics {
            reference_area_m2: table.reference_area_m2(),
            reference_diameter_m: table.reference_diameter_m(),
            drag_scale: 1.0,
            table,
        }
    }

    /// Wrap a table; the reference area and diameter are the table's.
    pub fn new(table: AeroTable) -> Self {
        Aerodynamics {
            reference_area_m2: table.reference_area_m2(),
            reference_diameter_m: table.reference_diameter_m(),
            drag_scale: 1.0,
            table: Arc::new(table),
        }
    }
}

/// A motor mount: `count` identical motors, on the axis (one) or evenly spaced on a ring (a cluster), all lit at
/// one time.
#[derive(Debug, Clone)]
pub struct Mount {
    /// One motor of the mount.
    pub motor: MotorCurve,
    /// Nozzle exit position from the nose tip.
    pub position_m: f64,
    /// Motors in the mount, identical (at least 1).
    pub count: u32,
    /// Radius of the ring their axes sit on (0 for one motor on the axis).
    pub radius_m: f64,
    /// Flight time of the motors' ignition \[s\]: 0 for motors lit on the pad, later for an air-start. Before
    /// it they are full and give no thrust.
    pub ignition_s: f64,
    /// Factor on the thrust curve at the same propellant mass and burn time (a specific-impulse error); 1 by
    /// default.
    pub thrust_scale: f64,
    /// The stage whose motor this is: its events are `<stage>_ignition` and `<stage>_burnout`; `None` for the
    /// top stage's (`ignition`, `burnout`).
    pub stage: Option<String>,
    /// What lights the mount when its time is not known before the flight (an altitude, or an event whose time
    /// the flight decides). `ignition_s` is infinite until the cue comes.
    pub cue: Option<Cue>,
    /// The motors of the mount that fail to light (0-based; motor k sits at roll angle 2 pi k / count from the
    /// body y axis toward z): they stay full, give no thrust, and the thrust of the others, off the axis, has a
    /// moment about the centre of mass. Sorted, each below `count`; empty when every motor lights.
    pub unlit: Vec<u32>,
}

/// A cue whose time the flight decides: what lights a motor or separates a stage when that time is not known
/// before the flight.
#[derive(Debug, Clone, PartialEq)]
pub enum Cue {
    /// `delay_s` after the body climbs through this height above the pad.
    Climbing { height_agl_m: f64, delay_s: f64 },
    /// `delay_s` after an event of the body's flight (`apogee`, `<stage>_separation`, `<stage>_burnout`,
    /// `ignition`, ...).
    After { event: String, delay_s: f64 },
}

impl Mount {
    /// One motor on the axis, lit on the pad.
    pub fn single(motor: MotorCurve, position_m: f64) -> Self {
        Mount {
            motor,
            position_m,
            count: 1,
            radius_m: 0.0,
            ignition_s: 0.0,
            thrust_scale: 1.0,
            stage: None,
            cue: None,
            unlit: Vec::new(),
        }
    }

    /// Flight time of the mount's burnout \[s\].
    pub fn burnout_s(&self) -> f64 {
        self.ignition_s + self.motor.burn_time()
    }

    /// Whether the mount burns at flight time `t` (one of its motors at least lights).
    pub fn burning(&self, t: f64) -> bool {
        t >= self.ignition_s && t < self.burnout_s() && self.lit_count() > 0
    }

    /// How many of the mount's motors light.
    #[inline]
    pub fn lit_count(&self) -> u32 {
        self.count - self.unlit.len() as u32
    }
}

/// The rocket: dry airframe, motors and aerodynamics.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// Airframe without motor: mass, centre of mass from the nose tip, inertias about its centre of mass.
    pub dry_mass_kg: f64,
    pub dry_cg_m: f64,
    pub dry_inertia_axial_kgm2: f64,
    pub dry_inertia_transverse_kgm2: f64,
    /// The motor mounts (at least one); the first is the main one (its motor names the vehicle's in summaries).
    pub mounts: Vec<Mount>,
    pub aero: Aerodynamics,
    /// Derived from the fields above by [`Vehicle::new`] (again by [`Vehicle::ignited_at`]).
    pub inertia_history: crate::mass::InertiaHistory,
}

impl Vehicle {
    /// Assemble a vehicle with one motor on its axis, lit on the pad, and tabulate its inertia history.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        dry_mass_kg: f64,
        dry_cg_m: f64,
        dry_inertia_axial_kgm2: f64,
        dry_inertia_transverse_kgm2: f64,
        motor: MotorCurve,
        motor_position_m: f64,
        aero: Aerodynamics,
    ) -> Result<Self, crate::error::FlightError> {
        Self::with_mounts(
            dry_mass_kg,
            dry_cg_m,
            dry_inertia_axial_kgm2,
            dry_inertia_transverse_kgm2,
            vec![Mount::single(motor, motor_position_m)],
            aero,
        )
    }

    /// Assemble a vehicle with its motor mounts and tabulate its inertia history.
    pub fn with_mounts(
        dry_mass_kg: f64,
        dry_cg_m: f64,
        dry_inertia_axial_kgm2: f64,
        dry_inertia_transverse_kgm2: f64,
        mounts: Vec<Mount>,
        aero: Aerodynamics,
    ) -> Result<Self, crate::error::FlightError> {
        if mounts.is_empty() || mounts.iter().any(|m| m.count == 0) {
            return Err(crate::error::FlightError::Invalid(
                "a vehicle needs at least one motor".into(),
            ));
        }
        let mut v = Vehicle {
            dry_mass_kg,
            dry_cg_m,
            dry_inertia_axial_kgm2,
            dry_inertia_transverse_kgm2,
            mounts,
            aero,
            inertia_history: crate::mass::InertiaHistory::placeholder(),
        };
        v.inertia_history = crate::mass::InertiaHistory::new(&v)?;
        Ok(v)
    }

    /// The main mount's motor.
    pub fn motor(&self) -> &MotorCurve {
        &self.mounts[0].motor
    }

    /// The main mount's nozzle exit from the nose tip.
    pub fn motor_position_m(&self) -> f64 {
        self.mounts[0].position_m
    }

    /// The aft-most nozzle exit from the nose tip (the one at the foot of the rail).
    pub fn aft_nozzle_m(&self) -> f64 {
        self.mounts
            .iter()
            .map(|m| m.position_m)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Flight time of the first ignition \[s\].
    pub fn ignition_s(&self) -> f64 {
        self.mounts
            .iter()
            .map(|m| m.ignition_s)
            .fold(f64::INFINITY, f64::min)
    }

    /// The same vehicle with its motors lit `ignition_s` later than they were (for a stage above another, lit
    /// after its separation), its inertia history tabulated again.
    pub fn ignited_at(mut self, ignition_s: f64) -> Result<Self, crate::error::FlightError> {
        let shift = ignition_s - self.ignition_s();
        if shift != 0.0 {
            for m in &mut self.mounts {
                m.ignition_s += shift;
            }
            self.inertia_history = crate::mass::InertiaHistory::new(&self)?;
        }
        Ok(self)
    }

    /// The name of the main mount's event `what` (`ignition`, `burnout`): prefixed with its stage's name unless
    /// it is the top stage's motor.
    pub fn motor_event(&self, what: &str) -> String {
        motor_event(self.mounts[0].stage.as_deref(), what)
    }

    /// The stage of the main mount (`None` for the top stage's motor).
    pub fn motor_stage(&self) -> Option<&str> {
        self.mounts[0].stage.as_deref()
    }

    /// Gives every mount the stage `stage` (whose events its ignition and burnout are).
    pub fn set_motor_stage(&mut self, stage: Option<&str>) {
        for m in &mut self.mounts {
            m.stage = stage.map(str::to_string);
        }
    }

    /// Each stage's motors in the vehicle, in the order of their first mount: the stage, its first ignition and
    /// its last burnout (infinite while a mount waits for its cue) \[s\].
    pub fn motor_groups(&self) -> Vec<(Option<&str>, f64, f64)> {
        let mut groups: Vec<(Option<&str>, f64, f64)> = Vec::new();
        for m in &self.mounts {
            let stage = m.stage.as_deref();
            match groups.iter_mut().find(|g| g.0 == stage) {
                Some(g) => {
                    g.1 = g.1.min(m.ignition_s);
                    g.2 = g.2.max(m.burnout_s());
                }
                None => groups.push((stage, m.ignition_s, m.burnout_s())),
            }
        }
        groups
    }

    /// The vehicle with the mounts waiting for a cue lit at the times the flight gave them (`lit`: stage, cue,
    /// ignition time), its inertia history tabulated again; `None` when no mount of it was waiting for one of
    /// them.
    pub fn with_ignitions(
        &self,
        lit: &[(Option<String>, Cue, f64)],
    ) -> Result<Option<Vehicle>, crate::error::FlightError> {
        let mut v = None::<Vehicle>;
        for (k, m) in self.mounts.iter().enumerate() {
            let Some(cue) = &m.cue else { continue };
            if m.ignition_s.is_finite() {
                continue;
            }
            if let Some((_, _, t)) = lit.iter().find(|(s, c, _)| *s == m.stage && c == cue) {
                v.get_or_insert_with(|| self.clone()).mounts[k].ignition_s = *t;
            }
        }
        match v {
            Some(mut v) => {
                v.inertia_history = crate::mass::InertiaHistory::new(&v)?;
                Ok(Some(v))
            }
            None => Ok(None),
        }
    }
}

/// The name of the event `what` (`ignition`, `burnout`) of a stage's motors: `<stage>_<what>`, or `<what>` for
/// the top stage's.
pub fn motor_event(stage: Option<&str>, what: &str) -> String {
    match stage {
        Some(stage) => format!("{stage}_{what}"),
        None => what.to_string(),
    }
}

/// A stage below the top one, and what its separation leaves: the vehicle flying on above it and the spent
/// stage as a body of its own.
#[derive(Debug, Clone)]
pub struct Stage {
    pub name: String,
    /// Flight time of the separation \[s\] (the stage's burnout plus its delay, or a time), when it is known
    /// before the flight; infinite when the flight decides it (`separation_cue`).
    pub separation_s: f64,
    /// What separates the stage when its time is not known before the flight (an altitude climbed through,
    /// apogee, the ignition of the motor above it).
    pub separation_cue: Option<Cue>,
    /// The vehicle above the stage, flying on after the separation (positions from the same nose tip).
    pub upper: Vehicle,
    /// The spent stage alone, its positions from its own forward end.
    pub spent: Vehicle,
    /// The spent stage's forward end aft of the nose tip of the vehicle it leaves \[m\].
    pub spent_offset_m: f64,
    /// How many identical bodies leave (1 for a stage; a set of parallel boosters, evenly spaced on a ring).
    pub spent_count: u32,
    /// Radius of the ring their axes sit on (0 for a stage, on the axis) \[m\].
    pub spent_radius_m: f64,
    /// The spent stage's own recovery.
    pub spent_parachutes: Vec<Parachute>,
}

impl Stage {
    /// The names of the bodies the separation releases: the stage's, or `<name>_1` ... `<name>_N` for a set
    /// of several.
    pub fn body_names(&self) -> Vec<String> {
        if self.spent_count <= 1 {
            vec![self.name.clone()]
        } else {
            (1..=self.spent_count)
                .map(|i| format!("{}_{i}", self.name))
                .collect()
        }
    }
}

/// How to integrate and what to write.
#[derive(Debug, Clone)]
pub struct SimOptions {
    pub solver: Solver,
    /// Solver for the 3-DOF descent (usually the same method with a larger maximum step).
    pub descent_solver: Solver,
    /// Rate of the resampled trajectory on the pad, the rail and the ascent.
    pub output_rate_hz: f64,
    /// Rate of the resampled trajectory under parachutes (the descent changes slowly); 0 for no descent rows
    /// but the body's first and last (a Monte Carlo flight keeps only its ascent's rows).
    pub descent_output_rate_hz: f64,
    /// The flight is abandoned (an error) if it has not landed by then.
    pub max_time_s: f64,
    /// Add the Coriolis acceleration of the rotating Earth (the centrifugal part is already inside normal
    /// gravity).
    pub earth_rotation: bool,
}

/// Everything a flight needs.
#[derive(Debug, Clone)]
pub struct Mission {
    pub name: String,
    pub site: Site,
    pub earth: Earth,
    pub atmosphere: Atmosphere,
    pub wind: Wind,
    /// Frozen turbulence field over altitude above the pad, added to the mean wind.
    pub turbulence: Option<DrydenField>,
    pub rail: Rail,
    /// The vehicle on the pad: the whole stack when there are stages.
    pub vehicle: Vehicle,
    /// The top stage's recovery (the stack carries it until the stages have gone).
    pub parachutes: Vec<Parachute>,
    /// The stages below the top one, in the order they separate (the bottom stage first); empty for a
    /// single-stage rocket.
    pub stages: Vec<Stage>,
    pub options: SimOptions,
    /// Time-varying random error of this flight (none for the nominal flight).
    pub perturbation: crate::perturbation::Perturbation,
}
