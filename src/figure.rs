//! Figures of the geometric exercises, as SVG, drawn from a solution's own givens and answers
//! (so a variant, or a `--set`, gets its own figure) with the library's functions: 6.5's path
//! through the cube, 6.8's and 6.9's lamps, 6.11's N, L, R, V and H, 6.19's plane, 6.20's
//! sphere with both roots and the chapter's point, 6.21's scan orders, 6.22's two frusta.
//!
//! A figure is a plane drawing: 6.19 and 6.20 are exact cross-sections (the plane through the
//! ray that holds the plane's normal, or the sphere's centre), 6.11 an oblique view of the
//! vectors with N up. The SVG is self-contained (no font, script or link outside it).
//!
//! ```
//! use luz::report::Lang;
//! let s = luz::solver::solve(&luz::solver::builtin("6.20")?, Lang::En)?;
//! let svg = luz::figure::exercise_figure(&s, Lang::En).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("<circle"));
//! assert!(luz::figure::exercise_figure(&luz::solver::solve(&luz::solver::builtin("6.1")?, Lang::En)?, Lang::En).is_none());
//! # Ok::<(), luz::Error>(())
//! ```

use crate::report::{Lang, Solution, Value};
use glam::{DVec2, DVec3};
use std::fmt::Write;

/// The exercises that have a figure.
pub const WITH_FIGURES: &[&str] = &[
    "6.5", "6.8", "6.9", "6.11", "6.12", "6.19", "6.20", "6.21", "6.22",
];

/// How a line is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pen {
    /// A surface, a floor, an outline.
    Surface,
    /// A ray or a vector.
    Ray,
    /// What the answer finds.
    Answer,
    /// A wrong result (the chapter's formula).
    Wrong,
    /// A construction line.
    Guide,
}

impl Pen {
    fn style(self) -> &'static str {
        match self {
            Pen::Surface => "stroke:#333;stroke-width:2",
            Pen::Ray => "stroke:#1f5fa8;stroke-width:2",
            Pen::Answer => "stroke:#1b8a3a;stroke-width:2.5",
            Pen::Wrong => "stroke:#c0392b;stroke-width:2;stroke-dasharray:6 4",
            Pen::Guide => "stroke:#999;stroke-width:1;stroke-dasharray:4 4",
        }
    }

    fn colour(self) -> &'static str {
        match self {
            Pen::Surface => "#333",
            Pen::Ray => "#1f5fa8",
            Pen::Answer => "#1b8a3a",
            Pen::Wrong => "#c0392b",
            Pen::Guide => "#777",
        }
    }
}

enum Item {
    Line(DVec2, DVec2, Pen, bool),
    Circle(DVec2, f64, Pen),
    Dot(DVec2, Pen),
    Polygon(Vec<DVec2>, String, bool),
    Text(DVec2, String, Pen),
}

/// A drawing in world coordinates (x right, y up), scaled to fit when written.
struct Figure {
    items: Vec<Item>,
    /// The region to show, when not all of the items (a floor much larger than the drawing).
    frame: Option<(DVec2, DVec2)>,
}

/// `text` for an SVG `<text>` element: `&`, `<` and `>` escaped (quotes need none there).
fn text_escape(text: &str) -> String {
    crate::report::render::escape_bytes(text, |b| match b {
        b'&' => Some("&amp;"),
        b'<' => Some("&lt;"),
        b'>' => Some("&gt;"),
        _ => None,
    })
}

impl Figure {
    fn new() -> Self {
        Figure {
            items: Vec::new(),
            frame: None,
        }
    }

    fn line(&mut self, a: DVec2, b: DVec2, pen: Pen) {
        self.items.push(Item::Line(a, b, pen, false));
    }

    fn arrow(&mut self, a: DVec2, b: DVec2, pen: Pen) {
        self.items.push(Item::Line(a, b, pen, true));
    }

    fn circle(&mut self, c: DVec2, r: f64, pen: Pen) {
        self.items.push(Item::Circle(c, r, pen));
    }

    fn dot(&mut self, p: DVec2, pen: Pen) {
        self.items.push(Item::Dot(p, pen));
    }

    fn polygon(&mut self, points: Vec<DVec2>, fill: &str) {
        self.items
            .push(Item::Polygon(points, fill.to_string(), true));
    }

