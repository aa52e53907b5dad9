//! A small Whitted ray tracer (§6.4, §6.7, §6.8) built from the library's own functions: the
//! intersections of [`crate::intersect`], the lights of [`crate::light`], the local models of
//! [`crate::local`] and the Fresnel weights and ray directions of [`crate::optics`].
//!
//! The ray tree of §6.4: at each hit the local model is evaluated for every light whose shadow
//! ray is unobstructed (§6.8), and a reflected and a refracted ray are followed, to
//! `max_depth` levels (default 4; §6.8 says three to four suffice):
//!
//! colour = k_a I_A C + Σ_lights visible (k_d (N·L) C + k_s f_s) I_light + k_r colour(R) + k_t colour(T),
//!
//! with C the material's colour. For a transparent material with `fresnel`, k_r and k_t of its
//! transparent part are the Fresnel reflectance and transmittance at the hit (total internal
//! reflection sends everything to the reflected ray); a mirror adds its fixed weight to k_r.
//! A shadow ray through transparent objects carries the product of their transparencies (light
//! passes, unbent: a simplification); an opaque object blocks it. A secondary ray starts at
//! the hit point moved off the surface along the normal, to the side it leaves by, by
//! 1e-7 (1 + |P|∞): never a bare epsilon on t, so surfaces do not shadow themselves. On a
//! Phong-shaded triangle the shadow and reflected rays start from the point lifted to the
//! curved surface its vertex normals describe ([`Surface::leaving_point`]), so that a shadow
//! ray towards a light low over that surface does not meet the next triangle.
//!
//! Pixels are sampled on an S × S stratified grid (jitter from a SplitMix64 stream seeded by the
//! pixel's index), so the image does not depend on how rows are shared among threads.
//!
//! Rays find objects through [`scene::Scene`]'s index: the unbounded surfaces (planes,
//! unclipped quadrics) are tested by every ray, the bounded ones in a flat list (spheres four
//! at a time) and through a BVH ([`crate::intersect::bvh`]) from [`scene::BVH_FROM_SPHERES`]
//! spheres or [`scene::BVH_FROM`] other bounded objects on.
//! Each test is the surface's t-only [`Surface::basic_intersect`]; the hit record is built
//! once, for the nearest ([`Surface::interaction`]).

pub mod explain;
pub mod scene;

use crate::error::Result;
use crate::image::Image;
use crate::intersect::surface::Surface;
use crate::intersect::{Interval, Ray, spawn_ray};
use crate::light::Incidence;
use crate::local;
use crate::optics::{self, Refraction};
use crate::rng::SplitMix64;
use glam::DVec3;
use rayon::prelude::*;
use scene::Scene;
use serde::Serialize;

/// Counts of the rays cast, by kind.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct RayCounts {
    /// Rays from the eye.
    pub primary: u64,
    /// Rays towards lights.
    pub shadow: u64,
    /// Reflected rays.
    pub reflected: u64,
    /// Refracted rays.
    pub refracted: u64,
}

impl RayCounts {
    /// All rays.
    ///
    /// ```
    /// use luz::trace::RayCounts;
    /// let c = RayCounts { primary: 1, shadow: 2, reflected: 3, refracted: 4 };
    /// assert_eq!(c.total(), 10);
    /// ```
    pub fn total(&self) -> u64 {
        self.primary + self.shadow + self.reflected + self.refracted
    }

    fn add(&mut self, o: &RayCounts) {
        self.primary += o.primary;
        self.shadow += o.shadow;
        self.reflected += o.reflected;
        self.refracted += o.refracted;
    }
}

/// Render settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RenderOptions {
    /// Samples per pixel side (S × S per pixel), at least 1.
    pub samples: usize,
    /// Override of the scene's maximum depth.
    pub max_depth: Option<usize>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            samples: 1,
            max_depth: None,
        }
    }
}

