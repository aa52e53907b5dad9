//! Radiosity (§6.3 end, §6.4): rooms of quadrilateral patches, their form factors, the solution
//! of Eq. 6.5, vertex radiosities, and a Gouraud-shaded display.
//!
//! - [`form_factor`]: closed forms, the exact contour integral, quadrature.
//! - [`hemicube`]: the hemicube's cell deltas and its form factors with occlusion; the hemisphere.
//! - [`quad_grid`]: a quad cut into an S × S grid of patches, its bilinear map.
//! - [`form_factor_matrix`]: the n × n matrix.
//! - [`solve`]: Jacobi, Gauss–Seidel and progressive refinement.
//! - [`visibility`]: the quads that can hide patches, and exact form factors with occlusion.
//! - This module: a [`RoomSpec`] (what a room file says) built into a [`Room`] of patches.
//!
//! A room file (JSON, validated on load; every problem is reported with the quad it is in):
//!
//! ```json
//! { "name": "unit cube", "subdivision": 4,
//!   "quads": [ { "name": "floor", "corners": [[0,0,0],[0,0,1],[1,0,1],[1,0,0]],
//!                "reflectance": 0.5, "emission": 0 } ],
//!   "camera": { "position": [0.5,0.5,-1], "look_at": [0.5,0.5,0.5], "up": [0,1,0],
//!               "vfov": 60, "width": 256, "height": 256 } }
//! ```
//!
//! The corners of a quad are given in order; their right-hand rule, (c − a) × (d − b), is the
//! normal, which must point to the side that emits and reflects (into the room). A reflectance
//! or emission is one number (grey) or three (RGB). Each quad is cut into `subdivision` ×
//! `subdivision` patches (a quad may set its own).

pub mod adaptive;
pub mod form_factor;
pub mod form_factor_matrix;
pub mod hemicube;
pub mod quad_grid;
mod smooth;
pub mod solve;
pub mod visibility;

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::image::Image;
use crate::report::{Lang, Texts};
use form_factor::quad_normal;
use form_factor_matrix::FormFactors;
use glam::DVec3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A grey value or an RGB triple, as a room file writes reflectances and emissions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Color {
    /// The same value in the three channels.
    Grey(f64),
    /// Red, green, blue.
    Rgb([f64; 3]),
}

impl Color {
    /// The three channels.
    ///
    /// ```
    /// use luz::radiosity::Color;
    /// assert_eq!(Color::Grey(0.5).rgb(), [0.5; 3]);
    /// ```
    pub fn rgb(&self) -> [f64; 3] {
        match *self {
            Color::Grey(v) => [v; 3],
            Color::Rgb(c) => c,
        }
    }
}

impl Default for Color {
    fn default() -> Self {
        Color::Grey(0.0)
    }
}

fn default_subdivision() -> usize {
    1
}

/// One quadrilateral of a room file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuadSpec {
    /// A name for messages and output (optional).
    #[serde(default)]
    pub name: Option<String>,
    /// The four corners in order (planar, convex); their right-hand rule is the normal.
    pub corners: [DVec3; 4],
    /// Emitted radiosity E (≥ 0).
    #[serde(default)]
    pub emission: Color,
    /// Reflectance ρ in [0, 1).
    pub reflectance: Color,
    /// This quad's own subdivision (overrides the room's).
    #[serde(default)]
    pub subdivision: Option<usize>,
}

/// A room as its file describes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoomSpec {
    /// A name for output (optional).
    #[serde(default)]
    pub name: Option<String>,
    /// Patches per side of each quad (1 to 64).
    #[serde(default = "default_subdivision")]
    pub subdivision: usize,
    /// The surfaces.
    pub quads: Vec<QuadSpec>,
    /// A camera for the display (optional).
    #[serde(default)]
    pub camera: Option<Camera>,
}

/// One patch of a built room.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Patch {
    /// The index of the quad it was cut from.
    pub quad: usize,
    /// Its corners, in the quad's order.
    pub corners: [DVec3; 4],
    /// Indices of its corners in [`Room::vertices`].
    pub vertices: [usize; 4],
    /// Unit normal (into the room).
    pub normal: DVec3,
    /// Centre (mean of the corners).
    pub center: DVec3,
    /// Area.
    pub area: f64,
    /// The fraction of its area in the room, not buried in a closed solid (the floor under a
    /// block that stands on it): [`visibility::Occluders::in_room`] at 16 × 16 samples; 1 in a
    /// room without occluders. The patch's radiosity is that of this part.
    pub in_room: f64,
    /// Where a single viewpoint for the patch (the hemicube's) stands: its centre, or when the
    /// centre is buried, the sample in the room nearest the mean of those in the room.
    pub viewpoint: DVec3,
    /// E per channel.
    pub emission: [f64; 3],
    /// ρ per channel.
    pub reflectance: [f64; 3],
}

