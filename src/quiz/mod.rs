//! Per-student variants of the exercises, drawn from a seed, and the quiz formats built from
//! them: Moodle XML ([`moodle`]), GIFT ([`gift`]), and an exam sheet with its matching key in
//! LaTeX or Markdown ([`sheet`]).
//!
//! A variant is an exercise whose givens with a [`Draw`](crate::solver::exercise::Draw) are
//! drawn from their ranges, solved by the solver like any other exercise, and kept only if its
//! solution meets the exercise's [`Condition`]s (otherwise drawn again, and counted). The
//! draws of variant v of exercise X under seed S come from a SplitMix64 stream seeded with
//! the 64-bit FNV-1a hash of the text `S/X/v` ([`stream_seed`]): the same on every machine
//! and every version of luz, and independent of which other exercises or how many variants
//! are asked for, so variant 3 of 6.8 is the same in the exam, its key and the Moodle file.
//!
//! ```
//! use luz::quiz::draw;
//! use luz::report::Lang;
//! let e = luz::solver::builtin("6.8")?;
//! let a = draw(&e, 2027, 3, Lang::En)?;
//! let b = draw(&e, 2027, 3, Lang::En)?;
//! assert_eq!(a.exercise, b.exercise); // the same seed, the same variant
//! assert_ne!(a.exercise, draw(&e, 2027, 4, Lang::En)?.exercise);
//! # Ok::<(), luz::Error>(())
//! ```

pub mod gift;
pub mod moodle;
pub mod sheet;

use crate::error::{Error, Result};
use crate::report::{Lang, Solution, Texts, Value};
use crate::rng::SplitMix64;
use crate::solver::exercise::{Condition, Exercise, GivenValue};
use crate::solver::mistakes::{Mistake, mistakes};
use serde::Serialize;

/// How many draws a variant may take before the exercise's ranges are judged unable to meet
/// its conditions.
pub const MAX_DRAWS: u32 = 1000;

/// One drawn variant of an exercise, solved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variant {
    /// The quiz's seed.
    pub seed: u64,
    /// The variant's number, from 1.
    pub number: u32,
    /// The exercise with its drawn givens.
    pub exercise: Exercise,
    /// Its solution, in the quiz's language.
    pub solution: Solution,
    /// How many draws were refused by the conditions before this one.
    pub redrawn: u32,
    /// The known wrong answers of this variant.
    pub mistakes: Vec<Mistake>,
}

/// The seed of the stream that draws variant `number` of exercise `id` under `seed`: the
/// 64-bit FNV-1a hash (offset basis 0xcbf29ce484222325, prime 0x100000001b3) of the UTF-8 text
/// `seed/id/number` in decimal.
///
/// ```
/// // FNV-1a of "" is the offset basis; of "a", 0xaf63dc4c8601ec8c (the published test vector).
/// assert_eq!(luz::quiz::fnv1a(b"a"), 0xaf63dc4c8601ec8c);
/// assert_eq!(luz::quiz::stream_seed(2027, "6.8", 3), luz::quiz::fnv1a(b"2027/6.8/3"));
/// ```
#[must_use]
pub fn stream_seed(seed: u64, id: &str, number: u32) -> u64 {
    fnv1a(format!("{seed}/{id}/{number}").as_bytes())
}

/// The 64-bit FNV-1a hash of `bytes` (Fowler, Noll and Vo).
#[must_use]
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// A uniform integer in 0..n (n ≥ 1), by rejection so that no value is favoured.
fn below(rng: &mut SplitMix64, n: u64) -> u64 {
    let zone = u64::MAX - u64::MAX % n;
    loop {
        let x = rng.next_u64();
        if x < zone {
            return x % n;
        }
    }
}

/// The exercise with each given that has a draw replaced by values drawn from `rng` (its
/// numbers in the order of the file); the rest unchanged.
fn drawn(base: &Exercise, rng: &mut SplitMix64) -> Exercise {
    let mut e = base.clone();
    for g in &mut e.givens {
        let Some(d) = g.draw else { continue };
        let mut one = || d.value(below(rng, d.count()));
        match &mut g.value {
            GivenValue::Number(x) => *x = one(),
            GivenValue::Numbers(v) => v.iter_mut().for_each(|x| *x = one()),
            GivenValue::Text(_) => {}
        }
        g.assumed = false;
    }
    e
}

