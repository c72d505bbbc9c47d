//! The aerodynamics of an airframe built from the mission: its components (the top stage's nose, and each
//! stage's tubes, transitions and fins at its offset), the drag given or estimated from the geometry, and the
//! aerodynamic table every source becomes (shared between builds).

use crate::build::{model_err, BuildCache};
use crate::cache::cached;
use crate::error::MissionError;
use crate::geometry::geometry_err;
use crate::spec::*;
use apogee_aero::{
    default_mach_grid, AeroTable, Airframe, AxialInput, Barrowman, Component, DragTable,
    NormalInput, NoseShape, DEFAULT_ALPHA_DEG,
};
use std::sync::Arc;

/// Launch guides for the drag build-up: a lug's frontal area by OpenRocket's eq. 3.96 with l/d its length over
/// outer diameter (its drag by eq. 3.95); a rail button's frontal area width x height, the button standing in the
/// body's boundary layer `buttons_x_m` from the nose tip (`apogee_aero::buildup::rail_button_cd`).
fn launch_guides(g: &GuideSpec, buttons_x_m: f64) -> apogee_aero::LaunchGuides {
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
            in_boundary_layer: None,
        },
        GuideSpec::Buttons {
            count,
            diameter_m,
            height_m,
        } => apogee_aero::LaunchGuides {
            count,
            frontal_area_m2: diameter_m * height_m,
            length_over_diameter: 1.0,
            in_boundary_layer: Some(apogee_aero::BoundaryLayerPlace {
                height_m,
                x_m: buttons_x_m,
            }),
        },
    }
}

fn finish(f: &FinishSpec) -> apogee_aero::Finish {
    match f {
        FinishSpec::Polished => apogee_aero::Finish::Polished,
        FinishSpec::SmoothPaint => apogee_aero::Finish::SmoothPaint,
        FinishSpec::RegularPaint => apogee_aero::Finish::RegularPaint,
        FinishSpec::Unfinished => apogee_aero::Finish::Unfinished,
        FinishSpec::Rough => apogee_aero::Finish::Rough,
    }
}

fn fin_profile(p: &FinProfileSpec) -> apogee_aero::FinProfile {
    match p {
        FinProfileSpec::Square => apogee_aero::FinProfile::Square,
        FinProfileSpec::Rounded => apogee_aero::FinProfile::Rounded,
        FinProfileSpec::Airfoil => apogee_aero::FinProfile::Airfoil,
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

/// The nose of an airframe that has one (the top stage's, a pod's), its reference diameter when given (else its
/// largest), and the length for its skin friction's Reynolds number when not its own (a pod's: the rocket's).
pub(crate) struct AirframeSource<'s> {
    pub nose: Option<&'s NoseSpec>,
    pub reference_diameter_m: Option<f64>,
    pub reynolds_length_m: Option<f64>,
}

/// Body tubes, transitions and fins of one stage, its positions `offset_m` aft of the nose tip.
#[derive(Debug, Clone)]
pub(crate) struct AirframeParts<'s> {
    pub offset_m: f64,
    pub body_tubes: &'s [BodyTubeSpec],
    pub transitions: &'s [TransitionSpec],
    pub fins: &'s [FinsSpec],
    pub tube_fins: &'s [TubeFinsSpec],
}

