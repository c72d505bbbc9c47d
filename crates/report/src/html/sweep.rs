//! The report of an `apogee sweep` folder: sweep.json (inputs, objective, limits, zones, target, site),
//! recommendations.csv as the main table, cells.csv in full (folded), the heat maps and the map of the
//! recommended settings' landings, and sweep.kml attached. The CSV files are read generically, column by
//! column as their headers name them.

use super::page::{Page, Table};
use super::read::{self, Csv};
use super::HtmlError;
use serde_json::Value;
use std::path::Path;

pub fn build(dir: &Path, page: &mut Page) -> Result<(), HtmlError> {
    let path = dir.join("sweep.json");
    let s = read::json(&path, "the sweep.json of apogee sweep")?;
    read::require_number(&s, "/cells", &path, "the number of cells of the sweep")?;

    super::push_version(page, &s, "sweep.json");
    page.inputs.push((
        "Seed".into(),
        s.get("seed")
            .map(read::display)
            .unwrap_or_else(|| "not recorded in sweep.json".into()),
    ));
    let name = super::push_mission(page, dir, &s, "sweep.json");
    page.title = read::string(&s, "/mission_name")
        .or(name)
        .or_else(|| read::string(&s, "/mission"))
        .unwrap_or_else(|| "Sweep".into());

    let mut rows = vec![];
    for (label, key) in [
        ("Cells (wind case x rail setting)", "/cells"),
        ("Flights", "/flights"),
        ("Flights per cell", "/flights_per_cell"),
        ("Elapsed (s)", "/elapsed_s"),
        ("Objective", "/objective"),
    ] {
        if let Some(v) = s.pointer(key) {
            rows.push((label.to_string(), read::display(v)));
        }
    }
    if let Some(l) = s.get("limits") {
        let mut flat = vec![];
        read::flatten("", l, &mut flat);
        for (k, v) in flat {
            rows.push((format!("Limit: {k}"), v));
        }
    }
    match s.get("zones").and_then(Value::as_array) {
        Some(z) if !z.is_empty() => rows.push((
            "Zones".into(),
            z.iter()
                .map(|x| {
                    format!(
                        "{} ({})",
                        read::string(x, "/name").unwrap_or_else(|| "unnamed".into()),
                        read::string(x, "/kind").unwrap_or_else(|| "?".into())
                    )
                })
                .collect::<Vec<_>>()
                .join("; "),
        )),
        _ => rows.push(("Zones".into(), "none".into())),
    }
    rows.push((
        "Recovery target".into(),
        s.get("target")
            .map(read::display)
            .unwrap_or_else(|| "none".into()),
    ));
    if let Some(site) = s.get("site") {
        rows.push(("Site".into(), read::display(site)));
    }
    if let Some(cases) = s.get("cases").and_then(Value::as_array) {
        rows.push((
            "Wind cases".into(),
            cases
                .iter()
                .map(|c| read::string(c, "/name").unwrap_or_else(|| "?".into()))
                .collect::<Vec<_>>()
                .join(", "),
        ));
    }
    page.summary.push(Table::pairs("The sweep", rows));

    let rec = Csv::read_all(&dir.join("recommendations.csv"))?;
    page.summary.push(recommended_table(&rec));
    page.tables.push(Table {
        title: "Recommended rail settings in full (recommendations.csv)".into(),
        note: Some(
            "Every column of recommendations.csv: the recommended cell, then how the optimiser found \
             it and the grid's best cell it started from."
                .into(),
        ),
        header: rec.header.clone(),
        rows: rec.display_rows(),
        folded: true,
        class: "",
    });
    let cells = Csv::read_all(&dir.join("cells.csv"))?;
    page.tables.push(Table {
        title: "All cells (cells.csv)".into(),
        note: Some(format!(
            "{} cells: one row per wind case and rail setting, with its landing statistics, risk and \
             objective (the recommendations are summarised in section 2).",
            cells.total_rows
        )),
        header: cells.header.clone(),
        rows: cells.display_rows(),
        folded: true,
        class: "",
    });
    if let Some(z) = s
        .get("zones")
        .and_then(Value::as_array)
        .filter(|z| !z.is_empty())
    {
        page.tables.push(Table {
            title: "Zones".into(),
            header: vec!["Name".into(), "Kind".into()],
            rows: z
                .iter()
                .map(|x| {
                    vec![
                        read::string(x, "/name").unwrap_or_default(),
                        read::string(x, "/kind").unwrap_or_default(),
                    ]
                })
                .collect(),
            ..Table::default()
        });
    }

    // Heat maps are captioned with their wind case.
    let heatmaps: Vec<(String, String)> = s
        .get("cases")
        .and_then(Value::as_array)
        .map(|cases| {
            cases
                .iter()
                .filter_map(|c| Some((read::string(c, "/heatmap")?, read::string(c, "/name")?)))
                .collect()
        })
        .unwrap_or_default();
    super::embed_plots(dir, page, &["recommended_landings.svg"], |n| {
        if n == "recommended_landings.svg" {
            return Some("Landings of the recommended settings, one colour per wind case".into());
        }
        heatmaps
            .iter()
            .find(|(file, _)| file == n)
            .map(|(_, case)| {
                format!(
                    "Wind case {case}: landing risk over rail azimuth and elevation (the recommended setting circled)"
                )
            })
    })?;
    super::attach(
        dir,
        page,
        "sweep.kml",
        "application/vnd.google-earth.kml+xml",
        "the sweep's landings and zones for Google Earth",
    );
    super::list_files(
        dir,
        page,
        &["sweep.json", "cells.csv", "recommendations.csv"],
    );
    Ok(())
}

