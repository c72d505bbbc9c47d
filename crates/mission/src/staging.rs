//! Building a rocket of several stages: the stack at each step of its staging, and what each separation leaves.
//!
//! The stages are given top-down (`[rocket]`, then `[[stages]]` from the one just below it to the bottom one);
//! each stage's positions start at its forward end, which sits at the aft end of the airframe above it. The
//! configuration with k stages attached flies the bottom stage's motor; everything above rides on it (its
//! structure, and its motors as mounts of their own, full until they light: a hot-staged motor burns on the
//! stack), so the stack's mass is exactly the sum of what its separation leaves. Each motor's ignition and each
//! separation are fixed here when known before the flight (`Timing`), or left as a cue the flight decides.
//! Its aerodynamics are those of its whole geometry (the nose to the bottom stage's aft end), estimated when
//! `[rocket.drag]` is estimated or from the stage's `stack_drag`.

use crate::aero_build::{aero_table, aft_end, AirframeParts, AirframeSource};
use crate::build::{build_parachutes, model_err, BuildCache};
use crate::error::MissionError;
use crate::motor_build::mounts;
use crate::pod_build::{carrying, pod_alone, pod_sets, with_pods, PodSet};
use crate::spec::{IgnitionSpec, MissionSpec, SeparationSpec, StageSpec};
use apogee_flight::mass::MassPart;
use apogee_flight::{Aerodynamics, Cue, Mount, Stage, Vehicle};

