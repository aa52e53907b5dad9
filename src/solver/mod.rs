//! The exercise solver: the chapter's 22 exercises solved step by step from the library's own
//! functions, in English or Portuguese.
//!
//! The exercises are data ([`exercise`]): the 22 files of `exercises/` are built into the
//! library, and any other file of the same schema can be solved too. A solution
//! ([`crate::report::Solution`]) is a list of steps — what is done, the formula in Unicode and LaTeX,
//! the formula with the numbers, the value — and the answers; [`crate::report::render`] prints it as text,
//! Markdown, LaTeX or JSON. Where a statement lacks data the solver states its assumption (and
//! the `--set` that changes it); where the givens are inconsistent it says so and goes on with
//! the physically right reading. [`calc`] evaluates single formulas.
//!
//! The solver does no arithmetic of its own beyond arranging numbers: every value comes from
//! [`crate::photometry`], [`crate::optics`], [`crate::local`], [`crate::intersect`],
//! [`crate::radiosity`], [`crate::shading`] or [`crate::shadow`].
//!
//! ```
//! use luz::report::Lang;
//! use luz::report::Value;
//! use luz::solver::{builtin, solve};
//! let s = solve(&builtin("6.8")?, Lang::En)?;
//! assert_eq!(s.answers[0].value, Value::Number(4.0)); // 4 m from the 100 cd source
//! # Ok::<(), luz::Error>(())
//! ```

pub mod calc;
pub mod exercise;
pub mod mistakes;

mod geometry;
mod global;
mod light;
mod local;
mod steps;

use crate::error::{Error, Result};
use crate::report::{GivenLine, Lang, Solution, Value, Work};
use exercise::{Exercise, Inputs, Spec};

type SolveFn = fn(&Inputs, &mut Work) -> Result<()>;

struct Entry {
    id: &'static str,
    file: &'static str,
    specs: &'static [Spec],
    solve: SolveFn,
}

macro_rules! entry {
    ($id:literal, $specs:expr, $f:expr) => {
        Entry {
            id: $id,
            file: include_str!(concat!("../../exercises/", $id, ".json")),
            specs: $specs,
            solve: $f,
        }
    };
}

const ENTRIES: &[Entry] = &[
    entry!("6.1", light::SPECS_6_1, light::ex_6_1),
    entry!("6.2", light::SPECS_6_2, light::ex_6_2),
    entry!("6.3", light::SPECS_6_3, light::ex_6_3),
    entry!("6.4", light::SPECS_6_4, light::ex_6_4),
    entry!("6.5", light::SPECS_6_5, light::ex_6_5),
    entry!("6.6", light::SPECS_6_6, light::ex_6_6),
    entry!("6.7", light::SPECS_6_7, light::ex_6_7),
    entry!("6.8", light::SPECS_6_8, light::ex_6_8),
    entry!("6.9", light::SPECS_6_9, light::ex_6_9),
    entry!("6.10", local::SPECS_6_10, local::ex_6_10),
    entry!("6.11", local::SPECS_6_11, local::ex_6_11),
    entry!("6.12", local::SPECS_6_12, local::ex_6_12),
    entry!("6.13", local::SPECS_6_13, local::ex_6_13),
    entry!("6.14", local::SPECS_6_14, local::ex_6_14),
    entry!("6.15", global::SPECS_6_15, global::ex_6_15),
    entry!("6.16", light::SPECS_6_16, light::ex_6_16),
    entry!("6.17", geometry::SPECS_6_17, geometry::ex_6_17),
    entry!("6.18", geometry::SPECS_6_18, geometry::ex_6_18),
    entry!("6.19", geometry::SPECS_6_19, geometry::ex_6_19),
    entry!("6.20", geometry::SPECS_6_20, geometry::ex_6_20),
    entry!("6.21", geometry::SPECS_6_21, geometry::ex_6_21),
    entry!("6.22", global::SPECS_6_22, global::ex_6_22),
];

/// The ids of the chapter's exercises, in order.
///
/// ```
/// assert_eq!(luz::solver::ids().len(), 22);
/// assert_eq!(luz::solver::ids()[10], "6.11");
/// ```
pub fn ids() -> Vec<&'static str> {
    ENTRIES.iter().map(|e| e.id).collect()
}

fn entry(id: &str) -> Result<&'static Entry> {
    ENTRIES.iter().find(|e| e.id == id).ok_or_else(|| {
        Error::invalid(
            crate::report::Texts::by(|l| format!("{} {id:?}", l.pick("exercise", "exercício"))),
            crate::report::Texts::by(|l| {
                format!(
                    "{} ({})",
                    l.pick(
                        "does not exist; the exercises are 6.1 to 6.22",
                        "não existe; os exercícios são de 6.1 a 6.22"
                    ),
                    ids().join(", ")
                )
            }),
        )
    })
}

