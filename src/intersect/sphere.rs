//! Ray–sphere intersection (§6.5, Exercise 6.20): three methods side by side.
//!
//! For a ray P(t) = E + t d and a sphere of centre O and radius r, with f = E − O, the points of
//! intersection solve |f + t d|² = r², the quadratic (d·d) t² + 2 (f·d) t + (f·f − r²) = 0.
//!
//! | method | formula | breaks when |
//! |---|---|---|
//! | [`chapter_roots`] | v = EO·V, d = √(r² − (EO·EO − v²)), P = E + (v − d)V | V is not unit length (wrong t); the eye is inside (v − d < 0: the point behind the eye); far, small spheres in f32 (EO·EO − v² cancels) |
//! | [`naive_roots`] | t = (−b ∓ √(b² − 4ac))/2a | far, small spheres (b² − 4ac cancels); one root loses its digits when b² ≫ 4ac |
//! | [`robust_roots`] | Δ = a(r² − \|f − (f·d/a)d\|²), q = b + sign(b)√Δ, t = c/q, q/a | in f32 for far spheres: from D/r ≈ 10⁴ the rounding of the ray itself (2⁻²⁴ D at the sphere) turns hits near the rim into misses and back (`luz study sphere`); in f64 nothing up to D/r = 10⁸ |
//!
//! The robust method is the one of Haines, Günther and Akenine-Möller, "Precision Improvements
//! for Ray/Sphere Intersection" (*Ray Tracing Gems*, 2019, ch. 7): the discriminant is computed
//! from the distance of the centre to the ray's line (Hearn and Baker's form), which does not
//! cancel, and the two roots from the numerically stable pair c/q and q/a.
//!
//! The root functions are generic over `f32` and `f64` (the speed/accuracy study compares both)
//! and take points as `[T; 3]`; [`Sphere`] is the f64 interface with checked inputs that the rest
//! of luz uses.

use super::{Hit, Ray};
use crate::error::{Error, Result, positive};
use glam::DVec3;
use num_traits::Float;
use serde::Serialize;

/// The two parameters at which a ray's line meets a sphere, `near ≤ far` (equal for a tangent).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Roots<T> {
    /// The smaller root.
    pub near: T,
    /// The larger root.
    pub far: T,
}

impl<T: Float> Roots<T> {
    fn sorted(a: T, b: T) -> Self {
        if a <= b {
            Roots { near: a, far: b }
        } else {
            Roots { near: b, far: a }
        }
    }

    /// The smallest root greater than `t_min`: `near` if it is ahead, else `far` if it is
    /// (the origin is inside), else `None` (the sphere is behind).
    ///
    /// ```
    /// use luz::intersect::sphere::Roots;
    /// let r = Roots { near: -1.0, far: 3.0 };
    /// assert_eq!(r.nearest_after(0.0), Some(3.0));
    /// assert_eq!(r.nearest_after(5.0), None);
    /// ```
    pub fn nearest_after(&self, t_min: T) -> Option<T> {
        if self.near > t_min {
            Some(self.near)
        } else if self.far > t_min {
            Some(self.far)
        } else {
            None
        }
    }
}

fn sub<T: Float>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot<T: Float>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The chapter's geometric method, as written (§6.5): v = EO·V, disc = r² − (EO·EO − v²);
/// if disc > 0 the roots are v ∓ √disc, and the chapter's point is P = E + (v − √disc)V.
///
/// Preconditions (the chapter's, unstated there): V is unit length — otherwise v is not the
/// distance along the ray and both roots are wrong; and E is outside the sphere — otherwise
/// v − √disc < 0 and the chapter's P is behind the eye. A tangent ray (disc = 0) is a miss, as the
/// chapter's strict inequality says. Both roots are returned so that callers can see the second.
///
/// ```
/// use luz::intersect::sphere::chapter_roots;
/// // Eye at z = 5 looking down −z at the unit sphere: v = 5, disc = 1, roots 4 and 6.
/// let r = chapter_roots([0.0, 0.0, 5.0], [0.0, 0.0, -1.0], [0.0; 3], 1.0).unwrap();
/// assert_eq!((r.near, r.far), (4.0, 6.0));
/// ```
pub fn chapter_roots<T: Float>(
    eye: [T; 3],
    direction: [T; 3],
    center: [T; 3],
    radius: T,
) -> Option<Roots<T>> {
    let eo = sub(center, eye);
    let v = dot(eo, direction);
    let disc = radius * radius - (dot(eo, eo) - v * v);
    if disc > T::zero() {
        let d = disc.sqrt();
        Some(Roots {
            near: v - d,
            far: v + d,
        })
    } else {
        None
    }
}

