//! Measuring the methods: speed against accuracy, as part of the product (`luz study`).
//!
//! Timing follows one rule everywhere: a warm-up batch, then `reps` timed batches of `batch`
//! calls each, every input and result passed through [`std::hint::black_box`], and the
//! **median** of the per-call times reported. Methods compared with one another are timed in the
//! same run, interleaved ([`interleaved_ns_per_call`]), so their ratios are against a baseline
//! measured under the same conditions. Accuracy is measured on the stress cases where
//! methods fail, against reference values computed independently (mpmath at 60 digits, by
//! `tests/reference/intersect.py`, or closed forms), stated beside each case.
//!
//! No timing is ever asserted in a test: speed depends on the machine. The tests check that the
//! study runs and that its accuracy verdicts are the ones the stability tests establish.

pub mod advise;
pub mod chart;
pub mod dd;
pub mod fresnel;
pub mod implicit;
pub mod local;
pub mod quadric;
pub mod radiosity;
pub mod shading;
pub mod shadows;
pub mod sphere;
pub mod table;
pub mod tracer;
pub mod triangle;

use crate::intersect::Ray;

/// A family of methods the study measures.
pub struct Family {
    /// Its name on the command line (`sphere`).
    pub name: &'static str,
    /// What it compares.
    pub what: &'static str,
    /// Runs it with this many timed repetitions.
    pub run: fn(usize) -> table::Table,
}

/// The families, in the chapter's order.
pub const FAMILIES: &[Family] = &[
    Family {
        name: "fresnel",
        what: "exact Fresnel (from cos θ, from θ) against Schlick",
        run: fresnel::study,
    },
    Family {
        name: "local",
        what: "Phong's R per point against Blinn's constant H (Exercise 6.14)",
        run: local::study,
    },
    Family {
        name: "sphere",
        what: "chapter, textbook and robust ray–sphere roots in f32 and f64",
        run: sphere::study,
    },
    Family {
        name: "quadric",
        what: "textbook and stable roots, world and local frame, near a rotated cylinder's axis",
        run: quadric::study,
    },
    Family {
        name: "triangle",
        what: "Möller–Trumbore against the watertight test",
        run: triangle::study,
    },
    Family {
        name: "shading",
        what: "flat, Gouraud and Phong shading of a tessellated sphere against per-pixel rays",
        run: shading::study,
    },
    Family {
        name: "shadows",
        what: "the shadow map by resolution and bias, and shadow volumes, against shadow rays",
        run: shadows::study,
    },
    Family {
        name: "radiosity",
        what: "form factors (contour, quadrature, hemicube, hemisphere) and the three solvers",
        run: radiosity::study,
    },
    Family {
        name: "implicit",
        what: "bisection, Newton–bisection, Illinois and sphere tracing by tolerance; a thin shell",
        run: implicit::study,
    },
    Family {
        name: "tracer",
        what: "the ray tree's depth and the area light's samples against image error and time",
        run: tracer::study,
    },
];

/// Timed repetitions: few for a quick look (`--quick`, CI), more for the book's figures. The
/// accuracy columns do not depend on it.
#[must_use]
pub fn repetitions(quick: bool) -> usize {
    if quick { 5 } else { 41 }
}

/// The family called `name`.
#[must_use]
pub fn family(name: &str) -> Option<&'static Family> {
    FAMILIES.iter().find(|f| f.name == name)
}
use crate::intersect::quadric::Quadric;
use crate::intersect::sphere::{Roots, chapter_roots, naive_roots, robust_roots};
use crate::intersect::triangle::{moller_trumbore, watertight};
use crate::rng::SplitMix64;
use glam::DVec3;
use num_traits::Float;
use serde::Serialize;
use std::hint::black_box;
use std::time::Instant;

/// The median of a list of numbers (the mean of the two middle ones for an even count).
/// Returns `None` for an empty list. NaNs sort last.
///
/// ```
/// use luz::study::median;
/// assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
/// assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
/// assert_eq!(median(&[]), None);
/// ```
pub fn median(values: &[f64]) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

