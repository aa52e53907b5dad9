//! Occlusion for the exact form factors (§6.3): which quads of a room can hide part of one
//! patch from another, and the form factor of a patch pair with what is hidden taken out.
//!
//! The contour integral ([`form_factor::point_polygon`]) is exact for any planar polygon that
//! nothing hides, convex or not, in pieces or not. So each point p of the receiver's Gauss rule
//! integrates over the part of the emitter it sees: the emitter minus the shadow that each
//! occluder casts from p (the region behind the occluder inside the four planes through p and
//! its edges), cut into convex pieces by clipping (Sutherland–Hodgman). What p sees is then
//! exact to rounding, and the receiver's rule converges as in a room without occluders: in a
//! closed room the visible pieces of all the emitters tile p's hemisphere, so every row sums to
//! one. Two rules hold for every point: a patch seen from behind (p behind its plane) lights
//! nothing — it still hides what is beyond it — and a point sees only what lies above its own
//! plane (the contour integral clips to that hemisphere).
//!
//! Only a quad with part of the room behind its plane can hide anything: in a convex room there
//! is none, and the exact form factors are the contour integral's, unchanged.

use super::form_factor::{self, clip_above, quad_normal, quad_rule};
use crate::error::Result;
use glam::DVec3;

/// A quad that can hide patches from one another: its corners, unit normal, plane offset
/// n·c₀ and box.
#[derive(Debug, Clone, Copy)]
struct Occluder {
    quad: usize,
    corners: [DVec3; 4],
    normal: DVec3,
    offset: f64,
    lo: DVec3,
    hi: DVec3,
}

/// The quads of a room that can hide part of one patch from another, with a tolerance for
/// "on the plane" of 10⁻⁹ of the room's size.
#[derive(Debug, Clone)]
pub struct Occluders {
    occluders: Vec<Occluder>,
    tolerance: f64,
}

