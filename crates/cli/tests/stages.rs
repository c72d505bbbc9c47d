//! Rockets of several stages: the example two-stage mission end to end, the conservation laws of a separation,
//! a stack that never separates against the same rocket written as one stage, and the mission errors.

mod common;

use apogee_flight::mass::MassPart;
use apogee_flight::separation::split;
use common::{repo_root, temp_mission};
use nalgebra::Vector3;
use std::process::Command;

fn example() -> std::path::PathBuf {
    repo_root().join("examples/two-stage/mission.toml")
}

fn example_text() -> String {
    std::fs::read_to_string(example()).unwrap()
}

/// The example with its motor paths pointing at the motor beside a temporary copy.
fn example_here() -> String {
    example_text().replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng")
}

#[test]
fn the_example_flies_both_bodies_to_the_ground() {
    let f = common::fly(&example());
    let names: Vec<&str> = f.events.iter().map(|e| e.name.as_str()).collect();
    for name in [
        "booster_ignition",
        "booster_burnout",
        "booster_separation",
        "ignition",
        "burnout",
        "apogee",
        "landing",
    ] {
        assert!(names.contains(&name), "no {name} in {names:?}");
    }
    let t = |name: &str| f.event(name).unwrap().time_s;
    // Separation 0.5 s after the booster's burnout, the sustainer's ignition 1 s after that.
    assert!((t("booster_separation") - t("booster_burnout") - 0.5).abs() < 1e-9);
    assert!((t("ignition") - t("booster_separation") - 1.0).abs() < 1e-9);
    assert_eq!(f.bodies.len(), 1);
    let b = &f.bodies[0];
    assert_eq!(b.name, "booster");
    assert_eq!(f.summary.bodies[0].name, "booster");
    // The spent booster's record holds its motor's events, then its separation, and ends on the ground, below
    // the sustainer's apogee.
    let names: Vec<&str> = b.events.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names[..3],
        ["booster_ignition", "booster_burnout", "separation"]
    );
    assert!((b.events[2].time_s - t("booster_separation")).abs() < 1e-9);
    let landing = b.events.iter().find(|e| e.name == "landing").unwrap();
    assert!(landing.altitude_agl_m.abs() < 1e-6);
    assert!(b.summary.apogee.altitude_agl_m < f.summary.apogee.altitude_agl_m);
    assert!(b.trajectory.first().unwrap().time_s >= t("booster_separation") - 1e-9);
    // Its drogue opens 2 s after the separation, from its own events.
    assert!(b.events.iter().any(|e| e.name == "booster_drogue_open"));
    // The sustainer's mass after separation is the stack's less the booster's.
    let before = f
        .trajectory
        .iter()
        .rev()
        .find(|s| s.time_s <= t("booster_separation") + 1e-9)
        .unwrap();
    let after = f
        .trajectory
        .iter()
        .find(|s| s.time_s > t("booster_separation") + 1e-9)
        .unwrap();
    assert!(
        (before.mass_kg - after.mass_kg - b.summary.mass_kg).abs() < 1e-9,
        "{} - {} vs {}",
        before.mass_kg,
        after.mass_kg,
        b.summary.mass_kg
    );
}

/// Mass, centre of mass and linear momentum are conserved across a separation, with the stack turning (so that
/// the parts' velocities differ).
#[test]
fn a_separation_conserves_mass_and_momentum() {
    let (_, m) = apogee_mission::load(&example()).unwrap();
    let stage = &m.stages[0];
    let t = stage.separation_s;
    let stack = m.vehicle.mass_state(t);
    let upper = stage.upper.mass_state(t);
    let spent = stage.spent.mass_state(t);
    assert!((stack.mass_kg - upper.mass_kg - spent.mass_kg).abs() < 1e-12);
    // A pitched attitude, turning at 0.3 rad/s in pitch and 0.1 rad/s in yaw.
    let half = 0.2f64;
    let q = [half.cos(), 0.0, half.sin(), 0.0];
    let r = Vector3::new(10.0, -4.0, 300.0);
    let v = Vector3::new(5.0, 1.0, 140.0);
    let parts = split(&m.vehicle, stage, t, r, v, Some((q, [0.0, 0.3, 0.1])));
    let (ru, vu) = parts.upper;
    let (rs, vs) = parts.spent[0];
    let momentum = stack.mass_kg * v;
    let shared = upper.mass_kg * vu + spent.mass_kg * vs;
    assert!((momentum - shared).norm() < 1e-9 * momentum.norm());
    let centre = (upper.mass_kg * ru + spent.mass_kg * rs) / stack.mass_kg;
    assert!((centre - r).norm() < 1e-9);
    // The parts really are apart and moving differently.
    assert!((ru - rs).norm() > 0.3);
    assert!((vu - vs).norm() > 0.1);
}

