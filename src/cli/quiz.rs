//! `luz quiz` and `luz check`: variants for instructors, answer checking for students.

use super::Failure;
use luz::quiz::sheet::{self, Sheet};
use luz::quiz::{self, gift, moodle};
use luz::report::Lang;
use luz::solver::mistakes::{Verdict, check, mistakes};
use luz::solver::{builtin, ids, solve};
use std::sync::atomic::{AtomicBool, Ordering};

/// The formats of `luz quiz`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuizFormat {
    /// Moodle XML, for the question bank's import.
    Moodle,
    /// GIFT, Moodle's plain-text format.
    Gift,
    /// A LaTeX exam sheet (or its key, with --key).
    Latex,
    /// A Markdown exam sheet (or its key, with --key).
    Markdown,
    /// Every variant's givens, statement, solution and known mistakes.
    Json,
}

/// What `luz quiz` takes: each flag's documentation is its `--help`.
#[derive(clap::Args, Debug)]
pub struct QuizArgs {
    /// The seed: the same seed gives the same variants, byte for byte, on every machine.
    #[arg(long)]
    pub seed: u64,
    /// Variants of each exercise (one per student), 1 to 10,000.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub variants: u32,
    /// The exercises, comma-separated (default: all 22), in the order they are asked.
    #[arg(long, value_delimiter = ',', value_name = "ID,ID,…")]
    pub exercises: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = QuizFormat::Markdown)]
    pub format: QuizFormat,
    /// The answer key of the same variants instead of the exam (latex, markdown).
    #[arg(long)]
    pub key: bool,
    /// The worked solutions of the same variants instead of the exam (latex, markdown).
    #[arg(long)]
    pub solutions: bool,
    /// Draw N variants of each exercise (1 to 100,000) and report each answer's range and
    /// every refused (degenerate) draw, instead of a quiz.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub stress: Option<u32>,
    /// The stress test's report as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The exercise ids asked for, in order: all 22 when none; each must exist, once.
fn exercise_ids(asked: &[String]) -> Result<Vec<&'static str>, Failure> {
    if asked.is_empty() {
        return Ok(ids());
    }
    let all = ids();
    let mut out: Vec<&'static str> = Vec::new();
    for a in asked {
        let id = all
            .iter()
            .copied()
            .find(|i| *i == a.trim())
            .ok_or_else(|| {
                Failure::by(|l| {
                    format!(
                        "--exercises {a:?}: {} {}",
                        l.pick(
                            "is not an exercise; the exercises are",
                            "não é um exercício; os exercícios são"
                        ),
                        all.join(", ")
                    )
                })
            })?;
        if out.contains(&id) {
            return Err(Failure::new(
                format!("--exercises: {id} is listed twice"),
                format!("--exercises: {id} aparece duas vezes"),
            ));
        }
        out.push(id);
    }
    Ok(out)
}

/// `luz quiz`.
pub fn quiz(a: &QuizArgs, lang: Lang) -> Result<String, Failure> {
    let list = exercise_ids(&a.exercises)?;
    if let Some(n) = a.stress {
        if a.key || a.solutions {
            return Err(Failure::new(
                "--stress reports the draws' ranges; it takes no --key or --solutions",
                "--stress relata os intervalos dos sorteios; não aceita --key nem --solutions",
            ));
        }
        return stress(a.seed, n, &list, a.json, lang);
    }
    if a.json {
        return Err(Failure::new(
            "--json is for --stress; for a quiz in JSON use --format json",
            "--json é para --stress; para um questionário em JSON use --format json",
        ));
    }
    let sheet = match (a.key, a.solutions) {
        (_, true) => Sheet::Solutions,
        (true, false) => Sheet::Key,
        (false, false) => Sheet::Exam,
    };
    if sheet != Sheet::Exam && !matches!(a.format, QuizFormat::Latex | QuizFormat::Markdown) {
        return Err(Failure::new(
            "--key and --solutions are for --format latex or markdown (Moodle, GIFT and JSON always carry the answers)",
            "--key e --solutions são para --format latex ou markdown (Moodle, GIFT e JSON sempre trazem as respostas)",
        ));
    }
    let variants = quiz::variants(a.seed, a.variants, &list, lang)?;
    Ok(match a.format {
        QuizFormat::Moodle => moodle::moodle_xml(&variants, lang),
        QuizFormat::Gift => gift::gift(&variants, lang),
        QuizFormat::Latex => sheet::latex(&variants, sheet, lang),
        QuizFormat::Markdown => sheet::markdown(&variants, sheet, lang),
        QuizFormat::Json => {
            serde_json::to_string_pretty(&variants)
                .map_err(|e| Failure::new(e.to_string(), e.to_string()))?
                + "\n"
        }
    })
}

