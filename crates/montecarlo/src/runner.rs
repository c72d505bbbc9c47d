//! The Monte Carlo runner: N flights of a mission with its dispersions drawn per flight, in parallel,
//! reproducible, resumable and shardable.
//!
//! Determinism. Flight `i` draws everything (dispersed values, then noise paths, in the order of the mission
//! file) from its own ChaCha8 stream, seeded from (seed, i) by SplitMix64 (Steele, Lea & Flood 2014, "Fast
//! splittable pseudorandom number generators"), so its result does not depend on which thread flies it or when.
//! Flights are grouped in blocks of consecutive indices ([`BLOCK`] by default); a block's ensemble statistics are pushed in
//! index order, and the run's statistics are the blocks' merged in block order. A single run, a resumed run and
//! shards merged afterwards therefore perform the same floating-point operations in the same order, and agree
//! bit for bit.
//!
//! Files in the output directory:
//! * `run.json`: what was run (mission hash, N, seed, shard, block size, grid). A resume checks it.
//! * `journal.csv`: one row per finished flight, appended and flushed as each flight ends (in any order).
//! * `blocks/bNNNNNN.json`: a finished block's statistics, written atomically (temporary file, then rename).
//!
//! A run that is stopped loses no finished flight's row; on `--resume` the finished blocks are skipped and the
//! unfinished ones flown again (deterministically, to the same rows).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use rand::SeedableRng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::dispersion::{self, DispersionSet};
use crate::journal::{self, io_err, Journal};
use crate::noise::{self, NoiseQuantity};
use crate::stats::GridStats;
use crate::McError;

/// Flights per block by default: a block's statistics file is about 0.6 kB per grid time, and a stopped run
/// flies at most the unfinished blocks again.
pub const BLOCK: u64 = 500;

/// Fields that may be dispersed without appearing in the mission (path, default).
pub const DEFAULTS: &[(&str, f64)] = &[("motor.thrust_scale", 1.0), ("rocket.drag_scale", 1.0)];

/// State variables of the ascent on the common time grid (nominal.csv).
pub const GRID_VARIABLES: [&str; 9] = [
    "altitude_agl_m",
    "east_m",
    "north_m",
    "speed_mps",
    "vel_up_mps",
    "mach",
    "acceleration_mps2",
    "angle_of_attack_deg",
    "dynamic_pressure_pa",
];

/// Columns of a flight's summary in flights.csv, after its index, status and drawn values.
pub const SUMMARY_COLUMNS: [&str; 16] = [
    "apogee_agl_m",
    "apogee_barometric_agl_m",
    "apogee_time_s",
    "apogee_east_m",
    "apogee_north_m",
    "rail_exit_speed_mps",
    "rail_exit_static_margin_cal",
    "max_speed_mps",
    "max_mach",
    "landing_time_s",
    "landing_east_m",
    "landing_north_m",
    "landing_distance_m",
    "landing_speed_mps",
    "landing_latitude_deg",
    "landing_longitude_deg",
];

/// The columns of each spent stage's landing in flights.csv, after [`SUMMARY_COLUMNS`], named
/// `<stage>_landing_east_m` and so on (NaN for a flight in which the stage did not separate).
pub const BODY_LANDING_COLUMNS: [&str; 3] =
    ["landing_east_m", "landing_north_m", "landing_distance_m"];

/// A mission with its dispersions, ready to fly many times.
pub struct Study {
    pub mission_path: PathBuf,
    pub mission_sha256: String,
    doc: toml::Value,
    pub set: DispersionSet,
    /// The nominal mission (no dispersions), built once.
    pub nominal: apogee_flight::Mission,
    /// The nominal flight.
    pub nominal_flight: apogee_flight::Flight,
    /// Times of the common grid of nominal.csv: the ascent, to 1.25 times the nominal apogee time.
    pub grid: Vec<f64>,
    /// Length of the sampled noise paths, s.
    noise_t_end: f64,
    /// The motor mounts whose motors may fail to light (`misfire_probability`), drawn per flight.
    misfires: Vec<crate::misfire::Misfire>,
    /// Files and models shared by the flights' builds (and by the studies derived by
    /// [`Study::with_settings`]).
    cache: std::sync::Arc<apogee_mission::BuildCache>,
}

