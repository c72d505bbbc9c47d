//! Walking an OpenRocket rocket tree into a flat design: body parts with absolute positions from the nose tip,
//! fin sets, lugs and buttons, motor mounts, recovery devices, and mass elements with OpenRocket's overrides.

use roxmltree::Node;

use super::shapes::{self, MassElem, Shape};
use super::xml::{child, density, flag, fore_end, is_auto, name, num, placement, text};

/// An airframe part on the axis.
#[derive(Debug, Clone)]
pub(crate) struct Part {
    /// The stage it belongs to (0: the top stage).
    pub stage: usize,
    pub kind: &'static str,
    pub name: String,
    pub top: f64,
    pub len: f64,
    pub fore_r: Option<f64>,
    pub aft_r: Option<f64>,
    pub shape: Option<Shape>,
    pub shape_name: String,
    pub thickness: f64,
    pub density: f64,
    pub filled: bool,
    /// OpenRocket's surface finish (`normal`, `smooth`, `rough`, ...).
    pub finish: String,
    /// Aft and fore shoulders: (length, radius, thickness).
    pub aft_shoulder: Option<(f64, f64, f64)>,
    pub fore_shoulder: Option<(f64, f64, f64)>,
    /// Whether each shoulder is closed by a cap (a disc of the shoulder's wall thickness at its end).
    pub aft_capped: bool,
    pub fore_capped: bool,
    /// OpenRocket's override CD (`<overridecd>`), when given.
    pub cd_override: Option<f64>,
}

/// A fin set as a trapezoid.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Fins {
    pub stage: usize,
    /// OpenRocket's fin cross-section (`square`, `rounded`, `airfoil`).
    pub profile: String,
    pub finish: String,
    pub name: String,
    pub count: u32,
    pub root: f64,
    pub tip: f64,
    pub span: f64,
    pub sweep: f64,
    pub cant_deg: f64,
    pub thickness: f64,
    pub position: f64,
    /// OpenRocket's override CD (`<overridecd>`), when given.
    pub cd_override: Option<f64>,
}

/// A tube fin set: `count` open tubes around the body.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TubeFins {
    pub stage: usize,
    pub name: String,
    pub count: u32,
    pub length: f64,
    pub outer_r: f64,
    pub thickness: f64,
    pub position: f64,
    pub cd_override: Option<f64>,
}

/// A parachute or streamer.
#[derive(Debug, Clone)]
pub(crate) struct Recovery {
    pub stage: usize,
    pub name: String,
    pub cd: Option<f64>,
    pub area: f64,
    pub event: String,
    pub altitude: f64,
    pub delay: f64,
    pub streamer: bool,
    /// Per motor configuration (`<deploymentconfiguration configid>`): (configuration, event, altitude, delay).
    pub configs: Vec<(String, String, f64, f64)>,
}

impl Recovery {
    /// The deployment (event, altitude, delay) in configuration `cfg`: its own entry, else the default.
    pub(crate) fn deployment(&self, cfg: Option<&str>) -> (String, f64, f64) {
        self.configs
            .iter()
            .find(|c| Some(c.0.as_str()) == cfg)
            .map(|c| (c.1.clone(), c.2, c.3))
            .unwrap_or_else(|| (self.event.clone(), self.altitude, self.delay))
    }
}

/// A motor named in a mount.
#[derive(Debug, Clone)]
pub(crate) struct Motor {
    pub designation: String,
    pub manufacturer: String,
    pub diameter: f64,
    pub length: f64,
    pub delay: Option<f64>,
    /// Nozzle exit from the nose tip: the mount's aft end plus its overhang.
    pub aft: f64,
    pub configid: Option<String>,
    pub stage: usize,
    /// The ignition (`<ignitionconfiguration>` of its configuration, else the mount's): event and delay.
    pub ignition_event: String,
    pub ignition_delay: f64,
    /// The mount's cluster: its motor count, and the root-mean-square distance of the motors' axes from the
    /// rocket's (OpenRocket's cluster points, the closest a tube diameter times the cluster scale apart).
    pub cluster_count: u32,
    pub cluster_radius: f64,
    pub cluster_name: String,
    /// An identifier of the mount, to tell several mounts apart.
    pub mount: usize,
    pub digest: Option<String>,
}