/// The median time per call, in nanoseconds, of `call(i)` for i in 0..batch: one warm-up
/// batch, then `reps` timed batches (`reps` ≥ 1, `batch` ≥ 1; zeros are taken as 1).
///
/// ```
/// use luz::study::median_ns_per_call;
/// let xs: Vec<f64> = (0..256).map(|i| i as f64).collect();
/// let ns = median_ns_per_call(256, 5, |i| xs[i].sqrt());
/// assert!(ns > 0.0 && ns.is_finite());
/// ```
pub fn median_ns_per_call<R>(batch: usize, reps: usize, mut call: impl FnMut(usize) -> R) -> f64 {
    let (batch, reps) = (batch.max(1), reps.max(1));
    for i in 0..batch {
        black_box(call(black_box(i)));
    }
    let samples: Vec<f64> = (0..reps)
        .map(|_| {
            let start = Instant::now();
            for i in 0..batch {
                black_box(call(black_box(i)));
            }
            start.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    median(&samples)
        .unwrap_or(f64::INFINITY)
        .max(f64::MIN_POSITIVE)
}

/// Median nanoseconds per call for several methods timed in the same run, interleaved: each
/// `run` executes one batch of `batch` calls; after one warm-up batch each, the methods take turns
/// (the starting method rotating from one repetition to the next), so that a change of machine
/// load or clock speed during the run affects them all alike and their ratios stay steady.
///
/// ```
/// use luz::study::interleaved_ns_per_call;
/// use std::hint::black_box;
/// let xs: Vec<f64> = (0..512).map(|i| i as f64).collect();
/// let mut sqrt = || for x in &xs { black_box(black_box(*x).sqrt()); };
/// let mut cbrt = || for x in &xs { black_box(black_box(*x).cbrt()); };
/// let ns = interleaved_ns_per_call(xs.len(), 5, &mut [&mut sqrt, &mut cbrt]);
/// assert_eq!(ns.len(), 2);
/// assert!(ns.iter().all(|t| *t > 0.0 && t.is_finite()));
/// ```
pub fn interleaved_ns_per_call(
    batch: usize,
    reps: usize,
    runs: &mut [&mut dyn FnMut()],
) -> Vec<f64> {
    let (batch, reps) = (batch.max(1), reps.max(1));
    let m = runs.len();
    for run in runs.iter_mut() {
        run();
    }
    let mut samples = vec![Vec::with_capacity(reps); m];
    for r in 0..reps {
        for k in 0..m {
            let j = (k + r) % m;
            let start = Instant::now();
            (runs[j])();
            samples[j].push(start.elapsed().as_nanos() as f64 / batch as f64);
        }
    }
    samples
        .iter()
        .map(|s| median(s).unwrap_or(f64::INFINITY).max(f64::MIN_POSITIVE))
        .collect()
}

/// How a method did on one stress case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// The right answer, to the given error (0 when exact or when there is no number to
    /// compare: a correct miss).
    Correct {
        /// |t − t_ref| / scale, the scale being the case's own (see [`CASES`]).
        relative_error: f64,
    },
    /// A hit, but at another point: the error exceeds 1 % of the case's scale (the root behind
    /// the eye, a t in the wrong units, a far sphere's chord rounded away).
    WrongRoot {
        /// |t − t_ref| / scale.
        relative_error: f64,
    },
    /// A hit reported where there is none.
    FalseHit,
    /// A miss reported where there is a hit.
    FalseMiss,
    /// Rays that slipped through a mesh: `count` of `of` rays hit no triangle.
    Cracks {
        /// Rays that missed every triangle.
        count: usize,
        /// Rays cast.
        of: usize,
    },
}

/// One stress case's result for one method.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    /// The case's short name (`far_hit`, `tangent`, …).
    pub case: &'static str,
    /// What happened.
    pub verdict: Verdict,
}

