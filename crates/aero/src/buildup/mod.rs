//! Zero-lift drag build-up from the airframe geometry, after the OpenRocket technical
//! documentation (Niskanen 2013, edition for OpenRocket 13.05, sec. 3.4 and appendix B), which
//! follows Barrowman (1967) and Hoerner, "Fluid-Dynamic Drag" (1965).
//!
//! C_D0 = (C_D)_friction + sum_T (A_T / A_ref) (C_D)_T (eq. 3.97), with T over the nose and
//! shoulder wave drag, boattail pressure drag, base drag, fin edge drag and launch guides.
//!
//! * Reynolds number R = M a L / nu over the rocket length L, with a and nu of the ISA
//!   troposphere at [`BuildupOptions::altitude_m`] or an explicit [`AirState`].
//! * Power on, the nozzle exit fills part of the base: the base-drag area is the aft base area
//!   less the nozzle exit area, never below zero (OpenRocket sec. 3.4.5, after Hoerner p. 23,
//!   "subtracting the area of the thrusting motors from the base reference area").
//! * Abrupt steps between body components: a step up is charged the stagnation drag on the
//!   annulus, a step down the base drag (OpenRocket's zero-length transitions).
//! * Airfoiled fins also carry thickness wave drag at transonic and supersonic speed
//!   ([`fin_thickness_wave_cd`], Ackeret's thin-airfoil value for a biconvex section, t/c at
//!   the mean aerodynamic chord), which OpenRocket's method lacks. Square and rounded
//!   profiles are flat plates without surface slope; their edge terms are unchanged.

mod axial;
mod friction;
mod guides;
mod local_friction;
mod pressure;

use crate::AeroError;
pub use axial::axial_drag_multiplier;
pub use friction::{
    cf_compressible, cf_partially_laminar, cf_roughness_limited, cf_turbulent,
    compressibility_rough, compressibility_turbulent, reynolds_roughness_critical, AirState,
    Finish,
};
pub use guides::{
    cylinder_crossflow_cd, launch_guide_cd, launch_lug_area, rail_button_cd,
    submerged_dynamic_pressure_ratio, turbulent_boundary_layer_m,
};
pub use local_friction::FrictionModel;
pub use pressure::{
    base_cd, boattail_cd, fin_pressure_cd, fin_thickness_wave_cd, rounded_le_cd, stagnation_cd,
    FinProfile, NosePressure, BICONVEX_WAVE_FACTOR,
};

use crate::drag::DragTable;
use crate::geometry::{Airframe, Component};
use std::f64::consts::PI;

/// Lowest Mach number at which the skin friction's Reynolds number is evaluated.
pub const MIN_FRICTION_MACH: f64 = 0.01;

/// Identical launch guides (launch lugs or rail buttons) treated as protuberances
/// (OpenRocket sec. 3.4.6, eqs. 3.95-3.96).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaunchGuides {
    /// Number of guides.
    pub count: u32,
    /// Frontal area of one guide, m^2 (for a lug see [`launch_lug_area`]).
    pub frontal_area_m2: f64,
    /// Length over outer diameter of one guide; 1 for a rail button (a pin as long as it is
    /// wide, OpenRocket sec. 3.4.6), larger for a lug.
    pub length_over_diameter: f64,
    /// For rail buttons, where they stand in the body's boundary layer: their drag is then
    /// [`rail_button_cd`]'s; `None` for a lug (OpenRocket eq. 3.95, [`launch_guide_cd`]).
    pub in_boundary_layer: Option<BoundaryLayerPlace>,
}

/// A protuberance's height above the body and its distance from the nose tip, where the body's turbulent
/// boundary layer starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayerPlace {
    pub height_m: f64,
    pub x_m: f64,
}

