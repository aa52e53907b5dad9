//! Solutions as text, Markdown, LaTeX or JSON.
//!
//! - Text: for a terminal; points and matrix rows on lines of their own.
//! - Markdown: one form that GitHub, pandoc and the book (mdBook with MathJax) all render:
//!   display math as `$$…$$` on a line of its own, written without the backslash-punctuation
//!   pairs (`\,`, `\\`, `\{`) that Markdown would eat; commands the reader may paste
//!   (`--set …`) in code spans, so no renderer turns `--` into a dash.
//! - LaTeX: a standalone document for pdflatex, with T1 Latin Modern (vector fonts),
//!   babel without shorthands, matrices as `bmatrix`, and commands in `\texttt`.
//! - JSON: the [`Solution`] as it is, one object (an array for several).
//!
//! Every format refuses a solution that holds a non-finite number, naming where it is.

use super::lang::{Lang, Texts};
use super::solution::Solution;
use super::value::Value;
use serde::Serialize;

/// The output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Plain text.
    Text,
    /// Markdown with `$$…$$` display math (GitHub, pandoc, the book's exercise pages).
    Markdown,
    /// A standalone LaTeX document.
    Latex,
    /// JSON: one object per solution (an array for several).
    Json,
}

struct Words {
    exercise: &'static str,
    givens: &'static str,
    assumed: &'static str,
    assumptions: &'static str,
    steps: &'static str,
    answers: &'static str,
    key: &'static str,
}

fn words(lang: Lang) -> Words {
    match lang {
        Lang::En => Words {
            exercise: "Exercise",
            givens: "Givens",
            assumed: "assumed",
            assumptions: "Assumptions",
            steps: "Steps",
            answers: "Answers",
            key: "Answer key — Chapter 6, Illumination",
        },
        Lang::Pt => Words {
            exercise: "Exercício",
            givens: "Dados",
            assumed: "suposto",
            assumptions: "Hipóteses",
            steps: "Passos",
            answers: "Respostas",
            key: "Gabarito — Capítulo 6, Iluminação",
        },
    }
}

/// A unit after a value: `45°`, `3 m`; words take no unit.
pub(crate) fn with_unit(text: String, v: &Value, unit: &str) -> String {
    if unit.is_empty() || text.is_empty() || matches!(v, Value::Text(_)) {
        text
    } else if unit == "°" || unit == "deg" {
        format!("{text}°")
    } else {
        format!("{text} {unit}")
    }
}

/// Whether an id names an exercise (6.N) rather than a formula of `luz calc`.
fn is_exercise(id: &str) -> bool {
    id.starts_with("6.")
}

/// Renders solutions; `bold` wraps headings in ANSI bold (for a terminal, text format only).
/// Errors: a solution with a non-finite number (named by its step or answer).
///
/// ```
/// use luz::report::Lang;
/// use luz::report::render::{render, Format};
/// use luz::solver::{builtin, solve};
/// let s = solve(&builtin("6.1")?, Lang::Pt)?;
/// let text = render(&[s], Format::Text, Lang::Pt, false)?;
/// assert!(text.contains("1256,64 lm"));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn render(
    solutions: &[Solution],
    format: Format,
    lang: Lang,
    bold: bool,
) -> crate::Result<String> {
    for s in solutions {
        check_finite(s)?;
    }
    Ok(match format {
        Format::Json => {
            let json = if solutions.len() == 1 {
                serde_json::to_string_pretty(&solutions[0])
            } else {
                serde_json::to_string_pretty(solutions)
            };
            json.map_err(|e| crate::Error::invalid("JSON", e.to_string()))? + "\n"
        }
        Format::Text => solutions
            .iter()
            .map(|s| text(s, lang, bold))
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Markdown => solutions
            .iter()
            .map(|s| markdown(s, lang))
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Latex => latex_document(solutions, lang),
    })
}

