//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// The reference-data folder (the one rule of `apogee_reference`).
pub fn reference_dir() -> PathBuf {
    apogee_reference::for_tests()
}

pub fn fly(path: &std::path::Path) -> apogee_flight::Flight {
    let (_, mission) = apogee_mission::load(path).unwrap_or_else(|e| panic!("{e}"));
    apogee_flight::simulate(&mission).unwrap_or_else(|e| panic!("{e}"))
}

/// Write a mission text into a fresh temporary folder (with the example motor beside it) and return its path.
pub fn temp_mission(tag: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apogee-test-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(
        repo_root().join("examples/first-flight/EXAMPLE-J400.eng"),
        dir.join("EXAMPLE-J400.eng"),
    )
    .unwrap();
    let p = dir.join("mission.toml");
    std::fs::write(&p, text).unwrap();
    p
}

pub fn example_text() -> String {
    std::fs::read_to_string(repo_root().join("examples/first-flight/mission.toml")).unwrap()
}

/// `apogee mc <mission> -n <n>` into a fresh temporary folder (named by `tag`): the folder and its flights.csv.
pub fn run_mc(mission: &std::path::Path, n: u32, tag: &str) -> (PathBuf, String) {
    run_mc_with(mission, n, tag, &[])
}

/// As [`run_mc`], with further options (`--seed`, `--threads`).
pub fn run_mc_with(
    mission: &std::path::Path,
    n: u32,
    tag: &str,
    options: &[&str],
) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("apogee-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_apogee"))
        .args([
            "mc",
            mission.to_str().unwrap(),
            "-n",
            &n.to_string(),
            "--out",
            dir.to_str().unwrap(),
            "-q",
        ])
        .args(options)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let flights = std::fs::read_to_string(dir.join("flights.csv")).unwrap();
    (dir, flights)
}
