//! The report layer: what luz prints, in both languages and four formats.
//!
//! Everything that explains a computation to a reader goes through here: the solver's
//! exercises, the formula calculator (`luz calc`) and the tracer's `--explain`. None of them
//! formats a number or an output file itself, and none reaches into another.
//!
//! - [`Lang`] and [`Texts`]: the two languages, and how each writes numbers (decimal comma and
//!   `; ` between components in Portuguese, never e-notation).
//! - [`Value`]: what a step holds — a number, a vector, labelled points, a matrix, words.
//! - [`Step`], [`Answer`], [`GivenLine`], [`Solution`]: a worked solution, built with
//!   [`Step::new`] and its setters.
//! - [`formula`]: the catalogue of the chapter's formulas, Unicode and LaTeX side by side.
//! - [`render`]: text, Markdown (GitHub, pandoc and the book alike), LaTeX and JSON.
//! - [`messages`]: the library's errors in the user's language.
//!
//! ```
//! use luz::report::{Lang, render::{render, Format}};
//! let s = luz::solver::solve(&luz::solver::builtin("6.4")?, Lang::Pt)?;
//! let text = render(&[s], Format::Text, Lang::Pt, false)?;
//! assert!(text.contains("2 × 10⁸ m/s"));
//! # Ok::<(), luz::Error>(())
//! ```

pub mod formula;
pub mod lang;
pub mod messages;
pub mod render;
pub mod solution;
pub mod value;

pub use formula::Formula;
pub use lang::{Lang, Texts};
pub(crate) use solution::Work;
pub use solution::{Answer, GivenLine, Solution, Step};
pub use value::{Labelled, Value};
