//! Airframe geometry: the components along the axis and the body profile they make.
//!
//! Positions are metres from the nose tip, positive toward the tail.

mod fins;
mod nose;
mod tube_fins;
mod validate;

pub use fins::TrapezoidalFin;
pub use nose::NoseShape;
pub use tube_fins::TubeFinSet;
pub use validate::{MAX_CANT_RAD, MAX_FIN_COUNT};

use crate::error::AeroError;
use crate::quadrature::simpson;
use std::f64::consts::PI;

/// Simpson intervals per body segment for the profile integrals.
const SEGMENT_INTERVALS: usize = 400;

/// One part of the airframe, located from the nose tip (x positive toward the tail).
#[derive(Debug, Clone, PartialEq)]
pub enum Component {
    /// Nose cone; `position_m` is the tip.
    Nose {
        /// Profile.
        shape: NoseShape,
        /// Axial length, m.
        length_m: f64,
        /// Diameter at the base, m.
        base_diameter_m: f64,
        /// Axial position of the tip, m.
        position_m: f64,
    },
    /// Cylindrical body tube; `position_m` is its fore end.
    BodyTube {
        /// Axial length, m.
        length_m: f64,
        /// Outer diameter, m.
        diameter_m: f64,
        /// Axial position of the fore end, m.
        position_m: f64,
    },
    /// Conical shoulder (growing) or boattail (shrinking); `position_m` is its fore end.
    Transition {
        /// Axial length, m.
        length_m: f64,
        /// Diameter at the fore end, m.
        fore_diameter_m: f64,
        /// Diameter at the aft end, m.
        aft_diameter_m: f64,
        /// Axial position of the fore end, m.
        position_m: f64,
    },
    /// A set of identical trapezoidal fins equally spaced around the body.
    Fins {
        /// Number of fins in the set.
        count: u32,
        /// Root chord, m.
        root_chord_m: f64,
        /// Tip chord (parallel to the body), m.
        tip_chord_m: f64,
        /// Span from root to tip, m.
        span_m: f64,
        /// Axial distance from the root leading edge to the tip leading edge, m.
        sweep_length_m: f64,
        /// Cant angle of each fin, rad; positive gives positive roll about the body x axis.
        cant_rad: f64,
        /// Fin thickness, m.
        thickness_m: f64,
        /// Body diameter at the fins, m.
        body_diameter_m: f64,
        /// Axial position of the root leading edge, m.
        position_m: f64,
    },
    /// A set of identical tube fins (open tubes parallel to the axis) equally spaced around the body.
    TubeFins {
        /// Number of tubes.
        count: u32,
        /// Tube length, m.
        length_m: f64,
        /// Outer and inner diameter of a tube, m.
        outer_diameter_m: f64,
        inner_diameter_m: f64,
        /// Body diameter at the tubes, m.
        body_diameter_m: f64,
        /// Axial position of the tubes' leading edge, m.
        position_m: f64,
    },
}

impl Component {
    /// True for nose cones, body tubes and transitions (the parts of the body of revolution).
    pub fn is_body(&self) -> bool {
        !matches!(self, Component::Fins { .. } | Component::TubeFins { .. })
    }

    /// The number of fins of a fin set (0 for other components).
    pub fn fin_count(&self) -> u32 {
        match *self {
            Component::Fins { count, .. } => count,
            _ => 0,
        }
    }

    /// The tube fin set, for tube fins.
    pub fn tube_fins(&self) -> Option<TubeFinSet> {
        match *self {
            Component::TubeFins {
                count,
                length_m,
                outer_diameter_m,
                inner_diameter_m,
                body_diameter_m,
                position_m,
            } => Some(TubeFinSet {
                count,
                length_m,
                outer_radius_m: outer_diameter_m / 2.0,
                inner_radius_m: inner_diameter_m / 2.0,
                body_radius_m: body_diameter_m / 2.0,
                position_m,
            }),
            _ => None,
        }
    }

    /// Axial extent (fore, aft) of a body component; `None` for fins.
    pub fn body_extent(&self) -> Option<(f64, f64)> {
        match *self {
            Component::Nose {
                length_m,
                position_m,
                ..
            }
            | Component::BodyTube {
                length_m,
                position_m,
                ..
            }
            | Component::Transition {
                length_m,
                position_m,
                ..
            } => Some((position_m, position_m + length_m)),
            Component::Fins { .. } | Component::TubeFins { .. } => None,
        }
    }

