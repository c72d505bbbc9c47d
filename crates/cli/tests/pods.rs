//! Pod sets and parallel boosters: the side-boosters example end to end, the conservation laws of a booster
//! separation, the mass and normal force a pod set adds, and the mission errors.

mod common;

use apogee_flight::separation::split;
use common::{repo_root, temp_mission};
use nalgebra::Vector3;

fn example() -> std::path::PathBuf {
    repo_root().join("examples/side-boosters/mission.toml")
}

/// The example with its motor paths pointing at the motor beside a temporary copy.
fn example_here() -> String {
    std::fs::read_to_string(example())
        .unwrap()
        .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng")
}

#[test]
fn the_example_flies_the_core_and_both_boosters_to_the_ground() {
    let f = common::fly(&example());
    let t = |name: &str| f.event(name).unwrap_or_else(|| panic!("no {name}")).time_s;
    // All three motors are the same and lit on the pad: the boosters leave 0.3 s after the common burnout.
    assert!((t("booster_separation") - t("burnout") - 0.3).abs() < 1e-9);
    assert_eq!(
        f.events.iter().filter(|e| e.name == "ignition").count(),
        1,
        "the core's ignition is recorded once"
    );
    let names: Vec<&str> = f.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["booster_1", "booster_2"]);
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
    // The boosters' motors have their own events, on the core's record and each booster's (their history, once,
    // at their times: lit on the pad, burnt out before the separation).
    assert_eq!(t("booster_ignition"), 0.0);
    assert!((t("booster_burnout") - t("burnout")).abs() < 1e-9);
    for b in &f.bodies {
        let names: Vec<&str> = b.events.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(
            names[..3],
            ["booster_ignition", "booster_burnout", "separation"],
            "{names:?}"
        );
        assert_eq!(b.events[0].time_s, 0.0);
        assert!((b.events[1].time_s - t("booster_burnout")).abs() < 1e-12);
        let landing = b.events.iter().find(|e| e.name == "landing").unwrap();
        assert!(landing.altitude_agl_m.abs() < 1e-6);
        assert!(b.events.iter().any(|e| e.name == "streamer_open"));
        // One booster: its structure (0.45 kg) and its burnt-out motor (0.41 kg).
        assert!(
            (b.summary.mass_kg - 0.86).abs() < 1e-9,
            "{}",
            b.summary.mass_kg
        );
    }
    // The core after the separation is the stack less both boosters.
    let spent: f64 = f.bodies.iter().map(|b| b.summary.mass_kg).sum();
    assert!((before.mass_kg - after.mass_kg - spent).abs() < 1e-9);
    // Lighter and with less drag, the core coasts far above the boosters.
    assert!(f.bodies[0].summary.apogee.altitude_agl_m < 0.5 * f.summary.apogee.altitude_agl_m);
}

/// Mass, centre of mass and linear momentum are conserved across a booster separation, with the stack turning:
/// the two boosters leave from opposite sides of the axis with different velocities.
#[test]
fn a_booster_separation_conserves_mass_and_momentum() {
    let (_, m) = apogee_mission::load(&example()).unwrap();
    let set = &m.stages[0];
    assert_eq!((set.spent_count, set.spent_radius_m), (2, 0.065));
    let t = set.separation_s;
    let stack = m.vehicle.mass_state(t);
    let upper = set.upper.mass_state(t);
    let one = set.spent.mass_state(t);
    assert!((stack.mass_kg - upper.mass_kg - 2.0 * one.mass_kg).abs() < 1e-12);
    let half = 0.2f64;
    let q = [half.cos(), 0.0, half.sin(), 0.0];
    let r = Vector3::new(10.0, -4.0, 300.0);
    let v = Vector3::new(5.0, 1.0, 140.0);
    let parts = split(&m.vehicle, set, t, r, v, Some((q, [0.3, 0.3, 0.1])));
    let (ru, vu) = parts.upper;
    assert_eq!(parts.spent.len(), 2);
    let momentum = stack.mass_kg * v;
    let shared = upper.mass_kg * vu
        + parts
            .spent
            .iter()
            .map(|p| one.mass_kg * p.1)
            .sum::<Vector3<f64>>();
    assert!((momentum - shared).norm() < 1e-9 * momentum.norm());
    let centre = (upper.mass_kg * ru
        + parts
            .spent
            .iter()
            .map(|p| one.mass_kg * p.0)
            .sum::<Vector3<f64>>())
        / stack.mass_kg;
    assert!((centre - r).norm() < 1e-9);
    // The boosters are 2 R apart across the axis, and the roll rate moves them differently.
    let (a, b) = (parts.spent[0], parts.spent[1]);
    assert!(((a.0 - b.0).norm() - 0.13).abs() < 1e-9);
    assert!((a.1 - b.1).norm() > 0.01);
}

