//! Separations and ignitions the flight decides: a stage separating at an altitude, after apogee or at the
//! ignition of the motor above (hot staging), and a motor lit at an altitude or after the burnout of the stage
//! below, on the two-stage example.

mod common;

use apogee_flight::separation::split;
use common::{repo_root, temp_mission};
use nalgebra::Vector3;

const SEPARATION: &str = "separation = { after = \"burnout\", delay = \"0.5 s\" }";
const IGNITION: &str = "ignition = { after = \"booster_separation\", delay = \"1 s\" }";

/// The two-stage example with its separation and the sustainer's ignition replaced, its motor paths pointing at
/// the motor beside a temporary copy.
fn variant(tag: &str, separation: &str, ignition: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(repo_root().join("examples/two-stage/mission.toml"))
        .unwrap()
        .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng");
    assert!(text.contains(SEPARATION) && text.contains(IGNITION));
    temp_mission(
        tag,
        &text
            .replace(SEPARATION, separation)
            .replace(IGNITION, ignition),
    )
}

fn error_of(tag: &str, separation: &str, ignition: &str) -> String {
    match apogee_mission::load(&variant(tag, separation, ignition)) {
        Ok(_) => panic!("{tag}: the mission was accepted"),
        Err(e) => e.to_string(),
    }
}

/// Hot staging: the sustainer lights at the booster's burnout, on the stack, and the booster leaves 0.2 s
/// later. Between the two the stack is pushed by the sustainer's motor (it speeds up, where a coasting stack
/// slows down), and the separation still shares mass and momentum out exactly.
#[test]
fn a_hot_staged_motor_burns_on_the_stack_until_the_separation() {
    let path = variant(
        "hot",
        "separation = { after = \"upper_ignition\", delay = \"0.2 s\" }",
        "ignition = { after = \"booster_burnout\", delay = \"0 s\" }",
    );
    let f = common::fly(&path);
    let t = |name: &str| f.event(name).unwrap().time_s;
    assert!((t("ignition") - t("booster_burnout")).abs() < 1e-9);
    assert!((t("booster_separation") - t("ignition") - 0.2).abs() < 1e-9);
    let speed_at = |time: f64| {
        let s = f
            .trajectory
            .iter()
            .find(|s| s.time_s >= time - 1e-9)
            .unwrap();
        (s.time_s, s.speed_mps)
    };
    let (t0, v0) = speed_at(t("ignition") + 0.02);
    let (t1, v1) = speed_at(t("booster_separation") - 0.02);
    assert!(t1 > t0 && v1 > v0 + 1.0, "{v0} m/s at {t0} s, {v1} at {t1}");
    // The sustainer's motor burnt on the stack: it burns out its burn time after its ignition.
    let (_, m) = apogee_mission::load(&path).unwrap();
    let burn = m.stages[0].upper.mounts[0].motor.burn_time();
    assert!((t("burnout") - t("ignition") - burn).abs() < 1e-9);
    // Mass and momentum across the separation, with the sustainer's motor part-burnt.
    let stage = &m.stages[0];
    let ts = t("booster_separation");
    assert_eq!(stage.separation_s, ts);
    let (stack, upper, spent) = (
        m.vehicle.mass_state(ts),
        stage.upper.mass_state(ts),
        stage.spent.mass_state(ts),
    );
    assert!(upper.mass_kg < stage.upper.mass_state(0.0).mass_kg - 0.01);
    assert!((stack.mass_kg - upper.mass_kg - spent.mass_kg).abs() < 1e-12);
    let half = 0.2f64;
    let q = [half.cos(), 0.0, half.sin(), 0.0];
    let (r, v) = (Vector3::new(0.0, 0.0, 300.0), Vector3::new(5.0, 1.0, 140.0));
    let parts = split(&m.vehicle, stage, ts, r, v, Some((q, [0.0, 0.3, 0.1])));
    let shared = upper.mass_kg * parts.upper.1 + spent.mass_kg * parts.spent[0].1;
    assert!((stack.mass_kg * v - shared).norm() < 1e-9 * (stack.mass_kg * v).norm());
    // The booster's record holds its own motor's events, not the sustainer's.
    let b = &f.bodies[0];
    assert!(b.events.iter().any(|e| e.name == "booster_burnout"));
    assert!(!b.events.iter().any(|e| e.name == "ignition"));
}

/// A separation at an altitude is located where the stack climbs through it; one at apogee plus a delay comes
/// that long after the located apogee, and the sustainer lights its delay after it.
#[test]
fn separations_at_an_altitude_and_after_apogee_come_when_the_flight_gets_there() {
    let f = common::fly(&variant(
        "at-altitude",
        "separation = { altitude = \"200 m\" }",
        IGNITION,
    ));
    let sep = f.event("booster_separation").expect("separated");
    // The stack's centre of mass is at the height (its last row); the event is recorded at the sustainer's,
    // a little ahead of it.
    let stack = f
        .trajectory
        .iter()
        .find(|s| (s.time_s - sep.time_s).abs() < 1e-12)
        .expect("the stack's row at the separation");
    assert!(
        (stack.altitude_agl_m - 200.0).abs() < 1e-3,
        "{}",
        stack.altitude_agl_m
    );
    assert!(sep.altitude_agl_m > 200.0 && sep.altitude_agl_m < 200.5);
    assert!((f.event("ignition").unwrap().time_s - sep.time_s - 1.0).abs() < 1e-9);
    assert_eq!(f.bodies.len(), 1);

    let f = common::fly(&variant(
        "after-apogee",
        "separation = { after = \"apogee\", delay = \"1 s\" }",
        IGNITION,
    ));
    let t = |name: &str| f.event(name).unwrap().time_s;
    assert!((t("booster_separation") - t("apogee") - 1.0).abs() < 1e-9);
    assert!((t("ignition") - t("booster_separation") - 1.0).abs() < 1e-9);
    assert!(f.bodies[0]
        .events
        .iter()
        .any(|e| e.name == "landing" && e.altitude_agl_m.abs() < 1e-6));
}

