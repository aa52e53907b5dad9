//! Shading (§6.6): flat (constant), Gouraud and Phong shading over triangles and convex
//! polygons, by barycentric and by scanline interpolation.
//!
//! - *Flat* shading evaluates the illumination model once per face and paints the face with it.
//! - *Gouraud* shading evaluates it at the vertices and interpolates the intensities.
//! - *Phong* shading interpolates the vertex normals and evaluates the model with the
//!   interpolated (renormalised) normal at every point.
//!
//! Interpolation comes in two forms. On a triangle the barycentric weights are the unique linear
//! interpolation, so every order of linear interpolations agrees with them. On a polygon with
//! more vertices, the scanline interpolation of Gouraud (along the edges to the scanline, then
//! along the span) depends on the direction of the scanlines: rotate the polygon, or scan by
//! columns instead of rows, and the value at the same point changes (Exercise 6.21).
//! [`scanline_weights`] computes those weights for either order.

use crate::error::{Error, Result, unit};
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// The unit normal of the triangle (a, b, c), oriented by the right-hand rule:
/// N = (b − a) × (c − a) / |(b − a) × (c − a)|. Errors: a degenerate (zero-area) triangle.
///
/// ```
/// use luz::shading::face_normal;
/// use glam::DVec3;
/// assert_eq!(face_normal(DVec3::ZERO, DVec3::X, DVec3::Y)?, DVec3::Z);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn face_normal(a: DVec3, b: DVec3, c: DVec3) -> Result<DVec3> {
    (b - a)
        .cross(c - a)
        .try_normalize()
        .ok_or(Error::Degenerate {
            what: "the triangle has zero area, so it has no normal",
        })
}

/// The centroid (a + b + c)/3 of a triangle: where flat shading evaluates the model.
///
/// ```
/// use luz::shading::centroid;
/// use glam::DVec3;
/// assert_eq!(centroid(DVec3::ZERO, DVec3::X * 3.0, DVec3::Y * 3.0), DVec3::new(1.0, 1.0, 0.0));
/// ```
pub fn centroid(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    (a + b + c) / 3.0
}

/// Flat (constant) shading of a triangle (§6.6): evaluate `model(point, normal)` once, at the
/// centroid with the face normal, and use the result for the whole face.
/// Errors: a degenerate triangle, or whatever `model` returns.
///
/// ```
/// use luz::shading::flat_shade;
/// use glam::DVec3;
/// let i = flat_shade(DVec3::ZERO, DVec3::X, DVec3::Y, |_p, n| Ok(n.dot(DVec3::Z)))?;
/// assert_eq!(i, 1.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn flat_shade<T>(
    a: DVec3,
    b: DVec3,
    c: DVec3,
    model: impl FnOnce(DVec3, DVec3) -> Result<T>,
) -> Result<T> {
    model(centroid(a, b, c), face_normal(a, b, c)?)
}

/// Barycentric coordinates (λ_a, λ_b, λ_c) of point p with respect to triangle (a, b, c):
/// p = λ_a a + λ_b b + λ_c c with λ_a + λ_b + λ_c = 1 (§6.6).
///
/// p is projected onto the triangle's plane first, so a point slightly off the plane gets the
/// coordinates of its projection. The λ are all in [0, 1] exactly when p is inside. Computed by
/// Cramer's rule on the edge vectors (Ericson, *Real-Time Collision Detection*, §3.4).
/// Errors: a degenerate triangle.
///
/// ```
/// use luz::shading::barycentric;
/// use glam::DVec3;
/// let l = barycentric(DVec3::new(0.25, 0.25, 0.0), DVec3::ZERO, DVec3::X, DVec3::Y)?;
/// assert!((l - DVec3::new(0.5, 0.25, 0.25)).length() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn barycentric(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> Result<DVec3> {
    let (v0, v1, v2) = (b - a, c - a, p - a);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let denom = d00 * d11 - d01 * d01;
    // denom = |v0 × v1|² (Lagrange's identity); compare it relative to the edge lengths.
    let has_area = denom > f64::EPSILON * d00 * d11; // false for NaN too
    if !has_area {
        return Err(Error::Degenerate {
            what: "the triangle has zero area, so barycentric coordinates are undefined",
        });
    }
    let lb = (d11 * d20 - d01 * d21) / denom;
    let lc = (d00 * d21 - d01 * d20) / denom;
    Ok(DVec3::new(1.0 - lb - lc, lb, lc))
}

/// Gouraud interpolation on a triangle: I = λ_a I_a + λ_b I_b + λ_c I_c with the barycentric
/// coordinates λ (§6.6). The weights are used as given (compute them with [`barycentric`]).
///
/// ```
/// use luz::shading::gouraud;
/// use glam::DVec3;
/// assert_eq!(gouraud(DVec3::new(0.5, 0.25, 0.25), [1.0, 0.0, 2.0]), 1.0);
/// ```
pub fn gouraud(weights: DVec3, intensities: [f64; 3]) -> f64 {
    weights.x * intensities[0] + weights.y * intensities[1] + weights.z * intensities[2]
}

