//! Nose-cone and transition profiles of OpenRocket's shapes, and the mass properties of shells and solids of
//! revolution and cylinders used to estimate structure masses and inertias.

use std::f64::consts::PI;

/// An OpenRocket body-of-revolution shape with its shape parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Shape {
    Conical,
    /// Parameter 1 = tangent ogive, 0 = cone, between: secant ogive.
    Ogive(f64),
    Ellipsoid,
    /// Parameter = the exponent n of r = R (x/L)^n.
    Power(f64),
    /// Parameter K of the parabolic series.
    Parabolic(f64),
    /// Parameter C of the Haack series (0 = von Karman, 1/3 = LV-Haack).
    Haack(f64),
}

impl Shape {
    /// The shape named in an .ork file; `None` for a name not known.
    pub(crate) fn from_ork(name: &str, param: f64) -> Option<Shape> {
        Some(match name.to_ascii_lowercase().as_str() {
            "conical" => Shape::Conical,
            "ogive" => Shape::Ogive(param),
            "ellipsoid" => Shape::Ellipsoid,
            "power" => Shape::Power(param),
            "parabolic" => Shape::Parabolic(param),
            "haack" => Shape::Haack(param),
            _ => return None,
        })
    }

    /// Radius at distance `x` from the small end of a nose of length `l` and base radius `r`.
    /// Formulas: OpenRocket technical documentation (Niskanen 2013), section 3.2.1, and G. A. Crowell,
    /// "The Descriptive Geometry of Nose Cones" (1996).
    pub(crate) fn radius(self, x: f64, l: f64, r: f64) -> f64 {
        let u = (x / l).clamp(0.0, 1.0);
        match self {
            Shape::Conical => r * u,
            Shape::Ogive(p) => match ogive_radius(p, l, r) {
                None => r * u,
                Some(rho) => {
                    // Circle of radius rho through the tip, its centre l/p ahead of the tip along the axis.
                    let lc = l / p.clamp(1e-3, 1.0);
                    let y0 = (rho * rho - lc * lc).max(0.0).sqrt();
                    ((rho * rho - (lc - x).powi(2)).max(0.0).sqrt() - y0).clamp(0.0, r)
                }
            },
            Shape::Ellipsoid => r * (1.0 - (1.0 - u).powi(2)).max(0.0).sqrt(),
            Shape::Power(n) => r * u.powf(n.max(1e-6)),
            Shape::Parabolic(k) => r * (2.0 * u - k * u * u) / (2.0 - k),
            Shape::Haack(c) => {
                let th = (1.0 - 2.0 * u).clamp(-1.0, 1.0).acos();
                r / PI.sqrt()
                    * (th - (2.0 * th).sin() / 2.0 + c * th.sin().powi(3))
                        .max(0.0)
                        .sqrt()
            }
        }
    }
}

/// Radius of the ogive's arc for OpenRocket's ogive shape parameter `p` (1 = tangent, towards 0 = cone), nose
/// length `l` and base radius `r`; `None` for a cone (p near 0). OpenRocket technical documentation, eq. 3.60
/// generalised: rho = sqrt((L^2 + R^2) ((2 - p)^2 L^2 + p^2 R^2) / (4 p^2 R^2)); p = 1 gives the tangent
/// ogive's (L^2 + R^2) / (2 R).
pub(crate) fn ogive_radius(p: f64, l: f64, r: f64) -> Option<f64> {
    if p <= 1e-3 || r <= 0.0 {
        return None;
    }
    let p = p.min(1.0);
    Some(
        ((l * l + r * r) * ((2.0 - p).powi(2) * l * l + p * p * r * r) / (4.0 * p * p * r * r))
            .sqrt(),
    )
}

/// Mass properties of one element: mass, axial centre, and squared radii of gyration (axial, and transverse
/// about its own centre) so that I_axial = m ka2 and I_transverse = m kt2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MassElem {
    pub m: f64,
    pub x: f64,
    pub ka2: f64,
    pub kt2: f64,
}

