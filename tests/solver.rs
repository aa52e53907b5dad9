//! The solver: every numeric answer against an independent value (a closed form evaluated here,
//! or mpmath), both languages, all formats, the --set overrides, and the file schema.

#![allow(clippy::needless_range_loop)]

use approx::assert_abs_diff_eq;
use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::report::{Solution, Value};
use luz::solver::{answer_key, builtin, calc::calc, ids, solve};
use std::f64::consts::PI;

fn solved(id: &str) -> Solution {
    solve(&builtin(id).unwrap(), Lang::En).unwrap()
}

fn solved_with(id: &str, sets: &[(&str, &str)]) -> Solution {
    let mut e = builtin(id).unwrap();
    for (k, v) in sets {
        e.set(k, v).unwrap();
    }
    solve(&e, Lang::En).unwrap()
}

fn number(s: &Solution, k: usize) -> f64 {
    match &s.answers[k].value {
        Value::Number(x) => *x,
        v => panic!("answer {k} of {} is {v:?}", s.id),
    }
}

/// Every number of a vector, points or matrix answer, in order.
fn numbers(s: &Solution, k: usize) -> Vec<f64> {
    match &s.answers[k].value {
        Value::Vector(v) => v.clone(),
        Value::Points(p) => p.iter().flat_map(|l| l.value.clone()).collect(),
        Value::Matrix(m) => m.concat(),
        v => panic!("answer {k} of {} is {v:?}", s.id),
    }
}

fn text(s: &Solution, k: usize) -> String {
    match &s.answers[k].value {
        Value::Text(t) => t.clone(),
        v => panic!("answer {k} of {} is {v:?}", s.id),
    }
}

#[test]
fn photometry_exercises() {
    assert_abs_diff_eq!(number(&solved("6.1"), 0), 400.0 * PI, epsilon = 1e-9); // 4π · 100
    assert_abs_diff_eq!(
        number(&solved("6.2"), 0),
        628.0 / (4.0 * PI),
        epsilon = 1e-12
    );
    assert_abs_diff_eq!(number(&solved("6.3"), 0), 2.0 * PI, epsilon = 1e-14);
    assert_eq!(number(&solved("6.4"), 0), 2.0e8);
    let s = solved("6.8");
    assert_abs_diff_eq!(number(&s, 0), 4.0, epsilon = 1e-12); // 6 · 10/(10 + 5)
    assert_abs_diff_eq!(number(&s, 1), 2.0, epsilon = 1e-12);
    let s = solved("6.9");
    assert_abs_diff_eq!(number(&s, 0), 6.0, epsilon = 1e-12); // ∛(720 · 3 / 10) = ∛216
    assert_abs_diff_eq!(number(&s, 1), 2.0 * 27f64.sqrt(), epsilon = 1e-12);
    // A point off the line: offset 3 m gives 2√(36 − 9 − 9) = 2√18.
    assert_abs_diff_eq!(
        number(&solved_with("6.9", &[("offset", "3m")]), 1),
        2.0 * 18f64.sqrt(),
        epsilon = 1e-12
    );
    assert_abs_diff_eq!(
        number(&solved("6.16"), 0),
        2520.0 / (4.0 * PI),
        epsilon = 1e-12
    );
}

#[test]
fn optics_exercises() {
    // 6.5: through parallel faces the ray leaves at 45° whatever the surrounding index.
    let s = solved("6.5");
    assert_abs_diff_eq!(number(&s, 0), 45.0, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&s, 1), 45.0, epsilon = 1e-12);
    // Through a side face: in air the inside incidence is 60° > 45° (critical): TIR. In n = 1.2,
    // inside the refraction angle is asin(0.6), the side incidence its complement, and
    // sin θ_e = √2 cos(asin 0.6) / 1.2 = √2 · 0.8 / 1.2.
    let side = solved_with("6.5", &[("exit", "side")]);
    assert!(text(&side, 0).contains("total internal reflection"));
    assert_abs_diff_eq!(
        number(&side, 1),
        (2f64.sqrt() * 0.8 / 1.2).asin().to_degrees(),
        epsilon = 1e-9
    );
    // A surrounding medium denser than the glass: 3 sin 45° / √2 > 1, the ray never enters.
    let dense = solved_with("6.5", &[("n_medium", "3")]);
    assert!(text(&dense, 1).contains("does not enter"));
    assert_abs_diff_eq!(number(&solved("6.6"), 0), 1.2, epsilon = 1e-12); // 0.6 / 0.5
    // 6.7: polished A = 1 − 0.04; rough A = 1 − R(45°)², R(45°) = 0.05023991101223594 (mpmath).
    let s = solved("6.7");
    assert!(text(&s, 0).contains("less polished"));
    assert_abs_diff_eq!(number(&s, 2), 0.96, epsilon = 1e-15);
    assert_abs_diff_eq!(
        number(&s, 3),
        1.0 - 0.05023991101223594f64.powi(2),
        epsilon = 1e-15
    );
}

