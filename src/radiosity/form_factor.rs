//! Form factors between planar patches (§6.3): closed forms, the contour integral, quadrature.
//!
//! The form factor F_ij is the fraction of the energy leaving patch i (a Lambertian emitter)
//! that arrives at patch j:
//!
//! F_ij = (1/A_i) ∫_{A_i} ∫_{A_j} cos θ_i cos θ_j / (π r²) dA_j dA_i.
//!
//! (The chapter prints the integrand with squared cosines; see the errata.) It obeys
//! reciprocity A_i F_ij = A_j F_ji, F_ii = 0 for a planar patch, and Σ_j F_ij = 1 in a closed
//! room.

use crate::error::{Error, Result, positive};
use glam::DVec3;
use std::f64::consts::PI;

/// The closed form for two directly opposed, parallel, equal a × b rectangles at distance c
/// (Howell's catalogue, C-11), with X = a/c, Y = b/c:
///
/// F = 2/(πXY) [ ln √((1+X²)(1+Y²)/(1+X²+Y²)) + X√(1+Y²) atan(X/√(1+Y²))
///              + Y√(1+X²) atan(Y/√(1+X²)) − X atan X − Y atan Y ].
///
/// For patches small against their distance (X, Y < 0.03) the closed form cancels, and its
/// series is used instead (in the code). Errors: a, b, c not > 0.
///
/// ```
/// use luz::radiosity::form_factor::parallel_rectangles;
/// // Opposite faces of a cube: 0.199825 (mpmath, 40 digits).
/// assert!((parallel_rectangles(1.0, 1.0, 1.0)? - 0.19982489569838738).abs() < 1e-15);
/// // Patches 10⁻⁴ of their distance: 3.183098840617247816833898e-9 (mpmath, 60 digits).
/// let f = parallel_rectangles(1e-4, 1e-4, 1.0)?;
/// assert!((f / 3.183098840617247816833898e-9 - 1.0).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn parallel_rectangles(a: f64, b: f64, c: f64) -> Result<f64> {
    let c = positive("c", c)?;
    let (x, y) = (positive("a", a)? / c, positive("b", b)? / c);
    let (x2, y2) = (x * x, y * y);
    if x.max(y) < 0.03 {
        // Small patches far apart: the bracket is X²Y²/4 made of terms of size X², which
        // cancel (at X = Y = 10⁻⁴ it came out exactly 0, at 10⁻³ 9 × 10⁻⁵ off). Its series
        // instead (sympy; the dropped terms are of degree 8, below 10⁻¹³ here), checked against
        // the closed form in mpmath at 60 digits:
        // F = XY/π [1 − (X² + Y²)/3 + (X⁴ + Y⁴)/5 + X²Y²/6 − (X⁶ + Y⁶)/7 − 2X²Y²(X² + Y²)/15].
        let g = 1.0 - (x2 + y2) / 3.0 + (x2 * x2 + y2 * y2) / 5.0 + x2 * y2 / 6.0
            - (x2 * x2 * x2 + y2 * y2 * y2) / 7.0
            - 2.0 * x2 * y2 * (x2 + y2) / 15.0;
        return Ok(x * y / PI * g);
    }
    parallel_rectangles_closed_form(a, b, c)
}

/// Howell's closed form C-11 exactly as printed (see [`parallel_rectangles`]), with no series
/// for small patches: its bracket cancels there (exactly 0 at a = b = 10⁻⁴ c). Kept to be
/// compared (`luz study radiosity`); use [`parallel_rectangles`]. Errors: a, b, c not > 0.
///
/// ```
/// use luz::radiosity::form_factor::parallel_rectangles_closed_form;
/// assert!((parallel_rectangles_closed_form(1.0, 1.0, 1.0)? - 0.19982489569838738).abs() < 1e-15);
/// assert_eq!(parallel_rectangles_closed_form(1e-4, 1e-4, 1.0)?, 0.0); // all digits cancelled
/// # Ok::<(), luz::Error>(())
/// ```
pub fn parallel_rectangles_closed_form(a: f64, b: f64, c: f64) -> Result<f64> {
    let c = positive("c", c)?;
    let (x, y) = (positive("a", a)? / c, positive("b", b)? / c);
    let (x2, y2) = (x * x, y * y);
    let (sx, sy) = ((1.0 + x2).sqrt(), (1.0 + y2).sqrt());
    Ok(2.0 / (PI * x * y)
        * (0.5 * ((1.0 + x2) * (1.0 + y2) / (1.0 + x2 + y2)).ln()
            + x * sy * (x / sy).atan()
            + y * sx * (y / sx).atan()
            - x * x.atan()
            - y * y.atan()))
}

