//! The report layer as a reader meets it: Portuguese that is Portuguese throughout, numbers
//! without e-notation, and points, vectors and matrices printed as such in every format.

use luz::report::render::{Format, render};
use luz::report::{Lang, Solution, Value};
use luz::solver::{answer_key, builtin, calc::calc, solve};
use std::collections::BTreeSet;

const FORMATS: [Format; 4] = [Format::Text, Format::Markdown, Format::Latex, Format::Json];

/// The key with the statements left out: they quote the chapter, which writes `1.5`.
fn key_without_statements(lang: Lang) -> Vec<Solution> {
    let mut key = answer_key(lang).unwrap();
    for s in &mut key {
        s.statement.clear();
    }
    key
}

/// The words a reader sees in `text`, as tokens of letters, digits and `_` — so `f_at` and
/// `n_glass` stay whole, in TeX too (`n_{glass}`); TeX's own commands (`\frac`) are not words.
fn tokens(text: &str) -> BTreeSet<String> {
    let mut plain = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\\' && chars.peek() == Some(&'_') {
            // LaTeX's escaped underscore: part of the word.
        } else if c == '\\' {
            while chars.peek().is_some_and(|n| n.is_ascii_alphabetic()) {
                chars.next();
            }
            plain.push(' ');
        } else if c == '_' && chars.peek() == Some(&'{') {
            chars.next();
            plain.push('_');
        } else {
            plain.push(c);
        }
    }
    plain
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty())
        .map(str::to_string)
        .collect()
}

/// The strings of a JSON document, joined.
fn json_strings(v: &serde_json::Value, out: &mut String) {
    match v {
        serde_json::Value::String(s) => {
            out.push_str(s);
            out.push('\n');
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| json_strings(x, out)),
        // An answer's "key" is an identifier, the same in every language, not text to read.
        serde_json::Value::Object(o) => o
            .iter()
            .filter(|(k, _)| k.as_str() != "key")
            .for_each(|(_, x)| json_strings(x, out)),
        _ => {}
    }
}

/// What a reader reads in one format: for JSON, the strings (its numbers are JSON numbers)
/// but the answers' stable keys.
fn readable(key: &[Solution], format: Format, lang: Lang) -> String {
    let out = render(key, format, lang, false).unwrap();
    if format == Format::Json {
        let mut s = String::new();
        json_strings(&serde_json::from_str(&out).unwrap(), &mut s);
        s
    } else {
        out
    }
}

/// References to numbered things (Exercício 6.11, Eq. 6.3, §6.5, Figura 16.12) and ids.
fn strip_references(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let words: Vec<&str> = text.split_whitespace().collect();
    for (i, w) in words.iter().enumerate() {
        let prev = if i > 0 { words[i - 1] } else { "" };
        let reference = [
            "Exercício",
            "Exercícios",
            "Exercise",
            "Eq.",
            "Eqs.",
            "Fig.",
            "Figs.",
            "Figura",
            "Observação",
            "seção",
            "exercício",
        ]
        .iter()
        .any(|r| prev.ends_with(r))
            || w.starts_with("§")
            || w.starts_with("6.")
                && w[2..].chars().take_while(char::is_ascii_digit).count() > 0
                && !w[2..].starts_with('0');
        if !reference {
            out.push_str(w);
        }
        out.push(' ');
    }
    out
}

#[test]
fn portuguese_numbers_use_the_decimal_comma_everywhere() {
    let key = key_without_statements(Lang::Pt);
    for format in FORMATS {
        let text = strip_references(&readable(&key, format, Lang::Pt));
        let chars: Vec<char> = text.chars().collect();
        let bad: Vec<String> = (1..chars.len().saturating_sub(1))
            .filter(|&i| {
                chars[i] == '.' && chars[i - 1].is_ascii_digit() && chars[i + 1].is_ascii_digit()
            })
            .map(|i| {
                chars[i.saturating_sub(20)..(i + 20).min(chars.len())]
                    .iter()
                    .collect()
            })
            .collect();
        assert!(bad.is_empty(), "{format:?}: decimal points in {bad:#?}");
        // A decimal comma followed by ", " reads as two numbers: lists use "; ".
        let ambiguous: Vec<&str> = text
            .match_indices(", ")
            .filter(|(i, _)| {
                let before = &text[..*i];
                let num: String = before
                    .chars()
                    .rev()
                    .take_while(|c| c.is_ascii_digit() || *c == ',')
                    .collect();
                num.contains(',') && num.len() > 2
            })
            .map(|(i, _)| &text[i.saturating_sub(25)..(i + 10).min(text.len())])
            .collect();
        assert!(ambiguous.is_empty(), "{format:?}: {ambiguous:#?}");
        // …and a number with a decimal comma after ", " reads as two: "(0, 0,5)".
        let chars: Vec<char> = text.chars().collect();
        let split: Vec<String> = (3..chars.len().saturating_sub(2))
            .filter(|&i| {
                chars[i - 2] == ','
                    && chars[i - 1] == ' '
                    && chars[i].is_ascii_digit()
                    && chars[i + 1] == ','
                    && chars[i + 2].is_ascii_digit()
            })
            .map(|i| chars[i - 10..(i + 10).min(chars.len())].iter().collect())
            .collect();
        assert!(split.is_empty(), "{format:?}: {split:#?}");
    }
}

