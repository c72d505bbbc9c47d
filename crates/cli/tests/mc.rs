//! `apogee mc` and `apogee merge` end to end: the same seed gives byte-identical results whatever the thread
//! count, a stopped run resumed ends identical to an uninterrupted one, shards merged equal one run, and bad
//! dispersions are refused with the nearest valid paths.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn apogee() -> Command {
    Command::new(env!("CARGO_BIN_EXE_apogee"))
}

/// The Monte Carlo example without its gusts (they make every flight slow to integrate), with a random walk on
/// the thrust instead, so that a noise process is part of every check. 250 flights are three blocks.
fn mission(tag: &str) -> PathBuf {
    let text =
        std::fs::read_to_string(common::repo_root().join("examples/monte-carlo/mission.toml"))
            .unwrap();
    let cut = text
        .find("[[noise]]")
        .expect("the example has a [[noise]] entry");
    let text = format!(
        "{}[[noise]]\nquantity = \"thrust_scale\"\nprocess = \"wiener\"\nsigma = 0.05\n",
        &text[..cut]
    )
    .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng");
    common::temp_mission(tag, &text)
}

fn out_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("apogee-mc-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run(args: &[&str]) -> String {
    let o = apogee().args(args).output().unwrap();
    assert!(
        o.status.success(),
        "apogee {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).to_string()
}

const RESULTS: [&str; 4] = ["flights.csv", "nominal.csv", "landing.json", "landing.kml"];

fn same_results(a: &Path, b: &Path) {
    for f in RESULTS {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            x == y,
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// nominal.csv holds only times some flight reached (no row with n = 0), at the grid's values (0.1 s steps
/// printed as such, never 25.400000000000002), in order from 0.
fn nominal_rows_are_honest(csv: &str) {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let n_cols: Vec<usize> = (0..header.len())
        .filter(|&i| header[i].ends_with("_n"))
        .collect();
    assert_eq!(n_cols.len(), 9, "{header:?}");
    let mut rows = 0;
    for (i, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), header.len(), "{line}");
        for &c in &n_cols {
            let n: u64 = f[c].parse().unwrap();
            assert!(n > 0, "row {i} ({}) has {} = 0", f[0], header[c]);
        }
        assert_eq!(
            f[0],
            format!("{}.{}", i / 10, i % 10),
            "time of row {i} is not the grid's value"
        );
        rows += 1;
    }
    assert!(rows > 50, "{rows} rows");
}

/// The last time of nominal.csv from which on fewer than 90% of the `flights` count in altitude.
fn envelope_end(csv: &str, flights: u64) -> String {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let n = header
        .iter()
        .position(|h| *h == "altitude_agl_m_n")
        .unwrap();
    let mut last = String::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        if f[n].parse::<u64>().unwrap() * 10 < 9 * flights {
            break;
        }
        last = f[0].to_string();
    }
    last
}

/// The tick labels of the y axis of a plotters SVG: its only right-aligned texts.
fn y_tick_labels(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter(|t| {
            t.split('>')
                .next()
                .unwrap_or("")
                .contains("text-anchor=\"end\"")
        })
        .filter_map(|t| {
            let body = t.split_once('>')?.1;
            Some(body.split("</text>").next()?.trim().to_string())
        })
        .collect()
}

