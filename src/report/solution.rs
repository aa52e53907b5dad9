//! A solution: givens, assumptions, steps and answers, in the stable shape of
//! `luz solve --format json`:
//!
//! ```json
//! { "id": "6.19", "title": "…", "statement": "…",
//!   "givens": [ { "name": "Ps", "value": [-2, 1, 2], "unit": "", "meaning": "…",
//!                 "assumed": false } ],
//!   "assumptions": ["…"],
//!   "steps": [ { "text": "…", "formula": "…", "latex": "…", "substituted": "…",
//!                "value": 1.0, "unit": "" } ],
//!   "answers": [ { "key": "t", "name": "t", "value": 1.0, "unit": "", "tolerance": 0.005 } ] }
//! ```
//!
//! A value is one of the kinds of [`Value`]. Numbers are always finite.

use super::formula::Formula;
use super::lang::Lang;
use super::value::Value;
use serde::Serialize;

/// One step of a solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Step {
    /// What is done, in the solution's language.
    pub text: String,
    /// The formula in plain Unicode (empty for a step with none).
    pub formula: String,
    /// The same formula in LaTeX.
    pub latex: String,
    /// The formula with the numbers put in.
    pub substituted: String,
    /// The result.
    pub value: Value,
    /// Its unit (empty when dimensionless).
    pub unit: String,
}

impl Step {
    /// A step that says `text` and computes nothing yet; the setters below fill the rest.
    ///
    /// ```
    /// use luz::report::{Step, Value, formula};
    /// let s = Step::new("Flux is intensity times solid angle.")
    ///     .formula(formula::ISOTROPIC_FLUX)
    ///     .with("4π · 100")
    ///     .value(Value::Number(1256.6), "lm");
    /// assert_eq!(s.unit, "lm");
    /// ```
    #[must_use]
    pub fn new(text: impl Into<String>) -> Self {
        Self {
            text: text.into(),
            formula: String::new(),
            latex: String::new(),
            substituted: String::new(),
            value: Value::None,
            unit: String::new(),
        }
    }

    /// Sets the formula from the catalogue ([`super::formula`]).
    #[must_use]
    pub fn formula(self, f: Formula) -> Self {
        self.math(f.unicode, f.latex)
    }

    /// Sets a formula of this step alone, in Unicode and in LaTeX.
    #[must_use]
    pub fn math(mut self, unicode: &str, latex: &str) -> Self {
        self.formula = unicode.to_string();
        self.latex = latex.to_string();
        self
    }

    /// Sets the formula with the numbers put in.
    #[must_use]
    pub fn with(mut self, substituted: impl Into<String>) -> Self {
        self.substituted = substituted.into();
        self
    }

    /// Sets the result and its unit (`""` when dimensionless).
    #[must_use]
    pub fn value(mut self, value: Value, unit: &str) -> Self {
        self.value = value;
        self.unit = unit.to_string();
        self
    }
}

/// One answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Answer {
    /// A stable identifier, the same in every language and every variant (`distance_1`, `t`):
    /// what quizzes, `luz check` and other programs key on.
    pub key: String,
    /// What it is, in the solution's language (`Φ`, `distance from source 1`).
    pub name: String,
    /// The answer.
    pub value: Value,
    /// Its unit.
    pub unit: String,
    /// How far a numeric answer may be from `value` (in its unit, for each of its numbers) and
    /// still be right: [`answer_tolerance`]. Absent for words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

/// The significant figures an answer is asked to: three, what a student with a calculator
/// gives for the chapter's data, which has one to three.
pub const SIGNIFICANT_FIGURES: i32 = 3;

/// The tolerance of a numeric answer: half a unit in its [`SIGNIFICANT_FIGURES`]-th
/// significant figure, 0.5 · 10^(⌊log₁₀ m⌋ − 2) for the largest magnitude m of its numbers (so
/// relative, about 0.05 % to 0.5 %, and shared by a vector's components); 0.005 for an answer
/// of 0, as for a value of order 1. Never 0; `None` for words and for no value.
///
/// ```
/// use luz::report::{Value, solution::answer_tolerance};
/// assert_eq!(answer_tolerance(&Value::Number(1256.6)), Some(0.5 * 10f64.powi(1)));
/// assert_eq!(answer_tolerance(&Value::Number(4.0)), Some(0.005));
/// assert_eq!(answer_tolerance(&Value::Vector(vec![-0.447, 0.894, 0.0])), Some(0.0005));
/// assert_eq!(answer_tolerance(&Value::Number(0.0)), Some(0.005));
/// assert_eq!(answer_tolerance(&Value::Text("yes".into())), None);
/// ```
#[must_use]
pub fn answer_tolerance(value: &Value) -> Option<f64> {
    if matches!(value, Value::Text(_) | Value::None) || !value.is_finite() {
        return None;
    }
    let m = value.magnitude();
    if m == 0.0 {
        return Some(0.005);
    }
    // ⌊log₁₀ m⌋, corrected where log10 rounds across a power of ten.
    let mut e = m.log10().floor() as i32;
    if 10f64.powi(e) > m {
        e -= 1;
    } else if 10f64.powi(e + 1) <= m {
        e += 1;
    }
    Some(0.5 * 10f64.powi(e - (SIGNIFICANT_FIGURES - 1)))
}