impl Occluders {
    /// The occluders among `quads` (corners in order, right-hand normal): each quad with a
    /// corner of another quad strictly behind its plane. None in a convex room.
    /// Errors: a zero-area quad.
    ///
    /// ```
    /// use luz::radiosity::visibility::Occluders;
    /// use glam::DVec3;
    /// // A floor, a ceiling, and between them a small square facing down: the square has the
    /// // ceiling behind it, so it can hide part of one from the other; the floor and the
    /// // ceiling have everything in front of them and hide nothing.
    /// let floor = [DVec3::ZERO, DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 1.0), DVec3::X];
    /// let ceiling = [DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::ONE, DVec3::new(0.0, 1.0, 1.0)];
    /// let card = [DVec3::new(0.4, 0.5, 0.4), DVec3::new(0.6, 0.5, 0.4),
    ///             DVec3::new(0.6, 0.5, 0.6), DVec3::new(0.4, 0.5, 0.6)];
    /// assert!(Occluders::new(&[floor, ceiling])?.is_empty());
    /// let occ = Occluders::new(&[floor, ceiling, card])?;
    /// assert_eq!(occ.quads(), vec![2]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(quads: &[[DVec3; 4]]) -> Result<Self> {
        let size = quads
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs().max_element()))
            .max(f64::MIN_POSITIVE);
        let tolerance = 1e-9 * size;
        let mut occluders = Vec::new();
        for (qi, q) in quads.iter().enumerate() {
            let normal = quad_normal(q)?;
            let offset = normal.dot(q[0]);
            let hides = quads
                .iter()
                .enumerate()
                .filter(|&(k, _)| k != qi)
                .any(|(_, o)| o.iter().any(|c| normal.dot(*c) - offset < -tolerance));
            if hides {
                occluders.push(Occluder {
                    quad: qi,
                    corners: *q,
                    normal,
                    offset,
                    lo: q[0].min(q[1]).min(q[2]).min(q[3]),
                    hi: q[0].max(q[1]).max(q[2]).max(q[3]),
                });
            }
        }
        Ok(Self {
            occluders,
            tolerance,
        })
    }

    /// The indices (in the room's list) of the quads that can hide something.
    #[must_use]
    pub fn quads(&self) -> Vec<usize> {
        self.occluders.iter().map(|o| o.quad).collect()
    }

    /// Whether no quad can hide anything (a convex room).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.occluders.is_empty()
    }

    /// The occluders (positions in this list) that a segment from patch `from` to patch `to`
    /// can cross, written to `out`: not the two patches' own quads, with the two patches not
    /// both on one side of the occluder's plane, and the occluder's box meeting the box of
    /// both patches (which holds every such segment).
    fn between(
        &self,
        (from, from_quad): (&[DVec3; 4], usize),
        (to, to_quad): (&[DVec3; 4], usize),
        out: &mut Vec<usize>,
    ) {
        out.clear();
        let lo = from
            .iter()
            .chain(to)
            .fold(DVec3::INFINITY, |m, c| m.min(*c));
        let hi = from
            .iter()
            .chain(to)
            .fold(DVec3::NEG_INFINITY, |m, c| m.max(*c));
        let tol = self.tolerance;
        for (k, o) in self.occluders.iter().enumerate() {
            if o.quad == from_quad || o.quad == to_quad {
                continue;
            }
            if (o.lo - hi).max_element() > tol || (lo - o.hi).max_element() > tol {
                continue;
            }
            let side = |q: &[DVec3; 4]| {
                let s = q.map(|c| o.normal.dot(c) - o.offset);
                (s.iter().any(|&x| x > tol), s.iter().any(|&x| x < -tol))
            };
            let ((f_front, f_back), (t_front, t_back)) = (side(from), side(to));
            if (f_front && t_back) || (f_back && t_front) {
                out.push(k);
            }
        }
    }

    /// Whether occluder k can hide part of patch `to` (unit normal nj) from the point p (unit
    /// normal n): false when all its corners lie below p's plane, or beyond the emitter's
    /// plane, or outside one of the planes through p and the emitter's edges — then it lies
    /// outside the pyramid from p to the emitter, where every segment from p to the emitter
    /// runs.
    fn may_hide(&self, k: usize, p: DVec3, n: DVec3, (to, nj): (&[DVec3; 4], DVec3)) -> bool {
        let o = &self.occluders[k];
        let tol = self.tolerance;
        let outside =
            |normal: DVec3, on: DVec3| o.corners.iter().all(|c| normal.dot(*c - on) < tol);
        if outside(n, p) {
            return false;
        }
        let toward_p = if nj.dot(p - to[0]) > 0.0 { nj } else { -nj };
        if outside(toward_p, to[0]) {
            return false;
        }
        let centre = (to[0] + to[1] + to[2] + to[3]) / 4.0;
        !(0..4).any(|e| {
            let m = (to[e] - p).cross(to[(e + 1) % 4] - p);
            outside(if m.dot(centre - p) < 0.0 { -m } else { m }, p)
        })
    }

    /// The convex pieces of `pieces` that occluder k does not hide from the point p: each
    /// piece minus the shadow of k from p, the region beyond k's plane inside the planes
    /// through p and k's edges (five half-spaces; the part outside the first, then of the
    /// rest outside the second, and so on, are kept).
    fn unshadowed(&self, k: usize, p: DVec3, pieces: Vec<Vec<DVec3>>) -> Vec<Vec<DVec3>> {
        let o = &self.occluders[k];
        let sp = o.normal.dot(p) - o.offset;
        if sp.abs() <= self.tolerance {
            return pieces; // p on the occluder's plane: it hides nothing from p
        }
        // The shadow's half-spaces (a point on the boundary, the inward normal).
        let centre = (o.corners[0] + o.corners[1] + o.corners[2] + o.corners[3]) / 4.0;
        let mut planes = [(o.corners[0], -o.normal * sp.signum()); 5];
        for e in 0..4 {
            let (a, b) = (o.corners[e], o.corners[(e + 1) % 4]);
            let m = (a - p).cross(b - p);
            planes[e + 1] = (p, if m.dot(centre - p) < 0.0 { -m } else { m });
        }
        let mut out = Vec::new();
        'pieces: for piece in pieces {
            let mut rest = piece;
            for &(on, inward) in &planes {
                let (mut ins, mut outs) = (false, false);
                for v in &rest {
                    let d = inward.dot(*v - on);
                    ins |= d > 0.0;
                    outs |= d < 0.0;
                }
                match (ins, outs) {
                    (true, false) => continue, // wholly inside this half-space
                    (false, _) => {
                        out.push(rest); // wholly outside: the shadow misses it
                        continue 'pieces;
                    }
                    (true, true) => {
                        out.push(clip_above(&rest, on, -inward));
                        rest = clip_above(&rest, on, inward);
                    }
                }
            }
            // What is left of `rest` is inside every half-space: hidden.
        }
        out
    }
}

