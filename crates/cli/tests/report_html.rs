//! `apogee report` end to end: real `fly`, `mc`, `engine` and `sweep` outputs are turned into
//! report.html, which is then loaded in headless Chromium with a probe script (added to a copy, never to
//! the shipped report) that records script errors and checks that every image rendered. The report must
//! reference nothing outside itself.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

fn apogee() -> Command {
    Command::new(env!("CARGO_BIN_EXE_apogee"))
}

fn temp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("apogee-report-html-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run apogee from the repository root; returns stdout.
fn run(args: &[&str]) -> String {
    let o = apogee()
        .args(args)
        .current_dir(common::repo_root())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "apogee {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// `apogee report DIR`; returns the report's text after checking what every report must satisfy.
fn report(dir: &Path) -> String {
    let stdout = run(&["report", dir.to_str().unwrap()]);
    let path = dir.join("report.html");
    assert!(
        stdout.contains("wrote") && stdout.contains("report.html"),
        "{stdout}"
    );
    let html = std::fs::read_to_string(&path).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    // Self-contained: no address of anything outside the file (embedded files are base64 data: URLs).
    for bad in ["http://", "https://", "//cdn", "<link", "@import", "url("] {
        assert!(!html.contains(bad), "{} contains {bad:?}", path.display());
    }
    assert!(
        !html.contains("<script"),
        "the shipped report needs no script"
    );
    for section in ["1. Inputs", "2. Summary", "3. Plots", "4. Tables"] {
        assert!(html.contains(section), "section {section} missing");
    }
    html
}

/// The probe put at the very top of <head> of a copy of the report: it records errors (script errors,
/// failed resources, rejected promises, console.error) and, on load, writes what it found into
/// <pre id="check"> as JSON.
const PROBE: &str = r##"<script>
(function () {
  var errors = [];
  window.onerror = function (msg, src, line) { errors.push("error: " + msg + " at " + src + ":" + line); };
  window.addEventListener("error", function (ev) {
    var t = ev.target;
    if (t && t !== window) { errors.push("failed to load: " + (t.currentSrc || t.src || t.href || t.tagName)); }
  }, true);
  window.addEventListener("unhandledrejection", function (ev) { errors.push("unhandled rejection: " + ev.reason); });
  var consoleError = console.error;
  console.error = function () {
    errors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    return consoleError.apply(console, arguments);
  };
  window.addEventListener("load", function () {
    var imgs = Array.prototype.slice.call(document.images);
    var rendered = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; });
    var broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                     .map(function (i) { return i.alt; });
    var svgs = Array.prototype.slice.call(document.querySelectorAll("svg"));
    var svgRendered = svgs.filter(function (s) { var r = s.getBoundingClientRect(); return r.width > 0 && r.height > 0; });
    var external = Array.prototype.slice.call(document.querySelectorAll("[src],[href]"))
      .map(function (e) { return e.getAttribute("src") || e.getAttribute("href"); })
      .filter(function (u) { return u.indexOf("data:") !== 0 && u.charAt(0) !== "#"; });
    var pre = document.createElement("pre");
    pre.id = "check";
    pre.textContent = JSON.stringify({
      errors: errors, images: imgs.length, images_rendered: rendered.length, broken: broken,
      svgs: svgs.length, svgs_rendered: svgRendered.length, external: external,
      tables: document.querySelectorAll("table").length,
      title: (document.querySelector("h1") || {}).textContent || ""
    });
    document.body.appendChild(pre);
  });
})();
</script>"##;

/// `chromium` on the PATH. The tests that call it are compiled as ignored without it (see the build script).
fn chromium() -> PathBuf {
    apogee_reference::chromium()
        .expect("chromium on the PATH (it was there when the test was built)")
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&amp;", "&")
}