pub(crate) fn check_finite(s: &Solution) -> crate::Result<()> {
    // The given most likely to blame, named with its value as the user wrote it: the largest
    // in magnitude (an overflow), or the smallest where it is tiny and the largest is not (a
    // division by it).
    let sized = || s.givens.iter().filter(|g| g.value.magnitude() > 0.0);
    let largest = sized().max_by(|a, b| a.value.magnitude().total_cmp(&b.value.magnitude()));
    let smallest = sized().min_by(|a, b| a.value.magnitude().total_cmp(&b.value.magnitude()));
    let suspect = match (largest, smallest) {
        (Some(big), Some(small))
            if big.value.magnitude() < 1e150 && small.value.magnitude() < 1e-150 =>
        {
            Some((small, true))
        }
        (Some(big), _) => Some((big, false)),
        _ => None,
    };
    let bad = |what: Texts| {
        Err(crate::Error::invalid(
            what,
            Texts::by(|l| {
                let mut m = l
                    .pick(
                        "is not a finite number: an input is too large (or too small) for it",
                        "não é um número finito: algum dado é grande (ou pequeno) demais para ele",
                    )
                    .to_string();
                if let Some((g, tiny)) = suspect {
                    let unit = if g.unit.is_empty() {
                        String::new()
                    } else {
                        format!(" {}", g.unit)
                    };
                    let which = if tiny {
                        l.pick("the smallest given is", "o menor dado é")
                    } else {
                        l.pick("the largest given is", "o maior dado é")
                    };
                    m += &format!(" ({which} {} = {}{unit})", g.name, g.value.inline(l));
                }
                m
            }),
        ))
    };
    for (i, st) in s.steps.iter().enumerate() {
        // The value, and the numbers written into the substituted line (∞ or NaN there means
        // one of them overflowed).
        let written = |t: &str| t.contains('∞') || t.contains("NaN");
        if !st.value.is_finite() || written(&st.substituted) {
            return bad(Texts::by(|l| {
                format!(
                    "{}, {} {} ({})",
                    s.id,
                    l.pick("step", "passo"),
                    i + 1,
                    st.formula
                )
            }));
        }
    }
    for a in &s.answers {
        if !a.value.is_finite() {
            return bad(Texts::same(format!("{} {}", s.id, a.name)));
        }
    }
    Ok(())
}

fn heading(s: &Solution, lang: Lang) -> String {
    if is_exercise(&s.id) {
        format!("{} {} — {}", words(lang).exercise, s.id, s.title)
    } else {
        format!("{} — {}", s.id, s.title)
    }
}

/// The given's line, without markup: `I = 100 cd (assumed) — what it is`.
fn given_text(g: &super::GivenLine, lang: Lang) -> String {
    let v = with_unit(g.value.inline(lang), &g.value, &g.unit);
    let mut mark = if g.assumed {
        format!(" ({})", words(lang).assumed)
    } else {
        String::new()
    };
    if let Some(c) = &g.chapter {
        let was = with_unit(c.inline(lang), c, &g.unit);
        mark += &format!(
            " ({} {was})",
            lang.pick("changed; the chapter gives", "alterado; o capítulo dá")
        );
    }
    format!("{} = {v}{mark} — {}", g.name, g.meaning)
}

