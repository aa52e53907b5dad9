//! Quizzes: seeded variants (deterministic, independent of what else is drawn, on their ranges,
//! meeting their conditions), their answers against closed forms computed here, the known
//! mistakes and `check`, and the Moodle XML read back with a real XML parser.

use luz::quiz::gift::{gift, gift_escape};
use luz::quiz::moodle::moodle_xml;
use luz::quiz::sheet::{self, Sheet};
use luz::quiz::{Variant, draw, graded_numbers, stress, variants};
use luz::report::{Lang, Solution, Value};
use luz::solver::exercise::{Condition, GivenValue};
use luz::solver::mistakes::{Verdict, check, mistakes};
use luz::solver::{builtin, ids, solve};
use std::f64::consts::PI;

fn given(v: &Variant, name: &str) -> Vec<f64> {
    match &v.exercise.given(name).unwrap().value {
        GivenValue::Number(x) => vec![*x],
        GivenValue::Numbers(x) => x.clone(),
        GivenValue::Text(t) => panic!("{name} is {t}"),
    }
}

fn num(v: &Variant, name: &str) -> f64 {
    given(v, name)[0]
}

fn answer(s: &Solution, key: &str) -> Vec<f64> {
    let a = s
        .answers
        .iter()
        .find(|a| a.key == key)
        .unwrap_or_else(|| panic!("{} has no answer {key}", s.id));
    graded_numbers(&a.value)
        .into_iter()
        .map(|(_, x)| x)
        .collect()
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
        "{what}: {a} against the closed form {b}"
    );
}

fn all(seed: u64, n: u32, lang: Lang) -> Vec<Variant> {
    variants(seed, n, &ids(), lang).unwrap()
}

#[test]
fn the_same_seed_gives_the_same_bytes_in_every_format() {
    for lang in [Lang::En, Lang::Pt] {
        let (a, b) = (all(2027, 3, lang), all(2027, 3, lang));
        assert_eq!(moodle_xml(&a, lang), moodle_xml(&b, lang));
        assert_eq!(gift(&a, lang), gift(&b, lang));
        for s in [Sheet::Exam, Sheet::Key, Sheet::Solutions] {
            assert_eq!(sheet::latex(&a, s, lang), sheet::latex(&b, s, lang));
            assert_eq!(sheet::markdown(&a, s, lang), sheet::markdown(&b, s, lang));
        }
        let other = all(2028, 3, lang);
        assert_ne!(moodle_xml(&a, lang), moodle_xml(&other, lang));
    }
}

#[test]
fn the_stream_is_fixed_by_its_definition() {
    // Variant 1 of 6.1 under seed 2027: the stream is SplitMix64 seeded with FNV-1a of
    // "2027/6.1/1"; I is drawn from 10, 20, …, 500 (50 values) by rejection. Recomputed here.
    let mut state = luz::quiz::fnv1a(b"2027/6.1/1");
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let zone = u64::MAX - u64::MAX % 50;
    let k = loop {
        let x = next();
        if x < zone {
            break x % 50;
        }
    };
    let v = draw(&builtin("6.1").unwrap(), 2027, 1, Lang::En).unwrap();
    assert_eq!(num(&v, "I"), 10.0 + 10.0 * k as f64);
}

#[test]
fn a_variant_does_not_depend_on_what_else_is_drawn() {
    let many = all(7, 4, Lang::En);
    let alone = variants(7, 3, &["6.8"], Lang::En).unwrap();
    let in_many = many
        .iter()
        .find(|v| v.exercise.id == "6.8" && v.number == 3)
        .unwrap();
    assert_eq!(in_many, &alone[2]);
    // The language changes the words, not the draw.
    let pt = variants(7, 3, &["6.8"], Lang::Pt).unwrap();
    assert_eq!(pt[2].exercise, alone[2].exercise);
}

