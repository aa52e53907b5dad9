//! The hemicube (§6.3; Cohen and Greenberg 1985) and, for comparison, a hemisphere of
//! equal-weight cells (the Nusselt analogue).
//!
//! A unit hemicube sits on the differential area with its top face at distance 1 (z = 1,
//! x, y ∈ [−1, 1]) and four half side faces (x = ±1 or y = ±1, z ∈ [0, 1]). A face of resolution
//! N has cells of area ΔA = (2/N)². The delta form factor of a cell is cos θ_i cos θ_p ΔA/(π r²):
//!
//! - top face, cell at (x, y, 1): ΔF = ΔA / (π (x² + y² + 1)²);
//! - side face x = 1, cell at (1, y, z): ΔF = z ΔA / (π (y² + z² + 1)²) (likewise for the others).
//!
//! The chapter prints (z_p² + y_p² + 1)² for the top face and (z_p² + z_p² + 1)² for the sides;
//! see the errata. The deltas of all cells sum to 1 − O(1/N²).
//!
//! The form factor from the patch's centre to a polygon is the sum of the deltas of the cells
//! through which that polygon is the nearest one seen: each polygon is projected onto each face
//! and scan-converted with a depth buffer (an item buffer), so nearer polygons occlude farther
//! ones. The deltas are scaled to sum to exactly 1 (their midpoint sum is 1 + 0.542/N²), so a
//! closed room's form factors create no energy.
//!
//! A room's patches are quads cut into grids, so a room is scanned quad by quad
//! ([`Hemicube::grid_form_factors`]): each quad is scan-converted once, and each cell it wins
//! goes to the patch that holds the point the cell sees, found by which side of the grid's
//! lines the cell's direction is on. That is the polygons' answer (up to cells whose centres
//! lie on a line between two patches) with one polygon set up per quad instead of per patch,
//! and [`Hemicube::form_factors`], patch by patch, is kept as its check.
//!
//! **Orientation.** A polygon's front is the side its corners wind counter-clockwise from (the
//! right-hand rule, as a room file orders a quad's corners: [`faces`]). A polygon seen from
//! behind still occludes what is beyond it, but receives nothing: its cells count for no
//! polygon. A patch of the floor inside a closed block therefore sees only the backs of the
//! block's faces and gets no light, as it should; without the rule it was lit with the
//! blocks' outer radiosity.

use super::quad_grid::QuadGrid;
use crate::error::{Error, Result, unit};
use glam::DVec3;
use std::f64::consts::PI;

/// Whether the planar polygon `poly` shows its front to the point `p`: n · (p − P₀) > 0 with
/// n = (P₁ − P₀) × (P₂ − P₀), the right-hand rule of its corners (a convex polygon's corners all
/// give the same n). False for a point in its plane and for fewer than 3 corners.
///
/// ```
/// use luz::radiosity::hemicube::faces;
/// use glam::DVec3;
/// // Counter-clockwise seen from +z: the front faces up.
/// let sq = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// assert!(faces(&sq, DVec3::new(0.5, 0.5, 1.0)));
/// assert!(!faces(&sq, DVec3::new(0.5, 0.5, -1.0)));
/// ```
#[must_use]
pub fn faces(poly: &[DVec3], p: DVec3) -> bool {
    if poly.len() < 3 {
        return false;
    }
    let n = (poly[1] - poly[0]).cross(poly[2] - poly[0]);
    n.dot(p - poly[0]) > 0.0
}

/// Buffers the scan conversion reuses from polygon to polygon (no allocation per polygon).
#[derive(Default)]
struct Scratch {
    local: Vec<DVec3>,
    clipped: Vec<DVec3>,
    proj: Vec<(f64, f64)>,
    edges: Vec<Edge>,
}

/// An edge of a projected polygon, from a to b in (s, t), and the range of t it spans.
#[derive(Clone, Copy)]
struct Edge {
    a: (f64, f64),
    b: (f64, f64),
    lo: f64,
    hi: f64,
}

/// The item buffer's mark for a cell that sees nothing, or the back of a polygon (the buffer
/// holds polygon numbers as u32: 4 bytes a cell, not 8).
const NO_RECEIVER: u32 = u32::MAX;

/// The item buffer holds item numbers in 32 bits (half the memory of usize), one value kept
/// for "no receiver": `count` items must be fewer. Errors: naming `name` and its count.
fn check_item_count(name: &'static str, count: usize, expected: &'static str) -> Result<()> {
    if count >= NO_RECEIVER as usize {
        return Err(Error::Domain {
            name,
            value: count as f64,
            expected,
        });
    }
    Ok(())
}

/// ΔF of a top-face cell centred at (x, y, 1) with area ΔA: ΔA / (π (x² + y² + 1)²).
///
/// ```
/// use luz::radiosity::hemicube::top_cell_delta;
/// // The centre cell of a fine grid: ΔA/π.
/// assert!((top_cell_delta(0.0, 0.0, 1e-4) - 1e-4 / std::f64::consts::PI).abs() < 1e-18);
/// ```
pub fn top_cell_delta(x: f64, y: f64, cell_area: f64) -> f64 {
    let s = x * x + y * y + 1.0;
    cell_area / (PI * s * s)
}

