//! Validation of the equations of motion against the atmospheric check-cases of
//! NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
//! Simulations" (Murri, Jackson, Shelton 2015), using the trajectories of several NASA
//! simulation tools (reference folder `nesc/`, from github nasa/simupy-flight NESC_data/).
//!
//! Aim: the criteria of `apogee_flight::checkcase::verdict`, which `apogee checkcase` prints, for every column
//! at every sample: apogee's largest difference from the NASA mean no larger than the NASA tools' own spread
//! about it (or the column's floor), and apogee within the floor of at least one NASA tool. Met by every column
//! of cases 1-10.
//!
//! Tolerances: the rows of docs/validation.md's table (each case's altitude and its most demanding column) are
//! also held to what is achieved, so that a change far inside the NASA spread still shows: apogee's largest
//! difference from its closest NASA tool (the tool named) within 1.25 times the achieved value, and from the
//! NASA mean within the achieved value plus that bound (a change of apogee's trajectory by d moves its distance
//! from the mean by d at most). The margin, 25% of the achieved difference, covers numerical noise: the
//! integration runs at rtol 1e-11, and moving the check-case vehicles onto the rocket's rigid-body core changed
//! these figures by about 1%. Removing the Earth-rate term from the core's rotational equations, or raising
//! the sphere's drag coefficient by 0.1%, moves them far more (docs/validation.md).

use apogee_flight::checkcase::{compare, judge, nasa_reference, run_case, ColumnDiff};

/// docs/validation.md's table: (case, column, bound on apogee - NASA mean, closest tool, bound on apogee -
/// closest tool), in the column's NASA units. Achieved (largest over the case): see the table.
const DOC_ROWS: [(u32, &str, f64, &str, f64); 15] = [
    (1, "altitudeMsl_ft", 2.42e-04, "sim_04", 4.5e-06),
    (1, "localGravity_ft_s2", 7.60e-06, "sim_06", 1.1e-08),
    (2, "altitudeMsl_ft", 2.99e-04, "sim_04", 4.4e-06),
    (2, "localGravity_ft_s2", 9.49e-06, "sim_06", 1.1e-08),
    (3, "altitudeMsl_ft", 1.40e-04, "sim_04", 4.5e-06),
    (3, "eulerAngle_deg_Yaw", 1.41e-01, "sim_06", 1.5e-03),
    (4, "altitudeMsl_ft", 6.05e+00, "sim_04", 9.8e-04),
    (5, "altitudeMsl_ft", 6.06e+00, "sim_04", 9.8e-04),
    (6, "altitudeMsl_ft", 3.87e-02, "sim_04", 6.5e-05),
    (7, "altitudeMsl_ft", 3.87e-02, "sim_04", 6.5e-05),
    (8, "altitudeMsl_ft", 3.57e-02, "sim_04", 6.4e-05),
    (8, "feVelocity_ft_s_Y", 3.25e-03, "sim_04", 6.4e-07),
    (9, "altitudeMsl_ft", 2.06e+00, "sim_04", 4.6e-03),
    (10, "altitudeMsl_ft", 2.08e+00, "sim_04", 4.6e-03),
    (10, "eulerAngle_deg_Pitch", 3.14e-04, "sim_04", 1.6e-08),
];