/// The body (nose, tubes, transitions) of an airframe in its own frame.
fn body_components(
    nose: Option<&NoseSpec>,
    parts: &[AirframeParts],
    overrides: &mut Vec<(usize, f64)>,
    finishes: &mut Vec<(usize, apogee_aero::Finish)>,
) -> Vec<Component> {
    let mut components = Vec::new();
    if let Some(nose) = nose {
        if let Some(cd) = nose.drag_override {
            overrides.push((components.len(), cd));
        }
        if let Some(f) = &nose.finish {
            finishes.push((components.len(), finish(f)));
        }
        components.push(Component::Nose {
            shape: nose_shape(&nose.shape),
            length_m: nose.length_m,
            base_diameter_m: nose.diameter_m,
            position_m: 0.0,
        });
    }
    for p in parts {
        for b in p.body_tubes {
            if let Some(cd) = b.drag_override {
                overrides.push((components.len(), cd));
            }
            if let Some(f) = &b.finish {
                finishes.push((components.len(), finish(f)));
            }
            components.push(Component::BodyTube {
                length_m: b.length_m,
                diameter_m: b.diameter_m,
                position_m: p.offset_m + b.position_m,
            });
        }
        for t in p.transitions {
            if let Some(cd) = t.drag_override {
                overrides.push((components.len(), cd));
            }
            if let Some(f) = &t.finish {
                finishes.push((components.len(), finish(f)));
            }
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
            "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}",
            source.map(|s| (s.nose, s.reference_diameter_m, s.reynolds_length_m)),
            parts,
            drag_spec,
            rasaero_source,
            nozzle_exit_diameter_m,
            field,
            spec.site.elevation_m,
            spec.rail.buttons_m
        )
    };
    cached(cache.map(|c| &c.aero), aero_key, || {
        // The components whose drag is given, by their index in the airframe.
        let mut overrides = Vec::new();
        let mut profiles = Vec::new();
        let mut finishes = Vec::new();
        let mut components = body_components(
            source.and_then(|s| s.nose),
            parts,
            &mut overrides,
            &mut finishes,
        );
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
        if ref_d.is_nan() || ref_d <= 0.0 {
            return Err(model_err(
                spec,
                field,
                "no body to take a reference diameter from: a nose, body tube or transition, or reference_diameter",
            ));
        }
        // The body profile without fins, to find the body diameter at each fin set.
        let body_only = if components.is_empty() {
            None
        } else {
            Some(Airframe::new(ref_d, components.clone()).map_err(|e| geometry_err(spec, e))?)
        };
        for (offset, f) in parts
            .iter()
            .flat_map(|p| p.fins.iter().map(|f| (p.offset_m, f)))
        {
            let x = offset + f.position_m;
            // Fins with no body (a pod of fins alone) stand alone: body diameter 0.
            let body_d = f.body_diameter_m.unwrap_or_else(|| {
                body_only
                    .as_ref()
                    .map_or(0.0, |b| 2.0 * b.radius_at(x + 0.5 * f.root_chord_m))
            });
            if let Some(cd) = f.drag_override {
                overrides.push((components.len(), cd));
            }
            if let Some(p) = &f.profile {
                profiles.push((components.len(), fin_profile(p)));
            }
            if let Some(fi) = &f.finish {
                finishes.push((components.len(), finish(fi)));
            }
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
        for (offset, t) in parts
            .iter()
            .flat_map(|p| p.tube_fins.iter().map(|t| (p.offset_m, t)))
        {
            let x = offset + t.position_m;
            let body_d = t.body_diameter_m.unwrap_or_else(|| {
                body_only
                    .as_ref()
                    .map_or(0.0, |b| 2.0 * b.radius_at(x + 0.5 * t.length_m))
            });
            if let Some(cd) = t.drag_override {
                overrides.push((components.len(), cd));
            }
            if let Some(f) = &t.finish {
                finishes.push((components.len(), finish(f)));
            }
            components.push(Component::TubeFins {
                count: t.count,
                length_m: t.length_m,
                outer_diameter_m: t.outer_diameter_m,
                inner_diameter_m: t.inner_diameter_m,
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
                use apogee_aero::{BuildupOptions, DragBuildup};
                // The rail buttons stand where `[rail] buttons` puts them on an airframe from the nose tip; on a
                // body flying alone (a spent stage, a pod), at the middle of its length.
                let buttons_x = match source.and_then(|s| s.nose) {
                    Some(_) => 0.5 * (spec.rail.buttons_m[0] + spec.rail.buttons_m[1]),
                    None => 0.5 * airframe.length(),
                };
                let options = BuildupOptions {
                    finish: finish(&est.finish),
                    fin_profile: fin_profile(&est.fin_profile),
                    fin_profiles: profiles.clone(),
                    finishes: finishes.clone(),
                    nozzle_exit_diameter_m: est.nozzle_exit_diameter_m.or(nozzle_exit_diameter_m),
                    altitude_m: spec.site.elevation_m,
                    launch_guides: est
                        .launch_guides
                        .iter()
                        .map(|g| launch_guides(g, buttons_x))
                        .collect(),
                    reynolds_length_m: source.and_then(|s| s.reynolds_length_m),
                    drag_overrides: overrides.clone(),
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
