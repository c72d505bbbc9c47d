//! Reading an output folder's files for the report: JSON documents, CSV tables read generically (header
//! and rows, so that added or renamed columns do not break the report) and field look-ups.

use super::text;
use super::HtmlError;
use serde_json::Value;
use std::path::Path;

/// Read a JSON document; `expected` says what it should be, for the error message.
pub fn json(path: &Path, expected: &str) -> Result<Value, HtmlError> {
    let text = std::fs::read_to_string(path).map_err(|e| HtmlError::Read {
        path: path.display().to_string(),
        message: format!("{e} (expected {expected})"),
    })?;
    let v: Value = serde_json::from_str(&text).map_err(|e| HtmlError::Invalid {
        path: path.display().to_string(),
        message: format!("not valid JSON ({e}); expected {expected}"),
    })?;
    if !v.is_object() {
        return Err(HtmlError::Invalid {
            path: path.display().to_string(),
            message: format!("a JSON document but not an object; expected {expected}"),
        });
    }
    Ok(v)
}

/// Require a field (a JSON pointer such as `/apogee/altitude_agl_m`) to be a number.
pub fn require_number(
    v: &Value,
    pointer: &str,
    path: &Path,
    expected: &str,
) -> Result<f64, HtmlError> {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .ok_or_else(|| HtmlError::Invalid {
            path: path.display().to_string(),
            message: format!(
                "field {} is {}; expected {expected}",
                pointer.trim_start_matches('/').replace('/', "."),
                match v.pointer(pointer) {
                    None => "missing".to_string(),
                    Some(x) => format!("{x} (not a number)"),
                }
            ),
        })
}

/// A number at a JSON pointer, if present.
pub fn number(v: &Value, pointer: &str) -> Option<f64> {
    v.pointer(pointer).and_then(Value::as_f64)
}

/// A string at a JSON pointer, if present.
pub fn string(v: &Value, pointer: &str) -> Option<String> {
    v.pointer(pointer)
        .and_then(Value::as_str)
        .map(str::to_string)
}

/// A JSON value as display text: numbers by [`text::num`] without trailing zeros, strings as they are,
/// arrays of scalars joined with commas, objects as `key: value` pairs.
pub fn display(v: &Value) -> String {
    display_keyed("", v)
}

/// Like [`display`], with the field name choosing the format of a number: latitudes and longitudes to
/// six decimals, metres (`_m`) to centimetres.
pub fn display_keyed(key: &str, v: &Value) -> String {
    if let Some(x) = v.as_f64().filter(|_| v.is_f64()) {
        if key.contains("latitude") || key.contains("longitude") {
            return text::deg6(x);
        }
        if key.ends_with("_m") {
            return trim_zeros(text::metres(x));
        }
    }
    match v {
        Value::Null => "none".into(),
        Value::Bool(b) => if *b { "yes" } else { "no" }.into(),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => i.to_string(),
            (None, Some(x)) => trim_zeros(text::num(x)),
            _ => n.to_string(),
        },
        Value::String(s) => s.clone(),
        Value::Array(a) => a
            .iter()
            .map(|x| display_keyed(key, x))
            .collect::<Vec<_>>()
            .join(", "),
        Value::Object(o) => o
            .iter()
            .map(|(k, x)| format!("{k}: {}", display_keyed(k, x)))
            .collect::<Vec<_>>()
            .join("; "),
    }
}

/// "80.000" as "80", "12.500" as "12.5"; numbers in exponent form are left as they are.
fn trim_zeros(s: String) -> String {
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Flatten an object into `(dotted.key, text)` pairs, depth first (arrays of objects get `[i]`).
pub fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        Value::Array(a) if a.iter().any(|x| x.is_object() || x.is_array()) => {
            for (i, x) in a.iter().enumerate() {
                flatten(&format!("{prefix}[{i}]"), x, out);
            }
        }
        x => {
            let last = prefix.rsplit('.').next().unwrap_or(prefix);
            out.push((prefix.to_string(), display_keyed(last, x)))
        }
    }
}

/// A CSV file read generically: its header, its first rows, and how many rows it has.
pub struct Csv {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    pub total_rows: usize,
}