/// A value laid out as lines for the text format: one line for a number or a vector, a line
/// per point, a line per matrix row (columns aligned).
fn text_lines(v: &Value, unit: &str, lang: Lang) -> Vec<String> {
    match v {
        Value::Points(p) => p.iter().map(|l| with_unit(l.text(lang), v, unit)).collect(),
        Value::Matrix(rows) => {
            let cells: Vec<Vec<String>> = rows
                .iter()
                .map(|r| r.iter().map(|x| lang.num(*x)).collect())
                .collect();
            let cols = cells.iter().map(Vec::len).max().unwrap_or(0);
            let widths: Vec<usize> = (0..cols)
                .map(|c| {
                    cells
                        .iter()
                        .filter_map(|r| r.get(c))
                        .map(|s| s.chars().count())
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            cells
                .iter()
                .map(|r| {
                    let row: Vec<String> = r
                        .iter()
                        .enumerate()
                        .map(|(c, s)| format!("{s:>w$}", w = widths[c]))
                        .collect();
                    format!("[ {} ]", row.join("  "))
                })
                .collect()
        }
        _ => {
            let s = with_unit(v.inline(lang), v, unit);
            if s.is_empty() { Vec::new() } else { vec![s] }
        }
    }
}

fn text(s: &Solution, lang: Lang, bold: bool) -> String {
    let w = words(lang);
    let b = |t: &str| {
        if bold {
            format!("\x1b[1m{t}\x1b[0m")
        } else {
            t.to_string()
        }
    };
    let mut out = format!("{}\n\n{}\n", b(&heading(s, lang)), s.statement);
    if !s.givens.is_empty() {
        out += &format!("\n{}\n", b(w.givens));
        for g in &s.givens {
            out += &format!("  - {}\n", given_text(g, lang));
        }
    }
    if !s.assumptions.is_empty() {
        out += &format!("\n{}\n", b(w.assumptions));
        for a in &s.assumptions {
            out += &format!("  - {a}\n");
        }
    }
    out += &format!("\n{}\n", b(w.steps));
    for (i, st) in s.steps.iter().enumerate() {
        out += &format!("  {}. {}\n", i + 1, st.text);
        if !st.formula.is_empty() {
            out += &format!("       {}\n", st.formula);
        }
        if !st.substituted.is_empty() {
            out += &format!("       = {}\n", st.substituted);
        }
        for (k, line) in text_lines(&st.value, &st.unit, lang).iter().enumerate() {
            let lead = if k == 0 { "= " } else { "  " };
            out += &format!("       {lead}{line}\n");
        }
    }
    out += &format!("\n{}\n", b(w.answers));
    for a in &s.answers {
        let lines = text_lines(&a.value, &a.unit, lang);
        match lines.as_slice() {
            [one] if !matches!(a.value, Value::Matrix(_) | Value::Points(_)) => {
                out += &format!("  {} = {one}\n", a.name);
            }
            _ => {
                out += &format!("  {} =\n", a.name);
                for line in lines {
                    out += &format!("      {line}\n");
                }
            }
        }
    }
    out
}

/// The pieces of a text: plain words, and commands a reader may paste (`--set theta=45deg`),
/// which the Markdown and LaTeX renderers set verbatim.
fn split_commands(text: &str) -> Vec<(bool, &str)> {
    let mut parts = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("--") {
        let after = &rest[i + 2..];
        if !after.starts_with(|c: char| c.is_ascii_lowercase()) {
            parts.push((false, &rest[..i + 2]));
            rest = after;
            continue;
        }
        // The flag, and its NAME=VALUE argument when one follows.
        let flag_end = after
            .find(|c: char| !(c.is_ascii_lowercase() || c == '-'))
            .unwrap_or(after.len());
        let mut end = i + 2 + flag_end;
        // Its NAME=VALUE arguments: `--set kd=…, ks=…` is one command.
        let mut lead = " ";
        while let Some(arg) = rest[end..].strip_prefix(lead) {
            let arg_end = arg
                .find(|c: char| c.is_whitespace() || c == ',' || c == ')' || c == ';')
                .unwrap_or(arg.len());
            if !arg[..arg_end].contains('=') {
                break;
            }
            end += lead.len() + arg_end;
            lead = ", ";
        }
        let cmd = rest[i..end].trim_end_matches(['.', ':']);
        parts.push((false, &rest[..i]));
        parts.push((true, cmd));
        rest = &rest[i + cmd.len()..];
    }
    parts.push((false, rest));
    parts.retain(|(_, p)| !p.is_empty());
    parts
}

/// Text for Markdown: commands in code spans.
pub(crate) fn md_text(text: &str) -> String {
    split_commands(text)
        .into_iter()
        .map(|(cmd, p)| if cmd { format!("`{p}`") } else { p.to_string() })
        .collect()
}

/// LaTeX math for a Markdown page, in a form GitHub, pandoc and mdBook read alike: Markdown
/// treats a backslash before ASCII punctuation as an escape, so `\,` `\!` `\{` `\}` `\|`
/// `\\` become the equivalent named commands, and `<`, `>` (which could open HTML) become
/// `\lt`, `\gt`.
///
/// ```
/// use luz::report::render::markdown_math;
/// assert_eq!(markdown_math(r"a\,b \{x\} \\ c < d"), r"a\thinspace b \lbrace x\rbrace \cr c \lt d");
/// ```
#[must_use]
pub fn markdown_math(latex: &str) -> String {
    let mut out = String::with_capacity(latex.len() + 16);
    let mut chars = latex.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                let named = match chars.peek() {
                    Some(',') => Some(r"\thinspace "),
                    Some('!') => Some(r"\negthinspace "),
                    Some(';') => Some(r"\thickspace "),
                    Some(':') => Some(r"\medspace "),
                    Some('{') => Some(r"\lbrace "),
                    Some('}') => Some(r"\rbrace "),
                    Some('|') => Some(r"\Vert "),
                    Some('\\') => Some(r" \cr "),
                    _ => None,
                };
                match named {
                    Some(n) => {
                        chars.next();
                        // No space before a closing brace or the end.
                        out.push_str(n);
                    }
                    None => out.push('\\'),
                }
            }
            '<' => out.push_str(r"\lt "),
            '>' => out.push_str(r"\gt "),
            _ => out.push(c),
        }
    }
    // One space where the replacements left two (TeX ignores them; Markdown would too).
    out.split(' ')
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// A number for LaTeX math: `2\times10^{8}`, and the decimal comma braced (`0{,}5`) so that
/// TeX does not space it as punctuation.
///
/// ```
/// use luz::report::{Lang, render::latex_number};
/// assert_eq!(latex_number(Lang::Pt, -1.5e-5), r"-1{,}5\times10^{-5}");
/// assert_eq!(latex_number(Lang::En, 0.25), "0.25");
/// ```
#[must_use]
pub fn latex_number(lang: Lang, x: f64) -> String {
    let s = lang.num(x);
    let mut out = String::new();
    let mut sup = String::new();
    for c in s.chars() {
        if let Some(d) = superscript_char(c) {
            sup.push_str(d);
            continue;
        }
        match c {
            ',' => out.push_str("{,}"),
            '×' => out.push_str(r"\times"),
            ' ' => {}
            _ => out.push(c),
        }
    }
    if !sup.is_empty() {
        out += &format!("^{{{sup}}}");
    }
    out
}

