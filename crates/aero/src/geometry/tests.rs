use super::*;
use crate::test_support::simple_rocket;

#[test]
fn lengths_radii_and_areas_of_a_cone_and_tube() {
    let a = simple_rocket(0.0);
    assert!((a.length() - 1.35).abs() < 1e-12);
    assert!((a.radius_at(0.15) - 0.025).abs() < 1e-12);
    assert!((a.radius_at(0.8) - 0.05).abs() < 1e-12);
    assert!((a.radius_at(1.325) - 0.0425).abs() < 1e-12);
    assert_eq!(a.radius_at(-0.1), 0.0);
    assert_eq!(a.radius_at(2.0), 0.0);
    assert!((a.reference_area() - PI * 0.0025).abs() < 1e-15);

    // Cone: side area R L at 2/3 L; tube: 2 R l at its middle; boattail: trapezoid.
    let (ac, xc) = (0.05 * 0.3, 0.2);
    let (at, xt) = (0.1 * 1.0, 0.8);
    let (r1, r2, lb) = (0.05, 0.035, 0.05);
    let ab = (r1 + r2) * lb;
    let xb = 1.3 + lb / 3.0 * (r1 + 2.0 * r2) / (r1 + r2);
    let (area, x) = a.planform_area_and_centroid();
    assert!((area - (ac + at + ab)).abs() < 1e-9, "{area}");
    let expect = (ac * xc + at * xt + ab * xb) / (ac + at + ab);
    assert!((x - expect).abs() < 1e-9, "{x} vs {expect}");
}

#[test]
fn wetted_area_is_body_surface_plus_fin_sides() {
    let a = simple_rocket(0.0);
    let cone = PI * 0.05 * (0.05f64.powi(2) + 0.3f64.powi(2)).sqrt();
    let tube = 2.0 * PI * 0.05 * 1.0;
    let (r1, r2, lb) = (0.05f64, 0.035f64, 0.05f64);
    let boattail = PI * (r1 + r2) * (lb * lb + (r1 - r2).powi(2)).sqrt();
    let fins = 2.0 * 4.0 * 0.5 * (0.1 + 0.05) * 0.08;
    let w = a.wetted_area();
    assert!((w - (cone + tube + boattail + fins)).abs() < 1e-9, "{w}");
}

#[test]
fn sweep_from_angle() {
    let s = Airframe::fins_sweep_from_angle(0.1, 0.08, 45f64.to_radians());
    assert!((s - 0.08).abs() < 1e-12);
    assert_eq!(Airframe::fins_sweep_from_angle(0.1, 0.08, 0.0), 0.0);
}

fn fins_with(span: f64, count: u32, cant: f64) -> Component {
    Component::Fins {
        count,
        root_chord_m: 0.1,
        tip_chord_m: 0.05,
        span_m: span,
        sweep_length_m: 0.05,
        cant_rad: cant,
        thickness_m: 0.003,
        body_diameter_m: 0.1,
        position_m: 1.2,
    }
}

fn tube() -> Component {
    Component::BodyTube {
        length_m: 1.0,
        diameter_m: 0.1,
        position_m: 0.3,
    }
}

fn nose() -> Component {
    Component::Nose {
        shape: NoseShape::Conical,
        length_m: 0.3,
        base_diameter_m: 0.1,
        position_m: 0.0,
    }
}

#[test]
fn validation_errors_name_the_component_and_field() {
    let e = Airframe::new(0.1, vec![nose(), tube(), fins_with(-0.1, 4, 0.0)]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "components[2].span_m = -0.1: must be positive"
    );
    match e {
        AeroError::InvalidGeometry { field, .. } => assert_eq!(field, "components[2].span_m"),
        other => panic!("unexpected {other:?}"),
    }

    let e = Airframe::new(0.1, vec![nose(), fins_with(0.1, 0, 0.0)]).unwrap_err();
    assert!(e.to_string().starts_with("components[1].count = 0"), "{e}");

    let e = Airframe::new(0.1, vec![nose(), fins_with(0.1, 4, 0.3)]).unwrap_err();
    assert!(
        e.to_string().starts_with("components[1].cant_rad = 0.3"),
        "{e}"
    );
    assert!(e.to_string().contains("15 degrees"), "{e}");

    let e = Airframe::new(0.0, vec![nose()]).unwrap_err();
    assert_eq!(e.to_string(), "reference_diameter_m = 0: must be positive");

    let e = Airframe::new(f64::NAN, vec![nose()]).unwrap_err();
    assert!(e.to_string().contains("finite"), "{e}");

    let e = Airframe::new(0.1, vec![]).unwrap_err();
    assert!(e.to_string().starts_with("components ="), "{e}");
    // Fins alone (a pod of fins on a boom) are an airframe; a negative body diameter is not.
    assert!(Airframe::new(0.1, vec![fins_with(0.1, 4, 0.0)]).is_ok());

    let bad_nose = Component::Nose {
        shape: NoseShape::Parabolic { k: 2.0 },
        length_m: 0.3,
        base_diameter_m: 0.1,
        position_m: 0.0,
    };
    let e = Airframe::new(0.1, vec![bad_nose]).unwrap_err();
    assert!(
        e.to_string().starts_with("components[0].shape.k = 2"),
        "{e}"
    );

    let bad_tr = Component::Transition {
        length_m: 0.05,
        fore_diameter_m: 0.1,
        aft_diameter_m: -0.02,
        position_m: 1.3,
    };
    let e = Airframe::new(0.1, vec![nose(), tube(), bad_tr]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "components[2].aft_diameter_m = -0.02: must be zero or positive"
    );

    let bad_tube = Component::BodyTube {
        length_m: f64::INFINITY,
        diameter_m: 0.1,
        position_m: 0.3,
    };
    let e = Airframe::new(0.1, vec![nose(), bad_tube]).unwrap_err();
    assert!(
        e.to_string().starts_with("components[1].length_m = inf"),
        "{e}"
    );

    assert!(Airframe::new(0.1, vec![nose(), tube(), fins_with(0.1, 3, 0.01)]).is_ok());
}