    /// A filled rectangle with no outline (a cell).
    fn cell(&mut self, lo: DVec2, hi: DVec2, fill: String) {
        let points = vec![lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)];
        self.items.push(Item::Polygon(points, fill, false));
    }

    fn text(&mut self, at: DVec2, text: impl Into<String>, pen: Pen) {
        self.items.push(Item::Text(at, text.into(), pen));
    }

    /// The SVG, `width` pixels wide (the height follows the drawing), with a caption line.
    fn svg(&self, width: f64, caption: &str) -> String {
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        let framed = self.frame.is_some();
        let mut grow = |p: DVec2, r: f64| {
            if framed {
                return;
            }
            lo = lo.min(p - r);
            hi = hi.max(p + r);
        };
        for item in &self.items {
            match item {
                Item::Line(a, b, ..) => {
                    grow(*a, 0.0);
                    grow(*b, 0.0);
                }
                Item::Circle(c, r, _) => grow(*c, *r),
                Item::Dot(p, _) | Item::Text(p, ..) => grow(*p, 0.0),
                Item::Polygon(ps, ..) => ps.iter().for_each(|p| grow(*p, 0.0)),
            }
        }
        if let Some((a, b)) = self.frame {
            (lo, hi) = (a, b);
        }
        // At least a third as tall as wide, so that a flat drawing keeps room for its labels.
        let tall = (hi.x - lo.x) / 3.0;
        if hi.y - lo.y < tall {
            let mid = (hi.y + lo.y) / 2.0;
            (lo.y, hi.y) = (mid - tall / 2.0, mid + tall / 2.0);
        }
        let size = (hi - lo).max(DVec2::splat(1e-9));
        // Margins wide enough for the labels (about 7.5 px per character at 14 px).
        let half_text = |t: &str| 3.8 * t.chars().count() as f64;
        let (mut left, mut right, margin) = (40.0, 40.0, 40.0);
        for _ in 0..2 {
            let scale = (width - left - right) / size.x.max(size.y * 1.2);
            let (mut need_l, mut need_r) = (40.0f64, 40.0f64);
            for item in &self.items {
                if let Item::Text(p, t, _) = item {
                    let x = (p.x - lo.x) * scale;
                    need_l = need_l.max(half_text(t) - x + 6.0);
                    need_r = need_r.max(x + half_text(t) - (width - left - right) + 6.0);
                }
            }
            (left, right) = (need_l, need_r);
        }
        let scale = (width - left - right) / size.x.max(size.y * 1.2);
        let lines: Vec<&str> = caption.lines().collect();
        let height = (size.y * scale + 2.0 * margin + 6.0 + 18.0 * lines.len() as f64).ceil();
        let map = |p: DVec2| DVec2::new(left + (p.x - lo.x) * scale, margin + (hi.y - p.y) * scale);
        let mut out = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"14\">\n<defs>"
        );
        for pen in [Pen::Ray, Pen::Answer, Pen::Wrong, Pen::Surface, Pen::Guide] {
            let _ = write!(
                out,
                "<marker id=\"head-{}\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"{}\"/></marker>",
                pen as u8,
                pen.colour()
            );
        }
        out += "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        for item in &self.items {
            match item {
                Item::Polygon(ps, fill, outline) => {
                    let pts: Vec<String> = ps
                        .iter()
                        .map(|p| {
                            let q = map(*p);
                            format!("{:.1},{:.1}", q.x, q.y)
                        })
                        .collect();
                    let stroke = if *outline {
                        "stroke:#333;stroke-width:2\""
                    } else {
                        "stroke:none\" shape-rendering=\"crispEdges\""
                    };
                    let _ = writeln!(
                        out,
                        "<polygon points=\"{}\" style=\"fill:{fill};{stroke}/>",
                        pts.join(" ")
                    );
                }
                Item::Line(a, b, pen, arrow) => {
                    let (a, b) = (map(*a), map(*b));
                    let head = if *arrow {
                        format!(" marker-end=\"url(#head-{})\"", *pen as u8)
                    } else {
                        String::new()
                    };
                    let _ = writeln!(
                        out,
                        "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" style=\"{}\"{head}/>",
                        a.x,
                        a.y,
                        b.x,
                        b.y,
                        pen.style()
                    );
                }
                Item::Circle(c, r, pen) => {
                    let c = map(*c);
                    let _ = writeln!(
                        out,
                        "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" style=\"fill:#eef3fa;{}\"/>",
                        c.x,
                        c.y,
                        r * scale,
                        pen.style()
                    );
                }
                Item::Dot(p, pen) => {
                    let p = map(*p);
                    let _ = writeln!(
                        out,
                        "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"4\" fill=\"{}\"/>",
                        p.x,
                        p.y,
                        pen.colour()
                    );
                }
                Item::Text(..) => {}
            }
        }
        // Labels last, over everything, with a white halo.
        for item in &self.items {
            if let Item::Text(p, text, pen) = item {
                let p = map(*p);
                let _ = writeln!(
                    out,
                    "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"{}\" stroke=\"white\" stroke-width=\"4\" paint-order=\"stroke\" text-anchor=\"middle\">{}</text>",
                    p.x + 0.0,
                    p.y - 8.0,
                    pen.colour(),
                    text_escape(text)
                );
            }
        }
        for (k, line) in lines.iter().enumerate() {
            let _ = writeln!(
                out,
                "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"#333\" text-anchor=\"middle\">{}</text>",
                width / 2.0,
                height - 12.0 - 18.0 * (lines.len() - 1 - k) as f64,
                text_escape(line)
            );
        }
        out + "</svg>\n"
    }
}

