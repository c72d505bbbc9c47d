//! Check-case 17 of NASA/TM-2015-218675, "two-stage rocket to orbit": Eric Queen's conceptual, unguided two-stage
//! vehicle (NESC `two-stage_package`, README "Two-stage-to-orbit, open-loop, rocket model", Jackson 2014) launched
//! eastward from the equator over the rotating WGS84 Earth with J2 gravitation, as force-and-moment models on the
//! rocket's rigid-body core ([`crate::rigid_body`]), the same core and integration segments as cases 1-10.
//!
//! The models are read from the case's DAVE-ML files (`nesc/models/twostage_*.dml`, [`super::daveml`]):
//! - propulsion (`twostage_prop.dml`): thrust `stg1maxThrust` or `stg2maxThrust` along body x while a stage fires,
//!   propellant flow `massDot` = thrust / (isp 9.8066) (the file's MathML, with its constant 9.8066), no thrust
//!   moments; each stage burns until its propellant is spent (README: "Both stages should burn until prop is
//!   depleted"; never both at once);
//! - mass properties (`twostage_inertia.dml`): mass, Ixx, Iyy = Izz and the centre of mass interpolated linearly
//!   in the remaining-propellant fraction between the full and empty values of the stack (before staging) or of
//!   the second stage (after), the moment reference centre moving from `fullVehXref` to `stg2Xref` at staging
//!   (variables XMASS, XIXX, XIYY, XIZZ, vrsPositionOfCM_X, vrsPositionOfMrc_X, DXCG);
//! - aerodynamics (`twostage_aero.dml`): CL(alpha), CD(total alpha), CY(beta), Cm(alpha), Cn(beta), Cl = 0 on
//!   S = `sref`, c = `cbar`, b = `bspan`; lift and drag in stability axes (lift normal to the flight path, drag
//!   along it, README table 2), side force on body y; moments about the moment reference centre, carried to the
//!   centre of mass with the offset DXCG (M_cg = M_mrc + r x F, r from the centre of mass to the reference
//!   centre).
//!
//! **Attitude.** The vehicle is "stable but unguided" (README): no attitude program, no control; it flies its
//! initial attitude under its aerodynamic moments only.
//!
//! **Staging.** Neither the models nor the TM's case description, as far as the public record shows, fix when the
//! first stage is dropped and the second lit; the NASA tools differ there (the other tools' files of this case,
//! not in the reference folder, light the second stage earlier). Apogee follows the one NASA file at hand,
//! `Atmos_17_sim_06.csv`: its aerodynamic moment keeps the arm of the full stack's reference centre through the
//! whole coast (M/Fz = 27.0 ft from burnout to 134.1 s) and its acceleration jumps to the second stage's thrust in
//! the step from 134.0 to 134.1 s, a quarter of the way in. So the first stage burns out when its propellant is
//! spent (37.38 s), and the first stage is dropped and the second lit together at [`STAGING_S`]; the second burns
//! out when its propellant is spent.
//!
//! **Variable mass.** The TM's equations of motion are those of a rigid body (vol. I sect. 4), the mass properties
//! being inputs that vary in time: I dw/dt = M - w x I w, without a dI/dt term. sim_06 agrees: its pitch-rate
//! change over the second-stage burn is the integral of its reported pitching moment over the inertia to 0.3%.
//! The model therefore gives the core zero inertia rates.

use std::path::Path;

use apogee_environment::StandardAtmosphere;
use nalgebra::Vector3;

use super::daveml::{DaveMl, Table1};
use super::run::{fly_on_grid, CaseRun};
use super::scenario::{AeroModel, CaseVehicle, EarthModel, EarthShape, Scenario, WindModel};
use super::vehicle::kinematics;
use super::CheckCaseError;
use crate::rigid_body::{self, FrameEffects, Loads, MassProperties, STATES};

/// The time \[s\] at which the first stage is dropped and the second lit, read off sim_06 (module docs): its
/// speed rises by 33.2 ft/s^2 on average over the step 134.0-134.1 s, against -8.7 before and 155.6 after, so
/// thrust began 0.0745 s before 134.1 s.
pub const STAGING_S: f64 = 134.075;

/// Duration of the case \[s\] (the NASA file ends at 200 s).
pub const DURATION_S: f64 = 200.0;

/// WGS84 rotation rate \[rad/s\] (TR8350.2 table 3.1).
const OMEGA_E: f64 = 7.292_115e-5;

/// Full and empty values of one stage set of the inertia model.
#[derive(Debug, Clone, Copy, PartialEq)]
struct StageMass {
    mass_full: f64,
    mass_empty: f64,
    ixx_full: f64,
    ixx_empty: f64,
    iyy_full: f64,
    iyy_empty: f64,
    xcg_full: f64,
    xcg_empty: f64,
    /// Moment reference centre, m aft of the nose.
    x_mrc: f64,
}

