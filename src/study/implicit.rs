//! The implicit-surface family: bisection, Newton–bisection, Illinois and sphere tracing at
//! tolerances 10⁻³ to 10⁻¹², on a unit sphere written as f = |p|² − 1 (the SDF |p| − 1 for
//! sphere tracing): the largest |t − t_ref| over 256 rays (t_ref in double-double), the mean
//! iterations and the cost; and the thin-shell miss rate: a shell 2 × 10⁻³ thick, whose two
//! roots are closer than the marching step 10⁻².

use super::dd;
use super::interleaved_ns_per_call;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::intersect::Ray;
use crate::intersect::implicit::{
    Bracketing, Outcome, SphereTracing, bisection, illinois, newton_bisection, sphere_trace,
};
use crate::report::{Lang, Texts};
use crate::rng::SplitMix64;
use glam::DVec3;
use std::hint::black_box;

/// The tolerances of the sweep (in t; ε for sphere tracing).
pub const TOLERANCES: [f64; 4] = [1e-3, 1e-6, 1e-9, 1e-12];

/// The methods.
pub const METHODS: [&str; 4] = [
    "bisection",
    "newton_bisection",
    "illinois",
    "sphere_tracing",
];

const SHELL: f64 = 1e-3;

fn run(method: usize, ray: &Ray, tol: f64, shell: bool, search_minima: bool) -> Outcome {
    let b = Bracketing {
        tolerance: tol,
        search_minima,
        ..Bracketing::default()
    };
    let f = |p: DVec3| {
        if shell {
            let r = p.length() - 1.0;
            r * r - SHELL * SHELL
        } else {
            p.length_squared() - 1.0
        }
    };
    let grad = |p: DVec3| 2.0 * p;
    let out = match method {
        0 => bisection(ray, f, 0.0, &b),
        1 if shell => newton_bisection(ray, f, None, 0.0, &b),
        1 => newton_bisection(ray, f, Some(&grad), 0.0, &b),
        2 => illinois(ray, f, 0.0, &b),
        _ => {
            let sdf = |p: DVec3| {
                if shell {
                    (p.length() - 1.0).abs() - SHELL
                } else {
                    p.length() - 1.0
                }
            };
            let st = SphereTracing {
                t_max: 100.0,
                epsilon: tol,
                max_steps: 10_000,
            };
            sphere_trace(ray, sdf, 0.0, &st)
        }
    };
    out.unwrap_or(Outcome::Miss)
}

fn rays(seed: u64, max_offset: f64) -> Vec<Ray> {
    let mut rng = SplitMix64(seed);
    let o = DVec3::new(0.0, 0.0, -3.0);
    (0..256)
        .map(|_| {
            let b = max_offset * rng.next_unit().sqrt();
            let phi = std::f64::consts::TAU * rng.next_unit();
            let target = DVec3::new(b * phi.cos(), b * phi.sin(), 0.0);
            Ray::new(o, (target - o).normalize()).expect("unit")
        })
        .collect()
}