/// F_ij from patch `from` (receiver, quad `from_quad`) to patch `to` (emitter), with what the
/// `occluders` hide taken out: (1/A_i) Σ_p w_p F_{dp→V_p} over an n × n Gauss–Legendre rule on
/// the receiver, where V_p is the part of the emitter that p sees — none for a point behind the
/// emitter's plane (it faces the emitter's back), else the emitter minus each occluder's
/// shadow from p, in convex pieces — and F_{dp→V_p} their contour integrals. With no occluder
/// in the way this is [`form_factor::patch_to_patch`]'s value exactly. `order` n ∈ [1, 8].
/// Errors: a degenerate patch.
///
/// ```
/// use luz::radiosity::{form_factor::{patch_to_patch, point_polygon}, visibility::{Occluders, visible_patch_to_patch}};
/// use glam::DVec3;
/// let floor = [DVec3::ZERO, DVec3::Z, DVec3::new(1.0, 0.0, 1.0), DVec3::X];
/// let ceiling = [DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::ONE, DVec3::new(0.0, 1.0, 1.0)];
/// // Nothing between them: the contour integral's value, bit for bit.
/// let none = Occluders::new(&[floor, ceiling])?;
/// let f = visible_patch_to_patch((&floor, 0), (&ceiling, 1), 4, &none)?;
/// assert_eq!(f, patch_to_patch(&floor, &ceiling, 4)?);
/// // A card over the whole floor, facing it: the ceiling is hidden.
/// let card = [DVec3::new(-1.0, 0.5, -1.0), DVec3::new(2.0, 0.5, -1.0),
///             DVec3::new(2.0, 0.5, 2.0), DVec3::new(-1.0, 0.5, 2.0)];
/// let occ = Occluders::new(&[floor, ceiling, card])?;
/// assert_eq!(visible_patch_to_patch((&floor, 0), (&ceiling, 1), 4, &occ)?, 0.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn visible_patch_to_patch(
    (from, from_quad): (&[DVec3; 4], usize),
    (to, to_quad): (&[DVec3; 4], usize),
    order: usize,
    occluders: &Occluders,
) -> Result<f64> {
    let ni = quad_normal(from)?;
    let nj = quad_normal(to)?;
    let mut candidates = Vec::new();
    occluders.between((from, from_quad), (to, to_quad), &mut candidates);
    let receiver = quad_rule(from, order.clamp(1, 8));
    let area: f64 = receiver.iter().map(|(_, w)| w).sum();
    let mut sum = 0.0;
    for &(p, w) in &receiver {
        if nj.dot(p - to[0]) <= 0.0 {
            continue; // the emitter's back: it lights nothing
        }
        let mut hiding = candidates
            .iter()
            .filter(|&&k| occluders.may_hide(k, p, ni, (to, nj)))
            .peekable();
        if hiding.peek().is_none() {
            sum += w * form_factor::point_polygon(p, ni, to)?;
            continue;
        }
        let mut seen = vec![to.to_vec()];
        for &k in hiding {
            seen = occluders.unshadowed(k, p, seen);
        }
        let mut f = 0.0;
        for piece in &seen {
            f += form_factor::point_polygon(p, ni, piece)?;
        }
        sum += w * f;
    }
    Ok(sum / area)
}
