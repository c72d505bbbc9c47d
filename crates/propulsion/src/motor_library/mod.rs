//! Finding the thrust-curve file of a motor named in an OpenRocket design.
//!
//! A design (`.ork`) names each motor by manufacturer, designation and OpenRocket digest
//! ([`crate::digest`]). The designation comes from OpenRocket's motor database and often
//! differs from the one in the file's header (the database's `G80T` is a file whose header
//! says `G78`), and one designation can stand for several curves (two Estes `A8` curves), so
//! the digest decides: [`find_motor`] reads every `.eng` and `.rse` file of a folder, with its
//! subfolders (OpenRocket's motor folders and plain ones alike), and chooses the file whose
//! digest equals the design's. Only without a digest, or when no file has it, does it fall
//! back to the designation, and it says so in the [`MotorChoice`].
//!
//! Nothing is cached: each call reads the folder. [`MotorLibrary`] reads it once for several
//! look-ups.
//!
//! The module's files: this one holds the choice ([`find_motor`], [`MotorLibrary::find`]), its
//! result ([`MotorChoice`]) and the error for a motor no file matches; `scan.rs` the reading of
//! a folder and its subfolders within bounds ([`MotorLibrary::scan`]); `names.rs` the names a
//! motor answers to (its designation and file name, normalised), OpenRocket's names and
//! abbreviations of manufacturers, and the edit distance that ranks the nearest designations.

mod names;
mod scan;

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::digest::{remove_delay, MotorDigest, MotorFileFormat};
use crate::error::PropulsionError;
use names::{levenshtein, manufacturer_key, names_of, normalise};

/// At most this many folder entries (files and folders) are looked at in one scan.
pub const MAX_SCANNED_ENTRIES: usize = 100_000;

/// How many near designations an error lists.
const NEAREST_LISTED: usize = 5;

/// How the motor file was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChoiceRule {
    /// Its OpenRocket digest equals the design's.
    Digest,
    /// Its designation (in its header or its file name) equals the design's, after
    /// normalisation; the design gave no digest or no file has it.
    Designation,
}

/// A motor of the folder that was considered besides the one chosen.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Candidate {
    /// The file.
    pub path: PathBuf,
    /// The motor in it, with its digest.
    pub motor: MotorDigest,
    /// Its digest equals the one asked for.
    pub digest_matches: bool,
    /// Its designation equals the one asked for.
    pub designation_matches: bool,
}

/// A file that was passed over, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SkippedFile {
    /// The file or folder.
    pub path: PathBuf,
    /// Why it was not used (the reader's error, its size, ...).
    pub reason: String,
}

/// The motor file chosen for a design's motor.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MotorChoice {
    /// The file chosen: the scanned folder joined with its path below it.
    pub path: PathBuf,
    /// The motor in it, as the file names it, with its digest.
    pub motor: MotorDigest,
    /// How it was chosen.
    pub rule: ChoiceRule,
    /// The manufacturer asked for.
    pub manufacturer: String,
    /// The designation asked for.
    pub designation: String,
    /// The digest asked for (lowercase), if any.
    pub digest: Option<String>,
    /// The file's manufacturer is the one asked for, by OpenRocket's names and abbreviations of
    /// manufacturers (`AT`, `AeroTech` and `RCS/Aerotech` are one).
    pub manufacturer_agrees: bool,
    /// The other motors considered: those with the same digest (for [`ChoiceRule::Digest`]),
    /// then those with the same designation, in the order of preference.
    pub others: Vec<Candidate>,
    /// How many motor files were read.
    pub files_read: usize,
    /// The `.eng` and `.rse` files (and folders) that could not be used.
    pub skipped: Vec<SkippedFile>,
    /// The scan stopped at [`MAX_SCANNED_ENTRIES`] entries.
    pub scan_truncated: bool,
}

impl MotorChoice {
    /// How many files were skipped.
    pub fn skipped_count(&self) -> usize {
        self.skipped.len()
    }

