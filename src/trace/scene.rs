//! Scenes for the tracer: the JSON schema, validated on load, and the built scene whose objects
//! are the library's own surfaces and lights.
//!
//! ```json
//! { "camera": { "position": [0,1,5], "look_at": [0,1,0], "up": [0,1,0], "vfov": 50,
//!               "width": 640, "height": 480 },
//!   "background": [0.2, 0.3, 0.4], "ambient": 0.1, "max_depth": 4,
//!   "materials": { "ivory": { "color": [0.9,0.9,0.8], "ka": 0.3, "kd": 0.6, "ks": 0.3,
//!                             "exponent": 50, "model": "phong", "mirror": 0.1 } },
//!   "lights": [ { "type": "point", "position": [-5,5,5], "intensity": 1.0 } ],
//!   "objects": [ { "type": "sphere", "center": [0,1,0], "radius": 1, "material": "ivory" } ] }
//! ```
//!
//! Lights: `point` (position, intensity, attenuation), `distant` (direction, intensity), `spot`
//! (position, axis, aperture in degrees — the half-angle γ — exponent, intensity, attenuation),
//! `rect` (corner, edge_u, edge_v, intensity, samples) and `disc` (center, normal, radius,
//! intensity, samples). An intensity is a number or an RGB triple. Attenuation:
//! `{"kind": "none"}`, `{"kind": "inverse_square"}` or `{"kind": "quadratic", "c1":…, "c2":…,
//! "c3":…}`.
//!
//! Materials: colour, k_a, k_d, k_s, exponent, model (`phong` or `blinn`), `mirror` (a fixed
//! reflection weight), `transparency` with `ior` (the refractive index) and `fresnel` (true: the
//! reflected and transmitted weights of the transparent part come from the Fresnel equations;
//! false: `mirror` and `transparency` are used as they are).
//!
//! Objects: `sphere` (center, radius), `plane` (point, normal; optional `bounds` {min, max} and
//! `checker` {size, material}), `triangle` (a, b, c), `quadric` (`shape`: sphere, ellipsoid,
//! cylinder, cone, paraboloid, hyperboloid with `center` and `size`, or `q` with 16 numbers row
//! by row; optional `clip` {min, max}), `torus` (center, major, minor; axis z).

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::intersect::bvh::Bvh;
use crate::intersect::quadric::Quadric;
use crate::intersect::sphere::{Sphere, SphereList};
use crate::intersect::surface::Surface;
use crate::light::{AreaLight, AreaShape, Attenuation, DistantLight, PointLight, SpotLight};
use crate::local::{Material, Specular};
use crate::radiosity::Color;
use crate::report::Texts;
use glam::{DMat4, DVec3};
use serde::Deserialize;
use std::collections::BTreeMap;

fn default_depth() -> usize {
    4
}

fn one() -> f64 {
    1.0
}

fn default_samples() -> usize {
    16
}

fn default_ior() -> f64 {
    1.5
}

fn default_true() -> bool {
    true
}

/// A box given by its corners.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// The minimum corner.
    pub min: DVec3,
    /// The maximum corner.
    pub max: DVec3,
}

/// A checkerboard on a plane: squares of `size`, alternating with `material`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckerSpec {
    /// The side of a square.
    pub size: f64,
    /// The other squares' material.
    pub material: String,
}

/// A material as the file writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Diffuse colour (RGB in [0, 1], or grey).
    pub color: Color,
    /// k_a.
    #[serde(default)]
    pub ka: f64,
    /// k_d.
    pub kd: f64,
    /// k_s.
    #[serde(default)]
    pub ks: f64,
    /// The specular exponent.
    #[serde(default = "one")]
    pub exponent: f64,
    /// `phong` (Eq. 6.3) or `blinn` (Eq. 6.4).
    #[serde(default = "phong")]
    pub model: Specular,
    /// Fixed mirror weight k_r in [0, 1].
    #[serde(default)]
    pub mirror: f64,
    /// Transparency k_t in [0, 1].
    #[serde(default)]
    pub transparency: f64,
    /// Refractive index of a transparent material.
    #[serde(default = "default_ior")]
    pub ior: f64,
    /// Weight the transparent part by the Fresnel equations.
    #[serde(default = "default_true")]
    pub fresnel: bool,
}

fn phong() -> Specular {
    Specular::Phong
}