/// A room cut into patches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Room {
    /// The room's name.
    pub name: String,
    /// The quads' names (or `quad i`).
    pub quad_names: Vec<String>,
    /// The patches.
    pub patches: Vec<Patch>,
    /// The patch corners; shared by the patches of one quad (not across quads, so that a crease
    /// keeps each surface's own vertex radiosity).
    pub vertices: Vec<DVec3>,
    /// The camera of the file, if any.
    pub camera: Option<Camera>,
}

/// The most patches for which [`Room::accurate_method`] chooses the exact method in a room with
/// occluders. Its cost grows like n² and with the occluders in the way: on the Cornell box (2
/// cores, `--subdivision` 4, 8, 12) 0.09 s at 304 patches, 1.0 s at 1,216, 4.2 s at 2,736,
/// against 0.01, 0.04 and 0.13 s for the hemicube 64 (one machine, one day; on a day it ran
/// 2.5 times slower, 0.3, 3 and 19 s). The bound takes in the shipped Cornell box as it is
/// meshed (1,452 patches, 1.4 s), where the exact method is within 1.9 % of a path tracer on
/// every surface and the hemicube 64 is 5.5 % off on the room, 9.4 % on the blocks.
pub const EXACT_UP_TO: usize = 1500;

/// Samples per side of the grid on which [`Patch::in_room`] is measured: 256 per patch, so a
/// patch cut by a solid's foot has its part in the room to about 1/32 of its side along the cut.
const IN_ROOM_SAMPLES: usize = 16;

/// How to compute the form factors of a room.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum FormFactorMethod {
    /// The contour integral over the emitter, Gauss–Legendre of this order over the receiver;
    /// with occluders, over the part of the emitter each receiver point sees ([`visibility`]).
    Exact {
        /// Gauss–Legendre points per side, 1 to 8.
        order: usize,
    },
    /// The hemicube at the patch centre, with occlusion.
    Hemicube {
        /// Cells per side of the top face (even, 2 to 4096).
        resolution: usize,
    },
}

fn check_order(order: usize) -> Result<usize> {
    if (1..=8).contains(&order) {
        Ok(order)
    } else {
        Err(Error::Domain {
            name: "order",
            value: order as f64,
            expected: "1 to 8 Gauss points per side",
        })
    }
}

fn location(i: usize, name: &Option<String>) -> Texts {
    Texts::by(|l| {
        let quad = l.pick("quad", "quadrilátero");
        match name {
            Some(n) => format!("{quad} {i} (\"{n}\")"),
            None => format!("{quad} {i}"),
        }
    })
}

fn check_color(loc: &Texts, field: &str, c: &Color, lo: f64, hi_open: f64) -> Result<()> {
    for (k, v) in c.rgb().iter().enumerate() {
        if !(v.is_finite() && *v >= lo && *v < hi_open) {
            let channel = match c {
                Color::Grey(_) => String::new(),
                Color::Rgb(_) => format!("[{k}]"),
            };
            return Err(Error::invalid(
                loc.clone(),
                Texts::by(|l| {
                    let expected = if hi_open.is_finite() {
                        format!("{} ≤ {field} < {}", l.num(lo), l.num(hi_open))
                    } else {
                        format!("{field} {} ≥ {}", l.pick("finite", "finito"), l.num(lo))
                    };
                    format!(
                        "{field}{channel} = {} ({} {expected})",
                        l.num(*v),
                        l.pick("expected", "esperado")
                    )
                }),
            ));
        }
    }
    Ok(())
}

/// Checks one quad: finite corners, planar, convex, non-zero area.
fn check_quad(loc: &Texts, q: &[DVec3; 4]) -> Result<DVec3> {
    let bad = |en: String, pt: String| Error::invalid(loc.clone(), Texts { en, pt });
    if q.iter().any(|p| !p.is_finite()) {
        return Err(bad(
            "corners must be finite".into(),
            "os cantos (corners) devem ser finitos".into(),
        ));
    }
    let n = quad_normal(q).map_err(|_| {
        bad(
            "corners has zero area".into(),
            "os cantos (corners) têm área zero".into(),
        )
    })?;
    let size = (q[2] - q[0]).length().max((q[3] - q[1]).length());
    for (k, p) in q.iter().enumerate() {
        let off = n.dot(*p - q[0]);
        let tol = 1e-9 * size;
        if (off - n.dot(q[(k + 1) % 4] - q[0])).abs() > tol && off.abs() > tol {
            let d = off.abs();
            return Err(bad(
                format!(
                    "corners are not coplanar: corner {k} is {} off the quad's plane \
                     (split it into two quads, or move the corner onto the plane)",
                    Lang::En.num(d)
                ),
                format!(
                    "os cantos (corners) não são coplanares: o canto {k} está a {} do plano do \
                     quadrilátero (divida-o em dois, ou leve o canto ao plano)",
                    Lang::Pt.num(d)
                ),
            ));
        }
    }
    // Convex, with the order the normal says: every corner turns the same way.
    for k in 0..4 {
        let (a, b, c) = (q[k], q[(k + 1) % 4], q[(k + 2) % 4]);
        if (b - a).cross(c - b).dot(n) <= 0.0 {
            let at = (k + 1) % 4;
            return Err(bad(
                format!("corners are not a convex quadrilateral in order (at corner {at})"),
                format!(
                    "os cantos (corners) não formam, em ordem, um quadrilátero convexo (no canto {at})"
                ),
            ));
        }
    }
    Ok(n)
}

