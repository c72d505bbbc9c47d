//! Pressure drag terms: stagnation and base pressure, nose and shoulder wave drag, boattails,
//! fin edges and launch guides.
//!
//! Sources: OpenRocket technical documentation (Niskanen 2013, edition for OpenRocket 13.05),
//! sec. 3.4.3-3.4.6, eqs. 3.86-3.96, and appendix B (eqs. B.1-B.9), which rest on Hoerner,
//! "Fluid-Dynamic Drag" (1965), Barrowman (1967) and Stoney, NASA TR R-100 (1961). Every
//! coefficient here is referred to its own area (frontal, base, fin frontal); the caller scales
//! it to the reference area (eq. 3.97).

use crate::geometry::NoseShape;

/// Ratio of specific heats of air.
const GAMMA: f64 = 1.4;

/// Stagnation pressure drag coefficient of a blunt cylinder, C_stag = 0.85 q_stag/q with
/// q_stag/q = 1 + M^2/4 + M^4/40 subsonic and 1.84 - 0.76/M^2 + 0.166/M^4 + 0.035/M^6
/// supersonic (OpenRocket eqs. B.1-B.2; Hoerner pp. 15-2, 16-3).
pub fn stagnation_cd(mach: f64) -> f64 {
    let m = sanitize(mach);
    let q = if m <= 1.0 {
        1.0 + m * m / 4.0 + m.powi(4) / 40.0
    } else {
        1.84 - 0.76 / (m * m) + 0.166 / m.powi(4) + 0.035 / m.powi(6)
    };
    0.85 * q
}

/// Base drag coefficient, 0.12 + 0.13 M^2 below Mach 1 and 0.25/M above (OpenRocket eq. 3.94).
pub fn base_cd(mach: f64) -> f64 {
    let m = sanitize(mach);
    if m <= 1.0 {
        0.12 + 0.13 * m * m
    } else {
        0.25 / m
    }
}

/// Boattail pressure drag relative to the boattail frontal area (OpenRocket eq. 3.88, with
/// A_base/A_boattail folded into the caller's choice of area as OpenRocket does): the base drag
/// for length-to-height ratio gamma = l/(d1 - d2) <= 1, none for gamma >= 3, linear between.
pub fn boattail_cd(mach: f64, length_m: f64, fore_diameter_m: f64, aft_diameter_m: f64) -> f64 {
    let dd = fore_diameter_m - aft_diameter_m;
    if !(dd > 0.0) {
        return 0.0;
    }
    let g = length_m / dd;
    let f = if g <= 1.0 {
        1.0
    } else if g >= 3.0 {
        0.0
    } else {
        (3.0 - g) / 2.0
    };
    base_cd(mach) * f
}

/// Profile of a fin's leading and trailing edges (OpenRocket sec. 3.4.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FinProfile {
    /// Flat plate with square edges: stagnation drag at the leading edge, full base drag at
    /// the trailing edge.
    #[default]
    Square,
    /// Rounded leading and trailing edges: cylinder leading edge, half the base drag.
    Rounded,
    /// Airfoil: rounded leading edge, tapering trailing edge without base drag.
    Airfoil,
}

/// Leading-edge pressure drag of a rounded edge perpendicular to the flow (Barrowman 1967;
/// OpenRocket eq. 3.89): (1 - M^2)^-0.417 - 1 below M 0.9, 1 - 1.785 (M - 0.9) between 0.9
/// and 1, 1.214 - 0.502/M^2 + 0.1095/M^4 above 1.
///
/// The middle branch is printed in the documentation as 1/(1 - 1.785 (M - 0.9)), which joins
/// neither neighbour (1.0 at 0.9 against 0.9987, 1.22 at 1 against 0.8215); the linear form
/// 1 - 1.785 (M - 0.9) joins both and is used here.
pub fn rounded_le_cd(mach: f64) -> f64 {
    let m = sanitize(mach);
    if m < 0.9 {
        (1.0 - m * m).powf(-0.417) - 1.0
    } else if m < 1.0 {
        1.0 - 1.785 * (m - 0.9)
    } else {
        1.214 - 0.502 / (m * m) + 0.1095 / m.powi(4)
    }
}