/// A given's numbers, from the solution's list of givens.
fn given(s: &Solution, name: &str) -> Option<Vec<f64>> {
    let v = &s.given(name)?.value;
    matches!(v, Value::Number(_) | Value::Vector(_)).then(|| v.numbers().collect())
}

fn number(s: &Solution, name: &str) -> Option<f64> {
    s.given(name)?.value.as_number()
}

fn vec3(s: &Solution, name: &str) -> Option<DVec3> {
    s.given(name)?.value.as_vec3()
}

fn answer<'a>(s: &'a Solution, key: &str) -> Option<&'a Value> {
    s.answer(key).map(|a| &a.value)
}

fn answer_number(s: &Solution, key: &str) -> Option<f64> {
    answer(s, key)?.as_number()
}

fn answer_point(s: &Solution, key: &str) -> Option<DVec3> {
    answer(s, key)?.as_vec3()
}

fn text_given(s: &Solution, name: &str) -> Option<String> {
    match &s.given(name)?.value {
        Value::Text(t) => Some(t.clone()),
        _ => None,
    }
}

/// The figure of a solved exercise, if it has one ([`WITH_FIGURES`]), labelled in `lang`.
/// `None` also when the solution lacks what the figure draws (a ray that misses).
#[must_use]
pub fn exercise_figure(s: &Solution, lang: Lang) -> Option<String> {
    match s.id.as_str() {
        "6.5" => cube(s, lang),
        "6.8" => screen(s, lang),
        "6.9" => lamps(s, lang),
        "6.11" | "6.12" => phong_vectors(s, lang),
        "6.19" => plane(s, lang),
        "6.20" => sphere(s, lang),
        "6.21" => scan_orders(s, lang),
        "6.22" => frusta(s, lang),
        _ => None,
    }
}

fn deg(lang: Lang, x: f64) -> String {
    format!("{}°", lang.num_to(x, 3))
}

/// 6.5: the cube's cross-section and the ray's path in air.
fn cube(s: &Solution, lang: Lang) -> Option<String> {
    let theta = number(s, "theta")?.to_radians();
    let (n_glass, n_air) = (number(s, "n_glass")?, number(s, "n_air")?);
    let inside = crate::optics::snell(theta, n_air, n_glass)
        .ok()?
        .transmitted()?;
    let side = text_given(s, "exit").as_deref() == Some("side");
    let mut f = Figure::new();
    f.polygon(
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ],
        "#eaf4f4",
    );
    let d = DVec2::new(inside.sin(), -inside.cos());
    let entry = if side {
        DVec2::new(0.15, 1.0)
    } else {
        DVec2::new((0.5 - inside.tan() / 2.0).max(0.05), 1.0)
    };
    // Where the ray meets the exit face.
    let (exit, normal) = if side {
        let t = (1.0 - entry.x) / d.x.max(1e-12);
        (entry + t * d, DVec2::X)
    } else {
        let t = 1.0 / -d.y;
        (entry + t * d, -DVec2::Y)
    };
    if !(0.0..=1.0 + 1e-9).contains(&exit.x) || !(-1e-9..=1.0).contains(&exit.y) {
        return None; // the ray meets another face than the one asked
    }
    let incoming = DVec2::new(theta.sin(), -theta.cos());
    f.line(entry + DVec2::Y * 0.45, entry - DVec2::Y * 0.25, Pen::Guide);
    f.arrow(entry - incoming * 0.6, entry, Pen::Ray);
    f.arrow(entry, exit, Pen::Ray);
    f.line(exit - normal * 0.25, exit + normal * 0.45, Pen::Guide);
    f.text(
        entry - incoming * 0.3 + DVec2::new(-0.08, 0.0),
        format!("θ = {}", deg(lang, theta.to_degrees())),
        Pen::Ray,
    );
    f.text(
        (entry + exit) / 2.0 + DVec2::new(0.24, 0.0),
        format!("θₜ = {}", deg(lang, inside.to_degrees())),
        Pen::Ray,
    );
    match answer(s, "emergence_air") {
        Some(Value::Number(e)) => {
            let e = e.to_radians();
            let out = if side {
                DVec2::new(e.cos(), -e.sin())
            } else {
                DVec2::new(e.sin(), -e.cos())
            };
            f.arrow(exit, exit + out * 0.5, Pen::Answer);
            f.text(
                exit + out * 0.5 + DVec2::new(0.2, -0.02),
                format!("θₑ = {}", deg(lang, e.to_degrees())),
                Pen::Answer,
            );
        }
        Some(Value::Text(t)) => f.text(exit + normal * 0.3, t.clone(), Pen::Wrong),
        _ => {}
    }
    f.text(
        DVec2::new(0.2, 0.08),
        format!("n = {}", lang.num_to(n_glass, 3)),
        Pen::Surface,
    );
    let caption = format!(
        "{} {}",
        lang.pick(
            "Exercise 6.5: the ray through the cube, in air (n =",
            "Exercício 6.5: o raio pelo cubo, no ar (n ="
        ),
        format_args!("{})", lang.num_to(n_air, 3))
    );
    Some(f.svg(480.0, &caption))
}