impl RoomSpec {
    /// Reads a room from its JSON text. Errors name the line, column and field (from serde) for
    /// malformed files; [`RoomSpec::build`] checks the geometry.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let bad = RoomSpec::from_json(r#"{"quads": [], "colour": 1}"#);
    /// assert!(bad.unwrap_err().to_string().contains("colour"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self> {
        crate::report::messages::from_json_at(
            text,
            Texts::by(|l| l.pick("room file", "arquivo da sala").into()),
        )
    }

    /// Cuts the quads into patches, checking every quad: finite, planar, convex corners of
    /// non-zero area; 0 ≤ ρ < 1; E ≥ 0; subdivision 1 to 64; at least one quad. Errors name the
    /// quad and the field.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [
    ///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 } ] }"#)?;
    /// let room = spec.build()?;
    /// assert_eq!(room.patches.len(), 4);
    /// assert_eq!(room.vertices.len(), 9);
    /// assert!((room.patches[0].area - 0.25).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn build(&self) -> Result<Room> {
        if self.quads.is_empty() {
            return Err(Error::invalid(
                "quads",
                Texts::by(|l| {
                    l.pick("the room has no quads", "a sala não tem quadriláteros")
                        .into()
                }),
            ));
        }
        if let Some(c) = &self.camera {
            c.validate()?;
        }
        let mut patches = Vec::new();
        let mut vertices = Vec::new();
        let mut names = Vec::new();
        for (qi, spec) in self.quads.iter().enumerate() {
            let loc = location(qi, &spec.name);
            names.push(spec.name.clone().unwrap_or_else(|| format!("quad {qi}")));
            let normal = check_quad(&loc, &spec.corners)?;
            check_color(&loc, "reflectance", &spec.reflectance, 0.0, 1.0)?;
            check_color(&loc, "emission", &spec.emission, 0.0, f64::INFINITY)?;
            let s = spec.subdivision.unwrap_or(self.subdivision);
            if !(1..=64).contains(&s) {
                return Err(Error::invalid(
                    loc,
                    Texts::by(|l| {
                        format!(
                            "subdivision = {s} ({})",
                            l.pick("expected 1 to 64", "esperado de 1 a 64")
                        )
                    }),
                ));
            }
            let grid = quad_grid::QuadGrid::new(spec.corners, patches.len(), s)?;
            let at = |u: f64, v: f64| grid.point(u, v);
            let base = vertices.len();
            for j in 0..=s {
                for i in 0..=s {
                    vertices.push(at(i as f64 / s as f64, j as f64 / s as f64));
                }
            }
            let id = |i: usize, j: usize| base + j * (s + 1) + i;
            for j in 0..s {
                for i in 0..s {
                    let vs = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
                    let corners = vs.map(|k| vertices[k]);
                    let area = 0.5
                        * (corners[2] - corners[0])
                            .cross(corners[3] - corners[1])
                            .length();
                    let center = form_factor::quad_centre(&corners);
                    patches.push(Patch {
                        quad: qi,
                        corners,
                        vertices: vs,
                        normal,
                        center,
                        area,
                        in_room: 1.0,
                        viewpoint: center,
                        emission: spec.emission.rgb(),
                        reflectance: spec.reflectance.rgb(),
                    });
                }
            }
        }
        let quads: Vec<[DVec3; 4]> = self.quads.iter().map(|q| q.corners).collect();
        let occluders = visibility::Occluders::new(&quads)?;
        if !occluders.is_empty() {
            patches.par_iter_mut().for_each(|p| {
                let (fraction, at) = occluders.in_room(&p.corners, p.quad, IN_ROOM_SAMPLES);
                p.in_room = fraction;
                if occluders.buried(p.center, p.normal, p.quad) {
                    p.viewpoint = at.unwrap_or(p.center);
                }
            });
        }
        Ok(Room {
            name: self.name.clone().unwrap_or_else(|| "room".into()),
            quad_names: names,
            patches,
            vertices,
            camera: self.camera,
        })
    }
}

