//! Tube fins: short open tubes standing around the body, their axes parallel to it, as OpenRocket models them
//! (`TubeFinSetCalc` and `TubeCalc`, OpenRocket 23.09 and later).
//!
//! * Normal force: each tube as a ring airfoil, Ribner (1947), "The ring airfoil in nonaxial flow", J. Aero.
//!   Sci. 14(9), pp. 529-530, eq. 5: C_Na A_ref = 2 pi^2 r c AR' / (1 + AR'), with AR = 2 r / c the tube's
//!   aspect ratio (r its inner radius, c its length) and AR' = 2 AR / pi; the centre of pressure at the quarter
//!   chord (subsonic).
//! * Skin friction on each tube's outer surface, less the part hidden where it meets the body (the tube's
//!   and the body's arcs in the gap between them), per OpenRocket's `TubeFinSetCalc`.
//! * Pressure drag: the internal flow's pressure drop over the tube's length (Darcy-Weisbach, dp = f (L/D)
//!   rho v^2 / 2, on the inner area), with the Darcy friction factor of Swamee & Jain (1976), "Explicit
//!   equations for pipe-flow problems", J. Hydraulics Div. ASCE 102(5): f = 0.25 / log10(e / 3.7 D +
//!   5.74 / Re^0.9)^2 at the pipe Reynolds number Re = v D / nu and the finish's roughness e, divided by
//!   beta = sqrt(M^2 - 1) above Mach 1; 0.7 of the stagnation plus base drag on the tubes' wall annulus; and
//!   the full stagnation plus base drag on the interstice, the gap between tube, body and the next tube that
//!   the flow meets head on (OpenRocket 24.12's `TubeCalc` and `TubeFinSetCalc`).

use std::f64::consts::PI;

/// One tube fin set's geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeFinSet {
    /// Number of tubes.
    pub count: u32,
    /// Tube length (its chord), m.
    pub length_m: f64,
    /// Outer and inner radius of a tube, m.
    pub outer_radius_m: f64,
    pub inner_radius_m: f64,
    /// Radius of the body the tubes stand on, m.
    pub body_radius_m: f64,
    /// Axial position of the tubes' leading edge, m from the nose tip.
    pub position_m: f64,
}

impl TubeFinSet {
    /// Normal-force slope of the set times the reference area (m^2 per radian), Ribner eq. 5 per tube.
    pub fn cn_alpha_area(&self) -> f64 {
        if self.outer_radius_m < 0.001 || self.length_m <= 0.0 {
            // OpenRocket gives tubes under 1 mm no normal force.
            return 0.0;
        }
        let ar = 2.0 * self.inner_radius_m / self.length_m;
        let arp = 2.0 * ar / PI;
        self.count as f64
            * 2.0
            * (arp / (1.0 + arp))
            * PI
            * PI
            * self.inner_radius_m
            * self.length_m
    }

    /// Centre of pressure, m from the nose tip: the quarter chord.
    pub fn x_cp(&self) -> f64 {
        self.position_m + 0.25 * self.length_m
    }

    /// The angles of the right triangle from the body's centre to a tube's centre and the point where the
    /// tube's tangent from the body's centre touches it: (theta1 at the tube's centre, theta2 at the body's).
    fn angles(&self) -> (f64, f64, f64) {
        let (r, rb) = (self.outer_radius_m, self.body_radius_m);
        let d = ((rb + r).powi(2) - r * r).max(0.0).sqrt();
        let theta1 = if r + rb > 0.0 {
            (r / (r + rb)).clamp(-1.0, 1.0).acos()
        } else {
            0.0
        };
        (d, theta1, PI / 2.0 - theta1)
    }

    /// Frontal area of the interstices, m^2 (all tubes): the kite between the two tangents, less the tube's and
    /// the body's sectors inside it.
    pub fn interstice_area(&self) -> f64 {
        let (d, theta1, theta2) = self.angles();
        let (r, rb) = (self.outer_radius_m, self.body_radius_m);
        self.count as f64 * (d * r - r * r * theta1 - rb * rb * theta2).max(0.0)
    }

    /// Wetted area for skin friction, m^2 (all tubes): each tube's outer surface outside the interstice, less
    /// the body's surface it hides.
    pub fn wetted_area(&self) -> f64 {
        let (_, theta1, theta2) = self.angles();
        let outer = self.length_m * 2.0 * (PI - theta1) * self.outer_radius_m;
        let masked = self.length_m * 2.0 * theta2 * self.body_radius_m;
        self.count as f64 * (outer - masked).max(0.0)
    }

