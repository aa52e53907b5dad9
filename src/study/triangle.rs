//! The triangle family: Möller–Trumbore against the watertight test (Woop, Benthin and Wald
//! 2013). A 7-triangle fan is moved ever farther from the origin (offset 1 to 10⁶) and shot
//! with rays at its shared edges and its shared vertex; a crack is a ray that meets no
//! triangle of the fan. Cost: median ns per test, the test alone and with the hit record.

use super::interleaved_ns_per_call;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::intersect::triangle::{TriangleHit, moller_trumbore, watertight};
use crate::intersect::{Hit, Ray};
use crate::report::{Lang, Texts};
use glam::DVec3;
use std::hint::black_box;

/// The offsets of the fan from the origin.
pub const OFFSETS: [f64; 5] = [0.0, 1e2, 1e4, 1e5, 1e6];

pub(crate) type Test = fn(&Ray, DVec3, DVec3, DVec3, f64) -> Option<TriangleHit>;

/// The 7-triangle fan of the crack studies: its centre c and its 7 rim vertices (triangle i is
/// c, rim[i], rim[i + 1 mod 7]), off every axis and not planar, moved by `offset` along
/// (1, 1, 1).
///
/// ```
/// let (c, rim) = luz::study::triangle::fan(0.0);
/// assert_eq!(rim.len(), 7);
/// assert!(rim.iter().all(|v| (*v - c).length() > 1.0));
/// ```
#[must_use]
pub fn fan(offset: f64) -> (glam::DVec3, Vec<glam::DVec3>) {
    let shift = DVec3::splat(offset);
    let c = DVec3::new(0.123_456_7, 0.765_432_1, 0.314_159_2) + shift;
    let rim = (0..7)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 7.0 + 0.1;
            c + DVec3::new(a.cos() * 1.7, a.sin() * 1.3, 0.3 * a.cos() + 0.2 * a.sin())
        })
        .collect();
    (c, rim)
}

/// How rays are shot at the fan's shared edges and vertex.
pub(crate) struct Shots {
    /// The eye of the edge rays, as an offset from the fan's centre.
    pub(crate) eye: DVec3,
    /// Rays per shared edge, at evenly spaced points from the centre to the rim.
    pub(crate) per_edge: usize,
    /// Rays at the shared vertex, from points on a helix around it.
    pub(crate) at_vertex: usize,
    /// The helix's angle step.
    pub(crate) step: f64,
}

/// (edge cracks, rays; vertex cracks, rays) for one test at one offset.
pub(crate) fn cracks(test: Test, offset: f64, shots: &Shots) -> (usize, usize, usize, usize) {
    let (c, rim) = fan(offset);
    let hits = |r: &Ray| {
        (0..rim.len())
            .filter(|&i| test(r, c, rim[i], rim[(i + 1) % rim.len()], 0.0).is_some())
            .count()
    };
    let eye = c + shots.eye;
    let (mut edge, mut edge_n) = (0, 0);
    for e in &rim {
        for k in 1..shots.per_edge {
            let target = c + (k as f64 / shots.per_edge as f64) * (*e - c);
            if let Ok(r) = Ray::new(eye, target - eye) {
                edge += (hits(&r) == 0) as usize;
                edge_n += 1;
            }
        }
    }
    let (mut vertex, mut vertex_n) = (0, 0);
    for k in 0..shots.at_vertex {
        let a = k as f64 * shots.step;
        let o = c + DVec3::new(a.cos() * 3.0, a.sin() * 3.0, 4.0 + a);
        if let Ok(r) = Ray::new(o, c - o) {
            vertex += (hits(&r) == 0) as usize;
            vertex_n += 1;
        }
    }
    (edge, edge_n, vertex, vertex_n)
}