/// A hollow cylinder (outer radius `ro`, inner `ri`, length `len`, fore end at `top`) of density `rho`.
/// Mass and inertias of a thick-walled tube: I_axial = m (ro^2 + ri^2) / 2,
/// I_transverse = m ((ro^2 + ri^2) / 4 + len^2 / 12) (standard rigid-body tables, e.g. Meriam & Kraige).
pub(crate) fn tube(rho: f64, ro: f64, ri: f64, len: f64, top: f64) -> MassElem {
    let ri = ri.clamp(0.0, ro.max(0.0));
    let m = rho * PI * (ro * ro - ri * ri) * len.max(0.0);
    MassElem {
        m,
        x: top + len / 2.0,
        ka2: (ro * ro + ri * ri) / 2.0,
        kt2: (ro * ro + ri * ri) / 4.0 + len * len / 12.0,
    }
}

/// A solid cylinder of mass `m` (a packed mass component, parachute, cord), fore end at `top`.
pub(crate) fn solid(m: f64, r: f64, len: f64, top: f64) -> MassElem {
    MassElem {
        m,
        x: top + len / 2.0,
        ka2: r * r / 2.0,
        kt2: r * r / 4.0 + len * len / 12.0,
    }
}

/// A solid of revolution of density `rho` whose radius along its length `len` (fore end at `top`) is
/// `profile(x)` (a filled nose cone): mass = rho ∫ pi r^2 dx, by the midpoint rule over 200 slices, each a thin
/// disc (I_axial = m r^2 / 2, I_transverse = m r^2 / 4 about its centre).
pub(crate) fn solid_of_revolution(
    rho: f64,
    len: f64,
    top: f64,
    profile: impl Fn(f64) -> f64,
) -> MassElem {
    const N: usize = 200;
    let dx = len.max(0.0) / N as f64;
    let (mut m, mut mx, mut mr2, mut mx2) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..N {
        let xm = (i as f64 + 0.5) * dx;
        let r = profile(xm);
        let dm = rho * PI * r * r * dx;
        m += dm;
        mx += dm * xm;
        mr2 += dm * r * r;
        mx2 += dm * xm * xm;
    }
    if m <= 0.0 {
        return MassElem {
            m: 0.0,
            x: top + len / 2.0,
            ka2: 0.0,
            kt2: 0.0,
        };
    }
    let xc = mx / m;
    MassElem {
        m,
        x: top + xc,
        ka2: mr2 / (2.0 * m),
        kt2: mr2 / (4.0 * m) + (mx2 / m - xc * xc).max(0.0),
    }
}

/// A shell of revolution of wall `t` (measured normal to the surface) and density `rho` whose outer radius along
/// its length `len` (fore end at `top`) is `profile(x)`, integrated with the midpoint rule over 200 slices. Each
/// slice is an annulus from the outer radius r in to r - t ds/dx (the wall's radial extent where the surface
/// slopes at ds/dx), solid where that would be below the axis (near a tip), so the volume is pi (r^2 - r_i^2) dx
/// rather than the thin shell's 2 pi r t ds, which counts the wall twice where it is thick against the radius
/// (about 13% too much for a 2 mm wall on a 29 mm nose). An annulus has I_axial = m (r^2 + r_i^2) / 2 and
/// I_transverse = m (r^2 + r_i^2) / 4 about its centre (Meriam & Kraige app. B).
pub(crate) fn shell(
    rho: f64,
    t: f64,
    len: f64,
    top: f64,
    profile: impl Fn(f64) -> f64,
) -> MassElem {
    const N: usize = 200;
    if len <= 0.0 {
        return MassElem {
            m: 0.0,
            x: top,
            ka2: 0.0,
            kt2: 0.0,
        };
    }
    let dx = len / N as f64;
    let (mut m, mut mx, mut mk2, mut mx2) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..N {
        let (x0, x1) = (i as f64 * dx, (i + 1) as f64 * dx);
        let (r0, r1) = (profile(x0), profile(x1));
        let ro = (r0 + r1) / 2.0;
        let ds = (dx * dx + (r1 - r0).powi(2)).sqrt();
        let ri = (ro - t * ds / dx).max(0.0);
        let dm = rho * PI * (ro * ro - ri * ri) * dx;
        let xm = (x0 + x1) / 2.0;
        m += dm;
        mx += dm * xm;
        mk2 += dm * (ro * ro + ri * ri);
        mx2 += dm * xm * xm;
    }
    if m <= 0.0 {
        return MassElem {
            m: 0.0,
            x: top + len / 2.0,
            ka2: 0.0,
            kt2: 0.0,
        };
    }
    let xc = mx / m;
    MassElem {
        m,
        x: top + xc,
        ka2: mk2 / (2.0 * m),
        kt2: mk2 / (4.0 * m) + (mx2 / m - xc * xc).max(0.0),
    }
}

