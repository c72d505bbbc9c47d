//! A small reader of the DAVE-ML (AIAA S-119, "Flight Dynamics Model Exchange Standard") files of the NASA
//! check-case vehicles: the constants of `variableDef`s (`initialValue`), the breakpoint sets (`breakpointDef`,
//! `bpVals`) and the gridded one-dimensional tables of `function`s (`griddedTableDef` with one `bpRef`), looked
//! up by linear interpolation held at the end points (`extrapolate="neither"`, S-119 sect. 5.3.4).
//!
//! The MathML calculations of these files are not interpreted: the models that use them write them out, each
//! naming the variable it reproduces.

use std::collections::HashMap;
use std::path::Path;

use super::CheckCaseError;

/// A one-dimensional gridded table: breakpoints (increasing) and values.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1 {
    /// Breakpoints of the independent variable.
    pub breakpoints: Vec<f64>,
    /// Values at the breakpoints.
    pub values: Vec<f64>,
}

impl Table1 {
    /// Linear interpolation, held at the first and last values outside the breakpoints.
    pub fn at(&self, x: f64) -> f64 {
        let (b, v) = (&self.breakpoints, &self.values);
        let n = b.len();
        if x <= b[0] {
            return v[0];
        }
        if x >= b[n - 1] {
            return v[n - 1];
        }
        let k = b.partition_point(|p| *p <= x).clamp(1, n - 1);
        let w = (x - b[k - 1]) / (b[k] - b[k - 1]);
        v[k - 1] + w * (v[k] - v[k - 1])
    }
}

/// What one DAVE-ML file holds that the check-case models read.
#[derive(Debug, Clone, PartialEq)]
pub struct DaveMl {
    /// The file, for errors.
    pub file: String,
    /// Constants: `varID` -> `initialValue`.
    constants: HashMap<String, f64>,
    /// Tables: the `varID` of the function's dependent variable -> table.
    tables: HashMap<String, Table1>,
}

fn numbers(text: &str, file: &str, what: &str) -> Result<Vec<f64>, CheckCaseError> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<f64>().map_err(|_| CheckCaseError::Model {
                file: file.to_string(),
                message: format!("{what}: {s:?} is not a number"),
            })
        })
        .collect()
}

/// The text of an element, comments left out.
fn text_of(node: roxmltree::Node) -> String {
    node.children()
        .filter(|c| c.is_text())
        .filter_map(|c| c.text())
        .collect::<Vec<_>>()
        .join(" ")
}

