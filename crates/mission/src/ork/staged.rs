//! The parts of an import that depend on the motor configuration: which configuration and simulation are
//! reproduced, each stage's motor (with its cluster, and its thrust curve found in a motor folder by
//! OpenRocket's digest), and the stages below the top one as `[[stages]]` with their separation and the
//! air-start of the motor above each.
//!
//! OpenRocket's events (its `IgnitionEvent`, `StageSeparationConfiguration.SeparationEvent` and
//! `DeploymentConfiguration.DeployEvent`) are mapped to times after the burnout of the stage below:
//! - a stage separates at its motor's `burnout` plus the delay, at its `ejection` charge (burnout plus the
//!   motor's ejection delay) plus the delay, or at the `upperignition` of the motor above plus the delay;
//! - the motor above lights at the stage below's `burnout` or `ejection` charge plus its delay (`automatic`
//!   is the ejection charge of the stage below for any stage but the bottom one, which lights at launch):
//!   after the separation, or on the stack before it (hot staging, written as after the stage below's burnout).

use std::fmt::Write as _;

use roxmltree::Node;

use super::design::{Design, Motor};
use super::emit::{f, q, slug, write_parachutes};
use super::shapes;
use super::xml::{child, text};
use super::ImportOptions;
use crate::error::MissionError;

/// The configuration an import reproduces.
pub(crate) struct Choice<'a, 'i> {
    pub configid: Option<String>,
    pub simulation: Option<Node<'a, 'i>>,
    pub notes: Vec<String>,
}

/// The configuration and simulation: `--config` (a simulation's name, a configuration's name or id), else the
/// default configuration and a simulation of it, else the first simulation and its configuration (so that the
/// motors and the launch conditions always come from one simulation).
pub(crate) fn choose_configuration<'a, 'i>(
    root: Node<'a, 'i>,
    rocket: Node<'a, 'i>,
    options: &ImportOptions,
    file: &str,
) -> Result<Choice<'a, 'i>, MissionError> {
    let configs: Vec<Node> = rocket
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == "motorconfiguration")
        .collect();
    let sims: Vec<Node> = child(root, "simulations")
        .into_iter()
        .flat_map(|s| {
            s.children()
                .filter(|c| c.is_element() && c.tag_name().name() == "simulation")
        })
        .collect();
    let sim_config = |s: &Node| {
        child(*s, "conditions")
            .and_then(|c| text(c, "configid"))
            .map(str::to_string)
    };
    let config_name = |id: &str| {
        configs
            .iter()
            .find(|c| c.attribute("configid") == Some(id))
            .and_then(|c| text(*c, "name"))
            .map(str::to_string)
    };
    let mut notes = Vec::new();
    let (configid, simulation) = match &options.config {
        Some(want) => {
            let wanted = want.to_ascii_lowercase();
            if let Some(s) = sims
                .iter()
                .find(|s| text(**s, "name").is_some_and(|n| n.to_ascii_lowercase() == wanted))
            {
                (sim_config(s), Some(*s))
            } else if let Some(c) = configs.iter().find(|c| {
                c.attribute("configid") == Some(want.as_str())
                    || text(**c, "name").is_some_and(|n| n.to_ascii_lowercase() == wanted)
            }) {
                let id = c.attribute("configid").map(str::to_string);
                let sim = sims.iter().find(|s| sim_config(s) == id).copied();
                (id, sim)
            } else {
                let known: Vec<String> = sims
                    .iter()
                    .filter_map(|s| text(*s, "name").map(|n| format!("{n:?}")))
                    .chain(
                        configs
                            .iter()
                            .filter_map(|c| text(*c, "name").map(|n| format!("{n:?}"))),
                    )
                    .collect();
                return Err(MissionError::Field {
                    file: file.to_string(),
                    field: "--config".into(),
                    value: format!("{want:?}"),
                    accepted: format!(
                        "a simulation's or motor configuration's name in the design: {}",
                        known.join(", ")
                    ),
                });
            }
        }
        None => {
            let default = configs
                .iter()
                .find(|c| c.attribute("default") == Some("true"))
                .and_then(|c| c.attribute("configid"))
                .map(str::to_string);
            match default {
                Some(id) => {
                    let sim = sims
                        .iter()
                        .find(|s| sim_config(s).as_deref() == Some(id.as_str()))
                        .copied();
                    (Some(id), sim)
                }
                None => {
                    let sim = sims
                        .iter()
                        .find(|s| s.attribute("status") == Some("uptodate"))
                        .or(sims.first())
                        .copied();
                    if sim.is_some() {
                        notes.push("motor configuration: the design marks none as default; the first simulation's is used, with its launch conditions".to_string());
                    }
                    (sim.as_ref().and_then(sim_config), sim)
                }
            }
        }
    };
    if let Some(s) = simulation {
        notes.push(format!(
            "launch conditions and motors from the simulation {} ({} in the file; --config NAME picks another)",
            q(text(s, "name").unwrap_or("?")),
            sims.len()
        ));
    }
    if let Some(id) = &configid {
        notes.push(format!(
            "motor configuration {}",
            q(&config_name(id).unwrap_or_else(|| id.clone()))
        ));
    }
    Ok(Choice {
        configid,
        simulation,
        notes,
    })
}

