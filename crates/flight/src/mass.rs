//! Mass properties of the whole rocket over time: the dry airframe plus the motor (whose propellant burns).
//!
//! Composition by the parallel-axis theorem (e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, app. B):
//! the transverse inertia about the combined centre of mass is the sum of each part's own inertia and
//! m_i (x_i - x_cg)^2; the axial inertias add.

use apogee_numerics::Table1;

use crate::error::FlightError;
use crate::mission::{Mount, Vehicle};

/// The rocket's inertias tabulated at the motor's knots, whose segment slopes give dI/dt for the
/// variable-mass rotational equation.
#[derive(Debug, Clone)]
pub struct InertiaHistory {
    axial: Table1,
    transverse: Table1,
    /// The first ignition and the last burnout (flight time).
    start: f64,
    end: f64,
}

impl InertiaHistory {
    pub(crate) fn placeholder() -> Self {
        InertiaHistory {
            axial: Table1::constant(0.0),
            transverse: Table1::constant(0.0),
            start: 0.0,
            end: 0.0,
        }
    }

    /// The inertias at every mount's knots (in flight time), for their rates; an error (naming what is wrong)
    /// when they cannot be tabulated, e.g. a non-finite inertia, rather than a silent zero rate.
    pub(crate) fn new(v: &Vehicle) -> Result<Self, FlightError> {
        let mut ts: Vec<f64> = v
            .mounts
            .iter()
            .filter(|m| m.ignition_s.is_finite())
            .flat_map(|m| {
                m.motor
                    .knot_times()
                    .filter(|t| t.is_finite() && *t >= 0.0)
                    .map(move |t| t + m.ignition_s)
            })
            .collect();
        ts.sort_by(f64::total_cmp);
        ts.dedup_by(|a, b| *a <= *b);
        let start = v.ignition_s();
        let end = v.burnout_s();
        if !start.is_finite() {
            // Motors that never light (a stage above one that never separates): no rates.
            return Ok(InertiaHistory {
                start,
                end,
                ..Self::placeholder()
            });
        }
        if ts.len() < 2 {
            ts = vec![start, start + (end - start).max(1e-6)];
        }
        let (mut ia, mut it) = (Vec::with_capacity(ts.len()), Vec::with_capacity(ts.len()));
        for &t in &ts {
            let m = v.mass_state(t);
            ia.push(m.inertia_axial_kgm2);
            it.push(m.inertia_transverse_kgm2);
        }
        let table = |name: &str, values: Vec<f64>| {
            Table1::new(ts.clone(), values).map_err(|e| {
                FlightError::Invalid(format!(
                    "the vehicle's {name} moment of inertia over the burn cannot be tabulated for its rate: {e}"
                ))
            })
        };
        Ok(InertiaHistory {
            axial: table("axial", ia)?,
            transverse: table("transverse", it)?,
            start,
            end,
        })
    }

    /// (dI_axial/dt, dI_transverse/dt) at flight time t; zero outside the burn.
    #[inline]
    pub fn rates(&self, t: f64) -> (f64, f64) {
        if t < self.start || t >= self.end {
            return (0.0, 0.0);
        }
        (self.axial.derivative(t), self.transverse.derivative(t))
    }
}

/// A rigid part's mass properties: mass, centre of mass (from the nose tip), inertias about its centre of mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassPart {
    pub mass_kg: f64,
    pub cg_m: f64,
    pub inertia_axial_kgm2: f64,
    pub inertia_transverse_kgm2: f64,
}

impl MassPart {
    /// The same part with its positions `offset_m` further aft.
    pub fn shifted(self, offset_m: f64) -> Self {
        MassPart {
            cg_m: self.cg_m + offset_m,
            ..self
        }
    }

    /// Parts on one axis as one body, by the parallel-axis theorem (Meriam & Kraige, app. B): the masses and
    /// the axial inertias add, the transverse inertias add about the common centre of mass.
    pub fn combine(parts: &[MassPart]) -> MassPart {
        let mass: f64 = parts.iter().map(|p| p.mass_kg).sum();
        let cg = parts.iter().map(|p| p.mass_kg * p.cg_m).sum::<f64>() / mass;
        MassPart {
            mass_kg: mass,
            cg_m: cg,
            inertia_axial_kgm2: parts.iter().map(|p| p.inertia_axial_kgm2).sum(),
            inertia_transverse_kgm2: parts
                .iter()
                .map(|p| p.inertia_transverse_kgm2 + p.mass_kg * (p.cg_m - cg).powi(2))
                .sum(),
        }
    }
}