/// A light as the file writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LightSpec {
    /// A point source.
    Point {
        /// Position.
        position: DVec3,
        /// Intensity (grey or RGB).
        intensity: Color,
        /// Attenuation with distance.
        #[serde(default)]
        attenuation: Attenuation,
    },
    /// A distant source.
    Distant {
        /// The direction the light travels.
        direction: DVec3,
        /// Intensity.
        intensity: Color,
    },
    /// A spot.
    Spot {
        /// Position.
        position: DVec3,
        /// Axis of the cone.
        axis: DVec3,
        /// Half-aperture γ in degrees, (0, 90].
        aperture: f64,
        /// Spot exponent c.
        #[serde(default = "one")]
        exponent: f64,
        /// Intensity.
        intensity: Color,
        /// Attenuation.
        #[serde(default)]
        attenuation: Attenuation,
    },
    /// A rectangular extended source.
    Rect {
        /// A corner.
        corner: DVec3,
        /// First edge.
        edge_u: DVec3,
        /// Second edge.
        edge_v: DVec3,
        /// Total intensity.
        intensity: Color,
        /// Sample points (for penumbra).
        #[serde(default = "default_samples")]
        samples: usize,
        /// Attenuation.
        #[serde(default)]
        attenuation: Attenuation,
    },
    /// A disc-shaped extended source.
    Disc {
        /// Centre.
        center: DVec3,
        /// Normal.
        normal: DVec3,
        /// Radius.
        radius: f64,
        /// Total intensity.
        intensity: Color,
        /// Sample points.
        #[serde(default = "default_samples")]
        samples: usize,
        /// Attenuation.
        #[serde(default)]
        attenuation: Attenuation,
    },
}

/// An object as the file writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObjectSpec {
    /// A sphere.
    Sphere {
        /// Centre.
        center: DVec3,
        /// Radius.
        radius: f64,
        /// Material name.
        material: String,
    },
    /// A plane, optionally bounded and checkered.
    Plane {
        /// A point of the plane.
        point: DVec3,
        /// Its normal.
        normal: DVec3,
        /// Material name.
        material: String,
        /// Keep only the part inside this box.
        #[serde(default)]
        bounds: Option<BoxSpec>,
        /// A checkerboard.
        #[serde(default)]
        checker: Option<CheckerSpec>,
    },
    /// A triangle.
    Triangle {
        /// First vertex.
        a: DVec3,
        /// Second vertex.
        b: DVec3,
        /// Third vertex.
        c: DVec3,
        /// Material name.
        material: String,
    },
    /// A quadric, by name or by Q.
    Quadric {
        /// sphere, ellipsoid, cylinder, cone, paraboloid or hyperboloid (axis z).
        #[serde(default)]
        shape: Option<String>,
        /// Centre (or apex, or vertex) of the named shape.
        #[serde(default)]
        center: DVec3,
        /// Size of the named shape: radius, radii (x, y, z), or (waist, c) — see the book.
        #[serde(default)]
        size: Vec<f64>,
        /// The 16 entries of Q, row by row (instead of a shape).
        #[serde(default)]
        q: Option<Vec<f64>>,
        /// Keep only the part inside this box.
        #[serde(default)]
        clip: Option<BoxSpec>,
        /// Material name.
        material: String,
    },
    /// A triangle mesh from a Wavefront OBJ file (its path relative to the scene file), scaled
    /// then moved; smooth (Phong-shaded, §6.6) where the file gives vertex normals and `smooth`
    /// is not false, faceted otherwise.
    Mesh {
        /// The OBJ file.
        obj: String,
        /// Material name.
        material: String,
        /// Uniform scale, applied first.
        #[serde(default = "one")]
        scale: f64,
        /// Translation, applied after the scale.
        #[serde(default)]
        translate: DVec3,
        /// Interpolate the file's vertex normals.
        #[serde(default = "yes")]
        smooth: bool,
    },
    /// A torus about the z axis.
    Torus {
        /// Centre.
        center: DVec3,
        /// Major radius R.
        major: f64,
        /// Minor radius r.
        minor: f64,
        /// Material name.
        material: String,
    },
}

fn yes() -> bool {
    true
}

/// A scene file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// The camera.
    pub camera: Camera,
    /// Colour of rays that hit nothing.
    #[serde(default)]
    pub background: Color,
    /// Ambient light I_A.
    #[serde(default)]
    pub ambient: Color,
    /// Maximum depth of the ray tree.
    #[serde(default = "default_depth")]
    pub max_depth: usize,
    /// Named materials.
    pub materials: BTreeMap<String, MaterialSpec>,
    /// Lights.
    pub lights: Vec<LightSpec>,
    /// Objects.
    pub objects: Vec<ObjectSpec>,
}

/// A built material: the local model's coefficients and the ray-tree weights.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceMaterial {
    /// The material's name.
    pub name: String,
    /// Diffuse colour.
    pub color: [f64; 3],
    /// Coefficients of the local model.
    pub local: Material,
    /// Phong or Blinn.
    pub model: Specular,
    /// Mirror weight.
    pub mirror: f64,
    /// Transparency.
    pub transparency: f64,
    /// Refractive index.
    pub ior: f64,
    /// Fresnel-weighted transparency.
    pub fresnel: bool,
}

/// A built object: its surface, its material's index and, on a plane, a checker.
#[derive(Debug, Clone)]
pub struct Object {
    /// The surface.
    pub surface: Surface,
    /// Index into [`Scene::materials`].
    pub material: usize,
    /// A checkerboard of a second material, or `None`.
    pub checker: Option<Checker>,
}

