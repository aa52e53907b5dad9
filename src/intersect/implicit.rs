//! Ray–implicit-surface intersection (§6.5): the first root of g(t) = f(P_s + t d) = 0.
//!
//! Two families of methods, each with the way it fails stated and tested:
//!
//! - **Bracketing, then a safeguarded root finder.** March along the ray in steps h until g
//!   changes sign, then refine inside the bracket with Newton's method falling back to bisection
//!   ([`newton_bisection`]) or with the Illinois variant of regula falsi ([`illinois`]). A root
//!   inside a bracket is always found; but two roots closer than h (a thin shell) cancel and are
//!   stepped over — a false miss, shown in the tests — and a tangent ray (a double root, no sign
//!   change) has no bracket. So by default the search also examines each local minimum of |g|
//!   between samples (a golden-section search): a dip through zero gives the bracket that the
//!   samples missed, and a touch within the tangent tolerance is reported as
//!   [`Outcome::Undecided`] rather than as a miss.
//! - **Sphere tracing** ([`sphere_trace`], Hart 1996) for signed distance functions: step by the
//!   distance itself, which can never overshoot. It needs f to be a true distance bound
//!   (|∇f| ≤ 1), and it crawls along a ray that grazes a surface, so it reports the iteration cap.
//!
//! The chapter writes the equation as f(x_s + t_x d_x, y_s + t_y d_y, z_s + t_z d_z) = 0; there is
//! one parameter t, not three (see the errata). A torus is the standard test: its ray equation is
//! a quartic with up to four roots.

use super::{Hit, Ray};
use crate::error::{Error, Result, positive};
use glam::DVec3;
use serde::Serialize;

/// Why a method could not decide whether (or where) the ray meets the surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Undecided {
    /// The iteration cap was reached before the tolerance was met.
    IterationCap,
    /// |g| came within the tolerance of zero without changing sign: a tangent ray, or two roots
    /// closer together than the marching step.
    Tangent,
}

/// The result of a root search along a ray.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum Outcome {
    /// The first root ahead, with the iterations the refinement took.
    Hit {
        /// The hit record (normal from the gradient, or from central differences).
        hit: Hit,
        /// Iterations of the refinement (or steps of sphere tracing).
        iterations: usize,
    },
    /// No root in (t_min, t_max].
    Miss,
    /// The method could not decide; `t` is where it stopped.
    Undecided {
        /// Why.
        reason: Undecided,
        /// The ray parameter where the search stopped.
        t: f64,
    },
}

impl Outcome {
    /// The hit, if the search found one.
    ///
    /// ```
    /// use luz::intersect::implicit::Outcome;
    /// assert!(Outcome::Miss.hit().is_none());
    /// ```
    pub fn hit(&self) -> Option<Hit> {
        match self {
            Outcome::Hit { hit, .. } => Some(*hit),
            _ => None,
        }
    }
}

/// Settings of the bracketing search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bracketing {
    /// The marching step h in t (roots closer than this may be missed).
    pub step: f64,
    /// How far to search, in t.
    pub t_max: f64,
    /// Stop refining when the bracket is narrower than this (in t).
    pub tolerance: f64,
    /// A sample where |g| has a local minimum below this, without a sign change, is reported as
    /// [`Undecided::Tangent`] (in the units of f).
    pub tangent_tolerance: f64,
    /// The cap on refinement iterations.
    pub max_iterations: usize,
    /// Examine each local minimum of |g| between samples for a hidden pair of roots or a
    /// tangency (see the module). Off, the search sees only sign changes between samples.
    pub search_minima: bool,
}

impl Default for Bracketing {
    /// step 0.01, t_max 100, tolerance 1e-12, tangent tolerance 1e-9, 100 iterations, minima
    /// searched.
    fn default() -> Self {
        Self {
            step: 0.01,
            t_max: 100.0,
            tolerance: 1e-12,
            tangent_tolerance: 1e-9,
            max_iterations: 100,
            search_minima: true,
        }
    }
}