/// Mass properties at one instant, positions from the nose tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassState {
    pub mass_kg: f64,
    /// Propellant mass flow out of the nozzle (>= 0).
    pub mass_flow_kg_s: f64,
    pub cg_m: f64,
    pub inertia_axial_kgm2: f64,
    pub inertia_transverse_kgm2: f64,
    /// Reference thrust (at the curve's reference ambient pressure).
    pub thrust_ref_n: f64,
}

impl Vehicle {
    /// Mass properties at flight time `t`. A mount before its ignition is full and gives no thrust. The motors of
    /// a cluster sit on a ring of radius r about the axis: each adds m r^2 to the axial inertia, and N motors
    /// evenly spaced (N >= 2) add N m r^2 / 2 about each transverse axis (the parallel-axis theorem, Meriam &
    /// Kraige app. B; sum of cos^2 over N even angles is N/2). A motor that fails to light stays full; with it
    /// the ring is no longer even, and the transverse inertia taken is the mean of the two transverse axes',
    /// sum m_k r^2 / 2 (exact for that mean), while the small sideways shift of the centre of mass (the unlit
    /// propellant's m r / M) is neglected: the centre of mass stays on the axis.
    pub fn mass_state(&self, t: f64) -> MassState {
        let mut mass = self.dry_mass_kg;
        let mut moment = self.dry_mass_kg * self.dry_cg_m;
        let mut flow = 0.0;
        let mut thrust = 0.0;
        // Each mount's motors (lit, and unlit when some fail): (mass, x, own axial and transverse inertia,
        // motors, ring radius^2, on a ring).
        let mut parts = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, false); 4];
        let mut more = Vec::new();
        let mut k = 0;
        let mut push = |entry| {
            if k < parts.len() {
                parts[k] = entry;
            } else {
                more.push(entry);
            }
            k += 1;
        };
        for mount in &self.mounts {
            let tau = t - mount.ignition_s;
            let mut m = mount.motor.state(tau);
            if tau < 0.0 {
                m.thrust_n = 0.0;
                m.mass_flow_kg_s = 0.0;
            }
            let r2 = mount.radius_m * mount.radius_m;
            let ring = mount.count >= 2;
            let mut add = |m: &apogee_propulsion::MotorState, n: f64| {
                let x = mount.position_m - m.center_from_nozzle_m;
                mass += n * m.mass_kg;
                moment += n * m.mass_kg * x;
                flow += n * m.mass_flow_kg_s;
                thrust += n * m.thrust_n;
                (
                    n * m.mass_kg,
                    x,
                    m.inertia_axial_kgm2,
                    m.inertia_transverse_kgm2,
                    n,
                    r2,
                    ring,
                )
            };
            let lit = add(&m, mount.lit_count() as f64);
            push(lit);
            if !mount.unlit.is_empty() {
                let mut full = mount.motor.state(0.0);
                full.thrust_n = 0.0;
                full.mass_flow_kg_s = 0.0;
                let unlit = add(&full, mount.unlit.len() as f64);
                push(unlit);
            }
        }
        let cg = moment / mass;
        let d_dry = self.dry_cg_m - cg;
        let mut axial = self.dry_inertia_axial_kgm2;
        let mut transverse = self.dry_inertia_transverse_kgm2 + self.dry_mass_kg * d_dry * d_dry;
        for &(mass_k, x, ia, itr, n, r2, ring) in parts.iter().take(k.min(4)).chain(more.iter()) {
            let d = x - cg;
            axial += n * ia + mass_k * r2;
            transverse += n * itr;
            transverse += mass_k * d * d;
            if ring {
                transverse += 0.5 * mass_k * r2;
            }
        }
        MassState {
            mass_kg: mass,
            mass_flow_kg_s: flow,
            cg_m: cg,
            inertia_axial_kgm2: axial,
            inertia_transverse_kgm2: transverse,
            thrust_ref_n: thrust,
        }
    }

    /// Rate of change of the inertias (axial, transverse) at flight time `t`: the slopes of the tabulated mass
    /// model.
    #[inline]
    pub fn inertia_rates(&self, t: f64) -> (f64, f64) {
        self.inertia_history.rates(t)
    }

    /// Whether a motor burns at flight time `t`.
    #[inline]
    pub fn burning(&self, t: f64) -> bool {
        self.mounts.iter().any(|m| m.burning(t))
    }

    /// Flight time of the last burnout of the motors lit so far \[s\] (a mount waiting for its cue has none
    /// yet).
    #[inline]
    pub fn burnout_s(&self) -> f64 {
        self.mounts
            .iter()
            .map(Mount::burnout_s)
            .filter(|t| t.is_finite())
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Thrust at flight time `t` and ambient pressure `pressure_pa`, every mount's with its thrust scale; zero
    /// outside the burns.
    #[inline]
    pub fn thrust_at(&self, t: f64, pressure_pa: f64) -> f64 {
        let mut thrust = 0.0;
        for m in &self.mounts {
            if m.burning(t) {
                thrust += m.motor.thrust_at(t - m.ignition_s, pressure_pa).max(0.0)
                    * m.lit_count() as f64
                    * m.thrust_scale;
            }
        }
        thrust
    }

    /// Moment of the thrust about the centre of mass, (pitch y, yaw z) in body axes \[N m\], when motors of a
    /// cluster fail to light: the lit motors' thrusts T along x at (0, r cos phi_k, r sin phi_k) give
    /// sum r_k x F_k = T r sum_lit (0, sin phi_k, -cos phi_k), and since the sum over the whole even ring is zero,
    /// that is T r sum_unlit (0, -sin phi_k, cos phi_k). Zero when every motor lights.
    #[inline]
    pub fn thrust_moment(&self, t: f64, pressure_pa: f64) -> (f64, f64) {
        let mut moment = (0.0, 0.0);
        for m in &self.mounts {
            if m.unlit.is_empty() || m.count < 2 || !m.burning(t) {
                continue;
            }
            let one = m.motor.thrust_at(t - m.ignition_s, pressure_pa).max(0.0) * m.thrust_scale;
            for &k in &m.unlit {
                let phi = std::f64::consts::TAU * k as f64 / m.count as f64;
                moment.0 -= one * m.radius_m * phi.sin();
                moment.1 += one * m.radius_m * phi.cos();
            }
        }
        moment
    }

    /// Jet damping coefficient sum mdot_i l_i^2 at flight time `t` for the mass state `ms`, with l_i the
    /// distance from its centre of mass to each burning mount's nozzle exit.
    #[inline]
    pub fn jet_damping(&self, t: f64, ms: &MassState) -> f64 {
        let cg_m = ms.cg_m;
        if let [m] = self.mounts.as_slice() {
            let le = m.position_m - cg_m;
            return ms.mass_flow_kg_s * le * le;
        }
        let mut jd = 0.0;
        for m in &self.mounts {
            if m.burning(t) {
                let le = m.position_m - cg_m;
                jd +=
                    m.motor.state(t - m.ignition_s).mass_flow_kg_s * m.lit_count() as f64 * le * le;
            }
        }
        jd
    }

    /// The first kink of a thrust curve after flight time `t` (the ignitions among them).
    pub fn next_thrust_break(&self, t: f64) -> f64 {
        self.mounts
            .iter()
            .flat_map(|m| {
                std::iter::once(0.0)
                    .chain(m.motor.thrust_breaks().iter().copied())
                    .map(move |b| b + m.ignition_s)
            })
            .filter(|&b| b > t + 1e-9)
            .fold(f64::INFINITY, f64::min)
    }

    /// The dry airframe (without the motors) as a part.
    pub fn dry_part(&self) -> MassPart {
        MassPart {
            mass_kg: self.dry_mass_kg,
            cg_m: self.dry_cg_m,
            inertia_axial_kgm2: self.dry_inertia_axial_kgm2,
            inertia_transverse_kgm2: self.dry_inertia_transverse_kgm2,
        }
    }

    /// Static margin in calibres at Mach `mach` and time `t`: (x_cp - x_cg) / d, with the small-angle centre
    /// of pressure of the aerodynamic table.
    pub fn static_margin(&self, t: f64, mach: f64) -> f64 {
        self.aero.table.static_margin(mach, self.mass_state(t).cg_m)
    }
}