/// A separation event: the default (event, delay) and the per-configuration ones (configuration, event, delay).
pub(crate) type Separation = ((String, f64), Vec<(String, String, f64)>);

/// Everything read from the rocket tree.
#[derive(Debug, Default)]
pub(crate) struct Design {
    pub parts: Vec<Part>,
    pub fins: Vec<Fins>,
    pub tube_fins: Vec<TubeFins>,
    pub lugs: Vec<(f64, f64)>,
    pub buttons: Vec<f64>,
    /// Each launch lug's (stage, outer radius, inner radius, length), m, for the drag build-up.
    pub lug_sizes: Vec<(usize, f64, f64, f64)>,
    /// Each rail button's (outer diameter, height), m, when the file gives them.
    pub button_sizes: Vec<(f64, f64)>,
    pub motors: Vec<Motor>,
    pub recovery: Vec<Recovery>,
    pub mass: Vec<MassElem>,
    /// The stage of each element of `mass`.
    pub mass_stage: Vec<usize>,
    pub stages: usize,
    /// Each stage's name and its fore end from the nose tip.
    pub stage_names: Vec<String>,
    pub stage_tops: Vec<f64>,
    /// Each stage's separation: its default (event, delay) and its per-configuration ones (configuration,
    /// event, delay).
    pub separations: Vec<Separation>,
    /// Pod sets and parallel stages, each its own design.
    pub pods: Vec<super::pods::Pod>,
    /// The stage whose components are being read.
    pub(crate) current_stage: usize,
    pub(crate) mounts: usize,
    pub notes: Vec<String>,
}

impl Design {
    /// The mass elements of stage `k`.
    pub(crate) fn stage_mass(&self, k: usize) -> Vec<MassElem> {
        self.mass
            .iter()
            .zip(&self.mass_stage)
            .filter(|(_, &s)| s == k)
            .map(|(e, _)| *e)
            .collect()
    }
}

pub(crate) struct Inner<'a, 'i> {
    node: Node<'a, 'i>,
    part: usize,
    stage: usize,
}

/// Reads the `<rocket>` element.
pub(crate) fn read(rocket: Node) -> Design {
    let mut d = Design::default();
    let mut inner = Vec::new();
    let mut x = 0.0;
    let stage_nodes: Vec<Node> = elements(rocket)
        .filter(|s| s.tag_name().name() == "stage")
        .collect();
    for (k, stage) in stage_nodes.iter().enumerate() {
        d.stages += 1;
        d.stage_names.push(name(*stage));
        d.stage_tops.push(x);
        d.separations.push(separation_of(*stage));
        x = read_body_parts(&mut d, *stage, k, x, &mut inner);
    }
    read_inner(&mut d, inner);
    super::overrides::apply_stage_overrides(&mut d, &stage_nodes, x);
    d
}

/// A stage's or parallel stage's separation: its default (event, delay) and its per-configuration ones
/// (configuration, event, delay).
pub(crate) fn separation_of(stage: Node) -> Separation {
    let configs = stage
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == "separationconfiguration")
        .filter_map(|c| {
            Some((
                c.attribute("configid")?.to_string(),
                text(c, "separationevent")
                    .unwrap_or("ejection")
                    .to_ascii_lowercase(),
                num(c, "separationdelay").unwrap_or(0.0),
            ))
        })
        .collect();
    (
        (
            text(stage, "separationevent")
                .unwrap_or("ejection")
                .to_ascii_lowercase(),
            num(stage, "separationdelay").unwrap_or(0.0),
        ),
        configs,
    )
}

