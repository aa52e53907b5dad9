//! Axis-aligned bounding boxes and a bounding-volume hierarchy over them, built by the surface
//! area heuristic on 12 bins (Wald 2007; pbrt-v4's `BVHAggregate`), so that a ray tests
//! O(log N) objects instead of N. The hierarchy knows only boxes and indices: the caller's
//! closure tests the objects in the leaves the ray reaches, nearest boxes first.

use super::Ray;
use glam::DVec3;

/// An axis-aligned box [lo, hi].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// The low corner.
    pub lo: DVec3,
    /// The high corner.
    pub hi: DVec3,
}

impl Aabb {
    /// The empty box (contains nothing; the identity of [`Aabb::union`]).
    pub const EMPTY: Aabb = Aabb {
        lo: DVec3::splat(f64::INFINITY),
        hi: DVec3::splat(f64::NEG_INFINITY),
    };

    /// The smallest box holding both.
    #[must_use]
    pub fn union(self, o: Aabb) -> Aabb {
        Aabb {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// Its centre.
    #[must_use]
    pub fn centre(&self) -> DVec3 {
        0.5 * (self.lo + self.hi)
    }

    /// Half its surface area (the SAH's weight; 0 for the empty box).
    #[must_use]
    pub fn half_area(&self) -> f64 {
        let d = (self.hi - self.lo).max(DVec3::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }

    /// The entry parameter of the ray into the box within (t_min, t_max), by the slab method
    /// with the ray's precomputed reciprocal direction (an infinite component for an axis the
    /// ray runs along: IEEE arithmetic makes the slab test right there, and a NaN from 0 · ∞ is
    /// discarded by `max`/`min`), or `None` when it misses.
    ///
    /// ```
    /// use luz::intersect::bvh::Aabb;
    /// use glam::DVec3;
    /// let b = Aabb { lo: DVec3::splat(-1.0), hi: DVec3::splat(1.0) };
    /// let (o, d) = (DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
    /// assert_eq!(b.entry(o, d.recip(), 0.0, f64::INFINITY), Some(4.0));
    /// assert_eq!(b.entry(o, d.recip(), 0.0, 3.0), None);
    /// ```
    #[must_use]
    #[inline]
    pub fn entry(&self, origin: DVec3, inv_dir: DVec3, t_min: f64, t_max: f64) -> Option<f64> {
        let t0 = (self.lo - origin) * inv_dir;
        let t1 = (self.hi - origin) * inv_dir;
        let (near, far) = (t0.min(t1), t0.max(t1));
        let enter = near.max_element().max(t_min);
        let exit = far.min_element().min(t_max);
        (enter <= exit).then_some(enter)
    }
}

/// A node: a box and either two children (by index) or a run of primitives.
#[derive(Debug, Clone, Copy)]
struct Node {
    bounds: Aabb,
    /// Leaf: first primitive in `order`; interior: the second child (the first follows).
    offset: u32,
    /// Primitives in the leaf (0 for an interior node).
    count: u16,
    /// The split axis of an interior node (which child is nearer along the ray).
    axis: u8,
}

/// A bounding-volume hierarchy over a set of boxes.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Primitive indices, leaf by leaf.
    order: Vec<u32>,
}

const BINS: usize = 12;
const LEAF: usize = 2;
/// Below this depth splits are by SAH; from it on, at the median (each halves its run), so no
/// tree is deeper than SAH_DEPTH + 32 for up to 2³² objects and the traversal stacks
/// ([`STACK`] entries) never fill.
const SAH_DEPTH: usize = 32;
/// Traversal stack size: a nearest-first walk holds at most depth + 1 nodes.
const STACK: usize = SAH_DEPTH + 34;

impl Bvh {
    /// The hierarchy over `boxes` (indices 0..boxes.len()). Boxes must be finite.
    ///
    /// ```
    /// use luz::intersect::{bvh::{Aabb, Bvh}, Ray};
    /// use glam::DVec3;
    /// let boxes: Vec<Aabb> = (0..100).map(|i| {
    ///     let c = DVec3::new(i as f64 * 3.0, 0.0, 0.0);
    ///     Aabb { lo: c - 1.0, hi: c + 1.0 }
    /// }).collect();
    /// let bvh = Bvh::build(&boxes);
    /// let ray = Ray::new(DVec3::new(150.0, 0.0, -10.0), DVec3::Z)?;
    /// // The ray passes through box 50 only (x = 150): it is the only one tested.
    /// let mut tested = vec![];
    /// bvh.nearest(&ray, f64::INFINITY, |k, _| { tested.push(k); None });
    /// assert_eq!(tested, vec![50]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn build(boxes: &[Aabb]) -> Bvh {
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * boxes.len().max(1));
        if !boxes.is_empty() {
            build(boxes, &mut order, 0, boxes.len(), 0, &mut nodes);
        }
        Bvh { nodes, order }
    }

