//! Mass properties of the whole rocket over time: the dry airframe plus the motor (whose propellant burns).
//!
//! Composition by the parallel-axis theorem (e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, app. B):
//! the transverse inertia about the combined centre of mass is the sum of each part's own inertia and
//! m_i (x_i - x_cg)^2; the axial inertias add.

use apogee_numerics::Table1;

use crate::error::FlightError;
use crate::mission::Vehicle;

/// The rocket's inertias tabulated at the motor's knots, whose segment slopes give dI/dt for the
/// variable-mass rotational equation.
#[derive(Debug, Clone)]
pub struct InertiaHistory {
    axial: Table1,
    transverse: Table1,
    burn_time: f64,
}

impl InertiaHistory {
    pub(crate) fn placeholder() -> Self {
        InertiaHistory {
            axial: Table1::constant(0.0),
            transverse: Table1::constant(0.0),
            burn_time: 0.0,
        }
    }

    /// The inertias at the motor's knots, for their rates; an error (naming what is wrong) when they cannot be
    /// tabulated, e.g. a non-finite inertia, rather than a silent zero rate.
    pub(crate) fn new(v: &Vehicle) -> Result<Self, FlightError> {
        let mut ts: Vec<f64> = v
            .motor
            .knot_times()
            .filter(|t| t.is_finite() && *t >= 0.0)
            .collect();
        ts.dedup_by(|a, b| *a <= *b);
        if ts.len() < 2 {
            ts = vec![0.0, v.motor.burn_time().max(1e-6)];
        }
        let (mut ia, mut it) = (Vec::with_capacity(ts.len()), Vec::with_capacity(ts.len()));
        for &t in &ts {
            let m = v.mass_state(t);
            ia.push(m.inertia_axial_kgm2);
            it.push(m.inertia_transverse_kgm2);
        }
        let burn_time = v.motor.burn_time();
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
            burn_time,
        })
    }

    /// (dI_axial/dt, dI_transverse/dt) at time t; zero outside the burn.
    #[inline]
    pub fn rates(&self, t: f64) -> (f64, f64) {
        if t < 0.0 || t >= self.burn_time {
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
    /// Mass properties at flight time `t`. Before the motor's ignition it is full and gives no thrust.
    pub fn mass_state(&self, t: f64) -> MassState {
        let tau = t - self.ignition_s;
        let mut m = self.motor.state(tau);
        if tau < 0.0 {
            m.thrust_n = 0.0;
            m.mass_flow_kg_s = 0.0;
        }
        let x_motor = self.motor_position_m - m.center_from_nozzle_m;
        let mass = self.dry_mass_kg + m.mass_kg;
        let cg = (self.dry_mass_kg * self.dry_cg_m + m.mass_kg * x_motor) / mass;
        let d_dry = self.dry_cg_m - cg;
        let d_mot = x_motor - cg;
        MassState {
            mass_kg: mass,
            mass_flow_kg_s: m.mass_flow_kg_s,
            cg_m: cg,
            inertia_axial_kgm2: self.dry_inertia_axial_kgm2 + m.inertia_axial_kgm2,
            inertia_transverse_kgm2: self.dry_inertia_transverse_kgm2
                + self.dry_mass_kg * d_dry * d_dry
                + m.inertia_transverse_kgm2
                + m.mass_kg * d_mot * d_mot,
            thrust_ref_n: m.thrust_n,
        }
    }

    /// Rate of change of the inertias (axial, transverse) at flight time `t`: the slopes of the tabulated mass
    /// model.
    #[inline]
    pub fn inertia_rates(&self, t: f64) -> (f64, f64) {
        self.inertia_history.rates(t - self.ignition_s)
    }

    /// The dry airframe (without the motor) as a part.
    pub fn dry_part(&self) -> MassPart {
        MassPart {
            mass_kg: self.dry_mass_kg,
            cg_m: self.dry_cg_m,
            inertia_axial_kgm2: self.dry_inertia_axial_kgm2,
            inertia_transverse_kgm2: self.dry_inertia_transverse_kgm2,
        }
    }

    /// The whole vehicle, motor full and unlit, as a part (how an upper stage rides on the stage below it).
    pub fn unlit_part(&self) -> MassPart {
        let m = self.motor.state(0.0);
        MassPart::combine(&[
            self.dry_part(),
            MassPart {
                mass_kg: m.mass_kg,
                cg_m: self.motor_position_m - m.center_from_nozzle_m,
                inertia_axial_kgm2: m.inertia_axial_kgm2,
                inertia_transverse_kgm2: m.inertia_transverse_kgm2,
            },
        ])
    }

    /// Whether the motor burns at flight time `t` (from its ignition to its burnout).
    #[inline]
    pub fn burning(&self, t: f64) -> bool {
        t >= self.ignition_s && t < self.burnout_s()
    }

    /// Flight time of the motor's burnout \[s\].
    #[inline]
    pub fn burnout_s(&self) -> f64 {
        self.ignition_s + self.motor.burn_time()
    }

    /// Thrust at flight time `t` and ambient pressure `pressure_pa`, with the vehicle's thrust scale; zero
    /// outside the burn.
    #[inline]
    pub fn thrust_at(&self, t: f64, pressure_pa: f64) -> f64 {
        if !self.burning(t) {
            return 0.0;
        }
        self.motor
            .thrust_at(t - self.ignition_s, pressure_pa)
            .max(0.0)
            * self.thrust_scale
    }

    /// The first kink of the thrust curve after flight time `t` (its ignition among them).
    pub fn next_thrust_break(&self, t: f64) -> f64 {
        std::iter::once(0.0)
            .chain(self.motor.thrust_breaks().iter().copied())
            .map(|b| b + self.ignition_s)
            .find(|&b| b > t + 1e-9)
            .unwrap_or(f64::INFINITY)
    }

    /// Static margin in calibres at Mach `mach` and time `t`: (x_cp - x_cg) / d, with the small-angle centre
    /// of pressure of the aerodynamic table.
    pub fn static_margin(&self, t: f64, mach: f64) -> f64 {
        self.aero.table.static_margin(mach, self.mass_state(t).cg_m)
    }
}
