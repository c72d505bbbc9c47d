//! Barrowman's method: normal-force slopes and centres of pressure per component, the body-lift
//! extension, pitch damping and roll.
//!
//! Sources: J. S. Barrowman (1967), "The practical calculation of the aerodynamic
//! characteristics of slender finned vehicles"; S. Niskanen (2013), "Development of an Open
//! Source model rocket simulation software" (OpenRocket technical documentation), chapter 3.
//! Equation numbers refer to that chapter. Coefficients are referenced to the airframe's
//! reference area A_ref and diameter d; positions are from the nose tip.

mod damping;
mod fin_mach;
mod fin_set;

pub use fin_set::{
    compressibility_beta, fin_count_factor, fin_cp_mac_fraction, FinSetAero, BETA_MIN,
};

use crate::geometry::{Airframe, Component};
use crate::interp::LinearTable;

/// Body-lift constant K of C_N = K (A_plan / A_ref) sin^2(alpha) (OpenRocket eq. 3.26, after
/// Galejs and Hoerner p. 3-11).
pub const BODY_LIFT_K: f64 = 1.1;

/// Which kind of component a lifting surface is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SurfaceKind {
    /// A nose cone.
    Nose,
    /// A shoulder or boattail.
    Transition,
    /// A fin set.
    Fins,
    /// A tube fin set (ring airfoils, [`crate::geometry::TubeFinSet`]).
    TubeFins,
}

#[derive(Debug, Clone)]
enum SurfaceData {
    /// Body of revolution: slope and CP do not depend on Mach (OpenRocket sec. 3.2.1).
    Body {
        cn_alpha: f64,
        x_cp: f64,
    },
    Fins(FinSetAero),
}

/// One component's linear normal-force contribution, referenced to the airframe's reference area.
#[derive(Debug, Clone)]
pub struct LiftingSurface {
    /// Index of the component in the airframe's component list.
    pub index: usize,
    /// Kind of component.
    pub kind: SurfaceKind,
    data: SurfaceData,
}

impl LiftingSurface {
    /// Normal-force slope per radian at small angle of attack.
    ///
    /// Nose and transitions: C_Na = 2 (A_aft - A_fore) / A_ref (Barrowman 1967; OpenRocket
    /// eq. 3.19 at alpha -> 0), independent of Mach. Fins: see [`FinSetAero::cn_alpha`].
    #[inline]
    pub fn cn_alpha(&self, mach: f64) -> f64 {
        match &self.data {
            SurfaceData::Body { cn_alpha, .. } => *cn_alpha,
            SurfaceData::Fins(f) => f.cn_alpha(mach),
        }
    }

    /// Centre of pressure from the nose tip, m.
    ///
    /// Nose and transitions: X = (l A(l) - V) / (A(l) - A(0)) from the component's fore end
    /// (OpenRocket eq. 3.28), i.e. X = L - V / A_base for a nose; for a conical transition this
    /// is (l/3)(r_1 + 2 r_2)/(r_1 + r_2) (Barrowman 1967). Fins: [`FinSetAero::x_cp`].
    #[inline]
    pub fn x_cp(&self, mach: f64) -> f64 {
        match &self.data {
            SurfaceData::Body { x_cp, .. } => *x_cp,
            SurfaceData::Fins(f) => f.x_cp(mach),
        }
    }

    /// The fin-set data, for a fin surface.
    pub fn fins(&self) -> Option<&FinSetAero> {
        match &self.data {
            SurfaceData::Fins(f) => Some(f),
            SurfaceData::Body { .. } => None,
        }
    }
}

/// Barrowman aerodynamics of one airframe: lifting surfaces, body lift, pitch damping and roll.
#[derive(Debug, Clone)]
pub struct Barrowman {
    surfaces: Vec<LiftingSurface>,
    reference_area: f64,
    reference_diameter: f64,
    planform_area: f64,
    planform_centroid: f64,
    body_length: f64,
    /// int_0^x r dx over the body, for the average radii in the pitch-damping estimate.
    cumulative_radius: LinearTable,
}

