//! OpenRocket's motor digest: the MD5 fingerprint of a thrust curve that an OpenRocket design
//! (`.ork`) stores in each `<motor>` element's `<digest>`, next to the manufacturer and the
//! designation.
//!
//! The digest is not a hash of the file: it is computed from the curve as OpenRocket loads it,
//! so this module reads `.eng` and `.rse` files with OpenRocket's own rules rather than with the
//! crate's tolerant readers ([`crate::parse_eng`], [`crate::parse_rse`]). Sources (repository
//! openrocket/openrocket, `core/src/main/java/info/openrocket/core/`):
//!
//! - `motor/MotorDigest.java`: the data types, their order and scale factors, the rounding and
//!   the byte layout;
//! - `file/motor/RASPMotorLoader.java`: the `.eng` reader (ISO-8859-1, the 7-field header, the
//!   data that goes into the digest);
//! - `file/motor/RockSimMotorLoader.java`: the `.rse` reader (XML read as UTF-8, grams and
//!   millimetres, `auto-calc-mass` and `auto-calc-cg`);
//! - `file/motor/AbstractMotorLoader.java`: `sortLists`, `finalizeThrustCurve` and
//!   `removeDelay`;
//! - `util/MathUtil.java`: `equals` with its tolerance of 1e-8.
//!
//! What goes into MD5, for each `update(type, values)` in increasing type order: the type's
//! order, the number of values and each value scaled to an integer, all as 32-bit big-endian
//! two's complement integers. The digest is the 16 bytes in lowercase hexadecimal.
//!
//! ```
//! use apogee_propulsion::digest::digest_rasp;
//! let eng = "A8 18 70 3 0.003 0.016 Estes\n0.5 5\n1 0\n";
//! let motors = digest_rasp(eng.as_bytes(), "a8.eng")?;
//! assert_eq!(motors[0].digest, "8e6fb7d51ee11a4a56ab77a3467bcffe");
//! # Ok::<(), apogee_propulsion::PropulsionError>(())
//! ```

use std::path::Path;

use md5::{Digest as _, Md5};

use crate::error::PropulsionError;

/// Files larger than this are not read (no thrust curve comes near it).
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// The format a motor was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MotorFileFormat {
    /// RASP `.eng`.
    Rasp,
    /// RockSim `.rse`.
    RockSim,
}

/// One motor of a thrust-curve file with its OpenRocket digest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MotorDigest {
    /// The manufacturer as written in the file (e.g. `AT`, `Estes`).
    pub manufacturer: String,
    /// The designation as written in the file (e.g. `B6-0`, `G115-13A`).
    pub designation: String,
    /// The OpenRocket digest: 32 lowercase hexadecimal characters.
    pub digest: String,
    /// The format the motor was read from.
    pub format: MotorFileFormat,
}

impl MotorDigest {
    /// The designation as OpenRocket keeps it: without a trailing delay (`-<digits>`, `-P`).
    pub fn designation_without_delay(&self) -> &str {
        remove_delay(&self.designation)
    }
}

/// The kinds of data OpenRocket's digest takes, with their order and scale factor
/// (`MotorDigest.DataType`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DataType {
    /// Times of the points, s (hashed in ms).
    TimeArray,
    /// A few masses, normally the loaded and the burnt-out motor, kg (hashed in 0.1 g).
    MassSpecific,
    /// The mass at each point, kg (hashed in 0.1 g).
    MassPerTime,
    /// A few centre-of-mass positions, m (hashed in mm). No loader uses it.
    CgSpecific,
    /// The centre of mass at each point, m (hashed in mm).
    CgPerTime,
    /// The thrust at each point, N (hashed in mN).
    ForcePerTime,
}

impl DataType {
    /// The type's order: the types must be given in increasing order.
    pub fn order(self) -> i32 {
        match self {
            DataType::TimeArray => 0,
            DataType::MassSpecific => 1,
            DataType::MassPerTime => 2,
            DataType::CgSpecific => 3,
            DataType::CgPerTime => 4,
            DataType::ForcePerTime => 5,
        }
    }

    /// The factor a value is multiplied by before rounding.
    pub fn multiplier(self) -> f64 {
        match self {
            DataType::MassSpecific | DataType::MassPerTime => 10_000.0,
            _ => 1_000.0,
        }
    }

    /// The integer a value is hashed as: nudged away from zero by 1e-11, scaled, nudged again,
    /// rounded half up (Java's `Math.round`) and narrowed to 32 bits (Java's `(int)` of a
    /// `long`).
    pub fn scale(self, value: f64) -> i32 {
        const NUDGE: f64 = 1e-11;
        let v = value + java_signum(value) * NUDGE;
        let v = v * self.multiplier();
        let v = v + java_signum(v) * NUDGE;
        // `as i64` saturates and maps NaN to 0, as Math.round does; `as i32` keeps the low bits.
        java_round(v) as i64 as i32
    }
}

