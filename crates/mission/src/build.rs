//! Building a validated spec into the models a flight needs. Files the spec names (thrust curve, drag tables)
//! are read here, once.

use crate::cache::cached;
pub use crate::cache::BuildCache;
use crate::error::MissionError;
use crate::geometry::{check_geometry, geometry_err};
use crate::spec::*;
use apogee_aero::{
    default_mach_grid, AeroTable, Airframe, AxialInput, Barrowman, Component, DragTable,
    NormalInput, NoseShape, DEFAULT_ALPHA_DEG,
};
use apogee_environment::weather::{
    parse_profile_csv, parse_wyoming_sounding, read_reanalysis, Profile,
};
use apogee_environment::{
    Atmosphere, DrydenField, DrydenSpec, Earth, EarthKind, Geodetic, HumidityInput, Severity,
    SiteConditions, StandardAtmosphere, Wind,
};
use apogee_flight::{Aerodynamics, Mission, Parachute, Rail, SimOptions, Site, Trigger, Vehicle};
use apogee_numerics::{Method, Solver, StepControl};
use apogee_propulsion::{read_engine_file, DryMass, GrainModel, MotorCurve};
use std::sync::Arc;

/// Launch guides for the drag build-up (OpenRocket technical documentation sec. 3.4.6): a lug's frontal
/// area by eq. 3.96 with l/d its length over outer diameter; a rail button as a pin as long as it is wide
/// (l/d = 1) with its frontal area width x height.
fn launch_guides(g: &GuideSpec) -> apogee_aero::LaunchGuides {
    match *g {
        GuideSpec::Lugs {
            count,
            outer_diameter_m,
            inner_diameter_m,
            length_m,
        } => apogee_aero::LaunchGuides {
            count,
            frontal_area_m2: apogee_aero::buildup::launch_lug_area(
                outer_diameter_m / 2.0,
                inner_diameter_m / 2.0,
                length_m,
            ),
            length_over_diameter: length_m / outer_diameter_m,
        },
        GuideSpec::Buttons {
            count,
            diameter_m,
            height_m,
        } => apogee_aero::LaunchGuides {
            count,
            frontal_area_m2: diameter_m * height_m,
            length_over_diameter: 1.0,
        },
    }
}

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
    if rail.buttons_m[1] > vehicle.motor_position_m + 1e-9 {
        return Err(model_err(spec, "rail.buttons", format!("the aft button at {} m is behind the nozzle exit at {} m; buttons must be on the airframe", rail.buttons_m[1], vehicle.motor_position_m)));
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

/// The atmosphere, and the weather profile it came from (for its winds).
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

fn nose_shape(s: &NoseShapeSpec) -> NoseShape {
    match *s {
        NoseShapeSpec::Conical => NoseShape::Conical,
        NoseShapeSpec::TangentOgive => NoseShape::TangentOgive,
        NoseShapeSpec::SecantOgive { radius_m } => NoseShape::SecantOgive { radius_m },
        NoseShapeSpec::VonKarman => NoseShape::VonKarman,
        NoseShapeSpec::LvHaack => NoseShape::LvHaack,
        NoseShapeSpec::Elliptical => NoseShape::Elliptical,
        NoseShapeSpec::Parabolic { k } => NoseShape::Parabolic { k },
        NoseShapeSpec::PowerSeries { n } => NoseShape::PowerSeries { n },
    }
}

fn read_cd(
    spec: &MissionSpec,
    field: &str,
    src: &CdSource,
) -> Result<Vec<(f64, f64)>, MissionError> {
    match src {
        CdSource::Constant(c) => Ok(vec![(0.0, *c)]),
        CdSource::File(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| MissionError::Io {
                file: p.display().to_string(),
                message: e.to_string(),
            })?;
            apogee_aero::parse_mach_cd_csv(&text, &p.display().to_string())
                .map_err(|e| model_err(spec, field, e))
        }
    }
}

/// The top stage's nose and the reference diameter of an airframe that has it.
pub(crate) struct AirframeSource<'s> {
    pub nose: &'s NoseSpec,
    pub reference_diameter_m: Option<f64>,
}

/// Body tubes, transitions and fins of one stage, its positions `offset_m` aft of the nose tip.
#[derive(Debug, Clone)]
pub(crate) struct AirframeParts<'s> {
    pub offset_m: f64,
    pub body_tubes: &'s [BodyTubeSpec],
    pub transitions: &'s [TransitionSpec],
    pub fins: &'s [FinsSpec],
}

