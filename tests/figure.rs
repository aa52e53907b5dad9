//! The exercises' figures: well-formed, self-contained SVG whose labels are the solution's
//! numbers and whose drawn points lie where the geometry puts them.

use luz::figure::{WITH_FIGURES, exercise_figure};
use luz::report::Lang;
use luz::solver::{builtin, solve};

fn figure(id: &str, sets: &[(&str, &str)], lang: Lang) -> String {
    let mut e = builtin(id).unwrap();
    for (k, v) in sets {
        e.set(k, v).unwrap();
    }
    exercise_figure(&solve(&e, lang).unwrap(), lang).unwrap()
}

/// Every `<circle>` as (cx, cy, r, fill or style).
fn circles(svg: &str) -> Vec<(f64, f64, f64, String)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("circle"))
        .map(|n| {
            let num = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
            let paint = n
                .attribute("fill")
                .or(n.attribute("style"))
                .unwrap_or("")
                .to_string();
            (num("cx"), num("cy"), num("r"), paint)
        })
        .collect()
}

#[test]
fn every_figure_is_well_formed_and_self_contained_in_both_languages() {
    for id in WITH_FIGURES {
        for lang in [Lang::En, Lang::Pt] {
            let svg = figure(id, &[], lang);
            let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{id}: {e}"));
            assert_eq!(doc.root_element().tag_name().name(), "svg");
            let outside = svg.matches("http").count();
            assert_eq!(outside, 1, "{id}: only the SVG namespace may name a URL");
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{id}");
        }
    }
    let pt = figure("6.8", &[], Lang::Pt);
    assert!(pt.contains("anteparo") && !pt.contains("screen"));
}

#[test]
fn labels_are_the_solutions_numbers_and_follow_a_variant() {
    let f = figure("6.8", &[], Lang::En);
    assert!(f.contains("x = 4 m") && f.contains("D − x = 2 m"), "{f}");
    let v = figure("6.8", &[("D", "9")], Lang::En);
    assert!(v.contains("x = 6 m") && v.contains("D − x = 3 m"));
    let p = figure("6.8", &[("D", "9")], Lang::Pt);
    assert!(p.contains("I₁ = 100 cd") && p.contains("x = 6 m"));
    let f = figure("6.19", &[], Lang::En);
    assert!(f.contains("P (t = 1)") && f.contains("chapter's (t = -1)"));
    let f = figure("6.5", &[("theta", "30deg")], Lang::En);
    assert!(f.contains("θ = 30°") && f.contains("θₑ = 30°"));
    let f = figure("6.9", &[], Lang::En);
    assert!(f.contains("r = 6 m") && f.contains("10.4 m"));
}

#[test]
fn the_sphere_figure_puts_both_points_on_the_circle() {
    for sets in [vec![], vec![("Ps", "-12,4,1"), ("d", "1,0,0")]] {
        let svg = figure("6.20", &sets, Lang::En);
        let c = circles(&svg);
        let (cx, cy, r, _) = c
            .iter()
            .find(|c| c.3.contains("fill:#eef3fa"))
            .unwrap()
            .clone();
        let on = |colour: &str| {
            c.iter()
                .filter(|d| d.3 == colour)
                .map(|d| (((d.0 - cx).powi(2) + (d.1 - cy).powi(2)).sqrt() - r).abs())
                .collect::<Vec<_>>()
        };
        let hit = on("#1b8a3a");
        assert_eq!(hit.len(), 1);
        assert!(
            hit[0] < 0.2,
            "the hit ahead is {} px off the circle",
            hit[0]
        );
        let other: Vec<f64> = on("#c0392b").into_iter().chain(on("#777")).collect();
        assert_eq!(other.len(), 1, "{sets:?}");
        assert!(
            other[0] < 0.2,
            "the other point is {} px off the circle",
            other[0]
        );
    }
}

#[test]
fn the_plane_figure_puts_the_hit_on_the_plane_and_the_chapters_point_off_it() {
    let svg = figure("6.19", &[], Lang::En);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let plane_y: f64 = doc
        .descendants()
        .find(|n| {
            n.has_tag_name("line") && n.attribute("style").unwrap().starts_with("stroke:#333")
        })
        .unwrap()
        .attribute("y1")
        .unwrap()
        .parse()
        .unwrap();
    let c = circles(&svg);
    let hit = c.iter().find(|d| d.3 == "#1b8a3a").unwrap();
    let wrong = c.iter().find(|d| d.3 == "#c0392b").unwrap();
    assert!((hit.1 - plane_y).abs() < 0.2);
    assert!(
        (wrong.1 - plane_y).abs() > 10.0,
        "the chapter's point lies off the plane"
    );
}

/// The ray tree's plan has one arrow per ray cast (the primary, each reflected, refracted and
/// shadow ray), and the primary is labelled with the explanation's first t.
#[test]
fn the_ray_tree_plan_draws_every_ray_of_the_explanation() {
    use luz::trace::scene::SceneSpec;
    let root = env!("CARGO_MANIFEST_DIR");
    for (scene, x, y) in [
        ("four-spheres", 400, 400),
        ("glass-cube", 256, 256),
        ("quadrics", 100, 120),
    ] {
        let text =
            std::fs::read_to_string(format!("{root}/exercises/scenes/{scene}.json")).unwrap();
        let built = SceneSpec::from_json(&text).unwrap().build().unwrap();
        let explained = built.explain(x, y, None, Lang::En).unwrap();
        let rays = match &explained
            .answers
            .iter()
            .find(|a| a.key == "rays")
            .unwrap()
            .value
        {
            luz::report::Value::Number(n) => *n as usize,
            v => panic!("{v:?}"),
        };
        let svg = built.explain_svg(x, y, None, Lang::En).unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        assert_eq!(svg.matches("marker-end=").count(), rays, "{scene}");
        if let Some(hit) = explained.steps.iter().find(|s| s.text.starts_with("hit ")) {
            let t: f64 = hit
                .text
                .split("t = ")
                .nth(1)
                .unwrap()
                .split(',')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert!(
                svg.contains(&format!("t = {}", Lang::En.num_to(t, 3))),
                "{scene}"
            );
        }
    }
}
