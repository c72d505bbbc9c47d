//! Bodies mounted beside an airframe (pods, parallel boosters): their coefficients added to the airframe's.
//!
//! OpenRocket computes each component's forces on its own and sums them over every instance of a pod set,
//! with no interference between the bodies beyond each fin set's own fin-body term (Niskanen 2013, OpenRocket
//! technical documentation, sec. 3.1 and 3.2: "the total normal force coefficient is the sum of the
//! components'"; `BarrowmanCalculator` in OpenRocket 24.12 loops over the instances of every pod set). The
//! same is done here, table by table: the pod's coefficients, referenced to the airframe's reference area,
//! times the number of pods, with its moments carried from its own nose tip to the airframe's.
//!
//! Pods sit off the axis; the sums keep the airframe axially symmetric, as OpenRocket's flight does (it flies
//! the axial centre of mass and the summed normal force whatever the pods' roll positions). The pods' roll
//! damping and forcing are their own about their axes, not about the airframe's.

use super::{AeroTable, DampingMoments};
use crate::error::AeroError;

impl AeroTable {
    /// This table with `count` bodies of table `pod` attached, each with its nose tip `x_offset_m` aft of this
    /// airframe's. `pod` must be referenced to the same area and diameter. With `axial` false only the normal
    /// force, moments and damping are added: this table's drag is then taken to include the pods' (a measured
    /// or given curve of the whole vehicle).
    pub fn with_attached(
        &self,
        pod: &AeroTable,
        count: u32,
        x_offset_m: f64,
        axial: bool,
    ) -> Result<AeroTable, AeroError> {
        let (a, b) = (self.reference_area_m2, pod.reference_area_m2);
        if !((a - b).abs() <= 1e-9 * a) {
            return Err(AeroError::table(
                "pod reference area",
                b,
                "the airframe's reference area: a pod's table is built on its reference diameter",
            ));
        }
        let n = count as f64;
        let d = self.reference_diameter_m;
        let mut t = self.clone();
        let na = self.alpha.x.len();
        for (i, &mach) in self.mach.x.iter().enumerate() {
            for (j, &alpha) in self.alpha.x.iter().enumerate() {
                let k = i * na + j;
                let cn = pod.grid_at(&pod.cn_s, mach, alpha);
                let cm = pod.grid_at(&pod.cm_s, mach, alpha);
                t.cn_s[k] += n * cn;
                // C_m,tip = C_N X / d: the pod's moment about its own tip, carried x_offset aft.
                t.cm_s[k] += n * (cm + cn * x_offset_m / d);
                if axial {
                    t.ca_off[k] += n * pod.grid_at(&pod.ca_off, mach, alpha);
                    t.ca_on[k] += n * pod.grid_at(&pod.ca_on, mach, alpha);
                }
            }
            let (cna_s, xcp_s) = (self.cn_alpha0[i], self.x_cp0[i]);
            let (cna_p, xcp_p) = (pod.cn_alpha0(mach), pod.x_cp0(mach) + x_offset_m);
            let cna = cna_s + n * cna_p;
            t.cn_alpha0[i] = cna;
            t.x_cp0[i] = if cna.abs() > 1e-12 {
                (cna_s * xcp_s + n * cna_p * xcp_p) / cna
            } else {
                xcp_s
            };
            // Moments of the pod's lifting surfaces moved by x_offset: S1 + x S0, S2 + 2 x S1 + x^2 S0.
            let p = pod.damping(mach);
            let x = x_offset_m;
            let s = self.damping[i];
            t.damping[i] = DampingMoments {
                s0: s.s0 + n * p.s0,
                s1: s.s1 + n * (p.s1 + x * p.s0),
                s2: s.s2 + n * (p.s2 + 2.0 * x * p.s1 + x * x * p.s0),
            };
            let (lf, lp) = pod.roll(mach);
            t.roll_forcing[i] += n * lf;
            t.roll_damping[i] += n * lp;
        }
        if axial {
            t.friction = match (&self.friction, &pod.friction) {
                (Some(f), Some(g)) => Some(f.with_attached(g, n)),
                (f, _) => f.clone(),
            };
        }
        Ok(t)
    }

