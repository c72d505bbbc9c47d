//! Parsing the mission file's TOML into a validated [`MissionSpec`]: every quantity with its unit, every key
//! known, every value in range.

use crate::error::MissionError;
use crate::parse_rocket::parse_rocket;
use crate::reader::{Bound, Table};
use crate::spec::*;
use crate::units::Dimension as D;
use sha2::{Digest, Sha256};
use std::path::Path;

const POS: Bound = Bound::Positive;
/// The most points of a turbulence field over its height (max_altitude / spacing).
const MAX_TURBULENCE_POINTS: f64 = 1e6;
const NONNEG: Bound = Bound::NonNegative;
const ANY: Bound = Bound::Any;

/// The largest mission or engine file read \[bytes\]: a mission is a few kilobytes, and a file far larger is a
/// mistake whose parsed tables could exhaust the memory.
pub const MAX_DOCUMENT_BYTES: u64 = 4 << 20;

/// Read a mission file as a TOML document, with the SHA-256 of its bytes (for the summary and for checking
/// that a Monte Carlo run's mission has not changed).
pub fn read_document(path: &Path) -> Result<(toml::Table, String), MissionError> {
    let io = |message: String| MissionError::Io {
        file: path.display().to_string(),
        message,
    };
    let size = std::fs::metadata(path)
        .map_err(|e| io(e.to_string()))?
        .len();
    if size > MAX_DOCUMENT_BYTES {
        return Err(io(format!(
            "the file is {size} bytes; a mission or engine file of at most {} MiB is accepted",
            MAX_DOCUMENT_BYTES >> 20
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| io(e.to_string()))?;
    let text = String::from_utf8(bytes.clone()).map_err(|_| MissionError::Io {
        file: path.display().to_string(),
        message: "the file is not UTF-8 text".into(),
    })?;
    let sha = Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect::<String>();
    let table = text
        .parse()
        .map_err(|e: toml::de::Error| MissionError::Syntax {
            file: path.display().to_string(),
            message: e.to_string(),
        })?;
    Ok((table, sha))
}

/// Replaces `motor.hybrid = "engine.toml"` in a mission document by the engine file's own tables, so that
/// the engine's fields are addressable like the mission's (`motor.hybrid.grain.a`), as Monte Carlo
/// dispersions need. Other documents are left as they are.
pub fn inline_engine_file(doc: &mut toml::Table, mission_path: &Path) -> Result<(), MissionError> {
    let Some(toml::Value::Table(motor)) = doc.get_mut("motor") else {
        return Ok(());
    };
    let Some(toml::Value::String(name)) = motor.get("hybrid") else {
        return Ok(());
    };
    let path = crate::paths::resolve(mission_path, "motor.hybrid", name)?;
    let (engine_doc, _) = read_document(&path)?;
    // Read it once as its own file, so that its errors name it.
    crate::engine::read_engine(&crate::reader::Table::root(&path, &engine_doc))?;
    motor.insert("hybrid".into(), toml::Value::Table(engine_doc));
    Ok(())
}

impl MissionSpec {
    /// Read and validate a mission file.
    pub fn from_file(path: &Path) -> Result<Self, MissionError> {
        let (table, sha) = read_document(path)?;
        Self::from_table(&table, path, sha)
    }

    /// Parse mission text; `path` is used for messages and to resolve relative file names.
    pub fn from_str(text: &str, path: &Path, sha256: String) -> Result<Self, MissionError> {
        let value: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| MissionError::Syntax {
                    file: path.display().to_string(),
                    message: e.to_string(),
                })?;
        Self::from_table(&value, path, sha256)
    }

    /// Parse an already-read mission document (e.g. one whose values a Monte Carlo draw has changed).
    pub fn from_table(
        value: &toml::Table,
        path: &Path,
        sha256: String,
    ) -> Result<Self, MissionError> {
        let root = Table::root(path, value);
        let name = root
            .opt_string("name")?
            .map(str::to_string)
            .unwrap_or_else(|| {
                path.file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default()
            });
        let site = parse_site(&root.table("site")?)?;
        let atmosphere = match root.opt_table("atmosphere")? {
            None => AtmosphereSpec::Standard,
            Some(t) => parse_atmosphere(&t)?,
        };
        let weather = matches!(atmosphere, AtmosphereSpec::Weather { .. });
        let wind = match root.opt_table("wind")? {
            None if weather => WindSpec::Weather,
            None => WindSpec::Calm,
            Some(t) => parse_wind(&t)?,
        };
        if wind == WindSpec::Weather && !weather {
            return Err(root.error("wind.model", "\"weather\"", "a weather file in [atmosphere] (model = \"weather\") to take the winds from; or another wind model"));
        }
        let turbulence = match root.opt_table("turbulence")? {
            None => None,
            Some(t) => parse_turbulence(&t)?,
        };
        let rail = parse_rail(&root.table("rail")?)?;
        let rocket = parse_rocket(&root.table("rocket")?)?;
        let motor = parse_motor(&root.table("motor")?)?;
        let parachutes = parse_parachutes(&root, "a name not used by another parachute")?;
        let stages = crate::stages::parse_stages(&root, &motor, &rocket)?;
        let simulation = match root.opt_table("simulation")? {
            None => SimulationSpec::default(),
            Some(t) => parse_simulation(&t)?,
        };
        // [[dispersion]] and [[noise]] belong to `apogee mc`, [sweep] to `apogee sweep` (which check them);
        // the mission is the nominal flight.
        let _ = (root.raw("dispersion"), root.raw("noise"), root.raw("sweep"));
        root.finish(&[
            "name",
            "site",
            "atmosphere",
            "wind",
            "turbulence",
            "rail",
            "rocket",
            "motor",
            "parachutes",
            "stages",
            "simulation",
            // Read by `apogee mc`; the mission itself is the nominal flight without them.
            "dispersion",
            "noise",
            // Read by `apogee sweep`.
            "sweep",
        ])?;
        Ok(MissionSpec {
            name,
            file: path.to_path_buf(),
            sha256,
            site,
            atmosphere,
            wind,
            turbulence,
            rail,
            rocket,
            motor,
            parachutes,
            stages,
            simulation,
        })
    }
}

fn parse_site(t: &Table) -> Result<SiteSpec, MissionError> {
    let s = SiteSpec {
        latitude_deg: t.quantity("latitude", D::Angle, Bound::Range(-90.0, 90.0))?,
        longitude_deg: t.quantity("longitude", D::Angle, Bound::Range(-180.0, 360.0))?,
        elevation_m: t.quantity("elevation", D::Length, Bound::Range(-500.0, 9000.0))?,
        launch_time: t.opt_string("launch_time")?.map(str::to_string),
    };
    if let Some(lt) = &s.launch_time {
        crate::time::parse_utc(lt)
            .map_err(|why| t.error("launch_time", format!("\"{lt}\""), why))?;
    }
    t.finish(&["latitude", "longitude", "elevation", "launch_time"])?;
    Ok(s)
}

fn parse_wind(t: &Table) -> Result<WindSpec, MissionError> {
    let model = t
        .opt_choice(
            "model",
            &[
                "calm",
                "constant",
                "table",
                "power_law",
                "log_law",
                "weather",
            ],
        )?
        .unwrap_or("constant");
    let w = match model {
        "weather" => {
            t.finish(&["model"])?;
            WindSpec::Weather
        }
        "calm" => {
            t.finish(&["model"])?;
            WindSpec::Calm
        }
        "power_law" => {
            let w = WindSpec::PowerLaw {
                speed_mps: t.quantity("speed", D::Speed, NONNEG)?,
                from_deg: t.quantity("from", D::Angle, Bound::Range(-360.0, 360.0))?,
                reference_height_m: t.quantity_or("reference_height", D::Length, POS, 10.0)?,
                exponent: t.quantity_or(
                    "exponent",
                    D::Dimensionless,
                    Bound::Range(0.0, 1.0),
                    1.0 / 7.0,
                )?,
            };
            t.finish(&["model", "speed", "from", "reference_height", "exponent"])?;
            w
        }
        "log_law" => {
            let w = WindSpec::LogLaw {
                speed_mps: t.quantity("speed", D::Speed, NONNEG)?,
                from_deg: t.quantity("from", D::Angle, Bound::Range(-360.0, 360.0))?,
                reference_height_m: t.quantity_or("reference_height", D::Length, POS, 10.0)?,
                roughness_m: t.quantity_or("roughness_length", D::Length, POS, 0.03)?,
            };
            t.finish(&[
                "model",
                "speed",
                "from",
                "reference_height",
                "roughness_length",
            ])?;
            w
        }
        "constant" => {
            let w = WindSpec::Constant {
                speed_mps: t.quantity("speed", D::Speed, NONNEG)?,
                from_deg: t.quantity("from", D::Angle, Bound::Range(-360.0, 360.0))?,
            };
            t.finish(&["model", "speed", "from"])?;
            w
        }
        _ => {
            let reference = match t
                .opt_choice("height_reference", &["agl", "asl"])?
                .unwrap_or("agl")
            {
                "agl" => HeightReference::AboveGround,
                _ => HeightReference::AboveSeaLevel,
            };
            let h = t
                .opt_quantities("height", D::Length, ANY)?
                .ok_or_else(|| t.error("height", "(missing)", "an array of heights"))?;
            let s = t
                .opt_quantities("speed", D::Speed, NONNEG)?
                .ok_or_else(|| {
                    t.error(
                        "speed",
                        "(missing)",
                        "an array of wind speeds, one per height",
                    )
                })?;
            let d = t
                .opt_quantities("from", D::Angle, Bound::Range(-360.0, 360.0))?
                .ok_or_else(|| {
                    t.error(
                        "from",
                        "(missing)",
                        "an array of directions the wind blows from, one per height",
                    )
                })?;
            if h.is_empty() || s.len() != h.len() || d.len() != h.len() {
                return Err(t.error(
                    "speed",
                    format!(
                        "{} speeds and {} directions for {} heights",
                        s.len(),
                        d.len(),
                        h.len()
                    ),
                    "as many speeds and directions as heights (at least one)",
                ));
            }
            if let Some(i) = (1..h.len()).find(|&i| h[i] <= h[i - 1]) {
                return Err(t.error(
                    &format!("height[{i}]"),
                    h[i],
                    "heights in strictly increasing order",
                ));
            }
            t.finish(&["model", "height_reference", "height", "speed", "from"])?;
            WindSpec::Table {
                reference,
                height_m: h,
                speed_mps: s,
                from_deg: d,
            }
        }
    };
    Ok(w)
}

fn parse_atmosphere(t: &Table) -> Result<AtmosphereSpec, MissionError> {
    let model = t
        .opt_choice("model", &["standard", "site", "weather"])?
        .unwrap_or("standard");
    let a = match model {
        "standard" => {
            t.finish(&["model"])?;
            AtmosphereSpec::Standard
        }
        "site" => {
            let rh = t.opt_quantity(
                "relative_humidity",
                D::Dimensionless,
                Bound::Range(0.0, 1.0),
            )?;
            let dp = t.opt_quantity("dew_point", D::Temperature, Bound::Range(150.0, 350.0))?;
            let humidity = match (rh, dp) {
                (Some(r), None) => Some(HumiditySpec::Relative(r)),
                (None, Some(d)) => Some(HumiditySpec::DewPoint(d)),
                (None, None) => None,
                (Some(_), Some(_)) => {
                    return Err(t.error(
                        "dew_point",
                        "given with relative_humidity",
                        "either relative_humidity or dew_point, not both",
                    ))
                }
            };
            let a = AtmosphereSpec::Site {
                temperature_k: t.opt_quantity(
                    "temperature",
                    D::Temperature,
                    Bound::Range(150.0, 350.0),
                )?,
                pressure_pa: t.opt_quantity(
                    "pressure",
                    D::Pressure,
                    Bound::Range(20_000.0, 110_000.0),
                )?,
                humidity,
            };
            t.finish(&[
                "model",
                "temperature",
                "pressure",
                "relative_humidity",
                "dew_point",
            ])?;
            a
        }
        _ => {
            let name = t.string("file", "a weather file: ERA5/GFS NetCDF (.nc), a University of Wyoming sounding (.txt) or a CSV profile (.csv)")?;
            let file = crate::paths::resolve(t.file(), &t.field_path("file"), name)?;
            let ext = file
                .extension()
                .map(|e| e.to_string_lossy().to_lowercase())
                .unwrap_or_default();
            let format = match t.opt_choice("format", &["reanalysis", "wyoming", "csv"])? {
                Some("reanalysis") => WeatherFormat::Reanalysis,
                Some("wyoming") => WeatherFormat::Wyoming,
                Some(_) => WeatherFormat::Csv,
                None => match ext.as_str() {
                    "nc" | "nc4" | "netcdf" => WeatherFormat::Reanalysis,
                    "csv" => WeatherFormat::Csv,
                    "txt" | "wyo" | "sounding" => WeatherFormat::Wyoming,
                    _ => return Err(t.error("format", "(missing)", format!("the file's extension '.{ext}' does not say its kind: write format = \"reanalysis\", \"wyoming\" or \"csv\""))),
                },
            };
            let time = t.opt_string("time")?.map(str::to_string);
            if let Some(tm) = &time {
                crate::time::parse_utc(tm)
                    .map_err(|why| t.error("time", format!("\"{tm}\""), why))?;
            }
            t.finish(&["model", "file", "format", "time"])?;
            AtmosphereSpec::Weather { file, format, time }
        }
    };
    Ok(a)
}

fn parse_turbulence(t: &Table) -> Result<Option<TurbulenceSpec>, MissionError> {
    let model = t
        .opt_choice("model", &["none", "dryden"])?
        .unwrap_or("dryden");
    let severity = match t
        .opt_choice("severity", &["light", "moderate", "severe"])?
        .unwrap_or("light")
    {
        "moderate" => SeveritySpec::Moderate,
        "severe" => SeveritySpec::Severe,
        _ => SeveritySpec::Light,
    };
    let seed = match t.raw("seed") {
        None => 0,
        Some(toml::Value::Integer(i)) if *i >= 0 => *i as u64,
        Some(other) => return Err(t.error("seed", other, "a whole number of zero or more")),
    };
    let s = TurbulenceSpec {
        severity,
        wind_speed_20ft_mps: t.opt_quantity("wind_speed_20ft", D::Speed, NONNEG)?,
        seed,
        max_altitude_m: t.quantity_or(
            "max_altitude",
            D::Length,
            Bound::Range(1.0, 100_000.0),
            20_000.0,
        )?,
        spacing_m: t.quantity_or("spacing", D::Length, Bound::Range(0.01, 100.0), 1.0)?,
    };
    // The field is generated point by point over its height: bound the points (the default is 20,000).
    let points = s.max_altitude_m / s.spacing_m;
    if points > MAX_TURBULENCE_POINTS {
        return Err(t.error(
            "spacing",
            format!(
                "{} m over {} m ({points:.0} points)",
                s.spacing_m, s.max_altitude_m
            ),
            format!("a spacing giving at most {MAX_TURBULENCE_POINTS} points up to max_altitude"),
        ));
    }
    t.finish(&[
        "model",
        "severity",
        "wind_speed_20ft",
        "seed",
        "max_altitude",
        "spacing",
    ])?;
    // model = "none" switches turbulence off; its other keys are still checked so a typo is not hidden.
    Ok((model == "dryden").then_some(s))
}

fn parse_rail(t: &Table) -> Result<RailSpec, MissionError> {
    let length_m = t.quantity("length", D::Length, POS)?;
    let el = t.opt_quantity("elevation", D::Angle, Bound::Range(1.0, 90.0))?;
    let inc = t.opt_quantity("inclination", D::Angle, Bound::Range(1.0, 90.0))?;
    let elevation_deg = match (el, inc) {
        (Some(e), None) | (None, Some(e)) => e,
        (Some(_), Some(_)) => return Err(t.error("inclination", "given with elevation", "either elevation or inclination (both are the rail's angle above the horizon), not both")),
        (None, None) => return Err(t.error("elevation", "(missing)", "the rail's angle above the horizon in degrees, 1 to 90")),
    };
    let az = t.opt_quantity("azimuth", D::Angle, Bound::Range(-360.0, 360.0))?;
    let hd = t.opt_quantity("heading", D::Angle, Bound::Range(-360.0, 360.0))?;
    let azimuth_deg = match (az, hd) {
        (Some(a), None) | (None, Some(a)) => a,
        (None, None) => 0.0,
        (Some(_), Some(_)) => {
            return Err(t.error(
                "heading",
                "given with azimuth",
                "either azimuth or heading, not both",
            ))
        }
    };
    let b = t
        .opt_quantities("buttons", D::Length, NONNEG)?
        .ok_or_else(|| {
            t.error(
                "buttons",
                "(missing)",
                "the two rail buttons' positions from the nose tip, [forward, aft]",
            )
        })?;
    if b.len() != 2 {
        return Err(t.error(
            "buttons",
            format!("{} values", b.len()),
            "exactly two positions from the nose tip, [forward, aft]",
        ));
    }
    let (fwd, aft) = if b[0] <= b[1] {
        (b[0], b[1])
    } else {
        (b[1], b[0])
    };
    t.finish(&[
        "length",
        "elevation",
        "inclination",
        "azimuth",
        "heading",
        "buttons",
    ])?;
    Ok(RailSpec {
        length_m,
        elevation_deg,
        azimuth_deg,
        buttons_m: [fwd, aft],
    })
}

/// `[motor]` with `hybrid = "engine.toml"` or a `[motor.hybrid]` table: the engine carries its own dry
/// mass, propellant and nozzle; the mission gives the position of its nozzle exit.
fn parse_hybrid_motor(t: &Table) -> Result<MotorSpec, MissionError> {
    let (source, engine) = match t.raw("hybrid") {
        Some(toml::Value::String(name)) => {
            let path = crate::paths::resolve(t.file(), &t.field_path("hybrid"), name)?;
            (
                path.display().to_string(),
                crate::engine::read_engine_file(&path)?,
            )
        }
        Some(toml::Value::Table(_)) => {
            let sub = t.opt_table("hybrid")?.expect("checked to be a table");
            ("inline".to_string(), crate::engine::read_engine(&sub)?)
        }
        Some(other) => {
            return Err(t.error(
                "hybrid",
                other,
                "an engine file name (\"engine.toml\") or a [motor.hybrid] table",
            ))
        }
        None => unreachable!("called only when motor.hybrid is present"),
    };
    let dry = engine.engine.dry.clone();
    let (ignition, ignition_after) = parse_ignition(t)?;
    let (count, cluster_radius_m) = parse_cluster(t)?;
    let (unlit, misfire_probability) = parse_misfire(t, count)?;
    let m = MotorSpec {
        file: std::path::PathBuf::from(&source),
        position_m: t.quantity("position", D::Length, POS)?,
        dry_mass_kg: dry.mass_kg,
        dry_center_from_nozzle_m: dry.center_from_nozzle_m,
        dry_inertia_axial_kgm2: dry.inertia_axial_kgm2,
        dry_inertia_transverse_kgm2: dry.inertia_transverse_kgm2,
        propellant_mass: PropellantMass::File,
        nozzle_exit_diameter_m: Some(
            (engine.engine.nozzle.exit_area_m2 / std::f64::consts::FRAC_PI_4).sqrt(),
        ),
        grain: GrainSpec::Point {
            center_from_nozzle_m: 0.0,
        },
        thrust_scale: t.quantity_or("thrust_scale", D::Dimensionless, POS, 1.0)?,
        hybrid: Some(HybridSpec { source, engine }),
        ignition,
        ignition_after,
        count,
        cluster_radius_m,
        unlit,
        misfire_probability,
        mounts: Vec::new(),
        delay_in_stage_s: 0.0,
    };
    // Read by `parse_motor`: the further mounts, and a further mount's delay.
    let _ = (t.raw("mounts"), t.raw("ignition_delay"));
    t.finish(&[
        "hybrid",
        "position",
        "thrust_scale",
        "ignition",
        "count",
        "cluster_radius",
        "unlit",
        "misfire_probability",
        "mounts",
        "ignition_delay",
    ])?;
    Ok(m)
}

/// `count` and `cluster_radius`: identical motors in the mount, on a ring about the axis.
fn parse_cluster(t: &Table) -> Result<(u32, f64), MissionError> {
    let count = t.opt_u32("count", 1, 64)?.unwrap_or(1);
    let radius = t.quantity_or("cluster_radius", D::Length, NONNEG, 0.0)?;
    if count == 1 && radius > 0.0 {
        return Err(t.error(
            "cluster_radius",
            radius,
            "0 for a single motor (on the axis); a cluster_radius needs count = 2 or more",
        ));
    }
    Ok((count, radius))
}

/// `unlit = [2, ...]`, the motors of the mount (numbered 1 to `count` around the ring) that fail to light, and
/// `misfire_probability`, each motor's chance of failing to light in a Monte Carlo flight (written as `unlit`
/// per flight by the runner). Returned 0-based.
fn parse_misfire(t: &Table, count: u32) -> Result<(Vec<u32>, f64), MissionError> {
    let accepted = format!(
        "an array of motor numbers, each from 1 to count ({count}) and given once: the motors of the mount that fail to light"
    );
    let mut unlit: Vec<u32> = Vec::new();
    match t.raw("unlit") {
        None => {}
        Some(toml::Value::Array(items)) => {
            for item in items {
                let k = item
                    .as_integer()
                    .filter(|k| (1..=count as i64).contains(k))
                    .ok_or_else(|| t.error("unlit", item, accepted.as_str()))?;
                let k = (k - 1) as u32;
                if unlit.contains(&k) {
                    return Err(t.error("unlit", item, accepted.as_str()));
                }
                unlit.push(k);
            }
        }
        Some(other) => return Err(t.error("unlit", other, accepted.as_str())),
    }
    unlit.sort_unstable();
    let p = t.quantity_or("misfire_probability", D::Dimensionless, NONNEG, 0.0)?;
    if p >= 1.0 {
        return Err(t.error(
            "misfire_probability",
            p,
            "a probability from 0 up to (not including) 1: each motor's chance of failing to light in a Monte Carlo flight",
        ));
    }
    if p > 0.0 && !unlit.is_empty() {
        return Err(t.error(
            "misfire_probability",
            p,
            "no misfire_probability beside unlit: either the motors that fail to light (unlit), or each motor's chance of failing in a Monte Carlo run",
        ));
    }
    Ok((unlit, p))
}

/// `ignition = { after = "<event>", delay = <time> }`, the air-start of a motor above a stage.
fn parse_ignition(t: &Table) -> Result<(IgnitionSpec, Option<String>), MissionError> {
    const ACCEPTED: &str = "{ after = \"<stage>_separation\" or \"<stage>_burnout\", delay = <time> } (the stage below's separation or burnout, and the delay from it), { time = <flight time> } or { altitude = <height above the pad> }";
    match t.raw("ignition") {
        None => Ok((IgnitionSpec::Default, None)),
        Some(toml::Value::Table(_)) => {
            let it = t.opt_table("ignition")?.expect("checked to be a table");
            let out = if it.has("time") {
                let time_s = it.quantity("time", D::Time, POS)?;
                (IgnitionSpec::Time { time_s }, None)
            } else if it.has("altitude") {
                let height_m = it.quantity("altitude", D::Length, POS)?;
                (IgnitionSpec::Altitude { height_m }, None)
            } else {
                let after = it.string("after", ACCEPTED)?.to_string();
                let delay_s = it.quantity_or("delay", D::Time, NONNEG, 0.0)?;
                // Which stage's event it is is checked with the stages.
                let spec = if after.ends_with("_burnout") {
                    IgnitionSpec::AfterBurnout { delay_s }
                } else {
                    IgnitionSpec::AfterSeparation { delay_s }
                };
                (spec, Some(after))
            };
            let keys: &[&str] = match out.0 {
                IgnitionSpec::Time { .. } => &["time"],
                IgnitionSpec::Altitude { .. } => &["altitude"],
                _ => &["after", "delay"],
            };
            it.finish(keys)?;
            Ok(out)
        }
        Some(other) => Err(t.error("ignition", other, ACCEPTED)),
    }
}

/// `[motor]` (or a stage's): its mount, and its further mounts `[[motor.mounts]]` burning with it.
pub(crate) fn parse_motor(t: &Table) -> Result<MotorSpec, MissionError> {
    if t.has("ignition_delay") {
        return Err(t.error(
            "ignition_delay",
            "given",
            "ignition = { after = \"<stage>_separation\", delay = <time> } for the stage's motor; ignition_delay belongs to a further mount ([[motor.mounts]])",
        ));
    }
    let mut m = parse_mount(t)?;
    for mt in t.tables("mounts")? {
        for key in ["mounts", "ignition"] {
            if mt.has(key) {
                return Err(mt.error(
                    key,
                    "given",
                    "the keys of a motor without `mounts` or `ignition`: a further mount lights ignition_delay after the stage's own motor",
                ));
            }
        }
        let mut extra = parse_mount(&mt)?;
        extra.delay_in_stage_s = mt.quantity_or("ignition_delay", D::Time, NONNEG, 0.0)?;
        m.mounts.push(extra);
    }
    Ok(m)
}

/// One motor mount's keys.
fn parse_mount(t: &Table) -> Result<MotorSpec, MissionError> {
    if t.has("hybrid") {
        return parse_hybrid_motor(t);
    }
    let file_name = t.string(
        "file",
        "a thrust-curve file (.eng, .rse or a time,thrust .csv)",
    )?;
    let file = crate::paths::resolve(t.file(), &t.field_path("file"), file_name)?;
    let propellant_mass = match t.raw("propellant_mass") {
        None => PropellantMass::File,
        Some(toml::Value::String(s)) if s == "file" => PropellantMass::File,
        Some(toml::Value::String(s)) if s == "grain" => PropellantMass::Grain,
        Some(_) => PropellantMass::Value(t.quantity("propellant_mass", D::Mass, POS)?),
    };
    let grain = match t.opt_table("grain")? {
        None => {
            return Err(t.error(
                "grain",
                "(missing)",
                "a [motor.grain] table with model = \"bates\", \"cylinder\" or \"point\"",
            ))
        }
        Some(g) => {
            let model = g
                .opt_choice("model", &["bates", "cylinder", "point"])?
                .unwrap_or("bates");
            let spec = match model {
                "bates" => GrainSpec::Bates {
                    count: g.opt_u32("count", 1, 100)?.ok_or_else(|| {
                        g.error("count", "(missing)", "the number of grains, 1 to 100")
                    })?,
                    density_kg_m3: g.quantity("density", D::Density, POS)?,
                    outer_diameter_m: g.quantity("outer_diameter", D::Length, POS)?,
                    core_diameter_m: g.quantity("core_diameter", D::Length, NONNEG)?,
                    height_m: g.quantity("height", D::Length, POS)?,
                    separation_m: g.quantity_or("separation", D::Length, NONNEG, 0.0)?,
                    center_from_nozzle_m: g.quantity("center_from_nozzle", D::Length, NONNEG)?,
                },
                "cylinder" => GrainSpec::Cylinder {
                    length_m: g.quantity("length", D::Length, POS)?,
                    outer_diameter_m: g.quantity("outer_diameter", D::Length, POS)?,
                    core_diameter_m: g.quantity_or("core_diameter", D::Length, NONNEG, 0.0)?,
                    center_from_nozzle_m: g.quantity("center_from_nozzle", D::Length, NONNEG)?,
                },
                _ => GrainSpec::Point {
                    center_from_nozzle_m: g.quantity("center_from_nozzle", D::Length, NONNEG)?,
                },
            };
            if let GrainSpec::Bates {
                outer_diameter_m,
                core_diameter_m,
                ..
            }
            | GrainSpec::Cylinder {
                outer_diameter_m,
                core_diameter_m,
                ..
            } = &spec
            {
                if core_diameter_m >= outer_diameter_m {
                    return Err(g.error(
                        "core_diameter",
                        core_diameter_m,
                        format!("less than outer_diameter ({outer_diameter_m} m)"),
                    ));
                }
            }
            g.finish(&[
                "model",
                "count",
                "density",
                "outer_diameter",
                "core_diameter",
                "height",
                "separation",
                "center_from_nozzle",
                "length",
            ])?;
            spec
        }
    };
    let (ignition, ignition_after) = parse_ignition(t)?;
    let (count, cluster_radius_m) = parse_cluster(t)?;
    let (unlit, misfire_probability) = parse_misfire(t, count)?;
    let m = MotorSpec {
        file,
        position_m: t.quantity("position", D::Length, POS)?,
        dry_mass_kg: t.quantity("dry_mass", D::Mass, POS)?,
        dry_center_from_nozzle_m: t.quantity("dry_center_from_nozzle", D::Length, NONNEG)?,
        dry_inertia_axial_kgm2: t.quantity("dry_inertia_axial", D::Inertia, NONNEG)?,
        dry_inertia_transverse_kgm2: t.quantity("dry_inertia_transverse", D::Inertia, NONNEG)?,
        propellant_mass,
        nozzle_exit_diameter_m: t.opt_quantity("nozzle_exit_diameter", D::Length, POS)?,
        grain,
        thrust_scale: t.quantity_or("thrust_scale", D::Dimensionless, POS, 1.0)?,
        hybrid: None,
        ignition,
        ignition_after,
        count,
        cluster_radius_m,
        unlit,
        misfire_probability,
        mounts: Vec::new(),
        delay_in_stage_s: 0.0,
    };
    // Read by `parse_motor`: the further mounts, and a further mount's delay.
    let _ = (t.raw("mounts"), t.raw("ignition_delay"));
    t.finish(&[
        "mounts",
        "ignition_delay",
        "count",
        "cluster_radius",
        "unlit",
        "misfire_probability",
        "ignition",
        "hybrid",
        "thrust_scale",
        "file",
        "position",
        "dry_mass",
        "dry_center_from_nozzle",
        "dry_inertia_axial",
        "dry_inertia_transverse",
        "propellant_mass",
        "nozzle_exit_diameter",
        "grain",
    ])?;
    Ok(m)
}

/// The `[[parachutes]]` of table `t`, their names unique (`accepted` says so in the error).
pub(crate) fn parse_parachutes(
    t: &Table,
    accepted: &str,
) -> Result<Vec<ParachuteSpec>, MissionError> {
    let parachutes = t
        .tables("parachutes")?
        .iter()
        .map(parse_parachute)
        .collect::<Result<Vec<_>, _>>()?;
    for (i, p) in parachutes.iter().enumerate() {
        if parachutes[..i].iter().any(|q| q.name == p.name) {
            return Err(t.error(
                &format!("parachutes[{i}].name"),
                format!("\"{}\"", p.name),
                accepted,
            ));
        }
    }
    Ok(parachutes)
}

fn parse_parachute(t: &Table) -> Result<ParachuteSpec, MissionError> {
    let name = t
        .string("name", "a name such as \"drogue\" or \"main\"")?
        .to_string();
    let trigger = match t.raw("trigger") {
        None => return Err(t.error("trigger", "(missing)", "\"apogee\", { altitude = <height above the pad> }, or { after = \"<event>\", delay = <time> }")),
        Some(toml::Value::String(s)) if s == "apogee" => TriggerSpec::Apogee,
        Some(toml::Value::Table(_)) => {
            let tr = t.opt_table("trigger")?.expect("checked to be a table");
            let trig = if tr.has("altitude") {
                TriggerSpec::Altitude { altitude_agl_m: tr.quantity("altitude", D::Length, POS)? }
            } else if tr.has("after") {
                let event = tr.string("after", "an event name: rail_exit, burnout, apogee or another parachute's name")?.to_string();
                TriggerSpec::After { event, delay_s: tr.quantity_or("delay", D::Time, NONNEG, 0.0)? }
            } else {
                return Err(tr.error("altitude", "(missing)", "altitude = <height above the pad while descending>, or after = \"<event>\" with delay = <time>"));
            };
            tr.finish(&["altitude", "after", "delay"])?;
            trig
        }
        Some(other) => return Err(t.error("trigger", other, "\"apogee\", { altitude = <height above the pad> }, or { after = \"<event>\", delay = <time> }")),
    };
    let releases = match t.raw("releases") {
        None => Vec::new(),
        Some(toml::Value::String(s)) => vec![s.clone()],
        Some(toml::Value::Array(a)) if a.iter().all(|v| v.is_str()) => a
            .iter()
            .filter_map(|v| v.as_str().map(str::to_string))
            .collect(),
        Some(other) => {
            return Err(t.error(
                "releases",
                other,
                "the name (or an array of names) of parachutes cut away when this one opens",
            ))
        }
    };
    let p = ParachuteSpec {
        name,
        cd_s_m2: t.quantity("cd_s", D::Area, POS)?,
        trigger,
        lag_s: t.quantity_or("lag", D::Time, NONNEG, 0.0)?,
        releases,
    };
    t.finish(&["name", "cd_s", "trigger", "lag", "releases"])?;
    Ok(p)
}

fn parse_simulation(t: &Table) -> Result<SimulationSpec, MissionError> {
    let d = SimulationSpec::default();
    let integrator = match t
        .opt_choice("integrator", &["adaptive", "fixed"])?
        .unwrap_or("adaptive")
    {
        "fixed" => IntegratorKind::Fixed,
        _ => IntegratorKind::Adaptive,
    };
    let method = match t.opt_choice("method", &["dormand_prince", "rkf45"])? {
        Some("dormand_prince") => MethodSpec::DormandPrince,
        Some(_) => MethodSpec::Fehlberg,
        None if integrator == IntegratorKind::Fixed => MethodSpec::Fehlberg,
        None => MethodSpec::DormandPrince,
    };
    let s = SimulationSpec {
        integrator,
        method,
        rtol: t.quantity_or("rtol", D::Dimensionless, Bound::Range(1e-14, 0.1), d.rtol)?,
        atol: t.quantity_or("atol", D::Dimensionless, Bound::Range(1e-14, 10.0), d.atol)?,
        max_step_s: t.quantity_or("max_step", D::Time, POS, d.max_step_s)?,
        fixed_step_s: t.quantity_or("step", D::Time, Bound::Range(1e-5, 1.0), d.fixed_step_s)?,
        output_rate_hz: t.quantity_or(
            "output_rate",
            D::Dimensionless,
            Bound::Range(0.01, 10000.0),
            d.output_rate_hz,
        )?,
        descent_output_rate_hz: t.quantity_or(
            "descent_output_rate",
            D::Dimensionless,
            Bound::Range(0.001, 10000.0),
            d.descent_output_rate_hz,
        )?,
        max_time_s: t.quantity_or("max_time", D::Time, POS, d.max_time_s)?,
        earth: match t
            .opt_choice("earth", &["wgs84", "flat"])?
            .unwrap_or("wgs84")
        {
            "flat" => EarthSpec::Flat,
            _ => EarthSpec::Wgs84,
        },
        earth_rotation: t.opt_bool("earth_rotation")?.unwrap_or(d.earth_rotation),
    };
    t.finish(&[
        "integrator",
        "method",
        "rtol",
        "atol",
        "max_step",
        "step",
        "output_rate",
        "descent_output_rate",
        "max_time",
        "earth",
        "earth_rotation",
    ])?;
    Ok(s)
}
