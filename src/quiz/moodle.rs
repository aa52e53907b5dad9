//! Moodle XML (the format of Moodle's question bank import): one category per exercise
//! (`$course$/luz/6.8`), one question per variant, named with the seed and the variant. An
//! exercise with one graded number is a `numerical` question; one with several (the parts of
//! an answer, the components of a point) is a `cloze` question with one NUMERICAL field per
//! number. Each number's tolerance is the answer's ([`crate::report::solution::answer_tolerance`]:
//! half a unit in the third significant figure, never 0); the known mistakes
//! ([`crate::solver::mistakes`]) are 0 % answers whose feedback names the mistake; the worked
//! solution is the general feedback. Numbers use the decimal point and no exponent in every
//! language (Moodle reads them so); the texts are in the quiz's language, their HTML in CDATA
//! sections as Moodle's own export writes it.
//!
//! ```
//! use luz::quiz::{variants, moodle::moodle_xml};
//! use luz::report::Lang;
//! let xml = moodle_xml(&variants(2027, 1, &["6.1"], Lang::En)?, Lang::En);
//! assert!(xml.starts_with("<?xml"));
//! assert!(xml.contains("<question type=\"numerical\">"));
//! assert!(xml.contains("<tolerance>")); // and never a tolerance of 0
//! assert!(!xml.contains("<tolerance>0</tolerance>"));
//! # Ok::<(), luz::Error>(())
//! ```

use super::{Variant, graded_numbers, plain_number};
use crate::report::{Lang, Solution, Value};
use crate::solver::mistakes::Mistake;

pub use crate::report::render::xml_escape;

/// HTML as the content of a Moodle `<text>` element: a CDATA section (as Moodle's own export
/// writes it), with any `]]>` in it split across two sections.
///
/// ```
/// use luz::quiz::moodle::cdata;
/// assert_eq!(cdata("<p>a</p>"), "<![CDATA[<p>a</p>]]>");
/// assert_eq!(cdata("x]]>y"), "<![CDATA[x]]]]><![CDATA[>y]]>");
/// ```
#[must_use]
pub fn cdata(html: &str) -> String {
    format!("<![CDATA[{}]]>", html.replace("]]>", "]]]]><![CDATA[>"))
}

/// One number a question grades.
pub(crate) struct Graded {
    /// Its prompt: the answer's name, with the component where it has several.
    pub(crate) prompt: String,
    pub(crate) value: f64,
    pub(crate) tolerance: f64,
    pub(crate) unit: String,
    /// The wrong values the known mistakes give for it, with their descriptions.
    pub(crate) wrong: Vec<(f64, String)>,
}

/// Every number the solution's answers hold, with its tolerance and the known mistakes that
/// give another value for it.
pub(crate) fn graded(s: &Solution, mistakes: &[Mistake]) -> Vec<Graded> {
    let mut out = Vec::new();
    for a in &s.answers {
        let Some(tolerance) = a.tolerance else {
            continue;
        };
        let parts = graded_numbers(&a.value);
        for (i, (label, value)) in parts.iter().enumerate() {
            let prompt = if label.is_empty() {
                a.name.clone()
            } else {
                format!("{}, {label}", a.name)
            };
            let mut wrong: Vec<(f64, String)> = Vec::new();
            for m in mistakes.iter().filter(|m| m.answer == a.key) {
                let Some(&(_, w)) = graded_numbers(&m.value).get(i) else {
                    continue;
                };
                let distinct = (w - value).abs() > tolerance
                    && wrong.iter().all(|(x, _)| (x - w).abs() > tolerance);
                if distinct && w.is_finite() {
                    wrong.push((w, m.description.clone()));
                }
            }
            out.push(Graded {
                prompt,
                value: *value,
                tolerance,
                unit: a.unit.clone(),
                wrong,
            });
        }
    }
    out
}

