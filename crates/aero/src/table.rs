//! The aerodynamic table the flight consumes: coefficients over Mach and total angle of attack, power off
//! and on, with damping and roll derivatives over Mach.
//!
//! Whatever the source (estimated from the geometry, imported from a RASAero II export, a drag curve with
//! estimated normal force), a mission's aerodynamics end up as one [`AeroTable`], so the equations of motion
//! do not depend on where the numbers came from.
//!
//! Conventions (body axes, x toward the nose; coefficients referenced to A_ref and d):
//! * C_A: axial force coefficient, force -q A_ref C_A along +x. It changes sign beyond 90 degrees, where the
//!   flow comes from behind.
//! * C_N: normal force coefficient, the force q A_ref C_N opposite to the lateral air velocity.
//! * C_m,tip = C_N X_cp / d: the normal force's moment about the nose tip, so that X_cp = d C_m,tip / C_N.
//!   Interpolating the moment rather than X_cp keeps the centre of pressure well defined as C_N -> 0.
//!   Both are stored divided by sin(alpha) (with the limits at 0 and 180 degrees): C_N / sin(alpha) =
//!   C_Na + K (A_plan/A_ref) sin(alpha) for Barrowman with body lift is nearly linear between grid angles,
//!   where C_N itself is not.
//! * Drag coefficient C_D = C_A cos(alpha) + C_N sin(alpha) (wind axes).
//! * Pitch and yaw damping are linear in the body rate: a lifting surface i at X_i with slope C_Na,i sees the
//!   extra lateral velocity omega (x_cg - X_i), so the damping force and moment follow from the moments
//!   S0 = sum C_Na,i, S1 = sum C_Na,i X_i and S2 = sum C_Na,i X_i^2 (Barrowman 1967, sec. 5; the same "local
//!   angle of attack" treatment as RocketPy, Ceotto et al. 2021). Keeping S0..S2 (per radian, m, m^2) rather
//!   than a damping derivative about one point lets the flight transfer them exactly to the moving centre of
//!   mass: sum C_Na,i (X_i - x_cg)^2 = S2 - 2 x_cg S1 + x_cg^2 S0. In the usual non-dimensional form
//!   (rate omega d / 2V), C_mq about x_cg = -2 (S2 - 2 x_cg S1 + x_cg^2 S0) / d^2 and
//!   C_Nq = 2 (S1 - x_cg S0) / d (Etkin & Reid 1996, "Dynamics of Flight", sec. 5.6, for the transfer).
//! * Roll: forcing coefficient C_lf (moment q A_ref d C_lf from fin cant) and roll-damping derivative C_lp
//!   (moment q A_ref d C_lp p d / 2V, C_lp < 0), OpenRocket technical documentation (Niskanen 2013)
//!   eqs. 3.66-3.70.

use crate::barrowman::Barrowman;
use crate::buildup::axial_drag_multiplier;
use crate::drag::DragTable;
use crate::error::AeroError;
use crate::rasaero::RasAeroTable;

/// Where a group of coefficients came from, for reports.
#[derive(Debug, Clone, PartialEq)]
pub enum AeroSource {
    /// Estimated from the airframe geometry (Barrowman and the drag build-up).
    Estimated,
    /// A given drag curve (file or constant), with the axial-force change with angle of attack estimated.
    DragCurve,
    /// A RASAero II aerodynamic export; beyond its largest angle of attack the estimate's shape is used.
    RasAero { file: String },
}

impl std::fmt::Display for AeroSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AeroSource::Estimated => write!(f, "estimated from the geometry"),
            AeroSource::DragCurve => write!(f, "drag curve"),
            AeroSource::RasAero { file } => write!(f, "RASAero II export {file}"),
        }
    }
}

