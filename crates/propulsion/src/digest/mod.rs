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
//! The module's files: this one holds the digest's data types, their scaling, the hashing
//! ([`Digester`]) and the reading of a file chosen by its extension ([`openrocket_digest`]);
//! `rasp.rs` the `.eng` loader ([`digest_rasp`]); `rocksim.rs` the `.rse` loader
//! ([`digest_rocksim`]); `loader.rs` what both loaders share from `AbstractMotorLoader` (the
//! splitting of a line, the delay of a designation, the sorting and clean-up of a curve); and
//! `java.rs` the behaviours of Java and of `MathUtil` the loaders and the scaling reproduce
//! (number parsing, line ends, whitespace, rounding, the comparison with tolerance).
//!
//! ```
//! use apogee_propulsion::digest::digest_rasp;
//! let eng = "A8 18 70 3 0.003 0.016 Estes\n0.5 5\n1 0\n";
//! let motors = digest_rasp(eng.as_bytes(), "a8.eng")?;
//! assert_eq!(motors[0].digest, "8e6fb7d51ee11a4a56ab77a3467bcffe");
//! # Ok::<(), apogee_propulsion::PropulsionError>(())
//! ```

mod java;
mod loader;
mod rasp;
mod rocksim;

use std::path::Path;

use md5::{Digest as _, Md5};

use crate::error::PropulsionError;
use java::{java_round, java_signum};

pub(crate) use loader::remove_delay;
pub use rasp::digest_rasp;
pub use rocksim::digest_rocksim;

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

#[cfg(test)]
mod tests {
    use super::*;

    pub(super) fn digest_of(parts: &[(DataType, &[f64])]) -> String {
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
}
