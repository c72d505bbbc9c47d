//! Text helpers of the HTML report: escaping, base64 (RFC 4648), number formatting and a UTC time stamp.

/// Escape text for HTML element content and double- or single-quoted attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The base64 alphabet of RFC 4648 section 4 (not the URL-safe one).
const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Base64 of `bytes` with padding, as RFC 4648 section 4 defines it (what `data:` URLs expect).
pub fn base64(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        let sextet = |k: u32| char::from(ALPHABET[((n >> (18 - 6 * k)) & 63) as usize]);
        out.push(sextet(0));
        out.push(sextet(1));
        out.push(if chunk.len() > 1 { sextet(2) } else { '=' });
        out.push(if chunk.len() > 2 { sextet(3) } else { '=' });
    }
    out
}

/// A number for a table: about four significant figures for ordinary magnitudes, more where the
/// magnitude needs them. Non-finite values become an empty string.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return String::new();
    }
    let a = x.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e7).contains(&a) {
        format!("{x:.3e}")
    } else if a >= 100.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.3}")
    } else {
        format!("{x:.4}")
    }
}

/// Degrees of latitude or longitude: six decimals (about 0.1 m).
pub fn deg6(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.6}")
    } else {
        String::new()
    }
}

/// A distance in metres: centimetres below a kilometre, decimetres above ("-0.00" shows as "0.00").
pub fn metres(x: f64) -> String {
    if !x.is_finite() {
        return String::new();
    }
    let t = if x.abs() < 1000.0 {
        format!("{x:.2}")
    } else {
        format!("{x:.1}")
    };
    match t.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => t,
    }
}

/// A CSV cell for display: decimal numbers rounded by [`num`] (latitudes and longitudes to six decimals),
/// integers and text as they are.
pub fn cell(column: &str, text: &str) -> String {
    let t = text.trim();
    let decimal = t.contains('.') || t.contains('e') || t.contains('E');
    match t.parse::<f64>() {
        Ok(x) if decimal && x.is_finite() => {
            if column.contains("latitude") || column.contains("longitude") {
                deg6(x)
            } else if column.ends_with("_m") {
                metres(x)
            } else {
                num(x)
            }
        }
        _ => t.to_string(),
    }
}

/// Turn a file stem such as `landing_map` into a caption, `Landing map`.
pub fn caption_from_stem(stem: &str) -> String {
    let words = stem.replace(['_', '-'], " ");
    let mut c = words.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// The current time in UTC as `YYYY-MM-DD HH:MM:SS UTC`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    utc_from_unix(secs)
}

/// Unix seconds to a UTC date and time; the civil-from-days algorithm of H. Hinnant, "chrono-Compatible
/// Low-Level Date Algorithms" (2013), proleptic Gregorian calendar.
pub fn utc_from_unix(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} {:02}:{:02}:{:02} UTC",
        rem / 3600,
        (rem / 60) % 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_and_quotes() {
        assert_eq!(
            escape(r#"<b a="1" c='2'>Tom & Jerry</b>"#),
            "&lt;b a=&quot;1&quot; c=&#39;2&#39;&gt;Tom &amp; Jerry&lt;/b&gt;"
        );
        assert_eq!(escape("plain 4 m/s, 86°"), "plain 4 m/s, 86°");
        // Already escaped text is escaped again (no double meaning).
        assert_eq!(escape("&lt;"), "&amp;lt;");
    }

    /// RFC 4648 section 10 test vectors.
    #[test]
    fn base64_rfc4648_vectors() {
        let vectors = [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ];
        for (plain, encoded) in vectors {
            assert_eq!(base64(plain.as_bytes()), encoded, "{plain:?}");
        }
    }

    #[test]
    fn base64_uses_the_whole_alphabet() {
        let bytes: Vec<u8> = vec![0xfb, 0xff, 0xbf, 0x00, 0x10, 0x83];
        assert_eq!(base64(&bytes), "+/+/ABCD");
    }

    #[test]
    fn numbers_and_cells() {
        assert_eq!(num(1949.2134735), "1949.2");
        assert_eq!(num(2.639232), "2.639");
        assert_eq!(num(0.7563974), "0.7564");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(f64::NAN), "");
        assert_eq!(num(4_701_177_047.3), "4.701e9");
        assert_eq!(
            cell("landing_latitude_deg", "32.99092191022492"),
            "32.990922"
        );
        assert_eq!(cell("index", "17"), "17");
        assert_eq!(cell("north_m", "-0.000004"), "0.00");
        assert_eq!(cell("east_m", "859.172813"), "859.17");
        assert_eq!(cell("altitude_agl_m", "1979.942416"), "1979.9");
        assert_eq!(metres(-0.25), "-0.25");
        assert_eq!(cell("status", "ok"), "ok");
        assert_eq!(cell("x", ""), "");
    }

    #[test]
    fn captions() {
        assert_eq!(caption_from_stem("landing_map"), "Landing map");
        assert_eq!(caption_from_stem("heatmap_01"), "Heatmap 01");
        assert_eq!(caption_from_stem(""), "");
    }

    #[test]
    fn utc_dates() {
        assert_eq!(utc_from_unix(0), "1970-01-01 00:00:00 UTC");
        // 2000-02-29 12:34:56 UTC, a leap day of a century leap year.
        assert_eq!(utc_from_unix(951_827_696), "2000-02-29 12:34:56 UTC");
    }
}