impl Barrowman {
    /// Computes the component data of `airframe` (volumes and planform integrals are done
    /// once here).
    pub fn new(airframe: &Airframe) -> Self {
        let a_ref = airframe.reference_area();
        let d_ref = airframe.reference_diameter_m;
        let mut surfaces = Vec::new();
        for (index, c) in airframe.components.iter().enumerate() {
            match *c {
                Component::Nose {
                    length_m,
                    base_diameter_m,
                    position_m,
                    ..
                } => {
                    // OpenRocket eqs. 3.19 and 3.28 with A(0) = 0 (sharp tip).
                    let a_base = std::f64::consts::PI * base_diameter_m * base_diameter_m / 4.0;
                    let x_cp = position_m + length_m - c.volume() / a_base;
                    surfaces.push(LiftingSurface {
                        index,
                        kind: SurfaceKind::Nose,
                        data: SurfaceData::Body {
                            cn_alpha: 2.0 * a_base / a_ref,
                            x_cp,
                        },
                    });
                }
                Component::Transition {
                    length_m,
                    fore_diameter_m,
                    aft_diameter_m,
                    position_m,
                } => {
                    let (r1, r2) = (fore_diameter_m / 2.0, aft_diameter_m / 2.0);
                    let pi = std::f64::consts::PI;
                    // OpenRocket eq. 3.19: 2 (A(l) - A(0)) / A_ref.
                    let cn_alpha = 2.0 * pi * (r2 * r2 - r1 * r1) / a_ref;
                    // OpenRocket eq. 3.28 for a conical frustum, simplified so that it stays
                    // finite as r1 -> r2 (where the slope vanishes and the CP is immaterial).
                    let x_rel = if r1 + r2 > 0.0 {
                        length_m / 3.0 * (r1 + 2.0 * r2) / (r1 + r2)
                    } else {
                        length_m / 2.0
                    };
                    surfaces.push(LiftingSurface {
                        index,
                        kind: SurfaceKind::Transition,
                        data: SurfaceData::Body {
                            cn_alpha,
                            x_cp: position_m + x_rel,
                        },
                    });
                }
                Component::Fins { .. } => {
                    if let Some(f) = FinSetAero::from_component(index, c, a_ref, d_ref) {
                        surfaces.push(LiftingSurface {
                            index,
                            kind: SurfaceKind::Fins,
                            data: SurfaceData::Fins(f),
                        });
                    }
                }
                Component::TubeFins { .. } => {
                    if let Some(t) = c.tube_fins() {
                        surfaces.push(LiftingSurface {
                            index,
                            kind: SurfaceKind::TubeFins,
                            data: SurfaceData::Body {
                                cn_alpha: t.cn_alpha_area() / a_ref,
                                x_cp: t.x_cp(),
                            },
                        });
                    }
                }
                // A cylinder has no linear normal force (OpenRocket eq. 3.19, A(l) = A(0)).
                Component::BodyTube { .. } => {}
            }
        }
        let (planform_area, planform_centroid) = airframe.planform_area_and_centroid();
        let body_length = airframe.length();
        let cumulative_radius = if body_length.is_finite() && body_length > 0.0 {
            let (xs, cum) = airframe.cumulative_radius_integral(512);
            LinearTable::from_sorted(xs, cum)
        } else {
            LinearTable::from_sorted(vec![0.0], vec![0.0])
        };
        Barrowman {
            surfaces,
            reference_area: a_ref,
            reference_diameter: d_ref,
            planform_area,
            planform_centroid,
            body_length,
            cumulative_radius,
        }
    }

    /// Switches the Mach-dependent fin centre of pressure of OpenRocket sec. 3.2.2 on or off
    /// (off by default: Barrowman's quarter-MAC point at all Mach numbers, as RocketPy does).
    pub fn with_fin_cp_mach_shift(mut self, on: bool) -> Self {
        for s in &mut self.surfaces {
            if let SurfaceData::Fins(f) = &mut s.data {
                f.set_mach_cp_shift(on);
            }
        }
        self
    }

    /// The lifting surfaces (nose, transitions, fin sets) in component order.
    pub fn surfaces(&self) -> &[LiftingSurface] {
        &self.surfaces
    }

    /// The fin sets.
    pub fn fins(&self) -> impl Iterator<Item = &FinSetAero> {
        self.surfaces.iter().filter_map(LiftingSurface::fins)
    }

