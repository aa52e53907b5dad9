//! # luz — the illumination chapter as code
//!
//! luz turns "Capítulo 6 — Iluminação" of a computer-graphics course into small, pure,
//! documented functions. The modules follow the chapter's order:
//!
//! | module | section | what it computes |
//! |---|---|---|
//! | [`photometry`] | §6.1 | solid angles, flux ↔ intensity, luminance, Lambert's law, v = c/n |
//! | [`optics`] | §6.1 | reflection, refraction, Snell, critical and Brewster angles, Fresnel, Schlick |
//! | [`light`] | §6.2 | distant, point, spot and extended sources; attenuation |
//! | [`local`] | §6.3 | R and H vectors, Phong/Blinn/Romney terms, Eqs. 6.2–6.4 with a breakdown |
//! | [`radiosity`] | §6.3–6.4 | form factors (closed forms, contour integral, hemicube), Eq. 6.5 solvers, vertex radiosity |
//! | [`intersect`] | §6.5 | ray–plane, sphere (three methods), triangle (two), quadric, implicit |
//! | [`shading`] | §6.6 | flat, Gouraud and Phong shading; barycentric and scanline interpolation |
//! | [`shadow`] | §6.8 | the shadow map's transform and depth test, Crow's shadow volumes |
//! | [`camera`], [`image`] | — | the pinhole camera and the image buffer shared by the displays |
//! | [`report`] | — | languages, worked steps and values, the four output formats (below `solver` and `trace`) |
//! | [`solver`] | — | the 22 exercises solved step by step, answer keys, known mistakes, the formula calculator |
//! | [`figure`] | — | SVG figures of the geometric exercises, from their solutions |
//! | [`quiz`] | — | per-student variants drawn from a seed; Moodle XML, GIFT, exam sheets and keys |
//! | [`trace`] | §6.4, §6.7–6.8 | a small Whitted ray tracer made of the functions above |
//! | [`study`] | — | speed against accuracy of the methods (`luz study`) |
//!
//! The library does no I/O. Every fallible function returns [`Result`], whose [`Error`] names
//! the input that was refused; no function returns NaN for a bad input.
//!
//! ```
//! use luz::optics::{fresnel, snell};
//! let theta_t = snell(45f64.to_radians(), 1.0, 2f64.sqrt())?.transmitted().unwrap();
//! assert!((theta_t.to_degrees() - 30.0).abs() < 1e-12);
//! assert!((fresnel(1.0, 1.5, 1.0)?.reflectance - 0.04).abs() < 1e-15);
//! # Ok::<(), luz::Error>(())
//! ```

#![warn(missing_docs)]

pub mod error;
pub mod report;
pub mod photometry;
pub mod optics;
pub mod light;
pub mod local;
pub mod radiosity;
pub mod intersect;
pub mod shading;
pub mod shadow;
pub mod camera;
pub mod image;
pub mod raster;
pub mod solver;
pub mod quiz;
pub mod figure;
pub mod trace;
pub mod study;

mod rng;

pub use error::{Error, Result};

/// The book's chapters, compiled and run as doc tests so that the book cannot drift from the
/// code. Each chapter's Rust code blocks are doc tests of one of these modules.
#[cfg(doctest)]
pub mod book {
    #[doc = include_str!("../book/src/introduction.md")]
    pub mod introduction {}
    #[doc = include_str!("../book/src/photometry.md")]
    pub mod photometry {}
    #[doc = include_str!("../book/src/optics.md")]
    pub mod optics {}
    #[doc = include_str!("../book/src/light.md")]
    pub mod light {}
    #[doc = include_str!("../book/src/local.md")]
    pub mod local {}
    #[doc = include_str!("../book/src/radiosity.md")]
    pub mod radiosity {}
    #[doc = include_str!("../book/src/intersect.md")]
    pub mod intersect {}
    #[doc = include_str!("../book/src/shading.md")]
    pub mod shading {}
    #[doc = include_str!("../book/src/shadow.md")]
    pub mod shadow {}
    #[doc = include_str!("../book/src/trace.md")]
    pub mod trace {}
    #[doc = include_str!("../book/src/study.md")]
    pub mod study {}
    #[doc = include_str!("../book/src/cli.md")]
    pub mod cli {}
    #[doc = include_str!("../book/src/quiz.md")]
    pub mod quiz {}
    #[doc = include_str!("../book/src/exercises.md")]
    pub mod exercises {}
    #[doc = include_str!("../book/src/errata.md")]
    pub mod errata {}
}