/// One method's speed and accuracy.
#[derive(Debug, Clone, Serialize)]
pub struct MethodRow {
    /// The shape: `sphere`, `triangle`, `quadric`.
    pub family: &'static str,
    /// The method's name.
    pub method: &'static str,
    /// `f32` or `f64`.
    pub precision: &'static str,
    /// Median nanoseconds per intersection test on the timing workload.
    pub ns_per_test: f64,
    /// The stress cases.
    pub cases: Vec<CaseResult>,
}

/// The stress cases, with what each one is (in English and in Portuguese).
///
/// Errors are relative to each case's scale: the sphere's radius for the sphere cases (so a far
/// sphere's error is measured against its size, not its distance), the height itself for
/// `huge_near`, and t itself for `cone_parallel`.
pub const CASES: &[(&str, &str, &str)] = &[
    (
        "far_hit",
        "unit sphere 1e4 away, ray aimed at half a radius off centre",
        "esfera unitária a 10⁴, raio mirado a meio raio do centro",
    ),
    (
        "far_miss",
        "the same sphere, ray aimed 1.5 radii off centre",
        "a mesma esfera, raio mirado a 1,5 raio do centro",
    ),
    (
        "inside",
        "Exercise 6.20: the eye inside the sphere (unit direction)",
        "Exercício 6.20: o olho dentro da esfera (direção unitária)",
    ),
    (
        "tangent",
        "a ray exactly tangent to the unit sphere",
        "um raio exatamente tangente à esfera unitária",
    ),
    (
        "non_unit",
        "direction of length 2 (t must be in the direction's units)",
        "direção de comprimento 2 (t deve estar nas unidades da direção)",
    ),
    (
        "huge_near",
        "origin 1e-2 above a sphere of radius 1e3 (f32) or 1e-4 above 1e6 (f64)",
        "origem 10⁻² acima de uma esfera de raio 10³ (f32) ou 10⁻⁴ acima de 10⁶ (f64)",
    ),
    (
        "edge_cracks",
        "rays at the shared edges of a 7-triangle fan",
        "raios nas arestas compartilhadas de um leque de 7 triângulos",
    ),
    (
        "vertex_cracks",
        "rays at the shared vertex of the fan",
        "raios no vértice compartilhado do leque",
    ),
    (
        "cone_parallel",
        "ray at 1e-10 from parallel to a cone's surface; t = 1/(2 + ε)",
        "raio a 10⁻¹⁰ de paralelo à superfície de um cone; t = 1/(2 + ε)",
    ),
    (
        "cylinder_axis",
        "ray parallel to a cylinder's axis, inside: no intersection",
        "raio paralelo ao eixo de um cilindro, por dentro: sem interseção",
    ),
];

/// The whole study of the intersection methods.
#[derive(Debug, Clone, Serialize)]
pub struct IntersectStudy {
    /// Rays per timed batch.
    pub batch: usize,
    /// Timed batches per method (the median is reported).
    pub reps: usize,
    /// One row per method and precision.
    pub rows: Vec<MethodRow>,
}

impl IntersectStudy {
    /// The ratio of the median time of one method to another's (e.g. robust over naive, f64).
    ///
    /// ```
    /// use luz::study::study_intersect;
    /// let s = study_intersect(64, 3);
    /// assert!(s.ratio("robust", "naive", "f64").unwrap() > 0.0);
    /// ```
    pub fn ratio(&self, method: &str, baseline: &str, precision: &str) -> Option<f64> {
        let find = |m: &str| {
            self.rows
                .iter()
                .find(|r| r.method == m && r.precision == precision)
                .map(|r| r.ns_per_test)
        };
        Some(find(method)? / find(baseline)?)
    }
}

