//! Fin sets: OpenRocket's trapezoidal, elliptical and free-form fins as the mission's trapezoids, and the
//! merging of equal fin sets at one position.

use roxmltree::Node;

use super::design::{Design, Fins};
use super::emit::q;
use super::xml::{child, name, num};

pub(crate) fn free_points(c: Node) -> Vec<(f64, f64)> {
    child(c, "finpoints")
        .into_iter()
        .flat_map(|p| {
            p.children()
                .filter(|q| q.is_element() && q.tag_name().name() == "point")
        })
        .filter_map(|q| {
            Some((
                q.attribute("x")?.trim().parse::<f64>().ok()?,
                q.attribute("y")?.trim().parse::<f64>().ok()?,
            ))
        })
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

pub(crate) fn fin_set(d: &mut Design, c: Node, tag: &str, ctop: f64) -> Fins {
    let nm = name(c);
    let mut f = Fins {
        stage: 0,
        profile: super::xml::text(c, "crosssection")
            .unwrap_or("square")
            .to_string(),
        finish: super::xml::text(c, "finish")
            .unwrap_or("normal")
            .to_string(),
        name: nm.clone(),
        count: num(c, "fincount").map_or(3, |n| n.round().clamp(1.0, 8.0) as u32),
        root: num(c, "rootchord").unwrap_or(0.0),
        tip: num(c, "tipchord").unwrap_or(0.0),
        span: num(c, "height").unwrap_or(0.0),
        sweep: num(c, "sweeplength").unwrap_or(0.0),
        cant_deg: num(c, "cant").unwrap_or(0.0),
        thickness: num(c, "thickness").unwrap_or(0.003),
        position: ctop,
        cd_override: num(c, "overridecd"),
    };
    if num(c, "fincount").is_some_and(|n| n > 8.0) {
        d.notes
            .push(format!("fin set \"{nm}\": more than 8 fins; written as 8"));
    }
    if tag == "ellipticalfinset" {
        // Equal span and area: elliptical area pi/4 c_r s = (c_r + c_t)/2 s gives c_t = c_r (pi/2 - 1); the
        // ellipse is symmetric about its mid-chord, so the sweep keeps the mid-chords aligned.
        f.tip = f.root * (std::f64::consts::FRAC_PI_2 - 1.0);
        f.sweep = (f.root - f.tip) / 2.0;
        d.notes.push(format!("fin set \"{nm}\": elliptical fins approximated as a trapezoid of equal root chord, span and area (tip chord {:.4} m)", f.tip));
    }
    if tag == "freeformfinset" {
        let pts = free_points(c);
        let span = pts.iter().map(|p| p.1).fold(0.0, f64::max);
        let eps = 1e-6;
        let xs = |sel: &dyn Fn(f64) -> bool| {
            let v: Vec<f64> = pts.iter().filter(|p| sel(p.1)).map(|p| p.0).collect();
            (
                v.iter().copied().fold(f64::INFINITY, f64::min),
                v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let (r0, r1) = xs(&|y| y.abs() <= eps);
        let (t0, t1) = xs(&|y| y >= span - eps);
        if r1 > r0 && t1.is_finite() && span > 0.0 {
            f.root = r1 - r0;
            f.tip = (t1 - t0).max(0.0);
            f.sweep = t0 - r0;
            f.position = ctop + r0;
        }
        f.span = span;
        d.notes.push(format!(
            "fin set \"{nm}\": free-form fins ({} points) approximated by the trapezoid through their root, tip and span: root {:.4} m, tip {:.4} m, span {:.4} m, sweep {:.4} m",
            pts.len(),
            f.root,
            f.tip,
            f.span,
            f.sweep
        ));
    }
    if f.cant_deg.abs() > 15.0 {
        d.notes.push(format!(
            "fin set \"{nm}\": cant {} deg clipped to 15 deg",
            f.cant_deg
        ));
        f.cant_deg = f.cant_deg.clamp(-15.0, 15.0);
    }
    f
}

/// Fin sets of equal geometry at the same position (OpenRocket designs often build one set from single fins
/// rotated apart) are merged into one set when the total is at most 8 fins.
pub(crate) fn merge_fins(fins: &[Fins], notes: &mut Vec<String>) -> Vec<Fins> {
    let mut out: Vec<Fins> = Vec::new();
    for fs in fins {
        let same = |a: &Fins| {
            [
                (a.root, fs.root),
                (a.tip, fs.tip),
                (a.span, fs.span),
                (a.sweep, fs.sweep),
                (a.position, fs.position),
                (a.thickness, fs.thickness),
                (a.cant_deg, fs.cant_deg),
            ]
            .iter()
            .all(|(x, y)| (x - y).abs() < 1e-6)
                && a.count + fs.count <= 8
                && a.cd_override.is_none()
                && fs.cd_override.is_none()
                && a.profile == fs.profile
        };
        if let Some(a) = out.iter_mut().find(|a| same(a)) {
            notes.push(format!(
                "fin set {} merged with {} (same geometry and position): {} fins",
                q(&fs.name),
                q(&a.name),
                a.count + fs.count
            ));
            a.count += fs.count;
        } else {
            out.push(fs.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merges_rotated_single_fins() {
        let one = Fins {
            stage: 0,
            profile: "square".into(),
            finish: "normal".into(),
            name: "a".into(),
            count: 1,
            root: 0.3,
            tip: 0.2,
            span: 0.15,
            sweep: 0.09,
            cant_deg: 0.0,
            thickness: 0.003,
            position: 2.0,
            cd_override: None,
        };
        let mut notes = Vec::new();
        let m = merge_fins(&[one.clone(), one.clone(), one.clone()], &mut notes);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].count, 3);
        let other = Fins {
            position: 1.0,
            ..one.clone()
        };
        assert_eq!(merge_fins(&[one, other], &mut notes).len(), 2);
    }
}
