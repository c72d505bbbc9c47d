//! Paths into the mission document: parsing `a.b[2].c` and `parachutes.main.cd_s`, walking and writing
//! toml values, quantities with units, the numeric leaves of a document, the dimension of each mission field,
//! and the edit distance used to suggest the nearest valid path.

use crate::noise::show;
use apogee_mission::units::{number_prefix_len, parse_quantity, Dimension, QuantityError};
use toml::Value;

/// A number read from the file.
pub(crate) struct Quantity {
    pub(crate) si: f64,
    /// The unit's dimension; None for a plain number.
    pub(crate) dim: Option<Dimension>,
    /// A dimensionless unit (%, percent).
    pub(crate) percent: bool,
    /// The SI value of zero in the unit (273.15 for degC), removed from spreads.
    pub(crate) offset: f64,
}

impl Quantity {
    pub(crate) fn bare(si: f64) -> Self {
        Quantity {
            si,
            dim: None,
            percent: false,
            offset: 0.0,
        }
    }
}

/// A string that reads as a quantity: a number with no unit or with a unit the mission file knows.
pub(crate) fn quantity(text: &str) -> Option<Quantity> {
    let s = text.trim();
    let n = number_prefix_len(s);
    if n == 0 {
        return None;
    }
    let x: f64 = s[..n].parse().ok()?;
    let unit = s[n..].trim();
    if unit.is_empty() {
        return Some(Quantity::bare(x));
    }
    match parse_quantity(s, Dimension::Dimensionless) {
        Ok(si) => Some(Quantity {
            si,
            dim: Some(Dimension::Dimensionless),
            percent: true,
            offset: 0.0,
        }),
        Err(QuantityError::WrongDimension { found, .. }) => Some(Quantity {
            si: parse_quantity(s, found).ok()?,
            dim: Some(found),
            percent: false,
            offset: parse_quantity(&format!("0 {unit}"), found).ok()?,
        }),
        Err(_) => None,
    }
}

// ---- Paths into the mission document ----

/// One step of a path: a table key (or, on an array of tables, an entry's `name`), or an array index.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Step {
    Key(String),
    Index(usize),
}

/// `rocket.fins[0].span` -> [Key rocket, Key fins, Index 0, Key span]; None when malformed.
pub(crate) fn parse_path(s: &str) -> Option<Vec<Step>> {
    let mut steps = Vec::new();
    for part in s.trim().split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty()
            || !key
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return None;
        }
        steps.push(Step::Key(key.to_string()));
        while !rest.is_empty() {
            let inner = rest.strip_prefix('[')?;
            let close = inner.find(']')?;
            steps.push(Step::Index(inner[..close].trim().parse().ok()?));
            rest = &inner[close + 1..];
        }
    }
    Some(steps)
}

/// The forms of a resolved path: with indices (`parachutes[1].cd_s`), with names where entries have them
/// (`parachutes.main.cd_s`), and keys only (`parachutes.cd_s`, to look up the field's dimension).
#[derive(Debug, Clone, Default)]
pub(crate) struct Forms {
    pub(crate) index: String,
    pub(crate) name: String,
    pub(crate) generic: String,
}

impl Forms {
    pub(crate) fn key(&mut self, k: &str) {
        for s in [&mut self.index, &mut self.name, &mut self.generic] {
            if !s.is_empty() {
                s.push('.');
            }
            s.push_str(k);
        }
    }

    pub(crate) fn entry(&mut self, i: usize, label: Option<&str>) {
        self.index.push_str(&format!("[{i}]"));
        match label {
            Some(n) => {
                self.name.push('.');
                self.name.push_str(n);
            }
            None => self.name.push_str(&format!("[{i}]")),
        }
    }
}

/// Where a path leads in the document.
pub(crate) enum Walk<'a> {
    Found(&'a Value, Forms),
    /// The last key is absent from a table that exists.
    Absent(Forms),
    /// The path leaves the document; the reason, for messages.
    Fail(String),
}