/// Parallel-axis composition written out here, apart from the code under test.
fn composed(parts: &[(f64, f64, f64, f64)]) -> (f64, f64, f64, f64) {
    let mass: f64 = parts.iter().map(|p| p.0).sum();
    let cg = parts.iter().map(|p| p.0 * p.1).sum::<f64>() / mass;
    let axial = parts.iter().map(|p| p.2).sum();
    let transverse = parts
        .iter()
        .map(|p| p.3 + p.0 * (p.1 - cg) * (p.1 - cg))
        .sum();
    (mass, cg, axial, transverse)
}

/// A two-stage rocket whose booster never separates (so its sustainer never lights) flies as the same stack
/// written as one stage: its airframe the two airframes end to end, its dry mass the sustainer with its full
/// motor plus the booster's structure, its motor the booster's.
#[test]
fn a_stack_that_never_separates_flies_as_one_body() {
    let staged = example_here().replace(
        "separation = { after = \"burnout\", delay = \"0.5 s\" }",
        "separation = \"never\"",
    );
    let staged = temp_mission("never-staged", &staged);
    let inch = 0.0254;
    let (mass, cg, axial, transverse) = composed(&[
        (2.35, 33.0 * inch, 0.0028, 0.42),
        // The sustainer's motor: its casing, and its propellant as a point mass.
        (0.41, (54.0 - 7.0) * inch, 0.0001, 0.004),
        (0.48, (54.0 - 7.5) * inch, 0.0, 0.0),
        // The booster's structure, its forward end at the sustainer's aft end (54 in).
        (0.95, (54.0 + 12.0) * inch, 0.0012, 0.045),
    ]);
    let one = format!(
        r#"name = "one body"
[site]
latitude = 32.9903
longitude = -106.9750
elevation = "4600 ft"
launch_time = "2027-06-20T14:00:00Z"
[wind]
model = "constant"
speed = "4 m/s"
from = "270 deg"
[rail]
length = "12 ft"
elevation = "87 deg"
azimuth = "90 deg"
buttons = ["30 in", "46 in"]
[rocket]
mass = "{mass} kg"
center_of_mass = "{cg} m"
inertia_axial = "{axial} kg m^2"
inertia_transverse = "{transverse} kg m^2"
[rocket.nose]
shape = "tangent_ogive"
length = "12 in"
diameter = "76 mm"
[[rocket.body_tubes]]
position = "12 in"
length = "42 in"
diameter = "76 mm"
[[rocket.body_tubes]]
position = "54 in"
length = "20 in"
diameter = "76 mm"
[[rocket.fins]]
count = 3
root_chord = "5.5 in"
tip_chord = "2.5 in"
span = "3 in"
sweep_angle = "40 deg"
thickness = "3 mm"
position = "48 in"
[[rocket.fins]]
count = 4
root_chord = "6 in"
tip_chord = "2.5 in"
span = "3.5 in"
sweep_angle = "40 deg"
thickness = "3 mm"
position = "68 in"
[rocket.drag]
estimate = true
finish = "smooth_paint"
[motor]
file = "EXAMPLE-J400.eng"
position = "74 in"
dry_mass = "0.41 kg"
dry_center_from_nozzle = "7 in"
dry_inertia_axial = "0.0001 kg m^2"
dry_inertia_transverse = "0.004 kg m^2"
nozzle_exit_diameter = "20 mm"
[motor.grain]
model = "point"
center_from_nozzle = "7.5 in"
[[parachutes]]
name = "drogue"
cd_s = "0.35 m^2"
trigger = "apogee"
lag = "1 s"
[[parachutes]]
name = "main"
cd_s = "2.6 m^2"
trigger = {{ altitude = "500 ft" }}
lag = "1.5 s"
"#
    );
    let one = temp_mission("never-one", &one);
    let a = common::fly(&staged);
    let b = common::fly(&one);
    assert!(a.bodies.is_empty());
    assert!(a.event("ignition").is_none() && a.event("booster_separation").is_none());
    // The same equations on the same models: only the rounding of the composed mass properties differs.
    let close = |x: f64, y: f64, what: &str| {
        assert!(
            (x - y).abs() <= 1e-6 * y.abs().max(1.0),
            "{what}: {x} vs {y}"
        )
    };
    close(
        a.summary.apogee.altitude_agl_m,
        b.summary.apogee.altitude_agl_m,
        "apogee",
    );
    close(
        a.summary.apogee.time_s,
        b.summary.apogee.time_s,
        "time to apogee",
    );
    close(
        a.summary.max.speed_mps,
        b.summary.max.speed_mps,
        "max speed",
    );
    close(
        a.summary.landing.east_m,
        b.summary.landing.east_m,
        "landing east",
    );
    close(
        a.summary.landing.time_s,
        b.summary.landing.time_s,
        "landing time",
    );
    close(
        a.event("booster_burnout").unwrap().time_s,
        b.event("burnout").unwrap().time_s,
        "burnout",
    );
    // The stack's mass properties are the composition above: on the pad (the sustainer's motor rides on it,
    // full and unlit) and through the booster's burn.
    let (_, m) = apogee_mission::load(&staged).unwrap();
    let (_, m1) = apogee_mission::load(&one).unwrap();
    for t in [0.0, 0.5, 1.5, 5.0] {
        let (s, o) = (m.vehicle.mass_state(t), m1.vehicle.mass_state(t));
        close(s.mass_kg, o.mass_kg, "mass");
        close(s.cg_m, o.cg_m, "centre of mass");
        close(s.inertia_axial_kgm2, o.inertia_axial_kgm2, "axial inertia");
        close(
            s.inertia_transverse_kgm2,
            o.inertia_transverse_kgm2,
            "transverse inertia",
        );
    }
    let dry = MassPart {
        mass_kg: m1.vehicle.dry_mass_kg,
        cg_m: m1.vehicle.dry_cg_m,
        inertia_axial_kgm2: m1.vehicle.dry_inertia_axial_kgm2,
        inertia_transverse_kgm2: m1.vehicle.dry_inertia_transverse_kgm2,
    };
    close(dry.mass_kg, mass, "mass");
    close(dry.cg_m, cg, "centre of mass");
    close(dry.inertia_axial_kgm2, axial, "axial inertia");
    close(
        dry.inertia_transverse_kgm2,
        transverse,
        "transverse inertia",
    );
}