/// The textbook quadratic: a = d·d, b = 2 f·d, c = f·f − r², Δ = b² − 4ac, t = (−b ∓ √Δ)/2a.
///
/// Correct for any non-zero direction and any origin in exact arithmetic; in floating point Δ
/// cancels catastrophically for a small sphere far away (b² and 4ac agree in all their leading
/// digits), which turns hits into misses and misses into hits, and the root −b + √Δ cancels
/// when b² ≫ 4ac. Tangent rays (Δ = 0) count as hits.
///
/// ```
/// use luz::intersect::sphere::naive_roots;
/// let r = naive_roots([0.0, 0.0, 5.0], [0.0, 0.0, -2.0], [0.0; 3], 1.0).unwrap();
/// assert_eq!((r.near, r.far), (2.0, 3.0)); // distances 4 and 6 at speed 2
/// ```
pub fn naive_roots<T: Float>(
    origin: [T; 3],
    direction: [T; 3],
    center: [T; 3],
    radius: T,
) -> Option<Roots<T>> {
    let f = sub(origin, center);
    let two = T::one() + T::one();
    let a = dot(direction, direction);
    let b = two * dot(f, direction);
    let c = dot(f, f) - radius * radius;
    let disc = b * b - two * two * a * c;
    if disc < T::zero() {
        return None;
    }
    let s = disc.sqrt();
    Some(Roots::sorted((-b - s) / (two * a), (-b + s) / (two * a)))
}

/// The robust method (Haines et al. 2019, after Hearn and Baker): with a = d·d, b = −f·d,
/// c = f·f − r² and l = f − (f·d/a) d the vector from the centre to the closest point of the line,
/// Δ = a (r² − l·l); then q = b + sign(b)√Δ and the roots are c/q and q/a.
///
/// l·l is small exactly when the ray passes near the centre, so Δ keeps its digits where
/// b² − ac cancels; c/q and q/a never subtract nearly equal numbers. Correct for any non-zero
/// direction, with the origin inside, for tangent rays (Δ = 0 is a hit) and for small, far
/// spheres. The remaining loss is in c when the origin is very close to a huge sphere; offset
/// secondary rays along the normal.
///
/// ```
/// use luz::intersect::sphere::robust_roots;
/// // From inside: the far root is ahead, the near one behind.
/// let r = robust_roots([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0; 3], 2.0).unwrap();
/// assert_eq!((r.near, r.far), (-2.0, 2.0));
/// ```
#[inline]
pub fn robust_roots<T: Float>(
    origin: [T; 3],
    direction: [T; 3],
    center: [T; 3],
    radius: T,
) -> Option<Roots<T>> {
    let f = sub(origin, center);
    let a = dot(direction, direction);
    let inv_a = T::one() / a; // one division, used twice
    let b = -dot(f, direction);
    let k = -b * inv_a; // f·d / a
    let l = [
        f[0] - k * direction[0],
        f[1] - k * direction[1],
        f[2] - k * direction[2],
    ];
    let disc = a * (radius * radius - dot(l, l));
    if disc < T::zero() {
        return None;
    }
    let c = dot(f, f) - radius * radius;
    let s = disc.sqrt();
    let q = b + s.copysign(b); // b + sign(b)√Δ, without a branch
    if q == T::zero() {
        // b = 0 and Δ = 0: the origin is the point of tangency, both roots are 0.
        return Some(Roots {
            near: T::zero(),
            far: T::zero(),
        });
    }
    Some(Roots::sorted(c / q, q * inv_a))
}