/// Compares a found t with the reference: the error is |t − t_ref| / scale, where the scale is
/// the size that matters in the case (a sphere's radius, or the distance itself when it is
/// small); above 1e-2 of the scale the answer is a different point: [`Verdict::WrongRoot`].
fn verdict_for(found: Option<f64>, reference: Option<f64>, scale: f64) -> Verdict {
    let wrong_root_above = 1e-2;
    let rel = |t: f64, r: f64| ((t - r) / scale).abs();
    match (found, reference) {
        (None, None) => Verdict::Correct {
            relative_error: 0.0,
        },
        (Some(_), None) => Verdict::FalseHit,
        (None, Some(_)) => Verdict::FalseMiss,
        (Some(t), Some(r)) => {
            let e = rel(t, r);
            if e > wrong_root_above {
                Verdict::WrongRoot { relative_error: e }
            } else {
                Verdict::Correct { relative_error: e }
            }
        }
    }
}

type SphereFn<T> = fn([T; 3], [T; 3], [T; 3], T) -> Option<Roots<T>>;

/// The sphere stress cases for one method in one precision. `chapter` selects the chapter's
/// reading (the near root as P = E + (v − d)V, and t as given).
fn sphere_cases<T: Float + Into<f64>>(
    roots: SphereFn<T>,
    cast: fn(f64) -> T,
    chapter: bool,
) -> Vec<CaseResult> {
    let v = |a: [f64; 3]| [cast(a[0]), cast(a[1]), cast(a[2])];
    let first_ahead = |r: Option<Roots<T>>| -> Option<f64> {
        let r = r?;
        if chapter {
            // The chapter's P = E + (v − d)V: the near root, ahead or not.
            Some(r.near.into())
        } else {
            r.nearest_after(T::zero()).map(Into::into)
        }
    };
    let is_f32 = std::mem::size_of::<T>() == 4;
    let mut out = Vec::new();
    // far_hit / far_miss. References (mpmath): 9999.1339620958557985 for the f64 inputs and
    // 9999.1339495896460276 for the f32-rounded inputs.
    let far_dir = |k: f64| {
        let n = (k * k + 1e8).sqrt();
        if is_f32 {
            let n32 = cast(n);
            [cast(k) / n32, T::zero(), cast(1e4) / n32]
        } else {
            [cast(k / n), T::zero(), cast(1e4 / n)]
        }
    };
    let far_ref = if is_f32 {
        9_999.133_949_589_646
    } else {
        9_999.133_962_095_856
    };
    let c = v([0.0, 0.0, 1e4]);
    let o = v([0.0; 3]);
    out.push(CaseResult {
        case: "far_hit",
        verdict: verdict_for(
            first_ahead(roots(o, far_dir(0.5), c, T::one())),
            Some(far_ref),
            1.0,
        ),
    });
    out.push(CaseResult {
        case: "far_miss",
        verdict: verdict_for(first_ahead(roots(o, far_dir(1.5), c, T::one())), None, 1.0),
    });
    // inside: Exercise 6.20 with a unit direction; the hit ahead is at distance
    // √5 · (16 + √896)/10 = 10.2709889762722678981 (mpmath: the root times |d|).
    let d = DVec3::new(1.0, 0.0, -2.0).normalize();
    out.push(CaseResult {
        case: "inside",
        verdict: verdict_for(
            first_ahead(roots(
                v([2.0, 0.0, 5.0]),
                v(d.to_array()),
                v([2.0, 4.0, 1.0]),
                cast(8.0),
            )),
            Some(10.270_988_976_272_268),
            8.0,
        ),
    });
    // tangent: y = 1 touches the unit sphere at t = 5 (closed form).
    out.push(CaseResult {
        case: "tangent",
        verdict: verdict_for(
            first_ahead(roots(
                v([-5.0, 1.0, 0.0]),
                v([1.0, 0.0, 0.0]),
                v([0.0; 3]),
                T::one(),
            )),
            Some(5.0),
            1.0,
        ),
    });
    // non_unit: eye at z = 5, direction (0, 0, −2): t = 2 (closed form).
    out.push(CaseResult {
        case: "non_unit",
        verdict: verdict_for(
            first_ahead(roots(
                v([0.0, 0.0, 5.0]),
                v([0.0, 0.0, -2.0]),
                v([0.0; 3]),
                T::one(),
            )),
            Some(2.0),
            1.0,
        ),
    });
    // huge_near: the exact root is the height above the top of the sphere.
    let (height, radius) = if is_f32 { (1e-2, 1e3) } else { (1e-4, 1e6) };
    let h_ref: f64 = if is_f32 { f64::from(1e-2f32) } else { 1e-4 };
    out.push(CaseResult {
        case: "huge_near",
        verdict: verdict_for(
            first_ahead(roots(
                v([0.0, height, 0.0]),
                v([0.0, -1.0, 0.0]),
                v([0.0, -radius, 0.0]),
                cast(radius),
            )),
            Some(h_ref),
            h_ref,
        ),
    });
    out
}

