//! The known wrong answers of an exercise, each named and computed by the library: what a
//! student who makes that mistake gets, so that a quiz can give feedback on it (Moodle's 0 %
//! answers) and `luz check` can say which mistake an answer is.
//!
//! Generic mistakes, for every exercise they apply to: an angle given in degrees read as
//! radians (the exercise solved again with the number taken as radians), and an angle answered
//! in radians where degrees are asked. Particular ones: the chapter's own sign error in the
//! ray–plane formula (6.17, 6.19; see the errata), its P = E + (v − d)V with the eye inside
//! the sphere (6.20), the normal used unnormalised (6.11, 6.12, when the given normal is not
//! unit), the two sources swapped (6.8, 6.9), the hemisphere's 2π for the sphere's 4π (6.1,
//! 6.2), v = c·n for v = c/n (6.4), and the inverse distance for the inverse square (6.8).
//!
//! A mistake is kept only where it gives a different answer, beyond the answer's tolerance.
//!
//! ```
//! use luz::report::Lang;
//! use luz::solver::{builtin, solve, mistakes::mistakes};
//! let e = builtin("6.19")?;
//! let s = solve(&e, Lang::En)?;
//! let m = mistakes(&e, &s, Lang::En);
//! let sign = m.iter().find(|m| m.key == "chapter_plane_sign" && m.answer == "t").unwrap();
//! assert_eq!(sign.value, luz::report::Value::Number(-1.0)); // the chapter's t for 6.19
//! # Ok::<(), luz::Error>(())
//! ```

use super::exercise::{Exercise, GivenValue};
use crate::intersect::Ray;
use crate::intersect::sphere::Sphere;
use crate::local::{LightTerm, Material, Specular, light_contribution};
use crate::photometry::{cone_solid_angle, flux_from_intensity, intensity_from_flux};
use crate::report::{Lang, Solution, Value};
use glam::DVec3;
use serde::Serialize;

/// One known wrong answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mistake {
    /// The mistake's stable name (`swapped_sources`, `degrees_as_radians`).
    pub key: &'static str,
    /// The key of the answer it gives a wrong value for.
    pub answer: String,
    /// The wrong value.
    pub value: Value,
    /// What the mistake is, in the solution's language.
    pub description: String,
}

/// The numbers of a given, as the built-in exercise's units have them (`None` if absent).
fn numbers(e: &Exercise, name: &str) -> Option<Vec<f64>> {
    match &e.given(name)?.value {
        GivenValue::Number(x) => Some(vec![*x]),
        GivenValue::Numbers(v) => Some(v.clone()),
        GivenValue::Text(_) => None,
    }
}

fn number(e: &Exercise, name: &str) -> Option<f64> {
    numbers(e, name)?.first().copied()
}

fn vec3(e: &Exercise, name: &str) -> Option<DVec3> {
    let v = numbers(e, name)?;
    (v.len() == 3).then(|| DVec3::new(v[0], v[1], v[2]))
}

fn answer_number(s: &Solution, key: &str) -> Option<f64> {
    s.answer(key)?.value.as_number()
}

/// Collects mistakes, keeping those that differ from the right answer beyond its tolerance.
struct Found<'a> {
    solution: &'a Solution,
    lang: Lang,
    out: Vec<Mistake>,
}

impl Found<'_> {
    fn add(&mut self, key: &'static str, answer: &str, value: Value, en: &str, pt: &str) {
        let Some(right) = self.solution.answer(answer) else {
            return;
        };
        if !value.is_finite() || same(&right.value, &value, right.tolerance) {
            return;
        }
        if self
            .out
            .iter()
            .any(|m| m.answer == answer && same(&m.value, &value, right.tolerance))
        {
            return; // two mistakes giving the same number cannot be told apart: keep the first
        }
        self.out.push(Mistake {
            key,
            answer: answer.to_string(),
            value,
            description: self.lang.pick(en, pt).to_string(),
        });
    }

    fn number(&mut self, key: &'static str, answer: &str, x: Option<f64>, en: &str, pt: &str) {
        if let Some(x) = x {
            self.add(key, answer, Value::Number(x), en, pt);
        }
    }

    fn point(&mut self, key: &'static str, answer: &str, p: Option<DVec3>, en: &str, pt: &str) {
        if let Some(p) = p {
            self.add(key, answer, Value::Vector(p.to_array().to_vec()), en, pt);
        }
    }
}

