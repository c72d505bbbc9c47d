//! `apogee mc` and `apogee merge`: a Monte Carlo run and its results.

use anyhow::{Context, Result};
use apogee_montecarlo::{collect, run, RunOptions, Study};
use std::path::{Path, PathBuf};

pub fn parse_shard(s: &str) -> Result<(u64, u64)> {
    let (k, m) = s
        .split_once('/')
        .with_context(|| format!("--shard {s}: expected K/M, e.g. 3/10"))?;
    let k: u64 = k
        .trim()
        .parse()
        .with_context(|| format!("--shard {s}: K is not a whole number"))?;
    let m: u64 = m
        .trim()
        .parse()
        .with_context(|| format!("--shard {s}: M is not a whole number"))?;
    anyhow::ensure!(
        m >= 1 && (1..=m).contains(&k),
        "--shard {s}: expected 1 <= K <= M"
    );
    Ok((k, m))
}

#[allow(clippy::too_many_arguments)]
pub fn mc(
    mission: PathBuf,
    flights: u64,
    seed: u64,
    out: PathBuf,
    resume: bool,
    shard: Option<String>,
    threads: Option<usize>,
    block: u64,
    quiet: bool,
) -> Result<()> {
    let shard = match shard {
        Some(s) => parse_shard(&s)?,
        None => (1, 1),
    };
    let study = Study::load(&mission)?;
    let opts = RunOptions {
        flights,
        seed,
        shard,
        resume,
        progress: !quiet,
        block,
        stop_after_blocks: None,
    };
    let t0 = std::time::Instant::now();
    let flown = match threads {
        Some(t) => {
            anyhow::ensure!(t >= 1, "--threads {t}: expected at least 1");
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()?
                .install(|| run(&study, &out, &opts))?
        }
        None => run(&study, &out, &opts)?,
    };
    let secs = t0.elapsed().as_secs_f64();
    if !quiet {
        println!(
            "{}: {flown} flights in {secs:.1} s ({:.0} flights/s)",
            study.nominal.name,
            flown as f64 / secs.max(1e-9)
        );
    }
    if shard == (1, 1) {
        finish(std::slice::from_ref(&out), &out, quiet)
    } else {
        if !quiet {
            println!(
                "shard {}/{} written to {}; combine the shards with `apogee merge --out DIR <shard dirs>`",
                shard.0,
                shard.1,
                out.display()
            );
        }
        Ok(())
    }
}

pub fn merge(dirs: Vec<PathBuf>, out: PathBuf, quiet: bool) -> Result<()> {
    anyhow::ensure!(!dirs.is_empty(), "no shard directories given");
    finish(&dirs, &out, quiet)
}

