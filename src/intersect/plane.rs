//! Ray–plane intersection in point–normal form (§6.5, Exercises 6.17 and 6.19).
//!
//! A point P lies on the plane through P₀ with normal n when (P − P₀)·n = 0. Substituting the ray
//! P(t) = P_s + t d:
//!
//! (P_s + t d − P₀)·n = t (n·d) + n·(P_s − P₀) = 0  ⇒  t = n·(P₀ − P_s) / (n·d).
//!
//! The chapter writes the middle step as t n·d − n·(P_s − P₀) and ends with
//! t = n·(P_s − P₀)/(n·d): the sign is wrong (see the errata). Exercise 6.19's numbers show it: the
//! chapter's t gives a point 2/√6 off the plane.

use super::{Hit, Ray};
use crate::error::{Result, unit};
use glam::DVec3;
use serde::Serialize;

/// Tolerance on |n̂·d̂| below which a ray counts as parallel to a plane, and on the distance
/// (relative to the scene's scale) below which a parallel ray counts as lying in it.
pub const PARALLEL_TOLERANCE: f64 = 1e-12;

/// The outcomes of a ray meeting a plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum PlaneIntersection {
    /// The ray meets the plane ahead, at t > t_min.
    Hit(Hit),
    /// The line meets the plane, but at t ≤ t_min (behind the origin, or at it).
    Behind {
        /// The line's parameter at the plane.
        t: f64,
    },
    /// n·d = 0 and the origin is off the plane: no intersection.
    Parallel,
    /// n·d = 0 and the origin is on the plane: the whole ray lies in it.
    InPlane,
}

impl PlaneIntersection {
    /// The hit, if the ray meets the plane ahead.
    ///
    /// ```
    /// use luz::intersect::plane::PlaneIntersection;
    /// assert!(PlaneIntersection::Parallel.hit().is_none());
    /// ```
    pub fn hit(&self) -> Option<Hit> {
        match self {
            PlaneIntersection::Hit(h) => Some(*h),
            _ => None,
        }
    }
}

/// The line parameter where the ray meets the plane through `point` with normal `normal`:
/// t = n·(P₀ − P_s) / (n·d), or `None` if the ray is parallel to the plane (|n̂·d̂| <
/// [`PARALLEL_TOLERANCE`]). The direction is not normalised, so t is in its units.
/// Errors: a zero normal.
///
/// ```
/// use luz::intersect::{plane::plane_parameter, Ray};
/// use glam::DVec3;
/// // Exercise 6.19: t = n·(P₀ − P_s)/(n·d) = (−1)/(−1) = 1.
/// let ray = Ray::new(DVec3::new(-2.0, 1.0, 2.0), DVec3::new(1.0, 0.0, -1.0))?;
/// let t = plane_parameter(&ray, DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, 1.0, 2.0))?;
/// assert_eq!(t, Some(1.0));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn plane_parameter(ray: &Ray, point: DVec3, normal: DVec3) -> Result<Option<f64>> {
    // t is scale-invariant in n, so n is used as given; only its length is checked.
    unit("normal", normal)?;
    Ok(parameter(ray, point, normal, normal.length()))
}

/// [`plane_parameter`] for a normal that is already unit length (not checked): the inner loop
/// of the tracer. `None` when |n̂·d| < [`PARALLEL_TOLERANCE`] |d|.
///
/// ```
/// use luz::intersect::{plane::plane_parameter_unit, Ray};
/// use glam::DVec3;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, 3.0), -DVec3::Z)?;
/// assert_eq!(plane_parameter_unit(&ray, DVec3::ZERO, DVec3::Z), Some(3.0));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn plane_parameter_unit(ray: &Ray, point: DVec3, unit_normal: DVec3) -> Option<f64> {
    parameter(ray, point, unit_normal, 1.0)
}