/// Options of the build-up.
#[derive(Debug, Clone, PartialEq)]
pub struct BuildupOptions {
    /// Surface finish of the whole airframe (default regular paint, 60 um).
    pub finish: Finish,
    /// Fin edge profile (default square).
    pub fin_profile: FinProfile,
    /// Nozzle exit diameter, m: reduces the base-drag area when power is on. `None`, or a
    /// non-finite or non-positive value, leaves the base drag unchanged.
    pub nozzle_exit_diameter_m: Option<f64>,
    /// Altitude of the ISA state used for the Reynolds number, m (default 0).
    pub altitude_m: f64,
    /// Explicit air state for the Reynolds number; overrides `altitude_m`.
    pub air: Option<AirState>,
    /// Launch lugs and rail buttons (default none).
    pub launch_guides: Vec<LaunchGuides>,
    /// Partially laminar boundary layer below the critical Reynolds number (OpenRocket's
    /// "perfect finish"); default false: fully turbulent, as the documentation assumes.
    pub partially_laminar: bool,
    /// Length for the Reynolds number and the roughness limit, m; `None` for the airframe's own. A pod's
    /// drag uses the whole rocket's length, as OpenRocket evaluates one Reynolds number for every component
    /// (Niskanen 2013, sec. 3.4.1).
    pub reynolds_length_m: Option<f64>,
    /// Components whose drag is given: (index in the airframe's components, C_D referenced to the reference
    /// area). Such a component's friction, pressure and base drag (the base behind it, a step down after it)
    /// are replaced by the value, as OpenRocket's per-component override CD does (`AerodynamicForces` in
    /// OpenRocket 24.12: an overridden component's friction, pressure and base terms read 0 and its override
    /// is added).
    pub drag_overrides: Vec<(usize, f64)>,
    /// Fin sets whose edge profile is not `fin_profile`: (index in the airframe's components, profile).
    pub fin_profiles: Vec<(usize, FinProfile)>,
    /// Components whose surface is not `finish`: (index in the airframe's components, finish). Each finish's
    /// friction has its own roughness-limited C_f, as OpenRocket computes C_f per component (Niskanen 2013,
    /// sec. 3.4.1).
    pub finishes: Vec<(usize, Finish)>,
}

impl Default for BuildupOptions {
    fn default() -> Self {
        BuildupOptions {
            finish: Finish::RegularPaint,
            fin_profile: FinProfile::Square,
            nozzle_exit_diameter_m: None,
            altitude_m: 0.0,
            air: None,
            launch_guides: Vec::new(),
            partially_laminar: false,
            reynolds_length_m: None,
            drag_overrides: Vec::new(),
            fin_profiles: Vec::new(),
            finishes: Vec::new(),
        }
    }
}

/// Drag coefficient terms at one Mach number, all referred to the airframe's reference area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragBreakdown {
    /// Skin friction of body and fins (eq. 3.85).
    pub friction: f64,
    /// Body pressure drag: nose and shoulder wave drag, boattails, steps up (eqs. 3.86-3.88, B).
    pub pressure: f64,
    /// Base drag at the aft end and at steps down, power off or on (eq. 3.94).
    pub base: f64,
    /// Fin leading- and trailing-edge pressure drag (eqs. 3.89-3.93), plus, for airfoiled
    /// fins, the thickness wave drag of [`fin_thickness_wave_cd`] (see
    /// [`DragBuildup::fin_wave_cd`] for that part alone).
    pub fins: f64,
    /// Launch guides (eqs. 3.95-3.96).
    pub protuberances: f64,
    /// The components' given drag coefficients ([`BuildupOptions::drag_overrides`]).
    pub overrides: f64,
}

impl DragBreakdown {
    /// Sum of all terms, C_D0.
    pub fn total(&self) -> f64 {
        self.friction + self.pressure + self.base + self.fins + self.protuberances + self.overrides
    }
}

