//! The example OpenRocket design, `examples/first-flight/first-flight.ork` (the rocket of
//! `examples/first-flight/mission.toml`), imported as the README says, then flown and compared with the
//! example mission's own flight. Needs no reference data.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn apogee() -> Command {
    Command::new(env!("CARGO_BIN_EXE_apogee"))
}

/// Runs the command from the repository root; panics with its stderr if it fails; returns its stdout.
fn run(cmd: &mut Command) -> String {
    let out = cmd.current_dir(common::repo_root()).output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Flies a mission into `out` and returns summary.json's apogee above the pad, m.
fn apogee_agl(mission: &Path, out: &Path) -> f64 {
    run(apogee().arg("fly").arg(mission).arg("--out").arg(out));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    summary["apogee"]["altitude_agl_m"].as_f64().unwrap()
}

/// `apogee import examples/first-flight/first-flight.ork --out <fresh temp folder>/mission.toml`, then the
/// thrust curve the import notes ask for, copied beside the mission file. Returns the folder and the mission.
fn import(tag: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("apogee-import-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mission = dir.join("mission.toml");
    let stdout = run(apogee()
        .args(["import", "examples/first-flight/first-flight.ork", "--out"])
        .arg(&mission));
    assert!(
        stdout.contains("wrote") && stdout.contains("not carried over exactly"),
        "{stdout}"
    );
    std::fs::copy(
        common::repo_root().join("examples/first-flight/EXAMPLE-J400.eng"),
        dir.join("EXAMPLE-J400.eng"),
    )
    .unwrap();
    (dir, mission)
}

#[test]
fn imported_example_design_flies_like_the_example_mission() {
    let (dir, mission) = import("as-is");
    let text = std::fs::read_to_string(&mission).unwrap();
    // The mission file opens with its import notes, among them the thrust curve to supply.
    assert!(
        text.starts_with("# Import notes: what was not carried over exactly\n"),
        "{text}"
    );
    assert!(
        text.lines()
            .any(|l| l.starts_with("#  - motor:") && l.contains("\"EXAMPLE-J400.eng\"")),
        "{text}"
    );
    // What the .ork carries over exactly: mission.toml's airframe mass and centre of mass, its rail buttons
    // (30 and 46 in, named in the rail's note: OpenRocket guides the rocket along its rod's whole length, so the
    // buttons are written at the nozzle exit), its parachutes' C_D S, the motor's place and its thrust-curve
    // file; drag is estimated.
    assert!(
        text.contains("rail buttons are at 0.762, 1.1684 m"),
        "{text}"
    );
    for line in [
        "mass = 2.35",
        "center_of_mass = 0.8382",
        "buttons = [1.3716, 1.3716]",
        "cd_s = \"0.35 m^2\"",
        "cd_s = \"2.6 m^2\"",
        "file = \"EXAMPLE-J400.eng\"",
        "position = 1.3716",
        "estimate = true",
    ] {
        assert!(
            text.lines().any(|l| l.starts_with(line)),
            "no `{line}` in\n{text}"
        );
    }

    let imported = apogee_agl(&mission, &dir.join("out"));
    let example = apogee_agl(
        Path::new("examples/first-flight/mission.toml"),
        &dir.join("example-out"),
    );
    // Measured: the example mission 1979.9 m, the imported design 1774.4 m AGL, -205.5 m (-10.4 %). They differ
    // where the .ork cannot say what mission.toml says, or the importer reads it otherwise:
    // - drag: the example gives C_D 0.48 power off, 0.42 on; the import estimates it from the geometry (C_D
    //   about 0.60, the same power on without a nozzle exit): -273 m (the example flown with
    //   `estimate = true` reaches 1706.7 m, -13.8 %);
    // - the motor casing: a placeholder of 1 g instead of the 0.41 kg of EXAMPLE-J400.eng (total less
    //   propellant): +93 m (+4.7 %);
    // - no nozzle exit diameter, so no ambient-pressure thrust correction at the 1402 m pad: about -30 m.
    // Geometry, masses, inertias, rail, buttons and the wind (270 deg, read from the .ork's radians) together
    // move it by less than 1 m. The tolerance is the 10.4 % measured plus 1.1 points (22 m). Taking the casing's
    // mass from the thrust curve would bring it to about -15 %, the drag estimate's own difference, and the
    // tolerance with it.
    let rel = (imported - example) / example;
    assert!(
        rel.abs() <= 0.115,
        "imported apogee {imported:.1} m vs the example's {example:.1} m: {:+.2} %",
        100.0 * rel
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn imported_example_with_its_placeholders_filled_matches_the_example_flight() {
    // The import completed as its notes ask (the casing's mass, centre and inertias, here mission.toml's) and
    // flown on the example's drag curve instead of the estimate: what remains is the import of the airframe.
    let (dir, mission) = import("filled");
    let text = std::fs::read_to_string(&mission).unwrap();
    let filled = [
        ("dry_mass", "\"0.41 kg\""),
        ("dry_center_from_nozzle", "\"7 in\""),
        ("dry_inertia_axial", "\"0.0001 kg m^2\""),
        ("dry_inertia_transverse", "\"0.004 kg m^2\""),
    ];
    let mut lines: Vec<String> = Vec::new();
    let mut in_drag = false;
    for line in text.lines() {
        if line.starts_with('[') {
            in_drag = line.starts_with("[rocket.drag");
            if line.starts_with("[rocket.drag]") {
                lines.extend(
                    ["[rocket.drag]", "power_off = 0.48", "power_on = 0.42", ""].map(String::from),
                );
            }
        }
        if in_drag {
            continue;
        }
        lines.push(
            match filled
                .iter()
                .find(|(key, _)| line.starts_with(&format!("{key} =")))
            {
                Some((key, value)) => format!("{key} = {value}"),
                None => line.to_string(),
            },
        );
    }
    std::fs::write(&mission, lines.join("\n") + "\n").unwrap();
    assert!(!std::fs::read_to_string(&mission)
        .unwrap()
        .contains("0.001 kg"));

    let imported = apogee_agl(&mission, &dir.join("out"));
    let example = apogee_agl(
        Path::new("examples/first-flight/mission.toml"),
        &dir.join("example-out"),
    );
    // Measured: 1947.0 m against 1979.9 m, -32.9 m (-1.7 %): the .ork has no nozzle exit diameter, so the
    // thrust is not corrected for the ambient pressure at the pad (-33 m); the airframe itself (geometry,
    // 2.35 kg at 33 in, estimated inertias, rail, buttons, parachutes, wind) accounts for +0.3 m. Tolerance: the
    // 1.7 % measured plus 0.3 points (6 m).
    let rel = (imported - example) / example;
    assert!(
        rel.abs() <= 0.02,
        "completed import {imported:.1} m vs the example's {example:.1} m: {:+.2} %",
        100.0 * rel
    );
    let _ = std::fs::remove_dir_all(&dir);
}
