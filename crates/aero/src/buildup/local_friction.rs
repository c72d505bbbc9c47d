//! Skin friction in the flight's own air.
//!
//! The estimated drag table is built at one air state (the pad's, in the standard atmosphere), so its skin
//! friction holds the Reynolds number R = M a L / nu of that air at each Mach number. In flight the air is
//! thinner and colder, nu larger, and the Reynolds number at the same Mach number smaller, so the friction
//! coefficient is larger (OpenRocket technical documentation, Niskanen 2013, sec. 3.4.2: C_f falls with R). The
//! [`FrictionModel`] gives the difference at each evaluation: dC_D = (C_f(R_flight, M) - C_f(R_table, M))
//! S_wet,corrected / A_ref, with the same compressible, roughness-limited C_f as the table (`cf_compressible`).

use super::friction::{cf_compressible_with, cf_roughness_limited, AirState};
use super::MIN_FRICTION_MACH;

/// What the friction term of an estimated drag table needs to follow the flight's air.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionModel {
    /// Rocket length, m (the Reynolds number's length).
    length_m: f64,
    /// Whether the boundary layer is partially laminar (a perfect finish).
    partially_laminar: bool,
    /// Per finish: the incompressible roughness-limited C_f of its roughness on that length (a constant of
    /// the geometry), and the wetted area of that finish corrected for the bodies' and fins' thickness, over
    /// the reference area.
    groups: Vec<(f64, f64)>,
    /// The air the table was built in.
    table_air: AirState,
}

impl FrictionModel {
    /// The model of a rocket of `length_m` with equivalent sand roughness `roughness_m`, a (partially laminar
    /// or turbulent) boundary layer on a corrected wetted area `friction_area_over_reference` times the
    /// reference area, whose table was built in `table_air`.
    pub fn new(
        length_m: f64,
        roughness_m: f64,
        partially_laminar: bool,
        friction_area_over_reference: f64,
        table_air: AirState,
    ) -> Self {
        Self::with_finishes(
            length_m,
            partially_laminar,
            &[(roughness_m, friction_area_over_reference)],
            table_air,
        )
    }

    /// The model of a rocket whose components have several finishes: (roughness, corrected wetted area over
    /// the reference area) per finish, each with its own roughness-limited C_f (OpenRocket computes C_f per
    /// component, Niskanen 2013, sec. 3.4.1).
    pub fn with_finishes(
        length_m: f64,
        partially_laminar: bool,
        finishes: &[(f64, f64)],
        table_air: AirState,
    ) -> Self {
        FrictionModel {
            length_m,
            partially_laminar,
            groups: finishes
                .iter()
                .map(|&(roughness_m, area)| (cf_roughness_limited(roughness_m, length_m), area))
                .collect(),
            table_air,
        }
    }

    /// The friction coefficient (referred to the reference area) at `mach` in air of speed of sound `a` and
    /// kinematic viscosity `nu`, with the table's floor of Mach 0.01 on the Reynolds number.
    fn cd(&self, mach: f64, a: f64, nu: f64) -> f64 {
        let reynolds = mach.max(MIN_FRICTION_MACH) * a * self.length_m / nu;
        self.groups
            .iter()
            .map(|&(limited, area)| {
                cf_compressible_with(reynolds, mach, limited, self.partially_laminar) * area
            })
            .sum()
    }

    /// The model of this airframe with `count` bodies of model `other` attached beside it (pods): their
    /// friction areas add, on this airframe's Reynolds length and finish (OpenRocket sums the friction of every
    /// component on one Reynolds number, Niskanen 2013, sec. 3.4.1, eq. 3.85).
    pub fn with_attached(&self, other: &FrictionModel, count: f64) -> FrictionModel {
        let mut m = self.clone();
        m.groups.extend(
            other
                .groups
                .iter()
                .map(|&(limited, area)| (limited, count * area)),
        );
        m
    }

    /// dC_D at `mach` in the flight's air (speed of sound, kinematic viscosity) relative to the table's air:
    /// add it to the table's zero-lift drag. Zero in the table's own air; NaN in, NaN out.
    #[inline]
    pub fn correction(
        &self,
        mach: f64,
        speed_of_sound_m_s: f64,
        kinematic_viscosity_m2_s: f64,
    ) -> f64 {
        if mach.is_nan() {
            return f64::NAN;
        }
        let m = mach.max(0.0);
        self.cd(m, speed_of_sound_m_s, kinematic_viscosity_m2_s)
            - self.cd(
                m,
                self.table_air.speed_of_sound_m_s,
                self.table_air.kinematic_viscosity_m2_s,
            )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model_with(roughness_m: f64) -> FrictionModel {
        FrictionModel::new(2.0, roughness_m, false, 30.0, AirState::isa(0.0))
    }

    fn model() -> FrictionModel {
        model_with(0.0)
    }

    #[test]
    fn no_correction_in_the_tables_air_and_more_friction_aloft() {
        let f = model();
        let sea = AirState::isa(0.0);
        assert_eq!(
            f.correction(0.5, sea.speed_of_sound_m_s, sea.kinematic_viscosity_m2_s),
            0.0
        );
        // At 3 km the viscosity is higher relative to the density: a lower Reynolds number, more friction.
        let up = AirState::isa(3000.0);
        let d = f.correction(0.5, up.speed_of_sound_m_s, up.kinematic_viscosity_m2_s);
        assert!(d > 0.0, "{d}");
        // The size: C_f ~ R^-0.2 roughly, nu about 1.3 times larger at 3 km: a few percent of the friction.
        let base = f.cd(0.5, sea.speed_of_sound_m_s, sea.kinematic_viscosity_m2_s);
        assert!(d / base > 0.01 && d / base < 0.1, "{}", d / base);
        assert!(f.correction(f64::NAN, 340.0, 1.5e-5).is_nan());
        // A rough finish (60 um paint on 2 m) is in the roughness-limited regime, which does not depend on the
        // Reynolds number: no correction.
        let rough = model_with(60e-6);
        assert_eq!(
            rough.correction(0.5, up.speed_of_sound_m_s, up.kinematic_viscosity_m2_s),
            0.0
        );
    }
}
