//! One cell of a launch sweep: a Monte Carlo of the mission at given wind and rail settings, reduced to
//! what a range safety officer asks: where it lands (mean, CEP), how likely it lands in each hazard
//! zone, how far from the recovery target, and how high it goes.

use crate::hazard::{zone_probabilities, Zone, ZoneKind, ZoneProbability};
use crate::landing::analyse;
use crate::runner::{Study, BODY_LANDING_COLUMNS, SUMMARY_COLUMNS};
use crate::McError;

/// A cell's settings: SI values (degrees for angles) of mission fields.
pub type Settings<'a> = &'a [(&'a str, f64)];

/// The reduced outcome of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CellResult {
    /// The settings of the cell.
    pub settings: Vec<(String, f64)>,
    /// Flights flown and flights that failed.
    pub flights: u64,
    pub failed: u64,
    /// Mean landing point (east, north), m.
    pub mean_landing: [f64; 2],
    /// CEP radii about the mean landing point at 50, 90 and 99%, m.
    pub cep: [f64; 3],
    /// Per zone: landings inside, with a 95% interval.
    pub zones: Vec<ZoneProbability>,
    /// Probability of landing outside every keep-in zone or inside any keep-out zone (the default
    /// risk), with its 95% interval.
    pub risk: ZoneProbability,
    /// Probability of landing outside every keep-in zone, with its 95% interval (None without
    /// keep-in zones).
    pub outside_keep_in: Option<ZoneProbability>,
    /// The same risk with each landing's inside/outside test smoothed over [`SMOOTHING_M`] of the
    /// zone boundaries: a continuous function of the settings, which the optimiser needs (the count
    /// itself moves in steps of one flight).
    pub risk_smooth: f64,
    /// Mean distance of the landings from the recovery target (the pad when no target is given), m.
    pub target_distance_m: f64,
    /// Apogee above ground: mean and standard deviation, m.
    pub apogee_mean_m: f64,
    pub apogee_sd_m: f64,
    /// The value of [`objective`].
    pub objective: f64,
    /// The landing points of the flights that finished (east, north), m.
    pub points: Vec<[f64; 2]>,
}

/// Width of the smoothed boundary of [`CellResult::risk_smooth`], m: a landing this far outside a
/// keep-out zone counts as 15% inside. Small against landing dispersions (hundreds of metres) and
/// against the zones themselves.
pub const SMOOTHING_M: f64 = 25.0;

/// Distance from (east, north) to the nearest edge of the zone's rings, m.
fn boundary_distance(z: &Zone, p: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for ring in &z.rings {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let l2 = dx * dx + dy * dy;
            let t = if l2 > 0.0 {
                (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (ex, ey) = (a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
            best = best.min((ex * ex + ey * ey).sqrt());
        }
    }
    best
}

/// A smoothed "inside" indicator: the logistic approximation of the normal distribution function,
/// 1 / (1 + exp(-1.702 d / h)) (S. R. Bowling et al., "A logistic approximation to the cumulative
/// normal distribution", J. Industrial Engineering and Management 2(1), 2009), of the signed
/// distance d (positive inside) over the width h.
fn soft_inside(z: &Zone, p: [f64; 2]) -> f64 {
    let d = boundary_distance(z, p);
    let signed = if z.contains(p[0], p[1]) { d } else { -d };
    1.0 / (1.0 + (-1.702 * signed / SMOOTHING_M).exp())
}

/// Reduces a cell's landings (and flight records) to its result. `target` is the recovery target
/// (east, north), the pad when None.
pub fn reduce_cell(
    settings: Vec<(String, f64)>,
    points: Vec<[f64; 2]>,
    records: &[crate::runner::FlightRecord],
    zones: &[Zone],
    target: Option<[f64; 2]>,
) -> Result<CellResult, McError> {
    let failed = records.iter().filter(|r| r.status != "ok").count() as u64;
    let d = analyse(&points).map_err(|e| {
        McError::Options(format!(
            "sweep cell {settings:?}: {e} ({failed} of {} flights failed{})",
            records.len(),
            records
                .iter()
                .find(|r| r.status != "ok")
                .map(|r| format!("; the first: {}", r.status))
                .unwrap_or_default()
        ))
    })?;
    let cep = |p: f64| {
        d.circles
            .iter()
            .find(|c| (c.probability - p).abs() < 1e-9)
            .map_or(f64::NAN, |c| c.radius_m)
    };
    let zones_p = zone_probabilities(&points, zones);
    let keep_in: Vec<&Zone> = zones
        .iter()
        .filter(|z| z.kind == ZoneKind::KeepIn)
        .collect();
    let keep_out: Vec<&Zone> = zones
        .iter()
        .filter(|z| z.kind == ZoneKind::KeepOut)
        .collect();
    // Every body of a flight that lands counts: the main body's landing, then each spent stage's (its columns
    // after the summary's, in the records of the flights that finished, in the order of `points`).
    let bodies: Vec<Vec<[f64; 2]>> = points
        .iter()
        .zip(records.iter().filter(|r| r.status == "ok"))
        .map(|(p, r)| {
            let mut all = vec![*p];
            let extra = r.summary.get(SUMMARY_COLUMNS.len()..).unwrap_or(&[]);
            all.extend(
                extra
                    .chunks(BODY_LANDING_COLUMNS.len())
                    .map(|c| [c[0], c[1]])
                    .filter(|q| q[0].is_finite() && q[1].is_finite()),
            );
            all
        })
        .collect();
    let is_bad = |p: &[f64; 2]| {
        let outside = !keep_in.is_empty() && !keep_in.iter().any(|z| z.contains(p[0], p[1]));
        let forbidden = keep_out.iter().any(|z| z.contains(p[0], p[1]));
        outside || forbidden
    };
    let bad = bodies.iter().filter(|ps| ps.iter().any(is_bad)).count();
    // The smoothed risk: P(bad) = 1 - P(inside some keep-in) P(outside every keep-out), the soft
    // indicators of different zones combined as independent.
    let soft_bad = |p: &[f64; 2]| {
        let inside_some = if keep_in.is_empty() {
            1.0
        } else {
            1.0 - keep_in
                .iter()
                .map(|z| 1.0 - soft_inside(z, *p))
                .product::<f64>()
        };
        let outside_all: f64 = keep_out.iter().map(|z| 1.0 - soft_inside(z, *p)).product();
        1.0 - inside_some * outside_all
    };
    let n = points.len();
    let outside_keep_in = (!keep_in.is_empty()).then(|| {
        let k = points
            .iter()
            .filter(|p| !keep_in.iter().any(|z| z.contains(p[0], p[1])))
            .count();
        let (low, high) = crate::hazard::wilson_interval(k, n);
        ZoneProbability {
            name: "outside the keep-in area".into(),
            kind: ZoneKind::KeepIn,
            inside: k,
            total: n,
            probability: k as f64 / n as f64,
            low,
            high,
        }
    });
    // A flight's bodies combined as independent: P(bad) = 1 - prod (1 - P(body bad)).
    let risk_smooth = bodies
        .iter()
        .map(|ps| 1.0 - ps.iter().map(|p| 1.0 - soft_bad(p)).product::<f64>())
        .sum::<f64>()
        / n as f64;
    let (low, high) = crate::hazard::wilson_interval(bad, n);
    let risk = ZoneProbability {
        name: "risk".into(),
        kind: ZoneKind::KeepOut,
        inside: bad,
        total: n,
        probability: bad as f64 / n as f64,
        low,
        high,
    };
    let t = target.unwrap_or([0.0, 0.0]);
    let target_distance_m = points
        .iter()
        .map(|p| ((p[0] - t[0]).powi(2) + (p[1] - t[1]).powi(2)).sqrt())
        .sum::<f64>()
        / n as f64;
    let a = SUMMARY_COLUMNS
        .iter()
        .position(|c| *c == "apogee_agl_m")
        .expect("a summary column");
    let apogees: Vec<f64> = records
        .iter()
        .filter(|r| r.status == "ok")
        .map(|r| r.summary[a])
        .collect();
    let mean = apogees.iter().sum::<f64>() / apogees.len().max(1) as f64;
    let var =
        apogees.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (apogees.len().max(2) - 1) as f64;
    let mut c = CellResult {
        settings,
        flights: records.len() as u64,
        failed,
        mean_landing: d.mean(),
        cep: [cep(0.5), cep(0.9), cep(0.99)],
        zones: zones_p,
        risk,
        outside_keep_in,
        risk_smooth,
        target_distance_m,
        apogee_mean_m: mean,
        apogee_sd_m: var.sqrt(),
        objective: 0.0,
        points,
    };
    c.objective = objective(&c);
    Ok(c)
}

/// Flies `flights` flights of `study` at `settings` (seed `seed`, the same streams in every cell, so
/// that cells differ by their settings only) and reduces them.
pub fn evaluate_cell(
    study: &Study,
    settings: Settings,
    flights: u64,
    seed: u64,
    zones: &[Zone],
    target: Option<[f64; 2]>,
) -> Result<CellResult, McError> {
    evaluate_cell_with(study, settings, flights, seed, zones, target, &|| {})
}

/// As [`evaluate_cell`], calling `on_flight` as each flight ends.
pub fn evaluate_cell_with(
    study: &Study,
    settings: Settings,
    flights: u64,
    seed: u64,
    zones: &[Zone],
    target: Option<[f64; 2]>,
    on_flight: &(dyn Fn() + Sync),
) -> Result<CellResult, McError> {
    let cell = study.with_settings(settings)?;
    let (points, records) = cell.landing_points_with(seed, flights, on_flight);
    reduce_cell(
        settings.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        points,
        &records,
        zones,
        target,
    )
}

/// Range limits on the rail setting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailLimits {
    /// Lowest and highest rail elevation, degrees.
    pub elevation_deg: (f64, f64),
    /// Azimuth range, degrees (clockwise from north), e.g. (0, 360).
    pub azimuth_deg: (f64, f64),
}

/// The objective a recommendation minimises: first the risk (probability of landing outside the
/// keep-in area or inside a keep-out zone, smoothed: [`CellResult::risk_smooth`]), then the mean
/// distance d to the recovery target. The distance enters as (1/N) d / (d + 1 km): increasing in d
/// but always worth less than one flight of N in the risk, so that it only breaks ties.
pub fn objective(c: &CellResult) -> f64 {
    let n = c.points.len().max(1) as f64;
    let d = c.target_distance_m.max(0.0);
    c.risk_smooth + d / (d + 1000.0) / n
}

/// The objective in words, for reports.
pub const OBJECTIVE_TEXT: &str = "minimise the probability of landing outside the keep-in area or inside a keep-out zone (smoothed over 25 m of the zone boundaries for the optimiser), then the mean distance of the landings from the recovery target (the pad when none is given), which never outweighs one flight";

/// An optimisation's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// The best cell found.
    pub best: CellResult,
    /// Objective evaluations (Monte Carlo cells) made.
    pub evaluations: usize,
    /// Whether the simplex converged (false: the budget ran out first).
    pub converged: bool,
}

/// The rail elevation and azimuth that minimise [`objective`] for the wind `wind` (settings such as
/// `wind.speed`, `wind.from`), found by Nelder-Mead over the continuous settings within `limits`
/// from `start` (elevation, azimuth); every evaluation flies the same random streams, and
/// `on_eval` is called after each.
#[allow(clippy::too_many_arguments)]
pub fn optimise_rail(
    study: &Study,
    wind: Settings,
    start: (f64, f64),
    limits: RailLimits,
    flights: u64,
    seed: u64,
    zones: &[Zone],
    target: Option<[f64; 2]>,
    max_eval: usize,
    on_flight: &(dyn Fn() + Sync),
) -> Result<Optimum, McError> {
    let mut err: Option<McError> = None;
    let mut best: Option<CellResult> = None;
    let mut eval = |x: &[f64]| -> f64 {
        let mut s: Vec<(&str, f64)> = wind.to_vec();
        s.push(("rail.elevation", x[0]));
        s.push(("rail.azimuth", x[1].rem_euclid(360.0)));
        match evaluate_cell_with(study, &s, flights, seed, zones, target, on_flight) {
            Ok(c) => {
                let v = c.objective;
                if best.as_ref().is_none_or(|b| v < b.objective) {
                    best = Some(c);
                }
                v
            }
            Err(e) => {
                err.get_or_insert(e);
                f64::INFINITY
            }
        }
    };
    // Steps: 2 deg of elevation, 30 deg of azimuth. Tolerances: 0.5 deg (about what a launch rail is
    // set to), and a quarter of one
    // flight's weight in the objective (finer differences are Monte Carlo noise).
    // A full circle of azimuths has no edge: the search runs over a window of two turns about the
    // start (each azimuth wrapped into 0..360 when flown), so that it can cross north.
    let full_circle = limits.azimuth_deg.1 - limits.azimuth_deg.0 >= 360.0;
    let az0 = if full_circle {
        start.1
    } else {
        start.1.clamp(limits.azimuth_deg.0, limits.azimuth_deg.1)
    };
    let (az_lo, az_hi) = if full_circle {
        (az0 - 360.0, az0 + 360.0)
    } else {
        limits.azimuth_deg
    };
    let m = apogee_numerics::nelder_mead(
        &mut eval,
        &[
            start
                .0
                .clamp(limits.elevation_deg.0, limits.elevation_deg.1),
            az0,
        ],
        &[2.0, 30.0],
        &[limits.elevation_deg.0, az_lo],
        &[limits.elevation_deg.1, az_hi],
        0.5,
        0.25 / flights.max(1) as f64,
        max_eval,
    )
    .map_err(|e| McError::Options(format!("rail optimisation: {e}")))?;
    match best {
        Some(b) if b.objective.is_finite() => Ok(Optimum {
            best: b,
            evaluations: m.evaluations,
            converged: m.converged,
        }),
        _ => Err(err.unwrap_or_else(|| {
            McError::Options("rail optimisation found no flyable setting".into())
        })),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hazard::{Zone, ZoneKind};
    use crate::runner::FlightRecord;

    /// A flight whose main body lands at `main` and whose one spent stage lands at `stage`.
    fn record(i: u64, main: [f64; 2], stage: [f64; 2]) -> FlightRecord {
        let mut summary = vec![0.0; SUMMARY_COLUMNS.len()];
        summary.extend([stage[0], stage[1], stage[0].hypot(stage[1])]);
        let at = |c: &str| SUMMARY_COLUMNS.iter().position(|x| *x == c).unwrap();
        summary[at("landing_east_m")] = main[0];
        summary[at("landing_north_m")] = main[1];
        FlightRecord {
            index: i,
            status: "ok".into(),
            drawn: vec![],
            summary,
            grid: vec![],
        }
    }

    /// The risk counts every body that lands: a keep-out zone only the spent boosters reach makes those flights
    /// bad, though every main body lands clear of it.
    #[test]
    fn the_risk_counts_every_body_that_lands() {
        let zone = Zone {
            name: "road".into(),
            kind: ZoneKind::KeepOut,
            rings: vec![vec![
                [-50.0, -50.0],
                [50.0, -50.0],
                [50.0, 50.0],
                [-50.0, 50.0],
            ]],
        };
        // Main bodies 500-540 m east; boosters at the pad (in the zone) for flights 0-2, 300 m north for 3-9.
        let records: Vec<FlightRecord> = (0..10)
            .map(|i| {
                let main = [500.0 + 4.0 * i as f64, 10.0 * i as f64];
                let stage = if i < 3 { [0.0, 0.0] } else { [0.0, 300.0] };
                record(i, main, stage)
            })
            .collect();
        let points: Vec<[f64; 2]> = records
            .iter()
            .map(|r| {
                let at = |c: &str| SUMMARY_COLUMNS.iter().position(|x| *x == c).unwrap();
                [
                    r.summary[at("landing_east_m")],
                    r.summary[at("landing_north_m")],
                ]
            })
            .collect();
        let c = reduce_cell(vec![], points, &records, &[zone], None).unwrap();
        assert_eq!(c.risk.inside, 3, "{:?}", c.risk);
        assert!((c.risk.probability - 0.3).abs() < 1e-12);
        // The zone's own table is the main bodies': none lands in it.
        assert_eq!(c.zones[0].inside, 0);
        assert!(
            c.risk_smooth > 0.25 && c.risk_smooth < 0.35,
            "{}",
            c.risk_smooth
        );
    }
}