/// Reads the body parts of `container` (a stage, a pod set) in sequence from `x` as stage `k`, noting the
/// components that are not body parts; returns the aft end, and adds each part's node to `inner`.
pub(crate) fn read_body_parts<'a, 'i>(
    d: &mut Design,
    container: Node<'a, 'i>,
    k: usize,
    mut x: f64,
    inner: &mut Vec<Inner<'a, 'i>>,
) -> f64 {
    for c in elements(container) {
        let tag = c.tag_name().name();
        if !matches!(tag, "nosecone" | "bodytube" | "transition") {
            d.notes.push(format!(
                "stage component <{tag}> \"{}\" is not read",
                name(c)
            ));
            continue;
        }
        let len = num(c, "length").unwrap_or(0.0);
        let (method, off) = placement(c, "after");
        let top = fore_end(&method, off, len, 0.0, 0.0, x);
        let mut part = read_part(c, tag, top, len);
        part.stage = k;
        x = top + len;
        d.parts.push(part);
        inner.push(Inner {
            node: c,
            part: d.parts.len() - 1,
            stage: k,
        });
    }
    x
}

/// Resolves the parts' `auto` radii, then reads what each part holds (fins, inner tubes and their motors,
/// recovery, masses) with OpenRocket's mass overrides.
pub(crate) fn read_inner(d: &mut Design, inner: Vec<Inner>) {
    resolve_radii(&mut d.parts);
    for i in inner {
        d.current_stage = i.stage;
        let p = d.parts[i.part].clone();
        let own = part_mass(&p);
        let inner_r = p.aft_r.unwrap_or(0.0).max(p.fore_r.unwrap_or(0.0)) - p.thickness;
        let kids = read_children(
            d,
            i.node,
            p.top,
            p.len,
            inner_r.max(0.0),
            p.aft_r.unwrap_or(0.0),
        );
        super::mounts::mount(d, i.node, p.top, p.len);
        let elems = super::overrides::apply_overrides(
            i.node,
            p.top,
            own,
            kids,
            p.aft_r.unwrap_or(0.0),
            p.len,
        );
        d.mass_stage
            .extend(std::iter::repeat_n(i.stage, elems.len()));
        d.mass.extend(elems);
    }
}

pub(crate) fn elements<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    child(n, "subcomponents")
        .into_iter()
        .flat_map(|s| s.children().filter(|c| c.is_element()))
}

fn shoulder(c: Node, prefix: &str) -> Option<(f64, f64, f64)> {
    let l = num(c, &format!("{prefix}shoulderlength")).unwrap_or(0.0);
    let r = num(c, &format!("{prefix}shoulderradius")).unwrap_or(0.0);
    let t = num(c, &format!("{prefix}shoulderthickness")).unwrap_or(0.0);
    (l > 0.0 && r > 0.0).then_some((l, r, t))
}

fn read_part(c: Node, tag: &str, top: f64, len: f64) -> Part {
    let (fore_r, aft_r) = match tag {
        "nosecone" => (Some(0.0), num(c, "aftradius")),
        "bodytube" => (num(c, "radius"), num(c, "radius")),
        _ => (num(c, "foreradius"), num(c, "aftradius")),
    };
    let shape_name = text(c, "shape").unwrap_or("conical").to_string();
    let param = num(c, "shapeparameter").unwrap_or(if shape_name == "ogive" { 1.0 } else { 0.0 });
    Part {
        stage: 0,
        kind: match tag {
            "nosecone" => "nose",
            "bodytube" => "tube",
            _ => "transition",
        },
        name: name(c),
        top,
        len,
        fore_r,
        aft_r,
        shape: (tag != "bodytube")
            .then(|| Shape::from_ork(&shape_name, param))
            .flatten(),
        shape_name,
        thickness: num(c, "thickness").unwrap_or(0.0),
        density: density(c, "material").unwrap_or(0.0),
        // `<filled>true</filled>`, or `<thickness>filled</thickness>` (OpenRocket 23.09 and later).
        filled: flag(c, "filled") || text(c, "thickness") == Some("filled"),
        finish: text(c, "finish").unwrap_or("normal").to_string(),
        aft_shoulder: shoulder(c, "aft"),
        fore_shoulder: shoulder(c, "fore"),
        aft_capped: flag(c, "aftshouldercapped"),
        fore_capped: flag(c, "foreshouldercapped"),
        cd_override: num(c, "overridecd"),
    }
}