/// 6.8: the two sources and the screen between them.
fn screen(s: &Solution, lang: Lang) -> Option<String> {
    let (i1, i2, d) = (number(s, "I1")?, number(s, "I2")?, number(s, "D")?);
    let x = answer_number(s, "distance_1")?;
    let mut f = Figure::new();
    f.line(DVec2::ZERO, DVec2::new(d, 0.0), Pen::Guide);
    f.dot(DVec2::ZERO, Pen::Ray);
    f.dot(DVec2::new(d, 0.0), Pen::Ray);
    f.text(
        DVec2::new(0.0, 0.08 * d),
        format!("I₁ = {} cd", lang.num_to(i1, 4)),
        Pen::Ray,
    );
    f.text(
        DVec2::new(d, 0.08 * d),
        format!("I₂ = {} cd", lang.num_to(i2, 4)),
        Pen::Ray,
    );
    f.line(
        DVec2::new(x, -0.12 * d),
        DVec2::new(x, 0.12 * d),
        Pen::Answer,
    );
    f.text(
        DVec2::new(x / 2.0, -0.07 * d),
        format!("x = {} m", lang.num_to(x, 3)),
        Pen::Answer,
    );
    f.text(
        DVec2::new((x + d) / 2.0, -0.07 * d),
        format!("D − x = {} m", lang.num_to(d - x, 3)),
        Pen::Answer,
    );
    f.text(
        DVec2::new(x, 0.15 * d),
        lang.pick("screen", "anteparo"),
        Pen::Answer,
    );
    let caption = lang.pick(
        "Exercise 6.8: the screen where both faces get the same illuminance",
        "Exercício 6.8: o anteparo onde as duas faces recebem o mesmo iluminamento",
    );
    Some(f.svg(520.0, caption))
}

/// 6.9: the lamps above the floor, seen from the side, and the point A.
fn lamps(s: &Solution, lang: Lang) -> Option<String> {
    let h = number(s, "h")?;
    let r = answer_number(s, "radius")?;
    let sep = answer_number(s, "lamp_separation")?;
    let mut f = Figure::new();
    let half = sep / 2.0;
    let (l1, l2, a) = (DVec2::new(-half, h), DVec2::new(half, h), DVec2::ZERO);
    f.line(
        DVec2::new(-half - 0.2 * h, 0.0),
        DVec2::new(half + 0.2 * h, 0.0),
        Pen::Surface,
    );
    for l in [l1, l2] {
        f.line(DVec2::new(l.x, 0.0), l, Pen::Guide);
        f.line(l, a, Pen::Ray);
        f.dot(l, Pen::Ray);
    }
    f.dot(a, Pen::Answer);
    f.text(a + DVec2::new(0.0, -0.22 * h), "A", Pen::Answer);
    f.text(
        (l1 + a) / 2.0 + DVec2::new(0.1 * h, 0.1 * h),
        format!("r = {} m", lang.num_to(r, 3)),
        Pen::Ray,
    );
    f.text(
        DVec2::new(-half - 0.3 * h, h / 2.0),
        format!("h = {} m", lang.num_to(h, 3)),
        Pen::Guide,
    );
    f.line(
        l1 + DVec2::new(0.0, 0.1 * h),
        l2 + DVec2::new(0.0, 0.1 * h),
        Pen::Answer,
    );
    f.text(
        DVec2::new(0.0, 1.15 * h),
        format!("{} m", lang.num_to(sep, 3)),
        Pen::Answer,
    );
    f.text(
        l1 + DVec2::new(-0.35 * h, -0.05 * h),
        format!("{} cd", lang.num_to(number(s, "I1")?, 4)),
        Pen::Ray,
    );
    f.text(
        l2 + DVec2::new(0.35 * h, -0.05 * h),
        format!("{} cd", lang.num_to(number(s, "I2")?, 4)),
        Pen::Ray,
    );
    let caption = lang.pick(
        "Exercise 6.9: two lamps at height h, A equidistant from both",
        "Exercício 6.9: duas lâmpadas à altura h, A equidistante das duas",
    );
    Some(f.svg(520.0, caption))
}

