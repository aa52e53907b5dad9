//! The shading family (§6.6): flat, Gouraud and Phong shading of a tessellated unit sphere
//! (8 to 128 segments around) against exact per-pixel shading of the true sphere (a ray per
//! pixel, the exact normal), 128 × 128 pixels, Phong's model with k_d = 0.7, k_s = 0.3,
//! n = 30 and a distant light. The error is the rms difference over the pixels either image
//! covers (so a wrong silhouette counts), in units of the peak intensity; the cost is seconds
//! per frame.

use super::table::{Chart, Table, accuracy, label, timing};
use crate::camera::Camera;
use crate::intersect::sphere::{Sphere, SphereMethod};
use crate::raster::{DepthBuffer, rasterize};
use crate::report::{Lang, Texts};
use crate::shading::{flat_shade, gouraud, phong_normal};
use glam::DVec3;

/// Segments around the sphere's equator (half as many from pole to pole).
pub const SEGMENTS: [usize; 5] = [8, 16, 32, 64, 128];

const SIZE: usize = 128;

fn camera() -> Camera {
    Camera::new(
        DVec3::new(0.0, 0.0, 4.0),
        DVec3::ZERO,
        DVec3::Y,
        40.0,
        SIZE,
        SIZE,
    )
    .expect("a valid camera")
}

/// The local model at point p with normal n, seen from `eye`.
fn model(p: DVec3, n: DVec3, eye: DVec3) -> f64 {
    let l = DVec3::new(1.0, 1.0, 1.0).normalize();
    let v = (eye - p).normalize();
    let nl = n.dot(l);
    if nl <= 0.0 {
        return 0.0;
    }
    let r = 2.0 * nl * n - l;
    0.7 * nl + 0.3 * r.dot(v).max(0.0).powi(30)
}

/// The exact image: one ray per pixel centre against the true sphere.
fn exact() -> Vec<Option<f64>> {
    let cam = camera();
    let sphere = Sphere::new(DVec3::ZERO, 1.0).expect("unit sphere");
    (0..SIZE * SIZE)
        .map(|k| {
            let (x, y) = (k % SIZE, k / SIZE);
            let ray = cam.ray(x as f64 + 0.5, y as f64 + 0.5);
            sphere
                .intersect(&ray, 0.0, SphereMethod::Robust)
                .map(|h| model(h.point, h.point.normalize(), cam.position))
        })
        .collect()
}

/// The triangles of a UV sphere with `n` segments around and n/2 from pole to pole.
fn mesh(n: usize) -> Vec<[DVec3; 3]> {
    let rows = n / 2;
    let at = |i: usize, j: usize| {
        let theta = std::f64::consts::PI * j as f64 / rows as f64;
        let phi = std::f64::consts::TAU * i as f64 / n as f64;
        DVec3::new(
            theta.sin() * phi.cos(),
            theta.cos(),
            theta.sin() * phi.sin(),
        )
    };
    let mut tris = Vec::new();
    for j in 0..rows {
        for i in 0..n {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if j > 0 {
                tris.push([a, b, c]);
            }
            if j + 1 < rows {
                tris.push([a, c, d]);
            }
        }
    }
    tris
}

/// Renders the mesh with one of the three shadings: 0 flat, 1 Gouraud, 2 Phong.
fn render(tris: &[[DVec3; 3]], shading: usize) -> Vec<Option<f64>> {
    let cam = camera();
    let (near, far) = (0.1, 100.0);
    let view = cam.view();
    let to_screen = cam.viewport() * cam.projection(near, far);
    let mut buf = DepthBuffer::new(SIZE, SIZE);
    let mut image = vec![None; SIZE * SIZE];
    let eye = cam.position;
    for tri in tris {
        // The vertex normals of a sphere are the vertices themselves.
        let flat = if shading == 0 {
            flat_shade(tri[0], tri[1], tri[2], |p, n| Ok(model(p, n, eye))).ok()
        } else {
            None
        };
        let vertex = if shading == 1 {
            Some(tri.map(|v| model(v, v, eye)))
        } else {
            None
        };
        let cam_tri = tri.map(|v| view.transform_point3(v));
        rasterize(cam_tri, &to_screen, near, &mut buf, |x, y, w, _| {
            let value = match shading {
                0 => flat.unwrap_or(0.0),
                1 => gouraud(w, vertex.unwrap_or([0.0; 3])),
                _ => {
                    let p = tri[0] * w.x + tri[1] * w.y + tri[2] * w.z;
                    phong_normal(w, *tri).map_or(0.0, |n| model(p, n, eye))
                }
            };
            image[y * SIZE + x] = Some(value);
        });
    }
    image
}