/// The worked solution as HTML: the assumptions, the steps (text, formula, numbers, value)
/// and the answers.
pub(crate) fn solution_html(s: &Solution, lang: Lang) -> String {
    let mut out = String::new();
    if !s.assumptions.is_empty() {
        out += &format!("<p>{}</p><ul>", lang.pick("Assumptions", "Suposições"));
        for a in &s.assumptions {
            out += &format!("<li>{}</li>", xml_escape(a));
        }
        out += "</ul>";
    }
    out += "<ol>";
    for st in &s.steps {
        out += &format!("<li>{}", xml_escape(&st.text));
        if !st.formula.is_empty() {
            out += &format!("<br>{}", xml_escape(&st.formula));
        }
        if !st.substituted.is_empty() {
            out += &format!("<br>= {}", xml_escape(&st.substituted));
        }
        let v = crate::report::render::with_unit(st.value.inline(lang), &st.value, &st.unit);
        if !v.is_empty() && !matches!(st.value, Value::None) {
            out += &format!("<br>= <b>{}</b>", xml_escape(&v));
        }
        out += "</li>";
    }
    out += &format!("</ol><p>{}</p><ul>", lang.pick("Answers", "Respostas"));
    for a in &s.answers {
        let v = crate::report::render::with_unit(a.value.inline(lang), &a.value, &a.unit);
        out += &format!("<li>{} = {}</li>", xml_escape(&a.name), xml_escape(&v));
    }
    out + "</ul>"
}

/// The statement and the seed line, as HTML.
pub(crate) fn statement_html(v: &Variant, lang: Lang) -> String {
    format!(
        "<p>{}</p><p><small>luz — {} {}, {} {} ({} {})</small></p>",
        xml_escape(&v.solution.statement),
        lang.pick("seed", "semente"),
        v.seed,
        lang.pick("variant", "variante"),
        v.number,
        lang.pick("exercise", "exercício"),
        v.exercise.id
    )
}

/// A cloze field's text with the characters that end or split a field escaped (`}`, `#`,
/// `~`, `/`, `"`, `\`), as Moodle's multianswer question reads them.
#[must_use]
pub fn cloze_escape(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        if matches!(c, '}' | '#' | '~' | '/' | '"' | '\\' | '{') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

fn unit_suffix(unit: &str, lang: Lang) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" ({} {unit})", lang.pick("in", "em"))
    }
}

fn right(lang: Lang) -> &'static str {
    lang.pick("Right.", "Correto.")
}

fn mistake_feedback(description: &str, lang: Lang) -> String {
    format!("{} {description}.", lang.pick("Mistake:", "Erro:"))
}

/// A question's name: the exercise, its title, the seed and the variant, and which part `i/n`
/// of the answer it asks for where a format splits an answer (GIFT).
pub(super) fn question_name(v: &Variant, lang: Lang, part: Option<(usize, usize)>) -> String {
    let p = part.map_or(String::new(), |(i, n)| {
        format!("; {} {i}/{n}", lang.pick("part", "parte"))
    });
    format!(
        "{} — {} ({} {}, {} {}{p})",
        v.exercise.id,
        v.exercise.title.get(lang),
        lang.pick("seed", "semente"),
        v.seed,
        lang.pick("variant", "variante"),
        v.number
    )
}

fn numerical(v: &Variant, g: &Graded, lang: Lang) -> String {
    let mut q = format!(
        "  <question type=\"numerical\">\n    <name><text>{}</text></name>\n    <questiontext format=\"html\"><text>{}</text></questiontext>\n    <generalfeedback format=\"html\"><text>{}</text></generalfeedback>\n    <defaultgrade>1</defaultgrade>\n    <penalty>0.3333333</penalty>\n    <hidden>0</hidden>\n",
        xml_escape(&question_name(v, lang, None)),
        cdata(&format!(
            "{}<p>{}{}:</p>",
            statement_html(v, lang),
            xml_escape(&g.prompt),
            xml_escape(&unit_suffix(&g.unit, lang))
        )),
        cdata(&solution_html(&v.solution, lang)),
    );
    let answer = |fraction: u32, x: f64, feedback: &str| {
        format!(
            "    <answer fraction=\"{fraction}\" format=\"moodle_auto_format\">\n      <text>{}</text>\n      <tolerance>{}</tolerance>\n      <feedback format=\"html\"><text>{}</text></feedback>\n    </answer>\n",
            plain_number(x),
            plain_number(g.tolerance),
            xml_escape(feedback)
        )
    };
    q += &answer(100, g.value, right(lang));
    for (w, d) in &g.wrong {
        q += &answer(0, *w, &mistake_feedback(d, lang));
    }
    if g.unit.is_empty() {
        q += "    <unitgradingtype>0</unitgradingtype>\n    <unitpenalty>0</unitpenalty>\n    <showunits>3</showunits>\n    <unitsleft>0</unitsleft>\n";
    } else {
        // The unit may be typed after the number or left out (UNITINPUT, UNITOPTIONAL).
        q += &format!(
            "    <units>\n      <unit>\n        <multiplier>1</multiplier>\n        <unit_name>{}</unit_name>\n      </unit>\n    </units>\n    <unitgradingtype>0</unitgradingtype>\n    <unitpenalty>0.1</unitpenalty>\n    <showunits>0</showunits>\n    <unitsleft>0</unitsleft>\n",
            xml_escape(&g.unit)
        );
    }
    q + "  </question>\n"
}