/// One flight's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightRecord {
    pub index: u64,
    /// `ok`, or `failed: <reason>`.
    pub status: String,
    /// Drawn values (SI) in the order of the dispersions.
    pub drawn: Vec<f64>,
    /// Summary values in the order of [`SUMMARY_COLUMNS`] (NaN for a failed flight).
    pub summary: Vec<f64>,
    /// Grid values, [`GRID_VARIABLES`] for each grid time; NaN where the flight has none.
    pub grid: Vec<f64>,
}

/// What a run was, for `run.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// The version of apogee that ran it (a resume with another version is refused).
    #[serde(default)]
    pub apogee_version: String,
    pub mission: String,
    pub mission_sha256: String,
    pub flights: u64,
    pub seed: u64,
    /// Shard k of m (1-based k).
    pub shard: (u64, u64),
    pub block: u64,
    pub grid: Vec<f64>,
    pub dispersions: Vec<String>,
    pub noises: Vec<String>,
}

fn splitmix64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random stream of flight `index` of a run seeded with `seed`.
pub fn flight_rng(seed: u64, index: u64) -> rand::rngs::ChaCha8Rng {
    let mut key = [0u8; 32];
    let mut s = splitmix64(seed) ^ splitmix64(index.wrapping_add(0x5851_F42D_4C95_7F2D));
    for chunk in key.chunks_mut(8) {
        s = splitmix64(s);
        chunk.copy_from_slice(&s.to_le_bytes());
    }
    rand::rngs::ChaCha8Rng::from_seed(key)
}

/// The seed of flight `index`'s turbulence field in a run seeded with `seed`: from a stream of its own (the
/// flight's stream of [`flight_rng`] under a seed of its own, so the dispersions' draws do not move), so that
/// each flight flies its own frozen Dryden field and the same flight index the same field again, whatever the
/// thread count or shard. The mission's own `turbulence.seed` is the nominal flight's.
pub fn turbulence_seed(seed: u64, index: u64) -> u64 {
    use rand::RngExt;
    // "turbulen" in ASCII: a constant apart from the dispersions' seed.
    let mut rng = flight_rng(seed ^ 0x7475_7262_756C_656E, index);
    // The mission file's seed is a TOML integer (i64) of zero or more.
    rng.random::<u64>() >> 1
}

impl Study {
    /// Read a mission with its `[[dispersion]]` and `[[noise]]` entries, build and fly the nominal mission.
    pub fn load(path: &Path) -> Result<Self, McError> {
        let (mut table, sha) = apogee_mission::parse::read_document(path)?;
        apogee_mission::parse::inline_engine_file(&mut table, path)?;
        Self::from_value(toml::Value::Table(table), path, &sha, Default::default())
    }

    /// The same study with fields of the mission set to SI values (degrees for angles), such as
    /// a launch-sweep cell's `wind.speed`, `wind.from`, `rail.elevation` and `rail.azimuth`; the
    /// dispersions still apply on top. The derived study shares this one's build cache.
    pub fn with_settings(&self, settings: &[(&str, f64)]) -> Result<Self, McError> {
        self.with_overrides(&[], settings)
    }

    /// The same study with whole tables of the mission replaced (a forecast case's `wind`,
    /// `atmosphere`), then fields set as [`Study::with_settings`] does.
    pub fn with_overrides(
        &self,
        tables: &[(String, toml::Value)],
        settings: &[(&str, f64)],
    ) -> Result<Self, McError> {
        let mut doc = self.doc.clone();
        if let Some(t) = doc.as_table_mut() {
            // The sweep declaration is not part of a cell's mission.
            t.remove("sweep");
            for (key, v) in tables {
                t.insert(key.clone(), v.clone());
            }
        }
        for (path, v) in settings {
            // The rail's angles have other names in the mission file (inclination, heading): the
            // setting replaces them.
            let alias = match *path {
                "rail.elevation" => Some("inclination"),
                "rail.azimuth" => Some("heading"),
                _ => None,
            };
            if let (Some(a), Some(rail)) = (
                alias,
                doc.get_mut("rail").and_then(toml::Value::as_table_mut),
            ) {
                rail.remove(a);
            }
            if !crate::docpath::write(&mut doc, path, *v) {
                return Err(McError::Options(format!(
                    "{}: cannot set {path} = {v}: the path does not fit the mission",
                    self.mission_path.display()
                )));
            }
        }
        Self::from_value(
            doc,
            &self.mission_path,
            &self.mission_sha256,
            self.cache.clone(),
        )
    }

