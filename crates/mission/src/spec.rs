//! The mission file's contents, in SI (angles in degrees), validated (parsing in [`crate::parse`]). See
//! docs/mission-file.md for every key.

use serde::Serialize;
use std::path::PathBuf;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MissionSpec {
    pub name: String,
    pub file: PathBuf,
    pub sha256: String,
    pub site: SiteSpec,
    pub atmosphere: AtmosphereSpec,
    pub wind: WindSpec,
    pub turbulence: Option<TurbulenceSpec>,
    pub rail: RailSpec,
    pub rocket: RocketSpec,
    pub motor: MotorSpec,
    pub parachutes: Vec<ParachuteSpec>,
    /// The stages below `[rocket]`, from the one just below it to the bottom one (`[[stages]]`).
    pub stages: Vec<StageSpec>,
    pub simulation: SimulationSpec,
}

/// When a stage separates from the vehicle above it.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum SeparationSpec {
    /// A delay after the stage's own burnout.
    AfterBurnout { delay_s: f64 },
    /// At a flight time (from ignition on the pad).
    Time { time_s: f64 },
    /// When the stack climbs through a height above the pad.
    Altitude { height_m: f64 },
    /// A delay after the stack's apogee.
    AfterApogee { delay_s: f64 },
    /// A delay after the ignition of the motor above it (hot staging: that motor lights on the stack).
    AfterUpperIgnition { delay_s: f64 },
    /// Never: the stack flies as one body.
    Never,
}

/// When a motor above a stage lights (the bottom stage's motor lights on the pad).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum IgnitionSpec {
    /// On the pad for the bottom stage's motor; at the separation of the stage below for a motor above one.
    Default,
    /// A delay after the separation of the stage below (`<stage>_separation`).
    AfterSeparation { delay_s: f64 },
    /// A delay after the burnout of the stage below (`<stage>_burnout`); before that stage's separation, the
    /// motor burns on the stack (hot staging).
    AfterBurnout { delay_s: f64 },
    /// At a flight time.
    Time { time_s: f64 },
    /// When the vehicle carrying it climbs through a height above the pad.
    Altitude { height_m: f64 },
}

/// A stage below the top one: its structure (positions from its forward end), motor, separation, drag alone,
/// the stack's drag while it is the bottom stage, and its own recovery.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct StageSpec {
    pub name: String,
    pub mass_kg: f64,
    pub center_of_mass_m: f64,
    pub inertia_axial_kgm2: f64,
    pub inertia_transverse_kgm2: f64,
    pub body_tubes: Vec<BodyTubeSpec>,
    pub transitions: Vec<TransitionSpec>,
    pub fins: Vec<FinsSpec>,
    pub tube_fins: Vec<TubeFinsSpec>,
    pub motor: MotorSpec,
    pub separation: SeparationSpec,
    /// The spent stage's own drag.
    pub drag: DragSpec,
    /// The stack's drag while this stage is its bottom one (None: estimated, when `[rocket.drag]` is).
    pub stack_drag: Option<DragSpec>,
    pub parachutes: Vec<ParachuteSpec>,
    /// Pod sets beside the stage, positions from its forward end.
    pub pods: Vec<PodSpec>,
}