#[test]
fn same_seed_same_results_whatever_the_thread_count() {
    let m = mission("threads");
    let (one, two) = (out_dir("t1"), out_dir("t2"));
    let m = m.to_str().unwrap();
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "7",
        "--threads",
        "1",
        "-q",
        "--out",
        one.to_str().unwrap(),
    ]);
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "7",
        "--threads",
        "2",
        "-q",
        "--out",
        two.to_str().unwrap(),
    ]);
    same_results(&one, &two);
    let flights = std::fs::read_to_string(one.join("flights.csv")).unwrap();
    assert_eq!(flights.lines().count(), 251);
    // A different seed draws different flights.
    let other = out_dir("t3");
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "8",
        "-q",
        "--out",
        other.to_str().unwrap(),
    ]);
    assert_ne!(
        std::fs::read(one.join("flights.csv")).unwrap(),
        std::fs::read(other.join("flights.csv")).unwrap()
    );
    // The results hold what a Monte Carlo run promises: statistics over time, circles and ellipses, a KML with points.
    let nominal = std::fs::read_to_string(one.join("nominal.csv")).unwrap();
    assert!(nominal.starts_with("time_s,altitude_agl_m_mean,altitude_agl_m_sd"));
    nominal_rows_are_honest(&nominal);
    // The envelopes stop where fewer than 90% of the flights still climb, and say so.
    let envelope = std::fs::read_to_string(one.join("altitude_envelope.svg")).unwrap();
    let end = envelope_end(&nominal, 250);
    let note =
        format!("shown while at least 90% of the 250 flights are still climbing: 0.0 to {end} s");
    assert!(
        envelope.contains(&note),
        "no note {note:?} in the altitude envelope"
    );
    let histogram = std::fs::read_to_string(one.join("apogee_histogram.svg")).unwrap();
    let counts = y_tick_labels(&histogram);
    assert!(counts.len() >= 3, "count axis ticks {counts:?}");
    for c in &counts {
        assert!(
            c.parse::<u64>().is_ok(),
            "count axis tick {c:?} is not a whole number: {counts:?}"
        );
    }
    let landing: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(one.join("landing.json")).unwrap()).unwrap();
    assert_eq!(landing["landing"]["circles"].as_array().unwrap().len(), 6);
    assert!(landing["landing"]["ellipses"].as_array().unwrap().len() >= 3);
    assert!(landing["apogee_agl_m"]["sd"].as_f64().unwrap() > 0.0);
    let kml = std::fs::read_to_string(one.join("landing.kml")).unwrap();
    assert!(kml.matches("<Placemark").count() > 250);
    for svg in [
        "landing_map.svg",
        "apogee_histogram.svg",
        "altitude_envelope.svg",
        "speed_envelope.svg",
        "landing_map.png",
        "apogee_histogram.png",
        "altitude_envelope.png",
        "speed_envelope.png",
    ] {
        assert!(
            std::fs::metadata(one.join(svg)).unwrap().len() > 1000,
            "{svg}"
        );
    }
}

