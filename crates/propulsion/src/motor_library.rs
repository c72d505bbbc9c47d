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

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::digest::{
    openrocket_digest, remove_delay, MotorDigest, MotorFileFormat, MAX_FILE_BYTES,
};
use crate::error::PropulsionError;

/// At most this many folder entries (files and folders) are looked at in one scan.
pub const MAX_SCANNED_ENTRIES: usize = 100_000;

/// Folders deeper than this below the scanned one are not entered.
const MAX_DEPTH: usize = 32;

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
/// Errors: `dir` cannot be read; no file matches (the error lists the nearest designations
/// found).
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
    /// Reads every `.eng` and `.rse` file (extension in any case) of `dir` and its subfolders.
    /// The scan looks at no more than [`MAX_SCANNED_ENTRIES`] entries, skips files over 16 MiB
    /// and never fails on a bad file; only an unreadable `dir` is an error.
    pub fn scan(dir: &Path) -> Result<Self, PropulsionError> {
        let top = std::fs::read_dir(dir).map_err(|e| PropulsionError::Io {
            path: dir.display().to_string(),
            message: format!("cannot list the motor folder: {e}"),
        })?;
        let mut lib = MotorLibrary {
            dir: dir.to_path_buf(),
            motors: Vec::new(),
            files_read: 0,
            skipped: Vec::new(),
            truncated: false,
        };
        let files = lib.walk(dir, top);
        for (path, size) in files {
            if size > MAX_FILE_BYTES {
                lib.skip(path, format!("{size} bytes, over the limit of 16 MiB"));
                continue;
            }
            match openrocket_digest(&path) {
                Ok(motors) if motors.is_empty() => lib.skip(path, "holds no motor".into()),
                Ok(motors) => {
                    lib.files_read += 1;
                    lib.motors
                        .extend(motors.into_iter().map(|m| (path.clone(), m)));
                }
                Err(e) => lib.skip(path, e.to_string()),
            }
        }
        Ok(lib)
    }

    fn skip(&mut self, path: PathBuf, reason: String) {
        self.skipped.push(SkippedFile { path, reason });
    }

    /// The motor files below `dir` (sorted, with their sizes), within the scan's bounds.
    /// Symbolic links are followed, each folder entered once.
    fn walk(&mut self, dir: &Path, top: std::fs::ReadDir) -> Vec<(PathBuf, u64)> {
        let mut files = Vec::new();
        let mut seen = HashSet::new();
        if let Ok(c) = std::fs::canonicalize(dir) {
            seen.insert(c);
        }
        let mut pending = vec![(top, dir.to_path_buf(), 0usize)];
        let mut entries = 0usize;
        while let Some((listing, folder, depth)) = pending.pop() {
            for entry in listing {
                entries += 1;
                if entries > MAX_SCANNED_ENTRIES {
                    self.truncated = true;
                    pending.clear();
                    break;
                }
                let entry = match entry {
                    Ok(e) => e,
                    Err(e) => {
                        self.skip(
                            folder.clone(),
                            format!("a folder entry cannot be read: {e}"),
                        );
                        continue;
                    }
                };
                let path = entry.path();
                // Follows a symbolic link to what it names.
                let meta = match std::fs::metadata(&path) {
                    Ok(m) => m,
                    Err(e) => {
                        if is_motor_file(&path) {
                            self.skip(path, format!("cannot read the file: {e}"));
                        }
                        continue;
                    }
                };
                if meta.is_dir() {
                    let fresh = std::fs::canonicalize(&path)
                        .map(|c| seen.insert(c))
                        .unwrap_or(false);
                    if !fresh || depth + 1 > MAX_DEPTH {
                        continue;
                    }
                    match std::fs::read_dir(&path) {
                        Ok(listing) => pending.push((listing, path, depth + 1)),
                        Err(e) => self.skip(path, format!("cannot list the folder: {e}")),
                    }
                } else if meta.is_file() && is_motor_file(&path) {
                    files.push((path, meta.len()));
                }
            }
        }
        files.sort();
        files
    }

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
        let asked = match digest {
            Some(d) => format!("{manufacturer} {designation}, OpenRocket digest {d}"),
            None => format!("{manufacturer} {designation}"),
        };
        let mut found = format!(
            "no motor of the {} file(s) read has this digest or designation",
            self.files_read
        );
        if !self.skipped.is_empty() {
            found.push_str(&format!(" ({} skipped)", self.skipped.len()));
        }
        if self.truncated {
            found.push_str(&format!(
                " (the scan stopped after {MAX_SCANNED_ENTRIES} entries)"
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
        PropulsionError::invalid(
            self.dir.display().to_string(),
            asked,
            format!(
                "a motor of this folder with the design's OpenRocket digest or designation \
                 (in its header or file name); {found}"
            ),
        )
    }
}

/// A `.eng` or `.rse` extension, in any case.
fn is_motor_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("eng") || e.eq_ignore_ascii_case("rse"))
}

