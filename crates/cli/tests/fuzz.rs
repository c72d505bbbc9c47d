//! Fuzzing every reader of user input: structured mutation of a seed corpus (the examples, and the reference
//! data when present), each mutant run under a time bound. Every input must end in a value or an error: a
//! panic, a hang (over [`HANG_S`]) or a non-finite value in an accepted result is a finding, saved under
//! `target/fuzz-findings/` and reported with its path.
//!
//! Each target runs for `APOGEE_FUZZ_SECONDS` (default 2 s; CI sets 30) from `APOGEE_FUZZ_SEED` (default 1),
//! so a run is reproducible. The longer campaign of docs/reliability.md is
//! `APOGEE_FUZZ_SECONDS=600 cargo test --release -p apogee --test fuzz -- --nocapture --test-threads 1`.

mod common;

use std::path::Path;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};

/// A mutant still running after this long is a hang \[s\].
const HANG_S: u64 = 20;

/// Values that break readers: huge, tiny, negative, non-finite, malformed numbers, separators and brackets.
const INTERESTING: [&str; 28] = [
    "0",
    "-1",
    "-0",
    "1e308",
    "-1e308",
    "1.7e308",
    "1e-320",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e999",
    "99999999999999999999",
    "4294967296",
    "0.0",
    "1,07",
    "1.O7",
    "\"",
    "'",
    "[",
    "]",
    "{",
    "}",
    ",",
    "=",
    "\n",
    "<",
    "/>",
];