/// OpenRocket's `auto` radii: a body tube or transition end takes the neighbouring part's radius (the
/// previous part's aft radius first, else the next part's fore radius).
fn resolve_radii(parts: &mut [Part]) {
    for _ in 0..3 {
        for i in 0..parts.len() {
            if parts[i].kind == "tube" && parts[i].fore_r.is_none() {
                let r = i
                    .checked_sub(1)
                    .and_then(|j| parts[j].aft_r)
                    .or_else(|| parts.get(i + 1).and_then(|p| p.fore_r));
                parts[i].fore_r = r;
                parts[i].aft_r = r;
            }
            if parts[i].fore_r.is_none() {
                parts[i].fore_r = i.checked_sub(1).and_then(|j| parts[j].aft_r);
            }
            if parts[i].aft_r.is_none() {
                parts[i].aft_r = parts.get(i + 1).and_then(|p| p.fore_r);
            }
        }
    }
}

/// Structure mass of a body part from its material: a tube's wall, or for noses and transitions the solid
/// between the profile and the inner surface a wall thickness inside it (`shapes::shell`), plus its shoulders as
/// tubes.
fn part_mass(p: &Part) -> Vec<MassElem> {
    let (rf, ra) = (p.fore_r.unwrap_or(0.0), p.aft_r.unwrap_or(0.0));
    let mut v = Vec::new();
    match p.kind {
        "tube" => v.push(shapes::tube(
            p.density,
            ra,
            if p.filled { 0.0 } else { ra - p.thickness },
            p.len,
            p.top,
        )),
        _ => {
            let (len, shape) = (p.len, p.shape.unwrap_or(Shape::Conical));
            let profile = |x: f64| {
                if p.kind == "nose" {
                    shape.radius(x, len, ra)
                } else if rf <= ra {
                    rf + shape.radius(x, len, ra - rf)
                } else {
                    ra + shape.radius(len - x, len, rf - ra)
                }
            };
            // A filled nose or transition is the solid of revolution of its profile.
            v.push(if p.filled {
                shapes::solid_of_revolution(p.density, len, p.top, profile)
            } else {
                shapes::shell(p.density, p.thickness, len, p.top, profile)
            });
        }
    }
    // A shoulder's cap: a disc of its wall thickness closing its far end (OpenRocket's "capped" shoulder).
    if let Some((l, r, t)) = p.aft_shoulder {
        v.push(shapes::tube(p.density, r, r - t, l, p.top + p.len));
        if p.aft_capped {
            v.push(shapes::tube(
                p.density,
                r - t,
                0.0,
                t,
                p.top + p.len + l - t,
            ));
        }
    }
    if let Some((l, r, t)) = p.fore_shoulder {
        v.push(shapes::tube(p.density, r, r - t, l, p.top - l));
        if p.fore_capped {
            v.push(shapes::tube(p.density, r - t, 0.0, t, p.top - l));
        }
    }
    v
}

