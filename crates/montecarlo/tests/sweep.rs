//! A launch-sweep cell on a synthetic range: a keep-out zone east of the pad. With the wind from the
//! west the rocket drifts into it; with the wind from the east it does not. The result depends only
//! on the settings and the seed.

use apogee_montecarlo::hazard::{Zone, ZoneKind};
use apogee_montecarlo::runner::Study;
use apogee_montecarlo::sweep::evaluate_cell;
use std::path::PathBuf;

#[test]
fn keep_out_zone_downwind_is_hit_and_upwind_is_not() {
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/monte-carlo/mission.toml"
    ));
    let study = Study::load(&path).unwrap();
    let zone = Zone {
        name: "east of the pad".into(),
        kind: ZoneKind::KeepOut,
        rings: vec![vec![
            [250.0, -5000.0],
            [8000.0, -5000.0],
            [8000.0, 5000.0],
            [250.0, 5000.0],
        ]],
    };
    let zones = [zone];
    let cell = |from: f64| {
        evaluate_cell(
            &study,
            &[("wind.from", from), ("wind.speed", 6.0)],
            40,
            11,
            &zones,
            Some([0.0, 0.0]),
        )
        .unwrap()
    };
    let west = cell(270.0);
    let east = cell(90.0);
    assert_eq!((west.flights, west.failed), (40, 0));
    assert!(west.mean_landing[0] > 300.0, "{:?}", west.mean_landing);
    assert!(east.mean_landing[0] < -300.0, "{:?}", east.mean_landing);
    assert!(west.risk.probability > 0.9, "{:?}", west.risk);
    assert!(east.risk.probability < 0.1, "{:?}", east.risk);
    assert!(west.risk.low > east.risk.high);
    assert_eq!(west.zones[0].inside, west.risk.inside);
    assert!(west.cep[0] > 0.0 && west.cep[0] < west.cep[1] && west.cep[1] <= west.cep[2]);
    assert!(west.target_distance_m > 300.0);
    // The smoothed risk follows the count.
    assert!(
        west.risk_smooth > 0.8 && east.risk_smooth < 0.2,
        "{} {}",
        west.risk_smooth,
        east.risk_smooth
    );
    // The same cell again: the same numbers.
    assert_eq!(cell(270.0), west);
    // A path that does not fit the mission is an error naming it.
    let e = evaluate_cell(&study, &[("wind.nonsense[3]", 1.0)], 4, 1, &zones, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("wind.nonsense[3]"), "{e}");
}

/// With the wind from the west and a keep-out zone east of the pad, the optimiser leans the rail into
/// the wind (an azimuth west of the north-south line) and lowers the risk below that of the
/// vertical-ish nominal setting leaning east.
#[test]
fn optimiser_leans_the_rail_into_the_wind() {
    use apogee_montecarlo::sweep::{objective, optimise_rail, RailLimits};
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/monte-carlo/mission.toml"
    ));
    let study = Study::load(&path).unwrap();
    let zones = [Zone {
        name: "east".into(),
        kind: ZoneKind::KeepOut,
        rings: vec![vec![
            [150.0, -5000.0],
            [8000.0, -5000.0],
            [8000.0, 5000.0],
            [150.0, 5000.0],
        ]],
    }];
    let wind = [("wind.from", 270.0), ("wind.speed", 5.0)];
    let limits = RailLimits {
        elevation_deg: (80.0, 90.0),
        azimuth_deg: (0.0, 360.0),
    };
    let nominal = evaluate_cell(
        &study,
        &[
            wind[0],
            wind[1],
            ("rail.elevation", 86.0),
            ("rail.azimuth", 90.0),
        ],
        24,
        5,
        &zones,
        Some([0.0, 0.0]),
    )
    .unwrap();
    let best = optimise_rail(
        &study,
        &wind,
        (86.0, 90.0),
        limits,
        24,
        5,
        &zones,
        Some([0.0, 0.0]),
        40,
        &|| {},
    )
    .unwrap();
    // The budget is checked before each simplex step, which may use up to three more evaluations.
    assert!(
        best.evaluations <= 43 && best.evaluations >= 3,
        "{}",
        best.evaluations
    );
    let best = best.best;
    let az = best
        .settings
        .iter()
        .find(|(k, _)| k == "rail.azimuth")
        .unwrap()
        .1;
    assert!(
        objective(&best) < objective(&nominal),
        "best {:?} nominal {:?}",
        best.risk,
        nominal.risk
    );
    assert!(best.risk.probability <= nominal.risk.probability);
    assert!(
        az.to_radians().sin() < 0.0,
        "azimuth {az} should point west"
    );
}
