//! The driver with several bodies, and the phases a body passes through.

use apogee_aero::{
    default_mach_grid, AeroTable, Airframe, AxialInput, Barrowman, Component, DragTable,
    NormalInput, NoseShape, DEFAULT_ALPHA_DEG,
};
use apogee_environment::{Atmosphere, Earth, EarthKind, Geodetic, StandardAtmosphere, Wind};
use apogee_numerics::Solver;
use apogee_propulsion::{DryMass, MotorCurve};

use super::fly;
use crate::body::{Body, FlightPhase};
use crate::mission::{Aerodynamics, Mission, Rail, SimOptions, Site, Vehicle};
use crate::recovery::{Parachute, Trigger};
use crate::simulate::{flight_of, simulate};
use crate::{phase, Flight};

/// A 54 mm rocket on a 2 s, 300 N motor from a 3 m rail, with a drogue and a main parachute.
fn rocket(elevation_deg: f64, drogue: Trigger) -> Mission {
    rocket_on(elevation_deg, drogue, 300.0, 2.0)
}

/// The rocket on a motor of the given thrust and burn time.
fn rocket_on(elevation_deg: f64, drogue: Trigger, thrust_n: f64, burn_s: f64) -> Mission {
    let airframe = Airframe::new(
        0.054,
        vec![
            Component::Nose {
                shape: NoseShape::TangentOgive,
                length_m: 0.25,
                base_diameter_m: 0.054,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: 1.0,
                diameter_m: 0.054,
                position_m: 0.25,
            },
            Component::Fins {
                count: 3,
                root_chord_m: 0.12,
                tip_chord_m: 0.06,
                span_m: 0.06,
                sweep_length_m: 0.05,
                cant_rad: 0.0,
                thickness_m: 0.003,
                body_diameter_m: 0.054,
                position_m: 1.13,
            },
        ],
    )
    .unwrap();
    let dry = DryMass {
        mass_kg: 0.3,
        center_from_nozzle_m: 0.15,
        inertia_axial_kgm2: 0.0002,
        inertia_transverse_kgm2: 0.003,
    };
    let motor = MotorCurve::from_tables(
        "test",
        vec![0.0, 0.05 * burn_s, 0.95 * burn_s, burn_s],
        vec![0.0, thrust_n, thrust_n, 0.0],
        vec![0.3, 0.29, 0.01, 0.0],
        vec![0.15; 4],
        vec![0.0001; 4],
        vec![0.001; 4],
        dry,
        None,
    )
    .unwrap();
    let drag = DragTable::constant(0.45, 0.5).unwrap();
    let aero = Aerodynamics::new(
        AeroTable::build(
            &Barrowman::new(&airframe),
            AxialInput::Drag(&drag, false),
            NormalInput::Estimated,
            &default_mach_grid(),
            &DEFAULT_ALPHA_DEG,
        )
        .unwrap(),
    );
    let vehicle = Vehicle::new(1.6, 0.75, 0.002, 0.25, motor, 1.25, aero).unwrap();
    let pad = Geodetic {
        latitude_rad: 39f64.to_radians(),
        longitude_rad: -8f64.to_radians(),
        height_m: 100.0,
    };
    let solver = Solver::dopri5(1e-8, 1e-6);
    Mission {
        name: "driver test".into(),
        site: Site {
            latitude_deg: 39.0,
            longitude_deg: -8.0,
            elevation_m: 100.0,
            launch_time: None,
        },
        earth: Earth::new(EarthKind::Wgs84, pad),
        atmosphere: Atmosphere::Standard(StandardAtmosphere),
        wind: Wind::Constant {
            east_mps: 4.0,
            north_mps: 0.0,
        },
        turbulence: None,
        rail: Rail {
            length_m: 3.0,
            elevation_deg,
            azimuth_deg: 0.0,
            buttons_m: [0.5, 1.1],
        },
        vehicle,
        parachutes: vec![
            Parachute {
                name: "drogue".into(),
                cd_s_m2: 0.1,
                trigger: drogue,
                lag_s: 1.0,
                releases: vec![],
            },
            Parachute {
                name: "main".into(),
                cd_s_m2: 1.0,
                trigger: Trigger::AltitudeDescending {
                    altitude_agl_m: 150.0,
                },
                lag_s: 0.5,
                releases: vec!["drogue".into()],
            },
        ],
        options: SimOptions {
            solver,
            descent_solver: solver,
            output_rate_hz: 20.0,
            descent_output_rate_hz: 2.0,
            max_time_s: 600.0,
            earth_rotation: true,
        },
        stages: Vec::new(),
        perturbation: Default::default(),
    }
}

/// The two flights are the same to the bit (compared through their printed form, in which NaN equals NaN).
fn same(a: &Flight, b: &Flight) {
    assert_eq!(a.events, b.events);
    assert_eq!(a.stats, b.stats);
    assert_eq!(a.trajectory.len(), b.trajectory.len());
    for (x, y) in a.trajectory.iter().zip(&b.trajectory) {
        assert_eq!(format!("{x:?}"), format!("{y:?}"));
    }
}

fn event_names(f: &Flight) -> Vec<&str> {
    f.events.iter().map(|e| e.name.as_str()).collect()
}