/// Where the axial (drag) coefficients come from.
#[derive(Debug, Clone, Copy)]
pub enum AxialInput<'a> {
    /// A zero-angle drag curve, power off and on (given or from [`crate::DragBuildup::table`]); C_A at angle
    /// of attack is C_D0 times [`axial_drag_multiplier`] (OpenRocket technical documentation sec. 3.4.7).
    Drag(&'a DragTable, bool),
    /// The C_A columns of a RASAero II export.
    RasAero(&'a RasAeroTable),
}

/// Where the normal-force coefficients and centre of pressure come from.
#[derive(Debug, Clone, Copy)]
pub enum NormalInput<'a> {
    /// Barrowman's components with Galejs' body lift ([`Barrowman::cn_and_moment`]).
    Estimated,
    /// The C_N and CP columns of a RASAero II export.
    RasAero(&'a RasAeroTable),
}

/// Coefficients at one (Mach, alpha), power off or on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroPoint {
    /// Axial force coefficient.
    pub ca: f64,
    /// Normal force coefficient.
    pub cn: f64,
    /// Moment of the normal force about the nose tip over d, C_N X_cp / d.
    pub cm_tip: f64,
}

/// What the flight reads at one instant, from [`AeroTable::sample`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroSample {
    /// Coefficients at (Mach, alpha).
    pub point: AeroPoint,
    /// Damping moments of the lifting surfaces.
    pub damping: DampingMoments,
    /// Roll-forcing coefficient C_lf.
    pub roll_forcing: f64,
    /// Roll-damping derivative C_lp.
    pub roll_damping: f64,
    /// Small-angle centre of pressure, m from the tip.
    pub x_cp0: f64,
}

/// Lifting-surface moments for pitch/yaw damping at one Mach number (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingMoments {
    /// S0 = sum C_Na,i, per radian.
    pub s0: f64,
    /// S1 = sum C_Na,i X_i, m per radian.
    pub s1: f64,
    /// S2 = sum C_Na,i X_i^2, m^2 per radian.
    pub s2: f64,
}

impl DampingMoments {
    /// sum C_Na,i (X_i - x_cg): the normal-force derivative with respect to (lateral velocity from rotation)
    /// times the arm, m per radian.
    #[inline]
    pub fn first_about(&self, x_cg: f64) -> f64 {
        self.s1 - x_cg * self.s0
    }

    /// sum C_Na,i (X_i - x_cg)^2, m^2 per radian.
    #[inline]
    pub fn second_about(&self, x_cg: f64) -> f64 {
        self.s2 - 2.0 * x_cg * self.s1 + x_cg * x_cg * self.s0
    }

    /// Pitch-damping derivative C_mq about x_cg, per unit of omega d / 2V: -2 sum C_Na,i (X_i - x_cg)^2 / d^2.
    pub fn cmq(&self, x_cg: f64, d: f64) -> f64 {
        -2.0 * self.second_about(x_cg) / (d * d)
    }
}

/// A grid axis with an O(1) index: direct when evenly spaced, otherwise through a table of the first knot of
/// each of `4 n` equal bins, from which a short forward scan finds the interval.
#[derive(Debug, Clone, PartialEq)]
struct Axis {
    x: Vec<f64>,
    inv_dx: Option<f64>,
    /// For uneven grids: bin width's inverse and, per bin, the interval holding its left edge.
    inv_bin: f64,
    bins: Vec<u32>,
}

impl Axis {
    fn new(x: Vec<f64>) -> Self {
        let n = x.len();
        let inv_dx = if n >= 3 {
            let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
            x.iter()
                .enumerate()
                .all(|(i, &xi)| (xi - (x[0] + i as f64 * dx)).abs() <= 1e-9 * dx)
                .then_some(1.0 / dx)
        } else {
            None
        };
        let (mut inv_bin, mut bins) = (0.0, Vec::new());
        if inv_dx.is_none() && n >= 2 {
            let nb = 4 * n;
            let w = (x[n - 1] - x[0]) / nb as f64;
            inv_bin = 1.0 / w;
            let mut i = 0usize;
            for b in 0..nb {
                let edge = x[0] + b as f64 * w;
                while i + 2 < n && x[i + 1] <= edge {
                    i += 1;
                }
                bins.push(i as u32);
            }
        }
        Axis {
            x,
            inv_dx,
            inv_bin,
            bins,
        }
    }