/// Java's `Math.signum`: 0 for ±0 (and NaN for NaN), where Rust's `f64::signum` gives ±1.
fn java_signum(v: f64) -> f64 {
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
fn java_round(v: f64) -> f64 {
    let f = v.floor();
    if v - f >= 0.5 {
        f + 1.0
    } else {
        f
    }
}

/// Builds a digest from data given type by type, as OpenRocket's `MotorDigest` does.
#[derive(Clone)]
pub struct Digester {
    md5: Md5,
    last_order: i32,
}

impl Default for Digester {
    fn default() -> Self {
        Self::new()
    }
}

impl Digester {
    /// An empty digest.
    pub fn new() -> Self {
        Digester {
            md5: Md5::new(),
            last_order: -1,
        }
    }

    /// Adds the values of one data type. Each type may be given once, in increasing
    /// [`DataType::order`]; otherwise nothing is added and an error says so.
    pub fn update(&mut self, kind: DataType, values: &[f64]) -> Result<(), PropulsionError> {
        if kind.order() <= self.last_order {
            return Err(PropulsionError::invalid(
                "motor digest data type",
                format!("{kind:?}"),
                format!(
                    "each data type once, in increasing order (the last one given had order {})",
                    self.last_order
                ),
            ));
        }
        self.last_order = kind.order();
        // A count beyond i32 is impossible for data read within MAX_FILE_BYTES.
        let count = i32::try_from(values.len()).unwrap_or(i32::MAX);
        self.md5.update(kind.order().to_be_bytes());
        self.md5.update(count.to_be_bytes());
        for &v in values {
            self.md5.update(kind.scale(v).to_be_bytes());
        }
        Ok(())
    }

    /// The digest: 32 lowercase hexadecimal characters.
    pub fn finish(self) -> String {
        self.md5
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }
}

/// Reads a `.eng` or `.rse` file (chosen by extension, in any case) and gives each of its motors
/// with its OpenRocket digest. Errors name the file and say what is wrong; a file OpenRocket
/// would refuse is refused.
pub fn openrocket_digest(path: &Path) -> Result<Vec<MotorDigest>, PropulsionError> {
    let name = path.display().to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let format = match ext.as_deref() {
        Some("eng") => MotorFileFormat::Rasp,
        Some("rse") => MotorFileFormat::RockSim,
        _ => {
            return Err(PropulsionError::invalid(
                &name,
                path.extension()
                    .map(|e| e.to_string_lossy().into_owned())
                    .unwrap_or_default(),
                "a file extension .eng (RASP) or .rse (RockSim)",
            ))
        }
    };
    let bytes = read_bounded(path)?;
    match format {
        MotorFileFormat::Rasp => digest_rasp(&bytes, &name),
        MotorFileFormat::RockSim => digest_rocksim(&bytes, &name),
    }
}

/// Reads a whole file of at most [`MAX_FILE_BYTES`].
pub(crate) fn read_bounded(path: &Path) -> Result<Vec<u8>, PropulsionError> {
    use std::io::Read;
    let io = |e: std::io::Error| PropulsionError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(PropulsionError::invalid(
            path.display().to_string(),
            "a file of more than 16 MiB",
            "a thrust-curve file of at most 16 MiB",
        ));
    }
    Ok(bytes)
}

// ------------------------------------------------------------------------------------------
// Java helpers
// ------------------------------------------------------------------------------------------

/// `MathUtil.equals(a, b)`: relative to `b`, absolute near zero. Not symmetric.
fn math_equals(a: f64, b: f64) -> bool {
    const EPSILON: f64 = 1e-8;
    if b.abs() < EPSILON / 2.0 {
        a.abs() < EPSILON / 2.0
    } else {
        (a - b).abs() < EPSILON * b.abs()
    }
}

/// The characters of Java's regular-expression class `\s`.
fn is_java_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\n' | '\u{0b}' | '\u{0c}' | '\r')
}

/// `AbstractMotorLoader.split`: the line cut at runs of `\s`, with no empty pieces.
fn java_split(line: &str) -> Vec<&str> {
    line.split(is_java_space)
        .filter(|s| !s.is_empty())
        .collect()
}