/// The body (nose, tubes, transitions) of an airframe in its own frame.
fn body_components(nose: Option<&NoseSpec>, parts: &[AirframeParts]) -> Vec<Component> {
    let mut components = Vec::new();
    if let Some(nose) = nose {
        components.push(Component::Nose {
            shape: nose_shape(&nose.shape),
            length_m: nose.length_m,
            base_diameter_m: nose.diameter_m,
            position_m: 0.0,
        });
    }
    for p in parts {
        for b in p.body_tubes {
            components.push(Component::BodyTube {
                length_m: b.length_m,
                diameter_m: b.diameter_m,
                position_m: p.offset_m + b.position_m,
            });
        }
        for t in p.transitions {
            components.push(Component::Transition {
                length_m: t.length_m,
                fore_diameter_m: t.fore_diameter_m,
                aft_diameter_m: t.aft_diameter_m,
                position_m: p.offset_m + t.position_m,
            });
        }
    }
    components
}

/// The aft end of an airframe's body parts, from its nose tip or forward end \[m\].
pub(crate) fn aft_end(parts: &AirframeParts) -> f64 {
    let tubes = parts.body_tubes.iter().map(|b| b.position_m + b.length_m);
    let transitions = parts.transitions.iter().map(|t| t.position_m + t.length_m);
    tubes.chain(transitions).fold(0.0, f64::max)
}

/// The aerodynamic table of an airframe: the top stage's nose (`source`, None for a spent stage alone) and its
/// parts, with the drag given or estimated from the geometry; `field` names the airframe in errors (`rocket`,
/// `stages[0]`) and `drag_key` its drag (`drag`, `stack_drag`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn aero_table(
    spec: &MissionSpec,
    source: Option<&AirframeSource>,
    parts: &[AirframeParts],
    drag_spec: &DragSpec,
    rasaero_source: Option<&RasAeroSource>,
    nozzle_exit_diameter_m: Option<f64>,
    field: &str,
    drag_key: &str,
    cache: Option<&BuildCache>,
) -> Result<Arc<AeroTable>, MissionError> {
    let aero_key = || {
        format!(
            "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}",
            source.map(|s| (s.nose, s.reference_diameter_m)),
            parts,
            drag_spec,
            rasaero_source,
            nozzle_exit_diameter_m,
            field,
            spec.site.elevation_m
        )
    };
    cached(cache.map(|c| &c.aero), aero_key, || {
        let mut components = body_components(source.map(|s| s.nose), parts);
        let max_d = components
            .iter()
            .map(|c| match c {
                Component::Nose {
                    base_diameter_m, ..
                } => *base_diameter_m,
                Component::BodyTube { diameter_m, .. } => *diameter_m,
                Component::Transition {
                    fore_diameter_m,
                    aft_diameter_m,
                    ..
                } => fore_diameter_m.max(*aft_diameter_m),
                _ => 0.0,
            })
            .fold(0.0, f64::max);
        let ref_d = source.and_then(|s| s.reference_diameter_m).unwrap_or(max_d);
        // The body profile without fins, to find the body diameter at each fin set.
        let body_only =
            Airframe::new(ref_d, components.clone()).map_err(|e| geometry_err(spec, e))?;
        for (offset, f) in parts
            .iter()
            .flat_map(|p| p.fins.iter().map(|f| (p.offset_m, f)))
        {
            let x = offset + f.position_m;
            let body_d = f
                .body_diameter_m
                .unwrap_or_else(|| 2.0 * body_only.radius_at(x + 0.5 * f.root_chord_m));
            components.push(Component::Fins {
                count: f.count,
                root_chord_m: f.root_chord_m,
                tip_chord_m: f.tip_chord_m,
                span_m: f.span_m,
                sweep_length_m: f.sweep_length_m,
                cant_rad: f.cant_deg.to_radians(),
                thickness_m: f.thickness_m,
                body_diameter_m: body_d,
                position_m: x,
            });
        }
        let airframe = Airframe::new(ref_d, components).map_err(|e| geometry_err(spec, e))?;
        let barrowman = Barrowman::new(&airframe);
        let rasaero = match rasaero_source {
            Some(src) => {
                let text = std::fs::read_to_string(&src.file).map_err(|e| MissionError::Io {
                    file: src.file.display().to_string(),
                    message: e.to_string(),
                })?;
                Some(
                    apogee_aero::parse_rasaero_csv(
                        &text,
                        &src.file.display().to_string(),
                        src.length_unit_m,
                    )
                    .map_err(|e| model_err(spec, &format!("{field}.{drag_key}.rasaero"), e))?,
                )
            }
            None => None,
        };
        // The estimate's skin friction, which the flight then evaluates in its own air.
        let mut friction = None;
        let drag = match (&rasaero, &drag_spec.estimate) {
            (Some(_), _) => None,
            (None, None) => {
                let off = read_cd(
                    spec,
                    &format!("{field}.{drag_key}.power_off"),
                    &drag_spec.power_off,
                )?;
                let on = match &drag_spec.power_on {
                    Some(s) => Some(read_cd(spec, &format!("{field}.{drag_key}.power_on"), s)?),
                    None => None,
                };
                Some(
                    DragTable::from_mach_cd(off, on)
                        .map_err(|e| model_err(spec, &format!("{field}.{drag_key}"), e))?,
                )
            }
            (None, Some(est)) => {
                use apogee_aero::{BuildupOptions, DragBuildup, FinProfile, Finish};
                let options = BuildupOptions {
                    finish: match est.finish {
                        FinishSpec::Polished => Finish::Polished,
                        FinishSpec::SmoothPaint => Finish::SmoothPaint,
                        FinishSpec::RegularPaint => Finish::RegularPaint,
                        FinishSpec::Unfinished => Finish::Unfinished,
                        FinishSpec::Rough => Finish::Rough,
                    },
                    fin_profile: match est.fin_profile {
                        FinProfileSpec::Square => FinProfile::Square,
                        FinProfileSpec::Rounded => FinProfile::Rounded,
                        FinProfileSpec::Airfoil => FinProfile::Airfoil,
                    },
                    nozzle_exit_diameter_m: est.nozzle_exit_diameter_m.or(nozzle_exit_diameter_m),
                    altitude_m: spec.site.elevation_m,
                    launch_guides: est.launch_guides.iter().map(launch_guides).collect(),
                    ..BuildupOptions::default()
                };
                let buildup = DragBuildup::new(&airframe, &options);
                friction = Some(buildup.friction_model());
                Some(
                    buildup
                        .table(&default_mach_grid())
                        .map_err(|e| model_err(spec, &format!("{field}.{drag_key}.estimate"), e))?,
                )
            }
        };
        // The table's Mach grid: the default one plus every Mach number of the given data, so that a given curve's
        // points are kept exactly.
        let mut machs = default_mach_grid();
        if let Some(d) = &drag {
            machs.extend(
                d.points(false)
                    .iter()
                    .chain(d.points(true).iter())
                    .map(|p| p.0),
            );
        }
        if let Some(t) = &rasaero {
            machs.extend(t.mach.iter().copied());
        }
        machs.retain(|m| m.is_finite() && *m >= 0.0);
        machs.sort_by(f64::total_cmp);
        machs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let axial = match (&rasaero, &drag) {
            (Some(t), _) => AxialInput::RasAero(t),
            (None, Some(d)) => AxialInput::Drag(d, drag_spec.estimate.is_some()),
            (None, None) => {
                return Err(model_err(
                    spec,
                    &format!("{field}.{drag_key}"),
                    "no drag data; accepted: a drag coefficient, a Mach,Cd CSV file, rasaero = \"<export>\" or estimate = true",
                ))
            }
        };
        let normal = match (&rasaero, rasaero_source) {
            (Some(t), Some(src)) if src.normal_force => NormalInput::RasAero(t),
            _ => NormalInput::Estimated,
        };
        let table = AeroTable::build(&barrowman, axial, normal, &machs, &DEFAULT_ALPHA_DEG)
            .map_err(|e| model_err(spec, field, e))?;
        let table = match friction {
            Some(f) => table.with_friction(f),
            None => table,
        };
        Ok(Arc::new(table))
    })
}

