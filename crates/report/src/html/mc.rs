//! The report of an `apogee mc` folder: run.json (the inputs), landing.json (apogee statistics, CEP
//! circles, dispersion ellipses), flights.csv summarised column by column with its first rows and failed
//! flights, the folder's plots and its KML attached.

use super::page::{Page, Table};
use super::read::{self, Csv, Stats};
use super::text::{cell, metres, num};
use super::HtmlError;
use serde_json::Value;
use std::path::Path;

/// Rows of flights.csv shown in full.
const FIRST_ROWS: usize = 20;
/// Failed flights listed at most.
const FAILED_ROWS: usize = 50;

pub fn build(dir: &Path, page: &mut Page) -> Result<(), HtmlError> {
    let run_path = dir.join("run.json");
    let run = read::json(&run_path, "the run.json of apogee mc")?;
    read::require_number(
        &run,
        "/flights",
        &run_path,
        "the number of flights of the run",
    )?;
    let landing_path = dir.join("landing.json");
    let landing = read::json(&landing_path, "the landing.json of apogee mc")?;
    read::require_number(
        &landing,
        "/landing/mean_east_m",
        &landing_path,
        "the mean landing point in metres east of the pad",
    )?;

    super::push_version(page, &run, "run.json");
    page.inputs.push((
        "Seed".into(),
        run.get("seed")
            .map(read::display)
            .unwrap_or_else(|| "not recorded in run.json".into()),
    ));
    let name = super::push_mission(page, dir, &run, "run.json");
    page.title = name
        .or_else(|| read::string(&run, "/mission"))
        .unwrap_or_else(|| "Monte Carlo run".into());
    for (label, key) in [
        ("Flights requested", "/flights"),
        ("Flights per block", "/block"),
        ("Shard", "/shard"),
        ("Dispersed quantities", "/dispersions"),
        ("Noise processes", "/noises"),
    ] {
        if let Some(v) = run.pointer(key) {
            let text = match (key, v.as_array()) {
                ("/shard", Some(a)) if a.len() == 2 => {
                    format!("{} of {}", read::display(&a[0]), read::display(&a[1]))
                }
                _ => read::display(v),
            };
            page.inputs.push((label.into(), text));
        }
    }

    page.summary
        .push(Table::pairs("Key figures", key_figures(&landing)));
    for (key, what) in [
        ("landing", "landing points"),
        ("apogee_position", "apogee positions"),
    ] {
        if let Some(l) = landing.get(key) {
            page.summary.extend(circles_and_ellipses(l, what));
        }
    }

    // Each spent stage's landings (landing.json `bodies`).
    let mut stage_kml = Vec::new();
    for b in landing
        .get("bodies")
        .and_then(|b| b.as_array())
        .into_iter()
        .flatten()
    {
        let name = b.get("name").and_then(|n| n.as_str()).unwrap_or("?");
        if let Some(l) = b.get("landing").filter(|l| !l.is_null()) {
            page.summary.extend(circles_and_ellipses(
                l,
                &format!("stage {name}'s landing points"),
            ));
        }
        stage_kml.push(name.to_string());
    }

    let flights = flights_tables(dir, page)?;
    page.tables.extend(flights);

    super::embed_plots(dir, page, &["landing_map.svg"], |n| match n {
        "landing_map.svg" => {
            Some("Landing map: landing points, CEP circles and dispersion ellipses".into())
        }
        _ => None,
    })?;
    super::attach(
        dir,
        page,
        "landing.kml",
        "application/vnd.google-earth.kml+xml",
        "landing points, CEP circles and ellipses for Google Earth",
    );
    for name in &stage_kml {
        super::attach(
            dir,
            page,
            &format!("landing-{name}.kml"),
            "application/vnd.google-earth.kml+xml",
            &format!(
                "the stage {name}'s landing points, CEP circles and ellipses for Google Earth"
            ),
        );
    }
    super::list_files(
        dir,
        page,
        &["run.json", "flights.csv", "nominal.csv", "landing.json"],
    );
    Ok(())
}

fn key_figures(l: &Value) -> Vec<(String, String)> {
    let n = |p: &str| read::number(l, p).map(num).unwrap_or_default();
    let count = |p: &str| l.pointer(p).map(read::display).unwrap_or_default();
    let mut rows = vec![
        ("Flights".to_string(), count("/flights")),
        ("Failed flights".to_string(), count("/failed")),
        (
            "Apogee above ground, mean (m)".into(),
            n("/apogee_agl_m/mean"),
        ),
        (
            "Apogee above ground, standard deviation (m)".into(),
            n("/apogee_agl_m/sd"),
        ),
        (
            "Apogee above ground, lowest (m)".into(),
            n("/apogee_agl_m/min"),
        ),
        (
            "Apogee above ground, highest (m)".into(),
            n("/apogee_agl_m/max"),
        ),
        (
            "Mean landing point east, north of the pad (m)".into(),
            format!(
                "{}, {}",
                read::number(l, "/landing/mean_east_m")
                    .map(metres)
                    .unwrap_or_default(),
                read::number(l, "/landing/mean_north_m")
                    .map(metres)
                    .unwrap_or_default()
            ),
        ),
    ];
    if let (Some(e), Some(nn)) = (
        read::number(l, "/landing/mean_east_m"),
        read::number(l, "/landing/mean_north_m"),
    ) {
        rows.push((
            "Mean landing point, distance from the pad (m)".into(),
            num(e.hypot(nn)),
        ));
    }
    for p in [0.5, 0.9, 0.99] {
        if let Some(r) = circle(l, "landing", p) {
            rows.push((
                format!("Landing CEP{} radius (m)", (p * 100.0).round()),
                num(r),
            ));
        }
    }
    rows
}