#[test]
fn no_e_notation_in_either_language() {
    for lang in [Lang::En, Lang::Pt] {
        let key = key_without_statements(lang);
        for format in FORMATS {
            let text = readable(&key, format, lang);
            let chars: Vec<char> = text.chars().collect();
            let bad = (1..chars.len().saturating_sub(1)).find(|&i| {
                (chars[i] == 'e' || chars[i] == 'E')
                    && chars[i - 1].is_ascii_digit()
                    && (chars[i + 1].is_ascii_digit() || chars[i + 1] == '-')
            });
            assert!(
                bad.is_none(),
                "{lang:?} {format:?}: {}",
                chars[bad.unwrap() - 10..bad.unwrap() + 10]
                    .iter()
                    .collect::<String>()
            );
        }
    }
    // Large numbers print as powers of ten.
    let s = solve(&builtin("6.4").unwrap(), Lang::Pt).unwrap();
    let text = render(&[s], Format::Text, Lang::Pt, false).unwrap();
    assert!(text.contains("v = 2 × 10⁸ m/s"), "{text}");
    let s = solve(&builtin("6.4").unwrap(), Lang::En).unwrap();
    let tex = render(&[s], Format::Latex, Lang::En, false).unwrap();
    assert!(
        tex.contains(r"2 \ensuremath{\times} 10\ensuremath{^{8}}"),
        "{tex}"
    );
}

/// English words of luz's own that must not appear in Portuguese output.
const ENGLISH: &[&str] = &[
    "the",
    "of",
    "and",
    "is",
    "to",
    "with",
    "from",
    "for",
    "at",
    "by",
    "on",
    "in",
    "it",
    "its",
    "ray",
    "rays",
    "light",
    "hit",
    "miss",
    "yes",
    "assumed",
    "Observation",
    "Exercise",
    "Givens",
    "Steps",
    "Answers",
    "Assumptions",
    "step",
    "cells",
    "covered",
    "skew",
    "rows",
    "columns",
    "polished",
    "rough",
    "diffuse",
    "specular",
    "ambient",
    "normalise",
    "shadow",
    "weights",
    "reflected",
    "refracted",
    "colour",
    "depth",
    "inside",
    "reflection",
    "none",
    "every",
    "angle",
    "centre",
    "corner",
    "case",
    "sum",
    "check",
    "roots",
    "behind",
    "ahead",
    "meets",
    "unit",
    "vector",
    "halfway",
    "model",
    "operations",
    "reason",
    "relation",
    "point",
    "points",
    "statement",
    "inconsistent",
    "assumption",
    "which",
    "where",
    "when",
    "then",
    "not",
    "or",
    "an",
    "be",
    "are",
    "top",
    "side",
    "bottom",
    "glass",
    "air",
    "medium",
    "out",
    "internal",
    "critical",
    "emergence",
    "exact",
    "quotient",
    "intended",
    "answer",
    "key",
    "Chapter",
    "Illumination",
    "plane",
    "sphere",
    "triangle",
];

/// The names a user types (`--set NAME=VALUE`): the givens and their word values.
fn identifiers(key: &[Solution]) -> BTreeSet<String> {
    let mut ids = BTreeSet::new();
    for s in key {
        for g in &s.givens {
            ids.insert(g.name.clone());
            if let Value::Text(t) = &g.value {
                ids.extend(tokens(t));
            }
        }
    }
    ids
}

#[test]
fn portuguese_output_has_no_english_words_of_its_own() {
    let key = key_without_statements(Lang::Pt);
    let ids = identifiers(&key);
    for format in FORMATS {
        let text = readable(&key, format, Lang::Pt).replace("-{}-", "--");
        // What commands the reader may paste say stays as typed.
        let text: String = text
            .split("--set ")
            .enumerate()
            .map(|(i, part)| {
                if i == 0 {
                    part.to_string()
                } else {
                    part.split_once([')', '`', '}', '\n'])
                        .map_or(String::new(), |(_, rest)| rest.to_string())
                }
            })
            .collect();
        // Words in quotation marks are the values a user types ("bottom" or "side").
        let text: String = text
            .split('"')
            .enumerate()
            .filter(|(i, _)| i % 2 == 0)
            .map(|(_, p)| p)
            .collect::<Vec<_>>()
            .join(" ");
        let found: Vec<String> = tokens(&text)
            .into_iter()
            .filter(|w| ENGLISH.contains(&w.as_str()) && !ids.contains(w))
            .collect();
        assert!(found.is_empty(), "{format:?}: English words {found:?}");
    }
}