/// The closed form for two perpendicular rectangles sharing an edge of length l, from the
/// emitter of width w to the receiver of height h (Howell's catalogue, C-14), with H = h/l,
/// W = w/l:
///
/// F = 1/(πW) [ W atan(1/W) + H atan(1/H) − √(H²+W²) atan(1/√(H²+W²))
///             + ¼ ln( (1+W²)(1+H²)/(1+W²+H²) · (W²(1+W²+H²)/((1+W²)(W²+H²)))^{W²}
///                     · (H²(1+H²+W²)/((1+H²)(H²+W²)))^{H²} ) ].
///
/// Errors: h, w, l not > 0.
///
/// ```
/// use luz::radiosity::form_factor::perpendicular_rectangles;
/// // Adjacent faces of a cube: 0.200044 (mpmath, 40 digits).
/// assert!((perpendicular_rectangles(1.0, 1.0, 1.0)? - 0.20004377607540315).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn perpendicular_rectangles(h: f64, w: f64, l: f64) -> Result<f64> {
    let l = positive("l", l)?;
    let (hh, ww) = (positive("h", h)? / l, positive("w", w)? / l);
    let (h2, w2) = (hh * hh, ww * ww);
    let s = (h2 + w2).sqrt();
    // The logarithm of the product, taken as a sum of logarithms to keep the powers tame.
    let ln = ((1.0 + w2) * (1.0 + h2) / (1.0 + w2 + h2)).ln()
        + w2 * (w2 * (1.0 + w2 + h2) / ((1.0 + w2) * (w2 + h2))).ln()
        + h2 * (h2 * (1.0 + h2 + w2) / ((1.0 + h2) * (h2 + w2))).ln();
    Ok(
        (ww * (1.0 / ww).atan() + hh * (1.0 / hh).atan() - s * (1.0 / s).atan() + 0.25 * ln)
            / (PI * ww),
    )
}

/// Clips a polygon to the half-space n·(x − p) ≥ 0 (Sutherland–Hodgman): the part of it above
/// the tangent plane of a differential area at p.
pub(crate) fn clip_above(polygon: &[DVec3], p: DVec3, n: DVec3) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(polygon.len() + 2);
    clip_above_each(polygon, p, n, |v| out.push(v));
    out
}

/// [`clip_above`]'s vertices, in order, to `keep`: for a caller with its own buffer.
#[inline(always)]
fn clip_above_each(polygon: &[DVec3], p: DVec3, n: DVec3, mut keep: impl FnMut(DVec3)) {
    let k = polygon.len();
    for i in 0..k {
        let (a, b) = (polygon[i], polygon[(i + 1) % k]);
        let (da, db) = (n.dot(a - p), n.dot(b - p));
        if da >= 0.0 {
            keep(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            keep(a + (b - a) * (da / (da - db)));
        }
    }
}

/// The most vertices [`point_polygon`] clips on the stack: each edge gives at most two, so a
/// polygon of up to 8 vertices (a larger one is clipped into a vector).
const STACK_VERTICES: usize = 16;

/// The form factor from a differential area at `point` with unit normal `normal` to a planar
/// polygon, by the contour integral (Lambert; Hottel and Sarofim; Baum, Rushmeier and Winget
/// 1989): with Rₖ = vₖ − p,
///
/// F_{dA→A} = (1/2π) |Σₖ βₖ n·(Rₖ × Rₖ₊₁)/|Rₖ × Rₖ₊₁||, βₖ = angle between Rₖ and Rₖ₊₁.
///
/// The polygon is first clipped to the hemisphere above the differential area. It is exact for
/// any planar polygon that nothing occludes. Errors: a zero normal, fewer than 3 vertices.
///
/// ```
/// use luz::radiosity::form_factor::point_polygon;
/// use glam::DVec3;
/// // A unit square 1 above its centre: 0.2394564704607735 (closed form, mpmath).
/// let sq = [DVec3::new(-0.5, -0.5, 1.0), DVec3::new(0.5, -0.5, 1.0),
///           DVec3::new(0.5, 0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0)];
/// let f = point_polygon(DVec3::ZERO, DVec3::Z, &sq)?;
/// assert!((f - 0.2394564704607735).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn point_polygon(point: DVec3, normal: DVec3, polygon: &[DVec3]) -> Result<f64> {
    if polygon.len() < 3 {
        return Err(Error::Degenerate {
            what: "a polygon needs at least 3 vertices",
        });
    }
    let n = crate::error::unit("normal", normal)?;
    let mut stack = [DVec3::ZERO; STACK_VERTICES];
    let heap;
    let clipped: &[DVec3] = if 2 * polygon.len() <= STACK_VERTICES {
        let mut m = 0;
        clip_above_each(polygon, point, n, |v| {
            stack[m] = v;
            m += 1;
        });
        &stack[..m]
    } else {
        heap = clip_above(polygon, point, n);
        &heap
    };
    if clipped.len() < 3 {
        return Ok(0.0);
    }
    let k = clipped.len();
    let mut sum = 0.0;
    for i in 0..k {
        let (r0, r1) = (clipped[i] - point, clipped[(i + 1) % k] - point);
        let c = r0.cross(r1);
        let len = c.length();
        if len == 0.0 {
            continue; // an edge through the point's line of sight: no contribution
        }
        let beta = len.atan2(r0.dot(r1));
        sum += beta * n.dot(c) / len;
    }
    Ok((sum / (2.0 * PI)).abs())
}

