//! The radiosity family.
//!
//! - Form factors between two parallel unit squares 1 apart (reference: Howell's closed form,
//!   [`parallel_rectangles`], 0.19982489569838738): the contour integral
//!   ([`patch_to_patch`]) and plain quadrature ([`quadrature`]) at Gauss orders 1 to 8, the
//!   hemicube and the hemisphere at the patch centre at resolutions 8 to 512 — whose error
//!   stops falling at the centre's bias, the difference between the factor from the centre and
//!   the patch's mean — and the hemicube 256 averaged over k × k sub-patches of the emitter
//!   (k = 1 to 8), which removes that bias. Relative error against seconds per factor.
//! - The three solvers on the unit cube (96 patches, exact form factors): the residual after
//!   each iteration against the time spent.

use super::table::{Chart, Table, accuracy, label, timing};
use super::timed as seconds;
use crate::radiosity::form_factor::{
    parallel_rectangles, parallel_rectangles_closed_form, patch_to_patch, quadrature,
};
use crate::radiosity::hemicube::{Hemicube, hemisphere_form_factors};
use crate::radiosity::solve::SolveOptions;
use crate::radiosity::{FormFactorMethod, RoomSpec, Solver};
use crate::report::{Lang, Texts};
use glam::DVec3;

const FLOOR: [DVec3; 4] = [
    DVec3::new(0.0, 0.0, 0.0),
    DVec3::new(1.0, 0.0, 0.0),
    DVec3::new(1.0, 1.0, 0.0),
    DVec3::new(0.0, 1.0, 0.0),
];
const CEILING: [DVec3; 4] = [
    DVec3::new(0.0, 0.0, 1.0),
    DVec3::new(0.0, 1.0, 1.0),
    DVec3::new(1.0, 1.0, 1.0),
    DVec3::new(1.0, 0.0, 1.0),
];

fn centre_factor(resolution: usize, hemisphere: bool, centre: DVec3) -> f64 {
    let target = vec![CEILING.to_vec()];
    let f = if hemisphere {
        hemisphere_form_factors(centre, DVec3::Z, &target, None, resolution)
    } else {
        Hemicube::new(resolution).and_then(|h| h.form_factors(centre, DVec3::Z, &target, None))
    };
    f.map_or(f64::NAN, |v| v[0])
}

/// Runs the study (`reps` timed runs per measurement, at most 5 for the slow ones).
///
/// ```
/// let t = luz::study::radiosity::study(1);
/// assert!(t.rows.len() > 20);
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "radiosity",
        [
            "form factors (contour, quadrature, hemicube, hemisphere) and the three solvers",
            "fatores de forma (contorno, quadratura, hemicubo, hemisfério) e os três resolvedores",
        ],
        vec![
            label("part"),
            label("method"),
            accuracy("parameter"),
            accuracy("relative_error"),
            timing("seconds"),
        ],
    );
    let exact = parallel_rectangles(1.0, 1.0, 1.0).expect("unit squares");
    let rel = |f: f64| ((f - exact) / exact).abs();
    let few = reps.clamp(1, 5);
    for order in [1, 2, 4, 8] {
        let (s, f) = seconds(reps, || {
            patch_to_patch(&FLOOR, &CEILING, order).unwrap_or(f64::NAN)
        });
        t.push(vec![
            "form_factor".into(),
            "contour".into(),
            (order as f64).into(),
            rel(f).into(),
            s.into(),
        ]);
        let (s, f) = seconds(reps, || {
            quadrature(&FLOOR, &CEILING, order).unwrap_or(f64::NAN)
        });
        t.push(vec![
            "form_factor".into(),
            "quadrature".into(),
            (order as f64).into(),
            rel(f).into(),
            s.into(),
        ]);
    }
    let centre = DVec3::new(0.5, 0.5, 0.0);
    for res in [8, 32, 128, 512] {
        let (s, f) = seconds(few, || centre_factor(res, false, centre));
        t.push(vec![
            "form_factor".into(),
            "hemicube_centre".into(),
            (res as f64).into(),
            rel(f).into(),
            s.into(),
        ]);
    }
    for res in [8, 32, 128] {
        let (s, f) = seconds(few, || centre_factor(res, true, centre));
        t.push(vec![
            "form_factor".into(),
            "hemisphere_centre".into(),
            (res as f64).into(),
            rel(f).into(),
            s.into(),
        ]);
    }
    for k in [1, 2, 4, 8] {
        let (s, f) = seconds(few, || {
            let mut sum = 0.0;
            for i in 0..k {
                for j in 0..k {
                    let p = DVec3::new(
                        (i as f64 + 0.5) / k as f64,
                        (j as f64 + 0.5) / k as f64,
                        0.0,
                    );
                    sum += centre_factor(256, false, p);
                }
            }
            sum / (k * k) as f64
        });
        t.push(vec![
            "form_factor".into(),
            "hemicube_256_subdivided".into(),
            (k as f64).into(),
            rel(f).into(),
            s.into(),
        ]);
    }
    // The closed form for small patches: F for squares of side X at distance 1, against mpmath
    // at 60 digits (the closed form evaluated at 60 digits; tests/reference/form_factors.py's
    // formula): the formula as printed cancels, the series below X = 0.03 does not.
    for (x, reference) in [
        (1e-4, 3.183_098_840_617_247_8e-9),
        (1e-3, 3.183_096_739_773_803e-7),
        (1e-2, 3.182_886_673_282_92e-5),
        (0.5, 0.068_589_588_818_552_45),
        (1.0, 0.199_824_895_698_387_38),
    ] {
        for (name, f) in [
            (
                "closed_form_as_printed",
                parallel_rectangles_closed_form(x, x, 1.0),
            ),
            ("closed_form_with_series", parallel_rectangles(x, x, 1.0)),
        ] {
            let f = f.unwrap_or(f64::NAN);
            t.push(vec![
                "small_patches".into(),
                name.into(),
                x.into(),
                ((f - reference) / reference).abs().into(),
                f64::NAN.into(),
            ]);
        }
    }
    // The solvers on the unit cube with exact form factors.
    let spec = RoomSpec::from_json(include_str!("../../exercises/rooms/unit-cube.json"))
        .expect("shipped room");
    if let Ok(room) = spec.build()
        && let Ok(ff) = room.form_factors(FormFactorMethod::Exact { order: 4 })
    {
        let opts = SolveOptions {
            tolerance: 1e-13,
            max_iterations: 100_000,
        };
        for (name, solver) in [
            ("jacobi", Solver::Jacobi),
            ("gauss_seidel", Solver::GaussSeidel),
            ("progressive", Solver::Progressive),
        ] {
            let (s, sol) = seconds(few, || room.solve(&ff, solver, &opts));
            let Ok(sol) = sol else { continue };
            let residuals = &sol.channels[0].residuals;
            let n = residuals.len().max(1);
            // Every iteration for the sweeps; every 20th shot for progressive refinement.
            let stride = if n > 200 { n / 100 } else { 1 };
            for (k, r) in residuals.iter().enumerate().step_by(stride) {
                t.push(vec![
                    "solver".into(),
                    name.into(),
                    ((k + 1) as f64).into(),
                    (*r).into(),
                    (s * (k + 1) as f64 / n as f64).into(),
                ]);
            }
        }
    }
    t.charts.push(
        Chart::new(
            "form factor between two unit squares: error against time",
            "seconds",
            "relative_error",
            &["method"],
        )
        .log(true, true)
        .pareto_of_settings()
        .floor("10⁻⁶", 1e-6)
        .only("part", "form_factor"),
    );
    t.charts.push(
        Chart::new(
            "F of two squares of side X at distance 1: the closed form and its series",
            "parameter",
            "relative_error",
            &["method"],
        )
        .log(true, true)
        .floor("10⁻⁶", 1e-6)
        .only("part", "small_patches"),
    );
    t.charts.push(
        Chart::new(
            "solvers on the unit cube: residual against time",
            "seconds",
            "relative_error",
            &["method"],
        )
        .log(true, true)
        .only("part", "solver"),
    );
    t.findings = findings(&t);
    t
}