fn stress(seed: u64, n: u32, list: &[&str], json: bool, lang: Lang) -> Result<String, Failure> {
    let mut reports = Vec::new();
    for id in list {
        reports.push(quiz::stress(&builtin(id)?, seed, n, lang)?);
    }
    if json {
        return Ok(serde_json::to_string_pretty(&reports)
            .map_err(|e| Failure::new(e.to_string(), e.to_string()))?
            + "\n");
    }
    let mut out = format!(
        "{} {n} {}, {} {seed}\n",
        lang.pick("Stress test:", "Teste de estresse:"),
        lang.pick("draws per exercise", "sorteios por exercício"),
        lang.pick("seed", "semente")
    );
    for r in &reports {
        let refused = match (r.redrawn == 1, lang) {
            (true, Lang::En) => "draw refused",
            (false, Lang::En) => "draws refused",
            (true, Lang::Pt) => "sorteio recusado",
            (false, Lang::Pt) => "sorteios recusados",
        };
        out += &format!(
            "\n{} {}: {} {}, {} {refused}\n",
            lang.pick("Exercise", "Exercício"),
            r.id,
            r.variants,
            lang.pick("variants kept", "variantes mantidas"),
            r.redrawn,
        );
        for a in &r.answers {
            let unit = if a.unit.is_empty() {
                String::new()
            } else {
                format!(" {}", a.unit)
            };
            out += &format!(
                "  {:<22} {} … {}{unit}\n",
                a.key,
                lang.num(a.min),
                lang.num(a.max)
            );
        }
        for c in &r.refusals {
            out += &format!(
                "  {} {} × {}\n",
                lang.pick("refused:", "recusados:"),
                c.count,
                c.reason
            );
            if c.example != c.reason {
                out += &format!("      {} {}\n", lang.pick("e.g.", "p. ex."), c.example);
            }
        }
    }
    Ok(out)
}

/// Set when `luz check` finds a wrong answer: the process then exits with code 1.
pub static WRONG_ANSWER: AtomicBool = AtomicBool::new(false);

/// `luz check ID KEY=VALUE…`: each answer right within its tolerance, or which known mistake
/// gives it, for the chapter's exercise (with `--set` changes) or variant V of a quiz's seed.
pub fn check_cmd(
    id: &str,
    answers: &[String],
    sets: &[String],
    variant: Option<(u64, u32)>,
    lang: Lang,
) -> Result<String, Failure> {
    let mut exercises = vec![builtin(id)?];
    super::solver::apply_sets(&mut exercises, sets, lang)?;
    let exercise = exercises.remove(0);
    let (solution, known, heading) = match variant {
        Some((seed, number)) => {
            let v = quiz::draw(&exercise, seed, number, lang)?;
            let heading = format!(
                "{} {id}, {} {number} ({} {seed})",
                lang.pick("Exercise", "Exercício"),
                lang.pick("variant", "variante"),
                lang.pick("seed", "semente")
            );
            (v.solution, v.mistakes, heading)
        }
        None => {
            let s = solve(&exercise, lang)?;
            let m = mistakes(&exercise, &s, lang);
            (s, m, format!("{} {id}", lang.pick("Exercise", "Exercício")))
        }
    };
    if answers.is_empty() {
        let mut out = format!(
            "{heading}: {}\n",
            lang.pick(
                "give answers as KEY=VALUE; its answers are",
                "dê as respostas como CHAVE=VALOR; suas respostas são"
            )
        );
        for a in &solution.answers {
            let kind = match &a.value {
                luz::report::Value::Number(_) => lang.pick("a number", "um número").to_string(),
                luz::report::Value::Vector(v) => {
                    format!("{} {}", v.len(), lang.pick("numbers", "números"))
                }
                luz::report::Value::Points(p) => format!(
                    "{} {}",
                    p.iter().map(|l| l.value.len()).sum::<usize>(),
                    lang.pick("numbers", "números")
                ),
                luz::report::Value::Text(_) => lang.pick("words", "palavras").to_string(),
                _ => lang.pick("not checked", "não verificada").to_string(),
            };
            let unit = if a.unit.is_empty() {
                String::new()
            } else {
                format!(", {} {}", lang.pick("in", "em"), a.unit)
            };
            out += &format!("  {:<22} {} ({kind}{unit})\n", a.key, a.name);
        }
        return Ok(out);
    }
    let mut out = format!("{heading}\n");
    for given in answers {
        let (key, text) = given.split_once('=').ok_or_else(|| {
            Failure::new(
                format!("{given:?}: expected KEY=VALUE (as t=1.5)"),
                format!("{given:?}: esperado CHAVE=VALOR (como t=1,5)"),
            )
        })?;
        let verdict = check(&solution, &known, key.trim(), text, lang)?;
        let line = match &verdict {
            Verdict::Right { tolerance: Some(t) } => format!(
                "{} ({} ± {})",
                lang.pick("right", "certo"),
                lang.pick("within", "dentro de"),
                lang.num(*t)
            ),
            Verdict::Right { tolerance: None } => lang.pick("right", "certo").to_string(),
            Verdict::Mistake { description, .. } => format!(
                "{}: {description}",
                lang.pick(
                    "wrong — it is what this mistake gives",
                    "errado — é o que dá este erro"
                )
            ),
            Verdict::Wrong => lang
                .pick(
                    "wrong (no known mistake gives it)",
                    "errado (nenhum erro conhecido o dá)",
                )
                .to_string(),
        };
        if !matches!(verdict, Verdict::Right { .. }) {
            WRONG_ANSWER.store(true, Ordering::Relaxed);
        }
        out += &format!("  {} = {}: {line}\n", key.trim(), text.trim());
    }
    Ok(out)
}
