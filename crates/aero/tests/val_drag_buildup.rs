//! Validation of the zero-lift drag build-up (OpenRocket technical documentation sec. 3.4)
//! against published drag curves:
//!
//! * Calisto, RocketPy's example rocket: reference/calisto/powerOffDragCurve.csv, the curve
//!   RocketPy ships with the example (geometry from reference/calisto/case.json).
//! * Valetudo (Projeto Jupiter, LASC 2019): reference/flights/valetudo_2019/
//!   Cd_PowerOff_RASAero.csv (RASAero II, as used by RocketPy) with the RocketPy geometry of
//!   flight.json, and the drag coefficient OpenRocket 15.03 logged in its own simulation of the
//!   team's .ork design (Valetudo_OpenRocket_27out.csv), which uses the same method as this
//!   build-up and the .ork geometry (longer body, von Karman nose, two launch lugs).

mod common;

use apogee_aero::buildup::launch_lug_area;
use apogee_aero::{
    parse_mach_cd_csv, Airframe, Barrowman, BuildupOptions, Component, DragBuildup, DragTable,
    FinProfile, Finish, LaunchGuides, NoseShape,
};
use serde_json::Value;

const MACHS: [f64; 11] = [0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 1.1, 1.2, 1.5, 2.0, 2.5];

fn num(v: &Value, path: &[&str]) -> f64 {
    let mut cur = v;
    for p in path {
        cur = &cur[*p];
    }
    cur.as_f64()
        .unwrap_or_else(|| panic!("{} is not a number", path.join(".")))
}