/// Load an instrumented copy of the report in headless Chromium and return the probe's findings.
fn check_in_chromium(chromium: &Path, report: &Path, tag: &str) -> serde_json::Value {
    let html = std::fs::read_to_string(report).unwrap();
    let at = html.find("<head>").expect("the report has a <head>") + "<head>".len();
    let probed = format!("{}\n{PROBE}\n{}", &html[..at], &html[at..]);
    let work = temp(&format!("chromium-{tag}"));
    let copy = work.join("probed.html");
    std::fs::write(&copy, probed).unwrap();
    let profile = work.join("profile");
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(["--virtual-time-budget=5000", "--dump-dom"])
        .arg(format!("file://{}", copy.display()))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starting chromium");
    // Read stdout on a thread so that a large DOM cannot block the browser; give up after 60 s.
    let mut out = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut out, &mut s).map(|_| s)
    });
    let mut err = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut err, &mut s);
        s
    });
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish within 60 s on {}", copy.display());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let dom = reader.join().unwrap().expect("chromium's output");
    let stderr = err_reader.join().unwrap();
    let start = dom.find("<pre id=\"check\">").unwrap_or_else(|| {
        panic!(
            "no probe result in chromium's DOM for {} (did the load event fire?)\nstderr: {stderr}",
            copy.display()
        )
    }) + "<pre id=\"check\">".len();
    let end = start
        + dom[start..]
            .find("</pre>")
            .expect("end of the probe result");
    let v: serde_json::Value = serde_json::from_str(&unescape(&dom[start..end]))
        .unwrap_or_else(|e| panic!("probe result is not JSON ({e}): {}", &dom[start..end]));
    let _ = std::fs::remove_dir_all(&work);
    v
}

/// Load the report in Chromium (when present) and assert it renders cleanly: no errors, no external
/// reference, at least `min_plots` images, every one rendered. Returns the number of images.
fn renders_cleanly(report: &Path, tag: &str, min_plots: usize) -> u64 {
    let chromium = chromium();
    let v = check_in_chromium(&chromium, report, tag);
    let errors = v["errors"].as_array().expect("errors list");
    assert!(errors.is_empty(), "{tag}: errors in chromium: {errors:?}");
    assert!(
        v["external"].as_array().is_some_and(|a| a.is_empty()),
        "{tag}: external references: {}",
        v["external"]
    );
    let images = v["images"].as_u64().unwrap();
    assert!(
        images >= min_plots as u64,
        "{tag}: {images} images, expected at least {min_plots}"
    );
    assert_eq!(
        v["images_rendered"].as_u64().unwrap(),
        images,
        "{tag}: images not rendered: {}",
        v["broken"]
    );
    assert_eq!(
        v["svgs_rendered"], v["svgs"],
        "{tag}: inline SVG not rendered"
    );
    assert!(v["tables"].as_u64().unwrap() >= 2, "{tag}: tables missing");
    assert!(
        !v["title"].as_str().unwrap().trim().is_empty(),
        "{tag}: no title"
    );
    images
}

fn svg_count(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().ends_with(".svg"))
        .count()
}

/// One output folder per kind, made once for the content and the rendering tests.
fn once(cell: &'static OnceLock<PathBuf>, make: fn() -> PathBuf) -> &'static Path {
    cell.get_or_init(make)
}

fn flight_folder() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    once(&DIR, || {
        let dir = temp("fly");
        run(&[
            "fly",
            "examples/first-flight/mission.toml",
            "-q",
            "--out",
            dir.to_str().unwrap(),
        ]);
        report(&dir);
        dir
    })
}

#[test]
fn report_of_a_flight() {
    let dir = flight_folder();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("<h1>First flight (example)</h1>"));
    assert!(html.contains("Single flight (apogee fly)"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(
        html.contains(summary["mission_sha256"].as_str().unwrap()),
        "mission hash"
    );
    // The mission file recorded by apogee fly is found and embedded, and still matches its hash.
    assert!(summary["mission_file"]
        .as_str()
        .unwrap()
        .ends_with("mission.toml"));
    assert!(html.contains("its SHA-256 matches"), "mission text checked");
    let apogee = summary["apogee"]["altitude_agl_m"].as_f64().unwrap();
    assert!(
        html.contains(&format!("{apogee:.1}")),
        "apogee {apogee:.1} missing"
    );
    assert!(html.contains("<td>rail_exit</td>"), "events table");
    // Five plots made from trajectory.csv: altitude, speed, Mach, angle of attack, ground track.
    assert_eq!(html.matches("<img ").count(), 5);
}

#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn report_of_a_flight_renders_in_chromium() {
    assert_eq!(
        renders_cleanly(&flight_folder().join("report.html"), "fly", 5),
        5
    );
}

fn two_stage_folders() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    once(&DIR, || {
        let dir = temp("two-stage");
        let (fly, mc) = (dir.join("fly"), dir.join("mc"));
        run(&[
            "fly",
            "examples/two-stage/mission.toml",
            "-q",
            "--out",
            fly.to_str().unwrap(),
        ]);
        run(&[
            "mc",
            "examples/two-stage/mission.toml",
            "-n",
            "20",
            "-q",
            "--out",
            mc.to_str().unwrap(),
        ]);
        report(&fly);
        report(&mc);
        dir
    })
}

