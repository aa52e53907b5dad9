//! A planar convex quad cut into an S × S grid of patches.
//!
//! The quad's corners q₀ q₁ q₂ q₃ give the bilinear map
//! P(u, v) = q₀ (1 − u)(1 − v) + q₁ u (1 − v) + q₂ u v + q₃ (1 − u) v, u, v ∈ [0, 1], and patch
//! `first + j S + i` covers u ∈ [i/S, (i + 1)/S], v ∈ [j/S, (j + 1)/S] (the numbering of
//! [`super::RoomSpec::build`]). On a planar quad the grid's lines u = i/S and v = j/S are
//! straight (P(i/S, v) is linear in v), so the patches are convex polygons and a patch is
//! where a point is between two lines of each family: the hemicube finds each cell's patch so
//! ([`super::hemicube::Hemicube::grid_form_factors`]), scan-converting the quad once instead of
//! each patch.

use crate::error::{Error, Result};
use glam::DVec3;

/// A planar convex quad cut into S × S patches numbered from `first`.
#[derive(Debug, Clone, PartialEq)]
pub struct QuadGrid {
    corners: [DVec3; 4],
    first: usize,
    s: usize,
}

impl QuadGrid {
    /// The grid of S × S patches, numbered from `first`, of the planar convex quad `corners`
    /// (in order; a room's quads are checked so when the room is read). Errors: S = 0.
    ///
    /// ```
    /// use luz::radiosity::quad_grid::QuadGrid;
    /// use glam::DVec3;
    /// let q = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
    /// let g = QuadGrid::new(q, 10, 4)?;
    /// assert_eq!((g.patches(), g.side()), (10..26, 4));
    /// assert!(QuadGrid::new(q, 0, 0).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(corners: [DVec3; 4], first: usize, s: usize) -> Result<Self> {
        if s == 0 {
            return Err(Error::Domain {
                name: "subdivision",
                value: 0.0,
                expected: "at least 1 patch per side",
            });
        }
        Ok(Self { corners, first, s })
    }

    /// The quad's corners.
    #[must_use]
    pub fn corners(&self) -> &[DVec3; 4] {
        &self.corners
    }

    /// Patches per side, S.
    #[must_use]
    pub fn side(&self) -> usize {
        self.s
    }

    /// The patch numbers the grid covers.
    #[must_use]
    pub fn patches(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.s * self.s
    }

    /// The bilinear map P(u, v) (module docs): P(i/S, j/S) is a corner of patch
    /// `first + j S + i`.
    ///
    /// ```
    /// use luz::radiosity::quad_grid::QuadGrid;
    /// use glam::DVec3;
    /// let q = [DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 0.0), DVec3::Y];
    /// let g = QuadGrid::new(q, 0, 1)?;
    /// assert_eq!(g.point(0.5, 0.5), DVec3::new(1.0, 0.5, 0.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        let [q0, q1, q2, q3] = self.corners;
        q0 * (1.0 - u) * (1.0 - v) + q1 * u * (1.0 - v) + q2 * u * v + q3 * (1.0 - u) * v
    }
}