/// A hit on an object of the scene.
#[derive(Debug, Clone, Copy)]
struct SurfaceHit {
    t: f64,
    point: DVec3,
    /// Unit normal facing the incoming ray.
    normal: DVec3,
    /// Where the rays that leave on the normal's side (shadow, reflected) start from, before
    /// `spawn_ray`'s offset: `point`, or on a Phong-shaded triangle the point lifted to the
    /// curved surface ([`Surface::leaving_point`]).
    leaving: DVec3,
    front_face: bool,
    object: usize,
    material: usize,
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: [f64; 3], k: f64) -> [f64; 3] {
    a.map(|x| x * k)
}

fn mul(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// What the ray tree does at each node, for a [`Recorder`]: the tracer reports these and
/// computes nothing for them.
pub(crate) enum Event<'a> {
    /// The ray hit nothing: the background's colour.
    Background { colour: [f64; 3] },
    /// The nearest hit.
    Hit {
        object: usize,
        surface: &'a Surface,
        material: &'a str,
        t: f64,
        point: DVec3,
        normal: DVec3,
        front_face: bool,
    },
    /// A light's shadow ray is blocked.
    Shadowed { to_light: DVec3 },
    /// A light's contribution through its shadow ray.
    Lit {
        to_light: DVec3,
        intensity: f64,
        n_dot_l: f64,
        diffuse: f64,
        specular: f64,
        term: [f64; 3],
    },
    /// The Fresnel weights of a transparent hit.
    Weights {
        n1: f64,
        n2: f64,
        cos_i: f64,
        reflectance: f64,
        kr: f64,
        kt: f64,
    },
    /// A reflected ray is followed.
    Reflected { weight: f64, direction: DVec3 },
    /// A refracted ray is followed.
    Refracted { weight: f64, direction: DVec3 },
    /// The colour a node returns.
    Returned { colour: [f64; 3] },
}

/// Receives the ray tree's events at their depth. Rendering uses `()`, which records nothing
/// and costs nothing; `--explain` uses [`explain`]'s recorder.
pub(crate) trait Recorder {
    fn record(&mut self, depth: usize, event: Event<'_>);
}

impl Recorder for () {
    #[inline(always)]
    fn record(&mut self, _: usize, _: Event<'_>) {}
}

impl Scene {
    /// The hit record of object k at a t that [`Scene::hit_t`] found, with its material: the
    /// checker's where it has one.
    fn record(&self, k: usize, ray: &Ray, t: f64) -> Option<SurfaceHit> {
        let o = &self.objects[k];
        let Some(hit) = &o.surface.interaction(ray, t) else {
            return None;
        };
        let material = match &o.checker {
            Some(c) => c.material_at(hit.point, o.material),
            None => o.material,
        };
        Some(SurfaceHit {
            t: hit.t,
            point: hit.point,
            normal: hit.normal,
            leaving: o.surface.leaving_point(hit.point, hit.normal),
            front_face: hit.front_face,
            object: k,
            material,
        })
    }

    /// The parameter of the nearest hit on object k in (0, t_max), without building the hit
    /// record: what the nearest-object search and shadow rays need.
    fn hit_t(&self, k: usize, ray: &Ray, t_max: f64) -> Option<f64> {
        self.objects[k]
            .surface
            .basic_intersect(ray, Interval::up_to(t_max))
    }

    fn nearest(&self, ray: &Ray) -> Option<SurfaceHit> {
        let index = &self.index;
        let mut best: Option<(f64, usize)> = None;
        for &k in &index.unbounded {
            let t_max = best.map_or(f64::INFINITY, |b| b.0);
            if let Some(t) = self.hit_t(k, ray, t_max) {
                best = Some((t, k));
            }
        }
        match &index.bvh {
            Some(bvh) => {
                let t_max = best.map_or(f64::INFINITY, |b| b.0);
                if let Some((t, i)) = bvh.nearest(ray, t_max, |i, limit| {
                    self.hit_t(index.bounded[i], ray, limit)
                }) {
                    best = Some((t, index.bounded[i]));
                }
            }
            None => {
                let t_max = best.map_or(f64::INFINITY, |b| b.0);
                if let Some((t, i)) = index.spheres.nearest(ray, t_max) {
                    best = Some((t, index.sphere_objects[i]));
                }
                for &k in &index.bounded {
                    let t_max = best.map_or(f64::INFINITY, |b| b.0);
                    if let Some(t) = self.hit_t(k, ray, t_max) {
                        best = Some((t, k));
                    }
                }
            }
        }
        let (t, k) = best?;
        self.record(k, ray, t)
    }