/// The nearest root of [`robust_roots`] in the open range (t_min, t_max), with t_min ≥ 0: the
/// same t, bit for bit, as `robust_roots(..)?.nearest_after(t_min)` kept when below t_max, but
/// a miss costs no division or square root. Two rejections come first, both exact: the origin
/// is outside (c > 0) and the sphere behind it (f·d > 0), so both roots are negative; or the
/// plain discriminant b² − ac is negative by far more than either formula's rounding,
/// 10⁻¹² a (f·f + r²) (each rounds to within about 30 ulps of that scale), so Δ < 0 as well.
/// Precondition: `t_min ≥ 0` (otherwise a root behind the origin could count).
///
/// ```
/// use luz::intersect::sphere::{robust_nearest, robust_roots};
/// let (o, d, c) = ([0.0, 0.0, 5.0], [0.0, 0.0, -1.0], [0.0; 3]);
/// assert_eq!(robust_nearest(o, d, c, 1.0, 0.0, f64::INFINITY), Some(4.0));
/// assert_eq!(robust_nearest(o, [0.0, 0.0, 1.0], c, 1.0, 0.0, f64::INFINITY), None); // behind
/// assert_eq!(robust_nearest(o, d, c, 1.0, 0.0, 4.0), None); // beyond t_max
/// assert_eq!(robust_nearest(o, d, c, 1.0, 0.0, 5.0), robust_roots(o, d, c, 1.0).map(|r| r.near));
/// ```
#[inline]
pub fn robust_nearest<T: Float>(
    origin: [T; 3],
    direction: [T; 3],
    center: [T; 3],
    radius: T,
    t_min: T,
    t_max: T,
) -> Option<T> {
    let a = dot(direction, direction);
    let margin_scale = T::from(1e-12).unwrap_or_else(T::epsilon) * a;
    robust_nearest_of(
        sub(origin, center),
        direction,
        a,
        margin_scale,
        radius * radius,
        t_min,
        t_max,
    )
}

/// [`robust_nearest`] from the ray's own terms, a = d·d and 10⁻¹² a, computed once per ray
/// by a caller that tests it against many spheres ([`SphereList`]), and f = O − C, r².
#[inline(always)]
fn robust_nearest_of<T: Float>(
    f: [T; 3],
    direction: [T; 3],
    a: T,
    margin_scale: T,
    r2: T,
    t_min: T,
    t_max: T,
) -> Option<T> {
    let b = -dot(f, direction);
    let ff = dot(f, f);
    let c = ff - r2;
    if c > T::zero() && b < T::zero() {
        return None; // outside, and the sphere is behind: c/q < 0 and q/a < 0
    }
    if b * b - a * c < -(margin_scale * (ff + r2)) {
        return None; // a clear miss
    }
    // From here, robust_roots' arithmetic, in its order.
    let inv_a = T::one() / a;
    let k = -b * inv_a;
    let l = [
        f[0] - k * direction[0],
        f[1] - k * direction[1],
        f[2] - k * direction[2],
    ];
    let disc = a * (r2 - dot(l, l));
    if disc < T::zero() {
        return None;
    }
    let s = disc.sqrt();
    let q = b + s.copysign(b);
    let roots = if q == T::zero() {
        Roots {
            near: T::zero(),
            far: T::zero(),
        }
    } else {
        Roots::sorted(c / q, q * inv_a)
    };
    let t = roots.nearest_after(t_min)?;
    (t < t_max).then_some(t)
}

