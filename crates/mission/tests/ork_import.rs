//! Import of OpenRocket designs: the reference .ork files import, give mission files that parse and build, and
//! the Valetudo design's key dimensions match its flight record.

use std::path::{Path, PathBuf};

use apogee_mission::ork::{import_ork, motor_file_name, OrkImport};
use apogee_mission::spec::NoseShapeSpec;
use apogee_mission::MissionSpec;

/// The `[motor] file` the import wrote (placeholder thrust-curve name).
fn motor_file(text: &str) -> String {
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("file = "))
        .expect("a [motor] file line");
    line.split('"')
        .nth(1)
        .expect("a quoted file name")
        .to_string()
}

/// Imports `ork`, writes the mission into a fresh folder beside a placeholder thrust curve (the example J
/// motor copied under the expected name), and parses and builds it.
fn import_and_parse(ork: &Path) -> (OrkImport, MissionSpec) {
    let imp = import_ork(ork).unwrap_or_else(|e| panic!("{}: {e}", ork.display()));
    let stem = ork.file_stem().and_then(|s| s.to_str()).unwrap_or("ork");
    let dir = std::env::temp_dir().join(format!("apogee-ork-import-{}-{stem}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let eng = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/first-flight/EXAMPLE-J400.eng"
    );
    std::fs::copy(eng, dir.join(motor_file(&imp.mission_toml))).expect("placeholder motor");
    let path = dir.join("mission.toml");
    std::fs::write(&path, &imp.mission_toml).expect("write mission");
    let spec =
        MissionSpec::from_str(&imp.mission_toml, &path, "0".repeat(64)).unwrap_or_else(|e| {
            panic!(
                "{}: imported mission does not parse: {e}\n{}",
                ork.display(),
                imp.mission_toml
            )
        });
    apogee_mission::build(&spec).unwrap_or_else(|e| {
        panic!(
            "{}: imported mission does not build: {e}\n{}",
            ork.display(),
            imp.mission_toml
        )
    });
    println!("--- {} ---\n{}", ork.display(), imp.mission_toml);
    for n in &imp.notes {
        println!("note: {n}");
    }
    let _ = std::fs::remove_dir_all(&dir);
    (imp, spec)
}

/// Valetudo (Projeto Jupiter, LASC 2019): flight.json beside the .ork records the design's dimensions as read by
/// RocketPy from the same .ork. Tolerance 1 mm: flight.json rounds to the millimetre (nose 0.274 vs 0.274169).
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_valetudo_dimensions_match_flight_record() {
    let dir = apogee_reference::for_tests().join("flights/valetudo_2019");
    let (imp, spec) = import_and_parse(&dir.join("Valetudo_FINAL.ork"));
    let json = std::fs::read_to_string(dir.join("flight.json")).expect("flight.json");
    let rec: serde_json::Value = serde_json::from_str(&json).expect("flight.json is JSON");
    let r = &rec["rocket"];
    let g = |v: &serde_json::Value| v.as_f64().expect("a number");
    let close = |name: &str, got: f64, want: f64| {
        assert!(
            (got - want).abs() <= 1e-3,
            "{name}: imported {got}, flight.json {want}"
        )
    };
    close(
        "radius",
        spec.rocket.nose.diameter_m / 2.0,
        g(&r["radius_m"]),
    );
    close(
        "nose length",
        spec.rocket.nose.length_m,
        g(&r["nose"]["length_m"]),
    );
    assert_eq!(
        spec.rocket.nose.shape,
        NoseShapeSpec::VonKarman,
        ".ork: Haack shape parameter 0"
    );
    assert_eq!(spec.rocket.fins.len(), 1);
    let fins = &spec.rocket.fins[0];
    assert_eq!(fins.count as f64, g(&r["fins"]["n"]));
    close("root chord", fins.root_chord_m, g(&r["fins"]["root_m"]));
    close("tip chord", fins.tip_chord_m, g(&r["fins"]["tip_m"]));
    close("span", fins.span_m, g(&r["fins"]["span_m"]));
    close(
        "sweep",
        fins.sweep_length_m,
        g(&r["fins"]["sweep_len_m_ork"]),
    );
    close(
        "thickness",
        fins.thickness_m,
        g(&r["fins"]["thickness_m_ork"]),
    );
    for t in &spec.rocket.body_tubes {
        close("tube radius", t.diameter_m / 2.0, g(&r["radius_m"]));
    }
    // The airframe's length in the .ork (flight.json: length_ork_m), 1 mm.
    let end = spec
        .rocket
        .body_tubes
        .iter()
        .map(|t| t.position_m + t.length_m)
        .fold(0.0, f64::max);
    close("airframe length", end, g(&r["length_ork_m"]));
    // The .ork's launch conditions (its simulation) against flight.json's site and rail.
    close(
        "rail length",
        spec.rail.length_m,
        g(&rec["rail"]["length_m"]),
    );
    assert!((spec.rail.elevation_deg - g(&rec["rail"]["inclination_deg"])).abs() < 1e-6);
    assert!((spec.rail.azimuth_deg - g(&rec["rail"]["heading_deg"])).abs() < 1e-6);
    assert!((spec.site.elevation_m - g(&rec["site"]["elev_m"])).abs() < 1e-6);
    // The drogue: flight.json's cd_s 0.4537 m^2 = 0.975 x pi/4 x 0.77^2 (the .ork's cd and diameter), 0.1 %.
    assert_eq!(spec.parachutes.len(), 1);
    let want = g(&rec["parachutes"][0]["cd_s_m2"]);
    assert!(
        (spec.parachutes[0].cd_s_m2 - want).abs() / want < 1e-3,
        "drogue cd_s {}",
        spec.parachutes[0].cd_s_m2
    );
    // Mass: the overrides sum to 0.362 + 1.122 + 2.06 + 1.022 + 3.242 kg plus the 0.414 kg mass component, the
    // drogue and the lugs; flight.json's RocketPy mass (8.257 kg) was taken from the same .ork. 2 %.
    let m = spec.rocket.mass_kg;
    assert!(
        (m - g(&r["dry_mass_no_motor_kg"])).abs() / g(&r["dry_mass_no_motor_kg"]) < 0.02,
        "mass {m}"
    );
    assert_eq!(motor_file(&imp.mission_toml), motor_file_name("KERON"));
    assert!(
        imp.notes.iter().any(|n| n.contains("KERON")),
        "the motor placeholder is noted"
    );
}

/// The three PSAS designs (OpenRocket 15.03 files) import and give missions that parse and build.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_psas_designs_import() {
    let dir = apogee_reference::for_tests().join("library/openrocket");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("library/openrocket")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ork"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 3, "three .ork files in {}", dir.display());
    for f in files {
        let (imp, spec) = import_and_parse(&f);
        assert!(
            spec.rocket.mass_kg > 1.0,
            "{}: mass {}",
            f.display(),
            spec.rocket.mass_kg
        );
        assert!(!spec.rocket.fins.is_empty());
        assert!(!spec.parachutes.is_empty());
        assert!(imp.notes.iter().any(|n| n.contains("placeholder")));
        // OpenRocket guides a rocket along its rod's whole length: both buttons at the nozzle exit.
        assert!(spec.motor.position_m > 0.0);
        assert_eq!(spec.rail.buttons_m, [spec.motor.position_m; 2]);
    }
}

