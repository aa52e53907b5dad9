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

use super::form_factor::{self, clip_above, quad_centre, quad_normal, quad_rule};
use crate::error::Result;
use crate::intersect::{Ray, triangle::watertight};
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
    /// Every quad of the room (corners, unit normal), for [`Occluders::buried`].
    faces: Vec<([DVec3; 4], DVec3)>,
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
        let mut faces = Vec::with_capacity(quads.len());
        for (qi, q) in quads.iter().enumerate() {
            let normal = quad_normal(q)?;
            faces.push((*q, normal));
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
            faces,
            tolerance,
        })
    }

    /// Whether the point p of quad `own` (unit normal n, the side it lights) is *buried*:
    /// inside a closed solid, like the floor under a block that stands on it. The ray from p
    /// along n first meets the back of a quad (its normal along the ray); a point in a room
    /// meets a front, or nothing. Never in a room without occluders (nothing can enclose).
    /// A buried point sees only the solid's inside, which lights nothing.
    ///
    /// ```
    /// use luz::radiosity::visibility::Occluders;
    /// use glam::DVec3;
    /// let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    /// // A floor facing up, and over part of it a box's top facing up (its underside faces
    /// // the floor).
    /// let floor = [v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(1.0, 0.0, 1.0), v(1.0, 0.0, 0.0)];
    /// let top = [v(0.2, 0.5, 0.2), v(0.2, 0.5, 0.6), v(0.6, 0.5, 0.6), v(0.6, 0.5, 0.2)];
    /// let occ = Occluders::new(&[floor, top])?;
    /// assert!(occ.buried(v(0.4, 0.0, 0.4), DVec3::Y, 0));
    /// assert!(!occ.buried(v(0.8, 0.0, 0.8), DVec3::Y, 0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn buried(&self, p: DVec3, n: DVec3, own: usize) -> bool {
        if self.occluders.is_empty() {
            return false;
        }
        self.buried_among(p, n, (0..self.faces.len()).filter(|&k| k != own))
    }

    /// [`Occluders::buried`] with the ray tested against the faces `candidates` only.
    fn buried_among(
        &self,
        p: DVec3,
        n: DVec3,
        candidates: impl IntoIterator<Item = usize>,
    ) -> bool {
        let Ok(ray) = Ray::new(p, n) else {
            return false;
        };
        let mut nearest = (f64::INFINITY, false);
        for k in candidates {
            let (q, normal) = &self.faces[k];
            for (b, c) in [(q[1], q[2]), (q[2], q[3])] {
                if let Some(h) = watertight(&ray, q[0], b, c, self.tolerance)
                    && h.t < nearest.0
                {
                    nearest = (h.t, normal.dot(n) > 0.0);
                }
            }
        }
        nearest.1
    }

    /// The faces (not quad `own`) that a ray from a point of the patch `corners` along its
    /// normal n can meet: some corner in front of the patch's plane, and their box in the
    /// plane's two axes meeting the patch's. A superset: the nearest hit is among them.
    fn above(&self, corners: &[DVec3; 4], n: DVec3, own: usize) -> Vec<usize> {
        let (u, v) = n.any_orthonormal_pair();
        let flat = |c: &[DVec3; 4]| {
            c.iter().fold(
                ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
                |(lo, hi), p| {
                    let (x, y) = (u.dot(*p), v.dot(*p));
                    ([lo[0].min(x), lo[1].min(y)], [hi[0].max(x), hi[1].max(y)])
                },
            )
        };
        let (lo, hi) = flat(corners);
        let plane = n.dot(corners[0]);
        let tol = self.tolerance;
        (0..self.faces.len())
            .filter(|&k| {
                let q = &self.faces[k].0;
                if k == own || q.iter().all(|c| n.dot(*c) - plane <= tol) {
                    return false;
                }
                let (a, b) = flat(q);
                a[0] <= hi[0] + tol
                    && a[1] <= hi[1] + tol
                    && lo[0] <= b[0] + tol
                    && lo[1] <= b[1] + tol
            })
            .collect()
    }

    /// The part of patch `corners` (of quad `own`) that is in the room, not [buried]: sampled
    /// at the centres of a k × k grid of its bilinear map, each weighted by the map's area
    /// there. Returns the fraction of the patch's area in the room (1 in a room without
    /// occluders) and the sample in the room nearest to the mean of those in the room (none
    /// when all are buried): where a single viewpoint for the patch (the hemicube's) should
    /// stand. `k` ≥ 1.
    ///
    /// [buried]: Occluders::buried
    ///
    /// ```
    /// use luz::radiosity::visibility::Occluders;
    /// use glam::DVec3;
    /// let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    /// let floor = [v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(1.0, 0.0, 1.0), v(1.0, 0.0, 0.0)];
    /// // A box's top over the floor's half x < 0.5.
    /// let top = [v(-1.0, 0.5, -1.0), v(-1.0, 0.5, 2.0), v(0.5, 0.5, 2.0), v(0.5, 0.5, -1.0)];
    /// let occ = Occluders::new(&[floor, top])?;
    /// let (fraction, at) = occ.in_room(&floor, 0, 16);
    /// assert_eq!(fraction, 0.5);
    /// assert!(at.unwrap().x > 0.5);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn in_room(&self, corners: &[DVec3; 4], own: usize, k: usize) -> (f64, Option<DVec3>) {
        let Ok(n) = quad_normal(corners) else {
            return (0.0, None);
        };
        // Only a face that the normal rays meet from behind can bury a point; with none above
        // the patch, all of it is in the room.
        let above = self.above(corners, n, own);
        if self.occluders.is_empty() || above.iter().all(|&j| self.faces[j].1.dot(n) <= 0.0) {
            return (1.0, Some(quad_centre(corners)));
        }
        let k = k.max(1);
        let (mut total, mut kept, mut mean) = (0.0, 0.0, DVec3::ZERO);
        let mut samples = Vec::with_capacity(k * k);
        for b in 0..k {
            for a in 0..k {
                let (u, v) = ((a as f64 + 0.5) / k as f64, (b as f64 + 0.5) / k as f64);
                let (p, w) = form_factor::bilinear_point(corners, u, v);
                total += w;
                if !self.buried_among(p, n, above.iter().copied()) {
                    kept += w;
                    mean += w * p;
                    samples.push(p);
                }
            }
        }
        if kept == 0.0 {
            return (0.0, None);
        }
        let mean = mean / kept;
        let at = samples.into_iter().min_by(|a, b| {
            a.distance_squared(mean)
                .total_cmp(&b.distance_squared(mean))
        });
        (kept / total, at)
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

    /// Whether occluder k can hide part of the emitter from the point whose `pyramid` this is:
    /// false when all its corners lie outside one of the pyramid's faces (below the point's
    /// plane, beyond the emitter's plane, or outside a plane through the point and an edge of
    /// the emitter) — where no segment from the point to the emitter runs.
    fn may_hide(&self, k: usize, pyramid: &[(DVec3, DVec3); 6]) -> bool {
        let o = &self.occluders[k];
        let tol = self.tolerance;
        !pyramid
            .iter()
            .any(|&(on, inward)| o.corners.iter().all(|c| inward.dot(*c - on) < tol))
    }

    /// The shadow of every occluder from the point p ([`Occluders::shadow`]), by position: what
    /// [`Occluders::point_to_seen`] clips with, computed once per point for every emitter.
    fn shadows_from(&self, p: DVec3) -> Vec<Option<Shadow>> {
        (0..self.occluders.len())
            .map(|k| self.shadow(k, p))
            .collect()
    }

    /// The shadow of occluder k from the point p, as its five half-spaces (a point on the
    /// boundary, the inward normal): beyond the occluder's plane, and inside the planes through
    /// p and its edges. `None` when p is on the occluder's plane: it hides nothing from p.
    fn shadow(&self, k: usize, p: DVec3) -> Option<Shadow> {
        let o = &self.occluders[k];
        let sp = o.normal.dot(p) - o.offset;
        if sp.abs() <= self.tolerance {
            return None;
        }
        let centre = quad_centre(&o.corners);
        let mut planes = [(o.corners[0], -o.normal * sp.signum()); 5];
        for e in 0..4 {
            planes[e + 1] = (p, toward(p, (o.corners[e], o.corners[(e + 1) % 4]), centre));
        }
        Some(planes)
    }

    /// F_{dp→V}: the form factor from the point p (unit normal n) to the part V of patch `to`
    /// (unit normal nj) that the occluders among `candidates` ([`Occluders::between`]) leave
    /// it — the patch minus each one's shadow from p (`shadows`, from
    /// [`Occluders::shadows_from`]), in convex pieces, each by the contour integral. The patch's
    /// orientation is not looked at (the caller decides what a back lights).
    fn point_to_seen(
        &self,
        p: DVec3,
        n: DVec3,
        (to, nj): (&[DVec3; 4], DVec3),
        candidates: &[usize],
        shadows: &[Option<Shadow>],
    ) -> Result<f64> {
        if candidates.is_empty() {
            return form_factor::point_polygon(p, n, to);
        }
        let pyramid = pyramid(p, n, (to, nj));
        let mut hiding = candidates
            .iter()
            .filter(|&&k| self.may_hide(k, &pyramid))
            .peekable();
        if hiding.peek().is_none() {
            return form_factor::point_polygon(p, n, to);
        }
        let mut seen = vec![to.to_vec()];
        for &k in hiding {
            if let Some(shadow) = &shadows[k] {
                seen = unshadowed(shadow, seen);
            }
        }
        let mut f = 0.0;
        for piece in &seen {
            f += form_factor::point_polygon(p, n, piece)?;
        }
        Ok(f)
    }
}