fn read_json(rel: &str) -> Value {
    let path = common::reference_dir().join(rel);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn read_curve(rel: &str) -> DragTable {
    let path = common::reference_dir().join(rel);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let pts = parse_mach_cd_csv(&text, &path.display().to_string()).expect("Mach,Cd file");
    DragTable::from_mach_cd(pts, None).expect("valid curve")
}

/// Fin thickness assumed for Calisto: case.json gives none (RocketPy's fins have no
/// thickness); 3 mm, a typical value for fins of this size, with square edges.
const CALISTO_FIN_THICKNESS_M: f64 = 0.003;

/// Calisto from case.json, as in val_calisto.rs (x_ours = nose tip - x_rocketpy).
fn calisto() -> (Airframe, Value) {
    let case = read_json("calisto/case.json");
    let r = &case["rocket"];
    let tip = num(r, &["nose", "tip_position_m"]);
    let to_ours = |x: f64| tip - x;
    let d = 2.0 * num(r, &["radius_m"]);
    let nose_l = num(r, &["nose", "length_m"]);
    let tail_top = to_ours(num(r, &["tail", "top_position_m"]));
    let fins = &r["fins"];
    let a = Airframe::new(
        d,
        vec![
            Component::Nose {
                shape: NoseShape::VonKarman,
                length_m: nose_l,
                base_diameter_m: d,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: tail_top - nose_l,
                diameter_m: d,
                position_m: nose_l,
            },
            Component::Fins {
                count: fins["n"].as_u64().expect("fins.n") as u32,
                root_chord_m: num(fins, &["root_chord_m"]),
                tip_chord_m: num(fins, &["tip_chord_m"]),
                span_m: num(fins, &["span_m"]),
                sweep_length_m: num(fins, &["sweep_length_m"]),
                cant_rad: 0.0,
                thickness_m: CALISTO_FIN_THICKNESS_M,
                body_diameter_m: d,
                position_m: to_ours(num(fins, &["root_leading_edge_position_m"])),
            },
            Component::Transition {
                length_m: num(r, &["tail", "length_m"]),
                fore_diameter_m: 2.0 * num(r, &["tail", "top_radius_m"]),
                aft_diameter_m: 2.0 * num(r, &["tail", "bottom_radius_m"]),
                position_m: tail_top,
            },
        ],
    )
    .expect("Calisto is a valid airframe");
    (a, case)
}

/// Valetudo as RocketPy models it (flight.json): tangent ogive 0.274 m, radius 0.04045 m, body
/// to 2.158 m from the tip, three fins with the root leading edge at 1.134 + 0.906 = 2.040 m.
fn valetudo_rocketpy() -> (Airframe, Value) {
    let f = read_json("flights/valetudo_2019/flight.json");
    let r = &f["rocket"];
    let tip = num(r, &["nose", "tip_pos_m"]);
    let d = 2.0 * num(r, &["radius_m"]);
    let nose_l = num(r, &["nose", "length_m"]);
    let len = num(r, &["length_rocketpy_m"]);
    let fins = &r["fins"];
    let a = Airframe::new(
        d,
        vec![
            Component::Nose {
                shape: NoseShape::TangentOgive,
                length_m: nose_l,
                base_diameter_m: d,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: len - nose_l,
                diameter_m: d,
                position_m: nose_l,
            },
            valetudo_fins(fins, d, tip - num(fins, &["root_LE_pos_m"])),
        ],
    )
    .expect("Valetudo is a valid airframe");
    (a, f)
}

fn valetudo_fins(fins: &Value, d: f64, root_le: f64) -> Component {
    Component::Fins {
        count: fins["n"].as_u64().expect("fins.n") as u32,
        root_chord_m: num(fins, &["root_m"]),
        tip_chord_m: num(fins, &["tip_m"]),
        span_m: num(fins, &["span_m"]),
        sweep_length_m: num(fins, &["sweep_len_m_ork"]),
        cant_rad: 0.0,
        thickness_m: num(fins, &["thickness_m_ork"]),
        body_diameter_m: d,
        position_m: root_le,
    }
}

/// Valetudo as in the team's OpenRocket file (Valetudo_FINAL.ork): von Karman nose 0.274169 m,
/// tubes to 2.431 m, fins ending 0.0512 m ahead of the aft end (root LE 2.431 - 0.0512 - 0.058).
fn valetudo_ork() -> Airframe {
    let f = read_json("flights/valetudo_2019/flight.json");
    let r = &f["rocket"];
    let d = 2.0 * num(r, &["radius_m"]);
    let len = num(r, &["length_ork_m"]);
    let nose_l = 0.274169;
    let fins = &r["fins"];
    let root_le = len - 0.0512 - num(fins, &["root_m"]);
    Airframe::new(
        d,
        vec![
            Component::Nose {
                shape: NoseShape::VonKarman,
                length_m: nose_l,
                base_diameter_m: d,
                position_m: 0.0,
            },
            Component::BodyTube {
                length_m: len - nose_l,
                diameter_m: d,
                position_m: nose_l,
            },
            valetudo_fins(fins, d, root_le),
        ],
    )
    .expect("Valetudo (.ork) is a valid airframe")
}

/// The .ork's two launch lugs: outer radius 7 mm, length 30 mm, zero wall thickness; l/d > 1
/// so the bore counts as blocked (OpenRocket eq. 3.96).
fn valetudo_lugs() -> LaunchGuides {
    LaunchGuides {
        count: 2,
        frontal_area_m2: launch_lug_area(0.007, 0.007, 0.03),
        length_over_diameter: 0.03 / 0.014,
        in_boundary_layer: None,
    }
}

fn print_table(name: &str, b: &DragBuildup, reference: &DragTable, ref_name: &str) {
    println!("{name}: estimated C_D0 (power off) vs {ref_name}");
    println!("  Mach   est    ref    diff    (friction pressure base fins guides) ref-est");
    for &m in &MACHS {
        let e = b.cd(m, false);
        let r = reference.cd(m, false);
        let bd = b.breakdown(m, false);
        println!(
            "  {m:4.1}  {e:.3}  {r:.3}  {:+5.1}%   ({:.3} {:.3} {:.3} {:.3} {:.3})  {:+.3}",
            100.0 * (e - r) / r,
            bd.friction,
            bd.pressure,
            bd.base,
            bd.fins,
            bd.protuberances,
            r - e
        );
    }
}

/// Calisto against RocketPy's power-off curve. Aim: 20 % at Mach 0.1-0.7 (met). The curve's
/// origin is not documented with the example and Calisto's finish, fin thickness and profile
/// and rail buttons are unknown. Assumed: 3 mm square fins, no buttons, smooth paint (20 um,
/// a finished fibreglass airframe; OpenRocket's default regular paint gives +26-31 % here,
/// printed below). From smooth paint to unfinished the subsonic estimate moves by about
/// 30 %, so a tighter aim would test the assumptions, not the method. Transonic and
/// supersonic values are only checked for shape: a rise of at least 10 % above the Mach 0.5
/// level and a decline beyond the peak. The reference rises by 87 %, the build-up by about
/// 20 %: OpenRocket's method has small Stoney wave drag for a von Karman nose, and the fins
/// assumed here are square flat plates (no thickness wave drag; the airfoil variant printed
/// below adds it), so its transonic peak is low; no tighter claim is made. The reference ends
/// at Mach 2.0 and the Valetudo RASAero export at 1.53; rows beyond are held at the last value.
///
/// Tolerances (asserted, with these assumptions fixed), the achieved difference plus 0.5 point
/// (0.002 of C_D; the build-up is closed-form, so this covers rounding, and a change of finish,
/// fin profile or geometry moves it by more): Mach 0.1 6.6% (achieved +6.11%), 0.3 10.9%
/// (+10.38%), 0.5 15.7% (+15.22%), 0.7 15.4% (+14.88%). The transonic rise: the peak over Mach
/// 0.9-1.3 is 1.208 times C_D0(0.5) (aim: at least 1.1, met; the reference's 1.91 is not
/// reached, as above), held to within 0.01 of that.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_calisto_drag_buildup() {
    let (a, case) = calisto();
    let opts = BuildupOptions {
        finish: Finish::SmoothPaint,
        fin_profile: FinProfile::Square,
        nozzle_exit_diameter_m: Some(2.0 * num(&case, &["motor", "nozzle_radius_m"])),
        altitude_m: num(&case, &["site", "elevation_m"]),
        ..BuildupOptions::default()
    };
    let b = DragBuildup::new(&a, &opts);
    let reference = read_curve("calisto/powerOffDragCurve.csv");
    print_table("Calisto", &b, &reference, "RocketPy powerOffDragCurve.csv");
    for fin in [Finish::Polished, Finish::RegularPaint, Finish::Unfinished] {
        let v = DragBuildup::new(
            &a,
            &BuildupOptions {
                finish: fin,
                ..opts.clone()
            },
        );
        println!("  {fin:?}: C_D0(0.3) = {:.3}", v.cd(0.3, false));
    }
    let airfoil = DragBuildup::new(
        &a,
        &BuildupOptions {
            fin_profile: FinProfile::Airfoil,
            ..opts.clone()
        },
    );
    for m in [0.8, 1.0, 1.2, 2.0] {
        println!(
            "  airfoil fins at M {m}: C_D0 = {:.3} (fin edges + wave {:.4}, of which thickness \
             wave drag {:.4}); square {:.3}",
            airfoil.cd(m, false),
            airfoil.breakdown(m, false).fins,
            airfoil.fin_wave_cd(m),
            b.cd(m, false)
        );
    }
    println!(
        "  power on (nozzle exit {:.3} m): C_D0(0.3) = {:.3}",
        opts.nozzle_exit_diameter_m.unwrap_or(0.0),
        b.cd(0.3, true)
    );
    for (m, tolerance) in [(0.1, 0.066), (0.3, 0.109), (0.5, 0.157), (0.7, 0.154)] {
        let (e, r) = (b.cd(m, false), reference.cd(m, false));
        println!(
            "  M {m}: difference {:+.3}% (tolerance {:.1}%)",
            100.0 * (e - r) / r,
            100.0 * tolerance
        );
        assert!((e - r).abs() < tolerance * r, "M {m}: {e:.4} vs {r:.4}");
    }
    let sub = b.cd(0.5, false);
    let peak = (90..=130)
        .map(|i| b.cd(i as f64 * 0.01, false))
        .fold(0.0, f64::max);
    let ref_peak = (90..=130)
        .map(|i| reference.cd(i as f64 * 0.01, false))
        .fold(0.0, f64::max);
    println!(
        "  transonic peak / C_D0(0.5): estimate {:.4}, reference {:.4}",
        peak / sub,
        ref_peak / reference.cd(0.5, false)
    );
    assert!(peak > 1.1 * sub && b.cd(2.0, false) < peak, "{sub} {peak}");
    assert!(
        (peak / sub - 1.208).abs() < 0.01,
        "transonic rise {}",
        peak / sub
    );
    // docs/validation.md's account of the supersonic gap: at Mach 1.2 the gap (0.17) exceeds the nose and
    // boattail wave drag (0.13); at Mach 2 it is about the fall of the skin friction from Mach 0.3 (0.244 to
    // 0.143). Each within the rounding of its printed figure plus as much again.
    let gap = |m: f64| reference.cd(m, false) - b.cd(m, false);
    for (what, got, doc, tol) in [
        ("gap at Mach 1.2", gap(1.2), 0.17, 0.01),
        (
            "wave drag at Mach 1.2",
            b.breakdown(1.2, false).pressure,
            0.13,
            0.01,
        ),
        (
            "friction at Mach 0.3",
            b.breakdown(0.3, false).friction,
            0.244,
            0.001,
        ),
        (
            "friction at Mach 2",
            b.breakdown(2.0, false).friction,
            0.143,
            0.001,
        ),
        (
            "reference rise at the peak",
            ref_peak / reference.cd(0.5, false),
            1.91,
            0.01,
        ),
    ] {
        assert!((got - doc).abs() <= tol, "{what}: {got:.4} vs {doc}");
    }
    assert!(b.cd(0.3, true) < b.cd(0.3, false));
}