/// ΔF of a side-face cell centred at (1, y, z) (height z above the patch) with area ΔA:
/// z ΔA / (π (y² + z² + 1)²).
///
/// ```
/// use luz::radiosity::hemicube::side_cell_delta;
/// assert_eq!(side_cell_delta(0.0, 0.0, 1e-4), 0.0); // at the horizon cos θ_i = 0
/// ```
pub fn side_cell_delta(y: f64, z: f64, cell_area: f64) -> f64 {
    let s = y * y + z * z + 1.0;
    z * cell_area / (PI * s * s)
}

pub(crate) fn check_resolution(n: usize) -> Result<usize> {
    if n < 2 || !n.is_multiple_of(2) || n > 4096 {
        return Err(Error::Domain {
            name: "resolution",
            value: n as f64,
            expected: "an even number of cells per face, 2 to 4096",
        });
    }
    Ok(n)
}

/// The sum of the delta form factors (the midpoint formulas above) of every cell of a hemicube
/// of resolution N (N × N on the top, N × N/2 on each side). It tends to 1 as 1 + 0.542/N²:
/// second order, from above (measured and tested). N must be even, 2 to 4096.
///
/// A [`Hemicube`] scales its deltas by 1/sum, so that its form factors in a closed room sum to
/// exactly 1; this function reports the sum before that scaling.
///
/// ```
/// use luz::radiosity::hemicube::hemicube_sum;
/// let s = hemicube_sum(128)?;
/// assert!(s > 1.0 && s - 1.0 < 4e-5); // 1 + 3.3e-5
/// # Ok::<(), luz::Error>(())
/// ```
pub fn hemicube_sum(resolution: usize) -> Result<f64> {
    Ok(Hemicube::raw_sum(check_resolution(resolution)?))
}

/// A hemicube's precomputed cell deltas.
#[derive(Debug, Clone)]
pub struct Hemicube {
    n: usize,
    /// The cell centres' coordinate −1 + (c + ½) 2/N along a row (or column), c = 0..N.
    centres: Vec<f64>,
    /// Row-major N × N deltas of the top face.
    top: Vec<f64>,
    /// Row-major (N/2 rows of height, N columns) deltas of one side face.
    side: Vec<f64>,
}

/// One face of the hemicube as a camera. Its right, up and forward axes are ±u, ±v or w of the
/// patch's frame (u, v, w), so a point's face coordinates are its frame coordinates
/// (d·u, d·v, d·w) permuted and negated, computed once per patch for all five faces: `axes[k]`
/// is the frame coordinate the face's k-th axis takes and `signs[k]` its sign. Negating a
/// dot product is exact, so these are the dot products with the face's own axes, bit for bit.
/// `side`: the range of the up coordinate it covers (the top face [−1, 1], the sides [0, 1]).
struct Face {
    axes: [usize; 3],
    signs: [f64; 3],
    side: bool,
}

impl Face {
    /// The face coordinates (right, up, forward) of a point with frame coordinates `f`.
    #[inline]
    fn local(&self, f: DVec3) -> DVec3 {
        let f = f.to_array();
        DVec3::new(
            self.signs[0] * f[self.axes[0]],
            self.signs[1] * f[self.axes[1]],
            self.signs[2] * f[self.axes[2]],
        )
    }
}

/// The top face (right u, up v, forward w) and the four sides (forward ±u or ±v, up w).
const CUBE_FACES: [Face; 5] = [
    Face {
        axes: [0, 1, 2],
        signs: [1.0, 1.0, 1.0],
        side: false,
    },
    // forward u, right v
    Face {
        axes: [1, 2, 0],
        signs: [1.0, 1.0, 1.0],
        side: true,
    },
    // forward −u, right −v
    Face {
        axes: [1, 2, 0],
        signs: [-1.0, 1.0, -1.0],
        side: true,
    },
    // forward v, right −u
    Face {
        axes: [0, 2, 1],
        signs: [-1.0, 1.0, 1.0],
        side: true,
    },
    // forward −v, right u
    Face {
        axes: [0, 2, 1],
        signs: [1.0, 1.0, -1.0],
        side: true,
    },
];

