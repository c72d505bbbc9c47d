//! Unit tests of the assembled build-up.

use super::*;
use crate::geometry::NoseShape;
use crate::test_support::simple_rocket;

fn tube_only(d: f64, l: f64) -> Airframe {
    Airframe::new(
        d,
        vec![
            Component::Nose {
                shape: NoseShape::VonKarman,
                length_m: 5.0 * d,
                base_diameter_m: d,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: l,
                diameter_m: d,
                position_m: 5.0 * d,
            },
        ],
    )
    .expect("valid")
}

#[test]
fn base_drag_at_mach_zero_is_012_times_base_over_reference() {
    let a = simple_rocket(0.0);
    let b = DragBuildup::new(&a, &BuildupOptions::default());
    let bd = b.breakdown(0.0, false);
    // Boattail to 0.07 m on a 0.1 m reference: A_base/A_ref = 0.49.
    assert!((bd.base - 0.12 * 0.49).abs() < 1e-12, "{}", bd.base);
    let bd = b.breakdown(0.5, false);
    assert!((bd.base - (0.12 + 0.13 * 0.25) * 0.49).abs() < 1e-12);
}

#[test]
fn friction_term_from_formulas() {
    // Von Karman nose and tube: no fins, no pressure drag subsonic; check friction by hand.
    let d = 0.1;
    let a = tube_only(d, 1.5);
    let air = AirState {
        speed_of_sound_m_s: 340.0,
        kinematic_viscosity_m2_s: 1.5e-5,
    };
    let opts = BuildupOptions {
        finish: Finish::Height(0.0),
        air: Some(air),
        ..BuildupOptions::default()
    };
    let b = DragBuildup::new(&a, &opts);
    let m = 0.3;
    let l = 2.0;
    let re = m * 340.0 * l / 1.5e-5;
    assert!((b.reynolds(m) - re).abs() < 1e-6 * re);
    let cf = cf_turbulent(re) * (1.0 - 0.1 * m * m);
    let fb = l / d;
    let expect = cf * (1.0 + 1.0 / (2.0 * fb)) * a.wetted_area() / a.reference_area();
    let bd = b.breakdown(m, false);
    assert!(
        (bd.friction - expect).abs() < 1e-12,
        "{} {}",
        bd.friction,
        expect
    );
    assert_eq!(bd.pressure, 0.0);
    assert_eq!(bd.fins, 0.0);
    // A rough finish raises friction to the roughness-limited value.
    let rough = DragBuildup::new(
        &a,
        &BuildupOptions {
            finish: Finish::Rough,
            ..opts.clone()
        },
    );
    let cfr = cf_roughness_limited(500e-6, l) * (1.0 - 0.1 * m * m);
    assert!(cfr > cf);
    let fr = rough.breakdown(m, false).friction;
    assert!((fr / bd.friction - cfr / cf).abs() < 1e-12);
}

#[test]
fn power_on_reduces_base_drag_by_nozzle_area() {
    let a = simple_rocket(0.0);
    let opts = BuildupOptions {
        nozzle_exit_diameter_m: Some(0.05),
        ..BuildupOptions::default()
    };
    let b = DragBuildup::new(&a, &opts);
    for m in [0.0, 0.3, 0.9, 1.5] {
        let off = b.breakdown(m, false);
        let on = b.breakdown(m, true);
        assert!(b.cd(m, true) < b.cd(m, false));
        // (0.07^2 - 0.05^2) / 0.07^2 of the base drag remains.
        let ratio = (0.0049 - 0.0025) / 0.0049;
        assert!((on.base / off.base - ratio).abs() < 1e-12);
        assert_eq!(on.friction, off.friction);
    }
    // A nozzle larger than the base removes the base drag, never more.
    let big = DragBuildup::new(
        &a,
        &BuildupOptions {
            nozzle_exit_diameter_m: Some(0.2),
            ..BuildupOptions::default()
        },
    );
    assert_eq!(big.breakdown(0.3, true).base, 0.0);
    // No nozzle: power on equals power off.
    let none = DragBuildup::new(&a, &BuildupOptions::default());
    assert_eq!(none.cd(0.3, true), none.cd(0.3, false));
}

#[test]
fn continuous_across_mach_one_and_transonic_rise() {
    let a = simple_rocket(0.0);
    for profile in [FinProfile::Square, FinProfile::Rounded, FinProfile::Airfoil] {
        let b = DragBuildup::new(
            &a,
            &BuildupOptions {
                fin_profile: profile,
                ..BuildupOptions::default()
            },
        );
        // From M 0.05 up (below, the Reynolds number falls toward the R < 1e4 floor of
        // eq. 3.81 and friction rises steeply, as it should).
        let mut prev = b.cd(0.05, false);
        for i in 6..=300 {
            let m = i as f64 * 0.01;
            let v = b.cd(m, false);
            assert!(v.is_finite() && v > 0.0);
            assert!(
                (v - prev).abs() < 0.05,
                "{profile:?} jump at M {m}: {prev} -> {v}"
            );
            prev = v;
        }
        // Transonic rise above subsonic, decline after the peak.
        let sub = b.cd(0.5, false);
        let peak = (90..=130)
            .map(|i| b.cd(i as f64 * 0.01, false))
            .fold(0.0, f64::max);
        assert!(peak > 1.3 * sub, "{profile:?}: {peak} vs {sub}");
        assert!(b.cd(2.5, false) < peak);
    }
}