#[test]
fn drawn_givens_lie_on_their_ranges_and_variants_meet_their_conditions() {
    let q = all(11, 20, Lang::En);
    let mut changed = 0;
    for v in &q {
        let chapter = builtin(&v.exercise.id).unwrap();
        for g in &v.exercise.givens {
            let Some(d) = g.draw else {
                assert_eq!(g.value, chapter.given(&g.name).unwrap().value, "{}", g.name);
                continue;
            };
            let values = match &g.value {
                GivenValue::Number(x) => vec![*x],
                GivenValue::Numbers(x) => x.clone(),
                GivenValue::Text(_) => unreachable!(),
            };
            for x in values {
                assert!(
                    d.min <= x && x <= d.max + 1e-9,
                    "{} {}: {x}",
                    v.exercise.id,
                    g.name
                );
                let k = (x - d.min) / d.step;
                assert!((k - k.round()).abs() < 1e-6, "{} off the step grid", g.name);
            }
            changed += usize::from(g.value != chapter.given(&g.name).unwrap().value);
        }
        for c in &v.exercise.conditions {
            let a = answer(&v.solution, &c.answer);
            assert!(!a.is_empty(), "{}: {} missing", v.exercise.id, c.answer);
            for x in a {
                assert!(c.min.is_none_or(|m| x >= m) && c.max.is_none_or(|m| x <= m));
            }
        }
        assert!(v.solution.is_finite());
    }
    assert!(
        changed > 200,
        "only {changed} givens were drawn away from the chapter's"
    );
}

#[test]
fn drawn_answers_match_closed_forms() {
    let q = variants(
        2027,
        25,
        &[
            "6.1", "6.2", "6.3", "6.4", "6.8", "6.15", "6.16", "6.17", "6.19", "6.20",
        ],
        Lang::En,
    )
    .unwrap();
    for v in &q {
        let s = &v.solution;
        match v.exercise.id.as_str() {
            "6.1" => close(answer(s, "flux")[0], 4.0 * PI * num(v, "I"), "Φ = 4πI"),
            "6.2" | "6.16" => close(
                answer(s, "intensity")[0],
                num(v, "Phi") / (4.0 * PI),
                "I = Φ/4π",
            ),
            "6.3" => close(
                answer(s, "solid_angle")[0],
                2.0 * PI * (1.0 - num(v, "theta").to_radians().cos()),
                "ω = 2π(1 − cos θ)",
            ),
            "6.4" => close(answer(s, "speed")[0], num(v, "c") / num(v, "n"), "v = c/n"),
            "6.8" => {
                let (i1, i2, d) = (num(v, "I1"), num(v, "I2"), num(v, "D"));
                let x = d * i1.sqrt() / (i1.sqrt() + i2.sqrt());
                close(answer(s, "distance_1")[0], x, "x");
                close(answer(s, "distance_2")[0], d - x, "D − x");
                close(i1 / x.powi(2), i2 / (d - x).powi(2), "equal illuminance");
            }
            "6.15" => close(
                answer(s, "form_factor")[0],
                num(v, "dF") * num(v, "cells"),
                "F = Σ ΔF",
            ),
            "6.17" => {
                let (p, d) = (given(v, "Ps"), given(v, "d"));
                let t = -p[2] / d[2];
                close(answer(s, "t")[0], t, "t = −z_s/z_d");
                let point = answer(s, "point");
                for i in 0..3 {
                    close(point[i], p[i] + t * d[i], "P = P_s + t d");
                }
            }
            "6.19" => {
                let (p, d, p0, n) = (given(v, "Ps"), given(v, "d"), given(v, "P0"), given(v, "n"));
                let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
                let diff: Vec<f64> = p0.iter().zip(&p).map(|(a, b)| a - b).collect();
                close(
                    answer(s, "t")[0],
                    dot(&n, &diff) / dot(&n, &d),
                    "t = n·(P₀ − P_s)/(n·d)",
                );
            }
            "6.20" => {
                let (c, r, p, d) = (
                    given(v, "center"),
                    num(v, "radius"),
                    given(v, "Ps"),
                    given(v, "d"),
                );
                let f: Vec<f64> = p.iter().zip(&c).map(|(a, b)| a - b).collect();
                let a = d.iter().map(|x| x * x).sum::<f64>();
                let b = 2.0 * f.iter().zip(&d).map(|(x, y)| x * y).sum::<f64>();
                let cc = f.iter().map(|x| x * x).sum::<f64>() - r * r;
                let disc = (b * b - 4.0 * a * cc).sqrt();
                let (t1, t2) = ((-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a));
                let t = if t1 > 0.0 { t1 } else { t2 };
                assert!(
                    (answer(s, "t")[0] - t).abs() < 1e-9 * (1.0 + t),
                    "6.20 t {} against {t}",
                    answer(s, "t")[0]
                );
            }
            other => panic!("no closed form for {other}"),
        }
    }
}

