//! `apogee report DIR`: one self-contained HTML file for an output folder.

use anyhow::Result;
use std::path::PathBuf;

pub fn run(dir: PathBuf, out: Option<PathBuf>) -> Result<()> {
    let out = out.unwrap_or_else(|| dir.join("report.html"));
    let w = apogee_report::html::write_report(&dir, &out)?;
    println!(
        "{} ({} plots, {:.1} MB, no network needed)",
        w.kind.describe(),
        w.plots,
        w.bytes as f64 / 1e6
    );
    println!("wrote {}", w.path.display());
    Ok(())
}