#[test]
fn local_model_exercises() {
    // 6.10: N = y, L = (1, 2, 0)/√5 ⇒ R = (−1, 2, 0)/√5.
    let r = numbers(&solved("6.10"), 1);
    assert_abs_diff_eq!(r[0], -1.0 / 5f64.sqrt(), epsilon = 1e-15);
    assert_abs_diff_eq!(r[1], 2.0 / 5f64.sqrt(), epsilon = 1e-15);
    // 6.11 by hand: N = (1,1,1)/√3, L = (2,1,3)/√14, V = (3,1,0)/√10, N·L = 6/√42,
    // R = 2N(N·L) − L = (2,3,1)/√14, R·V = 9/√140.
    let (nl, rv) = (6.0 / 42f64.sqrt(), 9.0 / 140f64.sqrt());
    let expect = [
        100.0 * nl,
        50.0 * nl + 50.0 * rv.powi(2),
        50.0 * nl + 50.0 * rv.powi(50),
    ];
    let s = solved("6.11");
    for k in 0..3 {
        assert_abs_diff_eq!(number(&s, k), expect[k], epsilon = 1e-11);
    }
    // 6.12: f_at = 1/|F − P|² = 1/14; with the whole path, 1/(√14 + √10)².
    let s = solved("6.12");
    for k in 0..3 {
        assert_abs_diff_eq!(number(&s, k), expect[k] / 14.0, epsilon = 1e-12);
    }
    let s = solved_with("6.12", &[("x", "light-to-eye")]);
    let path = 14f64.sqrt() + 10f64.sqrt();
    assert_abs_diff_eq!(number(&s, 0), expect[0] / (path * path), epsilon = 1e-12);
    // 6.13, skew case: R = (−1/2, 0, √3/2), V = (0, 1, 1)/√2 ⇒ cos α = √6/4; H = (L + V)/|L + V|.
    let alpha = (6f64.sqrt() / 4.0).acos().to_degrees();
    let (hx, hy, hz) = (0.5, 0.5f64.sqrt(), 3f64.sqrt() / 2.0 + 0.5f64.sqrt());
    let beta = (hz / (hx * hx + hy * hy + hz * hz).sqrt())
        .acos()
        .to_degrees();
    let ab = numbers(&solved("6.13"), 2);
    assert_abs_diff_eq!(ab[0], alpha, epsilon = 1e-9);
    assert_abs_diff_eq!(ab[1], 2.0 * beta, epsilon = 1e-9);
    assert!(
        (ab[0] - ab[1]).abs() > 1.0,
        "the counter-example must differ"
    );
    assert_eq!(number(&solved("6.14"), 1), 7.0e6); // (12 − 5) operations × 10⁶ points
}

#[test]
fn radiosity_and_shadow_exercises() {
    assert_abs_diff_eq!(number(&solved("6.15"), 0), 0.3, epsilon = 1e-15); // 10 × 0.03
    assert_abs_diff_eq!(
        number(&solved_with("6.15", &[("cells", "20")]), 0),
        0.6,
        epsilon = 1e-15
    );
    // 6.22: the texel equals the light's own projection of the floor point, computed here by
    // plane geometry (the point's offsets on the light camera's axes through tan(fov/2)).
    let s = solved("6.22");
    let pm = numbers(&s, 3);
    let (light, target, p) = (
        glam::DVec3::new(-4.0, 6.0, 1.0),
        glam::DVec3::new(0.5, 0.0, 0.0),
        glam::DVec3::new(0.3, 0.0, -0.7),
    );
    let f = (target - light).normalize();
    let r = f.cross(glam::DVec3::Y).normalize();
    let u = r.cross(f);
    let d = (p - light).dot(f);
    let h = (35f64.to_radians()).tan();
    let x = ((p - light).dot(r) / d / h + 1.0) * 256.0;
    let y = (1.0 - (p - light).dot(u) / d / h) * 256.0;
    assert_abs_diff_eq!(pm[0], x, epsilon = 1e-6);
    assert_abs_diff_eq!(pm[1], y, epsilon = 1e-6);
    assert_eq!(numbers(&s, 1).len(), 16);
}