/// A solved room: the radiosity of each patch per channel, and how each channel converged.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoomSolution {
    /// B per patch and channel.
    pub radiosity: Vec<[f64; 3]>,
    /// The solver's report per channel (red, green, blue); one entry when the room is grey.
    pub channels: Vec<solve::Solution>,
}

/// Which solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Solver {
    /// [`solve::jacobi`].
    Jacobi,
    /// [`solve::gauss_seidel`].
    GaussSeidel,
    /// [`solve::progressive`].
    Progressive,
}

impl Room {
    /// Each quad's patches: the index of its first and its s (an s × s grid, row by row).
    pub(crate) fn quad_grids(&self) -> Vec<(usize, usize)> {
        let mut grids = Vec::new();
        let mut start = 0;
        while start < self.patches.len() {
            let qi = self.patches[start].quad;
            let count = self.patches[start..]
                .iter()
                .take_while(|p| p.quad == qi)
                .count();
            grids.push((start, count.isqrt()));
            start += count;
        }
        grids
    }

    /// Each quad with its grid of patches (for the hemicube's scan quad by quad).
    fn quad_grid_maps(&self) -> Result<Vec<quad_grid::QuadGrid>> {
        self.quad_grids()
            .into_iter()
            .zip(self.quad_corners())
            .map(|((first, s), corners)| quad_grid::QuadGrid::new(corners, first, s))
            .collect()
    }

    /// Each quad's corners, as the room file gives them (the outer corners of its patches).
    fn quad_corners(&self) -> Vec<[DVec3; 4]> {
        self.quad_grids()
            .into_iter()
            .map(|(start, s)| {
                let at = |i: usize, j: usize| &self.patches[start + j * s + i].corners;
                [
                    at(0, 0)[0],
                    at(s - 1, 0)[1],
                    at(s - 1, s - 1)[2],
                    at(0, s - 1)[3],
                ]
            })
            .collect()
    }

    /// Whether no patch can hide part of another from it: every quad lies on or in front of the
    /// plane of every other (to 10⁻⁹ of the room's size), as in a convex room seen from inside.
    /// A segment between two points of such a room's surfaces crosses no other quad, so the
    /// exact method ([`FormFactorMethod::Exact`]) has no shadows to clip there: the room has no
    /// [`visibility::Occluders`].
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let cube = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/rooms/unit-cube.json"))?;
    /// assert!(RoomSpec::from_json(&cube)?.build()?.nothing_occludes());
    /// let cornell = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/rooms/cornell-box.json"))?;
    /// assert!(!RoomSpec::from_json(&cornell)?.build()?.nothing_occludes()); // the blocks
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn nothing_occludes(&self) -> bool {
        // The quads were checked when the room was built, so `new` cannot fail here.
        visibility::Occluders::new(&self.quad_corners()).is_ok_and(|o| o.is_empty())
    }

    /// The accurate form-factor method for this room, luz's default: the contour integral of
    /// the given Gauss order — exact where nothing occludes ([`Room::nothing_occludes`]), and
    /// with the occluders' shadows clipped away ([`visibility`]) in a room of up to
    /// [`EXACT_UP_TO`] patches otherwise — and the hemicube of the given resolution for a larger
    /// room with occluders, where the clipping would cost seconds to minutes. On the Cornell box
    /// as shipped (1,452 patches) the exact method puts every surface within 1.9 % of a path
    /// tracer where the hemicube 64 is 5.5 % off (9.4 % on the blocks), in 1.4 s; at 4 × 4
    /// patches a quad (304) it puts the floor within 0.9 % where the hemicube 64 is 3.3 % off.
    /// Both settings are checked, whichever is chosen. Errors: an order outside 1–8, a
    /// resolution that is odd or outside 2–4096.
    ///
    /// ```
    /// use luz::radiosity::{FormFactorMethod, RoomSpec};
    /// let cube = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/rooms/unit-cube.json"))?;
    /// let room = RoomSpec::from_json(&cube)?.build()?;
    /// assert_eq!(room.accurate_method(4, 64)?, FormFactorMethod::Exact { order: 4 });
    /// assert!(room.accurate_method(4, 33).is_err()); // checked, though not used here
    /// let cornell = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/rooms/cornell-box.json"))?;
    /// let spec = RoomSpec::from_json(&cornell)?;
    /// assert_eq!(spec.build()?.accurate_method(4, 64)?, FormFactorMethod::Exact { order: 4 });
    /// let fine = spec.uniform(12).build()?; // 2,736 patches
    /// assert_eq!(fine.accurate_method(4, 64)?, FormFactorMethod::Hemicube { resolution: 64 });
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn accurate_method(&self, order: usize, resolution: usize) -> Result<FormFactorMethod> {
        check_order(order)?;
        hemicube::check_resolution(resolution)?;
        Ok(
            if self.patches.len() <= EXACT_UP_TO || self.nothing_occludes() {
                FormFactorMethod::Exact { order }
            } else {
                FormFactorMethod::Hemicube { resolution }
            },
        )
    }