/// A designation compared without case, spaces, `-` and `_`.
fn normalise(designation: &str) -> String {
    designation
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '-' && *c != '_')
        .flat_map(char::to_lowercase)
        .collect()
}

/// The normalised names a motor answers to: its designation as written and without the delay,
/// its file stem and the stem's part before the first `_` (OpenRocket's motor folders name
/// files `<common name>_<thrustcurve.org id>`).
fn names_of(path: &Path, motor: &MotorDigest) -> Vec<String> {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let prefix = stem.split('_').next().unwrap_or("").to_string();
    [
        motor.designation.as_str(),
        motor.designation_without_delay(),
        stem.as_str(),
        prefix.as_str(),
    ]
    .iter()
    .map(|n| normalise(n))
    .filter(|n| !n.is_empty())
    .collect()
}

/// Edit distance between two strings, by characters.
fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != *cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

/// A manufacturer's name reduced as OpenRocket's `Manufacturer.generateSearchString` does
/// (lower case, runs of other characters than letters and digits as one space), then mapped to
/// the manufacturer's display name when it is one of OpenRocket's known names or abbreviations.
fn manufacturer_key(name: &str) -> String {
    let search = search_string(name);
    if is_aerotech_alias(&search) {
        return "aerotech".to_string();
    }
    MANUFACTURERS
        .iter()
        .find(|(display, aliases)| {
            search_string(display) == search || aliases.iter().any(|a| search_string(a) == search)
        })
        .map(|(display, _)| search_string(display))
        .unwrap_or(search)
}

/// Lower case, with each run of characters other than ASCII letters and digits as one space,
/// trimmed.
fn search_string(name: &str) -> String {
    let lower = name.to_lowercase();
    let mut out = String::new();
    let mut gap = false;
    for c in lower.chars() {
        if c.is_ascii_alphanumeric() {
            if gap && !out.is_empty() {
                out.push(' ');
            }
            gap = false;
            out.push(c);
        } else {
            gap = true;
        }
    }
    out
}

/// AeroTech's many names in OpenRocket: `A`, `AT`, `AERO`, `AEROT`, `AEROTECH`, each also with
/// `-RMS`, `-RCS`, `RCS-` and `-APOGEE`, and `ISP`.
fn is_aerotech_alias(search: &str) -> bool {
    const BASES: [&str; 5] = ["a", "at", "aero", "aerot", "aerotech"];
    if search == "isp" {
        return true;
    }
    let base = search
        .strip_prefix("rcs ")
        .or_else(|| search.strip_suffix(" rms"))
        .or_else(|| search.strip_suffix(" rcs"))
        .or_else(|| search.strip_suffix(" apogee"))
        .unwrap_or(search);
    BASES.contains(&base)
}

