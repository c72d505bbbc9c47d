//! Airframe parts beyond the nose, tubes and fins: tube fins, and a component's own drag coefficient
//! (`drag_override`), read from the mission and felt in the aerodynamic table.

mod common;

use common::temp_mission;

/// The first-flight example with its drag estimated and `extra` appended to `[rocket]`'s tables.
fn estimated_with(extra: &str) -> String {
    let text = common::example_text().replace(
        "[rocket.drag]               # plain estimates for a smooth 76 mm airframe\npower_off = 0.48\npower_on = 0.42",
        "[rocket.drag]\nestimate = true",
    );
    format!("{text}\n{extra}")
}

/// Six tube fins of the body's diameter add Ribner's ring-airfoil slope, 2 pi^2 r c AR' / (1 + AR') per tube
/// with AR = 2 r / c and AR' = 2 AR / pi (Ribner 1947, eq. 5), at their quarter chord; and drag.
#[test]
fn tube_fins_add_the_ring_airfoil_slope_at_the_quarter_chord() {
    let (_, plain) =
        apogee_mission::load(&temp_mission("tubes-none", &estimated_with(""))).unwrap();
    let tubes = "[[rocket.tube_fins]]\ncount = 6\nlength = \"4 in\"\nouter_diameter = \"76 mm\"\nthickness = \"1 mm\"\nposition = \"50 in\"\n";
    let (_, with) =
        apogee_mission::load(&temp_mission("tubes-six", &estimated_with(tubes))).unwrap();
    let (a, b) = (&plain.vehicle.aero.table, &with.vehicle.aero.table);
    let (r, c) = (0.038 - 0.001, 4.0 * 0.0254);
    let arp = 2.0 * (2.0 * r / c) / std::f64::consts::PI;
    let a_ref = std::f64::consts::PI * 0.038 * 0.038;
    let slope = 6.0 * 2.0 * std::f64::consts::PI.powi(2) * r * c * arp / (1.0 + arp) / a_ref;
    let m = 0.3;
    assert!(((b.cn_alpha0(m) - a.cn_alpha0(m)) - slope).abs() < 1e-9);
    let moment = b.cn_alpha0(m) * b.x_cp0(m) - a.cn_alpha0(m) * a.x_cp0(m);
    assert!((moment / slope - (50.0 * 0.0254 + c / 4.0)).abs() < 1e-9);
    assert!(
        b.cd0(m, false) > a.cd0(m, false) + 0.3,
        "{} {}",
        b.cd0(m, false),
        a.cd0(m, false)
    );
    // A wall as thick as the tube is refused with its field.
    let bad = tubes.replace("\"1 mm\"", "\"40 mm\"");
    let e = apogee_mission::load(&temp_mission("tubes-bad", &estimated_with(&bad))).unwrap_err();
    assert!(
        e.to_string().contains("rocket.tube_fins[0].thickness"),
        "{e}"
    );
}

/// A body tube given a drag coefficient of 0 loses its friction; given 0.1 it carries 0.1 on top; and the key
/// is refused where the drag is a given curve, which is the whole airframe's.
#[test]
fn a_component_drag_override_replaces_its_estimated_drag() {
    let load = |tag: &str, text: &str| apogee_mission::load(&temp_mission(tag, text));
    let (_, plain) = load("override-none", &estimated_with("")).unwrap();
    let with = |cd: &str| {
        estimated_with("").replace(
            "length = \"42 in\"\ndiameter = \"76 mm\"",
            &format!("length = \"42 in\"\ndiameter = \"76 mm\"\ndrag_override = {cd}"),
        )
    };
    let (_, zero) = load("override-zero", &with("0.0")).unwrap();
    let (_, tenth) = load("override-tenth", &with("0.1")).unwrap();
    let m = 0.3;
    let cd = |ms: &apogee_flight::Mission| ms.vehicle.aero.table.cd0(m, false);
    assert!(
        cd(&zero) < cd(&plain) - 0.05,
        "{} {}",
        cd(&zero),
        cd(&plain)
    );
    assert!((cd(&tenth) - cd(&zero) - 0.1).abs() < 1e-12);
    // The normal force is the geometry's either way.
    assert_eq!(
        zero.vehicle.aero.table.cn_alpha0(m),
        plain.vehicle.aero.table.cn_alpha0(m)
    );
    let given = common::example_text().replace(
        "length = \"42 in\"\ndiameter = \"76 mm\"",
        "length = \"42 in\"\ndiameter = \"76 mm\"\ndrag_override = 0.1",
    );
    let e = load("override-given", &given).unwrap_err().to_string();
    assert!(
        e.contains("rocket.body_tubes[0].drag_override") && e.contains("estimate = true"),
        "{e}"
    );
}

/// A fin set's own edge profile and a component's own finish change the estimated drag, and are refused where
/// the drag is a given curve.
#[test]
fn a_fin_sets_profile_and_a_components_finish_are_its_own() {
    let load = |tag: &str, text: &str| apogee_mission::load(&temp_mission(tag, text));
    let m = 0.3;
    let cd = |ms: &apogee_flight::Mission| ms.vehicle.aero.table.cd0(m, false);
    let (_, plain) = load("own-plain", &estimated_with("")).unwrap();
    let fins = |key: &str| {
        estimated_with("").replace(
            "position = \"48 in\"",
            &format!("position = \"48 in\"\n{key}"),
        )
    };
    let (_, airfoil) = load("own-airfoil", &fins("profile = \"airfoil\"")).unwrap();
    let (_, rough) = load("own-rough", &fins("finish = \"rough\"")).unwrap();
    // Square edges (the default) have more pressure drag than an airfoil; a rough fin more friction.
    assert!(cd(&airfoil) < cd(&plain), "{} {}", cd(&airfoil), cd(&plain));
    assert!(cd(&rough) > cd(&plain), "{} {}", cd(&rough), cd(&plain));
    let e = load("own-bad", &fins("profile = \"wedge\""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("rocket.fins[0].profile"), "{e}");
    let given = common::example_text().replace(
        "position = \"48 in\"",
        "position = \"48 in\"\nfinish = \"rough\"",
    );
    let e = load("own-given", &given).unwrap_err().to_string();
    assert!(
        e.contains("rocket.fins[0].finish") && e.contains("estimate = true"),
        "{e}"
    );
}
