//! The RockSim `.rse` loader of the digest, after OpenRocket's `RockSimMotorLoader`, with the
//! bounds on the XML it accepts (nesting depth, node count).

use super::java::java_parse_double;
use super::loader::{finalize_thrust_curve, sort_by_time};
use super::{DataType, Digester, MotorDigest, MotorFileFormat};
use crate::error::PropulsionError;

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
    use crate::digest::tests::digest_of;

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
