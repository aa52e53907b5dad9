//! The surfaces a scene is made of, and the dispatch over them (§6.5): a cheap test that gives
//! only the ray parameter t, for the nearest-hit search and shadow rays, and the full hit record
//! (point, normal, side), built only for the winner (as pbrt-v4's `BasicIntersect` and
//! `InteractionFromIntersection`).

use super::bvh::Aabb;
use super::implicit::{Outcome, SphereTracing, sphere_trace, torus_distance, torus_gradient};
use super::plane::{PlaneIntersection, intersect_plane, plane_parameter_in};
use super::quadric::Quadric;
use super::sphere::{Sphere, SphereMethod};
use super::triangle::watertight;
use super::{Hit, Interval, Ray};
use glam::DVec3;

/// A surface: one of the chapter's shapes, with the data its tests need and nothing more.
#[derive(Debug, Clone)]
pub enum Surface {
    /// See [`Sphere`].
    Sphere(Sphere),
    /// A plane through `point` with unit `normal`, optionally clipped to an axis-aligned box.
    Plane {
        /// A point.
        point: DVec3,
        /// Unit normal.
        normal: DVec3,
        /// Bounds (min, max): hits outside are ignored.
        bounds: Option<(DVec3, DVec3)>,
    },
    /// A flat triangle (its geometric normal), by the watertight test.
    Triangle([DVec3; 3]),
    /// A mesh triangle with vertex normals, Phong-interpolated (§6.6).
    SmoothTriangle([DVec3; 3], [DVec3; 3]),
    /// A quadric with an optional clip box.
    Quadric(Quadric, Option<(DVec3, DVec3)>),
    /// A torus about the z axis: centre, R, r (R > r > 0), by sphere tracing.
    Torus(DVec3, f64, f64),
}

/// Sphere tracing for the torus: far enough for any scene, to 10⁻⁹.
const TORUS_TRACING: SphereTracing = SphereTracing {
    t_max: 1e4,
    epsilon: 1e-9,
    max_steps: 1000,
};