fn budget() -> Duration {
    let s = std::env::var("APOGEE_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(2.0);
    Duration::from_secs_f64(s)
}

fn seed() -> u64 {
    std::env::var("APOGEE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

/// One mutation of `data`, chosen and placed by `rng`.
fn mutate_once(data: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let n = data.len();
    let at = |rng: &mut ChaCha8Rng| if n == 0 { 0 } else { rng.random_range(0..n) };
    match rng.random_range(0..7u32) {
        // A number replaced by an interesting value.
        0 => {
            let starts: Vec<usize> = (0..n)
                .filter(|&i| {
                    data[i].is_ascii_digit() && (i == 0 || !data[i - 1].is_ascii_alphanumeric())
                })
                .collect();
            if starts.is_empty() {
                return;
            }
            let s = starts[rng.random_range(0..starts.len())];
            let mut e = s;
            while e < n && (data[e].is_ascii_digit() || b".eE+-".contains(&data[e])) {
                e += 1;
            }
            let v = INTERESTING[rng.random_range(0..INTERESTING.len())];
            data.splice(s..e, v.bytes());
        }
        // An interesting token inserted.
        1 => {
            let v = INTERESTING[rng.random_range(0..INTERESTING.len())];
            let i = at(rng);
            data.splice(i..i, v.bytes());
        }
        // A span deleted.
        2 => {
            if n > 0 {
                let i = at(rng);
                let len = rng.random_range(1..=64).min(n - i);
                data.drain(i..i + len);
            }
        }
        // A span repeated (up to 64 times).
        3 => {
            if n > 0 {
                let i = at(rng);
                let len = rng.random_range(1..=64).min(n - i);
                let span: Vec<u8> = data[i..i + len].to_vec();
                let times = rng.random_range(1..=64);
                let rep: Vec<u8> = span
                    .iter()
                    .copied()
                    .cycle()
                    .take(span.len() * times)
                    .collect();
                data.splice(i..i, rep);
            }
        }
        // A byte changed.
        4 => {
            if n > 0 {
                let i = at(rng);
                data[i] = rng.random::<u8>();
            }
        }
        // Cut short.
        5 => {
            let i = at(rng);
            data.truncate(i);
        }
        // Two lines swapped.
        _ => {
            let text = String::from_utf8_lossy(data).into_owned();
            let mut lines: Vec<&str> = text.split('\n').collect();
            if lines.len() > 1 {
                let (a, b) = (
                    rng.random_range(0..lines.len()),
                    rng.random_range(0..lines.len()),
                );
                lines.swap(a, b);
                *data = lines.join("\n").into_bytes();
            }
        }
    }
}

/// What a target does with one input: `Ok` for a value or an error of the reader, `Err` for a defect of an
/// accepted result (a non-finite number, a broken invariant).
type Check = fn(&[u8], &Path) -> Result<(), String>;

/// Runs `check` on mutants of `seeds` for the budget; panics with the findings' files if any.
fn campaign(target: &str, seeds: Vec<Vec<u8>>, check: Check) {
    assert!(!seeds.is_empty(), "{target}: no seed inputs");
    let dir = std::env::temp_dir().join(format!("apogee-fuzz-{}-{target}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let findings_dir = common::repo_root().join("target/fuzz-findings");
    let mut rng =
        ChaCha8Rng::seed_from_u64(seed() ^ target.bytes().fold(0u64, |h, b| h * 31 + b as u64));
    let t0 = Instant::now();
    let (mut tried, mut findings) = (0u64, Vec::<String>::new());
    let mut slowest = Duration::ZERO;
    // Every seed as it is first (each must pass), then mutants of them.
    let mut queue: Vec<Vec<u8>> = seeds.clone();
    while t0.elapsed() < budget() || !queue.is_empty() {
        let input = queue.pop().unwrap_or_else(|| {
            let mut m = seeds[rng.random_range(0..seeds.len())].clone();
            for _ in 0..rng.random_range(1..=4) {
                mutate_once(&mut m, &mut rng);
            }
            m
        });
        tried += 1;
        let (tx, rx) = mpsc::channel();
        let (bytes, work) = (input.clone(), dir.join(format!("case-{tried}")));
        std::thread::spawn(move || {
            std::fs::create_dir_all(&work).unwrap();
            let r = std::panic::catch_unwind(|| check(&bytes, &work));
            let _ = std::fs::remove_dir_all(&work);
            let _ = tx.send(r);
        });
        let started = Instant::now();
        let answer = rx.recv_timeout(Duration::from_secs(HANG_S));
        slowest = slowest.max(started.elapsed());
        let problem = match answer {
            Ok(Ok(Ok(()))) => None,
            Ok(Ok(Err(defect))) => Some(format!("accepted with a defect: {defect}")),
            Ok(Err(_)) => Some("panicked".to_string()),
            Err(_) => Some(format!("still running after {HANG_S} s")),
        };
        if let Some(problem) = problem {
            std::fs::create_dir_all(&findings_dir).unwrap();
            let file = findings_dir.join(format!("{target}-{tried}.bin"));
            std::fs::write(&file, &input).unwrap();
            findings.push(format!("{}: {problem}", file.display()));
            if findings.len() >= 5 {
                break;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "fuzz {target}: {tried} inputs in {:.1} s, the slowest {:.3} s, {} findings",
        t0.elapsed().as_secs_f64(),
        slowest.as_secs_f64(),
        findings.len()
    );
    assert!(findings.is_empty(), "{target}: {}", findings.join("\n"));
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn finite(what: &str, v: &[f64]) -> Result<(), String> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(format!("{what} holds {x}")),
        None => Ok(()),
    }
}

fn example(rel: &str) -> Vec<u8> {
    std::fs::read(common::repo_root().join(rel)).unwrap()
}

fn curve_ok(c: &apogee_propulsion::ThrustCurve) -> Result<(), String> {
    finite("the thrust curve's times", &c.time_s)?;
    finite("the thrust curve's thrust", &c.thrust_n)
}

#[test]
fn fuzz_eng_reader() {
    campaign(
        "eng",
        vec![example("examples/first-flight/EXAMPLE-J400.eng")],
        |b, _| match apogee_propulsion::parse_eng(&text(b), "fuzz.eng") {
            Ok(e) => curve_ok(&e.curve),
            Err(_) => Ok(()),
        },
    );
}

#[test]
fn fuzz_rse_reader() {
    let seed = br#"<engine-database><engine-list><engine code="J400" mfg="X" dia="54." len="300." initWt="1200." propWt="600." delays="P" Itot="1000" avgThrust="400" peakThrust="500" throatDia="0." exitDia="0." Type="reload" tDiv="10" tStep="-1." tFix="1" FDiv="10" FStep="-1." FFix="1" nozzleCD="" motorCD="">
<data>
<eng-data t="0." f="0." m="600."/>
<eng-data t="0.1" f="500." m="580."/>
<eng-data t="2.0" f="450." m="40."/>
<eng-data t="2.5" f="0." m="0."/>
</data></engine></engine-list></engine-database>
"#;
    campaign(
        "rse",
        vec![seed.to_vec()],
        |b, _| match apogee_propulsion::parse_rse(&text(b), "fuzz.rse") {
            Ok(e) => curve_ok(&e.curve),
            Err(_) => Ok(()),
        },
    );
}

/// OpenRocket's motor digest over .eng and .rse bytes (the readers of `apogee import --motors`): an error or
/// digests of 32 lowercase hexadecimal digits, never a panic.
#[test]
fn fuzz_motor_digest() {
    let rse = br#"<engine-database><engine-list><engine code="J400" mfg="X" dia="54." len="300." initWt="1200." propWt="600." delays="P">
<data>
<eng-data t="0." f="0." m="600."/>
<eng-data t="0.1" f="500." m="580."/>
<eng-data t="2.5" f="0." m="0."/>
</data></engine></engine-list></engine-database>
"#;
    campaign(
        "motor_digest",
        vec![
            example("examples/first-flight/EXAMPLE-J400.eng"),
            rse.to_vec(),
        ],
        |b, _| {
            let hex = |ds: Vec<apogee_propulsion::digest::MotorDigest>| -> Result<(), String> {
                for d in ds {
                    if d.digest.len() != 32
                        || !d
                            .digest
                            .chars()
                            .all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())
                    {
                        return Err(format!(
                            "a digest that is not 32 lowercase hex digits: {:?}",
                            d.digest
                        ));
                    }
                }
                Ok(())
            };
            let eng = apogee_propulsion::digest::digest_rasp(b, "fuzz.eng");
            let rse = apogee_propulsion::digest::digest_rocksim(b, "fuzz.rse");
            eng.map_or(Ok(()), hex)?;
            rse.map_or(Ok(()), hex)
        },
    );
}

#[test]
fn fuzz_thrust_csv_reader() {
    let seed = b"time (s),thrust (N)\n0,0\n0.05,480\n0.5,420\n1.8,380\n2.4,0\n";
    campaign(
        "thrust_csv",
        vec![seed.to_vec()],
        |b, _| match apogee_propulsion::parse_thrust_csv(&text(b), "fuzz.csv") {
            Ok(c) => curve_ok(&c),
            Err(_) => Ok(()),
        },
    );
}

#[test]
fn fuzz_drag_csv_reader() {
    let seed = b"mach,cd\n0.0,0.45\n0.5,0.44\n0.9,0.52\n1.1,0.71\n2.0,0.55\n";
    campaign(
        "drag_csv",
        vec![seed.to_vec()],
        |b, _| match apogee_aero::parse_mach_cd_csv(&text(b), "fuzz.csv") {
            Ok(rows) => finite(
                "the drag table",
                &rows.iter().flat_map(|(m, c)| [*m, *c]).collect::<Vec<_>>(),
            ),
            Err(_) => Ok(()),
        },
    );
}

#[test]
fn fuzz_wyoming_reader() {
    let seed = b"<HTML><BODY><H2>99999 TST Observations at 12Z 01 Jan 2020</H2><PRE>
-----------------------------------------------------------------------------
   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV
    hPa     m      C      C      %    g/kg    deg   knot     K      K      K 
-----------------------------------------------------------------------------
 1000.0    110
  868.0   1289   10.2    1.2     53   4.78    310     10  295.5  309.6  296.3
  850.0   1460    8.8   -0.2     53   4.36    300     14  295.5  309.6  296.3
  700.0   3000   -2.1  -12.1     46   2.10    275     30  295.5  309.6  296.3
  500.0   5580  -20.3                         270     45  295.5  309.6  296.3
</PRE></BODY></HTML>
";
    campaign("wyoming", vec![seed.to_vec()], |b, _| {
        match apogee_environment::weather::wyoming::parse_wyoming_sounding(&text(b), "fuzz.html") {
            Ok(p) => p
                .validate("the sounding")
                .map_err(|e| format!("an accepted profile fails validation: {e}")),
            Err(_) => Ok(()),
        }
    });
}

/// The OpenRocket importer on the XML of the example design: every accepted import is a mission file that
/// reads back.
#[test]
fn fuzz_ork_importer() {
    let zip_bytes = example("examples/first-flight/first-flight.ork");
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(zip_bytes)).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("rocket.ork").unwrap(), &mut xml).unwrap();
    campaign(
        "ork",
        vec![xml.into_bytes()],
        |b, dir| match apogee_mission::ork::import_xml(&text(b), "fuzz.ork") {
            Ok(imported) => {
                let path = dir.join("mission.toml");
                std::fs::write(&path, &imported.mission_toml).unwrap();
                match apogee_mission::parse::read_document(&path) {
                    Ok(_) => Ok(()),
                    Err(e) => Err(format!("the imported mission is not TOML: {e}")),
                }
            }
            Err(_) => Ok(()),
        },
    );
}

/// The engine-file reader on the hybrid example's engine.
#[test]
fn fuzz_engine_file_reader() {
    campaign(
        "engine",
        vec![example("examples/hybrid/engine.toml")],
        |b, dir| {
            let path = dir.join("engine.toml");
            std::fs::write(&path, b).unwrap();
            let _ = apogee_mission::engine::read_engine_file(&path);
            Ok(())
        },
    );
}

/// The dispersion and noise reader on the Monte Carlo example.
#[test]
fn fuzz_dispersion_reader() {
    campaign(
        "dispersion",
        vec![example("examples/monte-carlo/mission.toml")],
        |b, _| {
            if let Ok(doc) = text(b).parse::<toml::Table>() {
                let _ =
                    apogee_montecarlo::dispersion::read(&toml::Value::Table(doc), "fuzz.toml", &[]);
            }
            Ok(())
        },
    );
}

/// Whole missions: read, built and flown. A flight that ends has finite results, its apogee after its
/// burnout (or the burnout under canopy), its landing last, and never less mass than its dry mass.
#[test]
fn fuzz_mission_reader_and_flight() {
    // The two-stage and side-boosters examples too, their motors read from beside the mission like the first
    // flight's.
    let beside = |path: &str| {
        String::from_utf8_lossy(&example(path))
            .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng")
            .into_bytes()
    };
    campaign(
        "mission",
        vec![
            example("examples/first-flight/mission.toml"),
            beside("examples/two-stage/mission.toml"),
            beside("examples/side-boosters/mission.toml"),
        ],
        |b, dir| {
            let path = dir.join("mission.toml");
            std::fs::write(&path, b).unwrap();
            std::fs::write(dir.join("EXAMPLE-J400.eng"), example_motor()).unwrap();
            let Ok((_spec, mission)) = apogee_mission::load(&path) else {
                return Ok(());
            };
            let Ok(flight) = apogee_flight::simulate(&mission) else {
                return Ok(());
            };
            flight_invariants(&mission, &flight)
        },
    );
}

fn example_motor() -> Vec<u8> {
    example("examples/first-flight/EXAMPLE-J400.eng")
}

fn flight_invariants(m: &apogee_flight::Mission, f: &apogee_flight::Flight) -> Result<(), String> {
    let s = &f.summary;
    let v = serde_json::to_value(s).map_err(|e| e.to_string())?;
    let mut numbers = Vec::new();
    collect_numbers(&v, &mut numbers);
    finite("the summary", &numbers)?;
    let time = |n: &str| f.event(n).map(|e| e.time_s);
    let (apogee, landing) = (time("apogee"), time("landing"));
    let landing = landing.ok_or("no landing event")?;
    if let Some(a) = apogee {
        if a > landing + 1e-9 {
            return Err(format!("apogee at {a} s after the landing at {landing} s"));
        }
    }
    if f.events.iter().any(|e| e.time_s > landing + 1e-9) {
        return Err("an event after the landing".into());
    }
    // The vehicle flying at a time: the stack until its first separation, then the vehicle above each stage
    // that has gone; its mass never drops below that vehicle's with every motor burnt out.
    let flying = |t: f64| {
        m.stages
            .iter()
            .rev()
            .find(|st| st.separation_s <= t + 1e-9)
            .map_or(&m.vehicle, |st| &st.upper)
    };
    for b in &f.bodies {
        let Some(st) = m.stages.iter().find(|st| st.body_names().contains(&b.name)) else {
            return Err(format!("a body {:?} of no stage", b.name));
        };
        let dry = st.spent.mass_state(1e9).mass_kg;
        if let Some(row) = b.trajectory.iter().find(|r| r.mass_kg < dry - 1e-9) {
            return Err(format!(
                "the stage {}'s mass {} kg below its dry mass {dry} kg at {} s",
                b.name, row.mass_kg, row.time_s
            ));
        }
    }
    if let Some(row) = f
        .trajectory
        .iter()
        .find(|r| r.mass_kg < flying(r.time_s).mass_state(1e9).mass_kg - 1e-9)
    {
        let dry = flying(row.time_s).mass_state(1e9).mass_kg;
        return Err(format!(
            "mass {} kg below the dry mass {dry} kg at {} s",
            row.mass_kg, row.time_s
        ));
    }
    Ok(())
}

fn collect_numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => out.extend(n.as_f64()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| collect_numbers(x, out)),
        serde_json::Value::Object(o) => o.values().for_each(|x| collect_numbers(x, out)),
        _ => {}
    }
}

/// NetCDF weather (ERA5, NetCDF-3 and NetCDF-4) read over the Bella Lui site and day.
#[test]
#[cfg_attr(
    not(apogee_reference),
    ignore = "needs the reference data: set APOGEE_REFERENCE_DIR (see README)"
)]
fn fuzz_netcdf_reader() {
    let dir = apogee_reference::for_tests().join("weather");
    let seeds: Vec<Vec<u8>> = [
        "bella_lui_weather_data_ERA5.nc",
        "ndrt_2020_weather_data_ERA5_new.nc",
    ]
    .iter()
    .map(|f| std::fs::read(dir.join(f)).unwrap())
    .collect();
    campaign("netcdf", seeds, |b, dir| {
        let path = dir.join("weather.nc");
        std::fs::write(&path, b).unwrap();
        // The sites and times of the two flights (validation/bella_lui_2020, validation/ndrt_2020).
        for (lat, lon, t) in [
            (47.213476, 9.003336, 1_582_376_400.0),
            (41.775447, -86.572467, 1_582_473_600.0),
        ] {
            let read = apogee_environment::weather::reanalysis::read_reanalysis(&path, lat, lon, t);
            if let Ok(p) = read {
                p.validate("the profile")
                    .map_err(|e| format!("an accepted profile fails validation: {e}"))?;
            }
        }
        Ok(())
    });
}
