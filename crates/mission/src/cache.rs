//! The cache shared by the builds of many variants of one mission (a Monte Carlo run).

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use apogee_aero::AeroTable;
use apogee_environment::weather::Profile;
use apogee_environment::{Atmosphere, DrydenField};
use apogee_propulsion::MotorCurve;

use crate::error::MissionError;

/// What the builds of many variants of one mission share: the parsed files and the expensive models, keyed by
/// everything they depend on, so that a Monte Carlo run reads each file once and rebuilds an aerodynamic table
/// only when a dispersion changes the airframe.
#[derive(Default)]
pub struct BuildCache {
    pub(crate) aero: Mutex<HashMap<String, Arc<AeroTable>>>,
    pub(crate) engines: Mutex<HashMap<String, Arc<apogee_propulsion::EngineFile>>>,
    pub(crate) atmospheres: Mutex<HashMap<String, (Atmosphere, Option<Profile>)>>,
    pub(crate) turbulence: Mutex<HashMap<String, DrydenField>>,
    pub(crate) motors: Mutex<HashMap<String, MotorCurve>>,
    /// Hybrid engines' combustion tables, by propellant pair.
    pub(crate) combustion:
        Mutex<HashMap<String, Arc<apogee_propulsion::hybrid::combustion_table::CombustionTable>>>,
}

/// Entries each map of the cache holds at most.
pub const CACHE_ENTRIES: usize = 1024;

/// The value under `key` in `map`, made by `make` on a miss; without a cache, always made.
pub(crate) fn cached<T: Clone>(
    map: Option<&Mutex<HashMap<String, T>>>,
    key: impl FnOnce() -> String,
    make: impl FnOnce() -> Result<T, MissionError>,
) -> Result<T, MissionError> {
    let Some(map) = map else {
        return make();
    };
    let key = key();
    if let Some(v) = map.lock().ok().and_then(|m| m.get(&key).cloned()) {
        return Ok(v);
    }
    let v = make()?;
    if let Ok(mut m) = map.lock() {
        // Bounded: a Monte Carlo run with a dispersed engine makes a new motor per flight, which
        // must not accumulate. Emptied when full; a launch sweep reuses far fewer entries than this
        // (one engine per flight index, the same in every cell).
        if m.len() >= CACHE_ENTRIES {
            m.clear();
        }
        m.insert(key, v.clone());
    }
    Ok(v)
}