    /// The fraction of light that reaches the end of a shadow ray: 0 behind an opaque object,
    /// the product of the transparencies of the transparent objects in the way otherwise
    /// (they let light through without bending it: a simplification of Whitted's model).
    /// `from` is the object the ray leaves: not tested if it is flat ([`Surface::is_flat`]).
    fn transmission(&self, ray: &Ray, t_max: f64, from: usize) -> f64 {
        let mut through = 1.0;
        // Multiplies in object k's transparency; false once the light is blocked.
        let mut met = |k: usize| {
            through *= self.materials[self.objects[k].material].transparency;
            through != 0.0
        };
        let index = &self.index;
        let skip_from = self.objects[from].surface.is_flat();
        let hits = |k: usize| !(skip_from && k == from) && self.hit_t(k, ray, t_max).is_some();
        if !index.unbounded.iter().all(|&k| !hits(k) || met(k)) {
            return 0.0;
        }
        match &index.bvh {
            Some(bvh) => bvh.for_each_along(ray, t_max, |i| {
                let k = index.bounded[i];
                !hits(k) || met(k)
            }),
            None => {
                let mut blocked = false;
                index.spheres.for_each_hit(ray, t_max, |i| {
                    blocked = !met(index.sphere_objects[i]);
                    !blocked
                });
                if blocked {
                    return 0.0;
                }
                for &k in &index.bounded {
                    if hits(k) && !met(k) {
                        break;
                    }
                }
            }
        }
        through
    }

    /// Calls `each` with every light sample at the point: (incidence, colour of the light).
    fn for_each_light(&self, p: DVec3, mut each: impl FnMut(&Incidence, [f64; 3])) {
        for l in &self.lights {
            let colour = l.colour();
            for source in l.sources() {
                // One call of `each`, so that it is inlined here, and the incidence borrowed
                // where it lies: moving it out of the `Result` would copy it through memory.
                if let Ok(i) = &source.incidence(p) {
                    each(i, colour);
                }
            }
        }
    }

