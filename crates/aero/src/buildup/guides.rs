//! Launch guides as protuberances: launch lugs (OpenRocket's eqs. 3.95-3.96) and rail buttons standing in the
//! body's turbulent boundary layer.

use super::pressure::{sanitize, stagnation_cd};
use super::{AirState, MIN_FRICTION_MACH};

/// Launch-guide (lug, rail button) drag relative to its area (OpenRocket eq. 3.95):
/// max(1.3 - 0.3 l/d, 1) C_stag.
pub fn launch_guide_cd(mach: f64, length_over_diameter: f64) -> f64 {
    let ld = if length_over_diameter.is_finite() {
        length_over_diameter.max(0.0)
    } else {
        1.0
    };
    (1.3 - 0.3 * ld).max(1.0) * stagnation_cd(mach)
}

/// Drag coefficient of a circular cylinder in cross-flow, on its frontal area, over Mach: Gowen & Perkins 1953,
/// "Drag of circular cylinders for a wide range of Reynolds numbers and Mach numbers", NACA TN 2960, fig. 7 (its
/// curve read at Mach 0, 0.2, ... 2.8; constant beyond): 1.2 subsonic, rising to 2.1 at Mach 1, 1.33 supersonic.
pub fn cylinder_crossflow_cd(mach: f64) -> f64 {
    const M: [f64; 11] = [0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.0, 1.6, 2.0, 2.8];
    const CD: [f64; 11] = [1.2, 1.22, 1.25, 1.3, 1.4, 1.5, 1.6, 2.1, 1.5, 1.45, 1.33];
    let m = sanitize(mach);
    match M.iter().position(|&x| x > m) {
        None => CD[CD.len() - 1],
        Some(0) => CD[0],
        Some(i) => CD[i - 1] + (CD[i] - CD[i - 1]) * (m - M[i - 1]) / (M[i] - M[i - 1]),
    }
}

/// Thickness of a turbulent boundary layer at `x_m` from its start, Reynolds number `re_x`: delta = 0.37 x
/// Re_x^(-1/5) (the flat plate with the 1/7-power velocity profile; Schlichting, Boundary-Layer Theory, ch. 21).
pub fn turbulent_boundary_layer_m(x_m: f64, re_x: f64) -> f64 {
    0.37 * x_m / re_x.max(1.0).powf(0.2)
}

/// Mean dynamic pressure over a protuberance of height `h` standing in a turbulent boundary layer of thickness
/// `delta`, as a fraction of the free stream's, for the 1/7-power profile u/U = (y/delta)^(1/7) the thickness
/// comes from: (1/h) int_0^h (u/U)^2 dy = (7/9) (h/delta)^(2/7) for h <= delta, and ((7/9) delta + h - delta) / h
/// above it. A protuberance's drag is its drag coefficient on that mean dynamic pressure (Hoerner 1965,
/// Fluid-Dynamic Drag, ch. 8, protuberances in the boundary layer).
pub fn submerged_dynamic_pressure_ratio(h: f64, delta: f64) -> f64 {
    if h.is_nan() || h <= 0.0 {
        return 0.0;
    }
    if delta.is_nan() || delta <= 0.0 {
        return 1.0;
    }
    if h <= delta {
        7.0 / 9.0 * (h / delta).powf(2.0 / 7.0)
    } else {
        (7.0 / 9.0 * delta + h - delta) / h
    }
}

/// A rail button's drag coefficient on its frontal area (width x height) and the free stream's dynamic
/// pressure: a circular cylinder in cross-flow ([`cylinder_crossflow_cd`], at the Mach number of its mean
/// dynamic pressure) standing `height_m` tall in the body's turbulent boundary layer at `x_m` from the nose
/// tip ([`submerged_dynamic_pressure_ratio`]), with `air`'s speed of sound and viscosity for the Reynolds number.
/// The two-dimensional cylinder's coefficient is an upper bound for a pin as short as it is wide (its free end
/// relieves the pressure behind it).
pub fn rail_button_cd(mach: f64, height_m: f64, x_m: f64, air: &AirState) -> f64 {
    let m = sanitize(mach).max(MIN_FRICTION_MACH);
    let re_x = m * air.speed_of_sound_m_s * x_m.max(1e-3) / air.kinematic_viscosity_m2_s;
    let delta = turbulent_boundary_layer_m(x_m.max(1e-3), re_x);
    let q = submerged_dynamic_pressure_ratio(height_m, delta);
    cylinder_crossflow_cd(sanitize(mach) * q.sqrt()) * q
}