fn check(n: u32) {
    let run = run_case(n).expect("run");
    let refs =
        nasa_reference(n, &apogee_reference::for_tests()).expect("NASA reference trajectories");
    let diffs: Vec<ColumnDiff> = compare(&run, &refs);
    assert!(
        diffs.len() >= 10,
        "case {n}: too few columns compared ({})",
        diffs.len()
    );
    let mut failures = Vec::new();
    for v in judge(&diffs) {
        let d = &v.diff;
        println!(
            "case {n:02} {:36} apogee-mean {:12.6e}  NASA spread {:12.6e}  ({} tools)  vs {} {:12.6e} {}",
            d.column,
            d.max_abs_diff_vs_mean,
            d.max_spread_among_nasa,
            d.tools,
            d.best_tool,
            d.max_abs_diff_vs_best_tool,
            if v.passes() { "ok" } else { "FAIL" }
        );
        failures.extend(v.failures());
    }
    for &(_, column, vs_mean, tool, vs_tool) in DOC_ROWS.iter().filter(|r| r.0 == n) {
        let d = diffs
            .iter()
            .find(|d| d.column == column)
            .unwrap_or_else(|| panic!("case {n}: no column {column}"));
        println!(
            "case {n:02} {column}: apogee-mean {:.6e} (tolerance {vs_mean:.2e}), vs {} {:.6e} (tolerance {tool} {vs_tool:.1e})",
            d.max_abs_diff_vs_mean, d.best_tool, d.max_abs_diff_vs_best_tool
        );
        if d.best_tool != tool {
            failures.push(format!(
                "{column}: closest tool {}, docs/validation.md {tool}",
                d.best_tool
            ));
        }
        if !(d.max_abs_diff_vs_mean <= vs_mean) {
            failures.push(format!(
                "{column}: apogee - NASA mean {:.6e} > {vs_mean:.2e}",
                d.max_abs_diff_vs_mean
            ));
        }
        if !(d.max_abs_diff_vs_best_tool <= vs_tool) {
            failures.push(format!(
                "{column}: apogee - {} {:.6e} > {vs_tool:.1e}",
                d.best_tool, d.max_abs_diff_vs_best_tool
            ));
        }
    }
    assert!(failures.is_empty(), "case {n}: {failures:?}");
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_01() {
    check(1);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_02() {
    check(2);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_03() {
    check(3);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_04() {
    check(4);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_05() {
    check(5);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_06() {
    check(6);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_07() {
    check(7);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_08() {
    check(8);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_09() {
    check(9);
}

#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_10() {
    check(10);
}

/// Case 17, two-stage rocket to orbit, against its one NASA file (sim_06). Two bounds: over the first-stage burn
/// (0-37.4 s, where the models alone decide the flight) altitude and east velocity within 1.25 times what is
/// achieved; over the whole 200 s every column within `case17_bound` (achieved plus 25%), the verdict
/// `apogee checkcase 17` prints. docs/validation.md says why the later flight departs from sim_06.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn val_nesc_case_17() {
    use apogee_flight::checkcase::{judge_case, run_two_stage};
    let dir = apogee_reference::for_tests();
    let run = run_two_stage(&dir).expect("run");
    let refs = nasa_reference(17, &dir).expect("NASA reference trajectory");
    let mut failures = Vec::new();
    // First-stage burn: (column, achieved) over 0-37.0 s.
    let mut burn = run.clone();
    burn.samples.retain(|s| s.t <= 37.0);
    let first = compare(&burn, &refs);
    for (column, achieved) in [("altitudeMsl_ft", 175.0), ("feVelocity_ft_s_Y", 8.1)] {
        let d = first.iter().find(|d| d.column == column).expect("column");
        println!(
            "case 17, 0-37 s: {column} apogee - sim_06 {:.6e} (bound {:.3e})",
            d.max_abs_diff_vs_mean,
            1.25 * achieved
        );
        if !(d.max_abs_diff_vs_mean <= 1.25 * achieved) {
            failures.push(format!("0-37 s {column}: {:.6e}", d.max_abs_diff_vs_mean));
        }
    }
    for v in judge_case(17, &compare(&run, &refs)) {
        let d = &v.diff;
        println!(
            "case 17 {:36} apogee - sim_06 {:12.6e}  bound {:12.6e} {}",
            d.column,
            d.max_abs_diff_vs_mean,
            v.allowed_vs_closest,
            if v.passes() { "ok" } else { "FAIL" }
        );
        failures.extend(v.failures());
    }
    assert!(failures.is_empty(), "case 17: {failures:?}");
}