    /// Outer radius of a body component at `x_m` (from the nose tip), `None` outside it or for fins.
    pub fn radius_at(&self, x_m: f64) -> Option<f64> {
        let (a, b) = self.body_extent()?;
        if !(x_m >= a && x_m <= b) {
            return None;
        }
        Some(self.profile(x_m))
    }

    /// Profile radius without the range check (x inside the component).
    fn profile(&self, x_m: f64) -> f64 {
        match *self {
            Component::Nose {
                shape,
                length_m,
                base_diameter_m,
                position_m,
            } => shape.radius(x_m - position_m, length_m, base_diameter_m / 2.0),
            Component::BodyTube { diameter_m, .. } => diameter_m / 2.0,
            Component::Transition {
                length_m,
                fore_diameter_m,
                aft_diameter_m,
                position_m,
            } => {
                let t = ((x_m - position_m) / length_m).clamp(0.0, 1.0);
                0.5 * (fore_diameter_m + t * (aft_diameter_m - fore_diameter_m))
            }
            Component::Fins { .. } | Component::TubeFins { .. } => 0.0,
        }
    }

    /// Volume of a body component, int pi r^2 dx over its own profile (m^3); 0 for fins.
    pub fn volume(&self) -> f64 {
        match *self {
            Component::Nose {
                shape,
                length_m,
                base_diameter_m,
                ..
            } => {
                let r = base_diameter_m / 2.0;
                simpson(
                    |x| PI * shape.radius(x, length_m, r).powi(2),
                    0.0,
                    length_m,
                    4000,
                )
            }
            Component::BodyTube {
                length_m,
                diameter_m,
                ..
            } => PI * diameter_m * diameter_m / 4.0 * length_m,
            Component::Transition {
                length_m,
                fore_diameter_m,
                aft_diameter_m,
                ..
            } => {
                // Conical frustum: V = pi l (r1^2 + r1 r2 + r2^2) / 3.
                let (r1, r2) = (fore_diameter_m / 2.0, aft_diameter_m / 2.0);
                PI * length_m * (r1 * r1 + r1 * r2 + r2 * r2) / 3.0
            }
            Component::Fins { .. } | Component::TubeFins { .. } => 0.0,
        }
    }

    /// Lateral (wetted) area of a body component alone, int 2 pi r ds along its own profile (m^2); 0 for fins.
    pub fn lateral_area(&self) -> f64 {
        let Some((a, b)) = self.body_extent() else {
            return 0.0;
        };
        let n = SEGMENT_INTERVALS * 4;
        let h = (b - a) / n as f64;
        let mut area = 0.0;
        let mut r0 = self.profile(a);
        for i in 1..=n {
            let r1 = self.profile(a + h * i as f64);
            // Lateral area of a conical frustum: pi (r0 + r1) * slant length.
            area += PI * (r0 + r1) * (h * h + (r1 - r0) * (r1 - r0)).sqrt();
            r0 = r1;
        }
        area
    }

    /// The trapezoidal planform of a fin set, `None` for body components.
    pub fn fin_planform(&self) -> Option<TrapezoidalFin> {
        match *self {
            Component::Fins {
                root_chord_m,
                tip_chord_m,
                span_m,
                sweep_length_m,
                ..
            } => Some(TrapezoidalFin {
                root_chord_m,
                tip_chord_m,
                span_m,
                sweep_length_m,
            }),
            _ => None,
        }
    }
}

/// A validated airframe: reference diameter and components.
#[derive(Debug, Clone)]
pub struct Airframe {
    /// Reference diameter d for coefficients, m (reference area pi d^2 / 4).
    pub reference_diameter_m: f64,
    /// Components, in any order.
    pub components: Vec<Component>,
}

impl Airframe {
    /// Validates every value and builds the airframe. Errors name the component index and
    /// field, e.g. `components[2].span_m = -0.1: must be positive`.
    pub fn new(reference_diameter_m: f64, components: Vec<Component>) -> Result<Self, AeroError> {
        validate::validate(reference_diameter_m, &components)?;
        Ok(Airframe {
            reference_diameter_m,
            components,
        })
    }

    /// Reference area A_ref = pi d^2 / 4, m^2.
    pub fn reference_area(&self) -> f64 {
        PI * self.reference_diameter_m * self.reference_diameter_m / 4.0
    }

    /// Nose tip to the aft end of the last body component, m.
    pub fn length(&self) -> f64 {
        self.components
            .iter()
            .filter_map(Component::body_extent)
            .map(|(_, b)| b)
            .fold(0.0, f64::max)
    }

