//! The rocket's force-and-moment models on the rigid-body core ([`crate::rigid_body`]), and its 3-DOF descent.
//!
//! Ascent: the 6-DOF state and its equations are the core's (world frame of [`apogee_environment::Earth`]: the
//! pad's east-north-up axes over a flat Earth, or ECEF axes offset to the pad for WGS84, turning with the Earth
//! when `earth_rotation` is on; Euler's equations on the inertial rate, with the variable-mass dI/dt term). This
//! module gives the core the rocket's loads: thrust along the body axis (the thrust curve already contains the
//! momentum flux of the exhaust), the aerodynamic force and moment, and the jet damping -mdot l_e^2 w on the
//! transverse axes, l_e the distance from the centre of mass to the nozzle exit (Cornelisse, Schoyer & Wakker
//! 1979, "Rocket Propulsion and Spaceflight Dynamics", sec. 11.2); and its mass properties and frame effects
//! (normal gravity, which contains the centrifugal term, and the Earth's rate).
//!
//! Aerodynamic forces, from the mission's [`apogee_aero::AeroTable`] at the Mach number and total angle of attack
//! of the air velocity at the centre of mass (power on while the motor burns): axial force -q A C_A along the body
//! axis; normal force q A C_N against the lateral air velocity, acting at the table's centre of pressure; pitch and
//! yaw damping linear in the body rates, each lifting surface seeing the extra lateral velocity w x (X_i - x_cg)
//! (the "local angle of attack" of Barrowman 1967, sec. 5, as in RocketPy, Ceotto et al. 2021, J. Aerosp. Eng.
//! 34(6)), transferred to the moving centre of mass through the table's moments; roll forcing from fin cant and
//! roll damping (OpenRocket technical documentation, Niskanen 2013, eqs. 3.66-3.70).
//!
//! Descent: 3-DOF point mass, state (6) r, v; drag of the body (power-off C_D, power-on while the motor burns) plus
//! the open parachutes' C_D S, against the air-relative velocity, and the thrust of a motor still burning.

use apogee_environment::{AirState, Local};
use nalgebra::{Matrix3, Vector3};

use crate::mass::MassState;
use crate::mission::{Mission, Vehicle};
use crate::rigid_body::{self, FrameEffects, Loads, MassProperties};

pub const ASCENT_STATES: usize = rigid_body::STATES;
pub const DESCENT_STATES: usize = 6;

/// Everything the derivative computed, for output rows and summaries.
#[derive(Debug, Clone, Copy)]
pub struct Diagnostics {
    pub mass: MassState,
    pub local: Local,
    pub air: AirState,
    pub thrust_n: f64,
    pub drag_n: f64,
    pub airspeed_mps: f64,
    pub mach: f64,
    pub alpha_rad: f64,
    pub dynamic_pressure_pa: f64,
    pub accel_world: Vector3<f64>,
    pub cp_m: f64,
    pub static_margin_cal: f64,
}

/// Cached per-flight constants of the ascent equations.
pub struct Ascent<'a> {
    m: &'a Mission,
    vehicle: &'a Vehicle,
    area: f64,
    diameter: f64,
    /// Earth's rotation vector in world axes (zero when rotation is off).
    omega_earth: Vector3<f64>,
    /// What the last evaluation found that the running maxima need.
    last: std::cell::Cell<Evaluated>,
}

/// The values of one evaluation of the ascent equations that the running maxima read: at the end of an
/// accepted step they are the step's last evaluation's (FSAL), so the maxima need no evaluation of their own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluated {
    pub t: f64,
    /// The state's velocity (the evaluation is the step end's only if it is the same).
    pub velocity: [f64; 3],
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub accel_world: Vector3<f64>,
}

/// Earth's angular velocity in the world axes of the mission's Earth model, or zero when rotation is off.
/// WGS84 rate 7.292115e-5 rad/s (NIMA TR8350.2, table 3.1); about the polar axis, i.e. (0, cos lat, sin lat)
/// in the pad's east-north-up axes.
pub fn earth_rotation_vector(m: &Mission) -> Vector3<f64> {
    if !m.options.earth_rotation {
        return Vector3::zeros();
    }
    let lat = m.site.latitude_deg.to_radians();
    m.earth.world_from_pad_enu(
        &(apogee_environment::earth::wgs84::OMEGA * Vector3::new(0.0, lat.cos(), lat.sin())),
    )
}