fn latex_matrix(rows: &[Vec<f64>], lang: Lang, row_end: &str) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|x| latex_number(lang, *x))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", body.join(row_end))
}

/// A value's lines for Markdown (inside a numbered step, indented by `indent`).
fn md_value(v: &Value, unit: &str, lang: Lang, indent: &str, lead: &str) -> String {
    match v {
        Value::Points(p) => p
            .iter()
            .map(|l| format!("{indent}- **{}**\n", with_unit(l.text(lang), v, unit)))
            .collect(),
        Value::Matrix(rows) => format!(
            "{indent}$$ {lead}{} $$\n",
            latex_matrix(rows, lang, r" \cr ")
        ),
        _ => {
            let s = with_unit(v.inline(lang), v, unit);
            if s.is_empty() {
                String::new()
            } else {
                format!("{indent}**= {}**\n", s.replace('*', r"\*"))
            }
        }
    }
}

pub(crate) fn markdown(s: &Solution, lang: Lang) -> String {
    let w = words(lang);
    let mut out = format!("# {}\n\n> {}\n", heading(s, lang), md_text(&s.statement));
    if !s.givens.is_empty() {
        out += &format!("\n**{}**\n\n", w.givens);
        for g in &s.givens {
            out += &format!("- {}\n", md_text(&given_text(g, lang)));
        }
    }
    if !s.assumptions.is_empty() {
        out += &format!("\n**{}**\n\n", w.assumptions);
        for a in &s.assumptions {
            out += &format!("- {}\n", md_text(a));
        }
    }
    out += &format!("\n**{}**\n\n", w.steps);
    for (i, st) in s.steps.iter().enumerate() {
        out += &format!("{}. {}\n", i + 1, md_text(&st.text));
        if !st.latex.is_empty() {
            out += &format!("\n   $$ {} $$\n", markdown_math(&st.latex));
        }
        if !st.substituted.is_empty() {
            out += &format!("\n   `= {}`\n", st.substituted);
        }
        let v = md_value(&st.value, &st.unit, lang, "   ", "= ");
        if !v.is_empty() {
            out += &format!("\n{v}");
        }
        out += "\n";
    }
    out += &format!("**{}**\n\n", w.answers);
    for a in &s.answers {
        match &a.value {
            Value::Points(_) | Value::Matrix(_) => {
                out += &format!("- {} =\n\n", md_text(&a.name));
                out += &md_value(&a.value, &a.unit, lang, "  ", "");
                out += "\n";
            }
            v => {
                out += &format!(
                    "- {} = **{}**\n",
                    md_text(&a.name),
                    md_text(&with_unit(v.inline(lang), v, &a.unit)).replace('*', r"\*")
                );
            }
        }
    }
    out
}

