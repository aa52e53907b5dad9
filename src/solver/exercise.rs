//! The exercises as data: the schema of `exercises/6.N.json`, its validation, and the givens
//! with their units (including the `--set NAME=VALUE` overrides).
//!
//! A file:
//!
//! ```json
//! { "id": "6.1", "section": "6.1",
//!   "title":     { "en": "…", "pt": "…" },
//!   "statement": { "en": "…", "pt": "…" },
//!   "givens": [ { "name": "I", "value": 100, "unit": "cd",
//!                 "meaning": { "en": "…", "pt": "…" }, "assumed": false } ],
//!   "asked":     { "en": "…", "pt": "…" } }
//! ```
//!
//! A given's value is a number, a list of numbers (a point or a vector) or a string (a choice).
//! `assumed: true` marks a value the statement does not give, which the solver states as an
//! assumption. Each exercise's solver declares the givens it needs and their kinds; a file that
//! lacks one, adds an unknown one, or gives one of the wrong kind or unit is refused with a
//! message naming it.

use crate::error::{Error, Result};
use crate::report::{Lang, Texts};
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// A given's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum GivenValue {
    /// A number (in the given's unit).
    Number(f64),
    /// A point, a vector, or a list of numbers.
    Numbers(Vec<f64>),
    /// A choice among named alternatives.
    Text(String),
}

/// One given of an exercise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Given {
    /// Its name, as the formulas write it (`I`, `theta`, `n1`).
    pub name: String,
    /// Its value.
    pub value: GivenValue,
    /// Its unit (`deg`, `rad`, `m`, `cd`, `lm`, `lux`, `m/s`, or empty).
    #[serde(default)]
    pub unit: String,
    /// What it is.
    pub meaning: Texts,
    /// Whether the statement leaves it out and the solver assumes it.
    #[serde(default)]
    pub assumed: bool,
    /// How `luz quiz` draws it for a variant; a given without one keeps its value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub draw: Option<Draw>,
}

/// The values a quiz may draw for a given, in its unit: min, min + step, …, up to max, each
/// equally likely (every number of a list drawn alike, independently). The range is what keeps
/// the problem meaningful; what a draw must also satisfy is the exercise's [`Condition`]s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Draw {
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
    /// The spacing of the values (> 0), which also fixes their decimals.
    pub step: f64,
}

impl Draw {
    /// The most values a range may hold.
    pub const MAX_VALUES: f64 = 1e6;

    /// How many values the range holds, ⌊(max − min)/step⌋ + 1 (with a 10⁻⁹ step of slack
    /// for rounding).
    ///
    /// ```
    /// use luz::solver::exercise::Draw;
    /// assert_eq!(Draw { min: 0.1, max: 0.9, step: 0.1 }.count(), 9);
    /// ```
    #[must_use]
    pub fn count(&self) -> u64 {
        ((self.max - self.min) / self.step + 1e-9).floor() as u64 + 1
    }

    /// The k-th value, min + k·step, rounded to the step's decimals (so 0.1 + 2·0.1 is 0.3).
    ///
    /// ```
    /// use luz::solver::exercise::Draw;
    /// let d = Draw { min: 0.1, max: 0.9, step: 0.1 };
    /// assert_eq!(d.value(2), 0.3);
    /// assert_eq!(Draw { min: 10.0, max: 500.0, step: 10.0 }.value(3), 40.0);
    /// ```
    #[must_use]
    pub fn value(&self, k: u64) -> f64 {
        let x = self.min + k as f64 * self.step;
        let decimals = (0..=12)
            .find(|&d| {
                let scaled = self.step * 10f64.powi(d);
                (scaled - scaled.round()).abs() < 1e-9 * scaled.max(1.0)
            })
            .unwrap_or(12);
        let p = 10f64.powi(decimals);
        (x * p).round() / p
    }

