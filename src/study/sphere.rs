//! The sphere family: the chapter's, the textbook and the robust method, each in f32 and f64.
//!
//! - Accuracy against the distance: a unit sphere at distance D (D/r from 2 to 10⁸) in the
//!   direction (0.48, 0.6, 0.64) — off every axis, so that every component of a ray's direction
//!   carries the same relative rounding — and 64 rays from the origin aimed at points of its
//!   disc within 0.95 r of the centre; the error is the
//!   largest |t − t_ref| / r, with t_ref the near root in double-double ([`super::dd`]) from the
//!   very inputs the method gets (rounded to f32 for the f32 methods). The floors drawn are
//!   the rounding of the distance itself, 2⁻²⁴ D/r and 2⁻⁵³ D/r.
//! - Near tangency: 600 rays aimed at |b/r − 1| from 10⁻⁴ to 10⁻¹ (either side of the rim);
//!   the rate is the fraction whose hit-or-miss differs from the double-double reference's, for
//!   the method's own (rounded) inputs and for the f64 ray the caller meant.
//! - Cost: median ns per test on rays of which 44 % hit, the t-only test (the roots) apart from
//!   the full hit record (point and normal, f64 only).

use super::dd;
use super::table::{Chart, Table, accuracy, label, timing};
use super::{interleaved_ns_per_call, sphere_workload};
use crate::intersect::Ray;
use crate::intersect::sphere::{
    Roots, Sphere, SphereMethod, chapter_roots, naive_roots, robust_roots,
};
use crate::report::{Lang, Texts};
use crate::rng::SplitMix64;
use glam::DVec3;
use std::hint::black_box;

/// The distance ratios D/r of the sweep.
pub const RATIOS: [f64; 9] = [2.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8];

type Method<T> = fn([T; 3], [T; 3], [T; 3], T) -> Option<Roots<T>>;

/// The near root ahead that each method reports (the chapter's reading: the near root).
fn near<T: num_traits::Float + Into<f64>>(r: Option<Roots<T>>, chapter: bool) -> Option<f64> {
    let r = r?;
    if chapter {
        Some(r.near.into())
    } else {
        r.nearest_after(T::zero()).map(Into::into)
    }
}

/// The direction of the sphere's centre from the origin: off every axis, so that no component
/// of a ray's direction is small (and exact to more digits than the others).
const TOWARDS: DVec3 = DVec3::new(0.48, 0.6, 0.64);

/// The centre of the unit sphere at distance `dist`.
fn centre(dist: f64) -> [f64; 3] {
    (TOWARDS * dist).to_array()
}

/// Rays from the origin towards the unit sphere at distance `dist`, aimed at offsets `b` (in
/// radii) in its disc: unit directions in f64.
fn aimed(dist: f64, offsets: &[f64], rng: &mut SplitMix64) -> Vec<[f64; 3]> {
    let e1 = TOWARDS.any_orthonormal_vector();
    let e2 = TOWARDS.cross(e1);
    let c = DVec3::from(centre(dist));
    offsets
        .iter()
        .map(|b| {
            let phi = std::f64::consts::TAU * rng.next_unit();
            (c + b * (phi.cos() * e1 + phi.sin() * e2))
                .normalize()
                .to_array()
        })
        .collect()
}

/// (largest error / r, misclassified near the rim, against the f64 ray too, of) for one
/// method in f64 (the two rim counts are the same).
fn measure64(method: Method<f64>, chapter: bool, dist: f64) -> (f64, usize, usize, usize) {
    let c = centre(dist);
    let mut rng = SplitMix64(0x5FE5 ^ dist.to_bits());
    let offsets: Vec<f64> = (0..64).map(|_| 0.95 * rng.next_unit()).collect();
    let mut worst: f64 = 0.0;
    for d in aimed(dist, &offsets, &mut rng) {
        let reference = dd::sphere_roots([0.0; 3], d, c, 1.0).map(|r| r.0);
        worst = worst.max(error(near(method([0.0; 3], d, c, 1.0), chapter), reference));
    }
    let (wrong, of) = rim64(method, dist, &mut rng);
    (worst, wrong, wrong, of)
}