/// `true` if the two values have the same shape and every pair of numbers is within `tol`
/// (texts: equal).
pub(crate) fn same(a: &Value, b: &Value, tol: Option<f64>) -> bool {
    let t = tol.unwrap_or(0.0);
    let close = |x: &[f64], y: &[f64]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| (p - q).abs() <= t)
    };
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => (x - y).abs() <= t,
        (Value::Vector(x), Value::Vector(y)) => close(x, y),
        (Value::Points(x), Value::Points(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| close(&p.value, &q.value))
        }
        (Value::Text(x), Value::Text(y)) => x == y,
        _ => false,
    }
}

/// The known mistakes of `exercise` (its givens as drawn or set) whose wrong answers differ
/// from `solution`'s (its solution, in `lang`), described in `lang`.
#[must_use]
pub fn mistakes(exercise: &Exercise, solution: &Solution, lang: Lang) -> Vec<Mistake> {
    let Ok(chapter) = super::builtin(&exercise.id) else {
        return Vec::new();
    };
    let Ok(e) = exercise.in_units_of(&chapter) else {
        return Vec::new();
    };
    let mut f = Found {
        solution,
        lang,
        out: Vec::new(),
    };
    particular(&e, &mut f);
    swapped(&e, &mut f);
    degrees_as_radians(&e, &mut f);
    for a in &solution.answers {
        if let (Value::Number(x), "°") = (&a.value, a.unit.as_str()) {
            f.number(
                "answer_in_radians",
                &a.key,
                Some(x.to_radians()),
                "the angle answered in radians where degrees are asked",
                "o ângulo respondido em radianos onde se pedem graus",
            );
        }
    }
    f.out
}

/// The exercise solved again with its angles in degrees read as radians.
fn degrees_as_radians(e: &Exercise, f: &mut Found) {
    let mut wrong = e.clone();
    let mut any = false;
    for g in &mut wrong.givens {
        if g.unit == "deg" {
            g.unit = "rad".into();
            any = true;
        }
    }
    if !any {
        return;
    }
    let Ok(s) = super::solve(&wrong, Lang::En) else {
        return;
    };
    for a in &s.answers {
        f.add(
            "degrees_as_radians",
            &a.key,
            a.value.clone(),
            "the angle in degrees read as radians (the calculator in the wrong mode)",
            "o ângulo em graus lido como radianos (a calculadora no modo errado)",
        );
    }
}

/// The exercise solved again with its two sources swapped.
fn swapped(e: &Exercise, f: &mut Found) {
    let pair = match e.id.as_str() {
        "6.8" | "6.9" => ("I1", "I2"),
        _ => return,
    };
    let mut wrong = e.clone();
    let (Some(a), Some(b)) = (
        wrong.givens.iter().position(|g| g.name == pair.0),
        wrong.givens.iter().position(|g| g.name == pair.1),
    ) else {
        return;
    };
    let va = wrong.givens[a].value.clone();
    wrong.givens[a].value = wrong.givens[b].value.clone();
    wrong.givens[b].value = va;
    let Ok(s) = super::solve(&wrong, Lang::En) else {
        return;
    };
    for a in &s.answers {
        f.add(
            "swapped_sources",
            &a.key,
            a.value.clone(),
            "the two sources' intensities swapped (each distance measured from the other source)",
            "as intensidades das duas fontes trocadas (cada distância medida da outra fonte)",
        );
    }
}