/// Deterministic rays from (0, 0, −5) at targets in the disc of radius 1.5 at z = 0: about
/// 44 % hit the unit sphere at the origin.
pub(crate) fn sphere_workload(n: usize) -> (Vec<[f64; 3]>, Vec<[f32; 3]>) {
    let mut rng = SplitMix64(0x5EED);
    let o = DVec3::new(0.0, 0.0, -5.0);
    let d64: Vec<[f64; 3]> = (0..n)
        .map(|_| {
            let r = 1.5 * rng.next_unit().sqrt();
            let phi = std::f64::consts::TAU * rng.next_unit();
            let target = DVec3::new(r * phi.cos(), r * phi.sin(), 0.0);
            (target - o).normalize().to_array()
        })
        .collect();
    let d32 = d64.iter().map(|d| d.map(|x| x as f32)).collect();
    (d64, d32)
}

fn crack_cases(test: triangle::Test) -> Vec<CaseResult> {
    // The eye at (0.3, −0.2, 5) itself: the fan's centre is near the origin.
    let (c, _) = triangle::fan(0.0);
    let shots = triangle::Shots {
        eye: DVec3::new(0.3, -0.2, 5.0) - c,
        per_edge: 2000,
        at_vertex: 2000,
        step: 0.001,
    };
    let (edge, edge_n, vertex, vertex_n) = triangle::cracks(test, 0.0, &shots);
    vec![
        CaseResult {
            case: "edge_cracks",
            verdict: Verdict::Cracks {
                count: edge,
                of: edge_n,
            },
        },
        CaseResult {
            case: "vertex_cracks",
            verdict: Verdict::Cracks {
                count: vertex,
                of: vertex_n,
            },
        },
    ]
}

fn quadric_cases() -> Vec<CaseResult> {
    let mut out = Vec::new();
    if let Ok(cone) = Quadric::cone(DVec3::ZERO, std::f64::consts::FRAC_PI_4) {
        let eps = 1e-10;
        let found = Ray::new(DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 1.0 + eps))
            .ok()
            .and_then(|r| cone.intersect(&r, 0.0, f64::INFINITY, None))
            .map(|h| h.t);
        out.push(CaseResult {
            case: "cone_parallel",
            verdict: verdict_for(found, Some(1.0 / (2.0 + eps)), 1.0 / (2.0 + eps)),
        });
    }
    if let Ok(cyl) = Quadric::cylinder(DVec3::ZERO, 1.0) {
        let found = Ray::new(DVec3::new(0.5, 0.0, 0.0), DVec3::Z)
            .ok()
            .and_then(|r| cyl.intersect(&r, 0.0, f64::INFINITY, None))
            .map(|h| h.t);
        out.push(CaseResult {
            case: "cylinder_axis",
            verdict: verdict_for(found, None, 1.0),
        });
    }
    out
}

