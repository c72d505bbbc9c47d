//! Launch conditions from the .ork's simulation: site, atmosphere, wind and rail (with the rail buttons).

use std::fmt::Write as _;

use roxmltree::Node;

use super::design::Design;
use super::emit::f;
use super::xml::{child, num};

pub(crate) fn write_site(s: &mut String, cond: Option<Node>, notes: &mut Vec<String>) {
    let g = |tag: &str| cond.and_then(|c| num(c, tag));
    let (lat, lon, alt) = (
        g("launchlatitude"),
        g("launchlongitude"),
        g("launchaltitude"),
    );
    if lat.is_none() || lon.is_none() || alt.is_none() {
        notes.push("site: latitude/longitude/altitude missing from the file; OpenRocket's defaults used where missing (28.61 N, 80.60 W, 0 m)".into());
    }
    let _ = writeln!(s, "[site]");
    let _ = writeln!(
        s,
        "latitude = {}\nlongitude = {}\nelevation = {}\n",
        f(lat.unwrap_or(28.61).clamp(-90.0, 90.0)),
        f(lon.unwrap_or(-80.6)),
        f(alt.unwrap_or(0.0))
    );
    let atm = cond.and_then(|c| child(c, "atmosphere"));
    match atm.and_then(|a| a.attribute("model")) {
        Some("extendedisa") => {
            let t = atm.and_then(|a| num(a, "basetemperature"));
            let p = atm.and_then(|a| num(a, "basepressure"));
            let _ = writeln!(s, "[atmosphere]\nmodel = \"site\"");
            if let Some(t) = t {
                let _ = writeln!(s, "temperature = \"{} K\"", f(t));
            }
            if let Some(p) = p {
                let _ = writeln!(s, "pressure = \"{} Pa\"", f(p));
            }
            let _ = writeln!(s);
            notes.push("atmosphere: OpenRocket's extended ISA (launch-site temperature and pressure) written as model = \"site\"".into());
        }
        _ => {
            let _ = writeln!(s, "[atmosphere]\nmodel = \"standard\"\n");
        }
    }
    match g("windaverage") {
        Some(w) if w > 0.0 => {
            // OpenRocket stores the wind direction in radians (its example files write pi/2 for 90 deg).
            let dir = g("winddirection").map(f64::to_degrees);
            let _ = writeln!(
                s,
                "[wind]\nmodel = \"constant\"\nspeed = \"{} m/s\"\nfrom = \"{} deg\"\n",
                f(w),
                f(dir.unwrap_or(0.0))
            );
            if dir.is_none() {
                notes.push(
                    "wind: the file gives no wind direction; written as from north (0 deg)".into(),
                );
            }
        }
        _ => {
            let _ = writeln!(s, "[wind]\nmodel = \"calm\"\n");
        }
    }
    if let Some(t) = g("windturbulence") {
        notes.push(format!(
            "wind turbulence intensity {t} not carried over (see [turbulence])"
        ));
    }
}

/// `[rail]`: OpenRocket's launch rod. OpenRocket guides the rocket until it has travelled the rod's length,
/// whatever its lugs or buttons, so both buttons are written at the nozzle exit `nozzle` (the aftmost): the
/// rocket then leaves the rail after travelling its length, as in OpenRocket. The design's own buttons or lugs
/// are named in a note.
pub(crate) fn write_rail(
    s: &mut String,
    cond: Option<Node>,
    d: &Design,
    nozzle: f64,
    notes: &mut Vec<String>,
) {
    let g = |tag: &str| cond.and_then(|c| num(c, tag));
    let len = g("launchrodlength").filter(|l| *l > 0.0);
    let angle = g("launchrodangle").unwrap_or(0.0);
    let dir = g("launchroddirection").unwrap_or(0.0);
    if len.is_none() {
        notes.push(
            "rail: no launch rod length in the file; 1 m (OpenRocket's default) written".into(),
        );
    }
    if angle.abs() > 1e-9
        && cond.and_then(|c| super::xml::text(c, "launchintowind")) == Some("true")
    {
        notes.push("rail: OpenRocket's launch into the wind is not carried over; the rod's own direction is written".into());
    }
    let mut b = d.buttons.clone();
    b.sort_by(f64::total_cmp);
    let guides = if b.is_empty() && d.lugs.is_empty() {
        "the design has no rail buttons or launch lugs".to_string()
    } else if !b.is_empty() {
        format!(
            "the design's {} rail buttons are at {} m",
            b.len(),
            b.iter().map(|x| f(*x)).collect::<Vec<_>>().join(", ")
        )
    } else {
        format!(
            "the design's {} launch lugs are at {} m",
            d.lugs.len(),
            d.lugs.iter().map(|l| f(l.0)).collect::<Vec<_>>().join(", ")
        )
    };
    notes.push(format!("rail: OpenRocket guides the rocket until it has travelled the rod's length; both buttons written at the nozzle exit ({} m) so that the rail exit is the same ({guides})", f(nozzle)));
    let _ = writeln!(s, "[rail]");
    // OpenRocket's launch rod angle is from the vertical; the mission's elevation is above the horizon.
    let _ = writeln!(
        s,
        "length = {}\nelevation = \"{} deg\"\nazimuth = \"{} deg\"",
        f(len.unwrap_or(1.0)),
        f((90.0 - angle).clamp(1.0, 90.0)),
        f(dir)
    );
    let _ = writeln!(s, "buttons = [{}, {}]\n", f(nozzle), f(nozzle));
}