impl Bracketing {
    fn validate(&self) -> Result<()> {
        positive("step", self.step)?;
        positive("t_max", self.t_max)?;
        positive("tolerance", self.tolerance)?;
        positive("tangent_tolerance", self.tangent_tolerance)?;
        if self.max_iterations == 0 {
            return Err(Error::Domain {
                name: "max_iterations",
                value: 0.0,
                expected: "at least 1",
            });
        }
        Ok(())
    }
}

/// Marches from t_min to t_max; returns the first bracket [lo, hi] with a sign change (and the
/// values there), or the outcome if there is none.
///
/// Between samples, g can dip through zero and back (two close roots) or touch zero (a tangent)
/// without any sample changing sign. With `search_minima`, every local minimum of |g| among the
/// samples is examined by a golden-section search for the extremum of g between its neighbours:
/// if g goes beyond zero by more than `tangent_tolerance`, that gives the bracket; if it only
/// comes within `tangent_tolerance` of zero (on either side: rounding decides the sign of a
/// double root), the ray is reported tangent.
fn bracket(
    g: &impl Fn(f64) -> f64,
    t_min: f64,
    s: &Bracketing,
) -> std::result::Result<(f64, f64, f64, f64), Outcome> {
    let t_end = t_min + s.t_max;
    let sample = |k: u64| (t_min + k as f64 * s.step).min(t_end);
    let (mut t_prev, mut g_prev) = (t_min, g(t_min));
    let (mut t0, mut g0) = (t_min, g_prev);
    let mut k = 1u64;
    while t0 < t_end {
        let t1 = sample(k);
        let g1 = g(t1);
        if g1 == 0.0 || g0.signum() != g1.signum() {
            return Ok((t0, t1, g0, g1));
        }
        if s.search_minima && k >= 2 && g0.abs() <= g_prev.abs() && g0.abs() <= g1.abs() {
            // g has the sign σ on all three samples; look for the minimum of σ·g in between.
            let sigma = g0.signum();
            let (t_star, v) = golden_minimum(&|t| sigma * g(t), t_prev, t1, s.tolerance);
            if v < -s.tangent_tolerance {
                // A hidden sign change: the first root lies in [t_prev, t_star].
                let (lo, hi) = first_crossing(g, t_prev, t_star);
                return Ok((lo, hi, g(lo), g(hi)));
            }
            if v.abs() <= s.tangent_tolerance {
                // Zero to within the tolerance, but no clear crossing: a touch.
                return Err(Outcome::Undecided {
                    reason: Undecided::Tangent,
                    t: t_star,
                });
            }
        }
        (t_prev, g_prev) = (t0, g0);
        (t0, g0) = (t1, g1);
        k += 1;
    }
    Err(Outcome::Miss)
}

/// Golden-section search for the minimum of h on [a, b] (h assumed unimodal there), to a width
/// of `tol` or 200 iterations. Returns (t, h(t)).
fn golden_minimum(h: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let mut c = b - INV_PHI * (b - a);
    let mut d = a + INV_PHI * (b - a);
    let (mut hc, mut hd) = (h(c), h(d));
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if hc < hd {
            b = d;
            (d, hd) = (c, hc);
            c = b - INV_PHI * (b - a);
            hc = h(c);
        } else {
            a = c;
            (c, hc) = (d, hd);
            d = a + INV_PHI * (b - a);
            hd = h(d);
        }
    }
    if hc < hd { (c, hc) } else { (d, hd) }
}

/// Given g(a) and g(b) of opposite signs (or g(b) = 0), the first sub-bracket of [a, b] with a
/// sign change, by sampling 64 sub-steps (the hidden root pair is narrower than `step`).
fn first_crossing(g: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let n = 64;
    let ga = g(a);
    let mut lo = a;
    for i in 1..=n {
        let t = a + (b - a) * i as f64 / n as f64;
        if g(t).signum() != ga.signum() || g(t) == 0.0 {
            return (lo, t);
        }
        lo = t;
    }
    (lo, b)
}