/// 6.11 and 6.12: N, L, R, V and H at P, seen obliquely with N up.
fn phong_vectors(s: &Solution, lang: Lang) -> Option<String> {
    let (p, f_light, o) = (vec3(s, "P")?, vec3(s, "F")?, vec3(s, "O")?);
    let n = vec3(s, "N")?.try_normalize()?;
    let l = (f_light - p).try_normalize()?;
    let v = (o - p).try_normalize()?;
    let r = crate::local::reflection_vector(n, l).ok()?;
    let h = crate::local::halfway_vector(l, v).ok()?;
    // A frame with N up and L's tangent part to the right.
    let u = (l - l.dot(n) * n)
        .try_normalize()
        .unwrap_or_else(|| n.any_orthonormal_vector());
    let w = n.cross(u);
    let view = |x: DVec3| DVec2::new(x.dot(u) + 0.45 * x.dot(w), x.dot(n) + 0.25 * x.dot(w));
    let mut f = Figure::new();
    let plane: Vec<DVec2> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(a, b)| view(a * u + b * w))
        .collect();
    f.polygon(plane, "#f2f2f2");
    for (vector, name, pen) in [
        (n, "N", Pen::Surface),
        (l, "L", Pen::Ray),
        (v, "V", Pen::Answer),
        (r, "R", Pen::Wrong),
        (h, "H", Pen::Guide),
    ] {
        f.arrow(DVec2::ZERO, view(vector), pen);
        f.text(view(vector * 1.12), name, pen);
    }
    f.text(DVec2::new(0.0, -0.15), "P", Pen::Surface);
    let angle = |a: DVec3, b: DVec3| a.dot(b).clamp(-1.0, 1.0).acos().to_degrees();
    let caption = format!(
        "{} {}: N·L = {}, R·V = {}, N·H = {} (α = {}, β = {})",
        lang.pick("Exercise", "Exercício"),
        s.id,
        lang.num_to(n.dot(l), 3),
        lang.num_to(r.dot(v), 3),
        lang.num_to(n.dot(h), 3),
        deg(lang, angle(r, v)),
        deg(lang, angle(n, h))
    );
    Some(f.svg(520.0, &caption))
}

/// 6.19: the cross-section through the ray that holds the plane's normal.
fn plane(s: &Solution, lang: Lang) -> Option<String> {
    let (ps, d, p0) = (vec3(s, "Ps")?, vec3(s, "d")?, vec3(s, "P0")?);
    let n = vec3(s, "n")?.try_normalize()?;
    let t = answer_number(s, "t")?;
    let hit = answer_point(s, "point")?;
    let e2 = (d - d.dot(n) * n)
        .try_normalize()
        .unwrap_or_else(|| n.any_orthonormal_vector());
    let at = |x: DVec3| DVec2::new((x - p0).dot(e2), (x - p0).dot(n));
    let wrong = ps - t * d; // the chapter's t = n·(P_s − P₀)/(n·d) is −t
    let (a, b, c) = (at(ps), at(hit), at(wrong));
    let span = [a.x, b.x, c.x, 0.0];
    let (lo, hi) = span
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    let pad = 0.2 * (hi - lo).max(1.0);
    let mut f = Figure::new();
    f.line(
        DVec2::new(lo - pad, 0.0),
        DVec2::new(hi + pad, 0.0),
        Pen::Surface,
    );
    f.text(
        DVec2::new(hi + pad, 0.0),
        lang.pick("plane", "plano"),
        Pen::Surface,
    );
    f.arrow(
        DVec2::new(0.0, 0.0),
        DVec2::new(0.0, 0.25 * (hi - lo + 2.0 * pad)),
        Pen::Guide,
    );
    f.text(
        DVec2::new(0.0, 0.27 * (hi - lo + 2.0 * pad)),
        "n",
        Pen::Guide,
    );
    f.dot(DVec2::ZERO, Pen::Surface);
    f.text(
        DVec2::new(0.0, -0.06 * (hi - lo + 2.0 * pad)),
        "P₀",
        Pen::Surface,
    );
    f.line(c, a, Pen::Guide);
    f.arrow(a, b, Pen::Ray);
    f.dot(a, Pen::Ray);
    f.text(a, "Pₛ", Pen::Ray);
    f.dot(b, Pen::Answer);
    f.text(b, format!("P (t = {})", lang.num_to(t, 3)), Pen::Answer);
    f.dot(c, Pen::Wrong);
    f.text(
        c,
        format!(
            "{} (t = {})",
            lang.pick("chapter's", "do capítulo"),
            lang.num_to(-t, 3)
        ),
        Pen::Wrong,
    );
    let caption = lang.pick(
        "Exercise 6.19: the ray meets the plane at P; the chapter's sign gives a point off it",
        "Exercício 6.19: o raio encontra o plano em P; o sinal do capítulo dá um ponto fora dele",
    );
    Some(f.svg(520.0, caption))
}