pub(crate) fn walk<'a>(doc: &'a Value, steps: &[Step]) -> Walk<'a> {
    let mut cur = doc;
    let mut forms = Forms::default();
    for (n, step) in steps.iter().enumerate() {
        let here = if forms.name.is_empty() {
            "the document".to_string()
        } else {
            forms.name.clone()
        };
        cur = match (step, cur) {
            (Step::Key(k), Value::Table(t)) => match t.get(k) {
                Some(v) => {
                    forms.key(k);
                    v
                }
                None if n + 1 == steps.len() => {
                    forms.key(k);
                    return Walk::Absent(forms);
                }
                None => return Walk::Fail(format!("{here} has no key '{k}'")),
            },
            (Step::Key(k), Value::Array(a)) => {
                let found = (0..a.len()).find(|&i| entry_name(&a[i]) == Some(k.as_str()));
                match found {
                    Some(i) => {
                        forms.entry(i, label(a, i));
                        &a[i]
                    }
                    None => {
                        let names: Vec<&str> = a.iter().filter_map(entry_name).collect();
                        return Walk::Fail(if names.is_empty() {
                            format!("{here} is an array with no named entries; address one by index, e.g. {here}[0]")
                        } else {
                            format!(
                                "{here} has no entry named '{k}' (names: {})",
                                names.join(", ")
                            )
                        });
                    }
                }
            }
            (Step::Index(i), Value::Array(a)) => match a.get(*i) {
                Some(v) => {
                    forms.entry(*i, label(a, *i));
                    v
                }
                None => {
                    return Walk::Fail(format!(
                        "{here} has {} entries (indices 0 to {})",
                        a.len(),
                        a.len() as isize - 1
                    ))
                }
            },
            (Step::Index(i), other) => {
                return Walk::Fail(format!(
                    "{here} is {}, not an array, so [{i}] does not apply",
                    describe(other)
                ))
            }
            (Step::Key(k), other) => {
                return Walk::Fail(format!(
                    "{here} is {}, so it has no field '{k}'",
                    describe(other)
                ))
            }
        };
    }
    Walk::Found(cur, forms)
}

/// Write `x` at `path`, creating an absent last key (and absent tables on the way); false when the path
/// does not fit the document.
pub(crate) fn write(doc: &mut Value, path: &str, x: f64) -> bool {
    let Some(steps) = parse_path(path) else {
        return false;
    };
    let Some((last, init)) = steps.split_last() else {
        return false;
    };
    let mut cur = doc;
    for step in init {
        cur = match (step, cur) {
            (Step::Key(k), Value::Table(t)) => t
                .entry(k.clone())
                .or_insert_with(|| Value::Table(toml::Table::new())),
            (Step::Key(k), Value::Array(a)) => {
                match a.iter_mut().find(|v| entry_name(v) == Some(k.as_str())) {
                    Some(v) => v,
                    None => return false,
                }
            }
            (Step::Index(i), Value::Array(a)) => match a.get_mut(*i) {
                Some(v) => v,
                None => return false,
            },
            _ => return false,
        };
    }
    match (last, cur) {
        (Step::Key(k), Value::Table(t)) => {
            t.insert(k.clone(), Value::Float(x));
            true
        }
        (Step::Index(i), Value::Array(a)) if *i < a.len() => {
            a[*i] = Value::Float(x);
            true
        }
        _ => false,
    }
}

/// The string `name` of an entry of an array of tables.
pub(crate) fn entry_name(v: &Value) -> Option<&str> {
    v.as_table()?.get("name")?.as_str()
}

/// An entry's name when it can stand in a path: a simple word, not shared with another entry.
pub(crate) fn label(a: &[Value], i: usize) -> Option<&str> {
    let n = entry_name(&a[i])?;
    let simple = !n.is_empty()
        && n.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    let unique = a.iter().filter(|v| entry_name(v) == Some(n)).count() == 1;
    (simple && unique).then_some(n)
}

/// The key a path ends in (for an array element, the array's key).
pub(crate) fn leaf_key(steps: &[Step]) -> &str {
    steps
        .iter()
        .rev()
        .find_map(|s| match s {
            Step::Key(k) => Some(k.as_str()),
            Step::Index(_) => None,
        })
        .unwrap_or("")
}

/// What a leaf of the document holds.
pub(crate) enum Leaf {
    Number {
        si: f64,
        dim: Option<Dimension>,
    },
    /// A whole-number field (count, seed): read as an integer by the parser, so not dispersible.
    Whole,
    Other(String),
}

pub(crate) const WHOLE_NUMBER_KEYS: [&str; 2] = ["count", "seed"];

pub(crate) fn classify(v: &Value, key: &str) -> Leaf {
    let numeric = matches!(v, Value::Integer(_) | Value::Float(_))
        || v.as_str().is_some_and(|s| quantity(s).is_some());
    if numeric && WHOLE_NUMBER_KEYS.contains(&key) {
        return Leaf::Whole;
    }
    match v {
        Value::Integer(i) => Leaf::Number {
            si: *i as f64,
            dim: None,
        },
        Value::Float(f) if f.is_finite() => Leaf::Number { si: *f, dim: None },
        Value::String(s) => match quantity(s) {
            Some(q) if q.si.is_finite() => Leaf::Number {
                si: q.si,
                dim: q.dim,
            },
            _ => Leaf::Other(format!("the string {} (not a quantity)", show(v))),
        },
        other => Leaf::Other(describe(other)),
    }
}