    fn trace<R: Recorder>(
        &self,
        ray: &Ray,
        depth: usize,
        max_depth: usize,
        counts: &mut RayCounts,
        rec: &mut R,
    ) -> [f64; 3] {
        let Some(hit) = &self.nearest(ray) else {
            rec.record(
                depth,
                Event::Background {
                    colour: self.background,
                },
            );
            return self.background;
        };
        let m = &self.materials[hit.material];
        let n = hit.normal;
        let d = ray.direction.normalize();
        let v = -d;
        rec.record(
            depth,
            Event::Hit {
                object: hit.object,
                surface: &self.objects[hit.object].surface,
                material: &m.name,
                t: hit.t,
                point: hit.point,
                normal: n,
                front_face: hit.front_face,
            },
        );
        let mut colour = scale(mul(self.ambient, m.color), m.local.ka);
        self.for_each_light(hit.point, |inc, light_colour| {
            if inc.intensity == 0.0 || n.dot(inc.to_light) <= 0.0 {
                return;
            }
            counts.shadow += 1;
            let shadow = spawn_ray(hit.leaving, n, inc.to_light);
            let reach = inc.distance.map_or(f64::INFINITY, |dist| dist);
            let through = self.transmission(&shadow, reach, hit.object);
            if through == 0.0 {
                rec.record(
                    depth + 1,
                    Event::Shadowed {
                        to_light: inc.to_light,
                    },
                );
                return;
            }
            let Ok(c) = &local::incidence_contribution(&m.local, inc, n, v, m.model) else {
                return;
            };
            let term = scale(
                mul(
                    add(scale(m.color, c.diffuse), [c.specular; 3]),
                    light_colour,
                ),
                through,
            );
            rec.record(
                depth + 1,
                Event::Lit {
                    to_light: inc.to_light,
                    intensity: inc.intensity,
                    n_dot_l: c.n_dot_l,
                    diffuse: c.diffuse,
                    specular: c.specular,
                    term,
                },
            );
            colour = add(colour, term);
        });
        if depth < max_depth {
            let mut kr = m.mirror;
            let mut kt = 0.0;
            let mut refracted = None;
            if m.transparency > 0.0 {
                let (n1, n2) = if hit.front_face {
                    (1.0, m.ior)
                } else {
                    (m.ior, 1.0)
                };
                let cos_i = n.dot(v).clamp(0.0, 1.0);
                let r = if m.fresnel {
                    optics::fresnel_reflectance(n1, n2, cos_i).unwrap_or(1.0)
                } else {
                    0.0
                };
                match optics::refract(d, n, n1, n2) {
                    Ok(Refraction::Transmitted(t)) => {
                        if m.fresnel {
                            kr += m.transparency * r;
                            kt = m.transparency * (1.0 - r);
                        } else {
                            kt = m.transparency;
                        }
                        refracted = Some(t);
                    }
                    _ => kr += m.transparency, // total internal reflection: all to the reflected ray
                }
                rec.record(
                    depth + 1,
                    Event::Weights {
                        n1,
                        n2,
                        cos_i,
                        reflectance: r,
                        kr,
                        kt,
                    },
                );
            }
            if let (true, Ok(rd)) = (kr > 0.0, optics::reflect(d, n)) {
                counts.reflected += 1;
                let r = spawn_ray(hit.leaving, n, rd);
                rec.record(
                    depth + 1,
                    Event::Reflected {
                        weight: kr,
                        direction: rd,
                    },
                );
                let c = self.trace(&r, depth + 1, max_depth, counts, rec);
                colour = add(colour, scale(c, kr));
            }
            if let (Some(td), true) = (refracted, kt > 0.0) {
                counts.refracted += 1;
                let r = spawn_ray(hit.point, -n, td);
                rec.record(
                    depth + 1,
                    Event::Refracted {
                        weight: kt,
                        direction: td,
                    },
                );
                let c = self.trace(&r, depth + 1, max_depth, counts, rec);
                colour = add(colour, scale(c, kt));
            }
        }
        rec.record(depth, Event::Returned { colour });
        colour
    }

    /// The colour of the sample at image point (px, py) (pixel units from the top-left corner).
    fn sample(
        &self,
        rays: &crate::camera::PrimaryRays,
        px: f64,
        py: f64,
        max_depth: usize,
        counts: &mut RayCounts,
    ) -> [f64; 3] {
        counts.primary += 1;
        self.trace(&rays.ray(px, py), 0, max_depth, counts, &mut ())
    }

    /// Pixel (x, y) from its S × S jittered samples, S ≥ 2 (one sample per pixel goes through
    /// [`crate::camera::PrimaryRays::row`], a row at a time).
    fn jittered_pixel(
        &self,
        rays: &crate::camera::PrimaryRays,
        (x, y): (usize, usize),
        s: usize,
        max_depth: usize,
        counts: &mut RayCounts,
    ) -> [f64; 3] {
        let mut rng = SplitMix64((y * self.camera.width + x) as u64);
        let mut sum = [0.0; 3];
        for j in 0..s {
            for i in 0..s {
                let px = x as f64 + (i as f64 + rng.next_unit()) / s as f64;
                let py = y as f64 + (j as f64 + rng.next_unit()) / s as f64;
                sum = add(sum, self.sample(rays, px, py, max_depth, counts));
            }
        }
        scale(sum, 1.0 / (s * s) as f64)
    }