    /// Reference area, m^2.
    pub fn reference_area(&self) -> f64 {
        self.reference_area
    }

    /// Reference diameter, m.
    pub fn reference_diameter(&self) -> f64 {
        self.reference_diameter
    }

    /// Body length (nose tip to the aft end of the last body component), m.
    pub fn body_length(&self) -> f64 {
        self.body_length
    }

    /// Total normal-force slope (per radian) and centre of pressure (m from the tip) at small
    /// angle of attack, linear terms only: the moment sum of OpenRocket eq. 3.29. Where the
    /// slopes cancel to zero the CP is undefined and the planform centroid is returned.
    pub fn static_cn_alpha_cp(&self, mach: f64) -> (f64, f64) {
        let mut cn = 0.0;
        let mut m = 0.0;
        for s in &self.surfaces {
            let c = s.cn_alpha(mach);
            cn += c;
            m += c * s.x_cp(mach);
        }
        if cn.abs() > 1e-12 {
            (cn, m / cn)
        } else {
            (cn, self.planform_centroid)
        }
    }

    /// Static margin in calibres of the reference diameter, (X_cp - x_cg) / d, from the linear
    /// CP of [`Barrowman::static_cn_alpha_cp`].
    pub fn static_margin_calibers(&self, mach: f64, x_cg: f64) -> f64 {
        (self.static_cn_alpha_cp(mach).1 - x_cg) / self.reference_diameter
    }

    /// Normal-force coefficient C_N and pitching-moment coefficient about the nose tip times d,
    /// i.e. (C_N, C_N X_cp), at total angle of attack `alpha_rad` (0..pi).
    ///
    /// The linear part is sum C_Na,i sin(alpha): OpenRocket eq. 3.19 carries sin(alpha) for the
    /// body components, and it is used for the fins as well, so that C_N is bounded and vanishes
    /// at alpha = pi. The body-lift term K (A_plan/A_ref) sin^2(alpha) acts at the planform
    /// centroid (OpenRocket eqs. 3.26-3.27).
    pub fn cn_and_moment(&self, mach: f64, alpha_rad: f64) -> (f64, f64) {
        let s = alpha_rad.clamp(0.0, std::f64::consts::PI).sin();
        let mut cna = 0.0;
        let mut ma = 0.0;
        for surf in &self.surfaces {
            let c = surf.cn_alpha(mach);
            cna += c;
            ma += c * surf.x_cp(mach);
        }
        // Body lift, OpenRocket eq. 3.26 (same as body_lift_coefficient, sin reused).
        let bl = BODY_LIFT_K * self.planform_area / self.reference_area * s * s;
        (cna * s + bl, ma * s + bl * self.planform_centroid)
    }

    /// Normal-force coefficient and centre of pressure (m from the tip) including the body-lift
    /// term, for total angle of attack `alpha_rad` (0..pi); see [`Barrowman::cn_and_moment`].
    /// At alpha = 0 the CP is the linear one of [`Barrowman::static_cn_alpha_cp`].
    pub fn cn_cp(&self, mach: f64, alpha_rad: f64) -> (f64, f64) {
        let (cn, m) = self.cn_and_moment(mach, alpha_rad);
        if cn.abs() > 1e-12 {
            (cn, m / cn)
        } else {
            (cn, self.static_cn_alpha_cp(mach).1)
        }
    }

    /// Body-lift normal-force coefficient C_N = K (A_plan / A_ref) sin^2(alpha), K = 1.1
    /// (OpenRocket eq. 3.26, Galejs).
    pub fn body_lift_coefficient(&self, alpha_rad: f64) -> f64 {
        let s = alpha_rad.sin();
        BODY_LIFT_K * self.planform_area / self.reference_area * s * s
    }

    /// x of the body planform centroid, where the body lift acts (OpenRocket eq. 3.27), m.
    pub fn planform_centroid(&self) -> f64 {
        self.planform_centroid
    }

    /// Body planform (side) area A_plan, m^2.
    pub fn planform_area(&self) -> f64 {
        self.planform_area
    }
}

#[cfg(test)]
mod tests;
