//! Tests of the report on small hand-made folders (the real outputs are tested end to end by the
//! command-line tests).

use super::*;
use std::path::PathBuf;

fn folder(tag: &str, files: &[(&str, &str)]) -> PathBuf {
    let d = std::env::temp_dir().join(format!("apogee-html-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    for (name, text) in files {
        std::fs::write(d.join(name), text).unwrap();
    }
    d
}

const FLY_SUMMARY: &str = r#"{"apogee_version": "0.1.0", "mission": "Test <rocket> & co",
  "mission_sha256": "abc123",
  "apogee": {"altitude_agl_m": 1979.94, "altitude_asl_m": 3382.0, "barometric_altitude_agl_m": 1978.4,
             "time_s": 18.9, "east_m": 137.3, "north_m": 0.0},
  "landing": {"distance_m": 859.2, "east_m": 859.2, "north_m": 0.04, "latitude_deg": 32.99, "longitude_deg": -106.97,
              "speed_mps": 5.76, "time_s": 197.8},
  "events": [{"name": "liftoff", "time_s": 0.002}, {"name": "apogee", "time_s": 18.9}]}"#;

const TRAJECTORY: &str =
    "time_s,phase,east_m,north_m,altitude_agl_m,speed_mps,mach,angle_of_attack_deg\n\
0,pad,0,0,0.4,0,0,94\n1,ascent,1,0,100,150,0.45,1.5\n2,ascent,3,0,300,200,0.6,0.5\n\
3,descent,10,0,200,20,0.06,\n";

const EVENTS: &str =
    "event,time_s,altitude_agl_m,east_m,north_m\nliftoff,0.002,0.4,0,0\napogee,2,300,3,0\n";

#[test]
fn a_folder_of_no_kind_is_refused_with_what_is_expected() {
    let d = folder("none", &[("notes.txt", "hello")]);
    let e = detect(&d).unwrap_err().to_string();
    assert!(e.contains("not an output folder"), "{e}");
    assert!(e.contains("notes.txt"), "{e}");
    for f in ["trajectory.csv", "run.json", "engine.csv", "sweep.json"] {
        assert!(e.contains(f), "{f} not named in: {e}");
    }
    let e = detect(&d.join("missing")).unwrap_err().to_string();
    assert!(e.contains("no such folder"), "{e}");
}

#[test]
fn a_partial_folder_names_the_missing_files() {
    let d = folder("partial", &[("run.json", "{}")]);
    let e = render(&d).unwrap_err().to_string();
    assert!(e.contains("apogee mc"), "{e}");
    assert!(e.contains("flights.csv, landing.json are missing"), "{e}");
}