/// Fin pressure drag relative to the fin frontal area N t s (OpenRocket eqs. 3.90-3.93): the
/// leading-edge term of the profile times cos^2 of the leading-edge sweep angle (cross-flow
/// principle, eq. 3.91) plus the trailing-edge term.
pub fn fin_pressure_cd(mach: f64, profile: FinProfile, le_sweep_rad: f64) -> f64 {
    let c = le_sweep_rad.cos();
    let le = match profile {
        FinProfile::Square => stagnation_cd(mach),
        FinProfile::Rounded | FinProfile::Airfoil => rounded_le_cd(mach),
    } * c
        * c;
    let te = match profile {
        FinProfile::Square => base_cd(mach),
        FinProfile::Rounded => 0.5 * base_cd(mach),
        FinProfile::Airfoil => 0.0,
    };
    le + te
}

/// Ackeret's thickness wave-drag factor of a symmetric biconvex (parabolic-arc) section,
/// c_d = (16/3) (t/c)^2 / sqrt(M^2 - 1) (linearised supersonic airfoil theory: c_d =
/// (2/beta)(1/c) int (y_u'^2 + y_l'^2) dx; Liepmann & Roshko, "Elements of Gasdynamics",
/// 1957, ch. 8). A double wedge would give 4 (t/c)^2 / beta.
pub const BICONVEX_WAVE_FACTOR: f64 = 16.0 / 3.0;