#[test]
fn intersection_exercises() {
    let s = solved("6.17");
    assert_eq!(number(&s, 2), 1.5); // t = −z_s/z_d = −3/−2
    assert_eq!(numbers(&s, 3), vec![2.5, 3.5, 0.0]);
    let s = solved("6.18");
    assert_eq!(number(&s, 1), 3.0); // t = −y_s/y_d = −3/−1
    assert_eq!(numbers(&s, 2), vec![1.0, 0.0, 2.5]);
    // Outside the triangle: aim at x = 3, z = 3 (λ_A = 1 − 3/4 − 3/4 < 0).
    let out = solved_with("6.18", &[("Ps", "3,3,3"), ("d", "0,-1,0")]);
    assert!(text(&out, 0).contains("outside"));
    let s = solved("6.19");
    assert_eq!(text(&s, 0), "yes");
    assert_eq!(number(&s, 1), 1.0); // n·(P₀ − P_s)/(n·d) = −1/−1
    assert_eq!(numbers(&s, 2), vec![-1.0, 1.0, 1.0]);
    assert!(
        s.steps.iter().any(|st| st.text.contains("inconsistent")),
        "the chapter's sign is flagged"
    );
    // 6.20: 5t² − 16t − 32 = 0 ⇒ t = (16 ± √896)/10; the hit ahead is the + root.
    let s = solved("6.20");
    let t = (16.0 + 896f64.sqrt()) / 10.0;
    assert_abs_diff_eq!(number(&s, 1), t, epsilon = 1e-14);
    let p = numbers(&s, 0);
    assert_abs_diff_eq!(p[0], 2.0 + t, epsilon = 1e-14);
    assert_abs_diff_eq!(p[2], 5.0 - 2.0 * t, epsilon = 1e-13);
    assert!(s.steps.iter().any(|st| st.text.contains("starts inside")));
    // 6.21: on the triangle the plane f = 0.5 + 0.5x − 0.5y gives 0.25 at (0, 0.5) in every order.
    let s = solved("6.21");
    assert_eq!(numbers(&s, 1), vec![0.25, 0.0]);
    for v in numbers(&s, 2) {
        assert_abs_diff_eq!(v, 0.25, epsilon = 1e-15);
    }
}

#[test]
fn every_exercise_solves_in_both_languages_and_all_formats() {
    assert_eq!(ids().len(), 22);
    for lang in [Lang::En, Lang::Pt] {
        let key = answer_key(lang).unwrap();
        assert_eq!(key.len(), 22);
        for s in &key {
            assert!(!s.steps.is_empty() && !s.answers.is_empty(), "{}", s.id);
            assert!(s.steps.iter().all(|st| st.value.is_finite()), "{}", s.id);
            assert!(s.answers.iter().all(|a| a.value.is_finite()), "{}", s.id);
        }
        for f in [Format::Text, Format::Markdown, Format::Latex, Format::Json] {
            let out = render(&key, f, lang, false).unwrap();
            assert!(out.len() > 1000);
            let bad = out
                .split(|c: char| !c.is_alphanumeric())
                .any(|w| w == "NaN" || w == "inf");
            assert!(!bad, "{f:?}");
        }
        let json: serde_json::Value =
            serde_json::from_str(&render(&key, Format::Json, lang, false).unwrap()).unwrap();
        let arr = json.as_array().unwrap();
        assert_eq!(arr.len(), 22);
        for s in arr {
            for k in [
                "id",
                "title",
                "statement",
                "givens",
                "assumptions",
                "steps",
                "answers",
            ] {
                assert!(s.get(k).is_some(), "{k}");
            }
            for st in s["steps"].as_array().unwrap() {
                for k in ["text", "formula", "latex", "substituted", "value", "unit"] {
                    assert!(st.get(k).is_some(), "{k}");
                }
            }
        }
    }
    // The Portuguese key is in Portuguese.
    let pt = solve(&builtin("6.19").unwrap(), Lang::Pt).unwrap();
    assert!(
        pt.givens[0].meaning.starts_with("origem"),
        "{:?}",
        pt.givens[0]
    );
    assert_eq!(pt.answers[0].value, Value::Text("sim".into()));
}

#[test]
fn latex_uses_only_what_pdflatex_reads() {
    // utf8 inputenc with T1 reads Latin-1; everything else must have been escaped.
    for lang in [Lang::En, Lang::Pt] {
        let tex = render(&answer_key(lang).unwrap(), Format::Latex, lang, false).unwrap();
        let bad: Vec<char> = tex.chars().filter(|c| (*c as u32) > 0xFF).collect();
        assert!(
            bad.is_empty(),
            "unescaped characters: {:?}",
            bad.iter().collect::<std::collections::BTreeSet<_>>()
        );
        assert!(tex.starts_with("\\documentclass") && tex.trim_end().ends_with("\\end{document}"));
    }
}

