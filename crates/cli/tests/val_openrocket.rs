//! Validation against OpenRocket 24.12's own results: its 17 example designs, each imported as a new user would
//! (`apogee import X.ork --motors library/motors`), flown with no edits, and compared with the result OpenRocket
//! stored in the design for the simulation the import reproduces (`<flightdata>`, and each spent stage's data
//! branch).
//!
//! Reference: `library/openrocket/examples/*.ork` and `library/motors/` of the reference folder (README there).
//! Aim (set for the importer): mean apogee error at most 2 %, each design within 5 %. The bounds below are the
//! errors measured (`cargo test -p apogee --test val_openrocket -- --nocapture` prints the table, copied into
//! docs/validation.md) plus one percentage point, so that a regression fails; where the aim is missed the
//! reason is given beside the design.

mod common;

use std::path::PathBuf;

/// A design, the apogee error measured against OpenRocket's stored result (%, signed), and why it differs.
struct Case {
    file: &'static str,
    measured_percent: f64,
    why: &'static str,
}

const CASES: &[Case] = &[
    Case { file: "3D printable nose cone and fins.ork", measured_percent: -0.7, why: "drag estimate (rough and unfinished finishes)" },
    Case { file: "A simple model rocket.ork", measured_percent: -2.3, why: "drag estimate" },
    Case { file: "ARC payload rocket.ork", measured_percent: -0.1, why: "" },
    Case { file: "Airstart timing.ork", measured_percent: 1.8, why: "drag estimate" },
    Case { file: "Base drag hack (short-wide).ork", measured_percent: 0.0, why: "" },
    Case { file: "Chute release.ork", measured_percent: -1.4, why: "" },
    Case { file: "Clustered motors.ork", measured_percent: -2.7, why: "drag estimate" },
    Case { file: "Deployable payload.ork", measured_percent: -1.5, why: "the payload stage has no motor: flown as one body" },
    Case { file: "Dual parachute deployment.ork", measured_percent: -1.4, why: "" },
    Case { file: "Parallel booster staging.ork", measured_percent: -0.9, why: "the default configuration gives the boosters no motor: they stay on, adding their mass and drag" },
    Case { file: "Pods--airframes and winglets.ork", measured_percent: -0.8, why: "a winged glider shape with pods of one or two fins at odd roll angles: flown axially symmetric" },
    Case { file: "Pods--powered with recovery deployment.ork", measured_percent: -0.7, why: "a booster-only configuration with powered single pods at 120 degrees: flown axially symmetric" },
    Case { file: "Simulation extensions.ork", measured_percent: -0.3, why: "" },
    Case { file: "Simulation scripting.ork", measured_percent: -0.4, why: "" },
    Case { file: "Three stage low power rocket.ork", measured_percent: -3.6, why: "drag estimate of the small stages" },
    Case { file: "Tube fin rocket.ork", measured_percent: -0.2, why: "" },
    Case { file: "Two stage high power rocket.ork", measured_percent: -2.0, why: "" },
];

/// One design flown: (apogee, time to apogee, max speed, flight time) by apogee and by OpenRocket, and the
/// spent stages' (name, highest, landing time) by apogee and by OpenRocket.
struct Result {
    ours: [f64; 4],
    theirs: [f64; 4],
    simulation: String,
    bodies: Vec<(String, f64, f64, f64, f64)>,
}