/// The normal at p: the gradient if given, else central differences with step 1e-6 (1 + |p|).
fn normal_at(
    f: &impl Fn(DVec3) -> f64,
    gradient: Option<&dyn Fn(DVec3) -> DVec3>,
    p: DVec3,
) -> DVec3 {
    if let Some(grad) = gradient {
        return grad(p);
    }
    let h = 1e-6 * (1.0 + p.abs().max_element());
    DVec3::new(
        f(p + DVec3::X * h) - f(p - DVec3::X * h),
        f(p + DVec3::Y * h) - f(p - DVec3::Y * h),
        f(p + DVec3::Z * h) - f(p - DVec3::Z * h),
    ) / (2.0 * h)
}

fn finish(
    ray: &Ray,
    t: f64,
    iterations: usize,
    f: &impl Fn(DVec3) -> f64,
    gradient: Option<&dyn Fn(DVec3) -> DVec3>,
) -> Outcome {
    match Hit::new(ray, t, normal_at(f, gradient, ray.at(t))) {
        Ok(hit) => Outcome::Hit { hit, iterations },
        // A zero gradient at the root (a singular point): no normal to report.
        Err(_) => Outcome::Undecided {
            reason: Undecided::Tangent,
            t,
        },
    }
}

/// The first root ahead by plain bisection inside the bracket that marching finds (see the
/// module): one halving per iteration, so about log₂(h/tolerance) iterations, and never a step
/// outside the bracket. The baseline the faster refinements are measured against. Errors: bad
/// settings.
///
/// ```
/// use luz::intersect::{implicit::{bisection, Bracketing}, Ray};
/// use glam::DVec3;
/// let unit_sphere = |p: DVec3| p.length_squared() - 1.0;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z)?;
/// let out = bisection(&ray, unit_sphere, 0.0, &Bracketing::default())?;
/// assert!((out.hit().unwrap().t - 2.0).abs() < 1e-11);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn bisection(
    ray: &Ray,
    f: impl Fn(DVec3) -> f64,
    t_min: f64,
    settings: &Bracketing,
) -> Result<Outcome> {
    settings.validate()?;
    let g = |t: f64| f(ray.at(t));
    let (mut lo, mut hi, mut g_lo, _) = match bracket(&g, t_min, settings) {
        Ok(b) => b,
        Err(outcome) => return Ok(outcome),
    };
    let mut iterations = 0;
    while hi - lo > settings.tolerance {
        if iterations == settings.max_iterations {
            return Ok(Outcome::Undecided {
                reason: Undecided::IterationCap,
                t: 0.5 * (lo + hi),
            });
        }
        let mid = 0.5 * (lo + hi);
        let g_mid = g(mid);
        if g_mid == 0.0 {
            lo = mid;
            hi = mid;
            break;
        }
        if g_mid.signum() == g_lo.signum() {
            lo = mid;
            g_lo = g_mid;
        } else {
            hi = mid;
        }
        iterations += 1;
    }
    Ok(finish(ray, 0.5 * (lo + hi), iterations, &f, None))
}

