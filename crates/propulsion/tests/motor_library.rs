//! Choosing a design's motor file from a folder: by OpenRocket digest first, by designation
//! otherwise; on folders made here, and on the reference data's motor folder against every
//! motor of OpenRocket's 17 example designs.

use apogee_propulsion::digest::{digest_rasp, MotorFileFormat};
use apogee_propulsion::{find_motor, openrocket_digest, ChoiceRule, MotorLibrary, PropulsionError};
use std::collections::{BTreeMap, BTreeSet};
use std::io::Read;
use std::path::{Path, PathBuf};

/// A fresh folder under the system's temporary folder, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "apogee-motor-library-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Folder(dir)
    }

    fn write(&self, rel: &str, text: &str) -> PathBuf {
        let path = self.0.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        path
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The A8 of the digest's worked example, as RASP and as RockSim XML (same data: same digest).
const A8_ENG: &str = "; Estes A8\nA8 18 70 3 0.003 0.016 Estes\n0.5 5\n1 0\n";
const A8_RSE: &str = "<engine-database><engine-list><engine mfg=\"Estes\" code=\"A8\" dia=\"18\" \
                      len=\"70\" initWt=\"16\" propWt=\"3\"><data><eng-data t=\"0\" f=\"0\"/>\
                      <eng-data t=\"0.5\" f=\"5\"/><eng-data t=\"1\" f=\"0\"/></data></engine>\
                      </engine-list></engine-database>";
const A8_DIGEST: &str = "8e6fb7d51ee11a4a56ab77a3467bcffe";
/// Another A8 curve.
const A8_OTHER_ENG: &str = "A8 18 70 3 0.0033 0.0163 E\n0.2 9\n0.7 0\n";

#[test]
fn digest_match_prefers_the_eng_of_a_twin_and_lists_the_others() {
    let f = Folder::new("twin");
    f.write("Estes/A8_b.rse", A8_RSE);
    f.write("Estes/A8_c.eng", A8_ENG);
    f.write("A8_a.eng", A8_OTHER_ENG);
    f.write("readme.txt", "not a motor");
    let choice = find_motor(&f.0, "Estes", "A8", Some(A8_DIGEST)).unwrap();
    assert_eq!(choice.rule, ChoiceRule::Digest);
    assert_eq!(choice.path, f.0.join("Estes/A8_c.eng"));
    assert_eq!(choice.motor.digest, A8_DIGEST);
    assert_eq!(choice.motor.format, MotorFileFormat::Rasp);
    assert!(choice.manufacturer_agrees);
    assert_eq!(choice.files_read, 3);
    assert_eq!(choice.skipped_count(), 0);
    // The .rse twin first (same digest), then the other curve of the same designation.
    let others: Vec<(PathBuf, bool, bool)> = choice
        .others
        .iter()
        .map(|c| (c.path.clone(), c.digest_matches, c.designation_matches))
        .collect();
    assert_eq!(
        others,
        [
            (f.0.join("Estes/A8_b.rse"), true, true),
            (f.0.join("A8_a.eng"), false, true)
        ]
    );
    let note = choice.note();
    assert!(
        note.starts_with(&format!(
            "motor A8: chose {} (its OpenRocket digest equals the design's)",
            f.0.join("Estes/A8_c.eng").display()
        )),
        "{note}"
    );
    assert!(
        note.contains("same digest: ") && note.contains("A8_b.rse"),
        "{note}"
    );
    assert!(note.contains("same designation, another curve: "), "{note}");
    // The digest may be given in capitals; the other curve is found by its own digest.
    let other = digest_rasp(A8_OTHER_ENG.as_bytes(), "x").unwrap()[0]
        .digest
        .clone();
    let c = find_motor(&f.0, "Estes", "A8", Some(&other.to_uppercase())).unwrap();
    assert_eq!((c.rule, c.path), (ChoiceRule::Digest, f.0.join("A8_a.eng")));
}

#[test]
fn equal_files_are_chosen_by_path() {
    let f = Folder::new("paths");
    f.write("b/A8.eng", A8_ENG);
    f.write("a/z/A8.ENG", A8_ENG);
    f.write("a/A8.rse", A8_RSE);
    let c = find_motor(&f.0, "Estes", "A8", Some(A8_DIGEST)).unwrap();
    assert_eq!(c.path, f.0.join("a/z/A8.ENG"));
    assert_eq!(c.others.len(), 2);
    assert_eq!(c.others[0].path, f.0.join("b/A8.eng"));
}

#[test]
fn designation_fallback_says_so() {
    let f = Folder::new("fallback");
    // OpenRocket's database calls this motor G80T, its header says G78: only the file name
    // carries the design's designation.
    f.write(
        "G80T_44a.eng",
        "G78 29 124 7 0.0625 0.125 RCS/Aerotech\n0.1 80\n1.5 0\n",
    );
    f.write("Q/D12.eng", "D12 24 70 5 0.021 0.044 Q\n0.1 20\n1.6 0\n");
    f.write("E/D12.eng", "D12-5 24 70 5 0.021 0.043 E\n0.1 20\n1.7 0\n");

    // No digest given.
    let c = find_motor(&f.0, "AeroTech", "G80T", None).unwrap();
    assert_eq!(c.rule, ChoiceRule::Designation);
    assert_eq!(c.path, f.0.join("G80T_44a.eng"));
    assert!(c.manufacturer_agrees, "RCS/Aerotech is AeroTech");
    assert!(
        c.note()
            .contains("by its file name (its header says `G78`)"),
        "{}",
        c.note()
    );
    assert!(
        c.note().contains("the design gives no OpenRocket digest"),
        "{}",
        c.note()
    );

    // A digest no file has: by designation, the design's manufacturer first (E is Estes),
    // whatever the paths' order; the header's delay is not part of the designation.
    let missing = "00000000000000000000000000000000";
    let c = find_motor(&f.0, "Estes", "d-12", Some(missing)).unwrap();
    assert_eq!(c.rule, ChoiceRule::Designation);
    assert_eq!(c.path, f.0.join("E/D12.eng"));
    assert!(c.manufacturer_agrees);
    assert_eq!(c.others.len(), 1);
    assert_eq!(c.others[0].path, f.0.join("Q/D12.eng"));
    let note = c.note();
    assert!(
        note.contains(&format!(
            "no file has the design's OpenRocket digest {missing}"
        )),
        "{note}"
    );
    assert!(note.contains("also of this designation: "), "{note}");

    // No file of the manufacturer: still chosen by designation, and the note says whose it is.
    let c = find_motor(&f.0, "Apogee", "D12", None).unwrap();
    assert!(!c.manufacturer_agrees);
    assert!(
        c.note().contains("is not the design's `Apogee`"),
        "{}",
        c.note()
    );
}

#[test]
fn no_match_lists_the_nearest_designations() {
    let f = Folder::new("nomatch");
    f.write(
        "G80_44a.eng",
        "G78 29 124 7 0.0625 0.125 AT\n0.1 80\n1.5 0\n",
    );
    f.write(
        "H128_1.eng",
        "H128W 29 194 6 0.094 0.206 AT\n0.1 150\n1.4 0\n",
    );
    f.write("K550_1.eng", "K550W 54 410 0 0.9 1.5 AT\n0.1 600\n3 0\n");
    f.write("bad.eng", "this is not a motor\n");
    let err = find_motor(&f.0, "AeroTech", "H125W", Some("0123")).unwrap_err();
    let PropulsionError::MotorNotFound {
        dir,
        wanted,
        nearest,
        files_read,
        skipped,
        scan_truncated,
    } = &err
    else {
        panic!("{err:?}");
    };
    assert_eq!(dir, &f.0.display().to_string());
    assert_eq!(wanted, "AeroTech H125W, OpenRocket digest 0123");
    assert_eq!((*files_read, *skipped, *scan_truncated), (3, 1, false));
    assert_eq!(nearest[0], "H128W (H128_1.eng)", "{err}");
    let msg = err.to_string();
    assert!(
        msg.starts_with(&format!(
            "{}: no motor matches AeroTech H125W, OpenRocket digest 0123: ",
            f.0.display()
        )),
        "{msg}"
    );
    assert!(
        msg.contains("3 file(s) read") && msg.contains("(1 skipped)"),
        "{msg}"
    );
    assert!(
        msg.contains("the nearest designations found: H128W (H128_1.eng), "),
        "{msg}"
    );

    let empty = Folder::new("empty");
    let err = find_motor(&empty.0, "AeroTech", "H125W", None).unwrap_err();
    assert!(
        matches!(&err, PropulsionError::MotorNotFound { nearest, files_read: 0, .. } if nearest.is_empty()),
        "{err:?}"
    );
    assert!(
        err.to_string().contains("no .eng or .rse motor was found"),
        "{err}"
    );
}

#[test]
fn an_unreadable_folder_is_an_error_naming_it() {
    let missing = std::env::temp_dir().join("apogee-motor-library-no-such-folder");
    let err = find_motor(&missing, "Estes", "A8", None).unwrap_err();
    match &err {
        PropulsionError::Io { path, .. } => assert_eq!(path, &missing.display().to_string()),
        other => panic!("{other:?}"),
    }
    assert!(
        err.to_string().contains("cannot list the motor folder"),
        "{err}"
    );
}

#[test]
fn bad_files_are_skipped_and_counted() {
    let f = Folder::new("skipped");
    f.write("A8.eng", A8_ENG);
    f.write("broken.eng", "A8 18 70 3 0.003 0.016 Estes\n0.5 five\n");
    f.write("broken.rse", "<engine-database><engine");
    f.write("empty.eng", "; only a comment\n");
    f.write("binary.rse", "\u{0}\u{1}\u{2}");
    // Larger than 16 MiB: not read at all (sparse, so it costs no disk).
    let big = f.0.join("huge.eng");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(17 * 1024 * 1024)
        .unwrap();
    let c = find_motor(&f.0, "Estes", "A8", Some(A8_DIGEST)).unwrap();
    assert_eq!(c.path, f.0.join("A8.eng"));
    assert_eq!(c.files_read, 1);
    assert_eq!(c.skipped_count(), 5);
    let reasons: BTreeMap<String, String> = c
        .skipped
        .iter()
        .map(|s| {
            let name = s.path.file_name().unwrap().to_string_lossy().into_owned();
            (name, s.reason.clone())
        })
        .collect();
    assert!(reasons["huge.eng"].contains("16 MiB"), "{reasons:?}");
    assert!(reasons["empty.eng"].contains("no motor"), "{reasons:?}");
    assert!(reasons["broken.eng"].contains("line 2"), "{reasons:?}");
    assert!(reasons["broken.rse"].contains("XML"), "{reasons:?}");
    assert!(!c.scan_truncated);
}

#[cfg(unix)]
#[test]
fn a_folder_linked_into_itself_is_entered_once() {
    let f = Folder::new("cycle");
    f.write("sub/A8.eng", A8_ENG);
    std::os::unix::fs::symlink(&f.0, f.0.join("sub/loop")).unwrap();
    let lib = MotorLibrary::scan(&f.0).unwrap();
    assert_eq!(lib.motors().len(), 1);
}

// ------------------------------------------------------------------------------------------
// The reference data
// ------------------------------------------------------------------------------------------

/// Every distinct (manufacturer, designation, digest) of the `<motor>` elements of the 17
/// example designs of OpenRocket 24.12 (library/openrocket/examples), with the files of
/// library/motors whose OpenRocket digest equals it: all the files with that digest. Found by
/// computing the digest of every file independently of this crate (an implementation of the
/// same OpenRocket rules in Python).
const EXPECTED: &[(&str, &str, &str, &[&str])] = &[
    (
        "AeroTech",
        "F50T",
        "019164167fce99d0709c22dc0e410ad7",
        &[
            "F50_5f4294d20002e900000002bd.rse",
            "F50_5f4294d20002e9000000045b.eng",
        ],
    ),
    (
        "AeroTech",
        "G40W",
        "96f84e3d549cb6ae6e52df6732fe1bfc",
        &[
            "G40_5f4294d20002e900000002c9.rse",
            "G40_5f4294d20002e90000000463.eng",
        ],
    ),
    (
        "AeroTech",
        "G64W",
        "d72e5f01400ce95e40c3f4f4990a67f8",
        &["G64_5f4294d20002e9000000081a.eng"],
    ),
    (
        "AeroTech",
        "G80T",
        "bc77ef06b0e4f9471985fe24e1d7fbd6",
        &["G80_5f4294d20002e9000000044a.eng"],
    ),
    (
        "AeroTech",
        "H148R",
        "18271c30f81ec3213a037e53a5b678dc",
        &["H148_5f4294d20002e9000000000f.eng"],
    ),
    (
        "AeroTech",
        "H242T",
        "e49249080ef9c1671ec2a86418848af9",
        &["H242_5f4294d20002e9000000001b.eng"],
    ),
    (
        "AeroTech",
        "H669N",
        "dfeac53db6e18bc3583856fb9f06272e",
        &["H669_5f4294d20002e9000000026a.eng"],
    ),
    (
        "AeroTech",
        "H999N",
        "e8c8cdd09c63c4fc3d6790252de6049a",
        &["H999_5f4294d20002e9000000026b.eng"],
    ),
    (
        "AeroTech",
        "I115W",
        "18b10160746afa88aa571c950221cb06",
        &["I115_5f4294d20002e90000000423.eng"],
    ),
    (
        "AeroTech",
        "I1299N",
        "6b4aebccc355196a4e289ce84d517b0e",
        &["I1299_5f4294d20002e90000000273.eng"],
    ),
    (
        "AeroTech",
        "I211W",
        "6f055ac96725164ac5814d96f109b8d5",
        &["I211_5f4294d20002e90000000035.eng"],
    ),
    (
        "AeroTech",
        "I357T",
        "c18a3e543f11f1c7369459f239a3477e",
        &["I357_5f4294d20002e9000000003f.eng"],
    ),
    (
        "AeroTech",
        "I59WN",
        "98ae79d6746a616fdd637d75f4c97eb6",
        &["I59_5f4294d20002e90000000660.eng"],
    ),
    (
        "AeroTech",
        "J570W",
        "14373c65485521035497b1db20e110d3",
        &["J570_5f4294d20002e9000000005d.eng"],
    ),
    (
        "AeroTech",
        "K550W",
        "822e1d4ed7924f9dea7a62b5f5ff2823",
        &["K550_5f4294d20002e90000000071.eng"],
    ),
    (
        "Estes",
        "A10",
        "04f131c5d7f2ec4f0ec0d259dd838bf1",
        &["A10_624aff26a49a690004b83002.eng"],
    ),
    (
        "Estes",
        "A3",
        "4dc031a0d591966f87e840f87da6f42c",
        &[
            "A3_5f4294d20002e90000000367.rse",
            "A3_5f4294d20002e900000004e2.eng",
        ],
    ),
    (
        "Estes",
        "A8",
        "22aec01287ea1e3b8c6f66b26fe5fea6",
        &[
            "A8_5f4294d20002e90000000368.rse",
            "A8_5f4294d20002e900000004e3.eng",
        ],
    ),
    (
        "Estes",
        "A8",
        "f3a785e1523935caf239c7366cf81fee",
        &["A8_5f4294d20002e90000000897.eng"],
    ),
    (
        "Estes",
        "B4",
        "c15b9b96bf06e0ab896394787da3c47e",
        &["B4_5f4294d20002e9000000036a.rse"],
    ),
    (
        "Estes",
        "B6",
        "524787762ca4da7db6dbfb7e43b4cd09",
        &["B6_5f4294d20002e9000000036b.rse"],
    ),
    (
        "Estes",
        "B6",
        "ebc2af7f8c6f8665d1bec720ddc2b5e1",
        &["B6_5f4294d20002e90000000414.eng"],
    ),
    (
        "Estes",
        "C11",
        "4f0059c416964ba2528c83551e6a6839",
        &[
            "C11_5f4294d20002e9000000036e.rse",
            "C11_5f4294d20002e900000004e8.eng",
        ],
    ),
    (
        "Estes",
        "C6",
        "c8743ef3fa99e14a89885cbe0ead47b2",
        &[
            "C6_5f4294d20002e9000000036d.rse",
            "C6_5f4294d20002e900000004e7.eng",
        ],
    ),
    (
        "Estes",
        "D12",
        "ec683e131a2b32950561abfe011b0afc",
        &[
            "D12_5f4294d20002e90000000370.rse",
            "D12_5f4294d20002e900000004ea.eng",
        ],
    ),
    (
        "Estes",
        "E12",
        "27575268e95ac6983801956efb389764",
        &["E12_5f4294d20002e900000007ad.eng"],
    ),
    (
        "HyperTEK",
        "2800CC172L-L540",
        "08bbc968cab39e437cf3721ae4fac3f1",
        &["L540_5f4294d20002e900000000ed.eng"],
    ),
    (
        "Quest",
        "C12",
        "14b080b33be165c3309254a604bcecba",
        &["C12_5f4294d20002e900000008a4.eng"],
    ),
    (
        "Quest",
        "D16",
        "99efdce542a60845c9b82c846fb59d4c",
        &["D16_5f4294d20002e90000000893.eng"],
    ),
];

/// The (manufacturer, designation, digest) of every `<motor>` of a design archive (a zip
/// holding `rocket.ork`).
fn design_motors(ork: &Path) -> BTreeSet<(String, String, String)> {
    let file = std::fs::File::open(ork).unwrap_or_else(|e| panic!("{}: {e}", ork.display()));
    let mut archive =
        zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", ork.display()));
    let mut xml = String::new();
    archive
        .by_name("rocket.ork")
        .unwrap_or_else(|e| panic!("{}: rocket.ork: {e}", ork.display()))
        .read_to_string(&mut xml)
        .unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap_or_else(|e| panic!("{}: {e}", ork.display()));
    let text = |m: roxmltree::Node, tag: &str| {
        m.children()
            .find(|c| c.has_tag_name(tag))
            .and_then(|c| c.text())
            .map(|t| t.trim().to_string())
            .unwrap_or_else(|| panic!("{}: a <motor> without <{tag}>", ork.display()))
    };
    doc.descendants()
        .filter(|n| n.has_tag_name("motor"))
        .map(|m| {
            (
                text(m, "manufacturer"),
                text(m, "designation"),
                text(m, "digest"),
            )
        })
        .collect()
}

/// For every motor of the 17 example designs, `find_motor` on library/motors chooses by digest
/// a file whose digest is the design's, among the files expected: the .eng where an .eng and an
/// .rse hold the same data, the twin listed among the others. No other file of the folder has
/// that digest, and only the one file OpenRocket refuses too is skipped.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn example_designs_motors_are_found_by_digest() {
    let library = apogee_reference::for_tests().join("library");
    let motors_dir = library.join("motors");
    let mut designs: Vec<PathBuf> = std::fs::read_dir(library.join("openrocket/examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ork"))
        .collect();
    designs.sort();
    assert_eq!(designs.len(), 17, "{designs:?}");

    let mut named = BTreeSet::new();
    let mut rows = 0;
    for ork in &designs {
        let motors = design_motors(ork);
        assert!(!motors.is_empty(), "{}", ork.display());
        rows += motors.len();
        named.extend(motors);
    }
    let expected: BTreeMap<(String, String, String), Vec<&str>> = EXPECTED
        .iter()
        .map(|(m, d, g, files)| {
            (
                (m.to_string(), d.to_string(), g.to_string()),
                files.to_vec(),
            )
        })
        .collect();
    assert_eq!(rows, 46, "motors named, counted once per design");
    assert_eq!(named.len(), 29);
    assert_eq!(named, expected.keys().cloned().collect::<BTreeSet<_>>());

    // Every file's digests, to check that no file outside the expected ones shares a digest.
    let mut files_by_digest: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for entry in std::fs::read_dir(&motors_dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        match openrocket_digest(&path) {
            Ok(motors) => {
                for m in motors {
                    files_by_digest
                        .entry(m.digest)
                        .or_default()
                        .insert(name.clone());
                }
            }
            Err(e) => assert_eq!(name, "Cesaroni_M1101.eng", "{e}"),
        }
    }

    let (mut single, mut pairs) = (0, 0);
    for ((manufacturer, designation, digest), files) in &expected {
        let choice = find_motor(&motors_dir, manufacturer, designation, Some(digest))
            .unwrap_or_else(|e| panic!("{manufacturer} {designation}: {e}"));
        let what = format!("{manufacturer} {designation} {digest}: {}", choice.note());
        assert_eq!(choice.rule, ChoiceRule::Digest, "{what}");
        assert_eq!(&choice.motor.digest, digest, "{what}");
        let chosen = choice
            .path
            .file_name()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        assert!(files.contains(&chosen.as_str()), "{what}");
        // The digest of the file chosen, read again on its own.
        let again = openrocket_digest(&choice.path).unwrap();
        assert!(again.iter().any(|m| &m.digest == digest), "{what}");
        let same_digest: BTreeSet<String> = choice
            .others
            .iter()
            .filter(|c| c.digest_matches)
            .map(|c| c.path.file_name().unwrap().to_string_lossy().into_owned())
            .chain([chosen.clone()])
            .collect();
        let expected_files: BTreeSet<String> = files.iter().map(|f| f.to_string()).collect();
        assert_eq!(same_digest, expected_files, "{what}");
        assert_eq!(files_by_digest[digest], expected_files, "{what}");
        match files.len() {
            1 => single += 1,
            2 => {
                pairs += 1;
                assert!(chosen.ends_with(".eng"), "{what}");
                assert!(files.iter().any(|f| f.ends_with(".rse")), "{what}");
            }
            n => panic!("{what}: {n} files expected"),
        }
        assert_eq!(choice.files_read, 44, "{what}");
        let skipped: Vec<String> = choice
            .skipped
            .iter()
            .map(|s| s.path.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(skipped, ["Cesaroni_M1101.eng"], "{what}");
        assert!(choice
            .note()
            .contains("(its OpenRocket digest equals the design's)"));
    }
    assert_eq!((expected.len(), single, pairs), (29, 22, 7));
}

/// Without a digest, designations decide, and the database's and the files' differ: `G80`
/// is found by the file name `G80_…` (its header says `G78`; the database's `G80T` would match
/// neither), `2800CC172L-L540` is not found (the file says `L540`) and the error names the
/// nearest designations.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn reference_designation_fallback() {
    let motors_dir = apogee_reference::for_tests().join("library/motors");
    let c = find_motor(&motors_dir, "AeroTech", "G80", None).unwrap();
    assert_eq!(c.rule, ChoiceRule::Designation);
    assert_eq!(
        c.path.file_name().unwrap(),
        "G80_5f4294d20002e9000000044a.eng"
    );
    assert_eq!(c.motor.designation, "G78");
    // Two A8 curves: without the digest, the .eng of the same manufacturer's name comes first
    // and the others are listed.
    let c = find_motor(&motors_dir, "Estes", "A8", None).unwrap();
    assert_eq!(c.rule, ChoiceRule::Designation);
    assert_eq!(c.others.len(), 2);
    let err = find_motor(&motors_dir, "HyperTEK", "2800CC172L-L540", None).unwrap_err();
    assert!(
        err.to_string().contains("the nearest designations found: "),
        "{err}"
    );
}
