//! Ray–surface intersection (§6.5): plane, sphere, triangle, quadric and implicit surfaces.
//!
//! A [`Ray`] is P(t) = origin + t·direction. The direction need not be unit length; each
//! function says whether it normalises it, and every `t` it returns is in the units of the
//! direction as given (so P(t) is always `ray.at(t)`).
//!
//! Where a problem has several methods, they sit side by side, each documented with where it
//! breaks: the sphere has the chapter's geometric method, the textbook quadratic and a robust
//! one ([`sphere`]); the triangle has Möller–Trumbore and a watertight test ([`triangle`]);
//! implicit surfaces have bracketing root finders and sphere tracing ([`implicit`]).
//!
//! Each intersection returns the nearest hit with t > `t_min`, so a secondary ray can start on a
//! surface and skip it by passing a small `t_min` (or, better, an origin offset along the
//! normal).

pub mod bvh;
pub mod implicit;
pub mod interval;
pub mod plane;
pub mod quadric;
pub mod sphere;
pub mod surface;
pub mod triangle;

use crate::error::{Error, Result};
use glam::DVec3;
use serde::Serialize;

pub use interval::Interval;

/// A ray P(t) = origin + t·direction, t ≥ 0 ahead of the origin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ray {
    /// Where the ray starts (P_s, E or P₀ in the chapter).
    pub origin: DVec3,
    /// Its direction (d or V in the chapter); any non-zero finite length.
    pub direction: DVec3,
}

impl Ray {
    /// A ray, checked: a finite origin and a finite, non-zero direction. The direction is kept as
    /// given (not normalised).
    ///
    /// ```
    /// use luz::intersect::Ray;
    /// use glam::DVec3;
    /// let r = Ray::new(DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0))?;
    /// assert_eq!(r.at(1.5), DVec3::new(0.0, 0.0, 3.0));
    /// assert!(Ray::new(DVec3::ZERO, DVec3::ZERO).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(origin: DVec3, direction: DVec3) -> Result<Self> {
        if !origin.is_finite() {
            return Err(Error::Domain {
                name: "origin",
                value: first_non_finite(origin),
                expected: "finite coordinates",
            });
        }
        if !direction.is_finite() || direction.length_squared() == 0.0 {
            return Err(Error::ZeroVector { name: "direction" });
        }
        Ok(Self { origin, direction })
    }

    /// The point P(t) = origin + t·direction.
    ///
    /// ```
    /// use luz::intersect::Ray;
    /// use glam::DVec3;
    /// assert_eq!(Ray::new(DVec3::X, DVec3::Y)?.at(2.0), DVec3::new(1.0, 2.0, 0.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + t * self.direction
    }

    /// The same ray with a unit direction (t then measures distance).
    ///
    /// ```
    /// use luz::intersect::Ray;
    /// use glam::DVec3;
    /// assert_eq!(Ray::new(DVec3::ZERO, DVec3::Z * 4.0)?.normalized().direction, DVec3::Z);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn normalized(&self) -> Self {
        Self {
            origin: self.origin,
            direction: self.direction.normalize(),
        }
    }
}

/// Where a ray meets a surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hit {
    /// The ray parameter: the point is `ray.at(t)`.
    pub t: f64,
    /// The point of intersection.
    pub point: DVec3,
    /// The unit surface normal at the point, turned to face the ray's origin (against the
    /// direction), as shading wants it.
    pub normal: DVec3,
    /// `true` if the ray hit the side the surface's own (outward) normal points to; `false` if
    /// it came from inside or behind.
    pub front_face: bool,
}

impl Hit {
    /// A hit at t on `ray`, with the surface's outward normal (any non-zero length) turned to
    /// face the ray. Errors: a zero or non-finite normal.
    ///
    /// ```
    /// use luz::intersect::{Hit, Ray};
    /// use glam::DVec3;
    /// let ray = Ray::new(DVec3::ZERO, DVec3::Z)?;
    /// let hit = Hit::new(&ray, 2.0, DVec3::Z * 3.0)?; // hit from behind
    /// assert_eq!((hit.normal, hit.front_face), (-DVec3::Z, false));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(ray: &Ray, t: f64, outward_normal: DVec3) -> Result<Self> {
        let n = crate::error::unit("normal", outward_normal)?;
        let front_face = ray.direction.dot(n) < 0.0;
        Ok(Self {
            t,
            point: ray.at(t),
            normal: if front_face { n } else { -n },
            front_face,
        })
    }
}

/// The one place where a secondary ray (reflected, refracted or towards a light) starts: at
/// surface point P moved off the surface along `side`, the unit normal on the side the ray
/// leaves by, by 10⁻⁷ (1 + |P|∞), then along `direction`. The offset grows with |P| so that it
/// stays above the rounding of P's coordinates; with it a secondary ray needs no epsilon on t
/// and a surface does not shadow itself (as pbrt-v4's `SpawnRay`, with a fixed relative bound
/// where pbrt carries the error of each hit).
///
/// ```
/// use luz::intersect::spawn_ray;
/// use glam::DVec3;
/// let r = spawn_ray(DVec3::new(0.0, 1.0, 0.0), DVec3::Y, DVec3::X);
/// assert_eq!(r.origin, DVec3::new(0.0, 1.0 + 2e-7, 0.0));
/// assert_eq!(r.direction, DVec3::X);
/// ```
#[must_use]
pub fn spawn_ray(point: DVec3, side: DVec3, direction: DVec3) -> Ray {
    Ray {
        origin: point + side * (1e-7 * (1.0 + point.abs().max_element())),
        direction,
    }
}

fn first_non_finite(v: DVec3) -> f64 {
    [v.x, v.y, v.z]
        .into_iter()
        .find(|c| !c.is_finite())
        .unwrap_or(f64::NAN)
}