/// The first root of f along the ray after t_min: bracketing by marching, then Newton's method
/// with a bisection fallback whenever a Newton step leaves the bracket (or g' = 0). The
/// derivative is g'(t) = ∇f·d with the given gradient, else a central difference.
/// Errors: bad settings.
///
/// ```
/// use luz::intersect::{implicit::{newton_bisection, Bracketing}, Ray};
/// use glam::DVec3;
/// let unit_sphere = |p: DVec3| p.length_squared() - 1.0;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z)?;
/// let out = newton_bisection(&ray, unit_sphere, Some(&|p: DVec3| 2.0 * p), 0.0, &Bracketing::default())?;
/// assert!((out.hit().unwrap().t - 2.0).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn newton_bisection(
    ray: &Ray,
    f: impl Fn(DVec3) -> f64,
    gradient: Option<&dyn Fn(DVec3) -> DVec3>,
    t_min: f64,
    settings: &Bracketing,
) -> Result<Outcome> {
    settings.validate()?;
    let g = |t: f64| f(ray.at(t));
    let (mut lo, mut hi, mut g_lo, _) = match bracket(&g, t_min, settings) {
        Ok(b) => b,
        Err(outcome) => return Ok(outcome),
    };
    let dg = |t: f64| match gradient {
        Some(grad) => grad(ray.at(t)).dot(ray.direction),
        None => {
            let h = 1e-7 * (1.0 + t.abs());
            (g(t + h) - g(t - h)) / (2.0 * h)
        }
    };
    let mut t = 0.5 * (lo + hi);
    for i in 1..=settings.max_iterations {
        let gt = g(t);
        if gt == 0.0 || (hi - lo) < settings.tolerance {
            return Ok(finish(ray, t, i, &f, gradient));
        }
        if gt.signum() == g_lo.signum() {
            lo = t;
            g_lo = gt;
        } else {
            hi = t;
        }
        let d = dg(t);
        let newton = t - gt / d;
        let next = if d != 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - t).abs() < settings.tolerance {
            return Ok(finish(ray, next, i, &f, gradient));
        }
        t = next;
    }
    Ok(Outcome::Undecided {
        reason: Undecided::IterationCap,
        t,
    })
}

/// The first root of f along the ray after t_min: bracketing by marching, then the Illinois
/// variant of regula falsi (the false-position point c = (a g_b − b g_a)/(g_b − g_a), halving
/// the stale end's value when the same end is kept twice), which converges superlinearly and
/// never leaves the bracket. Needs no derivative. Errors: bad settings.
///
/// ```
/// use luz::intersect::{implicit::{illinois, Bracketing}, Ray};
/// use glam::DVec3;
/// let plane = |p: DVec3| p.z - 1.5;
/// let ray = Ray::new(DVec3::ZERO, DVec3::Z)?;
/// let out = illinois(&ray, plane, 0.0, &Bracketing::default())?;
/// assert!((out.hit().unwrap().t - 1.5).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn illinois(
    ray: &Ray,
    f: impl Fn(DVec3) -> f64,
    t_min: f64,
    settings: &Bracketing,
) -> Result<Outcome> {
    settings.validate()?;
    let g = |t: f64| f(ray.at(t));
    let (mut a, mut b, mut ga, mut gb) = match bracket(&g, t_min, settings) {
        Ok(br) => br,
        Err(outcome) => return Ok(outcome),
    };
    if gb == 0.0 {
        return Ok(finish(ray, b, 0, &f, None));
    }
    let mut side = 0i8;
    for i in 1..=settings.max_iterations {
        let c = (a * gb - b * ga) / (gb - ga);
        let gc = g(c);
        if gc == 0.0 || (b - a).abs() < settings.tolerance {
            return Ok(finish(ray, c, i, &f, None));
        }
        if gc.signum() == gb.signum() {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() < settings.tolerance {
            return Ok(finish(ray, c, i, &f, None));
        }
    }
    Ok(Outcome::Undecided {
        reason: Undecided::IterationCap,
        t: 0.5 * (a + b),
    })
}

/// Settings of sphere tracing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SphereTracing {
    /// How far to search, in distance along the ray.
    pub t_max: f64,
    /// A distance below this counts as a hit.
    pub epsilon: f64,
    /// The cap on steps.
    pub max_steps: usize,
}

impl Default for SphereTracing {
    /// t_max 100, epsilon 1e-9, 1000 steps.
    fn default() -> Self {
        Self {
            t_max: 100.0,
            epsilon: 1e-9,
            max_steps: 1000,
        }
    }
}