/// A checkerboard on a plane: squares of `size` along the plane's axes `u`, `v`, alternating
/// the object's material with `other`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checker {
    /// Index of the second material.
    pub other: usize,
    /// Side of a square.
    pub size: f64,
    /// The plane's axes (unit, orthogonal to each other and to the normal).
    pub axes: (DVec3, DVec3),
}

impl Checker {
    /// The material at point p of the plane: `own` on the squares whose indices
    /// ⌊p·u / size⌋ + ⌊p·v / size⌋ are even, `other` on the odd ones.
    ///
    /// ```
    /// use luz::trace::scene::Checker;
    /// use glam::DVec3;
    /// let c = Checker { other: 1, size: 1.0, axes: (DVec3::X, DVec3::Z) };
    /// assert_eq!(c.material_at(DVec3::new(0.5, 0.0, 0.5), 0), 0);
    /// assert_eq!(c.material_at(DVec3::new(1.5, 0.0, 0.5), 0), 1);
    /// assert_eq!(c.material_at(DVec3::new(-0.5, 0.0, 0.5), 0), 1);
    /// assert_eq!(c.material_at(DVec3::new(-1.5, 0.0, 0.5), 0), 0);
    /// assert_eq!(c.material_at(DVec3::new(1e300, 0.0, 0.5), 0), 0);
    /// ```
    #[must_use]
    pub fn material_at(&self, p: DVec3, own: usize) -> usize {
        let (u, v) = self.axes;
        let (a, b) = (
            (p.dot(u) / self.size).floor(),
            (p.dot(v) / self.size).floor(),
        );
        // a + b is a whole number: odd when its low bit is set. Beyond 2⁵³ every double is
        // even, and a NaN is neither (as (a + b) mod 2 = 1 says, without fmod's loop).
        let s = a + b;
        if s.abs() < 9_007_199_254_740_992.0 && (s as i64) & 1 == 1 {
            self.other
        } else {
            own
        }
    }
}

/// A built light, with its colour.
#[derive(Debug, Clone)]
pub enum TraceLight {
    /// A point, distant or spot source.
    Single(crate::light::Light, [f64; 3]),
    /// An extended source as its sample points (each a [`crate::light::Light::Point`]).
    Area(Vec<crate::light::Light>, [f64; 3]),
}

impl TraceLight {
    fn area(points: Vec<PointLight>, colour: [f64; 3]) -> Self {
        TraceLight::Area(
            points.into_iter().map(crate::light::Light::Point).collect(),
            colour,
        )
    }

    /// The light's sources: itself, or an extended source's sample points (point sources).
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 4, "height": 4 },
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } },
    ///   "lights": [ { "type": "point", "position": [0,3,0], "intensity": [1, 0.5, 0.25] },
    ///     { "type": "rect", "corner": [0,4,0], "edge_u": [1,0,0], "edge_v": [0,0,1],
    ///       "intensity": 2, "samples": 4 } ],
    ///   "objects": [] }"#)?;
    /// let scene = spec.build()?;
    /// assert_eq!(scene.lights[0].sources().len(), 1);
    /// assert_eq!(scene.lights[1].sources().len(), 4); // its 4 sample points
    /// assert_eq!(scene.lights[0].colour(), [1.0, 0.5, 0.25]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn sources(&self) -> &[crate::light::Light] {
        match self {
            TraceLight::Single(light, _) => std::slice::from_ref(light),
            TraceLight::Area(points, _) => points,
        }
    }

    /// The light's colour: each channel's intensity over the source's (see [`TraceLight::sources`]).
    #[must_use]
    pub fn colour(&self) -> [f64; 3] {
        match self {
            TraceLight::Single(_, c) | TraceLight::Area(_, c) => *c,
        }
    }
}

/// A scene ready to render.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Background colour.
    pub background: [f64; 3],
    /// Ambient light.
    pub ambient: [f64; 3],
    /// Maximum depth of the ray tree.
    pub max_depth: usize,
    /// Materials.
    pub materials: Vec<TraceMaterial>,
    /// Lights.
    pub lights: Vec<TraceLight>,
    /// Objects.
    pub objects: Vec<Object>,
    /// How rays find the objects: a flat list, or a BVH over the bounded ones.
    pub(crate) index: ObjectIndex,
}

/// The objects a ray must test: the unbounded ones (planes, unclipped quadrics) always, the
/// bounded ones through a BVH when there are enough of them for it to pay
/// ([`BVH_FROM_SPHERES`], [`BVH_FROM`]), else in a flat list.
#[derive(Debug, Clone)]
pub(crate) struct ObjectIndex {
    /// Objects with no finite box, tested by every ray.
    pub(crate) unbounded: Vec<usize>,
    /// Objects with a box, in the BVH's index order.
    pub(crate) bounded: Vec<usize>,
    /// The hierarchy over `bounded`, or `None`: test them all.
    pub(crate) bvh: Option<Bvh>,
    /// Without a BVH, the bounded spheres side by side (tested in one tight loop), and
    /// `sphere_objects[i]` the object of sphere i; `bounded` then holds the other objects.
    pub(crate) spheres: SphereList,
    /// The object of each of `spheres`.
    pub(crate) sphere_objects: Vec<usize>,
}