    /// The form-factor matrix, computed in parallel over the rows (rayon).
    /// Errors: bad method settings.
    ///
    /// ```
    /// use luz::radiosity::{FormFactorMethod, RoomSpec};
    /// let spec = RoomSpec::from_json(r#"{ "quads": [
    ///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 },
    ///   { "corners": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "reflectance": 0.5 } ] }"#)?;
    /// let f = spec.build()?.form_factors(FormFactorMethod::Exact { order: 8 })?;
    /// assert!((f.get(0, 1) - 0.19982489569838738).abs() < 1e-10); // opposite unit squares
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn form_factors(&self, method: FormFactorMethod) -> Result<FormFactors> {
        let n = self.patches.len();
        // Each row is computed straight into the matrix: the n × n values exist once.
        let mut f = FormFactors::zeros(n);
        match method {
            FormFactorMethod::Exact { order } => {
                check_order(order)?;
                let occluders = visibility::Occluders::new(&self.quad_corners())?;
                if occluders.is_empty() {
                    f.rows_mut().enumerate().try_for_each(|(i, row)| {
                        let pi = &self.patches[i];
                        for (j, pj) in self.patches.iter().enumerate() {
                            // A planar patch sees neither itself nor its coplanar siblings.
                            row[j] = if pi.quad == pj.quad {
                                0.0
                            } else {
                                form_factor::patch_to_patch(&pi.corners, &pj.corners, order)?
                            };
                        }
                        Ok::<(), Error>(())
                    })?;
                } else {
                    // Each row over the part of its patch in the room (`visible_row`).
                    let all: Vec<([DVec3; 4], usize)> =
                        self.patches.iter().map(|p| (p.corners, p.quad)).collect();
                    f.rows_mut().enumerate().try_for_each(|(i, row)| {
                        let pi = &self.patches[i];
                        visibility::visible_row(
                            (&pi.corners, pi.quad),
                            &all,
                            order,
                            &occluders,
                            row,
                        )
                    })?;
                }
            }
            FormFactorMethod::Hemicube { resolution } => {
                // Each quad is scan-converted once, and each cell goes to the patch of the
                // quad it sees (`Hemicube::grid_form_factors`): the same form factors as
                // scan-converting every patch (up to cells on the lines between patches), at
                // a fraction of the set-up.
                let cube = hemicube::Hemicube::new(resolution)?;
                let grids = self.quad_grid_maps()?;
                f.rows_mut().enumerate().try_for_each(|(i, row)| {
                    let p = &self.patches[i];
                    let fs = cube.grid_form_factors(p.viewpoint, p.normal, &grids, Some(p.quad))?;
                    row.copy_from_slice(&fs);
                    Ok::<(), Error>(())
                })?;
            }
        }
        Ok(f)
    }