/// A stage's motor in the configuration, and its further mounts lit with it (each with its delay after the
/// main one).
#[derive(Debug, Clone)]
pub(crate) struct StageMotor {
    pub motor: Motor,
    pub extras: Vec<(Motor, f64)>,
}

/// How the stages fly: for each stage, the ignition of its motor after the separation of the stage below (the
/// bottom stage's lights on the pad), and each stage's separation (stage 0, the top, has none).
#[derive(Debug, Clone)]
pub(crate) struct Plan {
    pub ignitions: Vec<Option<(String, f64)>>,
    /// The `separation = ...` value of each stage (None for the top stage).
    pub separations: Vec<Option<String>>,
}

/// The configuration's motors of stage `k`.
fn stage_motors<'d>(d: &'d Design, cfg: Option<&str>, k: usize) -> Vec<&'d Motor> {
    d.motors
        .iter()
        .filter(|m| m.stage == k && (cfg.is_none() || m.configid.as_deref() == cfg))
        .collect()
}

/// The motor a stage flies: of several mounts, the one lit first (at launch for the bottom stage), else the
/// aftmost.
fn main_motor<'d>(motors: &[&'d Motor], bottom: bool) -> Option<&'d Motor> {
    let lit_first = |m: &&Motor| {
        if bottom {
            matches!(m.ignition_event.as_str(), "automatic" | "launch")
        } else {
            m.ignition_event != "never"
        }
    };
    // The earliest lit, then the aftmost.
    let first = |a: &&Motor, b: &&Motor| {
        b.ignition_delay
            .total_cmp(&a.ignition_delay)
            .then(a.aft.total_cmp(&b.aft))
    };
    motors
        .iter()
        .copied()
        .filter(lit_first)
        .max_by(first)
        .or_else(|| motors.iter().copied().max_by(first))
}