/// Gauss–Legendre nodes and weights on [0, 1] for 1 to 8 points.
#[allow(clippy::excessive_precision)] // the table's values as published, to 16 digits
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    // Nodes and weights on [−1, 1] (Abramowitz and Stegun, Table 25.4), mapped to [0, 1].
    let table: &[(f64, f64)] = match n {
        1 => &[(0.0, 2.0)],
        2 => &[(0.577_350_269_189_625_8, 1.0)],
        3 => &[
            (0.0, 0.888_888_888_888_888_9),
            (0.774_596_669_241_483_4, 0.555_555_555_555_555_6),
        ],
        4 => &[
            (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
            (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
        ],
        5 => &[
            (0.0, 0.568_888_888_888_888_9),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.906_179_845_938_664, 0.236_926_885_056_189_1),
        ],
        6 => &[
            (0.238_619_186_083_196_9, 0.467_913_934_572_691),
            (0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
            (0.932_469_514_203_152, 0.171_324_492_379_170_3),
        ],
        7 => &[
            (0.0, 0.417_959_183_673_469_4),
            (0.405_845_151_377_397_2, 0.381_830_050_505_118_9),
            (0.741_531_185_599_394_4, 0.279_705_391_489_276_7),
            (0.949_107_912_342_758_5, 0.129_484_966_168_869_7),
        ],
        _ => &[
            (0.183_434_642_495_649_8, 0.362_683_783_378_362),
            (0.525_532_409_916_329, 0.313_706_645_877_887_3),
            (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
            (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
        ],
    };
    let mut out = Vec::new();
    for &(x, w) in table {
        out.push((0.5 * (1.0 + x), 0.5 * w));
        if x != 0.0 {
            out.push((0.5 * (1.0 - x), 0.5 * w));
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// The bilinear map of quad `q` at (u, v) ∈ [0, 1]², P = q₀(1−u)(1−v) + q₁u(1−v) + q₂uv +
/// q₃(1−u)v, and its area element |∂P/∂u × ∂P/∂v| there.
pub(crate) fn bilinear_point(q: &[DVec3; 4], u: f64, v: f64) -> (DVec3, f64) {
    let p =
        q[0] * (1.0 - u) * (1.0 - v) + q[1] * u * (1.0 - v) + q[2] * u * v + q[3] * (1.0 - u) * v;
    let du = (q[1] - q[0]) * (1.0 - v) + (q[2] - q[3]) * v;
    let dv = (q[3] - q[0]) * (1.0 - u) + (q[2] - q[1]) * u;
    (p, du.cross(dv).length())
}

/// Points and weights (summing to the area) of an n × n Gauss–Legendre rule on a planar
/// quadrilateral (a, b, c, d) in order, through the bilinear map and its Jacobian.
pub(crate) fn quad_rule(q: &[DVec3; 4], n: usize) -> Vec<(DVec3, f64)> {
    let g = gauss_legendre(n);
    let mut out = Vec::with_capacity(g.len() * g.len());
    for &(u, wu) in &g {
        for &(v, wv) in &g {
            let (p, jacobian) = bilinear_point(q, u, v);
            out.push((p, wu * wv * jacobian));
        }
    }
    out
}

/// The unoccluded patch-to-patch form factor F_ij between planar quadrilaterals, by the contour
/// integral over patch j ([`point_polygon`], exact) averaged over patch i with an n × n
/// Gauss–Legendre rule: F_ij = (1/A_i) Σ_q w_q F_{dA_q→A_j}. `order` n ∈ [1, 8].
/// The outer integrand is smooth for separated patches and the error falls fast (opposite unit
/// squares at distance 1: 2e-6 with n = 4, 4e-9 with n = 6, 8e-12 with n = 8); adjacent patches
/// converge more slowly because of the log singularity along the shared edge. The receiver's
/// orientation does not matter here; the emitter's normal does.
///
/// Errors: a degenerate patch.
///
/// ```
/// use luz::radiosity::form_factor::{patch_to_patch, parallel_rectangles};
/// use glam::DVec3;
/// let floor = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let ceiling = [DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)];
/// let f = patch_to_patch(&floor, &ceiling, 8)?; // error 8e-12
/// assert!((f - parallel_rectangles(1.0, 1.0, 1.0)?).abs() < 1e-10);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn patch_to_patch(from: &[DVec3; 4], to: &[DVec3; 4], order: usize) -> Result<f64> {
    let n = quad_normal(from)?;
    let rule = quad_rule(from, order.clamp(1, 8));
    let area: f64 = rule.iter().map(|(_, w)| w).sum();
    let mut sum = 0.0;
    for (p, w) in rule {
        sum += w * point_polygon(p, n, to)?;
    }
    Ok(sum / area)
}

/// The double-area integral F_ij = (1/A_i) Σ Σ w_p w_q cos θ_p cos θ_q/(π r²) by an n × n
/// Gauss–Legendre rule on each patch (a purely numerical method, for comparison with
/// [`patch_to_patch`]; it converges slowly for near or adjacent patches, where 1/r² is large).
/// Errors: a degenerate patch.
///
/// ```
/// use luz::radiosity::form_factor::{quadrature, parallel_rectangles};
/// use glam::DVec3;
/// let floor = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let ceiling = [DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)];
/// let f = quadrature(&floor, &ceiling, 8)?;
/// assert!((f - parallel_rectangles(1.0, 1.0, 1.0)?).abs() < 1e-5);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn quadrature(from: &[DVec3; 4], to: &[DVec3; 4], order: usize) -> Result<f64> {
    let (ni, nj) = (quad_normal(from)?, quad_normal(to)?);
    let (ri, rj) = (
        quad_rule(from, order.clamp(1, 8)),
        quad_rule(to, order.clamp(1, 8)),
    );
    let area: f64 = ri.iter().map(|(_, w)| w).sum();
    let mut sum = 0.0;
    for &(p, wp) in &ri {
        for &(q, wq) in &rj {
            let d = q - p;
            let r2 = d.length_squared();
            if r2 == 0.0 {
                continue;
            }
            let cos_i = ni.dot(d).max(0.0);
            let cos_j = (-nj).dot(d).max(0.0);
            sum += wp * wq * cos_i * cos_j / (PI * r2 * r2);
        }
    }
    Ok(sum / area)
}

/// The unit normal of a planar quadrilateral (a, b, c, d) in order: normalise((c − a) × (d − b)),
/// the right-hand rule on the vertex order. Errors: a zero-area quad.
///
/// ```
/// use luz::radiosity::form_factor::quad_normal;
/// use glam::DVec3;
/// let q = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// assert_eq!(quad_normal(&q)?, DVec3::Z);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn quad_normal(q: &[DVec3; 4]) -> Result<DVec3> {
    (q[2] - q[0])
        .cross(q[3] - q[1])
        .try_normalize()
        .ok_or(Error::Degenerate {
            what: "the quadrilateral has zero area",
        })
}

/// The centre of a quadrilateral, the mean of its corners: (q₀ + q₁ + q₂ + q₃)/4.
///
/// ```
/// use luz::radiosity::form_factor::quad_centre;
/// use glam::DVec3;
/// let q = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// assert_eq!(quad_centre(&q), DVec3::new(0.5, 0.5, 0.0));
/// ```
#[must_use]
pub fn quad_centre(q: &[DVec3; 4]) -> DVec3 {
    q.iter().copied().sum::<DVec3>() / 4.0
}
