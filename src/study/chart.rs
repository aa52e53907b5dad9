//! Charts of a [`Table`] as SVG (plotters, SVG backend only): log axes where the data span
//! decades, one series per method, the Pareto front of error against cost, reference floors.
//!
//! Log-axis labels are written here, not by plotters (whose default label formatting rounds
//! badly on log axes): a power of ten prints as `10⁻⁶`, anything else with three significant
//! digits.

use super::table::{Cell, Chart, Table};
use plotters::prelude::*;

/// Where a value too small for a log axis (an exact 0) is drawn.
pub const LOG_FLOOR: f64 = 1e-18;

/// A tick label: `10ⁿ` for a power of ten, else three significant digits.
///
/// ```
/// use luz::study::chart::tick_label;
/// assert_eq!(tick_label(1e-6), "10⁻⁶");
/// assert_eq!(tick_label(1000.0), "10³");
/// assert_eq!(tick_label(1.0), "1");
/// assert_eq!(tick_label(0.3), "0.3");
/// assert_eq!(tick_label(2.5e-7), "2.5e-7");
/// ```
#[must_use]
pub fn tick_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let k = v.abs().log10().round();
    if (v.abs() / 10f64.powf(k) - 1.0).abs() < 1e-9 {
        if k == 0.0 {
            return if v < 0.0 { "-1".into() } else { "1".into() };
        }
        let sup: String = format!("{}", k as i64)
            .chars()
            .map(|c| match c {
                '-' => '⁻',
                d => "⁰¹²³⁴⁵⁶⁷⁸⁹"
                    .chars()
                    .nth(d as usize - '0' as usize)
                    .unwrap_or(d),
            })
            .collect();
        let sign = if v < 0.0 { "-" } else { "" };
        return format!("{sign}10{sup}");
    }
    let a = v.abs();
    if (1e-3..1e4).contains(&a) {
        let s = format!("{v:.3}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        return s.to_string();
    }
    let s = format!("{v:.2e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let m = m.trim_end_matches('0').trim_end_matches('.');
    format!("{m}e{e}")
}

/// The series of a chart: name, and (x, y) points in row order.
fn series(table: &Table, chart: &Chart) -> Vec<(String, Vec<(f64, f64)>)> {
    let (Some(xk), Some(yk)) = (table.column(chart.x), table.column(chart.y)) else {
        return Vec::new();
    };
    let mut out: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    let only: Vec<(usize, &str)> = chart
        .only
        .iter()
        .filter_map(|&(c, v)| Some((table.column(c)?, v)))
        .collect();
    for row in &table.rows {
        if !only.is_empty()
            && !only
                .iter()
                .any(|&(k, v)| matches!(&row[k], Cell::Text(t) if t == v))
        {
            continue;
        }
        let (Cell::Number(x), Cell::Number(y)) = (&row[xk], &row[yk]) else {
            continue;
        };
        if !(x.is_finite() && y.is_finite()) {
            continue;
        }
        let fix = |v: f64, log: bool| if log { v.max(LOG_FLOOR) } else { v };
        let p = (fix(*x, chart.log_x), fix(*y, chart.log_y));
        let name = table.series_name(row, chart.series);
        match out.iter_mut().find(|(n, _)| *n == name) {
            Some((_, pts)) if chart.worst_per_series => pts[0].1 = pts[0].1.max(p.1),
            Some((_, pts)) => pts.push(p),
            None => out.push((name, vec![p])),
        }
    }
    out
}

/// A linear-axis tick label: the number with up to three decimals, trimmed.
fn linear_label(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// The points of `all` that no other point beats on both coordinates (lower is better), by x.
///
/// ```
/// use luz::study::chart::pareto_front;
/// let front = pareto_front(&[(1.0, 5.0), (2.0, 1.0), (3.0, 2.0), (0.5, 9.0)]);
/// assert_eq!(front, vec![(0.5, 9.0), (1.0, 5.0), (2.0, 1.0)]);
/// ```
#[must_use]
pub fn pareto_front(all: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut pts = all.to_vec();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut front: Vec<(f64, f64)> = Vec::new();
    for p in pts {
        if front.last().is_none_or(|q| p.1 < q.1) {
            front.push(p);
        }
    }
    front
}

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (1.0, 10.0);
    }
    if log {
        let (l, h) = (lo.log10().floor(), hi.log10().ceil());
        let h = if h <= l { l + 1.0 } else { h };
        (10f64.powf(l), 10f64.powf(h))
    } else {
        let pad = ((hi - lo) * 0.05).max(1e-12);
        (lo - pad, hi + pad)
    }
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x17, 0xbe, 0xcf),
];