/// The same in f32: the inputs rounded to f32, the reference computed from the rounded inputs;
/// the second rim count compares with the f64 ray the caller meant (what the rounding of the
/// ray itself costs).
fn measure32(method: Method<f32>, chapter: bool, dist: f64) -> (f64, usize, usize, usize) {
    let c32 = centre(dist).map(|x| x as f32);
    let c = c32.map(f64::from);
    let mut rng = SplitMix64(0x5FE5 ^ dist.to_bits());
    let offsets: Vec<f64> = (0..64).map(|_| 0.95 * rng.next_unit()).collect();
    let mut worst: f64 = 0.0;
    for d in aimed(dist, &offsets, &mut rng) {
        let d32 = d.map(|x| x as f32);
        let reference = dd::sphere_roots([0.0; 3], d32.map(f64::from), c, 1.0).map(|r| r.0);
        worst = worst.max(error(
            near(method([0.0; 3], d32, c32, 1.0), chapter),
            reference,
        ));
    }
    let offsets = rim_offsets(&mut rng);
    let (mut wrong, mut wrong_meant) = (0, 0);
    for d in aimed(dist, &offsets, &mut rng) {
        let d32 = d.map(|x| x as f32);
        let found = method([0.0; 3], d32, c32, 1.0).is_some();
        let own = dd::sphere_roots([0.0; 3], d32.map(f64::from), c, 1.0).is_some();
        let meant = dd::sphere_roots([0.0; 3], d, centre(dist), 1.0).is_some();
        wrong += (found != own) as usize;
        wrong_meant += (found != meant) as usize;
    }
    (worst, wrong, wrong_meant, offsets.len())
}

fn rim_offsets(rng: &mut SplitMix64) -> Vec<f64> {
    (0..600)
        .map(|i| {
            let delta = 10f64.powf(-4.0 + 3.0 * rng.next_unit());
            if i % 2 == 0 { 1.0 + delta } else { 1.0 - delta }
        })
        .collect()
}

fn rim64(method: Method<f64>, dist: f64, rng: &mut SplitMix64) -> (usize, usize) {
    let c = centre(dist);
    let offsets = rim_offsets(rng);
    let wrong = aimed(dist, &offsets, rng)
        .iter()
        .filter(|d| {
            method([0.0; 3], **d, c, 1.0).is_some()
                != dd::sphere_roots([0.0; 3], **d, c, 1.0).is_some()
        })
        .count();
    (wrong, offsets.len())
}

/// |t − t_ref| / r; a hit where there is none, or a miss where there is one, counts as 1 (the
/// whole radius).
fn error(found: Option<f64>, reference: Option<f64>) -> f64 {
    match (found, reference) {
        (Some(t), Some(r)) => (t - r).abs().min(1.0),
        (None, None) => 0.0,
        _ => 1.0,
    }
}