/// `Double.parseDouble`: surrounding characters up to U+0020 are ignored, an optional `d`, `D`,
/// `f` or `F` suffix is accepted, and so are `NaN` and `Infinity`. Hexadecimal literals are not
/// supported (OpenRocket would read them; no thrust-curve file uses them).
fn java_parse_double(text: &str) -> Option<f64> {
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
fn java_lines(text: &str) -> Vec<&str> {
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

// ------------------------------------------------------------------------------------------
// The curve clean-up shared by both loaders
// ------------------------------------------------------------------------------------------

/// `sortLists`: orders the points by time, keeping the order of equal times. The lists in
/// `others` follow the same permutation. Times must not be NaN (both loaders refuse them first).
fn sort_by_time(time: &mut Vec<f64>, others: &mut [&mut Vec<f64>]) {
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
fn finalize_thrust_curve(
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

// ------------------------------------------------------------------------------------------
// RASP (.eng)
// ------------------------------------------------------------------------------------------

/// The motors of a RASP `.eng` file with their digests, read as OpenRocket's `RASPMotorLoader`
/// does. `path_for_errors` names the file in error messages.
///
/// The bytes are ISO-8859-1 (so a UTF-8 byte-order mark is three characters of the header,
/// as in OpenRocket; it is left out of the designation reported). Comment lines are empty or
/// start with `;`; a header has exactly 7 fields
/// (`designation diameter_mm length_mm delays propellant_kg total_kg manufacturer`); data lines
/// have 2 numbers and run to the next line starting with `;`. The digest takes the times, the
/// loaded and burnt-out masses from the header (kg) and the thrusts. A time or thrust written
/// `NaN` is refused (such a curve is of no use to OpenRocket either).
pub fn digest_rasp(
    bytes: &[u8],
    path_for_errors: &str,
) -> Result<Vec<MotorDigest>, PropulsionError> {
    let path = path_for_errors;
    let text: String = bytes.iter().map(|&b| char::from(b)).collect();
    let lines = java_lines(&text);
    let mut motors = Vec::new();
    let mut idx = 0;
    loop {
        while idx < lines.len() && (lines[idx].is_empty() || lines[idx].starts_with(';')) {
            idx += 1;
        }
        if idx == lines.len() {
            break;
        }
        let header_line = idx + 1;
        let header = java_split(lines[idx]);
        if header.len() != 7 {
            return Err(PropulsionError::parse(
                path,
                header_line,
                format!(
                    "a RASP header has 7 fields `designation diameter_mm length_mm delays \
                     propellant_kg total_kg manufacturer`, this line has {}",
                    header.len()
                ),
            ));
        }
        let number = |field: &str, what: &str| {
            java_parse_double(field).ok_or_else(|| {
                PropulsionError::parse(
                    path,
                    header_line,
                    format!("the {what} `{field}` is not a number"),
                )
            })
        };
        number(header[1], "diameter")?;
        number(header[2], "length")?;
        let propellant = number(header[4], "propellant mass")?;
        let total = number(header[5], "total mass")?;
        if propellant > total {
            return Err(PropulsionError::parse(
                path,
                header_line,
                format!("the propellant mass {propellant} kg exceeds the total mass {total} kg"),
            ));
        }
        let designation = header[0]
            .trim_start_matches("\u{ef}\u{bb}\u{bf}")
            .to_string();
        let manufacturer = header[6].to_string();

        let (mut time, mut thrust) = (Vec::new(), Vec::new());
        idx += 1;
        while idx < lines.len() && !lines[idx].starts_with(';') {
            let fields = java_split(lines[idx]);
            match fields.as_slice() {
                [] => {}
                [t, f] => {
                    let value = |s: &str| {
                        java_parse_double(s).filter(|v| !v.is_nan()).ok_or_else(|| {
                            PropulsionError::parse(path, idx + 1, format!("`{s}` is not a number"))
                        })
                    };
                    time.push(value(t)?);
                    thrust.push(value(f)?);
                }
                _ => {
                    return Err(PropulsionError::parse(
                        path,
                        idx + 1,
                        format!(
                            "a RASP data line has 2 numbers `time_s thrust_n`, this line has {} \
                             fields",
                            fields.len()
                        ),
                    ))
                }
            }
            idx += 1;
        }
        if time.len() < 2 {
            return Err(PropulsionError::parse(
                path,
                header_line,
                format!(
                    "motor {designation}: a thrust curve needs at least 2 points, it has {}",
                    time.len()
                ),
            ));
        }
        sort_by_time(&mut time, &mut [&mut thrust]);
        finalize_thrust_curve(&mut time, &mut thrust, &mut []).map_err(|m| {
            PropulsionError::parse(path, header_line, format!("motor {designation}: {m}"))
        })?;

        let mut digester = Digester::new();
        digester.update(DataType::TimeArray, &time)?;
        digester.update(DataType::MassSpecific, &[total, total - propellant])?;
        digester.update(DataType::ForcePerTime, &thrust)?;
        motors.push(MotorDigest {
            manufacturer,
            designation,
            digest: digester.finish(),
            format: MotorFileFormat::Rasp,
        });
    }
    Ok(motors)
}

// ------------------------------------------------------------------------------------------
// RockSim (.rse)
// ------------------------------------------------------------------------------------------

/// The motors of a RockSim `.rse` file with their digests, read as OpenRocket's
/// `RockSimMotorLoader` does. `path_for_errors` names the file in error messages.
///
/// The XML is read as UTF-8 whatever it declares; a document type declaration is refused (no
/// RockSim file has one), and so is a file nesting elements more than 64 deep. `<engine-database>` and `<engine-list>` are
/// transparent; each `<engine>` is a motor with the required attributes `mfg`, `code`, `dia`,
/// `len`, `initWt` and `propWt` (grams) and one `<data>` of `<eng-data t= f= m= cg=/>` points
/// (`m` in grams, `cg` in millimetres). The digest takes the times; the per-point masses when
/// `auto-calc-mass` is `0` or `false` and all of them are numbers, else the loaded and
/// burnt-out masses; the per-point centres of mass likewise for `auto-calc-cg`; then the
/// thrusts.
pub fn digest_rocksim(
    bytes: &[u8],
    path_for_errors: &str,
) -> Result<Vec<MotorDigest>, PropulsionError> {
    let path = path_for_errors;
    let text = String::from_utf8_lossy(bytes);
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    // The parser recurses once per level of nesting: a deeply nested file is refused before it
    // can exhaust the stack.
    if let Some(line) = nesting_beyond(text, MAX_XML_DEPTH) {
        return Err(PropulsionError::parse(
            path,
            line,
            format!("elements nested more than {MAX_XML_DEPTH} deep; a RockSim file nests 5"),
        ));
    }
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_XML_NODES,
    };
    let doc = roxmltree::Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        PropulsionError::parse(path, pos.row as usize, format!("not well-formed XML: {e}"))
    })?;
    collect_engines(doc.root_element())
        .into_iter()
        .map(|engine| rocksim_engine(engine, &doc, path))
        .collect()
}

/// Deepest element nesting accepted in an `.rse` file.
const MAX_XML_DEPTH: usize = 64;

/// Most XML nodes accepted in an `.rse` file (a curve of a thousand points has about 2,000).
const MAX_XML_NODES: u32 = 1_000_000;

/// The line where the elements of an XML text first nest deeper than `limit`, if they do.
/// Counts start and end tags, skipping comments, CDATA sections, processing instructions and
/// declarations and honouring quoted attribute values; malformed text is left to the parser.
fn nesting_beyond(text: &str, limit: usize) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while let Some(offset) = text[i..].find('<') {
        let start = i + offset;
        let rest = &text[start..];
        let skip_to = |end: &str| rest.find(end).map(|e| start + e + end.len());
        let next = if rest.starts_with("<!--") {
            skip_to("-->")
        } else if rest.starts_with("<![CDATA[") {
            skip_to("]]>")
        } else if rest.starts_with("<?") {
            skip_to("?>")
        } else if rest.starts_with("</") || rest.starts_with("<!") {
            if rest.starts_with("</") {
                depth = depth.saturating_sub(1);
            }
            skip_to(">")
        } else {
            let mut quote = None;
            let end = rest.bytes().enumerate().skip(1).find_map(|(j, b)| {
                match quote {
                    Some(q) if b == q => quote = None,
                    Some(_) => {}
                    None if b == b'"' || b == b'\'' => quote = Some(b),
                    None if b == b'>' => return Some(start + j),
                    None => {}
                }
                None
            });
            end.map(|e| {
                if bytes[e - 1] != b'/' {
                    depth += 1;
                }
                e + 1
            })
        };
        if depth > limit {
            return Some(1 + bytes[..start].iter().filter(|&&b| b == b'\n').count());
        }
        i = next?;
    }
    None
}

