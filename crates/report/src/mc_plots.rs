//! Monte Carlo charts as SVG: the landing map, histograms of a summary value, and envelopes of a
//! quantity over time. Same look as [`crate::plot`]; no fonts needed (SVG text is rendered by the viewer).

use crate::ReportError;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

/// Colours of the labelled curves, cycled.
pub(crate) const CURVE_COLOURS: [RGBColor; 10] = [
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(0, 0, 128),
];
const POINT_COLOUR: RGBColor = RGBColor(31, 119, 180);

pub(crate) fn err_for(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> ReportError + '_ {
    move |e| ReportError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Smallest and largest finite value, or None.
pub(crate) fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((a.min(v), b.max(v))),
        })
}

/// Widen an empty or degenerate interval to a drawable one.
pub(crate) fn drawable(range: Option<(f64, f64)>) -> (f64, f64) {
    match range {
        Some((a, b)) if b > a => (a, b),
        Some((a, _)) => (a - 0.5 * a.abs().max(1.0), a + 0.5 * a.abs().max(1.0)),
        None => (0.0, 1.0),
    }
}

/// Ranges centred on the data with one metre per pixel in both directions, so circles stay round.
pub(crate) fn equal_scale(
    x: (f64, f64),
    y: (f64, f64),
    px: (u32, u32),
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(px.0.max(1)), f64::from(px.1.max(1)));
    let per_px = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let (cx, cy) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
    (
        (cx - 0.5 * per_px * w, cx + 0.5 * per_px * w),
        (cy - 0.5 * per_px * h, cy + 0.5 * per_px * h),
    )
}

pub(crate) fn legend_box<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    pos: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(pos)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
}

type MapChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn map_chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    x: (f64, f64),
    y: (f64, f64),
) -> Result<MapChart<'a, 'b>, DrawingAreaErrorKind<std::io::Error>> {
    ChartBuilder::on(area)
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
}