/// Runs the study.
///
/// ```
/// let t = luz::study::implicit::study(3);
/// assert_eq!(t.rows.len(), 16);
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "implicit",
        [
            "ray–implicit surface: root finders and sphere tracing by tolerance, and a thin shell",
            "raio–superfície implícita: buscadores de raízes e sphere tracing por tolerância, e uma casca fina",
        ],
        vec![
            label("method"),
            accuracy("tolerance"),
            accuracy("max_abs_error_t"),
            accuracy("mean_iterations"),
            accuracy("thin_shell_miss_rate"),
            timing("ns_per_test"),
        ],
    );
    let sphere_rays = rays(0x1A1, 0.95);
    let shell_rays = rays(0x5E11, 0.9);
    let mut runs: Vec<Box<dyn FnMut() + '_>> = Vec::new();
    for m in 0..METHODS.len() {
        for &tol in &TOLERANCES {
            let sr = &sphere_rays;
            runs.push(Box::new(move || {
                for r in sr {
                    black_box(run(m, black_box(r), tol, false, true));
                }
            }));
        }
    }
    let mut refs: Vec<&mut dyn FnMut()> = runs
        .iter_mut()
        .map(|b| b.as_mut() as &mut dyn FnMut())
        .collect();
    let ns = interleaved_ns_per_call(sphere_rays.len(), reps, &mut refs);
    drop(refs);
    drop(runs);
    for (m, name) in METHODS.iter().enumerate() {
        for (k, &tol) in TOLERANCES.iter().enumerate() {
            let (mut worst, mut iters) = (0.0f64, 0usize);
            for r in &sphere_rays {
                let reference =
                    dd::sphere_roots(r.origin.to_array(), r.direction.to_array(), [0.0; 3], 1.0)
                        .map(|x| x.0);
                let out = run(m, r, tol, false, true);
                if let Outcome::Hit { iterations, .. } = out {
                    iters += iterations;
                }
                worst = worst.max(match (out.hit().map(|h| h.t), reference) {
                    (Some(a), Some(b)) => (a - b).abs(),
                    (None, None) => 0.0,
                    _ => f64::INFINITY,
                });
            }
            let misses = shell_rays
                .iter()
                .filter(|r| run(m, r, tol, true, true).hit().is_none())
                .count();
            t.push(vec![
                (*name).into(),
                tol.into(),
                worst.min(1.0).into(),
                (iters as f64 / sphere_rays.len() as f64).into(),
                (misses as f64 / shell_rays.len() as f64).into(),
                ns[m * TOLERANCES.len() + k].into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "error of t against cost, by tolerance",
            "ns_per_test",
            "max_abs_error_t",
            &["method"],
        )
        .log(true, true)
        .pareto_of_settings()
        .floor("10⁻⁶", 1e-6),
    );
    t.charts.push(
        Chart::new(
            "iterations against tolerance",
            "tolerance",
            "mean_iterations",
            &["method"],
        )
        .log(true, false),
    );
    let err = t.numbers("max_abs_error_t");
    let cost = t.numbers("ns_per_test");
    let shell = t.numbers("thin_shell_miss_rate");
    let best = (0..err.len())
        .filter(|&i| err[i] <= 1e-6)
        .min_by(|a, b| cost[*a].total_cmp(&cost[*b]));
    let no_minima = shell_rays
        .iter()
        .filter(|r| run(1, r, 1e-9, true, false).hit().is_none())
        .count();
    let (with, without, tracing) = (
        100.0 * shell[TOLERANCES.len()],
        100.0 * no_minima as f64 / shell_rays.len() as f64,
        100.0 * shell[3 * TOLERANCES.len()],
    );
    t.findings = vec![
        Texts::by(|l| match (best, l) {
            (Some(i), Lang::En) => format!(
                "fastest meeting 10⁻⁶: {} at tolerance {}, {} ns per test",
                METHODS[i / TOLERANCES.len()],
                l.num_to(TOLERANCES[i % TOLERANCES.len()], 2),
                l.num_to(cost[i].round(), 4)
            ),
            (Some(i), Lang::Pt) => format!(
                "o mais rápido dentro de 10⁻⁶: {} com tolerância {}, {} ns por teste",
                METHODS[i / TOLERANCES.len()],
                l.num_to(TOLERANCES[i % TOLERANCES.len()], 2),
                l.num_to(cost[i].round(), 4)
            ),
            (None, Lang::En) => "no method meets 10⁻⁶".into(),
            (None, Lang::Pt) => "nenhum método fica dentro de 10⁻⁶".into(),
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x.round(), 3);
            match l {
                Lang::En => format!(
                    "thin shell (2 × 10⁻³ thick, marching step 10⁻²): the bracketing methods miss {} % of the rays with the default search of |g|'s minima, {} % without it; sphere tracing misses {} %",
                    n(with),
                    n(without),
                    n(tracing)
                ),
                Lang::Pt => format!(
                    "casca fina (2 × 10⁻³ de espessura, passo de marcha 10⁻²): os métodos de intervalo perdem {} % dos raios com a busca padrão dos mínimos de |g|, {} % sem ela; o sphere tracing perde {} %",
                    n(with),
                    n(without),
                    n(tracing)
                ),
            }
        }),
    ];
    t
}