/// The number of bounded objects other than spheres (triangles, tori, clipped quadrics, each
/// tested on its own in the flat list) from which the BVH is used. Measured in instructions
/// (callgrind, one thread), before spheres had their own list: for random spheres spread out
/// (160 × 120, depth 2) tested one by one the BVH is cheaper from 2 objects on (11.2 M against
/// 12.4 M at 2, 17.2 M against 40.6 M at 16); for `four-spheres.json`, four large spheres
/// filling the view, it cost 3.5 % more than the list. So the list stays up to 4 of them.
pub const BVH_FROM: usize = 5;

/// The number of bounded spheres from which the BVH is used. The flat list tests spheres four
/// at a time ([`SphereList`]), and `luz study tracer`'s scale sweep (random spheres on a sheet,
/// 128 × 96, depth 2, medians of timed frames, three runs) finds it faster than the BVH up to
/// 32 spheres (0.97 ms against 1.01–1.14 ms per frame), level at 40 and 48, and slower from 64
/// (1.68–1.71 ms against 1.32–1.33 ms).
pub const BVH_FROM_SPHERES: usize = 40;

impl ObjectIndex {
    /// The index of `objects`: a BVH when at least `bvh_from` of them are bounded, or with
    /// `None` the tracer's own rule: at least [`BVH_FROM_SPHERES`] bounded spheres or
    /// [`BVH_FROM`] other bounded objects.
    pub(crate) fn new(objects: &[Object], bvh_from: Option<usize>) -> Self {
        let mut unbounded = Vec::new();
        let mut bounded = Vec::new();
        let mut boxes = Vec::new();
        for (k, o) in objects.iter().enumerate() {
            match o.surface.bounds() {
                Some(b) => {
                    bounded.push(k);
                    boxes.push(b);
                }
                None => unbounded.push(k),
            }
        }
        let sphere_count = bounded
            .iter()
            .filter(|&&k| matches!(objects[k].surface, Surface::Sphere(_)))
            .count();
        let wanted = match bvh_from {
            Some(n) => bounded.len() >= n,
            None => sphere_count >= BVH_FROM_SPHERES || bounded.len() - sphere_count >= BVH_FROM,
        };
        let bvh = wanted.then(|| Bvh::build(&boxes));
        let mut spheres = SphereList::default();
        let mut sphere_objects = Vec::new();
        if bvh.is_none() {
            bounded.retain(|&k| match &objects[k].surface {
                Surface::Sphere(s) => {
                    spheres.push(s);
                    sphere_objects.push(k);
                    false
                }
                _ => true,
            });
        }
        Self {
            unbounded,
            bounded,
            bvh,
            spheres,
            sphere_objects,
        }
    }
}

impl Scene {
    /// The same scene with a BVH from `bvh_from` bounded objects on, of any kind (0: always,
    /// `usize::MAX`: never), for measuring where the hierarchy pays.
    #[must_use]
    pub fn with_bvh_from(mut self, bvh_from: usize) -> Self {
        self.index = ObjectIndex::new(&self.objects, Some(bvh_from));
        self
    }

    /// Whether the scene's bounded objects are searched through a BVH.
    #[must_use]
    pub fn uses_bvh(&self) -> bool {
        self.index.bvh.is_some()
    }
}

fn invalid(location: String, problem: Texts) -> Error {
    Error::invalid(location, problem)
}

/// A problem in both languages.
fn bi(en: impl Into<String>, pt: impl Into<String>) -> Texts {
    Texts {
        en: en.into(),
        pt: pt.into(),
    }
}

/// Colour components as the user's language writes them.
fn components(v: &[f64]) -> Texts {
    Texts::by(|l| l.vector(v))
}

fn relocate(location: String, e: Error) -> Error {
    match e {
        Error::Invalid {
            location: l,
            problem,
        } => Error::invalid(
            Texts::by(|lang| format!("{location}.{}", l.get(lang))),
            problem,
        ),
        other => invalid(location, Texts::by(|lang| other.message(lang))),
    }
}