impl StageMass {
    /// Propellant capacity \[kg\] (stg1maxFuel / stg2maxFuel: full minus empty mass).
    fn capacity(&self) -> f64 {
        self.mass_full - self.mass_empty
    }

    /// Mass properties and the centre of mass's offset forward of the reference centre (DXCG) \[m\], with `used`
    /// kg of propellant spent: value = empty + (full - empty) frac, frac = (capacity - used)/capacity.
    fn at(&self, used: f64) -> (MassProperties, f64) {
        let cap = self.capacity();
        let frac = ((cap - used) / cap).clamp(0.0, 1.0);
        let lerp = |full: f64, empty: f64| empty + (full - empty) * frac;
        let iyy = lerp(self.iyy_full, self.iyy_empty);
        let mass = MassProperties {
            mass_kg: lerp(self.mass_full, self.mass_empty),
            inertia_kgm2: Vector3::new(lerp(self.ixx_full, self.ixx_empty), iyy, iyy),
            inertia_rate_kgm2_s: Vector3::zeros(),
        };
        (mass, self.x_mrc - lerp(self.xcg_full, self.xcg_empty))
    }
}

/// The case-17 vehicle: its three DAVE-ML models.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoStage {
    thrust: [f64; 2],
    mass_flow: [f64; 2],
    stages: [StageMass; 2],
    sref: f64,
    cbar: f64,
    bspan: f64,
    cl: Table1,
    cd: Table1,
    cy: Table1,
    cm: Table1,
    cn: Table1,
}

/// What fires and what is attached over one integration segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The stack, first stage firing.
    FirstBurn,
    /// The stack coasting, first stage spent.
    Coast,
    /// Second stage alone, firing.
    SecondBurn,
    /// Second stage alone, spent.
    SecondCoast,
}

impl TwoStage {
    /// Reads `twostage_aero.dml`, `twostage_inertia.dml`, `twostage_prop.dml` from `models_dir`.
    pub fn read(models_dir: &Path) -> Result<Self, CheckCaseError> {
        let aero = DaveMl::read(&models_dir.join("twostage_aero.dml"))?;
        let inertia = DaveMl::read(&models_dir.join("twostage_inertia.dml"))?;
        let prop = DaveMl::read(&models_dir.join("twostage_prop.dml"))?;
        let i = |id: &str| inertia.constant(id);
        let stage = |n: u32, x_mrc: &str| -> Result<StageMass, CheckCaseError> {
            Ok(StageMass {
                mass_full: i(&format!("stg{n}igniteMass"))?,
                mass_empty: i(&format!("stg{n}burnoutMass"))?,
                ixx_full: i(&format!("stg{n}igniteIxx"))?,
                ixx_empty: i(&format!("stg{n}burnoutIxx"))?,
                iyy_full: i(&format!("stg{n}igniteIyy"))?,
                iyy_empty: i(&format!("stg{n}burnoutIyy"))?,
                xcg_full: i(&format!("vrsStg{n}igniteXCG"))?,
                xcg_empty: i(&format!("vrsStg{n}burnoutXCG"))?,
                x_mrc: i(x_mrc)?,
            })
        };
        // massDot = thrust / (isp * 9.8066), twostage_prop.dml (Rev A: divide, not quotient).
        let g_isp = 9.8066;
        let thrust = [
            prop.constant("stg1maxThrust")?,
            prop.constant("stg2maxThrust")?,
        ];
        let isp = [prop.constant("stg1isp")?, prop.constant("stg2isp")?];
        Ok(Self {
            thrust,
            mass_flow: [thrust[0] / (isp[0] * g_isp), thrust[1] / (isp[1] * g_isp)],
            stages: [stage(1, "fullVehXref")?, stage(2, "stg2Xref")?],
            sref: aero.constant("sref")?,
            cbar: aero.constant("cbar")?,
            bspan: aero.constant("bspan")?,
            cl: aero.table("totalCoefficientOfLift")?,
            cd: aero.table("totalCoefficientOfDrag")?,
            cy: aero.table("aeroBodyForceCoefficient_Y")?,
            cm: aero.table("aeroBodyMomentCoefficient_Pitch")?,
            cn: aero.table("aeroBodyMomentCoefficient_Yaw")?,
        })
    }

    /// First-stage burnout \[s\]: its propellant over its flow.
    pub fn first_burnout_s(&self) -> f64 {
        self.stages[0].capacity() / self.mass_flow[0]
    }

    /// Second-stage burnout \[s\].
    pub fn second_burnout_s(&self) -> f64 {
        STAGING_S + self.stages[1].capacity() / self.mass_flow[1]
    }

