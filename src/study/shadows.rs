//! The shadows family (§6.8): the shadow map at resolutions 64² to 1024² and depth biases 0 to
//! 0.3, and Crow's shadow volumes, against shadow rays. A thin wall (0.05 × 1 × 2) stands on a
//! floor, facing a light that is low (15° above the floor, 6 away), where acne is worst; an
//! eye 96 × 96 pixels looks at the floor. On the floor's pixels: **acne** is the fraction lit
//! by the shadow ray but dark by the method (the floor shadowing itself), **leak** the fraction
//! dark by the ray but lit by the method (Peter Panning: a bias beyond the wall's thickness
//! lets the light through at its foot; or coarse texels at the shadow's edge).

use super::table::{Chart, Table, accuracy, label, timing};
use crate::camera::Camera;
use crate::intersect::Ray;
use crate::intersect::triangle::watertight;
use crate::report::{Lang, Texts};
use crate::shadow::{ShadowMap, ShadowVolume, in_shadow};
use glam::DVec3;

/// The shadow-map resolutions.
pub const RESOLUTIONS: [usize; 5] = [64, 128, 256, 512, 1024];
/// The depth biases (world units; the scene is about 10 across).
pub const BIASES: [f64; 5] = [0.0, 1e-3, 1e-2, 0.1, 0.3];

fn light_position() -> DVec3 {
    let a = 15f64.to_radians();
    DVec3::new(6.0 * a.cos(), 6.0 * a.sin(), 1.0)
}

fn cube() -> Vec<Vec<DVec3>> {
    // A wall 0.05 thick, 1 high, 2 wide, facing the light: thin, so that a bias beyond its
    // thickness lets the light through it at its foot (Peter Panning).
    let (lo, hi) = (DVec3::new(-0.025, 0.0, -1.0), DVec3::new(0.025, 1.0, 1.0));
    let c = |x: bool, y: bool, z: bool| {
        DVec3::new(
            if x { hi.x } else { lo.x },
            if y { hi.y } else { lo.y },
            if z { hi.z } else { lo.z },
        )
    };
    vec![
        vec![
            c(false, false, false),
            c(true, false, false),
            c(true, true, false),
            c(false, true, false),
        ],
        vec![
            c(false, false, true),
            c(false, true, true),
            c(true, true, true),
            c(true, false, true),
        ],
        vec![
            c(false, false, false),
            c(false, true, false),
            c(false, true, true),
            c(false, false, true),
        ],
        vec![
            c(true, false, false),
            c(true, false, true),
            c(true, true, true),
            c(true, true, false),
        ],
        vec![
            c(false, true, false),
            c(true, true, false),
            c(true, true, true),
            c(false, true, true),
        ],
        vec![
            c(false, false, false),
            c(false, false, true),
            c(true, false, true),
            c(true, false, false),
        ],
    ]
}

fn triangles(quads: &[Vec<DVec3>]) -> Vec<[DVec3; 3]> {
    quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect()
}

fn floor() -> Vec<DVec3> {
    let s = 6.0;
    vec![
        DVec3::new(-s, 0.0, -s),
        DVec3::new(-s, 0.0, s),
        DVec3::new(s, 0.0, s),
        DVec3::new(s, 0.0, -s),
    ]
}

/// The floor points the eye sees (not hidden by the cube), and whether each is lit by a shadow
/// ray.
fn floor_points() -> Vec<(DVec3, bool)> {
    let eye = Camera::new(
        DVec3::new(-1.0, 5.0, 6.0),
        DVec3::new(0.5, 0.0, 0.0),
        DVec3::Y,
        55.0,
        96,
        96,
    )
    .expect("a valid camera");
    let occluder = triangles(&cube());
    let light = light_position();
    let mut out = Vec::new();
    for y in 0..96 {
        for x in 0..96 {
            let ray = eye.ray(x as f64 + 0.5, y as f64 + 0.5);
            if ray.direction.y >= 0.0 {
                continue;
            }
            let t_floor = -ray.origin.y / ray.direction.y;
            let p = ray.at(t_floor);
            if p.x.abs() > 6.0 || p.z.abs() > 6.0 {
                continue;
            }
            let blocked = |r: &Ray, t_max: f64| {
                occluder
                    .iter()
                    .any(|t| watertight(r, t[0], t[1], t[2], 1e-9).is_some_and(|h| h.t < t_max))
            };
            if blocked(&ray, t_floor) {
                continue; // the eye sees the cube here
            }
            let to_light = light - p;
            let shadow = Ray::new(p + DVec3::Y * 1e-9, to_light).expect("light above");
            out.push((p, !blocked(&shadow, 1.0)));
        }
    }
    out
}

fn light_camera(resolution: usize) -> Camera {
    Camera::new(
        light_position(),
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::Y,
        100.0,
        resolution,
        resolution,
    )
    .expect("a valid camera")
}