/// Runs the intersection study: for each sphere method in f32 and f64, the two triangle tests
/// and the quadric, the median ns per test on a workload of `batch` rays (`reps` timed batches),
/// and the verdicts on the stress cases of [`CASES`].
///
/// ```
/// use luz::study::{study_intersect, Verdict};
/// let s = study_intersect(128, 3);
/// let robust32 = s.rows.iter().find(|r| r.method == "robust" && r.precision == "f32").unwrap();
/// let far_miss = robust32.cases.iter().find(|c| c.case == "far_miss").unwrap();
/// assert!(matches!(far_miss.verdict, Verdict::Correct { .. }));
/// ```
pub fn study_intersect(batch: usize, reps: usize) -> IntersectStudy {
    let batch = batch.max(1);
    let (d64, d32) = sphere_workload(batch);
    let (o64, c64) = ([0.0, 0.0, -5.0], [0.0; 3]);
    let (o32, c32) = ([0.0f32, 0.0, -5.0], [0.0f32; 3]);
    // Triangles and the quadric: the same rays against one large triangle behind the sphere's
    // place, and against the unit sphere as a quadric.
    let rays: Vec<Ray> = d64
        .iter()
        .filter_map(|d| Ray::new(DVec3::from(o64), DVec3::from(*d)).ok())
        .collect();
    let (ta, tb, tc) = (
        DVec3::new(-1.5, -1.0, 0.0),
        DVec3::new(1.5, -1.0, 0.0),
        DVec3::new(0.0, 1.6, 0.0),
    );
    let quadric = Quadric::sphere(DVec3::ZERO, 1.0).ok();
    // Each method runs its batch in its own closure, so every call is inlined alike; the
    // methods are timed interleaved, in the same run.
    // As in `median_ns_per_call`: the index goes through black_box, the result too.
    let mut chapter32 = || {
        (0..batch).for_each(|i| {
            black_box(chapter_roots(o32, d32[black_box(i)], c32, 1.0));
        })
    };
    let mut chapter64 = || {
        (0..batch).for_each(|i| {
            black_box(chapter_roots(o64, d64[black_box(i)], c64, 1.0));
        })
    };
    let mut naive32 = || {
        (0..batch).for_each(|i| {
            black_box(naive_roots(o32, d32[black_box(i)], c32, 1.0));
        })
    };
    let mut naive64 = || {
        (0..batch).for_each(|i| {
            black_box(naive_roots(o64, d64[black_box(i)], c64, 1.0));
        })
    };
    let mut robust32 = || {
        (0..batch).for_each(|i| {
            black_box(robust_roots(o32, d32[black_box(i)], c32, 1.0));
        })
    };
    let mut robust64 = || {
        (0..batch).for_each(|i| {
            black_box(robust_roots(o64, d64[black_box(i)], c64, 1.0));
        })
    };
    let mut mt = || {
        (0..rays.len()).for_each(|i| {
            black_box(moller_trumbore(&rays[black_box(i)], ta, tb, tc, 0.0));
        })
    };
    let mut wt = || {
        (0..rays.len()).for_each(|i| {
            black_box(watertight(&rays[black_box(i)], ta, tb, tc, 0.0));
        })
    };
    let mut qd = || {
        if let Some(q) = &quadric {
            (0..rays.len()).for_each(|i| {
                black_box(q.intersect(&rays[black_box(i)], 0.0, f64::INFINITY, None));
            });
        }
    };
    let ns = interleaved_ns_per_call(
        batch,
        reps,
        &mut [
            &mut chapter32,
            &mut chapter64,
            &mut naive32,
            &mut naive64,
            &mut robust32,
            &mut robust64,
            &mut mt,
            &mut wt,
            &mut qd,
        ],
    );
    let cast32 = |x: f64| x as f32;
    let id = |x: f64| x;
    let row = |family, method, precision, ns_per_test, cases| MethodRow {
        family,
        method,
        precision,
        ns_per_test,
        cases,
    };
    let mut rows = vec![
        row(
            "sphere",
            "chapter",
            "f32",
            ns[0],
            sphere_cases::<f32>(chapter_roots, cast32, true),
        ),
        row(
            "sphere",
            "chapter",
            "f64",
            ns[1],
            sphere_cases::<f64>(chapter_roots, id, true),
        ),
        row(
            "sphere",
            "naive",
            "f32",
            ns[2],
            sphere_cases::<f32>(naive_roots, cast32, false),
        ),
        row(
            "sphere",
            "naive",
            "f64",
            ns[3],
            sphere_cases::<f64>(naive_roots, id, false),
        ),
        row(
            "sphere",
            "robust",
            "f32",
            ns[4],
            sphere_cases::<f32>(robust_roots, cast32, false),
        ),
        row(
            "sphere",
            "robust",
            "f64",
            ns[5],
            sphere_cases::<f64>(robust_roots, id, false),
        ),
        row(
            "triangle",
            "moller_trumbore",
            "f64",
            ns[6],
            crack_cases(moller_trumbore),
        ),
        row(
            "triangle",
            "watertight",
            "f64",
            ns[7],
            crack_cases(watertight),
        ),
    ];
    if quadric.is_some() {
        rows.push(row("quadric", "quadric", "f64", ns[8], quadric_cases()));
    }
    IntersectStudy { batch, reps, rows }
}