/// Draws one chart into `area`.
fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    table: &Table,
    chart: &Chart,
) -> Result<(), String> {
    let data = series(table, chart);
    let all: Vec<(f64, f64)> = data.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    let floors = chart.floors.iter().map(|f| f.1);
    let (x0, x1) = range(all.iter().map(|p| p.0), chart.log_x);
    let (y0, y1) = range(all.iter().map(|p| p.1).chain(floors), chart.log_y);
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(chart.title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64);
    // One body for the four combinations of linear and log axes.
    macro_rules! body {
        ($xr:expr, $yr:expr) => {{
            let mut c = builder.build_cartesian_2d($xr, $yr).map_err(e)?;
            c.configure_mesh()
                .x_desc(chart.x)
                .y_desc(chart.y)
                .x_label_formatter(&|v| {
                    if chart.log_x {
                        tick_label(*v)
                    } else {
                        linear_label(*v)
                    }
                })
                .y_label_formatter(&|v| {
                    if chart.log_y {
                        tick_label(*v)
                    } else {
                        linear_label(*v)
                    }
                })
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(e)?;
            for (i, (name, f)) in chart.floors.iter().enumerate() {
                let style = ShapeStyle::from(&BLACK.mix(0.5)).stroke_width(1);
                c.draw_series(DashedLineSeries::new([(x0, *f), (x1, *f)], 6, 4, style))
                    .map_err(e)?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], BLACK.mix(0.5 - 0.1 * i as f64))
                    });
            }
            for (i, (name, pts)) in data.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                // A cost chart is a scatter: its points are settings, not a curve.
                let width = if chart.pareto { 0 } else { 2 };
                c.draw_series(LineSeries::new(
                    pts.iter().copied(),
                    color.stroke_width(width),
                ))
                .map_err(e)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                });
                c.draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))
                    .map_err(e)?;
            }
            if chart.pareto {
                let front = pareto_front(&all);
                c.draw_series(DashedLineSeries::new(
                    front.iter().copied(),
                    3,
                    3,
                    ShapeStyle::from(&BLACK).stroke_width(1),
                ))
                .map_err(e)?
                .label("Pareto front")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
                c.draw_series(
                    front
                        .iter()
                        .map(|p| Circle::new(*p, 6, BLACK.stroke_width(1))),
                )
                .map_err(e)?;
            }
            c.configure_series_labels()
                .background_style(WHITE.mix(0.35))
                .border_style(BLACK.mix(0.3))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(e)?;
        }};
    }
    match (chart.log_x, chart.log_y) {
        (true, true) => body!((x0..x1).log_scale(), (y0..y1).log_scale()),
        (true, false) => body!((x0..x1).log_scale(), y0..y1),
        (false, true) => body!(x0..x1, (y0..y1).log_scale()),
        (false, false) => body!(x0..x1, y0..y1),
    }
    Ok(())
}

/// The table's charts as one SVG document, side by side. Errors: a drawing failure (text).
///
/// ```
/// use luz::study::table::{Table, Chart, label, accuracy, timing};
/// let mut t = Table::new("demo", ["demo", "demonstração"], vec![label("method"), timing("ns"), accuracy("error")]);
/// t.push(vec!["a".into(), 10.0.into(), 1e-6.into()]);
/// t.push(vec!["b".into(), 20.0.into(), 1e-12.into()]);
/// t.charts.push(Chart { title: "error against cost", x: "ns", y: "error", series: &["method"],
///     log_x: true, log_y: true, pareto: true, floors: vec![], worst_per_series: true, only: vec![] });
/// let svg = luz::study::chart::svg(&t).unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains("10⁻⁶"));
/// ```
pub fn svg(table: &Table) -> Result<String, String> {
    let n = table.charts.len().max(1);
    let (w, h) = (640 * n as u32, 460);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((1, n));
        for (area, chart) in areas.iter().zip(&table.charts) {
            draw(area, table, chart)?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}