#[test]
fn a_draw_that_never_meets_its_conditions_is_refused_by_name() {
    let mut e = builtin("6.8").unwrap();
    e.conditions.push(Condition {
        answer: "distance_1".into(),
        min: Some(1e9),
        max: None,
        meaning: luz::report::Texts {
            en: "the screen is far away".into(),
            pt: "o anteparo está longe".into(),
        },
    });
    let err = draw(&e, 1, 1, Lang::En).unwrap_err().to_string();
    assert!(
        err.contains("6.8") && err.contains("1000") && err.contains("far away"),
        "{err}"
    );
}

#[test]
fn stress_counts_every_refused_draw_and_gives_the_answers_ranges() {
    let s = stress(&builtin("6.17").unwrap(), 5, 100, Lang::En).unwrap();
    assert_eq!(s.variants, 100);
    assert!(s.redrawn > 0, "6.17's rays often miss the plane");
    assert_eq!(s.refusals.iter().map(|r| r.count).sum::<u32>(), s.redrawn);
    let t = s.answers.iter().find(|a| a.key == "t").unwrap();
    assert!(t.min > 0.0 && t.max >= t.min);
    // The chapter's exercise has no draw: every variant is the chapter's.
    let still = stress(&builtin("6.13").unwrap(), 5, 10, Lang::En).unwrap();
    assert_eq!(still.redrawn, 0);
    let a = still
        .answers
        .iter()
        .find(|a| a.key == "angles_not_coplanar")
        .unwrap();
    assert_eq!(a.min, 52.23875609296496); // the chapter's α
}

#[test]
fn tolerances_are_never_zero_and_follow_three_significant_figures() {
    for v in all(3, 5, Lang::En) {
        for a in &v.solution.answers {
            let Some(t) = a.tolerance else {
                assert!(
                    matches!(a.value, Value::Text(_)),
                    "{} {}",
                    v.exercise.id,
                    a.key
                );
                continue;
            };
            let m = a.value.magnitude();
            assert!(t > 0.0);
            if m > 0.0 {
                // Half a unit in the third significant figure: between 0.05 % and 0.5 % of m.
                assert!(
                    t >= 0.0005 * m * 0.999 && t <= 0.005 * m * 1.001,
                    "{} {t} {m}",
                    a.key
                );
            }
        }
    }
}

fn chapter(id: &str) -> (Solution, Vec<luz::solver::mistakes::Mistake>) {
    let e = builtin(id).unwrap();
    let s = solve(&e, Lang::En).unwrap();
    let m = mistakes(&e, &s, Lang::En);
    (s, m)
}

fn verdict(id: &str, key: &str, value: &str) -> Verdict {
    let (s, m) = chapter(id);
    check(&s, &m, key, value, Lang::En).unwrap()
}

fn mistake(id: &str, key: &str, value: f64) -> &'static str {
    match verdict(id, key, &format!("{value}")) {
        Verdict::Mistake { key, .. } => key,
        v => panic!("{id} {key}={value}: {v:?}"),
    }
}