/// The stack on the pad, and the stages in the order they separate (the bottom stage first), from the top
/// stage's vehicle.
pub(crate) fn build_stages(
    spec: &MissionSpec,
    top: Vehicle,
    cache: Option<&BuildCache>,
) -> Result<(Vehicle, Vec<Stage>), MissionError> {
    let r = &spec.rocket;
    let rocket_parts = rocket_parts(spec);
    let (offsets, _) = stack_layout(spec);

    // Each stage's motors (positions from its forward end) at the times, or on the cues, of its ignition.
    let mut own_mounts = Vec::with_capacity(spec.stages.len());
    for (i, st) in spec.stages.iter().enumerate() {
        let mut m = mounts(spec, &st.motor, &format!("stages[{i}].motor"), 0.0, cache)?;
        for mount in &mut m {
            mount.stage = Some(st.name.clone());
        }
        own_mounts.push(m);
    }
    let top_mounts = top.mounts.clone();
    let times = Timing::of(spec, &own_mounts)?;
    let top = Vehicle::with_mounts(
        top.dry_mass_kg,
        top.dry_cg_m,
        top.dry_inertia_axial_kgm2,
        top.dry_inertia_transverse_kgm2,
        times.lit(0, top_mounts),
        top.aero.clone(),
    )
    .map_err(|e| model_err(spec, "motor", e))?;

    // configs[k]: the vehicle with the first k stages below the rocket attached; configs[0] is the rocket.
    let mut configs = vec![top];
    let mut spent = Vec::with_capacity(spec.stages.len());
    for (i, st) in spec.stages.iter().enumerate() {
        let field = format!("stages[{i}]");
        let motor_mounts = times.lit(i + 1, own_mounts[i].clone());
        let structure = MassPart {
            mass_kg: st.mass_kg,
            cg_m: st.center_of_mass_m,
            inertia_axial_kgm2: st.inertia_axial_kgm2,
            inertia_transverse_kgm2: st.inertia_transverse_kgm2,
        };
        let vehicle_err = |e| model_err(spec, &format!("{field}.motor"), e);

        // The stack down to this stage.
        let mut parts = vec![rocket_parts.clone()];
        parts.extend(
            spec.stages[..=i]
                .iter()
                .zip(&offsets)
                .map(|(s, &o)| own_parts(s, o)),
        );
        let source = AirframeSource {
            nose: Some(&r.nose),
            reference_diameter_m: r.reference_diameter_m,
            reynolds_length_m: None,
        };
        // Estimated from the stack's geometry with `[rocket.drag]`'s options, and the launch guides of every
        // stage attached (each stage's own drag estimate lists its own).
        let mut estimated = r.drag.clone();
        if let Some(est) = &mut estimated.estimate {
            for s in &spec.stages[..=i] {
                if let Some(own) = &s.drag.estimate {
                    est.launch_guides.extend(own.launch_guides.iter().cloned());
                }
            }
        }
        let (drag, drag_field, drag_key) = match &st.stack_drag {
            Some(d) => (d, field.clone(), "stack_drag"),
            None => (&estimated, "rocket".to_string(), "drag"),
        };
        let table = aero_table(
            spec,
            Some(&source),
            &parts,
            drag,
            None,
            st.motor.nozzle_exit_equivalent_m(),
            &drag_field,
            drag_key,
            cache,
        )?;
        // The pods of the stages above ride on as part of them (in `configs[i]`'s mass and mounts), this stage's
        // that stay on are added with it; its boosters are added to the stack on the pad (`boosters`).
        let stack_length = offsets[i] + aft_end(&own_parts(st, 0.0));
        let d_ref = table.reference_diameter_m();
        let mut above = pod_sets(spec, &r.pods, "rocket", 0.0, d_ref, stack_length, cache)?;
        for (j, s) in spec.stages[..i].iter().enumerate() {
            above.extend(pod_sets(
                spec,
                &s.pods,
                &format!("stages[{j}]"),
                offsets[j],
                d_ref,
                stack_length,
                cache,
            )?);
        }
        let above: Vec<_> = above.iter().filter(|p| !p.separates()).collect();
        let table = with_pods(spec, table, &above)?;
        let own = pod_sets(
            spec,
            &st.pods,
            &field,
            offsets[i],
            d_ref,
            stack_length,
            cache,
        )?;
        let own: Vec<_> = own.iter().filter(|p| !p.separates()).collect();
        // The stack carries the motors above as mounts of their own (lit at their times: before this stage
        // separates, when they are hot-staged), after this stage's.
        let dry = MassPart::combine(&[configs[i].dry_part(), structure.shifted(offsets[i])]);
        let mut aero = Aerodynamics::from_shared(table);
        aero.drag_scale = r.drag_scale;
        let stack = Vehicle::with_mounts(
            dry.mass_kg,
            dry.cg_m,
            dry.inertia_axial_kgm2,
            dry.inertia_transverse_kgm2,
            motor_mounts
                .iter()
                .cloned()
                .map(|mut m| {
                    m.position_m += offsets[i];
                    m
                })
                .chain(configs[i].mounts.iter().cloned())
                .collect(),
            aero,
        )
        .map_err(vehicle_err)?;
        let stack = carrying(spec, &stack, &own)?;

        // The stage alone, in its own frame.
        let table = aero_table(
            spec,
            None,
            &[own_parts(st, 0.0)],
            &st.drag,
            None,
            st.motor.nozzle_exit_equivalent_m(),
            &field,
            "drag",
            cache,
        )?;
        let alone = Vehicle::with_mounts(
            structure.mass_kg,
            structure.cg_m,
            structure.inertia_axial_kgm2,
            structure.inertia_transverse_kgm2,
            motor_mounts,
            Aerodynamics::from_shared(table),
        )
        .map_err(vehicle_err)?;
        let own_alone = pod_sets(
            spec,
            &st.pods,
            &field,
            0.0,
            alone.aero.reference_diameter_m,
            aft_end(&own_parts(st, 0.0)),
            cache,
        )?;
        let own_alone: Vec<_> = own_alone.iter().filter(|p| !p.separates()).collect();
        let alone = carrying(spec, &alone, &own_alone)?;
        let parachutes = build_parachutes(
            spec,
            &st.parachutes,
            &format!("{field}.parachutes"),
            &["separation", "apogee"],
            &[format!("{}_burnout", st.name)],
        )?;
        configs.push(stack);
        spent.push((alone, parachutes));
    }

    // The stages in the order they separate, from the bottom one up.
    let n = spec.stages.len();
    let mut stages = Vec::with_capacity(n);
    for k in (1..=n).rev() {
        let st = &spec.stages[k - 1];
        let (alone, parachutes) = spent[k - 1].clone();
        let (separation_s, separation_cue) = match &times.separation[k - 1] {
            When::At(t) => (*t, None),
            When::Cue(c) => (f64::INFINITY, Some(c.clone())),
        };
        stages.push(Stage {
            name: st.name.clone(),
            separation_s,
            separation_cue,
            upper: configs[k - 1].clone(),
            spent: alone,
            spent_offset_m: offsets[k - 1],
            spent_count: 1,
            spent_radius_m: 0.0,
            spent_parachutes: parachutes,
        });
    }
    let stack = configs.swap_remove(n);
    Ok((stack, stages))
}

/// A time the mission fixes before the flight, or a cue the flight decides it by.
#[derive(Debug, Clone)]
enum When {
    At(f64),
    Cue(Cue),
}

impl When {
    /// `delay_s` later.
    fn later(&self, delay_s: f64) -> When {
        match self {
            When::At(t) => When::At(t + delay_s),
            When::Cue(Cue::Climbing {
                height_agl_m,
                delay_s: d,
            }) => When::Cue(Cue::Climbing {
                height_agl_m: *height_agl_m,
                delay_s: d + delay_s,
            }),
            When::Cue(Cue::After { event, delay_s: d }) => When::Cue(Cue::After {
                event: event.clone(),
                delay_s: d + delay_s,
            }),
        }
    }

