use super::*;
use crate::test_support::simple_rocket;

pub(super) fn estimated(cant: f64) -> (Barrowman, DragTable, AeroTable) {
    let b = Barrowman::new(&simple_rocket(cant));
    let drag = DragTable::from_mach_cd(
        vec![(0.0, 0.5), (1.0, 0.8), (2.0, 0.6)],
        Some(vec![(0.0, 0.4), (1.0, 0.7), (2.0, 0.5)]),
    )
    .unwrap();
    let t = AeroTable::build(
        &b,
        AxialInput::Drag(&drag, false),
        NormalInput::Estimated,
        &default_mach_grid(),
        &DEFAULT_ALPHA_DEG,
    )
    .unwrap();
    (b, drag, t)
}

#[test]
fn estimated_table_reproduces_its_sources_on_the_grid() {
    let (b, drag, t) = estimated(0.0);
    for &mach in &[0.0, 0.3, 0.95, 1.5, 2.5] {
        assert!((t.cd0(mach, false) - drag.cd(mach, false)).abs() < 1e-12);
        assert!((t.cd0(mach, true) - drag.cd(mach, true)).abs() < 1e-12);
        for &a_deg in &[2.0, 10.0, 40.0, 90.0, 150.0] {
            let a = f64::to_radians(a_deg);
            let (cn, m) = b.cn_and_moment(mach, a);
            let p = t.at(mach, a, false);
            assert!(
                (p.cn - cn).abs() < 1e-12,
                "M {mach} a {a_deg}: {} vs {cn}",
                p.cn
            );
            assert!((p.cm_tip * b.reference_diameter() - m).abs() < 1e-12);
            let f = axial_drag_multiplier(a);
            assert!((p.ca - f * drag.cd(mach, false)).abs() < 1e-12);
        }
        let (cna, xcp) = b.static_cn_alpha_cp(mach);
        assert!((t.cn_alpha0(mach) - cna).abs() < 1e-12);
        assert!((t.x_cp0(mach) - xcp).abs() < 1e-12);
        assert!((t.static_margin(mach, 0.8) - b.static_margin_calibers(mach, 0.8)).abs() < 1e-12);
    }
}

#[test]
fn interpolation_between_angles_is_close_to_the_model() {
    let (b, _, t) = estimated(0.0);
    // Between the 2 and 3 degree nodes sin(alpha) is linear to 1e-4 relative.
    let a = 2.5f64.to_radians();
    let (cn, _) = b.cn_and_moment(0.5, a);
    let p = t.at(0.5, a, false);
    assert!(((p.cn - cn) / cn).abs() < 1e-3, "{} vs {cn}", p.cn);
    // Centre of pressure at a small angle is the linear one; with body lift it moves aft at larger angles.
    assert!((t.x_cp(0.5, 1e-3) - b.static_cn_alpha_cp(0.5).1).abs() < 2e-3);
    assert!(t.x_cp(0.5, 0.0).is_finite());
}

#[test]
fn axial_force_reverses_with_the_flow_from_behind() {
    let (_, _, t) = estimated(0.0);
    assert!(t.at(0.3, 0.2, false).ca > t.at(0.3, 0.0, false).ca);
    assert!(t.at(0.3, std::f64::consts::FRAC_PI_2, false).ca.abs() < 1e-12);
    assert!(t.at(0.3, 3.0, false).ca < 0.0);
    // Drag in wind axes at 90 degrees is all normal force.
    let cd90 = t.cd(0.3, std::f64::consts::FRAC_PI_2, false);
    assert!((cd90 - t.at(0.3, std::f64::consts::FRAC_PI_2, false).cn).abs() < 1e-12);
}

