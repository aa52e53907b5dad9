//! GIFT, Moodle's plain-text question format: a `$CATEGORY` per exercise, and a numerical
//! question per graded number (GIFT has no cloze: an exercise with several numbers gives one
//! question per number, each with the statement, titled with its part). The right answer is
//! `=value:tolerance`, each known mistake `=%0%value:tolerance#feedback`, the worked solution
//! the general feedback (`####`); every text is escaped (`\` before `~ = # { } :` and `\`,
//! newlines as `\n`), in HTML (`[html]`).
//!
//! ```
//! use luz::quiz::{variants, gift::gift};
//! use luz::report::Lang;
//! let g = gift(&variants(2027, 1, &["6.8"], Lang::En)?, Lang::En);
//! assert!(g.contains("$CATEGORY: $course$/luz/6.8"));
//! assert!(g.contains("{#\n=%100%4") || g.contains("{#\n=%100%")); // the right answer first
//! # Ok::<(), luz::Error>(())
//! ```

use super::Variant;
use super::moodle::{graded, solution_html, statement_html, xml_escape};
use super::plain_number;
use crate::report::Lang;

/// `text` escaped for GIFT: a backslash before `\ ~ = # { } :`, and newlines as `\n`.
///
/// ```
/// assert_eq!(luz::quiz::gift::gift_escape("a = b: {c}"), r"a \= b\: \{c\}");
/// ```
#[must_use]
pub fn gift_escape(text: &str) -> String {
    crate::report::render::escape_bytes(text, |b| match b {
        b'\\' => Some("\\\\"),
        b'~' => Some("\\~"),
        b'=' => Some("\\="),
        b'#' => Some("\\#"),
        b'{' => Some("\\{"),
        b'}' => Some("\\}"),
        b':' => Some("\\:"),
        b'\n' => Some("\\n"),
        b'\r' => Some(""),
        _ => None,
    })
}

/// The variants as GIFT, a category per exercise in the order they come.
#[must_use]
pub fn gift(variants: &[Variant], lang: Lang) -> String {
    let mut out = format!("// {}\n\n", super::header(variants, lang));
    let questions = super::in_parallel(variants, |v| questions(v, lang));
    let mut category = "";
    for (v, q) in variants.iter().zip(questions) {
        if v.exercise.id != category {
            category = &v.exercise.id;
            out += &format!("$CATEGORY: $course$/luz/{category}\n\n");
        }
        out += &q;
    }
    out
}

/// One variant's questions: one per graded number.
fn questions(v: &Variant, lang: Lang) -> String {
    let mut out = String::new();
    let parts = graded(&v.solution, &v.mistakes);
    let statement = statement_html(v, lang);
    let feedback = gift_escape(&solution_html(&v.solution, lang));
    let name = |part| gift_escape(&super::moodle::question_name(v, lang, part));
    if parts.is_empty() {
        return format!(
            "::{}::[html]{}{{\n####{feedback}\n}}\n\n",
            name(None),
            gift_escape(&statement)
        );
    }
    let n = parts.len();
    for (i, g) in parts.iter().enumerate() {
        let unit = if g.unit.is_empty() {
            String::new()
        } else {
            format!(" ({} {})", lang.pick("in", "em"), g.unit)
        };
        let prompt = format!(
            "{statement}<p>{}{}:</p>",
            xml_escape(&g.prompt),
            xml_escape(&unit)
        );
        out += &format!(
            "::{}::[html]{}{{#\n=%100%{}:{}#{}\n",
            name((n > 1).then_some((i + 1, n))),
            gift_escape(&prompt),
            plain_number(g.value),
            plain_number(g.tolerance),
            gift_escape(lang.pick("Right.", "Correto."))
        );
        for (w, d) in &g.wrong {
            out += &format!(
                "=%0%{}:{}#{}\n",
                plain_number(*w),
                plain_number(g.tolerance),
                gift_escape(&format!("{} {d}.", lang.pick("Mistake:", "Erro:")))
            );
        }
        out += &format!("####{feedback}\n}}\n\n");
    }
    out
}