/// One timing of the radiosity study.
#[derive(Debug, Clone, Serialize)]
pub struct RadiosityRow {
    /// Patches per side of each quad.
    pub subdivision: usize,
    /// Patches in the room.
    pub patches: usize,
    /// `hemicube N` or `exact N`.
    pub form_factors: String,
    /// Median wall-clock seconds to compute the form-factor matrix (both cores).
    pub seconds_form_factors: f64,
    /// Per solver: name, median seconds, iterations per channel.
    pub solvers: Vec<SolverTiming>,
}

/// One solver's timing.
#[derive(Debug, Clone, Serialize)]
pub struct SolverTiming {
    /// `jacobi`, `gauss-seidel` or `progressive`.
    pub solver: &'static str,
    /// Median wall-clock seconds for all channels.
    pub seconds: f64,
    /// Iterations (sweeps or shots) per channel.
    pub iterations: Vec<usize>,
}

fn median_seconds<T>(
    reps: usize,
    mut f: impl FnMut() -> crate::Result<T>,
) -> crate::Result<(f64, T)> {
    let mut failure = None;
    let (s, last) = timed(reps, || match f() {
        Ok(v) => Some(v),
        Err(e) => {
            failure = Some(e);
            None
        }
    });
    match (failure, last) {
        (Some(e), _) => Err(e),
        (None, Some(v)) => Ok((s, v)),
        (None, None) => unreachable!("a run without a result or an error"),
    }
}

/// The median wall-clock seconds of `reps` runs of `f` (at least one), and its last result:
/// the timing of the studies whose unit of work is a whole frame or solve.
pub(crate) fn timed<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut times = Vec::with_capacity(reps.max(1));
    let mut last = None;
    for _ in 0..reps.max(1) {
        let start = Instant::now();
        let v = black_box(f());
        times.push(start.elapsed().as_secs_f64());
        last = Some(v);
    }
    (
        median(&times).unwrap_or(0.0),
        last.expect("at least one run"),
    )
}