    /// `Ok` for finite min ≤ max, a step > 0 and at most [`Draw::MAX_VALUES`] values.
    fn check(&self, location: impl Fn() -> Texts) -> Result<()> {
        let ok = [self.min, self.max, self.step]
            .iter()
            .all(|x| x.is_finite())
            && self.step > 0.0
            && self.min <= self.max
            && (self.max - self.min) / self.step < Self::MAX_VALUES;
        if ok {
            return Ok(());
        }
        Err(Error::invalid(
            location(),
            Texts::by(|l| {
                format!(
                    "{} min {}, max {}, step {}",
                    l.pick(
                        "needs finite min ≤ max, a step > 0 and at most 1000000 values; it has",
                        "precisa de min ≤ max finitos, passo > 0 e no máximo 1000000 valores; tem"
                    ),
                    l.num(self.min),
                    l.num(self.max),
                    l.num(self.step)
                )
            }),
        ))
    }
}

/// What a drawn variant's solution must satisfy to be kept (the ray still meets the plane, the
/// lamps are apart…): its answer `answer` is present and numeric, with every number in
/// [min, max] where they are given. A draw that fails is drawn again. Conditions read only
/// numbers, so they hold or fail alike in every language.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// The answer's key ([`crate::report::Answer::key`]).
    pub answer: String,
    /// The least each of its numbers may be.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// The greatest each of its numbers may be.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// What the condition keeps, for reports (`the ray meets the plane`).
    pub meaning: Texts,
}

/// An exercise as its file describes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    /// `6.1` to `6.22`.
    pub id: String,
    /// The section of the chapter it belongs to.
    pub section: String,
    /// A one-line title.
    pub title: Texts,
    /// The statement, faithful to the chapter's givens and questions.
    pub statement: Texts,
    /// The givens.
    pub givens: Vec<Given>,
    /// What is asked.
    pub asked: Texts,
    /// What a drawn variant must satisfy (see [`Draw`] for the givens' ranges).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub conditions: Vec<Condition>,
}

/// The kind of value a solver expects for a given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A plain number.
    Number,
    /// An angle, in `deg` or `rad`.
    Angle,
    /// A list of exactly this many numbers.
    Numbers(usize),
    /// One of these words.
    Choice(&'static [&'static str]),
}

/// A solver's declaration of one given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Spec {
    /// The given's name.
    pub name: &'static str,
    /// What kind of value it must be.
    pub kind: Kind,
}

/// Shorthand for a [`Spec`].
pub(crate) const fn spec(name: &'static str, kind: Kind) -> Spec {
    Spec { name, kind }
}

/// A physical dimension's name in both languages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Dimension {
    en: &'static str,
    pt: &'static str,
}

const ANGLE: Dimension = Dimension {
    en: "angle",
    pt: "ângulo",
};
const LENGTH: Dimension = Dimension {
    en: "length",
    pt: "comprimento",
};

/// The dimension of a unit and its factor to the dimension's base unit, for converting
/// `--set` values.
fn dimension(unit: &str) -> Option<(Dimension, f64)> {
    let d = |en, pt| Dimension { en, pt };
    Some(match unit {
        "deg" | "°" => (ANGLE, std::f64::consts::PI / 180.0),
        "rad" => (ANGLE, 1.0),
        "m" => (LENGTH, 1.0),
        "cm" => (LENGTH, 0.01),
        "mm" => (LENGTH, 0.001),
        "km" => (LENGTH, 1000.0),
        "cd" => (d("intensity", "intensidade"), 1.0),
        "lm" => (d("flux", "fluxo"), 1.0),
        "lux" | "lx" => (d("illuminance", "iluminância"), 1.0),
        "m/s" => (d("speed", "velocidade"), 1.0),
        "sr" => (d("solid angle", "ângulo sólido"), 1.0),
        _ => return None,
    })
}

/// Every unit [`dimension`] knows, for messages.
const UNITS: [&str; 12] = [
    "deg", "°", "rad", "m", "cm", "mm", "km", "cd", "lm", "lux", "m/s", "sr",
];

/// "exercise 6.1", where an error is.
fn exercise_location(id: &str) -> Texts {
    Texts::by(|l| format!("{} {id}", l.pick("exercise", "exercício")))
}

/// "exercise 6.1 given "I"", where an error is.
fn given_location(id: &str, name: &str) -> Texts {
    Texts::by(|l| {
        format!(
            "{} {id}, {} {name:?}",
            l.pick("exercise", "exercício"),
            l.pick("given", "dado")
        )
    })
}