/// The triangles of an OBJ text, scaled then translated: smooth ones where the file gives a
/// normal per vertex and `smooth` is set. Errors: a malformed file, a non-finite scale or
/// coordinate, no triangle at all.
fn mesh_shapes(text: &str, scale: f64, translate: DVec3, smooth: bool) -> Result<Vec<Surface>> {
    let scale = crate::error::positive("scale", scale)?;
    if !translate.is_finite() {
        return Err(invalid(
            "translate".into(),
            bi(
                "expected finite coordinates",
                "esperadas coordenadas finitas",
            ),
        ));
    }
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| {
        let e = e.to_string();
        invalid(
            String::new(),
            bi(
                format!("not a valid OBJ file: {e}"),
                format!("não é um arquivo OBJ válido: {e}"),
            ),
        )
    })?;
    let mut shapes = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let vertex = |i: u32| {
            let k = 3 * i as usize;
            DVec3::new(
                f64::from(m.positions[k]),
                f64::from(m.positions[k + 1]),
                f64::from(m.positions[k + 2]),
            ) * scale
                + translate
        };
        let normal = |i: u32| {
            let k = 3 * i as usize;
            DVec3::new(
                f64::from(m.normals[k]),
                f64::from(m.normals[k + 1]),
                f64::from(m.normals[k + 2]),
            )
        };
        let has_normals = smooth && m.normals.len() == m.positions.len();
        let count = (m.positions.len() / 3) as u32;
        if m.indices.iter().any(|i| *i >= count) {
            return Err(invalid(
                String::new(),
                bi(
                    "a face names a vertex the file does not have",
                    "uma face cita um vértice que o arquivo não tem",
                ),
            ));
        }
        for tri in m.indices.chunks_exact(3) {
            let v = [vertex(tri[0]), vertex(tri[1]), vertex(tri[2])];
            if !v.iter().all(|p| p.is_finite()) {
                return Err(invalid(
                    String::new(),
                    bi("a vertex is not finite", "um vértice não é finito"),
                ));
            }
            // A degenerate triangle has no plane: skip it (a mesh may hold a few).
            if (v[1] - v[0]).cross(v[2] - v[0]).length_squared() == 0.0 {
                continue;
            }
            let n = has_normals.then(|| [normal(tri[0]), normal(tri[1]), normal(tri[2])]);
            shapes.push(match n {
                Some(n) if n.iter().all(|x| x.length_squared() > 0.0 && x.is_finite()) => {
                    Surface::SmoothTriangle(v, n)
                }
                _ => Surface::Triangle(v),
            });
        }
    }
    if shapes.is_empty() {
        return Err(invalid(
            String::new(),
            bi("the mesh has no triangle", "a malha não tem triângulos"),
        ));
    }
    Ok(shapes)
}

/// Splits a colour into a unit RGB colour and an intensity scale (for the scalar light models).
fn intensity_rgb(c: &Color, loc: &str) -> Result<(f64, [f64; 3])> {
    let rgb = c.rgb();
    if rgb.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
        let c = components(&rgb);
        return Err(invalid(
            loc.into(),
            bi(
                format!("intensity = {}: expected finite values ≥ 0", c.en),
                format!("intensity = {}: esperados valores finitos ≥ 0", c.pt),
            ),
        ));
    }
    let scale = rgb.iter().cloned().fold(0.0, f64::max);
    if scale == 0.0 {
        Ok((0.0, [0.0; 3]))
    } else {
        Ok((scale, rgb.map(|v| v / scale)))
    }
}