#[test]
fn set_overrides_and_their_errors() {
    // Units convert: 0.7853981633974483 rad is 45°.
    let a = solved_with("6.5", &[("theta", "0.7853981633974483rad")]);
    assert_abs_diff_eq!(number(&a, 0), 45.0, epsilon = 1e-9);
    // Lengths convert: 600 cm is 6 m.
    assert_abs_diff_eq!(
        number(&solved_with("6.8", &[("D", "600cm")]), 0),
        4.0,
        epsilon = 1e-12
    );
    let mut e = builtin("6.8").unwrap();
    let err = e.set("X", "1").unwrap_err().to_string();
    assert!(err.contains("I1, I2, D"), "{err}");
    assert!(
        e.set("D", "six")
            .unwrap_err()
            .to_string()
            .contains("expected a number")
    );
    assert!(
        e.set("D", "6deg")
            .unwrap_err()
            .to_string()
            .contains("angle")
    );
    assert!(
        e.set("D", "6furlong")
            .unwrap_err()
            .to_string()
            .contains("unknown unit")
    );
    let mut e = builtin("6.19").unwrap();
    assert!(
        e.set("n", "1,2")
            .unwrap_err()
            .to_string()
            .contains("3 numbers")
    );
    // Out-of-domain values are errors from the library, naming the input.
    let mut e = builtin("6.1").unwrap();
    e.set("I", "-5").unwrap();
    assert!(
        solve(&e, Lang::En)
            .unwrap_err()
            .to_string()
            .contains("I = -5")
    );
    let mut e = builtin("6.5").unwrap();
    e.set("exit", "top").unwrap();
    assert!(
        solve(&e, Lang::En)
            .unwrap_err()
            .to_string()
            .contains("bottom, side")
    );
}

#[test]
fn exercise_files_are_validated() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/6.8.json"))
        .unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["givens"].as_array_mut().unwrap().pop(); // drop D
    let e = luz::solver::exercise::Exercise::from_json(&v.to_string()).unwrap();
    assert!(
        solve(&e, Lang::En)
            .unwrap_err()
            .to_string()
            .contains("lacks the given \"D\"")
    );
    v["colour"] = serde_json::json!(1);
    assert!(luz::solver::exercise::Exercise::from_json(&v.to_string()).is_err());
}

