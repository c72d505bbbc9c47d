//! Building a validated spec into the models a flight needs. Files the spec names (thrust curve, drag tables)
//! are read here, once.

use crate::aero_build::{aero_table, aft_end, AirframeParts, AirframeSource};
use crate::cache::cached;
pub use crate::cache::BuildCache;
use crate::error::MissionError;
use crate::geometry::check_geometry;
use crate::motor_build::mounts;
use crate::spec::*;
use apogee_environment::weather::{
    parse_profile_csv, parse_wyoming_sounding, read_reanalysis, Profile,
};
use apogee_environment::{
    Atmosphere, DrydenField, DrydenSpec, Earth, EarthKind, Geodetic, HumidityInput, Severity,
    SiteConditions, StandardAtmosphere, Wind,
};
use apogee_flight::{Aerodynamics, Mission, Parachute, Rail, SimOptions, Site, Trigger, Vehicle};
use apogee_numerics::{Method, Solver, StepControl};

pub(crate) fn model_err(
    spec: &MissionSpec,
    field: &str,
    message: impl std::fmt::Display,
) -> MissionError {
    MissionError::Model {
        file: spec.file.display().to_string(),
        field: field.to_string(),
        message: message.to_string(),
    }
}

/// Build the flight models of a validated mission spec.
pub fn build(spec: &MissionSpec) -> Result<Mission, MissionError> {
    build_with(spec, None)
}

/// [`build`], sharing files and models with other builds through `cache`.
pub fn build_cached(spec: &MissionSpec, cache: &BuildCache) -> Result<Mission, MissionError> {
    build_with(spec, Some(cache))
}