/// The `<engine>` elements, in document order, found through `<engine-database>` and
/// `<engine-list>` at any depth; other elements are skipped with their content, as OpenRocket's
/// handler does. Iterative, so that deep nesting cannot exhaust the stack.
fn collect_engines<'a, 'i>(root: roxmltree::Node<'a, 'i>) -> Vec<roxmltree::Node<'a, 'i>> {
    let mut engines = Vec::new();
    let mut pending = vec![root];
    while let Some(node) = pending.pop() {
        match node.tag_name().name() {
            "engine" => engines.push(node),
            "engine-database" | "engine-list" => {
                // Reversed onto the stack so that the first child is taken first.
                let children: Vec<_> = node.children().filter(|c| c.is_element()).collect();
                pending.extend(children.into_iter().rev());
            }
            _ => {}
        }
    }
    engines
}

/// An attribute by its local name.
fn attr<'a>(node: roxmltree::Node<'a, '_>, name: &str) -> Option<&'a str> {
    node.attributes()
        .find(|a| a.name() == name)
        .map(|a| a.value())
}

/// One `<engine>`.
fn rocksim_engine(
    engine: roxmltree::Node,
    doc: &roxmltree::Document,
    path: &str,
) -> Result<MotorDigest, PropulsionError> {
    let line = doc.text_pos_at(engine.range().start).row as usize;
    let fail = |message: String| PropulsionError::parse(path, line, message);
    let required = |name: &str| {
        attr(engine, name)
            .ok_or_else(|| fail(format!("<engine> lacks the required attribute `{name}`")))
    };
    let number = |name: &str| -> Result<f64, PropulsionError> {
        let text = required(name)?;
        java_parse_double(text)
            .ok_or_else(|| fail(format!("<engine {name}=\"{text}\">: not a number")))
    };
    let manufacturer = required("mfg")?.to_string();
    let designation = required("code")?.to_string();
    // The diameter and length must be numbers, though neither enters the digest.
    number("dia")?;
    number("len")?;
    let initial = number("initWt")? / 1000.0;
    let propellant = number("propWt")? / 1000.0;
    if propellant > initial {
        return Err(fail(format!(
            "motor {designation}: the propellant mass {} g exceeds the initial mass {} g",
            propellant * 1000.0,
            initial * 1000.0
        )));
    }
    let explicit = |name: &str| {
        attr(engine, name).is_some_and(|v| v == "0" || v.eq_ignore_ascii_case("false"))
    };
    let mut calculate_mass = !explicit("auto-calc-mass");
    let mut calculate_cg = !explicit("auto-calc-cg");

    let mut data = engine
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == "data");
    let Some(points) = data.next() else {
        return Err(fail(format!("motor {designation}: no <data> element")));
    };
    if data.next().is_some() {
        return Err(fail(format!(
            "motor {designation}: more than one <data> element"
        )));
    }
    let (mut time, mut thrust, mut mass, mut cg) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for point in points
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == "eng-data")
    {
        let value = |name: &str| {
            attr(point, name)
                .and_then(java_parse_double)
                .unwrap_or(f64::NAN)
        };
        let (t, f) = (value("t"), value("f"));
        if t.is_nan() || f.is_nan() {
            let row = doc.text_pos_at(point.range().start).row as usize;
            return Err(PropulsionError::parse(
                path,
                row,
                "<eng-data> needs numbers in `t` (s) and `f` (N)",
            ));
        }
        time.push(t);
        thrust.push(f);
        mass.push(value("m") / 1000.0);
        cg.push(value("cg") / 1000.0);
    }
    if time.is_empty() {
        return Err(fail(format!(
            "motor {designation}: <data> has no <eng-data> point"
        )));
    }
    sort_by_time(&mut time, &mut [&mut thrust, &mut mass, &mut cg]);
    calculate_mass |= mass.iter().any(|v| v.is_nan());
    calculate_cg |= cg.iter().any(|v| v.is_nan());
    finalize_thrust_curve(&mut time, &mut thrust, &mut [&mut mass, &mut cg])
        .map_err(|m| fail(format!("motor {designation}: {m}")))?;
    calculate_mass |= mass.iter().any(|v| !v.is_finite());
    calculate_cg |= cg.iter().any(|v| !v.is_finite());
    // When calculated, the mass and the centre of mass do not enter the digest (the masses of
    // the header do), so they are not computed here.

    let mut digester = Digester::new();
    digester.update(DataType::TimeArray, &time)?;
    if calculate_mass {
        digester.update(DataType::MassSpecific, &[initial, initial - propellant])?;
    } else {
        digester.update(DataType::MassPerTime, &mass)?;
    }
    if !calculate_cg {
        digester.update(DataType::CgPerTime, &cg)?;
    }
    digester.update(DataType::ForcePerTime, &thrust)?;
    Ok(MotorDigest {
        manufacturer,
        designation,
        digest: digester.finish(),
        format: MotorFileFormat::RockSim,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn digest_of(parts: &[(DataType, &[f64])]) -> String {
        let mut d = Digester::new();
        for (kind, values) in parts {
            d.update(*kind, values).unwrap();
        }
        d.finish()
    }

    /// `f64` one unit in the last place below `v` (for positive `v`).
    fn next_down(v: f64) -> f64 {
        f64::from_bits(v.to_bits() - 1)
    }

    /// OpenRocket's `MotorDigestTest` (core/src/test/java/info/openrocket/core/motor/): the
    /// integers it expects and the MD5 of their byte layout.
    #[test]
    fn openrocket_motor_digest_test_vector() {
        let time = [0.0, 0.123456789, 0.4115, next_down(next_down(1.4445))];
        let mass = [0.54321, 0.43211];
        let force = [0.0, 0.2345678, 9999.3335, 0.0];
        let ints = |kind: DataType, v: &[f64]| v.iter().map(|&x| kind.scale(x)).collect::<Vec<_>>();
        assert_eq!(ints(DataType::TimeArray, &time), [0, 123, 412, 1445]);
        assert_eq!(ints(DataType::MassSpecific, &mass), [5432, 4321]);
        assert_eq!(ints(DataType::ForcePerTime, &force), [0, 235, 9_999_334, 0]);
        // The expected bytes, written out independently of the digester.
        let mut bytes = Vec::new();
        for (order, values) in [
            (0, vec![0, 123, 412, 1445]),
            (1, vec![5432, 4321]),
            (5, vec![0, 235, 9_999_334, 0]),
        ] {
            bytes.extend_from_slice(&i32::to_be_bytes(order));
            bytes.extend_from_slice(&i32::to_be_bytes(values.len() as i32));
            for v in values {
                bytes.extend_from_slice(&i32::to_be_bytes(v));
            }
        }
        let expected: String = Md5::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(expected, "76628677add360d7679759e37b4f4caf");
        let got = digest_of(&[
            (DataType::TimeArray, &time),
            (DataType::MassSpecific, &mass),
            (DataType::ForcePerTime, &force),
        ]);
        assert_eq!(got, expected);
    }

    /// The two nudges by 1e-11 are what turns 1444.4999999999998 ms into 1445.
    #[test]
    fn nudges_carry_a_value_just_below_a_half_up() {
        let v = next_down(next_down(1.4445));
        assert_eq!(java_round(v * 1000.0), 1444.0);
        assert_eq!(DataType::TimeArray.scale(v), 1445);
    }

    /// Java's `Math.round` is floor(v + 1/2) computed exactly: the largest double below one
    /// half rounds to 0 (the naive `(v + 0.5).floor()` gives 1, as v + 0.5 rounds to 1.0), and
    /// ties go toward +∞ (`f64::round` takes -2.5 to -3, Java to -2).
    #[test]
    fn java_rounding() {
        let below_half = 0.49999999999999994;
        assert_eq!((below_half + 0.5_f64).floor(), 1.0);
        assert_eq!(java_round(below_half), 0.0);
        assert_eq!(java_round(-2.5), -2.0);
        assert_eq!((-2.5_f64).round(), -3.0);
        assert_eq!(java_round(2.5), 3.0);
        assert_eq!(java_round(-2.5000000000000004), -3.0);
        // NaN and the infinities: Math.round gives 0 and the long limits; (int) keeps the low
        // 32 bits of those (0, -1 for Long.MAX_VALUE, 0 for Long.MIN_VALUE).
        assert_eq!(DataType::ForcePerTime.scale(f64::NAN), 0);
        assert_eq!(DataType::ForcePerTime.scale(f64::INFINITY), -1);
        assert_eq!(DataType::ForcePerTime.scale(f64::NEG_INFINITY), 0);
        // Beyond 32 bits the value wraps: 2^32 + 5 ms keeps 5.
        assert_eq!(DataType::TimeArray.scale(4_294_967.301), 5);
    }

    /// Java's `Math.signum(±0)` is ±0, Rust's `f64::signum(±0)` is ±1: a zero must not be
    /// nudged.
    #[test]
    fn java_signum_of_zero_is_zero() {
        assert_eq!(java_signum(0.0), 0.0);
        assert_eq!(java_signum(-0.0), 0.0);
        assert_eq!(0.0_f64.signum(), 1.0);
        assert_eq!(java_signum(-3.0), -1.0);
        assert!(java_signum(f64::NAN).is_nan());
        // With the nudge of Rust's signum a zero would enter the scaling as 1e-11.
        assert_eq!(0.0 + java_signum(0.0) * 1e-11, 0.0);
        assert_eq!(DataType::TimeArray.scale(-0.0), 0);
        // A value at a tie is nudged away from zero before the rounding, so a negative one
        // rounds away from zero too: -2.5 mN is hashed as -3.
        assert_eq!(DataType::ForcePerTime.scale(-0.0025), -3);
        assert_eq!(DataType::ForcePerTime.scale(0.0025), 3);
    }

    #[test]
    fn data_types_must_come_in_increasing_order() {
        let mut d = Digester::new();
        d.update(DataType::MassSpecific, &[1.0]).unwrap();
        assert!(d.update(DataType::TimeArray, &[0.0]).is_err());
        assert!(d.update(DataType::MassSpecific, &[0.0]).is_err());
        d.update(DataType::ForcePerTime, &[0.0]).unwrap();
    }

    /// The worked example: ints [0, 500, 1000], [160, 130], [0, 5000, 0]; the (0, 0) point is
    /// inserted when the file does not give it.
    #[test]
    fn rasp_example_and_inserted_zero_point() {
        let with_zero = "; Estes A8\nA8 18 70 3 0.003 0.016 Estes\n0 0\n0.5 5\n1 0\n";
        let without = "A8 18 70 3 0.003 0.016 Estes\r\n   0.5 5\r\n1 0";
        let expected = digest_of(&[
            (DataType::TimeArray, &[0.0, 0.5, 1.0]),
            (DataType::MassSpecific, &[0.016, 0.016 - 0.003]),
            (DataType::ForcePerTime, &[0.0, 5.0, 0.0]),
        ]);
        assert_eq!(expected, "8e6fb7d51ee11a4a56ab77a3467bcffe");
        for text in [with_zero, without] {
            let m = digest_rasp(text.as_bytes(), "a8.eng").unwrap();
            assert_eq!(m.len(), 1);
            assert_eq!(m[0].digest, expected);
            assert_eq!(
                (m[0].designation.as_str(), m[0].manufacturer.as_str()),
                ("A8", "Estes")
            );
        }
    }

    /// OpenRocket's loader fixture `test2.rse` (core/src/test/resources/file/motor/) and the
    /// digest its `TestMotorLoader` expects (DIGEST2).
    #[test]
    fn openrocket_test2_rse() {
        let m = digest_rocksim(TEST2_RSE.as_bytes(), "test2.rse").unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].digest, "6a41f0f10b7283793eb0e6b389753729");
        assert_eq!(m[0].designation, "G115-13A");
        // `-13A` is not a delay by OpenRocket's rule (digits or P only).
        assert_eq!(m[0].designation_without_delay(), "G115-13A");
        assert_eq!(m[0].manufacturer, "Cesaroni Technology Inc.");
        assert_eq!(m[0].format, MotorFileFormat::RockSim);
    }

    /// Values a C++ port of the digest checks against OpenRocket (secondary evidence): the A8
    /// as RockSim XML, unsorted, with explicit but unusable masses, and with two points at t = 0.
    #[test]
    fn rocksim_variants() {
        let engine = |attrs: &str, points: &str| {
            format!(
                "<engine-database><engine-list><engine mfg=\"Estes\" code=\"A8\" dia=\"18\" \
                 len=\"70\" initWt=\"16\" propWt=\"3\" {attrs}><data>{points}</data></engine>\
                 </engine-list></engine-database>"
            )
        };
        let digest = |xml: String| {
            digest_rocksim(xml.as_bytes(), "x.rse").unwrap()[0]
                .digest
                .clone()
        };
        let a8 = "8e6fb7d51ee11a4a56ab77a3467bcffe";
        let pts =
            "<eng-data t=\"0\" f=\"0\"/><eng-data t=\"0.5\" f=\"5\"/><eng-data t=\"1\" f=\"0\"/>";
        assert_eq!(digest(engine("", pts)), a8);
        let unsorted =
            "<eng-data t=\"1\" f=\"0\"/><eng-data t=\"0\" f=\"0\"/><eng-data t=\"0.5\" f=\"5\"/>";
        assert_eq!(digest(engine("", unsorted)), a8);
        let unusable = "<eng-data t=\"0\" f=\"0\" cg=\"x\"/><eng-data t=\"0.5\" f=\"5\" m=\"2\" \
                        cg=\"35\"/><eng-data t=\"1\" f=\"0\" m=\"1\" cg=\"35\"/>";
        assert_eq!(
            digest(engine(
                "auto-calc-mass=\"0\" auto-calc-cg=\"false\"",
                unusable
            )),
            a8
        );
        let double_zero =
            "<eng-data t=\"0\" f=\"0\"/><eng-data t=\"0\" f=\"5\"/><eng-data t=\"1\" f=\"0\"/>";
        assert_eq!(
            digest(engine("", double_zero)),
            "015d41ee8ca9dba40ba6182ccfb074c6"
        );
    }

    /// With explicit masses and centres of mass, two points at t = 0 leave those lists one
    /// longer than the times (OpenRocket drops the first point from time and thrust only), and
    /// the longer lists are hashed.
    #[test]
    fn rocksim_explicit_mass_keeps_the_longer_lists() {
        let xml = "<engine mfg=\"M\" code=\"X1\" dia=\"18\" len=\"70\" initWt=\"16\" propWt=\"3\" \
                   auto-calc-mass=\"0\" auto-calc-cg=\"0\"><data>\
                   <eng-data t=\"0\" f=\"0\" m=\"3\" cg=\"30\"/>\
                   <eng-data t=\"0\" f=\"5\" m=\"2.9\" cg=\"31\"/>\
                   <eng-data t=\"1\" f=\"0\" m=\"0\" cg=\"40\"/></data></engine>";
        let got = digest_rocksim(xml.as_bytes(), "x.rse").unwrap();
        let expected = digest_of(&[
            (DataType::TimeArray, &[0.0, 1.0]),
            (DataType::MassPerTime, &[0.003, 0.0029, 0.0]),
            (DataType::CgPerTime, &[0.030, 0.031, 0.040]),
            (DataType::ForcePerTime, &[5.0, 0.0]),
        ]);
        assert_eq!(got[0].digest, expected);
    }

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
        assert_eq!(java_split("\t a  b\u{0b}c "), ["a", "b", "c"]);
        // A no-break space (ISO-8859-1 0xA0) is not Java whitespace.
        assert_eq!(java_split("a\u{a0}b"), ["a\u{a0}b"]);
        assert_eq!(remove_delay("B6-0"), "B6");
        assert_eq!(remove_delay("I59WN-P"), "I59WN");
        assert_eq!(remove_delay("2800CC172L-L540"), "2800CC172L-L540");
        assert_eq!(remove_delay("G115-13A"), "G115-13A");
    }

    #[test]
    fn rasp_errors_name_the_file_and_line() {
        let cases = [
            ("A8 18 70 3 0.003 Estes\n0.5 5\n", 1, "7 fields"),
            ("A8 18 70 3 0.003 0.016 Estes\n0.5 5 3\n", 2, "2 numbers"),
            (
                "A8 18 70 3 0.003 0.016 Estes\n0.5 5\n",
                1,
                "at least 2 points",
            ),
            ("A8 18 70 3 0.03 0.016 Estes\n0.5 5\n1 0\n", 1, "exceeds"),
            (
                "A8 18 70 3 0.003 0.016 Estes\n0.5 x\n1 0\n",
                2,
                "not a number",
            ),
            ("\u{feff}; BOM\n0 0\n", 1, "7 fields"),
        ];
        for (text, line, what) in cases {
            let err = digest_rasp(text.as_bytes(), "m.eng").unwrap_err();
            let msg = err.to_string();
            assert!(msg.starts_with(&format!("m.eng, line {line}: ")), "{msg}");
            assert!(msg.contains(what), "{msg}");
        }
    }

    #[test]
    fn rasp_several_motors() {
        let text = "; one\nA8 18 70 3 0.003 0.016 Estes\n0.5 5\n1 0\n;two\n\
                    B6-0 18 70 0 0.006 0.02 E\n0.2 10\n0.9 0\n";
        let m = digest_rasp(text.as_bytes(), "two.eng").unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].digest, "8e6fb7d51ee11a4a56ab77a3467bcffe");
        assert_eq!(m[1].designation, "B6-0");
        assert_eq!(m[1].designation_without_delay(), "B6");
        assert_ne!(m[0].digest, m[1].digest);
    }

    #[test]
    fn rocksim_errors() {
        let cases = [
            ("<engine-database>", "XML"),
            (
                "<engine mfg=\"E\" code=\"A8\" dia=\"18\" len=\"70\" initWt=\"16\"/>",
                "propWt",
            ),
            (
                "<engine mfg=\"E\" code=\"A8\" dia=\"18\" len=\"70\" initWt=\"16\" propWt=\"3\"/>",
                "<data>",
            ),
            (
                "<engine mfg=\"E\" code=\"A8\" dia=\"18\" len=\"70\" initWt=\"16\" propWt=\"3\">\
                 <data><eng-data t=\"x\" f=\"1\"/></data></engine>",
                "`t`",
            ),
        ];
        for (xml, what) in cases {
            let msg = digest_rocksim(xml.as_bytes(), "m.rse")
                .unwrap_err()
                .to_string();
            assert!(msg.starts_with("m.rse"), "{msg}");
            assert!(msg.contains(what), "{msg}");
        }
        // Engines are found through nested lists, in document order, and at any depth.
        let a8 = "<engine mfg=\"E\" code=\"A8\" dia=\"18\" len=\"70\" initWt=\"16\" \
                  propWt=\"3\"><data><eng-data t=\"0.5\" f=\"5\"/><eng-data t=\"1\" f=\"0\"/>\
                  </data></engine>";
        let b6 = a8.replace("A8", "B6");
        let deep = 50;
        let xml = format!(
            "{}{a8}<engine-list>{b6}</engine-list><other>{a8}</other>{}",
            "<engine-list>".repeat(deep),
            "</engine-list>".repeat(deep)
        );
        let names: Vec<String> = digest_rocksim(xml.as_bytes(), "m.rse")
            .unwrap()
            .into_iter()
            .map(|m| m.designation)
            .collect();
        assert_eq!(names, ["A8", "B6"]);
        // Far deeper nesting is refused before the parser sees it (it would exhaust the stack).
        let xml = format!("{}{a8}", "<engine-list>".repeat(100_000));
        let msg = digest_rocksim(xml.as_bytes(), "m.rse")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("nested more than 64 deep"), "{msg}");
        let nested = "<a x='>'><!-- <b> --><b/><c><![CDATA[<d>]]></c></a>";
        assert_eq!(nesting_beyond(nested, 2), None);
        assert_eq!(nesting_beyond(nested, 1), Some(1));
        assert_eq!(nesting_beyond("<a>\n<b>\n<c>", 2), Some(3));
        // Another root element holds no motor.
        assert!(digest_rocksim(b"<other/>", "m.rse").unwrap().is_empty());
    }

    /// OpenRocket's test2.rse.
    const TEST2_RSE: &str = r#"<engine-database>
  <engine-list>
    <engine  mfg="Cesaroni Technology Inc." code="G115-13A" Type="reloadable" dia="38."
