//! Motors of a cluster that fail to light: named in the mission (`unlit`) or drawn per Monte Carlo flight
//! (`misfire_probability`). An unlit motor stays full and gives no thrust; the others' thrust, off the axis, turns
//! the rocket.

mod common;

use common::{example_text, temp_mission};

/// The first-flight rocket with a cluster of four of its motors on a 30 mm ring, nose ballast and larger fins to
/// keep it stable with them (about 4.9 calibres at the rail exit), and `extra` motor lines.
fn cluster(tag: &str, extra: &str) -> std::path::PathBuf {
    let at = "nozzle_exit_diameter = \"20 mm\"\n";
    let mut text = example_text();
    for (from, to) in [
        ("mass = \"2.35 kg\"", "mass = \"6 kg\""),
        ("center_of_mass = \"33 in\"", "center_of_mass = \"22 in\""),
        ("span = \"3 in\"", "span = \"5 in\""),
        (at, at),
    ] {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    temp_mission(
        tag,
        &text.replacen(
            at,
            &format!("{at}count = 4\ncluster_radius = \"30 mm\"\n{extra}\n"),
            1,
        ),
    )
}

/// An unlit motor of four: three quarters of the thrust, its propellant kept, and the lit motors' moment
/// T r (-sin phi_k, cos phi_k) about the pitch and yaw axes for the unlit motor k at roll angle phi_k.
#[test]
fn an_unlit_motor_keeps_its_propellant_and_the_others_thrust_turns_the_rocket() {
    let (_, all) = apogee_mission::load(&cluster("misfire-none", "")).unwrap();
    let (_, one_out) = apogee_mission::load(&cluster("misfire-2", "unlit = [2]")).unwrap();
    let (a, b) = (&all.vehicle, &one_out.vehicle);
    assert_eq!(b.mounts[0].unlit, vec![1]);
    let one_motor = b.mounts[0].motor.state(0.0).mass_kg;
    for t in [0.0, 0.5, 1.2, 2.0, 5.0] {
        let (ta, tb) = (a.thrust_at(t, 101_325.0), b.thrust_at(t, 101_325.0));
        assert!(
            (tb - 0.75 * ta).abs() <= 1e-9 * ta.max(1.0),
            "thrust at {t}"
        );
        // The unlit motor stays full: the mass differs by its burnt propellant.
        let burnt = one_motor - b.mounts[0].motor.state(t).mass_kg;
        let (ma, mb) = (a.mass_state(t), b.mass_state(t));
        assert!(
            (mb.mass_kg - ma.mass_kg - burnt).abs() < 1e-12,
            "mass at {t}"
        );
        // Motor 2 sits at 90 deg (body z): the lit motors push the +z side less, (my, mz) = (-T r, 0).
        let (my, mz) = b.thrust_moment(t, 101_325.0);
        let one = a.thrust_at(t, 101_325.0) / 4.0;
        assert!((my + one * 0.03).abs() < 1e-9 * one.max(1.0), "{my} at {t}");
        assert!(mz.abs() < 1e-9 * one.max(1.0), "{mz} at {t}");
        assert_eq!(a.thrust_moment(t, 101_325.0), (0.0, 0.0));
    }
    // In flight it turns the rocket: a lower apogee, off to one side.
    let fa = apogee_flight::simulate(&all).unwrap();
    let fb = apogee_flight::simulate(&one_out).unwrap();
    assert!(fb.summary.apogee.altitude_agl_m < fa.summary.apogee.altitude_agl_m - 10.0);
    let drift = |f: &apogee_flight::Flight| {
        let e = f.event("apogee").unwrap();
        (e.east_m, e.north_m)
    };
    let (da, db) = (drift(&fa), drift(&fb));
    assert!(
        ((db.0 - da.0).powi(2) + (db.1 - da.1).powi(2)).sqrt() > 20.0,
        "{da:?} {db:?}"
    );
}

/// Every motor of the only mount unlit: the rocket never leaves the pad, said as the error of that flight.
#[test]
fn a_mount_with_every_motor_unlit_does_not_lift_off() {
    let (_, m) = apogee_mission::load(&cluster("misfire-all", "unlit = [1, 2, 3, 4]")).unwrap();
    let e = apogee_flight::simulate(&m).unwrap_err().to_string();
    assert!(e.contains("never leaves the pad"), "{e}");
}

#[test]
fn misfire_errors_name_the_field() {
    for (tag, extra, field, what) in [
        (
            "misfire-err-1",
            "unlit = [5]",
            "motor.unlit",
            "from 1 to count (4)",
        ),
        (
            "misfire-err-2",
            "unlit = [1, 1]",
            "motor.unlit",
            "given once",
        ),
        ("misfire-err-3", "unlit = \"2\"", "motor.unlit", "an array"),
        (
            "misfire-err-4",
            "misfire_probability = 1.0",
            "motor.misfire_probability",
            "probability",
        ),
        (
            "misfire-err-5",
            "unlit = [1]\nmisfire_probability = 0.1",
            "motor.misfire_probability",
            "either",
        ),
    ] {
        let e = apogee_mission::load(&cluster(tag, extra))
            .err()
            .unwrap_or_else(|| panic!("{tag} accepted"))
            .to_string();
        assert!(e.contains(field) && e.contains(what), "{tag}: {e}");
    }
}

/// In a Monte Carlo run each motor fails with its probability, independently: the number that failed is a
/// column of flights.csv, whose mean over 400 flights of four motors at p = 0.25 is near 1 (binomial: sd of the
/// mean 0.043, the test holds 5 sd), and the flights where one failed fly lower than those where none did.
#[test]
fn a_monte_carlo_draws_each_motors_misfire() {
    let path = cluster("misfire-mc", "misfire_probability = 0.25");
    let (dir, _) = common::run_mc_with(&path, 400, "misfire-mc", &["--seed", "3"]);
    let mut r = csv::Reader::from_path(dir.join("flights.csv")).unwrap();
    let header = r.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (unlit, apogee, status) = (col("motor.unlit"), col("apogee_agl_m"), col("status"));
    let (mut n, mut sum) = (0.0, 0.0);
    let (mut none, mut one) = (Vec::new(), Vec::new());
    for row in r.records() {
        let row = row.unwrap();
        let k: f64 = row[unlit].parse().unwrap();
        assert!((0.0..=4.0).contains(&k) && k.fract() == 0.0);
        n += 1.0;
        sum += k;
        if &row[status] == "ok" {
            let a: f64 = row[apogee].parse().unwrap();
            match k as u32 {
                0 => none.push(a),
                1 => one.push(a),
                _ => {}
            }
        }
    }
    assert_eq!(n, 400.0);
    let mean = sum / n;
    assert!((mean - 1.0).abs() < 5.0 * 0.0433, "{mean}");
    let avg = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(none.len() > 10 && one.len() > 10);
    println!(
        "misfires: mean {mean} per flight; apogee {:.1} m with none ({} flights), {:.1} m with one ({})",
        avg(&none),
        none.len(),
        avg(&one),
        one.len()
    );
    assert!(
        avg(&one) < avg(&none) - 10.0,
        "{} {}",
        avg(&one),
        avg(&none)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
