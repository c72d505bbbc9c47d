//! Parsing pod sets (`[[rocket.pods]]`, `[[stages.pods]]`): identical bodies evenly spaced beside an airframe,
//! each with its own airframe parts, mass and motor; a set that separates is a set of parallel (side) boosters,
//! which then fly on with their own drag and recovery.

use crate::error::MissionError;
use crate::parse::{parse_motor, parse_parachutes};
use crate::parse_rocket::{parse_drag_curve, parse_nose, parse_parts, Parts};
use crate::reader::{Bound, Table};
use crate::spec::*;
use crate::stages::{parse_body_name, parse_separation};
use crate::units::Dimension as D;

const POS: Bound = Bound::Positive;
const NONNEG: Bound = Bound::NonNegative;

/// The pod sets of the airframe table `t`; `drag_estimated`: whether `[rocket.drag]` is estimated (the pods'
/// drag is then estimated too while they are on).
pub(crate) fn parse_pods(t: &Table, drag_estimated: bool) -> Result<Vec<PodSpec>, MissionError> {
    let mut pods: Vec<PodSpec> = Vec::new();
    for p in t.tables("pods")? {
        let pod = parse_pod(&p, drag_estimated)?;
        if let Some(i) = pods.iter().position(|q| q.name == pod.name) {
            return Err(p.error(
                "name",
                format!("\"{}\"", pod.name),
                format!("a name not used by another pod set (pods[{i}] has it)"),
            ));
        }
        pods.push(pod);
    }
    Ok(pods)
}

fn parse_pod(t: &Table, drag_estimated: bool) -> Result<PodSpec, MissionError> {
    let name = parse_body_name(t, "a name such as \"boosters\"")?;
    let count = t.opt_u32("count", 1, 8)?.ok_or_else(|| {
        t.error(
            "count",
            "(missing)",
            "the number of pods in the set, 1 to 8",
        )
    })?;
    let nose = match t.opt_table("nose")? {
        Some(n) => Some(parse_nose(&n)?),
        None => None,
    };
    let parts = parse_parts(t)?;
    crate::parse_rocket::check_drag_overrides(t, nose.as_ref(), &parts, drag_estimated)?;
    let Parts {
        body_tubes,
        transitions,
        fins,
        tube_fins,
    } = parts;
    if nose.is_none()
        && body_tubes.is_empty()
        && transitions.is_empty()
        && fins.is_empty()
        && tube_fins.is_empty()
    {
        return Err(t.error(
            "body_tubes",
            "(missing)",
            "the pod's airframe: a nose, body tubes, transitions or fins, positions from the pod's forward end",
        ));
    }
    let motor = match t.opt_table("motor")? {
        None => None,
        Some(mt) => {
            let m = parse_motor(&mt)?;
            if m.ignition != IgnitionSpec::Default {
                return Err(mt.error(
                    "ignition",
                    "given",
                    "no ignition event: a pod's motors light with its airframe's motor",
                ));
            }
            if m.count > 1 || !m.mounts.is_empty() {
                return Err(mt.error(
                    if m.count > 1 { "count" } else { "mounts" },
                    "given",
                    "one motor in each pod (the set's count makes the cluster)",
                ));
            }
            if !m.unlit.is_empty() || m.misfire_probability > 0.0 {
                return Err(mt.error(
                    if m.unlit.is_empty() { "misfire_probability" } else { "unlit" },
                    "given",
                    "no misfire for a pod's motor (a pod set's motors light together with their airframe's)",
                ));
            }
            Some(m)
        }
    };
    let separation = parse_separation(t, SeparationSpec::Never, false)?;
    let separates = separation != SeparationSpec::Never;
    let drag = if t.has("drag") {
        Some(parse_drag_curve(
            t,
            "drag",
            " (a separated pod flies as a point mass with its own drag)",
        )?)
    } else if separates {
        return Err(t.error(
            "drag",
            "(missing)",
            "the drag of one pod flying alone after the separation: a coefficient, a Mach,Cd CSV file or a table with estimate = true",
        ));
    } else {
        None
    };
    if separates && !drag_estimated {
        return Err(t.error(
            "separation",
            "a separation",
            "\"never\" unless [rocket.drag] has estimate = true: the vehicle's drag with the pods on and after they leave is estimated from the geometry",
        ));
    }
    let parachutes = parse_parachutes(t, "a name not used by another of the pod's parachutes")?;
    if !parachutes.is_empty() && !separates {
        return Err(t.error(
            "parachutes",
            "given",
            "parachutes only on a pod set that separates (separation = { after = \"burnout\" } or { time = ... })",
        ));
    }
    let pod = PodSpec {
        name,
        count,
        radial_position_m: t.quantity("radial_position", D::Length, NONNEG)?,
        position_m: t.quantity("position", D::Length, NONNEG)?,
        mass_kg: t.quantity("mass", D::Mass, POS)?,
        center_of_mass_m: t.quantity("center_of_mass", D::Length, NONNEG)?,
        inertia_axial_kgm2: t.quantity("inertia_axial", D::Inertia, POS)?,
        inertia_transverse_kgm2: t.quantity("inertia_transverse", D::Inertia, POS)?,
        nose,
        body_tubes,
        transitions,
        fins,
        tube_fins,
        motor,
        separation,
        drag,
        parachutes,
    };
    if pod.count > 1 && pod.radial_position_m <= 0.0 {
        return Err(t.error(
            "radial_position",
            pod.radial_position_m,
            "the distance from the airframe's axis to each pod's axis, above 0 for more than one pod",
        ));
    }
    if separates && pod.motor.is_none() {
        return Err(t.error(
            "separation",
            "a separation",
            "\"never\" for pods without a motor: the pods that separate are boosters, each with its [..pods.motor]",
        ));
    }
    t.finish(&[
        "name",
        "count",
        "radial_position",
        "position",
        "mass",
        "center_of_mass",
        "inertia_axial",
        "inertia_transverse",
        "nose",
        "body_tubes",
        "transitions",
        "fins",
        "tube_fins",
        "motor",
        "separation",
        "drag",
        "parachutes",
    ])?;
    Ok(pod)
}