/// 6.20: the cross-section through the ray and the sphere's centre.
fn sphere(s: &Solution, lang: Lang) -> Option<String> {
    let (c, r, ps, d) = (
        vec3(s, "center")?,
        number(s, "radius")?,
        vec3(s, "Ps")?,
        vec3(s, "d")?.try_normalize()?,
    );
    let hit = answer_point(s, "hit_ahead")?;
    let other = answer_point(s, "other_point").or_else(|| answer_point(s, "exit_point"));
    let to_c = c - ps;
    let e2 = (to_c - to_c.dot(d) * d)
        .try_normalize()
        .unwrap_or_else(|| d.any_orthonormal_vector());
    let at = |x: DVec3| DVec2::new((x - ps).dot(d), (x - ps).dot(e2));
    let mut f = Figure::new();
    f.circle(at(c), r, Pen::Surface);
    f.dot(at(c), Pen::Surface);
    f.text(at(c), "C", Pen::Surface);
    let (a, b) = (at(hit), other.map(at));
    let back = b.map_or(-0.3 * r, |b| b.x.min(0.0) - 0.3 * r);
    f.line(DVec2::new(back, 0.0), DVec2::ZERO, Pen::Guide);
    f.arrow(
        DVec2::ZERO,
        DVec2::new(a.x.max(0.0) + 0.3 * r, 0.0),
        Pen::Ray,
    );
    f.dot(DVec2::ZERO, Pen::Ray);
    f.text(DVec2::new(0.0, -0.22 * r), "Pₛ", Pen::Ray);
    f.dot(a, Pen::Answer);
    f.text(
        a + DVec2::new(0.0, 0.06 * r),
        lang.pick("hit ahead", "à frente"),
        Pen::Answer,
    );
    if let (Some(b), Some(p)) = (b, other) {
        let behind = (p - ps).dot(d) < 0.0;
        let pen = if behind { Pen::Wrong } else { Pen::Guide };
        f.dot(b, pen);
        let label = if behind {
            lang.pick("behind: the chapter's point", "atrás: o ponto do capítulo")
        } else {
            lang.pick("exit", "saída")
        };
        f.text(b + DVec2::new(0.0, -0.14 * r), label, pen);
    }
    let caption = format!(
        "{} (t = {})",
        lang.pick(
            "Exercise 6.20: the line meets the sphere twice",
            "Exercício 6.20: a reta encontra a esfera duas vezes"
        ),
        lang.num_to(answer_number(s, "t")?, 3)
    );
    Some(f.svg(480.0, &caption))
}

/// 6.21: the quadrilateral and the triangle, the point p, and the row and column spans.
fn scan_orders(s: &Solution, lang: Lang) -> Option<String> {
    let p = given(s, "p")?;
    let p = DVec2::new(*p.first()?, *p.get(1)?);
    let qv = given(s, "quad_values")?;
    let quad = crate::solver::exercise_6_21_quad();
    let mut f = Figure::new();
    let shift = DVec2::new(3.0, 0.0);
    f.polygon(quad.to_vec(), "#f4f0e6");
    f.polygon(quad[..3].iter().map(|q| *q + shift).collect(), "#e6f0f4");
    for (k, q) in quad.iter().enumerate() {
        f.text(*q * 1.18, lang.num_to(*qv.get(k)?, 3), Pen::Surface);
    }
    let tv = given(s, "triangle_values")?;
    for (k, q) in quad[..3].iter().enumerate() {
        f.text(*q * 1.18 + shift, lang.num_to(*tv.get(k)?, 3), Pen::Surface);
    }
    for (origin, bottom) in [(DVec2::ZERO, -1.0), (shift, 0.0)] {
        // The row through p spans |x| ≤ 1 − |y| in the diamond and in its upper half, the
        // triangle; the column runs up to y = 1 − |x|, down to −(1 − |x|) or to 0.
        let (wx, wy) = (1.0 - p.y.abs(), 1.0 - p.x.abs());
        f.line(
            origin + DVec2::new(-wx, p.y),
            origin + DVec2::new(wx, p.y),
            Pen::Ray,
        );
        f.line(
            origin + DVec2::new(p.x, bottom * wy),
            origin + DVec2::new(p.x, wy),
            Pen::Answer,
        );
        f.dot(origin + p, Pen::Wrong);
        f.text(origin + p + DVec2::new(0.15, 0.05), "p", Pen::Wrong);
    }
    let rows = |key: &str, k: usize| match answer(s, key)? {
        Value::Points(v) => v.get(k).and_then(|l| l.value.first().copied()),
        _ => None,
    };
    let caption = format!(
        "{}: {} {} / {}, {} {} / {}",
        lang.pick(
            "Exercise 6.21: rows (blue) and columns (green)",
            "Exercício 6.21: linhas (azul) e colunas (verde)"
        ),
        lang.pick("quadrilateral", "quadrilátero"),
        lang.num_to(rows("quadrilateral", 0)?, 3),
        lang.num_to(rows("quadrilateral", 1)?, 3),
        lang.pick("triangle", "triângulo"),
        lang.num_to(rows("triangle", 0)?, 3),
        lang.num_to(rows("triangle", 1)?, 3)
    );
    Some(f.svg(560.0, &caption))
}

