//! Ray–quadric intersection (§6.5): the surface xᵀQx = 0 for a symmetric 4×4 Q in homogeneous
//! coordinates x = (x, y, z, 1).
//!
//! Substituting the ray X(t) = P + tD with P = (origin, 1) and D = (direction, 0):
//!
//! (P + tD)ᵀQ(P + tD) = (DᵀQD) t² + 2 (PᵀQD) t + PᵀQP = a t² + 2b t + c = 0,
//!
//! solved with the stable pair q = −(b + sign(b)√(b² − ac)), t = c/q and q/a.
//!
//! The degenerate cases: a = 0 when the direction lies on the surface's asymptotic cone (a ray
//! parallel to a cylinder's axis, or to a generator of a cone). Then the equation is linear,
//! t = −c/2b, and if b = 0 too it has no solution (or every t, when c = 0: the ray lies on the
//! surface). These exact cases are handled apart ([`QuadricCase`]). The *nearly* degenerate
//! cases need no tolerance: as a → 0 the stable root c/q tends to −c/2b without cancelling, and
//! the other root q/a runs off to infinity, as the geometry says it should. The textbook
//! (−b ± √(b² − ac))/a instead loses all the digits of the near root there (tested).
//!
//! The outward normal is the gradient, ∇(xᵀQx) = 2(Qx)_{xyz}.

use super::{Hit, Ray};
use crate::error::{Error, Result, positive};
use glam::{DMat4, DVec3, DVec4};
use serde::Serialize;

/// A quadric surface xᵀQx = 0 with symmetric Q (checked on construction).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quadric {
    q: DMat4,
}

/// How the degenerate cases came out, for a caller that wants to show them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QuadricCase {
    /// a ≠ 0: an ordinary quadratic (including the nearly degenerate a ≈ 0).
    Quadratic,
    /// a = 0, b ≠ 0: one root of the linear equation.
    Linear,
    /// a = b = 0, c ≠ 0: no intersection at all.
    NoSolution,
    /// a = b = c = 0: the ray lies on the surface.
    OnSurface,
}

/// The roots of a ray against a quadric, with the case that produced them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuadricRoots {
    /// Which case of the equation applied.
    pub case: QuadricCase,
    /// The real roots, ascending (0, 1 or 2 of them).
    pub roots: Vec<f64>,
    /// The coefficients a, b, c of a t² + 2b t + c.
    pub coefficients: [f64; 3],
}

impl Quadric {
    /// A quadric from a 4×4 matrix. Errors: a non-finite entry; a matrix that is not symmetric
    /// (|Q − Qᵀ| > 1e-12 |Q|); the zero matrix (every point would satisfy it); a zero upper 3×3
    /// block (the equation is then linear: a plane, not a quadric — use the plane intersection).
    ///
    /// A determinant of zero is *not* an error: cylinders and cones are singular quadrics.
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DMat4;
    /// let sphere = DMat4::from_diagonal(glam::DVec4::new(1.0, 1.0, 1.0, -1.0));
    /// assert!(Quadric::new(sphere).is_ok());
    /// assert!(Quadric::new(DMat4::ZERO).is_err());
    /// let mut skew = sphere;
    /// skew.x_axis.y = 1.0; // Q[1][0] ≠ Q[0][1]
    /// assert!(Quadric::new(skew).is_err());
    /// ```
    pub fn new(q: DMat4) -> Result<Self> {
        let entries = q.to_cols_array();
        if let Some(bad) = entries.iter().find(|e| !e.is_finite()) {
            return Err(Error::Domain {
                name: "q",
                value: *bad,
                expected: "sixteen finite numbers",
            });
        }
        let norm = entries.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        if norm == 0.0 {
            return Err(Error::Degenerate {
                what: "Q is the zero matrix: every point satisfies xᵀQx = 0",
            });
        }
        let asym = (q - q.transpose())
            .to_cols_array()
            .iter()
            .fold(0.0f64, |m, e| m.max(e.abs()));
        if asym > 1e-12 * norm {
            return Err(Error::Degenerate {
                what: "Q is not symmetric (Q[i][j] ≠ Q[j][i])",
            });
        }
        let upper = [
            q.x_axis.truncate(),
            q.y_axis.truncate(),
            q.z_axis.truncate(),
        ];
        if upper.iter().all(|c| c.abs().max_element() == 0.0) {
            return Err(Error::Degenerate {
                what: "Q has no quadratic part: the surface is a plane (or nothing)",
            });
        }
        Ok(Self { q })
    }

