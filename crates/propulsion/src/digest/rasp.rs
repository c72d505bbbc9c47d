//! The RASP `.eng` loader of the digest, after OpenRocket's `RASPMotorLoader`.

use super::java::{java_lines, java_parse_double};
use super::loader::{finalize_thrust_curve, java_split, sort_by_time};
use super::{DataType, Digester, MotorDigest, MotorFileFormat};
use crate::error::PropulsionError;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::digest::tests::digest_of;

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
}