/// Times the form factors (each method in `methods`) and the three solvers for a room at each
/// subdivision: medians of `reps` runs. Errors: those of building or solving the room.
///
/// ```
/// use luz::radiosity::{FormFactorMethod, RoomSpec};
/// use luz::study::study_radiosity;
/// let spec = RoomSpec::from_json(r#"{ "quads": [
///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "emission": 1 },
///   { "corners": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "reflectance": 0.5 } ] }"#)?;
/// let rows = study_radiosity(&spec, &[1, 2], &[FormFactorMethod::Hemicube { resolution: 8 }], 1)?;
/// assert_eq!(rows.len(), 2);
/// assert_eq!(rows[1].patches, 8);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn study_radiosity(
    spec: &crate::radiosity::RoomSpec,
    subdivisions: &[usize],
    methods: &[crate::radiosity::FormFactorMethod],
    reps: usize,
) -> crate::Result<Vec<RadiosityRow>> {
    use crate::radiosity::{FormFactorMethod, Solver, solve::SolveOptions};
    let mut rows = Vec::new();
    for &s in subdivisions {
        let room = spec.uniform(s).build()?;
        for &method in methods {
            let (t_ff, f) = median_seconds(reps, || room.form_factors(method))?;
            let mut solvers = Vec::new();
            for (name, solver) in [
                ("jacobi", Solver::Jacobi),
                ("gauss-seidel", Solver::GaussSeidel),
                ("progressive", Solver::Progressive),
            ] {
                let opts = SolveOptions {
                    tolerance: 1e-8,
                    max_iterations: 1_000_000,
                };
                let (t, sol) = median_seconds(reps, || room.solve(&f, solver, &opts))?;
                solvers.push(SolverTiming {
                    solver: name,
                    seconds: t,
                    iterations: sol.channels.iter().map(|c| c.iterations).collect(),
                });
            }
            rows.push(RadiosityRow {
                subdivision: s,
                patches: room.patches.len(),
                form_factors: match method {
                    FormFactorMethod::Hemicube { resolution } => format!("hemicube {resolution}"),
                    FormFactorMethod::Exact { order } => format!("exact {order}"),
                },
                seconds_form_factors: t_ff,
                solvers,
            });
        }
    }
    Ok(rows)
}

/// [`study_radiosity`]'s rows as a table with two charts: the seconds of the form factors and of
/// Gauss–Seidel against the patch count, and the form-factor matrix's memory (8 n² bytes, its
/// n × n f64 entries, the largest allocation of a solve) against it, both on log–log axes
/// (`luz study radiosity-room --chart F.svg`).
///
/// ```
/// use luz::radiosity::{FormFactorMethod, RoomSpec};
/// let spec = RoomSpec::from_json(r#"{ "subdivision": 1, "quads": [
///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "emission": 1 },
///   { "corners": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "reflectance": 0.5 } ] }"#)?;
/// let rows = luz::study::study_radiosity(&spec, &[1, 2], &[FormFactorMethod::Hemicube { resolution: 8 }], 1)?;
/// let t = luz::study::radiosity_room_table(&rows);
/// assert_eq!(t.numbers("matrix_mib").iter().filter(|x| x.is_finite()).count(), 2);
/// assert_eq!(t.numbers("matrix_mib")[5], 8.0 * 64.0 / (1u64 << 20) as f64); // 8 patches
/// # Ok::<(), luz::Error>(())
/// ```
#[must_use]
pub fn radiosity_room_table(rows: &[RadiosityRow]) -> table::Table {
    use table::{Chart, Table, accuracy, label, timing};
    let mut t = Table::new(
        "radiosity_room",
        [
            "a room's form factors and solve: seconds and matrix memory against patches",
            "fatores de forma e solução de uma sala: segundos e memória da matriz contra retalhos",
        ],
        vec![
            label("part"),
            accuracy("patches"),
            timing("seconds"),
            accuracy("matrix_mib"),
        ],
    );
    let mut seen = Vec::new();
    for r in rows {
        let n = r.patches as f64;
        t.push(vec![
            format!("form factors, {}", r.form_factors).into(),
            n.into(),
            r.seconds_form_factors.into(),
            f64::NAN.into(),
        ]);
        if let Some(gs) = r.solvers.iter().find(|s| s.solver == "gauss-seidel") {
            t.push(vec![
                format!("gauss-seidel, {}", r.form_factors).into(),
                n.into(),
                gs.seconds.into(),
                f64::NAN.into(),
            ]);
        }
        if !seen.contains(&r.patches) {
            seen.push(r.patches);
            t.push(vec![
                "matrix".into(),
                n.into(),
                f64::NAN.into(),
                (8.0 * n * n / (1u64 << 20) as f64).into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new("seconds against patches", "patches", "seconds", &["part"]).log(true, true),
    );
    t.charts.push(
        Chart::new(
            "form-factor matrix (MiB) against patches",
            "patches",
            "matrix_mib",
            &["part"],
        )
        .log(true, true),
    );
    t
}