#[test]
fn each_named_mistake_is_recognised_from_its_closed_form() {
    // 6.19: the chapter's t = n·(P_s − P₀)/(n·d) = −1 for Ps (−2, 1, 2), d (1, 0, −1).
    assert_eq!(mistake("6.19", "t", -1.0), "chapter_plane_sign");
    // 6.20: the chapter's near root with the eye inside: t = 2 − √(64 − 12)·… computed here.
    let (c, r, p, d) = ([2.0, 4.0, 1.0], 8.0, [2.0, 0.0, 5.0], [1.0, 0.0, -2.0]);
    let f: Vec<f64> = (0..3).map(|i| p[i] - c[i]).collect();
    let (a, b) = (5.0, 2.0 * (f[0] * d[0] + f[1] * d[1] + f[2] * d[2]));
    let cc = f.iter().map(|x| x * x).sum::<f64>() - r * r;
    let near = (-b - (b * b - 4.0 * a * cc).sqrt()) / (2.0 * a);
    let point: Vec<String> = (0..3).map(|i| format!("{}", p[i] + near * d[i])).collect();
    assert!(matches!(
        verdict("6.20", "hit_ahead", &point.join(",")),
        Verdict::Mistake {
            key: "chapter_sphere_near_root",
            ..
        }
    ));
    // 6.8: swapped sources put the screen 2 m from the first; the inverse distance, 4.8 m.
    assert_eq!(mistake("6.8", "distance_1", 2.0), "swapped_sources");
    assert_eq!(
        mistake("6.8", "distance_1", 6.0 * 100.0 / 125.0),
        "inverse_distance"
    );
    // 6.3: 90 read as radians in ω = 2π(1 − cos θ).
    assert_eq!(
        mistake("6.3", "solid_angle", 2.0 * PI * (1.0 - 90f64.cos())),
        "degrees_as_radians"
    );
    // 6.1, 6.4: the hemisphere's 2π; v = c·n.
    assert_eq!(mistake("6.1", "flux", 200.0 * PI), "hemisphere_solid_angle");
    assert_eq!(mistake("6.4", "speed", 4.5e8), "speed_times_index");
    // 6.11: N = (1, 1, 1)/√5 used as given: case 1 is I (N·L) with L = (F − P)/|F − P|.
    let n = 1.0 / 5f64.sqrt();
    let l = [2.0, 1.0, 3.0].map(|x| x / 14f64.sqrt());
    let case_1 = 100.0 * n * (l[0] + l[1] + l[2]);
    assert_eq!(mistake("6.11", "case_1", case_1), "unnormalised_normal");
    // 6.5: the emergence angle answered in radians.
    assert_eq!(
        mistake("6.5", "emergence_air", PI / 4.0),
        "answer_in_radians"
    );
}

#[test]
fn check_accepts_the_right_answers_within_their_tolerance() {
    assert!(matches!(
        verdict("6.19", "t", "1.004"),
        Verdict::Right { .. }
    ));
    assert_eq!(verdict("6.19", "t", "1.006"), Verdict::Wrong);
    assert!(matches!(
        verdict("6.19", "point", "(-1, 1, 1)"),
        Verdict::Right { .. }
    ));
    assert!(matches!(
        verdict("6.19", "meets", "Yes"),
        Verdict::Right { .. }
    ));
    assert!(matches!(
        verdict("6.8", "distance_1", "4"),
        Verdict::Right { .. }
    ));
    let (s, m) = chapter("6.8");
    // Portuguese writes the decimal comma; the minus may be typographic.
    assert!(matches!(
        check(&s, &m, "distance_2", "2,001", Lang::Pt).unwrap(),
        Verdict::Right { .. }
    ));
    let (s, m) = chapter("6.19");
    assert!(matches!(
        check(&s, &m, "t", "−1", Lang::En).unwrap(),
        Verdict::Mistake { .. }
    ));
    let e = check(&s, &m, "point", "1,2", Lang::En)
        .unwrap_err()
        .to_string();
    assert!(e.contains("point=1,2") && e.contains("3 numbers"), "{e}");
    let e = check(&s, &m, "q", "1", Lang::En).unwrap_err().to_string();
    assert!(e.contains("meets, t, point"), "{e}");
}

