//! Writers: turn a [`apogee_flight::Flight`] into files (summary.json, trajectory.csv, events.csv).

pub mod engine;
pub mod flightlog;
pub mod html;
pub mod kml;
mod legend;
pub mod mc_plots;
pub mod plot;
pub mod png;
pub mod sweep_plots;

use apogee_flight::{EventRecord, Flight, Sample};
use std::path::{Path, PathBuf};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum ReportError {
    #[error("cannot write {path}: {message}")]
    Io { path: String, message: String },
    /// A plot whose data cannot be drawn (non-finite or absurd values): the data files are written, the plot is
    /// not.
    #[error("{path} is not drawn: {reason}")]
    Unplottable { path: String, reason: String },
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> ReportError + '_ {
    move |e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn csv_err(path: &Path) -> impl Fn(csv::Error) -> ReportError + '_ {
    move |e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Write `bytes` to `path` through a temporary file beside it, renamed over `path` (creating `path`'s folder if
/// needed), so that a reader never sees half a file.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| ReportError::Io {
            path: path.display().to_string(),
            message: format!("cannot create its folder {}: {e}", dir.display()),
        })?;
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(io(path))
}

/// A table of text cells as CSV text (the first row is the header), written with the `csv` crate after
/// `preamble` (e.g. `#` comment lines, written as given).
pub fn csv_bytes<R: AsRef<[String]>>(preamble: &str, rows: &[R]) -> Result<Vec<u8>, ReportError> {
    let err = |e: csv::Error| ReportError::Io {
        path: "(CSV text)".into(),
        message: e.to_string(),
    };
    let mut w = csv::Writer::from_writer(preamble.as_bytes().to_vec());
    for r in rows {
        w.write_record(r.as_ref()).map_err(err)?;
    }
    w.into_inner().map_err(|e| ReportError::Io {
        path: "(CSV text)".into(),
        message: e.to_string(),
    })
}

/// Write a table of text cells as CSV (the first row is the header), atomically ([`write_atomically`]).
pub fn write_csv_rows<R: AsRef<[String]>>(path: &Path, rows: &[R]) -> Result<(), ReportError> {
    write_atomically(path, &csv_bytes("", rows)?)
}

/// Column names with units, in the order of [`trajectory_row`].
pub const TRAJECTORY_HEADER: &[&str] = &[
    "time_s",
    "phase",
    "east_m",
    "north_m",
    "up_m",
    "latitude_deg",
    "longitude_deg",
    "altitude_asl_m",
    "altitude_agl_m",
    "vel_east_mps",
    "vel_north_mps",
    "vel_up_mps",
    "speed_mps",
    "airspeed_mps",
    "mach",
    "angle_of_attack_deg",
    "dynamic_pressure_pa",
    "acceleration_mps2",
    "thrust_n",
    "drag_n",
    "mass_kg",
    "cg_m",
    "cp_m",
    "static_margin_cal",
    "q_w",
    "q_x",
    "q_y",
    "q_z",
    "p_radps",
    "q_radps",
    "r_radps",
];

fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.6}")
    } else {
        String::new()
    }
}

fn trajectory_row(s: &apogee_flight::Sample) -> Vec<String> {
    let mut row = vec![num(s.time_s), s.phase.name().to_string()];
    for x in [s.east_m, s.north_m, s.up_m] {
        row.push(num(x));
    }
    row.push(format!("{:.9}", s.latitude_deg));
    row.push(format!("{:.9}", s.longitude_deg));
    for x in [
        s.altitude_asl_m,
        s.altitude_agl_m,
        s.vel_east_mps,
        s.vel_north_mps,
        s.vel_up_mps,
        s.speed_mps,
        s.airspeed_mps,
        s.mach,
        s.angle_of_attack_deg,
        s.dynamic_pressure_pa,
        s.acceleration_mps2,
        s.thrust_n,
        s.drag_n,
        s.mass_kg,
        s.cg_m,
        s.cp_m,
        s.static_margin_cal,
        s.quaternion[0],
        s.quaternion[1],
        s.quaternion[2],
        s.quaternion[3],
        s.body_rates_radps[0],
        s.body_rates_radps[1],
        s.body_rates_radps[2],
    ] {
        row.push(num(x));
    }
    row
}