/// A rocket of two stages: the flight's report has the spent booster's table, events and lines; the Monte
/// Carlo report its landing circles, map and KML.
#[test]
fn reports_of_a_two_stage_rocket() {
    let dir = two_stage_folders();
    let fly = std::fs::read_to_string(dir.join("fly/report.html")).unwrap();
    assert!(fly.contains("Spent stages (summary.json bodies)"));
    assert!(fly.contains("Events of the stage booster (events-booster.csv)"));
    assert!(fly.contains("the top stage, and each spent stage"));
    assert_eq!(fly.matches("<img ").count(), 5);
    let mc = std::fs::read_to_string(dir.join("mc/report.html")).unwrap();
    assert!(mc.contains("Circles about the mean of the stage booster&#39;s landing points"));
    assert!(mc.contains("download=\"landing-booster.kml\""));
    let svgs = svg_count(&dir.join("mc"));
    assert_eq!(mc.matches("<img ").count(), svgs);
    assert!(dir.join("mc/landing_map-booster.svg").exists());
}

#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn reports_of_a_two_stage_rocket_render_in_chromium() {
    let dir = two_stage_folders();
    assert_eq!(
        renders_cleanly(&dir.join("fly/report.html"), "two-fly", 5),
        5
    );
    let svgs = svg_count(&dir.join("mc"));
    assert_eq!(
        renders_cleanly(&dir.join("mc/report.html"), "two-mc", svgs),
        svgs as u64
    );
}

fn monte_carlo_folder() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    once(&DIR, || {
        let dir = temp("mc");
        run(&[
            "mc",
            "examples/monte-carlo/mission.toml",
            "-n",
            "40",
            "-q",
            "--out",
            dir.to_str().unwrap(),
        ]);
        report(&dir);
        dir
    })
}

#[test]
fn report_of_a_monte_carlo_run() {
    let dir = monte_carlo_folder();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("Monte Carlo dispersion analysis (apogee mc)"));
    assert!(
        html.contains("<h1>First flight, dispersed (example)</h1>"),
        "name read from the mission file"
    );
    assert!(
        html.contains("its SHA-256 matches"),
        "mission file checked against the run's hash"
    );
    assert!(html.contains("Landing CEP50 radius"));
    assert!(html.contains("Dispersion ellipses of the landing points"));
    assert!(html.contains("The first 20 of the 40 flights"));
    assert!(html.contains("download=\"landing.kml\""));
    // Every SVG embedded; the PNG copies of the SVGs are not.
    let svgs = svg_count(dir);
    assert!(svgs >= 3, "the mc folder has {svgs} SVG plots");
    assert_eq!(html.matches("<img ").count(), svgs);
    assert!(!html.contains("image/png"));
}

#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn report_of_a_monte_carlo_run_renders_in_chromium() {
    let dir = monte_carlo_folder();
    let svgs = svg_count(dir);
    assert_eq!(
        renders_cleanly(&dir.join("report.html"), "mc", svgs),
        svgs as u64
    );
}

fn engine_folder() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    once(&DIR, || {
        let dir = temp("engine");
        run(&[
            "engine",
            "examples/hybrid/engine.toml",
            "-q",
            "--out",
            dir.to_str().unwrap(),
        ]);
        report(&dir);
        dir
    })
}

#[test]
fn report_of_an_engine_firing() {
    let dir = engine_folder();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(html.contains("Hybrid engine firing (apogee engine)"));
    assert!(html.contains(summary["designation"].as_str().unwrap()));
    assert!(html.contains("Total impulse (N s)"));
    let svgs = svg_count(dir);
    assert!(svgs >= 1, "the engine folder has no SVG plot");
    assert_eq!(html.matches("<img ").count(), svgs);
}

#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn report_of_an_engine_firing_renders_in_chromium() {
    let dir = engine_folder();
    let svgs = svg_count(dir);
    assert_eq!(
        renders_cleanly(&dir.join("report.html"), "engine", svgs),
        svgs as u64
    );
}

