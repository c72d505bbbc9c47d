//! Parsing an airframe: `[rocket]` (the top stage, from its nose tip) and the parts and drag that a stage below it
//! gives the same way (`[[stages]]`, positions from the stage's forward end).

use crate::error::MissionError;
use crate::reader::{Bound, Table};
use crate::spec::*;
use crate::units::Dimension as D;

const POS: Bound = Bound::Positive;
const NONNEG: Bound = Bound::NonNegative;
const ANY: Bound = Bound::Any;

/// The body tubes, transitions and fin sets of an airframe.
pub(crate) struct Parts {
    pub body_tubes: Vec<BodyTubeSpec>,
    pub transitions: Vec<TransitionSpec>,
    pub fins: Vec<FinsSpec>,
    pub tube_fins: Vec<TubeFinsSpec>,
}

pub(crate) fn parse_cd(t: &Table, key: &'static str) -> Result<Option<CdSource>, MissionError> {
    match t.raw(key) {
        None => Ok(None),
        Some(toml::Value::Integer(i)) if *i > 0 => Ok(Some(CdSource::Constant(*i as f64))),
        Some(toml::Value::Float(f)) if f.is_finite() && *f > 0.0 => {
            Ok(Some(CdSource::Constant(*f)))
        }
        Some(toml::Value::String(s)) => Ok(Some(CdSource::File(crate::paths::resolve(
            t.file(),
            &t.field_path(key),
            s,
        )?))),
        Some(other) => Err(t.error(
            key,
            other,
            "a positive drag coefficient or the name of a Mach,Cd CSV file",
        )),
    }
}

/// A nose cone's table (`[rocket.nose]`, a pod's `nose`).
pub(crate) fn parse_nose(nose_t: &Table) -> Result<NoseSpec, MissionError> {
    let shape_name = nose_t
        .opt_choice(
            "shape",
            &[
                "conical",
                "tangent_ogive",
                "secant_ogive",
                "von_karman",
                "lv_haack",
                "elliptical",
                "parabolic",
                "power_series",
            ],
        )?
        .unwrap_or("tangent_ogive");
    let shape = match shape_name {
        "conical" => NoseShapeSpec::Conical,
        "tangent_ogive" => NoseShapeSpec::TangentOgive,
        "secant_ogive" => NoseShapeSpec::SecantOgive {
            radius_m: nose_t.quantity("ogive_radius", D::Length, POS)?,
        },
        "von_karman" => NoseShapeSpec::VonKarman,
        "lv_haack" => NoseShapeSpec::LvHaack,
        "elliptical" => NoseShapeSpec::Elliptical,
        "parabolic" => NoseShapeSpec::Parabolic {
            k: nose_t.quantity_or("k", D::Dimensionless, Bound::Range(0.0, 1.0), 1.0)?,
        },
        _ => NoseShapeSpec::PowerSeries {
            n: nose_t.quantity_or("n", D::Dimensionless, Bound::Range(0.0, 1.0), 0.5)?,
        },
    };
    let nose = NoseSpec {
        shape,
        length_m: nose_t.quantity("length", D::Length, POS)?,
        diameter_m: nose_t.quantity("diameter", D::Length, POS)?,
        drag_override: nose_t.opt_quantity("drag_override", D::Dimensionless, NONNEG)?,
        finish: parse_finish(nose_t)?,
    };
    nose_t.finish(&[
        "shape",
        "length",
        "diameter",
        "ogive_radius",
        "k",
        "n",
        "drag_override",
        "finish",
    ])?;
    Ok(nose)
}

pub(crate) fn parse_rocket(t: &Table) -> Result<RocketSpec, MissionError> {
    let nose = parse_nose(&t.table("nose")?)?;

    let parts = parse_parts(t)?;
    let (drag, rasaero) = parse_drag(t, "drag")?;
    check_drag_overrides(t, Some(&nose), &parts, drag.estimate.is_some())?;
    let Parts {
        body_tubes,
        transitions,
        fins,
        tube_fins,
    } = parts;
    let pods = crate::pods::parse_pods(t, drag.estimate.is_some())?;
    let r = RocketSpec {
        mass_kg: t.quantity("mass", D::Mass, POS)?,
        center_of_mass_m: t.quantity("center_of_mass", D::Length, NONNEG)?,
        inertia_axial_kgm2: t.quantity("inertia_axial", D::Inertia, POS)?,
        inertia_transverse_kgm2: t.quantity("inertia_transverse", D::Inertia, POS)?,
        reference_diameter_m: t.opt_quantity("reference_diameter", D::Length, POS)?,
        nose,
        body_tubes,
        transitions,
        fins,
        tube_fins,
        drag,
        rasaero,
        drag_scale: t.quantity_or("drag_scale", D::Dimensionless, POS, 1.0)?,
        pods,
    };
    t.finish(&[
        "drag_scale",
        "mass",
        "center_of_mass",
        "inertia_axial",
        "inertia_transverse",
        "reference_diameter",
        "nose",
        "body_tubes",
        "transitions",
        "fins",
        "tube_fins",
        "drag",
        "pods",
    ])?;
    Ok(r)
}