/// Valetudo. Asserted: the build-up for the .ork geometry against the drag coefficient that
/// OpenRocket 15.03 logged for that design during coast after burnout (Mach 0.20-0.30). Aim 10 %:
/// the same method, so the band covers only what is not modelled here (fin fillets, OpenRocket's
/// per-component wetted areas and its slightly different edge treatment). Met: achieved +3.83%;
/// tolerance 4.0% (margin 0.17 point, 0.001 of C_D, for rounding: the build-up is closed-form).
/// Reported, not asserted: the RASAero II curve, which lies far above both estimates.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_valetudo_drag_buildup() {
    let (a, f) = valetudo_rocketpy();
    let site = num(&f, &["site", "elev_m"]);
    let nozzle = 2.0 * num(&f, &["motor", "nozzle_exit_r_m"]);
    let opts = BuildupOptions {
        finish: Finish::RegularPaint,
        fin_profile: FinProfile::Square,
        nozzle_exit_diameter_m: Some(nozzle),
        altitude_m: site,
        launch_guides: vec![valetudo_lugs()],
        ..BuildupOptions::default()
    };
    let b = DragBuildup::new(&a, &opts);
    let rasaero = read_curve("flights/valetudo_2019/Cd_PowerOff_RASAero.csv");
    print_table(
        "Valetudo (RocketPy geometry, 2 lugs)",
        &b,
        &rasaero,
        "RASAero II Cd_PowerOff_RASAero.csv",
    );
    let rough = DragBuildup::new(
        &a,
        &BuildupOptions {
            finish: Finish::Rough,
            ..opts.clone()
        },
    );
    println!(
        "  rough finish (500 um): C_D0(0.3) = {:.3}; RASAero {:.3}",
        rough.cd(0.3, false),
        rasaero.cd(0.3, false)
    );
    // docs/validation.md's account of the gap to RASAero at Mach 0.3: friction 0.42, base 0.13, fins 0.11, lugs
    // 0.05, 0.34 left to find (80% of the friction term), and a rough finish reaching only 0.94 against 1.05.
    // The build-up's own figures (the reference value is read, not computed): each within 0.01, the rounding of
    // two decimals plus as much again.
    let bd = b.breakdown(0.3, false);
    let gap = rasaero.cd(0.3, false) - b.cd(0.3, false);
    for (what, got, doc) in [
        ("friction", bd.friction, 0.42),
        ("base", bd.base, 0.13),
        ("fins", bd.fins, 0.11),
        ("lugs", bd.protuberances, 0.05),
        ("gap to RASAero", gap, 0.34),
        ("gap / friction", gap / bd.friction, 0.80),
        ("rough finish", rough.cd(0.3, false), 0.94),
        ("RASAero", rasaero.cd(0.3, false), 1.05),
    ] {
        assert!(
            (got - doc).abs() <= 0.01,
            "Mach 0.3 {what}: {got:.4} vs {doc}"
        );
    }

    // OpenRocket's own log for the .ork design.
    let ork = valetudo_ork();
    let bo = DragBuildup::new(&ork, &opts);
    let (m_or, cd_or, n) = openrocket_coast_cd();
    let est = bo.cd(m_or, false);
    let bd = bo.breakdown(m_or, false);
    println!(
        "Valetudo (.ork geometry): OpenRocket 15.03 logged C_D = {cd_or:.3} at mean Mach {m_or:.3} \
         ({n} coast samples); estimate {est:.3} (friction {:.3}, pressure {:.3}, base {:.3}, \
         fins {:.3}, lugs {:.3})",
        bd.friction, bd.pressure, bd.base, bd.fins, bd.protuberances
    );
    print_table(".ork geometry", &bo, &rasaero, "RASAero II");
    println!(
        "  .ork geometry against OpenRocket: {:+.3}%",
        100.0 * (est - cd_or) / cd_or
    );
    assert!(n >= 5, "too few coast samples: {n}");
    assert!(
        (est - cd_or).abs() < 0.040 * cd_or,
        "{est:.4} vs {cd_or:.4}"
    );
}