    /// The matrix Q.
    ///
    /// ```
    /// # use luz::intersect::quadric::Quadric; use glam::DVec3;
    /// assert_eq!(Quadric::sphere(DVec3::ZERO, 1.0)?.matrix().w_axis.w, -1.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn matrix(&self) -> DMat4 {
        self.q
    }

    /// The sphere |x − c|² = r²: Q = [[I, −c], [−cᵀ, c·c − r²]]. Errors: r ≤ 0.
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let s = Quadric::sphere(DVec3::new(1.0, 0.0, 0.0), 2.0)?;
    /// assert!(s.value(DVec3::new(3.0, 0.0, 0.0)).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn sphere(center: DVec3, radius: f64) -> Result<Self> {
        Self::ellipsoid(center, DVec3::splat(radius))
    }

    /// The axis-aligned ellipsoid Σ ((xᵢ − cᵢ)/rᵢ)² = 1. Errors: a semi-axis ≤ 0.
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let e = Quadric::ellipsoid(DVec3::ZERO, DVec3::new(1.0, 2.0, 3.0))?;
    /// assert!(e.value(DVec3::new(0.0, 0.0, 3.0)).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn ellipsoid(center: DVec3, radii: DVec3) -> Result<Self> {
        let inv = DVec3::new(
            1.0 / positive("rx", radii.x)?,
            1.0 / positive("ry", radii.y)?,
            1.0 / positive("rz", radii.z)?,
        );
        let k = inv * inv;
        Self::from_diagonal_centered(DVec4::new(k.x, k.y, k.z, -1.0), center)
    }

    /// The infinite circular cylinder x² + y² = r² around the z axis, moved to pass through
    /// `center`. Errors: r ≤ 0.
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let c = Quadric::cylinder(DVec3::ZERO, 1.0)?;
    /// assert!(c.value(DVec3::new(1.0, 0.0, 42.0)).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn cylinder(center: DVec3, radius: f64) -> Result<Self> {
        let r = positive("radius", radius)?;
        Self::from_diagonal_centered(DVec4::new(1.0, 1.0, 0.0, -r * r), center)
    }

    /// The double cone x² + y² = tan²α z² with apex `apex`, axis z and half-angle α ∈ (0, π/2).
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let c = Quadric::cone(DVec3::ZERO, 45f64.to_radians())?;
    /// assert!(c.value(DVec3::new(2.0, 0.0, -2.0)).abs() < 1e-14);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn cone(apex: DVec3, half_angle: f64) -> Result<Self> {
        let a = crate::error::in_range(
            "alpha",
            half_angle,
            f64::MIN_POSITIVE,
            std::f64::consts::FRAC_PI_2 * (1.0 - f64::EPSILON),
            "a half-angle in (0, π/2) rad",
        )?;
        let k = a.tan().powi(2);
        Self::from_diagonal_centered(DVec4::new(1.0, 1.0, -k, 0.0), apex)
    }

    /// The paraboloid of revolution x² + y² = 4f z (focal length f > 0, vertex `vertex`, axis z).
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let p = Quadric::paraboloid(DVec3::ZERO, 0.25)?; // x² + y² = z
    /// assert!(p.value(DVec3::new(2.0, 0.0, 4.0)).abs() < 1e-14);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn paraboloid(vertex: DVec3, focal_length: f64) -> Result<Self> {
        let f = positive("f", focal_length)?;
        let mut q = DMat4::from_diagonal(DVec4::new(1.0, 1.0, 0.0, 0.0));
        q.z_axis.w = -2.0 * f; // Q[3][2] = Q[2][3] = −2f: the cross term −4f z.
        q.w_axis.z = -2.0 * f;
        Quadric::new(q)?.translated(vertex)
    }

    /// The hyperboloid of one sheet (x² + y²)/a² − z²/c² = 1 (waist radius a, axis z).
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::DVec3;
    /// let h = Quadric::hyperboloid(DVec3::ZERO, 1.0, 1.0)?;
    /// assert!(h.value(DVec3::new(2f64.sqrt(), 0.0, 1.0)).abs() < 1e-14);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn hyperboloid(center: DVec3, waist: f64, c: f64) -> Result<Self> {
        let a2 = positive("a", waist)?.powi(2);
        let c2 = positive("c", c)?.powi(2);
        Self::from_diagonal_centered(DVec4::new(1.0 / a2, 1.0 / a2, -1.0 / c2, -1.0), center)
    }

    fn from_diagonal_centered(diag: DVec4, center: DVec3) -> Result<Self> {
        Quadric::new(DMat4::from_diagonal(diag))?.translated(center)
    }

    /// The quadric moved by the affine map M (points x ↦ Mx): Q' = M⁻ᵀ Q M⁻¹.
    /// Errors: a singular M.
    ///
    /// ```
    /// use luz::intersect::quadric::Quadric;
    /// use glam::{DMat4, DVec3};
    /// let s = Quadric::sphere(DVec3::ZERO, 1.0)?.transformed(DMat4::from_scale(DVec3::splat(2.0)))?;
    /// assert!(s.value(DVec3::new(0.0, 2.0, 0.0)).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn transformed(&self, m: DMat4) -> Result<Self> {
        let det = m.determinant();
        if !(det.is_finite() && det.abs() > 1e-300) {
            return Err(Error::Degenerate {
                what: "the transform is singular",
            });
        }
        let inv = m.inverse();
        let q = inv.transpose() * self.q * inv;
        // Re-symmetrise: the product is symmetric in exact arithmetic only.
        Quadric::new((q + q.transpose()) * 0.5)
    }

    /// The quadric translated by `offset`.
    ///
    /// ```
    /// # use luz::intersect::quadric::Quadric; use glam::DVec3;
    /// let s = Quadric::sphere(DVec3::ZERO, 1.0)?.translated(DVec3::X)?;
    /// assert!(s.value(DVec3::new(2.0, 0.0, 0.0)).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn translated(&self, offset: DVec3) -> Result<Self> {
        self.transformed(DMat4::from_translation(offset))
    }

    /// xᵀQx at the point x (zero on the surface; its sign tells the sides apart).
    ///
    /// ```
    /// # use luz::intersect::quadric::Quadric; use glam::DVec3;
    /// assert_eq!(Quadric::sphere(DVec3::ZERO, 1.0)?.value(DVec3::ZERO), -1.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn value(&self, point: DVec3) -> f64 {
        let x = point.extend(1.0);
        x.dot(self.q * x)
    }

    /// The gradient ∇(xᵀQx) = 2(Qx)_{xyz}: the outward normal (not normalised).
    ///
    /// ```
    /// # use luz::intersect::quadric::Quadric; use glam::DVec3;
    /// assert_eq!(Quadric::sphere(DVec3::ZERO, 1.0)?.gradient(DVec3::X), DVec3::X * 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn gradient(&self, point: DVec3) -> DVec3 {
        2.0 * (self.q * point.extend(1.0)).truncate()
    }

    /// The roots of a t² + 2b t + c = 0 along the ray, with the degenerate cases apart (see the
    /// module). The direction is used as given.
    ///
    /// ```
    /// use luz::intersect::{quadric::{Quadric, QuadricCase}, Ray};
    /// use glam::DVec3;
    /// // Along the axis of a cylinder: a = 0 and b = 0, no intersection.
    /// let cyl = Quadric::cylinder(DVec3::ZERO, 1.0)?;
    /// let r = cyl.roots(&Ray::new(DVec3::ZERO, DVec3::Z)?);
    /// assert_eq!(r.case, QuadricCase::NoSolution);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn roots(&self, ray: &Ray) -> QuadricRoots {
        let (case, roots, count, coefficients) = self.solve(ray);
        QuadricRoots {
            case,
            roots: roots[..count].to_vec(),
            coefficients,
        }
    }

    /// The roots without allocating: (case, roots ascending, how many, [a, b, c]).
    fn solve(&self, ray: &Ray) -> (QuadricCase, [f64; 2], usize, [f64; 3]) {
        let p = ray.origin.extend(1.0);
        let d = ray.direction.extend(0.0);
        let qd = self.q * d;
        let (a, b, c) = (d.dot(qd), p.dot(qd), p.dot(self.q * p));
        let coefficients = [a, b, c];
        if a != 0.0 {
            let disc = b * b - a * c;
            if disc < 0.0 {
                return (QuadricCase::Quadratic, [0.0; 2], 0, coefficients);
            }
            let s = disc.sqrt();
            let q = -(b + if b >= 0.0 { s } else { -s });
            if q == 0.0 {
                // b = 0 and b² = ac with a ≠ 0: c = 0, a double root at t = 0.
                return (QuadricCase::Quadratic, [0.0; 2], 2, coefficients);
            }
            // q/a overflows to ±∞ only when a is subnormal; c/q is then the finite root.
            let (t0, t1) = (c / q, q / a);
            let (lo, hi) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
            match (lo.is_finite(), hi.is_finite()) {
                (true, true) => (QuadricCase::Quadratic, [lo, hi], 2, coefficients),
                (true, false) => (QuadricCase::Quadratic, [lo, 0.0], 1, coefficients),
                (false, true) => (QuadricCase::Quadratic, [hi, 0.0], 1, coefficients),
                (false, false) => (QuadricCase::Quadratic, [0.0; 2], 0, coefficients),
            }
        } else if b != 0.0 {
            (QuadricCase::Linear, [-c / (2.0 * b), 0.0], 1, coefficients)
        } else if c != 0.0 {
            (QuadricCase::NoSolution, [0.0; 2], 0, coefficients)
        } else {
            (QuadricCase::OnSurface, [0.0; 2], 0, coefficients)
        }
    }

    /// The coefficients a, b, c of a t² + 2b t + c along the ray, without solving (the t-only
    /// study times the solvers on these).
    ///
    /// ```
    /// use luz::intersect::{quadric::Quadric, Ray};
    /// use glam::DVec3;
    /// let s = Quadric::sphere(DVec3::ZERO, 1.0)?;
    /// assert_eq!(s.coefficients(&Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z)?), [1.0, -3.0, 8.0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn coefficients(&self, ray: &Ray) -> [f64; 3] {
        let p = ray.origin.extend(1.0);
        let d = ray.direction.extend(0.0);
        let qd = self.q * d;
        [d.dot(qd), p.dot(qd), p.dot(self.q * p)]
    }

    /// The nearest root t > t_min alone (no hit record, no allocation): the cheap test.
    ///
    /// ```
    /// use luz::intersect::{quadric::Quadric, Ray};
    /// use glam::DVec3;
    /// let s = Quadric::sphere(DVec3::ZERO, 1.0)?;
    /// assert_eq!(s.nearest_t(&Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z)?, 0.0), Some(2.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn nearest_t(&self, ray: &Ray, t_min: f64) -> Option<f64> {
        let (_, roots, count, _) = self.solve(ray);
        roots[..count].iter().copied().find(|&t| t > t_min)
    }

    /// The nearest hit with t in (t_min, t_max) whose point lies in `bounds` (a box given by its
    /// min and max corners), if any. Pass `f64::INFINITY` and `None` for no clipping. The normal
    /// is the gradient, turned to face the ray.
    ///
    /// ```
    /// use luz::intersect::{quadric::Quadric, Ray};
    /// use glam::DVec3;
    /// let cyl = Quadric::cylinder(DVec3::ZERO, 1.0)?;
    /// let ray = Ray::new(DVec3::new(-5.0, 0.0, 3.0), DVec3::X)?;
    /// assert_eq!(cyl.intersect(&ray, 0.0, f64::INFINITY, None).unwrap().t, 4.0);
    /// // Clipped to |z| ≤ 1 the same ray passes above the cylinder.
    /// let b = (DVec3::new(-2.0, -2.0, -1.0), DVec3::new(2.0, 2.0, 1.0));
    /// assert!(cyl.intersect(&ray, 0.0, f64::INFINITY, Some(b)).is_none());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn intersect(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        bounds: Option<(DVec3, DVec3)>,
    ) -> Option<Hit> {
        let (_, roots, count, _) = self.solve(ray);
        roots[..count]
            .iter()
            .copied()
            .filter(|&t| t > t_min && t < t_max)
            .filter(|&t| match bounds {
                None => true,
                Some((lo, hi)) => {
                    let p = ray.at(t);
                    p.cmpge(lo).all() && p.cmple(hi).all()
                }
            })
            .find_map(|t| Hit::new(ray, t, self.gradient(ray.at(t))).ok())
    }
}

