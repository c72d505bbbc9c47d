//! Clusters: N identical motors in one mount. On the axis they are one motor of N times the thrust, propellant
//! and casing; on a ring they add the ring's inertia and nothing else.

mod common;

use common::{example_text, repo_root, temp_mission};

/// The example motor with its thrust, propellant and total mass multiplied by `n`.
fn scaled_motor(n: f64) -> String {
    let text = std::fs::read_to_string(repo_root().join("examples/first-flight/EXAMPLE-J400.eng"))
        .unwrap();
    let mut out = String::new();
    for line in text.lines() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        if line.starts_with(';') || fields.is_empty() {
            out.push_str(line);
        } else if fields[0] == "EXAMPLE-J400" {
            let prop: f64 = fields[4].parse().unwrap();
            let total: f64 = fields[5].parse().unwrap();
            out.push_str(&format!(
                "EXAMPLE-J400 38 367 0 {} {} apogee-example",
                prop * n,
                total * n
            ));
        } else {
            let t: f64 = fields[0].parse().unwrap();
            let f: f64 = fields[1].parse().unwrap();
            out.push_str(&format!("{t} {}", f * n));
        }
        out.push('\n');
    }
    out
}

/// The first-flight rocket with a point-mass grain (so that a motor's propellant has no inertia of its own,
/// which N motors and one N-times motor would distribute differently) and the motor lines given.
fn mission(motor_lines: &str, motor_file: &str) -> String {
    mission_with_nozzle(motor_lines, motor_file, 0.020)
}

/// As [`mission`], with the nozzle exit diameter of each motor given \[m\].
fn mission_with_nozzle(motor_lines: &str, motor_file: &str, nozzle_m: f64) -> String {
    let text = example_text();
    let start = text.find("[motor]").unwrap();
    let end = text.find("[[parachutes]]").unwrap();
    format!(
        "{}[motor]\nfile = \"{motor_file}\"\nposition = \"54 in\"\nnozzle_exit_diameter = \"{nozzle_m} m\"\n{motor_lines}\n[motor.grain]\nmodel = \"point\"\ncenter_from_nozzle = \"7.5 in\"\n\n{}",
        &text[..start],
        &text[end..]
    )
}

#[test]
fn a_cluster_on_the_axis_flies_as_one_motor_of_n_times_the_thrust() {
    let n: f64 = 3.0;
    let cluster = temp_mission(
        "cluster-3",
        &mission(
            "count = 3\ndry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"",
            "EXAMPLE-J400.eng",
        ),
    );
    // Three nozzles: the one motor's exit area is three times one nozzle's (the thrust's ambient-pressure
    // correction scales with it).
    let single = temp_mission(
        "cluster-1",
        &mission_with_nozzle(
            &format!(
                "dry_mass = \"{} kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"{} kg m^2\"\ndry_inertia_transverse = \"{} kg m^2\"",
                0.41 * n,
                0.0001 * n,
                0.004 * n
            ),
            "J1200.eng",
            0.020 * n.sqrt(),
        ),
    );
    std::fs::write(single.with_file_name("J1200.eng"), scaled_motor(n)).unwrap();
    let a = common::fly(&cluster);
    let b = common::fly(&single);
    // The same mass, thrust and inertias at every instant, up to the rounding of the sums; the adaptive
    // integrator (relative tolerance 1e-8) turns rounding-level differences into differences of its own
    // tolerance's order (measured: 7e-9 relative in apogee), so the bound is ten times that tolerance.
    // The descent's solver runs at a hundred times the ascent's tolerance (1e-6), so the landing's bound is
    // ten times that (measured: 2e-7).
    let within = |x: f64, y: f64, rel: f64, what: &str| {
        assert!(
            (x - y).abs() <= rel * y.abs().max(1.0),
            "{what}: {x} vs {y}"
        )
    };
    let close = |x: f64, y: f64, what: &str| within(x, y, 1e-7, what);
    close(
        a.summary.apogee.altitude_agl_m,
        b.summary.apogee.altitude_agl_m,
        "apogee",
    );
    close(
        a.summary.max.speed_mps,
        b.summary.max.speed_mps,
        "max speed",
    );
    within(
        a.summary.landing.east_m,
        b.summary.landing.east_m,
        1e-5,
        "landing east",
    );
    close(
        a.summary.motor.total_impulse_ns,
        b.summary.motor.total_impulse_ns,
        "total impulse",
    );
    assert_eq!(a.summary.motor.name, "3 x EXAMPLE-J400");
    // And it is not the single motor's flight: three times the impulse goes much higher.
    let one = common::fly(&temp_mission(
        "cluster-0",
        &mission(
            "dry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"",
            "EXAMPLE-J400.eng",
        ),
    ));
    assert!(a.summary.apogee.altitude_agl_m > 1.5 * one.summary.apogee.altitude_agl_m);
}