impl DaveMl {
    /// Reads a DAVE-ML file.
    pub fn read(path: &Path) -> Result<Self, CheckCaseError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| CheckCaseError::Io {
            path: file.clone(),
            message: e.to_string(),
        })?;
        Self::parse(&text, &file)
    }

    /// Parses the text of a DAVE-ML file; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, CheckCaseError> {
        let err = |message: String| CheckCaseError::Model {
            file: file.to_string(),
            message,
        };
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        let doc = roxmltree::Document::parse_with_options(text, options)
            .map_err(|e| err(format!("not XML: {e}")))?;
        let root = doc.root_element();
        if root.tag_name().name() != "DAVEfunc" {
            return Err(err(format!(
                "root element <{}>; expected <DAVEfunc>",
                root.tag_name().name()
            )));
        }
        let mut constants = HashMap::new();
        let mut breakpoints: HashMap<String, Vec<f64>> = HashMap::new();
        for node in root.children().filter(|n| n.is_element()) {
            match node.tag_name().name() {
                "variableDef" => {
                    let (Some(id), Some(v)) =
                        (node.attribute("varID"), node.attribute("initialValue"))
                    else {
                        continue;
                    };
                    let v: f64 = v.trim().parse().map_err(|_| {
                        err(format!(
                            "variableDef {id}: initialValue {v:?} is not a number"
                        ))
                    })?;
                    constants.insert(id.to_string(), v);
                }
                "breakpointDef" => {
                    let id = node
                        .attribute("bpID")
                        .ok_or_else(|| err("breakpointDef without bpID".into()))?;
                    let vals = node
                        .children()
                        .find(|c| c.has_tag_name("bpVals"))
                        .ok_or_else(|| err(format!("breakpointDef {id}: no <bpVals>")))?;
                    let b = numbers(&text_of(vals), file, &format!("breakpointDef {id}"))?;
                    if b.is_empty() || b.windows(2).any(|w| w[1] <= w[0]) {
                        return Err(err(format!(
                            "breakpointDef {id}: breakpoints must be increasing, got {b:?}"
                        )));
                    }
                    breakpoints.insert(id.to_string(), b);
                }
                _ => {}
            }
        }
        let mut tables = HashMap::new();
        for f in root.children().filter(|n| n.has_tag_name("function")) {
            let name = f.attribute("name").unwrap_or("?");
            let dep = f
                .children()
                .find(|c| c.has_tag_name("dependentVarRef"))
                .and_then(|c| c.attribute("varID"))
                .ok_or_else(|| err(format!("function {name}: no dependentVarRef")))?;
            let Some(gt) = f.descendants().find(|c| c.has_tag_name("griddedTableDef")) else {
                return Err(err(format!(
                    "function {name}: only griddedTableDef tables are read"
                )));
            };
            let refs: Vec<&str> = gt
                .descendants()
                .filter(|c| c.has_tag_name("bpRef"))
                .filter_map(|c| c.attribute("bpID"))
                .collect();
            let [bp] = refs.as_slice() else {
                return Err(err(format!(
                    "function {name}: {} breakpoint sets; only one-dimensional tables are read",
                    refs.len()
                )));
            };
            let b = breakpoints
                .get(*bp)
                .ok_or_else(|| err(format!("function {name}: breakpointDef {bp} not defined")))?;
            let data = gt
                .children()
                .find(|c| c.has_tag_name("dataTable"))
                .ok_or_else(|| err(format!("function {name}: no <dataTable>")))?;
            let v = numbers(&text_of(data), file, &format!("function {name}"))?;
            if v.len() != b.len() {
                return Err(err(format!(
                    "function {name}: {} values for {} breakpoints of {bp}",
                    v.len(),
                    b.len()
                )));
            }
            tables.insert(
                dep.to_string(),
                Table1 {
                    breakpoints: b.clone(),
                    values: v,
                },
            );
        }
        Ok(Self {
            file: file.to_string(),
            constants,
            tables,
        })
    }

    /// The constant `var_id`, or an error naming the file.
    pub fn constant(&self, var_id: &str) -> Result<f64, CheckCaseError> {
        self.constants
            .get(var_id)
            .copied()
            .ok_or_else(|| CheckCaseError::Model {
                file: self.file.clone(),
                message: format!("no variableDef {var_id:?} with an initialValue"),
            })
    }

    /// The table whose output is `var_id`, or an error naming the file.
    pub fn table(&self, var_id: &str) -> Result<Table1, CheckCaseError> {
        self.tables
            .get(var_id)
            .cloned()
            .ok_or_else(|| CheckCaseError::Model {
                file: self.file.clone(),
                message: format!("no function table giving {var_id:?}"),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0"?>
<!DOCTYPE DAVEfunc PUBLIC "-//AIAA//DTD for Flight Dynamic Models - Functions 2.0//EN" "x.dtd">
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <variableDef name="a" varID="sref" units="m2" initialValue="7"/>
  <variableDef name="b" varID="cd" units="nd"/>
  <breakpointDef bpID="A"><bpVals> -1., 0., 2. </bpVals></breakpointDef>
  <function name="f">
    <independentVarRef varID="alpha"/>
    <dependentVarRef varID="cd"/>
    <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="A"/></breakpointRefs>
      <dataTable><!-- -1 0 2 --> 3, 1, 2 </dataTable></griddedTableDef></functionDefn>
  </function>
</DAVEfunc>"#;

    #[test]
    fn reads_constants_and_tables() {
        let m = DaveMl::parse(SAMPLE, "s.dml").expect("parse");
        assert_eq!(m.constant("sref").unwrap(), 7.0);
        let t = m.table("cd").unwrap();
        assert_eq!(t.at(-0.5), 2.0);
        assert_eq!(t.at(1.0), 1.5);
        assert_eq!(t.at(-5.0), 3.0);
        assert_eq!(t.at(5.0), 2.0);
    }

    #[test]
    fn errors_name_the_file() {
        let m = DaveMl::parse(SAMPLE, "s.dml").expect("parse");
        let e = m.constant("cd").expect_err("no value").to_string();
        assert!(e.contains("s.dml") && e.contains("cd"), "{e}");
        let bad = SAMPLE.replace("3, 1, 2", "3, 1");
        let e = DaveMl::parse(&bad, "bad.dml")
            .expect_err("short")
            .to_string();
        assert!(e.contains("bad.dml") && e.contains("2 values for 3"), "{e}");
    }
}