/// [`plane_parameter_unit`]'s t when it lies in `range`: the tracer's t-only test. For a range
/// that starts at or after 0, a plane behind the origin (n̂·(P₀ − P_s) and n̂·d of opposite
/// signs, or a zero numerator: t ≤ 0) is rejected before the division, with the same result.
///
/// ```
/// use luz::intersect::{plane::plane_parameter_in, Interval, Ray};
/// use glam::DVec3;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, 3.0), -DVec3::Z)?;
/// assert_eq!(plane_parameter_in(&ray, DVec3::ZERO, DVec3::Z, Interval::AHEAD), Some(3.0));
/// assert_eq!(plane_parameter_in(&ray, DVec3::ZERO, DVec3::Z, Interval::up_to(3.0)), None);
/// let away = Ray::new(DVec3::new(0.0, 0.0, 3.0), DVec3::Z)?;
/// assert_eq!(plane_parameter_in(&away, DVec3::ZERO, DVec3::Z, Interval::AHEAD), None);
/// # Ok::<(), luz::Error>(())
/// ```
#[inline]
pub fn plane_parameter_in(
    ray: &Ray,
    point: DVec3,
    unit_normal: DVec3,
    range: super::Interval,
) -> Option<f64> {
    let n_dot_d = unit_normal.dot(ray.direction);
    let num = unit_normal.dot(point - ray.origin);
    let ahead = (num > 0.0 && n_dot_d > 0.0) || (num < 0.0 && n_dot_d < 0.0);
    if range.min >= 0.0 && !ahead {
        return None;
    }
    let bound = PARALLEL_TOLERANCE;
    if n_dot_d * n_dot_d < bound * bound * ray.direction.length_squared() {
        return None;
    }
    let t = num / n_dot_d;
    range.contains(t).then_some(t)
}

/// t = n·(P₀ − P_s)/(n·d), or `None` when |n·d| < tolerance · |n| |d|.
fn parameter(ray: &Ray, point: DVec3, n: DVec3, n_len: f64) -> Option<f64> {
    let n_dot_d = n.dot(ray.direction);
    // |n·d| < tol |n| |d|, squared: no square root per ray.
    let bound = PARALLEL_TOLERANCE * n_len;
    if n_dot_d * n_dot_d < bound * bound * ray.direction.length_squared() {
        return None;
    }
    Some(n.dot(point - ray.origin) / n_dot_d)
}

/// Intersects a ray with the plane through `point` with normal `normal` (any non-zero length),
/// returning the nearest hit with t > `t_min` or the reason there is none. §6.5.
///
/// The hit's normal faces the ray; `front_face` says whether the ray came from the side `normal`
/// points to. Errors: a zero normal.
///
/// ```
/// use luz::intersect::{plane::{intersect_plane, PlaneIntersection}, Ray};
/// use glam::DVec3;
/// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), DVec3::new(0.0, 0.0, -2.0))?;
/// let hit = intersect_plane(&ray, DVec3::ZERO, DVec3::Z, 0.0)?.hit().unwrap();
/// assert_eq!((hit.t, hit.point, hit.front_face), (2.5, DVec3::ZERO, true));
/// let along = Ray::new(DVec3::ZERO, DVec3::X)?;
/// assert_eq!(intersect_plane(&along, DVec3::ZERO, DVec3::Z, 0.0)?, PlaneIntersection::InPlane);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn intersect_plane(
    ray: &Ray,
    point: DVec3,
    normal: DVec3,
    t_min: f64,
) -> Result<PlaneIntersection> {
    match plane_parameter(ray, point, normal)? {
        None => {
            let n = unit("normal", normal)?;
            let offset = n.dot(ray.origin - point).abs();
            let scale = 1.0
                + ray
                    .origin
                    .abs()
                    .max_element()
                    .max(point.abs().max_element());
            Ok(if offset <= PARALLEL_TOLERANCE * scale {
                PlaneIntersection::InPlane
            } else {
                PlaneIntersection::Parallel
            })
        }
        Some(t) if t > t_min => Ok(PlaneIntersection::Hit(Hit::new(ray, t, normal)?)),
        Some(t) => Ok(PlaneIntersection::Behind { t }),
    }
}
