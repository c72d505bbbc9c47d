//! Recovery-hazard geometry: keep-in areas (the recovery area, the range boundary) and keep-out zones
//! (roads, buildings, water) as polygons, read from GeoJSON or KML, placed in the pad's local
//! east-north plane, and the probability that a landing falls inside each, with its uncertainty.

use crate::McError;
use apogee_environment::earth::{Earth, Geodetic};
use std::path::Path;

/// What a zone is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ZoneKind {
    /// Landing must stay inside (the recovery area, the range).
    KeepIn,
    /// Landing must stay outside (a road, a building, water).
    KeepOut,
}

/// A polygon zone in pad east-north metres: an outer ring and optional holes.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    /// Name, from the file.
    pub name: String,
    /// Keep-in or keep-out.
    pub kind: ZoneKind,
    /// Rings as (east, north) vertices, the first the outer boundary, the rest holes.
    pub rings: Vec<Vec<[f64; 2]>>,
}

impl Zone {
    /// Whether (east, north) lies inside: inside the outer ring and outside every hole, by the
    /// even-odd crossing rule (W. R. Franklin, "PNPOLY - point inclusion in polygon test", 1970s;
    /// E. Haines, "Point in polygon strategies", Graphics Gems IV, 1994).
    pub fn contains(&self, east: f64, north: f64) -> bool {
        let mut inside = false;
        for ring in &self.rings {
            let n = ring.len();
            let mut j = n - 1;
            for i in 0..n {
                let ([xi, yi], [xj, yj]) = (ring[i], ring[j]);
                if (yi > north) != (yj > north) && east < (xj - xi) * (north - yi) / (yj - yi) + xi
                {
                    inside = !inside;
                }
                j = i;
            }
        }
        inside
    }
}

/// The share of landings inside a zone, with a 95% interval.
#[derive(Debug, Clone, PartialEq)]
pub struct ZoneProbability {
    /// The zone's name.
    pub name: String,
    /// Its kind.
    pub kind: ZoneKind,
    /// Landings inside.
    pub inside: usize,
    /// Landings counted.
    pub total: usize,
    /// inside / total.
    pub probability: f64,
    /// Wilson score interval at 95% (E. B. Wilson, "Probable inference, the law of succession, and
    /// statistical inference", J. Am. Stat. Assoc. 22, 1927): valid also when no landing or every
    /// landing falls inside, where the normal approximation gives a zero-width interval.
    pub low: f64,
    /// Upper end of the interval.
    pub high: f64,
}

/// Wilson score interval of `k` successes in `n` trials at z = 1.959964 (95%).
pub fn wilson_interval(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let z = 1.959_963_984_540_054;
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let d = 1.0 + z * z / n;
    let c = (p + z * z / (2.0 * n)) / d;
    let h = z * ((p * (1.0 - p) + z * z / (4.0 * n)) / n).sqrt() / d;
    // At k = 0 (k = n) the lower (upper) end is exactly 0 (1); rounding would leave 1e-18.
    let low = if k == 0.0 { 0.0 } else { (c - h).max(0.0) };
    let high = if k == n { 1.0 } else { (c + h).min(1.0) };
    (low, high)
}

/// For each zone, how many of the landing points (east, north) fall inside it.
pub fn zone_probabilities(points: &[[f64; 2]], zones: &[Zone]) -> Vec<ZoneProbability> {
    zones
        .iter()
        .map(|z| {
            let inside = points.iter().filter(|p| z.contains(p[0], p[1])).count();
            let (low, high) = wilson_interval(inside, points.len());
            ZoneProbability {
                name: z.name.clone(),
                kind: z.kind,
                inside,
                total: points.len(),
                probability: if points.is_empty() {
                    0.0
                } else {
                    inside as f64 / points.len() as f64
                },
                low,
                high,
            }
        })
        .collect()
}

fn err(path: &Path, message: impl Into<String>) -> McError {
    McError::Io {
        file: path.display().to_string(),
        message: message.into(),
    }
}

fn kind_of(text: &str) -> Option<ZoneKind> {
    match text
        .trim()
        .to_ascii_lowercase()
        .replace(['-', ' '], "_")
        .as_str()
    {
        "keep_in" | "keepin" => Some(ZoneKind::KeepIn),
        "keep_out" | "keepout" => Some(ZoneKind::KeepOut),
        _ => None,
    }
}