#[test]
fn a_stopped_run_resumed_equals_an_uninterrupted_one() {
    let m = mission("resume");
    let whole = out_dir("whole");
    let m_s = m.to_str().unwrap();
    run(&[
        "mc",
        m_s,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "3",
        "-q",
        "--out",
        whole.to_str().unwrap(),
    ]);

    // Stop after the first block, as a kill would: then leave a journal row cut short, as a kill in the
    // middle of a write would.
    let part = out_dir("part");
    let study = apogee_montecarlo::Study::load(&m).unwrap();
    let opts = apogee_montecarlo::RunOptions {
        flights: 250,
        seed: 3,
        shard: (1, 1),
        resume: false,
        progress: false,
        block: 100,
        stop_after_blocks: Some(1),
    };
    apogee_montecarlo::run(&study, &part, &opts).unwrap();
    let journal = part.join("journal.csv");
    let rows_before = std::fs::read_to_string(&journal).unwrap().lines().count() - 1;
    assert_eq!(
        rows_before, 100,
        "the first block's flights are all in the journal"
    );
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .open(&journal)
        .unwrap();
    std::io::Write::write_all(&mut f, b"101,ok,2.3").unwrap();
    drop(f);
    // Without --resume the directory is refused; with it the run completes.
    let o = apogee()
        .args([
            "mc",
            m_s,
            "-n",
            "250",
            "--block",
            "100",
            "--seed",
            "3",
            "-q",
            "--out",
            part.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    run(&[
        "mc",
        m_s,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "3",
        "-q",
        "--resume",
        "--out",
        part.to_str().unwrap(),
    ]);
    same_results(&whole, &part);
    // Resuming a different run is refused.
    let o = apogee()
        .args([
            "mc",
            m_s,
            "-n",
            "300",
            "--block",
            "100",
            "--seed",
            "3",
            "-q",
            "--resume",
            "--out",
            part.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("differs"));
}

#[test]
fn shards_merged_equal_one_run() {
    let m = mission("shards");
    let m = m.to_str().unwrap();
    let whole = out_dir("s-whole");
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "5",
        "-q",
        "--out",
        whole.to_str().unwrap(),
    ]);
    let (a, b, merged) = (out_dir("s1"), out_dir("s2"), out_dir("s-merged"));
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "5",
        "-q",
        "--shard",
        "1/2",
        "--out",
        a.to_str().unwrap(),
    ]);
    // One shard alone cannot be finished.
    let o = apogee()
        .args([
            "merge",
            "-q",
            "--out",
            merged.to_str().unwrap(),
            a.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing"));
    run(&[
        "mc",
        m,
        "-n",
        "250",
        "--block",
        "100",
        "--seed",
        "5",
        "-q",
        "--shard",
        "2/2",
        "--out",
        b.to_str().unwrap(),
    ]);
    run(&[
        "merge",
        "-q",
        "--out",
        merged.to_str().unwrap(),
        a.to_str().unwrap(),
        b.to_str().unwrap(),
    ]);
    same_results(&whole, &merged);
}

#[test]
fn bad_dispersions_are_refused_with_the_nearest_paths() {
    let text =
        std::fs::read_to_string(common::repo_root().join("examples/monte-carlo/mission.toml"))
            .unwrap()
            .replace("path = \"rocket.mass\"", "path = \"rocket.mas\"")
            .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng");
    let m = common::temp_mission("mc-bad", &text);
    let o = apogee()
        .args(["mc", m.to_str().unwrap(), "-n", "10", "-q", "--out"])
        .arg(out_dir("bad"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("rocket.mas") && err.contains("rocket.mass"),
        "{err}"
    );
    // `apogee fly` flies the nominal mission of a file with dispersions.
    let ok = std::fs::read_to_string(common::repo_root().join("examples/monte-carlo/mission.toml"))
        .unwrap()
        .replace("../first-flight/EXAMPLE-J400.eng", "EXAMPLE-J400.eng");
    let f = common::fly(&common::temp_mission("mc-nominal", &ok));
    let g = common::fly(&common::repo_root().join("examples/first-flight/mission.toml"));
    assert_eq!(
        f.summary.apogee.altitude_agl_m,
        g.summary.apogee.altitude_agl_m
    );
}

#[test]
fn a_killed_run_resumed_equals_an_uninterrupted_one() {
    let m = mission("kill");
    let m_s = m.to_str().unwrap();
    let args = |out: &Path| -> Vec<String> {
        [
            "mc",
            m_s,
            "-n",
            "600",
            "--block",
            "100",
            "--seed",
            "11",
            "-q",
            "--threads",
            "1",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([out.display().to_string()])
        .collect()
    };
    let whole = out_dir("k-whole");
    run(&args(&whole).iter().map(String::as_str).collect::<Vec<_>>());
    // Kill the process (SIGKILL: no clean-up) once it has finished two blocks and half the next: the third
    // block's flights are in the journal, its statistics not yet on disk.
    let killed = out_dir("k-killed");
    let complete_rows = |text: &str| {
        text[..text.rfind('\n').map_or(0, |i| i + 1)]
            .lines()
            .count()
            .saturating_sub(1)
    };
    let mut child = apogee().args(args(&killed)).spawn().unwrap();
    let t0 = std::time::Instant::now();
    loop {
        let rows = std::fs::read_to_string(killed.join("journal.csv"))
            .map(|t| complete_rows(&t))
            .unwrap_or(0);
        if rows >= 250 || t0.elapsed().as_secs() > 120 {
            break;
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    // The run must still be going when it is killed: a run that had already finished (or failed) proves nothing.
    let before_kill = child.try_wait().unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        before_kill.is_none(),
        "the run ended ({before_kill:?}) before it could be killed"
    );
    // Finished flights: the journal's complete rows (a row the kill cut short has no line end, and the resume
    // drops it). The kill must have stopped the run mid-way, with some flights done and some not.
    let finished = complete_rows(&std::fs::read_to_string(killed.join("journal.csv")).unwrap());
    let blocks_done = std::fs::read_dir(killed.join("blocks"))
        .map(|d| {
            d.filter_map(Result::ok)
                .filter(|e| e.path().extension().is_some_and(|x| x == "json"))
                .count()
        })
        .unwrap_or(0);
    println!("killed after {finished} of 600 flights ({blocks_done} of 6 blocks written)");
    assert!(
        0 < finished && finished < 600,
        "the kill did not stop the run mid-way: {finished} of 600 flights finished"
    );
    assert!(blocks_done < 6, "all 6 blocks were written before the kill");
    let mut resume = args(&killed);
    resume.insert(1, "--resume".into());
    run(&resume.iter().map(String::as_str).collect::<Vec<_>>());
    same_results(&whole, &killed);
}

/// Two processes on one folder: while a run holds its folder, a second run there (fresh, or resuming) is refused
/// with a message naming the holder, and the first run's results are those of a run alone.
#[test]
fn a_second_process_on_a_run_folder_is_refused() {
    let m = mission("lock");
    let m_s = m.to_str().unwrap();
    let args = |out: &Path, extra: &[&str]| -> Vec<String> {
        let mut a: Vec<String> = [
            "mc", m_s, "-n", "400", "--block", "100", "--seed", "5", "-q",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        a.extend(extra.iter().map(|s| s.to_string()));
        a.extend(["--out".to_string(), out.display().to_string()]);
        a
    };
    let alone = out_dir("lock-alone");
    run(&args(&alone, &[])
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>());
    let shared = out_dir("lock-shared");
    let mut first = apogee().args(args(&shared, &[])).spawn().unwrap();
    // Wait until the first run holds the folder.
    let lock = shared.join(".apogee.lock");
    let t0 = std::time::Instant::now();
    while !std::fs::read_to_string(&lock).is_ok_and(|t| t.contains("process"))
        && t0.elapsed().as_secs() < 60
    {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let mut refused = 0;
    for extra in [&[][..], &["--resume"][..], &["--force"][..]] {
        let second = apogee().args(args(&shared, extra)).output().unwrap();
        if first.try_wait().unwrap().is_some() {
            break; // the first run ended before the second could meet it
        }
        assert!(!second.status.success(), "{extra:?}: a second process ran");
        let err = String::from_utf8_lossy(&second.stderr);
        assert!(
            err.contains("in use by another run")
                && err.contains(&format!("process {}", first.id())),
            "{extra:?}: {err}"
        );
        refused += 1;
    }
    assert!(first.wait().unwrap().success());
    assert!(
        refused > 0,
        "the first run ended before any second process met it"
    );
    same_results(&alone, &shared);
}

/// A run whose every flight fails says so, with the first flight's reason, instead of a message about the
/// landing analysis; the flights and their statuses are still written. (Every flight here carries 400-500 kg
/// of extra dry mass in its motor, which the example's J motor cannot lift; the nominal flight is the
/// example's.)
#[test]
fn a_run_whose_every_flight_fails_says_why() {
    let m = mission("allfail");
    let text = std::fs::read_to_string(&m).unwrap()
        + "\n[[dispersion]]\npath = \"motor.dry_mass\"\nuniform = [\"400 kg\", \"500 kg\"]\n";
    std::fs::write(&m, text).unwrap();
    let out = out_dir("allfail");
    let o = apogee()
        .args([
            "mc",
            m.to_str().unwrap(),
            "-n",
            "20",
            "-q",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("20 of 20 flights failed") && err.contains("the first failure, flight 0"),
        "{err}"
    );
    assert!(err.contains("never leaves the pad"), "{err}");
    assert!(out.join("flights.csv").is_file());
}

/// Each Monte Carlo flight flies its own turbulence field, drawn from its own stream: the windy-day example
/// has no dispersions, only its Dryden turbulence, so its flights differ by the turbulence alone. Two flights
/// of one run land at different points; the same flights land at the same points again.
#[test]
fn each_flight_flies_its_own_turbulence_field() {
    let m = common::repo_root().join("examples/windy-day/mission.toml");
    let study = apogee_montecarlo::Study::load(&m).unwrap();
    let (a, records) = study.landing_points(11, 3);
    assert!(records.iter().all(|r| r.status == "ok") && a.len() == 3);
    let apart = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
    assert!(apart(a[0], a[1]) > 0.5 && apart(a[1], a[2]) > 0.5, "{a:?}");
    let (b, _) = study.landing_points(11, 3);
    assert_eq!(a, b);
    // Another run seed gives other fields.
    let (c, _) = study.landing_points(12, 1);
    assert!(apart(a[0], c[0]) > 0.5, "{a:?} {c:?}");
    assert_ne!(
        apogee_montecarlo::turbulence_seed(11, 0),
        apogee_montecarlo::turbulence_seed(11, 1)
    );
}