fn build_vehicle(spec: &MissionSpec, cache: Option<&BuildCache>) -> Result<Vehicle, MissionError> {
    let r = &spec.rocket;
    let source = AirframeSource {
        nose: &r.nose,
        reference_diameter_m: r.reference_diameter_m,
    };
    let parts = [AirframeParts {
        offset_m: 0.0,
        body_tubes: &r.body_tubes,
        transitions: &r.transitions,
        fins: &r.fins,
    }];
    let table = aero_table(
        spec,
        Some(&source),
        &parts,
        &r.drag,
        r.rasaero.as_ref(),
        spec.motor.nozzle_exit_diameter_m,
        "rocket",
        "drag",
        cache,
    )?;
    let m = &spec.motor;
    let motor = motor_curve(spec, m, "motor", cache)?;
    let mut aero = Aerodynamics::from_shared(table);
    aero.drag_scale = r.drag_scale;
    let mut v = Vehicle::new(
        r.mass_kg,
        r.center_of_mass_m,
        r.inertia_axial_kgm2,
        r.inertia_transverse_kgm2,
        motor,
        m.position_m,
        aero,
    )
    .map_err(|e| model_err(spec, "motor", e))?;
    v.thrust_scale = m.thrust_scale;
    Ok(v)
}

/// A motor's curve: its thrust-curve file with the grain model, or its hybrid engine fired (shared between
/// builds); `field` names it in errors (`motor`, `stages[0].motor`).
pub(crate) fn motor_curve(
    spec: &MissionSpec,
    m: &MotorSpec,
    field: &str,
    cache: Option<&BuildCache>,
) -> Result<MotorCurve, MissionError> {
    match &m.hybrid {
        Some(h) => hybrid_motor(spec, h, field, cache),
        None => solid_motor(spec, m, field, cache),
    }
}