    /// The mission document (with its dispersions).
    pub fn document(&self) -> &toml::Value {
        &self.doc
    }

    /// Landing points (east, north) of flights `0..n` of a run seeded with `seed`, in index order,
    /// flown in parallel; failed flights are left out and counted.
    pub fn landing_points(&self, seed: u64, n: u64) -> (Vec<[f64; 2]>, Vec<FlightRecord>) {
        self.landing_points_with(seed, n, &|| {})
    }

    /// As [`Study::landing_points`], calling `on_flight` as each flight ends (for a progress bar).
    pub fn landing_points_with(
        &self,
        seed: u64,
        n: u64,
        on_flight: &(dyn Fn() + Sync),
    ) -> (Vec<[f64; 2]>, Vec<FlightRecord>) {
        use rayon::prelude::*;
        let records: Vec<FlightRecord> = (0..n)
            .into_par_iter()
            .map(|i| {
                let r = self.fly_summary(seed, i);
                on_flight();
                r
            })
            .collect();
        let (e, nn) = (
            SUMMARY_COLUMNS
                .iter()
                .position(|c| *c == "landing_east_m")
                .expect("a summary column"),
            SUMMARY_COLUMNS
                .iter()
                .position(|c| *c == "landing_north_m")
                .expect("a summary column"),
        );
        let points = records
            .iter()
            .filter(|r| r.status == "ok")
            .map(|r| [r.summary[e], r.summary[nn]])
            .collect();
        (points, records)
    }

    fn from_value(
        doc: toml::Value,
        path: &Path,
        sha: &str,
        cache: std::sync::Arc<apogee_mission::BuildCache>,
    ) -> Result<Self, McError> {
        let file = path.display().to_string();
        let sha = sha.to_string();
        let set = dispersion::read(&doc, &file, DEFAULTS)?;
        let nominal_doc = dispersion::nominal(&doc);
        let misfires = match nominal_doc.as_table() {
            Some(t) => crate::misfire::sites(&apogee_mission::MissionSpec::from_table(
                t,
                path,
                sha.clone(),
            )?),
            None => Vec::new(),
        };
        let nominal = build(&nominal_doc, path, &sha, &cache)?;
        let nominal_flight = apogee_flight::simulate(&nominal).map_err(|e| McError::Flight {
            index: None,
            message: e.to_string(),
        })?;
        let t_apo = nominal_flight.summary.apogee.time_s;
        let dt = if t_apo > 200.0 { 1.0 } else { 0.1 };
        let n_grid = ((1.25 * t_apo) / dt).ceil().max(1.0) as usize;
        let grid = (0..=n_grid).map(|i| i as f64 * dt).collect();
        let noise_t_end = (2.0 * nominal_flight.summary.landing.time_s)
            .min(nominal.options.max_time_s)
            .max(1.0);
        Ok(Study {
            mission_path: path.to_path_buf(),
            mission_sha256: sha,
            doc,
            set,
            nominal,
            nominal_flight,
            grid,
            noise_t_end,
            misfires,
            cache,
        })
    }

    /// The bodies the nominal mission's separations release (spent stages, each booster of a set), in the order
    /// they separate.
    pub fn stage_names(&self) -> Vec<String> {
        self.nominal
            .stages
            .iter()
            .flat_map(|s| s.body_names())
            .collect()
    }

    /// The spent stages' landing columns of flights.csv ([`BODY_LANDING_COLUMNS`] per stage).
    pub fn body_columns(&self) -> Vec<String> {
        self.stage_names()
            .iter()
            .flat_map(|n| BODY_LANDING_COLUMNS.map(|c| format!("{n}_{c}")))
            .collect()
    }

    /// Names of the drawn columns of flights.csv: the dispersed fields, then the number of motors that failed
    /// to light in each mount with a misfire probability.
    pub fn drawn_columns(&self) -> Vec<String> {
        self.set
            .dispersions
            .iter()
            .map(|d| d.path.clone())
            .chain(self.misfires.iter().map(|m| m.column.clone()))
            .collect()
    }

