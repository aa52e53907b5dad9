//! Adaptive subdivision where neighbouring patches differ (§6.3; Cohen and Wallace,
//! *Radiosity and Realistic Image Synthesis*, ch. 8): a first solution at the room's own
//! subdivision shows where a quad's radiosity changes fastest, and those quads are cut finer.
//!
//! A patch's constant radiosity smears what happens inside it. What that costs the rest of the
//! room is the flux the patch misplaces, about the jump in B to its neighbour times its area,
//! so each quad is scored by its largest jump between neighbouring patches (the largest over
//! the three channels) times its patches' area. The quad with the highest score has its
//! subdivision doubled, and its predicted score quartered (the patches' area quarters; at a
//! discontinuity — a shadow's edge, a block standing on the floor — the jump does not shrink),
//! until the next doubling would pass the budget of patches or 64 per side. Jumps across quads
//! are creases or the edges of lamps, which no subdivision removes, and do not count; a quad
//! of one patch has no neighbours within it and is never refined.
//!
//! On the Cornell box cut 4 × 4 (304 patches, exact form factors), a budget of 700 cuts the
//! floor into 16 × 16 patches and the three walls into 8 × 8: every room surface within 0.7 %
//! of the path tracer and the blocks' sides within 5.9 %, against 2.4 % and 31 % before, in less
//! time than a uniform subdivision of 8 (0.6 % and 16 %, 1,216 patches). The shipped Cornell box
//! is cut by hand from this analysis (the book's "The Cornell box as shipped").

use super::Room;

impl Room {
    /// Each quad's subdivision: its patches form an s × s grid.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let room = RoomSpec::from_json(r#"{ "subdivision": 3, "quads": [
    ///   { "corners": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "reflectance": 0.5, "subdivision": 2 },
    ///   { "corners": [[0,0,1],[0,2,1],[2,2,1],[2,0,1]], "reflectance": 0.5 } ] }"#)?.build()?;
    /// assert_eq!(room.quad_subdivisions(), vec![2, 3]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn quad_subdivisions(&self) -> Vec<usize> {
        self.quad_grids().into_iter().map(|(_, s)| s).collect()
    }

    /// Per quad, the largest jump in radiosity between two neighbouring patches of its grid
    /// (the largest over the channels) times its patches' mean area: the flux its coarse
    /// patches misplace, in the units of B × area. 0 for a quad of one patch.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let room = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [
    ///   { "corners": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "reflectance": 0.5 } ] }"#)?.build()?;
    /// // Patches of area 1 with B = 1, 2 (right of it), 4 (above the first), 3.
    /// let b = [[1.0; 3], [2.0; 3], [4.0; 3], [3.0; 3]];
    /// assert_eq!(room.flux_jumps(&b), vec![3.0]); // 4 − 1, times area 1
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn flux_jumps(&self, radiosity: &[[f64; 3]]) -> Vec<f64> {
        self.quad_grids()
            .into_iter()
            .map(|(start, s)| {
                let b = |i: usize, j: usize| radiosity[start + j * s + i];
                let jump = |x: [f64; 3], y: [f64; 3]| {
                    (0..3).map(|c| (x[c] - y[c]).abs()).fold(0.0, f64::max)
                };
                let mut largest = 0.0f64;
                for j in 0..s {
                    for i in 0..s {
                        if i + 1 < s {
                            largest = largest.max(jump(b(i, j), b(i + 1, j)));
                        }
                        if j + 1 < s {
                            largest = largest.max(jump(b(i, j), b(i, j + 1)));
                        }
                    }
                }
                let area: f64 = self.patches[start..start + s * s]
                    .iter()
                    .map(|p| p.area)
                    .sum();
                largest * area / (s * s) as f64
            })
            .collect()
    }

    /// The subdivision of each quad after adaptive refinement from the solution `radiosity`
    /// (one B per patch): the quad of highest [`Room::flux_jumps`] score doubled, its score
    /// quartered, again; a quad whose doubling would take the room past `budget` patches, or
    /// past 64 per side, is left as it is and the next is tried. The current subdivisions if no
    /// doubling fits.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let room = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [
    ///   { "corners": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "reflectance": 0.5 },
    ///   { "corners": [[0,0,1],[0,2,1],[2,2,1],[2,0,1]], "reflectance": 0.5 } ] }"#)?.build()?;
    /// // The first quad varies, the second is even: only the first is cut finer.
    /// let b = [[1.0; 3], [2.0; 3], [4.0; 3], [3.0; 3], [1.0; 3], [1.0; 3], [1.0; 3], [1.0; 3]];
    /// assert_eq!(room.adaptive_subdivisions(&b, 8), vec![2, 2]); // 16 + 4 would pass 8
    /// assert_eq!(room.adaptive_subdivisions(&b, 20), vec![4, 2]);
    /// assert_eq!(room.adaptive_subdivisions(&b, 100), vec![8, 2]); // 64 + 4; the next, 256
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn adaptive_subdivisions(&self, radiosity: &[[f64; 3]], budget: usize) -> Vec<usize> {
        let mut score = self.flux_jumps(radiosity);
        let mut subs = self.quad_subdivisions();
        let mut total = self.patches.len();
        // The quads still to consider: varying, below 64 per side, and not yet too large to
        // double within the budget.
        let mut open: Vec<bool> = (0..subs.len())
            .map(|q| score[q] > 0.0 && subs[q] < 64)
            .collect();
        while let Some(q) = (0..subs.len())
            .filter(|&q| open[q])
            .max_by(|&a, &b| score[a].total_cmp(&score[b]).then(b.cmp(&a)))
        {
            let s = subs[q];
            if total + 3 * s * s > budget {
                open[q] = false; // a smaller quad may still fit
                continue;
            }
            subs[q] = 2 * s;
            score[q] /= 4.0;
            total += 3 * s * s;
            open[q] = subs[q] < 64;
        }
        subs
    }
}