/// Write the results of complete run directories into `out`: flights.csv, nominal.csv, landing.json,
/// landing.kml and the plots.
fn finish(dirs: &[PathBuf], out: &Path, quiet: bool) -> Result<()> {
    use apogee_report::mc_plots::{envelope, histogram, landing_map, EnvelopeData};
    let res = collect(dirs)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let study = Study::load(Path::new(&res.info.mission))
        .with_context(|| format!("the run's mission {}", res.info.mission))?;
    anyhow::ensure!(
        study.mission_sha256 == res.info.mission_sha256,
        "{} changed since the run (its hash differs from run.json's)",
        res.info.mission
    );

    // flights.csv: the journal's rows in index order.
    let mut csv = format!("{}\n", res.header);
    for row in res.rows.values() {
        csv.push_str(row);
        csv.push('\n');
    }
    apogee_report::write_atomically(&out.join("flights.csv"), csv.as_bytes())?;
    apogee_report::write_atomically(&out.join("nominal.csv"), res.stats.to_csv().as_bytes())?;

    // Landing and apogee points of the flights that finished.
    let cols: Vec<&str> = res.header.split(',').collect();
    let col = |name: &str| cols.iter().position(|c| *c == name);
    let (ie, in_, iae, ian, iapo, ist) = (
        col("landing_east_m"),
        col("landing_north_m"),
        col("apogee_east_m"),
        col("apogee_north_m"),
        col("apogee_agl_m"),
        col("status"),
    );
    let mut landings = Vec::new();
    let mut apogees = Vec::new();
    let mut apogee_alt = Vec::new();
    let mut failed = 0usize;
    let mut first_failure: Option<(String, String)> = None;
    for row in res.rows.values() {
        let c: Vec<&str> = row.split(',').collect();
        let get = |i: Option<usize>| i.and_then(|i| c.get(i)).and_then(|s| s.parse::<f64>().ok());
        if let Some(status) = ist.and_then(|i| c.get(i)).filter(|s| **s != "ok") {
            failed += 1;
            first_failure.get_or_insert_with(|| (c[0].to_string(), status.to_string()));
            continue;
        }
        if let (Some(e), Some(n)) = (get(ie), get(in_)) {
            landings.push([e, n]);
        }
        if let (Some(e), Some(n)) = (get(iae), get(ian)) {
            apogees.push([e, n]);
        }
        if let Some(a) = get(iapo) {
            apogee_alt.push(a);
        }
    }
    if landings.len() < 2 {
        let why = first_failure
            .map(|(i, s)| format!("; the first failure, flight {i}: {s}"))
            .unwrap_or_default();
        anyhow::bail!(
            "{failed} of {} flights failed and {} landed: a landing analysis needs two landings{why} (every \
             flight's status is in {})",
            res.rows.len(),
            landings.len(),
            out.join("flights.csv").display()
        );
    }
    let landing = apogee_montecarlo::analyse(&landings).map_err(anyhow::Error::msg)?;
    let apogee = apogee_montecarlo::analyse(&apogees).map_err(anyhow::Error::msg)?;
    let mut alt = apogee_montecarlo::RunningStats::new();
    apogee_alt.iter().for_each(|&a| alt.push(a));
    // Each spent stage's landings, from its own columns (a flight in which it did not separate has none).
    let mut bodies = Vec::new();
    for name in study.stage_names() {
        let (be, bn) = (
            col(&format!("{name}_landing_east_m")),
            col(&format!("{name}_landing_north_m")),
        );
        let points: Vec<[f64; 2]> = res
            .rows
            .values()
            .filter(|row| ist.and_then(|i| row.split(',').nth(i)) == Some("ok"))
            .filter_map(|row| {
                let c: Vec<&str> = row.split(',').collect();
                let get =
                    |i: Option<usize>| i.and_then(|i| c.get(i)).and_then(|s| s.parse::<f64>().ok());
                Some([get(be)?, get(bn)?]).filter(|p| p[0].is_finite() && p[1].is_finite())
            })
            .collect();
        bodies.push((name, points));
    }
    let mut bodies_json = Vec::new();
    let mut body_analyses = Vec::new();
    for (name, points) in &bodies {
        let analysis = if points.len() >= 2 {
            Some(apogee_montecarlo::analyse(points).map_err(anyhow::Error::msg)?)
        } else {
            None
        };
        bodies_json.push(serde_json::json!({
            "name": name,
            "landed": points.len(),
            "landing": analysis,
        }));
        body_analyses.push(analysis);
    }
    let mut json = serde_json::json!({
        "flights": res.info.flights,
        "failed": failed,
        "seed": res.info.seed,
        "apogee_agl_m": { "mean": alt.mean(), "sd": alt.sd(), "min": alt.min(), "max": alt.max() },
        "landing": landing,
        "apogee_position": apogee,
    });
    if !bodies_json.is_empty() {
        json["bodies"] = serde_json::Value::Array(bodies_json);
    }
    apogee_report::write_atomically(
        &out.join("landing.json"),
        serde_json::to_string_pretty(&json)?.as_bytes(),
    )?;

    // KML: pad, landings, circles and ellipses around the mean landing point, the nominal trajectory; one file
    // for the top stage and one for each spent stage.
    let trajectory: Vec<(f64, f64, f64)> = study
        .nominal_flight
        .trajectory
        .iter()
        .map(|s| (s.latitude_deg, s.longitude_deg, s.altitude_asl_m))
        .collect();
    let curves = landing_kml(
        &out.join("landing.kml"),
        &study,
        &study.nominal.name,
        &landings,
        &landing,
        &trajectory,
    )?;
    for ((name, points), analysis) in bodies.iter().zip(&body_analyses) {
        let Some(analysis) = analysis else { continue };
        let trajectory: Vec<(f64, f64, f64)> = study
            .nominal_flight
            .bodies
            .iter()
            .filter(|b| &b.name == name)
            .flat_map(|b| b.trajectory.iter())
            .map(|s| (s.latitude_deg, s.longitude_deg, s.altitude_asl_m))
            .collect();
        let title = format!("{}: {name}", study.nominal.name);
        let curves = landing_kml(
            &out.join(format!("landing-{name}.kml")),
            &study,
            &title,
            points,
            analysis,
            &trajectory,
        )?;
        landing_map(
            &out.join(format!("landing_map-{name}.svg")),
            &format!("{title}: landing points ({} flights)", points.len()),
            points,
            &curves,
        )?;
    }

    // Plots.
    landing_map(
        &out.join("landing_map.svg"),
        &format!(
            "{}: landing points ({} flights)",
            study.nominal.name,
            landings.len()
        ),
        &landings,
        &curves,
    )?;
    histogram(
        &out.join("apogee_histogram.svg"),
        &format!("{}: apogee", study.nominal.name),
        "apogee above the pad (m)",
        &apogee_alt,
        40,
    )?;
    for (var, name, label) in [
        (
            0usize,
            "altitude_envelope.svg",
            "altitude above the pad (m)",
        ),
        (3usize, "speed_envelope.svg", "speed (m/s)"),
    ] {
        let (span, note) = envelope_span(&res.stats, var, res.info.flights);
        let cell = |f: &dyn Fn(&apogee_montecarlo::RunningStats) -> f64| -> Vec<f64> {
            span.clone().map(|i| f(res.stats.cell(var, i))).collect()
        };
        envelope(
            &out.join(name),
            &format!("{}: {label}", study.nominal.name),
            Some(&note),
            label,
            &EnvelopeData {
                t: &res.stats.times()[span.clone()],
                mean: &cell(&|c| c.mean()),
                sd: &cell(&|c| c.sd()),
                min: &cell(&|c| c.min()),
                max: &cell(&|c| c.max()),
            },
        )?;
    }
    // PNG copies of the plots, rendered with the bundled font.
    for name in [
        "landing_map",
        "apogee_histogram",
        "altitude_envelope",
        "speed_envelope",
    ] {
        apogee_report::png::svg_to_png(
            &out.join(format!("{name}.svg")),
            &out.join(format!("{name}.png")),
        )?;
    }
    if !quiet {
        let c50 = landing
            .circles
            .iter()
            .find(|c| (c.probability - 0.5).abs() < 1e-9);
        println!(
            "apogee {:.1} m +- {:.1} m (sd); landing mean {:.0} m east, {:.0} m north; CEP50 {:.0} m; {failed} failed",
            alt.mean(),
            alt.sd(),
            landing.mean_east_m,
            landing.mean_north_m,
            c50.map(|c| c.radius_m).unwrap_or(f64::NAN),
        );
        for ((name, points), analysis) in bodies.iter().zip(&body_analyses) {
            match analysis {
                Some(a) => println!(
                    "stage {name}: {} landed; landing mean {:.0} m east, {:.0} m north; CEP50 {:.0} m (landing-{name}.kml, landing_map-{name}.svg)",
                    points.len(),
                    a.mean_east_m,
                    a.mean_north_m,
                    a.circles
                        .iter()
                        .find(|c| (c.probability - 0.5).abs() < 1e-9)
                        .map(|c| c.radius_m)
                        .unwrap_or(f64::NAN),
                ),
                None => println!("stage {name}: {} landed, too few for a landing analysis", points.len()),
            }
        }
        println!(
            "wrote {}/flights.csv, nominal.csv, landing.json, landing.kml and the plots landing_map, apogee_histogram, altitude_envelope, speed_envelope (.svg and .png)",
            out.display()
        );
    }
    Ok(())
}