/// The first condition `s` fails, if any: its answer missing, not numeric, or a number outside
/// [min, max].
pub(crate) fn failed<'a>(s: &Solution, conditions: &'a [Condition]) -> Option<&'a Condition> {
    conditions.iter().find(|c| {
        let Some(a) = s.answer(&c.answer) else {
            return true;
        };
        if !matches!(
            a.value,
            Value::Number(_) | Value::Vector(_) | Value::Points(_)
        ) {
            return true;
        }
        a.value
            .numbers()
            .any(|x| c.min.is_some_and(|m| x < m) || c.max.is_some_and(|m| x > m) || !x.is_finite())
    })
}

/// Why a draw was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// The solver refused the givens (a zero vector, a value out of its domain).
    Unsolvable(Error),
    /// The solution fails a condition: its meaning.
    Condition(Texts),
    /// The solution holds a number that is not finite.
    NotFinite,
}

impl Refusal {
    /// What the refusals of one kind share, for counting them together: the condition, or the
    /// input the solver refused (not its value, which varies from draw to draw).
    fn kind(&self, lang: Lang) -> String {
        match self {
            Refusal::Condition(t) => {
                format!("{} {}", lang.pick("fails:", "não atende:"), t.get(lang))
            }
            Refusal::NotFinite => lang
                .pick("a number overflows", "um número transborda")
                .into(),
            Refusal::Unsolvable(e) => {
                let what = match e {
                    Error::Domain { name, .. } | Error::ZeroVector { name } => (*name).to_string(),
                    Error::Degenerate { what } => {
                        crate::report::messages::phrase(what, lang).into()
                    }
                    Error::Invalid { location, .. } => location.get(lang).to_string(),
                };
                format!(
                    "{} {what}",
                    lang.pick("refused by the solver:", "recusado pelo resolvedor:")
                )
            }
        }
    }
}

/// Draws until a draw is solvable and meets the conditions; returns the kept variant's
/// exercise and English solution and each refused draw's reason.
fn draw_kept(
    base: &Exercise,
    seed: u64,
    number: u32,
    mut refused: impl FnMut(Refusal),
) -> Result<(Exercise, Solution, u32)> {
    let mut rng = SplitMix64(stream_seed(seed, &base.id, number));
    let mut last = None;
    for attempt in 0..MAX_DRAWS {
        let e = drawn(base, &mut rng);
        match crate::solver::solve(&e, Lang::En) {
            Ok(s) => match failed(&s, &base.conditions) {
                None if s.is_finite() => return Ok((e, s, attempt)),
                None => refused(Refusal::NotFinite),
                Some(c) => {
                    last = Some(c.meaning.clone());
                    refused(Refusal::Condition(c.meaning.clone()));
                }
            },
            Err(err) => refused(Refusal::Unsolvable(err)),
        }
    }
    let id = base.id.clone();
    Err(Error::invalid(
        Texts::by(|l| format!("{} {id}", l.pick("exercise", "exercício"))),
        Texts::by(|l| {
            let why = last
                .as_ref()
                .map_or(String::new(), |m| format!(" ({})", m.get(l)));
            match l {
                Lang::En => format!(
                    "no draw among {MAX_DRAWS} met its conditions{why}: widen the givens' draw ranges"
                ),
                Lang::Pt => format!(
                    "nenhum de {MAX_DRAWS} sorteios atendeu às condições{why}: alargue os intervalos de sorteio dos dados"
                ),
            }
        }),
    ))
}

/// Variant `number` (from 1) of `base` under `seed`, solved in `lang`, with its known
/// mistakes. Errors: no draw among [`MAX_DRAWS`] meets the conditions (the message names the
/// exercise and the last condition that failed).
pub fn draw(base: &Exercise, seed: u64, number: u32, lang: Lang) -> Result<Variant> {
    let (exercise, english, redrawn) = draw_kept(base, seed, number, |_| {})?;
    let mut solution = match lang {
        Lang::En => english,
        Lang::Pt => crate::solver::solve(&exercise, lang)?,
    };
    // A quiz's statement gives every value the student needs, the assumed ones too.
    solution.statement = crate::solver::complete_statement(&exercise, lang)?;
    // A variant is a problem of its own: its givens are not marked as changed from the chapter.
    for g in &mut solution.givens {
        g.chapter = None;
    }
    let mistakes = mistakes(&exercise, &solution, lang);
    Ok(Variant {
        seed,
        number,
        exercise,
        solution,
        redrawn,
        mistakes,
    })
}

