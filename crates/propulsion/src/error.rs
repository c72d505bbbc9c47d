//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong while reading a thrust curve or building a motor.
///
/// Every message names where the problem is (file and line, or the field), the offending
/// value, and what would have been accepted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PropulsionError {
    /// A file could not be read.
    #[error("{path}: cannot read the file: {message}")]
    Io {
        /// The file.
        path: String,
        /// What the operating system said.
        message: String,
    },
    /// A line of a file could not be understood.
    #[error("{path}{}: {message}", line_suffix(*line))]
    Parse {
        /// The file (or the name given to the text being parsed).
        path: String,
        /// One-based line number (0 when the problem concerns the whole file).
        line: usize,
        /// What is wrong, with the offending token and what is accepted.
        message: String,
    },
    /// A value (of a field or of a whole file) is outside what is accepted.
    #[error("{path_or_field}: invalid value `{value}`; accepted: {accepted}")]
    InvalidValue {
        /// The file or the field path, e.g. `grain.outer_radius_m` or `thrust_n[3]`.
        path_or_field: String,
        /// The offending value as text.
        value: String,
        /// What would have been accepted.
        accepted: String,
    },
    /// No motor file of a folder has the OpenRocket digest or the designation asked for
    /// ([`crate::find_motor`]).
    #[error(
        "{dir}: no motor matches {wanted}: {}",
        not_found_detail(*files_read, *skipped, *scan_truncated, nearest)
    )]
    MotorNotFound {
        /// The folder searched.
        dir: String,
        /// The motor asked for: manufacturer and designation, then the OpenRocket digest when
        /// one was given (e.g. `AeroTech H125W, OpenRocket digest 0123`).
        wanted: String,
        /// The nearest designations found, nearest first, each with its file below `dir`
        /// (e.g. `H128W (H128_1.eng)`); empty when the folder holds no motor.
        nearest: Vec<String>,
        /// How many motor files were read.
        files_read: usize,
        /// How many `.eng` and `.rse` files (and folders) could not be used.
        skipped: usize,
        /// The scan stopped at [`crate::motor_library::MAX_SCANNED_ENTRIES`] entries.
        scan_truncated: bool,
    },
}

/// `, line N` for a line number, nothing for 0 (a problem of the whole file).
fn line_suffix(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(", line {line}")
    }
}

/// What the search for a motor found: how many files it read and skipped, whether it stopped
/// early, and the nearest designations (or that there was no motor at all).
fn not_found_detail(
    files_read: usize,
    skipped: usize,
    scan_truncated: bool,
    nearest: &[String],
) -> String {
    let mut found = format!(
        "no motor of the {files_read} file(s) read has this digest or designation (in its \
         header or file name)"
    );
    if skipped > 0 {
        found.push_str(&format!(" ({skipped} skipped)"));
    }
    if scan_truncated {
        found.push_str(&format!(
            " (the scan stopped after {} entries)",
            crate::motor_library::MAX_SCANNED_ENTRIES
        ));
    }
    if nearest.is_empty() {
        found.push_str("; no .eng or .rse motor was found there");
    } else {
        found.push_str(&format!(
            "; the nearest designations found: {}",
            nearest.join(", ")
        ));
    }
    found
}

impl PropulsionError {
    /// Shorthand for [`PropulsionError::InvalidValue`].
    pub(crate) fn invalid(
        path_or_field: impl Into<String>,
        value: impl ToString,
        accepted: impl Into<String>,
    ) -> Self {
        PropulsionError::InvalidValue {
            path_or_field: path_or_field.into(),
            value: value.to_string(),
            accepted: accepted.into(),
        }
    }

    /// Shorthand for [`PropulsionError::Parse`].
    pub(crate) fn parse(path: &str, line: usize, message: impl Into<String>) -> Self {
        PropulsionError::Parse {
            path: path.to_string(),
            line,
            message: message.into(),
        }
    }
}

/// Checks that a value is finite and at least `min` (or strictly above it when `strict`).
pub(crate) fn check_min(
    field: &str,
    value: f64,
    min: f64,
    strict: bool,
) -> Result<(), PropulsionError> {
    let ok = value.is_finite() && if strict { value > min } else { value >= min };
    if ok {
        Ok(())
    } else {
        let op = if strict { ">" } else { ">=" };
        Err(PropulsionError::invalid(
            field,
            value,
            format!("a finite number {op} {min}"),
        ))
    }
}