/// The hemisphere's solid angle, 2π sr: a cone of half-angle 90°.
fn hemisphere() -> Option<f64> {
    cone_solid_angle(std::f64::consts::FRAC_PI_2).ok()
}

/// The mistakes particular to one exercise.
fn particular(e: &Exercise, f: &mut Found) {
    let s = f.solution;
    match e.id.as_str() {
        "6.1" => f.number(
            "hemisphere_solid_angle",
            "flux",
            number(e, "I").and_then(|i| flux_from_intensity(i, hemisphere()?).ok()),
            "the hemisphere's 2π sr used for the whole sphere's 4π sr",
            "os 2π sr do hemisfério usados no lugar dos 4π sr da esfera",
        ),
        "6.2" => f.number(
            "hemisphere_solid_angle",
            "intensity",
            number(e, "Phi").and_then(|p| intensity_from_flux(p, hemisphere()?).ok()),
            "the hemisphere's 2π sr used for the whole sphere's 4π sr",
            "os 2π sr do hemisfério usados no lugar dos 4π sr da esfera",
        ),
        "6.3" => f.number(
            "degrees_as_radians",
            "solid_angle",
            // ω = 2π(1 − cos θ) with θ's number of degrees read as radians (the solver
            // refuses an angle beyond π, so this one is not solved again).
            number(e, "theta").map(|t| 2.0 * std::f64::consts::PI * (1.0 - t.cos())),
            "the angle in degrees read as radians (the calculator in the wrong mode)",
            "o ângulo em graus lido como radianos (a calculadora no modo errado)",
        ),
        "6.4" => f.number(
            "speed_times_index",
            "speed",
            number(e, "c").zip(number(e, "n")).map(|(c, n)| c * n),
            "v = c·n written for v = c/n (light is slower in the denser medium)",
            "v = c·n escrito no lugar de v = c/n (a luz é mais lenta no meio mais denso)",
        ),
        "6.8" => {
            // x/(D − x) = I₁/I₂ instead of √(I₁/I₂).
            let x = (|| {
                let (i1, i2, d) = (number(e, "I1")?, number(e, "I2")?, number(e, "D")?);
                Some(d * i1 / (i1 + i2))
            })();
            let (en, pt) = (
                "illuminance taken as falling with the distance, not its square",
                "iluminamento tomado como decaindo com a distância, não com o seu quadrado",
            );
            f.number("inverse_distance", "distance_1", x, en, pt);
            let d = number(e, "D");
            f.number(
                "inverse_distance",
                "distance_2",
                x.zip(d).map(|(x, d)| d - x),
                en,
                pt,
            );
        }
        "6.11" | "6.12" => unnormalised_normal(e, f),
        "6.17" | "6.19" => {
            // The chapter's t = n·(P_s − P₀)/(n·d): the right t with its sign flipped.
            let (en, pt) = (
                "the chapter's sign error: t = n·(P_s − P₀)/(n·d) for t = n·(P₀ − P_s)/(n·d)",
                "o erro de sinal do capítulo: t = n·(P_s − P₀)/(n·d) no lugar de t = n·(P₀ − P_s)/(n·d)",
            );
            let t = answer_number(s, "t");
            f.number("chapter_plane_sign", "t", t.map(|t| -t), en, pt);
            let p = (|| Some(vec3(e, "Ps")? - t? * vec3(e, "d")?))();
            f.point("chapter_plane_sign", "point", p, en, pt);
        }
        "6.20" => {
            let p = (|| {
                let sphere = Sphere::new(vec3(e, "center")?, number(e, "radius")?).ok()?;
                // The chapter's formula is for a unit V.
                let ray = Ray::new(vec3(e, "Ps")?, vec3(e, "d")?.normalize_or_zero()).ok()?;
                sphere.chapter_point(&ray)
            })();
            f.point(
                "chapter_sphere_near_root",
                "hit_ahead",
                p,
                "the chapter's P = E + (v − d)V, the near root, which is behind the eye when the eye is inside the sphere",
                "o P = E + (v − d)V do capítulo, a raiz próxima, que fica atrás do olho quando o olho está dentro da esfera",
            );
        }
        _ => {}
    }
}