/// A motor lit at an altitude lights where the vehicle carrying it climbs through that height; one lit at an
/// altitude never reached does not light, and a stage whose separation altitude is never reached does not
/// separate: the stack lands as one body.
#[test]
fn an_ignition_at_an_altitude_comes_where_the_vehicle_climbs_through_it() {
    let f = common::fly(&variant(
        "ignition-altitude",
        SEPARATION,
        "ignition = { altitude = \"400 m\" }",
    ));
    let ign = f.event("ignition").expect("lit");
    assert!(
        (ign.altitude_agl_m - 400.0).abs() < 1e-3,
        "{}",
        ign.altitude_agl_m
    );
    assert!(ign.time_s > f.event("booster_separation").unwrap().time_s);
    let burn = f.event("burnout").unwrap().time_s - ign.time_s;
    assert!((burn - 2.4).abs() < 0.01, "{burn}");

    let f = common::fly(&variant(
        "never-reached",
        "separation = { altitude = \"30 km\" }",
        "ignition = { altitude = \"40 km\" }",
    ));
    assert!(f.event("booster_separation").is_none());
    assert!(f.event("ignition").is_none());
    assert!(f.bodies.is_empty());
    assert!(f.event("landing").is_some());
}

/// A separation waiting for an ignition that waits for it, a cue a pod set cannot take, and an ignition table
/// with keys of two forms are errors naming the field.
#[test]
fn cue_errors_name_the_field() {
    let e = error_of(
        "cue-err-1",
        "separation = { after = \"upper_ignition\" }",
        IGNITION,
    );
    assert!(
        e.contains("stages[0].separation.after") && e.contains("motor.ignition"),
        "{e}"
    );
    let e = error_of(
        "cue-err-2",
        SEPARATION,
        "ignition = { time = \"3 s\", delay = \"1 s\" }",
    );
    assert!(e.contains("motor.ignition.delay"), "{e}");
    let e = error_of(
        "cue-err-3",
        "separation = { after = \"landing\" }",
        IGNITION,
    );
    assert!(
        e.contains("stages[0].separation.after") && e.contains("upper_ignition"),
        "{e}"
    );
    let e = error_of("cue-err-4", SEPARATION, "ignition = { after = \"apogee\" }");
    assert!(
        e.contains("motor.ignition.after") && e.contains("booster_burnout"),
        "{e}"
    );
    let pods = std::fs::read_to_string(repo_root().join("examples/side-boosters/mission.toml"))
        .unwrap()
        .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng");
    let from = "separation = { after = \"burnout\", delay = \"0.3 s\" }";
    assert!(pods.contains(from));
    let at_altitude = pods.replacen(from, "separation = { altitude = \"100 m\" }", 1);
    match apogee_mission::load(&temp_mission("cue-err-5", &at_altitude)) {
        Ok(_) => panic!("a pod set separating at an altitude was accepted"),
        Err(e) => {
            let e = e.to_string();
            assert!(e.contains("pods") && e.contains("separation"), "{e}");
        }
    }
}

/// A Monte Carlo run of a hot-staged mission flies, and gives the same bytes for the same seed.
#[test]
fn a_hot_staged_monte_carlo_is_reproducible() {
    let path = variant(
        "hot-mc",
        "separation = { after = \"upper_ignition\", delay = \"0.2 s\" }",
        "ignition = { after = \"booster_burnout\", delay = \"0.1 s\" }",
    );
    let run = |tag: &str, threads: &str| {
        let (dir, flights) = common::run_mc_with(
            &path,
            12,
            &format!("hot-mc-{tag}"),
            &["--seed", "5", "--threads", threads],
        );
        std::fs::remove_dir_all(&dir).unwrap();
        flights
    };
    let a = run("a", "1");
    assert_eq!(a.lines().count(), 13);
    assert!(a
        .lines()
        .next()
        .unwrap()
        .contains("booster_landing_distance_m"));
    assert_eq!(a, run("b", "2"));
}

/// A separation altitude can be dispersed like any field: each flight separates where its draw says.
#[test]
fn a_dispersed_separation_altitude_flies_per_flight() {
    let path = variant(
        "altitude-mc",
        "separation = { altitude = \"200 m\" }",
        IGNITION,
    );
    let from = "path = \"stages.booster.separation.delay\"\nuniform = [\"0.3 s\", \"0.7 s\"]";
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains(from));
    let text = text.replace(
        from,
        "path = \"stages.booster.separation.altitude\"\nuniform = [\"150 m\", \"250 m\"]",
    );
    std::fs::write(&path, text).unwrap();
    let (dir, flights) = common::run_mc_with(&path, 8, "altitude-mc", &["--seed", "2"]);
    std::fs::remove_dir_all(&dir).unwrap();
    let mut r = csv::Reader::from_reader(flights.as_bytes());
    let header = r.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (drawn, status) = (col("stages.booster.separation.altitude"), col("status"));
    let heights: Vec<f64> = r
        .records()
        .map(|row| {
            let row = row.unwrap();
            assert_eq!(&row[status], "ok");
            row[drawn].parse().unwrap()
        })
        .collect();
    assert_eq!(heights.len(), 8);
    assert!(heights.iter().all(|h| (150.0..=250.0).contains(h)));
    assert!(heights.iter().any(|h| (h - heights[0]).abs() > 1.0));
}