impl Hemicube {
    /// A hemicube of resolution N (even, 2 to 4096).
    ///
    /// ```
    /// use luz::radiosity::hemicube::Hemicube;
    /// assert!(Hemicube::new(32).is_ok());
    /// assert!(Hemicube::new(33).is_err());
    /// ```
    pub fn new(resolution: usize) -> Result<Self> {
        let n = check_resolution(resolution)?;
        let h = 2.0 / n as f64;
        let da = h * h;
        let c = |i: usize| -1.0 + (i as f64 + 0.5) * h;
        let mut top = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                top.push(top_cell_delta(c(i), c(j), da));
            }
        }
        let mut side = Vec::with_capacity(n * n / 2);
        for k in 0..n / 2 {
            let z = (k as f64 + 0.5) * h;
            for i in 0..n {
                side.push(side_cell_delta(c(i), z, da));
            }
        }
        // The midpoint deltas sum to 1 + 0.542/N² (see `hemicube_sum`): scale them to sum to 1,
        // so that a closed room's form factors sum to 1 and create no energy.
        let total = top.iter().sum::<f64>() + 4.0 * side.iter().sum::<f64>();
        top.iter_mut().for_each(|d| *d /= total);
        side.iter_mut().for_each(|d| *d /= total);
        let centres = (0..n).map(c).collect();
        Ok(Self {
            n,
            centres,
            top,
            side,
        })
    }

    /// The unnormalised sum of the midpoint deltas (before the scaling to 1).
    fn raw_sum(n: usize) -> f64 {
        let h = 2.0 / n as f64;
        let da = h * h;
        let c = |i: usize| -1.0 + (i as f64 + 0.5) * h;
        let mut top = 0.0;
        for j in 0..n {
            for i in 0..n {
                top += top_cell_delta(c(i), c(j), da);
            }
        }
        let mut side = 0.0;
        for k in 0..n / 2 {
            for i in 0..n {
                side += side_cell_delta(c(i), (k as f64 + 0.5) * h, da);
            }
        }
        top + 4.0 * side
    }

    /// The resolution N.
    ///
    /// ```
    /// # use luz::radiosity::hemicube::Hemicube;
    /// assert_eq!(Hemicube::new(8)?.resolution(), 8);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn resolution(&self) -> usize {
        self.n
    }

    /// The top face's N × N deltas, row-major from (−1, −1), scaled so that all the cells'
    /// sum to 1.
    ///
    /// ```
    /// # use luz::radiosity::hemicube::Hemicube;
    /// let h = Hemicube::new(8)?;
    /// let total: f64 = h.top_deltas().iter().sum::<f64>() + 4.0 * h.side_deltas().iter().sum::<f64>();
    /// assert!((total - 1.0).abs() < 1e-12);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn top_deltas(&self) -> &[f64] {
        &self.top
    }

    /// One side face's deltas (the four are alike): N/2 rows of height from the horizon up, N
    /// columns, scaled as [`Hemicube::top_deltas`].
    #[must_use]
    pub fn side_deltas(&self) -> &[f64] {
        &self.side
    }

    /// The form factors from the differential area at `center` (unit `normal`) to each of the
    /// convex planar `polygons`, with occlusion: each cell goes to the nearest polygon through
    /// it, and to none if that polygon shows its back to `center` ([`faces`]). `skip` names a
    /// polygon to ignore (the patch itself). Returns one value per polygon. Errors: a zero
    /// normal, or 2³² − 1 polygons or more (the item buffer numbers them in 32 bits).
    ///
    /// ```
    /// use luz::radiosity::hemicube::Hemicube;
    /// use glam::DVec3;
    /// // A unit square 1 above its centre, facing down to it: 0.23946 exactly (closed form).
    /// let sq = vec![DVec3::new(-0.5, -0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0),
    ///               DVec3::new(0.5, 0.5, 1.0), DVec3::new(0.5, -0.5, 1.0)];
    /// let cube = Hemicube::new(256)?;
    /// let f = cube.form_factors(DVec3::ZERO, DVec3::Z, &[sq.clone()], None)?;
    /// assert!((f[0] - 0.2394564704607735).abs() < 1e-3);
    /// // Wound the other way it shows its back: it receives nothing.
    /// let back: Vec<DVec3> = sq.into_iter().rev().collect();
    /// assert_eq!(cube.form_factors(DVec3::ZERO, DVec3::Z, &[back], None)?, vec![0.0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn form_factors(
        &self,
        center: DVec3,
        normal: DVec3,
        polygons: &[Vec<DVec3>],
        skip: Option<usize>,
    ) -> Result<Vec<f64>> {
        let w = unit("normal", normal)?;
        check_item_count("polygons", polygons.len(), "fewer than 2³² − 1 polygons")?;
        let mut result = vec![0.0; polygons.len()];
        let items = marked(polygons.iter().map(Vec::as_slice), skip, center);
        self.scan_faces(center, w, items, |face, rows, _, item| {
            let deltas = if face.side { &self.side } else { &self.top };
            // Summed run by run: a run of cells of one polygon adds into a local sum in the
            // cells' order (the same additions as one by one into the result, not waiting on
            // memory for each).
            let mut cells = item[..rows * self.n].iter().zip(deltas).peekable();
            while let Some((&id, &delta)) = cells.next() {
                if id == NO_RECEIVER {
                    continue;
                }
                let mut sum = result[id as usize] + delta;
                while let Some((_, &d)) = cells.next_if(|&(&next, _)| next == id) {
                    sum += d;
                }
                result[id as usize] = sum;
            }
        });
        Ok(result)
    }

    /// [`Hemicube::form_factors`] to every patch of the quads `grids`, scan-converting each
    /// quad once instead of each patch: a cell seen through a quad goes to the patch that holds
    /// the point it sees, the one between whose grid lines the cell's direction is.
    /// A cell whose centre is on a line is shared by the patches either side. `skip` names a
    /// quad to ignore (the patch's own). Returns one value per patch, numbered as the grids
    /// number them (patches no grid covers get 0). The same form factors as the patches'
    /// polygons give, but for cells whose centres fall on a line between two patches (the
    /// polygons give each to one of them): the sum over a quad is the same. Errors: a zero
    /// normal, 2³² − 1 grids or more.
    ///
    /// ```
    /// use luz::radiosity::{hemicube::Hemicube, quad_grid::QuadGrid};
    /// use glam::DVec3;
    /// // The unit square 1 above, facing down, cut 4 × 4: the patches share its form factor.
    /// let sq = [DVec3::new(-0.5, -0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0),
    ///           DVec3::new(0.5, 0.5, 1.0), DVec3::new(0.5, -0.5, 1.0)];
    /// let cube = Hemicube::new(128)?;
    /// let f = cube.grid_form_factors(DVec3::ZERO, DVec3::Z, &[QuadGrid::new(sq, 0, 4)?], None)?;
    /// let whole = cube.form_factors(DVec3::ZERO, DVec3::Z, &[sq.to_vec()], None)?[0];
    /// assert_eq!(f.len(), 16);
    /// assert!((f.iter().sum::<f64>() - whole).abs() < 1e-15);
    /// assert!((f[5] - f[10]).abs() < 1e-15); // the four central patches alike
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn grid_form_factors(
        &self,
        center: DVec3,
        normal: DVec3,
        grids: &[QuadGrid],
        skip: Option<usize>,
    ) -> Result<Vec<f64>> {
        let w = unit("normal", normal)?;
        check_item_count("grids", grids.len(), "fewer than 2³² − 1 quads")?;
        let patches = grids.iter().map(|g| g.patches().end).max().unwrap_or(0);
        let mut result = vec![0.0; patches];
        let (u, v) = w.any_orthonormal_pair();
        // Each quad's corners in frame coordinates (d·u, d·v, d·w), d = corner − centre.
        let frames: Vec<[DVec3; 4]> = grids
            .iter()
            .map(|g| g.corners().map(|p| frame_coords(p, center, [u, v, w])))
            .collect();
        let items = marked(grids.iter().map(|g| g.corners().as_slice()), skip, center);
        let n = self.n;
        let (h, half_n) = (2.0 / n as f64, (n / 2) as f64);
        // Per face, each quad's grid lines as seen from the centre, made on first use.
        let mut lines = GridLines::default();
        // Per quad, the patch (i, j) its last cell went to on this face.
        let mut resume: Vec<(usize, usize)> = Vec::new();
        self.scan_faces(center, w, items, |face, rows, _, item| {
            lines.clear(grids.len());
            resume.clear();
            resume.resize(grids.len(), (0, 0));
            let deltas = if face.side { &self.side } else { &self.top };
            let t_lo = if face.side { 0.0 } else { -1.0 };
            for r in 0..rows {
                let t = t_lo + (r as f64 + 0.5) * h;
                let row = r * n..(r + 1) * n;
                let (item, deltas) = (&item[row.clone()], &deltas[row]);
                // The patch (i, j) of the last cell, of quad `last`; a run of another quad's
                // cells starts where that quad's last run ended (the patch is near). Along the
                // row the cells stay in that patch while s < `s_end` (where the row crosses one
                // of the patch's four lines), so only a crossing costs line tests, and the
                // cells up to it are summed in a tight loop; the sum goes to the patch when the
                // patch changes.
                let (mut last, mut i, mut j) = (NO_RECEIVER, 0, 0);
                let (mut sum, mut patch) = (0.0, usize::MAX);
                let mut ul: &[Line] = &[];
                let mut vl: &[Line] = &[];
                let mut c = 0;
                while c < n {
                    let q = item[c];
                    if q == NO_RECEIVER {
                        c += 1;
                        continue;
                    }
                    let s = self.centres[c];
                    let g = &grids[q as usize];
                    if q != last {
                        if last != NO_RECEIVER {
                            resume[last as usize] = (i, j);
                        }
                        (ul, vl) = lines.get(q as usize, g.side(), face, &frames[q as usize]);
                        (last, (i, j)) = (q, resume[q as usize]);
                    }
                    // Which side of a line the cell's direction (s, t, 1) is on.
                    let side = |l: &Line| l.n.x * s + (l.n.y * t + l.n.z);
                    let k = g.side();
                    // Walk to the patch whose lines u = i/S and u = (i + 1)/S the cell is
                    // between; `lo_u` is its side of the first (1 at the quad's edge u = 0).
                    while i + 1 < k && side(&ul[i + 1]) >= 0.0 {
                        i += 1;
                    }
                    let mut lo_u = if i > 0 { side(&ul[i]) } else { 1.0 };
                    while lo_u < 0.0 {
                        i -= 1;
                        lo_u = if i > 0 { side(&ul[i]) } else { 1.0 };
                    }
                    while j + 1 < k && side(&vl[j + 1]) >= 0.0 {
                        j += 1;
                    }
                    let mut lo_v = if j > 0 { side(&vl[j]) } else { 1.0 };
                    while lo_v < 0.0 {
                        j -= 1;
                        lo_v = if j > 0 { side(&vl[j]) } else { 1.0 };
                    }
                    // Where the row leaves the patch: a line it must stay on the front of
                    // (l · (s, t, 1) ≥ 0) bounds s from above if l.x < 0, one it must stay
                    // behind if l.x > 0; each at its crossing with the row.
                    let mut s_end = f64::INFINITY;
                    let mut bound = |l: &Line, front: bool| {
                        if (front && l.n.x < 0.0) || (!front && l.n.x > 0.0) {
                            s_end = s_end.min(l.crossing(t));
                        }
                    };
                    if i > 0 {
                        bound(&ul[i], true);
                    }
                    if i + 1 < k {
                        bound(&ul[i + 1], false);
                    }
                    if j > 0 {
                        bound(&vl[j], true);
                    }
                    if j + 1 < k {
                        bound(&vl[j + 1], false);
                    }
                    let first = g.patches().start;
                    // A centre exactly on a line between patches: any line through a square's
                    // centre halves it, so the cell is shared (a quarter each at a corner).
                    // Given to one side, a cube's patch loses or gains a whole diagonal of its
                    // hemicube's cells (a grid line through the patch's corner of view).
                    let (on_u, on_v) = (lo_u == 0.0, lo_v == 0.0);
                    if on_u || on_v {
                        if patch != usize::MAX {
                            result[patch] += sum;
                        }
                        (patch, sum) = (usize::MAX, 0.0);
                        share_on_lines(&mut result, (first, k), (i, j), (on_u, on_v), deltas[c]);
                        c += 1;
                        continue;
                    }
                    let next = first + j * k + i;
                    if next != patch {
                        if patch != usize::MAX {
                            result[patch] += sum;
                        }
                        (patch, sum) = (next, 0.0);
                    }
                    // This cell, then the cells of the same quad short of the crossing (less a
                    // margin far below a cell's width, so that a centre on the line, whose
                    // crossing rounds either way, is tested above): the cells up to index
                    // `stop`, whose centres −1 + (c + ½) h lie below it.
                    sum += deltas[c];
                    c += 1;
                    let stop = if s_end.is_finite() {
                        let s_end = s_end - 1e-9 * (1.0 + s_end.abs());
                        // The first index whose centre is at or past it: ⌈(s + 1)/h − ½⌉.
                        let x = (s_end + 1.0) * half_n - 0.5;
                        if x <= c as f64 {
                            c
                        } else if x >= n as f64 {
                            n
                        } else {
                            let k = x as usize; // 0 < x < n: truncation is the floor
                            if (k as f64) < x { k + 1 } else { k }
                        }
                    } else {
                        n // no crossing: the run may go on to the row's end
                    };
                    let run = item[c..stop].iter().take_while(|&&x| x == q).count();
                    sum += sum_of(&deltas[c..c + run]);
                    c += run;
                }
                if patch != usize::MAX {
                    result[patch] += sum;
                }
                if last != NO_RECEIVER {
                    resume[last as usize] = (i, j);
                }
            }
        });
        Ok(result)
    }

    /// The scan of one patch's hemicube: each of `items` (a convex planar polygon and the mark
    /// it writes in the item buffer) is scan-converted onto each of the five faces with a
    /// depth buffer; after each face, `resolve(face, rows, depth, item)` reads its buffers
    /// (`rows` rows of N cells; `depth` holds 1/λ of the point λ (s, t, 1) seen, 0 for none).
    fn scan_faces<'a>(
        &self,
        center: DVec3,
        w: DVec3,
        items: impl Iterator<Item = (&'a [DVec3], u32)>,
        mut resolve: impl FnMut(&Face, usize, &[f64], &[u32]),
    ) {
        let (u, v) = w.any_orthonormal_pair();
        let n = self.n;
        let mut depth = vec![0.0; n * n];
        let mut item = vec![NO_RECEIVER; n * n];
        // Every corner's frame coordinates (d·u, d·v, d·w), d = corner − centre, once for all
        // five faces. A polygon wholly below the hemicube's base (every corner at or behind the
        // patch's plane, d·w ≤ 0) projects onto no cell of any face (rows start at t > 0):
        // skip it once.
        let mut frame: Vec<DVec3> = Vec::new();
        let mut ahead: Vec<(u32, std::ops::Range<usize>)> = Vec::new();
        for (poly, mark) in items {
            let start = frame.len();
            frame.extend(poly.iter().map(|&p| frame_coords(p, center, [u, v, w])));
            if frame[start..].iter().any(|f| f.z > 0.0) {
                ahead.push((mark, start..frame.len()));
            } else {
                frame.truncate(start);
            }
        }
        let mut scratch = Scratch::default();
        for face in &CUBE_FACES {
            let rows = if face.side { n / 2 } else { n };
            depth[..rows * n].fill(0.0);
            item[..rows * n].fill(NO_RECEIVER);
            for (mark, corners) in &ahead {
                self.rasterize(
                    face,
                    &frame[corners.clone()],
                    *mark,
                    rows,
                    &mut scratch,
                    &mut depth,
                    &mut item,
                );
            }
            resolve(face, rows, &depth[..rows * n], &item[..rows * n]);
        }
    }

    /// Scan-converts one polygon onto one face, keeping the nearest polygon per cell and
    /// writing `id` (a polygon, or [`NO_RECEIVER`] for one seen from behind) where it is.
    #[allow(clippy::too_many_arguments)]
    fn rasterize(
        &self,
        face: &Face,
        frame: &[DVec3],
        id: u32,
        rows: usize,
        scratch: &mut Scratch,
        depth: &mut [f64],
        item: &mut [u32],
    ) {
        let n = self.n;
        // Local coordinates (s·z, t·z, z) of the vertices.
        let Scratch {
            local,
            clipped,
            proj,
            edges,
        } = scratch;
        local.clear();
        local.extend(frame.iter().map(|&f| face.local(f)));
        if local.len() < 3 || local.iter().all(|p| p.z <= 0.0) {
            return; // degenerate, or wholly behind the face: clipped away below
        }
        // Wholly beyond one side of the face's frustum (s > 1, s < −1, t > 1, or t below the
        // face's lowest row): those inequalities are linear, so the clipped polygon keeps them
        // and covers no cell centre.
        let all = |f: fn(&DVec3) -> bool| local.iter().all(f);
        let below = if face.side {
            all(|p| p.y < 0.0)
        } else {
            all(|p| p.y < -p.z)
        };
        if below || all(|p| p.x > p.z) || all(|p| p.x < -p.z) || all(|p| p.y > p.z) {
            return;
        }
        // The polygon's plane in local coordinates: m·X = k.
        let m = (local[1] - local[0]).cross(local[2] - local[0]);
        let k = m.dot(local[0]);
        if m.length_squared() == 0.0 || k.abs() <= 1e-12 * m.length() * local[0].length() {
            return; // degenerate, or its plane passes through the centre (seen edge-on)
        }
        // Clip to z ≥ ε in front of the face, then project to (s, t) = (x/z, y/z).
        let scale = local
            .iter()
            .fold(0.0f64, |a, p| a.max(p.abs().max_element()));
        let eps = 1e-9 * scale.max(1e-300);
        clipped.clear();
        for (&a, &b) in local.iter().zip(local.iter().cycle().skip(1)) {
            let (ina, inb) = (a.z >= eps, b.z >= eps);
            if ina {
                clipped.push(a);
            }
            if ina != inb {
                clipped.push(a + (b - a) * ((eps - a.z) / (b.z - a.z)));
            }
        }
        if clipped.len() < 3 {
            return;
        }
        proj.clear();
        proj.extend(clipped.iter().map(|p| (p.x / p.z, p.y / p.z)));
        let h = 2.0 / n as f64;
        let t_lo = if face.side { 0.0 } else { -1.0 };
        let (pt_min, pt_max) = proj
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let row_of = |t: f64| ceil((t - t_lo) / h - 0.5);
        let r0 = row_of(pt_min).max(0.0) as usize;
        let r1 = floor((pt_max - t_lo) / h - 0.5).min(rows as f64 - 1.0);
        if r1 < 0.0 {
            return;
        }
        // The edges (a, b) and the range of t each spans, once for all rows.
        edges.clear();
        edges.extend(
            proj.iter()
                .zip(proj.iter().cycle().skip(1))
                .map(|(&a, &b)| Edge {
                    a,
                    b,
                    lo: a.1.min(b.1),
                    hi: a.1.max(b.1),
                }),
        );
        for r in r0..=(r1 as usize) {
            let t = t_lo + (r as f64 + 0.5) * h;
            // The span of s on this row (the polygon is convex).
            let (mut s_min, mut s_max) = (f64::INFINITY, f64::NEG_INFINITY);
            for &Edge { a, b, lo, hi } in edges.iter() {
                if !(lo <= t && t <= hi) {
                    continue;
                }
                if a.1 == b.1 {
                    // An edge along the row: both its ends bound the span.
                    s_min = s_min.min(a.0.min(b.0));
                    s_max = s_max.max(a.0.max(b.0));
                } else {
                    let s = a.0 + (t - a.1) / (b.1 - a.1) * (b.0 - a.0);
                    s_min = s_min.min(s);
                    s_max = s_max.max(s);
                }
            }
            if s_min > s_max {
                continue;
            }
            let c0 = ceil((s_min + 1.0) / h - 0.5).max(0.0) as usize;
            let c1 = floor((s_max + 1.0) / h - 0.5).min(n as f64 - 1.0);
            if c1 < 0.0 {
                continue;
            }
            // Along the cell's ray X = λ (s, t, 1), the plane is at λ = k / (m·(s, t, 1)). The
            // buffer keeps 1/λ = (m·(s, t, 1)) / k, linear in s along the row (no division per
            // cell): the nearest polygon has the largest, and the buffer starts at 0, so only
            // λ > 0 passes. k ≠ 0 (above); a ray parallel to the plane has 1/λ = 0.
            let c1 = c1 as usize;
            if c0 > c1 {
                continue; // no cell centre in the span
            }
            let row = r * n;
            let (a, b) = (m.x / k, (m.y * t + m.z) / k);
            let cells = depth[row + c0..=row + c1]
                .iter_mut()
                .zip(&mut item[row + c0..=row + c1])
                .zip(&self.centres[c0..=c1]);
            for ((d, it), &s) in cells {
                let inv = a * s + b;
                if inv > *d {
                    *d = inv;
                    *it = id;
                }
            }
        }
    }
}