/// Exercises 6.11 and 6.12 with the given normal used as it is, unnormalised: N·L and R scale
/// with |N|, and so does every case's intensity.
fn unnormalised_normal(e: &Exercise, f: &mut Found) {
    let Some(raw) = vec3(e, "N") else { return };
    if (raw.length() - 1.0).abs() <= 1e-9 {
        return;
    }
    // The solver refuses a normal that is not unit, but the local model's per-light terms take
    // N as they are given it (Eq. 6.3 with N·L and R = 2N(N·L) − L): the raw N goes there.
    let values = (|| {
        let (p, light, eye) = (vec3(e, "P")?, vec3(e, "F")?, vec3(e, "O")?);
        let l = (light - p).normalize_or_zero();
        let v = (eye - p).normalize_or_zero();
        let i = number(e, "I")?;
        let attenuation = match e.id.as_str() {
            "6.12" => 1.0 / (light - p).length_squared(),
            _ => 1.0,
        };
        // No ambient light in either exercise (I_A = 0).
        let case = |kd: f64, ks: f64, n: f64| {
            let m = Material::new(0.0, kd, ks, n).ok()?;
            let term = LightTerm::new(i, attenuation, l);
            let c = light_contribution(&m, &term, raw, v, Specular::Phong).ok()?;
            Some(c.diffuse + c.specular)
        };
        Some([
            case(number(e, "kd_lambert")?, 0.0, 1.0)?,
            case(number(e, "kd")?, number(e, "ks")?, number(e, "n_broad")?)?,
            case(number(e, "kd")?, number(e, "ks")?, number(e, "n_sharp")?)?,
        ])
    })();
    if let Some(values) = values {
        for (k, x) in values.into_iter().enumerate() {
            f.number(
                "unnormalised_normal",
                &format!("case_{}", k + 1),
                Some(x),
                "the normal used as given, without normalising it (N·L and R scale with |N|)",
                "a normal usada como dada, sem normalizá-la (N·L e R escalam com |N|)",
            );
        }
    }
}

/// What an answer checked against a solution is.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// Within the answer's tolerance (or the same words).
    Right {
        /// The tolerance it was checked with, where numeric.
        tolerance: Option<f64>,
    },
    /// Wrong, and what a known mistake gives.
    Mistake {
        /// The mistake's stable name.
        key: &'static str,
        /// What the mistake is, in the solution's language.
        description: String,
    },
    /// Wrong, and no known mistake gives it.
    Wrong,
}