    /// A sentence for the user, e.g. `motor H128W: chose library/H128_x.eng (its OpenRocket
    /// digest equals the design's)`, followed by the other files that had the same digest or
    /// designation.
    pub fn note(&self) -> String {
        let mut note = match self.rule {
            ChoiceRule::Digest => format!(
                "motor {}: chose {} (its OpenRocket digest equals the design's)",
                self.designation,
                self.path.display()
            ),
            ChoiceRule::Designation => {
                let why = match &self.digest {
                    Some(d) => format!("no file has the design's OpenRocket digest {d}"),
                    None => "the design gives no OpenRocket digest".to_string(),
                };
                let wanted = normalise(remove_delay(&self.designation));
                let header = [
                    self.motor.designation.as_str(),
                    self.motor.designation_without_delay(),
                ];
                let by = if header.iter().any(|h| normalise(h) == wanted) {
                    format!("by its designation `{}`", self.motor.designation)
                } else {
                    format!(
                        "by its file name (its header says `{}`)",
                        self.motor.designation
                    )
                };
                format!(
                    "motor {}: chose {} {by} ({why})",
                    self.designation,
                    self.path.display()
                )
            }
        };
        if !self.manufacturer_agrees {
            note.push_str(&format!(
                "; its manufacturer `{}` is not the design's `{}`",
                self.motor.manufacturer, self.manufacturer
            ));
        }
        let list = |pick: &dyn Fn(&Candidate) -> bool| {
            self.others
                .iter()
                .filter(|c| pick(c))
                .map(|c| c.path.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let same_digest = list(&|c| c.digest_matches);
        if !same_digest.is_empty() {
            note.push_str(&format!("; same digest: {same_digest}"));
        }
        let same_name = list(&|c| c.designation_matches && !c.digest_matches);
        if !same_name.is_empty() {
            let what = match self.rule {
                ChoiceRule::Digest => "same designation, another curve",
                ChoiceRule::Designation => "also of this designation",
            };
            note.push_str(&format!("; {what}: {same_name}"));
        }
        note
    }
}

/// Chooses the file of a folder for a design's motor: the one whose OpenRocket digest equals
/// `digest`, else the one whose designation equals `designation` (see the module's
/// description). Among equals, a `.eng` is preferred to an `.rse`, then the first path in
/// lexicographic order; by designation, a file of the same manufacturer comes first.
///
/// Files that cannot be read or are not valid motor files are skipped and listed in the result.
/// Errors: `dir` cannot be read ([`PropulsionError::Io`]); no file matches
/// ([`PropulsionError::MotorNotFound`], which lists the nearest designations found).
pub fn find_motor(
    dir: &Path,
    manufacturer: &str,
    designation: &str,
    digest: Option<&str>,
) -> Result<MotorChoice, PropulsionError> {
    MotorLibrary::scan(dir)?.find(manufacturer, designation, digest)
}

/// The motors of a folder with their digests, read once.
#[derive(Debug, Clone)]
pub struct MotorLibrary {
    dir: PathBuf,
    motors: Vec<(PathBuf, MotorDigest)>,
    files_read: usize,
    skipped: Vec<SkippedFile>,
    truncated: bool,
}

impl MotorLibrary {
    /// The folder scanned.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Every motor read, with its file, in path order.
    pub fn motors(&self) -> &[(PathBuf, MotorDigest)] {
        &self.motors
    }

    /// The files that could not be used.
    pub fn skipped(&self) -> &[SkippedFile] {
        &self.skipped
    }

    /// Chooses a motor as [`find_motor`] does.
    pub fn find(
        &self,
        manufacturer: &str,
        designation: &str,
        digest: Option<&str>,
    ) -> Result<MotorChoice, PropulsionError> {
        let wanted_digest = digest
            .map(|d| d.trim().to_ascii_lowercase())
            .filter(|d| !d.is_empty());
        let wanted_names: Vec<String> = [designation, remove_delay(designation)]
            .iter()
            .map(|d| normalise(d))
            .filter(|d| !d.is_empty())
            .collect();
        let wanted_maker = manufacturer_key(manufacturer);
        let mut candidates: Vec<(Candidate, bool)> = self
            .motors
            .iter()
            .map(|(path, motor)| {
                let candidate = Candidate {
                    path: path.clone(),
                    motor: motor.clone(),
                    digest_matches: wanted_digest.as_deref() == Some(motor.digest.as_str()),
                    designation_matches: names_of(path, motor)
                        .iter()
                        .any(|n| wanted_names.contains(n)),
                };
                let agrees = manufacturer_key(&motor.manufacturer) == wanted_maker;
                (candidate, agrees)
            })
            .filter(|(c, _)| c.digest_matches || c.designation_matches)
            .collect();
        // Preference: digest, then (by designation) the same manufacturer, then .eng, then path.
        let by_digest = candidates.iter().any(|(c, _)| c.digest_matches);
        candidates.sort_by(|(a, a_agrees), (b, b_agrees)| {
            let key = |c: &Candidate, agrees: bool| {
                (
                    !c.digest_matches,
                    !by_digest && !agrees,
                    c.motor.format != MotorFileFormat::Rasp,
                    c.path.clone(),
                )
            };
            key(a, *a_agrees).cmp(&key(b, *b_agrees))
        });
        if candidates.is_empty() {
            return Err(self.no_match(manufacturer, designation, wanted_digest.as_deref()));
        }
        let (chosen, manufacturer_agrees) = candidates.remove(0);
        Ok(MotorChoice {
            path: chosen.path,
            motor: chosen.motor,
            rule: if by_digest {
                ChoiceRule::Digest
            } else {
                ChoiceRule::Designation
            },
            manufacturer: manufacturer.to_string(),
            designation: designation.to_string(),
            digest: wanted_digest,
            manufacturer_agrees,
            others: candidates.into_iter().map(|(c, _)| c).collect(),
            files_read: self.files_read,
            skipped: self.skipped.clone(),
            scan_truncated: self.truncated,
        })
    }

    /// The error for a motor that no file matches, with the nearest designations found.
    fn no_match(
        &self,
        manufacturer: &str,
        designation: &str,
        digest: Option<&str>,
    ) -> PropulsionError {
        let wanted = normalise(designation);
        let mut near: Vec<(usize, String, String)> = self
            .motors
            .iter()
            .map(|(path, motor)| {
                let distance = names_of(path, motor)
                    .iter()
                    .map(|n| levenshtein(&wanted, n))
                    .min()
                    .unwrap_or(usize::MAX);
                let shown = path.strip_prefix(&self.dir).unwrap_or(path);
                (
                    distance,
                    motor.designation.clone(),
                    shown.display().to_string(),
                )
            })
            .collect();
        near.sort();
        let mut listed = HashSet::new();
        let nearest: Vec<String> = near
            .into_iter()
            .filter(|(_, name, _)| listed.insert(name.clone()))
            .take(NEAREST_LISTED)
            .map(|(_, name, file)| format!("{name} ({file})"))
            .collect();
        PropulsionError::MotorNotFound {
            dir: self.dir.display().to_string(),
            wanted: match digest {
                Some(d) => format!("{manufacturer} {designation}, OpenRocket digest {d}"),
                None => format!("{manufacturer} {designation}"),
            },
            nearest,
            files_read: self.files_read,
            skipped: self.skipped.len(),
            scan_truncated: self.truncated,
        }
    }
}