    /// Fly flight `index` of a run seeded with `seed`. A failure is recorded, not returned.
    pub fn fly(&self, seed: u64, index: u64) -> FlightRecord {
        self.fly_with(seed, index, true)
    }

    /// As [`Study::fly`] without the grid values (the summary only, as a sweep needs).
    pub fn fly_summary(&self, seed: u64, index: u64) -> FlightRecord {
        self.fly_with(seed, index, false)
    }

    fn fly_with(&self, seed: u64, index: u64, with_grid: bool) -> FlightRecord {
        let mut rng = flight_rng(seed, index);
        let (mut doc, drawn) = dispersion::draw(&self.doc, &self.set, &mut rng);
        // Each flight flies its own turbulence field (a frozen field is one sample of the turbulence).
        let turbulent = self.nominal.turbulence.is_some();
        if turbulent {
            if let Some(t) = doc
                .get_mut("turbulence")
                .and_then(toml::Value::as_table_mut)
            {
                t.insert(
                    "seed".into(),
                    toml::Value::Integer(turbulence_seed(seed, index) as i64),
                );
            }
        }
        let mut drawn: Vec<f64> = drawn.into_iter().map(|(_, v)| v).collect();
        // Each motor that may fail to light, from a stream of its own (as the turbulence's).
        if !self.misfires.is_empty() {
            // "misfire!" in ASCII.
            let mut misfire_rng = flight_rng(seed ^ 0x6D69_7366_6972_6521, index);
            drawn.extend(crate::misfire::draw(
                &self.misfires,
                &mut doc,
                &mut misfire_rng,
            ));
        }
        let failed = |why: String, drawn: Vec<f64>| FlightRecord {
            index,
            status: format!("failed: {}", why.replace(['\n', '\r'], " ")),
            drawn,
            summary: vec![
                f64::NAN;
                SUMMARY_COLUMNS.len()
                    + BODY_LANDING_COLUMNS.len() * self.stage_names().len()
            ],
            grid: vec![f64::NAN; self.grid.len() * GRID_VARIABLES.len()],
        };
        let mut mission =
            if self.set.dispersions.is_empty() && !turbulent && self.misfires.is_empty() {
                self.nominal.clone()
            } else {
                match build(&doc, &self.mission_path, &self.mission_sha256, &self.cache) {
                    Ok(m) => m,
                    Err(e) => return failed(e.to_string(), drawn),
                }
            };
        // The flight's record keeps the ascent's rows (for the grid and the maxima), none under parachutes.
        mission.options.descent_output_rate_hz = 0.0;
        for spec in &self.set.noises {
            let s = noise::sample(spec, self.noise_t_end, &mut rng);
            let series =
                apogee_flight::Series::new(s.dt(), s.values().to_vec()).map(std::sync::Arc::new);
            let p = &mut mission.perturbation;
            match spec.quantity {
                NoiseQuantity::ThrustScale => p.thrust_scale = series,
                NoiseQuantity::DragScale => p.drag_scale = series,
                NoiseQuantity::DensityScale => p.density_scale = series,
                NoiseQuantity::WindEast => p.wind_east = series,
                NoiseQuantity::WindNorth => p.wind_north = series,
                NoiseQuantity::WindUp => p.wind_up = series,
            }
        }
        match apogee_flight::simulate(&mission) {
            Ok(f) => FlightRecord {
                index,
                status: "ok".into(),
                drawn,
                summary: summary_row(&f, &self.nominal.stages),
                grid: if with_grid {
                    grid_values(&f, &self.grid)
                } else {
                    Vec::new()
                },
            },
            Err(e) => failed(e.to_string(), drawn),
        }
    }
}

fn build(
    doc: &toml::Value,
    path: &Path,
    sha: &str,
    cache: &apogee_mission::BuildCache,
) -> Result<apogee_flight::Mission, McError> {
    let table = doc.as_table().ok_or_else(|| McError::Io {
        file: path.display().to_string(),
        message: "the mission is not a TOML table".into(),
    })?;
    let spec = apogee_mission::MissionSpec::from_table(table, path, sha.to_string())?;
    Ok(apogee_mission::build_cached(&spec, cache)?)
}