/// Spheres side by side — centres and r² in arrays of four — so that one ray is tested against
/// all of them in a tight loop, with its own terms (d·d, the miss margin) computed once: the
/// flat list's fast path in the tracer. The two exact rejections of [`robust_nearest`] are
/// computed for four spheres at a time without branches (the compiler's vector code), and only
/// the spheres they keep are solved, by [`robust_nearest`]'s arithmetic: the same t bit for bit.
///
/// ```
/// use luz::intersect::{sphere::{Sphere, SphereList}, Ray};
/// use glam::DVec3;
/// let mut list = SphereList::default();
/// list.push(&Sphere::new(DVec3::new(0.0, 0.0, -10.0), 1.0)?);
/// list.push(&Sphere::new(DVec3::new(0.0, 0.0, -5.0), 1.0)?);
/// let ray = Ray::new(DVec3::ZERO, -DVec3::Z)?;
/// assert_eq!(list.nearest(&ray, f64::INFINITY), Some((4.0, 1)));
/// assert_eq!(list.nearest(&ray, 4.0), None);
/// let mut hits = Vec::new();
/// list.for_each_hit(&ray, 20.0, |i| { hits.push(i); true });
/// assert_eq!(hits, [0, 1]);
/// # Ok::<(), luz::Error>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct SphereList {
    chunks: Vec<SphereChunk>,
    len: usize,
}

/// Four spheres' centres (x, y, z) and r², the last chunk padded with copies of the last sphere.
#[derive(Debug, Clone, Copy)]
struct SphereChunk {
    x: [f64; 4],
    y: [f64; 4],
    z: [f64; 4],
    r2: [f64; 4],
}

impl SphereChunk {
    /// Which of the four spheres the two exact rejections keep: bit j for sphere j.
    #[inline(always)]
    fn candidates(&self, o: [f64; 3], d: [f64; 3], a: f64, margin_scale: f64) -> u32 {
        let mut keep = [false; 4];
        for (j, k) in keep.iter_mut().enumerate() {
            let f = [o[0] - self.x[j], o[1] - self.y[j], o[2] - self.z[j]];
            let b = -dot(f, d);
            let ff = dot(f, f);
            let c = ff - self.r2[j];
            let behind = c > 0.0 && b < 0.0;
            let clear_miss = b * b - a * c < -(margin_scale * (ff + self.r2[j]));
            *k = !(behind | clear_miss);
        }
        keep.iter()
            .enumerate()
            .fold(0, |bits, (j, &k)| bits | (u32::from(k) << j))
    }

    /// Sphere j's centre and r².
    #[inline(always)]
    fn sphere(&self, j: usize) -> ([f64; 3], f64) {
        ([self.x[j], self.y[j], self.z[j]], self.r2[j])
    }
}

impl SphereList {
    /// Adds a sphere; its index is the number of spheres before it.
    pub fn push(&mut self, sphere: &Sphere) {
        let (c, r2) = (sphere.center, sphere.radius * sphere.radius);
        let j = self.len % 4;
        if j == 0 {
            self.chunks.push(SphereChunk {
                x: [c.x; 4],
                y: [c.y; 4],
                z: [c.z; 4],
                r2: [r2; 4],
            });
        }
        let last = self.chunks.last_mut().expect("a chunk was pushed");
        for k in j..4 {
            (last.x[k], last.y[k], last.z[k], last.r2[k]) = (c.x, c.y, c.z, r2);
        }
        self.len += 1;
    }

    /// The number of spheres.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Calls `each(i, c, r²)` for every sphere i that the rejections keep, in order, until it
    /// returns false.
    #[inline(always)]
    fn for_each_candidate(
        &self,
        o: [f64; 3],
        d: [f64; 3],
        a: f64,
        margin_scale: f64,
        mut each: impl FnMut(usize, [f64; 3], f64) -> bool,
    ) {
        for (n, chunk) in self.chunks.iter().enumerate() {
            let mut bits = chunk.candidates(o, d, a, margin_scale);
            while bits != 0 {
                let j = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let i = 4 * n + j;
                if i >= self.len {
                    return; // the padding
                }
                let (c, r2) = chunk.sphere(j);
                if !each(i, c, r2) {
                    return;
                }
            }
        }
    }