/// The radius of the circle of probability `p` of a landing.json section.
fn circle(l: &Value, section: &str, p: f64) -> Option<f64> {
    l.pointer(&format!("/{section}/circles"))?
        .as_array()?
        .iter()
        .find(|c| read::number(c, "/probability").is_some_and(|q| (q - p).abs() < 1e-9))
        .and_then(|c| read::number(c, "/radius_m"))
}

fn circles_and_ellipses(l: &Value, what: &str) -> Vec<Table> {
    let mut out = vec![];
    if let Some(circles) = l.get("circles").and_then(Value::as_array) {
        out.push(Table {
            title: format!("Circles about the mean of the {what}"),
            note: Some(format!(
                "The radius holding each fraction of the {} {what} (CEP: circular error probable).",
                l.get("count").map(read::display).unwrap_or_default()
            )),
            header: vec!["Probability".into(), "Radius (m)".into()],
            rows: circles
                .iter()
                .map(|c| {
                    vec![
                        read::number(c, "/probability")
                            .map(percent)
                            .unwrap_or_default(),
                        read::number(c, "/radius_m").map(num).unwrap_or_default(),
                    ]
                })
                .collect(),
            folded: false,
            class: "",
        });
    }
    if let Some(ellipses) = l.get("ellipses").and_then(Value::as_array) {
        out.push(Table {
            title: format!("Dispersion ellipses of the {what}"),
            note: Some(
                "From the covariance of the points; azimuth of the major axis clockwise from north.".into(),
            ),
            header: ["Sigma", "Probability", "Semi-major axis (m)", "Semi-minor axis (m)", "Azimuth (deg)"]
                .map(String::from)
                .to_vec(),
            rows: ellipses
                .iter()
                .map(|e| {
                    vec![
                        read::number(e, "/sigma").map(num).unwrap_or_default(),
                        read::number(e, "/probability").map(percent).unwrap_or_default(),
                        read::number(e, "/semi_major_m").map(num).unwrap_or_default(),
                        read::number(e, "/semi_minor_m").map(num).unwrap_or_default(),
                        read::number(e, "/azimuth_deg").map(num).unwrap_or_default(),
                    ]
                })
                .collect(),
            folded: false,
            class: "",
        });
    }
    out
}

fn percent(p: f64) -> String {
    let pc = p * 100.0;
    if (pc - pc.round()).abs() < 1e-6 {
        format!("{pc:.0} %")
    } else {
        format!("{pc:.2} %")
    }
}

/// flights.csv read once, streaming: per-column statistics, the first rows and the failed flights.
fn flights_tables(dir: &Path, page: &mut Page) -> Result<Vec<Table>, HtmlError> {
    let path = dir.join("flights.csv");
    let mut stats: Vec<Stats> = vec![];
    let mut numeric: Vec<bool> = vec![];
    let mut failed: Vec<Vec<String>> = vec![];
    let mut failed_total = 0usize;
    let mut status_col: Option<usize> = None;
    let csv = Csv::read(&path, FIRST_ROWS, |header, rec| {
        if stats.is_empty() {
            stats = vec![Stats::default(); header.len()];
            numeric = vec![true; header.len()];
            status_col = header.iter().position(|h| h == "status");
        }
        for (i, c) in rec.iter().enumerate().take(stats.len()) {
            let c = c.trim();
            if c.is_empty() {
                continue;
            }
            match c.parse::<f64>() {
                Ok(x) => stats[i].push(x),
                Err(_) => numeric[i] = false,
            }
        }
        if let Some(s) = status_col {
            if rec.get(s).is_some_and(|v| v.trim() != "ok") {
                failed_total += 1;
                if failed.len() < FAILED_ROWS {
                    failed.push(
                        rec.iter()
                            .enumerate()
                            .map(|(i, c)| cell(header.get(i).map_or("", String::as_str), c))
                            .collect(),
                    );
                }
            }
        }
    })?;
    let mut tables = vec![];
    let rows: Vec<Vec<String>> = csv
        .header
        .iter()
        .enumerate()
        .filter(|(i, h)| {
            numeric.get(*i).copied().unwrap_or(false) && stats[*i].n > 0 && h.as_str() != "index"
        })
        .map(|(i, h)| {
            let s = &stats[i];
            vec![
                h.clone(),
                s.n.to_string(),
                num(s.mean),
                num(s.sd()),
                num(s.min),
                num(s.max),
            ]
        })
        .collect();
    tables.push(Table {
        title: "Flights (flights.csv), column by column".into(),
        note: Some(format!(
            "{} flights in flights.csv; statistics over the flights with a value in each column \
             (sample standard deviation).",
            csv.total_rows
        )),
        header: [
            "Column",
            "Flights",
            "Mean",
            "Standard deviation",
            "Lowest",
            "Highest",
        ]
        .map(String::from)
        .to_vec(),
        rows,
        folded: false,
        class: "",
    });
    if failed_total > 0 {
        page.notes.push(format!(
            "{failed_total} of {} flights failed; see the table of failed flights.",
            csv.total_rows
        ));
        tables.push(Table {
            title: "Failed flights".into(),
            note: Some(if failed_total > failed.len() {
                format!("The first {} of {failed_total}.", failed.len())
            } else {
                format!("All {failed_total}.")
            }),
            header: csv.header.clone(),
            rows: failed,
            folded: false,
            class: "",
        });
    }
    tables.push(Table {
        title: format!(
            "The first {} of the {} flights of flights.csv",
            csv.rows.len(),
            csv.total_rows
        ),
        note: Some(
            "Every flight's draws and results are in flights.csv beside this report.".into(),
        ),
        header: csv.header.clone(),
        rows: csv.display_rows(),
        folded: true,
        class: "",
    });
    Ok(tables)
}