fn summary_row(f: &apogee_flight::Flight, stages: &[apogee_flight::Stage]) -> Vec<f64> {
    let s = &f.summary;
    let mut row = vec![
        s.apogee.altitude_agl_m,
        s.apogee.barometric_altitude_agl_m,
        s.apogee.time_s,
        s.apogee.east_m,
        s.apogee.north_m,
        s.rail_exit.speed_mps,
        s.rail_exit.static_margin_cal,
        s.max.speed_mps,
        s.max.mach,
        s.landing.time_s,
        s.landing.east_m,
        s.landing.north_m,
        s.landing.distance_m,
        s.landing.speed_mps,
        s.landing.latitude_deg,
        s.landing.longitude_deg,
    ];
    for name in stages.iter().flat_map(|st| st.body_names()) {
        match s.bodies.iter().find(|b| b.name == name) {
            Some(b) => row.extend([b.landing.east_m, b.landing.north_m, b.landing.distance_m]),
            None => row.extend([f64::NAN; BODY_LANDING_COLUMNS.len()]),
        }
    }
    row
}

/// The ascent's state on the grid, linear between trajectory rows; NaN after apogee or outside the record.
fn grid_values(f: &apogee_flight::Flight, grid: &[f64]) -> Vec<f64> {
    let nv = GRID_VARIABLES.len();
    let mut out = vec![f64::NAN; grid.len() * nv];
    let t_apo = f.summary.apogee.time_s;
    let tr = &f.trajectory;
    if tr.len() < 2 {
        return out;
    }
    let vals = |s: &apogee_flight::Sample| -> [f64; 9] {
        [
            s.altitude_agl_m,
            s.east_m,
            s.north_m,
            s.speed_mps,
            s.vel_up_mps,
            s.mach,
            s.acceleration_mps2,
            s.angle_of_attack_deg,
            s.dynamic_pressure_pa,
        ]
    };
    let mut k = 0usize;
    for (i, &t) in grid.iter().enumerate() {
        if t > t_apo || t < tr[0].time_s {
            continue;
        }
        while k + 2 < tr.len() && tr[k + 1].time_s < t {
            k += 1;
        }
        let (a, b) = (&tr[k], &tr[k + 1]);
        if t > b.time_s {
            continue;
        }
        let w = if b.time_s > a.time_s {
            (t - a.time_s) / (b.time_s - a.time_s)
        } else {
            0.0
        };
        let (va, vb) = (vals(a), vals(b));
        for v in 0..nv {
            out[i * nv + v] = va[v] + w * (vb[v] - va[v]);
        }
    }
    out
}

/// Options of a run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub flights: u64,
    pub seed: u64,
    /// Shard k of m, 1-based k; (1, 1) for the whole run.
    pub shard: (u64, u64),
    pub resume: bool,
    /// Show a progress bar on standard error.
    pub progress: bool,
    /// Flights per block ([`BLOCK`] by default); part of the run's identity, like the seed.
    pub block: u64,
    /// Stop after this many blocks (for tests of resumption).
    pub stop_after_blocks: Option<usize>,
}

fn block_file(dir: &Path, b: u64) -> PathBuf {
    dir.join("blocks").join(format!("b{b:06}.json"))
}

fn fmt(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        format!("{v}")
    }
}

fn record_line(r: &FlightRecord) -> String {
    // The status is the one text column: no quotes or commas in it, so that every row splits on commas.
    let mut s = format!("{},{}", r.index, r.status.replace(['"', ','], ";"));
    for v in r.drawn.iter().chain(r.summary.iter()) {
        s.push(',');
        s.push_str(&fmt(*v));
    }
    s
}

/// The header of journal.csv and flights.csv.
pub fn flights_header(study: &Study) -> String {
    let mut h = String::from("index,status");
    for c in study.drawn_columns() {
        h.push(',');
        h.push_str(&c);
    }
    for c in SUMMARY_COLUMNS {
        h.push(',');
        h.push_str(c);
    }
    for c in study.body_columns() {
        h.push(',');
        h.push_str(&c);
    }
    h
}