    /// The most rays a render can cast, before it starts: pixels × S² samples × (1 + the light
    /// samples, for shadow rays) × (1 + b + b² + … + b^depth), where b is 2 if some material is
    /// transparent (a reflected and a refracted ray per hit), 1 if some material only mirrors,
    /// 0 otherwise. A bound, not a forecast: most rays leave the scene sooner (the shipped
    /// four-spheres scene casts 2.4 million of its bound's 97 million). Saturates at +∞.
    ///
    /// ```
    /// use luz::trace::{scene::SceneSpec, RenderOptions};
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 10, "height": 10 }, "max_depth": 3,
    ///   "materials": { "glass": { "color": 1.0, "kd": 0.0, "transparency": 0.9, "ior": 1.5 } },
    ///   "lights": [ { "type": "distant", "direction": [0,0,-1], "intensity": 1 } ],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "glass" } ] }"#)?;
    /// let scene = spec.build()?;
    /// // 100 pixels × 1 sample × (1 + 1 light) × (1 + 2 + 4 + 8)
    /// assert_eq!(scene.worst_case_rays(&RenderOptions::default()), 3000.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn worst_case_rays(&self, opts: &RenderOptions) -> f64 {
        let depth = opts.max_depth.unwrap_or(self.max_depth);
        let b: f64 = if self.materials.iter().any(|m| m.transparency > 0.0) {
            2.0
        } else if self.materials.iter().any(|m| m.mirror > 0.0) {
            1.0
        } else {
            0.0
        };
        let tree: f64 = (0..=depth).map(|k| b.powi(k as i32)).sum();
        let light_samples: usize = self.lights.iter().map(|l| l.sources().len()).sum();
        let s = opts.samples.max(1) as f64;
        (self.camera.width * self.camera.height) as f64
            * s
            * s
            * (1.0 + light_samples as f64)
            * tree
    }

