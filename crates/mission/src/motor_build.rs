//! A mission's motors built into motor curves: thrust-curve files with their grain models, or hybrid engines
//! fired before the flight (shared between builds).

use crate::build::{model_err, BuildCache};
use crate::cache::cached;
use crate::error::MissionError;
use crate::spec::*;
use apogee_flight::mission::Mount;
use apogee_propulsion::{read_engine_file, DryMass, GrainModel, MotorCurve};
use std::sync::Arc;

/// The mount of a motor spec: its `count` motors (a cluster on a ring of `cluster_radius`), its nozzle exit
/// `offset_m` aft of the position given (a stage's forward end), its times from its stage's ignition (given
/// them by `staging`).
pub(crate) fn mount(m: &MotorSpec, motor: MotorCurve, offset_m: f64) -> Mount {
    Mount {
        motor,
        position_m: offset_m + m.position_m,
        count: m.count,
        radius_m: m.cluster_radius_m,
        ignition_s: m.delay_in_stage_s,
        thrust_scale: m.thrust_scale,
        stage: None,
        cue: None,
        unlit: m.unlit.clone(),
    }
}

/// Every mount of a motor spec (`field`: where it is, `motor`, `stages[0].motor`): its own, lit on the pad, and
/// its further mounts, lit their `ignition_delay` later.
pub(crate) fn mounts(
    spec: &MissionSpec,
    m: &MotorSpec,
    field: &str,
    offset_m: f64,
    cache: Option<&BuildCache>,
) -> Result<Vec<Mount>, MissionError> {
    let mut out = vec![mount(m, motor_curve(spec, m, field, cache)?, offset_m)];
    for (i, extra) in m.mounts.iter().enumerate() {
        let field = format!("{field}.mounts[{i}]");
        out.push(mount(
            extra,
            motor_curve(spec, extra, &field, cache)?,
            offset_m,
        ));
    }
    Ok(out)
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
        key.ignition = IgnitionSpec::Default;
        key.ignition_after = None;
        key.count = 1;
        key.cluster_radius_m = 0.0;
        key.unlit = Vec::new();
        key.misfire_probability = 0.0;
        key.mounts = Vec::new();
        key.delay_in_stage_s = 0.0;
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
