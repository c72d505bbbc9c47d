//! Writing an imported OpenRocket design as a mission file, with notes on all that is approximated or dropped.

use std::fmt::Write as _;

use roxmltree::Node;

use super::airframe::{
    drag_options, drag_override_line, finish_line, mixed_finishes, write_airframe,
    write_launch_lugs, write_nose_shape, write_tube_fins,
};
use super::design::{Design, Recovery};
use super::shapes;
use super::xml::{child, text};
use super::{ImportOptions, OrkImport};
use crate::error::MissionError;

/// OpenRocket's default parachute drag coefficient when the file says `auto` (OpenRocket's Parachute
/// component default, 0.8).
const PARACHUTE_CD_DEFAULT: f64 = 0.8;
/// A streamer's drag coefficient when the file says `auto`: a plain mid-range value for streamers (OpenRocket
/// computes one from the aspect ratio; not reproduced here).
const STREAMER_CD_DEFAULT: f64 = 0.6;

/// A number in metres, kilograms or seconds with six decimals, trailing zeros trimmed.
pub(crate) fn f(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0');
    if s.ends_with('.') {
        format!("{s}0")
    } else if s == "-0" {
        "0.0".into()
    } else {
        s.to_string()
    }
}

/// A TOML string literal.
pub(crate) fn q(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

/// A name usable as a parachute (event) name and a file name: letters, digits, `-` and `_`.
pub(crate) fn slug(s: &str) -> String {
    let t: String = s
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let t = t.trim_matches('_').to_string();
    if t.is_empty() {
        "part".into()
    } else {
        t
    }
}

/// The motor's placeholder thrust-curve file name written in `[motor] file`.
pub fn motor_file_name(designation: &str) -> String {
    format!("{}.eng", slug(designation))
}

pub(crate) fn mission(
    root: Node,
    rocket: Node,
    mut d: Design,
    file: &str,
    options: &ImportOptions,
) -> Result<OrkImport, MissionError> {
    let model = |field: &str, message: String| MissionError::Model {
        file: file.to_string(),
        field: field.to_string(),
        message,
    };
    let mut notes = std::mem::take(&mut d.notes);
    let mut s = String::new();
    let rname = text(rocket, "name").unwrap_or("OpenRocket design");
    let short = std::path::Path::new(file)
        .file_name()
        .map_or(file.to_string(), |n| n.to_string_lossy().into_owned());
    let _ = writeln!(s, "# Imported from the OpenRocket design {}.", q(&short));
    let _ = writeln!(s, "# Positions are from the nose tip (a stage's from its forward end), positive toward the tail. See the import notes for what is approximated.");
    let _ = writeln!(s, "name = {}\n", q(rname));

    // The configuration (motors, events) and the simulation whose launch conditions are used: the one asked
    // for, else the default configuration's simulation, else the first simulation's configuration.
    let choice = super::staged::choose_configuration(root, rocket, options, file)?;
    notes.extend(choice.notes.iter().cloned());
    let cfg = choice.configid.as_deref();
    let cond = choice.simulation.and_then(|s| child(s, "conditions"));
    // What the import does not carry over, said rather than dropped: components' drag overrides and the
    // simulation's extensions (OpenRocket plug-ins such as air-start or roll control).
    for c in rocket.descendants().filter(|c| c.is_element()) {
        if let Some(cd) = child(c, "overridecd").and_then(|o| o.text()) {
            let tag = c.tag_name().name();
            let carried = matches!(
                tag,
                "nosecone"
                    | "bodytube"
                    | "transition"
                    | "trapezoidfinset"
                    | "ellipticalfinset"
                    | "freeformfinset"
                    | "tubefinset"
            );
            notes.push(if carried {
                format!(
                    "{tag} {}: OpenRocket's drag override (overridecd = {cd}) written as drag_override: its friction, pressure and base drag give way to it",
                    q(&super::xml::name(c))
                )
            } else {
                format!(
                    "{tag} {}: OpenRocket's drag override (overridecd = {cd}) is not carried over (only body parts and fin sets take one); the drag is estimated from the geometry",
                    q(&super::xml::name(c))
                )
            });
            if super::xml::flag(c, "overridesubcomponentscd") {
                notes.push(format!(
                    "{tag} {}: its override covers its subcomponents in OpenRocket; they keep their estimated drag here",
                    q(&super::xml::name(c))
                ));
            }
        }
    }
    for e in choice
        .simulation
        .into_iter()
        .flat_map(|s| s.descendants())
        .filter(|e| e.is_element() && e.tag_name().name() == "extension")
    {
        notes.push(format!(
            "simulation extension {} is not carried over",
            q(e.attribute("extensionid").unwrap_or("?"))
        ));
    }
    super::conditions::write_site(&mut s, cond, &mut notes);

    // Airframe.
    let parts = &d.parts;
    let nose = parts.first().filter(|p| p.kind == "nose").ok_or_else(|| {
        model(
            "rocket",
            "the first component is not a nose cone; expected a design that starts with <nosecone>"
                .into(),
        )
    })?;
    let body_end = parts.iter().map(|p| p.top + p.len).fold(0.0, f64::max);
    let plan = super::staged::plan(&d, cfg, &mut notes);
    let top_stages: Vec<usize> = if plan.is_some() {
        vec![0]
    } else {
        (0..d.stages.max(1)).collect()
    };
    if d.stages > 1 && plan.is_none() {
        notes.push(format!("{} stages flattened into one airframe in order; staging and separation are not simulated", d.stages));
    }
    let elems: Vec<_> = d
        .mass
        .iter()
        .zip(&d.mass_stage)
        .filter(|(_, k)| top_stages.contains(k))
        .map(|(e, _)| *e)
        .collect();
    let (mass, cg) = shapes::combine(&elems);
    let (ia, it) = shapes::inertias(&elems);
    if mass.is_nan() || mass <= 0.0 {
        return Err(model(
            "rocket",
            "no mass: the design has no component masses, overrides or material densities".into(),
        ));
    }
    if !(mass.is_finite() && cg.is_finite() && ia.is_finite() && it.is_finite()) {
        return Err(model(
            "rocket",
            format!(
                "the design's masses, materials and sizes give a mass of {mass} kg, a centre of mass at {cg} m and \
                 inertias of {ia} and {it} kg m^2: a density, thickness, size or mass in the .ork is out of range; \
                 expected finite values"
            ),
        ));
    }
    notes.push(format!(
        "{} mass {mass:.4} kg and centre of mass {cg:.4} m: sum of OpenRocket's mass overrides (overridemass/overridecg, with overridesubcomponents, and stage overrides), mass components, recovery devices (canopy area x surface density + lines) and structure from geometry x material density (tube walls; noses and transitions as shells of their wall thickness inside their profile, or solid when filled; fins as flat plates)",
        if plan.is_some() { "top stage" } else { "rocket" }
    ));
    notes.push(format!("inertias estimated ({ia:.5}, {it:.4} kg m^2): each mass element as a hollow or solid cylinder, shell of revolution or flat fin plate on the axis, summed with the parallel-axis theorem; the .ork has no inertias"));

    // The motors of the configuration, per stage.
    let motors = super::staged::motors_of(&d, cfg, &plan, &mut notes);
    let top_motor = motors.first().cloned().flatten();
    // The stack's aftmost nozzle exit, at the foot of the rail.
    let nozzle = motors
        .iter()
        .flatten()
        .map(|m| m.motor.aft)
        .fold(f64::NEG_INFINITY, f64::max);
    let nozzle = if nozzle.is_finite() { nozzle } else { body_end };
    super::conditions::write_rail(&mut s, cond, &d, nozzle, &mut notes);
    let _ = writeln!(s, "[rocket]");
    let _ = writeln!(s, "mass = {}", f(mass));
    let _ = writeln!(s, "center_of_mass = {}", f(cg));
    let _ = writeln!(s, "inertia_axial = \"{} kg m^2\"", f(ia.max(1e-6)));
    let _ = writeln!(s, "inertia_transverse = \"{} kg m^2\"", f(it.max(1e-6)));
    let _ = writeln!(
        s,
        "\n[rocket.drag]                # the .ork holds no drag data: estimated from the geometry"
    );
    let _ = writeln!(s, "estimate = true");
    let top_parts_all: Vec<_> = parts
        .iter()
        .filter(|p| top_stages.contains(&p.stage))
        .cloned()
        .collect();
    let top_fins_all: Vec<_> = d
        .fins
        .iter()
        .filter(|f| top_stages.contains(&f.stage))
        .cloned()
        .collect();
    let _ = writeln!(s, "{}\n", drag_options(&top_parts_all, &top_fins_all));
    write_launch_lugs(&mut s, "rocket.drag", &d.lug_sizes, &top_stages);
    if let Some(&(od, h)) = d.button_sizes.first() {
        if od > 0.0 && h > 0.0 {
            let _ = writeln!(s, "[rocket.drag.rail_buttons]");
            let _ = writeln!(s, "count = {}", d.button_sizes.len());
            let _ = writeln!(s, "diameter = {}", f(od));
            let _ = writeln!(s, "height = {}\n", f(h));
        }
    }
    notes.push("drag: OpenRocket computes it itself and the .ork holds none; written as estimate = true (apogee's drag build-up from the geometry, with each component's finish and each fin set's cross-section): replace it with a measured or RASAero curve if you have one".to_string());

    if nose.len <= 0.0 {
        return Err(model(
            "nosecone.length",
            format!("{} m; expected a positive length", nose.len),
        ));
    }
    let nr = nose.aft_r.ok_or_else(|| {
        model(
            "nosecone.aftradius",
            "auto with no neighbouring radius".into(),
        )
    })?;
    let _ = writeln!(s, "[rocket.nose]                # {}", q(&nose.name));
    write_nose_shape(
        &mut s,
        nose.shape,
        &nose.shape_name,
        nose.len,
        nr,
        &mut notes,
    );
    let _ = writeln!(s, "length = {}", f(nose.len));
    let _ = writeln!(
        s,
        "diameter = {}{}{}\n",
        f(2.0 * nr),
        drag_override_line(nose.cd_override),
        finish_line(mixed_finishes(&top_parts_all, &top_fins_all), &nose.finish)
    );
    let top_parts: Vec<_> = parts[1..]
        .iter()
        .filter(|p| top_stages.contains(&p.stage))
        .cloned()
        .collect();
    let top_fins: Vec<_> = d
        .fins
        .iter()
        .filter(|f| top_stages.contains(&f.stage))
        .cloned()
        .collect();
    let mixed = mixed_finishes(&top_parts_all, &top_fins_all);
    write_airframe(
        &mut s, "rocket", &top_parts, &top_fins, 0.0, mixed, &mut notes,
    );
    let top_tubes: Vec<_> = d
        .tube_fins
        .iter()
        .filter(|t| top_stages.contains(&t.stage))
        .cloned()
        .collect();
    write_tube_fins(&mut s, "rocket", &top_tubes, 0.0);

    // Motor and recovery of the top stage (of the whole rocket when flattened).
    match &top_motor {
        Some(m) => super::staged::write_motor(
            &mut s,
            "motor",
            m,
            0.0,
            plan.as_ref().map(|p| &p.ignitions[0]),
            options,
            &mut notes,
        ),
        None => write_placeholder_motor(&mut s, body_end, &mut notes),
    }
    let top_recovery: Vec<_> = d
        .recovery
        .iter()
        .filter(|r| top_stages.contains(&r.stage))
        .cloned()
        .collect();
    let below = plan.as_ref().map(|_| super::staged::stage_name(&d, 1));
    write_parachutes(
        &mut s,
        "parachutes",
        &top_recovery,
        cfg,
        top_motor.as_ref().and_then(|m| m.motor.delay),
        "burnout",
        below.as_deref(),
        &mut notes,
    );
    // The pod sets on the top stage (on the whole rocket when flattened), then the stages with theirs.
    let mut taken: Vec<String> = (0..d.stages)
        .map(|k| super::staged::stage_name(&d, k))
        .collect();
    let top_pods: Vec<_> = d
        .pods
        .iter()
        .filter(|p| plan.is_none() || p.stage == 0)
        .collect();
    super::pods::write_pods(
        &mut s,
        "rocket",
        &top_pods,
        0.0,
        plan.is_none() || d.stages <= 1,
        cfg,
        options,
        &mut taken,
        &mut notes,
    );
    if let Some(plan) = &plan {
        super::staged::write_stages(
            &mut s, &d, plan, &motors, cfg, options, &mut taken, &mut notes,
        );
    }
    let _ = writeln!(s, "[simulation]\nintegrator = \"adaptive\"");
    // What is written must read back: a value the mission file cannot hold (NaN, infinite) is the design's
    // error, not a mission file that `fly` refuses later.
    if let Err(e) = s.parse::<toml::Table>() {
        return Err(model(
            "rocket",
            format!("the design gives values a mission file cannot hold ({e}); expected finite sizes and masses"),
        ));
    }
    let openrocket = choice.simulation.and_then(|sim| {
        let fd = child(sim, "flightdata")?;
        let a = |k: &str| {
            fd.attribute(k)
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(f64::NAN)
        };
        Some(super::StoredFlight {
            simulation: text(sim, "name").unwrap_or("?").to_string(),
            max_altitude_m: a("maxaltitude"),
            time_to_apogee_s: a("timetoapogee"),
            max_velocity_mps: a("maxvelocity"),
            flight_time_s: a("flighttime"),
            ground_hit_velocity_mps: a("groundhitvelocity"),
            bodies: fd
                .children()
                .filter(|b| b.is_element() && b.tag_name().name() == "databranch")
                .skip(1)
                .map(|b| super::StoredBody {
                    name: b.attribute("name").unwrap_or("?").to_string(),
                    max_altitude_m: b
                        .attribute("optimumAltitude")
                        .and_then(|v| v.parse().ok())
                        .unwrap_or(f64::NAN),
                    ground_hit_time_s: b
                        .children()
                        .filter(|e| e.is_element() && e.attribute("type") == Some("groundhit"))
                        .find_map(|e| e.attribute("time").and_then(|v| v.parse().ok()))
                        .unwrap_or(f64::NAN),
                    separation_time_s: b
                        .children()
                        .filter(|e| {
                            e.is_element() && e.attribute("type") == Some("stageseparation")
                        })
                        .find_map(|e| e.attribute("time").and_then(|v| v.parse().ok()))
                        .unwrap_or(f64::NAN),
                })
                .collect(),
        })
    });
    Ok(OrkImport {
        mission_toml: s,
        notes,
        openrocket,
    })
}

/// `[motor]` when the design has no motor: a placeholder at the aft end of the airframe.
fn write_placeholder_motor(s: &mut String, body_end: f64, notes: &mut Vec<String>) {
    notes.push(
        "motor: no motor in the file; placeholder \"motor.eng\" at the aft end of the airframe"
            .into(),
    );
    let _ = writeln!(s, "[motor]");
    let _ = writeln!(
        s,
        "file = \"motor.eng\"               # placeholder: supply a thrust curve"
    );
    let _ = writeln!(s, "position = {}", f(body_end.max(1e-6)));
    let _ = writeln!(s, "dry_mass = \"0.001 kg\"\ndry_center_from_nozzle = 0.0\ndry_inertia_axial = 0.0\ndry_inertia_transverse = 0.0");
    let _ = writeln!(
        s,
        "\n[motor.grain]\nmodel = \"point\"\ncenter_from_nozzle = 0.0\n"
    );
}

/// The recovery devices of one body as `[[<table>]]` (`parachutes`, `stages.parachutes`) in configuration `cfg`:
/// an ejection charge fires `motor_delay` after the event `burnout` (the body's motor's burnout event), and a
/// deployment at the lower stage's separation follows the event `<below>_separation`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn write_parachutes(
    s: &mut String,
    table: &str,
    recovery: &[Recovery],
    cfg: Option<&str>,
    motor_delay: Option<f64>,
    burnout: &str,
    below: Option<&str>,
    notes: &mut Vec<String>,
) {
    let mut used: Vec<String> = Vec::new();
    for r in recovery {
        let (event, altitude, delay) = r.deployment(cfg);
        let mut nm = slug(&r.name).to_ascii_lowercase();
        let base = nm.clone();
        let mut k = 2;
        while used.contains(&nm) {
            nm = format!("{base}_{k}");
            k += 1;
        }
        let cd = r.cd.unwrap_or_else(|| {
            let c = if r.streamer {
                STREAMER_CD_DEFAULT
            } else {
                PARACHUTE_CD_DEFAULT
            };
            notes.push(format!("recovery {}: cd auto, {c} used", q(&r.name)));
            c
        });
        if r.area <= 0.0 {
            notes.push(format!("recovery {} has no area; left out", q(&r.name)));
            continue;
        }
        let trigger = match event.as_str() {
            "apogee" => "\"apogee\"".to_string(),
            "altitude" if altitude > 0.0 => format!("{{ altitude = {} }}", f(altitude)),
            "launch" => "{ after = \"liftoff\", delay = 0.0 }".to_string(),
            "burnout" => format!("{{ after = \"{burnout}\", delay = 0.0 }}"),
            "lowerstageseparation" if below.is_some() => format!(
                "{{ after = \"{}_separation\", delay = 0.0 }}",
                below.unwrap_or_default()
            ),
            "ejection" => match motor_delay {
                Some(delay) => format!("{{ after = \"{burnout}\", delay = {} }}", f(delay)),
                None => {
                    notes.push(format!("recovery {}: deploys at the motor's ejection charge, whose delay is not in the file; apogee used", q(&r.name)));
                    "\"apogee\"".to_string()
                }
            },
            "never" => {
                notes.push(format!(
                    "recovery {}: deploy event never; left out",
                    q(&r.name)
                ));
                continue;
            }
            other => {
                notes.push(format!(
                    "recovery {}: deploy event {other:?} not supported; apogee used",
                    q(&r.name)
                ));
                "\"apogee\"".to_string()
            }
        };
        if r.streamer {
            notes.push(format!(
                "streamer {} written as a parachute with cd_s = cd x strip area",
                q(&r.name)
            ));
        }
        used.push(nm.clone());
        let _ = writeln!(s, "[[{table}]]               # {}", q(&r.name));
        let _ = writeln!(s, "name = {}\ncd_s = \"{} m^2\"\ntrigger = {}\nlag = \"{} s\"           # OpenRocket's deploy delay\n", q(&nm), f(cd * r.area), trigger, f(delay.max(0.0)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_names() {
        assert_eq!(f(0.5), "0.5");
        assert_eq!(f(2.0), "2.0");
        assert_eq!(f(0.0393301), "0.03933");
        assert_eq!(slug("Main Parachute"), "Main_Parachute");
        assert_eq!(motor_file_name("15227-N2501-WH"), "15227-N2501-WH.eng");
    }
}