impl Csv {
    /// Read the header and up to `keep` rows, counting all. `visit` sees every row (for statistics).
    pub fn read(
        path: &Path,
        keep: usize,
        mut visit: impl FnMut(&[String], &csv::StringRecord),
    ) -> Result<Self, HtmlError> {
        let err = |e: csv::Error| HtmlError::Invalid {
            path: path.display().to_string(),
            message: format!("not a readable CSV file ({e})"),
        };
        let mut r = csv::ReaderBuilder::new()
            .flexible(true)
            .from_path(path)
            .map_err(|e| match e.kind() {
                csv::ErrorKind::Io(io) => HtmlError::Read {
                    path: path.display().to_string(),
                    message: io.to_string(),
                },
                _ => err(e),
            })?;
        let header: Vec<String> = r
            .headers()
            .map_err(err)?
            .iter()
            .map(str::to_string)
            .collect();
        let (mut rows, mut total_rows) = (Vec::new(), 0);
        for rec in r.records() {
            let rec = rec.map_err(err)?;
            visit(&header, &rec);
            if rows.len() < keep {
                rows.push(rec.iter().map(str::to_string).collect());
            }
            total_rows += 1;
        }
        Ok(Self {
            header,
            rows,
            total_rows,
        })
    }

    /// Read all rows.
    pub fn read_all(path: &Path) -> Result<Self, HtmlError> {
        Self::read(path, usize::MAX, |_, _| {})
    }

    /// The index of a column.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// A column as numbers (NaN where empty or not a number).
    pub fn numbers(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.column(name)?;
        Some(
            self.rows
                .iter()
                .map(|r| {
                    r.get(i)
                        .and_then(|s| s.trim().parse().ok())
                        .unwrap_or(f64::NAN)
                })
                .collect(),
        )
    }

    /// The rows formatted for display by [`text::cell`].
    pub fn display_rows(&self) -> Vec<Vec<String>> {
        self.rows
            .iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(i, c)| text::cell(self.header.get(i).map_or("", String::as_str), c))
                    .collect()
            })
            .collect()
    }
}

/// Running mean, standard deviation, minimum and maximum of a column (Welford's algorithm: B. P. Welford,
/// "Note on a method for calculating corrected sums of squares and products", Technometrics 4(3), 1962).
#[derive(Clone, Copy, Debug)]
pub struct Stats {
    pub n: u64,
    pub mean: f64,
    m2: f64,
    pub min: f64,
    pub max: f64,
}

impl Default for Stats {
    fn default() -> Self {
        Self {
            n: 0,
            mean: 0.0,
            m2: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
}

impl Stats {
    /// Add one value (non-finite values are ignored).
    pub fn push(&mut self, x: f64) {
        if !x.is_finite() {
            return;
        }
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }

    /// Sample standard deviation (n - 1 in the denominator); NaN below two values.
    pub fn sd(&self) -> f64 {
        if self.n < 2 {
            f64::NAN
        } else {
            (self.m2 / (self.n - 1) as f64).sqrt()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn stats_of_a_known_sample() {
        let mut s = Stats::default();
        for x in [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0, f64::NAN] {
            s.push(x);
        }
        // Mean 5, sum of squared deviations 32 over 7.
        assert_eq!(s.n, 8);
        assert!((s.mean - 5.0).abs() < 1e-12);
        assert!((s.sd() - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!((s.min, s.max), (2.0, 9.0));
    }

    #[test]
    fn flattening_and_display() {
        let v = json!({"a": {"b": 1, "c": [1.5, 2.25]}, "z": [{"name": "road", "kind": "keep_out"}], "t": null});
        let mut out = vec![];
        flatten("", &v, &mut out);
        let got: Vec<String> = out.iter().map(|(k, v)| format!("{k}={v}")).collect();
        assert_eq!(
            got,
            [
                "a.b=1",
                "a.c=1.5, 2.25",
                "t=none",
                "z[0].kind=keep_out",
                "z[0].name=road"
            ]
        );
    }

    #[test]
    fn numbers_are_formatted_by_their_field() {
        let v = json!({"latitude_deg": 32.9903, "longitude_deg": -106.975, "elevation_m": 1402.08, "n": 80.0});
        assert_eq!(
            display(&v),
            "elevation_m: 1402.1; latitude_deg: 32.990300; longitude_deg: -106.975000; n: 80"
        );
    }

    #[test]
    fn missing_and_wrong_fields_are_named() {
        let v = json!({"apogee": {"altitude_agl_m": "high"}});
        let p = Path::new("summary.json");
        let e = require_number(&v, "/apogee/altitude_agl_m", p, "metres").unwrap_err();
        assert!(e.to_string().contains("apogee.altitude_agl_m"), "{e}");
        assert!(e.to_string().contains("not a number"), "{e}");
        let e = require_number(&v, "/landing/east_m", p, "metres").unwrap_err();
        assert!(e.to_string().contains("missing"), "{e}");
    }
}