/// Share of the flights that must still count at a time for the envelope plots to show it.
const ENVELOPE_SHARE: f64 = 0.9;

/// The grid times an envelope plot shows, and the note that says which: while at least
/// [`ENVELOPE_SHARE`] of the flights still count. Each flight counts until its apogee, so near the end of
/// the grid only the flights that peak latest remain, and their mean, sd, min and max would bend the
/// envelope; nominal.csv keeps every time, with its `_n` column.
fn envelope_span(
    stats: &apogee_montecarlo::GridStats,
    var: usize,
    run_flights: u64,
) -> (std::ops::Range<usize>, String) {
    let (span, flights) = stats.span_with_share(var, ENVELOPE_SHARE);
    let pct = (100.0 * ENVELOPE_SHARE).round();
    let of = if flights == run_flights {
        format!("the {flights} flights")
    } else {
        format!("the {flights} flights that flew (of {run_flights})")
    };
    let note = match (span.start, span.end.checked_sub(1)) {
        (first, Some(last)) if first <= last => {
            let t = stats.times();
            let d = apogee_montecarlo::stats::time_decimals(t).unwrap_or(3);
            format!(
                "shown while at least {pct}% of {of} are still climbing: {:.d$} to {:.d$} s \
                 (each flight counts until its apogee)",
                t[first], t[last]
            )
        }
        _ => format!("no time at which {pct}% of {of} were climbing"),
    };
    (span, note)
}