/// The air's velocity relative to the ground in world axes at a point and time: the mean wind, plus the frozen
/// turbulence field at the height above the pad, plus the flight's wind perturbation at time t.
#[inline]
pub fn wind_world(m: &Mission, local: &Local, t: f64) -> Vector3<f64> {
    let mut w = m.wind.at(local.height_m);
    if let Some(tb) = &m.turbulence {
        w += tb.at(local.height_m - m.site.elevation_m);
    }
    if !m.perturbation.is_empty() {
        let [e, n, u] = m.perturbation.wind(t);
        w += Vector3::new(e, n, u);
    }
    local.east * w.x + local.north * w.y + local.up * w.z
}

/// Coriolis acceleration -2 w x v in the rotating Earth-fixed frame (e.g. Stevens, Lewis & Johnson 2016,
/// eq. 1.7-17). The centrifugal term -w x (w x r) is part of normal gravity (TR8350.2 ch. 4: normal gravity
/// is the gradient of the normal potential, which includes the centrifugal potential).
#[inline]
pub fn coriolis(omega: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    -2.0 * omega.cross(v)
}

#[inline]
fn v3(y: &[f64], i: usize) -> Vector3<f64> {
    Vector3::new(y[i], y[i + 1], y[i + 2])
}

/// Rotation matrix body -> world of a (not necessarily normalised) quaternion stored w, x, y, z.
#[inline]
pub fn rotation(y: &[f64; ASCENT_STATES]) -> Matrix3<f64> {
    rigid_body::rotation(y)
}

impl<'a> Ascent<'a> {
    /// The ascent equations of the mission's vehicle (on the pad: the whole stack).
    pub fn new(m: &'a Mission) -> Self {
        Self::of(m, &m.vehicle)
    }

    /// The ascent equations of `vehicle` in the mission's environment.
    pub fn of(m: &'a Mission, vehicle: &'a Vehicle) -> Self {
        Ascent {
            m,
            vehicle,
            area: vehicle.aero.reference_area_m2,
            diameter: vehicle.aero.reference_diameter_m,
            omega_earth: earth_rotation_vector(m),
            last: std::cell::Cell::new(Evaluated {
                t: f64::NAN,
                velocity: [f64::NAN; 3],
                mach: f64::NAN,
                dynamic_pressure_pa: f64::NAN,
                accel_world: Vector3::zeros(),
            }),
        }
    }

    /// The last evaluation's values, when it was at time `t` with the velocity `velocity` (an accepted step's
    /// end: the FSAL stage is evaluated there, before the projection that only renormalises the attitude).
    #[inline]
    pub fn evaluated_at(&self, t: f64, velocity: [f64; 3]) -> Option<Evaluated> {
        let e = self.last.get();
        (e.t == t && e.velocity == velocity).then_some(e)
    }

    /// Wind (mean plus turbulence) in world axes at position r.
    #[inline]
    fn wind_world(&self, local: &Local, t: f64) -> Vector3<f64> {
        wind_world(self.m, local, t)
    }

