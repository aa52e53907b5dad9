//! Coplanar quads of one material shaded as one surface, so the Gouraud display (§6.6) has no
//! seams where they meet.
//!
//! A room file may cut one flat surface into several quads (the Cornell box's ceiling is four
//! strips around the light). Each quad is subdivided on its own, so along the line where two
//! of them meet their patch corners need not line up: a corner of one quad may lie inside an
//! edge of the other's patch (a *T-junction*). Shaded quad by quad, the two sides of the line
//! get different colours (each side averages only its own patches) and the line shows.
//!
//! Quads are one *surface* when their planes agree (unit normals within 10⁻¹², offsets within
//! 10⁻⁹ of the room's size) and their reflectance and emission are equal: a lamp set into a
//! ceiling keeps its edge. On a surface,
//! - a vertex's radiosity is the mean over every patch of the surface that touches it, as a
//!   corner or anywhere on an edge, whichever quad the patch belongs to, so coincident
//!   vertices of two quads get the same value;
//! - a patch with other quads' vertices inside its edges is drawn as the polygon through all
//!   of them (a fan of triangles from its centre), so along the shared line both sides
//!   interpolate between the same points with the same values: the colour is continuous.
//!
//! Where no quads share a surface, nothing changes.

use super::Room;
use glam::DVec3;
use std::collections::HashMap;

/// What the display needs to shade a room's surfaces across their quads.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Smoothing {
    /// For each vertex of the room, the patches of *other* quads of its surface that touch it.
    pub touching: Vec<Vec<usize>>,
    /// For each patch with other quads' vertices inside its edges, its outline: its corners and
    /// those vertices, in order around it (vertex indices). `None` for a plain quad.
    pub outline: Vec<Option<Vec<usize>>>,
}

/// An edge of a patch on its quad's boundary: the patch, the edge's place in the patch's
/// outline (corner k to corner k + 1), and its end vertices.
#[derive(Debug, Clone, Copy)]
struct BoundaryEdge {
    patch: usize,
    k: usize,
    a: usize,
    b: usize,
}

impl Smoothing {
    /// The smoothing of `room`'s surfaces.
    pub fn of(room: &Room) -> Self {
        let n = room.vertices.len();
        let mut touching = vec![Vec::new(); n];
        let mut outline = vec![None; room.patches.len()];
        let tol = 1e-9 * room.extent().max(1e-300);
        let surfaces = surfaces(room, tol);
        let edges = boundary_edges(room);
        let quads = surfaces.len();
        // Each quad's boundary vertices.
        let mut rim: Vec<Vec<usize>> = vec![Vec::new(); quads];
        for (q, es) in edges.iter().enumerate() {
            let mut vs: Vec<usize> = es.iter().flat_map(|e| [e.a, e.b]).collect();
            vs.sort_unstable();
            vs.dedup();
            rim[q] = vs;
        }
        // Each quad's bounding box, widened by the tolerance: quads whose boxes do not meet
        // share no vertex (a floor of many tiles compares each tile with its neighbours only).
        let boxes: Vec<(DVec3, DVec3)> = rim
            .iter()
            .map(|vs| {
                vs.iter().fold(
                    (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                    |(lo, hi), &v| (lo.min(room.vertices[v]), hi.max(room.vertices[v])),
                )
            })
            .map(|(lo, hi)| (lo - DVec3::splat(tol), hi + DVec3::splat(tol)))
            .collect();
        let meet = |a: usize, b: usize| {
            boxes[a].0.cmple(boxes[b].1).all() && boxes[b].0.cmple(boxes[a].1).all()
        };
        // Points inside each patch's edges: (k, s along the edge, vertex).
        let mut inside: HashMap<usize, Vec<(usize, f64, usize)>> = HashMap::new();
        for qa in 0..quads {
            for qb in 0..quads {
                if qa == qb || surfaces[qa] != surfaces[qb] || !meet(qa, qb) {
                    continue;
                }
                for &w in &rim[qa] {
                    let p = room.vertices[w];
                    for e in &edges[qb] {
                        let (a, b) = (room.vertices[e.a], room.vertices[e.b]);
                        let ab = b - a;
                        let len2 = ab.length_squared();
                        let s = (p - a).dot(ab) / len2;
                        if !(-1e-9..=1.0 + 1e-9).contains(&s) || (a + ab * s - p).length() > tol {
                            continue;
                        }
                        touching[w].push(e.patch);
                        let at_end = tol / len2.sqrt();
                        if s > at_end && s < 1.0 - at_end {
                            inside.entry(e.patch).or_default().push((e.k, s, w));
                        }
                    }
                }
            }
        }
        for t in &mut touching {
            t.sort_unstable();
            t.dedup();
        }
        for (patch, mut points) in inside {
            points.sort_by(|x, y| x.0.cmp(&y.0).then(x.1.total_cmp(&y.1)));
            // Vertices of two other quads at one place: keep one (their values are equal).
            points.dedup_by(|x, y| {
                x.0 == y.0 && room.vertices[x.2].distance(room.vertices[y.2]) <= tol
            });
            let corners = room.patches[patch].vertices;
            let mut ring = Vec::with_capacity(4 + points.len());
            for (k, &c) in corners.iter().enumerate() {
                ring.push(c);
                ring.extend(points.iter().filter(|x| x.0 == k).map(|x| x.2));
            }
            outline[patch] = Some(ring);
        }
        Self { touching, outline }
    }
}

/// The surface each quad belongs to: the index of the first quad of its surface.
fn surfaces(room: &Room, tol: f64) -> Vec<usize> {
    // Each quad's first patch gives its plane and material.
    let first: Vec<usize> = room
        .quad_grids()
        .into_iter()
        .map(|(start, _)| start)
        .collect();
    let same = |i: usize, j: usize| {
        let (p, q) = (&room.patches[i], &room.patches[j]);
        p.normal.dot(q.normal) > 1.0 - 1e-12
            && p.normal.dot(q.corners[0] - p.corners[0]).abs() <= tol
            && p.reflectance == q.reflectance
            && p.emission == q.emission
    };
    (0..first.len())
        .map(|q| (0..q).find(|&r| same(first[r], first[q])).unwrap_or(q))
        .collect()
}

/// Each quad's patch edges on its boundary: in its s × s grid (row by row, corners wound
/// 0 → 1 along a row), edge 0 of the first row, edge 1 of the last column, edge 2 of the last
/// row and edge 3 of the first column.
fn boundary_edges(room: &Room) -> Vec<Vec<BoundaryEdge>> {
    room.quad_grids()
        .into_iter()
        .map(|(start, s)| {
            let mut edges = Vec::with_capacity(4 * s);
            for j in 0..s {
                for i in 0..s {
                    let patch = start + j * s + i;
                    let v = room.patches[patch].vertices;
                    for (k, on_rim) in [j == 0, i + 1 == s, j + 1 == s, i == 0]
                        .into_iter()
                        .enumerate()
                    {
                        if on_rim {
                            let (a, b) = (v[k], v[(k + 1) % 4]);
                            edges.push(BoundaryEdge { patch, k, a, b });
                        }
                    }
                }
            }
            edges
        })
        .collect()
}