/// The LaTeX of a superscript character, or `None`.
fn superscript_char(c: char) -> Option<&'static str> {
    Some(match c {
        '⁰' => "0",
        '¹' => "1",
        '²' => "2",
        '³' => "3",
        '⁴' => "4",
        '⁵' => "5",
        '⁶' => "6",
        '⁷' => "7",
        '⁸' => "8",
        '⁹' => "9",
        '⁻' => "-",
        'ⁿ' => "n",
        'ᵀ' => "T",
        '°' => r"\circ",
        _ => return None,
    })
}

/// The LaTeX of a subscript character, or `None`.
fn subscript_char(c: char) -> Option<&'static str> {
    Some(match c {
        '₀' => "0",
        '₁' => "1",
        '₂' => "2",
        'ᵢ' => "i",
        'ⱼ' => "j",
        'ₜ' => "t",
        _ => return None,
    })
}

/// Escapes text for LaTeX: the special characters, and the Unicode symbols the solutions use,
/// as `\ensuremath` commands (a run of superscripts or subscripts as one), so the document
/// compiles with plain pdflatex; `--` stays two hyphens (`-{}-`), never an en dash.
///
/// ```
/// use luz::report::render::latex_escape;
/// assert_eq!(latex_escape("θ = 45°, 50%"), r"\ensuremath{\theta} = 45\ensuremath{^{\circ}}, 50\%");
/// assert_eq!(latex_escape("2 × 10⁻⁵"), r"2 \ensuremath{\times} 10\ensuremath{^{-5}}");
/// assert_eq!(latex_escape("--set"), "-{}-set");
/// ```
#[must_use]
pub fn latex_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 16);
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        for (class, script) in [
            ('^', superscript_char as fn(char) -> Option<&'static str>),
            ('_', subscript_char),
        ] {
            if let Some(first) = script(c) {
                let mut run = first.to_string();
                while let Some(more) = chars.peek().and_then(|n| script(*n)) {
                    run.push_str(more);
                    chars.next();
                }
                out += &format!(r"\ensuremath{{{class}{{{run}}}}}");
                break;
            }
        }
        if superscript_char(c).is_some() || subscript_char(c).is_some() {
            continue;
        }
        if c == '-' && chars.peek() == Some(&'-') {
            out.push_str("-{}");
            continue;
        }
        let r: &str = match c {
            '\\' => r"\textbackslash{}",
            '&' => r"\&",
            '%' => r"\%",
            '$' => r"\$",
            '#' => r"\#",
            '_' => r"\_",
            '{' => r"\{",
            '}' => r"\}",
            '~' => r"\textasciitilde{}",
            '^' => r"\textasciicircum{}",
            'θ' => r"\ensuremath{\theta}",
            'Θ' => r"\ensuremath{\Theta}",
            'φ' => r"\ensuremath{\varphi}",
            'Φ' => r"\ensuremath{\Phi}",
            'ω' => r"\ensuremath{\omega}",
            'π' => r"\ensuremath{\pi}",
            'ρ' => r"\ensuremath{\rho}",
            'α' => r"\ensuremath{\alpha}",
            'β' => r"\ensuremath{\beta}",
            'γ' => r"\ensuremath{\gamma}",
            'λ' => r"\ensuremath{\lambda}",
            'η' => r"\ensuremath{\eta}",
            'Δ' => r"\ensuremath{\Delta}",
            'Σ' => r"\ensuremath{\Sigma}",
            'σ' => r"\ensuremath{\sigma}",
            'μ' => r"\ensuremath{\mu}",
            'ε' => r"\ensuremath{\varepsilon}",
            '·' => r"\ensuremath{\cdot}",
            '×' => r"\ensuremath{\times}",
            '−' => r"\ensuremath{-}",
            '≤' => r"\ensuremath{\le}",
            '≥' => r"\ensuremath{\ge}",
            '≠' => r"\ensuremath{\ne}",
            '≈' => r"\ensuremath{\approx}",
            '→' => r"\ensuremath{\to}",
            '⇒' => r"\ensuremath{\Rightarrow}",
            '√' => r"\ensuremath{\surd}",
            '∞' => r"\ensuremath{\infty}",
            '±' => r"\ensuremath{\pm}",
            '∓' => r"\ensuremath{\mp}",
            '∑' => r"\ensuremath{\sum}",
            '⌈' | '⌉' => "",
            '‖' => r"\ensuremath{\|}",
            '∫' => r"\ensuremath{\int}",
            '∂' => r"\ensuremath{\partial}",
            '∈' => r"\ensuremath{\in}",
            '…' => r"\dots{}",
            '—' => "---",
            '–' => "--",
            '“' => "``",
            '”' => "''",
            '’' => "'",
            '̂' => "",
            _ => {
                out.push(c);
                continue;
            }
        };
        out.push_str(r);
    }
    out
}