/// Write the trajectory (atomically). Empty cells mean "not defined in this phase" (attitude during the
/// point-mass descent).
pub fn write_trajectory_csv(flight: &Flight, path: &Path) -> Result<(), ReportError> {
    write_samples_csv(&flight.trajectory, path)
}

/// Write one body's trajectory rows (atomically).
pub fn write_samples_csv(samples: &[Sample], path: &Path) -> Result<(), ReportError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(TRAJECTORY_HEADER).map_err(csv_err(path))?;
    for s in samples {
        w.write_record(trajectory_row(s)).map_err(csv_err(path))?;
    }
    finish_csv(w, path)
}

/// Write the main body's events (atomically).
pub fn write_events_csv(flight: &Flight, path: &Path) -> Result<(), ReportError> {
    write_event_records_csv(&flight.events, path)
}

/// Write one body's events (atomically).
pub fn write_event_records_csv(events: &[EventRecord], path: &Path) -> Result<(), ReportError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "event",
        "time_s",
        "altitude_agl_m",
        "east_m",
        "north_m",
        "latitude_deg",
        "longitude_deg",
        "speed_mps",
        "mach",
    ])
    .map_err(csv_err(path))?;
    for e in events {
        w.write_record([
            e.name.clone(),
            num(e.time_s),
            num(e.altitude_agl_m),
            num(e.east_m),
            num(e.north_m),
            num(e.latitude_deg),
            num(e.longitude_deg),
            num(e.speed_mps),
            num(e.mach),
        ])
        .map_err(csv_err(path))?;
    }
    finish_csv(w, path)
}

/// The bytes a CSV writer holds, written to `path` atomically.
fn finish_csv(w: csv::Writer<Vec<u8>>, path: &Path) -> Result<(), ReportError> {
    let bytes = w.into_inner().map_err(|e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    write_atomically(path, &bytes)
}

pub fn write_summary_json(flight: &Flight, path: &Path) -> Result<(), ReportError> {
    let mut v = serde_json::to_value(&flight.summary).map_err(|e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    v["solver"] = serde_json::to_value(flight.stats).unwrap_or_default();
    let text = serde_json::to_string_pretty(&v).map_err(|e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    write_atomically(path, (text + "\n").as_bytes())
}

/// Write summary.json, trajectory.csv and events.csv into `dir` (created if needed). Returns the paths.
pub fn write_flight(flight: &Flight, dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let files = [
        dir.join("summary.json"),
        dir.join("trajectory.csv"),
        dir.join("events.csv"),
    ];
    write_summary_json(flight, &files[0])?;
    write_trajectory_csv(flight, &files[1])?;
    write_events_csv(flight, &files[2])?;
    let mut files = files.to_vec();
    // Each spent stage's own files, from its separation to its landing.
    for body in &flight.bodies {
        let trajectory = dir.join(format!("trajectory-{}.csv", body.name));
        let events = dir.join(format!("events-{}.csv", body.name));
        write_samples_csv(&body.trajectory, &trajectory)?;
        write_event_records_csv(&body.events, &events)?;
        files.extend([trajectory, events]);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A write that fails part-way (here the temporary file cannot be written: a folder stands in its place, as
    /// a full disk makes the write fail) is an error naming the file, and leaves the earlier file whole: a
    /// reader never sees half of one.
    #[test]
    fn a_failed_write_leaves_the_earlier_file_whole() {
        let dir = std::env::temp_dir().join(format!("apogee-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("trajectory.csv");
        write_atomically(&path, b"the earlier run\n").unwrap();
        std::fs::create_dir_all(dir.join(format!(".trajectory.csv.tmp-{}", std::process::id())))
            .unwrap();
        let e = write_atomically(&path, b"half of the new")
            .unwrap_err()
            .to_string();
        assert!(e.contains("trajectory.csv"), "{e}");
        assert_eq!(std::fs::read(&path).unwrap(), b"the earlier run\n");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
