//! The report of an `apogee fly` folder: summary.json as key figures, events.csv as a table, and plots
//! made here from trajectory.csv (fly writes none): altitude, speed, Mach and angle of attack over time,
//! and the ground track.

use super::page::{Page, Plot, Table};
use super::read::{self, Csv};
use super::text::{deg6, metres, num};
use super::HtmlError;
use crate::plot::{line_chart, Series};
use serde_json::Value;
use std::path::{Path, PathBuf};

const BLUE: (u8, u8, u8) = (31, 119, 180);
const RED: (u8, u8, u8) = (214, 39, 40);
const GREEN: (u8, u8, u8) = (44, 160, 44);
const WHITE: (u8, u8, u8) = (255, 255, 255);
/// Colours of the spent stages' lines, cycled.
const STAGE_COLOURS: [(u8, u8, u8); 3] = [(255, 127, 14), (148, 103, 189), (140, 86, 75)];

/// Width over height of the plotting area of [`line_chart`] (900 x 560 pixels less margins, caption
/// and label areas), to draw a map at about one metre per pixel both ways.
const PLOT_ASPECT: f64 = 800.0 / 450.0;

/// Two points, drawn in white, that widen the narrower axis of a ground track so that east and north
/// have about the same scale (a straight downwind drift would otherwise fill the height with centimetres).
fn equal_scale_points(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let finite = || pts.iter().filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in finite() {
        (x0, x1, y0, y1) = (x0.min(p.0), x1.max(p.0), y0.min(p.1), y1.max(p.1));
    }
    if x0 > x1 {
        return vec![];
    }
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let w = (x1 - x0).max((y1 - y0) * PLOT_ASPECT).max(1.0);
    let h = w / PLOT_ASPECT;
    vec![(cx - 0.5 * w, cy - 0.5 * h), (cx + 0.5 * w, cy + 0.5 * h)]
}