/// A quadric kept in its own frame, as pbrt keeps shapes in object space: a quadric `local`
/// (typically canonical: a cylinder about z, a cone with its apex at the origin) and the
/// affine map `to_world` that places it. The ray is taken into the local frame (t does not
/// change under an affine map) and solved there.
///
/// Why: the world matrix M⁻ᵀQM⁻¹ of a rotated cylinder has rounding of about 10⁻¹⁶ in every
/// entry, and for a ray at an angle ε from the axis a = DᵀQD is ε² itself, so from ε ≈ 10⁻⁸ on
/// the world-frame coefficient is all rounding and t is lost (a relative error of 0.25 at
/// ε = 10⁻⁸ was measured). In the local frame a = d_x² + d_y² from components of size ε, which
/// keep their relative precision. See `luz study quadric`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FramedQuadric {
    local: Quadric,
    to_local: DMat4,
    to_world: DMat4,
}

impl FramedQuadric {
    /// `local` placed in the world by `to_world`. Errors: a singular or non-finite map.
    ///
    /// ```
    /// use luz::intersect::{quadric::{FramedQuadric, Quadric}, Ray};
    /// use glam::{DMat4, DVec3};
    /// // A unit cylinder about the x axis: the z-cylinder turned by 90° about y.
    /// let turn = DMat4::from_rotation_y(std::f64::consts::FRAC_PI_2);
    /// let cyl = FramedQuadric::new(Quadric::cylinder(DVec3::ZERO, 1.0)?, turn)?;
    /// let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z)?;
    /// let hit = cyl.intersect(&ray, 0.0, f64::INFINITY).unwrap();
    /// assert!((hit.t - 4.0).abs() < 1e-12);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(local: Quadric, to_world: DMat4) -> Result<Self> {
        let det = to_world.determinant();
        if !(det.is_finite() && det.abs() > 1e-300) {
            return Err(Error::Degenerate {
                what: "the transform is singular",
            });
        }
        Ok(Self {
            local,
            to_local: to_world.inverse(),
            to_world,
        })
    }

    /// The ray in the local frame (the same t).
    fn local_ray(&self, ray: &Ray) -> Option<Ray> {
        Ray::new(
            self.to_local.transform_point3(ray.origin),
            self.to_local.transform_vector3(ray.direction),
        )
        .ok()
    }

    /// The nearest root t > t_min alone, solved in the local frame (the cheap test).
    #[must_use]
    pub fn nearest_t(&self, ray: &Ray, t_min: f64) -> Option<f64> {
        self.local.nearest_t(&self.local_ray(ray)?, t_min)
    }

    /// The coefficients a, b, c along the ray in the local frame.
    #[must_use]
    pub fn coefficients(&self, ray: &Ray) -> Option<[f64; 3]> {
        Some(self.local.coefficients(&self.local_ray(ray)?))
    }

    /// The roots along the ray, solved in the local frame (see [`Quadric::roots`]).
    ///
    /// ```
    /// use luz::intersect::{quadric::{FramedQuadric, Quadric}, Ray};
    /// use glam::{DMat4, DVec3};
    /// let cyl = FramedQuadric::new(Quadric::cylinder(DVec3::ZERO, 1.0)?, DMat4::from_rotation_x(0.7))?;
    /// let r = cyl.roots(&Ray::new(DVec3::ZERO, DVec3::X)?).unwrap();
    /// assert_eq!(r.roots.len(), 2);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn roots(&self, ray: &Ray) -> Option<QuadricRoots> {
        Some(self.local.roots(&self.local_ray(ray)?))
    }

    /// The nearest hit with t in (t_min, t_max), its normal in the world frame (the inverse
    /// transpose of the map applied to the local gradient), facing the ray.
    pub fn intersect(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit> {
        let local_ray = self.local_ray(ray)?;
        let (_, roots, count, _) = self.local.solve(&local_ray);
        let normal_matrix = self.to_local.transpose();
        roots[..count]
            .iter()
            .copied()
            .filter(|&t| t > t_min && t < t_max)
            .find_map(|t| {
                let n = normal_matrix.transform_vector3(self.local.gradient(local_ray.at(t)));
                Hit::new(ray, t, n).ok()
            })
    }

    /// The quadric in the world frame, M⁻ᵀQM⁻¹ (what [`Quadric::transformed`] gives).
    pub fn world(&self) -> Result<Quadric> {
        self.local.transformed(self.to_world)
    }
}
