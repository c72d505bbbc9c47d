//! OpenRocket's pod sets (`<podset>`) and parallel stages (`<parallelstage>`): each read as a design of its own
//! (its body parts in sequence, with what they hold), placed beside the body tube that holds it, and written as
//! `[[rocket.pods]]` or `[[stages.pods]]`; a parallel stage separates (parallel boosters), a pod set stays on.

use std::fmt::Write as _;

use roxmltree::Node;

use super::airframe::write_nose_shape;
use super::design::{elements, read_body_parts, read_inner, separation_of, Design, Separation};
use super::emit::{f, q, slug, write_parachutes};
use super::shapes;
use super::staged::{write_motor, StageMotor};
use super::xml::{child, name, num};
use super::ImportOptions;

/// A pod set or parallel stage, its own design with positions from its forward end.
#[derive(Debug)]
pub(crate) struct Pod {
    /// The stage of the body tube that holds it.
    pub stage: usize,
    pub name: String,
    pub count: u32,
    /// From the rocket's axis to each pod's axis \[m\].
    pub radial: f64,
    /// The pods' forward end from the nose tip \[m\].
    pub top: f64,
    /// A parallel stage (it separates), else a pod set (it stays on).
    pub parallel: bool,
    pub separation: Separation,
    pub design: Design,
}

/// A pod's length: its body parts end to end, as OpenRocket places them (each after the one before).
pub(crate) fn pod_length(c: Node) -> f64 {
    elements(c)
        .filter(|p| matches!(p.tag_name().name(), "nosecone" | "bodytube" | "transition"))
        .map(|p| num(p, "length").unwrap_or(0.0))
        .sum()
}

/// Reads the pod set or parallel stage `c`, its forward end at `top` from the nose tip, beside a body tube of
/// outer radius `host_r`, into `d.pods`.
pub(crate) fn read_pod(d: &mut Design, c: Node, top: f64, host_r: f64) {
    let mut pd = Design {
        stages: 1,
        stage_names: vec![name(c)],
        stage_tops: vec![0.0],
        ..Design::default()
    };
    let mut inner = Vec::new();
    read_body_parts(&mut pd, c, 0, 0.0, &mut inner);
    read_inner(&mut pd, inner);
    let bounding = pd
        .parts
        .iter()
        .flat_map(|p| [p.fore_r, p.aft_r])
        .flatten()
        .fold(0.0, f64::max);
    // OpenRocket's RadiusMethod: coaxial 0; free: the offset from the parent's axis; surface: touching the
    // parent; relative: touching it plus the offset (the parent's outer radius plus the pod's bounding radius).
    let (method, offset) = match child(c, "radiusoffset") {
        Some(r) => (
            r.attribute("method").unwrap_or("relative").to_string(),
            r.text().and_then(|t| t.trim().parse().ok()).unwrap_or(0.0),
        ),
        None => ("relative".to_string(), 0.0),
    };
    let radial = match method.as_str() {
        "coaxial" => 0.0,
        "free" => offset,
        "surface" => host_r + bounding,
        _ => host_r + bounding + offset,
    };
    if !pd.pods.is_empty() {
        d.notes.push(format!(
            "pod set {}: the pod sets inside it are not read",
            q(&name(c))
        ));
    }
    d.notes.append(&mut pd.notes);
    d.pods.push(Pod {
        stage: d.current_stage,
        name: name(c),
        count: num(c, "instancecount")
            .map(|n| n.round().clamp(1.0, 8.0) as u32)
            .unwrap_or(1),
        radial: radial.max(0.0),
        top,
        parallel: c.tag_name().name() == "parallelstage",
        separation: separation_of(c),
        design: pd,
    });
}