/// The built-in exercise with this id (from `exercises/`, compiled into the library).
/// Errors: an unknown id (the message lists the valid ones).
///
/// ```
/// let e = luz::solver::builtin("6.20")?;
/// assert_eq!(e.section, "6.5");
/// assert!(luz::solver::builtin("6.23").is_err());
/// # Ok::<(), luz::Error>(())
/// ```
pub fn builtin(id: &str) -> Result<Exercise> {
    chapter(entry(id)?).cloned()
}

/// The built-in exercise of an entry, parsed and checked once per process (a quiz solves
/// thousands of variants, and each solve compares with the chapter's givens).
fn chapter(e: &Entry) -> Result<&'static Exercise> {
    type Parsed = Vec<(&'static str, Result<Exercise>)>;
    static PARSED: std::sync::OnceLock<Parsed> = std::sync::OnceLock::new();
    let all = PARSED.get_or_init(|| {
        ENTRIES
            .iter()
            .map(|e| {
                let ex = Exercise::from_json(e.file).and_then(|ex| ex.check(e.specs).map(|()| ex));
                (e.id, ex)
            })
            .collect()
    });
    match all.iter().find(|(id, _)| *id == e.id) {
        Some((_, parsed)) => parsed.as_ref().map_err(Clone::clone),
        None => Err(entry(e.id).err().unwrap_or_else(|| {
            Error::invalid(e.id, "is an entry but was not parsed") // every entry is parsed above
        })),
    }
}

/// Solves an exercise (built-in or read from a file) in `lang`. Errors: an id with no solver,
/// givens that do not fit the solver, values outside their domains.
///
/// ```
/// use luz::report::Lang;
/// use luz::solver::{builtin, solve};
/// let s = solve(&builtin("6.19")?, Lang::Pt)?;
/// assert_eq!(s.answers[0].value, luz::report::Value::Text("sim".into()));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn solve(exercise: &Exercise, lang: Lang) -> Result<Solution> {
    let e = entry(&exercise.id)?;
    // The solver computes in the built-in exercise's units: convert a file's givens to them.
    let chapter = chapter(e)?;
    let exercise = exercise.in_units_of(chapter)?;
    let mut s = run(&exercise, e.specs, e.solve, lang)?;
    // The givens changed from the chapter's: marked with its value, and in the statement.
    let changed = changed_givens(&exercise, chapter);
    for line in s.givens.iter_mut() {
        if let Some(c) = chapter
            .given(&line.name)
            .filter(|_| changed.contains(&line.name.as_str()))
        {
            line.chapter = Some(given_value(&c.value));
        }
    }
    s.statement = statement(&exercise, &changed, lang, false);
    Ok(s)
}

/// The names of `exercise`'s givens whose values differ from `chapter`'s.
fn changed_givens<'a>(exercise: &'a Exercise, chapter: &Exercise) -> Vec<&'a str> {
    exercise
        .givens
        .iter()
        .filter(|g| chapter.given(&g.name).is_some_and(|c| c.value != g.value))
        .map(|g| g.name.as_str())
        .collect()
}

/// Exercise 6.21's quadrilateral (a diamond; its first three vertices are the triangle), for
/// the figure.
pub(crate) fn exercise_6_21_quad() -> [glam::DVec2; 4] {
    geometry::QUAD_6_21
}

/// The statement as a quiz gives it, complete on its own: [`solve`]'s statement (the changed
/// givens in it, or in a closing sentence) followed by the values of the givens the chapter
/// leaves out and the solver assumes (a worked example's ray, the coefficients of "broad
/// highlights"), which a student cannot otherwise know.
///
/// ```
/// use luz::report::Lang;
/// let e = luz::solver::builtin("6.18")?;
/// let s = luz::solver::complete_statement(&e, Lang::En)?;
/// assert!(s.contains("Take A = (0, 0, 0)"), "{s}");
/// # Ok::<(), luz::Error>(())
/// ```
pub fn complete_statement(exercise: &Exercise, lang: Lang) -> Result<String> {
    let chapter = chapter(entry(&exercise.id)?)?;
    let exercise = exercise.in_units_of(chapter)?;
    Ok(statement(
        &exercise,
        &changed_givens(&exercise, chapter),
        lang,
        true,
    ))
}