/// 6.22: the eye's and the light's frusta seen from above (x to the right, z towards the
/// reader), out to a little beyond their targets, and the point each of them sees.
fn frusta(s: &Solution, lang: Lang) -> Option<String> {
    let plan = |p: DVec3| DVec2::new(p.x, -p.z);
    let point = vec3(s, "point")?;
    let mut f = Figure::new();
    for (pos, target, fov, size, pen, name) in [
        (
            "eye",
            "eye_target",
            "eye_fov",
            "eye_size",
            Pen::Ray,
            lang.pick("eye", "olho"),
        ),
        (
            "light",
            "light_target",
            "light_fov",
            "map_size",
            Pen::Answer,
            lang.pick("light", "luz"),
        ),
    ] {
        let (p, t) = (vec3(s, pos)?, vec3(s, target)?);
        let size = given(s, size)?;
        // The solver's camera (its up is y), whose frame the frustum is drawn in.
        let camera = crate::camera::Camera::new(
            p,
            t,
            DVec3::Y,
            number(s, fov)?,
            *size.first()? as usize,
            *size.get(1)? as usize,
        )
        .ok()?;
        let (right, up, forward) = camera.frame();
        let tv = (camera.vfov.to_radians() / 2.0).tan();
        let th = tv * camera.aspect();
        let reach = 1.4 * (t - p).length();
        let corners: Vec<DVec2> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .map(|&(a, b)| plan(p + reach * (forward + a * th * right + b * tv * up)))
            .collect();
        for c in &corners {
            f.line(plan(p), *c, Pen::Guide);
        }
        for k in 0..4 {
            f.line(corners[k], corners[(k + 1) % 4], pen);
        }
        f.line(plan(p), plan(point), pen);
        f.dot(plan(p), pen);
        f.text(plan(p) + DVec2::new(0.0, -0.6), name, pen);
    }
    f.dot(plan(point), Pen::Wrong);
    let pm = answer(s, "p_map")?;
    let pi = answer(s, "p_image")?;
    let xy = |v: &Value| match v {
        Value::Vector(v) if v.len() >= 2 => Some(format!(
            "({}{}{})",
            lang.num_to(v[0], 4),
            lang.list_separator(),
            lang.num_to(v[1], 4)
        )),
        _ => None,
    };
    f.text(plan(point) + DVec2::new(0.0, 0.4), "P", Pen::Wrong);
    let caption = format!(
        "{}\np_I = {}, p_M = {}",
        lang.pick(
            "Exercise 6.22, from above: the eye's and the light's frusta",
            "Exercício 6.22, visto de cima: os troncos do olho e da luz"
        ),
        xy(pi)?,
        xy(pm)?
    );
    Some(f.svg(520.0, &caption))
}

/// A hemicube's cells coloured by their delta form factor (darker is larger), the top face in
/// the middle and the four half side faces folded out around it (§6.4): the picture of how much
/// each cell's view counts, the same for every patch.
///
/// ```
/// use luz::radiosity::hemicube::Hemicube;
/// let svg = luz::figure::hemicube_cells(&Hemicube::new(8)?, luz::report::Lang::En);
/// assert_eq!(svg.matches("<polygon").count(), 8 * 8 + 4 * 8 * 4 + 1); // and the top's outline
/// # Ok::<(), luz::Error>(())
/// ```
#[must_use]
pub fn hemicube_cells(h: &crate::radiosity::hemicube::Hemicube, lang: Lang) -> String {
    let n = h.resolution();
    let (top, side) = (h.top_deltas(), h.side_deltas());
    let peak = top.iter().copied().fold(0.0, f64::max);
    let shade = |d: f64| {
        // White to deep blue, linear in ΔF.
        let k = (d / peak).clamp(0.0, 1.0);
        let mix = |a: f64, b: f64| (a + (b - a) * k).round() as u8;
        format!(
            "#{:02x}{:02x}{:02x}",
            mix(255.0, 16.0),
            mix(255.0, 60.0),
            mix(255.0, 140.0)
        )
    };
    let c = 2.0 / n as f64;
    let mut f = Figure::new();
    for j in 0..n {
        for i in 0..n {
            let lo = DVec2::new(-1.0 + i as f64 * c, -1.0 + j as f64 * c);
            f.cell(lo, lo + DVec2::splat(c), shade(top[j * n + i]));
        }
    }
    // Each side's row k (height z from the horizon) folds out to distance 2 − z from the centre.
    for k in 0..n / 2 {
        for i in 0..n {
            let d = side[k * n + i];
            let (a, b) = (-1.0 + i as f64 * c, -1.0 + (i + 1) as f64 * c);
            let (far, near) = (2.0 - k as f64 * c, 2.0 - (k + 1) as f64 * c);
            for (lo, hi) in [
                (DVec2::new(near, a), DVec2::new(far, b)),
                (DVec2::new(-far, a), DVec2::new(-near, b)),
                (DVec2::new(a, near), DVec2::new(b, far)),
                (DVec2::new(a, -far), DVec2::new(b, -near)),
            ] {
                f.cell(lo, hi, shade(d));
            }
        }
    }
    let sum: f64 = top.iter().sum::<f64>() + 4.0 * side.iter().sum::<f64>();
    let caption = format!(
        "{} N = {n}: ΔF {} {} {} {}, {} {}",
        lang.pick("Hemicube", "Hemicubo"),
        lang.pick("from", "de"),
        lang.num_to(
            side.iter()
                .copied()
                .filter(|d| *d > 0.0)
                .fold(f64::INFINITY, f64::min),
            3
        ),
        lang.pick("to", "a"),
        lang.num_to(peak, 3),
        lang.pick("sum", "soma"),
        lang.num_to(sum, 6)
    );
    f.polygon(
        vec![
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, -1.0),
            DVec2::ONE,
            DVec2::new(-1.0, 1.0),
        ],
        "none",
    );
    f.text(DVec2::new(0.0, 0.0), lang.pick("top", "topo"), Pen::Surface);
    f.svg(480.0, &caption)
}