    /// Lower index and weight of `v`, held constant beyond the ends. A NaN gives a NaN weight, so that every
    /// value interpolated at it is NaN (and the flight stops with an error naming the time) rather than the first
    /// row's.
    #[inline]
    fn locate(&self, v: f64) -> (usize, f64) {
        let x = &self.x;
        let n = x.len();
        if v.is_nan() {
            return (0, f64::NAN);
        }
        if n == 1 || !(v > x[0]) {
            return (0, 0.0);
        }
        if v >= x[n - 1] {
            return (n - 2, 1.0);
        }
        let mut i = match self.inv_dx {
            Some(inv) => (((v - x[0]) * inv) as usize).min(n - 2),
            None => {
                let b = (((v - x[0]) * self.inv_bin) as usize).min(self.bins.len() - 1);
                self.bins[b] as usize
            }
        };
        // Guard the index against rounding at a knot, and scan to the interval.
        while i > 0 && x[i] > v {
            i -= 1;
        }
        while i + 2 < n && x[i + 1] <= v {
            i += 1;
        }
        (i, (v - x[i]) / (x[i + 1] - x[i]))
    }
}

/// The default Mach grid of an estimated table: 0 to 2 by 0.01 (the transonic drag rise needs the
/// resolution), then to 5 by 0.05. Beyond it the coefficients are held constant.
pub fn default_mach_grid() -> Vec<f64> {
    let mut m: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
    m.extend((1..=60).map(|i| 2.0 + i as f64 * 0.05));
    m
}

/// The default angle-of-attack grid, degrees: fine at small angles where flights spend their time, and to
/// 180 degrees so that a rocket tumbling near apogee stays inside the table.
pub const DEFAULT_ALPHA_DEG: [f64; 35] = [
    0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 14.0, 17.0, 20.0, 25.0, 30.0, 35.0, 40.0,
    50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 145.0, 150.0, 155.0, 160.0,
    165.0, 170.0, 175.0, 180.0,
];

/// Aerodynamic coefficients over Mach x angle of attack (0 to 180 degrees) with damping and roll over Mach.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    mach: Axis,
    alpha: Axis,
    /// Row-major [mach][alpha] grids.
    ca_off: Vec<f64>,
    ca_on: Vec<f64>,
    /// C_N / sin(alpha) and C_m,tip / sin(alpha).
    cn_s: Vec<f64>,
    cm_s: Vec<f64>,
    /// Per Mach: small-angle normal-force slope (per rad) and centre of pressure (m from the tip).
    cn_alpha0: Vec<f64>,
    x_cp0: Vec<f64>,
    damping: Vec<DampingMoments>,
    roll_forcing: Vec<f64>,
    roll_damping: Vec<f64>,
    reference_area_m2: f64,
    reference_diameter_m: f64,
    /// Source of the axial coefficients.
    pub axial_source: AeroSource,
    /// Source of the normal force and centre of pressure.
    pub normal_source: AeroSource,
    /// For an estimated table: its skin friction, to follow the flight's air ([`AeroTable::friction_correction`]).
    friction: Option<crate::FrictionModel>,
}

impl AeroTable {
    /// The table with its skin friction following the flight's air: the axial coefficients are those of the
    /// table's air, and [`AeroTable::friction_correction`] gives the difference in another.
    pub fn with_friction(mut self, friction: crate::FrictionModel) -> Self {
        self.friction = Some(friction);
        self
    }

    /// The skin friction's change of the axial coefficient at `mach` and angle of attack `alpha_rad` in air of
    /// speed of sound `a` and kinematic viscosity `nu`, relative to the air the table was built in
    /// ([`crate::FrictionModel::correction`], times the axial factor of OpenRocket sec. 3.4.7 as the table's own
    /// C_A); 0 for a table from measured or imported drag, whose friction is what it is.
    #[inline]
    pub fn friction_correction(&self, mach: f64, alpha_rad: f64, a: f64, nu: f64) -> f64 {
        match &self.friction {
            Some(f) => f.correction(mach, a, nu) * crate::buildup::axial_drag_multiplier(alpha_rad),
            None => 0.0,
        }
    }