pub fn build(dir: &Path, page: &mut Page) -> Result<(), HtmlError> {
    let summary_path = dir.join("summary.json");
    let s = read::json(&summary_path, "the summary.json of apogee fly")?;
    read::require_number(
        &s,
        "/apogee/altitude_agl_m",
        &summary_path,
        "the apogee altitude in metres, as apogee fly writes it",
    )?;
    page.title = read::string(&s, "/mission").unwrap_or_else(|| "Flight".into());
    super::push_version(page, &s, "summary.json");
    // The mission file and its hash, as summary.json records them (`mission` there is the name).
    let inputs = serde_json::json!({
        "mission": s.get("mission_file").and_then(|v| v.as_str()).filter(|p| !p.is_empty()),
        "mission_sha256": s.get("mission_sha256"),
    });
    super::push_mission(page, dir, &inputs, "summary.json");
    page.inputs
        .push(("Seed".into(), "none (a single deterministic flight)".into()));

    page.summary
        .push(Table::pairs("Key figures", key_figures(&s)));

    let events = Csv::read_all(&dir.join("events.csv"))?;
    let trajectory = Csv::read_all(&dir.join("trajectory.csv"))?;
    // The spent stages: their summary, and their own trajectories and events (trajectory-<stage>.csv).
    let mut stages = Vec::new();
    let mut own_files = vec![
        "summary.json".to_string(),
        "trajectory.csv".to_string(),
        "events.csv".to_string(),
    ];
    if let Some(bodies) = s.get("bodies").and_then(|b| b.as_array()) {
        let mut rows = Vec::new();
        for b in bodies {
            let name = b
                .get("name")
                .and_then(|n| n.as_str())
                .unwrap_or("?")
                .to_string();
            let num = |path: &str| b.pointer(path).and_then(|v| v.as_f64());
            let fmt = |v: Option<f64>, digits: usize| {
                v.map_or_else(|| "-".to_string(), |x| format!("{x:.digits$}"))
            };
            rows.push(vec![
                name.clone(),
                fmt(num("/mass_kg"), 3),
                fmt(num("/separation/time_s"), 2),
                fmt(num("/separation/altitude_agl_m"), 1),
                fmt(num("/separation/speed_mps"), 1),
                fmt(num("/apogee/altitude_agl_m"), 1),
                fmt(num("/landing/time_s"), 1),
                fmt(num("/landing/distance_m"), 0),
                fmt(num("/landing/speed_mps"), 1),
            ]);
            let t_file = format!("trajectory-{name}.csv");
            let e_file = format!("events-{name}.csv");
            let t = Csv::read_all(&dir.join(&t_file))?;
            let e = Csv::read_all(&dir.join(&e_file))?;
            own_files.extend([t_file, e_file]);
            stages.push((name, t, e));
        }
        page.tables.push(Table {
            title: "Spent stages (summary.json bodies)".into(),
            note: Some("Each flies from its separation to its own landing as a point mass with its own drag and recovery; its rows are in trajectory-<stage>.csv, its events in events-<stage>.csv.".into()),
            header: [
                "stage",
                "mass (kg)",
                "separation (s)",
                "at (m AGL)",
                "speed (m/s)",
                "highest (m AGL)",
                "landing (s)",
                "from the pad (m)",
                "landing speed (m/s)",
            ]
            .iter()
            .map(|h| h.to_string())
            .collect(),
            rows,
            folded: false,
            class: "",
        });
    }
    plots(page, &trajectory, &events, &stages)?;
    page.tables.push(Table {
        title: "Events (events.csv)".into(),
        note: Some("Time from ignition; position east and north of the pad.".into()),
        header: events.header.clone(),
        rows: events.display_rows(),
        folded: false,
        class: "",
    });
    if let Some(solver) = s.get("solver") {
        let mut rows = vec![];
        read::flatten("", solver, &mut rows);
        page.tables
            .push(Table::pairs("Integrator statistics", rows));
    }
    for (name, _, e) in &stages {
        page.tables.push(Table {
            title: format!("Events of the stage {name} (events-{name}.csv)"),
            note: None,
            header: e.header.clone(),
            rows: e.display_rows(),
            folded: true,
            class: "",
        });
    }
    let own: Vec<&str> = own_files.iter().map(String::as_str).collect();
    super::list_files(dir, page, &own);
    Ok(())
}