/// The example's boosters kept on ("never"): the stack's dry mass and inertias are the core's and the two
/// boosters' by the parallel-axis theorem, the ring adding N m R^2 axially and N m R^2 / 2 transversely.
#[test]
fn pods_that_stay_on_add_their_mass_on_the_ring() {
    let kept = example_here().replace(
        "separation = { after = \"burnout\", delay = \"0.3 s\" }",
        "separation = \"never\"",
    );
    let kept = kept.replace(
        "[[rocket.pods.parachutes]]\nname = \"streamer\"\ncd_s = \"0.15 m^2\"\ntrigger = { after = \"separation\", delay = \"1 s\" }\n",
        "",
    );
    let p = temp_mission("pods-kept", &kept);
    let (_, m) = apogee_mission::load(&p).unwrap_or_else(|e| panic!("{e}"));
    assert!(m.stages.is_empty());
    let inch: f64 = 0.0254;
    let (mc, xc, ac, tc): (f64, f64, f64, f64) = (2.35, 33.0 * inch, 0.0028, 0.42);
    let (mp, xp, ap, tp, r): (f64, f64, f64, f64, f64) =
        (0.45, (30.0 + 14.0) * inch, 0.0002, 0.018, 0.065);
    let mass = mc + 2.0 * mp;
    let cg = (mc * xc + 2.0 * mp * xp) / mass;
    let axial = ac + 2.0 * (ap + mp * r * r);
    let transverse =
        tc + mc * (xc - cg).powi(2) + 2.0 * tp + 2.0 * mp * (xp - cg).powi(2) + mp * r * r;
    let v = &m.vehicle;
    assert!((v.dry_mass_kg - mass).abs() < 1e-12);
    assert!((v.dry_cg_m - cg).abs() < 1e-12);
    assert!((v.dry_inertia_axial_kgm2 - axial).abs() < 1e-12);
    assert!((v.dry_inertia_transverse_kgm2 - transverse).abs() < 1e-12);
    // Three motors: the core's and one in each booster, on the ring.
    assert_eq!(v.mounts.len(), 2);
    assert_eq!((v.mounts[1].count, v.mounts[1].radius_m), (2, 0.065));
}

/// A set of plain pods (a nose and a tube each) adds Barrowman's nose slope per pod, 2 (d_pod / d_ref)^2 per
/// radian (Barrowman 1967; OpenRocket sums it over every pod), at the pods' nose centres of pressure.
#[test]
fn pods_add_their_normal_force_slope() {
    let plain = |pods: &str| {
        let text = common::example_text().replace(
            "[rocket.drag]               # plain estimates for a smooth 76 mm airframe\npower_off = 0.48\npower_on = 0.42",
            "[rocket.drag]\nestimate = true",
        );
        format!("{text}\n{pods}")
    };
    let without = temp_mission("pods-none", &plain(""));
    let with = temp_mission(
        "pods-plain",
        &plain(
            r#"[[rocket.pods]]
name = "pod"
count = 3
radial_position = "60 mm"
position = "20 in"
mass = "0.1 kg"
center_of_mass = "6 in"
inertia_axial = "0.0001 kg m^2"
inertia_transverse = "0.002 kg m^2"
[rocket.pods.nose]
shape = "conical"
length = "4 in"
diameter = "38 mm"
[[rocket.pods.body_tubes]]
position = "4 in"
length = "8 in"
diameter = "38 mm"
"#,
        ),
    );
    let (_, a) = apogee_mission::load(&without).unwrap_or_else(|e| panic!("{e}"));
    let (_, b) = apogee_mission::load(&with).unwrap_or_else(|e| panic!("{e}"));
    let (ta, tb) = (&a.vehicle.aero.table, &b.vehicle.aero.table);
    let slope = 3.0 * 2.0 * (0.038f64 / 0.076).powi(2);
    let m = 0.3;
    assert!(((tb.cn_alpha0(m) - ta.cn_alpha0(m)) - slope).abs() < 1e-9);
    // A conical nose's centre of pressure is 2/3 of its length from its tip.
    let x_pods = 20.0 * 0.0254 + 2.0 / 3.0 * 4.0 * 0.0254;
    let moment = tb.cn_alpha0(m) * tb.x_cp0(m) - ta.cn_alpha0(m) * ta.x_cp0(m);
    assert!((moment / slope - x_pods).abs() < 1e-9, "{}", moment / slope);
    // And their drag: friction, the noses' pressure and their bases.
    assert!(tb.cd0(m, false) > ta.cd0(m, false) + 0.05);
}