    /// The nearest hit: `test(k, t_max)` gives primitive k's nearest t below t_max, if any; the
    /// boxes are visited nearest first and skipped once they start beyond the best t. Returns
    /// (t, k) of the nearest.
    pub fn nearest(
        &self,
        ray: &Ray,
        t_max: f64,
        mut test: impl FnMut(usize, f64) -> Option<f64>,
    ) -> Option<(f64, usize)> {
        if self.nodes.is_empty() {
            return None;
        }
        let inv = ray.direction.recip();
        let negative = [inv.x < 0.0, inv.y < 0.0, inv.z < 0.0];
        let mut best: Option<(f64, usize)> = None;
        let mut limit = t_max;
        let mut stack = [0u32; STACK];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if node.bounds.entry(ray.origin, inv, 0.0, limit).is_none() {
                continue;
            }
            if node.count > 0 {
                let start = node.offset as usize;
                for &k in &self.order[start..start + node.count as usize] {
                    if let Some(t) = test(k as usize, limit)
                        && t < limit
                    {
                        limit = t;
                        best = Some((t, k as usize));
                    }
                }
            } else {
                // Visit the nearer child first: push the farther one below it.
                let (first, second) = (stack[top] + 1, node.offset);
                let (near, far) = if negative[node.axis as usize] {
                    (second, first)
                } else {
                    (first, second)
                };
                stack[top] = far;
                stack[top + 1] = near;
                top += 2;
            }
        }
        best
    }

    /// Calls `each(k)` for every primitive whose box the ray enters within (0, t_max), in no
    /// particular order; `each` returns `false` to stop early.
    pub fn for_each_along(&self, ray: &Ray, t_max: f64, mut each: impl FnMut(usize) -> bool) {
        if self.nodes.is_empty() {
            return;
        }
        let inv = ray.direction.recip();
        let mut stack = [0u32; STACK];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let index = stack[top];
            let node = &self.nodes[index as usize];
            if node.bounds.entry(ray.origin, inv, 0.0, t_max).is_none() {
                continue;
            }
            if node.count > 0 {
                let start = node.offset as usize;
                for &k in &self.order[start..start + node.count as usize] {
                    if !each(k as usize) {
                        return;
                    }
                }
            } else {
                stack[top] = node.offset;
                stack[top + 1] = index + 1;
                top += 2;
            }
        }
    }

    /// The number of nodes (for the study of its cost).
    #[must_use]
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// The number of levels, root included (0 when empty): at most 64 by construction.
    ///
    /// ```
    /// use luz::intersect::bvh::{Aabb, Bvh};
    /// use glam::DVec3;
    /// let boxes = vec![Aabb { lo: DVec3::ZERO, hi: DVec3::ONE }; 3];
    /// assert!((1..=3).contains(&Bvh::build(&boxes).depth()));
    /// ```
    #[must_use]
    pub fn depth(&self) -> usize {
        let mut deepest = 0;
        let mut stack = vec![(0usize, 1usize)];
        while let Some((i, d)) = stack.pop().filter(|_| !self.nodes.is_empty()) {
            deepest = deepest.max(d);
            let node = &self.nodes[i];
            if node.count == 0 {
                stack.push((i + 1, d + 1));
                stack.push((node.offset as usize, d + 1));
            }
        }
        deepest
    }
}