/// What each polygon writes into the item buffer, numbered in order and without `skip`:
/// itself, or [`NO_RECEIVER`] if it shows its back to `center` (it still occludes).
fn marked<'a>(
    polygons: impl Iterator<Item = &'a [DVec3]>,
    skip: Option<usize>,
    center: DVec3,
) -> impl Iterator<Item = (&'a [DVec3], u32)> {
    polygons
        .enumerate()
        .filter(move |&(id, _)| Some(id) != skip)
        .map(move |(id, poly)| {
            let mark = if faces(poly, center) {
                id as u32
            } else {
                NO_RECEIVER
            };
            (poly, mark)
        })
}

/// A point's coordinates (d·u, d·v, d·w) in a patch's frame, d = p − centre.
#[inline]
fn frame_coords(p: DVec3, center: DVec3, [u, v, w]: [DVec3; 3]) -> DVec3 {
    let d = p - center;
    DVec3::new(d.dot(u), d.dot(v), d.dot(w))
}

/// A quad's grid lines seen from a hemicube's centre, in one face's coordinates: the line
/// u = i/S of the quad is the plane through the centre and its ends, so a cell's direction
/// (s, t, 1) is on the side u ≥ i/S when l_i · (s, t, 1) ≥ 0, l_i = P(i/S, 0) × P(i/S, 1) in
/// the face's coordinates, signed so that the corner u = 1 is on that side (likewise for v).
/// The sign holds for every point of the quad's plane in front of the face (λ > 0), which is
/// where the cells that see the quad look. Built per face on a quad's first cell.
#[derive(Default)]
struct GridLines {
    /// Per quad, where its lines start in `lines` (`usize::MAX`: not built for this face).
    at: Vec<usize>,
    /// S + 1 lines u = i/S, then S + 1 lines v = j/S, per quad built.
    lines: Vec<Line>,
}

