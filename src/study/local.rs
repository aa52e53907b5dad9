//! The local model family (Exercise 6.14): Phong's R rebuilt at every point against Blinn's
//! halfway vector H computed once for a distant light and viewer. 4096 points of a unit sphere
//! seen from far away; cost per point of the specular term, and how far the two highlights lie
//! apart: the largest |I_Phong(n′) − I_Blinn(n)| where Blinn's exponent n′ = 4n makes the
//! highlights the same width (the usual match), and the rms difference.

use super::interleaved_ns_per_call;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::local::{halfway_vector, reflection_vector};
use crate::report::{Lang, Texts};
use crate::rng::SplitMix64;
use glam::DVec3;
use std::hint::black_box;

/// The Phong exponents of the sweep.
pub const EXPONENTS: [f64; 5] = [5.0, 10.0, 50.0, 100.0, 500.0];

/// Runs the study.
///
/// ```
/// let t = luz::study::local::study(3);
/// assert_eq!(t.rows.len(), 2 * luz::study::local::EXPONENTS.len());
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "local",
        [
            "Phong's R per point against Blinn's constant H: cost and the highlights' difference",
            "o R de Phong por ponto contra o H constante de Blinn: custo e diferença dos brilhos",
        ],
        vec![
            label("method"),
            accuracy("phong_exponent"),
            accuracy("max_abs_difference"),
            accuracy("rms_difference"),
            timing("ns_per_point"),
        ],
    );
    let mut rng = SplitMix64(0x10CA1);
    let normals: Vec<DVec3> = (0..4096)
        .map(|_| {
            let z = rng.next_unit();
            let phi = std::f64::consts::TAU * rng.next_unit();
            let s = (1.0 - z * z).sqrt();
            DVec3::new(s * phi.cos(), s * phi.sin(), z)
        })
        .collect();
    let l = DVec3::new(1.0, 1.0, 1.0).normalize();
    let v = DVec3::Z;
    let h = halfway_vector(l, v).expect("L and V apart");
    let n = 50.0;
    let normals_ref = &normals;
    let mut phong = || {
        for nn in normals_ref {
            let r = reflection_vector(black_box(*nn), l).expect("unit");
            black_box(r.dot(v).max(0.0).powf(n));
        }
    };
    let mut blinn = || {
        for nn in normals_ref {
            black_box(black_box(*nn).dot(h).max(0.0).powf(4.0 * n));
        }
    };
    let ns = interleaved_ns_per_call(normals.len(), reps, &mut [&mut phong, &mut blinn]);
    for (k, method) in ["phong_R", "blinn_H"].iter().enumerate() {
        for &e in &EXPONENTS {
            let (mut worst, mut sum2) = (0.0f64, 0.0);
            for nn in &normals {
                let r = reflection_vector(*nn, l).expect("unit");
                let p = r.dot(v).max(0.0).powf(e);
                let b = nn.dot(h).max(0.0).powf(4.0 * e);
                let d = if k == 0 { 0.0 } else { (p - b).abs() };
                worst = worst.max(d);
                sum2 += d * d;
            }
            t.push(vec![
                (*method).into(),
                e.into(),
                worst.into(),
                (sum2 / normals.len() as f64).sqrt().into(),
                ns[k].into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "Blinn's highlight against Phong's (exponent 4n), by n",
            "phong_exponent",
            "max_abs_difference",
            &["method"],
        )
        .log(true, false),
    );
    let diff = t.numbers("max_abs_difference");
    let m = EXPONENTS.len();
    let (d5, d500) = (diff[m], diff[2 * m - 1]);
    t.findings = vec![
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "specular term per point: Phong's R {} ns, Blinn's constant H {} ns ({}× faster)",
                    n(ns[0]),
                    n(ns[1]),
                    n(ns[0] / ns[1])
                ),
                Lang::Pt => format!(
                    "termo especular por ponto: R de Phong {} ns, H constante de Blinn {} ns ({}× mais rápido)",
                    n(ns[0]),
                    n(ns[1]),
                    n(ns[0] / ns[1])
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "the two highlights differ by up to {} (of 1) at n = 5 and {} at n = 500: Blinn is a different model, not an approximation that meets 10⁻⁶; Phong's R is the reference",
                    n(d5),
                    n(d500)
                ),
                Lang::Pt => format!(
                    "os dois brilhos diferem em até {} (de 1) com n = 5 e {} com n = 500: Blinn é outro modelo, não uma aproximação dentro de 10⁻⁶; o R de Phong é a referência",
                    n(d5),
                    n(d500)
                ),
            }
        }),
    ];
    t
}