/// A set of identical pods beside an airframe (`[[rocket.pods]]`, `[[stages.pods]]`), evenly spaced around its
/// axis; a set that separates is a set of parallel (side) boosters.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PodSpec {
    pub name: String,
    pub count: u32,
    /// From the airframe's axis to each pod's axis.
    pub radial_position_m: f64,
    /// Each pod's forward end aft of its airframe's (the nose tip for `[rocket]`, a stage's forward end).
    pub position_m: f64,
    /// One pod's structure (without its motor): mass, centre of mass from its forward end, inertias about it.
    pub mass_kg: f64,
    pub center_of_mass_m: f64,
    pub inertia_axial_kgm2: f64,
    pub inertia_transverse_kgm2: f64,
    pub nose: Option<NoseSpec>,
    pub body_tubes: Vec<BodyTubeSpec>,
    pub transitions: Vec<TransitionSpec>,
    pub fins: Vec<FinsSpec>,
    pub tube_fins: Vec<TubeFinsSpec>,
    /// Each pod's motor, lit with its airframe's motor; position from the pod's forward end.
    pub motor: Option<MotorSpec>,
    pub separation: SeparationSpec,
    /// A separated pod's own drag.
    pub drag: Option<DragSpec>,
    pub parachutes: Vec<ParachuteSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SiteSpec {
    pub latitude_deg: f64,
    pub longitude_deg: f64,
    pub elevation_m: f64,
    pub launch_time: Option<String>,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub enum HumiditySpec {
    /// Relative humidity, 0..1.
    Relative(f64),
    /// Dew point, K.
    DewPoint(f64),
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum WeatherFormat {
    /// ERA5 / GFS pressure levels, NetCDF.
    Reanalysis,
    /// University of Wyoming sounding, text list.
    Wyoming,
    /// CSV profile with named columns.
    Csv,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum AtmosphereSpec {
    Standard,
    /// The standard atmosphere fitted to the pad's measured conditions.
    Site {
        temperature_k: Option<f64>,
        pressure_pa: Option<f64>,
        humidity: Option<HumiditySpec>,
    },
    /// A weather file's profile over the site at the launch time.
    Weather {
        file: PathBuf,
        format: WeatherFormat,
        time: Option<String>,
    },
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum SeveritySpec {
    Light,
    Moderate,
    Severe,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TurbulenceSpec {
    pub severity: SeveritySpec,
    /// Wind speed at 20 ft above the pad; None: from the mean wind.
    pub wind_speed_20ft_mps: Option<f64>,
    pub seed: u64,
    pub max_altitude_m: f64,
    pub spacing_m: f64,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum HeightReference {
    AboveGround,
    AboveSeaLevel,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum WindSpec {
    Calm,
    /// The winds of the atmosphere's weather file.
    Weather,
    /// Speed and the direction it blows from (degrees clockwise from north).
    Constant {
        speed_mps: f64,
        from_deg: f64,
    },
    Table {
        reference: HeightReference,
        height_m: Vec<f64>,
        speed_mps: Vec<f64>,
        from_deg: Vec<f64>,
    },
    /// Speed at a reference height above the pad, growing as a power of height.
    PowerLaw {
        speed_mps: f64,
        from_deg: f64,
        reference_height_m: f64,
        exponent: f64,
    },
    /// Speed at a reference height above the pad, logarithmic in height over a roughness length.
    LogLaw {
        speed_mps: f64,
        from_deg: f64,
        reference_height_m: f64,
        roughness_m: f64,
    },
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RailSpec {
    pub length_m: f64,
    pub elevation_deg: f64,
    pub azimuth_deg: f64,
    pub buttons_m: [f64; 2],
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum NoseShapeSpec {
    Conical,
    TangentOgive,
    SecantOgive { radius_m: f64 },
    VonKarman,
    LvHaack,
    Elliptical,
    Parabolic { k: f64 },
    PowerSeries { n: f64 },
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct NoseSpec {
    pub shape: NoseShapeSpec,
    pub length_m: f64,
    pub diameter_m: f64,
    pub drag_override: Option<f64>,
    /// The component's surface when not the drag estimate's `finish`.
    pub finish: Option<FinishSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BodyTubeSpec {
    pub length_m: f64,
    pub diameter_m: f64,
    pub position_m: f64,
    /// The component's drag coefficient in place of its estimated one (`drag_override`).
    pub drag_override: Option<f64>,
    /// The component's surface when not the drag estimate's `finish`.
    pub finish: Option<FinishSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TransitionSpec {
    pub length_m: f64,
    pub fore_diameter_m: f64,
    pub aft_diameter_m: f64,
    pub position_m: f64,
    pub drag_override: Option<f64>,
    /// The component's surface when not the drag estimate's `finish`.
    pub finish: Option<FinishSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TubeFinsSpec {
    pub count: u32,
    pub length_m: f64,
    pub outer_diameter_m: f64,
    pub inner_diameter_m: f64,
    pub position_m: f64,
    pub body_diameter_m: Option<f64>,
    pub drag_override: Option<f64>,
    /// The component's surface when not the drag estimate's `finish`.
    pub finish: Option<FinishSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FinsSpec {
    pub count: u32,
    pub root_chord_m: f64,
    pub tip_chord_m: f64,
    pub span_m: f64,
    pub sweep_length_m: f64,
    pub cant_deg: f64,
    pub thickness_m: f64,
    pub position_m: f64,
    pub body_diameter_m: Option<f64>,
    pub drag_override: Option<f64>,
    /// The component's surface when not the drag estimate's `finish`.
    pub finish: Option<FinishSpec>,
    /// The fin set's edge profile when not the drag estimate's `fin_profile`.
    pub profile: Option<FinProfileSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum CdSource {
    Constant(f64),
    File(PathBuf),
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct DragSpec {
    pub power_off: CdSource,
    pub power_on: Option<CdSource>,
    /// Estimate the drag from the geometry (drag build-up) instead of reading it.
    pub estimate: Option<EstimateSpec>,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum FinishSpec {
    Polished,
    SmoothPaint,
    RegularPaint,
    Unfinished,
    Rough,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum FinProfileSpec {
    Square,
    Rounded,
    Airfoil,
}

/// Options of the drag build-up from the airframe's geometry.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EstimateSpec {
    pub finish: FinishSpec,
    pub fin_profile: FinProfileSpec,
    /// Launch lugs and rail buttons, charged as protuberances.
    pub launch_guides: Vec<GuideSpec>,
    /// Nozzle exit diameter for the power-on base drag (default: the motor's `nozzle_exit_diameter`).
    pub nozzle_exit_diameter_m: Option<f64>,
}

/// Identical launch guides of one kind.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub enum GuideSpec {
    /// `count` launch lugs (tubes along the body).
    Lugs {
        count: u32,
        outer_diameter_m: f64,
        inner_diameter_m: f64,
        length_m: f64,
    },
    /// `count` rail buttons: frontal width (diameter) and height above the body.
    Buttons {
        count: u32,
        diameter_m: f64,
        height_m: f64,
    },
}

/// A RASAero II aero export: its axial-force columns over Mach and angle of attack, and (unless switched off)
/// its normal force and centre of pressure.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RasAeroSource {
    pub file: PathBuf,
    /// Length unit of the export's CP column, metres per unit.
    pub length_unit_m: f64,
    /// Take C_N and CP from the export (true) or estimate them from the geometry (false).
    pub normal_force: bool,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RocketSpec {
    pub mass_kg: f64,
    pub center_of_mass_m: f64,
    pub inertia_axial_kgm2: f64,
    pub inertia_transverse_kgm2: f64,
    pub reference_diameter_m: Option<f64>,
    pub nose: NoseSpec,
    pub body_tubes: Vec<BodyTubeSpec>,
    pub transitions: Vec<TransitionSpec>,
    pub fins: Vec<FinsSpec>,
    pub tube_fins: Vec<TubeFinsSpec>,
    pub drag: DragSpec,
    pub rasaero: Option<RasAeroSource>,
    /// Factor on the airframe's axial (drag) force (default 1).
    pub drag_scale: f64,
    /// Pod sets beside the rocket's airframe, positions from the nose tip.
    pub pods: Vec<PodSpec>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum PropellantMass {
    /// From the thrust-curve file's header.
    File,
    /// From the grain geometry.
    Grain,
    Value(f64),
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum GrainSpec {
    Bates {
        count: u32,
        density_kg_m3: f64,
        outer_diameter_m: f64,
        core_diameter_m: f64,
        height_m: f64,
        separation_m: f64,
        center_from_nozzle_m: f64,
    },
    Cylinder {
        length_m: f64,
        outer_diameter_m: f64,
        core_diameter_m: f64,
        center_from_nozzle_m: f64,
    },
    Point {
        center_from_nozzle_m: f64,
    },
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MotorSpec {
    pub file: PathBuf,
    pub position_m: f64,
    pub dry_mass_kg: f64,
    pub dry_center_from_nozzle_m: f64,
    pub dry_inertia_axial_kgm2: f64,
    pub dry_inertia_transverse_kgm2: f64,
    pub propellant_mass: PropellantMass,
    pub nozzle_exit_diameter_m: Option<f64>,
    pub grain: GrainSpec,
    /// Factor on the thrust curve at the same propellant mass (default 1).
    pub thrust_scale: f64,
    /// A hybrid engine simulated before the flight (`motor.hybrid`), in place of a thrust curve.
    pub hybrid: Option<HybridSpec>,
    /// `ignition`: when a motor above a stage lights (checked with the stages); a motor with no stage below it
    /// lights on the pad.
    pub ignition: IgnitionSpec,
    /// The event `ignition.after` names, as written (for errors).
    pub ignition_after: Option<String>,
    /// Identical motors in the mount (`count`, default 1), evenly spaced on a ring of radius
    /// `cluster_radius` (default 0) when more than one.
    pub count: u32,
    pub cluster_radius_m: f64,
    /// The motors of the mount that fail to light (`unlit`, numbered from 1 in the file; 0-based here).
    pub unlit: Vec<u32>,
    /// Each motor's chance of failing to light in a Monte Carlo flight (`misfire_probability`, default 0).
    pub misfire_probability: f64,
    /// Further motor mounts of the same stage (`[[motor.mounts]]`), burning with this one.
    pub mounts: Vec<MotorSpec>,
    /// For a further mount: its ignition after the stage's own (`ignition_delay`, default 0).
    pub delay_in_stage_s: f64,
}

impl MotorSpec {
    /// The diameter of one nozzle exit with the area of all the mount's (`count` of them), for the drag
    /// build-up's power-on base drag.
    pub fn nozzle_exit_equivalent_m(&self) -> Option<f64> {
        let area: f64 = std::iter::once(self)
            .chain(&self.mounts)
            .filter_map(|m| m.nozzle_exit_diameter_m.map(|d| m.count as f64 * d * d))
            .sum();
        (area > 0.0).then(|| area.sqrt())
    }
}

/// A mission's hybrid engine: where it was read from and the engine itself.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridSpec {
    /// The engine file, or `inline` for a `[motor.hybrid]` table.
    pub source: String,
    /// The engine and its propellants.
    pub engine: crate::engine::EngineSpec,
}

impl Serialize for HybridSpec {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("HybridSpec", 4)?;
        st.serialize_field("source", &self.source)?;
        st.serialize_field("name", &self.engine.engine.name)?;
        st.serialize_field("oxidizer", &self.engine.oxidizer.name)?;
        st.serialize_field("fuel", &self.engine.fuel.name)?;
        st.end()
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub enum TriggerSpec {
    Apogee,
    Altitude { altitude_agl_m: f64 },
    After { event: String, delay_s: f64 },
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ParachuteSpec {
    pub name: String,
    pub cd_s_m2: f64,
    pub trigger: TriggerSpec,
    pub lag_s: f64,
    pub releases: Vec<String>,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum IntegratorKind {
    Adaptive,
    Fixed,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum MethodSpec {
    DormandPrince,
    Fehlberg,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub enum EarthSpec {
    Wgs84,
    Flat,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SimulationSpec {
    pub integrator: IntegratorKind,
    pub method: MethodSpec,
    pub rtol: f64,
    pub atol: f64,
    pub max_step_s: f64,
    pub fixed_step_s: f64,
    pub output_rate_hz: f64,
    pub descent_output_rate_hz: f64,
    pub max_time_s: f64,
    pub earth: EarthSpec,
    pub earth_rotation: bool,
}

impl Default for SimulationSpec {
    fn default() -> Self {
        SimulationSpec {
            integrator: IntegratorKind::Adaptive,
            method: MethodSpec::DormandPrince,
            rtol: 1e-8,
            atol: 1e-6,
            max_step_s: 1.0,
            fixed_step_s: 0.01,
            output_rate_hz: 20.0,
            descent_output_rate_hz: 1.0,
            max_time_s: 3600.0,
            earth: EarthSpec::Wgs84,
            earth_rotation: false,
        }
    }
}