/// Variants 1..=`count` of each exercise of `ids` (built-in ids), exercise by exercise.
///
/// ```
/// let q = luz::quiz::variants(7, 2, &["6.1", "6.19"], luz::report::Lang::Pt)?;
/// assert_eq!(q.len(), 4);
/// assert_eq!((q[3].exercise.id.as_str(), q[3].number), ("6.19", 2));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn variants(seed: u64, count: u32, ids: &[&str], lang: Lang) -> Result<Vec<Variant>> {
    use rayon::prelude::*;
    let bases = ids
        .iter()
        .map(|id| crate::solver::builtin(id))
        .collect::<Result<Vec<_>>>()?;
    // Each variant has its own stream, so drawing them in parallel changes nothing.
    let jobs: Vec<(&Exercise, u32)> = bases
        .iter()
        .flat_map(|b| (1..=count).map(move |v| (b, v)))
        .collect();
    jobs.par_iter()
        .map(|&(base, v)| draw(base, seed, v, lang))
        .collect()
}

/// How many draws the conditions refused, per exercise with any (`6.17: 12, 6.18: 30`), or
/// "none": what each quiz file states in a comment, for the instructor.
///
/// ```
/// let q = luz::quiz::variants(1, 5, &["6.1", "6.17"], luz::report::Lang::En)?;
/// let n: u32 = q.iter().filter(|v| v.exercise.id == "6.17").map(|v| v.redrawn).sum();
/// let summary = luz::quiz::redrawn_summary(&q, luz::report::Lang::En);
/// assert_eq!(summary, if n == 0 { "none".to_string() } else { format!("6.17: {n}") });
/// # Ok::<(), luz::Error>(())
/// ```
#[must_use]
pub fn redrawn_summary(variants: &[Variant], lang: Lang) -> String {
    let mut per: Vec<(&str, u32)> = Vec::new();
    for v in variants.iter().filter(|v| v.redrawn > 0) {
        match per.iter_mut().find(|(id, _)| *id == v.exercise.id) {
            Some((_, n)) => *n += v.redrawn,
            None => per.push((&v.exercise.id, v.redrawn)),
        }
    }
    if per.is_empty() {
        return lang.pick("none", "nenhum").into();
    }
    per.iter()
        .map(|(id, n)| format!("{id}: {n}"))
        .collect::<Vec<_>>()
        .join(lang.list_separator())
}

/// The comment every quiz file opens with: the seed, the variants, the refused draws.
pub(crate) fn header(variants: &[Variant], lang: Lang) -> String {
    let seed = variants.first().map_or(0, |v| v.seed);
    let count = variants.iter().map(|v| v.number).max().unwrap_or(0);
    format!(
        "luz quiz — {} {seed}, {count} {}; {}: {}",
        lang.pick("seed", "semente"),
        lang.pick("variants per exercise", "variantes por exercício"),
        lang.pick(
            "draws refused (degenerate) and drawn again",
            "sorteios recusados (degenerados) e refeitos"
        ),
        redrawn_summary(variants, lang)
    )
}

/// `write` applied to each variant, on all cores, in order.
pub(crate) fn in_parallel(
    variants: &[Variant],
    write: impl Fn(&Variant) -> String + Sync + Send,
) -> Vec<String> {
    use rayon::prelude::*;
    variants.par_iter().map(write).collect()
}

/// The range of one numeric answer over a stress run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AnswerRange {
    /// The answer's key.
    pub key: String,
    /// The least of its numbers over the kept draws.
    pub min: f64,
    /// The greatest.
    pub max: f64,
    /// Its unit.
    pub unit: String,
}

/// How many draws were refused for one reason.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefusalCount {
    /// The reason.
    pub reason: String,
    /// How many draws.
    pub count: u32,
    /// The first such draw's message, for an example.
    pub example: String,
}

