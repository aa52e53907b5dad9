//! What a step or an answer holds: a number, a vector, several labelled points, a matrix,
//! words, or nothing. Each output format prints each kind as such (see [`super::render`]).

use super::lang::Lang;
use serde::Serialize;

/// A point or vector with its name, one of the members of [`Value::Points`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Labelled {
    /// Its name as the solution writes it (`P₁`, `N₂`).
    pub label: String,
    /// Its components (or the numbers it stands for).
    pub value: Vec<f64>,
}

impl Labelled {
    /// `label = value`: a single number bare, several as a vector.
    ///
    /// ```
    /// use luz::report::{Lang, Labelled};
    /// let t = Labelled { label: "t₁".into(), value: vec![0.5] };
    /// assert_eq!(t.text(Lang::Pt), "t₁ = 0,5");
    /// let p = Labelled { label: "P".into(), value: vec![0.5, 1.0] };
    /// assert_eq!(p.text(Lang::En), "P = (0.5, 1)");
    /// ```
    #[must_use]
    pub fn text(&self, lang: Lang) -> String {
        match self.value.as_slice() {
            [x] => format!("{} = {}", self.label, lang.num(*x)),
            v => format!("{} = {}", self.label, lang.vector(v)),
        }
    }
}

/// A step's or an answer's value. In JSON (untagged): a number, an array of numbers, an array
/// of `{ "label", "value" }` objects, an array of rows, a string, or null.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// A number.
    Number(f64),
    /// One point, vector or colour.
    Vector(Vec<f64>),
    /// Several named points or vectors, printed one per line.
    Points(Vec<Labelled>),
    /// A matrix, row by row (every row of the same length).
    Matrix(Vec<Vec<f64>>),
    /// Words.
    Text(String),
    /// No value (JSON null).
    None,
}

impl Value {
    /// `true` if every number in it is finite.
    ///
    /// ```
    /// use luz::report::Value;
    /// assert!(Value::Vector(vec![1.0, 2.0]).is_finite());
    /// assert!(!Value::Number(f64::NAN).is_finite());
    /// assert!(!Value::Matrix(vec![vec![1.0], vec![f64::INFINITY]]).is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.numbers().all(f64::is_finite)
    }

    /// The largest absolute value of its numbers (0 for text or none).
    ///
    /// ```
    /// use luz::report::Value;
    /// assert_eq!(Value::Vector(vec![1.0, -7.0]).magnitude(), 7.0);
    /// assert_eq!(Value::Text("x".into()).magnitude(), 0.0);
    /// ```
    #[must_use]
    pub fn magnitude(&self) -> f64 {
        self.numbers().fold(0.0, |m, x| m.max(x.abs()))
    }

    /// The number, if it is one.
    ///
    /// ```
    /// use luz::report::Value;
    /// assert_eq!(Value::Number(2.0).as_number(), Some(2.0));
    /// assert_eq!(Value::Vector(vec![2.0]).as_number(), None);
    /// ```
    #[must_use]
    pub fn as_number(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            _ => None,
        }
    }

    /// The 3-vector, if it is one (a point or a direction).
    ///
    /// ```
    /// use luz::report::Value;
    /// assert_eq!(Value::Vector(vec![1.0, 2.0, 3.0]).as_vec3(), Some(glam::DVec3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(Value::Vector(vec![1.0, 2.0]).as_vec3(), None);
    /// ```
    #[must_use]
    pub fn as_vec3(&self) -> Option<glam::DVec3> {
        match self {
            Value::Vector(v) if v.len() == 3 => Some(glam::DVec3::new(v[0], v[1], v[2])),
            _ => None,
        }
    }

    /// Every number it holds, in order (none for words).
    ///
    /// ```
    /// use luz::report::Value;
    /// let p = Value::points([("a", vec![1.0, 2.0]), ("b", vec![3.0])]);
    /// assert_eq!(p.numbers().collect::<Vec<_>>(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn numbers(&self) -> Box<dyn Iterator<Item = f64> + '_> {
        match self {
            Value::Number(x) => Box::new(std::iter::once(*x)),
            Value::Vector(v) => Box::new(v.iter().copied()),
            Value::Points(p) => Box::new(p.iter().flat_map(|l| l.value.iter().copied())),
            Value::Matrix(m) => Box::new(m.iter().flat_map(|r| r.iter().copied())),
            Value::Text(_) | Value::None => Box::new(std::iter::empty()),
        }
    }

    /// Named points, from pairs: `Value::points([("P₁", a), ("P₂", b)])`.
    ///
    /// ```
    /// use luz::report::Value;
    /// let v = Value::points([("t₁", vec![1.0]), ("t₂", vec![2.0])]);
    /// assert!(matches!(v, Value::Points(ref p) if p[1].label == "t₂"));
    /// ```
    #[must_use]
    pub fn points<S: Into<String>>(pairs: impl IntoIterator<Item = (S, Vec<f64>)>) -> Value {
        Value::Points(
            pairs
                .into_iter()
                .map(|(label, value)| Labelled {
                    label: label.into(),
                    value,
                })
                .collect(),
        )
    }

    /// A 4 × 4 matrix, row by row.
    ///
    /// ```
    /// use luz::report::Value;
    /// let Value::Matrix(m) = Value::matrix4(glam::DMat4::from_scale(glam::DVec3::splat(2.0))) else { panic!() };
    /// assert_eq!(m[0], vec![2.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(m[3], vec![0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[must_use]
    pub fn matrix4(m: glam::DMat4) -> Value {
        Value::Matrix((0..4).map(|r| m.row(r).to_array().to_vec()).collect())
    }

    /// The value on one line, as text: numbers with [`Lang::num`], vectors with
    /// [`Lang::vector`], points as `P₁ = (…), P₂ = (…)` (`;` between them in Portuguese), a
    /// matrix as its rows in brackets. The renderers lay points and matrices out on several
    /// lines instead, where the format allows.
    ///
    /// ```
    /// use luz::report::{Lang, Value};
    /// assert_eq!(Value::Vector(vec![0.5, 1.0]).inline(Lang::Pt), "(0,5; 1)");
    /// let m = Value::Matrix(vec![vec![1.0, 0.0], vec![0.0, 1.0]]);
    /// assert_eq!(m.inline(Lang::En), "[(1, 0), (0, 1)]");
    /// ```
    #[must_use]
    pub fn inline(&self, lang: Lang) -> String {
        match self {
            Value::Number(x) => lang.num(*x),
            Value::Vector(v) => lang.vector(v),
            Value::Points(p) => p
                .iter()
                .map(|l| l.text(lang))
                .collect::<Vec<_>>()
                .join(lang.pick(", ", "; ")),
            Value::Matrix(m) => format!(
                "[{}]",
                m.iter()
                    .map(|r| lang.vector(r))
                    .collect::<Vec<_>>()
                    .join(lang.list_separator())
            ),
            Value::Text(t) => t.clone(),
            Value::None => String::new(),
        }
    }
}