fn load_err(tag: &str, text: &str) -> String {
    match apogee_mission::load(&temp_mission(tag, text)) {
        Ok(_) => panic!("{tag}: loaded"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_pod_sets_are_refused_with_the_field() {
    let ex = example_here();
    let e = load_err(
        "pods-no-motor",
        &ex.replace("[rocket.pods.motor]", "[rocket.pods.not_a_motor]"),
    );
    assert!(e.contains("rocket.pods[0]"), "{e}");
    let no_drag = ex.replace(
        "drag = 0.9                  # one spent booster alone, falling as a point mass\n",
        "",
    );
    let e = load_err("pods-no-drag", &no_drag);
    assert!(
        e.contains("rocket.pods[0].drag") && e.contains("(missing)"),
        "{e}"
    );
    let given = ex.replace(
        "estimate = true\nfinish = \"smooth_paint\"",
        "power_off = 0.5",
    );
    let e = load_err("pods-given-drag", &given);
    assert!(
        e.contains("rocket.pods[0].separation") && e.contains("estimate = true"),
        "{e}"
    );
    let e = load_err("pods-count", &ex.replace("count = 2\n", "count = 0\n"));
    assert!(e.contains("rocket.pods[0].count"), "{e}");
    let e = load_err(
        "pods-name",
        &ex.replace("name = \"booster\"", "name = \"apogee\""),
    );
    assert!(e.contains("rocket.pods[0].name"), "{e}");
    let e = load_err(
        "pods-late",
        &ex.replace("delay = \"0.3 s\" }", "delay = \"0.3 s\" }\nstray = 1"),
    );
    assert!(e.contains("rocket.pods[0].stray"), "{e}");
}

/// A Monte Carlo of the side-boosters example analyses each booster's landing: its columns in flights.csv, its
/// own entry in landing.json and its own KML.
#[test]
fn monte_carlo_analyses_each_boosters_landing() {
    let (dir, flights) = common::run_mc(&example(), 16, "pods-mc");
    let header: Vec<&str> = flights.lines().next().unwrap().split(',').collect();
    for name in ["booster_1", "booster_2"] {
        let i = header
            .iter()
            .position(|c| *c == format!("{name}_landing_distance_m"))
            .unwrap_or_else(|| panic!("no {name} column in {header:?}"));
        // Every flight's boosters land, nearer the pad than the core lands.
        let core = header
            .iter()
            .position(|c| *c == "landing_distance_m")
            .unwrap();
        for row in flights.lines().skip(1) {
            let c: Vec<&str> = row.split(',').collect();
            let (b, k): (f64, f64) = (c[i].parse().unwrap(), c[core].parse().unwrap());
            assert!(
                b.is_finite() && b < k,
                "{name}: {b} m against the core's {k} m"
            );
        }
        assert!(dir.join(format!("landing-{name}.kml")).exists());
    }
    let landing = std::fs::read_to_string(dir.join("landing.json")).unwrap();
    assert!(landing.contains("\"booster_1\"") && landing.contains("\"booster_2\""));
}