/// Checks a student's answer `text` for the answer `key` of `solution` (in `lang`, whose
/// decimal comma it may use; a point's numbers separated by commas, or by `;` as Portuguese
/// writes them), against the right value within its tolerance and then against each known
/// mistake in `mistakes`. Words are right when they are the answer's, or its first word before a
/// colon (`no` for `no: the ray is parallel…`), ignoring case. Errors: no answer `key` (the
/// message lists the keys), a value that is not of the answer's kind, naming both.
///
/// ```
/// use luz::report::Lang;
/// use luz::solver::{builtin, solve, mistakes::{check, mistakes, Verdict}};
/// let e = builtin("6.19")?;
/// let s = solve(&e, Lang::En)?;
/// let m = mistakes(&e, &s, Lang::En);
/// assert!(matches!(check(&s, &m, "t", "1.001", Lang::En)?, Verdict::Right { .. }));
/// assert!(matches!(check(&s, &m, "t", "-1", Lang::En)?, Verdict::Mistake { key: "chapter_plane_sign", .. }));
/// assert_eq!(check(&s, &m, "t", "7", Lang::En)?, Verdict::Wrong);
/// assert!(matches!(check(&s, &m, "point", "-1, 1, 1", Lang::En)?, Verdict::Right { .. }));
/// assert!(check(&s, &m, "T", "1", Lang::En).is_err()); // no such answer
/// # Ok::<(), luz::Error>(())
/// ```
pub fn check(
    solution: &Solution,
    mistakes: &[Mistake],
    key: &str,
    text: &str,
    lang: Lang,
) -> crate::Result<Verdict> {
    use crate::error::Error;
    use crate::report::Texts;
    let keys: Vec<&str> = solution.answers.iter().map(|a| a.key.as_str()).collect();
    let Some(a) = solution.answer(key) else {
        return Err(Error::invalid(
            format!("{key}={text}"),
            Texts::by(|l| {
                format!(
                    "{} {} {}: {}",
                    l.pick("exercise", "o exercício"),
                    solution.id,
                    l.pick(
                        "has no answer of this name; its answers are",
                        "não tem resposta com este nome; suas respostas são"
                    ),
                    keys.join(", ")
                )
            }),
        ));
    };
    let clean = text.trim().replace('−', "-");
    let given = match &a.value {
        Value::Text(right) => {
            let t = clean.to_lowercase();
            let r = right.to_lowercase();
            let first = r.split(':').next().unwrap_or("").trim().to_string();
            return Ok(if t == r || t == first {
                Verdict::Right { tolerance: None }
            } else {
                Verdict::Wrong
            });
        }
        Value::Number(_) => lang.parse_number(&clean).map(Value::Number),
        Value::Vector(v) => parse_list(&clean, lang)
            .filter(|p| p.len() == v.len())
            .map(Value::Vector),
        Value::Points(p) => {
            let n: usize = p.iter().map(|l| l.value.len()).sum();
            parse_list(&clean, lang).filter(|x| x.len() == n).map(|x| {
                let mut it = x.into_iter();
                Value::Points(
                    p.iter()
                        .map(|l| crate::report::Labelled {
                            label: l.label.clone(),
                            value: it.by_ref().take(l.value.len()).collect(),
                        })
                        .collect(),
                )
            })
        }
        Value::Matrix(_) | Value::None => None,
    };
    let count = match &a.value {
        Value::Vector(v) => v.len(),
        Value::Points(p) => p.iter().map(|l| l.value.len()).sum(),
        _ => 1,
    };
    let Some(given) = given.filter(Value::is_finite) else {
        return Err(Error::invalid(
            format!("{key}={text}"),
            Texts::by(|l| match (count, l) {
                (1, Lang::En) => "expected a number".to_string(),
                (1, Lang::Pt) => "esperado um número".to_string(),
                (n, Lang::En) => format!("expected {n} numbers separated by commas, like 1,2,3"),
                (n, Lang::Pt) => format!(
                    "esperados {n} números separados por vírgulas (1,2,3) ou por ponto e vírgula (0,5; 1; 2)"
                ),
            }),
        ));
    };
    if same(&a.value, &given, a.tolerance) {
        return Ok(Verdict::Right {
            tolerance: a.tolerance,
        });
    }
    Ok(mistakes
        .iter()
        .find(|m| m.answer == key && same(&m.value, &given, a.tolerance))
        .map_or(Verdict::Wrong, |m| Verdict::Mistake {
            key: m.key,
            description: m.description.clone(),
        }))
}

/// Numbers separated by `;` (each read as `lang` writes it) or by commas (decimal points).
fn parse_list(text: &str, lang: Lang) -> Option<Vec<f64>> {
    let inner = text
        .trim_start_matches(['(', '['])
        .trim_end_matches([')', ']']);
    if inner.contains(';') {
        inner.split(';').map(|p| lang.parse_number(p)).collect()
    } else {
        inner
            .split(',')
            .map(|p| p.trim().parse::<f64>().ok())
            .collect()
    }
}
