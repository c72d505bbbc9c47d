//! Finding a design's motor in a folder of thrust curves, by OpenRocket's motor digest, and what its file says
//! of the casing.

use std::path::Path;

use super::design::Motor;

/// A motor's thrust-curve file, found.
pub(crate) struct Found {
    /// The file, as written in the mission (absolute).
    pub path: String,
    /// The loaded mass less the propellant, from the file's header (OpenRocket's motor mass model).
    pub dry_mass_kg: Option<f64>,
    pub length_m: Option<f64>,
}

/// The file in `dir` for the design's motor `m`, with a note saying which and why; None (with a note) when
/// none is found.
pub(crate) fn find(dir: &Path, m: &Motor, notes: &mut Vec<String>) -> Option<Found> {
    let choice = match apogee_propulsion::motor_library::find_motor(
        dir,
        &m.manufacturer,
        &m.designation,
        m.digest.as_deref(),
    ) {
        Ok(c) => c,
        Err(e) => {
            notes.push(format!(
                "motor {} {}: not found in {}: {e}",
                m.manufacturer,
                m.designation,
                dir.display()
            ));
            return None;
        }
    };
    notes.push(choice.note());
    let path = std::fs::canonicalize(&choice.path).unwrap_or(choice.path.clone());
    let file = apogee_propulsion::read_engine_file(&path).ok();
    let dry_mass_kg = file
        .as_ref()
        .and_then(|e| match (e.total_mass_kg, e.propellant_mass_kg) {
            (Some(t), Some(p)) if t > p => Some(t - p),
            _ => None,
        });
    Some(Found {
        path: path.display().to_string(),
        dry_mass_kg,
        length_m: file.as_ref().map(|e| e.length_m).filter(|l| *l > 0.0),
    })
}
