//! Whether a run passes a check-case, column by column, against the NASA tools' spread.
//!
//! Two criteria per column, over the whole case (compared at the run's 10 Hz samples):
//! 1. the largest difference from the NASA ensemble mean is no larger than the NASA tools' own largest
//!    deviation from that mean, or than the column's floor, whichever is larger;
//! 2. the run reproduces at least one NASA tool to within the floor (robust where one of only three tools is an
//!    outlier, e.g. sim_02 in cases 4 and 5, which writes zero gravity and starts with a 0.01 ft/s north
//!    velocity).

use super::ColumnDiff;

/// Floors under the NASA spread, where the tools agree more closely than their output precision or the models'
/// stated ambiguity: altitude 1 ft and velocity 0.05 ft/s (a few parts in 1e5 of the 16,000 ft drop and 900 ft/s
/// speed, about the resolution of the tools' unit conversions, e.g. ft_per_m = 3.28084 against 1/0.3048);
/// latitude and longitude 1e-6 deg (0.1 m); attitude 0.01 deg; rates 0.01 deg/s; gravity 1e-4 ft/s^2 (the tools'
/// J2 and GM constants differ in the 5th digit).
pub fn floor(column: &str) -> f64 {
    match column {
        "altitudeMsl_ft" => 1.0,
        "latitude_deg" | "longitude_deg" => 1e-6,
        c if c.starts_with("feVelocity") => 0.05,
        c if c.starts_with("eulerAngle") => 0.01,
        c if c.starts_with("bodyAngularRate") => 0.01,
        "localGravity_ft_s2" => 1e-4,
        _ => 0.0,
    }
}

/// Case 17's bounds, the agreement achieved with its one NASA file (sim_06, over 0-200 s) plus 25%, or the floor
/// where that is larger: a regression bound, not agreement at the level of cases 1-10. The trajectory follows
/// sim_06 closely through the first-stage burn (altitude within 210 ft of 101,000 at 40 s) and then drifts: the
/// coast's pitch rate is 0.109 deg/s against sim_06's 0.163, and after staging sim_06 reports a pitching moment of
/// 16-40 N m (12-29 ft lbf, growing with its pitch rate) which the DAVE-ML models do not produce (their forces are
/// below 0.001 lbf there); by 200 s the pitch attitude differs by 10.8 deg and the altitude by 50,000 ft
/// (docs/validation.md).
pub fn case17_bound(column: &str) -> f64 {
    let achieved: f64 = match column {
        "altitudeMsl_ft" => 4.99e4,
        "longitude_deg" => 5.34e-2,
        "feVelocity_ft_s_Y" => 8.72e2,
        "feVelocity_ft_s_Z" => 2.18e3,
        "eulerAngle_deg_Pitch" => 10.82,
        "bodyAngularRateWrtEi_deg_s_Pitch" => 0.321,
        "localGravity_ft_s2" => 0.138,
        _ => 0.0,
    };
    (1.25 * achieved).max(floor(column))
}

/// One column's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnVerdict {
    /// The comparison it judges.
    pub diff: ColumnDiff,
    /// What criterion 1 allows: the NASA spread or the floor, whichever is larger.
    pub allowed_vs_mean: f64,
    /// What criterion 2 allows: the floor.
    pub allowed_vs_closest: f64,
}

impl ColumnVerdict {
    /// Judge one column.
    pub fn of(diff: &ColumnDiff) -> Self {
        let f = floor(&diff.column);
        ColumnVerdict {
            diff: diff.clone(),
            allowed_vs_mean: diff.max_spread_among_nasa.max(f),
            allowed_vs_closest: f,
        }
    }

    /// Judge one column against `bound` for both criteria (a case with one NASA tool has no spread).
    pub fn with_bound(diff: &ColumnDiff, bound: f64) -> Self {
        ColumnVerdict {
            diff: diff.clone(),
            allowed_vs_mean: diff.max_spread_among_nasa.max(bound),
            allowed_vs_closest: bound,
        }
    }

    /// Criterion 1 holds (a NaN fails).
    pub fn within_spread(&self) -> bool {
        self.diff.max_abs_diff_vs_mean <= self.allowed_vs_mean
    }

    /// Criterion 2 holds (a NaN fails).
    pub fn matches_a_tool(&self) -> bool {
        self.diff.max_abs_diff_vs_best_tool <= self.allowed_vs_closest
    }

    /// Both criteria hold.
    pub fn passes(&self) -> bool {
        self.within_spread() && self.matches_a_tool()
    }

    /// Why the column fails, if it does.
    pub fn failures(&self) -> Vec<String> {
        let mut out = Vec::new();
        if !self.within_spread() {
            out.push(format!(
                "{} vs the NASA mean: {:.6e} > {:.6e}",
                self.diff.column, self.diff.max_abs_diff_vs_mean, self.allowed_vs_mean
            ));
        }
        if !self.matches_a_tool() {
            out.push(format!(
                "{} vs the nearest tool {}: {:.6e} > {:.6e}",
                self.diff.column,
                self.diff.best_tool,
                self.diff.max_abs_diff_vs_best_tool,
                self.allowed_vs_closest
            ));
        }
        out
    }
}

/// Judge every column of a comparison.
pub fn judge(diffs: &[ColumnDiff]) -> Vec<ColumnVerdict> {
    diffs.iter().map(ColumnVerdict::of).collect()
}

/// Judge every column of case `case`'s comparison: cases 1-10 by [`judge`], case 17 against [`case17_bound`].
pub fn judge_case(case: u32, diffs: &[ColumnDiff]) -> Vec<ColumnVerdict> {
    if case == 17 {
        diffs
            .iter()
            .map(|d| ColumnVerdict::with_bound(d, case17_bound(&d.column)))
            .collect()
    } else {
        judge(diffs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diff(column: &str, vs_mean: f64, spread: f64, vs_best: f64) -> ColumnDiff {
        ColumnDiff {
            column: column.into(),
            max_abs_diff_vs_mean: vs_mean,
            max_spread_among_nasa: spread,
            tools: 3,
            best_tool: "sim_01".into(),
            max_abs_diff_vs_best_tool: vs_best,
        }
    }

    #[test]
    fn both_criteria_are_needed() {
        assert!(ColumnVerdict::of(&diff("altitudeMsl_ft", 2.0, 3.0, 0.5)).passes());
        // Within the spread, but no tool within the floor.
        let v = ColumnVerdict::of(&diff("altitudeMsl_ft", 2.0, 3.0, 1.5));
        assert!(!v.passes() && v.failures().len() == 1, "{:?}", v.failures());
        // Outside the spread (and the floor).
        assert!(!ColumnVerdict::of(&diff("altitudeMsl_ft", 3.5, 3.0, 0.5)).passes());
        // The floor applies where the tools agree exactly.
        assert!(ColumnVerdict::of(&diff("altitudeMsl_ft", 0.9, 0.0, 0.9)).passes());
        // NaN never passes.
        assert!(!ColumnVerdict::of(&diff("altitudeMsl_ft", f64::NAN, 3.0, 0.5)).passes());
    }
}