/// The staging of the design in the configuration, when it can be flown as stages: every stage has a motor and
/// an airframe. None (the stages are then flattened into one airframe) otherwise, with a note saying why.
pub(crate) fn plan(d: &Design, cfg: Option<&str>, notes: &mut Vec<String>) -> Option<Plan> {
    let n = d.stages;
    if n < 2 {
        return None;
    }
    for k in 0..n {
        if stage_motors(d, cfg, k).is_empty() {
            notes.push(format!(
                "stage {}: no motor in this configuration; a stage without a motor is not flown as a stage of its own",
                q(&d.stage_names[k])
            ));
            return None;
        }
        if !d
            .parts
            .iter()
            .any(|p| p.stage == k && p.kind != "nose" && p.len > 0.0)
            && k > 0
        {
            notes.push(format!(
                "stage {}: no body tube or transition; not flown as a stage of its own",
                q(&d.stage_names[k])
            ));
            return None;
        }
    }
    let mut ignitions = vec![None; n];
    let mut separations = vec![None; n];
    for k in 1..n {
        let below = main_motor(&stage_motors(d, cfg, k), k == n - 1)?;
        let above = main_motor(&stage_motors(d, cfg, k - 1), false)?;
        let charge = below.delay.unwrap_or(0.0);
        let ignition_off = match above.ignition_event.as_str() {
            "burnout" => above.ignition_delay,
            "ejection" | "automatic" => charge + above.ignition_delay,
            other => {
                notes.push(format!(
                    "stage {}: its motor lights at {other:?}, which is not flown for a motor above a stage; it lights at the separation",
                    q(&d.stage_names[k - 1])
                ));
                f64::NAN
            }
        };
        let ((event, delay), configs) = &d.separations[k];
        let (event, delay) = configs
            .iter()
            .find(|c| Some(c.0.as_str()) == cfg)
            .map(|c| (c.1.clone(), c.2))
            .unwrap_or_else(|| (event.clone(), *delay));
        let separation_off = match event.as_str() {
            "burnout" => Some(delay),
            "ejection" => Some(charge + delay),
            "upperignition" if ignition_off.is_finite() => Some(ignition_off + delay),
            "never" => None,
            other => {
                notes.push(format!(
                    "stage {}: separation at {other:?} is not flown; written as at its burnout plus {} s",
                    q(&d.stage_names[k]),
                    f(delay)
                ));
                Some(delay)
            }
        };
        separations[k] = Some(match separation_off {
            Some(off) => format!(
                "{{ after = \"burnout\", delay = \"{} s\" }}",
                f(off.max(0.0))
            ),
            None => "\"never\"".to_string(),
        });
        // The motor above lights after the separation, or before it on the stack (hot staging): after the
        // stage below's burnout.
        ignitions[k - 1] = Some(match separation_off {
            Some(off) if ignition_off.is_finite() && ignition_off < off - 1e-9 => {
                notes.push(format!(
                    "stage {}: its motor lights {} s before the stage below separates: hot staging, flown on the stack",
                    q(&d.stage_names[k - 1]),
                    f(off - ignition_off)
                ));
                (
                    format!("{}_burnout", stage_name(d, k)),
                    ignition_off.max(0.0),
                )
            }
            Some(off) if ignition_off.is_finite() => (
                format!("{}_separation", stage_name(d, k)),
                (ignition_off - off).max(0.0),
            ),
            _ => (format!("{}_separation", stage_name(d, k)), 0.0),
        });
    }
    notes.push(format!(
        "{n} stages flown as stages: each spent stage separates and flies to its own landing as a point mass with its own estimated drag"
    ));
    Some(Plan {
        ignitions,
        separations,
    })
}

/// A stage's name in the mission: its name as a slug, unique, and not one of the flight's own event names.
pub(crate) fn stage_name(d: &Design, k: usize) -> String {
    let base = slug(&d.stage_names[k]).to_ascii_lowercase();
    let taken = |name: &str, upto: usize| {
        crate::stages::RESERVED_STAGE_NAMES.contains(&name)
            || (0..upto).any(|j| slug(&d.stage_names[j]).to_ascii_lowercase() == name)
    };
    if !taken(&base, k) {
        base
    } else {
        format!("stage{}_{base}", k + 1)
    }
}