#[test]
fn damping_moments_transfer_to_any_centre_of_mass() {
    let (b, _, t) = estimated(0.0);
    let mach = 0.7;
    let d = t.damping(mach);
    for &xcg in &[0.5, 0.9, 1.1] {
        let direct: f64 = b
            .surfaces()
            .iter()
            .map(|s| s.cn_alpha(mach) * (s.x_cp(mach) - xcg).powi(2))
            .sum();
        assert!((d.second_about(xcg) - direct).abs() < 1e-12 * direct.max(1.0));
        let first: f64 = b
            .surfaces()
            .iter()
            .map(|s| s.cn_alpha(mach) * (s.x_cp(mach) - xcg))
            .sum();
        assert!((d.first_about(xcg) - first).abs() < 1e-12);
        assert!(d.cmq(xcg, 0.1) < 0.0);
    }
    // Between grid Mach numbers the moments are interpolated linearly.
    let (a, c) = (t.damping(0.70), t.damping(0.71));
    let mid = t.damping(0.705);
    assert!((mid.s2 - 0.5 * (a.s2 + c.s2)).abs() < 1e-12);
}

#[test]
fn roll_derivatives_match_the_fin_moments() {
    let cant = 0.5f64.to_radians();
    let (b, _, t) = estimated(cant);
    let (rho, v, mach, p) = (1.1, 120.0, 0.35, 3.0);
    let (clf, clp) = t.roll(mach);
    let q = 0.5 * rho * v * v;
    let (a, d) = (b.reference_area(), b.reference_diameter());
    let from_table = q * a * d * (clf + clp * p * d / (2.0 * v));
    let direct = b.roll_moment(rho, v, mach, p);
    assert!(
        (from_table - direct).abs() < 1e-9 * direct.abs().max(1e-6),
        "{from_table} vs {direct}"
    );
    assert!(clf > 0.0 && clp < 0.0);
}

const SAMPLE: &str = "Mach,Alpha,CD,CD Power-Off,CD Power-On,CA Power-Off,CA Power-On,CL,CN,CN Potential,CN Viscous,CNalpha (0 to 4 deg) (per rad),CP,CP (0 to 4 deg),Reynolds Number\n\
0.1,0,0.5,0.52,0.45,0.52,0.45,0,0,0,0,9.8,50.0,50.0,1e6\n\
0.1,4,0.51,0.53,0.46,0.53,0.46,0.66,0.68,0.66,0.02,9.8,49.0,50.0,1e6\n\
0.9,0,0.48,0.60,0.53,0.60,0.53,0,0,0,0,10.1,51.0,51.0,5e6\n\
0.9,4,0.49,0.61,0.54,0.61,0.54,0.68,0.70,0.68,0.02,10.1,50.0,51.0,5e6\n";

#[test]
fn imported_rasaero_table_is_used_inside_its_range_and_continued_beyond() {
    let b = Barrowman::new(&simple_rocket(0.0));
    let r = crate::rasaero::parse_rasaero_csv(SAMPLE, "sample.csv", 0.0254).unwrap();
    let t = AeroTable::build(
        &b,
        AxialInput::RasAero(&r),
        NormalInput::RasAero(&r),
        &default_mach_grid(),
        &DEFAULT_ALPHA_DEG,
    )
    .unwrap();
    assert!(matches!(t.normal_source, AeroSource::RasAero { .. }));
    let a2 = 2f64.to_radians();
    let p = t.at(0.1, a2, true);
    assert!((p.ca - 0.455).abs() < 1e-12);
    // Below the export's first non-zero angle (4 deg): its 0-4 deg slope, C_N = 9.8 sin(alpha).
    let expect = a2.sin() * 9.8;
    assert!((p.cn - expect).abs() < 1e-9, "{} vs {expect}", p.cn);
    let cp = t.x_cp(0.1, a2) / 0.0254;
    assert!((cp - 50.0).abs() < 1e-9, "{cp}");
    assert!((t.cn_alpha0(0.5) - 9.95).abs() < 1e-12);
    assert!((t.x_cp0(0.1) - 50.0 * 0.0254).abs() < 1e-12);
    // Continuous where the estimate takes over, and still growing with alpha.
    let a4 = 4f64.to_radians();
    let (lo, hi) = (t.at(0.1, a4 - 1e-9, false), t.at(0.1, a4 + 1e-9, false));
    assert!((lo.cn - hi.cn).abs() < 1e-6 && (lo.ca - hi.ca).abs() < 1e-6);
    assert!((t.x_cp(0.1, a4 - 1e-9) - t.x_cp(0.1, a4 + 1e-9)).abs() < 1e-6);
    assert!(t.at(0.1, 20f64.to_radians(), false).cn > 0.68);
    // Damping still comes from the geometry.
    assert_eq!(t.damping(0.3).s0, b.static_cn_alpha_cp(0.3).0);
}

