//! The quadric family: the textbook roots (−b ± √(b² − ac))/a against the stable pair
//! c/q, q/a, each solved in the world frame (the world matrix M⁻ᵀQM⁻¹) and in the quadric's own
//! frame ([`FramedQuadric`], as pbrt keeps shapes in object space). The case: a unit cylinder
//! turned 0.7 rad about x, and a ray from 0.5 off its axis at an angle ε from it (10⁻¹ to
//! 10⁻¹²), which meets the wall at t = √0.75 / sin ε. The error is |t − t_ref| / t_ref with
//! t_ref in double-double from the world ray and the cylinder's rotation.

use super::dd::Dd;
use super::interleaved_ns_per_call;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::intersect::Ray;
use crate::intersect::quadric::{FramedQuadric, Quadric};
use crate::report::{Lang, Texts};
use crate::rng::SplitMix64;
use glam::{DMat4, DVec3};
use std::hint::black_box;

/// The angles ε between the ray and the axis.
pub const ANGLES: [f64; 12] = [
    1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12,
];

const TURN: f64 = 0.7;

/// The textbook root ahead from a, b, c of a t² + 2b t + c.
fn naive_ahead([a, b, c]: [f64; 3]) -> Option<f64> {
    let disc = b * b - a * c;
    if a == 0.0 || disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    [(-b - s) / a, (-b + s) / a]
        .into_iter()
        .filter(|t| *t > 0.0 && t.is_finite())
        .reduce(f64::min)
}

/// The root ahead in double-double: the cylinder x_l² + y_l² = 1 with x_l = x,
/// y_l = cos θ · y + sin θ · z (θ = 0.7, cos and sin as their f64 values).
fn reference(o: DVec3, d: DVec3) -> Option<f64> {
    let (c, s) = (Dd::from(TURN.cos()), Dd::from(TURN.sin()));
    let (ox, dx) = (Dd::from(o.x), Dd::from(d.x));
    let oy = c * Dd::from(o.y) + s * Dd::from(o.z);
    let dy = c * Dd::from(d.y) + s * Dd::from(d.z);
    let a = dx * dx + dy * dy;
    let b = ox * dx + oy * dy;
    let cc = ox * ox + oy * oy - Dd::from(1.0);
    let disc = b * b - a * cc;
    if disc.is_negative() {
        return None;
    }
    let sq = disc.sqrt();
    let q = if b.is_negative() {
        -(b - sq)
    } else {
        -(b + sq)
    };
    [(cc / q).to_f64(), (q / a).to_f64()]
        .into_iter()
        .filter(|t| *t > 0.0)
        .reduce(f64::min)
}

fn relative(found: Option<f64>, reference: Option<f64>) -> f64 {
    match (found, reference) {
        (Some(t), Some(r)) => ((t - r) / r).abs().min(1.0),
        (None, None) => 0.0,
        _ => 1.0,
    }
}