impl SceneSpec {
    /// Reads a scene from JSON. Errors name the line, column and field.
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// assert!(SceneSpec::from_json("{}").unwrap_err().to_string().contains("camera"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self> {
        crate::report::messages::from_json_at(text, bi("scene file", "arquivo da cena"))
    }

    /// Checks everything and builds the scene: the camera; every material's coefficients
    /// (k in [0, 1], exponent ≥ 0, mirror + transparency ≤ 1, ior > 0); every light; every object
    /// (a radius > 0, a valid Q, a known material). Errors name the object or field.
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
    ///   "materials": { "m": { "color": 0.8, "kd": 0.9 } },
    ///   "lights": [], "objects": [ { "type": "sphere", "center": [0,0,0], "radius": -1,
    ///   "material": "m" } ] }"#)?;
    /// assert!(spec.build().unwrap_err().to_string().contains("objects[0]"));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn build(&self) -> Result<Scene> {
        self.build_with_meshes(&BTreeMap::new())
    }

    /// The OBJ files the scene's meshes name, as written (relative to the scene file).
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
    ///   "objects": [ { "type": "mesh", "obj": "ball.obj", "material": "m" } ] }"#)?;
    /// assert_eq!(spec.mesh_files(), vec!["ball.obj"]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn mesh_files(&self) -> Vec<&str> {
        self.objects
            .iter()
            .filter_map(|o| match o {
                ObjectSpec::Mesh { obj, .. } => Some(obj.as_str()),
                _ => None,
            })
            .collect()
    }

    /// [`SceneSpec::build`] with the text of each mesh's OBJ file, by the name the scene gives
    /// it (the caller reads the files: the library does no I/O). Errors: those of `build`, a
    /// mesh whose text is missing or malformed, a mesh with no triangle.
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// use std::collections::BTreeMap;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
    ///   "objects": [ { "type": "mesh", "obj": "tri.obj", "material": "m" } ] }"#)?;
    /// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    /// let scene = spec.build_with_meshes(&BTreeMap::from([("tri.obj".to_string(), obj.to_string())]))?;
    /// assert_eq!(scene.objects.len(), 1);
    /// assert!(spec.build().is_err()); // the mesh's text was not given
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn build_with_meshes(&self, meshes: &BTreeMap<String, String>) -> Result<Scene> {
        self.camera.validate()?;
        if self.max_depth > 64 {
            let d = self.max_depth;
            return Err(invalid(
                "max_depth".into(),
                bi(
                    format!("= {d} (expected at most 64)"),
                    format!("= {d} (esperado no máximo 64)"),
                ),
            ));
        }
        let materials = self
            .materials
            .iter()
            .map(|(name, m)| m.build(name))
            .collect::<Result<Vec<_>>>()?;
        let lights = self
            .lights
            .iter()
            .enumerate()
            .map(|(k, l)| l.build(k))
            .collect::<Result<Vec<_>>>()?;
        let mut objects = Vec::new();
        for (k, o) in self.objects.iter().enumerate() {
            o.build(&format!("objects[{k}]"), &materials, meshes, &mut objects)?;
        }
        let colour = |c: &Color, loc: &str| -> Result<[f64; 3]> {
            let v = c.rgb();
            if v.iter().all(|x| x.is_finite() && *x >= 0.0) {
                Ok(v)
            } else {
                let c = components(&v);
                Err(invalid(
                    loc.into(),
                    bi(
                        format!("= {} (expected finite values ≥ 0)", c.en),
                        format!("= {} (esperados valores finitos ≥ 0)", c.pt),
                    ),
                ))
            }
        };
        Ok(Scene {
            camera: self.camera,
            background: colour(&self.background, "background")?,
            ambient: colour(&self.ambient, "ambient")?,
            max_depth: self.max_depth,
            materials,
            lights,
            index: ObjectIndex::new(&objects, None),
            objects,
        })
    }
}

impl MaterialSpec {
    /// The material named `name`, checked: k in [0, 1] and exponent ≥ 0 (the local model's),
    /// a colour in [0, 1], mirror and transparency weights in [0, 1] whose sum is at most 1,
    /// ior > 0. Errors name `materials.NAME` and the field.
    fn build(&self, name: &str) -> Result<TraceMaterial> {
        let m = self;
        let loc = format!("materials.{name}");
        let local =
            Material::new(m.ka, m.kd, m.ks, m.exponent).map_err(|e| relocate(loc.clone(), e))?;
        let color = m.color.rgb();
        if color
            .iter()
            .any(|c| !(c.is_finite() && (0.0..=1.0).contains(c)))
        {
            let c = components(&color);
            return Err(invalid(
                loc,
                bi(
                    format!("color = {}: expected values in [0, 1]", c.en),
                    format!("color = {}: esperados valores em [0, 1]", c.pt),
                ),
            ));
        }
        for (field, v) in [("mirror", m.mirror), ("transparency", m.transparency)] {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(invalid(
                    format!("{loc}.{field}"),
                    Texts::by(|l| {
                        format!(
                            "= {} ({})",
                            l.num(v),
                            l.pick("expected a weight in [0, 1]", "esperado um peso em [0, 1]")
                        )
                    }),
                ));
            }
        }
        if m.mirror + m.transparency > 1.0 {
            return Err(invalid(
                loc,
                bi(
                    "mirror + transparency > 1 would create light",
                    "mirror + transparency > 1 criaria luz",
                ),
            ));
        }
        crate::error::positive("ior", m.ior).map_err(|e| relocate(loc.clone(), e))?;
        Ok(TraceMaterial {
            name: name.to_string(),
            color,
            local,
            model: m.model,
            mirror: m.mirror,
            transparency: m.transparency,
            ior: m.ior,
            fresnel: m.fresnel,
        })
    }
}