#[test]
fn fly_writes_each_bodys_files() {
    let dir = std::env::temp_dir().join(format!("apogee-two-stage-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(env!("CARGO_BIN_EXE_apogee"))
        .args([
            "fly",
            example().to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("stage booster"), "{stdout}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["bodies"][0]["name"], "booster");
    assert!(
        summary["bodies"][0]["landing"]["distance_m"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let events = std::fs::read_to_string(dir.join("events-booster.csv")).unwrap();
    assert!(
        events.lines().nth(3).unwrap().starts_with("separation,"),
        "{events}"
    );
    let rows = std::fs::read_to_string(dir.join("trajectory-booster.csv")).unwrap();
    assert!(rows.lines().count() > 10);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn error_of(tag: &str, text: &str) -> String {
    let p = temp_mission(tag, text);
    match apogee_mission::load(&p) {
        Ok(_) => panic!("{tag}: the mission was accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn staging_errors_name_the_field() {
    // An air-start on a rocket with no stage below it.
    let single = common::example_text().replace(
        "nozzle_exit_diameter = \"20 mm\"",
        "nozzle_exit_diameter = \"20 mm\"\nignition = { after = \"booster_separation\" }",
    );
    let e = error_of("stage-err-1", &single);
    assert!(
        e.contains("motor.ignition.after") && e.contains("pad"),
        "{e}"
    );
    // An ignition after an event that is not the separation below.
    let e = error_of(
        "stage-err-2",
        &example_here().replace("after = \"booster_separation\"", "after = \"apogee\""),
    );
    assert!(
        e.contains("motor.ignition.after") && e.contains("booster_separation"),
        "{e}"
    );
    // The stack's drag is needed when the rocket's drag is not estimated.
    let e = error_of(
        "stage-err-3",
        &example_here().replace(
            "estimate = true\nfinish = \"smooth_paint\"",
            "power_off = 0.5",
        ),
    );
    assert!(e.contains("stages[0].stack_drag"), "{e}");
    // A reserved stage name.
    let e = error_of(
        "stage-err-4",
        &example_here().replace("name = \"booster\"", "name = \"apogee\""),
    );
    assert!(e.contains("stages[0].name"), "{e}");
    // A separation on a key the stage does not know.
    let e = error_of(
        "stage-err-5",
        &example_here().replace(
            "separation = { after = \"burnout\", delay = \"0.5 s\" }",
            "separation = { after = \"liftoff\" }",
        ),
    );
    assert!(e.contains("stages[0].separation.after"), "{e}");
}

#[test]
fn a_separation_on_the_rail_is_an_error() {
    let text = example_here().replace(
        "separation = { after = \"burnout\", delay = \"0.5 s\" }",
        "separation = { time = \"0.1 s\" }",
    );
    let p = temp_mission("stage-rail", &text);
    let (_, m) = apogee_mission::load(&p).unwrap();
    let e = apogee_flight::simulate(&m).unwrap_err().to_string();
    assert!(e.contains("booster") && e.contains("rail"), "{e}");
}

/// A Monte Carlo of the two-stage example analyses each body's landing: the booster's landings are columns of
/// flights.csv, with their own CEPs in landing.json and their own KML.
#[test]
fn monte_carlo_analyses_each_bodys_landing() {
    let (dir, flights) = common::run_mc(&example(), 24, "two-stage-mc");
    let header: Vec<&str> = flights.lines().next().unwrap().split(',').collect();
    let ie = header
        .iter()
        .position(|c| *c == "booster_landing_east_m")
        .unwrap();
    let im = header.iter().position(|c| *c == "landing_east_m").unwrap();
    // The booster lands nearer the pad than the sustainer on every flight (it drifts under its drogue from
    // 500 m, the sustainer from 3 km).
    for row in flights.lines().skip(1) {
        let c: Vec<f64> = row
            .split(',')
            .skip(2)
            .map(|x| x.parse().unwrap_or(f64::NAN))
            .collect();
        let (booster, main) = (c[ie - 2], c[im - 2]);
        assert!(booster.is_finite() && booster.abs() < main.abs(), "{row}");
    }
    let landing: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("landing.json")).unwrap()).unwrap();
    let b = &landing["bodies"][0];
    assert_eq!(b["name"], "booster");
    assert_eq!(b["landed"], 24);
    let cep = b["landing"]["circles"][1]["radius_m"].as_f64().unwrap();
    let main_cep = landing["landing"]["circles"][1]["radius_m"]
        .as_f64()
        .unwrap();
    assert!(cep > 0.0 && cep < main_cep, "{cep} vs {main_cep}");
    let kml = std::fs::read_to_string(dir.join("landing-booster.kml")).unwrap();
    assert!(kml.contains("CEP 50%"), "{kml}");
    assert!(dir.join("landing_map-booster.svg").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A stage's launch lugs, in its own drag estimate, count in the stack's drag while it is attached and leave
/// with it: the stack's estimated drag rises, the vehicle above it does not.
#[test]
fn a_stages_launch_lugs_count_while_it_is_attached() {
    let with_lug = |lug: &str| {
        example_here().replace(
            "drag = 1.1                  # the spent booster alone, falling as a point mass: a blunt-nosed finned tube",
            &format!("[stages.drag]\nestimate = true\n{lug}"),
        )
    };
    let (_, plain) = apogee_mission::load(&temp_mission("lug-none", &with_lug(""))).unwrap();
    let lug = "[[stages.drag.launch_lugs]]\nouter_diameter = \"10 mm\"\ninner_diameter = \"8 mm\"\nlength = \"40 mm\"\n";
    let (_, lugged) = apogee_mission::load(&temp_mission("lug-one", &with_lug(lug))).unwrap();
    let m = 0.3;
    let cd = |v: &apogee_flight::Vehicle| v.aero.table.cd0(m, false);
    assert!(cd(&lugged.vehicle) > cd(&plain.vehicle) + 1e-4);
    assert_eq!(cd(&lugged.stages[0].upper), cd(&plain.stages[0].upper));
    assert!(cd(&lugged.stages[0].spent) > cd(&plain.stages[0].spent));
}
