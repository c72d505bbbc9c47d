//! Checks on airframe inputs, with errors naming the component index and field.

use super::Component;
use crate::error::AeroError;

/// Largest accepted fin cant, 15 degrees (beyond it the linear fin model of the OpenRocket
/// technical documentation sec. 3.3 is far outside its validity).
pub const MAX_CANT_RAD: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// Largest accepted number of fins in one fin set.
pub const MAX_FIN_COUNT: u32 = 64;

fn positive(field: String, v: f64) -> Result<(), AeroError> {
    if !v.is_finite() {
        Err(AeroError::geometry(field, v, "must be finite and positive"))
    } else if v <= 0.0 {
        Err(AeroError::geometry(field, v, "must be positive"))
    } else {
        Ok(())
    }
}

fn non_negative(field: String, v: f64) -> Result<(), AeroError> {
    if !v.is_finite() {
        Err(AeroError::geometry(
            field,
            v,
            "must be finite and zero or positive",
        ))
    } else if v < 0.0 {
        Err(AeroError::geometry(field, v, "must be zero or positive"))
    } else {
        Ok(())
    }
}

fn finite(field: String, v: f64) -> Result<(), AeroError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(AeroError::geometry(field, v, "must be a finite number"))
    }
}

/// Validates the reference diameter and every component.
pub(crate) fn validate(
    reference_diameter_m: f64,
    components: &[Component],
) -> Result<(), AeroError> {
    positive("reference_diameter_m".to_string(), reference_diameter_m)?;
    // A body, or fins alone (a pod of fins on a boom, whose body is not modelled: body diameter 0).
    let has_body = components.iter().any(Component::is_body);
    let body_diameter = |field: String, v: f64| {
        if has_body {
            positive(field, v)
        } else {
            non_negative(field, v)
        }
    };
    if components.is_empty() {
        return Err(AeroError::geometry(
            "components",
            "0 component(s)",
            "must contain at least one nose, body tube, transition or fin set",
        ));
    }
    for (i, c) in components.iter().enumerate() {
        let f = |name: &str| format!("components[{i}].{name}");
        match c {
            Component::Nose {
                shape,
                length_m,
                base_diameter_m,
                position_m,
            } => {
                positive(f("length_m"), *length_m)?;
                positive(f("base_diameter_m"), *base_diameter_m)?;
                non_negative(f("position_m"), *position_m)?;
                shape
                    .check_parameter(*length_m, base_diameter_m / 2.0)
                    .map_err(|(name, v, accepted)| AeroError::geometry(f(name), v, &accepted))?;
            }
            Component::BodyTube {
                length_m,
                diameter_m,
                position_m,
            } => {
                positive(f("length_m"), *length_m)?;
                positive(f("diameter_m"), *diameter_m)?;
                non_negative(f("position_m"), *position_m)?;
            }
            Component::Transition {
                length_m,
                fore_diameter_m,
                aft_diameter_m,
                position_m,
            } => {
                positive(f("length_m"), *length_m)?;
                non_negative(f("fore_diameter_m"), *fore_diameter_m)?;
                non_negative(f("aft_diameter_m"), *aft_diameter_m)?;
                if *fore_diameter_m == 0.0 && *aft_diameter_m == 0.0 {
                    return Err(AeroError::geometry(
                        f("aft_diameter_m"),
                        aft_diameter_m,
                        "fore and aft diameters cannot both be zero",
                    ));
                }
                non_negative(f("position_m"), *position_m)?;
            }
            Component::Fins {
                count,
                root_chord_m,
                tip_chord_m,
                span_m,
                sweep_length_m,
                cant_rad,
                thickness_m,
                body_diameter_m,
                position_m,
            } => {
                if *count < 1 || *count > MAX_FIN_COUNT {
                    return Err(AeroError::geometry(
                        f("count"),
                        count,
                        &format!("must be between 1 and {MAX_FIN_COUNT}"),
                    ));
                }
                positive(f("root_chord_m"), *root_chord_m)?;
                non_negative(f("tip_chord_m"), *tip_chord_m)?;
                positive(f("span_m"), *span_m)?;
                finite(f("sweep_length_m"), *sweep_length_m)?;
                if !cant_rad.is_finite() || cant_rad.abs() >= MAX_CANT_RAD {
                    return Err(AeroError::geometry(
                        f("cant_rad"),
                        cant_rad,
                        "must be finite with magnitude below 15 degrees (0.2618 rad)",
                    ));
                }
                non_negative(f("thickness_m"), *thickness_m)?;
                // 0 only for fins standing alone, on an airframe with no body.
                body_diameter(f("body_diameter_m"), *body_diameter_m)?;
                non_negative(f("position_m"), *position_m)?;
            }
            Component::TubeFins {
                count,
                length_m,
                outer_diameter_m,
                inner_diameter_m,
                body_diameter_m,
                position_m,
            } => {
                if *count < 1 || *count > 16 {
                    return Err(AeroError::geometry(
                        f("count"),
                        count,
                        "must be between 1 and 16",
                    ));
                }
                positive(f("length_m"), *length_m)?;
                positive(f("outer_diameter_m"), *outer_diameter_m)?;
                non_negative(f("inner_diameter_m"), *inner_diameter_m)?;
                if inner_diameter_m >= outer_diameter_m {
                    return Err(AeroError::geometry(
                        f("inner_diameter_m"),
                        inner_diameter_m,
                        "must be less than the outer diameter",
                    ));
                }
                body_diameter(f("body_diameter_m"), *body_diameter_m)?;
                non_negative(f("position_m"), *position_m)?;
            }
        }
    }
    Ok(())
}