fn key_figures(s: &Value) -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = vec![];
    let n = |p: &str| read::number(s, p).map(num);
    let m = |p: &str| read::number(s, p).map(metres);
    let mut push = |label: &str, value: Option<String>| {
        if let Some(v) = value {
            rows.push((label.to_string(), v));
        }
    };
    push(
        "Motor",
        read::string(s, "/motor/name").map(|name| {
            format!(
                "{name} ({}, {} N s, burn {} s)",
                read::string(s, "/motor/classification").unwrap_or_default(),
                n("/motor/total_impulse_ns").unwrap_or_default(),
                n("/motor/burn_time_s").unwrap_or_default()
            )
        }),
    );
    push("Apogee above ground (m)", n("/apogee/altitude_agl_m"));
    push("Apogee above sea level (m)", n("/apogee/altitude_asl_m"));
    push(
        "Barometric apogee, altimeter zeroed on the pad (m)",
        n("/apogee/barometric_altitude_agl_m"),
    );
    push("Time of apogee (s)", n("/apogee/time_s"));
    push(
        "Apogee position east, north of the pad (m)",
        pair(m("/apogee/east_m"), m("/apogee/north_m")),
    );
    push("Maximum speed (m/s)", n("/max/speed_mps"));
    push("Maximum Mach number", n("/max/mach"));
    push("Maximum acceleration (m/s²)", n("/max/acceleration_mps2"));
    push(
        "Maximum dynamic pressure (kPa)",
        read::number(s, "/max/dynamic_pressure_pa").map(|x| num(x / 1000.0)),
    );
    push("Burnout time (s)", n("/burnout/time_s"));
    push(
        "Burnout altitude above ground (m)",
        n("/burnout/altitude_agl_m"),
    );
    push("Burnout speed (m/s)", n("/burnout/speed_mps"));
    push("Rail exit time (s)", n("/rail_exit/time_s"));
    push("Rail exit speed (m/s)", n("/rail_exit/speed_mps"));
    push(
        "Speed when the forward button leaves the rail (m/s)",
        n("/rail_exit/forward_button_speed_mps"),
    );
    push(
        "Static margin at liftoff (cal)",
        n("/liftoff/static_margin_cal"),
    );
    push(
        "Static margin at rail exit (cal)",
        n("/rail_exit/static_margin_cal"),
    );
    push("Landing time (s)", n("/landing/time_s"));
    push(
        "Landing point east, north of the pad (m)",
        pair(m("/landing/east_m"), m("/landing/north_m")),
    );
    push(
        "Landing distance from the pad (m)",
        n("/landing/distance_m"),
    );
    push(
        "Landing latitude, longitude (deg)",
        match (
            read::number(s, "/landing/latitude_deg"),
            read::number(s, "/landing/longitude_deg"),
        ) {
            (Some(a), Some(b)) => Some(format!("{}, {}", deg6(a), deg6(b))),
            _ => None,
        },
    );
    push("Landing speed (m/s)", n("/landing/speed_mps"));
    push(
        "Events",
        s.get("events").and_then(Value::as_array).map(|ev| {
            ev.iter()
                .map(|e| {
                    format!(
                        "{} {} s",
                        read::string(e, "/name").unwrap_or_default(),
                        read::number(e, "/time_s").map(num).unwrap_or_default()
                    )
                })
                .collect::<Vec<_>>()
                .join("; ")
        }),
    );
    rows
}

fn pair(a: Option<String>, b: Option<String>) -> Option<String> {
    Some(format!("{}, {}", a?, b?))
}