    /// The times at which the phase changes, in order.
    pub fn events(&self) -> [f64; 3] {
        [self.first_burnout_s(), STAGING_S, self.second_burnout_s()]
    }

    /// The phase at time `t` (at an event, the phase that begins there).
    pub fn phase(&self, t: f64) -> Phase {
        if t < self.first_burnout_s() {
            Phase::FirstBurn
        } else if t < STAGING_S {
            Phase::Coast
        } else if t < self.second_burnout_s() {
            Phase::SecondBurn
        } else {
            Phase::SecondCoast
        }
    }

    /// Thrust \[N\] and mass properties with DXCG \[m\] in `phase` at time `t`.
    fn propulsion_and_mass(&self, phase: Phase, t: f64) -> (f64, MassProperties, f64) {
        let cap1 = self.stages[0].capacity();
        match phase {
            Phase::FirstBurn | Phase::Coast => {
                let used = (self.mass_flow[0] * t).min(cap1);
                let thrust = if phase == Phase::FirstBurn {
                    self.thrust[0]
                } else {
                    0.0
                };
                let (m, dx) = self.stages[0].at(used);
                (thrust, m, dx)
            }
            Phase::SecondBurn | Phase::SecondCoast => {
                let used = (self.mass_flow[1] * (t - STAGING_S)).max(0.0);
                let thrust = if phase == Phase::SecondBurn {
                    self.thrust[1]
                } else {
                    0.0
                };
                let (m, dx) = self.stages[1].at(used);
                (thrust, m, dx)
            }
        }
    }

    /// Aerodynamic force and moment about the centre of mass, body axes, for the air-relative velocity `v_air_b`
    /// (body axes) at density `rho`, with the centre of mass `dxcg` m forward of the reference centre.
    pub fn aero(&self, v_air_b: &Vector3<f64>, rho: f64, dxcg: f64) -> Loads {
        let speed = v_air_b.norm();
        if speed == 0.0 {
            return Loads::none();
        }
        // Angle of attack and sideslip (Stevens et al. 2016 eq. 2.3-6): alpha = atan(w/u), beta = asin(v/V).
        let alpha = v_air_b.z.atan2(v_air_b.x);
        let beta = (v_air_b.y / speed).clamp(-1.0, 1.0).asin();
        let (a_deg, b_deg) = (alpha.to_degrees(), beta.to_degrees());
        // alphaT = sqrt(alpha^2 + beta^2) (twostage_aero.dml, variable alphaT).
        let alpha_t = a_deg.hypot(b_deg);
        let qs = 0.5 * rho * speed * speed * self.sref;
        let (lift, drag) = (qs * self.cl.at(a_deg), qs * self.cd.at(alpha_t));
        // Stability axes -> body (Stevens et al. eq. 2.3-2 with beta = 0 for lift and drag).
        let (sa, ca) = alpha.sin_cos();
        let force = Vector3::new(
            -drag * ca + lift * sa,
            qs * self.cy.at(b_deg),
            -drag * sa - lift * ca,
        );
        let m_mrc = Vector3::new(
            0.0,
            qs * self.cbar * self.cm.at(a_deg),
            qs * self.bspan * self.cn.at(b_deg),
        );
        // The reference centre lies dxcg behind the centre of mass: r = (-dxcg, 0, 0).
        let r = Vector3::new(-dxcg, 0.0, 0.0);
        Loads {
            force_body_n: force,
            moment_body_nm: m_mrc + r.cross(&force),
        }
    }

    /// State derivative in `phase` at time `t`.
    pub fn derivative(
        &self,
        s: &Scenario,
        phase: Phase,
        t: f64,
        y: &[f64; STATES],
    ) -> [f64; STATES] {
        let k = kinematics(s, y);
        let (thrust, mass, dxcg) = self.propulsion_and_mass(phase, t);
        let rho = StandardAtmosphere.at(k.lat_lon_h.2).density_kg_m3;
        // Still air turning with the Earth: the air-relative velocity is the Earth-relative one.
        let v_air_b = k.c_eb.transpose() * rigid_body::velocity(y);
        let aero = self.aero(&v_air_b, rho, dxcg);
        let loads = Loads {
            force_body_n: aero.force_body_n + Vector3::new(thrust, 0.0, 0.0),
            moment_body_nm: aero.moment_body_nm,
        };
        let omega = Vector3::new(0.0, 0.0, s.earth.rotation_rate);
        let frame = FrameEffects {
            gravity_mps2: k.gravitation - omega.cross(&omega.cross(&k.r_ecef)),
            omega_earth_radps: omega,
        };
        rigid_body::derivative(y, &k.c_eb, &mass, &loads, &frame)
    }