/// Phong interpolation of normals on a triangle: N = normalise(λ_a N_a + λ_b N_b + λ_c N_c)
/// (§6.6). The vertex normals need not be unit length; each is normalised before weighting, as
/// the interpolation of unit normals is what Phong shading prescribes.
/// Errors: a zero vertex normal, or an interpolated normal of zero length (opposed normals).
///
/// ```
/// use luz::shading::phong_normal;
/// use glam::DVec3;
/// let n = phong_normal(DVec3::new(0.5, 0.5, 0.0), [DVec3::X, DVec3::Y, DVec3::Z])?;
/// assert!((n - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn phong_normal(weights: DVec3, normals: [DVec3; 3]) -> Result<DVec3> {
    let n = weights.x * unit("N_a", normals[0])?
        + weights.y * unit("N_b", normals[1])?
        + weights.z * unit("N_c", normals[2])?;
    n.try_normalize().ok_or(Error::Degenerate {
        what: "the interpolated normal is zero (the vertex normals cancel)",
    })
}

/// The point that rays leaving a Phong-shaded triangle start from, moved out of the flat
/// triangle to the curved surface its vertex normals describe (Hanika, "Hacking the Shadow
/// Terminator", *Ray Tracing Gems II*, 2021): P′ = P − Σᵢ λᵢ min(0, (P − Aᵢ)·N̂ᵢ) N̂ᵢ, with
/// λ the barycentric coordinates of P on the triangle (A₀, A₁, A₂) and N̂ᵢ the unit vertex
/// normals on the side the ray leaves by. Each term lifts P onto the tangent plane at a
/// vertex where P lies below it; P never moves inwards, and P′ = P where the normals are the
/// face's own (a flat triangle). Why: shaded by its interpolated normal, a coarse mesh is
/// lit as if it were curved, but a shadow ray from the flat triangle towards a light low over
/// that curved surface meets the next triangle and shadows its own point — the blotches along
/// the shadow terminator (§6.6, §6.8). Units: those of the vertices. Errors: a zero normal.
///
/// ```
/// use luz::shading::curved_surface_point;
/// use glam::DVec3;
/// // Three points of the unit sphere with its normals there, the radial ones.
/// let a = [DVec3::X, DVec3::Y, DVec3::Z];
/// let w = DVec3::splat(1.0 / 3.0);
/// let p = (a[0] + a[1] + a[2]) / 3.0; // the centroid, 1/√3 from the centre
/// let q = curved_surface_point(p, w, a, a)?;
/// assert!((q.length() - 1.0).abs() < 0.5 * (p.length() - 1.0).abs()); // nearer the sphere
/// assert!((q - p).normalize().dot(p.normalize()) > 0.999); // moved out, along the radius
/// // A flat triangle (every normal the face's): P stays where it is, to rounding.
/// assert!((curved_surface_point(p, w, a, [DVec3::ONE; 3])? - p).length() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn curved_surface_point(
    p: DVec3,
    weights: DVec3,
    vertices: [DVec3; 3],
    normals: [DVec3; 3],
) -> Result<DVec3> {
    let names = ["N_a", "N_b", "N_c"];
    let mut lift = DVec3::ZERO;
    for k in 0..3 {
        let n = unit(names[k], normals[k])?;
        lift += weights[k] * (p - vertices[k]).dot(n).min(0.0) * n;
    }
    Ok(p - lift)
}

/// The direction of the scanlines in a scanline interpolation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScanOrder {
    /// Horizontal scanlines (y constant): interpolate down the edges to the row, then across it.
    Rows,
    /// Vertical scanlines (x constant): interpolate along the edges to the column, then along it.
    Columns,
}