/// A WGS84 latitude and longitude (degrees) at the pad's height, in pad east-north metres.
pub fn local_of(earth: &Earth, latitude_deg: f64, longitude_deg: f64) -> [f64; 2] {
    let g = Geodetic::from_degrees(latitude_deg, longitude_deg, earth.pad().height_m);
    let enu = earth.enu_position(&earth.world_from_geodetic(&g));
    [enu.x, enu.y]
}

/// A ring of (longitude, latitude) degrees in pad east-north metres (WGS84, through the mission's
/// Earth model), closed or not; at least three distinct vertices.
fn ring_to_local(
    path: &Path,
    what: &str,
    lonlat: &[(f64, f64)],
    earth: &Earth,
) -> Result<Vec<[f64; 2]>, McError> {
    let mut ring: Vec<[f64; 2]> = Vec::with_capacity(lonlat.len());
    for &(lon, lat) in lonlat {
        if !(lat.is_finite()
            && lon.is_finite()
            && (-90.0..=90.0).contains(&lat)
            && (-180.0..=360.0).contains(&lon))
        {
            return Err(err(
                path,
                format!(
                    "{what}: vertex ({lon}, {lat}) is not a longitude, latitude pair in degrees"
                ),
            ));
        }
        let g = Geodetic::from_degrees(lat, lon, earth.pad().height_m);
        let enu = earth.enu_position(&earth.world_from_geodetic(&g));
        ring.push([enu.x, enu.y]);
    }
    if ring.len() > 1 && ring.first() == ring.last() {
        ring.pop();
    }
    if ring.len() < 3 {
        return Err(err(
            path,
            format!(
                "{what}: a polygon ring needs at least 3 vertices, found {}",
                ring.len()
            ),
        ));
    }
    Ok(ring)
}

/// Reads keep-in and keep-out zones from a GeoJSON (`.geojson`, `.json`) or KML (`.kml`) file.
///
/// GeoJSON: Polygon or MultiPolygon features with `properties.kind` = `"keep_in"` or `"keep_out"` and
/// an optional `properties.name`. KML: Placemarks with a Polygon (outer and inner boundaries), a
/// `<name>`, and the kind as `<ExtendedData><Data name="kind"><value>keep_out</value></Data>`.
pub fn read_zones(path: &Path, earth: &Earth) -> Result<Vec<Zone>, McError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let zones = match ext.as_str() {
        "geojson" | "json" => read_geojson(path, &text, earth)?,
        "kml" => read_kml(path, &text, earth)?,
        _ => {
            return Err(err(
                path,
                format!("unknown zone file type '.{ext}': accepted .geojson, .json or .kml"),
            ))
        }
    };
    if zones.is_empty() {
        return Err(err(path, "no polygon zones found"));
    }
    Ok(zones)
}