/// The recommendations as a range safety officer reads them: per wind case the rail setting, the risk
/// with its interval, each zone's share, the dispersion and how the setting was found.
fn recommended_table(rec: &Csv) -> Table {
    let col = |row: &[String], name: &str| -> Option<f64> {
        rec.column(name)
            .and_then(|i| row.get(i))
            .and_then(|s| s.trim().parse::<f64>().ok())
    };
    let text = |row: &[String], name: &str| -> String {
        rec.column(name)
            .and_then(|i| row.get(i))
            .cloned()
            .unwrap_or_default()
    };
    let f = |x: Option<f64>, digits: usize| x.map_or("-".to_string(), |v| format!("{v:.digits$}"));
    let pct = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:.1}", 100.0 * v));
    let zones: Vec<String> = rec
        .header
        .iter()
        .filter(|h| h.starts_with("p[keep_out:") && h.ends_with(']'))
        .cloned()
        .collect();
    let mut header: Vec<String> = [
        "Wind case",
        "Rail elevation (deg)",
        "Rail azimuth (deg from north)",
        "Risk % (95% interval)",
        "Outside keep-in %",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for z in &zones {
        header.push(format!("On {} %", &z["p[keep_out:".len()..z.len() - 1]));
    }
    for h in [
        "CEP50 / CEP90 (m)",
        "Mean landing E, N (m)",
        "To target (m)",
        "Apogee (m)",
        "Found by",
    ] {
        header.push(h.into());
    }
    let rows = rec
        .rows
        .iter()
        .map(|r| {
            let mut v = vec![
                text(r, "case"),
                f(col(r, "rail_elevation_deg"), 1),
                f(col(r, "rail_azimuth_deg"), 1),
                format!(
                    "{} ({}-{})",
                    pct(col(r, "risk")),
                    pct(col(r, "risk_low")),
                    pct(col(r, "risk_high"))
                ),
                pct(col(r, "p_outside_keep_in")),
            ];
            for z in &zones {
                v.push(pct(col(r, z)));
            }
            v.push(format!(
                "{} / {}",
                f(col(r, "cep50_m"), 0),
                f(col(r, "cep90_m"), 0)
            ));
            v.push(format!(
                "{}, {}",
                f(col(r, "mean_landing_east_m"), 0),
                f(col(r, "mean_landing_north_m"), 0)
            ));
            v.push(f(col(r, "target_distance_m"), 0));
            v.push(format!(
                "{} ± {}",
                f(col(r, "apogee_mean_m"), 0),
                f(col(r, "apogee_sd_m"), 0)
            ));
            v.push(match text(r, "optimised").as_str() {
                "true" => format!(
                    "optimiser, {} cells{}",
                    text(r, "evaluations"),
                    if text(r, "converged") == "true" {
                        ", converged"
                    } else {
                        ", budget spent"
                    }
                ),
                "false" => "grid".into(),
                other => other.to_string(),
            });
            v
        })
        .collect();
    Table {
        title: "Recommended rail settings, one per wind case".into(),
        note: Some(
            "For each wind case, the rail elevation and azimuth that best meet the objective within the \
             range's limits, and the outcome of flying them: the probability of landing outside the \
             keep-in area or in a keep-out zone with its 95% Wilson interval, each keep-out zone's share, the \
             dispersion and the apogee (mean ± sd)."
                .into(),
        ),
        header,
        rows,
        folded: false,
        class: "",
    }
}