impl LightSpec {
    /// Light k of the scene, checked (samples from 1 to 4096, and each light's own
    /// preconditions); an extended source becomes its sample points, seeded by k. Errors name
    /// `lights[k]`.
    fn build(&self, k: usize) -> Result<TraceLight> {
        let l = self;
        let loc = format!("lights[{k}]");
        let samples = match l {
            LightSpec::Rect { samples, .. } | LightSpec::Disc { samples, .. } => *samples,
            _ => 1,
        };
        if !(1..=4096).contains(&samples) {
            return Err(invalid(
                format!("{loc}.samples"),
                bi(
                    format!("= {samples} (expected 1 to 4096)"),
                    format!("= {samples} (esperado de 1 a 4096)"),
                ),
            ));
        }
        let wrap = |e: Error| relocate(loc.clone(), e);
        Ok(match l {
            LightSpec::Point {
                position,
                intensity,
                attenuation,
            } => {
                let (s, c) = intensity_rgb(intensity, &loc)?;
                TraceLight::Single(
                    crate::light::Light::Point(
                        PointLight::new(*position, s, *attenuation).map_err(wrap)?,
                    ),
                    c,
                )
            }
            LightSpec::Distant {
                direction,
                intensity,
            } => {
                let (s, c) = intensity_rgb(intensity, &loc)?;
                TraceLight::Single(
                    crate::light::Light::Distant(DistantLight::new(*direction, s).map_err(wrap)?),
                    c,
                )
            }
            LightSpec::Spot {
                position,
                axis,
                aperture,
                exponent,
                intensity,
                attenuation,
            } => {
                let (s, c) = intensity_rgb(intensity, &loc)?;
                let spot = SpotLight::new(
                    *position,
                    *axis,
                    aperture.to_radians(),
                    *exponent,
                    s,
                    *attenuation,
                )
                .map_err(wrap)?;
                TraceLight::Single(crate::light::Light::Spot(spot), c)
            }
            LightSpec::Rect {
                corner,
                edge_u,
                edge_v,
                intensity,
                samples,
                attenuation,
            } => {
                let (s, c) = intensity_rgb(intensity, &loc)?;
                let shape = AreaShape::Rectangle {
                    corner: *corner,
                    edge_u: *edge_u,
                    edge_v: *edge_v,
                };
                let area = AreaLight::new(shape, s, *attenuation).map_err(wrap)?;
                TraceLight::area(area.point_lights(*samples, k as u64).map_err(wrap)?, c)
            }
            LightSpec::Disc {
                center,
                normal,
                radius,
                intensity,
                samples,
                attenuation,
            } => {
                let (s, c) = intensity_rgb(intensity, &loc)?;
                let shape = AreaShape::Disc {
                    center: *center,
                    normal: *normal,
                    radius: *radius,
                };
                let area = AreaLight::new(shape, s, *attenuation).map_err(wrap)?;
                TraceLight::area(area.point_lights(*samples, k as u64).map_err(wrap)?, c)
            }
        })
    }
}

/// The built materials, found by name.
struct Materials<'a>(&'a [TraceMaterial]);

impl Materials<'_> {
    /// The index of the material called `name`; the error names `LOC.material` and lists the
    /// defined ones.
    fn find(&self, loc: &str, name: &str) -> Result<usize> {
        self.0.iter().position(|m| m.name == name).ok_or_else(|| {
            let names = self
                .0
                .iter()
                .map(|m| m.name.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            invalid(
                format!("{loc}.material"),
                bi(
                    format!("{name:?} is not defined (materials: {names})"),
                    format!("{name:?} não está definido (materiais: {names})"),
                ),
            )
        })
    }
}

/// A `bounds` or `clip` box, checked: finite, min ≤ max. The error names `LOC.FIELD`.
fn clip_box(b: &Option<BoxSpec>, loc: &str, field: &str) -> Result<Option<(DVec3, DVec3)>> {
    match b {
        None => Ok(None),
        Some(b) if b.min.is_finite() && b.max.is_finite() && b.min.cmple(b.max).all() => {
            Ok(Some((b.min, b.max)))
        }
        Some(_) => Err(invalid(
            format!("{loc}.{field}"),
            bi("expected finite min ≤ max", "esperados min ≤ max finitos"),
        )),
    }
}