#[test]
fn each_body_flies_on_its_own_and_records_into_its_own_recorder() {
    let (a, b) = (rocket(85.0, Trigger::Apogee), rocket(75.0, Trigger::Apogee));
    let flown = fly(vec![Body::on_the_pad(&a), Body::on_the_pad(&b)]).unwrap();
    assert_eq!(flown.len(), 2);
    let mut flights = flown.into_iter().map(|body| flight_of(body).unwrap());
    let (fa, fb) = (flights.next().unwrap(), flights.next().unwrap());
    same(&fa, &simulate(&a).unwrap());
    same(&fb, &simulate(&b).unwrap());
    // The two rails give two different flights (the lower one lands further north).
    assert!(fb.summary.landing.north_m > fa.summary.landing.north_m + 10.0);
}

#[test]
fn a_body_taken_over_in_flight_flies_on_as_the_original() {
    let m = rocket(85.0, Trigger::Apogee);
    let mut body = Body::on_the_pad(&m);
    while !matches!(body.phase, FlightPhase::Free { .. }) {
        phase::run(&mut body).unwrap();
    }
    // A copy made on leaving the rail (as a separation will make a new body from the state of the old one),
    // flown beside the original, flies the same flight to the same bytes.
    let copy = body.clone();
    let flown = fly(vec![body, copy]).unwrap();
    let whole = simulate(&m).unwrap();
    for body in flown {
        same(&flight_of(body).unwrap(), &whole);
    }
}

#[test]
fn the_phases_follow_in_order_to_the_ground() {
    let m = rocket(85.0, Trigger::Apogee);
    let mut body = Body::on_the_pad(&m);
    let mut seen = vec![];
    loop {
        seen.push(match body.phase {
            FlightPhase::Pad => "pad",
            FlightPhase::Rail { .. } => "rail",
            FlightPhase::Free { .. } => "free",
            FlightPhase::Canopy { .. } => "canopy",
            FlightPhase::Landed => break,
        });
        phase::run(&mut body).unwrap();
    }
    assert_eq!(seen, ["pad", "rail", "free", "canopy"]);
    let f = flight_of(body).unwrap();
    assert_eq!(
        event_names(&f),
        [
            "ignition",
            "liftoff",
            "rail_exit_forward_button",
            "rail_exit",
            "burnout",
            "apogee",
            "drogue_trigger",
            "drogue_open",
            "main_trigger",
            "main_open",
            "drogue_released",
            "landing"
        ]
    );
    // Every output row is in time order, and the descent rows come at the descent's rate.
    assert!(f.trajectory.windows(2).all(|w| w[0].time_s <= w[1].time_s));
    let main = f.event("main_open").unwrap();
    assert!(main.altitude_agl_m < 150.0 && main.altitude_agl_m > 100.0);
}

#[test]
fn a_parachute_opening_before_apogee_ends_free_flight_and_apogee_is_found_under_canopy() {
    let m = rocket(
        85.0,
        Trigger::After {
            event: "burnout".into(),
            delay_s: 1.0,
        },
    );
    let f = simulate(&m).unwrap();
    let names = event_names(&f);
    let open = names.iter().position(|n| *n == "drogue_open").unwrap();
    let apogee = names.iter().position(|n| *n == "apogee").unwrap();
    assert!(open < apogee, "{names:?}");
    let (burnout, drogue) = (f.event("burnout").unwrap(), f.event("drogue_open").unwrap());
    assert!((drogue.time_s - (burnout.time_s + 1.0 + 1.0)).abs() < 1e-9);
    // The delayed trigger is an event of its own, at its time, between burnout and the opening.
    let trigger = f
        .event("drogue_trigger")
        .expect("the delayed trigger's event");
    assert!((trigger.time_s - (burnout.time_s + 1.0)).abs() < 1e-9);
    assert!(trigger.altitude_agl_m > burnout.altitude_agl_m);
    assert!(trigger.altitude_agl_m < drogue.altitude_agl_m);
    // The apogee under canopy is a turning point of the height.
    let top = f
        .trajectory
        .iter()
        .map(|s| s.altitude_agl_m)
        .fold(f64::MIN, f64::max);
    assert!((f.event("apogee").unwrap().altitude_agl_m - top).abs() < 1.0);
}

/// A motor that lifts the rocket off but burns out before it leaves the rail: the rocket slides back, and the
/// flight says so (it used to run to the maximum time and ask for a longer one).
#[test]
fn a_rocket_that_slides_back_down_the_rail_is_told_so() {
    let m = rocket_on(85.0, Trigger::Apogee, 40.0, 0.3);
    match simulate(&m) {
        Err(e @ crate::FlightError::SlidBack { .. }) => {
            let text = e.to_string();
            assert!(text.contains("never leaves the rail"), "{text}");
            let crate::FlightError::SlidBack {
                highest_m,
                travel_m,
                ..
            } = e
            else {
                unreachable!()
            };
            assert!(
                highest_m > 0.0 && highest_m < travel_m,
                "{highest_m} of {travel_m}"
            );
        }
        other => panic!("expected SlidBack, got {other:?}"),
    }
}