/// A fresh temporary folder for the plots, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Result<Self, HtmlError> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let p = std::env::temp_dir().join(format!(
            "apogee-report-{}-{nanos}-{}",
            std::process::id(),
            COUNT.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&p).map_err(|e| HtmlError::Write {
            path: p.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(Self(p))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn line<'a>(name: &'a str, points: &'a [(f64, f64)], color: (u8, u8, u8)) -> Series<'a> {
    Series {
        name,
        points,
        color,
        markers: false,
    }
}

fn dots<'a>(name: &'a str, points: &'a [(f64, f64)], color: (u8, u8, u8)) -> Series<'a> {
    Series {
        name,
        points,
        color,
        markers: true,
    }
}

fn zip(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

fn plots(
    page: &mut Page,
    t: &Csv,
    events: &Csv,
    stages: &[(String, Csv, Csv)],
) -> Result<(), HtmlError> {
    // Each spent stage's altitude and ground track, from its own trajectory.
    let stage_series = |y: &str, x: &str| -> Vec<(String, Vec<(f64, f64)>)> {
        stages
            .iter()
            .filter_map(|(name, c, _)| Some((name.clone(), zip(&c.numbers(x)?, &c.numbers(y)?))))
            .collect()
    };
    let stage_altitudes = stage_series("altitude_agl_m", "time_s");
    let stage_tracks = stage_series("north_m", "east_m");
    let tmp = TempDir::new()?;
    let col = |name: &str| t.numbers(name);
    let Some(time) = col("time_s") else {
        page.notes
            .push("trajectory.csv has no time_s column: no plots made from it.".into());
        return Ok(());
    };
    let phase: Vec<String> = match t.column("phase") {
        Some(i) => t
            .rows
            .iter()
            .map(|r| r.get(i).cloned().unwrap_or_default())
            .collect(),
        None => vec![String::new(); t.rows.len()],
    };
    let title = page.title.clone();
    let mut chart = |file: &str, caption: &str, x_label: &str, y_label: &str, series: &[Series]| {
        let p = tmp.0.join(file);
        line_chart(&p, &format!("{title}: {caption}"), x_label, y_label, series)?;
        let data = std::fs::read(&p).map_err(|e| HtmlError::Read {
            path: p.display().to_string(),
            message: e.to_string(),
        })?;
        page.plots.push(Plot {
            caption: caption.to_string(),
            source: "made from trajectory.csv".into(),
            mime: "image/svg+xml",
            data,
        });
        Ok::<(), HtmlError>(())
    };
    let event_points: Vec<(f64, f64)> =
        match (events.numbers("time_s"), events.numbers("altitude_agl_m")) {
            (Some(a), Some(b)) => zip(&a, &b),
            _ => vec![],
        };
    if let Some(alt) = col("altitude_agl_m") {
        let pts = zip(&time, &alt);
        let mut series = vec![
            line("altitude", &pts, BLUE),
            dots("events", &event_points, RED),
        ];
        for (k, (name, p)) in stage_altitudes.iter().enumerate() {
            series.push(line(name, p, STAGE_COLOURS[k % STAGE_COLOURS.len()]));
        }
        chart(
            "altitude.svg",
            if stages.is_empty() {
                "altitude above ground"
            } else {
                "altitude above ground (the top stage, and each spent stage)"
            },
            "time from ignition (s)",
            "altitude AGL (m)",
            &series,
        )?;
    }
    if let Some(speed) = col("speed_mps") {
        let pts = zip(&time, &speed);
        let air = col("airspeed_mps")
            .map(|a| zip(&time, &a))
            .unwrap_or_default();
        let mut series = vec![line("ground-relative speed", &pts, BLUE)];
        if !air.is_empty() {
            series.push(line("airspeed", &air, GREEN));
        }
        chart(
            "speed.svg",
            "speed",
            "time from ignition (s)",
            "speed (m/s)",
            &series,
        )?;
    }
    if let Some(mach) = col("mach") {
        let pts = zip(&time, &mach);
        chart(
            "mach.svg",
            "Mach number",
            "time from ignition (s)",
            "Mach",
            &[line("Mach", &pts, BLUE)],
        )?;
    }
    if let Some(aoa) = col("angle_of_attack_deg") {
        // On the pad the air comes from the side (the wind with the rocket at rest): only the flight off
        // the pad is drawn. Under parachutes the attitude is not integrated and the column is empty.
        let pts: Vec<(f64, f64)> = time
            .iter()
            .zip(&aoa)
            .zip(&phase)
            .filter(|(_, ph)| ph.as_str() != "pad")
            .map(|((&t, &a), _)| (t, a))
            .collect();
        chart(
            "angle_of_attack.svg",
            "angle of attack (off the pad, until the parachutes)",
            "time from ignition (s)",
            "angle of attack (deg)",
            &[line("angle of attack", &pts, BLUE)],
        )?;
    }
    if let (Some(east), Some(north)) = (col("east_m"), col("north_m")) {
        let pts = zip(&east, &north);
        let ends: Vec<(f64, f64)> = [pts.first(), pts.last()]
            .into_iter()
            .flatten()
            .copied()
            .collect();
        let scale = equal_scale_points(&pts);
        chart(
            "ground_track.svg",
            "ground track (pad and landing marked)",
            "east of the pad (m)",
            "north of the pad (m)",
            &{
                let mut series = vec![
                    line("track", &pts, BLUE),
                    dots("pad, landing", &ends, RED),
                    dots("(axes at about equal scale)", &scale, WHITE),
                ];
                for (k, (name, p)) in stage_tracks.iter().enumerate() {
                    series.push(line(name, p, STAGE_COLOURS[k % STAGE_COLOURS.len()]));
                }
                series
            },
        )?;
    }
    Ok(())
}