/// The drag build-up of one airframe, precomputed for evaluation at any Mach number.
#[derive(Debug, Clone)]
pub struct DragBuildup {
    reference_area: f64,
    length: f64,
    /// The airframe's finish's roughness, m (the tube fins' inside).
    roughness: f64,
    partially_laminar: bool,
    air: AirState,
    /// Friction area sum (1 + 1/(2 f_B)) A_wet,body + sum (1 + 2t/c) A_wet,fins + A_wet,tube fins, m^2, per
    /// finish: (roughness, area).
    friction_areas: Vec<(f64, f64)>,
    /// Nose and shoulder wave-drag curves with their frontal areas.
    noses: Vec<(NosePressure, f64)>,
    /// Boattails: (length, fore diameter, aft diameter, frontal area).
    boattails: Vec<(f64, f64, f64, f64)>,
    /// Frontal area of abrupt steps up (stagnation drag), m^2.
    step_up_area: f64,
    /// Area of abrupt steps down (base drag), m^2.
    step_down_area: f64,
    /// Aft base area, m^2.
    base_area: f64,
    /// Nozzle exit area, m^2.
    nozzle_area: f64,
    /// Fin sets: (leading-edge sweep angle, frontal area N t s).
    fin_sets: Vec<(f64, f64, FinProfile)>,
    /// Fin sets: (planform area N A_fin, thickness over MAC length t/c).
    fin_planforms: Vec<(f64, f64, FinProfile)>,
    /// Launch guides: (total area, l/d, place in the boundary layer of rail buttons).
    guides: Vec<(f64, f64, Option<BoundaryLayerPlace>)>,
    /// Tube fin sets (their pressure drag; their friction is in `friction_area`).
    tube_fins: Vec<crate::geometry::TubeFinSet>,
    /// Sum of the components' given drag coefficients.
    override_cd: f64,
}