/// What `luz quiz --stress N` reports for one exercise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stress {
    /// The exercise.
    pub id: String,
    /// Variants kept.
    pub variants: u32,
    /// Draws refused, in all.
    pub redrawn: u32,
    /// Each kind of refused draw (the condition it failed, or the input the solver refused),
    /// in `lang`, with how many were refused so and the first one's message.
    pub refusals: Vec<RefusalCount>,
    /// The range of each numeric answer.
    pub answers: Vec<AnswerRange>,
}

/// Draws variants 1..=`count` of `base` under `seed` and reports each numeric answer's range
/// and every refused (degenerate) draw, as R/exams' stress test does.
///
/// ```
/// let s = luz::quiz::stress(&luz::solver::builtin("6.8")?, 1, 50, luz::report::Lang::En)?;
/// let d1 = s.answers.iter().find(|a| a.key == "distance_1").unwrap();
/// assert!(0.0 < d1.min && d1.max < 20.0); // between the lamps, which are 2 to 20 m apart
/// # Ok::<(), luz::Error>(())
/// ```
pub fn stress(base: &Exercise, seed: u64, count: u32, lang: Lang) -> Result<Stress> {
    let mut refusals: Vec<RefusalCount> = Vec::new();
    let mut answers: Vec<AnswerRange> = Vec::new();
    let mut redrawn = 0;
    for v in 1..=count {
        let (_, s, r) = draw_kept(base, seed, v, |why| {
            let reason = why.kind(lang);
            match refusals.iter_mut().find(|c| c.reason == reason) {
                Some(c) => c.count += 1,
                None => refusals.push(RefusalCount {
                    example: match &why {
                        Refusal::Unsolvable(e) => e.message(lang),
                        _ => reason.clone(),
                    },
                    reason,
                    count: 1,
                }),
            }
        })?;
        redrawn += r;
        for a in s.answers.iter().filter(|a| a.tolerance.is_some()) {
            let (lo, hi) = a
                .value
                .numbers()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                    (l.min(x), h.max(x))
                });
            match answers.iter_mut().find(|r| r.key == a.key) {
                Some(r) => {
                    r.min = r.min.min(lo);
                    r.max = r.max.max(hi);
                }
                None => answers.push(AnswerRange {
                    key: a.key.clone(),
                    min: lo,
                    max: hi,
                    unit: a.unit.clone(),
                }),
            }
        }
    }
    Ok(Stress {
        id: base.id.clone(),
        variants: count,
        redrawn,
        refusals,
        answers,
    })
}

/// The numbers of an answer value that a quiz grades, with a label for each where the value
/// has several (the components x, y, z of a point, the labels of named values); empty for
/// words, matrices and no value.
#[must_use]
pub fn graded_numbers(value: &Value) -> Vec<(String, f64)> {
    match value {
        Value::Number(x) => vec![(String::new(), *x)],
        Value::Vector(v) => {
            let names = ["x", "y", "z", "w"];
            v.iter()
                .enumerate()
                .map(|(i, x)| {
                    (
                        names.get(i).map_or(format!("{}", i + 1), |n| (*n).into()),
                        *x,
                    )
                })
                .collect()
        }
        Value::Points(p) => p
            .iter()
            .flat_map(|l| {
                let many = l.value.len() > 1;
                l.value.iter().enumerate().map(move |(i, x)| {
                    let label = if many {
                        format!("{} {}", l.label, i + 1)
                    } else {
                        l.label.clone()
                    };
                    (label, *x)
                })
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// A number for a quiz file: at most 6 significant figures, the decimal point, no exponent
/// (what Moodle's and GIFT's numeric answers read), and no `-0`.
///
/// ```
/// use luz::quiz::plain_number;
/// assert_eq!(plain_number(1256.6370614359173), "1256.64");
/// assert_eq!(plain_number(2e8), "200000000");
/// assert_eq!(plain_number(-0.4472135954999579), "-0.447214");
/// assert_eq!(plain_number(1.5e-7), "0.00000015");
/// assert_eq!(plain_number(-0.0), "0");
/// ```
#[must_use]
pub fn plain_number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let e = x.abs().log10().floor() as i32;
    let decimals = (5 - e).clamp(0, 20) as usize;
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}