/// Total mass and centre of a set of elements (mass-weighted mean of the centres).
pub(crate) fn combine(elems: &[MassElem]) -> (f64, f64) {
    let m: f64 = elems.iter().map(|e| e.m).sum();
    if m <= 0.0 {
        return (0.0, elems.first().map_or(0.0, |e| e.x));
    }
    (m, elems.iter().map(|e| e.m * e.x).sum::<f64>() / m)
}

/// Axial and transverse inertias of a set of elements about their common centre of mass (parallel-axis
/// theorem for the transverse axis; all elements are taken on the rocket's axis).
pub(crate) fn inertias(elems: &[MassElem]) -> (f64, f64) {
    let (_, xc) = combine(elems);
    let ia = elems.iter().map(|e| e.m * e.ka2).sum();
    let it = elems
        .iter()
        .map(|e| e.m * (e.kt2 + (e.x - xc).powi(2)))
        .sum();
    (ia, it)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles_reach_the_base_radius() {
        for s in [
            Shape::Conical,
            Shape::Ogive(1.0),
            Shape::Ogive(0.5),
            Shape::Ellipsoid,
            Shape::Power(0.5),
            Shape::Parabolic(0.75),
            Shape::Haack(0.0),
            Shape::Haack(1.0 / 3.0),
        ] {
            assert!(s.radius(0.0, 0.3, 0.05).abs() < 1e-9, "{s:?} tip");
            assert!(
                (s.radius(0.3, 0.3, 0.05) - 0.05).abs() < 1e-6,
                "{s:?} base {}",
                s.radius(0.3, 0.3, 0.05)
            );
        }
    }

    #[test]
    fn tangent_ogive_radius() {
        // Tangent ogive: rho = (L^2 + R^2) / (2 R).
        let rho = ogive_radius(1.0, 0.3, 0.05).expect("ogive");
        assert!((rho - (0.09 + 0.0025) / 0.1).abs() < 1e-12);
    }

    /// A conical shell of wall t (normal to the surface) is the solid cone less the inner cone of the same half
    /// angle a, its apex t / sin a aft: V = pi / 3 (R^2 L - R_i^2 L_i), R_i = R - t / cos a, L_i = L - t / sin a,
    /// each cone's centroid 3/4 of its length from its apex. The thin shell (t times the lateral area
    /// pi R sqrt(R^2 + L^2)) is 2% above it here and far more for a thick wall.
    #[test]
    fn cone_shell_is_the_cone_less_its_inner_cone() {
        let (rr, l) = (0.05f64, 0.3f64);
        let a = (rr / l).atan();
        for t in [0.001, 0.004] {
            let e = shell(1000.0, t, l, 0.0, |x| rr * x / l);
            let (ri, li) = (rr - t / a.cos(), l - t / a.sin());
            let (vo, vi) = (PI / 3.0 * rr * rr * l, PI / 3.0 * ri * ri * li);
            let v = vo - vi;
            assert!(
                (e.m - 1000.0 * v).abs() < 1e-6 * e.m.max(1.0),
                "{t}: {} vs {}",
                e.m,
                1000.0 * v
            );
            let xc = (vo * 0.75 * l - vi * (t / a.sin() + 0.75 * li)) / v;
            assert!((e.x - xc).abs() < 1e-4, "{t}: {} vs {xc}", e.x);
            let thin = 1000.0 * t * PI * rr * (rr * rr + l * l).sqrt();
            assert!(thin > e.m * 1.01);
        }
    }

    #[test]
    fn tube_and_parallel_axis() {
        let a = tube(1000.0, 0.05, 0.04, 1.0, 0.0);
        assert!((a.m - 1000.0 * PI * (0.0025 - 0.0016)).abs() < 1e-9);
        let e = [
            MassElem {
                m: 1.0,
                x: 0.0,
                ka2: 0.0,
                kt2: 0.0,
            },
            MassElem {
                m: 1.0,
                x: 2.0,
                ka2: 0.0,
                kt2: 0.0,
            },
        ];
        assert_eq!(combine(&e), (2.0, 1.0));
        assert!((inertias(&e).1 - 2.0).abs() < 1e-12);
    }
}
