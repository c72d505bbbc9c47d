//! Motors that fail to light: each motor of a mount with a `misfire_probability` fails, in each Monte Carlo
//! flight, with that probability, independently of the others (a Bernoulli trial per motor). The flight's failed
//! motors are written into its mission as the mount's `unlit` list, so the flight is built and flown like a
//! mission that names them.

use rand::RngExt;

use apogee_mission::MissionSpec;

/// A motor mount whose motors may fail to light.
#[derive(Debug, Clone, PartialEq)]
pub struct Misfire {
    /// Its stage's index in `[[stages]]` (None for `[motor]`), and its index among the further mounts (None for
    /// the stage's own mount).
    stage: Option<usize>,
    mount: Option<usize>,
    /// The flights.csv column of the number of its motors that failed: `motor.unlit`, `motor.mounts[1].unlit`,
    /// `stages.booster.motor.unlit`.
    pub column: String,
    pub count: u32,
    pub probability: f64,
}

/// The mission's mounts with a misfire probability, `[motor]`'s first, then each stage's from the top.
pub fn sites(spec: &MissionSpec) -> Vec<Misfire> {
    let mut out = Vec::new();
    let motors = std::iter::once((None, "motor".to_string(), &spec.motor)).chain(
        spec.stages
            .iter()
            .enumerate()
            .map(|(j, s)| (Some(j), format!("stages.{}.motor", s.name), &s.motor)),
    );
    for (stage, base, motor) in motors {
        let mounts = std::iter::once((None, motor))
            .chain(motor.mounts.iter().enumerate().map(|(i, m)| (Some(i), m)));
        for (mount, m) in mounts {
            if m.misfire_probability > 0.0 {
                let column = match mount {
                    None => format!("{base}.unlit"),
                    Some(i) => format!("{base}.mounts[{i}].unlit"),
                };
                out.push(Misfire {
                    stage,
                    mount,
                    column,
                    count: m.count,
                    probability: m.misfire_probability,
                });
            }
        }
    }
    out
}

/// Draws each site's failed motors from `rng` and writes them into the flight's mission `doc` as `unlit`
/// (1-based motor numbers); returns how many failed at each site.
pub fn draw(sites: &[Misfire], doc: &mut toml::Value, rng: &mut impl rand::Rng) -> Vec<f64> {
    sites
        .iter()
        .map(|site| {
            let failed: Vec<toml::Value> = (1..=site.count)
                .filter(|_| rng.random::<f64>() < site.probability)
                .map(|k| toml::Value::Integer(k as i64))
                .collect();
            let n = failed.len() as f64;
            if let Some(t) = mount_table(doc, site) {
                t.remove("misfire_probability");
                t.insert("unlit".into(), toml::Value::Array(failed));
            }
            n
        })
        .collect()
}

/// The site's motor table in the mission document.
fn mount_table<'d>(doc: &'d mut toml::Value, site: &Misfire) -> Option<&'d mut toml::Table> {
    let motor = match site.stage {
        None => doc.get_mut("motor")?,
        Some(j) => doc.get_mut("stages")?.get_mut(j)?.get_mut("motor")?,
    };
    let table = match site.mount {
        None => motor,
        Some(i) => motor.get_mut("mounts")?.get_mut(i)?,
    };
    table.as_table_mut()
}