    /// The case's scenario: launch from latitude 0, longitude 0, sea level, heading east (yaw 90 deg) pitched up
    /// 55.22 deg, rising at 0.1 m/s, at rest relative to the Earth in rotation (inertial pitch rate -Omega_E, body
    /// y pointing south), WGS84 with J2, still air; the initial state of sim_06's first row. `vehicle` holds the
    /// lift-off mass properties (the case's loads come from [`TwoStage::derivative`]).
    pub fn scenario(&self) -> Scenario {
        let (m, _) = self.stages[0].at(0.0);
        let deg = std::f64::consts::PI / 180.0;
        Scenario {
            case: 17,
            name: "two-stage rocket to orbit",
            earth: EarthModel {
                shape: EarthShape::Wgs84J2,
                rotation_rate: OMEGA_E,
            },
            vehicle: CaseVehicle {
                mass_kg: m.mass_kg,
                inertia_kg_m2: [m.inertia_kgm2.x, m.inertia_kgm2.y, m.inertia_kgm2.z],
                aero: AeroModel::None,
            },
            wind: WindModel::Calm,
            lat_lon_rad: [0.0, 0.0],
            altitude_m: 0.0,
            v_ned_mps: [0.0, 0.0, -0.1],
            euler_rad: [0.0, 55.22 * deg, 90.0 * deg],
            body_rates_radps: [0.0, -OMEGA_E, 0.0],
            duration_s: DURATION_S,
        }
    }
}

/// Runs check-case 17 with the DAVE-ML models of `reference_dir/nesc/models/`: adaptive Dormand-Prince 5(4) at
/// relative tolerance 1e-11 through the segment integration of cases 1-10, a segment ending at every output time
/// and at every burnout and staging, each segment in one phase.
pub fn run_two_stage(reference_dir: &Path) -> Result<CaseRun, CheckCaseError> {
    let model = TwoStage::read(&reference_dir.join("nesc").join("models"))?;
    let s = model.scenario();
    let d = s;
    fly_on_grid(s, &model.events(), |mid, t, y| {
        model.derivative(&d, model.phase(mid), t, y)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> TwoStage {
        let st = |m: f64| StageMass {
            mass_full: m,
            mass_empty: m / 2.0,
            ixx_full: 2.0,
            ixx_empty: 1.0,
            iyy_full: 20.0,
            iyy_empty: 10.0,
            xcg_full: 10.0,
            xcg_empty: 8.0,
            x_mrc: 10.0,
        };
        let t = |b: Vec<f64>, v: Vec<f64>| Table1 {
            breakpoints: b,
            values: v,
        };
        TwoStage {
            thrust: [1.0, 1.0],
            mass_flow: [1.0, 1.0],
            stages: [st(4.0), st(2.0)],
            sref: 1.0,
            cbar: 1.0,
            bspan: 1.0,
            cl: t(vec![-10.0, 10.0], vec![-1.0, 1.0]),
            cd: t(vec![-10.0, 10.0], vec![0.2, 0.2]),
            cy: t(vec![-10.0, 10.0], vec![1.0, -1.0]),
            cm: t(vec![-20.0, 20.0], vec![0.6, -0.6]),
            cn: t(vec![-20.0, 20.0], vec![-0.6, 0.6]),
        }
    }

    /// Along the axis only drag acts; at positive alpha lift points up (-z) and the restoring moment is nose down
    /// about a centre of mass at the reference centre.
    #[test]
    fn aero_signs() {
        let m = model();
        let l = m.aero(&Vector3::new(10.0, 0.0, 0.0), 2.0, 0.0);
        assert!((l.force_body_n - Vector3::new(-20.0, 0.0, 0.0)).norm() < 1e-12);
        let a = 5f64.to_radians();
        let l = m.aero(&Vector3::new(10.0 * a.cos(), 0.0, 10.0 * a.sin()), 2.0, 0.0);
        assert!(l.force_body_n.z < 0.0 && l.moment_body_nm.y < 0.0, "{l:?}");
        // A centre of mass ahead of the reference centre adds a nose-down moment from the upward normal force.
        let l2 = m.aero(&Vector3::new(10.0 * a.cos(), 0.0, 10.0 * a.sin()), 2.0, 1.0);
        assert!(
            (l2.moment_body_nm.y - (l.moment_body_nm.y + l.force_body_n.z)).abs() < 1e-12,
            "{l2:?}"
        );
    }

    #[test]
    fn mass_follows_the_propellant() {
        let m = model();
        let (full, dx) = m.stages[0].at(0.0);
        assert_eq!((full.mass_kg, full.inertia_kgm2.y, dx), (4.0, 20.0, 0.0));
        let (empty, dx) = m.stages[0].at(2.0);
        assert_eq!((empty.mass_kg, empty.inertia_kgm2.z, dx), (2.0, 10.0, 2.0));
    }
}