/// The body tubes, transitions and fin sets of the airframe table `t`.
pub(crate) fn parse_parts(t: &Table) -> Result<Parts, MissionError> {
    let mut body_tubes = Vec::new();
    for b in t.tables("body_tubes")? {
        body_tubes.push(BodyTubeSpec {
            length_m: b.quantity("length", D::Length, POS)?,
            diameter_m: b.quantity("diameter", D::Length, POS)?,
            position_m: b.quantity("position", D::Length, NONNEG)?,
            drag_override: b.opt_quantity("drag_override", D::Dimensionless, NONNEG)?,
            finish: parse_finish(&b)?,
        });
        b.finish(&["length", "diameter", "position", "drag_override", "finish"])?;
    }
    let mut transitions = Vec::new();
    for b in t.tables("transitions")? {
        transitions.push(TransitionSpec {
            length_m: b.quantity("length", D::Length, POS)?,
            fore_diameter_m: b.quantity("fore_diameter", D::Length, NONNEG)?,
            aft_diameter_m: b.quantity("aft_diameter", D::Length, NONNEG)?,
            position_m: b.quantity("position", D::Length, NONNEG)?,
            drag_override: b.opt_quantity("drag_override", D::Dimensionless, NONNEG)?,
            finish: parse_finish(&b)?,
        });
        b.finish(&[
            "length",
            "fore_diameter",
            "aft_diameter",
            "position",
            "drag_override",
            "finish",
        ])?;
    }
    let mut fins = Vec::new();
    for f in t.tables("fins")? {
        let root = f.quantity("root_chord", D::Length, POS)?;
        let span = f.quantity("span", D::Length, POS)?;
        let sweep_len = f.opt_quantity("sweep_length", D::Length, ANY)?;
        let sweep_ang = f.opt_quantity("sweep_angle", D::Angle, Bound::Range(-80.0, 80.0))?;
        let sweep_length_m = match (sweep_len, sweep_ang) {
            (Some(l), None) => l,
            (None, Some(a)) => span * a.to_radians().tan(),
            (None, None) => return Err(f.error("sweep_length", "(missing)", "the axial distance from the root's to the tip's leading edge, or sweep_angle (leading-edge sweep in degrees)")),
            (Some(_), Some(_)) => return Err(f.error("sweep_angle", "given with sweep_length", "either sweep_length or sweep_angle, not both")),
        };
        fins.push(FinsSpec {
            count: f
                .opt_u32("count", 1, 8)?
                .ok_or_else(|| f.error("count", "(missing)", "a whole number from 1 to 8"))?,
            root_chord_m: root,
            tip_chord_m: f.quantity("tip_chord", D::Length, NONNEG)?,
            span_m: span,
            sweep_length_m,
            cant_deg: f.quantity_or("cant", D::Angle, Bound::Range(-15.0, 15.0), 0.0)?,
            thickness_m: f.quantity_or("thickness", D::Length, NONNEG, 0.003)?,
            position_m: f.quantity("position", D::Length, NONNEG)?,
            body_diameter_m: f.opt_quantity("body_diameter", D::Length, POS)?,
            drag_override: f.opt_quantity("drag_override", D::Dimensionless, NONNEG)?,
            finish: parse_finish(&f)?,
            profile: parse_fin_profile(&f, "profile")?,
        });
        f.finish(&[
            "drag_override",
            "finish",
            "profile",
            "count",
            "root_chord",
            "tip_chord",
            "span",
            "sweep_length",
            "sweep_angle",
            "cant",
            "thickness",
            "position",
            "body_diameter",
        ])?;
    }
    let mut tube_fins = Vec::new();
    for f in t.tables("tube_fins")? {
        let outer = f.quantity("outer_diameter", D::Length, POS)?;
        let wall = f.quantity("thickness", D::Length, POS)?;
        if 2.0 * wall >= outer {
            return Err(f.error(
                "thickness",
                wall,
                format!("less than half the outer diameter ({outer} m)"),
            ));
        }
        tube_fins.push(TubeFinsSpec {
            count: f
                .opt_u32("count", 1, 16)?
                .ok_or_else(|| f.error("count", "(missing)", "a whole number from 1 to 16"))?,
            length_m: f.quantity("length", D::Length, POS)?,
            outer_diameter_m: outer,
            inner_diameter_m: outer - 2.0 * wall,
            position_m: f.quantity("position", D::Length, NONNEG)?,
            body_diameter_m: f.opt_quantity("body_diameter", D::Length, POS)?,
            drag_override: f.opt_quantity("drag_override", D::Dimensionless, NONNEG)?,
            finish: parse_finish(&f)?,
        });
        f.finish(&[
            "count",
            "length",
            "outer_diameter",
            "thickness",
            "position",
            "body_diameter",
            "drag_override",
            "finish",
        ])?;
    }
    Ok(Parts {
        body_tubes,
        transitions,
        fins,
        tube_fins,
    })
}