#[test]
fn bad_grids_are_refused() {
    let b = Barrowman::new(&simple_rocket(0.0));
    let drag = DragTable::constant(0.5, 0.4).unwrap();
    let e = AeroTable::build(
        &b,
        AxialInput::Drag(&drag, false),
        NormalInput::Estimated,
        &[0.5, 0.2],
        &DEFAULT_ALPHA_DEG,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("strictly increasing"), "{e}");
}

#[test]
fn axis_locates_on_even_and_uneven_grids() {
    for xs in [
        default_mach_grid(),
        vec![0.0, 0.5, 0.7, 2.0],
        (0..=10).map(|i| i as f64 * 0.1).collect(),
    ] {
        let ax = Axis::new(xs.clone());
        for k in 0..=400 {
            let v = -0.1 + k as f64 * 0.013;
            let (i, w) = ax.locate(v);
            assert!(i + 1 < xs.len());
            let x = xs[i] + w * (xs[i + 1] - xs[i]);
            let expect = v.clamp(xs[0], *xs.last().unwrap());
            assert!((x - expect).abs() < 1e-12, "{v}: {x}");
            assert!((0.0..=1.0).contains(&w));
        }
        // Exactly on knots.
        for (k, &x) in xs.iter().enumerate() {
            let (i, w) = ax.locate(x);
            assert!(
                (xs[i] + w * (xs[i + 1] - xs[i]) - x).abs() < 1e-15,
                "knot {k}"
            );
        }
        // NaN is not read as the first point: its weight is NaN, so whatever is interpolated at it is NaN.
        let (i, w) = ax.locate(f64::NAN);
        assert!(i == 0 && w.is_nan());
    }
}

#[test]
fn sample_agrees_with_the_separate_lookups() {
    let (_, _, t) = estimated(0.5f64.to_radians());
    for k in 0..300 {
        let mach = k as f64 * 0.0123;
        let a = (k as f64 * 0.011) % 3.1;
        let s = t.sample(mach, a, k % 2 == 0);
        assert_eq!(s.point, t.at(mach, a, k % 2 == 0));
        let d = t.damping(mach);
        assert!((s.damping.s2 - d.s2).abs() < 1e-12 && (s.damping.s1 - d.s1).abs() < 1e-12);
        assert_eq!((s.roll_forcing, s.roll_damping), t.roll(mach));
        assert!((s.x_cp0 - t.x_cp0(mach)).abs() < 1e-12);
    }
}

/// A NaN Mach number or angle of attack gives NaN coefficients (so a flight stops with an error at that
/// time), never the first row's values.
#[test]
fn nan_inputs_give_nan_not_the_first_row() {
    let (_, _, t) = estimated(0.0);
    for (mach, alpha) in [(f64::NAN, 0.05), (0.5, f64::NAN), (f64::NAN, f64::NAN)] {
        let s = t.sample(mach, alpha, false);
        assert!(
            s.point.ca.is_nan() && s.point.cn.is_nan(),
            "at Mach {mach}, alpha {alpha}: {s:?}"
        );
    }
    assert!(t.cd0(f64::NAN, false).is_nan());
    assert!(t.static_margin(f64::NAN, 1.0).is_nan());
    assert!(t.cd0(0.5, false).is_finite());
}
