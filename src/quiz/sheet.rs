//! The exam sheet and its matching key, in Markdown or LaTeX: one section per student variant
//! (each variant's exercises in the order asked, a new page per variant in LaTeX), the seed
//! and the variant number on every section, and for the key each answer with its tolerance,
//! or the whole worked solution.
//!
//! ```
//! use luz::quiz::{variants, sheet::{markdown, Sheet}};
//! use luz::report::Lang;
//! let q = variants(2027, 2, &["6.8"], Lang::En)?;
//! let exam = markdown(&q, Sheet::Exam, Lang::En);
//! let key = markdown(&q, Sheet::Key, Lang::En);
//! assert!(exam.contains("## Variant 2 (seed 2027)") && key.contains("## Variant 2 (seed 2027)"));
//! assert!(key.contains("distance from source 1 = ") && !exam.contains("distance from source 1 = "));
//! # Ok::<(), luz::Error>(())
//! ```

use super::Variant;
use crate::report::Lang;
use crate::report::render::{
    latex_escape, latex_preamble, latex_solution, latex_text, latex_value, markdown as md_solution,
    md_text, with_unit,
};

/// What the sheet holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sheet {
    /// The statements only: what the students get.
    Exam,
    /// The statements and the answers with their tolerances.
    Key,
    /// The statements and the worked solutions.
    Solutions,
}

/// The variants grouped by number (1, 2, …), each group in the order given.
fn by_number(variants: &[Variant]) -> Vec<(u32, Vec<&Variant>)> {
    let mut numbers: Vec<u32> = variants.iter().map(|v| v.number).collect();
    numbers.sort_unstable();
    numbers.dedup();
    numbers
        .into_iter()
        .map(|n| (n, variants.iter().filter(|v| v.number == n).collect()))
        .collect()
}

fn title(variants: &[Variant], sheet: Sheet, lang: Lang) -> String {
    let seed = variants.first().map_or(0, |v| v.seed);
    let what = match sheet {
        Sheet::Exam => lang.pick("Exam", "Prova"),
        Sheet::Key => lang.pick("Answer key", "Gabarito"),
        Sheet::Solutions => lang.pick("Worked solutions", "Soluções comentadas"),
    };
    format!(
        "{what} — {} {seed}",
        lang.pick(
            "Chapter 6, Illumination — seed",
            "Capítulo 6, Iluminação — semente"
        )
    )
}

fn variant_heading(seed: u64, number: u32, lang: Lang) -> String {
    format!(
        "{} {number} ({} {seed})",
        lang.pick("Variant", "Variante"),
        lang.pick("seed", "semente")
    )
}

fn instructions(lang: Lang) -> &'static str {
    lang.pick(
        "Give each numeric answer to three significant figures, with its unit.",
        "Dê cada resposta numérica com três algarismos significativos e sua unidade.",
    )
}

fn question_heading(k: usize, v: &Variant, lang: Lang) -> String {
    format!(
        "{} {k} — {} {}: {}",
        lang.pick("Question", "Questão"),
        lang.pick("Exercise", "Exercício"),
        v.exercise.id,
        v.exercise.title.get(lang)
    )
}

/// An answer of the key on one line: `name = value unit (± tolerance)`.
fn key_line(a: &crate::report::Answer, lang: Lang) -> String {
    let value = with_unit(a.value.inline(lang), &a.value, &a.unit);
    match a.tolerance {
        Some(t) => format!("{} = {value} (± {})", a.name, lang.num(t)),
        None => format!("{} = {value}", a.name),
    }
}

/// The sheet in Markdown.
#[must_use]
pub fn markdown(variants: &[Variant], sheet: Sheet, lang: Lang) -> String {
    let mut out = format!(
        "<!-- {} -->\n\n# {}\n\n{}\n",
        super::header(variants, lang).replace("--", "- -"),
        title(variants, sheet, lang),
        instructions(lang)
    );
    for (number, group) in by_number(variants) {
        out += &format!("\n## {}\n", variant_heading(group[0].seed, number, lang));
        for (k, v) in group.iter().enumerate() {
            out += &format!("\n### {}\n\n", question_heading(k + 1, v, lang));
            match sheet {
                Sheet::Exam => out += &format!("{}\n", md_text(&v.solution.statement)),
                Sheet::Key => {
                    out += &format!("{}\n\n", md_text(&v.solution.statement));
                    for a in &v.solution.answers {
                        out += &format!("- {}\n", md_text(&key_line(a, lang)));
                    }
                }
                Sheet::Solutions => {
                    // The solution's own heading is replaced by the question's.
                    let body = md_solution(&v.solution, lang);
                    let body = body.split_once('\n').map_or(body.as_str(), |(_, b)| b);
                    out += body.trim_start();
                }
            }
        }
    }
    out
}

/// The sheet as a LaTeX document, a new page per variant.
#[must_use]
pub fn latex(variants: &[Variant], sheet: Sheet, lang: Lang) -> String {
    let mut out = format!("% {}\n", super::header(variants, lang));
    out += &latex_preamble(&title(variants, sheet, lang), lang);
    out += &format!("{}\n", latex_escape(instructions(lang)));
    for (i, (number, group)) in by_number(variants).into_iter().enumerate() {
        if i > 0 {
            out += "\\newpage\n";
        }
        out += &format!(
            "\\section*{{{}}}\n",
            latex_escape(&variant_heading(group[0].seed, number, lang))
        );
        for (k, v) in group.iter().enumerate() {
            match sheet {
                Sheet::Solutions => {
                    out += &format!(
                        "\\subsection*{{{}}}\n",
                        latex_escape(&question_heading(k + 1, v, lang))
                    );
                    let body = latex_solution(&v.solution, lang);
                    let body = body.split_once('\n').map_or(body.as_str(), |(_, b)| b);
                    out += body;
                }
                Sheet::Exam | Sheet::Key => {
                    out += &format!(
                        "\\subsection*{{{}}}\n{}\n\n",
                        latex_escape(&question_heading(k + 1, v, lang)),
                        latex_text(&v.solution.statement)
                    );
                    if sheet == Sheet::Key {
                        out += "\\begin{itemize}\n";
                        for a in &v.solution.answers {
                            let tol = a.tolerance.map_or(String::new(), |t| {
                                format!(" (\\ensuremath{{\\pm}} {})", latex_escape(&lang.num(t)))
                            });
                            out += &format!(
                                "  \\item {} $=$ {}{tol}\n",
                                latex_escape(&a.name),
                                latex_value(&a.value, &a.unit, lang, "")
                            );
                        }
                        out += "\\end{itemize}\n";
                    }
                }
            }
        }
    }
    out += "\\end{document}\n";
    out
}