fn findings(t: &Table) -> Vec<Texts> {
    let err = t.numbers("relative_error");
    let secs = t.numbers("seconds");
    let param = t.numbers("parameter");
    let rows: Vec<(String, String)> = t
        .rows
        .iter()
        .map(|r| (t.series_name(r, &["part"]), t.series_name(r, &["method"])))
        .collect();
    let ff: Vec<usize> = (0..rows.len())
        .filter(|&i| rows[i].0 == "form_factor")
        .collect();
    let mut out = Vec::new();
    if let Some(&i) = ff
        .iter()
        .filter(|&&i| err[i] <= 1e-6)
        .min_by(|a, b| secs[**a].total_cmp(&secs[**b]))
    {
        let (method, at, us) = (rows[i].1.clone(), param[i], secs[i] * 1e6);
        out.push(Texts::by(|l| match l {
            Lang::En => format!(
                "fastest form factor meeting 10⁻⁶: {method} at {} ({} µs)",
                l.num_to(at, 4),
                l.num_to(us, 2)
            ),
            Lang::Pt => format!(
                "o fator de forma mais rápido dentro de 10⁻⁶: {method} com {} ({} µs)",
                l.num_to(at, 4),
                l.num_to(us, 2)
            ),
        }));
    }
    let best_centre = ff
        .iter()
        .filter(|&&i| rows[i].1 == "hemicube_centre")
        .map(|&i| err[i])
        .fold(f64::INFINITY, f64::min);
    out.push(Texts::by(|l| match l {
        Lang::En => format!(
            "the hemicube at the patch centre stops at a relative error of {} however fine (the centre's factor is not the patch's mean: the bias); averaging over k × k sub-patches removes it like 1/k²",
            l.num_to(best_centre, 2)
        ),
        Lang::Pt => format!(
            "o hemicubo no centro do retalho para num erro relativo de {} por mais fino que seja (o fator do centro não é a média do retalho: o viés); a média sobre k × k sub-retalhos o remove como 1/k²",
            l.num_to(best_centre, 2)
        ),
    }));
    for solver in ["jacobi", "gauss_seidel", "progressive"] {
        let its: Vec<usize> = (0..rows.len()).filter(|&i| rows[i].1 == solver).collect();
        if let Some(&last) = its.last() {
            let to_1e6 = its.iter().find(|&&i| err[i] <= 1e-6);
            let (res, its_last, ms) = (err[last], param[last], secs[last] * 1e3);
            let reached = to_1e6.map(|&i| (param[i], secs[i] * 1e3));
            out.push(Texts::by(|l| {
                let then = reached.map_or("—".into(), |(p, m)| {
                    format!(
                        "{} {}, {} ms",
                        l.num_to(p, 6),
                        l.pick("iterations", "iterações"),
                        l.num_to(m, 3)
                    )
                });
                match l {
                    Lang::En => format!(
                        "{solver}: residual {} after {} iterations, {} ms; 10⁻⁶ after {then}",
                        l.num_to(res, 1),
                        l.num_to(its_last, 6),
                        l.num_to(ms, 3)
                    ),
                    Lang::Pt => format!(
                        "{solver}: resíduo {} após {} iterações, {} ms; 10⁻⁶ após {then}",
                        l.num_to(res, 1),
                        l.num_to(its_last, 6),
                        l.num_to(ms, 3)
                    ),
                }
            }));
        }
    }
    out
}