/// `[[<table>.pods]]` for each pod set of `pods` on an airframe whose forward end is `host_top` from the nose tip
/// (`table`: `rocket`, `stages`); `may_separate`: whether that airframe is the bottom stage (only its boosters
/// separate); `taken`: the names in use, to which each pod set's is added.
#[allow(clippy::too_many_arguments)]
pub(crate) fn write_pods(
    s: &mut String,
    table: &str,
    pods: &[&Pod],
    host_top: f64,
    may_separate: bool,
    cfg: Option<&str>,
    options: &ImportOptions,
    taken: &mut Vec<String>,
    notes: &mut Vec<String>,
) {
    for pod in pods {
        let pd = &pod.design;
        let t = format!("{table}.pods");
        let base = slug(&pod.name).to_ascii_lowercase();
        let mut nm = base.clone();
        let mut k = 2;
        while taken.contains(&nm) || crate::stages::RESERVED_STAGE_NAMES.contains(&nm.as_str()) {
            nm = format!("{base}_{k}");
            k += 1;
        }
        taken.push(nm.clone());
        let motors: Vec<_> = pd
            .motors
            .iter()
            .filter(|m| cfg.is_none() || m.configid.as_deref() == cfg)
            .collect();
        let motor = motors
            .iter()
            .max_by(|a, b| a.aft.total_cmp(&b.aft))
            .map(|m| {
                let mut m = (*m).clone();
                if m.cluster_count > 1 {
                    notes.push(format!(
                        "pod set {}: its cluster of {} {} written as one motor in each pod",
                        q(&pod.name),
                        m.cluster_count,
                        m.designation
                    ));
                    m.cluster_count = 1;
                }
                m
            });
        if motors.len() > 1 {
            notes.push(format!(
                "pod set {}: {} motor mounts in each pod; only the aftmost ({}) is flown",
                q(&pod.name),
                motors.len(),
                motor.as_ref().map_or("?", |m| m.designation.as_str())
            ));
        }
        if let Some(m) = &motor {
            if !matches!(m.ignition_event.as_str(), "automatic" | "launch")
                || m.ignition_delay != 0.0
            {
                notes.push(format!(
                    "pod set {}: its motor lights at {:?} + {} s in OpenRocket; a pod's motors light with its airframe's",
                    q(&pod.name),
                    m.ignition_event,
                    f(m.ignition_delay)
                ));
            }
        }
        let separation = pod_separation(pod, motor.as_ref(), may_separate, cfg, notes);
        let (mass, cg) = shapes::combine(&pd.mass);
        let (ia, it) = shapes::inertias(&pd.mass);
        let (mass, cg) = if mass.is_finite() && mass > 0.0 && cg.is_finite() {
            (mass, cg)
        } else {
            notes.push(format!(
                "pod set {}: no mass in the design; 1 g written",
                q(&pod.name)
            ));
            (0.001, pod_length_of(pd) / 2.0)
        };
        let _ = writeln!(s, "[[{t}]]                   # {}", q(&pod.name));
        let _ = writeln!(s, "name = {}", q(&nm));
        let _ = writeln!(s, "count = {}", pod.count);
        let _ = writeln!(s, "radial_position = {}", f(pod.radial));
        let _ = writeln!(s, "position = {}", f(pod.top - host_top));
        let _ = writeln!(s, "mass = {}", f(mass));
        let _ = writeln!(s, "center_of_mass = {}", f(cg.max(0.0)));
        // In g cm^2: a small pod's inertias are below the kg m^2 figure's sixth decimal.
        let _ = writeln!(s, "inertia_axial = \"{} g cm^2\"", f((ia * 1e7).max(1e-3)));
        let _ = writeln!(
            s,
            "inertia_transverse = \"{} g cm^2\"",
            f((it * 1e7).max(1e-3))
        );
        if let Some(sep) = &separation {
            let _ = writeln!(s, "separation = {sep}");
            let _ = writeln!(
                s,
                "\n[{t}.drag]                # one booster alone, estimated from its geometry\nestimate = true\n{}\n",
                super::airframe::drag_options(&pd.parts, &pd.fins)
            );
        }
        let mut parts = pd.parts.as_slice();
        if let Some(nose) = parts.first().filter(|p| p.kind == "nose" && p.len > 0.0) {
            if let Some(r) = nose.aft_r.filter(|r| *r > 0.0) {
                let _ = writeln!(s, "\n[{t}.nose]                # {}", q(&nose.name));
                write_nose_shape(s, nose.shape, &nose.shape_name, nose.len, r, notes);
                let _ = writeln!(s, "length = {}", f(nose.len));
                let _ = writeln!(
                    s,
                    "diameter = {}{}\n",
                    f(2.0 * r),
                    super::airframe::drag_override_line(nose.cd_override)
                );
                parts = &parts[1..];
            }
        }
        let parts: Vec<_> = parts
            .iter()
            .filter(|p| p.fore_r.unwrap_or(0.0) > 0.0 || p.aft_r.unwrap_or(0.0) > 0.0)
            .cloned()
            .collect();
        let mixed = super::airframe::mixed_finishes(&pd.parts, &pd.fins);
        super::airframe::write_airframe(s, &t, &parts, &pd.fins, 0.0, mixed, notes);
        super::airframe::write_tube_fins(s, &t, &pd.tube_fins, 0.0);
        if let Some(m) = motor {
            write_motor(
                s,
                &format!("{t}.motor"),
                &StageMotor {
                    motor: m,
                    extras: Vec::new(),
                },
                0.0,
                None,
                options,
                notes,
            );
        }
        if separation.is_some() {
            // A booster's recovery counts from its separation (OpenRocket's ejection charge separates it).
            write_parachutes(
                s,
                &format!("{t}.parachutes"),
                &pd.recovery,
                cfg,
                Some(0.0),
                "separation",
                None,
                notes,
            );
        } else if !pd.recovery.is_empty() {
            notes.push(format!(
                "pod set {}: its recovery devices are not carried over (the pods stay on the rocket)",
                q(&pod.name)
            ));
        }
        notes.push(format!(
            "pod set {}: {} pod(s) {} m from the axis, flown with the rocket as axially symmetric (OpenRocket flies the axial centre of mass and sums the pods' forces too){}",
            q(&pod.name),
            pod.count,
            f(pod.radial),
            if separation.is_some() {
                "; they separate as boosters, each flying to its own landing as a point mass"
            } else {
                ""
            }
        ));
    }
}