/// A surface finish key `finish` of the table `t` (`polished`, `smooth_paint`, `regular_paint`, `unfinished`,
/// `rough`).
pub(crate) fn parse_finish(t: &Table) -> Result<Option<FinishSpec>, MissionError> {
    Ok(
        match t.opt_choice(
            "finish",
            &[
                "polished",
                "smooth_paint",
                "regular_paint",
                "unfinished",
                "rough",
            ],
        )? {
            None => None,
            Some("polished") => Some(FinishSpec::Polished),
            Some("smooth_paint") => Some(FinishSpec::SmoothPaint),
            Some("unfinished") => Some(FinishSpec::Unfinished),
            Some("rough") => Some(FinishSpec::Rough),
            Some(_) => Some(FinishSpec::RegularPaint),
        },
    )
}

/// A fin edge profile key `key` of the table `t` (`square`, `rounded`, `airfoil`).
pub(crate) fn parse_fin_profile(
    t: &Table,
    key: &'static str,
) -> Result<Option<FinProfileSpec>, MissionError> {
    Ok(
        match t.opt_choice(key, &["square", "rounded", "airfoil"])? {
            None => None,
            Some("rounded") => Some(FinProfileSpec::Rounded),
            Some("airfoil") => Some(FinProfileSpec::Airfoil),
            Some(_) => Some(FinProfileSpec::Square),
        },
    )
}

/// Refuses a component's `drag_override` or `finish` on an airframe whose drag is not estimated (`estimated`):
/// a given drag curve is the whole airframe's, so a component's own value has nothing to replace.
pub(crate) fn check_drag_overrides(
    t: &Table,
    nose: Option<&NoseSpec>,
    parts: &Parts,
    estimated: bool,
) -> Result<(), MissionError> {
    if estimated {
        return Ok(());
    }
    // Each component's own drag keys: (field, value) where given.
    let keys = |prefix: String, cd: Option<f64>, finish: &Option<FinishSpec>| {
        let mut v = Vec::new();
        if let Some(cd) = cd {
            v.push((format!("{prefix}.drag_override"), cd.to_string()));
        }
        if let Some(f) = finish {
            let name = match f {
                FinishSpec::Polished => "polished",
                FinishSpec::SmoothPaint => "smooth_paint",
                FinishSpec::RegularPaint => "regular_paint",
                FinishSpec::Unfinished => "unfinished",
                FinishSpec::Rough => "rough",
            };
            v.push((format!("{prefix}.finish"), format!("\"{name}\"")));
        }
        v
    };
    let mut given = Vec::new();
    if let Some(n) = nose {
        given.extend(keys("nose".into(), n.drag_override, &n.finish));
    }
    for (i, b) in parts.body_tubes.iter().enumerate() {
        given.extend(keys(format!("body_tubes[{i}]"), b.drag_override, &b.finish));
    }
    for (i, b) in parts.transitions.iter().enumerate() {
        given.extend(keys(
            format!("transitions[{i}]"),
            b.drag_override,
            &b.finish,
        ));
    }
    for (i, b) in parts.fins.iter().enumerate() {
        given.extend(keys(format!("fins[{i}]"), b.drag_override, &b.finish));
    }
    for (i, b) in parts.tube_fins.iter().enumerate() {
        given.extend(keys(format!("tube_fins[{i}]"), b.drag_override, &b.finish));
    }
    let found = given.into_iter().next();
    match found {
        Some((key, v)) => Err(t.error(
            &key,
            v,
            "no drag_override or finish on a component unless [rocket.drag] has estimate = true: a given drag curve is the whole airframe's",
        )),
        None => Ok(()),
    }
}

/// The drag `key` of a table where a RASAero II export has no place (a spent stage's or a pod's own drag, a
/// stack's): a coefficient, a Mach,Cd CSV file or an estimate; `why` adds the reason to the error.
pub(crate) fn parse_drag_curve(
    t: &Table,
    key: &'static str,
    why: &str,
) -> Result<DragSpec, MissionError> {
    let (drag, rasaero) = parse_drag(t, key)?;
    if rasaero.is_some() {
        return Err(t.error(
            &format!("{key}.rasaero"),
            "a RASAero II export",
            format!("a drag coefficient, a Mach,Cd CSV file or estimate = true{why}"),
        ));
    }
    Ok(drag)
}