/// OpenRocket's other manufacturers: display name (or simple name) and the abbreviations and
/// names it knows them by (`core/src/main/java/info/openrocket/core/motor/Manufacturer.java`).
const MANUFACTURERS: &[(&str, &[&str])] = &[
    (
        "Alpha Hybrid Rocketry",
        &[
            "Alpha Hybrid Rocketry LLC",
            "AHR",
            "ALPHA",
            "ALPHA HYBRID",
            "ALPHA HYBRIDS",
            "ALPHA HYBRIDS ROCKETRY",
        ],
    ),
    ("Animal Motor Works", &["AMW", "AW", "ANIMAL"]),
    ("Apogee", &["AP", "APOG", "P"]),
    (
        "Cesaroni Technology",
        &[
            "Cesaroni Technology Inc.",
            "CES",
            "CESARONI",
            "CESARONI TECHNOLOGY INCORPORATED",
            "CTI",
            "CS",
            "CSR",
            "PRO38",
            "ABC",
        ],
    ),
    (
        "Contrail Rockets",
        &["CR", "CONTR", "CONTRAIL", "CONTRAIL ROCKET"],
    ),
    ("Estes", &["E", "ES"]),
    (
        "Ellis Mountain",
        &[
            "EM",
            "ELLIS",
            "ELLIS MOUNTAIN ROCKET",
            "ELLIS MOUNTAIN ROCKETS",
        ],
    ),
    (
        "Gorilla Rocket Motors",
        &[
            "GR",
            "GORILLA",
            "GORILLA ROCKET",
            "GORILLA ROCKETS",
            "GORILLA MOTOR",
            "GORILLA MOTORS",
            "GORILLA ROCKET MOTOR",
        ],
    ),
    ("HyperTEK", &["H", "HT", "HYPER"]),
    (
        "Kosdon by AeroTech",
        &[
            "K",
            "KBA",
            "K-AT",
            "KOS",
            "KOSDON",
            "KOSDON/AT",
            "KOSDON/AEROTECH",
        ],
    ),
    ("LOC/Precision", &["LOC"]),
    ("Loki Research", &["LOKI", "LR"]),
    (
        "Public Missiles",
        &[
            "Public Missiles, Ltd.",
            "PM",
            "PML",
            "PUBLIC MISSILES LIMITED",
        ],
    ),
    ("Propulsion Polymers", &["PP", "PROP", "PROPULSION"]),
    ("Quest", &["Q", "QU"]),
    ("RATT Works", &["RATT", "RT", "RTW"]),
    ("Roadrunner Rocketry", &["RR", "ROADRUNNER"]),
    ("Rocketvision", &["RV", "ROCKET VISION"]),
    (
        "Sky Ripper Systems",
        &[
            "SR",
            "SRS",
            "SKYR",
            "SKYRIPPER",
            "SKY RIPPER",
            "SKYRIPPER SYSTEMS",
        ],
    ),
    (
        "West Coast Hybrids",
        &["WCH", "WCR", "WEST COAST", "WEST COAST HYBRID"],
    ),
    (
        "WECO Feuerwerk",
        &[
            "WECO",
            "WECO FEUERWERKS",
            "SF",
            "SACHSEN",
            "SACHSEN FEUERWERK",
            "SACHSEN FEUERWERKS",
        ],
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn manufacturers_by_openrocket_names() {
        for (a, b) in [
            ("AT", "AeroTech"),
            ("RCS/Aerotech", "AeroTech"),
            ("AT-RMS", "aerotech"),
            ("AERO", "AeroTech"),
            ("E", "Estes"),
            ("Q", "Quest"),
            ("CTI", "Cesaroni Technology Inc."),
            ("HT", "HyperTEK"),
            ("Some Maker", "some-maker"),
        ] {
            assert_eq!(manufacturer_key(a), manufacturer_key(b), "{a} / {b}");
        }
        assert_ne!(manufacturer_key("Estes"), manufacturer_key("Quest"));
        assert_ne!(manufacturer_key("K"), manufacturer_key("AT"));
    }

    #[test]
    fn designation_normalisation_and_distance() {
        assert_eq!(normalise("H128W-14 a_b"), "h128w14ab");
        assert_eq!(levenshtein("g80t", "g78"), 3);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        let m = MotorDigest {
            manufacturer: "E".into(),
            designation: "B6-0".into(),
            digest: String::new(),
            format: MotorFileFormat::Rasp,
        };
        let names = names_of(Path::new("x/B6_5f42.eng"), &m);
        assert!(names.contains(&"b6".to_string()) && names.contains(&"b65f42".to_string()));
    }
}