/// Motors on a ring of radius r add N m r^2 to the axial inertia and N m r^2 / 2 about each transverse axis
/// (N >= 2 evenly spaced), and change nothing else.
#[test]
fn a_ring_adds_its_inertia() {
    let lines = |r: &str| {
        format!("count = 4\ncluster_radius = \"{r}\"\ndry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"")
    };
    let (_, on_axis) = apogee_mission::load(&temp_mission(
        "ring-0",
        &mission(&lines("0 mm"), "EXAMPLE-J400.eng"),
    ))
    .unwrap();
    let (_, ring) = apogee_mission::load(&temp_mission(
        "ring-30",
        &mission(&lines("30 mm"), "EXAMPLE-J400.eng"),
    ))
    .unwrap();
    for t in [0.0, 0.7, 1.9, 5.0] {
        let (a, b) = (on_axis.vehicle.mass_state(t), ring.vehicle.mass_state(t));
        let motor_mass = (a.mass_kg - on_axis.vehicle.dry_mass_kg) / 4.0;
        let r2 = 0.03f64 * 0.03;
        assert!((b.mass_kg - a.mass_kg).abs() < 1e-12);
        assert!((b.cg_m - a.cg_m).abs() < 1e-12);
        assert!(
            (b.inertia_axial_kgm2 - a.inertia_axial_kgm2 - 4.0 * motor_mass * r2).abs() < 1e-12,
            "axial at {t}"
        );
        assert!(
            (b.inertia_transverse_kgm2 - a.inertia_transverse_kgm2 - 2.0 * motor_mass * r2).abs()
                < 1e-12,
            "transverse at {t}"
        );
    }
}

#[test]
fn cluster_errors_name_the_field() {
    let e = apogee_mission::load(&temp_mission(
        "cluster-err",
        &mission(
            "cluster_radius = \"20 mm\"\ndry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"",
            "EXAMPLE-J400.eng",
        ),
    ))
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("motor.cluster_radius") && e.contains("count"),
        "{e}"
    );
    let e = apogee_mission::load(&temp_mission(
        "cluster-err-2",
        &mission(
            "count = 0\ndry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"",
            "EXAMPLE-J400.eng",
        ),
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("motor.count"), "{e}");
}

/// Several mounts burning in one body: two mounts of the example motor lit together fly as a cluster of two on
/// the axis; a second mount lit 3 s later burns out 3 s after the first would, and adds to the apogee.
#[test]
fn further_mounts_burn_with_the_main_one() {
    let casing = "dry_mass = \"0.41 kg\"\ndry_center_from_nozzle = \"7 in\"\ndry_inertia_axial = \"0.0001 kg m^2\"\ndry_inertia_transverse = \"0.004 kg m^2\"";
    let mount = |delay: &str| {
        format!(
            "\n[[motor.mounts]]\nfile = \"EXAMPLE-J400.eng\"\nposition = \"54 in\"\nnozzle_exit_diameter = \"20 mm\"\n{casing}\nignition_delay = \"{delay}\"\n[motor.mounts.grain]\nmodel = \"point\"\ncenter_from_nozzle = \"7.5 in\"\n"
        )
    };
    // The further mount's tables follow the main motor's grain table.
    let with_mount = |delay: &str, tag: &str| {
        let text = mission(casing, "EXAMPLE-J400.eng");
        let at = text.find("[[parachutes]]").unwrap();
        let text = format!("{}{}\n{}", &text[..at], mount(delay), &text[at..]);
        common::fly(&temp_mission(tag, &text))
    };
    let pair = with_mount("0 s", "mounts-0");
    let cluster = common::fly(&temp_mission(
        "mounts-cluster",
        &mission(&format!("count = 2\n{casing}"), "EXAMPLE-J400.eng"),
    ));
    let close = |x: f64, y: f64, what: &str| {
        assert!(
            (x - y).abs() <= 1e-7 * y.abs().max(1.0),
            "{what}: {x} vs {y}"
        )
    };
    // Same masses, thrust and nozzles at every instant; the bound is as for the cluster above.
    close(
        pair.summary.apogee.altitude_agl_m,
        cluster.summary.apogee.altitude_agl_m,
        "apogee",
    );
    close(
        pair.summary.max.speed_mps,
        cluster.summary.max.speed_mps,
        "max speed",
    );
    assert_eq!(pair.summary.motor.name, "EXAMPLE-J400 + EXAMPLE-J400");
    // A mount lit 3 s later: the motor events span both burns.
    let late = with_mount("3 s", "mounts-3");
    let burnout = late.event("burnout").unwrap().time_s;
    assert!((burnout - (3.0 + 2.4)).abs() < 1e-6, "burnout {burnout}");
    let single = common::fly(&temp_mission(
        "mounts-none",
        &mission(casing, "EXAMPLE-J400.eng"),
    ));
    let (a1, a2) = (
        single.summary.apogee.altitude_agl_m,
        late.summary.apogee.altitude_agl_m,
    );
    assert!(
        a2 > 1.3 * a1,
        "one motor {a1} m, a second lit 3 s later {a2} m"
    );
}