fn cloze(v: &Variant, parts: &[Graded], lang: Lang) -> String {
    let mut text = statement_html(v, lang);
    text += "<ul>";
    for g in parts {
        let mut field = format!(
            "{{1:NUMERICAL:={}:{}#{}",
            plain_number(g.value),
            plain_number(g.tolerance),
            cloze_escape(&xml_escape(right(lang)))
        );
        for (w, d) in &g.wrong {
            field += &format!(
                "~%0%{}:{}#{}",
                plain_number(*w),
                plain_number(g.tolerance),
                cloze_escape(&xml_escape(&mistake_feedback(d, lang)))
            );
        }
        field += "}";
        text += &format!(
            "<li>{}{}: {field}</li>",
            xml_escape(&g.prompt),
            xml_escape(&unit_suffix(&g.unit, lang))
        );
    }
    text += "</ul>";
    format!(
        "  <question type=\"cloze\">\n    <name><text>{}</text></name>\n    <questiontext format=\"html\"><text>{}</text></questiontext>\n    <generalfeedback format=\"html\"><text>{}</text></generalfeedback>\n    <penalty>0.3333333</penalty>\n    <hidden>0</hidden>\n  </question>\n",
        xml_escape(&question_name(v, lang, None)),
        cdata(&text),
        cdata(&solution_html(&v.solution, lang)),
    )
}

/// An exercise with no number to grade (none of the chapter's): an essay question, with the
/// worked solution as the grader's information.
fn essay(v: &Variant, lang: Lang) -> String {
    format!(
        "  <question type=\"essay\">\n    <name><text>{}</text></name>\n    <questiontext format=\"html\"><text>{}</text></questiontext>\n    <generalfeedback format=\"html\"><text>{}</text></generalfeedback>\n    <defaultgrade>1</defaultgrade>\n    <penalty>0</penalty>\n    <hidden>0</hidden>\n    <responseformat>editor</responseformat>\n    <responsefieldlines>10</responsefieldlines>\n    <graderinfo format=\"html\"><text>{}</text></graderinfo>\n  </question>\n",
        xml_escape(&question_name(v, lang, None)),
        cdata(&statement_html(v, lang)),
        cdata(&solution_html(&v.solution, lang)),
        cdata(&solution_html(&v.solution, lang)),
    )
}

/// The variants as one Moodle XML quiz, a category per exercise in the order they come.
#[must_use]
pub fn moodle_xml(variants: &[Variant], lang: Lang) -> String {
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- {} -->\n<quiz>\n",
        xml_escape(&super::header(variants, lang)).replace("--", "- -")
    );
    let questions = super::in_parallel(variants, |v| {
        let parts = graded(&v.solution, &v.mistakes);
        match parts.as_slice() {
            [] => essay(v, lang),
            [one] => numerical(v, one, lang),
            _ => cloze(v, &parts, lang),
        }
    });
    let mut category = "";
    for (v, q) in variants.iter().zip(questions) {
        if v.exercise.id != category {
            category = &v.exercise.id;
            out += &format!(
                "  <question type=\"category\">\n    <category><text>$course$/luz/{}</text></category>\n  </question>\n",
                xml_escape(category)
            );
        }
        out += &q;
    }
    out + "</quiz>\n"
}
