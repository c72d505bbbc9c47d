//! Import of OpenRocket designs (`.ork`: a zip archive holding the XML document `rocket.ork`, or that XML
//! document alone) into a mission file.
//!
//! The rocket tree is flattened into parts with absolute positions from the nose tip (all stages in order),
//! masses are summed from OpenRocket's overrides, mass components and the materials' densities, the inertias
//! are estimated from the same mass elements, and the launch conditions come from the file's simulation. What
//! is not carried over, or only approximated, is listed in [`OrkImport::notes`].

mod airframe;
mod checks;
mod conditions;
mod design;
mod emit;
mod fins;
mod motors;
mod mounts;
mod overrides;
mod pods;
mod shapes;
mod staged;
mod xml;

use std::io::Read;
use std::path::Path;

use crate::error::MissionError;
pub use emit::motor_file_name;

/// The result of an import: a mission file's text and what it leaves out or approximates.
#[derive(Debug, Clone)]
pub struct OrkImport {
    /// The mission file (TOML). Its `[motor] file` names a thrust curve `<designation>.eng` the user must supply
    /// next to it.
    pub mission_toml: String,
    /// Everything not carried over, or approximated, one line each.
    pub notes: Vec<String>,
    /// OpenRocket's own result for the simulation reproduced, as stored in the design (`<flightdata>`).
    pub openrocket: Option<StoredFlight>,
}

/// OpenRocket's stored result of one simulation of the design.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredFlight {
    /// The simulation's name.
    pub simulation: String,
    pub max_altitude_m: f64,
    pub time_to_apogee_s: f64,
    pub max_velocity_mps: f64,
    pub flight_time_s: f64,
    pub ground_hit_velocity_mps: f64,
    /// Each body that flew on its own after the first (the spent stages): its data branch's name, highest
    /// altitude and ground-hit time.
    pub bodies: Vec<StoredBody>,
}

/// A spent stage's flight as OpenRocket stored it (a `<databranch>` after the first).
#[derive(Debug, Clone, PartialEq)]
pub struct StoredBody {
    pub name: String,
    pub max_altitude_m: f64,
    pub ground_hit_time_s: f64,
    /// Its `stageseparation` event's time (NaN when the branch has none).
    pub separation_time_s: f64,
}

/// What an import is asked for beyond the design.
#[derive(Debug, Clone, Default)]
pub struct ImportOptions {
    /// A folder of thrust curves (.eng, .rse; OpenRocket's motor database layout or a plain folder) in which to
    /// find each motor the design names, by OpenRocket's motor digest.
    pub motors_dir: Option<std::path::PathBuf>,
    /// The simulation (or motor configuration) to reproduce, by name; default: the design's default
    /// configuration.
    pub config: Option<String>,
}

/// The largest .ork file, and the largest design inside its archive, read \[bytes\] (OpenRocket's designs with
/// their stored simulations are a few megabytes).
pub const MAX_ORK_BYTES: u64 = 64 << 20;

/// The deepest nesting of XML elements accepted (OpenRocket's designs nest fewer than 20 deep).
pub const MAX_ORK_DEPTH: usize = 200;

/// Reads an OpenRocket `.ork` file (zipped or plain XML) and writes it as a mission file.
pub fn import_ork(path: &Path) -> Result<OrkImport, MissionError> {
    import_ork_with(path, &ImportOptions::default())
}