/// Builds the subtree over order[start..end], appending its nodes depth first (a node's first
/// child right after it); returns nothing, the root being at the node index it starts at.
/// `depth` is the subtree's root depth.
fn build(
    boxes: &[Aabb],
    order: &mut [u32],
    start: usize,
    end: usize,
    depth: usize,
    nodes: &mut Vec<Node>,
) {
    let me = nodes.len();
    let bounds = order[start..end]
        .iter()
        .fold(Aabb::EMPTY, |b, &k| b.union(boxes[k as usize]));
    nodes.push(Node {
        bounds,
        offset: start as u32,
        count: (end - start) as u16,
        axis: 0,
    });
    let n = end - start;
    if n <= LEAF {
        return;
    }
    let centroids = order[start..end].iter().fold(Aabb::EMPTY, |b, &k| {
        let c = boxes[k as usize].centre();
        b.union(Aabb { lo: c, hi: c })
    });
    let extent = centroids.hi - centroids.lo;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let span = extent[axis];
    let mid = if span <= 0.0 {
        // Every centroid at one point: split the run in two.
        start + n / 2
    } else if depth >= SAH_DEPTH {
        // Deep enough: the median along the axis, which bounds the depth.
        order[start..end].select_nth_unstable_by(n / 2, |&a, &b| {
            let (ca, cb) = (
                boxes[a as usize].centre()[axis],
                boxes[b as usize].centre()[axis],
            );
            ca.total_cmp(&cb)
        });
        start + n / 2
    } else {
        // Binned SAH: the cost of each of the 11 planes between 12 bins.
        let bin = |k: u32| {
            let c = boxes[k as usize].centre()[axis];
            (((c - centroids.lo[axis]) / span * BINS as f64) as usize).min(BINS - 1)
        };
        let mut counts = [0usize; BINS];
        let mut bin_boxes = [Aabb::EMPTY; BINS];
        for &k in &order[start..end] {
            let b = bin(k);
            counts[b] += 1;
            bin_boxes[b] = bin_boxes[b].union(boxes[k as usize]);
        }
        let mut best = (f64::INFINITY, 1);
        for split in 1..BINS {
            let (left, nl) = (0..split).fold((Aabb::EMPTY, 0), |(b, c), i| {
                (b.union(bin_boxes[i]), c + counts[i])
            });
            let (right, nr) = (split..BINS).fold((Aabb::EMPTY, 0), |(b, c), i| {
                (b.union(bin_boxes[i]), c + counts[i])
            });
            if nl == 0 || nr == 0 {
                continue;
            }
            let cost = left.half_area() * nl as f64 + right.half_area() * nr as f64;
            if cost < best.0 {
                best = (cost, split);
            }
        }
        let leaf_cost = bounds.half_area() * n as f64;
        if !best.0.is_finite() || (n <= 4 && best.0 >= leaf_cost) {
            return; // a leaf is cheaper than any split
        }
        let run = &mut order[start..end];
        let mut i = 0;
        for j in 0..run.len() {
            if bin(run[j]) < best.1 {
                run.swap(i, j);
                i += 1;
            }
        }
        start + i
    };
    let mid = if mid == start || mid == end {
        start + n / 2
    } else {
        mid
    };
    nodes[me].count = 0;
    nodes[me].axis = axis as u8;
    build(boxes, order, start, mid, depth + 1, nodes);
    nodes[me].offset = nodes.len() as u32;
    build(boxes, order, mid, end, depth + 1, nodes);
}
