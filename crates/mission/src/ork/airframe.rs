//! Writing an imported airframe's parts: body tubes, transitions, fin sets and tube fins, the nose's shape, and
//! their drag keys (the estimate's options, each component's finish, profile and drag override, launch lugs).

use std::fmt::Write as _;

use super::emit::{f, q};
use super::shapes::{ogive_radius, Shape};

/// The drag build-up's options for an airframe: the surface finish most of its components have (OpenRocket's
/// finishes: rough 500 um, unfinished 150 um, normal 60 um, smooth 20 um, polished 2 um, the same roughness
/// heights as apogee's finishes) and the cross-section of its largest fin set (by planform area).
pub(crate) fn drag_options(parts: &[super::design::Part], fins: &[super::design::Fins]) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for finish in parts
        .iter()
        .map(|p| p.finish.as_str())
        .chain(fins.iter().map(|f| f.finish.as_str()))
    {
        match counts.iter_mut().find(|c| c.0 == finish) {
            Some(c) => c.1 += 1,
            None => counts.push((finish, 1)),
        }
    }
    let most = counts
        .iter()
        .max_by_key(|c| c.1)
        .map(|c| c.0)
        .unwrap_or("normal");
    let finish = finish_name(most);
    let profile = fins
        .iter()
        .max_by(|a, b| {
            let area = |f: &super::design::Fins| f.count as f64 * (f.root + f.tip) * f.span;
            area(a).total_cmp(&area(b))
        })
        .map(|f| match f.profile.as_str() {
            "rounded" => "rounded",
            "airfoil" => "airfoil",
            _ => "square",
        })
        .unwrap_or("square");
    format!("finish = \"{finish}\"\nfin_profile = \"{profile}\"")
}

/// `[[<table>.launch_lugs]]` for each launch lug of `lugs` on one of `stages`.
pub(crate) fn write_launch_lugs(
    s: &mut String,
    table: &str,
    lugs: &[(usize, f64, f64, f64)],
    stages: &[usize],
) {
    for &(_, ro, ri, len) in lugs.iter().filter(|l| stages.contains(&l.0)) {
        if ro > 0.0 && len > 0.0 {
            let _ = writeln!(s, "[[{table}.launch_lugs]]");
            let _ = writeln!(s, "outer_diameter = {}", f(2.0 * ro));
            let _ = writeln!(s, "inner_diameter = {}", f(2.0 * ri));
            let _ = writeln!(s, "length = {}\n", f(len));
        }
    }
}

/// The mission's name of an OpenRocket finish (rough 500 um, unfinished 150 um, normal 60 um, smooth 20 um,
/// polished and mirror 2 um: the same roughness heights as apogee's finishes).
pub(crate) fn finish_name(openrocket: &str) -> &'static str {
    match openrocket {
        "rough" => "rough",
        "unfinished" => "unfinished",
        "smooth" => "smooth_paint",
        "polished" | "mirror" => "polished",
        _ => "regular_paint",
    }
}

/// `\nfinish = "<finish>"` for a component when its airframe's components are not all of one finish (`mixed`).
pub(crate) fn finish_line(mixed: bool, openrocket: &str) -> String {
    if mixed {
        format!("\nfinish = \"{}\"", finish_name(openrocket))
    } else {
        String::new()
    }
}

/// Whether the parts and fin sets of an airframe have more than one finish.
pub(crate) fn mixed_finishes(parts: &[super::design::Part], fins: &[super::design::Fins]) -> bool {
    let mut names = parts
        .iter()
        .map(|p| finish_name(&p.finish))
        .chain(fins.iter().map(|f| finish_name(&f.finish)));
    match names.next() {
        Some(first) => names.any(|n| n != first),
        None => false,
    }
}