/// Text for LaTeX: escaped, with commands in `\texttt`.
pub(crate) fn latex_text(text: &str) -> String {
    split_commands(text)
        .into_iter()
        .map(|(cmd, p)| {
            if cmd {
                format!(r"\texttt{{{}}}", latex_escape(p))
            } else {
                latex_escape(p)
            }
        })
        .collect()
}

/// A value for the LaTeX document: bold text, a `bmatrix` for a matrix, a line per point.
pub(crate) fn latex_value(v: &Value, unit: &str, lang: Lang, lead: &str) -> String {
    match v {
        Value::Matrix(rows) => format!(r"\[ {lead}{} \]", latex_matrix(rows, lang, r" \\ ")),
        Value::Points(p) => p
            .iter()
            .map(|l| {
                format!(
                    r"$ {}$ \textbf{{{}}}",
                    if lead.is_empty() { "" } else { "=" },
                    latex_escape(&with_unit(l.text(lang), v, unit))
                )
            })
            .collect::<Vec<_>>()
            .join("\\\\\n  "),
        _ => {
            let s = with_unit(v.inline(lang), v, unit);
            if s.is_empty() {
                String::new()
            } else if lead.is_empty() {
                latex_text(&s)
            } else {
                format!(r"$= $ \textbf{{{}}}", latex_text(&s))
            }
        }
    }
}