/// Frontal reference area of a launch lug of outer radius `r_ext`, inner radius `r_int`,
/// length `l` (OpenRocket eq. 3.96): pi r_ext^2 - pi r_int^2 max(1 - l/d, 0), d = 2 r_ext.
pub fn launch_lug_area(r_ext_m: f64, r_int_m: f64, length_m: f64) -> f64 {
    let d = 2.0 * r_ext_m;
    let open = if d > 0.0 {
        (1.0 - length_m / d).max(0.0)
    } else {
        0.0
    };
    std::f64::consts::PI * (r_ext_m * r_ext_m - r_int_m * r_int_m * open)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn launch_guides() {
        assert!((launch_guide_cd(0.0, 0.0) - 1.3 * 0.85).abs() < 1e-12);
        assert!((launch_guide_cd(0.0, 3.0) - 0.85).abs() < 1e-12);
        // Long lug: the bore counts as blocked.
        let a = launch_lug_area(0.007, 0.006, 0.03);
        assert!((a - std::f64::consts::PI * 0.007 * 0.007).abs() < 1e-15);
    }

    /// The mean dynamic pressure over a height in the 1/7-power profile, against the integral done by the
    /// midpoint rule; 7/9 at the boundary layer's edge, toward 1 far above it.
    #[test]
    fn submerged_dynamic_pressure_is_the_profiles_mean() {
        let delta = 0.02;
        for h in [0.002, 0.008, 0.02, 0.05] {
            let n = 200_000;
            let mean = (0..n)
                .map(|i| {
                    let y = (i as f64 + 0.5) * h / n as f64;
                    (y / delta).min(1.0).powf(2.0 / 7.0)
                })
                .sum::<f64>()
                / n as f64;
            let q = submerged_dynamic_pressure_ratio(h, delta);
            assert!((q - mean).abs() < 1e-4, "{h}: {q} vs {mean}");
        }
        assert!((submerged_dynamic_pressure_ratio(delta, delta) - 7.0 / 9.0).abs() < 1e-15);
        assert!(submerged_dynamic_pressure_ratio(100.0, delta) > 0.999);
        assert_eq!(submerged_dynamic_pressure_ratio(0.0, delta), 0.0);
        assert_eq!(submerged_dynamic_pressure_ratio(0.01, 0.0), 1.0);
    }

    /// Gowen & Perkins' cylinder: 1.2 at low speed, its peak 2.1 at Mach 1, 1.33 beyond Mach 2.8.
    #[test]
    fn cylinder_crossflow_follows_gowen_and_perkins() {
        assert_eq!(cylinder_crossflow_cd(0.0), 1.2);
        assert!((cylinder_crossflow_cd(0.25) - 1.235).abs() < 1e-12);
        assert_eq!(cylinder_crossflow_cd(1.0), 2.1);
        assert_eq!(cylinder_crossflow_cd(5.0), 1.33);
        assert_eq!(cylinder_crossflow_cd(f64::NAN), 1.2);
    }

    /// A 10 mm rail button 1 m behind the nose tip at Mach 0.1 and 0.3 (sea level): inside a boundary layer of
    /// 16-20 mm it meets 64-68 % of the free stream's dynamic pressure, and its coefficient on its frontal area is
    /// 0.77-0.84: within 10 % of OpenRocket 13.05's 1.0 C_stag (0.85-0.87), and seven to ten times what a linear
    /// velocity profile through the layer gives (OpenRocket 24.12's: the dynamic pressure of the velocity at
    /// mid-height, (h / 2 delta)^2 of the free stream's).
    #[test]
    fn a_rail_button_in_the_boundary_layer() {
        let air = crate::buildup::AirState::isa(0.0);
        for (m, lo, hi) in [(0.1, 0.70, 0.78), (0.3, 0.75, 0.85)] {
            let cd = rail_button_cd(m, 0.010, 1.0, &air);
            let old = launch_guide_cd(m, 1.0);
            let re = m * air.speed_of_sound_m_s / air.kinematic_viscosity_m2_s;
            let delta = turbulent_boundary_layer_m(1.0, re);
            let linear = (0.005 / delta).powi(2) * cylinder_crossflow_cd(m * 0.005 / delta);
            println!(
                "Mach {m}: delta {:.1} mm, q ratio {:.3}, button C_D {cd:.3} (1.0 C_stag {old:.3}, linear profile {linear:.3})",
                delta * 1e3,
                submerged_dynamic_pressure_ratio(0.010, delta)
            );
            assert!(cd > lo && cd < hi, "{m}: {cd}");
            assert!((cd / old - 1.0).abs() < 0.15);
            assert!(linear < 0.15 * cd);
        }
    }
}
