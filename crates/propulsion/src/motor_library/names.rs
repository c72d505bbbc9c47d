//! The names a motor answers to: its designation and file name compared without case and
//! separators, OpenRocket's names and abbreviations of manufacturers (`AT`, `AeroTech` and
//! `RCS/Aerotech` are one), and the edit distance that ranks the nearest designations when no
//! motor matches.

use std::path::Path;

use crate::digest::MotorDigest;

/// A designation compared without case, spaces, `-` and `_`.
pub(super) fn normalise(designation: &str) -> String {
    designation
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '-' && *c != '_')
        .flat_map(char::to_lowercase)
        .collect()
}

/// The normalised names a motor answers to: its designation as written and without the delay,
/// its file stem and the stem's part before the first `_` (OpenRocket's motor folders name
/// files `<common name>_<thrustcurve.org id>`).
pub(super) fn names_of(path: &Path, motor: &MotorDigest) -> Vec<String> {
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
pub(super) fn levenshtein(a: &str, b: &str) -> usize {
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
pub(super) fn manufacturer_key(name: &str) -> String {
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

    use crate::digest::MotorFileFormat;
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