/// [`import_ork`] with options: a motor folder, the configuration to reproduce.
pub fn import_ork_with(path: &Path, options: &ImportOptions) -> Result<OrkImport, MissionError> {
    let file = path.display().to_string();
    let io = |message: String| MissionError::Io {
        file: file.clone(),
        message,
    };
    let size = std::fs::metadata(path)
        .map_err(|e| io(e.to_string()))?
        .len();
    if size > MAX_ORK_BYTES {
        return Err(io(format!(
            "the file is {size} bytes; an OpenRocket design of at most {} MiB is accepted",
            MAX_ORK_BYTES >> 20
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| io(e.to_string()))?;
    let text = ork_xml(&bytes, &file)?;
    import_xml_with(&text, &file, options)
}

/// The XML text of an .ork file: the `rocket.ork` entry of a zip archive (else its first `.ork` or `.xml`
/// entry), or the file itself when it is not a zip archive.
fn ork_xml(bytes: &[u8], file: &str) -> Result<String, MissionError> {
    let model = |field: &str, message: String| MissionError::Model {
        file: file.to_string(),
        field: field.to_string(),
        message,
    };
    if bytes.starts_with(b"PK") {
        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes))
            .map_err(|e| model("zip archive", e.to_string()))?;
        let entry = if zip.file_names().any(|n| n == "rocket.ork") {
            "rocket.ork".to_string()
        } else {
            zip.file_names()
                .find(|n| n.ends_with(".ork") || n.ends_with(".xml"))
                .map(str::to_string)
                .ok_or_else(|| {
                    model(
                        "zip archive",
                        "no rocket.ork (nor any .ork or .xml) entry; expected an OpenRocket design"
                            .into(),
                    )
                })?
        };
        let f = zip
            .by_name(&entry)
            .map_err(|e| model(&entry, e.to_string()))?;
        // Read at most one byte more than accepted, whatever the archive claims the entry's size is.
        let mut s = String::new();
        f.take(MAX_ORK_BYTES + 1)
            .read_to_string(&mut s)
            .map_err(|e| model(&entry, format!("not UTF-8 XML text: {e}")))?;
        if s.len() as u64 > MAX_ORK_BYTES {
            return Err(model(
                &entry,
                format!(
                    "the design unpacks to more than {} MiB; at most that is accepted",
                    MAX_ORK_BYTES >> 20
                ),
            ));
        }
        return Ok(s);
    }
    String::from_utf8(bytes.to_vec()).map_err(|_| {
        model(
            "file",
            "neither a zip archive nor UTF-8 XML text; expected an OpenRocket .ork".into(),
        )
    })
}

/// Imports the XML text of an OpenRocket document; `file` names it in errors.
pub fn import_xml(text: &str, file: &str) -> Result<OrkImport, MissionError> {
    import_xml_with(text, file, &ImportOptions::default())
}

/// [`import_xml`] with options.
pub fn import_xml_with(
    text: &str,
    file: &str,
    options: &ImportOptions,
) -> Result<OrkImport, MissionError> {
    let model = |field: &str, message: String| MissionError::Model {
        file: file.to_string(),
        field: field.to_string(),
        message,
    };
    // The nesting is measured on the text, before the XML parser (and the importer, which follows the
    // components' nesting) could run out of stack on it.
    let depth = element_depth(text);
    if depth > MAX_ORK_DEPTH {
        return Err(model(
            "XML",
            format!(
                "elements nested {depth} deep; at most {MAX_ORK_DEPTH} levels are accepted (an OpenRocket design \
                 nests fewer than 20)"
            ),
        ));
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| model("XML", e.to_string()))?;
    let root = doc.root_element();
    if root.tag_name().name() != "openrocket" {
        return Err(model(
            "root element",
            format!("<{}>; expected <openrocket>", root.tag_name().name()),
        ));
    }
    let rocket = xml::child(root, "rocket")
        .ok_or_else(|| model("openrocket", "no <rocket> element".into()))?;
    checks::check_values(rocket, file)?;
    let d = design::read(rocket);
    emit::mission(root, rocket, d, file, options)
}

/// The deepest nesting of elements in XML text, from its tags: `<name` opens an element (closed at once when its
/// tag ends with `/>`), `</` closes one; comments, processing instructions, declarations and CDATA sections are
/// skipped. Malformed text is left to the XML parser; this only bounds the depth it will meet.
fn element_depth(text: &str) -> usize {
    let b = text.as_bytes();
    let (mut i, mut depth, mut deepest) = (0usize, 0usize, 0usize);
    let skip_to = |from: usize, end: &[u8]| -> usize {
        b[from..]
            .windows(end.len())
            .position(|w| w == end)
            .map_or(b.len(), |p| from + p + end.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, b">");
        } else {
            let end = skip_to(i + 1, b">");
            let self_closing = end >= 2 && b[end - 2] == b'/';
            if !self_closing {
                depth += 1;
                deepest = deepest.max(depth);
            }
            i = end;
        }
    }
    deepest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nesting_depth_is_read_from_the_tags() {
        assert_eq!(element_depth("<a><b/><c><d>x</d></c></a>"), 3);
        assert_eq!(
            element_depth("<?xml version='1.0'?><!-- <x><y> --><a><![CDATA[<p><q>]]><b/></a>"),
            1
        );
        assert_eq!(element_depth("<a attr='1'>t</a><b></b>"), 1);
    }

    /// A small, well-formed design nested 20,000 deep used to overflow the stack (abort); it is an error.
    #[test]
    fn a_design_nested_too_deep_is_an_error() {
        let n = 20_000;
        let text = format!(
            "<openrocket><rocket>{}{}</rocket></openrocket>",
            "<subcomponents><stage>".repeat(n),
            "</stage></subcomponents>".repeat(n)
        );
        let e = import_xml(&text, "deep.ork").unwrap_err().to_string();
        assert!(
            e.contains("deep.ork") && e.contains("nested") && e.contains("200"),
            "{e}"
        );
    }

    /// Two stages, `auto` radii, both position syntaxes, rail buttons, an elliptical fin set, a motor mount
    /// with overhang, mass overrides with and without subcomponents, and an ejection-charge parachute.
    const DESIGN: &str = r#"<?xml version="1.0"?>
<openrocket version="1.9"><rocket><name>Test</name>
<motorconfiguration configid="c1" default="true"/>
<subcomponents>
 <stage><name>Upper</name><subcomponents>
  <nosecone><name>N</name><overridemass>0.3</overridemass><material type="bulk" density="0">x</material>
   <length>0.3</length><thickness>0.002</thickness><shape>ellipsoid</shape><aftradius>auto</aftradius></nosecone>
  <bodytube><name>T1</name><overridemass>1.0</overridemass><length>1.0</length><thickness>0.002</thickness><radius>0.05</radius>
   <subcomponents>
    <railbutton><name>B1</name><axialoffset method="top">0.2</axialoffset></railbutton>
    <railbutton><name>B2</name><axialoffset method="bottom">-0.1</axialoffset></railbutton>
    <parachute><name>Main chute</name><position type="top">0.1</position><packedlength>0.1</packedlength><packedradius>0.04</packedradius>
     <cd>1.5</cd><material type="surface" density="0">n</material><deployevent>ejection</deployevent><deploydelay>1.0</deploydelay><diameter>1.0</diameter></parachute>
   </subcomponents></bodytube>
  <transition><name>Tr</name><length>0.1</length><thickness>0.002</thickness><shape>ogive</shape><foreradius>auto</foreradius><aftradius>0.04</aftradius></transition>
 </subcomponents></stage>
 <stage><name>Booster</name><subcomponents>
  <bodytube><name>T2</name><overridemass>2.0</overridemass><overridecg>0.25</overridecg><overridesubcomponents>true</overridesubcomponents>
   <material type="bulk" density="1000">m</material><length>0.5</length><thickness>0.002</thickness><radius>auto</radius>
   <motormount><overhang>0.02</overhang><motor configid="c1"><manufacturer>X</manufacturer><designation>H100 W</designation><diameter>0.029</diameter><length>0.3</length><delay>5</delay></motor></motormount>
   <subcomponents>
    <innertube><name>MMT</name><position type="bottom">0.0</position><length>0.4</length><outerradius>0.015</outerradius><thickness>0.001</thickness>
     <motormount><overhang>0.02</overhang><motor configid="c1"><manufacturer>X</manufacturer><designation>H100 W</designation><diameter>0.029</diameter><length>0.3</length><delay>5</delay></motor></motormount></innertube>
    <ellipticalfinset><name>F</name><position type="bottom">0.0</position><fincount>4</fincount><thickness>0.004</thickness><rootchord>0.1</rootchord><height>0.06</height></ellipticalfinset>
   </subcomponents></bodytube>
 </subcomponents></stage>
</subcomponents></rocket></openrocket>"#;

    fn num(t: &toml::Value) -> f64 {
        t.as_float()
            .or_else(|| t.as_integer().map(|i| i as f64))
            .expect("a number")
    }

    /// OpenRocket 22.02 and later: the wind direction in radians, `overridesubcomponentsmass`, and one rail-button
    /// component standing for two buttons (`instancecount`, `instanceseparation`).
    #[test]
    fn newer_openrocket_fields_are_read() {
        let design = r#"<?xml version="1.0"?>
<openrocket version="1.9"><rocket><name>New</name><subcomponents><stage><name>S</name><subcomponents>
 <nosecone><name>N</name><overridemass>0.2</overridemass><length>0.3</length><thickness>0.002</thickness><shape>ogive</shape><aftradius>0.04</aftradius></nosecone>
 <bodytube><name>T</name><overridemass>1.5</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>
  <material type="bulk" density="1000">m</material><length>1.0</length><thickness>0.002</thickness><radius>0.04</radius>
  <subcomponents>
   <masscomponent><name>M</name><position type="top">0.5</position><mass>0.7</mass><packedlength>0.1</packedlength><packedradius>0.03</packedradius></masscomponent>
   <railbutton><name>B</name><axialoffset method="top">0.2</axialoffset><instancecount>2</instancecount><instanceseparation>0.5</instanceseparation></railbutton>
  </subcomponents></bodytube>
</subcomponents></stage></subcomponents></rocket>
<simulations><simulation><name>s</name><conditions><launchrodlength>2.0</launchrodlength>
 <windaverage>3.0</windaverage><winddirection>1.5707963267948966</winddirection></conditions></simulation></simulations>
</openrocket>"#;
        let imp = import_xml(design, "new.ork").expect("imports");
        let t: toml::Table = imp.mission_toml.parse().expect("valid TOML");
        // The tube's 1.5 kg covers the 0.7 kg mass component inside it: 0.2 + 1.5, not 0.2 + 1.5 + 0.7.
        assert!(
            (num(&t["rocket"]["mass"]) - 1.7).abs() < 1e-9,
            "{}",
            imp.mission_toml
        );
        // Buttons 0.2 m and 0.7 m into the tube (which starts 0.3 m from the tip), named in the rail's note; the
        // rail's buttons are written at the nozzle exit (here the airframe's aft end, 1.3 m: no motor), so that the
        // rocket is guided along the rod's whole length as in OpenRocket.
        assert!(
            imp.notes
                .iter()
                .any(|n| n.contains("2 rail buttons are at 0.5, 1.0 m")),
            "{:?}",
            imp.notes
        );
        let b = t["rail"]["buttons"].as_array().expect("buttons");
        assert!(
            (num(&b[0]) - 1.3).abs() < 1e-9 && (num(&b[1]) - 1.3).abs() < 1e-9,
            "{b:?}"
        );
        // pi/2 rad is 90 deg.
        assert_eq!(
            t["wind"]["from"].as_str(),
            Some("90.0 deg"),
            "{}",
            imp.mission_toml
        );
    }

    #[test]
    fn synthetic_design_maps_as_specified() {
        let imp = import_xml(DESIGN, "synthetic.ork").expect("imports");
        let t: toml::Table = imp.mission_toml.parse().expect("valid TOML");
        let r = &t["rocket"];
        // Overrides: 0.3 kg nose (centre mid-length, no material mass), 1.0 kg tube T1 (mid-length), and T2 with
        // everything inside it 2.0 kg at 0.25 m behind its fore end (1.4 m): CG = (0.045 + 0.8 + 3.3) / 3.3.
        assert!((num(&r["mass"]) - 3.3).abs() < 1e-9, "{}", imp.mission_toml);
        assert!((num(&r["center_of_mass"]) - 4.145 / 3.3).abs() < 1e-6);
        // auto radii: the nose takes T1's radius, the transition's fore end the same, T2 the transition's aft.
        assert!((num(&r["nose"]["diameter"]) - 0.1).abs() < 1e-12);
        assert_eq!(r["nose"]["shape"].as_str(), Some("elliptical"));
        let tr = &r["transitions"][0];
        assert!(
            (num(&tr["position"]) - 1.3).abs() < 1e-9
                && (num(&tr["fore_diameter"]) - 0.1).abs() < 1e-12
        );
        let t2 = &r["body_tubes"][1];
        assert!(
            (num(&t2["position"]) - 1.4).abs() < 1e-9
                && (num(&t2["diameter"]) - 0.08).abs() < 1e-12
        );
        // Elliptical fins: equal root, span and area pi/4 c s -> tip = c (pi/2 - 1); root leading edge flush with the
        // aft end (1.9 m) less the root chord.
        let f = &r["fins"][0];
        assert_eq!(f["count"].as_integer(), Some(4));
        assert!((num(&f["tip_chord"]) - 0.1 * (std::f64::consts::FRAC_PI_2 - 1.0)).abs() < 1e-6);
        assert!((num(&f["position"]) - 1.8).abs() < 1e-9);
        // Motor: the aftmost mount (the inner tube ends at 1.9 m) + 0.02 m overhang; placeholder file name.
        assert!((num(&t["motor"]["position"]) - 1.92).abs() < 1e-9);
        assert_eq!(t["motor"]["file"].as_str(), Some("H100_W.eng"));
        // Rail buttons: top 0.2 m into T1 (0.5 m) and 0.1 m ahead of T1's aft end (1.2 m), in the note; the rail's
        // buttons at the nozzle exit.
        assert!(
            imp.notes
                .iter()
                .any(|n| n.contains("2 rail buttons are at 0.5, 1.2 m")),
            "{:?}",
            imp.notes
        );
        let b = t["rail"]["buttons"].as_array().expect("buttons");
        assert!((num(&b[0]) - 1.92).abs() < 1e-9 && (num(&b[1]) - 1.92).abs() < 1e-9);
        // Parachute: cd x pi/4 d^2; the ejection charge fires at burnout + the motor's 5 s delay.
        let p = &t["parachutes"][0];
        assert_eq!(p["name"].as_str(), Some("main_chute"));
        assert!(p["cd_s"]
            .as_str()
            .is_some_and(|s| s.starts_with("1.178097")));
        assert_eq!(p["trigger"]["after"].as_str(), Some("burnout"));
        assert!((num(&p["trigger"]["delay"]) - 5.0).abs() < 1e-12);
        // Notes: stages, the transition's shape, the elliptical fins, no launch conditions.
        for key in [
            "2 stages",
            "approximated as conical",
            "elliptical fins",
            "site:",
        ] {
            assert!(
                imp.notes.iter().any(|n| n.contains(key)),
                "no note on {key}: {:?}",
                imp.notes
            );
        }
    }

    /// Two stages, each with a motor in the configuration: the booster becomes `[[stages]]` with its
    /// configuration's separation (at its ejection charge, 2 s after burnout, plus 0.5 s), the sustainer's motor
    /// lights at the booster's burnout plus 1 s (1.5 s before the separation: hot staging, on the stack), the booster's
    /// cluster of three is a count and a ring, and positions are from each stage's forward end.
    #[test]
    fn stages_are_imported_as_stages() {
        let design = r#"<?xml version="1.0"?>
<openrocket version="1.10"><rocket><name>Two</name>
<motorconfiguration configid="c1" default="true"/>
<subcomponents>
 <stage><name>Sustainer</name><subcomponents>
  <nosecone><name>N</name><overridemass>0.2</overridemass><length>0.3</length><thickness>0.002</thickness><shape>ogive</shape><aftradius>0.04</aftradius></nosecone>
  <bodytube><name>T1</name><overridemass>0.8</overridemass><length>0.7</length><thickness>0.002</thickness><radius>0.04</radius>
   <subcomponents>
    <innertube><name>MMT1</name><position type="bottom">0.0</position><length>0.2</length><outerradius>0.015</outerradius><thickness>0.001</thickness>
     <motormount><ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay><overhang>0.0</overhang>
      <motor configid="c1"><manufacturer>X</manufacturer><designation>G40</designation><diameter>0.029</diameter><length>0.2</length><delay>6</delay></motor>
      <ignitionconfiguration configid="c1"><ignitionevent>burnout</ignitionevent><ignitiondelay>1.0</ignitiondelay></ignitionconfiguration>
     </motormount></innertube>
   </subcomponents></bodytube>
 </subcomponents></stage>
 <stage><name>Booster</name>
  <separationevent>burnout</separationevent><separationdelay>0.0</separationdelay>
  <separationconfiguration configid="c1"><separationevent>ejection</separationevent><separationdelay>0.5</separationdelay></separationconfiguration>
  <subcomponents>
  <bodytube><name>T2</name><overridemass>0.5</overridemass><overridecd>0.3</overridecd><length>0.4</length><thickness>0.002</thickness><radius>0.04</radius>
   <subcomponents>
    <innertube><name>MMT2</name><position type="bottom">0.0</position><length>0.2</length><outerradius>0.01</outerradius><thickness>0.001</thickness>
     <clusterconfiguration>3-ring</clusterconfiguration><clusterscale>1.0</clusterscale>
     <motormount><ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay><overhang>0.0</overhang>
      <motor configid="c1"><manufacturer>X</manufacturer><designation>D12</designation><diameter>0.018</diameter><length>0.07</length><delay>2</delay></motor>
     </motormount></innertube>
    <trapezoidfinset><name>F</name><position type="bottom">0.0</position><fincount>3</fincount><thickness>0.003</thickness><rootchord>0.1</rootchord><tipchord>0.05</tipchord><height>0.06</height><sweeplength>0.05</sweeplength></trapezoidfinset>
   </subcomponents></bodytube>
 </subcomponents></stage>
</subcomponents></rocket>
<simulations><simulation><name>s</name><conditions><configid>c1</configid><launchrodlength>1.5</launchrodlength></conditions>
 <flightdata maxaltitude="300" timetoapogee="7" maxvelocity="90" flighttime="60" groundhitvelocity="5"/></simulation></simulations>
</openrocket>"#;
        let imp = import_xml(design, "two.ork").expect("imports");
        let t: toml::Table = imp.mission_toml.parse().expect("valid TOML");
        let st = &t["stages"].as_array().expect("stages")[0];
        assert_eq!(st["name"].as_str(), Some("booster"), "{}", imp.mission_toml);
        // Ejection charge: burnout + the motor's 2 s delay, then the configuration's 0.5 s.
        assert_eq!(st["separation"]["after"].as_str(), Some("burnout"));
        assert_eq!(st["separation"]["delay"].as_str(), Some("2.5 s"));
        // The sustainer lights at the booster's burnout + 1 s, which is before the separation: on the stack.
        assert_eq!(
            t["motor"]["ignition"]["after"].as_str(),
            Some("booster_burnout")
        );
        assert_eq!(t["motor"]["ignition"]["delay"].as_str(), Some("1.0 s"));
        assert!(
            imp.notes.iter().any(|n| n.contains("hot staging")),
            "{:?}",
            imp.notes
        );
        // The booster's tube from its forward end (the sustainer's aft end, 1.0 m), its motor at its aft end.
        assert!((num(&st["body_tubes"][0]["position"]) - 0.0).abs() < 1e-9);
        assert!((num(&st["motor"]["position"]) - 0.4).abs() < 1e-9);
        // Three motors on a ring: 1/sqrt(3) of the tube diameter (0.02 m) from the axis.
        assert_eq!(st["motor"]["count"].as_integer(), Some(3));
        assert!((num(&st["motor"]["cluster_radius"]) - 0.02 / 3f64.sqrt()).abs() < 1e-6);
        // Masses per stage; the top stage's airframe ends where the booster starts.
        assert!((num(&t["rocket"]["mass"]) - 1.0).abs() < 1e-9);
        assert!((num(&st["mass"]) - 0.5).abs() < 1e-9);
        // A drag override is not carried over, and says so.
        assert!(
            imp.notes
                .iter()
                .any(|n| n.contains("\"T2\"") && n.contains("overridecd = 0.3")),
            "{:?}",
            imp.notes
        );
        // OpenRocket's stored result of the simulation reproduced.
        let or = imp.openrocket.expect("stored result");
        assert_eq!(or.simulation, "s");
        assert!((or.max_altitude_m - 300.0).abs() < 1e-12);
    }

    #[test]
    fn rejects_what_is_not_a_design() {
        assert!(import_xml("<openrocket><rocket/></openrocket>", "e.ork").is_err());
        assert!(import_xml("not xml", "e.ork").is_err());
        assert!(ork_xml(&[0xff, 0xfe, 0x00], "e.ork").is_err());
    }
}