    /// A row-major [mach][alpha] grid of this table at (`mach`, `alpha_rad`), bilinear, held beyond the ends.
    fn grid_at(&self, g: &[f64], mach: f64, alpha_rad: f64) -> f64 {
        let (i, wi) = self.mach.locate(mach);
        let (j, wj) = self.alpha.locate(alpha_rad);
        let na = self.alpha.x.len();
        let i1 = if self.mach.x.len() > 1 { i + 1 } else { i };
        let j1 = if na > 1 { j + 1 } else { j };
        let lo = g[i * na + j] + wj * (g[i * na + j1] - g[i * na + j]);
        let hi = g[i1 * na + j] + wj * (g[i1 * na + j1] - g[i1 * na + j]);
        lo + wi * (hi - lo)
    }
}

#[cfg(test)]
mod tests {
    use crate::table::{default_mach_grid, AeroTable, AxialInput, NormalInput, DEFAULT_ALPHA_DEG};
    use crate::test_support::simple_rocket;
    use crate::{Airframe, Barrowman, DragTable};

    fn estimated_table() -> AeroTable {
        crate::table::tests::estimated(0.0).2
    }

    #[test]
    fn a_pod_like_the_airframe_doubles_its_forces_and_keeps_its_centre_of_pressure() {
        let t = estimated_table();
        let both = t.with_attached(&t, 1, 0.0, true).unwrap();
        for &m in &[0.1, 0.8, 1.5, 3.0] {
            for &a in &[0.0, 0.05, 0.5, 2.0] {
                let (p, q) = (t.at(m, a, false), both.at(m, a, false));
                assert!((q.cn - 2.0 * p.cn).abs() < 1e-12 * (1.0 + p.cn.abs()));
                assert!((q.ca - 2.0 * p.ca).abs() < 1e-12 * (1.0 + p.ca.abs()));
                assert!((q.cm_tip - 2.0 * p.cm_tip).abs() < 1e-12 * (1.0 + p.cm_tip.abs()));
            }
            assert!((both.x_cp0(m) - t.x_cp0(m)).abs() < 1e-12);
            assert!((both.cn_alpha0(m) - 2.0 * t.cn_alpha0(m)).abs() < 1e-12);
        }
    }

    #[test]
    fn a_pod_aft_moves_the_centre_of_pressure_aft_by_its_share() {
        let t = estimated_table();
        let x = 0.4;
        let two = t.with_attached(&t, 2, x, false).unwrap();
        let m = 0.5;
        // Three equal slopes, one at X and two at X + x: the centre at X + 2x/3.
        assert!((two.x_cp0(m) - (t.x_cp0(m) + 2.0 * x / 3.0)).abs() < 1e-9);
        // Normal force only: the drag is the airframe's.
        assert_eq!(two.cd0(m, false), t.cd0(m, false));
        // The damping moments are those of the surfaces moved by x: about the moved point they are the pod's own.
        let (p, q) = (t.damping(m), two.damping(m));
        let own = p.second_about(1.0);
        let total = q.second_about(1.0 + x) - p.second_about(1.0 + x);
        assert!((total - 2.0 * own).abs() < 1e-9 * own.abs().max(1.0));
        // A table of another reference area is refused.
        let airframe = Airframe::new(0.2, simple_rocket(0.0).components).unwrap();
        let drag = DragTable::from_mach_cd(vec![(0.0, 0.5)], None).unwrap();
        let other = AeroTable::build(
            &Barrowman::new(&airframe),
            AxialInput::Drag(&drag, false),
            NormalInput::Estimated,
            &default_mach_grid(),
            &DEFAULT_ALPHA_DEG,
        )
        .unwrap();
        assert!(t.with_attached(&other, 1, 0.0, true).is_err());
    }
}
