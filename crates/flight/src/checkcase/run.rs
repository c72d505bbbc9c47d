//! Runs a check-case and samples its time history at 10 Hz, the rate of the NASA files.

use super::scenario::{scenario, Scenario};
use super::units::FT;
use super::vehicle::{derivative, euler_angles, inertial_rates, initial_state, kinematics};
use super::CheckCaseError;
use crate::rigid_body::normalise;
use crate::segment::{advance, no_step_tap, Equations, OutputGrid};
use apogee_numerics::Solver;

/// Output interval \[s\] (the NASA check-case files are written at 10 Hz).
pub const OUTPUT_INTERVAL_S: f64 = 0.1;

/// One output instant, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseSample {
    /// Time \[s\].
    pub t: f64,
    /// Altitude above the ellipsoid (or sphere) \[m\].
    pub altitude_m: f64,
    /// Latitude \[rad\] (geodetic, or geocentric on the sphere).
    pub latitude_rad: f64,
    /// Longitude \[rad\].
    pub longitude_rad: f64,
    /// Earth-relative velocity north, east, down \[m/s\].
    pub v_ned_mps: [f64; 3],
    /// Euler angles roll phi, pitch theta, yaw psi w.r.t. local NED \[rad\].
    pub euler_rad: [f64; 3],
    /// Body rates p, q, r w.r.t. inertial space \[rad/s\].
    pub body_rates_radps: [f64; 3],
    /// Magnitude of the gravitation \[m/s^2\].
    pub gravity_mps2: f64,
}

impl CaseSample {
    /// The value of a NASA column (`altitudeMsl_ft`, `latitude_deg`, `longitude_deg`,
    /// `feVelocity_ft_s_X|Y|Z`, `eulerAngle_deg_Roll|Pitch|Yaw`,
    /// `bodyAngularRateWrtEi_deg_s_Roll|Pitch|Yaw`, `localGravity_ft_s2`) in the NASA units.
    pub fn nasa(&self, column: &str) -> Option<f64> {
        let d = f64::to_degrees;
        Some(match column {
            "altitudeMsl_ft" => self.altitude_m / FT,
            "latitude_deg" => d(self.latitude_rad),
            "longitude_deg" => d(self.longitude_rad),
            "feVelocity_ft_s_X" => self.v_ned_mps[0] / FT,
            "feVelocity_ft_s_Y" => self.v_ned_mps[1] / FT,
            "feVelocity_ft_s_Z" => self.v_ned_mps[2] / FT,
            "eulerAngle_deg_Roll" => d(self.euler_rad[0]),
            "eulerAngle_deg_Pitch" => d(self.euler_rad[1]),
            "eulerAngle_deg_Yaw" => d(self.euler_rad[2]),
            "bodyAngularRateWrtEi_deg_s_Roll" => d(self.body_rates_radps[0]),
            "bodyAngularRateWrtEi_deg_s_Pitch" => d(self.body_rates_radps[1]),
            "bodyAngularRateWrtEi_deg_s_Yaw" => d(self.body_rates_radps[2]),
            "localGravity_ft_s2" => self.gravity_mps2 / FT,
            _ => return None,
        })
    }
}

/// The NASA columns apogee produces, in the order of [`CaseSample::nasa`].
pub const NASA_COLUMNS: [&str; 13] = [
    "altitudeMsl_ft",
    "latitude_deg",
    "longitude_deg",
    "feVelocity_ft_s_X",
    "feVelocity_ft_s_Y",
    "feVelocity_ft_s_Z",
    "eulerAngle_deg_Roll",
    "eulerAngle_deg_Pitch",
    "eulerAngle_deg_Yaw",
    "bodyAngularRateWrtEi_deg_s_Roll",
    "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw",
    "localGravity_ft_s2",
];

/// The time history of one check-case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRun {
    /// The scenario that was run.
    pub scenario: Scenario,
    /// Samples every [`OUTPUT_INTERVAL_S`] from 0 to the case's duration.
    pub samples: Vec<CaseSample>,
}

pub(crate) fn sample(s: &Scenario, t: f64, y: &[f64; 13]) -> CaseSample {
    let k = kinematics(s, y);
    let w = inertial_rates(s, y, &k);
    let (lat, lon, h) = k.lat_lon_h;
    CaseSample {
        t,
        altitude_m: h,
        latitude_rad: lat,
        longitude_rad: lon,
        v_ned_mps: [k.v_ned.x, k.v_ned.y, k.v_ned.z],
        euler_rad: euler_angles(&k),
        body_rates_radps: [w.x, w.y, w.z],
        gravity_mps2: k.gravitation.norm(),
    }
}

/// Runs check-case `n` (1-10) of NASA/TM-2015-218675 with adaptive Dormand-Prince 5(4)
/// (relative tolerance 1e-11), through the segment integration the rocket's phases use, with a segment ending at
/// every output time (so every output state is a step's end, not an interpolation).
pub fn run_case(n: u32) -> Result<CaseRun, CheckCaseError> {
    let s = scenario(n).ok_or(CheckCaseError::UnknownCase(n))?;
    let d = s;
    fly_on_grid(s, &[], |_, t, y| derivative(&d, t, y))
}

/// Flies scenario `s` from its initial state to its duration with adaptive Dormand-Prince 5(4) (relative
/// tolerance 1e-11), a segment ending at every output time and at every time of `breaks` (a model's
/// discontinuities), sampling at the output times. `rhs(mid, t, y)` is the derivative, `mid` the middle of the
/// segment being integrated (a model's phase holds over a segment).
pub(crate) fn fly_on_grid(
    s: Scenario,
    breaks: &[f64],
    rhs: impl Fn(f64, f64, &[f64; 13]) -> [f64; 13],
) -> Result<CaseRun, CheckCaseError> {
    let solver = Solver::dopri5(1e-11, 1e-9);
    let mut y = initial_state(&s);
    let steps = (s.duration_s / OUTPUT_INTERVAL_S).round() as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    samples.push(sample(&s, 0.0, &y));
    // The grid's times are the segments' ends: nothing is read from the dense output in between.
    let mut grid = OutputGrid {
        next: f64::INFINITY,
        dt: OUTPUT_INTERVAL_S,
    };
    for k in 0..steps {
        let t0 = k as f64 * OUTPUT_INTERVAL_S;
        let t1 = (k + 1) as f64 * OUTPUT_INTERVAL_S;
        let mut cuts: Vec<f64> = breaks
            .iter()
            .copied()
            .filter(|e| *e > t0 && *e < t1)
            .collect();
        cuts.push(t1);
        let mut ta = t0;
        for tb in cuts {
            let mid = 0.5 * (ta + tb);
            let stretch = advance(
                &solver,
                0.0,
                Equations {
                    rhs: |t, y: &[f64; 13]| rhs(mid, t, y),
                    events: |_, _: &[f64; 13], _: &mut [f64]| {},
                    project: normalise,
                },
                ta,
                y,
                tb,
                &[],
                &mut grid,
                no_step_tap,
            )?;
            y = stretch.out.y;
            ta = tb;
        }
        samples.push(sample(&s, t1, &y));
    }
    Ok(CaseRun {
        scenario: s,
        samples,
    })
}
