//! Building pod sets into the vehicles that carry them: the pods' structure and motors added to the airframe's
//! (evenly spaced on a ring about its axis), their aerodynamics added to its table, and for a set that
//! separates (parallel boosters) one pod alone, flying on to its own landing.
//!
//! The mass of N pods on a ring of radius R adds N m R^2 to the axial inertia and, for N >= 2, N m R^2 / 2 about
//! each transverse axis (parallel-axis theorem, Meriam & Kraige app. B; the sum of cos^2 over N even angles is
//! N/2), as the motors of a cluster do (`apogee_flight::mass`). A set of one pod is taken on the axis's line for
//! its centre of mass, as OpenRocket flies it (its flight uses the axial centre of mass only).

use crate::aero_build::{aero_table, aft_end, AirframeParts, AirframeSource};
use crate::build::{build_parachutes, model_err, BuildCache};
use crate::error::MissionError;
use crate::motor_build::{motor_curve, mount};
use crate::spec::{DragSpec, EstimateSpec, MissionSpec, PodSpec, SeparationSpec};
use apogee_aero::AeroTable;
use apogee_flight::mass::MassPart;
use apogee_flight::mission::Mount;
use apogee_flight::{Aerodynamics, Parachute, Vehicle};
use std::sync::Arc;

/// One pod set as built for the vehicle that carries it.
#[derive(Debug, Clone)]
pub(crate) struct PodSet<'s> {
    pub spec: &'s PodSpec,
    /// Where it is in the mission (`rocket.pods[0]`, `stages[1].pods[0]`).
    pub field: String,
    /// The pods' forward end aft of the vehicle's nose tip \[m\].
    pub offset_m: f64,
    /// All the set's pods' structure, positions from the vehicle's nose tip.
    pub structure: MassPart,
    /// One pod's aerodynamics, referenced to the vehicle's reference area, positions from the pod's forward end.
    pub table: Arc<AeroTable>,
    /// The set's motors, one in each pod, as one mount on the ring (lit on the pad; shifted with the vehicle).
    pub mount: Option<Mount>,
}

impl PodSet<'_> {
    /// Whether the set separates (parallel boosters).
    pub fn separates(&self) -> bool {
        self.spec.separation != SeparationSpec::Never
    }
}

/// The pod parts of one pod, its positions from its own forward end.
fn pod_parts(p: &PodSpec) -> AirframeParts<'_> {
    AirframeParts {
        offset_m: 0.0,
        body_tubes: &p.body_tubes,
        transitions: &p.transitions,
        fins: &p.fins,
        tube_fins: &p.tube_fins,
    }
}

/// A pod's length from its forward end \[m\].
fn pod_length(p: &PodSpec) -> f64 {
    let fins = p.fins.iter().map(|f| f.position_m + f.root_chord_m);
    fins.fold(aft_end(&pod_parts(p)), f64::max)
        .max(p.nose.as_ref().map_or(0.0, |n| n.length_m))
}

/// The drag a pod's table carries while on the vehicle: the vehicle's estimate's (its finish and fin profile),
/// without launch guides (they are on the airframe); the pod's own nozzle is given with the table.
fn attached_drag(spec: &MissionSpec) -> DragSpec {
    let est = spec.rocket.drag.estimate.as_ref();
    DragSpec {
        estimate: Some(EstimateSpec {
            finish: est.map_or(crate::spec::FinishSpec::RegularPaint, |e| e.finish),
            fin_profile: est.map_or(crate::spec::FinProfileSpec::Square, |e| e.fin_profile),
            launch_guides: Vec::new(),
            nozzle_exit_diameter_m: None,
        }),
        ..spec.rocket.drag.clone()
    }
}

/// The pod sets `pods` of an airframe whose forward end is `host_offset_m` aft of the vehicle's nose tip
/// (`host_field`: `rocket`, `stages[0]`), built for a vehicle of reference diameter `reference_diameter_m` and
/// length `vehicle_length_m`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn pod_sets<'s>(
    spec: &MissionSpec,
    pods: &'s [PodSpec],
    host_field: &str,
    host_offset_m: f64,
    reference_diameter_m: f64,
    vehicle_length_m: f64,
    cache: Option<&BuildCache>,
) -> Result<Vec<PodSet<'s>>, MissionError> {
    let mut sets = Vec::with_capacity(pods.len());
    for (j, p) in pods.iter().enumerate() {
        let field = format!("{host_field}.pods[{j}]");
        let offset_m = host_offset_m + p.position_m;
        let n = p.count as f64;
        let r2 = p.radial_position_m * p.radial_position_m;
        let structure = MassPart {
            mass_kg: n * p.mass_kg,
            cg_m: offset_m + p.center_of_mass_m,
            inertia_axial_kgm2: n * (p.inertia_axial_kgm2 + p.mass_kg * r2),
            inertia_transverse_kgm2: n * p.inertia_transverse_kgm2
                + if p.count >= 2 {
                    0.5 * n * p.mass_kg * r2
                } else {
                    0.0
                },
        };
        let source = AirframeSource {
            nose: p.nose.as_ref(),
            reference_diameter_m: Some(reference_diameter_m),
            reynolds_length_m: Some(vehicle_length_m.max(pod_length(p))),
        };
        let nozzle = p.motor.as_ref().and_then(|m| m.nozzle_exit_equivalent_m());
        let table = aero_table(
            spec,
            Some(&source),
            &[pod_parts(p)],
            &attached_drag(spec),
            None,
            nozzle,
            &field,
            "drag",
            cache,
        )?;
        let mount = match &p.motor {
            Some(m) => {
                let motor_field = format!("{field}.motor");
                let mut ring = mount(m, motor_curve(spec, m, &motor_field, cache)?, offset_m);
                ring.count = p.count;
                ring.radius_m = p.radial_position_m;
                Some(ring)
            }
            None => None,
        };
        sets.push(PodSet {
            spec: p,
            field,
            offset_m,
            structure,
            table,
            mount,
        });
    }
    Ok(sets)
}