    /// d/dt of the 6-DOF state. Fills `diag` when given.
    pub fn derivative(
        &self,
        t: f64,
        y: &[f64; ASCENT_STATES],
        diag: Option<&mut Diagnostics>,
    ) -> [f64; ASCENT_STATES] {
        let m = self.m;
        let veh = self.vehicle;
        let aero = &veh.aero;
        let r = v3(y, 0);
        let v = v3(y, 3);
        let w = v3(y, 10);
        let rot = rotation(y);

        let local = m.earth.local(&r);
        let mut air = m.atmosphere.at(local.height_m);
        air.density_kg_m3 *= m.perturbation.density(t);
        let v_air = v - self.wind_world(&local, t);
        let vb = rot.transpose() * v_air;
        let speed = vb.norm();
        let mach = speed / air.speed_of_sound_mps;
        let rho = air.density_kg_m3;
        let qdyn = 0.5 * rho * speed * speed;
        let ms = veh.mass_state(t);
        let powered = veh.burning(t);

        let mut f: Vector3<f64> = Vector3::zeros();
        let mut mom: Vector3<f64> = Vector3::zeros();

        // Thrust along the body axis, corrected for ambient pressure (Sutton & Biblarz eq. 2-14).
        let thrust = if powered {
            veh.thrust_at(t, air.pressure_pa) * m.perturbation.thrust(t)
        } else {
            0.0
        };
        f.x += thrust;
        // Off the axis when motors of a cluster fail to light.
        if powered {
            let (my, mz) = veh.thrust_moment(t, air.pressure_pa);
            let k = m.perturbation.thrust(t);
            mom.y += my * k;
            mom.z += mz * k;
        }

        // Aerodynamic coefficients at the total angle of attack of the air velocity at the centre of mass.
        let lat = (vb.y * vb.y + vb.z * vb.z).sqrt();
        let alpha = lat.atan2(vb.x);
        let sample = aero.table.sample(mach, alpha, powered);
        let c = sample.point;
        let qa = qdyn * self.area;
        // An estimated table's skin friction follows the flight's air (its Reynolds number), not the pad's.
        let friction = aero.table.friction_correction(
            mach,
            alpha,
            air.speed_of_sound_mps,
            air.kinematic_viscosity_m2_s(),
        );
        // Axial force -q A C_A along x (C_A changes sign with the flow from behind), with the mission's drag
        // scale and the flight's drag noise.
        let ca = (c.ca + friction) * aero.drag_scale * m.perturbation.drag(t);
        f.x -= qa * ca;
        // Normal force q A C_N against the lateral air velocity, at X_cp: its moment about the centre of mass
        // is (x_cg - X_cp) x F = (x_cg C_N - d C_m,tip) q A along the force's moment axis.
        if lat > 0.0 {
            let (uy, uz) = (vb.y / lat, vb.z / lat);
            let fnorm = qa * c.cn;
            let (fy, fz) = (-fnorm * uy, -fnorm * uz);
            let arm_force = qa * (ms.cg_m * c.cn - self.diameter * c.cm_tip);
            f.y += fy;
            f.z += fz;
            // Moment of F = (0, fy, fz) applied at X_cp about the centre of mass: r x F with r = (x_cg - X_cp, 0, 0)
            // in body axes (x toward the nose, X_cp and x_cg measured aft from the tip), i.e. (0, -r_x fz, r_x fy).
            mom.y += arm_force * uz;
            mom.z -= arm_force * uy;
        }
        // Pitch and yaw damping, linear in the body rates: each lifting surface at X_i sees the extra lateral
        // air velocity omega x (X_i - x_cg) (Barrowman 1967, sec. 5), summed through the table's moments.
        let dm = sample.damping;
        let k = 0.5 * rho * self.area * speed;
        let first = dm.first_about(ms.cg_m);
        let second = dm.second_about(ms.cg_m);
        f.y += k * w.z * first;
        f.z -= k * w.y * first;
        mom.y -= k * second * w.y;
        mom.z -= k * second * w.z;
        // Roll forcing (fin cant) and roll damping: q A d (C_lf + C_lp p d / 2V) (OpenRocket eqs. 3.66-3.70).
        let (clf, clp) = (sample.roll_forcing, sample.roll_damping);
        mom.x += qa * self.diameter * clf
            + 0.25 * rho * speed * self.area * self.diameter * self.diameter * clp * w.x;
        // Jet damping (Cornelisse et al. 1979, sec. 11.2): -mdot l_e^2 w on the transverse axes, with the rate
        // relative to the air (the exhaust leaves with the body's rate relative to the surrounding air mass).
        let (ia_dot, it_dot) = if powered {
            veh.inertia_rates(t)
        } else {
            (0.0, 0.0)
        };
        if powered {
            let jd = veh.jet_damping(t, &ms);
            mom.y -= jd * w.y;
            mom.z -= jd * w.z;
        }

        // The rigid-body core: translation with Coriolis, Euler's equations on the inertial rate.
        let mass = MassProperties {
            mass_kg: ms.mass_kg,
            inertia_kgm2: Vector3::new(
                ms.inertia_axial_kgm2,
                ms.inertia_transverse_kgm2,
                ms.inertia_transverse_kgm2,
            ),
            inertia_rate_kgm2_s: Vector3::new(ia_dot, it_dot, it_dot),
        };
        let loads = Loads {
            force_body_n: f,
            moment_body_nm: mom,
        };
        let frame = FrameEffects {
            gravity_mps2: local.gravity,
            omega_earth_radps: self.omega_earth,
        };
        let dy = rigid_body::derivative(y, &rot, &mass, &loads, &frame);
        let acc = Vector3::new(dy[3], dy[4], dy[5]);
        self.last.set(Evaluated {
            t,
            velocity: [y[3], y[4], y[5]],
            mach,
            dynamic_pressure_pa: qdyn,
            accel_world: acc,
        });

        if let Some(d) = diag {
            let cp = sample.x_cp0;
            *d = Diagnostics {
                mass: ms,
                local,
                air,
                thrust_n: thrust,
                // The force against the air velocity: the axial and normal forces resolved along it.
                drag_n: qa * (ca * alpha.cos() + c.cn * alpha.sin()),
                airspeed_mps: speed,
                mach,
                alpha_rad: alpha,
                dynamic_pressure_pa: qdyn,
                accel_world: acc,
                cp_m: cp,
                static_margin_cal: (cp - ms.cg_m) / aero.reference_diameter_m,
            };
        }

        dy
    }
}