    /// Renders the scene: rows in parallel on the current rayon pool, `row_done` called after
    /// each row (for a progress bar). Returns the linear image and the rays cast. The image is
    /// the same whatever the number of threads. Errors: an image size the camera refuses.
    ///
    /// ```
    /// use luz::trace::{scene::SceneSpec, RenderOptions};
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 }, "background": 0.25,
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } },
    ///   "lights": [ { "type": "distant", "direction": [0,0,-1], "intensity": 1 } ],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
    /// let (image, counts) = spec.build()?.render(&RenderOptions::default(), &|_| {})?;
    /// assert_eq!(image.pixel(0, 0), [0.25; 3]); // the corner sees the background
    /// let c = image.pixel(4, 4)[0]; // near the centre, facing the light: N·L ≈ 0.98
    /// assert!(c > 0.95 && c <= 1.0);
    /// assert_eq!(counts.primary, 64);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn render(
        &self,
        opts: &RenderOptions,
        row_done: &(dyn Fn(usize) + Sync),
    ) -> Result<(Image, RayCounts)> {
        let (w, h) = (self.camera.width, self.camera.height);
        let mut image = Image::new(w, h)?;
        let total = self.rows_into(
            &self.all_rows(),
            image.pixels_mut(),
            opts,
            row_done,
            |row, out| out.copy_from_slice(row),
        );
        Ok((image, total))
    }

    /// The image as 8-bit RGB, row by row ([`crate::image::tone_map`] at `exposure`), without
    /// keeping the linear image: each row is tone-mapped as soon as it is traced, so the frame
    /// costs 3 bytes per pixel (and one linear row per thread). The same pixels as [`render`]'s.
    /// Errors: an image size the camera refuses.
    ///
    /// [`render`]: Scene::render
    ///
    /// ```
    /// use luz::trace::{scene::SceneSpec, RenderOptions};
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 }, "background": 0.25,
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } },
    ///   "lights": [ { "type": "distant", "direction": [0,0,-1], "intensity": 1 } ],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
    /// let scene = spec.build()?;
    /// let (rgb, _) = scene.render_rgb8(&RenderOptions::default(), &|_| {}, 1.0)?;
    /// let (image, _) = scene.render(&RenderOptions::default(), &|_| {})?;
    /// assert_eq!(rgb, image.to_rgb8(1.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn render_rgb8(
        &self,
        opts: &RenderOptions,
        row_done: &(dyn Fn(usize) + Sync),
        exposure: f64,
    ) -> Result<(Vec<u8>, RayCounts)> {
        Image::check_size(self.camera.width, self.camera.height)?;
        let map = crate::image::ToneMap::new(exposure);
        let mut rgb = vec![0; 3 * self.camera.width * self.camera.height];
        let total = self.rows_into(&self.all_rows(), &mut rgb, opts, row_done, |row, out| {
            map.apply_pixels_into(row, out)
        });
        Ok((rgb, total))
    }

    /// Rows `ys` of [`Scene::render_rgb8`]'s image, traced alone (in parallel): the same bytes
    /// as those rows of the whole frame, since every pixel is traced on its own. For checking a
    /// large image against the code without tracing all of it. Errors: an image size the
    /// camera refuses, a row outside the image.
    ///
    /// ```
    /// use luz::trace::{scene::SceneSpec, RenderOptions};
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 }, "background": 0.25,
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } },
    ///   "lights": [ { "type": "distant", "direction": [0,0,-1], "intensity": 1 } ],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
    /// let scene = spec.build()?;
    /// let (all, _) = scene.render_rgb8(&RenderOptions::default(), &|_| {}, 1.0)?;
    /// let rows = scene.render_rows_rgb8(&[2, 5], &RenderOptions::default(), 1.0)?;
    /// assert_eq!(rows[1], all[5 * 8 * 3..6 * 8 * 3]);
    /// assert!(scene.render_rows_rgb8(&[8], &RenderOptions::default(), 1.0).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn render_rows_rgb8(
        &self,
        ys: &[usize],
        opts: &RenderOptions,
        exposure: f64,
    ) -> Result<Vec<Vec<u8>>> {
        Image::check_size(self.camera.width, self.camera.height)?;
        if let Some(&y) = ys.iter().find(|&&y| y >= self.camera.height) {
            return Err(crate::error::Error::Domain {
                name: "row",
                value: y as f64,
                expected: "a row of the image",
            });
        }
        let map = crate::image::ToneMap::new(exposure);
        let row_len = 3 * self.camera.width;
        let mut rgb = vec![0; row_len * ys.len()];
        self.rows_into(ys, &mut rgb, opts, &|_| {}, |row, out| {
            map.apply_pixels_into(row, out)
        });
        Ok(rgb.chunks(row_len).map(<[u8]>::to_vec).collect())
    }

    /// Every row of the image, in order.
    fn all_rows(&self) -> Vec<usize> {
        (0..self.camera.height).collect()
    }

    /// Traces rows `ys` in parallel into `out`, cut into `ys.len()` equal rows: row i of `out`
    /// is `keep(traced row ys[i], that row of out)`, written as soon as the row is traced.
    fn rows_into<T: Send>(
        &self,
        ys: &[usize],
        out: &mut [T],
        opts: &RenderOptions,
        row_done: &(dyn Fn(usize) + Sync),
        keep: impl Fn(&[[f64; 3]], &mut [T]) + Sync,
    ) -> RayCounts {
        if ys.is_empty() {
            return RayCounts::default();
        }
        let w = self.camera.width;
        let max_depth = opts.max_depth.unwrap_or(self.max_depth);
        let rays = self.camera.rays();
        out.par_chunks_mut(out.len() / ys.len())
            .zip(ys)
            .map_init(
                // Per thread: a linear row, and a row of camera rays (overwritten by `row`).
                || (vec![[0.0; 3]; w], vec![rays.ray(0.5, 0.5); w]),
                |(row, primary), (out, &y)| {
                    let mut counts = RayCounts::default();
                    if opts.samples <= 1 {
                        rays.row(y, primary);
                        counts.primary += w as u64;
                        for (p, r) in row.iter_mut().zip(primary.iter()) {
                            *p = self.trace(r, 0, max_depth, &mut counts, &mut ());
                        }
                    } else {
                        for (x, p) in row.iter_mut().enumerate() {
                            *p = self.jittered_pixel(
                                &rays,
                                (x, y),
                                opts.samples,
                                max_depth,
                                &mut counts,
                            );
                        }
                    }
                    keep(row, out);
                    row_done(y);
                    counts
                },
            )
            .reduce(RayCounts::default, |mut a, b| {
                a.add(&b);
                a
            })
    }
}