/// One given, as the solution lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GivenLine {
    /// Its name (`I`, `theta`).
    pub name: String,
    /// Its value.
    pub value: Value,
    /// Its unit (empty when dimensionless).
    pub unit: String,
    /// What it is, in the solution's language.
    pub meaning: String,
    /// Whether the statement leaves it out and the solver assumes it.
    pub assumed: bool,
    /// The chapter's value, when this one was changed from it (`--set`, a copied file); absent
    /// from the JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chapter: Option<Value>,
}

/// A whole solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    /// The exercise's id (`6.11`), or the formula's name for `luz calc`.
    pub id: String,
    /// The title.
    pub title: String,
    /// The statement.
    pub statement: String,
    /// The givens, one per line.
    pub givens: Vec<GivenLine>,
    /// What the solver assumed, each naming the `--set` that changes it.
    pub assumptions: Vec<String>,
    /// The steps.
    pub steps: Vec<Step>,
    /// The answers.
    pub answers: Vec<Answer>,
}

impl Solution {
    /// The answer with stable key `key`, if any.
    ///
    /// ```
    /// let s = luz::solver::solve(&luz::solver::builtin("6.8")?, luz::report::Lang::Pt)?;
    /// assert_eq!(s.answer("distance_1").unwrap().value.as_number(), Some(4.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn answer(&self, key: &str) -> Option<&Answer> {
        self.answers.iter().find(|a| a.key == key)
    }

    /// The given called `name`, as the solution lists it, if any.
    #[must_use]
    pub fn given(&self, name: &str) -> Option<&GivenLine> {
        self.givens.iter().find(|g| g.name == name)
    }

    /// `true` if every number in its givens, steps and answers is finite.
    ///
    /// ```
    /// let s = luz::solver::solve(&luz::solver::builtin("6.1")?, luz::report::Lang::En)?;
    /// assert!(s.is_finite());
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.givens.iter().all(|g| g.value.is_finite())
            && self.steps.iter().all(|s| s.value.is_finite())
            && self.answers.iter().all(|a| a.value.is_finite())
    }
}

/// The builder the solvers, the calculator and the tracer's explanation use.
pub(crate) struct Work {
    pub(crate) lang: Lang,
    pub(crate) givens: Vec<GivenLine>,
    pub(crate) assumptions: Vec<String>,
    pub(crate) steps: Vec<Step>,
    pub(crate) answers: Vec<Answer>,
}

impl Work {
    pub(crate) fn new(lang: Lang) -> Self {
        Self {
            lang,
            givens: Vec::new(),
            assumptions: Vec::new(),
            steps: Vec::new(),
            answers: Vec::new(),
        }
    }

    /// The text in the solution's language.
    pub(crate) fn t(&self, en: &str, pt: &str) -> String {
        self.lang.pick(en, pt).to_string()
    }

    /// A number as the solution's language writes it ([`Lang::num`]).
    pub(crate) fn num(&self, x: f64) -> String {
        self.lang.num(x)
    }

    /// [`Lang::numc`].
    pub(crate) fn numc(&self, x: f64) -> String {
        self.lang.numc(x)
    }

    /// A vector as the solution's language writes it ([`Lang::vector`]).
    pub(crate) fn vector(&self, v: &[f64]) -> String {
        self.lang.vector(v)
    }

    /// A 3-vector as the solution's language writes it.
    pub(crate) fn vec3(&self, v: glam::DVec3) -> String {
        self.lang.vector(&v.to_array())
    }

    /// Appends a step, built with [`Step::new`] and its setters.
    pub(crate) fn push(&mut self, step: Step) {
        self.steps.push(step);
    }

    /// A step that states something, with no formula or value.
    pub(crate) fn note(&mut self, text: impl Into<String>) {
        self.push(Step::new(text));
    }

    /// An assumption, stated once, in the solution's list of assumptions.
    pub(crate) fn assume(&mut self, text: String) {
        self.assumptions.push(text);
    }

    /// An inconsistency of the statement, stated as a step.
    pub(crate) fn inconsistency(&mut self, text: String) {
        let label = self.t(
            "The statement is inconsistent: ",
            "O enunciado é inconsistente: ",
        );
        self.note(format!("{label}{text}"));
    }

    /// An answer: its stable `key`, its name in the solution's language, value and unit; the
    /// tolerance follows from the value ([`answer_tolerance`]).
    pub(crate) fn answer(&mut self, key: &str, name: &str, value: Value, unit: &str) {
        self.answers.push(Answer {
            key: key.to_string(),
            name: name.to_string(),
            tolerance: answer_tolerance(&value),
            value,
            unit: unit.to_string(),
        });
    }

    pub(crate) fn finish(self, id: &str, title: String, statement: String) -> Solution {
        Solution {
            id: id.to_string(),
            title,
            statement,
            givens: self.givens,
            assumptions: self.assumptions,
            steps: self.steps,
            answers: self.answers,
        }
    }
}
