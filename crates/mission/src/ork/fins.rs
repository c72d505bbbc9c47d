//! Fin sets: OpenRocket's trapezoidal, elliptical and free-form fins as the mission's trapezoids, and the
//! merging of equal fin sets at one position.

use roxmltree::Node;

use super::design::{Design, Fins, TubeFins};
use super::emit::q;
use super::shapes::{self, MassElem};
use super::xml::is_auto;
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
        // The polygon's area and the x of its centroid (the shoelace formulas).
        let (mut area, mut moment) = (0.0, 0.0);
        for (k, &(x0, y0)) in pts.iter().enumerate() {
            let (x1, y1) = pts[(k + 1) % pts.len()];
            let cross = x0 * y1 - x1 * y0;
            area += cross / 2.0;
            moment += (x0 + x1) * cross / 6.0;
        }
        let centroid = if area != 0.0 { moment / area } else { 0.0 };
        let area = area.abs();
        if r1 > r0 && span > 0.0 && area > 0.0 {
            // The trapezoid of the same root chord, span, area and area centroid: its tip chord from the area,
            // (c_r + c_t) s / 2 = A, and its sweep from the centroid of a trapezoid,
            // x = (m (c_r + 2 c_t) + c_r^2 + c_r c_t + c_t^2) / (3 (c_r + c_t)) (standard plane-figure formula).
            let root = r1 - r0;
            let tip = (2.0 * area / span - root).max(0.0);
            let xc = centroid - r0;
            let sweep = (3.0 * (root + tip) * xc - (root * root + root * tip + tip * tip))
                / (root + 2.0 * tip);
            f.root = root;
            f.tip = tip;
            f.sweep = if sweep.is_finite() { sweep } else { 0.0 };
            f.position = ctop + r0;
        } else {
            let (t0, t1) = xs(&|y| y >= span - eps);
            if r1 > r0 && t1.is_finite() && span > 0.0 {
                f.root = r1 - r0;
                f.tip = (t1 - t0).max(0.0);
                f.sweep = t0 - r0;
                f.position = ctop + r0;
            }
        }
        f.span = span;
        d.notes.push(format!(
            "fin set \"{nm}\": free-form fins ({} points) approximated by the trapezoid of their root chord, span, area ({:.6} m^2) and area centroid: root {:.4} m, tip {:.4} m, span {:.4} m, sweep {:.4} m",
            pts.len(),
            area,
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

/// A tube fin set (`<tubefinset>`) at `ctop`, `clen` long, on a body of outer radius `outer_r`, of material
/// density `rho`: its tubes into the design, their walls' mass (their axes R + r from the rocket's) returned.
pub(crate) fn tube_fin_set(
    d: &mut Design,
    c: Node,
    nm: &str,
    ctop: f64,
    clen: f64,
    outer_r: f64,
    rho: f64,
) -> MassElem {
    let count = num(c, "fincount")
        .or_else(|| num(c, "instancecount"))
        .map(|n| n.round().max(1.0) as u32)
        .unwrap_or(1);
    // OpenRocket's automatic radius: the tubes touch each other around the body,
    // r = R sin(pi/N) / (1 - sin(pi/N)) (TubeFinSet.getOuterRadius).
    let r = if is_auto(c, "radius") || num(c, "radius").is_none() {
        let s = (std::f64::consts::PI / count as f64).sin();
        if count >= 2 && s < 1.0 {
            outer_r * s / (1.0 - s)
        } else {
            outer_r
        }
    } else {
        num(c, "radius").unwrap_or(outer_r)
    };
    let t = num(c, "thickness").unwrap_or(0.0).clamp(0.0, r);
    d.tube_fins.push(TubeFins {
        stage: d.current_stage,
        name: nm.to_string(),
        count,
        length: clen,
        outer_r: r,
        thickness: t,
        position: ctop,
        cd_override: num(c, "overridecd"),
    });
    // The tubes' walls, their axes a distance R + r from the rocket's.
    let one = shapes::tube(rho, r, r - t, clen, ctop);
    let arm = outer_r + r;
    MassElem {
        m: one.m * count as f64,
        x: one.x,
        ka2: one.ka2 + arm * arm,
        kt2: one.kt2 + arm * arm / 2.0,
    }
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

    /// A free-form fin becomes the trapezoid of its root chord, span, area and area centroid: the three-stage
    /// example's booster fin (0,0), (0.025,0.03), (0.105,0.04), (0.08,0), whose tip is a single point.
    #[test]
    fn a_free_form_fin_keeps_its_area_and_centroid() {
        let xml = r#"<freeformfinset><name>f</name><fincount>3</fincount><thickness>0.002</thickness>
            <finpoints><point x="0.0" y="0.0"/><point x="0.025" y="0.03"/><point x="0.105" y="0.04"/>
            <point x="0.08" y="0.0"/></finpoints></freeformfinset>"#;
        let doc = roxmltree::Document::parse(xml).unwrap();
        let mut d = Design::default();
        let f = fin_set(&mut d, doc.root_element(), "freeformfinset", 1.0);
        // Shoelace: 0.5 |sum (x_i y_{i+1} - x_{i+1} y_i)| = 0.002675 m^2.
        let area = (f.root + f.tip) / 2.0 * f.span;
        assert!((area - 0.002675).abs() < 1e-9, "{area}");
        assert_eq!((f.root, f.span, f.position), (0.08, 0.04, 1.0));
        // The polygon's centroid x, and the trapezoid's from the plane-figure formula.
        let pts = [(0.0, 0.0), (0.025, 0.03), (0.105, 0.04), (0.08, 0.0)];
        let (mut a2, mut m6) = (0.0, 0.0);
        for k in 0..4 {
            let ((x0, y0), (x1, y1)) = (pts[k], pts[(k + 1) % 4]);
            a2 += x0 * y1 - x1 * y0;
            m6 += (x0 + x1) * (x0 * y1 - x1 * y0);
        }
        let xc = m6 / (3.0 * a2);
        let (r, t, sw) = (f.root, f.tip, f.sweep);
        let trapezoid = (sw * (r + 2.0 * t) + r * r + r * t + t * t) / (3.0 * (r + t));
        assert!((trapezoid - xc).abs() < 1e-12, "{trapezoid} {xc}");
    }
}