/// Runs the study.
///
/// ```
/// let t = luz::study::quadric::study(3);
/// assert_eq!(t.rows.len(), 4 * luz::study::quadric::ANGLES.len());
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "quadric",
        [
            "ray–quadric near a rotated cylinder's axis: textbook and stable roots, world and local frame",
            "raio–quádrica perto do eixo de um cilindro girado: raízes de livro e estáveis, referencial do mundo e local",
        ],
        vec![
            label("method"),
            label("frame"),
            accuracy("angle_to_axis"),
            accuracy("relative_error_t"),
            timing("ns_per_test"),
            timing("ns_hit_record"),
        ],
    );
    let local = Quadric::cylinder(DVec3::ZERO, 1.0).expect("unit cylinder");
    let framed = FramedQuadric::new(local, DMat4::from_rotation_x(TURN)).expect("rotation");
    let world = framed.world().expect("rotation");
    let rotate = DMat4::from_rotation_x(TURN);
    // Timing: 4096 rays from points inside the cylinder in random directions.
    let mut rng = SplitMix64(0x0A0D);
    let rays: Vec<Ray> = (0..4096)
        .map(|_| {
            let o = DVec3::new(rng.next_unit() - 0.5, rng.next_unit() - 0.5, 0.0);
            let d = DVec3::new(
                rng.next_unit() - 0.5,
                rng.next_unit() - 0.5,
                rng.next_unit() - 0.5,
            );
            Ray::new(rotate.transform_point3(o), rotate.transform_vector3(d)).expect("non-zero")
        })
        .collect();
    let (rays, world_ref, framed_ref) = (&rays, &world, &framed);
    // The t-only tests, then the stable ones with the hit record (point and normal).
    let mut wn = || {
        for r in rays {
            black_box(naive_ahead(world_ref.coefficients(black_box(r))));
        }
    };
    let mut ws = || {
        for r in rays {
            black_box(world_ref.nearest_t(black_box(r), 0.0));
        }
    };
    let mut ln = || {
        for r in rays {
            black_box(framed_ref.coefficients(black_box(r)).and_then(naive_ahead));
        }
    };
    let mut ls = || {
        for r in rays {
            black_box(framed_ref.nearest_t(black_box(r), 0.0));
        }
    };
    let mut wh = || {
        for r in rays {
            black_box(world_ref.intersect(black_box(r), 0.0, f64::INFINITY, None));
        }
    };
    let mut lh = || {
        for r in rays {
            black_box(framed_ref.intersect(black_box(r), 0.0, f64::INFINITY));
        }
    };
    let ns = interleaved_ns_per_call(
        rays.len(),
        reps,
        &mut [&mut wn, &mut ws, &mut ln, &mut ls, &mut wh, &mut lh],
    );
    let methods = [
        ("textbook", "world"),
        ("stable", "world"),
        ("textbook", "local"),
        ("stable", "local"),
    ];
    for (k, (method, frame)) in methods.iter().enumerate() {
        for &eps in &ANGLES {
            let o_l = DVec3::new(0.5, 0.0, 0.0);
            let d_l = DVec3::new(0.0, eps.sin(), eps.cos());
            let ray = Ray::new(rotate.transform_point3(o_l), rotate.transform_vector3(d_l))
                .expect("unit");
            let found = match k {
                0 => naive_ahead(world.coefficients(&ray)),
                1 => world.nearest_t(&ray, 0.0),
                2 => framed.coefficients(&ray).and_then(naive_ahead),
                _ => framed.nearest_t(&ray, 0.0),
            };
            let record = match k {
                1 => ns[4],
                3 => ns[5],
                _ => f64::NAN,
            };
            t.push(vec![
                (*method).into(),
                (*frame).into(),
                eps.into(),
                relative(found, reference(ray.origin, ray.direction)).into(),
                ns[k].into(),
                record.into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "relative error of t against the ray's angle to the axis",
            "angle_to_axis",
            "relative_error_t",
            &["method", "frame"],
        )
        .log(true, true)
        .floor("10⁻⁶", 1e-6),
    );
    t.charts.push(
        Chart::new(
            "worst error against cost",
            "ns_per_test",
            "relative_error_t",
            &["method", "frame"],
        )
        .log(false, true)
        .pareto(),
    );
    let err = t.numbers("relative_error_t");
    let m = ANGLES.len();
    let first_fail = |k: usize, l: Lang| {
        (0..m)
            .find(|&i| err[k * m + i] > 1e-6)
            .map_or(l.pick("never", "nunca").to_string(), |i| {
                format!(
                    "{} ε = {}",
                    l.pick("from", "a partir de"),
                    l.num_to(ANGLES[i], 2)
                )
            })
    };
    // The methods' and frames' names as the sentences say them.
    let named = |method: &str, frame: &str, l: Lang| match l {
        Lang::En => format!("{method} roots, {frame} frame"),
        Lang::Pt => format!(
            "raízes {}, referencial {}",
            if method == "stable" {
                "estáveis"
            } else {
                "de livro"
            },
            if frame == "world" {
                "do mundo"
            } else {
                "local"
            }
        ),
    };
    t.findings = methods
        .iter()
        .enumerate()
        .map(|(k, (method, frame))| {
            Texts::by(|l| {
                let (cost, fail, at8) = (l.num_to(ns[k], 2), first_fail(k, l), l.num_to(err[k * m + 7], 2));
                match l {
                    Lang::En => format!(
                        "{}: {cost} ns per test (t only); error above 10⁻⁶ {fail}; at ε = 10⁻⁸ the error is {at8}",
                        named(method, frame, l)
                    ),
                    Lang::Pt => format!(
                        "{}: {cost} ns por teste (só t); erro acima de 10⁻⁶ {fail}; com ε = 10⁻⁸ o erro é {at8}",
                        named(method, frame, l)
                    ),
                }
            })
        })
        .collect();
    // How far down in ε each method keeps 10⁻⁶.
    let reach = |k: usize| (0..m).take_while(|&i| err[k * m + i] <= 1e-6).count();
    let best = (0..4).max_by(|a, b| reach(*a).cmp(&reach(*b)).then(ns[*b].total_cmp(&ns[*a])));
    if let Some(k) = best {
        let down_to = ANGLES[reach(k).max(1) - 1];
        t.findings.insert(
            0,
            Texts::by(|l| {
                let (name, cost, eps) = (named(methods[k].0, methods[k].1, l), l.num_to(ns[k], 2), l.num_to(down_to, 2));
                match l {
                    Lang::En => format!(
                        "fastest meeting 10⁻⁶ down to the smallest angle: {name}, {cost} ns per test (t only), down to ε = {eps}; below that the world ray's own rounding (10⁻¹⁶ in a unit direction) is a relative error of 10⁻¹⁶/ε in the angle, which no frame recovers"
                    ),
                    Lang::Pt => format!(
                        "o mais rápido dentro de 10⁻⁶ até o menor ângulo: {name}, {cost} ns por teste (só t), até ε = {eps}; abaixo disso o próprio arredondamento do raio no mundo (10⁻¹⁶ numa direção unitária) é um erro relativo de 10⁻¹⁶/ε no ângulo, que nenhum referencial recupera"
                    ),
                }
            }),
        );
    }
    t
}