/// Landing map: points (east, north m from the pad), labelled closed curves (circles, ellipses), the pad at
/// 0,0; equal axis scales. Non-finite points are left out.
pub fn landing_map(
    path: &Path,
    title: &str,
    points: &[[f64; 2]],
    curves: &[(String, Vec<[f64; 2]>)],
) -> Result<(), ReportError> {
    let err = err_for(path);
    let all = || {
        points
            .iter()
            .chain(curves.iter().flat_map(|c| c.1.iter()))
            .chain(std::iter::once(&[0.0, 0.0]))
            .filter(|p| p[0].is_finite() && p[1].is_finite())
    };
    let x = drawable(finite_range(all().map(|p| p[0])));
    let y = drawable(finite_range(all().map(|p| p[1])));
    let (mx, my) = (0.06 * (x.1 - x.0), 0.06 * (y.1 - y.0));
    let (x, y) = ((x.0 - mx, x.1 + mx), (y.0 - my, y.1 + my));

    let root = SVGBackend::new(path, (820, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let area = root
        .titled(title, ("sans-serif", 22))
        .map_err(|e| err(&e))?;
    // The plotting area's size in pixels is known only once the label areas are laid out.
    let px = map_chart(&area, x, y)
        .map_err(|e| err(&e))?
        .plotting_area()
        .dim_in_pixel();
    let (x, y) = equal_scale(x, y, px);
    let mut chart = map_chart(&area, x, y).map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc("east (m)")
        .y_desc("north (m)")
        .draw()
        .map_err(|e| err(&e))?;

    let finite = points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .count();
    let pts = points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .map(|p| Circle::new((p[0], p[1]), 2, POINT_COLOUR.mix(0.6).filled()));
    chart
        .draw_series(pts)
        .map_err(|e| err(&e))?
        .label(format!("landings ({finite})"))
        .legend(|(x, y)| Circle::new((x + 10, y), 3, POINT_COLOUR.filled()));

    for (i, (label, curve)) in curves.iter().enumerate() {
        let c = CURVE_COLOURS[i % CURVE_COLOURS.len()];
        let mut ring: Vec<(f64, f64)> = curve
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .map(|p| (p[0], p[1]))
            .collect();
        if let Some(&first) = ring.first() {
            if ring.last() != Some(&first) {
                ring.push(first);
            }
        }
        chart
            .draw_series(std::iter::once(PathElement::new(ring, c.stroke_width(2))))
            .map_err(|e| err(&e))?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }

    chart
        .draw_series(std::iter::once(TriangleMarker::new(
            (0.0, 0.0),
            7,
            BLACK.filled(),
        )))
        .map_err(|e| err(&e))?
        .label("pad")
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 5, BLACK.filled()));
    legend_box(&mut chart, SeriesLabelPosition::UpperRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Counts of finite `values` in `bins` equal bins over [min, max] (the maximum falls in the last bin).
/// Returns the lower edge, the bin width and the counts.
pub fn bin_counts(values: &[f64], bins: usize) -> (f64, f64, Vec<usize>) {
    let bins = bins.max(1);
    let (lo, hi) = drawable(finite_range(values.iter().copied()));
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0; bins];
    for v in values.iter().copied().filter(|v| v.is_finite()) {
        let k = (((v - lo) / width).floor() as usize).min(bins - 1);
        counts[k] += 1;
    }
    (lo, width, counts)
}

/// Histogram of values (for example apogee), `bins` bins (at least 1), with the mean marked. Non-finite
/// values are left out.
pub fn histogram(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    bins: usize,
) -> Result<(), ReportError> {
    let err = err_for(path);
    let (lo, width, counts) = bin_counts(values, bins);
    let hi = lo + width * counts.len() as f64;
    let n: usize = counts.iter().sum();
    let top = counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.1;

    let root = SVGBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc(x_label)
        .y_desc("count")
        .draw()
        .map_err(|e| err(&e))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let x0 = lo + k as f64 * width;
            let mut bar = Rectangle::new(
                [(x0, 0.0), (x0 + width, c as f64)],
                POINT_COLOUR.mix(0.7).filled(),
            );
            bar.set_margin(0, 0, 1, 1);
            bar
        }))
        .map_err(|e| err(&e))?
        .label(format!("{n} values"))
        .legend(|(x, y)| {
            Rectangle::new(
                [(x, y - 5), (x + 20, y + 5)],
                POINT_COLOUR.mix(0.7).filled(),
            )
        });
    if n > 0 {
        let mean = values.iter().filter(|v| v.is_finite()).sum::<f64>() / n as f64;
        let red = RGBColor(214, 39, 40);
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                vec![(mean, 0.0), (mean, top)],
                8,
                5,
                red.stroke_width(2),
            )))
            .map_err(|e| err(&e))?
            .label(format!("mean {mean:.4}"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2)));
    }
    legend_box(&mut chart, SeriesLabelPosition::UpperRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Envelope over time: the mean line, a +-1 standard deviation band, the minimum and maximum as light dashed
/// lines. The series are read up to the shortest of the six slices; instants with a non-finite value are
/// left out.
#[allow(clippy::too_many_arguments)]
pub fn envelope(
    path: &Path,
    title: &str,
    y_label: &str,
    t: &[f64],
    mean: &[f64],
    sd: &[f64],
    min: &[f64],
    max: &[f64],
) -> Result<(), ReportError> {
    let err = err_for(path);
    let n = [t.len(), mean.len(), sd.len(), min.len(), max.len()]
        .into_iter()
        .min()
        .unwrap_or(0);
    let rows: Vec<[f64; 5]> = (0..n)
        .map(|i| [t[i], mean[i], sd[i], min[i], max[i]])
        .filter(|r| r.iter().all(|v| v.is_finite()))
        .collect();
    let x = drawable(finite_range(rows.iter().map(|r| r[0])));
    let y =
        drawable(finite_range(rows.iter().flat_map(|r| {
            [r[1] - r[2].abs(), r[1] + r[2].abs(), r[3], r[4]]
        })));
    let pad = 0.05 * (y.1 - y.0);

    let root = SVGBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, (y.0 - pad)..(y.1 + pad))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_label)
        .draw()
        .map_err(|e| err(&e))?;

    let blue = POINT_COLOUR;
    let band: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r[0], r[1] + r[2].abs()))
        .chain(rows.iter().rev().map(|r| (r[0], r[1] - r[2].abs())))
        .collect();
    chart
        .draw_series(std::iter::once(Polygon::new(band, blue.mix(0.25).filled())))
        .map_err(|e| err(&e))?
        .label("mean \u{b1} 1 sd")
        .legend(move |(x, y)| {
            Rectangle::new([(x, y - 5), (x + 20, y + 5)], blue.mix(0.25).filled())
        });
    let grey = RGBColor(120, 120, 120);
    for (col, name) in [(3, "min"), (4, "max")] {
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                rows.iter().map(|r| (r[0], r[col])).collect::<Vec<_>>(),
                6,
                4,
                grey.stroke_width(1),
            )))
            .map_err(|e| err(&e))?
            .label(name)
            .legend(move |(x, y)| {
                DashedPathElement::new(vec![(x, y), (x + 20, y)], 4, 3, grey.stroke_width(1))
            });
    }
    chart
        .draw_series(LineSeries::new(
            rows.iter().map(|r| (r[0], r[1])),
            blue.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("mean")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(2)));
    legend_box(&mut chart, SeriesLabelPosition::LowerRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn out_dir(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("apogee-mc-plots-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// Deterministic scatter, no random crate needed.
    fn scatter(n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|k| {
                let a = k as f64 * 2.399_963;
                let r = 300.0 * ((k as f64 + 0.5) / n as f64).sqrt();
                [400.0 + 1.6 * r * a.cos(), -250.0 + r * a.sin()]
            })
            .collect()
    }

    fn ellipse(cx: f64, cy: f64, a: f64, b: f64) -> Vec<[f64; 2]> {
        (0..72)
            .map(|k| {
                let t = k as f64 / 72.0 * std::f64::consts::TAU;
                [cx + a * t.cos(), cy + b * t.sin()]
            })
            .collect()
    }

    fn svg_text(path: &Path) -> String {
        let s = std::fs::read_to_string(path).unwrap();
        assert!(
            s.starts_with("<svg"),
            "not an SVG: {}",
            &s[..s.len().min(40)]
        );
        s
    }

    #[test]
    fn landing_map_draws_points_curves_and_pad() {
        let d = out_dir("map");
        let p = d.join("landing.svg");
        let mut pts = scatter(200);
        pts.push([f64::NAN, 0.0]);
        let curves = vec![
            ("CEP 50 %".to_string(), ellipse(400.0, -250.0, 180.0, 180.0)),
            (
                "3-sigma ellipse".to_string(),
                ellipse(400.0, -250.0, 520.0, 330.0),
            ),
        ];
        landing_map(&p, "Landing points", &pts, &curves).unwrap();
        let s = svg_text(&p);
        assert!(s.len() > 10_000, "only {} bytes", s.len());
        assert_eq!(
            s.matches("<circle").count(),
            200 + 1,
            "200 points and the legend marker"
        );
        assert!(
            s.contains("CEP 50 %") && s.contains("3-sigma ellipse") && s.contains("landings (200)")
        );
        assert!(s.contains("east (m)") && s.contains("north (m)"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn equal_scale_gives_same_metres_per_pixel() {
        let (x, y) = equal_scale((0.0, 100.0), (0.0, 10.0), (500, 400));
        let sx = (x.1 - x.0) / 500.0;
        let sy = (y.1 - y.0) / 400.0;
        assert!((sx - sy).abs() < 1e-12);
        assert!(x.0 <= 0.0 && x.1 >= 100.0 && y.0 <= 0.0 && y.1 >= 10.0);
    }

    #[test]
    fn bins_count_every_finite_value_once() {
        let v: Vec<f64> = (0..1000)
            .map(|k| (k as f64 * 0.37).sin() * 50.0 + 3000.0)
            .collect();
        let (lo, w, c) = bin_counts(&v, 20);
        assert_eq!(c.len(), 20);
        assert_eq!(c.iter().sum::<usize>(), 1000);
        assert!((lo - v.iter().cloned().fold(f64::INFINITY, f64::min)).abs() < 1e-12);
        assert!(w > 0.0);
        let (_, _, c) = bin_counts(&[5.0, 5.0, f64::NAN], 0);
        assert_eq!(c, vec![2]);
    }

    #[test]
    fn histogram_marks_the_mean() {
        let d = out_dir("hist");
        let p = d.join("apogee.svg");
        let v: Vec<f64> = (0..500)
            .map(|k| 3000.0 + 80.0 * ((k as f64) * 0.731).sin())
            .collect();
        histogram(&p, "Apogee", "apogee AGL (m)", &v, 25).unwrap();
        let s = svg_text(&p);
        assert!(s.len() > 3_000, "only {} bytes", s.len());
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        assert!(s.contains(&format!("mean {mean:.4}")));
        assert!(s.contains("500 values"));
        // Empty input still writes a chart, without a mean.
        histogram(&p, "Apogee", "m", &[], 10).unwrap();
        assert!(!svg_text(&p).contains("mean "));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn envelope_draws_band_and_lines() {
        let d = out_dir("env");
        let p = d.join("altitude.svg");
        let t: Vec<f64> = (0..200).map(|k| k as f64 * 0.1).collect();
        let mean: Vec<f64> = t.iter().map(|t| 150.0 * t - 4.9 * t * t).collect();
        let sd: Vec<f64> = t.iter().map(|t| 2.0 * t).collect();
        let min: Vec<f64> = mean.iter().zip(&sd).map(|(m, s)| m - 3.0 * s).collect();
        let max: Vec<f64> = mean.iter().zip(&sd).map(|(m, s)| m + 3.0 * s).collect();
        envelope(
            &p,
            "Altitude",
            "altitude AGL (m)",
            &t,
            &mean,
            &sd,
            &min,
            &max,
        )
        .unwrap();
        let s = svg_text(&p);
        assert!(s.len() > 10_000, "only {} bytes", s.len());
        assert!(s.contains("<polygon"));
        assert!(s.contains("mean \u{b1} 1 sd") && s.contains("time (s)"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn unwritable_path_is_an_error_naming_it() {
        let p = Path::new("/nonexistent-dir-apogee/x.svg");
        let e = histogram(p, "t", "x", &[1.0, 2.0], 3).unwrap_err();
        assert!(e.to_string().contains("/nonexistent-dir-apogee/x.svg"));
    }
}