impl DragBuildup {
    /// Precomputes the geometry terms of `airframe` under `options`. Out-of-range option values
    /// are neutralised rather than rejected: a non-finite altitude is taken as 0, a non-positive
    /// nozzle diameter as no nozzle, launch guides with non-positive area are ignored.
    pub fn new(airframe: &Airframe, options: &BuildupOptions) -> Self {
        let reference_area = airframe.reference_area();
        let length = airframe.length();
        let air = options
            .air
            .unwrap_or_else(|| AirState::isa(options.altitude_m));

        let overridden = |i: usize| options.drag_overrides.iter().any(|o| o.0 == i);
        let override_cd: f64 = options
            .drag_overrides
            .iter()
            .filter(|o| o.0 < airframe.components.len() && o.1.is_finite())
            .map(|o| o.1)
            .sum();
        let mut bodies: Vec<(usize, &Component)> = airframe
            .components
            .iter()
            .enumerate()
            .filter(|(_, c)| c.is_body())
            .collect();
        bodies.sort_by(|(_, a), (_, b)| {
            let pa = a.body_extent().map(|e| e.0).unwrap_or(0.0);
            let pb = b.body_extent().map(|e| e.0).unwrap_or(0.0);
            pa.total_cmp(&pb)
        });
        let max_d = 2.0
            * bodies
                .iter()
                .map(|(_, c)| {
                    let (a, b) = c.body_extent().unwrap_or((0.0, 0.0));
                    c.radius_at(a)
                        .unwrap_or(0.0)
                        .max(c.radius_at(b).unwrap_or(0.0))
                })
                .fold(0.0, f64::max);

        // Friction areas (eq. 3.85): body wetted area with the fineness correction, fins with
        // the thickness correction.
        let mut fin_wet = 0.0;
        let mut fin_wet_corrected = 0.0;
        let mut fin_sets = Vec::new();
        let mut fin_planforms = Vec::new();
        for (i, c) in airframe.components.iter().enumerate() {
            if let (
                Component::Fins {
                    count, thickness_m, ..
                },
                Some(p),
            ) = (c, c.fin_planform())
            {
                let wet = 2.0 * *count as f64 * p.area();
                fin_wet += wet;
                if overridden(i) {
                    continue;
                }
                fin_wet_corrected += (1.0 + 2.0 * thickness_m / p.mac_length()) * wet;
                let sweep = (p.sweep_length_m / p.span_m).atan();
                let profile = options
                    .fin_profiles
                    .iter()
                    .find(|f| f.0 == i)
                    .map_or(options.fin_profile, |f| f.1);
                fin_sets.push((sweep, *count as f64 * thickness_m * p.span_m, profile));
                fin_planforms.push((
                    *count as f64 * p.area(),
                    thickness_m / p.mac_length(),
                    profile,
                ));
            }
        }
        // The body's wetted area less that of the body components whose drag is given.
        let given_wet: f64 = bodies
            .iter()
            .filter(|(i, _)| overridden(*i))
            .map(|(_, c)| c.lateral_area())
            .sum();
        let body_wet = (airframe.wetted_area() - fin_wet - given_wet).max(0.0);
        let fineness = if max_d > 0.0 { length / max_d } else { 1.0 };
        // Tube fins: their outer surfaces, with no thickness correction (OpenRocket's TubeFinSetCalc).
        let tube_fins: Vec<_> = airframe
            .components
            .iter()
            .enumerate()
            .filter(|(i, _)| !overridden(*i))
            .filter_map(|(_, c)| c.tube_fins())
            .collect();
        let tube_wet: f64 = tube_fins.iter().map(|t| t.wetted_area()).sum();
        let body_factor = 1.0 + 1.0 / (2.0 * fineness);
        let friction_area = body_factor * body_wet + fin_wet_corrected + tube_wet;
        // The components of another finish: their friction areas move to that finish's roughness.
        let mut friction_areas = vec![(options.finish.roughness_m(), friction_area)];
        for &(i, finish) in &options.finishes {
            let Some(c) = airframe.components.get(i) else {
                continue;
            };
            if overridden(i) {
                continue;
            }
            let area = match c {
                Component::Fins { thickness_m, .. } => c.fin_planform().map_or(0.0, |p| {
                    let wet = 2.0 * c.fin_count() as f64 * p.area();
                    (1.0 + 2.0 * thickness_m / p.mac_length()) * wet
                }),
                Component::TubeFins { .. } => c.tube_fins().map_or(0.0, |t| t.wetted_area()),
                _ => body_factor * c.lateral_area(),
            };
            let r = finish.roughness_m();
            friction_areas[0].1 -= area;
            match friction_areas[1..].iter_mut().find(|g| g.0 == r) {
                Some(g) => g.1 += area,
                None => friction_areas.push((r, area)),
            }
        }
        friction_areas[0].1 = friction_areas[0].1.max(0.0);

        // Body pressure terms, fore to aft.
        let mut noses = Vec::new();
        let mut boattails = Vec::new();
        let mut step_up_area = 0.0;
        let mut step_down_area = 0.0;
        let mut prev_aft_r = 0.0;
        // The component ahead, whose base a step down exposes (OpenRocket charges it that base drag).
        let mut prev: Option<usize> = None;
        for &(i, c) in &bodies {
            let (fore_r, aft_r) = match *c {
                Component::Nose {
                    base_diameter_m, ..
                } => (0.0, base_diameter_m / 2.0),
                Component::BodyTube { diameter_m, .. } => (diameter_m / 2.0, diameter_m / 2.0),
                Component::Transition {
                    fore_diameter_m,
                    aft_diameter_m,
                    ..
                } => (fore_diameter_m / 2.0, aft_diameter_m / 2.0),
                Component::Fins { .. } | Component::TubeFins { .. } => continue,
            };
            let annulus = PI * (fore_r * fore_r - prev_aft_r * prev_aft_r);
            if annulus > 0.0 {
                if !overridden(i) {
                    step_up_area += annulus;
                }
            } else if !prev.is_some_and(overridden) {
                step_down_area += -annulus;
            }
            prev = Some(i);
            prev_aft_r = aft_r;
            if overridden(i) {
                continue;
            }
            match *c {
                Component::Nose {
                    shape,
                    length_m,
                    base_diameter_m,
                    ..
                } => {
                    let r = base_diameter_m / 2.0;
                    // Joint angle from the profile slope just ahead of the base.
                    let h = 1e-5 * length_m;
                    let slope = (r - shape.radius(length_m - h, length_m, r)) / h;
                    let joint_sin = slope / (1.0 + slope * slope).sqrt();
                    noses.push((
                        NosePressure::nose(shape, length_m, r, joint_sin),
                        PI * r * r,
                    ));
                }
                Component::Transition {
                    length_m,
                    fore_diameter_m,
                    aft_diameter_m,
                    ..
                } => {
                    let area = PI * (aft_r * aft_r - fore_r * fore_r).abs();
                    if aft_r > fore_r {
                        noses.push((NosePressure::shoulder(length_m, fore_r, aft_r), area));
                    } else if aft_r < fore_r {
                        boattails.push((length_m, fore_diameter_m, aft_diameter_m, area));
                    }
                }
                _ => {}
            }
        }
        let base_area = if prev.is_some_and(overridden) {
            0.0
        } else {
            PI * prev_aft_r * prev_aft_r
        };
        let nozzle_area = match options.nozzle_exit_diameter_m {
            Some(d) if d.is_finite() && d > 0.0 => PI * d * d / 4.0,
            _ => 0.0,
        };
        let guides = options
            .launch_guides
            .iter()
            .filter(|g| g.frontal_area_m2.is_finite() && g.frontal_area_m2 > 0.0)
            .map(|g| {
                (
                    g.count as f64 * g.frontal_area_m2,
                    g.length_over_diameter,
                    g.in_boundary_layer,
                )
            })
            .collect();
        DragBuildup {
            reference_area,
            length: match options.reynolds_length_m {
                Some(l) if l.is_finite() && l > 0.0 => l,
                _ => length,
            },
            roughness: options.finish.roughness_m(),
            partially_laminar: options.partially_laminar,
            air,
            friction_areas,
            noses,
            boattails,
            step_up_area,
            step_down_area,
            base_area,
            nozzle_area,
            fin_sets,
            fin_planforms,
            guides,
            tube_fins,
            override_cd,
        }
    }