/// Runs the study (`reps` timed frames per setting, at most 5).
///
/// ```
/// let t = luz::study::shadows::study(1);
/// assert_eq!(t.rows.len(), 5 * 5 + 1);
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "shadows",
        [
            "the shadow map by resolution and bias, and shadow volumes, against shadow rays",
            "o mapa de sombras por resolução e viés, e os volumes de sombra, contra raios de sombra",
        ],
        vec![
            label("method"),
            accuracy("resolution"),
            accuracy("bias"),
            accuracy("acne_rate"),
            accuracy("leak_rate"),
            accuracy("misclassified_rate"),
            timing("seconds_per_frame"),
        ],
    );
    let reps = reps.clamp(1, 5);
    let points = floor_points();
    let mut scene = triangles(&cube());
    scene.extend(triangles(&[floor()]));
    let n = points.len() as f64;
    let rates = |lit: &[bool]| {
        let acne = points
            .iter()
            .zip(lit)
            .filter(|((_, r), m)| *r && !**m)
            .count() as f64
            / n;
        let leak = points
            .iter()
            .zip(lit)
            .filter(|((_, r), m)| !*r && **m)
            .count() as f64
            / n;
        (acne, leak)
    };
    let time = |f: &mut dyn FnMut() -> Vec<bool>| super::timed(reps, f);
    for &res in &RESOLUTIONS {
        for &bias in &BIASES {
            let (s, lit) = time(&mut || {
                let map =
                    ShadowMap::render(&light_camera(res), 0.1, 50.0, &scene).expect("valid map");
                points.iter().map(|(p, _)| map.is_lit(*p, bias)).collect()
            });
            let (acne, leak) = rates(&lit);
            t.push(vec![
                "shadow_map".into(),
                (res as f64).into(),
                bias.into(),
                acne.into(),
                leak.into(),
                (acne + leak).into(),
                s.into(),
            ]);
        }
    }
    let (s, lit) = time(&mut || {
        let light = light_position();
        let volumes: Vec<ShadowVolume> = cube()
            .iter()
            .filter_map(|q| ShadowVolume::new(light, q, 100.0).ok())
            .collect();
        let eye = DVec3::new(-1.0, 5.0, 6.0);
        points
            .iter()
            .map(|(p, _)| !in_shadow(&volumes, eye, *p))
            .collect()
    });
    let (acne, leak) = rates(&lit);
    t.push(vec![
        "shadow_volumes".into(),
        f64::NAN.into(),
        f64::NAN.into(),
        acne.into(),
        leak.into(),
        (acne + leak).into(),
        s.into(),
    ]);
    t.charts.push(
        Chart::new(
            "shadow map: misclassified floor pixels against resolution, by bias",
            "resolution",
            "misclassified_rate",
            &["method", "bias"],
        )
        .log(true, false)
        .only("method", "shadow_map"),
    );
    t.charts.push(
        Chart::new(
            "misclassified against time per frame",
            "seconds_per_frame",
            "misclassified_rate",
            &["method"],
        )
        .log(true, false)
        .pareto_of_settings(),
    );
    let acne = t.numbers("acne_rate");
    let leak = t.numbers("leak_rate");
    let mis = t.numbers("misclassified_rate");
    let secs = t.numbers("seconds_per_frame");
    let b = BIASES.len();
    let best = (0..RESOLUTIONS.len() * b)
        .min_by(|x, y| mis[*x].total_cmp(&mis[*y]))
        .unwrap_or(0);
    let v = RESOLUTIONS.len() * b;
    let (acne64, acne1024) = (100.0 * acne[0], 100.0 * acne[(RESOLUTIONS.len() - 1) * b]);
    let leaks = 100.0 * leak[(RESOLUTIONS.len() - 1) * b + b - 1];
    let (res, bias) = (RESOLUTIONS[best / b], BIASES[best % b]);
    let (best_mis, best_ms) = (100.0 * mis[best], secs[best] * 1e3);
    let (vol_mis, vol_ms) = (100.0 * mis[v], secs[v] * 1e3);
    t.findings = vec![
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 2);
            match l {
                Lang::En => format!(
                    "no bias: acne on {} % of the floor at 64², {} % at 1024² (the floor at 15° shadows itself); bias 0.3: leaks on {} % (Peter Panning: the wall is 0.05 thick)",
                    n(acne64.round()), n(acne1024.round()), n(leaks)
                ),
                Lang::Pt => format!(
                    "sem viés: acne em {} % do piso com 64², {} % com 1024² (o piso a 15° sombreia a si mesmo); viés 0,3: vazamentos em {} % (Peter Panning: a parede tem 0,05 de espessura)",
                    n(acne64.round()), n(acne1024.round()), n(leaks)
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "best shadow map: {res}² with bias {}: {} % misclassified, {} ms per frame",
                    n(bias), n(best_mis), n(best_ms)
                ),
                Lang::Pt => format!(
                    "melhor mapa de sombras: {res}² com viés {}: {} % mal classificados, {} ms por quadro",
                    n(bias), n(best_mis), n(best_ms)
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "shadow volumes: {} % misclassified (exact up to rounding at the volumes' faces), {} ms per frame",
                    n(vol_mis), n(vol_ms)
                ),
                Lang::Pt => format!(
                    "volumes de sombra: {} % mal classificados (exatos até o arredondamento nas faces dos volumes), {} ms por quadro",
                    n(vol_mis), n(vol_ms)
                ),
            }
        }),
        Texts {
            en: "no map meets 10⁻⁶ of the pixels: texels are finite; the volumes do, and cost no map".into(),
            pt: "nenhum mapa fica dentro de 10⁻⁶ dos pixels: os texels são finitos; os volumes ficam, e não custam mapa algum".into(),
        },
    ];
    t
}