/// Thickness wave drag of an airfoiled fin section, relative to the fin planform area (one
/// side of one fin), for thickness ratio t/c.
///
/// The section is taken as biconvex: c_d = K (t/c)^2 / sqrt(M^2 - 1), K =
/// [`BICONVEX_WAVE_FACTOR`]. Thin-airfoil theory is singular at Mach 1; transonic similarity
/// (von Karman 1947; Liepmann & Roshko ch. 12) says it holds for a similarity parameter
/// chi = (M^2 - 1) / ((gamma + 1) t/c)^(2/3) well above 1, and that the drag near Mach 1
/// scales as (t/c)^(5/3) / (gamma + 1)^(1/3). Here Ackeret's value is used for chi >= 1,
/// i.e. M >= M_1 = sqrt(1 + b^2) with b = ((gamma + 1) t/c)^(1/3), where it equals
/// K (t/c)^2 / b, which has that transonic scaling. Below M_0 = sqrt(1 - b^2) (chi = -1) the
/// section is taken as subcritical (no wave drag). Between M_0 and M_1 a cubic joins zero
/// value and slope at M_0 to the value and slope of Ackeret's formula at M_1: finite,
/// continuous with its first derivative, non-negative, and peaking just above Mach 1.
///
/// Only the sloped surfaces of an airfoil are charged here: a flat plate (square or rounded
/// edges) has no surface slope and so no such term, its edges being charged separately by
/// [`fin_pressure_cd`].
pub fn fin_thickness_wave_cd(mach: f64, thickness_ratio: f64) -> f64 {
    let m = sanitize(mach);
    let tc = if thickness_ratio.is_finite() {
        thickness_ratio.max(0.0)
    } else {
        0.0
    };
    if tc == 0.0 {
        return 0.0;
    }
    let k = BICONVEX_WAVE_FACTOR * tc * tc;
    let b = ((GAMMA + 1.0) * tc).cbrt();
    let m1 = (1.0 + b * b).sqrt();
    if m >= m1 {
        return k / (m * m - 1.0).sqrt();
    }
    let m0 = (1.0 - b * b).max(0.0).sqrt();
    if m <= m0 {
        return 0.0;
    }
    // Ackeret at M_1: value k / b, slope -k M_1 / b^3 (d/dM (M^2 - 1)^(-1/2)).
    let y1 = k / b;
    let d1 = -k * m1 / (b * b * b);
    let h = m1 - m0;
    let t = (m - m0) / h;
    let (t2, t3) = (t * t, t * t * t);
    ((-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * d1).max(0.0)
}

/// Wave (pressure) drag of a nose cone or a growing shoulder over Mach, relative to its frontal
/// area pi (r_aft^2 - r_fore^2), as a tabulated curve (OpenRocket appendix B.5).
#[derive(Debug, Clone, PartialEq)]
pub struct NosePressure {
    /// (Mach, Cd) points of the transonic/supersonic curve, ascending Mach.
    points: Vec<(f64, f64)>,
    /// Subsonic fit a M^b + c0 below the first point (eq. 3.87), if the curve starts above 0.
    subsonic: Option<(f64, f64, f64, f64)>,
}

impl NosePressure {
    /// Curve for a nose cone of the given shape, length and base radius; `joint_sin` is
    /// sin(phi), the joint angle between the profile and the body at the base (eq. 3.86).
    pub fn nose(shape: NoseShape, length_m: f64, base_radius_m: f64, joint_sin: f64) -> Self {
        let fineness = length_m / (2.0 * base_radius_m);
        // OpenRocket's ogive parameter kappa: 1 for the tangent ogive, 0 for the cone; taken
        // as the ratio of the tangent-ogive arc radius to the secant arc radius (the arc
        // radius grows without bound toward the cone).
        let kappa = match shape {
            NoseShape::SecantOgive { radius_m } => {
                let (l, r) = (length_m, base_radius_m);
                let rho_t = (r * r + l * l) / (2.0 * r);
                (rho_t / radius_m).clamp(0.0, 1.0)
            }
            _ => 1.0,
        };
        Self::build(shape, fineness, joint_sin, kappa)
    }

    /// Curve for a conical shoulder (a transition growing aft) of the given length and fore
    /// and aft radii: treated as a cone of fineness l / (2 (r_aft - r_fore)) (OpenRocket sec.
    /// 3.4.3, "Shoulder pressure drag").
    pub fn shoulder(length_m: f64, fore_radius_m: f64, aft_radius_m: f64) -> Self {
        let dr = aft_radius_m - fore_radius_m;
        let fineness = length_m / (2.0 * dr);
        let sin_eps = dr / (dr * dr + length_m * length_m).sqrt();
        Self::build(NoseShape::Conical, fineness, sin_eps, 0.0)
    }

    fn build(shape: NoseShape, fineness: f64, joint_sin: f64, kappa: f64) -> Self {
        let f = if fineness.is_finite() && fineness > 0.0 {
            fineness
        } else {
            0.0
        };
        // Half-apex angle of the cone of the same length and diameter (eq. B.3).
        let sin_eps = 1.0 / (1.0 + 4.0 * f * f).sqrt();
        let cone = || cone_points(sin_eps, 1.0);
        // Blend two curves with weight p on the second, on the union of their Mach points.
        let blend = |a: Vec<(f64, f64)>, b: Vec<(f64, f64)>, p: f64| {
            let mut xs: Vec<f64> = a.iter().chain(b.iter()).map(|q| q.0).collect();
            xs.sort_by(f64::total_cmp);
            xs.dedup();
            xs.iter()
                .map(|&m| (m, (1.0 - p) * lin(&a, m) + p * lin(&b, m)))
                .collect::<Vec<_>>()
        };
        let stoney = |t: &[(f64, f64)]| t.to_vec();
        // Fineness-3 data, extrapolated to the nose's fineness with eq. B.9.
        let fn3: Option<Vec<(f64, f64)>> = match shape {
            NoseShape::Conical => None,
            NoseShape::TangentOgive | NoseShape::SecantOgive { .. } => None,
            NoseShape::Elliptical => Some(stoney(&ELLIPSOID)),
            NoseShape::PowerSeries { n } => {
                let n = n.clamp(0.0, 1.0);
                Some(if n <= 0.25 {
                    blend(blunt_points(), stoney(&X14), n * 4.0)
                } else if n <= 0.5 {
                    blend(stoney(&X14), stoney(&X12), (n - 0.25) * 4.0)
                } else if n <= 0.75 {
                    blend(stoney(&X12), stoney(&X34), (n - 0.5) * 4.0)
                } else {
                    blend(stoney(&X34), cone(), (n - 0.75) * 4.0)
                })
            }
            NoseShape::Parabolic { k } => {
                let k = k.clamp(0.0, 1.0);
                Some(if k <= 0.5 {
                    blend(cone(), stoney(&PARABOLIC12), k * 2.0)
                } else if k <= 0.75 {
                    blend(stoney(&PARABOLIC12), stoney(&PARABOLIC34), (k - 0.5) * 4.0)
                } else {
                    blend(stoney(&PARABOLIC34), stoney(&PARABOLIC), (k - 0.75) * 4.0)
                })
            }
            NoseShape::VonKarman => Some(stoney(&VON_KARMAN)),
            NoseShape::LvHaack => Some(stoney(&LV_HAACK)),
        };
        let points = match (shape, fn3) {
            (_, Some(curve)) => {
                // Eq. B.9: C = C_0 (C_3 / C_0)^log4(f_N + 1), C_0 the blunt-cylinder value.
                let e = (f + 1.0).ln() / 4f64.ln();
                curve
                    .into_iter()
                    .map(|(m, c3)| {
                        let c0 = stagnation_cd(m);
                        (m, c0 * (c3.max(0.0) / c0).powf(e))
                    })
                    .collect()
            }
            (NoseShape::TangentOgive, None) => cone_points(sin_eps, ogive_multiplier(1.0)),
            (NoseShape::SecantOgive { .. }, None) => cone_points(sin_eps, ogive_multiplier(kappa)),
            _ => cone(),
        };
        let c0 = 0.8 * joint_sin * joint_sin;
        let subsonic = subsonic_fit(&points, c0);
        NosePressure { points, subsonic }
    }

    /// Pressure drag coefficient at `mach`, relative to the frontal area.
    pub fn cd(&self, mach: f64) -> f64 {
        let m = sanitize(mach);
        let first = self.points.first().map(|p| p.0).unwrap_or(0.0);
        if m < first {
            return match self.subsonic {
                Some((a, b, c0, m0)) => a * (m / m0).powf(b) + c0,
                None => lin(&self.points, m),
            };
        }
        lin(&self.points, m)
    }
}

/// Ogive shape factor 0.72 (kappa - 0.5)^2 + 0.82 (OpenRocket eq. B.8).
fn ogive_multiplier(kappa: f64) -> f64 {
    0.72 * (kappa - 0.5).powi(2) + 0.82
}

/// Cone wave drag from M = 1 upward, times `mul` (OpenRocket appendix B.2): cubic in Mach
/// between 1 and 1.3 matching C(1) = sin(eps) (eq. B.6), dC/dM(1) = 4/(gamma+1) (1 - C(1)/2)
/// (eq. B.5), and the value and slope of eq. B.4 at 1.3; eq. B.4,
/// 2.1 sin^2(eps) + 0.5 sin(eps)/sqrt(M^2 - 1), above. Sampled every 0.02 up to Mach 4.
fn cone_points(sin_eps: f64, mul: f64) -> Vec<(f64, f64)> {
    let s = sin_eps;
    let y0 = s;
    let d0 = 4.0 / (GAMMA + 1.0) * (1.0 - 0.5 * y0);
    let sup = |m: f64| 2.1 * s * s + 0.5 * s / (m * m - 1.0).sqrt();
    let y1 = sup(1.3);
    let d1 = -0.5 * s * 1.3 / (1.3f64 * 1.3 - 1.0).powf(1.5);
    let h = 0.3;
    let hermite = |m: f64| {
        let t = (m - 1.0) / h;
        let (t2, t3) = (t * t, t * t * t);
        (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * h * d0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * h * d1
    };
    let mut pts = Vec::new();
    for i in 0..=15 {
        let m = 1.0 + 0.02 * i as f64;
        pts.push((m, mul * hermite(m)));
    }
    for i in 1..=134 {
        let m = 1.3 + 0.02 * i as f64;
        pts.push((m, mul * sup(m)));
    }
    pts
}

/// Blunt-cylinder curve, the stagnation drag every 0.05 Mach up to 3 (as OpenRocket tabulates it).
fn blunt_points() -> Vec<(f64, f64)> {
    (0..60)
        .map(|i| {
            let m = 0.05 * i as f64;
            (m, stagnation_cd(m))
        })
        .collect()
}

/// Subsonic fit a (M/M_0)^b + c0 below the first point M_0 of the curve (OpenRocket eq. 3.87,
/// there written a M^b + c0 for a first point at M = 1; normalising by M_0 keeps the fit exact
/// for curves that start elsewhere): a and b fit the value and the slope at M_0. None when the curve starts at zero (the
/// pressure drag is then zero below it) or when the fit would not rise (as in OpenRocket).
fn subsonic_fit(points: &[(f64, f64)], c0: f64) -> Option<(f64, f64, f64, f64)> {
    let &(m0, v0) = points.first()?;
    if v0 < 0.001 || !(m0 > 0.0) {
        return None;
    }
    let deriv = (lin(points, m0 + 0.01) - v0) / 0.01;
    if c0 >= v0 - 0.01 || deriv <= 0.01 {
        return None;
    }
    let a = v0 - c0;
    // d/dM (a (M/m0)^b) = a b / m0 at M = m0  ->  b = deriv m0 / a.
    let b = deriv * m0 / a;
    Some((a, b, c0, m0))
}

/// Linear interpolation in ascending points, constant beyond the ends.
fn lin(points: &[(f64, f64)], x: f64) -> f64 {
    match points {
        [] => 0.0,
        [(_, y)] => *y,
        _ => {
            if x <= points[0].0 {
                return points[0].1;
            }
            for w in points.windows(2) {
                let ((x0, y0), (x1, y1)) = (w[0], w[1]);
                if x <= x1 {
                    return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
                }
            }
            points[points.len() - 1].1
        }
    }
}

pub(crate) fn sanitize(mach: f64) -> f64 {
    if mach.is_finite() {
        mach.max(0.0)
    } else {
        0.0
    }
}

// Stoney, NASA TR R-100 (1961) p. 16: wave drag of fineness-ratio-3 noses over Mach, as
// tabulated in OpenRocket (SymmetricComponentCalc); OpenRocket appendix B.3.
const ELLIPSOID: [(f64, f64); 7] = [
    (1.2, 0.110),
    (1.25, 0.128),
    (1.3, 0.140),
    (1.4, 0.148),
    (1.6, 0.152),
    (2.0, 0.159),
    (2.4, 0.162),
];
const X14: [(f64, f64); 9] = [
    (1.2, 0.140),
    (1.3, 0.156),
    (1.4, 0.169),
    (1.6, 0.192),
    (1.8, 0.206),
    (2.2, 0.227),
    (2.6, 0.241),
    (3.0, 0.249),
    (3.6, 0.252),
];
const X12: [(f64, f64); 9] = [
    (0.925, 0.0),
    (0.95, 0.014),
    (1.0, 0.050),
    (1.05, 0.060),
    (1.1, 0.059),
    (1.2, 0.081),
    (1.3, 0.084),
    (1.7, 0.085),
    (2.0, 0.078),
];
const X34: [(f64, f64); 10] = [
    (0.8, 0.0),
    (0.9, 0.015),
    (1.0, 0.078),
    (1.06, 0.121),
    (1.2, 0.110),
    (1.4, 0.098),
    (1.6, 0.090),
    (2.0, 0.084),
    (2.8, 0.078),
    (3.4, 0.074),
];
const VON_KARMAN: [(f64, f64); 10] = [
    (0.9, 0.0),
    (0.95, 0.010),
    (1.0, 0.027),
    (1.05, 0.055),
    (1.1, 0.070),
    (1.2, 0.081),
    (1.4, 0.095),
    (1.6, 0.097),
    (2.0, 0.091),
    (3.0, 0.083),
];
const LV_HAACK: [(f64, f64); 9] = [
    (0.9, 0.0),
    (0.95, 0.010),
    (1.0, 0.024),
    (1.05, 0.066),
    (1.1, 0.084),
    (1.2, 0.100),
    (1.4, 0.114),
    (1.6, 0.117),
    (2.0, 0.113),
];
const PARABOLIC: [(f64, f64); 8] = [
    (0.95, 0.0),
    (0.975, 0.016),
    (1.0, 0.041),
    (1.05, 0.092),
    (1.1, 0.109),
    (1.2, 0.119),
    (1.4, 0.113),
    (1.7, 0.108),
];
const PARABOLIC12: [(f64, f64); 9] = [
    (0.8, 0.0),
    (0.9, 0.016),
    (0.95, 0.042),
    (1.0, 0.100),
    (1.05, 0.126),
    (1.1, 0.125),
    (1.3, 0.100),
    (1.5, 0.090),
    (1.8, 0.088),
];
const PARABOLIC34: [(f64, f64); 8] = [
    (0.9, 0.0),
    (0.95, 0.023),
    (1.0, 0.073),
    (1.05, 0.098),
    (1.1, 0.107),
    (1.2, 0.106),
    (1.4, 0.089),
    (1.7, 0.082),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stagnation_and_base_values() {
        assert!((stagnation_cd(0.0) - 0.85).abs() < 1e-15);
        // q_stag/q at M 0.5: 1 + 0.0625 + 0.0015625.
        assert!((stagnation_cd(0.5) - 0.85 * 1.064_062_5).abs() < 1e-12);
        // At M = 1 the branches give 1.275 and 1.281: a 0.5 % step in the published fits.
        let step = stagnation_cd(1.000_001) - stagnation_cd(1.0);
        assert!(step > 0.0 && step < 0.85 * 0.007, "{step}");
        assert!((base_cd(0.0) - 0.12).abs() < 1e-15);
        assert!((base_cd(0.5) - (0.12 + 0.13 * 0.25)).abs() < 1e-15);
        assert!((base_cd(2.0) - 0.125).abs() < 1e-15);
        // 0.12 + 0.13 = 0.25 = 0.25/1: continuous at Mach 1.
        assert!((base_cd(0.999_999) - base_cd(1.000_001)).abs() < 1e-5);
    }

    #[test]
    fn boattail_ramp() {
        // gamma = 0.06 / 0.04 = 1.5 -> (3 - 1.5)/2 = 0.75 of the base drag.
        assert!((boattail_cd(0.3, 0.06, 0.127, 0.087) - 0.75 * base_cd(0.3)).abs() < 1e-12);
        assert_eq!(boattail_cd(0.3, 0.2, 0.127, 0.087), 0.0);
        assert!((boattail_cd(0.3, 0.02, 0.127, 0.087) - base_cd(0.3)).abs() < 1e-15);
        assert_eq!(boattail_cd(0.3, 0.02, 0.087, 0.127), 0.0);
    }

    #[test]
    fn fin_edges() {
        // Square profile, unswept: stagnation + base.
        let sq = fin_pressure_cd(0.3, FinProfile::Square, 0.0);
        assert!((sq - stagnation_cd(0.3) - base_cd(0.3)).abs() < 1e-15);
        // Sweep reduces only the leading edge, by cos^2.
        let sw = fin_pressure_cd(0.3, FinProfile::Square, 60f64.to_radians());
        assert!((sw - 0.25 * stagnation_cd(0.3) - base_cd(0.3)).abs() < 1e-12);
        assert!(fin_pressure_cd(0.3, FinProfile::Airfoil, 0.0) < sq);
        // Rounded LE: (1 - 0.25)^-0.417 - 1 = 0.12745 at M 0.5; continuous at 0.9 and 1.
        assert!((rounded_le_cd(0.5) - (0.75f64.powf(-0.417) - 1.0)).abs() < 1e-15);
        assert!((rounded_le_cd(0.899_999) - rounded_le_cd(0.9)).abs() < 2e-3);
        assert!((rounded_le_cd(0.999_999) - rounded_le_cd(1.0)).abs() < 1e-3);
    }

    #[test]
    fn fin_wave_drag_ackeret_and_transonic_bridge() {
        let tc = 0.05;
        // Supersonic: Ackeret's biconvex value.
        for m in [1.5f64, 2.0, 3.0] {
            let expect = 16.0 / 3.0 * tc * tc / (m * m - 1.0).sqrt();
            assert!(
                (fin_thickness_wave_cd(m, tc) - expect).abs() < 1e-15,
                "M {m}"
            );
        }
        // Subcritical: none; no thickness, none.
        assert_eq!(fin_thickness_wave_cd(0.8, tc), 0.0);
        assert_eq!(fin_thickness_wave_cd(2.0, 0.0), 0.0);
        // Finite, continuous and non-negative through Mach 1, peak near the sonic value
        // K (t/c)^2 / ((gamma+1) t/c)^(1/3) (transonic similarity scaling).
        let b = (2.4f64 * tc).cbrt();
        let m1 = (1.0 + b * b).sqrt();
        let below = fin_thickness_wave_cd(m1 - 1e-9, tc);
        let above = fin_thickness_wave_cd(m1 + 1e-9, tc);
        assert!((below - above).abs() < 1e-8 * above, "{below} {above}");
        let mut prev = fin_thickness_wave_cd(0.0, tc);
        let mut peak = 0.0f64;
        for i in 1..=400 {
            let m = i as f64 * 0.005;
            let v = fin_thickness_wave_cd(m, tc);
            assert!(v.is_finite() && v >= 0.0);
            assert!((v - prev).abs() < 2e-3, "jump at M {m}");
            peak = peak.max(v);
            prev = v;
        }
        let sonic = 16.0 / 3.0 * tc * tc / b;
        assert!(peak >= sonic && peak < 1.2 * sonic, "{peak} vs {sonic}");
    }

    #[test]
    fn cone_curve_meets_supersonic_formula() {
        // 3:1 cone: sin(eps) = 1/sqrt(37).
        let p = NosePressure::nose(NoseShape::Conical, 0.3, 0.05, 1.0 / 37f64.sqrt());
        let s = 1.0 / 37f64.sqrt();
        assert!((p.cd(1.0) - s).abs() < 1e-12);
        let m = 2.0;
        assert!((p.cd(m) - (2.1 * s * s + 0.5 * s / 3f64.sqrt())).abs() < 1e-4);
        assert!((p.cd(0.0) - 0.8 * s * s).abs() < 1e-12);
        // Continuous through the subsonic fit and the cubic, non-decreasing up to Mach 1.
        let mut prev = p.cd(0.0);
        for i in 1..=200 {
            let m = i as f64 * 0.01;
            let v = p.cd(m);
            assert!((v - prev).abs() < 0.02, "M {m}");
            if m <= 1.0 {
                assert!(v >= prev - 1e-12, "M {m}");
            }
            prev = v;
        }
    }

    #[test]
    fn haack_curve_scaled_by_fineness() {
        // At fineness 3 the Stoney data are returned unchanged (log4(4) = 1).
        let vk = NosePressure::nose(NoseShape::VonKarman, 0.3, 0.05, 0.0);
        assert!((vk.cd(1.2) - 0.081).abs() < 1e-12);
        assert_eq!(vk.cd(0.5), 0.0);
        // A longer nose has less wave drag.
        let long = NosePressure::nose(NoseShape::VonKarman, 0.5, 0.05, 0.0);
        assert!(long.cd(1.2) < vk.cd(1.2));
        // The tangent ogive equals the cone curve (kappa = 1 gives a shape factor of 1).
        let og = NosePressure::nose(NoseShape::TangentOgive, 0.3, 0.05, 0.0);
        let cone = NosePressure::nose(NoseShape::Conical, 0.3, 0.05, 0.0);
        assert!((og.cd(1.5) - cone.cd(1.5)).abs() < 1e-12);
    }
}