/// Runs the study.
///
/// ```
/// let t = luz::study::triangle::study(3);
/// assert_eq!(t.rows.len(), 2 * luz::study::triangle::OFFSETS.len());
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "triangle",
        [
            "ray–triangle: rays through the cracks of a shared edge or vertex, and cost",
            "raio–triângulo: raios pelas frestas de uma aresta ou vértice compartilhados, e custo",
        ],
        vec![
            label("method"),
            accuracy("offset"),
            accuracy("edge_crack_rate"),
            accuracy("vertex_crack_rate"),
            timing("ns_test"),
            timing("ns_hit_record"),
        ],
    );
    // Timing: rays from (0, 0, −5) at one large triangle, about half of them hitting.
    let (d64, _) = super::sphere_workload(4096);
    let rays: Vec<Ray> = d64
        .iter()
        .map(|d| Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::from(*d)).expect("unit"))
        .collect();
    let (a, b, c) = (
        DVec3::new(-1.5, -1.0, 0.0),
        DVec3::new(1.5, -1.0, 0.0),
        DVec3::new(0.0, 1.6, 0.0),
    );
    let n = (b - a).cross(c - a);
    let rays = &rays;
    let test = |f: Test| {
        move || {
            for r in rays {
                black_box(f(black_box(r), a, b, c, 0.0));
            }
        }
    };
    let record = |f: Test| {
        move || {
            for r in rays {
                if let Some(h) = f(black_box(r), a, b, c, 0.0) {
                    black_box(Hit::new(r, h.t, n).ok());
                }
            }
        }
    };
    let (mut mt, mut wt) = (test(moller_trumbore), test(watertight));
    let (mut mtr, mut wtr) = (record(moller_trumbore), record(watertight));
    let ns = interleaved_ns_per_call(
        rays.len(),
        reps,
        &mut [&mut mt, &mut wt, &mut mtr, &mut wtr],
    );
    for (k, (name, f)) in [
        ("moller_trumbore", moller_trumbore as Test),
        ("watertight", watertight),
    ]
    .iter()
    .enumerate()
    {
        for &offset in &OFFSETS {
            let shots = Shots {
                eye: DVec3::new(0.3, -0.2, 5.0),
                per_edge: 400,
                at_vertex: 1000,
                step: 0.002,
            };
            let (e, en, v, vn) = cracks(*f, offset, &shots);
            t.push(vec![
                (*name).into(),
                offset.max(1.0).into(),
                (e as f64 / en as f64).into(),
                (v as f64 / vn as f64).into(),
                ns[k].into(),
                ns[k + 2].into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "cracks at the shared edges against the fan's distance",
            "offset",
            "edge_crack_rate",
            &["method"],
        )
        .log(true, false),
    );
    t.charts.push(
        Chart::new(
            "cracks at the shared vertex against cost",
            "ns_test",
            "vertex_crack_rate",
            &["method"],
        )
        .pareto(),
    );
    let edge = t.numbers("edge_crack_rate");
    let vertex = t.numbers("vertex_crack_rate");
    let m = OFFSETS.len();
    let worst = |k: usize| {
        (k * m..(k + 1) * m)
            .map(|i| edge[i].max(vertex[i]))
            .fold(0.0, f64::max)
    };
    let (w0, w1) = (100.0 * worst(0), 100.0 * worst(1));
    t.findings = vec![
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "Möller–Trumbore: {} ns per test, up to {} % of the rays through shared edges or vertices slip through",
                    n(ns[0]), n(w0)
                ),
                Lang::Pt => format!(
                    "Möller–Trumbore: {} ns por teste, até {} % dos raios por arestas ou vértices compartilhados passam pela fresta",
                    n(ns[0]), n(w0)
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "watertight: {} ns per test ({}× Möller–Trumbore), {} % cracks at every offset",
                    n(ns[1]), n(ns[1] / ns[0]), n(w1)
                ),
                Lang::Pt => format!(
                    "estanque: {} ns por teste ({}× Möller–Trumbore), {} % de frestas em todo deslocamento",
                    n(ns[1]), n(ns[1] / ns[0]), n(w1)
                ),
            }
        }),
        Texts {
            en: "a crack is a false miss of the whole mesh, not an error in t: the criterion 10⁻⁶ does not apply; the watertight test is the one with none".into(),
            pt: "uma fresta é uma falsa falha da malha inteira, não um erro em t: o critério 10⁻⁶ não se aplica; o teste estanque é o que não tem nenhuma".into(),
        },
    ];
    t
}