impl Exercise {
    /// Reads an exercise from its JSON text. Errors name the line and column (and the field,
    /// from serde) of a malformed file.
    ///
    /// ```
    /// use luz::solver::exercise::Exercise;
    /// let e = Exercise::from_json(r#"{"id": "6.1"}"#).unwrap_err();
    /// assert!(e.to_string().contains("section"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self> {
        crate::report::messages::from_json_at(
            text,
            Texts::by(|l| l.pick("exercise file", "arquivo de exercício").into()),
        )
    }

    /// Checks the givens against a solver's specs: each spec present once with a value of its
    /// kind (angles in `deg` or `rad`, finite numbers), and no given the solver does not use.
    pub(crate) fn check(&self, specs: &[Spec]) -> Result<()> {
        let names: Vec<&str> = specs.iter().map(|s| s.name).collect();
        for g in &self.givens {
            if !names.contains(&g.name.as_str()) {
                return Err(Error::invalid(
                    given_location(&self.id, &g.name),
                    Texts::by(|l| {
                        format!(
                            "{} {})",
                            l.pick(
                                "is not a given of this exercise (expected:",
                                "não é um dado deste exercício (esperados:"
                            ),
                            names.join(", ")
                        )
                    }),
                ));
            }
        }
        for s in specs {
            let found: Vec<&Given> = self.givens.iter().filter(|g| g.name == s.name).collect();
            let g = match found.as_slice() {
                [g] => *g,
                [] => {
                    return Err(Error::invalid(
                        exercise_location(&self.id),
                        Texts::by(|l| {
                            format!(
                                "{} {:?}",
                                l.pick("lacks the given", "não tem o dado"),
                                s.name
                            )
                        }),
                    ));
                }
                _ => {
                    return Err(Error::invalid(
                        exercise_location(&self.id),
                        Texts::by(|l| match l {
                            Lang::En => format!("gives {:?} more than once", s.name),
                            Lang::Pt => format!("dá {:?} mais de uma vez", s.name),
                        }),
                    ));
                }
            };
            check_value(&self.id, g, s.kind)?;
            if let Some(d) = &g.draw {
                let location = || {
                    Texts::by(|l| {
                        format!(
                            "{}, {}",
                            given_location(&self.id, &g.name).get(l),
                            l.pick("draw", "sorteio")
                        )
                    })
                };
                if matches!(g.value, GivenValue::Text(_)) {
                    return Err(Error::invalid(
                        location(),
                        Texts::by(|l| {
                            l.pick(
                                "is for numbers; this given is a choice of words",
                                "é para números; este dado é uma escolha de palavras",
                            )
                            .into()
                        }),
                    ));
                }
                d.check(location)?;
            }
        }
        Ok(())
    }

    /// The exercise with each given in the unit `reference` (the built-in exercise of the same
    /// id) gives it in, converted where the file uses another unit of the same kind (`900 cm`
    /// → `9 m`, `0.5 rad` → `28.6… deg`), so that the solver, which computes in the reference's
    /// units, never reads a length in centimetres as metres. A given the reference lacks is left
    /// for [`Exercise::check`] to refuse. Errors: a unit of another kind, an unknown unit, or a
    /// unit on a dimensionless given, naming the given, its unit and the units accepted.
    ///
    /// ```
    /// use luz::solver::{builtin, exercise::{Exercise, GivenValue}};
    /// let chapter = builtin("6.8")?;
    /// let mut copy = chapter.clone();
    /// let d = copy.givens.iter_mut().find(|g| g.name == "D").unwrap();
    /// (d.value, d.unit) = (GivenValue::Number(900.0), "cm".into());
    /// let converted = copy.in_units_of(&chapter)?;
    /// assert_eq!(converted.given("D").unwrap().value, GivenValue::Number(9.0));
    /// assert_eq!(converted.given("D").unwrap().unit, "m");
    /// copy.givens.iter_mut().find(|g| g.name == "D").unwrap().unit = "lux".into();
    /// assert!(copy.in_units_of(&chapter).is_err()); // a distance in lux
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn in_units_of(&self, reference: &Exercise) -> Result<Exercise> {
        let mut out = self.clone();
        for g in &mut out.givens {
            let Some(r) = reference.given(&g.name) else {
                continue;
            };
            if g.unit == r.unit {
                continue;
            }
            let (from, to) = (dimension(&g.unit), dimension(&r.unit));
            match (from, to) {
                (Some((df, ff)), Some((dt, ft))) if df == dt => {
                    let k = ff / ft;
                    match &mut g.value {
                        GivenValue::Number(x) => *x *= k,
                        GivenValue::Numbers(v) => v.iter_mut().for_each(|x| *x *= k),
                        GivenValue::Text(_) => {}
                    }
                    g.unit = r.unit.clone();
                }
                _ => {
                    let (unit, want) = (g.unit.clone(), r.unit.clone());
                    let accepted: Vec<&str> = match to {
                        Some((dt, _)) => UNITS
                            .iter()
                            .copied()
                            .filter(|u| dimension(u).is_some_and(|(d, _)| d == dt))
                            .collect(),
                        None => Vec::new(),
                    };
                    return Err(Error::invalid(
                        given_location(&self.id, &g.name),
                        Texts::by(|l| match (to, l) {
                            (Some((dt, _)), Lang::En) => format!(
                                "has unit {unit:?}, not a unit of {}: give it in {}",
                                dt.en,
                                accepted.join(", ")
                            ),
                            (Some((dt, _)), Lang::Pt) => format!(
                                "tem unidade {unit:?}, que não é de {}: dê-o em {}",
                                dt.pt,
                                accepted.join(", ")
                            ),
                            (None, Lang::En) if want.is_empty() => {
                                format!("has unit {unit:?}, but it is a pure number: give no unit")
                            }
                            (None, Lang::Pt) if want.is_empty() => format!(
                                "tem unidade {unit:?}, mas é um número puro: não dê unidade"
                            ),
                            (None, Lang::En) => format!("has unit {unit:?}: expected {want:?}"),
                            (None, Lang::Pt) => {
                                format!("tem unidade {unit:?}: esperado {want:?}")
                            }
                        }),
                    ));
                }
            }
        }
        Ok(out)
    }

    /// The given called `name`, if any.
    ///
    /// ```
    /// use luz::solver::builtin;
    /// let e = builtin("6.1")?;
    /// assert_eq!(e.given("I").unwrap().unit, "cd");
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn given(&self, name: &str) -> Option<&Given> {
        self.givens.iter().find(|g| g.name == name)
    }

    /// Applies `NAME=VALUE` overrides. A value may carry a unit compatible with the given's
    /// (`theta=0.7854rad` for a given in degrees, `d=30cm` for one in metres); vectors are
    /// written `x,y,z` (or `[x,y,z]`). Errors: an unknown name (the message lists the valid
    /// ones), a malformed value, an incompatible unit.
    ///
    /// ```
    /// use luz::solver::{builtin, exercise::GivenValue};
    /// let mut e = builtin("6.5")?;
    /// e.set("theta", "0.5rad")?;
    /// let GivenValue::Number(deg) = e.given("theta").unwrap().value else { unreachable!() };
    /// assert!((deg - 0.5f64.to_degrees()).abs() < 1e-12);
    /// assert!(e.set("thta", "1").unwrap_err().to_string().contains("theta"));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn set(&mut self, name: &str, value: &str) -> Result<()> {
        self.set_in(name, value, Lang::En)
    }

    /// [`Exercise::set`] as a user of `lang` writes the value: the decimal point always; in
    /// Portuguese also a decimal comma in a single number (`n=1,5`) and, in a vector, `;`
    /// between the components (`N=0,5; 1; 0`).
    ///
    /// ```
    /// use luz::report::Lang;
    /// use luz::solver::{builtin, exercise::GivenValue};
    /// let mut e = builtin("6.4")?;
    /// e.set_in("n", "1,25", Lang::Pt)?;
    /// assert_eq!(e.given("n").unwrap().value, GivenValue::Number(1.25));
    /// assert!(e.set_in("n", "1,25", Lang::En).is_err());
    /// let mut e = builtin("6.19")?;
    /// e.set_in("d", "0,5; 0; -1", Lang::Pt)?;
    /// assert_eq!(e.given("d").unwrap().value, GivenValue::Numbers(vec![0.5, 0.0, -1.0]));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn set_in(&mut self, name: &str, value: &str, lang: Lang) -> Result<()> {
        let names: Vec<String> = self.givens.iter().map(|g| g.name.clone()).collect();
        let id = self.id.clone();
        let g = self
            .givens
            .iter_mut()
            .find(|g| g.name == name)
            .ok_or_else(|| {
                Error::invalid(
                    format!("--set {name}"),
                    Texts::by(|l| match l {
                        Lang::En => format!(
                            "exercise {id} has no given {name:?}; its givens are {}",
                            names.join(", ")
                        ),
                        Lang::Pt => format!(
                            "o exercício {id} não tem o dado {name:?}; seus dados são {}",
                            names.join(", ")
                        ),
                    }),
                )
            })?;
        g.value = parse_value(name, value, &g.unit, &g.value, lang)?;
        g.assumed = false;
        Ok(())
    }
}