impl Surface {
    /// The ray parameter of the nearest hit in `range`, with no hit record (no normal): what
    /// the nearest-hit search and shadow rays need. For a sphere the robust roots, for a plane
    /// t = n̂·(P₀ − E)/(n̂·d) with n̂ unit (no square root, no division behind the origin); the
    /// other surfaces solve in full.
    ///
    /// ```
    /// use luz::intersect::{Interval, Ray, sphere::Sphere, surface::Surface};
    /// use glam::DVec3;
    /// let s = Surface::Sphere(Sphere::new(DVec3::ZERO, 1.0)?);
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z)?;
    /// assert_eq!(s.basic_intersect(&ray, Interval::AHEAD), Some(4.0));
    /// assert_eq!(s.basic_intersect(&ray, Interval::up_to(4.0)), None);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn basic_intersect(&self, ray: &Ray, range: Interval) -> Option<f64> {
        match self {
            Surface::Sphere(s) => s.parameter_in(ray, range),
            Surface::Plane {
                point,
                normal,
                bounds,
            } => {
                let t = plane_parameter_in(ray, *point, *normal, range)?;
                match bounds {
                    Some((lo, hi)) => {
                        let p = ray.at(t);
                        (p.cmpge(*lo).all() && p.cmple(*hi).all()).then_some(t)
                    }
                    None => Some(t),
                }
            }
            _ => self.intersect(ray, range).map(|h| h.t),
        }
    }

    /// The hit record at a t that [`Surface::basic_intersect`] found: built from t for spheres
    /// and planes (the same point and normal that intersecting again gives, without solving
    /// again), by intersecting for the other surfaces.
    ///
    /// ```
    /// use luz::intersect::{Interval, Ray, sphere::Sphere, surface::Surface};
    /// use glam::DVec3;
    /// let s = Surface::Sphere(Sphere::new(DVec3::ZERO, 1.0)?);
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z)?;
    /// let t = s.basic_intersect(&ray, Interval::AHEAD).unwrap();
    /// assert_eq!(s.interaction(&ray, t), s.intersect(&ray, Interval::AHEAD));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn interaction(&self, ray: &Ray, t: f64) -> Option<Hit> {
        let outward = match self {
            Surface::Sphere(s) => ray.at(t) - s.center(),
            Surface::Plane { normal, .. } => *normal,
            _ => return self.intersect(ray, Interval::AHEAD),
        };
        Hit::new(ray, t, outward).ok()
    }

    /// Where rays that leave a hit at `point` on the side of `normal` (the hit's normal, facing
    /// the incoming ray) start from, before [`super::spawn_ray`]'s offset: for a Phong-shaded
    /// triangle the point lifted to the curved surface of its vertex normals
    /// ([`crate::shading::curved_surface_point`], which keeps shadow rays from meeting the
    /// neighbouring triangles along the shadow terminator), `point` itself for every other
    /// surface.
    ///
    /// ```
    /// use luz::intersect::surface::Surface;
    /// use glam::DVec3;
    /// let a = [DVec3::X, DVec3::Y, DVec3::Z];
    /// let p = (a[0] + a[1] + a[2]) / 3.0;
    /// let out = p.normalize();
    /// let lifted = Surface::SmoothTriangle(a, a).leaving_point(p, out);
    /// assert!(lifted.length() > p.length()); // out towards the unit sphere
    /// assert_eq!(Surface::Triangle(a).leaving_point(p, out), p);
    /// ```
    #[must_use]
    #[inline]
    pub fn leaving_point(&self, point: DVec3, normal: DVec3) -> DVec3 {
        match self {
            Surface::SmoothTriangle(v, n) => lifted_point(point, normal, v, n),
            _ => point,
        }
    }

    /// The nearest hit in `range` with its record: point, normal facing the ray, side.
    ///
    /// ```
    /// use luz::intersect::{Interval, Ray, surface::Surface};
    /// use glam::DVec3;
    /// let floor = Surface::Plane { point: DVec3::ZERO, normal: DVec3::Y, bounds: None };
    /// let ray = Ray::new(DVec3::new(0.0, 2.0, 0.0), DVec3::new(1.0, -1.0, 0.0))?;
    /// let hit = floor.intersect(&ray, Interval::AHEAD).unwrap();
    /// assert_eq!((hit.t, hit.point, hit.normal), (2.0, DVec3::new(2.0, 0.0, 0.0), DVec3::Y));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn intersect(&self, ray: &Ray, range: Interval) -> Option<Hit> {
        let hit = match self {
            Surface::Sphere(s) => s.intersect(ray, range.min, SphereMethod::Robust),
            Surface::Plane {
                point,
                normal,
                bounds,
            } => match intersect_plane(ray, *point, *normal, range.min).ok()? {
                PlaneIntersection::Hit(h) => match bounds {
                    Some((lo, hi)) if !(h.point.cmpge(*lo).all() && h.point.cmple(*hi).all()) => {
                        None
                    }
                    _ => Some(h),
                },
                _ => None,
            },
            Surface::Triangle([a, b, c]) => watertight(ray, *a, *b, *c, range.min).map(|h| h.hit),
            Surface::SmoothTriangle([a, b, c], normals) => {
                let h = watertight(ray, *a, *b, *c, range.min)?;
                // Phong shading (§6.6): the normal interpolated from the vertices'.
                let n = crate::shading::phong_normal(h.barycentric, *normals).ok()?;
                Hit::new(ray, h.t, n).ok()
            }
            Surface::Quadric(q, clip) => q.intersect(ray, range.min, range.max, *clip),
            Surface::Torus(c, big, small) => {
                let local = Ray {
                    origin: ray.origin - *c,
                    direction: ray.direction,
                };
                let traced = sphere_trace(
                    &local,
                    |p| torus_distance(p, *big, *small),
                    range.min,
                    &TORUS_TRACING,
                );
                match traced.ok()? {
                    Outcome::Hit { hit, .. } => {
                        Hit::new(ray, hit.t, torus_gradient(hit.point, *big, *small)).ok()
                    }
                    _ => None,
                }
            }
        }?;
        range.contains(hit.t).then_some(hit)
    }

    /// Whether the surface lies in one plane and its hits carry that plane's normal (a plane, a
    /// flat triangle): then a ray that [`super::spawn_ray`] starts off one of its points, on
    /// the side its direction goes to, cannot meet it again, and need not test it. Not a
    /// Phong-shaded triangle, whose rays leave by its shading normal's side.
    ///
    /// ```
    /// use luz::intersect::{Interval, spawn_ray, surface::Surface};
    /// use glam::DVec3;
    /// let floor = Surface::Plane { point: DVec3::ZERO, normal: DVec3::Y, bounds: None };
    /// assert!(floor.is_flat());
    /// let up = DVec3::new(0.3, 1.0, 0.0).normalize();
    /// let ray = spawn_ray(DVec3::new(5.0, 0.0, -2.0), DVec3::Y, up);
    /// assert_eq!(floor.basic_intersect(&ray, Interval::AHEAD), None); // what skipping it assumes
    /// ```
    #[must_use]
    pub fn is_flat(&self) -> bool {
        matches!(self, Surface::Plane { .. } | Surface::Triangle(_))
    }

    /// The surface's axis-aligned box, padded by 10⁻⁹ (1 + |corner|∞) so that rounding never
    /// clips the surface; `None` for a plane or an unclipped quadric (unbounded).
    ///
    /// ```
    /// use luz::intersect::{sphere::Sphere, surface::Surface};
    /// use glam::DVec3;
    /// let b = Surface::Sphere(Sphere::new(DVec3::ZERO, 1.0)?).bounds().unwrap();
    /// assert!((b.hi - DVec3::ONE).abs().max_element() < 1e-8);
    /// let floor = Surface::Plane { point: DVec3::ZERO, normal: DVec3::Y, bounds: None };
    /// assert!(floor.bounds().is_none());
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn bounds(&self) -> Option<Aabb> {
        let b = match self {
            Surface::Sphere(s) => {
                let r = DVec3::splat(s.radius());
                Aabb {
                    lo: s.center() - r,
                    hi: s.center() + r,
                }
            }
            Surface::Triangle([a, b, c]) | Surface::SmoothTriangle([a, b, c], _) => Aabb {
                lo: a.min(*b).min(*c),
                hi: a.max(*b).max(*c),
            },
            Surface::Torus(c, big, small) => {
                let e = DVec3::new(big + small, big + small, *small);
                Aabb {
                    lo: *c - e,
                    hi: *c + e,
                }
            }
            Surface::Quadric(_, Some((lo, hi))) => Aabb { lo: *lo, hi: *hi },
            Surface::Plane { .. } | Surface::Quadric(_, None) => return None,
        };
        let pad = DVec3::splat(1e-9 * (1.0 + b.lo.abs().max(b.hi.abs()).max_element()));
        Some(Aabb {
            lo: b.lo - pad,
            hi: b.hi + pad,
        })
    }
}

/// [`Surface::leaving_point`] on a Phong-shaded triangle (vertices `v`, vertex normals `n`):
/// kept out of line, so the test for the other surfaces stays a branch.
#[inline(never)]
fn lifted_point(point: DVec3, normal: DVec3, v: &[DVec3; 3], n: &[DVec3; 3]) -> DVec3 {
    // The vertex normals turned, as the hit's normal was, to the side the rays leave by.
    let side = if (n[0] + n[1] + n[2]).dot(normal) < 0.0 {
        -1.0
    } else {
        1.0
    };
    crate::shading::barycentric(point, v[0], v[1], v[2])
        .and_then(|w| crate::shading::curved_surface_point(point, w, *v, n.map(|x| side * x)))
        .unwrap_or(point)
}