/// A grid line seen from the centre: `n` · (s, t, 1) ≥ 0 on its far side, and where a row t
/// crosses it, s = −(n_y t + n_z) / n_x = `slope` t + `offset` (divided once, not per row;
/// infinite or NaN when n_x = 0, which no caller reads).
#[derive(Clone, Copy)]
struct Line {
    n: DVec3,
    slope: f64,
    offset: f64,
}

impl Line {
    fn new(n: DVec3) -> Self {
        Self {
            n,
            slope: -n.y / n.x,
            offset: -n.z / n.x,
        }
    }

    #[inline]
    fn crossing(&self, t: f64) -> f64 {
        self.slope * t + self.offset
    }
}

impl GridLines {
    fn clear(&mut self, quads: usize) {
        self.at.clear();
        self.at.resize(quads, usize::MAX);
        self.lines.clear();
    }

    /// Quad q's lines u = i/S and v = j/S (i, j = 0..=S), `frame` its corners' frame
    /// coordinates.
    fn get(&mut self, q: usize, s: usize, face: &Face, frame: &[DVec3; 4]) -> (&[Line], &[Line]) {
        if self.at[q] == usize::MAX {
            self.at[q] = self.lines.len();
            let [l0, l1, l2, l3] = frame.map(|f| face.local(f));
            let mut add = |a0: DVec3, a1: DVec3, b0: DVec3, b1: DVec3, far: DVec3| {
                for i in 0..=s {
                    let x = i as f64 / s as f64;
                    let n = (a0 + (a1 - a0) * x).cross(b0 + (b1 - b0) * x);
                    self.lines
                        .push(Line::new(if n.dot(far) < 0.0 { -n } else { n }));
                }
            };
            // u = x runs from P(x, 0) to P(x, 1); v = x from P(0, x) to P(1, x).
            add(l0, l1, l3, l2, l1);
            add(l0, l3, l1, l2, l3);
        }
        let k = self.at[q];
        let (u, v) = self.lines[k..k + 2 * (s + 1)].split_at(s + 1);
        (u, v)
    }
}