fn check_value(id: &str, g: &Given, kind: Kind) -> Result<()> {
    let bad =
        |en: String, pt: String| Error::invalid(given_location(id, &g.name), Texts { en, pt });
    match (kind, &g.value) {
        (Kind::Number, GivenValue::Number(x)) if x.is_finite() => Ok(()),
        (Kind::Angle, GivenValue::Number(x)) if x.is_finite() => {
            if g.unit == "deg" || g.unit == "rad" {
                Ok(())
            } else {
                Err(bad(
                    format!("has unit {:?}; an angle needs \"deg\" or \"rad\"", g.unit),
                    format!(
                        "tem unidade {:?}; um ângulo precisa de \"deg\" ou \"rad\"",
                        g.unit
                    ),
                ))
            }
        }
        (Kind::Numbers(n), GivenValue::Numbers(v))
            if v.len() == n && v.iter().all(|x| x.is_finite()) =>
        {
            Ok(())
        }
        (Kind::Choice(options), GivenValue::Text(t)) => {
            if options.contains(&t.as_str()) {
                Ok(())
            } else {
                Err(bad(
                    format!("= {t:?}; expected one of {}", options.join(", ")),
                    format!("= {t:?}; esperado um de {}", options.join(", ")),
                ))
            }
        }
        (Kind::Numbers(n), _) => Err(bad(
            format!("must be a list of {n} finite numbers"),
            format!("deve ser uma lista de {n} números finitos"),
        )),
        (Kind::Choice(options), _) => Err(bad(
            format!("must be one of {}", options.join(", ")),
            format!("deve ser um de {}", options.join(", ")),
        )),
        _ => Err(bad(
            "must be a finite number".into(),
            "deve ser um número finito".into(),
        )),
    }
}