    /// Outer body radius at `x_m` (nose, tubes, transitions; the largest where they overlap),
    /// 0 outside the body.
    pub fn radius_at(&self, x_m: f64) -> f64 {
        self.components
            .iter()
            .filter_map(|c| c.radius_at(x_m))
            .fold(0.0, f64::max)
    }

    /// Axial segments between consecutive body-component ends, each with the indices of the
    /// components covering it completely. Inside a segment the body profile is smooth.
    fn segments(&self) -> Vec<(f64, f64, Vec<usize>)> {
        let mut cuts: Vec<f64> = self
            .components
            .iter()
            .filter_map(Component::body_extent)
            .flat_map(|(a, b)| [a, b])
            .filter(|v| v.is_finite())
            .collect();
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.windows(2)
            .filter_map(|w| {
                let (a, b) = (w[0], w[1]);
                let covering: Vec<usize> = self
                    .components
                    .iter()
                    .enumerate()
                    .filter_map(|(i, c)| {
                        let (ca, cb) = c.body_extent()?;
                        (ca <= a && cb >= b).then_some(i)
                    })
                    .collect();
                (!covering.is_empty()).then_some((a, b, covering))
            })
            .collect()
    }

    /// Radius inside a segment from the components covering it.
    fn segment_radius(&self, covering: &[usize], x: f64) -> f64 {
        covering
            .iter()
            .map(|&i| self.components[i].profile(x))
            .fold(0.0, f64::max)
    }

    /// Side (planform) area of the body profile A_plan = int 2 r dx (m^2) and the x of its
    /// centroid, int x 2 r dx / A_plan (OpenRocket technical documentation eq. 3.27), used for
    /// the body-lift term. Returns (0, 0) for a body without area.
    pub fn planform_area_and_centroid(&self) -> (f64, f64) {
        let mut area = 0.0;
        let mut moment = 0.0;
        for (a, b, cov) in self.segments() {
            area += simpson(
                |x| 2.0 * self.segment_radius(&cov, x),
                a,
                b,
                SEGMENT_INTERVALS,
            );
            moment += simpson(
                |x| x * 2.0 * self.segment_radius(&cov, x),
                a,
                b,
                SEGMENT_INTERVALS,
            );
        }
        if area > 0.0 {
            (area, moment / area)
        } else {
            (0.0, 0.0)
        }
    }

    /// Integral of the body radius from the tip to each of `n + 1` equally spaced stations
    /// over the body length: returns (stations, cumulative int_0^x r dx). Used for the average
    /// radius fore and aft of the centre of gravity in the pitch-damping estimate.
    pub(crate) fn cumulative_radius_integral(&self, n: usize) -> (Vec<f64>, Vec<f64>) {
        let l = self.length();
        let n = n.max(2);
        let xs: Vec<f64> = (0..=n).map(|i| l * i as f64 / n as f64).collect();
        let mut cum = Vec::with_capacity(xs.len());
        let mut acc = 0.0;
        cum.push(0.0);
        for w in xs.windows(2) {
            acc += simpson(|x| self.radius_at(x), w[0], w[1], 8);
            cum.push(acc);
        }
        (xs, cum)
    }

    /// Wetted area, m^2: the lateral surface of the body of revolution, int 2 pi r ds along
    /// the profile, plus both sides of every fin (2 N A_fin), as used for skin friction in the
    /// OpenRocket technical documentation sec. 3.4.2.
    pub fn wetted_area(&self) -> f64 {
        let mut body = 0.0;
        for (a, b, cov) in self.segments() {
            let n = SEGMENT_INTERVALS * 4;
            let h = (b - a) / n as f64;
            let mut r0 = self.segment_radius(&cov, a);
            for i in 1..=n {
                let r1 = self.segment_radius(&cov, a + h * i as f64);
                // Lateral area of a conical frustum: pi (r0 + r1) * slant length.
                body += PI * (r0 + r1) * (h * h + (r1 - r0) * (r1 - r0)).sqrt();
                r0 = r1;
            }
        }
        let fins: f64 = self
            .components
            .iter()
            .filter_map(|c| match c {
                Component::Fins { count, .. } => {
                    Some(2.0 * *count as f64 * c.fin_planform()?.area())
                }
                _ => None,
            })
            .sum();
        body + fins
    }

    /// Leading-edge sweep angle to sweep length: the axial distance from the root leading edge
    /// to the tip leading edge is `span * tan(angle)` (the root chord does not enter).
    pub fn fins_sweep_from_angle(root_chord_m: f64, span_m: f64, sweep_angle_rad: f64) -> f64 {
        let _ = root_chord_m;
        span_m * sweep_angle_rad.tan()
    }
}

#[cfg(test)]
mod tests;