pub(crate) fn describe(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string \"{s}\""),
        Value::Integer(_) | Value::Float(_) => format!("the number {v}"),
        Value::Boolean(b) => format!("the boolean {b}"),
        Value::Datetime(d) => format!("the date-time {d}"),
        Value::Array(_) => "an array".into(),
        Value::Table(_) => "a table".into(),
    }
}

pub(crate) fn collect(v: &Value, prefix: String, key: &str, out: &mut Vec<String>) {
    match v {
        Value::Table(t) => {
            for (k, x) in t {
                if prefix.is_empty() && (k == "dispersion" || k == "noise") {
                    continue;
                }
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                collect(x, p, k, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                let p = match label(a, i) {
                    Some(n) => format!("{prefix}.{n}"),
                    None => format!("{prefix}[{i}]"),
                };
                collect(x, p, key, out);
            }
        }
        leaf => {
            if matches!(classify(leaf, key), Leaf::Number { .. }) {
                out.push(prefix);
            }
        }
    }
}

/// The dimension the mission parser (apogee_mission::parse) reads a field in, by its keys-only path; None for
/// fields it does not know (a caller's defaults, or keys of a future version).
pub(crate) fn field_dimension(generic: &str) -> Option<Dimension> {
    use Dimension::*;
    const FIELDS: &[(&str, Dimension)] = &[
        ("site.latitude", Angle),
        ("site.longitude", Angle),
        ("site.elevation", Length),
        ("atmosphere.temperature", Temperature),
        ("atmosphere.pressure", Pressure),
        ("atmosphere.relative_humidity", Dimensionless),
        ("atmosphere.dew_point", Temperature),
        ("wind.speed", Speed),
        ("wind.from", Angle),
        ("wind.height", Length),
        ("wind.reference_height", Length),
        ("wind.exponent", Dimensionless),
        ("wind.roughness_length", Length),
        ("turbulence.wind_speed_20ft", Speed),
        ("turbulence.max_altitude", Length),
        ("turbulence.spacing", Length),
        ("rail.length", Length),
        ("rail.elevation", Angle),
        ("rail.inclination", Angle),
        ("rail.azimuth", Angle),
        ("rail.heading", Angle),
        ("rail.buttons", Length),
        ("rocket.mass", Mass),
        ("rocket.center_of_mass", Length),
        ("rocket.inertia_axial", Inertia),
        ("rocket.inertia_transverse", Inertia),
        ("rocket.reference_diameter", Length),
        ("rocket.nose.length", Length),
        ("rocket.nose.diameter", Length),
        ("rocket.nose.ogive_radius", Length),
        ("rocket.nose.k", Dimensionless),
        ("rocket.nose.n", Dimensionless),
        ("rocket.body_tubes.length", Length),
        ("rocket.body_tubes.diameter", Length),
        ("rocket.body_tubes.position", Length),
        ("rocket.transitions.length", Length),
        ("rocket.transitions.fore_diameter", Length),
        ("rocket.transitions.aft_diameter", Length),
        ("rocket.transitions.position", Length),
        ("rocket.fins.root_chord", Length),
        ("rocket.fins.tip_chord", Length),
        ("rocket.fins.span", Length),
        ("rocket.fins.sweep_length", Length),
        ("rocket.fins.sweep_angle", Angle),
        ("rocket.fins.cant", Angle),
        ("rocket.fins.thickness", Length),
        ("rocket.fins.position", Length),
        ("rocket.fins.body_diameter", Length),
        ("rocket.drag", Dimensionless),
        ("rocket.drag.power_off", Dimensionless),
        ("rocket.drag.power_on", Dimensionless),
        ("rocket.drag.nozzle_exit_diameter", Length),
        ("rocket.drag.launch_lugs.outer_diameter", Length),
        ("rocket.drag.launch_lugs.inner_diameter", Length),
        ("rocket.drag.launch_lugs.length", Length),
        ("rocket.drag.rail_buttons.diameter", Length),
        ("rocket.drag.rail_buttons.height", Length),
        ("motor.position", Length),
        ("motor.dry_mass", Mass),
        ("motor.dry_center_from_nozzle", Length),
        ("motor.dry_inertia_axial", Inertia),
        ("motor.dry_inertia_transverse", Inertia),
        ("motor.propellant_mass", Mass),
        ("motor.nozzle_exit_diameter", Length),
        ("motor.thrust_scale", Dimensionless),
        ("motor.grain.density", Density),
        ("motor.grain.outer_diameter", Length),
        ("motor.grain.core_diameter", Length),
        ("motor.grain.height", Length),
        ("motor.grain.separation", Length),
        ("motor.grain.center_from_nozzle", Length),
        ("motor.grain.length", Length),
        ("motor.ignition.delay", Time),
        ("motor.ignition.time", Time),
        ("motor.ignition.altitude", Length),
        ("stages.mass", Mass),
        ("stages.center_of_mass", Length),
        ("stages.inertia_axial", Inertia),
        ("stages.inertia_transverse", Inertia),
        ("stages.drag", Dimensionless),
        ("stages.drag.power_off", Dimensionless),
        ("stages.stack_drag", Dimensionless),
        ("stages.stack_drag.power_off", Dimensionless),
        ("stages.stack_drag.power_on", Dimensionless),
        ("stages.separation.delay", Time),
        ("stages.separation.time", Time),
        ("stages.separation.altitude", Length),
        ("stages.motor.position", Length),
        ("stages.motor.dry_mass", Mass),
        ("stages.motor.propellant_mass", Mass),
        ("stages.motor.thrust_scale", Dimensionless),
        ("stages.motor.ignition.delay", Time),
        ("stages.motor.ignition.time", Time),
        ("stages.motor.ignition.altitude", Length),
        ("stages.parachutes.cd_s", Area),
        ("stages.parachutes.lag", Time),
        ("stages.parachutes.trigger.altitude", Length),
        ("stages.parachutes.trigger.delay", Time),
        ("parachutes.cd_s", Area),
        ("parachutes.lag", Time),
        ("parachutes.trigger.altitude", Length),
        ("parachutes.trigger.delay", Time),
        ("rocket.pods.mass", Mass),
        ("rocket.pods.center_of_mass", Length),
        ("rocket.pods.inertia_axial", Inertia),
        ("rocket.pods.inertia_transverse", Inertia),
        ("rocket.pods.radial_position", Length),
        ("rocket.pods.position", Length),
        ("rocket.pods.separation.delay", Time),
        ("rocket.pods.separation.time", Time),
        ("rocket.pods.drag", Dimensionless),
        ("rocket.pods.drag.power_off", Dimensionless),
        ("rocket.pods.motor.position", Length),
        ("rocket.pods.motor.dry_mass", Mass),
        ("rocket.pods.motor.propellant_mass", Mass),
        ("rocket.pods.motor.thrust_scale", Dimensionless),
        ("rocket.pods.parachutes.cd_s", Area),
        ("rocket.pods.parachutes.lag", Time),
        ("rocket.pods.parachutes.trigger.altitude", Length),
        ("rocket.pods.parachutes.trigger.delay", Time),
        ("stages.pods.mass", Mass),
        ("stages.pods.center_of_mass", Length),
        ("stages.pods.inertia_axial", Inertia),
        ("stages.pods.inertia_transverse", Inertia),
        ("stages.pods.radial_position", Length),
        ("stages.pods.position", Length),
        ("stages.pods.separation.delay", Time),
        ("stages.pods.separation.time", Time),
        ("stages.pods.drag", Dimensionless),
        ("stages.pods.drag.power_off", Dimensionless),
        ("stages.pods.motor.position", Length),
        ("stages.pods.motor.dry_mass", Mass),
        ("stages.pods.motor.propellant_mass", Mass),
        ("stages.pods.motor.thrust_scale", Dimensionless),
        ("stages.pods.parachutes.cd_s", Area),
        ("stages.pods.parachutes.lag", Time),
        ("stages.pods.parachutes.trigger.altitude", Length),
        ("stages.pods.parachutes.trigger.delay", Time),
        ("rocket.tube_fins.length", Length),
        ("rocket.tube_fins.outer_diameter", Length),
        ("rocket.tube_fins.thickness", Length),
        ("rocket.tube_fins.position", Length),
        ("rocket.body_tubes.drag_override", Dimensionless),
        ("rocket.transitions.drag_override", Dimensionless),
        ("rocket.fins.drag_override", Dimensionless),
        ("rocket.tube_fins.drag_override", Dimensionless),
        ("stages.tube_fins.length", Length),
        ("stages.tube_fins.outer_diameter", Length),
        ("stages.tube_fins.thickness", Length),
        ("stages.tube_fins.position", Length),
        ("stages.body_tubes.drag_override", Dimensionless),
        ("stages.transitions.drag_override", Dimensionless),
        ("stages.fins.drag_override", Dimensionless),
        ("stages.tube_fins.drag_override", Dimensionless),
        ("rocket.nose.drag_override", Dimensionless),
        ("simulation.rtol", Dimensionless),
        ("simulation.atol", Dimensionless),
        ("simulation.max_step", Time),
        ("simulation.step", Time),
        ("simulation.output_rate", Dimensionless),
        ("simulation.descent_output_rate", Dimensionless),
        ("simulation.max_time", Time),
    ];
    FIELDS.iter().find(|f| f.0 == generic).map(|f| f.1)
}