    /// Frontal area of the tubes' walls, m^2 (all tubes).
    pub fn wall_area(&self) -> f64 {
        self.count as f64 * PI * (self.outer_radius_m.powi(2) - self.inner_radius_m.powi(2))
    }

    /// The internal flow's pressure-drop coefficient times the tubes' inner area (m^2, all tubes) at Mach `mach`
    /// and speed `v` in air of kinematic viscosity `nu`, the tubes' inside of roughness `roughness_m`:
    /// f L / D on pi r_i^2 (Darcy-Weisbach with the Swamee-Jain friction factor, see the module documentation).
    pub fn internal_drag_area(&self, mach: f64, v: f64, nu: f64, roughness_m: f64) -> f64 {
        let d = 2.0 * self.inner_radius_m;
        if d <= 0.0 || !(v > 0.0) || !(nu > 0.0) {
            return 0.0;
        }
        let re = v * d / nu;
        let mut f = 0.25
            / (roughness_m.max(0.0) / (3.7 * d) + 5.74 / re.powf(0.9))
                .log10()
                .powi(2);
        if mach > 1.0 {
            f /= (mach * mach - 1.0).sqrt().max(crate::barrowman::BETA_MIN);
        }
        self.count as f64 * f * self.length_m / d * PI * self.inner_radius_m.powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn six_touching() -> TubeFinSet {
        // Six tubes of the body's radius touch each other (sin(pi/6) = 1/2).
        TubeFinSet {
            count: 6,
            length_m: 0.0762,
            outer_radius_m: 0.0124,
            inner_radius_m: 0.0124 - 0.00033,
            body_radius_m: 0.0124,
            position_m: 0.5,
        }
    }

    #[test]
    fn ribner_slope_and_areas() {
        let t = six_touching();
        let (r, c) = (t.inner_radius_m, t.length_m);
        let arp = 2.0 * (2.0 * r / c) / PI;
        let one = 2.0 * arp / (1.0 + arp) * PI * PI * r * c;
        assert!((t.cn_alpha_area() - 6.0 * one).abs() < 1e-15);
        assert!((t.x_cp() - (0.5 + c / 4.0)).abs() < 1e-15);
        // Equal radii: theta1 = 60 deg, the tangent length sqrt(3) r; the interstice per tube is
        // sqrt(3) r^2 - r^2 pi/3 - r^2 pi/6.
        let ro = t.outer_radius_m;
        let gap = 3f64.sqrt() * ro * ro - ro * ro * PI / 2.0;
        assert!((t.interstice_area() - 6.0 * gap).abs() < 1e-12);
        let wet = c * 2.0 * (PI - PI / 3.0) * ro - c * 2.0 * (PI / 6.0) * ro;
        assert!((t.wetted_area() - 6.0 * wet).abs() < 1e-12);
        assert!(t.wall_area() > 0.0 && t.wall_area() < 6.0 * PI * ro * ro);
    }

    #[test]
    fn internal_drag_follows_the_pipe_friction_factor() {
        let t = six_touching();
        let slow = t.internal_drag_area(0.03, 10.0, 1.5e-5, 0.0);
        let fast = t.internal_drag_area(0.3, 100.0, 1.5e-5, 0.0);
        assert!(slow > fast && fast > 0.0, "{slow} {fast}");
        // A smooth pipe at Re = 1e5: Swamee-Jain gives f = 0.0180, Blasius 0.316 Re^-0.25 = 0.0178 (within 2 %).
        let d = 2.0 * t.inner_radius_m;
        let v = 1e5 * 1.5e-5 / d;
        let f = t.internal_drag_area(0.3, v, 1.5e-5, 0.0)
            / (6.0 * t.length_m / d * PI * t.inner_radius_m.powi(2));
        assert!((f - 0.0178).abs() < 0.0004, "{f}");
        // Roughness raises it; no flow, no drag.
        assert!(
            t.internal_drag_area(0.3, v, 1.5e-5, 60e-6) > t.internal_drag_area(0.3, v, 1.5e-5, 0.0)
        );
        assert_eq!(t.internal_drag_area(0.0, 0.0, 1.5e-5, 0.0), 0.0);
    }
}