#[test]
fn fin_profile_order_and_launch_guides() {
    let a = simple_rocket(0.0);
    let cd = |p: FinProfile| {
        DragBuildup::new(
            &a,
            &BuildupOptions {
                fin_profile: p,
                ..BuildupOptions::default()
            },
        )
        .breakdown(0.5, false)
        .fins
    };
    let (s, r, f) = (
        cd(FinProfile::Square),
        cd(FinProfile::Rounded),
        cd(FinProfile::Airfoil),
    );
    assert!(s > r && r > f && f > 0.0, "{s} {r} {f}");
    // Square fins: N t s / A_ref (C_stag cos^2(sweep) + C_base).
    let sweep = (0.05f64 / 0.08).atan();
    let expect = 4.0 * 0.003 * 0.08 / a.reference_area()
        * (stagnation_cd(0.5) * sweep.cos().powi(2) + base_cd(0.5));
    assert!((s - expect).abs() < 1e-12);

    let g = LaunchGuides {
        count: 2,
        frontal_area_m2: 1e-4,
        length_over_diameter: 1.0,
        in_boundary_layer: None,
    };
    let with = DragBuildup::new(
        &a,
        &BuildupOptions {
            launch_guides: vec![g],
            ..BuildupOptions::default()
        },
    );
    let p = with.breakdown(0.3, false).protuberances;
    assert!((p - 2e-4 * stagnation_cd(0.3) / a.reference_area()).abs() < 1e-12);
}

#[test]
fn table_columns_match_cd() {
    let a = simple_rocket(0.0);
    let b = DragBuildup::new(
        &a,
        &BuildupOptions {
            nozzle_exit_diameter_m: Some(0.04),
            ..BuildupOptions::default()
        },
    );
    let t = b.table(&[0.1, 0.5, f64::NAN, 1.2, -1.0]).unwrap();
    assert_eq!(t.points(false).len(), 3);
    assert!((t.cd(0.5, false) - b.cd(0.5, false)).abs() < 1e-15);
    assert!((t.cd(1.2, true) - b.cd(1.2, true)).abs() < 1e-15);
    let empty = b.table(&[]).unwrap();
    assert!((empty.cd(0.7, false) - b.cd(0.0, false)).abs() < 1e-15);
    assert!((b.axial_cd(0.5, 0.0, false) - b.cd(0.5, false)).abs() < 1e-15);
}

#[test]
fn subsonic_value_is_plausible_for_a_sport_rocket() {
    // Typical painted high-power rockets have C_D0 0.3-0.6 subsonic.
    let a = simple_rocket(0.0);
    let b = DragBuildup::new(&a, &BuildupOptions::default());
    let v = b.cd(0.3, false);
    assert!(v > 0.25 && v < 0.7, "{v}");
}

#[test]
fn a_component_with_a_given_drag_gives_that_in_place_of_its_own() {
    // The simple rocket's boattail (component 2, the last body part) and its fins (3).
    let a = simple_rocket(0.0);
    let plain = DragBuildup::new(&a, &BuildupOptions::default());
    let given = |overrides: Vec<(usize, f64)>| {
        DragBuildup::new(
            &a,
            &BuildupOptions {
                drag_overrides: overrides,
                ..BuildupOptions::default()
            },
        )
    };
    let m = 0.3;
    let p = plain.breakdown(m, false);
    // The boattail at 0: its base (the rocket's aft end), its pressure drag and its friction go.
    let b = given(vec![(2, 0.0)]).breakdown(m, false);
    assert_eq!(b.base, 0.0);
    assert!(b.pressure < p.pressure);
    // Its share of the friction is its wetted area's (with the body's fineness factor).
    let body = a.wetted_area() - 2.0 * 4.0 * a.components[3].fin_planform().unwrap().area();
    let share = a.components[2].lateral_area() / body;
    assert!(share > 0.01 && share < 0.1, "{share}");
    assert!(b.friction < p.friction && b.friction > (1.0 - 2.0 * share) * p.friction);
    assert_eq!(b.fins, p.fins);
    // The fins at 0.1: their friction and edge drag give way to 0.1.
    let f = given(vec![(3, 0.1)]).breakdown(m, false);
    assert_eq!(f.fins, 0.0);
    assert_eq!(f.overrides, 0.1);
    assert!(f.friction < p.friction);
    assert_eq!((f.base, f.pressure), (p.base, p.pressure));
    assert!((f.total() - (f.friction + f.pressure + f.base + f.protuberances + 0.1)).abs() < 1e-15);
}

#[test]
fn a_component_of_another_finish_takes_its_own_roughness() {
    // The simple rocket's body tube (component 1) rough, the rest polished: more friction than all polished,
    // less than all rough, and the friction model follows the same split.
    let a = simple_rocket(0.0);
    let with = |finish, finishes: Vec<(usize, Finish)>| {
        DragBuildup::new(
            &a,
            &BuildupOptions {
                finish,
                finishes,
                ..BuildupOptions::default()
            },
        )
    };
    let m = 0.3;
    let polished = with(Finish::Polished, vec![]).breakdown(m, false).friction;
    let rough = with(Finish::Rough, vec![]).breakdown(m, false).friction;
    let mixed = with(Finish::Polished, vec![(1, Finish::Rough)]);
    let f = mixed.breakdown(m, false).friction;
    assert!(polished < f && f < rough, "{polished} {f} {rough}");
    // The tube is most of the wetted area: most of the way from polished to rough.
    assert!((f - polished) / (rough - polished) > 0.5);
    // All components given the airframe's own finish change nothing.
    let same = with(Finish::Rough, vec![(0, Finish::Rough), (1, Finish::Rough)]);
    assert!((same.breakdown(m, false).friction - rough).abs() < 1e-15);
    let air = AirState::isa(0.0);
    assert_eq!(
        mixed
            .friction_model()
            .correction(m, air.speed_of_sound_m_s, air.kinematic_viscosity_m2_s),
        0.0
    );
}