/// Writes a KML file of landing points with their CEP circles and integer-sigma ellipses around the mean
/// landing point, and a trajectory; returns the curves (pad east/north) for the landing map.
fn landing_kml(
    path: &Path,
    study: &Study,
    name: &str,
    landings: &[[f64; 2]],
    landing: &apogee_montecarlo::Dispersion2d,
    trajectory: &[(f64, f64, f64)],
) -> Result<Vec<(String, Vec<[f64; 2]>)>> {
    use apogee_report::kml::{write_kml, KmlScene};
    let site = &study.nominal.site;
    let (lat0, lon0) = (site.latitude_deg, site.longitude_deg);
    let earth = &study.nominal.earth;
    let center = [landing.mean_east_m, landing.mean_north_m];
    let mut curves: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for c in &landing.circles {
        curves.push((
            format!("CEP {:.0}%", 100.0 * c.probability),
            c.polygon(center, 72),
        ));
    }
    for e in landing.ellipses.iter().filter(|e| e.sigma.fract() == 0.0) {
        curves.push((
            format!("{:.0}-sigma ellipse", e.sigma),
            e.polygon(center, 72),
        ));
    }
    let to_ll = |p: &[f64; 2]| earth.latlon_deg_of_pad_offset(p[0], p[1]);
    let regions: Vec<(String, Vec<(f64, f64)>)> = curves
        .iter()
        .map(|(name, pts)| (name.clone(), pts.iter().map(to_ll).collect()))
        .collect();
    let landing_ll: Vec<(f64, f64)> = landings.iter().map(to_ll).collect();
    let scene = KmlScene {
        name,
        pad: (lat0, lon0, site.elevation_m),
        landings: &landing_ll,
        regions: &regions,
        trajectory,
    };
    write_kml(path, &scene)?;
    Ok(curves)
}