/// The drag table (or coefficient) `key` of the airframe table `t`, with the RASAero II export it names.
pub(crate) fn parse_drag(
    t: &Table,
    key: &'static str,
) -> Result<(DragSpec, Option<RasAeroSource>), MissionError> {
    let mut rasaero = None;
    let drag = match t.raw(key) {
        None => return Err(t.error(key, "(missing)", "a constant drag coefficient, or a table with power_off (and optionally power_on): a coefficient or a Mach,Cd CSV file")),
        Some(toml::Value::Table(_)) => {
            let d = t.opt_table(key)?.expect("checked to be a table");
            if d.opt_bool("estimate")? == Some(true) {
                let finish = parse_finish(&d)?.unwrap_or(FinishSpec::RegularPaint);
                let fin_profile = parse_fin_profile(&d, "fin_profile")?.unwrap_or(FinProfileSpec::Square);
                if d.has("power_off") || d.has("power_on") || d.has("rasaero") {
                    return Err(d.error("estimate", "true", "either estimate = true or given drag data (power_off/power_on or rasaero), not both"));
                }
                let mut launch_guides = Vec::new();
                for g in d.tables("launch_lugs")? {
                    let outer = g.quantity("outer_diameter", D::Length, POS)?;
                    let inner = g.opt_quantity("inner_diameter", D::Length, NONNEG)?.unwrap_or(outer);
                    if inner > outer {
                        return Err(g.error("inner_diameter", inner, "at most the outer diameter"));
                    }
                    launch_guides.push(GuideSpec::Lugs {
                        count: g.opt_u32("count", 1, 16)?.unwrap_or(1),
                        outer_diameter_m: outer,
                        inner_diameter_m: inner,
                        length_m: g.quantity("length", D::Length, POS)?,
                    });
                    g.finish(&["count", "outer_diameter", "inner_diameter", "length"])?;
                }
                if let Some(g) = d.opt_table("rail_buttons")? {
                    launch_guides.push(GuideSpec::Buttons {
                        count: g.opt_u32("count", 1, 16)?.unwrap_or(2),
                        diameter_m: g.quantity("diameter", D::Length, POS)?,
                        height_m: g.quantity("height", D::Length, POS)?,
                    });
                    g.finish(&["count", "diameter", "height"])?;
                }
                let nozzle_exit_diameter_m = d.opt_quantity("nozzle_exit_diameter", D::Length, POS)?;
                d.finish(&["estimate", "finish", "fin_profile", "launch_lugs", "rail_buttons", "nozzle_exit_diameter"])?;
                DragSpec { power_off: CdSource::Constant(0.5), power_on: None, estimate: Some(EstimateSpec { finish, fin_profile, launch_guides, nozzle_exit_diameter_m }) }
            } else if let Some(name) = d.opt_string("rasaero")? {
                let file = crate::paths::resolve(d.file(), &d.field_path("rasaero"), name)?;
                let length_unit_m = match d.opt_choice("rasaero_length_unit", &["in", "cm", "mm", "m", "ft"])?.unwrap_or("in") {
                    "cm" => 0.01,
                    "mm" => 0.001,
                    "m" => 1.0,
                    "ft" => 0.3048,
                    _ => 0.0254,
                };
                if d.has("power_off") || d.has("power_on") {
                    return Err(d.error("rasaero", format!("\"{name}\""), "either a RASAero II export or power_off/power_on curves, not both"));
                }
                let normal_force = d.opt_bool("rasaero_normal_force")?.unwrap_or(true);
                d.finish(&["rasaero", "rasaero_length_unit", "rasaero_normal_force"])?;
                rasaero = Some(RasAeroSource { file: file.clone(), length_unit_m, normal_force });
                DragSpec { power_off: CdSource::File(file), power_on: None, estimate: None }
            } else {
                let power_off = parse_cd(&d, "power_off")?.ok_or_else(|| d.error("power_off", "(missing)", "a drag coefficient or a Mach,Cd CSV file, or rasaero = \"<RASAero II aero export>\""))?;
                let power_on = parse_cd(&d, "power_on")?;
                d.finish(&["power_off", "power_on", "rasaero", "rasaero_length_unit", "rasaero_normal_force", "estimate", "finish", "fin_profile"])?;
                DragSpec { power_off, power_on, estimate: None }
            }
        }
        Some(_) => DragSpec { power_off: parse_cd(t, key)?.expect("present"), power_on: None, estimate: None },
    };
    Ok((drag, rasaero))
}