#[test]
fn the_tracer_explains_in_portuguese() {
    let spec = luz::trace::scene::SceneSpec::from_json(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/exercises/scenes/glass-cube.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let s = spec
        .build()
        .unwrap()
        .explain(256, 256, None, Lang::Pt)
        .unwrap();
    let text = render(&[s], Format::Text, Lang::Pt, false).unwrap();
    let found: Vec<String> = tokens(&text)
        .into_iter()
        .filter(|w| ENGLISH.contains(&w.as_str()) && w != "glass")
        .collect();
    assert!(found.is_empty(), "English in --explain: {found:?}\n{text}");
    assert!(text.contains("atinge o triângulo"), "{text}");
}

fn answer<'a>(s: &'a Solution, name: &str) -> &'a Value {
    &s.answers.iter().find(|a| a.name == name).unwrap().value
}

#[test]
fn points_vectors_and_matrices_keep_their_shape() {
    // 6.22: the composite matrix is a 4 × 4 matrix in the JSON, rows on lines of their own in
    // text, a bmatrix in LaTeX and Markdown.
    let s = solve(&builtin("6.22").unwrap(), Lang::En).unwrap();
    let Value::Matrix(m) = answer(&s, "M") else {
        panic!("{:?}", answer(&s, "M"))
    };
    assert_eq!((m.len(), m[0].len()), (4, 4));
    let json: serde_json::Value = serde_json::from_str(
        &render(std::slice::from_ref(&s), Format::Json, Lang::En, false).unwrap(),
    )
    .unwrap();
    let rows = json["answers"][1]["value"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    assert_eq!(rows[3].as_array().unwrap().len(), 4);
    let text = render(std::slice::from_ref(&s), Format::Text, Lang::En, false).unwrap();
    let matrix_lines = text
        .lines()
        .filter(|l| l.contains("[ ") && l.ends_with(" ]"))
        .count();
    assert_eq!(matrix_lines, 8, "two matrices of four rows:\n{text}");
    for f in [Format::Latex, Format::Markdown] {
        let out = render(std::slice::from_ref(&s), f, Lang::En, false).unwrap();
        assert_eq!(out.matches(r"\begin{bmatrix}").count(), 2, "{f:?}");
    }
    // 6.20: the two points of the line, one per line, labelled.
    let s = solve(&builtin("6.20").unwrap(), Lang::Pt).unwrap();
    let points = s
        .steps
        .iter()
        .find_map(|st| match &st.value {
            Value::Points(p) if p[0].label == "P₁" => Some(p.clone()),
            _ => None,
        })
        .unwrap();
    assert_eq!(points.len(), 2);
    assert_eq!(points[1].value.len(), 3);
    let text = render(std::slice::from_ref(&s), Format::Text, Lang::Pt, false).unwrap();
    assert!(
        text.contains("= P₁ = (0,606674; 0; 7,78665)\n         P₂ = (6,59333; 0; -4,18665)"),
        "{text}"
    );
    // f is a vector of its own, apart from a, b, c.
    assert!(
        text.contains("= f = (0; -4; 4)\n         a = 5\n"),
        "{text}"
    );
    // 6.14: the two reflection vectors, and the operation counts by model.
    let s = solve(&builtin("6.14").unwrap(), Lang::En).unwrap();
    let labels: Vec<String> = s
        .steps
        .iter()
        .filter_map(|st| match &st.value {
            Value::Points(p) => Some(p.iter().map(|l| l.label.clone()).collect::<Vec<_>>()),
            _ => None,
        })
        .flatten()
        .collect();
    assert!(labels.contains(&"R₁".to_string()) && labels.contains(&"R₂".to_string()));
    assert!(labels.iter().any(|l| l.starts_with("Blinn")));
    // calc phong: the unit vectors N̂, L̂, V̂ as three labelled vectors.
    let s = calc(
        "phong",
        &[
            "N=0,0,1", "L=1,1,1", "V=0,1,1", "kd=0.6", "ks=0.3", "n=10", "I=1",
        ],
        Lang::En,
    )
    .unwrap();
    let Value::Points(p) = &s.steps[0].value else {
        panic!("{:?}", s.steps[0].value)
    };
    assert_eq!(p.len(), 3);
    assert_eq!(p[1].label, "L̂");
    // 6.10's answer names R once.
    let s = solve(&builtin("6.10").unwrap(), Lang::En).unwrap();
    let text = render(&[s], Format::Text, Lang::En, false).unwrap();
    assert!(text.contains("  R = 2N(N·L) − L\n"), "{text}");
}

#[test]
fn an_assumption_is_stated_once_and_the_givens_are_a_list() {
    for id in ["6.5", "6.11", "6.22"] {
        let s = solve(&builtin(id).unwrap(), Lang::En).unwrap();
        assert!(!s.assumptions.is_empty(), "{id}");
        let text = render(std::slice::from_ref(&s), Format::Text, Lang::En, false).unwrap();
        for a in &s.assumptions {
            assert_eq!(text.matches(a.as_str()).count(), 1, "{id}: {a}");
        }
        let givens = text
            .split("Givens\n")
            .nth(1)
            .unwrap()
            .split("\n\n")
            .next()
            .unwrap();
        assert_eq!(givens.lines().count(), s.givens.len(), "{id}:\n{givens}");
        assert!(givens.lines().all(|l| l.starts_with("  - ")));
    }
}
