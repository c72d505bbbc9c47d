//! OpenRocket's mass overrides: a component's (`overridemass`, `overridecg`, with or without its subcomponents)
//! and a stage's.

use roxmltree::Node;

use super::design::Design;
use super::shapes::{self, MassElem};
use super::xml::{flag, num};

/// OpenRocket's mass overrides: `overridemass` replaces the component's own mass (or, with
/// `overridesubcomponents`, that of the component with everything inside it); `overridecg` places the centre
/// of mass at that distance from the component's fore end.
pub(crate) fn apply_overrides(
    c: Node,
    top: f64,
    own: Vec<MassElem>,
    kids: Vec<MassElem>,
    r: f64,
    len: f64,
) -> Vec<MassElem> {
    let om = num(c, "overridemass").filter(|m| *m >= 0.0);
    let ocg = num(c, "overridecg").map(|x| top + x);
    // "overridesubcomponents" before OpenRocket 22.02; "overridesubcomponentsmass" (and ...cg) since.
    let covers_subcomponents = flag(c, "overridesubcomponents")
        || flag(c, "overridesubcomponentsmass")
        || flag(c, "overridesubcomponentscg");
    if covers_subcomponents && (om.is_some() || ocg.is_some()) {
        let all: Vec<MassElem> = own.into_iter().chain(kids).collect();
        let (m, x) = shapes::combine(&all);
        let m_new = om.unwrap_or(m);
        let x_new = ocg.unwrap_or(x);
        let (ia, it) = shapes::inertias(&all);
        let (ka2, kt2) = if m > 0.0 {
            (ia / m, it / m)
        } else {
            (r * r, r * r / 2.0 + len * len / 12.0)
        };
        return vec![MassElem {
            m: m_new,
            x: x_new,
            ka2,
            kt2,
        }];
    }
    let mut own = own;
    let (m, x) = shapes::combine(&own);
    if let Some(m_new) = om {
        if m > 0.0 {
            own.iter_mut().for_each(|e| e.m *= m_new / m);
        } else {
            own = vec![shapes::solid(m_new, r, len, top)];
        }
    }
    if let Some(x_new) = ocg {
        own.iter_mut().for_each(|e| e.x += x_new - x);
    }
    own.into_iter().chain(kids).collect()
}

/// Stage-level overrides (a stage's mass and centre of mass with everything in it); `x` is the airframe's aft end.
pub(crate) fn apply_stage_overrides(d: &mut Design, stage_nodes: &[Node], x: f64) {
    for (k, stage) in stage_nodes.iter().enumerate() {
        if num(*stage, "overridemass").is_none() && num(*stage, "overridecg").is_none() {
            continue;
        }
        let elems = d.stage_mass(k);
        let top = d.stage_tops[k];
        let end = d.stage_tops.get(k + 1).copied().unwrap_or(x);
        let r = d
            .parts
            .iter()
            .filter(|p| p.stage == k)
            .filter_map(|p| p.aft_r)
            .fold(0.0, f64::max);
        // The stage's override covers its components (OpenRocket's stage overrides are always of the whole
        // stage).
        let stage_override = |c: Node| {
            let om = num(c, "overridemass").filter(|m| *m >= 0.0);
            let ocg = num(c, "overridecg").map(|v| top + v);
            (om, ocg)
        };
        let (om, ocg) = stage_override(*stage);
        let (m, xc) = shapes::combine(&elems);
        let (ia, it) = shapes::inertias(&elems);
        let (ka2, kt2) = if m > 0.0 {
            (ia / m, it / m)
        } else {
            (r * r, r * r / 2.0 + (end - top).powi(2) / 12.0)
        };
        let merged = MassElem {
            m: om.unwrap_or(m),
            x: ocg.unwrap_or(xc),
            ka2,
            kt2,
        };
        let keep: Vec<(MassElem, usize)> = d
            .mass
            .iter()
            .zip(&d.mass_stage)
            .filter(|(_, &s)| s != k)
            .map(|(e, &s)| (*e, s))
            .chain(std::iter::once((merged, k)))
            .collect();
        d.mass = keep.iter().map(|p| p.0).collect();
        d.mass_stage = keep.iter().map(|p| p.1).collect();
        d.notes.push(format!(
            "stage {:?}: its mass override ({} kg{}) replaces its components' masses",
            d.stage_names[k],
            super::emit::f(merged.m),
            if ocg.is_some() {
                ", with its centre of mass"
            } else {
                ""
            }
        ));
    }
}