/// A pod's length from its parts \[m\].
fn pod_length_of(d: &Design) -> f64 {
    d.parts.iter().map(|p| p.top + p.len).fold(0.0, f64::max)
}

/// The `separation = ...` of a parallel stage in configuration `cfg`, None for a pod set that stays on.
fn pod_separation(
    pod: &Pod,
    motor: Option<&super::design::Motor>,
    may_separate: bool,
    cfg: Option<&str>,
    notes: &mut Vec<String>,
) -> Option<String> {
    if !pod.parallel {
        return None;
    }
    let ((event, delay), configs) = &pod.separation;
    let (event, delay) = configs
        .iter()
        .find(|c| Some(c.0.as_str()) == cfg)
        .map(|c| (c.1.clone(), c.2))
        .unwrap_or_else(|| (event.clone(), *delay));
    if event == "never" {
        return None;
    }
    let Some(m) = motor else {
        notes.push(format!(
            "parallel stage {}: no motor in this configuration; flown attached (a pod set that separates is a booster with a motor)",
            q(&pod.name)
        ));
        return None;
    };
    if !may_separate {
        notes.push(format!(
            "parallel stage {}: on a stage above the bottom one; flown attached (only the bottom stage's boosters separate)",
            q(&pod.name)
        ));
        return None;
    }
    let after = match event.as_str() {
        "burnout" => delay,
        "ejection" => m.delay.unwrap_or(0.0) + delay,
        other => {
            notes.push(format!(
                "parallel stage {}: separation at {other:?} is not flown; written as at its burnout plus {} s",
                q(&pod.name),
                f(delay)
            ));
            delay
        }
    };
    Some(format!(
        "{{ after = \"burnout\", delay = \"{} s\" }}",
        f(after.max(0.0))
    ))
}