impl super::RoomSpec {
    /// The same room with quad q cut into `subdivisions[q]` × `subdivisions[q]` patches (as
    /// [`Room::adaptive_subdivisions`] gives them). Errors: not one subdivision per quad.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [
    ///   { "corners": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "reflectance": 0.5 } ] }"#)?;
    /// assert_eq!(spec.subdivided(&[4])?.build()?.patches.len(), 16);
    /// assert!(spec.subdivided(&[4, 4]).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn subdivided(&self, subdivisions: &[usize]) -> crate::error::Result<Self> {
        if subdivisions.len() != self.quads.len() {
            return Err(crate::error::Error::Domain {
                name: "subdivisions",
                value: subdivisions.len() as f64,
                expected: "one subdivision per quad of the room",
            });
        }
        let mut spec = self.clone();
        for (q, &s) in spec.quads.iter_mut().zip(subdivisions) {
            q.subdivision = Some(s);
        }
        Ok(spec)
    }

    /// The same room with every quad cut into `subdivision` × `subdivision` patches: the room's
    /// subdivision set and each quad's own cleared (what `--subdivision` does). The shipped
    /// Cornell box cuts its floor finer than its blocks; at 4 everywhere it is the 304-patch
    /// room of the book's comparisons. The subdivision is checked by [`RoomSpec::build`].
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [ { "subdivision": 8,
    ///   "corners": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "reflectance": 0.5 } ] }"#)?;
    /// assert_eq!(spec.build()?.patches.len(), 64);
    /// assert_eq!(spec.uniform(3).build()?.patches.len(), 9);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn uniform(&self, subdivision: usize) -> Self {
        let mut spec = self.clone();
        spec.subdivision = subdivision;
        for q in &mut spec.quads {
            q.subdivision = None;
        }
        spec
    }
}
