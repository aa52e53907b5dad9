//! The two languages, texts in both, and how numbers are written in each.
//!
//! English writes `1256.64` and `(1, 0.5, -2)`; Portuguese writes `1256,64` and
//! `(1; 0,5; -2)` — the components of a vector are separated by `; ` so that a decimal comma
//! never reads as a separator. Neither language prints e-notation: a magnitude at or above 10⁶
//! or below 10⁻⁴ is written `2 × 10⁸` (and `2\times10^{8}` in LaTeX, see
//! [`super::render::latex_escape`]).

use serde::{Deserialize, Serialize};

/// The two languages of the statements, the solutions and the messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lang {
    /// English.
    En,
    /// Portuguese.
    Pt,
}

impl Lang {
    /// The language a locale string names: `pt…` (e.g. `pt_BR.UTF-8`) is Portuguese, `C`,
    /// `POSIX` and anything else English. `None` only for an empty string (not set).
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::from_locale("pt_BR.UTF-8"), Some(Lang::Pt));
    /// assert_eq!(Lang::from_locale("en_US.UTF-8"), Some(Lang::En));
    /// assert_eq!(Lang::from_locale("C"), Some(Lang::En));
    /// assert_eq!(Lang::from_locale(""), None);
    /// ```
    #[must_use]
    pub fn from_locale(locale: &str) -> Option<Lang> {
        let l = locale.trim();
        if l.is_empty() {
            None
        } else if l.to_ascii_lowercase().starts_with("pt") {
            Some(Lang::Pt)
        } else {
            Some(Lang::En)
        }
    }

    /// The language of the locale variables as POSIX ranks them: the first of `LC_ALL`,
    /// `LC_MESSAGES`, `LANG` that is set and not empty decides (so `LC_ALL=C` means English
    /// whatever `LANG` says); none set means English. The caller reads the environment.
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::from_locale_vars([Some("C"), None, Some("pt_BR.UTF-8")]), Lang::En);
    /// assert_eq!(Lang::from_locale_vars([Some(""), None, Some("pt_BR.UTF-8")]), Lang::Pt);
    /// assert_eq!(Lang::from_locale_vars([None, None, None]), Lang::En);
    /// ```
    #[must_use]
    pub fn from_locale_vars(vars: [Option<&str>; 3]) -> Lang {
        vars.into_iter()
            .flatten()
            .find_map(Lang::from_locale)
            .unwrap_or(Lang::En)
    }

    /// `en` or `pt`, whichever is this language's.
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::Pt.pick("flux", "fluxo"), "fluxo");
    /// ```
    #[must_use]
    pub fn pick<'a>(self, en: &'a str, pt: &'a str) -> &'a str {
        match self {
            Lang::En => en,
            Lang::Pt => pt,
        }
    }

    /// `x` as the substituted formulas and answers print it: up to 6 significant digits,
    /// trailing zeros trimmed, the decimal separator of the language, `× 10ⁿ` for magnitudes
    /// at or above 10⁶ or below 10⁻⁴; −0 prints as 0. Precondition: `x` is finite (a
    /// non-finite value prints as `∞`, `-∞` or `?`, never as `inf` or `NaN`).
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::En.num(1256.6370614359173), "1256.64");
    /// assert_eq!(Lang::Pt.num(1256.6370614359173), "1256,64");
    /// assert_eq!(Lang::En.num(2.0e8), "2 × 10⁸");
    /// assert_eq!(Lang::Pt.num(-1.5e-5), "-1,5 × 10⁻⁵");
    /// assert_eq!(Lang::En.num(1e6), "10⁶");
    /// assert_eq!(Lang::En.num(-0.0), "0");
    /// ```
    #[must_use]
    pub fn num(self, x: f64) -> String {
        self.num_to(x, 6)
    }

    /// [`Lang::num`] to `figures` significant figures (1 to 17; an integer part is never rounded),
    /// for labels and tables.
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::En.num_to(1256.6370614359173, 3), "1257"); // no rounding left of the point
    /// assert_eq!(Lang::Pt.num_to(0.4472135954999579, 3), "0,447");
    /// assert_eq!(Lang::En.num_to(8.216e-15, 4), "8.216 × 10⁻¹⁵");
    /// ```
    #[must_use]
    pub fn num_to(self, x: f64, figures: usize) -> String {
        let s = plain_number(x, figures.clamp(1, 17));
        match self {
            Lang::En => s,
            Lang::Pt => s.replace('.', ","),
        }
    }

    /// [`Lang::num`] in parentheses when negative, for a number that follows an operator:
    /// `(-2)`.
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::En.numc(-2.0), "(-2)");
    /// assert_eq!(Lang::Pt.numc(0.5), "0,5");
    /// ```
    #[must_use]
    pub fn numc(self, x: f64) -> String {
        let s = self.num(x);
        if s.starts_with('-') {
            format!("({s})")
        } else {
            s
        }
    }

    /// The separator between the components of a vector: `, ` in English, `; ` in Portuguese.
    ///
    /// ```
    /// assert_eq!(luz::report::Lang::Pt.list_separator(), "; ");
    /// ```
    #[must_use]
    pub fn list_separator(self) -> &'static str {
        match self {
            Lang::En => ", ",
            Lang::Pt => "; ",
        }
    }

    /// A vector as `(x, y, z)` in English, `(x; y; z)` in Portuguese, with [`Lang::num`].
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::En.vector(&[1.0, 0.5, -2.0]), "(1, 0.5, -2)");
    /// assert_eq!(Lang::Pt.vector(&[1.0, 0.5, -2.0]), "(1; 0,5; -2)");
    /// ```
    #[must_use]
    pub fn vector(self, v: &[f64]) -> String {
        let parts: Vec<String> = v.iter().map(|x| self.num(*x)).collect();
        format!("({})", parts.join(self.list_separator()))
    }

    /// Parses one number as a user writes it: the decimal point always; in Portuguese also a
    /// decimal comma (`1,5`). `None` if it is not a number.
    ///
    /// ```
    /// use luz::report::Lang;
    /// assert_eq!(Lang::Pt.parse_number("1,5"), Some(1.5));
    /// assert_eq!(Lang::Pt.parse_number("1.5"), Some(1.5));
    /// assert_eq!(Lang::En.parse_number("1,5"), None);
    /// ```
    #[must_use]
    pub fn parse_number(self, text: &str) -> Option<f64> {
        let t = text.trim();
        let owned;
        let t = if self == Lang::Pt && t.matches(',').count() == 1 && !t.contains('.') {
            owned = t.replace(',', ".");
            owned.as_str()
        } else {
            t
        };
        t.parse().ok()
    }
}