/// The weights that scanline (Gouraud) interpolation gives each vertex of a convex polygon at
/// the image point p (§6.6, Exercise 6.21).
///
/// For [`ScanOrder::Rows`]: the row through p crosses the polygon's boundary at x_l and x_r; on
/// each crossed edge (i, j) the value is (1 − s) vᵢ + s vⱼ with s = (y − yᵢ)/(yⱼ − yᵢ); along the
/// row it is (1 − t) v_l + t v_r with t = (x − x_l)/(x_r − x_l). [`ScanOrder::Columns`] swaps x
/// and y. The weights sum to 1; apply them to intensities (Gouraud) or normals (Phong).
///
/// On a triangle both orders give the barycentric coordinates; on a quadrilateral they need not
/// agree with each other. Errors: fewer than 3 vertices, a non-finite point, p outside the
/// polygon.
///
/// ```
/// use luz::shading::{scanline_weights, ScanOrder};
/// use glam::DVec2;
/// // A diamond; only the right vertex carries a value.
/// let quad = [DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0), DVec2::new(-1.0, 0.0),
///             DVec2::new(0.0, -1.0)];
/// let p = DVec2::new(0.0, 0.5);
/// let rows = scanline_weights(&quad, p, ScanOrder::Rows)?;
/// let cols = scanline_weights(&quad, p, ScanOrder::Columns)?;
/// assert!((rows[0] - 0.25).abs() < 1e-15); // the row meets edge 0–1 halfway
/// assert_eq!(cols[0], 0.0); // the column passes through vertices 1 and 3
/// # Ok::<(), luz::Error>(())
/// ```
pub fn scanline_weights(polygon: &[DVec2], p: DVec2, order: ScanOrder) -> Result<Vec<f64>> {
    if polygon.len() < 3 {
        return Err(Error::Degenerate {
            what: "a polygon needs at least 3 vertices",
        });
    }
    if !p.is_finite() || polygon.iter().any(|v| !v.is_finite()) {
        return Err(Error::Degenerate {
            what: "the point and the vertices must have finite coordinates",
        });
    }
    // Work in (along, across) coordinates: `across` is constant on a scanline.
    let swap = |v: DVec2| match order {
        ScanOrder::Rows => v,
        ScanOrder::Columns => DVec2::new(v.y, v.x),
    };
    let q = swap(p);
    let n = polygon.len();
    // Crossings of the scanline with the edges: (position along the line, weights on i and j).
    let mut crossings: Vec<(f64, usize, usize, f64)> = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b) = (swap(polygon[i]), swap(polygon[j]));
        let (lo, hi) = (a.y.min(b.y), a.y.max(b.y));
        if q.y < lo || q.y > hi {
            continue;
        }
        if a.y == b.y {
            // An edge along the scanline: both its ends are crossings.
            crossings.push((a.x, i, j, 0.0));
            crossings.push((b.x, i, j, 1.0));
        } else {
            let s = (q.y - a.y) / (b.y - a.y);
            crossings.push((a.x + s * (b.x - a.x), i, j, s));
        }
    }
    let left = crossings.iter().min_by(|u, v| u.0.total_cmp(&v.0));
    let right = crossings.iter().max_by(|u, v| u.0.total_cmp(&v.0));
    let (Some(&(xl, il, jl, sl)), Some(&(xr, ir, jr, sr))) = (left, right) else {
        return Err(outside());
    };
    let span = xr - xl;
    let slack = 1e-12 * (1.0 + xl.abs().max(xr.abs()));
    if q.x < xl - slack || q.x > xr + slack {
        return Err(outside());
    }
    let t = if span > 0.0 {
        ((q.x - xl) / span).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut w = vec![0.0; n];
    w[il] += (1.0 - t) * (1.0 - sl);
    w[jl] += (1.0 - t) * sl;
    w[ir] += t * (1.0 - sr);
    w[jr] += t * sr;
    Ok(w)
}

fn outside() -> Error {
    Error::Degenerate {
        what: "the point is outside the polygon",
    }
}

/// Gouraud shading on a convex polygon by scanlines: I(p) = Σᵢ wᵢ Iᵢ with the weights of
/// [`scanline_weights`]. Errors: as there, and a count of intensities ≠ the count of vertices.
///
/// ```
/// use luz::shading::{gouraud_scanline, ScanOrder};
/// use glam::DVec2;
/// let tri = [DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(0.0, 2.0)];
/// let i = gouraud_scanline(&tri, &[0.0, 2.0, 4.0], DVec2::new(0.5, 0.5), ScanOrder::Rows)?;
/// assert!((i - 1.5).abs() < 1e-15); // the linear function x + 2y
/// # Ok::<(), luz::Error>(())
/// ```
pub fn gouraud_scanline(
    polygon: &[DVec2],
    intensities: &[f64],
    p: DVec2,
    order: ScanOrder,
) -> Result<f64> {
    same_count(polygon.len(), intensities.len())?;
    let w = scanline_weights(polygon, p, order)?;
    Ok(w.iter().zip(intensities).map(|(w, i)| w * i).sum())
}

/// Phong shading's normal on a convex polygon by scanlines: N(p) = normalise(Σᵢ wᵢ N̂ᵢ) with the
/// weights of [`scanline_weights`]. Errors: as there, a zero normal, opposed normals, a count of
/// normals ≠ the count of vertices.
///
/// ```
/// use luz::shading::{phong_normal_scanline, ScanOrder};
/// use glam::{DVec2, DVec3};
/// let sq = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
/// let n = phong_normal_scanline(&sq, &[DVec3::Z; 4], DVec2::splat(0.5), ScanOrder::Rows)?;
/// assert_eq!(n, DVec3::Z);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn phong_normal_scanline(
    polygon: &[DVec2],
    normals: &[DVec3],
    p: DVec2,
    order: ScanOrder,
) -> Result<DVec3> {
    same_count(polygon.len(), normals.len())?;
    let w = scanline_weights(polygon, p, order)?;
    let mut sum = DVec3::ZERO;
    for (w, n) in w.iter().zip(normals) {
        sum += *w * unit("N", *n)?;
    }
    sum.try_normalize().ok_or(Error::Degenerate {
        what: "the interpolated normal is zero (the vertex normals cancel)",
    })
}

fn same_count(vertices: usize, values: usize) -> Result<()> {
    if vertices == values {
        Ok(())
    } else {
        Err(Error::Domain {
            name: "values",
            value: values as f64,
            expected: "one value per polygon vertex",
        })
    }
}
