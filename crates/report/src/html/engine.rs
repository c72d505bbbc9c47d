//! The report of an `apogee engine` folder: summary.json (impulse, thrust, burn time, Isp, designation)
//! as key figures, its warnings, the plots, and engine.csv sampled over the burn.

use super::page::{Page, Table};
use super::read::{self, Csv};
use super::text::num;
use super::HtmlError;
use serde_json::Value;
use std::path::Path;

/// Rows of engine.csv shown (evenly spaced over the firing).
const SAMPLED_ROWS: usize = 25;

/// Known fields of summary.json: key, label, scale to the unit of the label.
const FIELDS: &[(&str, &str, f64)] = &[
    (
        "designation",
        "Designation (impulse class and mean thrust)",
        1.0,
    ),
    ("total_impulse_ns", "Total impulse (N s)", 1.0),
    ("peak_thrust_n", "Peak thrust (N)", 1.0),
    ("mean_thrust_n", "Mean thrust (N)", 1.0),
    ("burn_time_s", "Burn time (s)", 1.0),
    ("burn_end", "End of the burn", 1.0),
    ("isp_s", "Specific impulse (s)", 1.0),
    (
        "peak_chamber_pressure_pa",
        "Peak chamber pressure (bar)",
        1e-5,
    ),
    (
        "initial_tank_pressure_pa",
        "Initial tank pressure (bar)",
        1e-5,
    ),
    (
        "liquid_depletion_time_s",
        "Liquid oxidizer gone at (s)",
        1.0,
    ),
    (
        "tank_pressure_at_liquid_depletion_pa",
        "Tank pressure when the liquid is gone (bar)",
        1e-5,
    ),
    ("oxidizer_used_kg", "Oxidizer used (kg)", 1.0),
    ("fuel_used_kg", "Fuel used (kg)", 1.0),
    ("mean_of_ratio", "Mean oxidizer-to-fuel ratio", 1.0),
    ("oxidizer", "Oxidizer", 1.0),
    ("fuel", "Fuel", 1.0),
    ("injector_model", "Injector model", 1.0),
    ("step_s", "Time step (s)", 1.0),
];

pub fn build(dir: &Path, page: &mut Page) -> Result<(), HtmlError> {
    let path = dir.join("summary.json");
    let s = read::json(&path, "the summary.json of apogee engine")?;
    read::require_number(
        &s,
        "/total_impulse_ns",
        &path,
        "the total impulse in newton seconds, as apogee engine writes it",
    )?;
    page.title = read::string(&s, "/engine").unwrap_or_else(|| "Engine".into());
    super::push_version(page, &s, "summary.json");
    page.inputs.push(("Engine".into(), page.title.clone()));
    page.inputs.push((
        "Engine file".into(),
        read::string(&s, "/engine_file")
            .unwrap_or_else(|| "not recorded by apogee engine (see the engine name above)".into()),
    ));
    page.inputs
        .push(("Seed".into(), "none (a deterministic firing)".into()));

    let mut rows = vec![];
    for (key, label, scale) in FIELDS {
        if let Some(v) = s.get(*key) {
            let text = match v.as_f64() {
                Some(x) => num(x * scale),
                None => read::display(v),
            };
            rows.push((label.to_string(), text));
        }
    }
    page.summary.push(Table::pairs("Key figures", rows));

    if let Some(w) = s.get("warnings").and_then(Value::as_array) {
        for x in w {
            page.notes.push(format!("Warning: {}", read::display(x)));
        }
    }
    // Every other field, so that nothing summary.json holds is left out.
    let mut other = vec![];
    for (k, v) in s.as_object().into_iter().flatten() {
        let known = FIELDS.iter().any(|f| f.0 == k)
            || ["engine", "warnings", "version", "apogee_version"].contains(&k.as_str());
        if !known {
            read::flatten(k, v, &mut other);
        }
    }
    let mut all = vec![];
    read::flatten("", &s, &mut all);
    page.tables.push(Table {
        note: Some("Every field of summary.json as written (SI units).".into()),
        ..Table::pairs("Engine summary (summary.json)", all)
    });
    if !other.is_empty() {
        page.summary.push(Table::pairs("Other figures", other));
    }

    let csv_path = dir.join("engine.csv");
    let full = Csv::read_all(&csv_path)?;
    let n = full.rows.len();
    let picked: Vec<Vec<String>> = if n == 0 {
        vec![]
    } else {
        let k = SAMPLED_ROWS.min(n);
        let mut idx: Vec<usize> = (0..k)
            .map(|i| if k == 1 { 0 } else { i * (n - 1) / (k - 1) })
            .collect();
        idx.dedup();
        let shown = Csv {
            header: full.header.clone(),
            rows: idx.iter().map(|&i| full.rows[i].clone()).collect(),
            total_rows: n,
        };
        shown.display_rows()
    };
    page.tables.push(Table {
        title: format!("engine.csv, {} of its {n} time steps", picked.len()),
        note: Some(
            "Evenly spaced over the firing; every step is in engine.csv beside this report.".into(),
        ),
        header: full.header.clone(),
        rows: picked,
        folded: true,
        class: "",
    });

    super::embed_plots(dir, page, &["thrust.svg", "pressures.svg"], |_| None)?;
    super::list_files(dir, page, &["engine.csv", "summary.json"]);
    Ok(())
}
