//! Parsing `[[stages]]`: the stages below `[rocket]`, from the one just below it to the bottom one, and the
//! checks across them (names, separations, the air-start of each motor above a stage).

use crate::error::MissionError;
use crate::parse::{parse_motor, parse_parachutes};
use crate::parse_rocket::{parse_drag_curve, parse_parts, Parts};
use crate::reader::{Bound, Table};
use crate::spec::*;
use crate::units::Dimension as D;

const POS: Bound = Bound::Positive;
const NONNEG: Bound = Bound::NonNegative;

/// Events a flight records for its own reasons; a stage named like one would make its events ambiguous.
pub(crate) const RESERVED_STAGE_NAMES: &[&str] = &[
    "main",
    "ignition",
    "liftoff",
    "rail_exit",
    "burnout",
    "apogee",
    "landing",
    "separation",
];

/// The `[[stages]]` of the mission, checked against the top stage's motor and airframe.
pub(crate) fn parse_stages(
    root: &Table,
    top_motor: &MotorSpec,
    rocket: &RocketSpec,
) -> Result<Vec<StageSpec>, MissionError> {
    let tables = root.tables("stages")?;
    let mut stages: Vec<StageSpec> = Vec::with_capacity(tables.len());
    for t in &tables {
        let stage = parse_stage(t, rocket)?;
        if let Some(i) = stages.iter().position(|s| s.name == stage.name) {
            return Err(t.error(
                "name",
                format!("\"{}\"", stage.name),
                format!("a name not used by another stage (stages[{i}] has it)"),
            ));
        }
        stages.push(stage);
    }
    // Each motor above a stage lights on an event of that stage (its separation by default); the bottom motor
    // lights on the pad.
    let motor_field = |i: usize| -> String {
        if i == 0 {
            "motor.ignition".to_string()
        } else {
            format!("stages[{}].motor.ignition", i - 1)
        }
    };
    let motors: Vec<&MotorSpec> = std::iter::once(top_motor)
        .chain(stages.iter().map(|s| &s.motor))
        .collect();
    for (i, motor) in motors.iter().enumerate() {
        let below = stages.get(i);
        let written = motor
            .ignition_after
            .as_ref()
            .map_or_else(|| "given".to_string(), |a| format!("\"{a}\""));
        match (&motor.ignition, below) {
            (IgnitionSpec::Default, _) => {}
            (_, None) => {
                let at = if motor.ignition_after.is_some() {
                    format!("{}.after", motor_field(i))
                } else {
                    motor_field(i)
                };
                return Err(root.error(
                    &at,
                    written,
                    "no ignition: the bottom stage's motor lights on the pad (only a motor above a stage is air-started)",
                ));
            }
            (
                IgnitionSpec::AfterSeparation { .. } | IgnitionSpec::AfterBurnout { .. },
                Some(stage),
            ) => {
                let accepted = [
                    format!("{}_separation", stage.name),
                    format!("{}_burnout", stage.name),
                ];
                if !motor
                    .ignition_after
                    .as_ref()
                    .is_some_and(|a| accepted.contains(a))
                {
                    return Err(root.error(
                        &format!("{}.after", motor_field(i)),
                        written,
                        format!(
                            "\"{}\" or \"{}\": a motor above a stage lights after that stage's separation or burnout",
                            accepted[0], accepted[1]
                        ),
                    ));
                }
            }
            _ => {}
        }
        // Hot staging: a separation at the ignition of the motor above needs that ignition not to wait for it.
        if let Some(stage) = below {
            let waits = matches!(
                motor.ignition,
                IgnitionSpec::Default | IgnitionSpec::AfterSeparation { .. }
            );
            if waits && matches!(stage.separation, SeparationSpec::AfterUpperIgnition { .. }) {
                return Err(root.error(
                    &format!("stages[{i}].separation.after"),
                    "\"upper_ignition\"",
                    format!(
                        "an event that does not wait for this separation: the motor above ({}) lights after it; give that motor an ignition of its own ({{ after = \"{}_burnout\", delay = <time> }}, {{ time = ... }} or {{ altitude = ... }}), or separate after \"burnout\", \"apogee\", a time or an altitude",
                        motor_field(i),
                        stage.name
                    ),
                ));
            }
        }
    }
    check_pods(root, rocket, &stages)?;
    Ok(stages)
}

/// Pod sets across the airframes: their names unique among the stages' and each other's (they name bodies and
/// events), and only the bottom stage's sets separating (parallel boosters burn from the pad and leave before
/// the stage they are on).
fn check_pods(root: &Table, rocket: &RocketSpec, stages: &[StageSpec]) -> Result<(), MissionError> {
    let hosts = std::iter::once(("rocket".to_string(), &rocket.pods)).chain(
        stages
            .iter()
            .enumerate()
            .map(|(i, s)| (format!("stages[{i}]"), &s.pods)),
    );
    let mut names: Vec<(String, String)> = stages
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name.clone(), format!("stages[{i}]")))
        .collect();
    let bottom = stages.len();
    for (h, (host, pods)) in hosts.enumerate() {
        for (j, pod) in pods.iter().enumerate() {
            let field = format!("{host}.pods[{j}]");
            if let Some((_, other)) = names.iter().find(|(n, _)| *n == pod.name) {
                return Err(root.error(
                    &format!("{field}.name"),
                    format!("\"{}\"", pod.name),
                    format!("a name not used by another stage or pod set ({other} has it)"),
                ));
            }
            names.push((pod.name.clone(), field.clone()));
            if pod.separation != SeparationSpec::Never && h != bottom {
                return Err(root.error(
                    &format!("{field}.separation"),
                    "a separation",
                    "\"never\" on a stage above another: only the bottom stage's pod sets separate (parallel boosters lit on the pad)",
                ));
            }
        }
    }
    Ok(())
}