/// The inner components of a parent whose fore end is at `top`, of length `len`, inner radius `inner_r` and
/// outer radius `outer_r`; returns their mass elements.
fn read_children(
    d: &mut Design,
    parent: Node,
    top: f64,
    len: f64,
    inner_r: f64,
    outer_r: f64,
) -> Vec<MassElem> {
    let mut out = Vec::new();
    let mut prev_aft = top;
    let tube_r = elements(parent)
        .filter(|c| c.tag_name().name() == "innertube")
        .find_map(|c| num(c, "outerradius"))
        .unwrap_or(0.0);
    for c in elements(parent) {
        let tag = c.tag_name().name();
        let nm = name(c);
        let rho = density(c, "material").unwrap_or(0.0);
        let clen = match tag {
            "trapezoidfinset" | "ellipticalfinset" => num(c, "rootchord").unwrap_or(0.0),
            "freeformfinset" => super::fins::free_points(c)
                .iter()
                .map(|p| p.0)
                .fold(0.0, f64::max),
            "masscomponent" | "parachute" | "streamer" | "shockcord" => {
                num(c, "packedlength").unwrap_or(0.0)
            }
            "podset" | "parallelstage" => super::pods::pod_length(c),
            _ => num(c, "length").unwrap_or(0.0),
        };
        let (method, off) = placement(c, "top");
        let ctop = fore_end(&method, off, clen, top, len, prev_aft);
        prev_aft = ctop + clen;
        let outer = if is_auto(c, "outerradius") {
            inner_r
        } else {
            num(c, "outerradius").unwrap_or(inner_r)
        };
        let packed_r = num(c, "packedradius").unwrap_or(inner_r);
        let (own, kids): (Vec<MassElem>, Vec<MassElem>) = match tag {
            "innertube" | "tubecoupler" | "engineblock" => {
                let ri = outer - num(c, "thickness").unwrap_or(0.0);
                let kids = read_children(d, c, ctop, clen, ri.max(0.0), outer);
                super::mounts::mount(d, c, ctop, clen);
                (vec![shapes::tube(rho, outer, ri, clen, ctop)], kids)
            }
            "centeringring" | "bulkhead" => {
                let ri = if tag == "bulkhead" {
                    0.0
                } else if is_auto(c, "innerradius") {
                    tube_r
                } else {
                    num(c, "innerradius").unwrap_or(0.0)
                };
                (vec![shapes::tube(rho, outer, ri, clen, ctop)], Vec::new())
            }
            "launchlug" => {
                let r = num(c, "radius").unwrap_or(0.0);
                d.lugs.push((ctop, ctop + clen));
                d.lug_sizes.push((
                    d.current_stage,
                    r,
                    (r - num(c, "thickness").unwrap_or(0.0)).max(0.0),
                    clen,
                ));
                (
                    vec![shapes::tube(
                        rho,
                        r,
                        r - num(c, "thickness").unwrap_or(0.0),
                        clen,
                        ctop,
                    )],
                    Vec::new(),
                )
            }
            "railbutton" => {
                // One component may stand for several buttons along the tube (OpenRocket 22.02 and later):
                // instancecount of them, instanceseparation apart, the first at the component's position.
                let count = num(c, "instancecount")
                    .map(|n| n.round().max(1.0) as usize)
                    .unwrap_or(1);
                let step = num(c, "instanceseparation").unwrap_or(0.0);
                for k in 1..count {
                    d.buttons.push(ctop + k as f64 * step);
                }
                d.buttons.push(ctop);
                if let (Some(od), Some(h)) = (num(c, "outerdiameter"), num(c, "height")) {
                    d.button_sizes.push((od, h));
                }
                (Vec::new(), Vec::new())
            }
            "podset" | "parallelstage" => {
                super::pods::read_pod(d, c, ctop, outer_r);
                (Vec::new(), Vec::new())
            }
            "tubefinset" => (
                vec![super::fins::tube_fin_set(
                    d, c, &nm, ctop, clen, outer_r, rho,
                )],
                Vec::new(),
            ),
            "masscomponent" => (
                vec![shapes::solid(
                    num(c, "mass").unwrap_or(0.0),
                    packed_r,
                    clen,
                    ctop,
                )],
                Vec::new(),
            ),
            "parachute" | "streamer" => {
                let streamer = tag == "streamer";
                let area = if streamer {
                    num(c, "striplength").unwrap_or(0.0) * num(c, "stripwidth").unwrap_or(0.0)
                } else {
                    std::f64::consts::PI / 4.0 * num(c, "diameter").unwrap_or(0.0).powi(2)
                };
                // OpenRocket: canopy mass = area x surface density, plus lines = count x length x line density.
                let lines = num(c, "linecount").unwrap_or(0.0)
                    * num(c, "linelength").unwrap_or(0.0)
                    * density(c, "linematerial").unwrap_or(0.0);
                let configs = c
                    .children()
                    .filter(|k| k.is_element() && k.tag_name().name() == "deploymentconfiguration")
                    .filter_map(|k| {
                        Some((
                            k.attribute("configid")?.to_string(),
                            text(k, "deployevent")
                                .unwrap_or("ejection")
                                .to_ascii_lowercase(),
                            num(k, "deployaltitude").unwrap_or(0.0),
                            num(k, "deploydelay").unwrap_or(0.0),
                        ))
                    })
                    .collect();
                d.recovery.push(Recovery {
                    stage: d.current_stage,
                    configs,
                    name: nm.clone(),
                    cd: num(c, "cd"),
                    area,
                    event: text(c, "deployevent")
                        .unwrap_or("ejection")
                        .to_ascii_lowercase(),
                    altitude: num(c, "deployaltitude").unwrap_or(0.0),
                    delay: num(c, "deploydelay").unwrap_or(0.0),
                    streamer,
                });
                (
                    vec![shapes::solid(area * rho + lines, packed_r, clen, ctop)],
                    Vec::new(),
                )
            }
            "shockcord" => (
                vec![shapes::solid(
                    num(c, "cordlength").unwrap_or(0.0) * rho,
                    packed_r,
                    clen,
                    ctop,
                )],
                Vec::new(),
            ),
            "trapezoidfinset" | "ellipticalfinset" | "freeformfinset" => {
                let mut f = super::fins::fin_set(d, c, tag, ctop);
                f.stage = d.current_stage;
                // Fin mass: planform area x thickness x density per fin; centroid of the trapezoid (its
                // chordwise and spanwise centroid, standard plane-figure formulas).
                let area = (f.root + f.tip) / 2.0 * f.span;
                let m = rho * area * f.thickness * f.count as f64;
                let xc = if f.root + f.tip > 0.0 {
                    (f.sweep * (f.root + 2.0 * f.tip)
                        + f.root * f.root
                        + f.root * f.tip
                        + f.tip * f.tip)
                        / (3.0 * (f.root + f.tip))
                } else {
                    0.0
                };
                let yc = if f.root + f.tip > 0.0 {
                    f.span * (f.root + 2.0 * f.tip) / (3.0 * (f.root + f.tip))
                } else {
                    0.0
                };
                let rc = outer_r + yc;
                d.fins.push(f.clone());
                let mut elems = vec![MassElem {
                    m,
                    x: ctop + xc,
                    ka2: rc * rc,
                    kt2: rc * rc / 2.0 + f.root * f.root / 12.0,
                }];
                // The fin tabs (a rectangle of the tab's height and length below each root, through the body
                // tube), at the middle of the root plus OpenRocket's tab position.
                let (tab_h, tab_l) = (
                    num(c, "tabheight").unwrap_or(0.0),
                    num(c, "tablength").unwrap_or(0.0),
                );
                if tab_h > 0.0 && tab_l > 0.0 {
                    let r_tab = (outer_r - tab_h / 2.0).max(0.0);
                    elems.push(MassElem {
                        m: rho * tab_h * tab_l * f.thickness * f.count as f64,
                        x: ctop + f.root / 2.0 + num(c, "tabposition").unwrap_or(0.0),
                        ka2: r_tab * r_tab,
                        kt2: r_tab * r_tab / 2.0 + tab_l * tab_l / 12.0,
                    });
                }
                (elems, Vec::new())
            }
            _ => {
                d.notes.push(format!("component <{tag}> \"{nm}\" is not read (only an override mass, if any, is kept)"));
                (Vec::new(), Vec::new())
            }
        };
        out.extend(super::overrides::apply_overrides(
            c,
            ctop,
            own,
            kids,
            outer.max(packed_r),
            clen,
        ));
    }
    out
}