    /// Build the table on `machs` (strictly increasing, from 0 or above) and `alphas_deg` (strictly
    /// increasing from 0 to 180; more angles are added where an imported table has them).
    ///
    /// Damping and roll always come from the geometry (`barrowman`): RASAero II exports carry none.
    pub fn build(
        barrowman: &Barrowman,
        axial: AxialInput<'_>,
        normal: NormalInput<'_>,
        machs: &[f64],
        alphas_deg: &[f64],
    ) -> Result<Self, AeroError> {
        if machs.is_empty() || !machs.windows(2).all(|w| w[0] < w[1]) || !(machs[0] >= 0.0) {
            return Err(AeroError::table(
                "aero table Mach grid",
                format!("{machs:?}"),
                "non-empty, non-negative and strictly increasing",
            ));
        }
        // Angles: the given ones plus those of an imported table, below its largest angle.
        let mut alphas: Vec<f64> = alphas_deg.to_vec();
        for t in [axial_rasaero(&axial), normal_rasaero(&normal)]
            .into_iter()
            .flatten()
        {
            alphas.extend(t.alpha_deg.iter().copied());
        }
        alphas.retain(|a| a.is_finite() && (0.0..=180.0).contains(a));
        alphas.push(0.0);
        alphas.push(180.0);
        alphas.sort_by(f64::total_cmp);
        alphas.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let alpha_rad: Vec<f64> = alphas.iter().map(|a| a.to_radians()).collect();

        let d = barrowman.reference_diameter();
        let (nm, na) = (machs.len(), alpha_rad.len());
        let mut t = AeroTable {
            mach: Axis::new(machs.to_vec()),
            alpha: Axis::new(alpha_rad.clone()),
            ca_off: vec![0.0; nm * na],
            ca_on: vec![0.0; nm * na],
            cn_s: vec![0.0; nm * na],
            cm_s: vec![0.0; nm * na],
            cn_alpha0: vec![0.0; nm],
            x_cp0: vec![0.0; nm],
            damping: Vec::with_capacity(nm),
            roll_forcing: Vec::with_capacity(nm),
            roll_damping: Vec::with_capacity(nm),
            reference_area_m2: barrowman.reference_area(),
            reference_diameter_m: d,
            friction: None,
            axial_source: match axial {
                AxialInput::Drag(_, true) => AeroSource::Estimated,
                AxialInput::Drag(_, false) => AeroSource::DragCurve,
                AxialInput::RasAero(r) => AeroSource::RasAero {
                    file: r.file.clone(),
                },
            },
            normal_source: match normal {
                NormalInput::Estimated => AeroSource::Estimated,
                NormalInput::RasAero(r) => AeroSource::RasAero {
                    file: r.file.clone(),
                },
            },
        };
        // Body lift per sin^2(alpha), OpenRocket eq. 3.26, at the planform centroid (eq. 3.27).
        let body_lift =
            crate::barrowman::BODY_LIFT_K * barrowman.planform_area() / barrowman.reference_area();
        let x_body = barrowman.planform_centroid();
        for (i, &mach) in machs.iter().enumerate() {
            let (s0, s1, s2) = barrowman.surfaces().iter().fold((0.0, 0.0, 0.0), |acc, s| {
                let (c, x) = (s.cn_alpha(mach), s.x_cp(mach));
                (acc.0 + c, acc.1 + c * x, acc.2 + c * x * x)
            });
            let (off0, on0) = match axial {
                AxialInput::Drag(dt, _) => (dt.cd(mach, false), dt.cd(mach, true)),
                AxialInput::RasAero(_) => (0.0, 0.0),
            };
            for (j, &a) in alpha_rad.iter().enumerate() {
                let k = i * na + j;
                let (off, on) = match axial {
                    // C_A(alpha) = f(alpha) C_D0 (OpenRocket sec. 3.4.7).
                    AxialInput::Drag(..) => {
                        let f = axial_drag_multiplier(a);
                        (f * off0, f * on0)
                    }
                    AxialInput::RasAero(_) => axial_at(&axial, mach, a),
                };
                t.ca_off[k] = off;
                t.ca_on[k] = on;
                // Divided by sin(alpha); at 0 and 180 degrees the limit, from a nearby angle.
                let a_eval = a.clamp(1e-6, std::f64::consts::PI - 1e-6);
                let sa = a_eval.sin();
                let (cn, cm) = match normal {
                    // Barrowman::cn_and_moment from the surface sums already at hand.
                    NormalInput::Estimated => {
                        let bl = body_lift * sa * sa;
                        (s0 * sa + bl, s1 * sa + bl * x_body)
                    }
                    NormalInput::RasAero(_) => normal_at(barrowman, &normal, mach, a_eval),
                };
                t.cn_s[k] = cn / sa;
                t.cm_s[k] = cm / d / sa;
            }
            t.damping.push(DampingMoments { s0, s1, s2 });
            t.roll_forcing
                .push(barrowman.roll_forcing_coefficient(mach));
            t.roll_damping
                .push(roll_damping_derivative(barrowman, mach));
            let (cna, xcp) = match normal {
                NormalInput::Estimated => barrowman.static_cn_alpha_cp(mach),
                NormalInput::RasAero(r) => (
                    r.at(&r.cn_alpha_per_rad, mach, 0.0),
                    r.at(&r.cp_small_alpha_m, mach, 0.0),
                ),
            };
            t.cn_alpha0[i] = cna;
            t.x_cp0[i] = xcp;
        }
        for (name, v) in [
            ("C_A", &t.ca_off),
            ("C_A power on", &t.ca_on),
            ("C_N", &t.cn_s),
            ("C_m", &t.cm_s),
        ] {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(AeroError::table(
                    format!(
                        "{name} at Mach {}, alpha {} deg",
                        machs[k / na],
                        alphas[k % na]
                    ),
                    v[k],
                    "a finite coefficient (check the airframe and the imported tables)",
                ));
            }
        }
        Ok(t)
    }

    /// The Mach grid.
    pub fn machs(&self) -> &[f64] {
        &self.mach.x
    }

    /// The angle-of-attack grid, radians (0 to pi).
    pub fn alphas_rad(&self) -> &[f64] {
        &self.alpha.x
    }

    /// Reference area, m^2.
    pub fn reference_area_m2(&self) -> f64 {
        self.reference_area_m2
    }

    /// Reference diameter, m.
    pub fn reference_diameter_m(&self) -> f64 {
        self.reference_diameter_m
    }

    /// Coefficients at (Mach, total angle of attack in radians, 0..pi), bilinear in both; constant beyond
    /// the Mach grid.
    #[inline]
    pub fn at(&self, mach: f64, alpha_rad: f64, power_on: bool) -> AeroPoint {
        let (i, wi) = self.mach.locate(mach);
        let (j, wj) = self.alpha.locate(alpha_rad);
        let na = self.alpha.x.len();
        let (i1, j1) = (
            if self.mach.x.len() > 1 { i + 1 } else { i },
            if na > 1 { j + 1 } else { j },
        );
        let bil = |g: &[f64]| {
            let lo = g[i * na + j] + wj * (g[i * na + j1] - g[i * na + j]);
            let hi = g[i1 * na + j] + wj * (g[i1 * na + j1] - g[i1 * na + j]);
            lo + wi * (hi - lo)
        };
        let sa = alpha_rad.clamp(0.0, std::f64::consts::PI).sin();
        AeroPoint {
            ca: bil(if power_on { &self.ca_on } else { &self.ca_off }),
            cn: sa * bil(&self.cn_s),
            cm_tip: sa * bil(&self.cm_s),
        }
    }

    /// Everything the equations of motion read at one instant, with one Mach lookup: the coefficients at
    /// (Mach, alpha), the damping moments and the roll derivatives.
    #[inline]
    pub fn sample(&self, mach: f64, alpha_rad: f64, power_on: bool) -> AeroSample {
        let (i, wi) = self.mach.locate(mach);
        let (j, wj) = self.alpha.locate(alpha_rad);
        let na = self.alpha.x.len();
        let nm = self.mach.x.len();
        let (i1, j1) = (
            if nm > 1 { i + 1 } else { i },
            if na > 1 { j + 1 } else { j },
        );
        let bil = |g: &[f64]| {
            let lo = g[i * na + j] + wj * (g[i * na + j1] - g[i * na + j]);
            let hi = g[i1 * na + j] + wj * (g[i1 * na + j1] - g[i1 * na + j]);
            lo + wi * (hi - lo)
        };
        let lin = |v: &[f64]| v[i] + wi * (v[i1] - v[i]);
        let sa = alpha_rad.clamp(0.0, std::f64::consts::PI).sin();
        let (a, b) = (self.damping[i], self.damping[i1]);
        AeroSample {
            point: AeroPoint {
                ca: bil(if power_on { &self.ca_on } else { &self.ca_off }),
                cn: sa * bil(&self.cn_s),
                cm_tip: sa * bil(&self.cm_s),
            },
            damping: DampingMoments {
                s0: a.s0 + wi * (b.s0 - a.s0),
                s1: a.s1 + wi * (b.s1 - a.s1),
                s2: a.s2 + wi * (b.s2 - a.s2),
            },
            roll_forcing: lin(&self.roll_forcing),
            roll_damping: lin(&self.roll_damping),
            x_cp0: lin(&self.x_cp0),
        }
    }

    #[inline]
    fn per_mach(&self, v: &[f64], mach: f64) -> f64 {
        let (i, w) = self.mach.locate(mach);
        if mach.is_nan() {
            return f64::NAN;
        }
        if v.len() == 1 {
            return v[0];
        }
        v[i] + w * (v[i + 1] - v[i])
    }

    /// Zero-angle drag coefficient C_D0 = C_A(alpha = 0), power off or on.
    #[inline]
    pub fn cd0(&self, mach: f64, power_on: bool) -> f64 {
        self.at(mach, 0.0, power_on).ca
    }

    /// Drag coefficient in wind axes at angle of attack, C_A cos(alpha) + C_N sin(alpha).
    pub fn cd(&self, mach: f64, alpha_rad: f64, power_on: bool) -> f64 {
        let p = self.at(mach, alpha_rad, power_on);
        p.ca * alpha_rad.cos() + p.cn * alpha_rad.sin()
    }

    /// Centre of pressure at angle of attack, m from the nose tip; the small-angle one where C_N vanishes.
    pub fn x_cp(&self, mach: f64, alpha_rad: f64) -> f64 {
        let p = self.at(mach, alpha_rad, false);
        if p.cn.abs() > 1e-9 {
            p.cm_tip * self.reference_diameter_m / p.cn
        } else {
            self.x_cp0(mach)
        }
    }

    /// Small-angle normal-force slope C_Na, per radian.
    pub fn cn_alpha0(&self, mach: f64) -> f64 {
        self.per_mach(&self.cn_alpha0, mach)
    }

    /// Small-angle centre of pressure, m from the nose tip.
    pub fn x_cp0(&self, mach: f64) -> f64 {
        self.per_mach(&self.x_cp0, mach)
    }

    /// Static margin (X_cp - x_cg) / d in calibres at small angle of attack.
    pub fn static_margin(&self, mach: f64, x_cg: f64) -> f64 {
        (self.x_cp0(mach) - x_cg) / self.reference_diameter_m
    }

    /// Damping moments of the lifting surfaces at `mach`.
    #[inline]
    pub fn damping(&self, mach: f64) -> DampingMoments {
        let (i, w) = self.mach.locate(mach);
        let a = self.damping[i];
        if self.damping.len() == 1 {
            return a;
        }
        let b = self.damping[i + 1];
        DampingMoments {
            s0: a.s0 + w * (b.s0 - a.s0),
            s1: a.s1 + w * (b.s1 - a.s1),
            s2: a.s2 + w * (b.s2 - a.s2),
        }
    }

    /// Roll-forcing coefficient C_lf (from fin cant) and roll-damping derivative C_lp at `mach`.
    #[inline]
    pub fn roll(&self, mach: f64) -> (f64, f64) {
        (
            self.per_mach(&self.roll_forcing, mach),
            self.per_mach(&self.roll_damping, mach),
        )
    }
}