fn fly(file: &str, tag: usize) -> Result {
    let reference = common::reference_dir();
    let ork = reference.join("library/openrocket/examples").join(file);
    let options = apogee_mission::ork::ImportOptions {
        motors_dir: Some(reference.join("library/motors")),
        config: None,
    };
    let imported = apogee_mission::ork::import_ork_with(&ork, &options)
        .unwrap_or_else(|e| panic!("{file}: {e}"));
    let dir: PathBuf =
        std::env::temp_dir().join(format!("apogee-val-or-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mission = dir.join("mission.toml");
    std::fs::write(&mission, &imported.mission_toml).unwrap();
    let f = common::fly(&mission);
    let or = imported
        .openrocket
        .unwrap_or_else(|| panic!("{file}: no stored OpenRocket result"));
    let s = &f.summary;
    // apogee lists the spent stages in the order they separate (the bottom one first), OpenRocket its data
    // branches in the stages' order (top down).
    let bodies = s
        .bodies
        .iter()
        .rev()
        .zip(&or.bodies)
        .map(|(b, o)| {
            (
                b.name.clone(),
                b.apogee.altitude_agl_m,
                o.max_altitude_m,
                b.landing.time_s,
                o.ground_hit_time_s,
            )
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    Result {
        ours: [
            s.apogee.altitude_agl_m,
            s.apogee.time_s,
            s.max.speed_mps,
            s.landing.time_s,
        ],
        theirs: [
            or.max_altitude_m,
            or.time_to_apogee_s,
            or.max_velocity_mps,
            or.flight_time_s,
        ],
        simulation: or.simulation,
        bodies,
    }
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_openrocket_examples() {
    let dir = common::reference_dir().join("library/openrocket/examples");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ork"))
        .collect();
    on_disk.sort();
    let listed: Vec<&str> = CASES.iter().map(|c| c.file).collect();
    assert_eq!(
        on_disk,
        listed,
        "the cases are the 17 designs of {}",
        dir.display()
    );

    println!("| design | simulation | apogee m (OpenRocket) | error | time to apogee s | max speed m/s | flight time s | spent stages: highest m, landing s (OpenRocket) |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut errors = Vec::new();
    let mut failures = Vec::new();
    for (i, c) in CASES.iter().enumerate() {
        let r = fly(c.file, i);
        let err = 100.0 * (r.ours[0] - r.theirs[0]) / r.theirs[0];
        errors.push(err);
        let bodies: Vec<String> = r
            .bodies
            .iter()
            .map(|b| format!("{}: {:.0} ({:.0}), {:.1} ({:.1})", b.0, b.1, b.2, b.3, b.4))
            .collect();
        println!(
            "| {} | {} | {:.1} ({:.1}) | {:+.1} % | {:.2} ({:.2}) | {:.1} ({:.1}) | {:.1} ({:.1}) | {} |",
            c.file.trim_end_matches(".ork"),
            r.simulation,
            r.ours[0],
            r.theirs[0],
            err,
            r.ours[1],
            r.theirs[1],
            r.ours[2],
            r.theirs[2],
            r.ours[3],
            r.theirs[3],
            bodies.join("; ")
        );
        // Measured plus one point, in either direction: a change of the importer or the physics that moves a
        // design's apogee by more than 1 % of OpenRocket's fails here, better or worse, until the table is
        // measured again.
        if (err - c.measured_percent).abs() > 1.0 {
            failures.push(format!(
                "{}: {err:+.2} % against OpenRocket, measured {:+.1} % ({})",
                c.file, c.measured_percent, c.why
            ));
        }
    }
    let mean = errors.iter().map(|e| e.abs()).sum::<f64>() / errors.len() as f64;
    let within5 = errors.iter().filter(|e| e.abs() <= 5.0).count();
    println!(
        "\nmean |apogee error| {mean:.1} % (aim 2 %: {}); {within5} of {} within 5 % (aim: all)",
        if mean <= 2.0 { "met" } else { "missed" },
        errors.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Parallel boosters flown and separated, against OpenRocket: the Parallel booster staging design in the
/// configuration of its "Simulation 1", whose two E12 boosters burn with the core's I115 and leave at their
/// ejection charge (burnout, a 0 s delay). Reference: that simulation's stored flight data (the sustainer's
/// `maxaltitude`, and the booster set's data branch: its `stageseparation` event and highest point).
/// Tolerances: the sustainer's apogee within 1 point of the error measured here (-1.3 %; aim 2 %: met); the
/// separation within 0.01 s of OpenRocket's (both at the boosters' burnout, 2.44 s). The spent boosters' own
/// flight is reported, not held to OpenRocket's: OpenRocket flies them tumbling (its tumble model from 0.1 s
/// after the separation, highest point 344 m), apogee as point masses with their estimated axial drag, which
/// coast far higher (488 m); a tumbling descent is the work of docs/mission-file.md's "not yet" list. Bound:
/// the measured 488 m within 5 %.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_openrocket_parallel_boosters_separating() {
    let reference = common::reference_dir();
    let ork = reference.join("library/openrocket/examples/Parallel booster staging.ork");
    let options = apogee_mission::ork::ImportOptions {
        motors_dir: Some(reference.join("library/motors")),
        config: Some("Simulation 1".into()),
    };
    let imported = apogee_mission::ork::import_ork_with(&ork, &options).unwrap();
    let dir = std::env::temp_dir().join(format!("apogee-val-or-boosters-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mission = dir.join("mission.toml");
    std::fs::write(&mission, &imported.mission_toml).unwrap();
    let f = common::fly(&mission);
    let _ = std::fs::remove_dir_all(&dir);
    let or = imported.openrocket.unwrap();
    assert_eq!(or.simulation, "Simulation 1");
    let err = 100.0 * (f.summary.apogee.altitude_agl_m - or.max_altitude_m) / or.max_altitude_m;
    let booster = or.bodies.iter().find(|b| b.name == "Booster Set").unwrap();
    let separation = f.event("booster_set_separation").unwrap().time_s;
    println!(
        "apogee {:.1} m ({:.1}): {err:+.1} %; separation {separation:.3} s ({:.3}); boosters: {} bodies, highest {:.0} m ({:.0}), landed {:.1} s ({:.1})",
        f.summary.apogee.altitude_agl_m,
        or.max_altitude_m,
        booster.separation_time_s,
        f.bodies.len(),
        f.bodies[0].summary.apogee.altitude_agl_m,
        booster.max_altitude_m,
        f.bodies[0].summary.landing.time_s,
        booster.ground_hit_time_s
    );
    assert!((err - -1.3).abs() <= 1.0, "{err:+.2} %, measured -1.3 %");
    assert!((separation - booster.separation_time_s).abs() <= 0.01);
    assert_eq!(f.bodies.len(), 2);
    let highest = f.bodies[0].summary.apogee.altitude_agl_m;
    assert!((highest - 488.0).abs() <= 0.05 * 488.0, "{highest} m");
}