    /// The nearest hit in (0, t_max) and the index of its sphere; the first of equal ones.
    #[must_use]
    #[inline]
    pub fn nearest(&self, ray: &Ray, t_max: f64) -> Option<(f64, usize)> {
        let (o, d) = (ray.origin.to_array(), ray.direction.to_array());
        let a = dot(d, d);
        let margin_scale = 1e-12 * a;
        let mut best = None;
        let mut limit = t_max;
        self.for_each_candidate(o, d, a, margin_scale, |i, c, r2| {
            if let Some(t) = robust_nearest_of(sub(o, c), d, a, margin_scale, r2, 0.0, limit) {
                best = Some((t, i));
                limit = t;
            }
            true
        });
        best
    }

    /// Calls `each` with the index of every sphere the ray meets in (0, t_max), in order,
    /// until it returns false.
    #[inline]
    pub fn for_each_hit(&self, ray: &Ray, t_max: f64, mut each: impl FnMut(usize) -> bool) {
        let (o, d) = (ray.origin.to_array(), ray.direction.to_array());
        let a = dot(d, d);
        let margin_scale = 1e-12 * a;
        self.for_each_candidate(o, d, a, margin_scale, |i, c, r2| {
            robust_nearest_of(sub(o, c), d, a, margin_scale, r2, 0.0, t_max).is_none() || each(i)
        });
    }
}

/// Which of the three sphere methods to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SphereMethod {
    /// [`chapter_roots`].
    Chapter,
    /// [`naive_roots`].
    Naive,
    /// [`robust_roots`].
    Robust,
}

/// A sphere with a checked centre and radius, for f64 work.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sphere {
    center: DVec3,
    radius: f64,
}

impl Sphere {
    /// A sphere of centre `center` and radius r > 0. Errors: a non-finite centre, a radius that
    /// is negative, zero or NaN.
    ///
    /// ```
    /// use luz::intersect::sphere::Sphere;
    /// use glam::DVec3;
    /// assert!(Sphere::new(DVec3::ZERO, 1.0).is_ok());
    /// assert!(Sphere::new(DVec3::ZERO, -1.0).is_err());
    /// assert!(Sphere::new(DVec3::ZERO, f64::NAN).is_err());
    /// ```
    pub fn new(center: DVec3, radius: f64) -> Result<Self> {
        if !center.is_finite() {
            return Err(Error::Domain {
                name: "center",
                value: super::first_non_finite(center),
                expected: "finite coordinates",
            });
        }
        Ok(Self {
            center,
            radius: positive("radius", radius)?,
        })
    }