    /// A fixed time, or the event `event` plus `delay_s` when the flight decides it.
    fn or_after(&self, event: String, delay_s: f64) -> When {
        match self {
            When::At(t) => When::At(t + delay_s),
            When::Cue(_) => When::Cue(Cue::After { event, delay_s }),
        }
    }
}

/// When each stage's motors light and each stage separates. Index k counts motors from the top (0: `[motor]`,
/// k: `stages[k-1].motor`); `separation[k-1]` is `stages[k-1]`'s.
struct Timing {
    ignition: Vec<When>,
    separation: Vec<When>,
}

impl Timing {
    /// From the bottom stage (lit on the pad) up: a separation after its burnout, at a time, at an altitude, after
    /// apogee or after the ignition of the motor above; the motor above after the separation or burnout of the
    /// stage below, at a time or at an altitude. `own[i]`: `stages[i]`'s mounts, times from its ignition.
    fn of(spec: &MissionSpec, own: &[Vec<Mount>]) -> Result<Timing, MissionError> {
        let n = spec.stages.len();
        let burn = |mounts: &[Mount]| {
            mounts
                .iter()
                .map(|m| m.ignition_s + m.motor.burn_time())
                .fold(0.0, f64::max)
        };
        let mut ignition = vec![When::At(f64::INFINITY); n + 1];
        let mut separation = vec![When::At(f64::INFINITY); n];
        ignition[n] = When::At(0.0);
        let mut previous_separation = 0.0;
        for k in (1..=n).rev() {
            let st = &spec.stages[k - 1];
            let field = format!("stages[{}].separation", k - 1);
            let burnout = ignition[k].or_after(format!("{}_burnout", st.name), 0.0);
            let burnout = match burnout {
                When::At(t) => When::At(t + burn(&own[k - 1])),
                cue => cue,
            };
            let above = if k == 1 {
                &spec.motor
            } else {
                &spec.stages[k - 2].motor
            };
            // The motor above, when its ignition does not wait for this separation.
            let own_ignition = match above.ignition {
                IgnitionSpec::AfterBurnout { delay_s } => Some(burnout.later(delay_s)),
                IgnitionSpec::Time { time_s } => Some(When::At(time_s)),
                IgnitionSpec::Altitude { height_m } => Some(When::Cue(Cue::Climbing {
                    height_agl_m: height_m,
                    delay_s: 0.0,
                })),
                IgnitionSpec::Default | IgnitionSpec::AfterSeparation { .. } => None,
            };
            let above_event = apogee_flight::mission::motor_event(
                (k >= 2).then(|| spec.stages[k - 2].name.as_str()),
                "ignition",
            );
            separation[k - 1] = match st.separation {
                SeparationSpec::AfterBurnout { delay_s } => burnout.later(delay_s),
                SeparationSpec::Time { time_s } => When::At(time_s),
                SeparationSpec::Never => When::At(f64::INFINITY),
                SeparationSpec::Altitude { height_m } => When::Cue(Cue::Climbing {
                    height_agl_m: height_m,
                    delay_s: 0.0,
                }),
                SeparationSpec::AfterApogee { delay_s } => When::Cue(Cue::After {
                    event: "apogee".into(),
                    delay_s,
                }),
                SeparationSpec::AfterUpperIgnition { delay_s } => match &own_ignition {
                    Some(w) => w.or_after(above_event, delay_s),
                    None => {
                        return Err(model_err(
                            spec,
                            &format!("{field}.after"),
                            "the motor above lights after this separation (checked when the mission is read)",
                        ))
                    }
                },
            };
            if let When::At(separation_s) = separation[k - 1] {
                if separation_s <= previous_separation && previous_separation.is_finite() {
                    return Err(model_err(
                        spec,
                        &format!("{field}.time"),
                        format!(
                            "the stage would separate at {separation_s} s, not after the stage below it ({previous_separation} s); a stage separates after its ignition and after the stage below it"
                        ),
                    ));
                }
                previous_separation = separation_s;
            }
            ignition[k - 1] = match (own_ignition, &above.ignition) {
                (Some(w), _) => w,
                (None, IgnitionSpec::AfterSeparation { delay_s }) => {
                    separation[k - 1].or_after(format!("{}_separation", st.name), *delay_s)
                }
                (None, _) => separation[k - 1].or_after(format!("{}_separation", st.name), 0.0),
            };
        }
        Ok(Timing {
            ignition,
            separation,
        })
    }