/// The digits of `x` to `figures` significant figures with a decimal point, as [`Lang::num`]
/// describes.
fn plain_number(x: f64, figures: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "?".into()
        } else if x > 0.0 {
            "∞".into()
        } else {
            "-∞".into()
        };
    }
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if !(1e-4..1e6).contains(&a) {
        let s = format!("{x:.prec$e}", prec = figures - 1);
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = m.trim_end_matches('0').trim_end_matches('.');
        let power = format!("10{}", superscript(e));
        return match m {
            "1" => power,
            "-1" => format!("-{power}"),
            _ => format!("{m} × {power}"),
        };
    }
    if x.fract() == 0.0 {
        // An integer below 10⁶ prints as its digits, as the rounding below gives it.
        return format!("{}", x as i64);
    }
    let digits = (figures as i32 - 1 - a.log10().floor() as i32).clamp(0, 12) as usize;
    let s = format!("{x:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

/// An integer exponent (`-5`, `12`) in superscript digits (`⁻⁵`, `¹²`).
fn superscript(exponent: &str) -> String {
    exponent
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

/// A text in both languages.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Texts {
    /// English.
    pub en: String,
    /// Portuguese.
    pub pt: String,
}

impl Texts {
    /// The same text in both languages (a field name, a path, a number).
    ///
    /// ```
    /// let t = luz::report::Texts::same("objects[2].radius");
    /// assert_eq!(t.pt, t.en);
    /// ```
    #[must_use]
    pub fn same(text: impl Into<String>) -> Texts {
        let en = text.into();
        Texts { pt: en.clone(), en }
    }

    /// The text that `write` gives in each language.
    ///
    /// ```
    /// use luz::report::{Lang, Texts};
    /// let t = Texts::by(|l| format!("{} {}", l.pick("at most", "no máximo"), l.num(0.5)));
    /// assert_eq!(t.get(Lang::Pt), "no máximo 0,5");
    /// assert_eq!(t.get(Lang::En), "at most 0.5");
    /// ```
    #[must_use]
    pub fn by(write: impl Fn(Lang) -> String) -> Texts {
        Texts {
            en: write(Lang::En),
            pt: write(Lang::Pt),
        }
    }

    /// The text in one language.
    ///
    /// ```
    /// use luz::report::{Lang, Texts};
    /// let t = Texts { en: "flux".into(), pt: "fluxo".into() };
    /// assert_eq!(t.get(Lang::Pt), "fluxo");
    /// ```
    #[must_use]
    pub fn get(&self, lang: Lang) -> &str {
        match lang {
            Lang::En => &self.en,
            Lang::Pt => &self.pt,
        }
    }
}

impl From<String> for Texts {
    fn from(text: String) -> Self {
        Texts::same(text)
    }
}

impl From<&str> for Texts {
    fn from(text: &str) -> Self {
        Texts::same(text)
    }
}