    /// Solves Eq. 6.5 channel by channel (once if the room is grey) with the chosen solver.
    /// Errors: those of the solvers (reflectance ≥ 1, rows summing above 1, divergence).
    ///
    /// ```
    /// use luz::radiosity::{solve::SolveOptions, FormFactorMethod, RoomSpec, Solver};
    /// let spec = RoomSpec::from_json(r#"{ "quads": [
    ///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "emission": 1 },
    ///   { "corners": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "reflectance": 0.5 } ] }"#)?;
    /// let room = spec.build()?;
    /// let f = room.form_factors(FormFactorMethod::Exact { order: 8 })?;
    /// let s = room.solve(&f, Solver::GaussSeidel, &SolveOptions::default())?;
    /// // B₂ = ρ F B₁, B₁ = 1 + ρ F B₂ ⇒ B₁ = 1/(1 − (ρF)²).
    /// let rf = 0.5 * 0.19982489569838738;
    /// assert!((s.radiosity[0][0] - 1.0 / (1.0 - rf * rf)).abs() < 1e-9);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn solve(
        &self,
        f: &FormFactors,
        solver: Solver,
        opts: &solve::SolveOptions,
    ) -> Result<RoomSolution> {
        let grey = self.patches.iter().all(|p| {
            p.emission.iter().all(|&e| e == p.emission[0])
                && p.reflectance.iter().all(|&r| r == p.reflectance[0])
        });
        let channels = if grey { 1 } else { 3 };
        let areas: Vec<f64> = self.patches.iter().map(|p| p.area).collect();
        let mut reports = Vec::new();
        let mut radiosity = vec![[0.0; 3]; self.patches.len()];
        let e: Vec<Vec<f64>> = (0..channels)
            .map(|c| self.patches.iter().map(|p| p.emission[c]).collect())
            .collect();
        let rho: Vec<Vec<f64>> = (0..channels)
            .map(|c| self.patches.iter().map(|p| p.reflectance[c]).collect())
            .collect();
        let described = |err| match err {
            Error::Invalid { location, problem } => Error::Invalid {
                location: self.describe(location),
                problem,
            },
            other => other,
        };
        // Gauss–Seidel sweeps all channels together (one read of F per sweep).
        let solutions: Vec<solve::Solution> = match solver {
            Solver::GaussSeidel => {
                let e: Vec<&[f64]> = e.iter().map(|x| &x[..]).collect();
                let rho: Vec<&[f64]> = rho.iter().map(|x| &x[..]).collect();
                solve::gauss_seidel_channels(f, &e, &rho, opts)
            }
            Solver::Jacobi => (0..channels)
                .map(|c| solve::jacobi(f, &e[c], &rho[c], opts))
                .collect(),
            Solver::Progressive => (0..channels)
                .map(|c| solve::progressive(f, &e[c], &rho[c], &areas, opts))
                .collect(),
        }
        .map_err(described)?;
        for (c, s) in solutions.into_iter().enumerate() {
            for (i, b) in s.radiosity.iter().enumerate() {
                if grey {
                    radiosity[i] = [*b; 3];
                } else {
                    radiosity[i][c] = *b;
                }
            }
            reports.push(s);
        }
        Ok(RoomSolution {
            radiosity,
            channels: reports,
        })
    }

    /// "patch 17" → "patch 17 of quad 3 ("left wall")", for messages.
    fn describe(&self, location: Texts) -> Texts {
        let index = location
            .en
            .strip_prefix("patch ")
            .and_then(|s| s.parse::<usize>().ok());
        if let Some((i, p)) = index.and_then(|i| self.patches.get(i).map(|p| (i, p))) {
            let name = &self.quad_names[p.quad];
            return Texts::by(|l| match l {
                Lang::En => format!("patch {i} of quad {} (\"{name}\")", p.quad),
                Lang::Pt => format!("retalho {i} do quadrilátero {} (\"{name}\")", p.quad),
            });
        }
        location
    }

    /// The exposure of a render that maps the brightest patch that emits nothing to white:
    /// 1 / max B over those patches and channels (1 if they are all black), so that the lights
    /// alone saturate. `patch_radiosity` is one B per patch, as [`RoomSolution::radiosity`].
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 1, "quads": [
    ///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 },
    ///   { "corners": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "reflectance": 0.0, "emission": 10 } ] }"#)?;
    /// let room = spec.build()?;
    /// assert_eq!(room.auto_exposure(&[[0.25, 0.5, 0.125], [10.0; 3]]), 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn auto_exposure(&self, patch_radiosity: &[[f64; 3]]) -> f64 {
        let peak = self
            .patches
            .iter()
            .zip(patch_radiosity)
            .filter(|(p, _)| p.emission.iter().all(|&e| e == 0.0))
            .map(|(_, b)| b.iter().copied().fold(0.0, f64::max))
            .fold(0.0, f64::max);
        if peak > 0.0 { 1.0 / peak } else { 1.0 }
    }

    /// The radiosity at each vertex: the arithmetic mean of the patches around it (§6.4), those
    /// wholly buried in a solid ([`Patch::in_room`] 0) left out unless all are. The
    /// vertices of one quad are shared by its patches; across quads, the patches of every
    /// quad of the same *surface* (coplanar, same reflectance and emission) that touch the
    /// vertex count too, as a corner or anywhere on an edge, so the display has no seam where
    /// such quads meet. A crease, or a lamp set into a ceiling, keeps each side's own values.
    ///
    /// ```
    /// use luz::radiosity::RoomSpec;
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 2, "quads": [
    ///   { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 } ] }"#)?;
    /// let room = spec.build()?;
    /// let b = [[1.0; 3], [2.0; 3], [3.0; 3], [4.0; 3]];
    /// let v = room.vertex_radiosity(&b);
    /// assert_eq!(v[4], [2.5; 3]); // the centre vertex touches all four patches
    /// assert_eq!(v[0], [1.0; 3]); // a corner touches one
    ///
    /// // The same square as two quads, each one patch: the two vertices on the line between
    /// // them are each the mean of both patches, on both sides.
    /// let spec = RoomSpec::from_json(r#"{ "subdivision": 1, "quads": [
    ///   { "corners": [[0,0,0],[0.5,0,0],[0.5,1,0],[0,1,0]], "reflectance": 0.5 },
    ///   { "corners": [[0.5,0,0],[1,0,0],[1,1,0],[0.5,1,0]], "reflectance": 0.5 } ] }"#)?;
    /// let v = spec.build()?.vertex_radiosity(&[[1.0; 3], [3.0; 3]]);
    /// assert_eq!((v[0], v[1], v[4]), ([1.0; 3], [2.0; 3], [2.0; 3]));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn vertex_radiosity(&self, patch_radiosity: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let smoothing = smooth::Smoothing::of(self);
        // Per vertex: the sums and counts over the patches in the room, and over all.
        let n = self.vertices.len();
        let (mut sum, mut count) = (vec![[[0.0; 3]; 2]; n], vec![[0usize; 2]; n]);
        let mut add = |v: usize, p: usize| {
            let b = &patch_radiosity[p];
            for k in 0..2 {
                if k == 1 || self.patches[p].in_room > 0.0 {
                    for c in 0..3 {
                        sum[v][k][c] += b[c];
                    }
                    count[v][k] += 1;
                }
            }
        };
        for (i, p) in self.patches.iter().enumerate() {
            for &v in &p.vertices {
                add(v, i);
            }
        }
        for (v, patches) in smoothing.touching.iter().enumerate() {
            for &p in patches {
                add(v, p);
            }
        }
        // A patch wholly buried (under a block: `Patch::in_room` 0) has no radiosity of its
        // own to give the vertices it shares with patches in the room.
        sum.iter()
            .zip(&count)
            .map(|(s, n)| {
                let k = if n[0] > 0 { 0 } else { 1 };
                if n[k] == 0 {
                    [0.0; 3]
                } else {
                    s[k].map(|x| x / n[k] as f64)
                }
            })
            .collect()
    }

    /// Renders the room from `camera` with Gouraud shading of the vertex radiosities: each
    /// patch is split into two triangles (a fan from its centre through the other quads'
    /// vertices on its edges, where a coplanar quad of the same material meets it at a
    /// T-junction), projected, clipped at the near plane, and filled with a depth buffer;
    /// inside a triangle the colour is [`crate::shading::gouraud`] of the
    /// perspective-correct barycentric weights. Linear values (tone-map with
    /// [`Image::to_rgb8`]).
    ///
    /// ```
    /// use luz::{camera::Camera, radiosity::RoomSpec};
    /// use glam::DVec3;
    /// let spec = RoomSpec::from_json(r#"{ "quads": [
    ///   { "corners": [[-1,-1,0],[1,-1,0],[1,1,0],[-1,1,0]], "reflectance": 0.5 } ] }"#)?;
    /// let room = spec.build()?;
    /// let cam = Camera::new(DVec3::new(0.0, 0.0, 3.0), DVec3::ZERO, DVec3::Y, 60.0, 16, 16)?;
    /// let v = vec![[0.5; 3]; room.vertices.len()];
    /// let im = room.render(&v, &cam)?;
    /// assert_eq!(im.pixel(8, 8), [0.5; 3]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn render(&self, vertex_radiosity: &[[f64; 3]], camera: &Camera) -> Result<Image> {
        camera.validate()?;
        let mut image = Image::new(camera.width, camera.height)?;
        let mut depth = crate::raster::DepthBuffer::new(camera.width, camera.height);
        let view = camera.view();
        let (near, far) = (
            1e-3 * self.extent().max(1e-9),
            1e3 * self.extent().max(1e-9),
        );
        let to_screen = camera.viewport() * camera.projection(near, far);
        let smoothing = smooth::Smoothing::of(self);
        let mut triangle = |points: [DVec3; 3], colours: [[f64; 3]; 3]| {
            let cam = points.map(|p| view.transform_point3(p));
            crate::raster::rasterize(cam, &to_screen, near, &mut depth, |x, y, w, _| {
                let rgb = [0, 1, 2].map(|c| {
                    crate::shading::gouraud(w, [colours[0][c], colours[1][c], colours[2][c]])
                });
                image.set(x, y, rgb);
            });
        };
        for (p, outline) in self.patches.iter().zip(&smoothing.outline) {
            match outline {
                None => {
                    for tri in [[0, 1, 2], [0, 2, 3]] {
                        let idx = tri.map(|k| p.vertices[k]);
                        triangle(
                            idx.map(|v| self.vertices[v]),
                            idx.map(|v| vertex_radiosity[v]),
                        );
                    }
                }
                Some(ring) => {
                    // Other quads' vertices on its edges: a fan from the centre through all,
                    // the centre's value the mean of the corners' (bilinear there).
                    let value = [0, 1, 2].map(|c| {
                        p.vertices
                            .iter()
                            .map(|&v| vertex_radiosity[v][c])
                            .sum::<f64>()
                            / 4.0
                    });
                    for (k, &a) in ring.iter().enumerate() {
                        let b = ring[(k + 1) % ring.len()];
                        triangle(
                            [p.center, self.vertices[a], self.vertices[b]],
                            [value, vertex_radiosity[a], vertex_radiosity[b]],
                        );
                    }
                }
            }
        }
        Ok(image)
    }

    /// Checks the settings of [`Room::render_antialiased`] before any work: the camera, and
    /// S in 1–8 with at most 2²⁶ samples in all.
    ///
    /// ```
    /// use luz::{camera::Camera, radiosity::Room};
    /// use glam::DVec3;
    /// let cam = Camera::new(DVec3::Z, DVec3::ZERO, DVec3::Y, 60.0, 4096, 4096)?;
    /// assert!(Room::check_render(&cam, 2).is_ok());
    /// assert!(Room::check_render(&cam, 3).is_err()); // 151 million samples
    /// assert!(Room::check_render(&cam, 0).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn check_render(camera: &Camera, samples: usize) -> Result<()> {
        if !(1..=8).contains(&samples) {
            return Err(Error::Domain {
                name: "samples",
                value: samples as f64,
                expected: "1 to 8 samples per pixel side",
            });
        }
        camera.validate()?;
        let total = (camera.width * camera.height).saturating_mul(samples * samples);
        if total > crate::image::MAX_PIXELS {
            return Err(Error::Domain {
                name: "samples",
                value: samples as f64,
                expected: "at most 2²⁶ samples in all (width × height × samples²): lower the samples or the image size",
            });
        }
        Ok(())
    }

    /// [`Room::render`] anti-aliased: rendered at S × S samples per pixel (the camera's size
    /// times S) and each pixel the mean of its S × S block (a box filter), so edges are smooth.
    /// S = 1 is [`Room::render`]. Errors: S outside 1–8, more than 2²⁶ samples in all (the
    /// limit keeps the supersampled frame under 1.6 GB; lower S or the size), the camera's.
    ///
    /// ```
    /// use luz::{camera::Camera, radiosity::RoomSpec};
    /// use glam::DVec3;
    /// let spec = RoomSpec::from_json(r#"{ "quads": [
    ///   { "corners": [[-1,-1,0],[1,-1,0],[1,1,0],[-1,1,0]], "reflectance": 0.5 } ] }"#)?;
    /// let room = spec.build()?;
    /// let cam = Camera::new(DVec3::new(0.0, 0.0, 3.0), DVec3::ZERO, DVec3::Y, 60.0, 16, 16)?;
    /// let v = vec![[0.5; 3]; room.vertices.len()];
    /// let im = room.render_antialiased(&v, &cam, 3)?;
    /// assert_eq!(im.pixel(8, 8), [0.5; 3]);
    /// // The square's edge falls inside some pixels: partly covered, between 0 and 0.5.
    /// let partial = (0..16).any(|x| (0..16).any(|y| { let c = im.pixel(x, y)[0]; c > 0.0 && c < 0.5 }));
    /// assert!(partial);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn render_antialiased(
        &self,
        vertex_radiosity: &[[f64; 3]],
        camera: &Camera,
        samples: usize,
    ) -> Result<Image> {
        Self::check_render(camera, samples)?;
        let (s, w, h) = (samples, camera.width, camera.height);
        if s == 1 {
            return self.render(vertex_radiosity, camera);
        }
        let big = Camera {
            width: w * s,
            height: h * s,
            ..*camera
        };
        let fine = self.render(vertex_radiosity, &big)?;
        let mut image = Image::new(w, h)?;
        let weight = 1.0 / (s * s) as f64;
        for y in 0..h {
            for x in 0..w {
                let mut sum = [0.0; 3];
                for j in 0..s {
                    for i in 0..s {
                        let p = fine.pixel(x * s + i, y * s + j);
                        for c in 0..3 {
                            sum[c] += p[c];
                        }
                    }
                }
                image.set(x, y, sum.map(|v| v * weight));
            }
        }
        Ok(image)
    }

    /// The size of the room: the diagonal of its bounding box.
    fn extent(&self) -> f64 {
        let (lo, hi) = self.vertices.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), v| (lo.min(*v), hi.max(*v)),
        );
        (hi - lo).length()
    }
}