/// Shares a cell whose centre lies on a grid line (`on.0`: the line u = i/S, `on.1`: v = j/S)
/// between the patches on either side: half each, a quarter each at a corner. Out of the scan's
/// loop: it is rare except in symmetric rooms.
#[cold]
#[inline(never)]
fn share_on_lines(
    result: &mut [f64],
    (first, k): (usize, usize),
    (i, j): (usize, usize),
    on: (bool, bool),
    delta: f64,
) {
    let us: &[usize] = if on.0 { &[i - 1, i] } else { &[i] };
    let vs: &[usize] = if on.1 { &[j - 1, j] } else { &[j] };
    let share = delta / (us.len() * vs.len()) as f64;
    for &jj in vs {
        for &ii in us {
            result[first + jj * k + ii] += share;
        }
    }
}

/// Σ xᵢ in four running sums (independent additions the processor overlaps; a run of one
/// patch's cells can be hundreds long at a high resolution).
fn sum_of(xs: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let chunks = xs.chunks_exact(4);
    let tail: f64 = chunks.remainder().iter().sum();
    for x in chunks {
        for k in 0..4 {
            acc[k] += x[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `x.ceil()`, up to the sign of a zero, without the library call the baseline x86-64 target
/// makes for it (SSE2 has no rounding instruction): a whole number below 2⁶³ in size converts
/// to i64 and back exactly, and every f64 beyond is whole already (NaN and ±∞ pass through).
#[inline(always)]
fn ceil(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 9.2e18 {
        return x;
    }
    let t = x as i64 as f64;
    if t < x { t + 1.0 } else { t }
}

/// `x.floor()`, likewise.
#[inline(always)]
fn floor(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 9.2e18 {
        return x;
    }
    let t = x as i64 as f64;
    if t > x { t - 1.0 } else { t }
}

/// The form factors from a differential area to each polygon by a hemisphere of N × N cells of
/// equal delta form factor 1/N² (the Nusselt analogue: cell (i, j) is the direction with
/// sin²θ = (i + ½)/N, φ = 2π (j + ½)/N), each cast as a ray to the nearest polygon, which
/// receives it if it shows its front to the area ([`faces`]: the hemicube's rule). It needs no
/// cell weights and its sum is exactly 1, but it samples by rays, so it costs N² ray tests per
/// polygon; here for comparison with the hemicube. Errors: a zero normal, N = 0.
///
/// ```
/// use luz::radiosity::hemicube::hemisphere_form_factors;
/// use glam::DVec3;
/// let sq = vec![DVec3::new(-0.5, -0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0),
///               DVec3::new(0.5, 0.5, 1.0), DVec3::new(0.5, -0.5, 1.0)];
/// let f = hemisphere_form_factors(DVec3::ZERO, DVec3::Z, &[sq], None, 200)?;
/// assert!((f[0] - 0.2394564704607735).abs() < 5e-3);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn hemisphere_form_factors(
    center: DVec3,
    normal: DVec3,
    polygons: &[Vec<DVec3>],
    skip: Option<usize>,
    resolution: usize,
) -> Result<Vec<f64>> {
    let w = unit("normal", normal)?;
    if resolution == 0 {
        return Err(Error::Domain {
            name: "resolution",
            value: 0.0,
            expected: "at least 1 cell per side",
        });
    }
    let (u, v) = w.any_orthonormal_pair();
    let n = resolution;
    let weight = 1.0 / (n * n) as f64;
    let mut result = vec![0.0; polygons.len()];
    for i in 0..n {
        let sin2 = (i as f64 + 0.5) / n as f64;
        let (sin_t, cos_t) = (sin2.sqrt(), (1.0 - sin2).sqrt());
        for j in 0..n {
            let phi = 2.0 * PI * (j as f64 + 0.5) / n as f64;
            let dir = u * (sin_t * phi.cos()) + v * (sin_t * phi.sin()) + w * cos_t;
            let Ok(ray) = crate::intersect::Ray::new(center, dir) else {
                continue;
            };
            let mut best = (f64::INFINITY, usize::MAX);
            for (id, poly) in polygons.iter().enumerate() {
                if Some(id) == skip || poly.len() < 3 {
                    continue;
                }
                for k in 1..poly.len() - 1 {
                    let hit = crate::intersect::triangle::watertight(
                        &ray,
                        poly[0],
                        poly[k],
                        poly[k + 1],
                        0.0,
                    );
                    if let Some(h) = hit.filter(|h| h.t < best.0) {
                        best = (h.t, id);
                    }
                }
            }
            if best.1 != usize::MAX && faces(&polygons[best.1], center) {
                result[best.1] += weight;
            }
        }
    }
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::{ceil, floor};

    /// The fast roundings are the library's on whole numbers, halves, values next to whole
    /// numbers, the ends of the exact range and beyond, and non-finite values.
    #[test]
    fn the_fast_roundings_are_the_librarys() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.5,
            -2.5,
            1e15 + 0.5,
            -1e15 - 0.5,
        ];
        for k in [
            -1e18f64, -3.0, -1.0, 0.0, 1.0, 7.0, 4.5e15, 1e18, 9.2e18, 1e300,
        ] {
            xs.extend([
                k,
                f64::from_bits(k.to_bits() + 1),
                f64::from_bits(k.to_bits().max(1) - 1),
            ]);
        }
        xs.extend([
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN_POSITIVE,
        ]);
        for x in xs {
            assert_eq!(ceil(x), x.ceil(), "ceil({x:e})");
            assert_eq!(floor(x), x.floor(), "floor({x:e})");
        }
        assert!(ceil(f64::NAN).is_nan() && floor(f64::NAN).is_nan());
    }
}