/// Runs the study (`reps` timed batches of 4096 rays per method).
///
/// ```
/// let t = luz::study::sphere::study(3);
/// let robust = t.rows.iter().filter(|r| r[0] == "robust".into() && r[1] == "f64".into()).count();
/// assert_eq!(robust, luz::study::sphere::RATIOS.len());
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "sphere",
        [
            "ray–sphere: error of the near root against distance, misses near the rim, cost",
            "raio–esfera: erro da raiz próxima contra a distância, falhas perto da borda, custo",
        ],
        vec![
            label("method"),
            label("precision"),
            accuracy("distance_ratio"),
            accuracy("max_error_over_r"),
            accuracy("rim_misclassified_rate"),
            accuracy("rim_misclassified_vs_f64_ray"),
            timing("ns_t_only"),
            timing("ns_hit_record"),
        ],
    );
    let ns = timings(reps);
    let methods64: [(&str, Method<f64>, bool); 3] = [
        ("chapter", chapter_roots, true),
        ("naive", naive_roots, false),
        ("robust", robust_roots, false),
    ];
    let methods32: [(&str, Method<f32>, bool); 3] = [
        ("chapter", chapter_roots, true),
        ("naive", naive_roots, false),
        ("robust", robust_roots, false),
    ];
    for (k, ((name, m32, ch32), (_, m64, ch64))) in methods32.iter().zip(&methods64).enumerate() {
        for precision in ["f32", "f64"] {
            for &ratio in &RATIOS {
                let (worst, wrong, wrong_meant, of) = if precision == "f32" {
                    measure32(*m32, *ch32, ratio)
                } else {
                    measure64(*m64, *ch64, ratio)
                };
                let (t_only, record) = if precision == "f32" {
                    (ns[2 * k], f64::NAN)
                } else {
                    (ns[2 * k + 1], ns[6 + k])
                };
                t.push(vec![
                    (*name).into(),
                    precision.into(),
                    ratio.into(),
                    worst.into(),
                    (wrong as f64 / of as f64).into(),
                    (wrong_meant as f64 / of as f64).into(),
                    t_only.into(),
                    record.into(),
                ]);
            }
        }
    }
    // The rounding floors: the distance itself carries 2⁻²⁴ D (f32) or 2⁻⁵³ D (f64).
    for (precision, eps) in [("f32", 2f64.powi(-24)), ("f64", 2f64.powi(-53))] {
        for &ratio in &RATIOS {
            t.push(vec![
                "floor".into(),
                precision.into(),
                ratio.into(),
                (eps * ratio).into(),
                f64::NAN.into(),
                f64::NAN.into(),
                f64::NAN.into(),
                f64::NAN.into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "error of t against distance / radius",
            "distance_ratio",
            "max_error_over_r",
            &["method", "precision"],
        )
        .log(true, true),
    );
    t.charts.push(
        Chart::new(
            "hit or miss wrong near the rim (against the f64 ray)",
            "distance_ratio",
            "rim_misclassified_vs_f64_ray",
            &["method", "precision"],
        )
        .log(true, false),
    );
    t.charts.push(
        Chart::new(
            "worst error over the sweep against cost",
            "ns_t_only",
            "max_error_over_r",
            &["method", "precision"],
        )
        .log(false, true)
        .pareto(),
    );
    t.findings = findings(&t);
    t
}

/// The t-only timings (chapter, naive, robust × f32, f64) and the hit-record timings (f64).
fn timings(reps: usize) -> Vec<f64> {
    let batch = 4096;
    let (d64, d32) = sphere_workload(batch);
    let (o64, c64) = ([0.0, 0.0, -5.0], [0.0; 3]);
    let (o32, c32) = ([0.0f32, 0.0, -5.0], [0.0f32; 3]);
    let sphere = Sphere::new(DVec3::ZERO, 1.0).expect("unit sphere");
    let rays: Vec<Ray> = d64
        .iter()
        .map(|d| Ray::new(DVec3::from(o64), DVec3::from(*d)).expect("unit direction"))
        .collect();
    macro_rules! run {
        ($f:expr, $o:expr, $d:expr, $c:expr) => {
            || {
                for i in 0..batch {
                    black_box($f($o, $d[black_box(i)], $c, 1.0));
                }
            }
        };
    }
    let mut c32r = run!(chapter_roots, o32, d32, c32);
    let mut c64r = run!(chapter_roots, o64, d64, c64);
    let mut n32r = run!(naive_roots, o32, d32, c32);
    let mut n64r = run!(naive_roots, o64, d64, c64);
    let mut r32r = run!(robust_roots, o32, d32, c32);
    let mut r64r = run!(robust_roots, o64, d64, c64);
    let (rays, sphere) = (&rays, &sphere);
    let record = |m: SphereMethod| {
        move || {
            for i in 0..batch {
                black_box(sphere.intersect(&rays[black_box(i)], 0.0, m));
            }
        }
    };
    let mut ch = record(SphereMethod::Chapter);
    let mut nv = record(SphereMethod::Naive);
    let mut rb = record(SphereMethod::Robust);
    interleaved_ns_per_call(
        batch,
        reps,
        &mut [
            &mut c32r, &mut c64r, &mut n32r, &mut n64r, &mut r32r, &mut r64r, &mut ch, &mut nv,
            &mut rb,
        ],
    )
}

fn findings(t: &Table) -> Vec<Texts> {
    let err = t.numbers("max_error_over_r");
    let rim = t.numbers("rim_misclassified_vs_f64_ray");
    let ratio = t.numbers("distance_ratio");
    let ns = t.numbers("ns_t_only");
    let mut out = Vec::new();
    let mut best: Option<(String, f64, f64)> = None;
    for (k, row) in t.rows.iter().enumerate().step_by(RATIOS.len()) {
        let name = t.series_name(row, &["method", "precision"]);
        if name.starts_with("floor") {
            continue;
        }
        let range = k..k + RATIOS.len();
        let holds: Vec<f64> = range
            .clone()
            .filter(|&i| err[i] <= 1e-6 && rim[i] == 0.0)
            .map(|i| ratio[i])
            .collect();
        let first_fail = range
            .clone()
            .find(|&i| err[i] > 1e-6 || rim[i] > 0.0)
            .map(|i| ratio[i]);
        let last_holding = holds.last().copied();
        let worst = range.clone().map(|i| err[i]).fold(0.0, f64::max);
        let worst_rim = 100.0 * range.clone().map(|i| rim[i]).fold(0.0, f64::max);
        let label = name.clone();
        out.push(Texts::by(move |l| {
            let n = |x: f64| l.num_to(x, 2);
            let held = last_holding.map_or("—".into(), n);
            match (first_fail, l) {
                (None, Lang::En) => format!("{label}: error ≤ 10⁻⁶ r and no rim misses up to D/r = 10⁸"),
                (None, Lang::Pt) => format!("{label}: erro ≤ 10⁻⁶ r e nenhuma falha na borda até D/r = 10⁸"),
                (Some(r), Lang::En) => format!(
                    "{label}: error ≤ 10⁻⁶ r up to D/r = {held}, fails from {} (worst error {} r, rim misses up to {} %)",
                    n(r), n(worst), n(worst_rim.round())
                ),
                (Some(r), Lang::Pt) => format!(
                    "{label}: erro ≤ 10⁻⁶ r até D/r = {held}, falha a partir de {} (pior erro {} r, falhas na borda até {} %)",
                    n(r), n(worst), n(worst_rim.round())
                ),
            }
        }));
        if first_fail.is_none() && best.as_ref().is_none_or(|b| ns[k] < b.1) {
            best = Some((name.clone(), ns[k], 0.0));
        }
    }
    out.insert(
        0,
        Texts::by(|l| match (&best, l) {
            (Some((name, cost, _)), Lang::En) => format!(
                "fastest meeting 10⁻⁶ r over the whole sweep: {name}, {} ns per test (t only)",
                l.num_to(*cost, 3)
            ),
            (Some((name, cost, _)), Lang::Pt) => format!(
                "o mais rápido dentro de 10⁻⁶ r em toda a varredura: {name}, {} ns por teste (só t)",
                l.num_to(*cost, 3)
            ),
            (None, Lang::En) => "no method meets 10⁻⁶ r over the whole sweep".into(),
            (None, Lang::Pt) => "nenhum método fica dentro de 10⁻⁶ r em toda a varredura".into(),
        }),
    );
    out
}