fn parse_stage(t: &Table, rocket: &RocketSpec) -> Result<StageSpec, MissionError> {
    let name = parse_body_name(t, "a name such as \"booster\"")?;
    let parts = parse_parts(t)?;
    crate::parse_rocket::check_drag_overrides(t, None, &parts, rocket.drag.estimate.is_some())?;
    let Parts {
        body_tubes,
        transitions,
        fins,
        tube_fins,
    } = parts;
    if body_tubes.is_empty() && transitions.is_empty() {
        return Err(t.error(
            "body_tubes",
            "(missing)",
            "at least one body tube or transition: the stage's airframe, positions from its forward end",
        ));
    }
    let motor = parse_motor(&t.table("motor")?)?;
    let separation = parse_separation(t, SeparationSpec::AfterBurnout { delay_s: 0.0 }, true)?;
    let drag = parse_drag_curve(
        t,
        "drag",
        " (a spent stage flies as a point mass with its own drag)",
    )?;
    let stack_drag = if t.has("stack_drag") {
        Some(parse_drag_curve(t, "stack_drag", "")?)
    } else if rocket.drag.estimate.is_some() {
        None
    } else {
        return Err(t.error(
            "stack_drag",
            "(missing)",
            "the drag of the stack while this stage is its bottom one (a coefficient, a Mach,Cd CSV file or a table); it can be left out when [rocket.drag] has estimate = true, and is then estimated from the stack's geometry",
        ));
    };
    let parachutes = parse_parachutes(t, "a name not used by another of the stage's parachutes")?;
    let stage = StageSpec {
        name,
        mass_kg: t.quantity("mass", D::Mass, POS)?,
        center_of_mass_m: t.quantity("center_of_mass", D::Length, NONNEG)?,
        inertia_axial_kgm2: t.quantity("inertia_axial", D::Inertia, POS)?,
        inertia_transverse_kgm2: t.quantity("inertia_transverse", D::Inertia, POS)?,
        body_tubes,
        transitions,
        fins,
        tube_fins,
        motor,
        separation,
        drag,
        stack_drag,
        parachutes,
        pods: crate::pods::parse_pods(t, rocket.drag.estimate.is_some())?,
    };
    t.finish(&[
        "name",
        "mass",
        "center_of_mass",
        "inertia_axial",
        "inertia_transverse",
        "body_tubes",
        "transitions",
        "fins",
        "tube_fins",
        "motor",
        "separation",
        "drag",
        "stack_drag",
        "parachutes",
        "pods",
    ])?;
    Ok(stage)
}

/// The `name` of a stage or a pod set: letters, digits, '_' and '-', not one of the flight's own event names
/// (`example` shows one in the error when it is missing).
pub(crate) fn parse_body_name(t: &Table, example: &str) -> Result<String, MissionError> {
    let name = t.string("name", example)?.to_string();
    let valid = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if !valid || RESERVED_STAGE_NAMES.contains(&name.as_str()) {
        return Err(t.error(
            "name",
            format!("\"{name}\""),
            format!(
                "a name of letters, digits, '_' and '-', other than {}",
                RESERVED_STAGE_NAMES.join(", ")
            ),
        ));
    }
    Ok(name)
}

/// `separation` of a stage or a pod set: after its own motor's burnout and a delay, at a flight time, or never
/// (`default` when left out); a stage's also at an altitude, after apogee or after the ignition of the motor
/// above it (`stage`).
pub(crate) fn parse_separation(
    t: &Table,
    default: SeparationSpec,
    stage: bool,
) -> Result<SeparationSpec, MissionError> {
    let accepted = if stage { SEPARATION_STAGE } else { SEPARATION };
    let separation = match t.raw("separation") {
        None => default,
        Some(toml::Value::String(s)) if s == "never" => SeparationSpec::Never,
        Some(toml::Value::Table(_)) => {
            let st = t.opt_table("separation")?.expect("checked to be a table");
            let (spec, keys): (_, &[&str]) = if st.has("time") {
                let time_s = st.quantity("time", D::Time, POS)?;
                (SeparationSpec::Time { time_s }, &["time"])
            } else if stage && st.has("altitude") {
                let height_m = st.quantity("altitude", D::Length, POS)?;
                (SeparationSpec::Altitude { height_m }, &["altitude"])
            } else {
                let after = st.opt_string("after")?;
                let delay = || st.quantity_or("delay", D::Time, NONNEG, 0.0);
                let spec = match after {
                    Some("burnout") => SeparationSpec::AfterBurnout { delay_s: delay()? },
                    Some("apogee") if stage => SeparationSpec::AfterApogee { delay_s: delay()? },
                    Some("upper_ignition") if stage => {
                        SeparationSpec::AfterUpperIgnition { delay_s: delay()? }
                    }
                    Some(other) => {
                        return Err(st.error("after", format!("\"{other}\""), accepted));
                    }
                    None => return Err(st.error("after", "(missing)", accepted)),
                };
                (spec, &["after", "delay"])
            };
            st.finish(keys)?;
            spec
        }
        Some(other) => return Err(t.error("separation", other, accepted)),
    };
    Ok(separation)
}

const SEPARATION: &str = "{ after = \"burnout\", delay = <time> } (the burnout of its own motor; the default, with no delay), { time = <flight time> }, or \"never\"";
const SEPARATION_STAGE: &str = "{ after = \"burnout\", delay = <time> } (the burnout of its own motor; the default, with no delay), { after = \"apogee\", delay = <time> }, { after = \"upper_ignition\", delay = <time> } (the ignition of the motor above: hot staging), { altitude = <height above the pad> } (climbing through it), { time = <flight time> }, or \"never\"";