/// `table` with the pods of `sets` attached; their drag is added when the vehicle's is estimated (a given drag
/// curve is the whole vehicle's, with its pods).
pub(crate) fn with_pods(
    spec: &MissionSpec,
    table: Arc<AeroTable>,
    sets: &[&PodSet],
) -> Result<Arc<AeroTable>, MissionError> {
    let axial = spec.rocket.drag.estimate.is_some();
    let mut t = table;
    for s in sets {
        t = Arc::new(
            t.with_attached(&s.table, s.spec.count, s.offset_m, axial)
                .map_err(|e| model_err(spec, &s.field, e))?,
        );
    }
    Ok(t)
}

/// The vehicle `base` with the pods of `sets` on: their structure, motors and aerodynamics added.
pub(crate) fn carrying(
    spec: &MissionSpec,
    base: &Vehicle,
    sets: &[&PodSet],
) -> Result<Vehicle, MissionError> {
    if sets.is_empty() {
        return Ok(base.clone());
    }
    let mut parts = vec![MassPart {
        mass_kg: base.dry_mass_kg,
        cg_m: base.dry_cg_m,
        inertia_axial_kgm2: base.dry_inertia_axial_kgm2,
        inertia_transverse_kgm2: base.dry_inertia_transverse_kgm2,
    }];
    parts.extend(sets.iter().map(|s| s.structure));
    let dry = MassPart::combine(&parts);
    // The pods' motors light with the airframe's main motor (at its time, or on its cue); their events are the
    // set's own (`<set>_ignition`, `<set>_burnout`), which a booster flying away keeps.
    let main = &base.mounts[0];
    let mut mounts = base.mounts.clone();
    mounts.extend(sets.iter().filter_map(|s| {
        s.mount.clone().map(|mut m| {
            m.ignition_s += main.ignition_s;
            m.stage = Some(s.spec.name.clone());
            m.cue = main.cue.clone();
            m
        })
    }));
    let mut aero = Aerodynamics::from_shared(with_pods(spec, base.aero.table.clone(), sets)?);
    aero.drag_scale = base.aero.drag_scale;
    let v = Vehicle::with_mounts(
        dry.mass_kg,
        dry.cg_m,
        dry.inertia_axial_kgm2,
        dry.inertia_transverse_kgm2,
        mounts,
        aero,
    )
    .map_err(|e| model_err(spec, &sets[0].field, e))?;
    Ok(v)
}

/// One pod of a separating set alone, in its own frame (positions from its forward end), with its own drag and
/// parachutes, lit at `ignition_s`.
pub(crate) fn pod_alone(
    spec: &MissionSpec,
    set: &PodSet,
    ignition_s: f64,
    cache: Option<&BuildCache>,
) -> Result<(Vehicle, Vec<Parachute>), MissionError> {
    let p = set.spec;
    let field = &set.field;
    let err = |e| model_err(spec, &format!("{field}.motor"), e);
    let (Some(m), Some(drag)) = (&p.motor, &p.drag) else {
        return Err(model_err(
            spec,
            field,
            "a motor and a drag: a pod set that separates needs both (checked when the mission is read)",
        ));
    };
    let source = AirframeSource {
        nose: p.nose.as_ref(),
        reference_diameter_m: None,
        reynolds_length_m: None,
    };
    let table = aero_table(
        spec,
        Some(&source),
        &[pod_parts(p)],
        drag,
        None,
        m.nozzle_exit_equivalent_m(),
        field,
        "drag",
        cache,
    )?;
    let one = mount(
        m,
        motor_curve(spec, m, &format!("{field}.motor"), cache)?,
        0.0,
    );
    let mut alone = Vehicle::with_mounts(
        p.mass_kg,
        p.center_of_mass_m,
        p.inertia_axial_kgm2,
        p.inertia_transverse_kgm2,
        vec![one],
        Aerodynamics::from_shared(table),
    )
    .map_err(err)?
    .ignited_at(ignition_s)
    .map_err(err)?;
    alone.set_motor_stage(Some(&p.name));
    let parachutes = build_parachutes(
        spec,
        &p.parachutes,
        &format!("{field}.parachutes"),
        &["separation", "apogee"],
        &[],
    )?;
    Ok((alone, parachutes))
}