#[test]
fn calculator_formulas() {
    let one = |name: &str, args: &[&str]| calc(name, args, Lang::En).unwrap();
    // Snell: asin(sin 30° / 1.5) = 19.47122063449069° (closed form).
    assert_abs_diff_eq!(
        number(&one("snell", &["n1=1", "n2=1.5", "theta=30deg"]), 0),
        (0.5f64 / 1.5).asin().to_degrees(),
        epsilon = 1e-12
    );
    assert!(text(&one("snell", &["n1=1.5", "n2=1", "theta=60deg"]), 0).contains("total internal"));
    assert_abs_diff_eq!(
        number(&one("fresnel", &["n1=1", "n2=1.5", "theta=0"]), 0),
        0.04,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        number(&one("critical-angle", &["n1=1.5", "n2=1"]), 0),
        (1.0f64 / 1.5).asin().to_degrees(),
        epsilon = 1e-12
    );
    assert_abs_diff_eq!(
        number(&one("brewster", &["n1=1", "n2=1.5"]), 0),
        1.5f64.atan().to_degrees(),
        epsilon = 1e-12
    );
    assert_abs_diff_eq!(
        number(&one("lambert-illuminance", &["I=90", "theta=0", "r=3"]), 0),
        10.0,
        epsilon = 1e-12
    );
    assert_abs_diff_eq!(
        number(&one("isotropic-flux", &["I=100"]), 0),
        400.0 * PI,
        epsilon = 1e-9
    );
    // Mirror configuration: Phong and Blinn both give k_d cos 45° + k_s.
    let args = [
        "N=0,1,0", "L=1,1,0", "V=-1,1,0", "kd=0.6", "ks=0.3", "n=10", "I=1",
    ];
    let expect = 0.6 * 0.5f64.sqrt() + 0.3;
    assert_abs_diff_eq!(number(&one("phong", &args), 0), expect, epsilon = 1e-12);
    assert_abs_diff_eq!(number(&one("blinn", &args), 0), expect, epsilon = 1e-12);
    let hit = one(
        "plane-hit",
        &["origin=-2,1,2", "dir=1,0,-1", "point=1,1,0", "normal=1,1,2"],
    );
    assert_eq!(text(&hit, 0), "yes");
    assert_eq!(number(&hit, 1), 1.0);
    let miss = one(
        "plane-hit",
        &["origin=0,0,1", "dir=1,0,0", "point=0,0,0", "normal=0,0,1"],
    );
    assert!(text(&miss, 0).contains("parallel"));
    for method in ["chapter", "naive", "robust"] {
        let s = one(
            "sphere-hit",
            &[
                "origin=0,0,5",
                "dir=0,0,-1",
                "center=0,0,0",
                "radius=1",
                &format!("method={method}"),
            ],
        );
        assert_abs_diff_eq!(number(&s, 1), 4.0, epsilon = 1e-12);
    }
    assert!(
        text(
            &one(
                "sphere-hit",
                &["origin=0,5,5", "dir=0,0,-1", "center=0,0,0", "radius=1"]
            ),
            0
        )
        .contains("passes by the sphere")
    );
    let cyl = one(
        "quadric-hit",
        &["origin=-5,0,0", "dir=1,0,0", "shape=cylinder"],
    );
    assert_abs_diff_eq!(number(&cyl, 0), 4.0, epsilon = 1e-12);
    let q = one(
        "quadric-hit",
        &[
            "origin=-5,0,0",
            "dir=1,0,0",
            "q=1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,-4",
        ],
    );
    assert_abs_diff_eq!(number(&q, 0), 3.0, epsilon = 1e-12); // sphere of radius 2
    let h = one("hemicube-sum", &["resolution=64"]);
    assert!(number(&h, 1) > 0.0 && number(&h, 1) < 2e-4); // 0.542/64² = 1.3e-4
    // Errors name the thing and list what is accepted.
    let e = calc("snel", &[], Lang::En).unwrap_err().to_string();
    assert!(e.contains("snell") && e.contains("hemicube-sum"), "{e}");
    let e = calc("snell", &["n1=1", "n2=1.5"], Lang::En)
        .unwrap_err()
        .to_string();
    assert!(e.contains("needs theta"), "{e}");
    assert!(
        calc("snell", &["n1=0", "n2=1.5", "theta=10deg"], Lang::En)
            .unwrap_err()
            .to_string()
            .contains("n1 = 0")
    );
    assert!(
        calc("isotropic-flux", &["I=-1"], Lang::En)
            .unwrap_err()
            .to_string()
            .contains("I = -1")
    );
    assert!(
        calc(
            "phong",
            &[
                "N=0,0,0", "L=1,1,0", "V=-1,1,0", "kd=0.6", "ks=0.3", "n=10", "I=1"
            ],
            Lang::En
        )
        .unwrap_err()
        .to_string()
        .contains("N has no direction")
    );
    assert!(
        calc("snell", &["n1"], Lang::En)
            .unwrap_err()
            .to_string()
            .contains("NAME=VALUE")
    );
}

/// Statements are templates: for every exercise, changing any numeric given (doubled, or a
/// vector's components plus one) changes the statement in both languages — the new value in
/// its place, or in a closing "in this variant" sentence — and marks the given as changed with
/// the chapter's value; the chapter's own statement has no placeholder left.
#[test]
fn a_changed_given_changes_the_statement() {
    use luz::solver::exercise::GivenValue;
    let mut changed = 0;
    for id in ids() {
        let chapter = builtin(id).unwrap();
        for lang in [Lang::En, Lang::Pt] {
            let original = solve(&chapter, lang).unwrap().statement;
            assert!(
                !original.contains('{') && !original.contains('|'),
                "{id}: {original}"
            );
            for g in &chapter.givens {
                let value = match &g.value {
                    GivenValue::Number(x) => format!("{}", if *x == 0.0 { 0.25 } else { x * 2.0 }),
                    GivenValue::Numbers(v) => v
                        .iter()
                        .map(|x| format!("{}", x + 1.0))
                        .collect::<Vec<_>>()
                        .join(","),
                    GivenValue::Text(_) => continue,
                };
                let mut e = chapter.clone();
                let value = if g.unit == "deg" {
                    format!("{value}deg")
                } else {
                    value
                };
                if e.set(&g.name, &value).is_err() {
                    continue;
                }
                let Ok(s) = solve(&e, lang) else { continue }; // outside the exercise's domain
                assert_ne!(
                    s.statement, original,
                    "{id} {}={value}: the statement did not change",
                    g.name
                );
                let line = s.givens.iter().find(|l| l.name == g.name).unwrap();
                assert!(
                    line.chapter.is_some(),
                    "{id} {}: not marked as changed",
                    g.name
                );
                changed += 1;
            }
        }
    }
    assert!(changed > 100, "{changed} variants");
}