/// Mean Mach and drag coefficient of the OpenRocket log rows after burnout (thrust 0) with
/// Mach 0.20-0.30 (the coast starts at Mach 0.28).
fn openrocket_coast_cd() -> (f64, f64, usize) {
    let path = common::reference_dir().join("flights/valetudo_2019/Valetudo_OpenRocket_27out.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = text
        .lines()
        .next()
        .expect("header line")
        .trim_start_matches('#')
        .trim();
    let cols: Vec<&str> = header.split(';').map(str::trim).collect();
    let col = |name: &str| {
        cols.iter()
            .position(|c| c.starts_with(name))
            .unwrap_or_else(|| panic!("column {name} in {}", path.display()))
    };
    let (im, it, icd) = (col("Mach number"), col("Thrust"), col("Drag coefficient"));
    let (mut sm, mut scd, mut n) = (0.0, 0.0, 0usize);
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let v: Vec<&str> = line.split(';').collect();
        let get = |i: usize| v.get(i).and_then(|s| s.trim().parse::<f64>().ok());
        if let (Some(m), Some(t), Some(cd)) = (get(im), get(it), get(icd)) {
            if t == 0.0 && (0.20..=0.30).contains(&m) {
                sm += m;
                scd += cd;
                n += 1;
            }
        }
    }
    let n1 = n.max(1) as f64;
    (sm / n1, scd / n1, n)
}