    /// The friction term's inputs, for following the flight's own air ([`FrictionModel`]).
    pub fn friction_model(&self) -> FrictionModel {
        let per_reference: Vec<(f64, f64)> = self
            .friction_areas
            .iter()
            .map(|&(r, a)| (r, a / self.reference_area))
            .collect();
        FrictionModel::with_finishes(
            self.length,
            self.partially_laminar,
            &per_reference,
            self.air,
        )
    }

    /// Reynolds number over the rocket length at `mach`, R = M a L / nu.
    pub fn reynolds(&self, mach: f64) -> f64 {
        let m = if mach.is_finite() { mach.max(0.0) } else { 0.0 };
        m * self.air.speed_of_sound_m_s * self.length / self.air.kinematic_viscosity_m2_s
    }

    /// The drag terms at `mach`, power off or on.
    pub fn breakdown(&self, mach: f64, power_on: bool) -> DragBreakdown {
        let m = if mach.is_finite() { mach.max(0.0) } else { 0.0 };
        let ar = self.reference_area;
        // The Reynolds number is taken at no less than Mach 0.01 (3.4 m/s at sea level). Below it the rocket
        // is still on the pad, and OpenRocket's low-Reynolds constant (C_f = 1.48e-2 under R = 1e4, eq. 3.81)
        // would multiply the friction several times over across the first table interval.
        let reynolds = self.reynolds(m.max(MIN_FRICTION_MACH));
        let friction = self
            .friction_areas
            .iter()
            .map(|&(roughness, area)| {
                cf_compressible(reynolds, m, roughness, self.length, self.partially_laminar) * area
            })
            .sum::<f64>()
            / ar;
        let mut pressure: f64 = self.noses.iter().map(|(n, a)| n.cd(m) * a).sum::<f64>();
        pressure += self
            .boattails
            .iter()
            .map(|&(l, d1, d2, a)| boattail_cd(m, l, d1, d2) * a)
            .sum::<f64>();
        pressure += stagnation_cd(m) * self.step_up_area;
        let aft = if power_on {
            (self.base_area - self.nozzle_area).max(0.0)
        } else {
            self.base_area
        };
        let base = base_cd(m) * (aft + self.step_down_area);
        let fins: f64 = self
            .fin_sets
            .iter()
            .map(|&(sweep, a, profile)| fin_pressure_cd(m, profile, sweep) * a)
            .sum::<f64>()
            + self.fin_wave_cd(m) * ar
            + self.tube_fin_pressure_area(m);
        let protuberances: f64 = self
            .guides
            .iter()
            .map(|&(a, ld, place)| match place {
                Some(p) => rail_button_cd(m, p.height_m, p.x_m, &self.air) * a,
                None => launch_guide_cd(m, ld) * a,
            })
            .sum();
        DragBreakdown {
            friction,
            pressure: pressure / ar,
            base: base / ar,
            fins: fins / ar,
            protuberances: protuberances / ar,
            overrides: self.override_cd,
        }
    }