/// C_lp, per unit of p d / 2V: the damping moment -D v p of [`crate::FinSetAero::roll_damping_factor`]
/// equals q A d C_lp p d / (2 v) with C_lp = -4 D(rho = 1) / (A d^2) (OpenRocket eqs. 3.69-3.70).
fn roll_damping_derivative(b: &Barrowman, mach: f64) -> f64 {
    let d_per_rho: f64 = b.fins().map(|f| f.roll_damping_factor(1.0, mach)).sum();
    let d = b.reference_diameter();
    -4.0 * d_per_rho / (b.reference_area() * d * d)
}

fn axial_rasaero<'a>(a: &AxialInput<'a>) -> Option<&'a RasAeroTable> {
    match a {
        AxialInput::RasAero(r) => Some(r),
        AxialInput::Drag(..) => None,
    }
}

fn normal_rasaero<'a>(n: &NormalInput<'a>) -> Option<&'a RasAeroTable> {
    match n {
        NormalInput::RasAero(r) => Some(r),
        NormalInput::Estimated => None,
    }
}

/// Axial coefficients (power off, on) at (Mach, alpha).
fn axial_at(axial: &AxialInput<'_>, mach: f64, alpha: f64) -> (f64, f64) {
    match axial {
        AxialInput::Drag(d, _) => {
            let f = axial_drag_multiplier(alpha);
            (f * d.cd(mach, false), f * d.cd(mach, true))
        }
        AxialInput::RasAero(r) => {
            let a_deg = alpha.to_degrees();
            let a_max = r.alpha_deg.last().copied().unwrap_or(0.0);
            if a_deg <= a_max {
                (
                    r.at(&r.ca_power_off, mach, a_deg),
                    r.at(&r.ca_power_on, mach, a_deg),
                )
            } else {
                // Beyond the export's angles: its value at the largest angle, carried on with the shape of
                // the estimate (OpenRocket sec. 3.4.7) so that it is continuous there.
                let s = axial_drag_multiplier(alpha) / axial_drag_multiplier(a_max.to_radians());
                (
                    s * r.at(&r.ca_power_off, mach, a_max),
                    s * r.at(&r.ca_power_on, mach, a_max),
                )
            }
        }
    }
}