/// Calisto's static margin over Mach, with Barrowman's quarter-MAC fin CP and with the
/// Mach-dependent fin CP of OpenRocket sec. 3.2.2, at the lift-off and burnout centres of mass
/// from case.json (as in val_calisto.rs). Reference: RocketPy 1.13's lift-off static margin
/// in case.json, at low Mach. Aim 0.25 calibres there (RocketPy's fin slope carries its own
/// compressibility factor and body terms): met, 1.3607 cal at Mach 0.1 against 1.35; tolerance
/// 0.016 cal (the achieved 0.011 plus the 0.005 rounding of RocketPy's two decimals). Calisto
/// flies to Mach 0.86 (case.json); the margin is asserted positive at both centres of mass and
/// with both fin CP models through the transonic bridge, to Mach 1.8. Beyond, it is printed
/// only: with the
/// fin slope falling as 4/beta while the nose (+2) and boattail (-1.06) slopes of slender-body
/// theory stay fixed, the linear margin of this small-finned airframe reaches zero at
/// Mach 1.989 (lift-off CG) and 2.250 (burnout CG); the Mach-dependent fin CP delays that by
/// 0.034 and 0.037 Mach (asserted to 0.002 Mach).
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_calisto_static_margin_over_mach() {
    let (a, case) = calisto();
    let r = &case["rocket"];
    let m = &case["motor"];
    let tip = num(r, &["nose", "tip_position_m"]);
    let motor_pos = num(r, &["motor_position_m"]);
    let (m_rocket, x_rocket) = (
        num(r, &["mass_without_motor_kg"]),
        num(r, &["cg_without_motor_m"]),
    );
    let m_dry = num(m, &["dry_mass_kg"]);
    let x_dry = motor_pos + num(m, &["center_of_dry_mass_from_nozzle_m"]);
    let g = &m["grains"];
    let (ro, ri) = (
        num(g, &["outer_radius_m"]),
        num(g, &["initial_inner_radius_m"]),
    );
    let m_grains = num(g, &["number"])
        * num(g, &["density_kg_m3"])
        * std::f64::consts::PI
        * (ro * ro - ri * ri)
        * num(g, &["initial_height_m"]);
    let x_grains = motor_pos + num(g, &["center_of_mass_from_nozzle_m"]);
    let x_t0 = tip
        - (m_rocket * x_rocket + m_dry * x_dry + m_grains * x_grains)
            / (m_rocket + m_dry + m_grains);
    let x_bo = tip - (m_rocket * x_rocket + m_dry * x_dry) / (m_rocket + m_dry);
    let margin_ref = num(
        &case,
        &["rocketpy_1_13_0_results", "no_wind", "static_margin_t0_cal"],
    );
    let plain = Barrowman::new(&a);
    let shifted = Barrowman::new(&a).with_fin_cp_mach_shift(true);
    println!(
        "Calisto static margin (cal), CG lift-off {x_t0:.3} m / burnout {x_bo:.3} m; \
         RocketPy lift-off {margin_ref:.2}"
    );
    println!("  Mach  CNa_fins  tipF   quarter-MAC t0/bo   Mach-shift CP t0/bo");
    for i in 0..=30 {
        let mach = i as f64 * 0.1;
        let f = plain.fins().next().expect("Calisto has fins");
        let (q0, q1) = (
            plain.static_margin_calibers(mach, x_t0),
            plain.static_margin_calibers(mach, x_bo),
        );
        let (s0, s1) = (
            shifted.static_margin_calibers(mach, x_t0),
            shifted.static_margin_calibers(mach, x_bo),
        );
        if i % 2 == 0 || (8..=16).contains(&i) || i >= 20 {
            println!(
                "  {mach:3.1}  {:7.3}  {:5.3}   {q0:6.2} {q1:6.2}        {s0:6.2} {s1:6.2}",
                f.cn_alpha(mach),
                f.supersonic_tip_factor(mach)
            );
        }
        if mach <= 1.8 + 1e-9 {
            for v in [q0, q1, s0, s1] {
                assert!(v > 0.0, "M {mach}: margin {v:.2}");
            }
        }
    }
    // Where the margin crosses zero, to 0.001 Mach (docs/validation.md): at Mach 1.989 with the lift-off centre
    // of mass and 2.250 with the burnout one; the Mach-dependent fin CP delays each by 0.034 and 0.037 Mach. These
    // are the model's own figures (no reference); tolerance 0.002 Mach, the scan's step plus as much again.
    let crossing = |b: &Barrowman, x_cg: f64| {
        (1500..3000)
            .map(|i| i as f64 * 0.001)
            .find(|&m| b.static_margin_calibers(m, x_cg) < 0.0)
            .expect("the margin crosses zero below Mach 3")
    };
    for (label, x_cg, doc, doc_delay) in [
        ("lift-off", x_t0, 1.989, 0.034),
        ("burnout", x_bo, 2.250, 0.037),
    ] {
        let (c_plain, c_shift) = (crossing(&plain, x_cg), crossing(&shifted, x_cg));
        println!(
            "  {label} margin crosses zero at Mach {c_plain:.3}, with the Mach-shift CP {c_shift:.3} (+{:.3})",
            c_shift - c_plain
        );
        assert!(
            (c_plain - doc).abs() <= 0.002,
            "{label}: crossing at Mach {c_plain}"
        );
        assert!(
            (c_shift - c_plain - doc_delay).abs() <= 0.002,
            "{label}: delay {}",
            c_shift - c_plain
        );
    }
    let m0 = plain.static_margin_calibers(0.1, x_t0);
    println!("  Mach 0.1, lift-off: {m0:.4} cal (RocketPy {margin_ref})");
    assert!(
        (m0 - margin_ref).abs() < 0.016,
        "{m0:.4} vs {margin_ref:.2}"
    );
}