    /// Pressure drag of the tube fins at `mach` times the reference area (m^2): the internal flow's pressure
    /// drop, 0.7 of the stagnation and base drag on the walls' annulus and the full stagnation and base drag on
    /// the interstices ([`crate::geometry::TubeFinSet`], after OpenRocket 24.12's TubeCalc and TubeFinSetCalc).
    fn tube_fin_pressure_area(&self, m: f64) -> f64 {
        let v = m.max(MIN_FRICTION_MACH) * self.air.speed_of_sound_m_s;
        let blunt = stagnation_cd(m) + base_cd(m);
        self.tube_fins
            .iter()
            .map(|t| {
                t.internal_drag_area(m, v, self.air.kinematic_viscosity_m2_s, self.roughness)
                    + blunt * (0.7 * t.wall_area() + t.interstice_area())
            })
            .sum()
    }

    /// Thickness wave drag of the fins at `mach`, referred to the reference area: for the fin sets of
    /// [`FinProfile::Airfoil`], sum N A_fin [`fin_thickness_wave_cd`](M, t/MAC) / A_ref;
    /// 0 for the flat-plate profiles. Included in [`DragBreakdown::fins`].
    pub fn fin_wave_cd(&self, mach: f64) -> f64 {
        let m = if mach.is_finite() { mach.max(0.0) } else { 0.0 };
        self.fin_planforms
            .iter()
            .filter(|p| p.2 == FinProfile::Airfoil)
            .map(|&(area, tc, _)| fin_thickness_wave_cd(m, tc) * area)
            .sum::<f64>()
            / self.reference_area
    }

    /// Zero-lift drag coefficient C_D0 at `mach`, power off or on.
    pub fn cd(&self, mach: f64, power_on: bool) -> f64 {
        self.breakdown(mach, power_on).total()
    }

    /// Axial force coefficient at `mach` and angle of attack `alpha_rad`:
    /// C_D0 times [`axial_drag_multiplier`] (OpenRocket sec. 3.4.7).
    pub fn axial_cd(&self, mach: f64, alpha_rad: f64, power_on: bool) -> f64 {
        self.cd(mach, power_on) * axial_drag_multiplier(alpha_rad)
    }

    /// Drag table over the given Mach numbers, power off and power on columns. Non-finite or
    /// negative Mach numbers are skipped; with none left the table holds the Mach 0 values. An estimate that
    /// is not finite at a Mach number (a degenerate geometry) is an error naming it, never a silent value; a
    /// negative one (which the build-up does not produce for a valid airframe) is refused the same way.
    pub fn table(&self, machs: &[f64]) -> Result<DragTable, AeroError> {
        let mut ms: Vec<f64> = machs
            .iter()
            .copied()
            .filter(|m| m.is_finite() && *m >= 0.0)
            .collect();
        if ms.is_empty() {
            ms.push(0.0);
        }
        let column = |power_on: bool| -> Result<Vec<(f64, f64)>, AeroError> {
            ms.iter()
                .map(|&m| {
                    let cd = self.cd(m, power_on);
                    if cd.is_finite() && cd >= 0.0 {
                        Ok((m, cd))
                    } else {
                        Err(AeroError::InvalidTable {
                            field: format!("estimated drag, power {}, at Mach {m}", if power_on { "on" } else { "off" }),
                            value: cd.to_string(),
                            accepted: "a finite, non-negative drag coefficient: check the airframe's dimensions".into(),
                        })
                    }
                })
                .collect()
        };
        DragTable::from_mach_cd(column(false)?, Some(column(true)?))
    }
}

#[cfg(test)]
mod tests;