#[test]
fn corrupt_or_wrong_json_names_the_file_and_what_was_expected() {
    let d = folder(
        "corrupt",
        &[
            ("summary.json", "{\"apogee\": "),
            ("trajectory.csv", TRAJECTORY),
            ("events.csv", EVENTS),
        ],
    );
    let e = render(&d).unwrap_err().to_string();
    assert!(
        e.contains("summary.json") && e.contains("not valid JSON"),
        "{e}"
    );

    std::fs::write(d.join("summary.json"), "[1, 2]").unwrap();
    let e = render(&d).unwrap_err().to_string();
    assert!(e.contains("not an object"), "{e}");

    std::fs::write(d.join("summary.json"), r#"{"landing": {}}"#).unwrap();
    let e = render(&d).unwrap_err().to_string();
    assert!(e.contains("apogee.altitude_agl_m is missing"), "{e}");
}

#[test]
fn kinds_are_told_apart() {
    let fly = folder(
        "kind-fly",
        &[
            ("summary.json", FLY_SUMMARY),
            ("trajectory.csv", TRAJECTORY),
            ("events.csv", EVENTS),
        ],
    );
    assert_eq!(detect(&fly).unwrap(), Kind::Fly);
    let engine = folder(
        "kind-engine",
        &[("summary.json", "{}"), ("engine.csv", "time_s\n0\n")],
    );
    assert_eq!(detect(&engine).unwrap(), Kind::Engine);
    let sweep = folder(
        "kind-sweep",
        &[
            ("sweep.json", "{}"),
            ("cells.csv", "case\n"),
            ("recommendations.csv", "case\n"),
        ],
    );
    assert_eq!(detect(&sweep).unwrap(), Kind::Sweep);
}

#[test]
fn fly_report_has_its_figures_events_and_plots() {
    let d = folder(
        "fly",
        &[
            ("summary.json", FLY_SUMMARY),
            ("trajectory.csv", TRAJECTORY),
            ("events.csv", EVENTS),
        ],
    );
    let html = render(&d).unwrap();
    // The mission name is escaped.
    assert!(html.contains("Test &lt;rocket&gt; &amp; co"));
    assert!(!html.contains("<rocket>"));
    assert!(html.contains("1979.9"), "apogee missing");
    assert!(html.contains("abc123"), "mission hash missing");
    assert!(html.contains("<td>liftoff</td>"), "events table missing");
    // Altitude, speed, Mach, angle of attack and the ground track.
    assert_eq!(html.matches("data:image/svg+xml;base64,").count(), 5);
    assert!(!html.contains("http://") && !html.contains("https://"));
    assert!(!html.contains("<script"));
}

#[test]
fn sweep_report_reads_its_csv_generically() {
    let d = folder(
        "sweep",
        &[
            (
                "sweep.json",
                r#"{"apogee_version": "9.9.9", "mission": "nowhere/mission.toml", "mission_name": "Windy",
                    "mission_sha256": "ff", "seed": 3, "flights_per_cell": 10, "cells": 2, "flights": 20,
                    "elapsed_s": 1.5, "objective": "least risk", "limits": {"elevation_deg": [80, 90]},
                    "zones": [{"name": "road", "kind": "keep_out"}], "target": null, "site": {"latitude_deg": 33},
                    "cases": [{"name": "calm", "heatmap": "heatmap_01.svg"}]}"#,
            ),
            (
                "cells.csv",
                "case,rail_elevation_deg,risk,new_column\ncalm,85,0.125,x\ncalm,88,0.25,y\n",
            ),
            (
                "recommendations.csv",
                "case,rail_elevation_deg,risk\ncalm,85,0.125\n",
            ),
            (
                "heatmap_01.svg",
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"/>",
            ),
            ("heatmap_01.png", "not really a png"),
        ],
    );
    let html = render(&d).unwrap();
    assert!(html.contains("<h1>Windy</h1>"));
    assert!(
        html.contains("9.9.9") && html.contains("least risk") && html.contains("road (keep_out)")
    );
    assert!(html.contains("<th>new_column</th>"));
    assert!(html.contains("Wind case calm"));
    // The PNG duplicating the SVG is left out.
    assert_eq!(html.matches("<img ").count(), 1);
    assert!(!html.contains("image/png"));
    assert!(
        html.contains("was not found"),
        "the unreadable mission file is said so"
    );
}

#[test]
fn mission_names_and_hash_check() {
    assert_eq!(
        mission_name("# c\nname = \"First flight\"\n[site]\nname = \"x\"\n"),
        Some("First flight".into())
    );
    assert_eq!(mission_name("[site]\nname = 'x'\n"), None);
    let d = folder("mission", &[("m.toml", "name = 'M'\n")]);
    let sha = sha256::sha256_hex(b"name = 'M'\n");
    let (f, name) = find_input_file(&d, "m.toml", Some(&sha)).unwrap();
    assert_eq!(name.as_deref(), Some("M"));
    assert!(f.check.contains("matches"), "{}", f.check);
    let (f, _) = find_input_file(&d, "m.toml", Some("00")).unwrap();
    assert!(f.check.starts_with("WARNING"), "{}", f.check);
}