fn read_geojson(path: &Path, text: &str, earth: &Earth) -> Result<Vec<Zone>, McError> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| err(path, format!("not valid JSON: {e}")))?;
    let features: Vec<&serde_json::Value> = match v["type"].as_str() {
        Some("FeatureCollection") => v["features"]
            .as_array()
            .map(|a| a.iter().collect())
            .unwrap_or_default(),
        Some("Feature") => vec![&v],
        other => {
            return Err(err(
                path,
                format!("type {other:?}: expected a GeoJSON FeatureCollection or Feature"),
            ))
        }
    };
    let mut zones = Vec::new();
    for (i, f) in features.iter().enumerate() {
        let what = format!("features[{i}]");
        let props = &f["properties"];
        let name = props["name"]
            .as_str()
            .map(String::from)
            .unwrap_or_else(|| format!("zone {}", i + 1));
        let kind = props["kind"]
            .as_str()
            .and_then(kind_of)
            .ok_or_else(|| err(path, format!("{what} ({name}): properties.kind = {} is not accepted; expected \"keep_in\" or \"keep_out\"", props["kind"])))?;
        let geom = &f["geometry"];
        let polygons: Vec<&serde_json::Value> = match geom["type"].as_str() {
            Some("Polygon") => vec![&geom["coordinates"]],
            Some("MultiPolygon") => geom["coordinates"]
                .as_array()
                .map(|a| a.iter().collect())
                .unwrap_or_default(),
            other => {
                return Err(err(
                    path,
                    format!(
                    "{what} ({name}): geometry type {other:?}; expected Polygon or MultiPolygon"
                ),
                ))
            }
        };
        for (k, poly) in polygons.iter().enumerate() {
            let rings = poly.as_array().ok_or_else(|| {
                err(
                    path,
                    format!("{what}: polygon {k} is not an array of rings"),
                )
            })?;
            let mut local = Vec::with_capacity(rings.len());
            for (r, ring) in rings.iter().enumerate() {
                let pts: Option<Vec<(f64, f64)>> = ring
                    .as_array()
                    .map(|a| {
                        a.iter()
                            .map(|p| Some((p.get(0)?.as_f64()?, p.get(1)?.as_f64()?)))
                            .collect::<Option<Vec<_>>>()
                    })
                    .unwrap_or(None);
                let pts = pts.ok_or_else(|| err(path, format!("{what}: ring {r} of polygon {k} is not a list of [longitude, latitude] pairs")))?;
                local.push(ring_to_local(
                    path,
                    &format!("{what} ({name}) ring {r}"),
                    &pts,
                    earth,
                )?);
            }
            let zname = if polygons.len() > 1 {
                format!("{name} #{}", k + 1)
            } else {
                name.clone()
            };
            zones.push(Zone {
                name: zname,
                kind,
                rings: local,
            });
        }
    }
    Ok(zones)
}

fn read_kml(path: &Path, text: &str, earth: &Earth) -> Result<Vec<Zone>, McError> {
    let doc =
        roxmltree::Document::parse(text).map_err(|e| err(path, format!("not valid XML: {e}")))?;
    let mut zones = Vec::new();
    for (i, pm) in doc
        .descendants()
        .filter(|n| n.has_tag_name("Placemark"))
        .enumerate()
    {
        let polys: Vec<_> = pm
            .descendants()
            .filter(|n| n.has_tag_name("Polygon"))
            .collect();
        if polys.is_empty() {
            continue;
        }
        let name = pm
            .children()
            .find(|n| n.has_tag_name("name"))
            .and_then(|n| n.text())
            .map(|s| s.trim().to_string())
            .unwrap_or_else(|| format!("zone {}", i + 1));
        let kind_text = pm
            .descendants()
            .find(|n| n.has_tag_name("Data") && n.attribute("name") == Some("kind"))
            .and_then(|d| d.children().find(|c| c.has_tag_name("value")))
            .and_then(|v| v.text())
            .unwrap_or("");
        let kind = kind_of(kind_text).ok_or_else(|| {
            err(path, format!("Placemark {} ({name}): kind '{kind_text}' is not accepted; give <ExtendedData><Data name=\"kind\"><value>keep_in</value></Data></ExtendedData> (or keep_out)", i + 1))
        })?;
        for (k, poly) in polys.iter().enumerate() {
            let mut rings = Vec::new();
            for boundary in poly
                .children()
                .filter(|n| n.has_tag_name("outerBoundaryIs") || n.has_tag_name("innerBoundaryIs"))
            {
                let coords = boundary
                    .descendants()
                    .find(|n| n.has_tag_name("coordinates"))
                    .and_then(|n| n.text())
                    .unwrap_or("");
                let mut pts = Vec::new();
                for tuple in coords.split_whitespace() {
                    let f: Vec<&str> = tuple.split(',').collect();
                    let (lon, lat) = match (
                        f.first().and_then(|s| s.parse().ok()),
                        f.get(1).and_then(|s| s.parse().ok()),
                    ) {
                        (Some(a), Some(b)) => (a, b),
                        _ => {
                            return Err(err(
                                path,
                                format!(
                                "Placemark {} ({name}): coordinate '{tuple}' is not lon,lat[,alt]",
                                i + 1
                            ),
                            ))
                        }
                    };
                    pts.push((lon, lat));
                }
                let what = format!("Placemark {} ({name}) polygon {k}", i + 1);
                let ring = ring_to_local(path, &what, &pts, earth)?;
                if boundary.has_tag_name("outerBoundaryIs") {
                    rings.insert(0, ring);
                } else {
                    rings.push(ring);
                }
            }
            if rings.is_empty() {
                return Err(err(
                    path,
                    format!(
                        "Placemark {} ({name}): a Polygon without an outerBoundaryIs",
                        i + 1
                    ),
                ));
            }
            let zname = if polys.len() > 1 {
                format!("{name} #{}", k + 1)
            } else {
                name.clone()
            };
            zones.push(Zone {
                name: zname,
                kind,
                rings,
            });
        }
    }
    Ok(zones)
}