/// The 3-DOF point-mass descent.
pub struct Descent<'a> {
    m: &'a Mission,
    vehicle: &'a Vehicle,
    area: f64,
    omega_earth: Vector3<f64>,
    /// Sum of C_D S of the open parachutes.
    pub chute_cds: f64,
}

impl<'a> Descent<'a> {
    /// The descent equations of the mission's vehicle.
    pub fn new(m: &'a Mission) -> Self {
        Self::of(m, &m.vehicle)
    }

    /// The descent equations of `vehicle` in the mission's environment.
    pub fn of(m: &'a Mission, vehicle: &'a Vehicle) -> Self {
        Descent {
            m,
            vehicle,
            area: vehicle.aero.reference_area_m2,
            chute_cds: 0.0,
            omega_earth: earth_rotation_vector(m),
        }
    }

    pub fn derivative(
        &self,
        t: f64,
        y: &[f64; DESCENT_STATES],
        diag: Option<&mut Diagnostics>,
    ) -> [f64; DESCENT_STATES] {
        let m = self.m;
        let r = v3(y, 0);
        let v = v3(y, 3);
        let local = m.earth.local(&r);
        let mut air = m.atmosphere.at(local.height_m);
        air.density_kg_m3 *= m.perturbation.density(t);
        let v_air = v - wind_world(m, &local, t);
        let speed = v_air.norm();
        let mach = speed / air.speed_of_sound_mps;
        let ms = self.vehicle.mass_state(t);
        let aero = &self.vehicle.aero;
        let powered = self.vehicle.burning(t);
        let friction = aero.table.friction_correction(
            mach,
            0.0,
            air.speed_of_sound_mps,
            air.kinematic_viscosity_m2_s(),
        );
        let cds = self.area
            * (aero.table.cd0(mach, powered) + friction)
            * aero.drag_scale
            * m.perturbation.drag(t)
            + self.chute_cds;
        let qdyn = 0.5 * air.density_kg_m3 * speed * speed;
        // A motor still burning under canopy (a deployment before burnout) pushes along the air velocity: the
        // point-mass model flies at zero angle of attack (the trim assumption of 3-DOF trajectories, Zipfel 2007,
        // "Modeling and Simulation of Aerospace Vehicle Dynamics", 2nd ed., ch. 8), with the thrust corrected for
        // the ambient pressure as in the ascent (Sutton & Biblarz eq. 2-14).
        let thrust = if powered {
            self.vehicle.thrust_at(t, air.pressure_pa) * m.perturbation.thrust(t)
        } else {
            0.0
        };
        let along = if speed > 0.0 { v_air / speed } else { local.up };
        let acc = -(0.5 * air.density_kg_m3 * cds * speed / ms.mass_kg) * v_air
            + (thrust / ms.mass_kg) * along
            + local.gravity
            + coriolis(&self.omega_earth, &v);
        if let Some(d) = diag {
            *d = Diagnostics {
                mass: ms,
                local,
                air,
                thrust_n: thrust,
                drag_n: qdyn * cds,
                airspeed_mps: speed,
                mach,
                alpha_rad: f64::NAN,
                dynamic_pressure_pa: qdyn,
                accel_world: acc,
                cp_m: f64::NAN,
                static_margin_cal: f64::NAN,
            };
        }
        [v.x, v.y, v.z, acc.x, acc.y, acc.z]
    }
}