/// Parses a `--set` value for a given whose unit is `unit` and whose current value shows its
/// shape.
fn parse_value(
    name: &str,
    text: &str,
    unit: &str,
    current: &GivenValue,
    lang: Lang,
) -> Result<GivenValue> {
    let err =
        |en: String, pt: String| Error::invalid(format!("--set {name}={text}"), Texts { en, pt });
    match current {
        GivenValue::Text(_) => Ok(GivenValue::Text(text.trim().to_string())),
        GivenValue::Numbers(v) => {
            let inner = text.trim().trim_start_matches('[').trim_end_matches(']');
            let separator = if inner.contains(';') { ';' } else { ',' };
            let parts: Option<Vec<f64>> = inner
                .split(separator)
                .map(|p| {
                    if separator == ';' {
                        lang.parse_number(p)
                    } else {
                        p.trim().parse::<f64>().ok()
                    }
                })
                .collect();
            match parts {
                Some(p) if p.len() == v.len() && p.iter().all(|x| x.is_finite()) => {
                    Ok(GivenValue::Numbers(p))
                }
                Some(p) if p.len() == v.len() => Err(err(
                    format!("expected {} finite numbers", v.len()),
                    format!("esperados {} números finitos", v.len()),
                )),
                Some(p) => Err(err(
                    format!("expected {} numbers, got {}", v.len(), p.len()),
                    format!("esperados {} números, vieram {}", v.len(), p.len()),
                )),
                None => Err(err(
                    format!(
                        "expected {} numbers separated by commas, like 1,2,3",
                        v.len()
                    ),
                    format!(
                        "esperados {} números separados por vírgulas (1,2,3) ou por ponto e vírgula (0,5; 1; 2)",
                        v.len()
                    ),
                )),
            }
        }
        GivenValue::Number(_) => {
            let t = text.trim();
            let split = t
                .char_indices()
                .find(|(i, c)| {
                    !(c.is_ascii_digit()
                        || *c == '.'
                        || (*c == ',' && lang == Lang::Pt)
                        || *c == '-'
                        || *c == '+'
                        || ((*c == 'e' || *c == 'E')
                            && *i > 0
                            && t[i + 1..]
                                .starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+')))
                })
                .map(|(i, _)| i)
                .unwrap_or(t.len());
            let (num, suffix) = t.split_at(split);
            let x: f64 = lang.parse_number(num).ok_or_else(|| {
                err(
                    "expected a number, optionally with a unit (45deg, 0.78rad, 3m)".into(),
                    "esperado um número, com unidade se quiser (45deg, 0,78rad, 3m)".into(),
                )
            })?;
            if !x.is_finite() {
                return Err(err(
                    "expected a finite number".into(),
                    "esperado um número finito".into(),
                ));
            }
            let suffix = suffix.trim();
            if suffix.starts_with(',') && suffix[1..].starts_with(|c: char| c.is_ascii_digit()) {
                return Err(err(
                    format!(
                        "{t} has a decimal comma: write it with a point ({}), or use --lang pt",
                        t.replacen(',', ".", 1)
                    ),
                    format!("{t}: use a vírgula decimal só em português (--lang pt)"),
                ));
            }
            if suffix.is_empty() || suffix == unit {
                return Ok(GivenValue::Number(x));
            }
            match (dimension(suffix), dimension(unit)) {
                (Some((ds, fs)), Some((du, fu))) if ds == du => Ok(GivenValue::Number(x * fs / fu)),
                (Some((ds, _)), Some((du, _))) => Err(err(
                    format!(
                        "a {} ({suffix}) cannot set a {} given (unit {unit})",
                        ds.en, du.en
                    ),
                    format!(
                        "um(a) {} ({suffix}) não pode definir um dado de {} (unidade {unit})",
                        ds.pt, du.pt
                    ),
                )),
                (None, _) => Err(err(
                    format!(
                        "unknown unit {suffix:?} (known: deg, rad, m, cm, mm, km, cd, lm, lux, m/s, sr)"
                    ),
                    format!(
                        "unidade desconhecida {suffix:?} (conhecidas: deg, rad, m, cm, mm, km, cd, lm, lux, m/s, sr)"
                    ),
                )),
                (Some(_), None) => Err(err(
                    format!("{name} has no unit; write the number alone"),
                    format!("{name} não tem unidade; escreva só o número"),
                )),
            }
        }
    }
}

/// Typed access to an exercise's givens, for the solvers (after [`Exercise::check`]).
pub(crate) struct Inputs<'a> {
    ex: &'a Exercise,
}

impl<'a> Inputs<'a> {
    pub(crate) fn new(ex: &'a Exercise) -> Self {
        Self { ex }
    }

    fn given(&self, name: &str) -> &Given {
        self.ex.given(name).expect("checked against the specs")
    }

    pub(crate) fn num(&self, name: &str) -> f64 {
        match self.given(name).value {
            GivenValue::Number(x) => x,
            _ => unreachable!("checked against the specs"),
        }
    }

    /// An angle in radians, whatever the given's unit.
    pub(crate) fn angle(&self, name: &str) -> f64 {
        let g = self.given(name);
        let x = self.num(name);
        if g.unit == "deg" { x.to_radians() } else { x }
    }

    pub(crate) fn nums(&self, name: &str) -> Vec<f64> {
        match &self.given(name).value {
            GivenValue::Numbers(v) => v.clone(),
            _ => unreachable!("checked against the specs"),
        }
    }

    pub(crate) fn vec3(&self, name: &str) -> DVec3 {
        let v = self.nums(name);
        DVec3::new(v[0], v[1], v[2])
    }

    pub(crate) fn vec2(&self, name: &str) -> DVec2 {
        let v = self.nums(name);
        DVec2::new(v[0], v[1])
    }

    pub(crate) fn text(&self, name: &str) -> String {
        match &self.given(name).value {
            GivenValue::Text(t) => t.clone(),
            _ => unreachable!("checked against the specs"),
        }
    }

    pub(crate) fn assumed(&self, name: &str) -> bool {
        self.given(name).assumed
    }
}