/// The motor each body flies: per stage when staged, else one for the whole rocket (the first one lit, the
/// aftmost of them), with notes on the motors left out.
pub(crate) fn motors_of(
    d: &Design,
    cfg: Option<&str>,
    plan: &Option<Plan>,
    notes: &mut Vec<String>,
) -> Vec<Option<StageMotor>> {
    let bodies: Vec<Vec<usize>> = match plan {
        Some(_) => (0..d.stages).map(|k| vec![k]).collect(),
        None => vec![(0..d.stages.max(1)).collect()],
    };
    let mut out = Vec::new();
    for (b, stages) in bodies.iter().enumerate() {
        let motors: Vec<&Motor> = stages
            .iter()
            .flat_map(|&k| stage_motors(d, cfg, k))
            .collect();
        let bottom = plan.is_none() || b == bodies.len() - 1;
        let chosen = main_motor(&motors, bottom).cloned();
        let mut extras = Vec::new();
        if let Some(m) = &chosen {
            // The other mounts lit by the same event, later or at once: further mounts of the body.
            let mut others = Vec::new();
            for o in motors.iter().filter(|o| o.mount != m.mount) {
                let delay = o.ignition_delay - m.ignition_delay;
                if o.ignition_event == m.ignition_event && delay >= 0.0 {
                    extras.push(((*o).clone(), delay));
                } else {
                    others.push(format!(
                        "{} (lit at {} + {} s)",
                        o.designation,
                        o.ignition_event,
                        f(o.ignition_delay)
                    ));
                }
            }
            if !extras.is_empty() {
                notes.push(format!(
                    "motor: {} mounts burn in one body: {} and {}",
                    extras.len() + 1,
                    m.designation,
                    extras
                        .iter()
                        .map(|(o, d)| format!("{} lit {} s after it", o.designation, f(*d)))
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
            if !others.is_empty() {
                notes.push(format!(
                    "motor: mounts lit by another event than {}'s are not flown: {}",
                    m.designation,
                    others.join(", ")
                ));
            }
            for c in std::iter::once(m).chain(extras.iter().map(|e| &e.0)) {
                if c.cluster_count > 1 {
                    notes.push(format!(
                        "motor {}: a cluster ({}) of {} motors written as count = {} on a ring of the motors' root-mean-square radius {} m",
                        c.designation,
                        c.cluster_name,
                        c.cluster_count,
                        c.cluster_count,
                        f(c.cluster_radius)
                    ));
                }
            }
        }
        out.push(chosen.map(|motor| StageMotor { motor, extras }));
    }
    out
}

/// `[<table>]` for a body's motor (`motor`, `stages.motor`), its positions `offset` aft of the nose tip taken
/// off, and its further mounts as `[[<table>.mounts]]`.
pub(crate) fn write_motor(
    s: &mut String,
    table: &str,
    m: &StageMotor,
    offset: f64,
    ignition: Option<&Option<(String, f64)>>,
    options: &ImportOptions,
    notes: &mut Vec<String>,
) {
    let _ = writeln!(s, "[{table}]");
    let length = write_mount(s, &m.motor, offset, options, notes);
    if let Some(Some((after, delay))) = ignition {
        let _ = writeln!(
            s,
            "ignition = {{ after = {}, delay = \"{} s\" }}",
            q(after),
            f(*delay)
        );
    }
    write_grain(s, table, length);
    for (extra, delay) in &m.extras {
        let _ = writeln!(s, "[[{table}.mounts]]");
        let length = write_mount(s, extra, offset, options, notes);
        let _ = writeln!(s, "ignition_delay = \"{} s\"", f(*delay));
        write_grain(s, &format!("{table}.mounts"), length);
    }
}

/// The keys of one mount: its thrust curve found in the motor folder when one is given (with the casing's mass
/// from the file's header), else a placeholder file name to supply. Returns the motor's length.
fn write_mount(
    s: &mut String,
    m: &Motor,
    offset: f64,
    options: &ImportOptions,
    notes: &mut Vec<String>,
) -> f64 {
    let found = options
        .motors_dir
        .as_deref()
        .map(|dir| super::motors::find(dir, m, notes));
    let (file, dry, length) = match found.flatten() {
        Some(f) => (f.path, f.dry_mass_kg, f.length_m.unwrap_or(m.length)),
        None => {
            notes.push(format!(
                "motor: {} {} ({:.1} mm x {:.0} mm): supply its thrust curve as {:?} next to the mission file (or import with --motors DIR); its dry mass and inertias are not in the .ork: placeholders 1 g and 0 written, replace them",
                m.manufacturer,
                m.designation,
                m.diameter * 1e3,
                m.length * 1e3,
                super::emit::motor_file_name(&m.designation)
            ));
            (super::emit::motor_file_name(&m.designation), None, m.length)
        }
    };
    let _ = writeln!(s, "file = {}", q(&file));
    let _ = writeln!(
        s,
        "position = {}                # nozzle exit: aft end of the motor mount + overhang",
        f((m.aft - offset).max(1e-6))
    );
    match dry {
        Some(kg) => {
            let _ = writeln!(
                s,
                "dry_mass = \"{} kg\"          # the file's loaded mass less its propellant",
                f(kg.max(1e-6))
            );
        }
        None => {
            let _ = writeln!(s, "dry_mass = \"0.001 kg\"        # placeholder: the casing's mass is not in the .ork");
        }
    }
    // OpenRocket puts a thrust-curve motor's centre of mass at mid-length, throughout the burn.
    let _ = writeln!(
        s,
        "dry_center_from_nozzle = {}\ndry_inertia_axial = 0.0\ndry_inertia_transverse = 0.0",
        f(length / 2.0)
    );
    if m.cluster_count > 1 {
        let _ = writeln!(
            s,
            "count = {}\ncluster_radius = {}",
            m.cluster_count,
            f(m.cluster_radius)
        );
    }
    length
}

/// `[<table>.grain]`: the propellant as a point at mid-length of a motor of `length` (no grain geometry in the
/// .ork; OpenRocket's centre of mass of a thrust-curve motor).
fn write_grain(s: &mut String, table: &str, length: f64) {
    let _ = writeln!(
        s,
        "\n[{table}.grain]\nmodel = \"point\"\ncenter_from_nozzle = {}\n",
        f(length / 2.0)
    );
}

/// The stages below the top one as `[[stages]]`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn write_stages(
    s: &mut String,
    d: &Design,
    plan: &Plan,
    motors: &[Option<StageMotor>],
    cfg: Option<&str>,
    options: &ImportOptions,
    taken: &mut Vec<String>,
    notes: &mut Vec<String>,
) {
    for k in 1..d.stages {
        let top = d.stage_tops[k];
        let name = stage_name(d, k);
        let elems = d.stage_mass(k);
        let (mass, cg) = shapes::combine(&elems);
        let (ia, it) = shapes::inertias(&elems);
        let _ = writeln!(s, "[[stages]]                   # {}", q(&d.stage_names[k]));
        let _ = writeln!(s, "name = {}", q(&name));
        let _ = writeln!(s, "mass = {}", f(mass.max(1e-6)));
        let _ = writeln!(s, "center_of_mass = {}", f((cg - top).max(0.0)));
        let _ = writeln!(s, "inertia_axial = \"{} kg m^2\"", f(ia.max(1e-6)));
        let _ = writeln!(s, "inertia_transverse = \"{} kg m^2\"", f(it.max(1e-6)));
        if let Some(sep) = &plan.separations[k] {
            let _ = writeln!(s, "separation = {sep}");
        }
        let parts: Vec<_> = d.parts.iter().filter(|p| p.stage == k).cloned().collect();
        let fins: Vec<_> = d.fins.iter().filter(|f| f.stage == k).cloned().collect();
        let _ = writeln!(
            s,
            "\n[stages.drag]                # the spent stage alone, estimated from its geometry\nestimate = true\n{}\n",
            super::airframe::drag_options(&parts, &fins)
        );
        // Its launch lugs: in its own drag, and in the stack's while it is attached.
        super::airframe::write_launch_lugs(s, "stages.drag", &d.lug_sizes, &[k]);
        let mixed = super::airframe::mixed_finishes(&parts, &fins);
        super::airframe::write_airframe(s, "stages", &parts, &fins, top, mixed, notes);
        let tubes: Vec<_> = d
            .tube_fins
            .iter()
            .filter(|t| t.stage == k)
            .cloned()
            .collect();
        super::airframe::write_tube_fins(s, "stages", &tubes, top);
        if let Some(Some(m)) = motors.get(k) {
            write_motor(
                s,
                "stages.motor",
                m,
                top,
                plan.ignitions.get(k),
                options,
                notes,
            );
        }
        let recovery: Vec<_> = d
            .recovery
            .iter()
            .filter(|r| r.stage == k)
            .cloned()
            .collect();
        let below = (k + 1 < d.stages).then(|| stage_name(d, k + 1));
        write_parachutes(
            s,
            "stages.parachutes",
            &recovery,
            cfg,
            motors.get(k).cloned().flatten().and_then(|m| m.motor.delay),
            &format!("{name}_burnout"),
            below.as_deref(),
            notes,
        );
        let pods: Vec<_> = d.pods.iter().filter(|p| p.stage == k).collect();
        super::pods::write_pods(
            s,
            "stages",
            &pods,
            top,
            k + 1 == d.stages,
            cfg,
            options,
            taken,
            notes,
        );
    }
}