/// What a segment of a ray tree is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Branch {
    /// The ray from the eye.
    Primary,
    /// A reflected ray.
    Reflected,
    /// A refracted ray.
    Refracted,
    /// A shadow ray that reaches its light.
    Lit,
    /// A shadow ray that is blocked.
    Shadowed,
}

/// One segment of a pixel's ray tree, in world space, with its label.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Segment {
    pub(crate) from: DVec3,
    pub(crate) to: DVec3,
    pub(crate) branch: Branch,
    pub(crate) label: String,
    /// The ray hit nothing: drawn as a stub leaving the scene.
    pub(crate) escapes: bool,
}

/// An object's outline on the plan.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Outline {
    /// A sphere (or a torus's outer circle): centre and radius.
    Circle(DVec3, f64),
    /// A polygon (a triangle, a clipped plane's or quadric's box seen from above).
    Polygon(Vec<DVec3>),
}

/// A pixel's ray tree over a plan of the scene: the view from above the camera (its right to
/// the right, its forward up the page), centred on `eye` (the first hit), so that the primary
/// ray comes up the page.
pub(crate) struct RayTreePlan {
    pub(crate) eye: DVec3,
    pub(crate) right: DVec3,
    pub(crate) forward: DVec3,
    pub(crate) outlines: Vec<Outline>,
    pub(crate) lights: Vec<DVec3>,
    pub(crate) segments: Vec<Segment>,
    /// Labels at points (the Fresnel weights at a transparent hit).
    pub(crate) labels: Vec<(DVec3, String)>,
    pub(crate) caption: String,
}

/// The ray tree's SVG: objects in grey, each segment coloured by its kind and labelled with its
/// t (and weight), the lights as yellow dots.
pub(crate) fn ray_tree_svg(plan: &RayTreePlan) -> String {
    let at = |p: DVec3| {
        DVec2::new(
            (p - plan.eye).dot(plan.right),
            (p - plan.eye).dot(plan.forward),
        )
    };
    let mut f = Figure::new();
    // Flat outlines first (a floor's box would hide the spheres above it), then the spheres.
    for o in &plan.outlines {
        if let Outline::Polygon(ps) = o {
            f.polygon(ps.iter().map(|p| at(*p)).collect(), "#f7f7f7");
        }
    }
    for o in &plan.outlines {
        if let Outline::Circle(c, r) = o {
            f.circle(at(*c), *r, Pen::Surface);
        }
    }
    for l in &plan.lights {
        f.dot(at(*l), Pen::Guide);
    }
    // Shown: the tree and the lights near it, not the whole floor.
    let points: Vec<DVec2> = plan
        .segments
        .iter()
        .flat_map(|s| [at(s.from), at(s.to)])
        .chain(plan.lights.iter().map(|l| at(*l)))
        .collect();
    let lo = points
        .iter()
        .fold(DVec2::splat(f64::INFINITY), |a, p| a.min(*p));
    let hi = points
        .iter()
        .fold(DVec2::splat(f64::NEG_INFINITY), |a, p| a.max(*p));
    let pad = 0.15 * (hi - lo).max_element().max(1e-9);
    f.frame = Some((lo - pad, hi + pad));
    for s in &plan.segments {
        let pen = match s.branch {
            Branch::Primary | Branch::Refracted => Pen::Ray,
            Branch::Reflected => Pen::Answer,
            Branch::Lit => Pen::Guide,
            Branch::Shadowed => Pen::Wrong,
        };
        let (a, b) = (at(s.from), at(s.to));
        f.arrow(a, b, pen);
        if !s.label.is_empty() {
            f.text((a + b) / 2.0, s.label.clone(), pen);
        }
    }
    for (p, text) in &plan.labels {
        f.text(at(*p) + DVec2::new(0.0, 0.0), text.clone(), Pen::Surface);
    }
    f.svg(560.0, &plan.caption)
}