    /// Mounts whose times count from their motor's ignition, lit at motor k's time or on its cue.
    fn lit(&self, k: usize, mut mounts: Vec<Mount>) -> Vec<Mount> {
        for m in &mut mounts {
            match self.ignition[k].later(m.ignition_s) {
                When::At(t) => m.ignition_s = t,
                When::Cue(c) => {
                    m.ignition_s = f64::INFINITY;
                    m.cue = Some(c);
                }
            }
        }
        mounts
    }
}

/// The top stage's (`[rocket]`) parts, positions from the nose tip.
fn rocket_parts(spec: &MissionSpec) -> AirframeParts<'_> {
    let r = &spec.rocket;
    AirframeParts {
        offset_m: 0.0,
        body_tubes: &r.body_tubes,
        transitions: &r.transitions,
        fins: &r.fins,
        tube_fins: &r.tube_fins,
    }
}

/// Each stage's forward end aft of the nose tip, and the whole stack's length \[m\].
fn stack_layout(spec: &MissionSpec) -> (Vec<f64>, f64) {
    let mut offsets = Vec::with_capacity(spec.stages.len());
    let mut end = spec.rocket.nose.length_m.max(aft_end(&rocket_parts(spec)));
    for st in &spec.stages {
        offsets.push(end);
        end += aft_end(&own_parts(st, 0.0));
    }
    (offsets, end)
}

/// The stack on the pad with the bottom stage's boosters (its pod sets that separate), and the separations with
/// theirs first, in the order they come, from the stack without them (`bottom`) and its `stages`. Each booster
/// set lights with the bottom stage and leaves before it; the vehicle between two separations carries the sets
/// still on.
pub(crate) fn boosters(
    spec: &MissionSpec,
    bottom: Vehicle,
    stages: Vec<Stage>,
    cache: Option<&BuildCache>,
) -> Result<(Vehicle, Vec<Stage>), MissionError> {
    let (offsets, length) = stack_layout(spec);
    let (pods, field, host_offset) = match spec.stages.last() {
        None => (&spec.rocket.pods, "rocket".to_string(), 0.0),
        Some(st) => (
            &st.pods,
            format!("stages[{}]", spec.stages.len() - 1),
            offsets[offsets.len() - 1],
        ),
    };
    if !pods.iter().any(|p| p.separation != SeparationSpec::Never) {
        return Ok((bottom, stages));
    }
    let d_ref = bottom.aero.reference_diameter_m;
    let sets = pod_sets(spec, pods, &field, host_offset, d_ref, length, cache)?;
    let lit = bottom.ignition_s();
    let mut timed = Vec::new();
    for set in sets.iter().filter(|s| s.separates()) {
        let at = match set.spec.separation {
            SeparationSpec::AfterBurnout { delay_s } => {
                set.mount.as_ref().map_or(lit, |m| lit + m.burnout_s()) + delay_s
            }
            SeparationSpec::Time { time_s } => time_s,
            // Read only for stages.
            _ => continue,
        };
        if let Some(next) = stages.first().filter(|s| at >= s.separation_s) {
            return Err(model_err(
                spec,
                &format!("{}.separation", set.field),
                format!(
                    "the boosters would separate at {at} s, not before the stage they are on ({} s at {} s)",
                    next.name, next.separation_s
                ),
            ));
        }
        timed.push((at, set));
    }
    timed.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = Vec::with_capacity(timed.len() + stages.len());
    for (k, (at, set)) in timed.iter().enumerate() {
        let still_on: Vec<&PodSet> = timed[k + 1..].iter().map(|(_, s)| *s).collect();
        let (alone, parachutes) = pod_alone(spec, set, lit, cache)?;
        out.push(Stage {
            name: set.spec.name.clone(),
            separation_s: *at,
            separation_cue: None,
            upper: carrying(spec, &bottom, &still_on)?,
            spent: alone,
            spent_offset_m: set.offset_m,
            spent_count: set.spec.count,
            spent_radius_m: set.spec.radial_position_m,
            spent_parachutes: parachutes,
        });
    }
    let all: Vec<&PodSet> = timed.iter().map(|(_, s)| *s).collect();
    let pad = carrying(spec, &bottom, &all)?;
    out.extend(stages);
    Ok((pad, out))
}

/// A stage's parts, its positions `offset_m` aft of the nose tip.
fn own_parts(st: &StageSpec, offset_m: f64) -> AirframeParts<'_> {
    AirframeParts {
        offset_m,
        body_tubes: &st.body_tubes,
        transitions: &st.transitions,
        fins: &st.fins,
        tube_fins: &st.tube_fins,
    }
}
