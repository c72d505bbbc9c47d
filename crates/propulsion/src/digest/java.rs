//! The behaviours of Java and of OpenRocket's `MathUtil` that the digest depends on:
//! `Math.signum` and `Math.round` (the scaling of a value), `MathUtil.equals` (the comparisons
//! of the curve's clean-up), the whitespace of regular expressions, `Double.parseDouble` and the
//! line ends of `BufferedReader.readLine` (the loaders).

/// Java's `Math.signum`: 0 for ±0 (and NaN for NaN), where Rust's `f64::signum` gives ±1.
pub(super) fn java_signum(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        v
    }
}

/// Java's `Math.round` before the conversion to `long`: the nearest integer, ties toward +∞.
/// Computed from the floor so that no rounding happens on the way (`(v + 0.5).floor()` gives 1
/// for the largest double below one half).
pub(super) fn java_round(v: f64) -> f64 {
    let f = v.floor();
    if v - f >= 0.5 {
        f + 1.0
    } else {
        f
    }
}

/// `MathUtil.equals(a, b)`: relative to `b`, absolute near zero. Not symmetric.
pub(super) fn math_equals(a: f64, b: f64) -> bool {
    const EPSILON: f64 = 1e-8;
    if b.abs() < EPSILON / 2.0 {
        a.abs() < EPSILON / 2.0
    } else {
        (a - b).abs() < EPSILON * b.abs()
    }
}

/// The characters of Java's regular-expression class `\s`.
pub(super) fn is_java_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\n' | '\u{0b}' | '\u{0c}' | '\r')
}

/// `Double.parseDouble`: surrounding characters up to U+0020 are ignored, an optional `d`, `D`,
/// `f` or `F` suffix is accepted, and so are `NaN` and `Infinity`. Hexadecimal literals are not
/// supported (OpenRocket would read them; no thrust-curve file uses them).
pub(super) fn java_parse_double(text: &str) -> Option<f64> {
    let t = text.trim_matches(|c: char| c <= ' ');
    let (negative, body) = match t.as_bytes().first() {
        Some(b'-') => (true, &t[1..]),
        Some(b'+') => (false, &t[1..]),
        _ => (false, t),
    };
    let magnitude = match body {
        "NaN" => f64::NAN,
        "Infinity" => f64::INFINITY,
        _ => {
            let digits = body.strip_suffix(['d', 'D', 'f', 'F']).unwrap_or(body);
            if !is_decimal_literal(digits) {
                return None;
            }
            digits.parse::<f64>().ok()?
        }
    };
    Some(if negative { -magnitude } else { magnitude })
}

/// `digits [. digits] [(e|E) [+|-] digits]` with at least one mantissa digit, or `. digits`.
fn is_decimal_literal(s: &str) -> bool {
    let b = s.as_bytes();
    let mut i = 0;
    let digits = |i: &mut usize| {
        let start = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - start
    };
    let mut mantissa = digits(&mut i);
    if i < b.len() && b[i] == b'.' {
        i += 1;
        mantissa += digits(&mut i);
    }
    if mantissa == 0 {
        return false;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return false;
        }
    }
    i == b.len()
}

/// `BufferedReader.readLine`: lines end at `\n`, `\r` or `\r\n`; a final line ending does not
/// start another line.
pub(super) fn java_lines(text: &str) -> Vec<&str> {
    let mut lines = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        match rest.find(['\n', '\r']) {
            Some(i) => {
                lines.push(&rest[..i]);
                let skip = if rest[i..].starts_with("\r\n") { 2 } else { 1 };
                rest = &rest[i + skip..];
            }
            None => {
                lines.push(rest);
                rest = "";
            }
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn java_number_and_line_rules() {
        assert_eq!(java_parse_double(" 1.5d"), Some(1.5));
        assert_eq!(java_parse_double("38."), Some(38.0));
        assert_eq!(java_parse_double(".5E+1F"), Some(5.0));
        assert_eq!(java_parse_double("-Infinity"), Some(f64::NEG_INFINITY));
        assert!(java_parse_double("NaN").unwrap().is_nan());
        for bad in ["", ".", "inf", "nan", "1e", "1.5x", "--1", "1,5", "0x1p3"] {
            assert_eq!(java_parse_double(bad), None, "{bad}");
        }
        assert_eq!(java_lines("a\r\nb\rc\n\nd\n"), ["a", "b", "c", "", "d"]);
    }
}
