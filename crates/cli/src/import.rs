//! `apogee import`: an OpenRocket design as a mission file.

use anyhow::{Context, Result};
use std::path::PathBuf;

pub fn import(
    design: PathBuf,
    out: PathBuf,
    motors: Option<PathBuf>,
    config: Option<String>,
) -> Result<()> {
    if let Some(dir) = &motors {
        anyhow::ensure!(
            dir.is_dir(),
            "--motors {}: not a folder; expected a folder of .eng/.rse thrust curves",
            dir.display()
        );
    }
    let options = apogee_mission::ork::ImportOptions {
        motors_dir: motors,
        config,
    };
    let imported = apogee_mission::ork::import_ork_with(&design, &options)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let mut text = String::new();
    if !imported.notes.is_empty() {
        text.push_str("# Import notes: what was not carried over exactly\n");
        for n in &imported.notes {
            text.push_str(&format!("#  - {}\n", n.replace('\n', " ")));
        }
        text.push('\n');
    }
    text.push_str(&imported.mission_toml);
    apogee_report::write_atomically(&out, text.as_bytes())?;
    println!("wrote {}", out.display());
    if let Some(or) = &imported.openrocket {
        println!(
            "OpenRocket's stored result of {:?}: apogee {:.1} m at {:.2} s, max speed {:.1} m/s, flight {:.1} s",
            or.simulation, or.max_altitude_m, or.time_to_apogee_s, or.max_velocity_mps, or.flight_time_s
        );
        for b in &or.bodies {
            println!(
                "  and of its body {:?}: highest {:.1} m, on the ground at {:.2} s",
                b.name, b.max_altitude_m, b.ground_hit_time_s
            );
        }
    }
    if !imported.notes.is_empty() {
        println!("not carried over exactly (also written at the top of the mission file):");
        for n in &imported.notes {
            println!("  - {n}");
        }
    }
    Ok(())
}