#[cfg(test)]
mod tests {
    use super::*;
    use apogee_environment::earth::EarthKind;

    fn earth() -> Earth {
        Earth::new(
            EarthKind::Wgs84,
            Geodetic::from_degrees(32.99, -106.975, 1400.0),
        )
    }

    #[test]
    fn square_with_a_hole() {
        let z = Zone {
            name: "sq".into(),
            kind: ZoneKind::KeepOut,
            rings: vec![
                vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
                vec![[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]],
            ],
        };
        assert!(z.contains(1.0, 1.0));
        assert!(!z.contains(5.0, 5.0));
        assert!(!z.contains(11.0, 5.0));
        assert!(!z.contains(-0.1, 5.0));
    }

    /// The Wilson interval: 0 of 100 gives (0, 0.037); 50 of 100 gives (0.404, 0.596) (Wilson 1927,
    /// as tabulated e.g. by Brown, Cai & DasGupta, Statistical Science 16, 2001).
    #[test]
    fn wilson() {
        let (l, h) = wilson_interval(0, 100);
        assert_eq!(l, 0.0);
        assert!((h - 0.0370).abs() < 5e-4, "{h}");
        let (l, h) = wilson_interval(50, 100);
        assert!(
            (l - 0.4038).abs() < 5e-4 && (h - 0.5962).abs() < 5e-4,
            "{l} {h}"
        );
    }

    /// A GeoJSON square 0.01 deg on a side just east of the pad, and a KML square west of it, land in
    /// the right places; a zone without a kind is an error naming it.
    #[test]
    fn reads_geojson_and_kml() {
        let e = earth();
        let dir = std::env::temp_dir().join(format!("apogee-zones-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let gj = dir.join("z.geojson");
        std::fs::write(&gj, r#"{"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"road","kind":"keep_out"},
            "geometry":{"type":"Polygon","coordinates":[[[-106.970,32.985],[-106.960,32.985],[-106.960,32.995],[-106.970,32.995],[-106.970,32.985]]]}}]}"#).unwrap();
        let z = read_zones(&gj, &e).unwrap();
        assert_eq!(
            (z.len(), z[0].kind, z[0].name.as_str()),
            (1, ZoneKind::KeepOut, "road")
        );
        // 0.010 deg of longitude at 33 deg is about 934 m: the square spans east 467 m to 1401 m.
        assert!(z[0].contains(900.0, 0.0));
        assert!(!z[0].contains(300.0, 0.0));
        let kml = dir.join("z.kml");
        std::fs::write(&kml, r#"<kml><Document><Placemark><name>range</name><ExtendedData><Data name="kind"><value>keep_in</value></Data></ExtendedData>
            <Polygon><outerBoundaryIs><LinearRing><coordinates>-107.0,32.97 -106.95,32.97 -106.95,33.01 -107.0,33.01 -107.0,32.97</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></Document></kml>"#).unwrap();
        let z = read_zones(&kml, &e).unwrap();
        assert_eq!(z[0].kind, ZoneKind::KeepIn);
        assert!(z[0].contains(0.0, 0.0));
        let p = zone_probabilities(&[[0.0, 0.0], [5000.0, 0.0]], &z);
        assert_eq!((p[0].inside, p[0].total), (1, 2));
        std::fs::write(&gj, r#"{"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"x"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1]]]}}]}"#).unwrap();
        let m = read_zones(&gj, &e).unwrap_err().to_string();
        assert!(
            m.contains("z.geojson") && m.contains("features[0]") && m.contains("keep_out"),
            "{m}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