/// A solid motor: its thrust-curve file with the grain model (shared between builds).
fn solid_motor(
    spec: &MissionSpec,
    m: &MotorSpec,
    field: &str,
    cache: Option<&BuildCache>,
) -> Result<MotorCurve, MissionError> {
    let engine = cached(
        cache.map(|c| &c.engines),
        || m.file.display().to_string(),
        || {
            read_engine_file(&m.file)
                .map(Arc::new)
                .map_err(|e| model_err(spec, &format!("{field}.file"), e))
        },
    )?;
    let grain = match &m.grain {
        GrainSpec::Bates {
            count,
            density_kg_m3,
            outer_diameter_m,
            core_diameter_m,
            height_m,
            separation_m,
            center_from_nozzle_m,
        } => GrainModel::Bates {
            count: *count,
            density_kg_m3: *density_kg_m3,
            outer_radius_m: outer_diameter_m / 2.0,
            inner_radius_m: core_diameter_m / 2.0,
            height_m: *height_m,
            separation_m: *separation_m,
            center_from_nozzle_m: *center_from_nozzle_m,
        },
        GrainSpec::Cylinder {
            length_m,
            outer_diameter_m,
            core_diameter_m,
            center_from_nozzle_m,
        } => GrainModel::UniformCylinder {
            length_m: *length_m,
            outer_radius_m: outer_diameter_m / 2.0,
            inner_radius_m: core_diameter_m / 2.0,
            center_from_nozzle_m: *center_from_nozzle_m,
        },
        GrainSpec::Point {
            center_from_nozzle_m,
        } => GrainModel::PointMass {
            center_from_nozzle_m: *center_from_nozzle_m,
        },
    };
    let propellant = match m.propellant_mass {
        PropellantMass::Value(v) => v,
        PropellantMass::Grain => grain.propellant_mass_from_geometry().ok_or_else(|| model_err(spec, &format!("{field}.propellant_mass"), "\"grain\" needs a bates grain model with a density; give a mass instead"))?,
        PropellantMass::File => engine.propellant_mass_kg.ok_or_else(|| model_err(spec, &format!("{field}.propellant_mass"), format!("the file {} gives no propellant mass; write propellant_mass = <mass> or \"grain\"", m.file.display())))?,
    };
    let dry = DryMass {
        mass_kg: m.dry_mass_kg,
        center_from_nozzle_m: m.dry_center_from_nozzle_m,
        inertia_axial_kgm2: m.dry_inertia_axial_kgm2,
        inertia_transverse_kgm2: m.dry_inertia_transverse_kgm2,
    };
    let exit_area = m
        .nozzle_exit_diameter_m
        .map(|d| std::f64::consts::PI * d * d / 4.0);
    let motor_key = || {
        let mut key = m.clone();
        // Applied by the vehicle, not part of the curve.
        key.thrust_scale = 1.0;
        key.ignition_after = None;
        key.ignition_delay_s = 0.0;
        format!("{key:?}")
    };
    cached(cache.map(|c| &c.motors), motor_key, || {
        MotorCurve::solid(
            &engine.name,
            &engine.curve,
            propellant,
            dry,
            &grain,
            exit_area,
        )
        .map_err(|e| model_err(spec, field, e))
    })
}

/// A mission's hybrid engine fired, as a motor curve (shared between builds with the same engine).
fn hybrid_motor(
    spec: &MissionSpec,
    h: &HybridSpec,
    field: &str,
    cache: Option<&BuildCache>,
) -> Result<MotorCurve, MissionError> {
    let key = || format!("hybrid {:?}", h.engine);
    cached(cache.map(|c| &c.motors), key, || {
        use apogee_propulsion::hybrid::combustion_table::{CombustionTable, DEFAULT_POINTS};
        let e = &h.engine;
        // One combustion table per propellant pair, shared between builds.
        let table = cached(
            cache.map(|c| &c.combustion),
            || format!("{:?}|{:?}", e.oxidizer, e.fuel),
            || {
                CombustionTable::build(&e.oxidizer, &e.fuel, DEFAULT_POINTS.0, DEFAULT_POINTS.1)
                    .map(Arc::new)
                    .map_err(|err| model_err(spec, &format!("{field}.hybrid"), err))
            },
        )?;
        let run = e.engine.run(&table).map_err(|err| {
            model_err(
                spec,
                &format!("{field}.hybrid"),
                format!("{}: {err}", h.source),
            )
        })?;
        run.motor_curve(&e.engine)
            .map_err(|err| model_err(spec, &format!("{field}.hybrid"), err))
    })
}