/// Run (this shard of) a study into `dir`. Returns the number of flights flown in this call.
pub fn run(study: &Study, dir: &Path, opts: &RunOptions) -> Result<u64, McError> {
    let (k, m) = opts.shard;
    if m == 0 || k == 0 || k > m {
        return Err(McError::Options(format!(
            "--shard {k}/{m}: expected K/M with 1 <= K <= M"
        )));
    }
    if opts.block == 0 {
        return Err(McError::Options(
            "--block 0: expected at least one flight per block".into(),
        ));
    }
    if opts.flights == 0 {
        return Err(McError::Options(
            "-n 0: expected at least one flight".into(),
        ));
    }
    let info = RunInfo {
        apogee_version: env!("CARGO_PKG_VERSION").to_string(),
        mission: study.mission_path.display().to_string(),
        mission_sha256: study.mission_sha256.clone(),
        flights: opts.flights,
        seed: opts.seed,
        shard: opts.shard,
        block: opts.block,
        grid: study.grid.clone(),
        dispersions: study.drawn_columns(),
        noises: study
            .set
            .noises
            .iter()
            .map(|n| n.quantity.name().to_string())
            .collect(),
    };
    std::fs::create_dir_all(dir.join("blocks")).map_err(|e| io_err(dir, e))?;
    let info_path = dir.join("run.json");
    let journal_path = dir.join("journal.csv");
    if info_path.exists() {
        if !opts.resume {
            return Err(McError::Options(format!(
                "{} holds a run already: use --resume to continue it, --force to replace it, or another --out",
                dir.display()
            )));
        }
        let old: RunInfo = serde_json::from_str(
            &std::fs::read_to_string(&info_path).map_err(|e| io_err(&info_path, e))?,
        )
        .map_err(|e| io_err(&info_path, e))?;
        let mut old_cmp = old.clone();
        old_cmp.mission = info.mission.clone();
        if old_cmp != info {
            return Err(McError::Options(format!(
                "{}: the run there differs (mission, -n, --seed, --shard, dispersions or apogee version); --resume continues the same run only",
                info_path.display()
            )));
        }
    } else {
        journal::write_atomically(
            &info_path,
            serde_json::to_string_pretty(&info)
                .map_err(|e| io_err(&info_path, e))?
                .as_bytes(),
        )?;
    }
    // Rows already in the journal (a resumed run does not write them twice). Only its complete rows are kept: a
    // row cut short when the run was stopped is dropped (its flight is flown again), and the journal is rewritten
    // without it, atomically.
    let mut done_rows = std::collections::HashSet::new();
    let header = flights_header(study);
    let columns = header.split(',').count();
    let mut kept = vec![header.clone()];
    for line in journal::complete_lines(&journal_path)?.into_iter().skip(1) {
        let index = line.split(',').next().and_then(|c| c.parse::<u64>().ok());
        if let (true, Some(i)) = (line.split(',').count() == columns, index) {
            if done_rows.insert(i) {
                kept.push(line);
            }
        }
    }
    let journal = Journal::rewrite(&journal_path, &kept)?;
    // The first failure to journal a flight stops the run after its block (the flights already journaled stay).
    let journal_failure: Mutex<Option<McError>> = Mutex::new(None);

    let block = opts.block;
    let n_blocks = opts.flights.div_ceil(block);
    let mine: Vec<u64> = (0..n_blocks)
        .filter(|b| b % m == k - 1 && !block_file(dir, *b).exists())
        .collect();
    let todo: u64 = mine
        .iter()
        .map(|b| (opts.flights - b * block).min(block))
        .sum();
    let bar = crate::progress::flights_bar(todo, opts.progress, false);
    let names: Vec<String> = GRID_VARIABLES.iter().map(|s| s.to_string()).collect();
    let nv = GRID_VARIABLES.len();
    let mut flown = 0u64;
    for (count, &b) in mine.iter().enumerate() {
        if opts.stop_after_blocks.is_some_and(|s| count >= s) {
            break;
        }
        let lo = b * block;
        let hi = ((b + 1) * block).min(opts.flights);
        let records: Vec<FlightRecord> = (lo..hi)
            .into_par_iter()
            .map(|i| {
                let r = study.fly(opts.seed, i);
                if !done_rows.contains(&i) {
                    if let Err(e) = journal.append(&record_line(&r)) {
                        if let Ok(mut first) = journal_failure.lock() {
                            first.get_or_insert(e);
                        }
                    }
                }
                bar.inc(1);
                r
            })
            .collect();
        if let Some(e) = journal_failure.lock().ok().and_then(|mut f| f.take()) {
            bar.finish_and_clear();
            return Err(e);
        }
        let mut stats = GridStats::new(study.grid.clone(), names.clone());
        for r in &records {
            stats.push_flight(|v, i| {
                let x = r.grid[i * nv + v];
                x.is_finite().then_some(x)
            });
        }
        let path = block_file(dir, b);
        journal::write_atomically(
            &path,
            serde_json::to_string(&stats)
                .map_err(|e| io_err(&path, e))?
                .as_bytes(),
        )?;
        flown += hi - lo;
    }
    bar.finish_and_clear();
    Ok(flown)
}