/// A real `apogee sweep` of the Monte Carlo example: two wind speeds, two rail elevations, ten flights
/// a cell, a keep-out zone east of the pad, a short optimisation.
fn sweep_run(dir: &Path) {
    let (lat0, lon0) = (32.9903, -106.9750);
    let ll = |e: f64, n: f64| format!("[{:.7}, {:.7}]", lon0 + e / 93_400.0, lat0 + n / 110_900.0);
    let ring = [
        ll(300.0, -4000.0),
        ll(6000.0, -4000.0),
        ll(6000.0, 4000.0),
        ll(300.0, 4000.0),
        ll(300.0, -4000.0),
    ]
    .join(", ");
    let zones = dir.with_extension("geojson");
    std::fs::write(
        &zones,
        format!(
            r#"{{"type": "FeatureCollection", "features": [{{"type": "Feature", "properties": {{"name": "highway", "kind": "keep_out"}}, "geometry": {{"type": "Polygon", "coordinates": [[{ring}]]}}}}]}}"#
        ),
    )
    .unwrap();
    let mission = common::repo_root().join("examples/monte-carlo/mission.toml");
    run(&[
        "sweep",
        mission.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--wind-speed",
        "4,8",
        "--wind-from",
        "270",
        "--elevation",
        "84,88",
        "-n",
        "10",
        "--max-evaluations",
        "4",
        "--zones",
        zones.to_str().unwrap(),
        "-q",
    ]);
}

fn sweep_folder() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    once(&DIR, || {
        let dir = temp("sweep");
        sweep_run(&dir);
        report(&dir);
        dir
    })
}

#[test]
fn report_of_a_sweep() {
    let dir = sweep_folder();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("<h1>First flight, dispersed (example)</h1>"));
    assert!(html.contains("Launch-setting sweep (apogee sweep)"));
    assert!(html.contains("Recommended rail settings"));
    assert!(html.contains("<td>8 m/s from 270 deg</td>"));
    assert!(html.contains("highway (keep_out)"));
    assert!(
        html.contains("<th>p[keep_out:highway]</th>"),
        "cells.csv read with all its columns"
    );
    assert!(
        html.contains("Wind case 4 m/s from 270 deg"),
        "heat map captioned with its wind case"
    );
    assert!(html.contains("its SHA-256 matches"));
    assert!(html.contains("download=\"sweep.kml\""));
    // Two heat maps and the map of the recommended landings.
    assert_eq!(html.matches("<img ").count(), 3);
}

#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn report_of_a_sweep_renders_in_chromium() {
    assert_eq!(
        renders_cleanly(&sweep_folder().join("report.html"), "sweep", 3),
        3
    );
}

#[test]
fn report_refuses_what_is_not_an_output_folder() {
    let dir = temp("not-output");
    std::fs::write(dir.join("notes.txt"), "not an output").unwrap();
    let o = apogee().args(["report"]).arg(&dir).output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("not an output folder") && err.contains("notes.txt"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");

    // A corrupt summary.json beside a flight's other files.
    std::fs::write(dir.join("summary.json"), "{\"apogee\": {").unwrap();
    std::fs::write(dir.join("trajectory.csv"), "time_s\n0\n").unwrap();
    std::fs::write(dir.join("events.csv"), "event,time_s\n").unwrap();
    let o = apogee().args(["report"]).arg(&dir).output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("summary.json") && err.contains("not valid JSON"),
        "{err}"
    );
    assert!(!dir.join("report.html").exists());
}

/// The probe itself: a page with a broken image, a script error and an external reference is caught, so
/// that the checks above can fail.
#[test]
#[cfg_attr(
    not(apogee_chromium),
    ignore = "needs Chromium: `chromium` on the PATH (Debian: apt-get install chromium)"
)]
fn the_probe_catches_broken_pages() {
    let chromium = chromium();
    let dir = temp("probe");
    let page = dir.join("broken.html");
    std::fs::write(
        &page,
        "<!DOCTYPE html><html><head><title>x</title></head><body><h1>x</h1>\
         <img src=\"data:image/png;base64,AAAA\" alt=\"broken\"><img src=\"missing.svg\" alt=\"gone\">\
         <script>console.error('bad'); not_a_function();</script></body></html>",
    )
    .unwrap();
    let v = check_in_chromium(&chromium, &page, "probe");
    let errors: Vec<String> = v["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_str().unwrap_or_default().to_string())
        .collect();
    assert!(
        errors.iter().any(|e| e.contains("not_a_function")),
        "{errors:?}"
    );
    assert!(
        errors.iter().any(|e| e.contains("console.error: bad")),
        "{errors:?}"
    );
    assert!(
        errors.iter().any(|e| e.contains("missing.svg")),
        "{errors:?}"
    );
    assert_eq!(v["images"], 2);
    assert_eq!(v["images_rendered"], 0);
    assert_eq!(v["external"], serde_json::json!(["missing.svg"]));
}