/// Sphere tracing (Hart 1996) of a signed distance function: t ← t + sdf(P(t)) until
/// sdf < ε (a hit), t > t_max (a miss) or the step cap (undecided). The direction is normalised
/// first, but the returned t is in the units of the ray's own direction. The normal is the
/// gradient of the SDF by central differences. Precondition: `sdf` is a distance bound
/// (|∇sdf| ≤ 1), or the march can overshoot. Errors: bad settings.
///
/// ```
/// use luz::intersect::{implicit::{sphere_trace, SphereTracing}, Ray};
/// use glam::DVec3;
/// let sdf = |p: DVec3| p.length() - 1.0;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z * 2.0)?;
/// let out = sphere_trace(&ray, sdf, 0.0, &SphereTracing::default())?;
/// assert!((out.hit().unwrap().t - 1.0).abs() < 1e-8); // distance 2 at speed 2
/// # Ok::<(), luz::Error>(())
/// ```
pub fn sphere_trace(
    ray: &Ray,
    sdf: impl Fn(DVec3) -> f64,
    t_min: f64,
    settings: &SphereTracing,
) -> Result<Outcome> {
    positive("t_max", settings.t_max)?;
    positive("epsilon", settings.epsilon)?;
    let speed = ray.direction.length();
    let unit = ray.normalized();
    let mut s = t_min * speed; // distance along the ray
    for i in 1..=settings.max_steps {
        let d = sdf(unit.at(s));
        if d.abs() < settings.epsilon {
            return Ok(finish(ray, s / speed, i, &sdf, None));
        }
        s += d.abs();
        if s > settings.t_max {
            return Ok(Outcome::Miss);
        }
    }
    Ok(Outcome::Undecided {
        reason: Undecided::IterationCap,
        t: s / speed,
    })
}

/// The torus of major radius R and minor radius r around the z axis, as an implicit quartic:
/// f(p) = (|p|² + R² − r²)² − 4R²(x² + y²). Negative inside the tube.
///
/// ```
/// use luz::intersect::implicit::torus;
/// use glam::DVec3;
/// assert!(torus(DVec3::new(3.0, 0.0, 0.0), 2.0, 1.0).abs() < 1e-12); // outer equator
/// assert!(torus(DVec3::new(2.0, 0.0, 0.0), 2.0, 1.0) < 0.0); // tube centre
/// ```
pub fn torus(p: DVec3, major: f64, minor: f64) -> f64 {
    let k = p.length_squared() + major * major - minor * minor;
    k * k - 4.0 * major * major * (p.x * p.x + p.y * p.y)
}

/// The gradient of [`torus`]: 4k p − 8R²(x, y, 0) with k = |p|² + R² − r².
///
/// ```
/// use luz::intersect::implicit::torus_gradient;
/// use glam::DVec3;
/// let g = torus_gradient(DVec3::new(3.0, 0.0, 0.0), 2.0, 1.0);
/// assert!(g.x > 0.0 && g.y == 0.0 && g.z == 0.0); // outward on the outer equator
/// ```
pub fn torus_gradient(p: DVec3, major: f64, minor: f64) -> DVec3 {
    let k = p.length_squared() + major * major - minor * minor;
    4.0 * k * p - 8.0 * major * major * DVec3::new(p.x, p.y, 0.0)
}

/// The exact signed distance to the torus: √((√(x² + y²) − R)² + z²) − r.
///
/// ```
/// use luz::intersect::implicit::torus_distance;
/// use glam::DVec3;
/// assert!((torus_distance(DVec3::new(5.0, 0.0, 0.0), 2.0, 1.0) - 2.0).abs() < 1e-15);
/// ```
pub fn torus_distance(p: DVec3, major: f64, minor: f64) -> f64 {
    let q = (p.x * p.x + p.y * p.y).sqrt() - major;
    (q * q + p.z * p.z).sqrt() - minor
}