len="127." initWt="195." propWt="61.8" delays="13" auto-calc-mass="1"
auto-calc-cg="1" avgThrust="113.512" peakThrust="131.895" throatDia="0."
exitDia="0." Itot="140.755" burn-time="1.24" massFrac="31.69" Isp="232.25"
tDiv="10" tStep="-1." tFix="1" FDiv="10" FStep="-1." FFix="1" mDiv="10"
mStep="-1." mFix="1" cgDiv="10" cgStep="-1." cgFix="1">
    <data>
      <eng-data  t="0." f="0." m="61.8" cg="63.5"/>
      <eng-data  t="0.00787402" f="10.3447" m="61.7821" cg="63.5"/>
      <eng-data  t="0.0183727" f="117.671" m="61.4871" cg="63.5"/>
      <eng-data  t="0.0209974" f="128.447" m="61.3453" cg="63.5"/>
      <eng-data  t="0.0446194" f="131.895" m="59.9952" cg="63.5"/>
      <eng-data  t="0.0577428" f="125.861" m="59.2526" cg="63.5"/>
      <eng-data  t="0.0629921" f="119.395" m="58.97" cg="63.5"/>
      <eng-data  t="0.0787402" f="113.792" m="58.1638" cg="63.5"/>
      <eng-data  t="0.107612" f="115.947" m="56.7077" cg="63.5"/>
      <eng-data  t="0.149606" f="118.964" m="54.542" cg="63.5"/>
      <eng-data  t="0.188976" f="119.395" m="52.4819" cg="63.5"/>
      <eng-data  t="0.233596" f="121.981" m="50.1176" cg="63.5"/>
      <eng-data  t="0.278215" f="122.412" m="47.7237" cg="63.5"/>
      <eng-data  t="0.322835" f="122.843" m="45.3213" cg="63.5"/>
      <eng-data  t="0.380577" f="123.274" m="42.2014" cg="63.5"/>
      <eng-data  t="0.440945" f="122.843" m="38.9398" cg="63.5"/>
      <eng-data  t="0.480315" f="123.274" m="36.8126" cg="63.5"/>
      <eng-data  t="0.540682" f="122.843" m="33.5509" cg="63.5"/>
      <eng-data  t="0.590551" f="122.412" m="30.866" cg="63.5"/>
      <eng-data  t="0.622047" f="120.688" m="29.1851" cg="63.5"/>
      <eng-data  t="0.67979" f="120.257" m="26.1308" cg="63.5"/>
      <eng-data  t="0.734908" f="119.395" m="23.231" cg="63.5"/>
      <eng-data  t="0.790026" f="117.671" m="20.3625" cg="63.5"/>
      <eng-data  t="0.845144" f="116.809" m="17.5253" cg="63.5"/>
      <eng-data  t="0.88189" f="116.378" m="15.6442" cg="63.5"/>
      <eng-data  t="0.929134" f="113.361" m="13.2615" cg="63.5"/>
      <eng-data  t="0.979003" f="113.361" m="10.7794" cg="63.5"/>
      <eng-data  t="1.0315" f="111.206" m="8.19152" cg="63.5"/>
      <eng-data  t="1.07087" f="108.188" m="6.29532" cg="63.5"/>
      <eng-data  t="1.11286" f="108.188" m="4.30052" cg="63.5"/>
      <eng-data  t="1.16535" f="106.033" m="1.83186" cg="63.5"/>
      <eng-data  t="1.18373" f="112.499" m="0.95044" cg="63.5"/>
      <eng-data  t="1.18635" f="96.5506" m="0.829987" cg="63.5"/>
      <eng-data  t="1.19685" f="81.0335" m="0.420696" cg="63.5"/>
      <eng-data  t="1.2021" f="51.7235" m="0.267708" cg="63.5"/>
      <eng-data  t="1.2126" f="30.172" m="0.0789575" cg="63.5"/>
      <eng-data  t="1.21522" f="16.8101" m="0.0518866" cg="63.5"/>
      <eng-data  t="1.21785" f="7.75853" m="0.0377303" cg="63.5"/>
      <eng-data  t="1.24" f="0." m="0." cg="63.5"/>
    </data>
  </engine>
</engine-list>
</engine-database>
"#;
}