/// Normal force coefficient and its moment about the nose tip (C_N, C_N X_cp in metres).
fn normal_at(b: &Barrowman, normal: &NormalInput<'_>, mach: f64, alpha: f64) -> (f64, f64) {
    match normal {
        NormalInput::Estimated => b.cn_and_moment(mach, alpha),
        NormalInput::RasAero(r) => {
            let a_deg = alpha.to_degrees();
            let a_max = r.alpha_deg.last().copied().unwrap_or(0.0);
            let a_min = r.alpha_deg.first().copied().unwrap_or(0.0);
            let first_nonzero = r
                .alpha_deg
                .iter()
                .copied()
                .find(|&a| a > 0.0)
                .unwrap_or(a_max);
            if a_deg < first_nonzero.min(a_max) {
                // Below the export's smallest non-zero angle: its small-angle slope and centre of pressure
                // (the "0 to 4 deg" columns), C_N = C_Na sin(alpha).
                let cn = r.at(&r.cn_alpha_per_rad, mach, a_min) * alpha.sin();
                (cn, cn * r.at(&r.cp_small_alpha_m, mach, a_min))
            } else if a_deg <= a_max {
                let cn = r.at(&r.cn, mach, a_deg);
                (cn, cn * r.at(&r.cp_m, mach, a_deg))
            } else {
                // Beyond the export's angles: the estimate scaled to meet the export at its largest angle, and
                // its centre of pressure shifted by the difference there.
                let (cn_r, cp_r) = (r.at(&r.cn, mach, a_max), r.at(&r.cp_m, mach, a_max));
                let (cn_e_max, m_e_max) = b.cn_and_moment(mach, a_max.to_radians());
                let (cn_e, m_e) = b.cn_and_moment(mach, alpha);
                let scale = if cn_e_max.abs() > 1e-9 {
                    cn_r / cn_e_max
                } else {
                    1.0
                };
                let cp_e = if cn_e.abs() > 1e-9 { m_e / cn_e } else { cp_r };
                let cp_e_max = if cn_e_max.abs() > 1e-9 {
                    m_e_max / cn_e_max
                } else {
                    cp_r
                };
                let cn = scale * cn_e;
                (cn, cn * (cp_e + (cp_r - cp_e_max)))
            }
        }
    }
}

mod attached;
#[cfg(test)]
mod tests;
