//! `apogee checkcase`: one of NASA's 6-DOF check-cases, its time history and its verdict against the NASA tools.

use anyhow::{Context, Result};
use std::path::PathBuf;

pub fn checkcase(case: u32, out: PathBuf, reference: Option<PathBuf>) -> Result<()> {
    use apogee_flight::checkcase::{
        compare, judge_case, nasa_reference, run_case, run_two_stage, NASA_COLUMNS,
    };
    // The one rule for the reference folder, from the current directory, unless --reference names it.
    let location = match reference {
        Some(dir) => apogee_reference::Location::FromVariable(dir),
        None => apogee_reference::locate(&std::env::current_dir()?),
    };
    let nesc = location.dir().filter(|d| d.join("nesc").is_dir());
    let run = if case == 17 {
        // Case 17's vehicle is defined by the DAVE-ML models in the reference folder.
        let Some(dir) = nesc else {
            anyhow::bail!(
                "case 17 needs the DAVE-ML models nesc/models/twostage_*.dml of the reference folder ({}); give \
                 --reference or set {}",
                location.describe(),
                apogee_reference::VAR
            );
        };
        run_two_stage(dir)?
    } else {
        run_case(case)?
    };
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let path = out.join(format!("checkcase_{case:02}.csv"));
    let mut rows = vec![std::iter::once("time_s".to_string())
        .chain(NASA_COLUMNS.iter().map(|c| c.to_string()))
        .collect::<Vec<_>>()];
    for s in &run.samples {
        rows.push(
            std::iter::once(format!("{:.3}", s.t))
                .chain(
                    NASA_COLUMNS
                        .iter()
                        .map(|c| format!("{:.12e}", s.nasa(c).unwrap_or(f64::NAN))),
                )
                .collect(),
        );
    }
    apogee_report::write_csv_rows(&path, &rows)?;
    println!(
        "NASA check-case {case}: {} samples, wrote {}",
        run.samples.len(),
        path.display()
    );
    let Some(reference) = nesc else {
        println!(
            "no NASA reference trajectories (nesc/) in the reference folder ({}); give --reference or set {}: \
             comparison not made",
            location.describe(),
            apogee_reference::VAR
        );
        return Ok(());
    };
    let refs = nasa_reference(case, reference)?;
    let verdicts = judge_case(case, &compare(&run, &refs));
    let cmp_path = out.join(format!("checkcase_{case:02}_comparison.csv"));
    let mut rows = vec![[
        "column",
        "tools",
        "max_abs_diff_vs_nasa_mean",
        "max_spread_among_nasa",
        "allowed_vs_nasa_mean",
        "closest_tool",
        "max_abs_diff_vs_closest",
        "allowed_vs_closest",
        "verdict",
    ]
    .map(String::from)
    .to_vec()];
    let verdict_word = |ok: bool| if ok { "pass" } else { "FAIL" };
    for v in &verdicts {
        let d = &v.diff;
        rows.push(vec![
            d.column.clone(),
            d.tools.to_string(),
            format!("{:e}", d.max_abs_diff_vs_mean),
            format!("{:e}", d.max_spread_among_nasa),
            format!("{:e}", v.allowed_vs_mean),
            d.best_tool.clone(),
            format!("{:e}", d.max_abs_diff_vs_best_tool),
            format!("{:e}", v.allowed_vs_closest),
            verdict_word(v.passes()).to_string(),
        ]);
    }
    apogee_report::write_csv_rows(&cmp_path, &rows)?;
    let width = verdicts
        .iter()
        .map(|v| v.diff.column.len())
        .max()
        .unwrap_or(6)
        .max(6);
    println!(
        "{:<width$}  {:>5}  {:>12}  {:>12}  {:>8}  {:>12}  {:>12}  verdict",
        "column", "tools", "|apogee-mean|", "allowed", "closest", "|apogee-it|", "allowed"
    );
    for v in &verdicts {
        let d = &v.diff;
        println!(
            "{:<width$}  {:>5}  {:>12.4e}  {:>12.4e}  {:>8}  {:>12.4e}  {:>12.4e}  {}",
            d.column,
            d.tools,
            d.max_abs_diff_vs_mean,
            v.allowed_vs_mean,
            d.best_tool,
            d.max_abs_diff_vs_best_tool,
            v.allowed_vs_closest,
            verdict_word(v.passes())
        );
    }
    println!("wrote {}", cmp_path.display());
    let failed: Vec<&str> = verdicts
        .iter()
        .filter(|v| !v.passes())
        .map(|v| v.diff.column.as_str())
        .collect();
    if failed.is_empty() && case == 17 {
        println!(
            "case 17: pass: all {} columns within the bounds held for case 17 (its one NASA tool's agreement \
             achieved plus 25%: a regression bound, see docs/validation.md)",
            verdicts.len()
        );
        Ok(())
    } else if failed.is_empty() {
        println!(
            "case {case}: pass: all {} columns within the NASA tools' spread (or its floor) and within the floor of \
             one tool",
            verdicts.len()
        );
        Ok(())
    } else {
        anyhow::bail!(
            "case {case}: FAIL in {} of {} columns: {}",
            failed.len(),
            verdicts.len(),
            failed.join(", ")
        )
    }
}