fn build_with(spec: &MissionSpec, cache: Option<&BuildCache>) -> Result<Mission, MissionError> {
    let site = Site {
        latitude_deg: spec.site.latitude_deg,
        longitude_deg: spec.site.longitude_deg,
        elevation_m: spec.site.elevation_m,
        launch_time: spec.site.launch_time.clone(),
    };
    let pad = Geodetic {
        latitude_rad: site.latitude_deg.to_radians(),
        longitude_rad: site.longitude_deg.to_radians(),
        height_m: site.elevation_m,
    };
    let earth = Earth::new(
        match spec.simulation.earth {
            EarthSpec::Flat => EarthKind::Flat,
            EarthSpec::Wgs84 => EarthKind::Wgs84,
        },
        pad,
    );
    let (atmosphere, profile) = cached(
        cache.map(|c| &c.atmospheres),
        || {
            format!(
                "{:?}|{:?}|{:?}",
                spec.atmosphere, spec.site, spec.simulation.earth
            )
        },
        || build_atmosphere(spec),
    )?;
    let wind = match &spec.wind {
        WindSpec::Calm => Wind::Calm,
        WindSpec::Weather => {
            let p = profile.as_ref().ok_or_else(|| {
                model_err(
                    spec,
                    "wind.model",
                    "\"weather\" needs a weather file in [atmosphere]",
                )
            })?;
            Wind::table(
                p.altitude_m.clone(),
                p.wind_east_mps.clone(),
                p.wind_north_mps.clone(),
            )
            .map_err(|e| model_err(spec, "wind", e))?
        }
        WindSpec::Constant {
            speed_mps,
            from_deg,
        } => {
            let (east_mps, north_mps) = Wind::from_speed_direction(*speed_mps, *from_deg);
            Wind::Constant {
                east_mps,
                north_mps,
            }
        }
        WindSpec::PowerLaw {
            speed_mps,
            from_deg,
            reference_height_m,
            exponent,
        } => Wind::power_law(
            site.elevation_m,
            *reference_height_m,
            *speed_mps,
            *from_deg,
            *exponent,
        )
        .map_err(|er| model_err(spec, "wind", er))?,
        WindSpec::LogLaw {
            speed_mps,
            from_deg,
            reference_height_m,
            roughness_m,
        } => Wind::log_law(
            site.elevation_m,
            *reference_height_m,
            *speed_mps,
            *from_deg,
            *roughness_m,
        )
        .map_err(|er| model_err(spec, "wind", er))?,
        WindSpec::Table {
            reference,
            height_m,
            speed_mps,
            from_deg,
        } => {
            let offset = if *reference == HeightReference::AboveGround {
                site.elevation_m
            } else {
                0.0
            };
            let (mut e, mut n) = (Vec::new(), Vec::new());
            for (s, d) in speed_mps.iter().zip(from_deg) {
                let (a, b) = Wind::from_speed_direction(*s, *d);
                e.push(a);
                n.push(b);
            }
            Wind::table(height_m.iter().map(|h| h + offset).collect(), e, n)
                .map_err(|er| model_err(spec, "wind", er))?
        }
    };
    let turbulence = match &spec.turbulence {
        None => None,
        Some(t) => {
            // Wind at 20 ft (6.096 m) above the pad sets the low-altitude intensities and the gusts' axes.
            let w20 = wind.at(site.elevation_m + 6.096);
            let speed = t.wind_speed_20ft_mps.unwrap_or_else(|| w20.x.hypot(w20.y));
            let from_deg = (-w20.x).atan2(-w20.y).to_degrees().rem_euclid(360.0);
            let ds = DrydenSpec {
                wind_speed_20ft_mps: speed,
                severity: match t.severity {
                    SeveritySpec::Light => Severity::Light,
                    SeveritySpec::Moderate => Severity::Moderate,
                    SeveritySpec::Severe => Severity::Severe,
                },
                altitude_min_m: 0.0,
                altitude_max_m: t.max_altitude_m,
                spacing_m: t.spacing_m,
                seed: t.seed,
            };
            Some(cached(
                cache.map(|c| &c.turbulence),
                || format!("{ds:?}|{from_deg}"),
                || {
                    DrydenField::generate(&ds, from_deg)
                        .map_err(|e| model_err(spec, "turbulence", e))
                },
            )?)
        }
    };
    let rail = Rail {
        length_m: spec.rail.length_m,
        elevation_deg: spec.rail.elevation_deg,
        azimuth_deg: spec.rail.azimuth_deg,
        buttons_m: spec.rail.buttons_m,
    };
    check_geometry(spec)?;
    let vehicle = build_vehicle(spec, cache)?;
    let stage_events: Vec<String> = spec
        .stages
        .iter()
        .flat_map(|st| ["separation", "burnout", "ignition"].map(|e| format!("{}_{e}", st.name)))
        .chain((!spec.stages.is_empty()).then(|| "ignition".to_string()))
        .chain(
            std::iter::once(&spec.rocket.pods)
                .chain(spec.stages.iter().map(|s| &s.pods))
                .flatten()
                .filter(|p| p.separation != SeparationSpec::Never)
                .map(|p| format!("{}_separation", p.name)),
        )
        .collect();
    let parachutes = build_parachutes(
        spec,
        &spec.parachutes,
        "parachutes",
        &["liftoff", "rail_exit", "burnout", "apogee"],
        &stage_events,
    )?;
    let (vehicle, stages) = if spec.stages.is_empty() {
        (vehicle, Vec::new())
    } else {
        crate::staging::build_stages(spec, vehicle, cache)?
    };
    let (vehicle, stages) = crate::staging::boosters(spec, vehicle, stages, cache)?;
    if rail.buttons_m[1] > vehicle.aft_nozzle_m() + 1e-9 {
        return Err(model_err(spec, "rail.buttons", format!("the aft button at {} m is behind the nozzle exit at {} m; buttons must be on the airframe", rail.buttons_m[1], vehicle.aft_nozzle_m())));
    }
    let sim = &spec.simulation;
    let method = match sim.method {
        MethodSpec::DormandPrince => Method::DormandPrince54,
        MethodSpec::Fehlberg => Method::Fehlberg45,
    };
    let control = |h_max: f64| match sim.integrator {
        IntegratorKind::Fixed => StepControl::Fixed {
            h: sim.fixed_step_s,
        },
        IntegratorKind::Adaptive => StepControl::Adaptive {
            rtol: sim.rtol,
            atol: sim.atol,
            h_init: 0.0,
            h_min: 1e-10,
            h_max,
        },
    };
    let options = SimOptions {
        solver: Solver {
            method,
            control: control(sim.max_step_s),
            max_steps: 2_000_000,
        },
        // Under parachutes the state changes slowly and a landing point to the millimetre is plenty:
        // the descent uses 100 times the ascent's tolerances and steps of up to 10 s.
        descent_solver: Solver {
            method,
            control: match control(sim.max_step_s.max(10.0)) {
                StepControl::Adaptive {
                    rtol,
                    atol,
                    h_init,
                    h_min,
                    h_max,
                } => StepControl::Adaptive {
                    rtol: (rtol * 100.0).min(1e-3),
                    atol: (atol * 100.0).min(1e-2),
                    h_init,
                    h_min,
                    h_max,
                },
                fixed => fixed,
            },
            max_steps: 2_000_000,
        },
        output_rate_hz: sim.output_rate_hz,
        descent_output_rate_hz: sim.descent_output_rate_hz,
        max_time_s: sim.max_time_s,
        earth_rotation: sim.earth_rotation,
    };
    options
        .solver
        .validate()
        .map_err(|e| model_err(spec, "simulation", e))?;
    Ok(Mission {
        name: spec.name.clone(),
        site,
        earth,
        atmosphere,
        wind,
        turbulence,
        rail,
        vehicle,
        parachutes,
        options,
        stages,
        perturbation: Default::default(),
    })
}