impl ObjectSpec {
    /// Builds the object at `loc` (`objects[k]`) into `objects`: one object, or a mesh's
    /// triangles (its OBJ text from `meshes`). Checks each kind's preconditions (a radius > 0, a
    /// unit-able normal, a triangle with area, a valid Q, R > r > 0, a known material). Errors
    /// name `loc` and the field.
    fn build(
        &self,
        loc: &str,
        materials: &[TraceMaterial],
        meshes: &BTreeMap<String, String>,
        objects: &mut Vec<Object>,
    ) -> Result<()> {
        let materials = Materials(materials);
        let o = self;
        let wrap = |e: Error| relocate(loc.to_string(), e);
        let bx = |b: &Option<BoxSpec>, field: &str| clip_box(b, loc, field);
        if let ObjectSpec::Mesh {
            obj,
            material,
            scale,
            translate,
            smooth,
        } = o
        {
            let m = materials.find(loc, material)?;
            let text = meshes.get(obj).ok_or_else(|| {
                invalid(
                    format!("{loc}.obj"),
                    bi(
                        format!("{obj:?} was not loaded (read the file and pass its text)"),
                        format!("{obj:?} não foi carregado (leia o arquivo e passe seu texto)"),
                    ),
                )
            })?;
            for shape in mesh_shapes(text, *scale, *translate, *smooth)
                .map_err(|e| relocate(format!("{loc}.obj"), e))?
            {
                objects.push(Object {
                    surface: shape,
                    material: m,
                    checker: None,
                });
            }
            return Ok(());
        }
        let mut plane_checker = None;
        let (surface, material) = match o {
            ObjectSpec::Sphere {
                center,
                radius,
                material,
            } => (
                Surface::Sphere(Sphere::new(*center, *radius).map_err(wrap)?),
                materials.find(loc, material)?,
            ),
            ObjectSpec::Plane {
                point,
                normal,
                material,
                bounds,
                checker,
            } => {
                let n = crate::error::unit("normal", *normal).map_err(wrap)?;
                if !point.is_finite() {
                    return Err(invalid(
                        format!("{loc}.point"),
                        bi(
                            "expected finite coordinates",
                            "esperadas coordenadas finitas",
                        ),
                    ));
                }
                plane_checker = match checker {
                    None => None,
                    Some(c) => {
                        crate::error::positive("size", c.size)
                            .map_err(|e| relocate(format!("{loc}.checker"), e))?;
                        Some(Checker {
                            other: materials.find(&format!("{loc}.checker"), &c.material)?,
                            size: c.size,
                            axes: n.any_orthonormal_pair(),
                        })
                    }
                };
                (
                    Surface::Plane {
                        point: *point,
                        normal: n,
                        bounds: bx(bounds, "bounds")?,
                    },
                    materials.find(loc, material)?,
                )
            }
            ObjectSpec::Triangle { a, b, c, material } => {
                if (*b - *a).cross(*c - *a).length_squared() == 0.0
                    || !(a.is_finite() && b.is_finite() && c.is_finite())
                {
                    return Err(invalid(
                        loc.into(),
                        bi(
                            "the triangle is degenerate (zero area) or not finite",
                            "o triângulo é degenerado (área zero) ou não finito",
                        ),
                    ));
                }
                (
                    Surface::Triangle([*a, *b, *c]),
                    materials.find(loc, material)?,
                )
            }
            ObjectSpec::Quadric {
                shape,
                center,
                size,
                q,
                clip,
                material,
            } => {
                let quadric = quadric_of(shape.as_deref(), *center, size, q.as_deref(), loc)?;
                (
                    Surface::Quadric(quadric, bx(clip, "clip")?),
                    materials.find(loc, material)?,
                )
            }
            ObjectSpec::Torus {
                center,
                major,
                minor,
                material,
            } => {
                let big = crate::error::positive("major", *major).map_err(wrap)?;
                let small = crate::error::positive("minor", *minor).map_err(wrap)?;
                if small >= big || !center.is_finite() {
                    return Err(invalid(
                        loc.into(),
                        bi(
                            "expected a finite centre and minor < major",
                            "esperados um centro finito e minor < major",
                        ),
                    ));
                }
                (
                    Surface::Torus(*center, big, small),
                    materials.find(loc, material)?,
                )
            }
            ObjectSpec::Mesh { .. } => unreachable!("meshes are expanded above"),
        };
        objects.push(Object {
            surface,
            material,
            checker: plane_checker,
        });
        Ok(())
    }
}

/// The quadric of a `quadric` object: its 16 coefficients `q` row by row, or a named `shape`
/// with `center` and `size` (defaults 1). Errors name `LOC.q` or `LOC.shape`.
fn quadric_of(
    shape: Option<&str>,
    center: DVec3,
    size: &[f64],
    q: Option<&[f64]>,
    loc: &str,
) -> Result<Quadric> {
    match (q, shape) {
        (Some(q), _) => {
            let arr: [f64; 16] = q.try_into().map_err(|_| {
                invalid(
                    format!("{loc}.q"),
                    bi(
                        format!("has {} numbers (expected 16)", q.len()),
                        format!("tem {} números (esperados 16)", q.len()),
                    ),
                )
            })?;
            Quadric::new(DMat4::from_cols_array(&arr).transpose())
                .map_err(|e| relocate(loc.to_string(), e))
        }
        (None, Some(name)) => {
            let s = |i: usize| size.get(i).copied().unwrap_or(1.0);
            match name {
                    "sphere" => Quadric::sphere(center, s(0)),
                    "ellipsoid" => Quadric::ellipsoid(center, DVec3::new(s(0), s(1), s(2))),
                    "cylinder" => Quadric::cylinder(center, s(0)),
                    "cone" => Quadric::cone(center, s(0).to_radians()),
                    "paraboloid" => Quadric::paraboloid(center, s(0)),
                    "hyperboloid" => Quadric::hyperboloid(center, s(0), s(1)),
                    other => {
                        return Err(invalid(
                            format!("{loc}.shape"),
                            bi(
                                format!("{other:?} is unknown (sphere, ellipsoid, cylinder, cone, paraboloid, hyperboloid)"),
                                format!("{other:?} é desconhecida (sphere, ellipsoid, cylinder, cone, paraboloid, hyperboloid)"),
                            ),
                        ));
                    }
                }
                .map_err(|e| relocate(loc.to_string(), e))
        }
        (None, None) => Err(invalid(
            loc.into(),
            bi(
                "a quadric needs \"shape\" or \"q\"",
                "uma quádrica precisa de \"shape\" ou \"q\"",
            ),
        )),
    }
}
