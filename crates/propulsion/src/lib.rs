//! Motor curves for apogee: thrust, mass, centre of mass and inertia of a rocket motor over
//! time.
//!
//! - Thrust-curve readers: RASP `.eng` ([`parse_eng`]), RockSim `.rse` ([`parse_rse`]) and
//!   two-column CSV ([`parse_thrust_csv`]), or [`read_engine_file`] choosing by extension. They
//!   give a [`ThrustCurve`] (thrust against time, linear between points, zero after burnout)
//!   inside an [`EngineFile`] with the motor's description.
//! - Grain models ([`GrainModel`]): how the propellant's centre and inertia evolve as it burns
//!   (BATES grains, a uniformly burning cylinder, a point mass).
//! - [`MotorCurve`]: the one motor type the flight sees. [`MotorCurve::solid`] builds it from a
//!   thrust curve, a propellant mass, the dry motor ([`DryMass`]) and a grain model;
//!   [`MotorCurve::from_tables`] from time tables (a simulated hybrid engine reduces to it).
//!   [`MotorCurve::state`] gives a [`MotorState`] at any time.
//! - Motor classification ([`impulse_class`], [`MotorCurve::classification`]).
//! - OpenRocket's motor digest of a thrust-curve file ([`openrocket_digest`]) and the choice of
//!   a design's motor file from a folder by that digest ([`find_motor`]).
//!
//! Units are SI throughout. Positions on the motor are measured from the nozzle exit toward
//! the nose; time is seconds from ignition.
//!
//! ```
//! use apogee_propulsion::{parse_eng, DryMass, GrainModel, MotorCurve};
//! let eng = parse_eng("K1 54 400 0 0.9 1.6 X\n0.1 900\n2.0 800\n2.2 0\n", "k1.eng")?;
//! let dry = DryMass { mass_kg: 0.7, center_from_nozzle_m: 0.2,
//!                     inertia_axial_kgm2: 1e-3, inertia_transverse_kgm2: 1e-2 };
//! let grain = GrainModel::PointMass { center_from_nozzle_m: 0.2 };
//! let motor = MotorCurve::solid(&eng.name, &eng.curve, 0.9, dry, &grain, None)?;
//! let s = motor.state(1.0);
//! assert!(s.thrust_n > 0.0 && s.mass_kg < 1.6);
//! assert_eq!(motor.state(3.0).thrust_n, 0.0);
//! # Ok::<(), apogee_propulsion::PropulsionError>(())
//! ```

pub mod classification;
pub mod csv_curve;
pub mod digest;
pub mod eng;
pub mod error;
pub mod grain;
pub mod hybrid;
mod interp;
pub mod motor;
pub mod motor_library;
pub mod read;
pub mod rse;
pub mod thrust;

pub use classification::{designation, impulse_class, Designation};
pub use csv_curve::parse_thrust_csv;
pub use digest::{openrocket_digest, MotorDigest};
pub use eng::{parse_eng, EngineFile};
pub use error::PropulsionError;
pub use grain::GrainModel;
pub use motor::{DryMass, MotorCurve, MotorState, SEA_LEVEL_PRESSURE_PA};
pub use motor_library::{find_motor, ChoiceRule, MotorChoice, MotorLibrary};
pub use read::{read_engine_file, ACCEPTED_EXTENSIONS};
pub use rse::parse_rse;
pub use thrust::ThrustCurve;