/// The statement with its placeholders filled: `{NAME|text}` is the chapter's `text` while the
/// given NAME keeps the chapter's value, and the given's value (in the statement's units)
/// once it is changed, so that a variant's statement says what its solution solves. A changed
/// given the statement does not mention is added in a closing sentence.
///
/// ```
/// use luz::report::Lang;
/// use luz::solver::{builtin, solve};
/// let mut e = builtin("6.8")?;
/// assert!(solve(&e, Lang::En)?.statement.contains("are 6 m apart"));
/// e.set("D", "10")?;
/// let s = solve(&e, Lang::En)?;
/// assert!(s.statement.contains("are 10 m apart"), "{}", s.statement);
/// # Ok::<(), luz::Error>(())
/// ```
fn statement(exercise: &Exercise, changed: &[&str], lang: Lang, assumed_too: bool) -> String {
    let template = exercise.statement.get(lang);
    let mut out = String::new();
    let mut mentioned = Vec::new();
    let mut rest = template;
    while let Some(i) = rest.find('{') {
        let Some(j) = rest[i..].find('}') else { break };
        let inner = &rest[i + 1..i + j];
        out.push_str(&rest[..i]);
        match inner.split_once('|') {
            Some((name, text)) => {
                mentioned.push(name);
                match exercise.given(name) {
                    Some(g) if changed.contains(&name) => {
                        out.push_str(&given_value(&g.value).inline(lang));
                    }
                    _ => out.push_str(text),
                }
            }
            None => out.push_str(&rest[i..=i + j]),
        }
        rest = &rest[i + j + 1..];
    }
    out.push_str(rest);
    let unmentioned: Vec<String> = exercise
        .givens
        .iter()
        .filter(|g| changed.contains(&g.name.as_str()) && !mentioned.contains(&g.name.as_str()))
        .map(|g| {
            let v = given_value(&g.value);
            let shown = crate::report::render::with_unit(v.inline(lang), &v, &g.unit);
            format!("{} = {shown}", g.name)
        })
        .collect();
    if !unmentioned.is_empty() {
        out += &match lang {
            Lang::En => format!(" (In this variant: {}.)", unmentioned.join(", ")),
            Lang::Pt => format!(" (Nesta variante: {}.)", unmentioned.join("; ")),
        };
    }
    let assumed: Vec<String> = exercise
        .givens
        .iter()
        .filter(|g| {
            // A choice of words (6.5's exit face) is the solver's reading, stated in its
            // assumptions, not a number the student needs.
            assumed_too
                && g.assumed
                && !matches!(g.value, exercise::GivenValue::Text(_))
                && !changed.contains(&g.name.as_str())
                && !mentioned.contains(&g.name.as_str())
        })
        .map(|g| {
            let v = given_value(&g.value);
            let shown = crate::report::render::with_unit(v.inline(lang), &v, &g.unit);
            format!("{} = {shown}", g.name)
        })
        .collect();
    if !assumed.is_empty() {
        out += &match lang {
            Lang::En => format!(" Take {}.", assumed.join(", ")),
            Lang::Pt => format!(" Considere {}.", assumed.join("; ")),
        };
    }
    out
}

/// A given's value as a report value.
fn given_value(v: &exercise::GivenValue) -> Value {
    use exercise::GivenValue;
    match v {
        GivenValue::Number(x) => Value::Number(*x),
        GivenValue::Numbers(v) => Value::Vector(v.clone()),
        GivenValue::Text(t) => Value::Text(t.clone()),
    }
}

/// Checks `exercise` against `specs`, runs `solve` on it and gathers the solution: the path
/// that the exercises and `luz calc` share.
fn run(exercise: &Exercise, specs: &[Spec], solve: SolveFn, lang: Lang) -> Result<Solution> {
    exercise.check(specs)?;
    let inputs = Inputs::new(exercise);
    let mut w = Work::new(lang);
    solve(&inputs, &mut w).map_err(|e| in_the_givens_unit(e, exercise))?;
    let mut s = w.finish(
        &exercise.id,
        exercise.title.get(lang).to_string(),
        exercise.statement.get(lang).to_string(),
    );
    s.givens = givens(exercise, lang);
    // A result that overflowed is refused here, naming the step and the given to blame, so
    // that no caller of the library receives a non-finite number.
    crate::report::render::check_finite(&s)?;
    Ok(s)
}

/// A refused angle as the user gave it: the library checks angles in radians, but a given in
/// degrees is named with its degrees (`theta = 100° (1.74533 rad) is out of range…`).
fn in_the_givens_unit(e: crate::Error, exercise: &Exercise) -> crate::Error {
    match e {
        crate::Error::Domain {
            name,
            value,
            expected,
        } if exercise.given(name).is_some_and(|g| g.unit == "deg") => crate::Error::Invalid {
            location: crate::report::Texts::same(name),
            problem: crate::report::Texts::by(|l| {
                format!(
                    "{}° ({} rad) {} {}",
                    l.num(value.to_degrees()),
                    l.num(value),
                    l.pick(
                        "is out of range: expected",
                        "está fora do domínio: esperado"
                    ),
                    crate::report::messages::phrase(expected, l)
                )
            }),
        },
        other => other,
    }
}

/// The givens with their meanings, one per line of the solution.
fn givens(exercise: &Exercise, lang: Lang) -> Vec<GivenLine> {
    exercise
        .givens
        .iter()
        .map(|g| GivenLine {
            name: g.name.clone(),
            value: given_value(&g.value),
            unit: g.unit.clone(),
            meaning: g.meaning.get(lang).to_string(),
            assumed: g.assumed,
            chapter: None,
        })
        .collect()
}

/// All 22 built-in exercises, solved in `lang`: the answer key.
///
/// ```
/// let key = luz::solver::answer_key(luz::report::Lang::En)?;
/// assert_eq!(key.len(), 22);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn answer_key(lang: Lang) -> Result<Vec<Solution>> {
    ENTRIES
        .iter()
        .map(|e| solve(&builtin(e.id)?, lang))
        .collect()
}