#[test]
fn moodle_xml_reads_back_and_matches_the_solutions() {
    for lang in [Lang::En, Lang::Pt] {
        let q = all(2027, 2, lang);
        let xml = moodle_xml(&q, lang);
        let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "quiz");
        let questions: Vec<_> = root
            .children()
            .filter(|n| n.has_tag_name("question"))
            .collect();
        let categories: Vec<String> = questions
            .iter()
            .filter(|n| n.attribute("type") == Some("category"))
            .map(|n| {
                n.descendants()
                    .find(|d| d.has_tag_name("text"))
                    .unwrap()
                    .text()
                    .unwrap()
                    .to_string()
            })
            .collect();
        let expected: Vec<String> = ids().iter().map(|i| format!("$course$/luz/{i}")).collect();
        assert_eq!(categories, expected);
        let real: Vec<_> = questions
            .iter()
            .filter(|n| n.attribute("type") != Some("category"))
            .collect();
        assert_eq!(real.len(), q.len());
        let seed_word = lang.pick("seed", "semente");
        for (node, v) in real.iter().zip(&q) {
            let text_of = |tag: &str| {
                node.children()
                    .find(|c| c.has_tag_name(tag))
                    .and_then(|c| c.children().find(|d| d.has_tag_name("text")))
                    .and_then(|t| t.text())
                    .unwrap_or_default()
                    .to_string()
            };
            let name = text_of("name");
            assert!(
                name.contains(&format!("{seed_word} 2027")) && name.starts_with(&v.exercise.id),
                "{name}"
            );
            let numbers: Vec<f64> = v
                .solution
                .answers
                .iter()
                .filter(|a| a.tolerance.is_some())
                .flat_map(|a| graded_numbers(&a.value).into_iter().map(|(_, x)| x))
                .collect();
            let near = |a: f64, b: f64| (a - b).abs() <= 1e-5 * b.abs().max(1e-3);
            match node.attribute("type") {
                Some("numerical") => {
                    assert_eq!(numbers.len(), 1, "{name}");
                    let answers: Vec<_> = node
                        .children()
                        .filter(|c| c.has_tag_name("answer"))
                        .collect();
                    assert_eq!(answers[0].attribute("fraction"), Some("100"));
                    let value: f64 = answers[0]
                        .children()
                        .find(|c| c.has_tag_name("text"))
                        .unwrap()
                        .text()
                        .unwrap()
                        .parse()
                        .unwrap();
                    assert!(near(value, numbers[0]), "{name}: {value} vs {}", numbers[0]);
                    for a in &answers {
                        let tol: f64 = a
                            .children()
                            .find(|c| c.has_tag_name("tolerance"))
                            .unwrap()
                            .text()
                            .unwrap()
                            .parse()
                            .unwrap();
                        assert!(tol > 0.0);
                    }
                    for wrong in &answers[1..] {
                        assert_eq!(wrong.attribute("fraction"), Some("0"));
                        let fb = wrong
                            .descendants()
                            .filter_map(|d| d.text())
                            .collect::<String>();
                        assert!(fb.contains(lang.pick("Mistake:", "Erro:")), "{fb}");
                    }
                }
                Some("cloze") => {
                    let text = text_of("questiontext");
                    let fields: Vec<&str> = text.split("{1:NUMERICAL:=").skip(1).collect();
                    assert_eq!(fields.len(), numbers.len(), "{name}");
                    for (f, x) in fields.iter().zip(&numbers) {
                        let (value, rest) = f.split_once(':').unwrap();
                        let value: f64 = value.parse().unwrap();
                        let tol: f64 = rest.split_once('#').unwrap().0.parse().unwrap();
                        assert!(near(value, *x) && tol > 0.0, "{name}: {value} vs {x}");
                    }
                }
                other => panic!("{name}: question type {other:?}"),
            }
            assert!(!text_of("generalfeedback").is_empty());
        }
    }
}

#[test]
fn gift_escapes_every_special_character() {
    assert_eq!(gift_escape(r"a\b~c=d#e{f}g:h"), r"a\\b\~c\=d\#e\{f\}g\:h");
    assert_eq!(gift_escape("one\ntwo"), r"one\ntwo");
    let g = gift(&variants(1, 1, &["6.19"], Lang::En).unwrap(), Lang::En);
    // Every question opens with a title, a numeric answer block and the general feedback.
    let blocks: Vec<&str> = g.split("\n\n").filter(|b| b.starts_with("::")).collect();
    assert_eq!(blocks.len(), 4, "t and P's three components");
    for b in blocks {
        assert!(
            b.contains("::[html]")
                && b.contains("{#\n=%100%")
                && b.contains("\n####")
                && b.ends_with("\n}"),
            "{b}"
        );
        // Outside the answer syntax, no '=' is left unescaped.
        let stem = b.split_once("{#").unwrap().0;
        assert!(!stem.replace("\\=", "").contains('='), "{stem}");
    }
}

#[test]
fn portuguese_quizzes_have_no_english_words_and_use_the_decimal_comma() {
    let q = all(5, 1, Lang::Pt);
    let key = sheet::markdown(&q, Sheet::Key, Lang::Pt);
    assert!(
        key.contains(" ± 0,005") || key.contains("(± 0,005)"),
        "the decimal comma"
    );
    for text in [
        key,
        sheet::latex(&q, Sheet::Exam, Lang::Pt),
        moodle_xml(&q, Lang::Pt),
        gift(&q, Lang::Pt),
    ] {
        for english in [
            " seed",
            "Variant ",
            "Right.",
            "Mistake:",
            "Question ",
            "Answer key",
            "three significant",
            "(in ",
        ] {
            assert!(!text.contains(english), "{english:?} in a Portuguese quiz");
        }
    }
}