pub(crate) fn latex_solution(s: &Solution, lang: Lang) -> String {
    let w = words(lang);
    let mut out = format!(
        "\\section*{{{}}}\n{}\n\n",
        latex_escape(&heading(s, lang)),
        latex_text(&s.statement)
    );
    if !s.givens.is_empty() {
        out += &format!("\\paragraph{{{}}}\n\\begin{{itemize}}\n", w.givens);
        for g in &s.givens {
            out += &format!("  \\item {}\n", latex_text(&given_text(g, lang)));
        }
        out += "\\end{itemize}\n";
    }
    if !s.assumptions.is_empty() {
        out += &format!("\\paragraph{{{}}}\n\\begin{{itemize}}\n", w.assumptions);
        for a in &s.assumptions {
            out += &format!("  \\item {}\n", latex_text(a));
        }
        out += "\\end{itemize}\n";
    }
    out += &format!("\\paragraph{{{}}}\n\\begin{{enumerate}}\n", w.steps);
    for st in &s.steps {
        out += &format!("  \\item {}", latex_text(&st.text));
        if !st.latex.is_empty() {
            out += &format!("\n  \\[ {} \\]", st.latex);
        }
        if !st.substituted.is_empty() {
            out += &format!("\n  $= $ {}", latex_escape(&st.substituted));
        }
        let v = latex_value(&st.value, &st.unit, lang, "= ");
        if !v.is_empty() {
            out += &format!("\n  {v}");
        }
        out += "\n";
    }
    out += "\\end{enumerate}\n";
    out += &format!("\\paragraph{{{}}}\n\\begin{{itemize}}\n", w.answers);
    for a in &s.answers {
        out += &format!(
            "  \\item {} $=$ {}\n",
            latex_escape(&a.name),
            latex_value(&a.value, &a.unit, lang, "")
        );
    }
    out += "\\end{itemize}\n";
    out
}

/// `text` with each ASCII byte that `replace` maps replaced by its text, the rest copied in
/// runs: the escaping of the quiz formats.
pub(crate) fn escape_bytes(text: &str, replace: impl Fn(u8) -> Option<&'static str>) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    let mut start = 0;
    for (i, b) in text.bytes().enumerate() {
        // The replaced bytes are ASCII, so byte positions are character boundaries.
        let Some(with) = replace(b) else { continue };
        out.push_str(&text[start..i]);
        out.push_str(with);
        start = i + 1;
    }
    out.push_str(&text[start..]);
    out
}

/// `text` with XML's five special characters escaped.
#[must_use]
pub fn xml_escape(text: &str) -> String {
    escape_bytes(text, |b| match b {
        b'&' => Some("&amp;"),
        b'<' => Some("&lt;"),
        b'>' => Some("&gt;"),
        b'"' => Some("&quot;"),
        b'\'' => Some("&apos;"),
        _ => None,
    })
}

/// The answer key as one LaTeX document.
fn latex_document(solutions: &[Solution], lang: Lang) -> String {
    let mut out = latex_preamble(words(lang).key, lang);
    for s in solutions {
        out += &latex_solution(s, lang);
        out += "\n";
    }
    out += "\\end{document}\n";
    out
}

/// The preamble of a document titled `title`, up to `\maketitle`: T1 encoding with Latin
/// Modern (vector fonts, so the PDF copies and searches as text), babel in the language with
/// its shorthands off (Portuguese `"` would otherwise eat the following space), amsmath for
/// `bmatrix`.
pub(crate) fn latex_preamble(title: &str, lang: Lang) -> String {
    let babel = match lang {
        Lang::En => "english",
        Lang::Pt => "brazil",
    };
    format!(
        "\\documentclass[a4paper,11pt]{{article}}\n\\usepackage[utf8]{{inputenc}}\n\\usepackage[T1]{{fontenc}}\n\\usepackage{{lmodern}}\n\\usepackage[shorthands=off,{babel}]{{babel}}\n\\usepackage{{amsmath,amssymb}}\n\\usepackage[margin=2cm]{{geometry}}\n\\title{{{}}}\n\\date{{}}\n\\begin{{document}}\n\\maketitle\n",
        latex_escape(title)
    )
}