/// The body tubes, transitions and fin sets of an airframe table (`rocket` or `stages`), positions `offset`
/// aft of the nose tip taken off.
/// Each component gets its own `finish` when `mixed` (its airframe's components are not all of one finish).
pub(crate) fn write_airframe(
    s: &mut String,
    table: &str,
    parts: &[super::design::Part],
    fins: &[super::design::Fins],
    offset: f64,
    mixed: bool,
    notes: &mut Vec<String>,
) {
    for p in parts {
        if p.len <= 0.0 {
            notes.push(format!("{} {} has no length; left out", p.kind, q(&p.name)));
            continue;
        }
        let (Some(rf), Some(ra)) = (p.fore_r, p.aft_r) else {
            notes.push(format!(
                "{} {}: radius auto with no neighbour; left out",
                p.kind,
                q(&p.name)
            ));
            continue;
        };
        if p.kind == "nose" {
            notes.push(format!(
                "nose cone {} after the first part written as a conical transition",
                q(&p.name)
            ));
        }
        if p.kind == "tube" {
            let _ = writeln!(s, "[[{table}.body_tubes]]        # {}", q(&p.name));
            let _ = writeln!(
                s,
                "position = {}\nlength = {}\ndiameter = {}{}{}\n",
                f(p.top - offset),
                f(p.len),
                f(2.0 * ra),
                drag_override_line(p.cd_override),
                finish_line(mixed, &p.finish)
            );
        } else {
            if p.kind == "transition" && !matches!(p.shape, Some(Shape::Conical)) {
                notes.push(format!(
                    "transition {}: {} shape approximated as conical",
                    q(&p.name),
                    p.shape_name
                ));
            }
            let _ = writeln!(s, "[[{table}.transitions]]       # {}", q(&p.name));
            let _ = writeln!(
                s,
                "position = {}\nlength = {}\nfore_diameter = {}\naft_diameter = {}{}{}\n",
                f(p.top - offset),
                f(p.len),
                f(2.0 * rf),
                f(2.0 * ra),
                drag_override_line(p.cd_override),
                finish_line(mixed, &p.finish)
            );
        }
    }
    for fs in super::fins::merge_fins(fins, notes) {
        if fs.root <= 0.0 || fs.span <= 0.0 {
            notes.push(format!(
                "fin set {} has no root chord or span; left out",
                q(&fs.name)
            ));
            continue;
        }
        let mut position = fs.position - offset;
        if position < 0.0 {
            notes.push(format!(
                "fin set {}: its leading edge is {} m ahead of its stage's forward end; written from the forward end",
                q(&fs.name),
                f(-position)
            ));
            position = 0.0;
        }
        // Each fin set's own cross-section (the drag table's fin_profile is the largest set's).
        let profile = match fs.profile.as_str() {
            "rounded" => "rounded",
            "airfoil" => "airfoil",
            _ => "square",
        };
        let _ = writeln!(s, "[[{table}.fins]]              # {}", q(&fs.name));
        let _ = writeln!(
            s,
            "count = {}\nroot_chord = {}\ntip_chord = {}\nspan = {}\nsweep_length = {}\ncant = {}\nthickness = {}\nposition = {}{}{}\nprofile = \"{profile}\"\n",
            fs.count,
            f(fs.root),
            f(fs.tip),
            f(fs.span),
            f(fs.sweep),
            f(fs.cant_deg),
            f(fs.thickness),
            f(position),
            drag_override_line(fs.cd_override),
            finish_line(mixed, &fs.finish)
        );
    }
}

/// `\ndrag_override = <cd>` for a component with OpenRocket's override CD, else nothing.
pub(crate) fn drag_override_line(cd: Option<f64>) -> String {
    match cd {
        Some(cd) if cd.is_finite() && cd >= 0.0 => format!("\ndrag_override = {}", f(cd)),
        _ => String::new(),
    }
}

/// `[[<table>.tube_fins]]` for each tube fin set, positions `offset` aft of the nose tip taken off.
pub(crate) fn write_tube_fins(
    s: &mut String,
    table: &str,
    tubes: &[super::design::TubeFins],
    offset: f64,
) {
    for t in tubes {
        if t.length <= 0.0 || t.outer_r <= 0.0 || 2.0 * t.thickness >= 2.0 * t.outer_r {
            continue;
        }
        let _ = writeln!(s, "[[{table}.tube_fins]]         # {}", q(&t.name));
        let _ = writeln!(
            s,
            "count = {}\nlength = {}\nouter_diameter = {}\nthickness = {}\nposition = {}{}\n",
            t.count,
            f(t.length),
            f(2.0 * t.outer_r),
            f(t.thickness.max(1e-6)),
            f((t.position - offset).max(0.0)),
            drag_override_line(t.cd_override)
        );
    }
}

pub(crate) fn write_nose_shape(
    s: &mut String,
    shape: Option<Shape>,
    name: &str,
    len: f64,
    r: f64,
    notes: &mut Vec<String>,
) {
    let line = match shape {
        Some(Shape::Conical) => "shape = \"conical\"".to_string(),
        Some(Shape::Ogive(p)) if p >= 0.999 => "shape = \"tangent_ogive\"".to_string(),
        Some(Shape::Ogive(p)) => match ogive_radius(p, len, r) {
            Some(rho) => format!("shape = \"secant_ogive\"\nogive_radius = {}", f(rho)),
            None => "shape = \"conical\"".to_string(),
        },
        Some(Shape::Ellipsoid) => "shape = \"elliptical\"".to_string(),
        Some(Shape::Power(n)) => format!("shape = \"power_series\"\nn = {}", f(n.clamp(0.0, 1.0))),
        Some(Shape::Parabolic(k)) => format!("shape = \"parabolic\"\nk = {}", f(k.clamp(0.0, 1.0))),
        Some(Shape::Haack(c)) => {
            let lv = (c - 1.0 / 3.0).abs() < (c - 0.0).abs();
            if (c - if lv { 1.0 / 3.0 } else { 0.0 }).abs() > 0.01 {
                notes.push(format!("nose: Haack parameter {c} written as the nearest of von Karman (0) and LV-Haack (1/3)"));
            }
            format!("shape = \"{}\"", if lv { "lv_haack" } else { "von_karman" })
        }
        None => {
            notes.push(format!(
                "nose: shape {name:?} not known; written as tangent ogive"
            ));
            "shape = \"tangent_ogive\"".to_string()
        }
    };
    let _ = writeln!(s, "{line}");
}