/// A body's parachutes, their releases and the events their delayed triggers name checked (`field`: where they
/// are in the mission, e.g. `parachutes`, `stages[0].parachutes`).
pub(crate) fn build_parachutes(
    spec: &MissionSpec,
    specs: &[ParachuteSpec],
    field: &str,
    events: &[&str],
    more_events: &[String],
) -> Result<Vec<Parachute>, MissionError> {
    let parachutes = specs
        .iter()
        .map(|p| Parachute {
            name: p.name.clone(),
            cd_s_m2: p.cd_s_m2,
            lag_s: p.lag_s,
            releases: p.releases.clone(),
            trigger: match &p.trigger {
                TriggerSpec::Apogee => Trigger::Apogee,
                TriggerSpec::Altitude { altitude_agl_m } => Trigger::AltitudeDescending {
                    altitude_agl_m: *altitude_agl_m,
                },
                TriggerSpec::After { event, delay_s } => Trigger::After {
                    event: event.clone(),
                    delay_s: *delay_s,
                },
            },
        })
        .collect::<Vec<_>>();
    for (i, p) in parachutes.iter().enumerate() {
        for (k, r) in p.releases.iter().enumerate() {
            if r == &p.name || !parachutes.iter().any(|q| &q.name == r) {
                return Err(MissionError::Field {
                    file: spec.file.display().to_string(),
                    field: format!("{field}[{i}].releases[{k}]"),
                    value: format!("\"{r}\""),
                    accepted: "the name of another parachute of this mission".into(),
                });
            }
        }
        if let Trigger::After { event, .. } = &p.trigger {
            let known = events.contains(&event.as_str())
                || more_events.contains(event)
                || parachutes
                    .iter()
                    .any(|q| &q.name == event && q.name != p.name);
            if !known {
                return Err(MissionError::Field {
                    file: spec.file.display().to_string(),
                    field: format!("{field}[{i}].trigger.after"),
                    value: format!("\"{event}\""),
                    accepted: format!(
                        "{}, or another parachute's name",
                        events
                            .iter()
                            .copied()
                            .chain(more_events.iter().map(String::as_str))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        }
    }
    Ok(parachutes)
}

/// The atmosphere, and the weather profile it came from (for its winds).
fn build_atmosphere(spec: &MissionSpec) -> Result<(Atmosphere, Option<Profile>), MissionError> {
    match &spec.atmosphere {
        AtmosphereSpec::Standard => Ok((Atmosphere::Standard(StandardAtmosphere), None)),
        AtmosphereSpec::Site {
            temperature_k,
            pressure_pa,
            humidity,
        } => {
            let c = SiteConditions {
                elevation_m: spec.site.elevation_m,
                temperature_k: *temperature_k,
                pressure_pa: *pressure_pa,
                humidity: humidity.map(|h| match h {
                    HumiditySpec::Relative(r) => HumidityInput::Relative(r),
                    HumiditySpec::DewPoint(d) => HumidityInput::DewPoint(d),
                }),
            };
            Ok((
                Atmosphere::site(&c).map_err(|e| model_err(spec, "atmosphere", e))?,
                None,
            ))
        }
        AtmosphereSpec::Weather { file, format, time } => {
            let name = file.display().to_string();
            let profile = match format {
                WeatherFormat::Reanalysis => {
                    let when = time.as_ref().or(spec.site.launch_time.as_ref()).ok_or_else(|| {
                        model_err(spec, "site.launch_time", "a reanalysis or forecast file needs the launch date and time: give site.launch_time (or atmosphere.time)")
                    })?;
                    let t = crate::time::parse_utc(when).map_err(|e| model_err(spec, "site.launch_time", e))?;
                    read_reanalysis(file, spec.site.latitude_deg, spec.site.longitude_deg, t)
                }
                WeatherFormat::Wyoming | WeatherFormat::Csv => {
                    let text = std::fs::read_to_string(file).map_err(|e| MissionError::Io { file: name.clone(), message: e.to_string() })?;
                    if *format == WeatherFormat::Wyoming {
                        parse_wyoming_sounding(&text, &name)
                    } else {
                        parse_profile_csv(&text, &name, spec.site.elevation_m)
                    }
                }
            }
            .map_err(|e| model_err(spec, "atmosphere.file", e))?;
            let atmosphere =
                Atmosphere::profile(&profile).map_err(|e| model_err(spec, "atmosphere.file", e))?;
            Ok((atmosphere, Some(profile)))
        }
    }
}

fn build_vehicle(spec: &MissionSpec, cache: Option<&BuildCache>) -> Result<Vehicle, MissionError> {
    let r = &spec.rocket;
    let source = AirframeSource {
        nose: Some(&r.nose),
        reference_diameter_m: r.reference_diameter_m,
        reynolds_length_m: None,
    };
    let parts = [AirframeParts {
        offset_m: 0.0,
        body_tubes: &r.body_tubes,
        transitions: &r.transitions,
        fins: &r.fins,
        tube_fins: &r.tube_fins,
    }];
    let table = aero_table(
        spec,
        Some(&source),
        &parts,
        &r.drag,
        r.rasaero.as_ref(),
        spec.motor.nozzle_exit_equivalent_m(),
        "rocket",
        "drag",
        cache,
    )?;
    let mounts = mounts(spec, &spec.motor, "motor", 0.0, cache)?;
    let length = r.nose.length_m.max(aft_end(&parts[0]));
    let pods = crate::pod_build::pod_sets(
        spec,
        &r.pods,
        "rocket",
        0.0,
        table.reference_diameter_m(),
        length,
        cache,
    )?;
    let mut aero = Aerodynamics::from_shared(table);
    aero.drag_scale = r.drag_scale;
    let rocket = Vehicle::with_mounts(
        r.mass_kg,
        r.center_of_mass_m,
        r.inertia_axial_kgm2,
        r.inertia_transverse_kgm2,
        mounts,
        aero,
    )
    .map_err(|e| model_err(spec, "motor", e))?;
    // The pods that stay on; boosters are added to the stack on the pad (`staging::boosters`).
    let stay: Vec<_> = pods.iter().filter(|p| !p.separates()).collect();
    crate::pod_build::carrying(spec, &rocket, &stay)
}