    /// The centre.
    ///
    /// ```
    /// # use luz::intersect::sphere::Sphere; use glam::DVec3;
    /// assert_eq!(Sphere::new(DVec3::X, 2.0)?.center(), DVec3::X);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn center(&self) -> DVec3 {
        self.center
    }

    /// The radius.
    ///
    /// ```
    /// # use luz::intersect::sphere::Sphere; use glam::DVec3;
    /// assert_eq!(Sphere::new(DVec3::X, 2.0)?.radius(), 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The coefficients (a, b, c) of the ray's quadratic a t² + 2b t + c = 0, with f = O − C:
    /// a = d·d, b = f·d, c = f·f − r². c < 0 means the origin is inside; b² − ac < 0, a miss.
    ///
    /// ```
    /// use luz::intersect::{sphere::Sphere, Ray};
    /// use glam::DVec3;
    /// let s = Sphere::new(DVec3::ZERO, 1.0)?;
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z * 2.0)?;
    /// assert_eq!(s.coefficients(&ray), [4.0, -10.0, 24.0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn coefficients(&self, ray: &Ray) -> [f64; 3] {
        let f = ray.origin - self.center;
        [
            ray.direction.length_squared(),
            f.dot(ray.direction),
            f.length_squared() - self.radius * self.radius,
        ]
    }

    /// Both roots by the chosen method, or `None` if that method reports a miss. The direction
    /// is used as given (the chapter's method needs it unit length; see [`chapter_roots`]).
    ///
    /// ```
    /// use luz::intersect::{sphere::{Sphere, SphereMethod}, Ray};
    /// use glam::DVec3;
    /// let s = Sphere::new(DVec3::ZERO, 1.0)?;
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z)?;
    /// for m in [SphereMethod::Chapter, SphereMethod::Naive, SphereMethod::Robust] {
    ///     let r = s.roots(&ray, m).unwrap();
    ///     assert_eq!((r.near, r.far), (4.0, 6.0));
    /// }
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[inline]
    pub fn roots(&self, ray: &Ray, method: SphereMethod) -> Option<Roots<f64>> {
        let (o, d, c) = (
            ray.origin.to_array(),
            ray.direction.to_array(),
            self.center.to_array(),
        );
        match method {
            SphereMethod::Chapter => chapter_roots(o, d, c, self.radius),
            SphereMethod::Naive => naive_roots(o, d, c, self.radius),
            SphereMethod::Robust => robust_roots(o, d, c, self.radius),
        }
    }

    /// The parameter of the nearest hit in `range` by the robust method, without the hit
    /// record: [`robust_nearest`] (a miss costs no division) when `range.min ≥ 0`, the roots
    /// otherwise. The same t as [`Sphere::intersect`] with [`SphereMethod::Robust`].
    ///
    /// ```
    /// use luz::intersect::{sphere::Sphere, Interval, Ray};
    /// use glam::DVec3;
    /// let s = Sphere::new(DVec3::ZERO, 1.0)?;
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z)?;
    /// assert_eq!(s.parameter_in(&ray, Interval::AHEAD), Some(4.0));
    /// assert_eq!(s.parameter_in(&ray, Interval::new(-10.0, 0.0)), None); // both roots ahead
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[inline]
    pub fn parameter_in(&self, ray: &Ray, range: super::Interval) -> Option<f64> {
        let (o, d, c) = (
            ray.origin.to_array(),
            ray.direction.to_array(),
            self.center.to_array(),
        );
        let t = if range.min >= 0.0 {
            robust_nearest(o, d, c, self.radius, range.min, range.max)?
        } else {
            robust_roots(o, d, c, self.radius)?.nearest_after(range.min)?
        };
        range.contains(t).then_some(t)
    }

    /// The nearest hit with t > `t_min` by the chosen method; the normal is (P − O)/r turned to
    /// face the ray, and `front_face` is false from inside.
    ///
    /// ```
    /// use luz::intersect::{sphere::{Sphere, SphereMethod}, Ray};
    /// use glam::DVec3;
    /// // Exercise 6.20: radius 8 at (2, 4, 1), ray (2, 0, 5) + t(1, 0, −2). The origin is inside
    /// // (distance √32 < 8), so the hit ahead is the far root.
    /// let s = Sphere::new(DVec3::new(2.0, 4.0, 1.0), 8.0)?;
    /// let ray = Ray::new(DVec3::new(2.0, 0.0, 5.0), DVec3::new(1.0, 0.0, -2.0))?;
    /// let hit = s.intersect(&ray, 0.0, SphereMethod::Robust).unwrap();
    /// assert!(!hit.front_face);
    /// assert!(((hit.point - s.center()).length() - 8.0).abs() < 1e-12);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn intersect(&self, ray: &Ray, t_min: f64, method: SphereMethod) -> Option<Hit> {
        let t = self.roots(ray, method)?.nearest_after(t_min)?;
        let p = ray.at(t);
        Hit::new(ray, t, p - self.center).ok()
    }

    /// The point the chapter's formula P = E + (v − d)V gives, as written: the near root even
    /// when it is behind the eye. `None` when the chapter's test r² − (EO·EO − v²) > 0 fails.
    ///
    /// ```
    /// use luz::intersect::{sphere::Sphere, Ray};
    /// use glam::DVec3;
    /// let s = Sphere::new(DVec3::ZERO, 2.0)?;
    /// let inside = Ray::new(DVec3::ZERO, DVec3::X)?;
    /// assert_eq!(s.chapter_point(&inside), Some(DVec3::new(-2.0, 0.0, 0.0))); // behind the eye
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn chapter_point(&self, ray: &Ray) -> Option<DVec3> {
        let r = self.roots(ray, SphereMethod::Chapter)?;
        Some(ray.at(r.near))
    }
}