/// The combined results of one or more run directories (one run, or the shards of one run).
pub struct Results {
    pub info: RunInfo,
    pub header: String,
    /// flights.csv rows by index.
    pub rows: BTreeMap<u64, String>,
    pub stats: GridStats,
}

/// Combine run directories: every block of the run must be present in one of them.
pub fn collect(dirs: &[PathBuf]) -> Result<Results, McError> {
    let mut info: Option<RunInfo> = None;
    let mut blocks: BTreeMap<u64, PathBuf> = BTreeMap::new();
    let mut rows = BTreeMap::new();
    let mut header = String::new();
    for d in dirs {
        let p = d.join("run.json");
        let i: RunInfo =
            serde_json::from_str(&std::fs::read_to_string(&p).map_err(|e| io_err(&p, e))?)
                .map_err(|e| io_err(&p, e))?;
        if let Some(first) = &info {
            let same = first.mission_sha256 == i.mission_sha256
                && first.flights == i.flights
                && first.seed == i.seed
                && first.block == i.block
                && first.grid == i.grid
                && first.dispersions == i.dispersions
                && first.shard.1 == i.shard.1;
            if !same {
                return Err(McError::Options(format!(
                    "{}: not a shard of the same run as {}",
                    d.display(),
                    dirs[0].display()
                )));
            }
        }
        let bdir = d.join("blocks");
        if let Ok(rd) = std::fs::read_dir(&bdir) {
            for e in rd.flatten() {
                let name = e.file_name().to_string_lossy().to_string();
                if let Some(b) = name
                    .strip_prefix('b')
                    .and_then(|x| x.strip_suffix(".json"))
                    .and_then(|x| x.parse::<u64>().ok())
                {
                    blocks.insert(b, e.path());
                }
            }
        }
        let jp = d.join("journal.csv");
        let text = std::fs::read_to_string(&jp).map_err(|e| io_err(&jp, e))?;
        let mut lines = text.lines();
        header = lines.next().unwrap_or_default().to_string();
        for line in lines {
            if let Some(i) = line.split(',').next().and_then(|c| c.parse::<u64>().ok()) {
                rows.insert(i, line.to_string());
            }
        }
        info.get_or_insert(i);
    }
    let info = info.ok_or_else(|| McError::Options("no run directory given".into()))?;
    let n_blocks = info.flights.div_ceil(info.block);
    let missing: Vec<u64> = (0..n_blocks).filter(|b| !blocks.contains_key(b)).collect();
    if !missing.is_empty() {
        return Err(McError::Options(format!(
            "{} of {} blocks missing (first: block {}, flights {}..{}): finish the run with --resume, or add the other shards",
            missing.len(),
            n_blocks,
            missing[0],
            missing[0] * info.block,
            ((missing[0] + 1) * info.block).min(info.flights) - 1
        )));
    }
    let names: Vec<String> = GRID_VARIABLES.iter().map(|s| s.to_string()).collect();
    let mut stats = GridStats::new(info.grid.clone(), names);
    for (_, p) in blocks.range(0..n_blocks) {
        let s: GridStats =
            serde_json::from_str(&std::fs::read_to_string(p).map_err(|e| io_err(p, e))?)
                .map_err(|e| io_err(p, e))?;
        stats.merge(&s).map_err(|e| io_err(p, e))?;
    }
    rows.retain(|i, _| *i < info.flights);
    if rows.len() as u64 != info.flights {
        return Err(McError::Options(format!(
            "{} flight rows for {} flights: a journal is incomplete",
            rows.len(),
            info.flights
        )));
    }
    Ok(Results {
        info,
        header,
        rows,
        stats,
    })
}