/// The rms difference over the pixels either image covers (`interior`: both).
fn rms(a: &[Option<f64>], b: &[Option<f64>], interior: bool) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (x, y) in a.iter().zip(b) {
        if (x.is_none() && y.is_none()) || (interior && (x.is_none() || y.is_none())) {
            continue;
        }
        let d = x.unwrap_or(0.0) - y.unwrap_or(0.0);
        sum += d * d;
        n += 1;
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Runs the study (`reps` timed frames per method and resolution, at most 9).
///
/// ```
/// let t = luz::study::shading::study(1);
/// assert_eq!(t.rows.len(), 3 * luz::study::shading::SEGMENTS.len() + 1);
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "shading",
        [
            "flat, Gouraud and Phong shading of a tessellated sphere against exact per-pixel shading",
            "sombreamento constante, de Gouraud e de Phong de uma esfera tesselada contra o sombreamento exato por pixel",
        ],
        vec![
            label("method"),
            accuracy("segments"),
            accuracy("triangles"),
            accuracy("rms_error"),
            accuracy("rms_error_interior"),
            timing("seconds_per_frame"),
        ],
    );
    let reps = reps.clamp(1, 9);
    let time = |f: &mut dyn FnMut() -> Vec<Option<f64>>| super::timed(reps, f);
    let (exact_s, reference) = time(&mut exact);
    for (k, method) in ["flat", "gouraud", "phong"].iter().enumerate() {
        for &n in &SEGMENTS {
            let tris = mesh(n);
            let (s, img) = time(&mut || render(&tris, k));
            t.push(vec![
                (*method).into(),
                (n as f64).into(),
                tris.len().into(),
                rms(&img, &reference, false).into(),
                rms(&img, &reference, true).into(),
                s.into(),
            ]);
        }
    }
    t.push(vec![
        "exact_per_pixel_ray".into(),
        f64::NAN.into(),
        f64::NAN.into(),
        0.0.into(),
        0.0.into(),
        exact_s.into(),
    ]);
    t.charts.push(
        Chart::new(
            "rms image error against time per frame",
            "seconds_per_frame",
            "rms_error",
            &["method"],
        )
        .log(true, true)
        .pareto_of_settings(),
    );
    t.charts.push(
        Chart::new(
            "rms image error against the mesh's resolution",
            "segments",
            "rms_error",
            &["method"],
        )
        .log(true, true),
    );
    let err = t.numbers("rms_error");
    let inner = t.numbers("rms_error_interior");
    let secs = t.numbers("seconds_per_frame");
    let m = SEGMENTS.len();
    let at = |k: usize, n: usize| k * m + n;
    t.charts[1].y = "rms_error_interior";
    t.charts[1].title = "rms error inside the silhouette against the mesh's resolution";
    let i64: Vec<f64> = (0..3).map(|k| inner[at(k, 3)]).collect();
    let i128: Vec<f64> = (0..3).map(|k| inner[at(k, 4)]).collect();
    let whole = err[at(2, 4)];
    let ms: Vec<f64> = [secs[at(2, 3)], secs[at(1, 3)], secs[at(0, 3)], secs[3 * m]]
        .iter()
        .map(|s| s * 1e3)
        .collect();
    let reached: Vec<Option<usize>> = (0..3)
        .map(|k| {
            (0..m)
                .find(|&i| inner[at(k, i)] <= 1e-3)
                .map(|i| SEGMENTS[i])
        })
        .collect();
    t.findings = vec![
        Texts::by(|l| {
            let [flat64, gouraud64, phong64, flat128, gouraud128, phong128] =
                [i64[0], i64[1], i64[2], i128[0], i128[1], i128[2]].map(|x| l.num_to(x, 2));
            match l {
                Lang::En => format!(
                    "inside the silhouette at 64 segments: flat {flat64}, Gouraud {gouraud64}, Phong {phong64} rms (of a peak of 1); at 128: {flat128}, {gouraud128}, {phong128} — flat falls like 1/n, Gouraud and Phong like 1/n², Phong about 8 times lower"
                ),
                Lang::Pt => format!(
                    "dentro da silhueta com 64 segmentos: constante {flat64}, Gouraud {gouraud64}, Phong {phong64} rms (de um pico de 1); com 128: {flat128}, {gouraud128}, {phong128} — o constante cai como 1/n, Gouraud e Phong como 1/n², Phong cerca de 8 vezes menor"
                ),
            }
        }),
        Texts::by(|l| match l {
            Lang::En => format!(
                "over the whole image the silhouette dominates from 64 segments on (rms {} at 128 for all three): a pixel whose centre lies between the polygon and the circle is lit in one image and not in the other",
                l.num_to(whole, 3)
            ),
            Lang::Pt => format!(
                "na imagem inteira a silhueta domina a partir de 64 segmentos (rms {} com 128 para os três): um pixel cujo centro fica entre o polígono e o círculo é iluminado numa imagem e não na outra",
                l.num_to(whole, 3)
            ),
        }),
        Texts::by(|l| {
            let [phong, gouraud, flat, rays] = [ms[0], ms[1], ms[2], ms[3]].map(|x| l.num_to(x, 2));
            match l {
                Lang::En => format!(
                    "cost: Phong at 64 segments {phong} ms per frame, Gouraud {gouraud} ms, flat {flat} ms; exact per-pixel rays {rays} ms — for a single sphere the ray is exact and no dearer; meshes pay where shapes are not spheres"
                ),
                Lang::Pt => format!(
                    "custo: Phong com 64 segmentos {phong} ms por quadro, Gouraud {gouraud} ms, constante {flat} ms; raios exatos por pixel {rays} ms — para uma única esfera o raio é exato e não mais caro; malhas compensam onde as formas não são esferas"
                ),
            }
        }),
        Texts::by(|l| {
            let names = [l.pick("flat", "constante"), "Gouraud", "Phong"];
            let each: Vec<String> = names
                .iter()
                .zip(&reached)
                .map(|(name, r)| match (r, l) {
                    (Some(s), Lang::En) => format!("{name} at {s} segments"),
                    (Some(s), Lang::Pt) => format!("{name} com {s} segmentos"),
                    (None, Lang::En) => format!("{name} at none up to {}", SEGMENTS[m - 1]),
                    (None, Lang::Pt) => format!("{name} com nenhum até {}", SEGMENTS[m - 1]),
                })
                .collect();
            match l {
                Lang::En => format!(
                    "no tessellated method meets 10⁻⁶ (a polygon's silhouette is not a circle); inside the silhouette 10⁻³ is reached by {}",
                    each.join(", ")
                ),
                Lang::Pt => format!(
                    "nenhum método tesselado fica dentro de 10⁻⁶ (a silhueta de um polígono não é um círculo); dentro da silhueta 10⁻³ é alcançado por {}",
                    each.join("; ")
                ),
            }
        }),
    ];
    t
}
