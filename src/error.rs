//! The one error type of the library: a value outside a formula's domain.
//!
//! Every fallible function of luz returns [`Result<T>`](Result). The error names the input
//! (as the formula names it: `n1`, `theta`, `N`) and, where there is one, the value that was
//! refused, so a command-line front end can print a message that says what to fix. Its
//! [`Display`](fmt::Display) is English; [`Error::message`] gives it in either language.

use crate::report::Texts;
use std::fmt;

/// What went wrong with an input. Every variant names the offending input.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A scalar outside its domain, e.g. a refractive index `n1 = -1` or an angle above π/2.
    Domain {
        /// The input's name as the formula writes it (`n1`, `theta`, `r`).
        name: &'static str,
        /// The value that was refused (may be NaN or infinite).
        value: f64,
        /// What would have been accepted, in words (`"a finite number > 0"`).
        expected: &'static str,
    },
    /// A direction that has no direction: zero length, or not finite.
    ZeroVector {
        /// The input's name (`N`, `L`, `V`, `direction`).
        name: &'static str,
    },
    /// A geometric configuration the formula cannot use: a triangle of zero area, a light
    /// and a view that cancel each other, a polygon with too few vertices.
    Degenerate {
        /// What is degenerate, in words.
        what: &'static str,
    },
    /// A part of a larger input (a patch of a room, an object of a scene, a field of an
    /// exercise file) that is wrong, named by where it is.
    Invalid {
        /// Where: `quad 3 ("left wall")`, `patch 17`, `objects[2].radius`, in both languages.
        location: Texts,
        /// What is wrong with it, and what is accepted, in both languages.
        problem: Texts,
    },
}

/// The result type of every fallible function in luz.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::Invalid`] at `location` (a field, a flag, a patch) with `problem`.
    pub(crate) fn invalid(location: impl Into<Texts>, problem: impl Into<Texts>) -> Error {
        Error::Invalid {
            location: location.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(crate::report::Lang::En))
    }
}

impl std::error::Error for Error {}

/// `value` if it is finite and strictly positive, else a [`Error::Domain`] naming it.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::Domain {
            name,
            value,
            expected: "a finite number > 0",
        })
    }
}

/// `value` if it is finite and not negative, else a [`Error::Domain`] naming it.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::Domain {
            name,
            value,
            expected: "a finite number ≥ 0",
        })
    }
}

/// `value` if it is finite and in `[lo, hi]`, else a [`Error::Domain`] naming it.
pub(crate) fn in_range(
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    expected: &'static str,
) -> Result<f64> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(Error::Domain {
            name,
            value,
            expected,
        })
    }
}

/// `v` normalised, or [`Error::ZeroVector`] if it is zero-length or not finite.
pub(crate) fn unit(name: &'static str, v: glam::DVec3) -> Result<glam::DVec3> {
    v.try_normalize().ok_or(Error::ZeroVector { name })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_input_and_the_value() {
        let e = positive("n1", -1.5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "n1 = -1.5 is out of range: expected a finite number > 0"
        );
        let e = unit("N", glam::DVec3::ZERO).unwrap_err();
        assert!(e.to_string().starts_with("N has no direction"));
    }

    #[test]
    fn nan_and_infinity_are_refused() {
        assert!(positive("r", f64::NAN).is_err());
        assert!(non_negative("I", f64::INFINITY).is_err());
        assert!(in_range("theta", f64::NAN, 0.0, 1.0, "[0, 1]").is_err());
        assert!(unit("L", glam::DVec3::new(f64::NAN, 0.0, 1.0)).is_err());
        assert_eq!(non_negative("I", 0.0), Ok(0.0));
    }
}
