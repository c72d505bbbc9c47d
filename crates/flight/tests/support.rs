//! A mission built in code (no files), for tests of the equations of motion.
#![allow(dead_code)]

use apogee_aero::{
    default_mach_grid, AeroTable, Airframe, AxialInput, Barrowman, Component, DragTable,
    NormalInput, NoseShape, DEFAULT_ALPHA_DEG,
};
use apogee_environment::{Atmosphere, Earth, EarthKind, Geodetic, StandardAtmosphere, Wind};
use apogee_flight::{Aerodynamics, Mission, Rail, SimOptions, Site, Vehicle};
use apogee_numerics::{Method, Solver, StepControl};
use apogee_propulsion::{DryMass, MotorCurve};

/// A 10 kg, 0.1 m diameter body with an unpowered "motor"; drag coefficient `cd`.
pub fn simple_mission(latitude_deg: f64, cd: f64, earth: EarthKind, rotation: bool) -> Mission {
    let airframe = Airframe::new(
        0.1,
        vec![
            Component::Nose {
                shape: NoseShape::Conical,
                length_m: 0.3,
                base_diameter_m: 0.1,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: 1.0,
                diameter_m: 0.1,
                position_m: 0.3,
            },
        ],
    )
    .unwrap();
    let dry = DryMass {
        mass_kg: 0.5,
        center_from_nozzle_m: 0.1,
        inertia_axial_kgm2: 0.001,
        inertia_transverse_kgm2: 0.01,
    };
    let motor = MotorCurve::from_tables(
        "none",
        vec![0.0, 1.0],
        vec![0.0, 0.0],
        vec![0.0, 0.0],
        vec![0.1, 0.1],
        vec![0.0, 0.0],
        vec![0.0, 0.0],
        dry,
        None,
    )
    .unwrap();
    let drag = DragTable::constant(cd, cd).unwrap();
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
    let vehicle = Vehicle::new(9.5, 0.7, 0.01, 1.0, motor, 1.3, aero).expect("a valid vehicle");
    let site = Site {
        latitude_deg,
        longitude_deg: 10.0,
        elevation_m: 0.0,
        launch_time: None,
    };
    let pad = Geodetic {
        latitude_rad: latitude_deg.to_radians(),
        longitude_rad: 10f64.to_radians(),
        height_m: 0.0,
    };
    let solver = Solver {
        method: Method::DormandPrince54,
        control: StepControl::Adaptive {
            rtol: 1e-11,
            atol: 1e-9,
            h_init: 0.0,
            h_min: 1e-12,
            h_max: 1.0,
        },
        max_steps: 1_000_000,
    };
    Mission {
        name: "test".into(),
        site,
        earth: Earth::new(earth, pad),
        atmosphere: Atmosphere::Standard(StandardAtmosphere),
        wind: Wind::Calm,
        turbulence: None,
        rail: Rail {
            length_m: 1.0,
            elevation_deg: 90.0,
            azimuth_deg: 0.0,
            buttons_m: [0.5, 1.0],
        },
        vehicle,
        parachutes: vec![],
        options: SimOptions {
            solver,
            descent_solver: solver,
            output_rate_hz: 10.0,
            descent_output_rate_hz: 1.0,
            max_time_s: 1000.0,
            earth_rotation: rotation,
        },
        stages: Vec::new(),
        perturbation: Default::default(),
    }
}
