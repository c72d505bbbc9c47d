//! What OpenRocket's two loaders share from `AbstractMotorLoader`: the splitting of a line into
//! fields, the delay of a designation, the sorting of the points by time and the clean-up of the
//! thrust curve (`finalizeThrustCurve`) before the digest is taken.

use super::java::{is_java_space, math_equals};

/// `AbstractMotorLoader.split`: the line cut at runs of `\s`, with no empty pieces.
pub(super) fn java_split(line: &str) -> Vec<&str> {
    line.split(is_java_space)
        .filter(|s| !s.is_empty())
        .collect()
}

/// `AbstractMotorLoader.removeDelay`: drops a trailing `-<digits>` or `-P`/`-p`.
pub(crate) fn remove_delay(designation: &str) -> &str {
    match designation.rfind('-') {
        Some(i) => {
            let tail = &designation[i + 1..];
            let is_delay = (!tail.is_empty() && tail.bytes().all(|b| b.is_ascii_digit()))
                || tail == "P"
                || tail == "p";
            if is_delay {
                &designation[..i]
            } else {
                designation
            }
        }
        None => designation,
    }
}

/// `sortLists`: orders the points by time, keeping the order of equal times. The lists in
/// `others` follow the same permutation. Times must not be NaN (both loaders refuse them first).
pub(super) fn sort_by_time(time: &mut Vec<f64>, others: &mut [&mut Vec<f64>]) {
    if time.windows(2).all(|w| w[0] <= w[1]) {
        return;
    }
    let mut order: Vec<usize> = (0..time.len()).collect();
    // Stable; -0.0 and 0.0 compare equal, as Java's `<` has them.
    order.sort_by(|&a, &b| {
        time[a]
            .partial_cmp(&time[b])
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let permute = |v: &mut Vec<f64>| *v = order.iter().map(|&i| v[i]).collect();
    permute(time);
    for list in others.iter_mut() {
        permute(list);
    }
}

/// `finalizeThrustCurve`, rule for rule:
///
/// 1. no point at t = 0: insert (0, 0), the other lists repeating their first value;
/// 2. two points at t = 0: drop the first, from the time and thrust lists only (OpenRocket
///    leaves the other lists one longer, and hashes them so);
/// 3. drop the first of consecutive points with equal time and thrust;
/// 4. of two final points at the same time, drop the one with zero thrust.
///
/// No point is appended at the end. `Err` carries what is wrong where OpenRocket would fail on
/// an index out of range (too few points).
pub(super) fn finalize_thrust_curve(
    time: &mut Vec<f64>,
    thrust: &mut Vec<f64>,
    others: &mut [&mut Vec<f64>],
) -> Result<(), &'static str> {
    if time.is_empty() {
        return Ok(());
    }
    if !math_equals(time[0], 0.0) {
        time.insert(0, 0.0);
        thrust.insert(0, 0.0);
        for list in others.iter_mut() {
            let first = list[0];
            list.insert(0, first);
        }
    }
    if time.len() < 2 {
        return Err("the thrust curve has a single point, at t = 0");
    }
    if math_equals(time[0], 0.0) && math_equals(time[1], 0.0) {
        time.remove(0);
        thrust.remove(0);
    }
    // Rule 3 in one pass. OpenRocket removes point i while it equals point i + 1; every
    // comparison is between two points that were neighbours before any removal, so a point is
    // removed exactly when it equals its original successor. The other lists lose the same
    // indices (a list one longer keeps its last value).
    let n = time.len();
    let keep: Vec<bool> = (0..n)
        .map(|k| {
            k + 1 == n
                || !(math_equals(time[k], time[k + 1]) && math_equals(thrust[k], thrust[k + 1]))
        })
        .collect();
    if keep.contains(&false) {
        retain_by(time, &keep);
        retain_by(thrust, &keep);
        for list in others.iter_mut() {
            retain_by(list, &keep);
        }
    }
    if time.len() < 2 {
        return Err("the thrust curve has fewer than 2 distinct points");
    }
    let n = time.len() - 1;
    if math_equals(time[n - 1], time[n]) {
        let zero = if math_equals(thrust[n - 1], 0.0) {
            Some(n - 1)
        } else if math_equals(thrust[n], 0.0) {
            Some(n)
        } else {
            None
        };
        if let Some(k) = zero {
            time.remove(k);
            thrust.remove(k);
            for list in others.iter_mut() {
                list.remove(k);
            }
        }
    }
    Ok(())
}

/// Keeps the values whose index is marked in `keep`, and those past its end.
fn retain_by(values: &mut Vec<f64>, keep: &[bool]) {
    let mut index = 0;
    values.retain(|_| {
        let kept = keep.get(index).copied().unwrap_or(true);
        index += 1;
        kept
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finalize_rules() {
        let run = |t: &[f64], f: &[f64]| {
            let (mut t, mut f) = (t.to_vec(), f.to_vec());
            finalize_thrust_curve(&mut t, &mut f, &mut []).map(|_| (t, f))
        };
        // A file starting at t = 0 with thrust keeps its first point and gets no (0, 0).
        assert_eq!(
            run(&[0.0, 1.0], &[15.0, 0.0]).unwrap(),
            (vec![0.0, 1.0], vec![15.0, 0.0])
        );
        // Consecutive duplicates collapse.
        assert_eq!(
            run(&[0.1, 0.2, 0.2, 0.3], &[1.0, 2.0, 2.0, 0.0]).unwrap(),
            (vec![0.0, 0.1, 0.2, 0.3], vec![0.0, 1.0, 2.0, 0.0])
        );
        // Two final points at one time: the zero one goes.
        assert_eq!(
            run(&[0.1, 0.5, 0.5], &[1.0, 2.0, 0.0]).unwrap(),
            (vec![0.0, 0.1, 0.5], vec![0.0, 1.0, 2.0])
        );
        // Nothing is appended after a last non-zero thrust.
        assert_eq!(
            run(&[0.1, 0.5], &[1.0, 2.0]).unwrap().0,
            vec![0.0, 0.1, 0.5]
        );
        assert!(run(&[0.0], &[1.0]).is_err());
        assert!(run(&[0.0, 0.0], &[0.0, 0.0]).is_err());
    }

    #[test]
    fn split_and_delay_rules() {
        assert_eq!(java_split("\t a  b\u{0b}c "), ["a", "b", "c"]);
        // A no-break space (ISO-8859-1 0xA0) is not Java whitespace.
        assert_eq!(java_split("a\u{a0}b"), ["a\u{a0}b"]);
        assert_eq!(remove_delay("B6-0"), "B6");
        assert_eq!(remove_delay("I59WN-P"), "I59WN");
        assert_eq!(remove_delay("2800CC172L-L540"), "2800CC172L-L540");
        assert_eq!(remove_delay("G115-13A"), "G115-13A");
    }
}