/// A plain-XML .ork (not zipped) imports the same as the zipped one.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn plain_xml_imports_like_zip() {
    let ork = apogee_reference::for_tests().join("library/openrocket/psas_l12_2015_LV2.3.ork");
    let zipped = import_ork(&ork).expect("zipped import");
    let bytes = std::fs::read(&ork).expect("read");
    let mut z = zip_entry(&bytes);
    let dir = std::env::temp_dir().join(format!("apogee-ork-plain-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let plain = dir.join("plain.ork");
    std::fs::write(&plain, z.as_bytes()).expect("write");
    let p = import_ork(&plain).expect("plain import");
    z.clear();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(
        p.mission_toml.lines().skip(1).collect::<Vec<_>>(),
        zipped.mission_toml.lines().skip(1).collect::<Vec<_>>()
    );
}

fn zip_entry(bytes: &[u8]) -> String {
    use std::io::Read;
    let mut a = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
    let mut s = String::new();
    a.by_name("rocket.ork")
        .expect("rocket.ork")
        .read_to_string(&mut s)
        .expect("utf-8");
    s
}

#[test]
fn errors_name_the_file() {
    let dir = std::env::temp_dir().join(format!("apogee-ork-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let bad = dir.join("bad.ork");
    std::fs::write(&bad, "<notopenrocket/>").expect("write");
    let e = import_ork(&bad)
        .expect_err("not an OpenRocket document")
        .to_string();
    assert!(e.contains("bad.ork") && e.contains("openrocket"), "{e}");
    std::fs::write(&bad, "PK\u{3}\u{4}garbage").expect("write");
    assert!(import_ork(&bad).is_err());
    assert!(import_ork(&dir.join("missing.ork")).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}