/// An occluder's shadow from a point: five half-spaces, (a point on the boundary, the inward
/// normal) — see [`Occluders::shadow`].
type Shadow = [(DVec3, DVec3); 5];

/// The convex pieces of `pieces` that a `shadow` does not cover: each piece minus the shadow
/// (the part outside its first half-space, then of the rest the part outside the second, and
/// so on, are kept).
fn unshadowed(shadow: &Shadow, pieces: Vec<Vec<DVec3>>) -> Vec<Vec<DVec3>> {
    let mut out = Vec::new();
    'pieces: for piece in pieces {
        let mut rest = piece;
        for &(on, inward) in shadow {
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

/// The normal of the plane through p and the edge (a, b), turned towards `centre`: a face of
/// the pyramid from p over a quad whose centre that is (an emitter's, or an occluder's shadow).
fn toward(p: DVec3, (a, b): (DVec3, DVec3), centre: DVec3) -> DVec3 {
    let m = (a - p).cross(b - p);
    if m.dot(centre - p) < 0.0 { -m } else { m }
}

/// The faces of the pyramid from the point p (unit normal n) to the patch `to` (unit normal
/// nj), inside which every segment from p to the patch runs, as (a point on the face, inward
/// normal), as a [`Shadow`]'s are: p's own plane, the patch's plane, and the four planes
/// through p and its edges. Computed once per point and patch, for all the occluders
/// [`Occluders::may_hide`] tests.
fn pyramid(p: DVec3, n: DVec3, (to, nj): (&[DVec3; 4], DVec3)) -> [(DVec3, DVec3); 6] {
    let toward_p = if nj.dot(p - to[0]) > 0.0 { nj } else { -nj };
    let centre = quad_centre(to);
    let edge = |e: usize| (p, toward(p, (to[e], to[(e + 1) % 4]), centre));
    [
        (p, n),
        (to[0], toward_p),
        edge(0),
        edge(1),
        edge(2),
        edge(3),
    ]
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
        if nj.dot(p - to[0]) > 0.0 {
            let shadows = if candidates.is_empty() {
                Vec::new() // nothing in the way: point_to_seen clips nothing
            } else {
                occluders.shadows_from(p)
            };
            sum += w * occluders.point_to_seen(p, ni, (to, nj), &candidates, &shadows)?;
        } // else the emitter's back: it lights nothing
    }
    Ok(sum / area)
}

/// Row i of the form-factor matrix with what the `occluders` hide taken out, averaged over the
/// part of the receiver `from` (patch i, quad `from_quad`) that is in the room: F_ij =
/// Σ_{p in the room} w_p F_{dp→V_p} / Σ_{p in the room} w_p over its n × n Gauss–Legendre rule,
/// V_p as in [`visible_patch_to_patch`], for every patch j of `patches` (corners, quad; 0 for
/// the receiver's own quad). The points of the rule that are [buried](Occluders::buried) —
/// inside a closed solid, like the floor under a block that stands on it — are left out: they
/// see the solid's inside, which lights nothing, and counting them would darken the part of
/// the patch that is in the room by the buried fraction (a patch straddling a block's foot
/// would light the block's side too little). Its emission needs no such care: the solid's
/// faces hide the buried part from every receiver. When every point is buried the row is the
/// plain mean (zeros in a closed room). With no point buried this is
/// [`visible_patch_to_patch`] for every j. `order` n ∈ [1, 8]; `row` has one entry per patch.
/// Errors: a degenerate patch.
///
/// ```
/// use luz::radiosity::visibility::{Occluders, visible_patch_to_patch, visible_row};
/// use glam::DVec3;
/// let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
/// // A closed unit box, and a closed cube 0.5 wide standing on its floor, which runs on under it.
/// let mut quads = vec![
///     [v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(1.0, 0.0, 1.0), v(1.0, 0.0, 0.0)], // floor
///     [v(0.0, 1.0, 0.0), v(1.0, 1.0, 0.0), v(1.0, 1.0, 1.0), v(0.0, 1.0, 1.0)], // ceiling
///     [v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0)],
///     [v(0.0, 0.0, 1.0), v(0.0, 1.0, 1.0), v(1.0, 1.0, 1.0), v(1.0, 0.0, 1.0)],
///     [v(0.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 1.0, 1.0), v(0.0, 0.0, 1.0)],
///     [v(1.0, 0.0, 0.0), v(1.0, 0.0, 1.0), v(1.0, 1.0, 1.0), v(1.0, 1.0, 0.0)],
/// ];
/// let (a, b, h) = (0.25, 0.75, 0.5); // the cube: over [a, b]² of the floor, h high, faces out
/// quads.extend([
///     [v(a, h, a), v(a, h, b), v(b, h, b), v(b, h, a)],
///     [v(a, 0.0, a), v(a, h, a), v(b, h, a), v(b, 0.0, a)],
///     [v(a, 0.0, b), v(b, 0.0, b), v(b, h, b), v(a, h, b)],
///     [v(a, 0.0, a), v(a, 0.0, b), v(a, h, b), v(a, h, a)],
///     [v(b, 0.0, a), v(b, h, a), v(b, h, b), v(b, 0.0, b)],
/// ]);
/// let patches: Vec<([DVec3; 4], usize)> = quads.iter().enumerate().map(|(k, q)| (*q, k)).collect();
/// let occ = Occluders::new(&quads)?;
/// let mut row = vec![0.0; patches.len()];
/// visible_row((&quads[0], 0), &patches, 4, &occ, &mut row)?;
/// // The floor's points in the room see a closed hemisphere: the row sums to 1 (to the rule's
/// // error); the plain mean over all 16 points would sum to the part of the rule in the room.
/// assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-3);
/// let plain: f64 = (1..patches.len())
///     .map(|j| visible_patch_to_patch((&quads[0], 0), (&quads[j], j), 4, &occ).unwrap())
///     .sum();
/// assert!(plain < 0.7);
/// // The rest of the room is buried nowhere: its rows are the plain ones.
/// visible_row((&quads[1], 1), &patches, 4, &occ, &mut row)?;
/// assert_eq!(row[7], visible_patch_to_patch((&quads[1], 1), (&quads[7], 7), 4, &occ)?);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn visible_row(
    (from, from_quad): (&[DVec3; 4], usize),
    patches: &[([DVec3; 4], usize)],
    order: usize,
    occluders: &Occluders,
    row: &mut [f64],
) -> Result<()> {
    let n = patches.len();
    let ni = quad_normal(from)?;
    let normals = patches
        .iter()
        .map(|(c, _)| quad_normal(c))
        .collect::<Result<Vec<_>>>()?;
    let receiver = quad_rule(from, order.clamp(1, 8));
    // Each occluder's shadow from each of the rule's points, for every emitter.
    let shadows: Vec<Vec<Option<Shadow>>> = receiver
        .iter()
        .map(|&(p, _)| occluders.shadows_from(p))
        .collect();
    // seen[k·n + j]: F from the rule's point k to the part of patch j it sees (front only).
    let mut seen = vec![0.0; receiver.len() * n];
    let mut candidates = Vec::new();
    for (j, ((to, to_quad), nj)) in patches.iter().zip(&normals).enumerate() {
        if *to_quad == from_quad {
            continue; // a planar quad's patches see none of one another
        }
        occluders.between((from, from_quad), (to, *to_quad), &mut candidates);
        for (k, &(p, _)) in receiver.iter().enumerate() {
            if nj.dot(p - to[0]) > 0.0 {
                seen[k * n + j] =
                    occluders.point_to_seen(p, ni, (to, *nj), &candidates, &shadows[k])?;
            }
        }
    }
    let in_room: Vec<bool> = receiver
        .iter()
        .map(|&(p, _)| !occluders.buried(p, ni, from_quad))
        .collect();
    let total: f64 = receiver.iter().map(|(_, w)| w).sum();
    let kept: f64 = receiver
        .iter()
        .zip(&in_room)
        .filter(|&(_, &keep)| keep)
        .map(|((_, w), _)| w)
        .sum();
    let all = kept == 0.0;
    let weight = if all { total } else { kept };
    row.fill(0.0);
    for (k, &(_, w)) in receiver.iter().enumerate() {
        if all || in_room[k] {
            for (r, s) in row.iter_mut().zip(&seen[k * n..(k + 1) * n]) {
                *r += w * s;
            }
        }
    }
    for r in row.iter_mut() {
        *r /= weight;
    }
    Ok(())
}
