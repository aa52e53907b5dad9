//! The Fresnel family: the exact equations from cos θᵢ ([`fresnel`]), from the angle
//! ([`fresnel_at_angle`]) and Schlick's approximation, over 1801 angles from 0° to 90° and
//! index ratios n₂/n₁ from 1/2.5 (from the denser side) to 4. The error is the largest
//! |R − R_ref|, R_ref in double-double from sin θ and cos θ; the transmittance's largest relative
//! error is kept apart (where T is tiny, at grazing incidence, 1 − R would lose it).

use super::dd::Dd;
use super::interleaved_ns_per_call;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::optics::{fresnel, fresnel_at_angle, schlick_reflectance, snell};
use crate::report::{Lang, Texts};
use std::hint::black_box;

/// The index ratios n₂/n₁ of the sweep (n₁ = 1).
pub const RATIOS: [f64; 7] = [0.4, 0.6667, 1.0, 1.2, 1.5, 2.5, 4.0];

const ANGLES: usize = 1801;

/// (R, T) in double-double for light from 1 into `n2`, from cos θᵢ alone (`from_sine` false:
/// sin² = 1 − cos²) or from sin θᵢ alone (cos² = 1 − sin²), so that the reference is exact for
/// the very input the method gets; `None` under total internal reflection.
fn reference(n2: f64, input: f64, from_sine: bool) -> Option<(f64, f64)> {
    let one = Dd::from(1.0);
    let (n1, n2d) = (one, Dd::from(n2));
    let r = n1 / n2d;
    let x = Dd::from(input);
    let (c, s2) = if from_sine {
        ((one - x * x).sqrt(), x * x)
    } else {
        (x, one - x * x)
    };
    let cos2_t = one - r * r * s2;
    if cos2_t.is_negative() {
        return None;
    }
    let cos_t = cos2_t.sqrt();
    let pol = |a: Dd, b: Dd| {
        let sum = a + b;
        if sum.hi == 0.0 {
            return (Dd::from(0.0), Dd::from(1.0));
        }
        let q = (a - b) / sum;
        let t = Dd::from(4.0) * a * b / (sum * sum);
        (q * q, t)
    };
    let (rs, ts) = pol(n1 * c, n2d * cos_t);
    let (rp, tp) = pol(n2d * c, n1 * cos_t);
    let half = Dd::from(0.5);
    Some((((rs + rp) * half).to_f64(), ((ts + tp) * half).to_f64()))
}

/// Runs the study (`reps` timed batches of 1801 evaluations per method).
///
/// ```
/// let t = luz::study::fresnel::study(3);
/// assert_eq!(t.rows.len(), 3 * luz::study::fresnel::RATIOS.len());
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "fresnel",
        [
            "Fresnel reflectance: exact (from cos θ, from θ) and Schlick, against double-double",
            "refletância de Fresnel: exata (de cos θ, de θ) e de Schlick, contra double-double",
        ],
        vec![
            label("method"),
            accuracy("index_ratio"),
            accuracy("max_abs_error_R"),
            accuracy("max_rel_error_T"),
            timing("ns_per_call"),
        ],
    );
    let angles: Vec<f64> = (0..ANGLES)
        .map(|k| k as f64 / (ANGLES - 1) as f64 * std::f64::consts::FRAC_PI_2)
        .collect();
    let cosines: Vec<f64> = angles.iter().map(|a| a.cos()).collect();
    let ns = {
        let n2 = 1.5;
        let mut a = || {
            for c in &cosines {
                black_box(fresnel(1.0, black_box(n2), *c).ok());
            }
        };
        let mut b = || {
            for th in &angles {
                black_box(fresnel_at_angle(1.0, black_box(n2), *th).ok());
            }
        };
        let mut s = || {
            for c in &cosines {
                black_box(schlick_reflectance(1.0, black_box(n2), *c).ok());
            }
        };
        interleaved_ns_per_call(ANGLES, reps, &mut [&mut a, &mut b, &mut s])
    };
    for (m, method) in ["exact_from_cos", "exact_from_angle", "schlick"]
        .iter()
        .enumerate()
    {
        for &ratio in &RATIOS {
            let (mut err_r, mut err_t) = (0.0f64, 0.0f64);
            for (th, c) in angles.iter().zip(&cosines) {
                let reference = if m == 1 {
                    reference(ratio, th.sin(), true)
                } else {
                    reference(ratio, *c, false)
                };
                let Some((r_ref, t_ref)) = reference else {
                    continue;
                };
                let (r, tt) = match m {
                    0 => fresnel(1.0, ratio, *c).map(|f| (f.reflectance, f.transmittance)),
                    1 => {
                        fresnel_at_angle(1.0, ratio, *th).map(|f| (f.reflectance, f.transmittance))
                    }
                    _ => schlick_reflectance(1.0, ratio, *c).map(|r| (r, 1.0 - r)),
                }
                .unwrap_or((f64::NAN, f64::NAN));
                err_r = err_r.max((r - r_ref).abs());
                if t_ref > 0.0 {
                    err_t = err_t.max(((tt - t_ref) / t_ref).abs());
                }
            }
            t.push(vec![
                (*method).into(),
                ratio.into(),
                err_r.into(),
                err_t.into(),
                ns[m].into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "largest error of R against n₂/n₁",
            "index_ratio",
            "max_abs_error_R",
            &["method"],
        )
        .log(true, true)
        .floor("10⁻⁶", 1e-6),
    );
    t.charts.push(
        Chart::new(
            "largest error of R against cost",
            "ns_per_call",
            "max_abs_error_R",
            &["method"],
        )
        .log(false, true)
        .pareto(),
    );
    // Where the cosine cannot carry the angle: fresnel (from cos θ) against snell.
    let (mut disagree_cos, mut disagree_angle, mut of) = (0, 0, 0);
    for e in -12..=-6 {
        let theta = 10f64.powi(e);
        for ratio in [1e4, 1e6, 1e8, 1e10, 1e12] {
            let tir = snell(theta, ratio, 1.0).is_ok_and(|r| r.is_total_internal_reflection());
            let cos_says = fresnel(ratio, 1.0, theta.cos()).is_ok_and(|f| f.cos_theta_t.is_none());
            let angle_says =
                fresnel_at_angle(ratio, 1.0, theta).is_ok_and(|f| f.cos_theta_t.is_none());
            disagree_cos += (cos_says != tir) as usize;
            disagree_angle += (angle_says != tir) as usize;
            of += 1;
        }
    }
    let err = t.numbers("max_abs_error_R");
    let worst = |m: usize| {
        (0..RATIOS.len())
            .map(|k| err[m * RATIOS.len() + k])
            .fold(0.0, f64::max)
    };
    let (w0, w1, w2) = (worst(0), worst(1), worst(2));
    let (s15, s4) = (err[2 * RATIOS.len() + 4], err[2 * RATIOS.len() + 6]);
    let from_cos = w0 <= 1e-6 && ns[0] <= ns[1];
    t.findings = vec![
        Texts::by(|l| {
            let [e0, t0, e1, t1, e2, t2] =
                [w0, ns[0], w1, ns[1], w2, ns[2]].map(|x| l.num_to(x, 2));
            match l {
                Lang::En => format!(
                    "exact from cos θ: largest error {e0}, {t0} ns per call; from θ: {e1}, {t1} ns; Schlick: {e2}, {t2} ns"
                ),
                Lang::Pt => format!(
                    "exata de cos θ: maior erro {e0}, {t0} ns por chamada; de θ: {e1}, {t1} ns; Schlick: {e2}, {t2} ns"
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 2);
            match (l, from_cos) {
                (Lang::En, true) => format!(
                    "fastest meeting 10⁻⁶: exact from cos θ, {} ns per call",
                    n(ns[0])
                ),
                (Lang::En, false) => format!(
                    "fastest meeting 10⁻⁶: exact from θ, {} ns per call",
                    n(ns[1])
                ),
                (Lang::Pt, true) => format!(
                    "o mais rápido dentro de 10⁻⁶: exata de cos θ, {} ns por chamada",
                    n(ns[0])
                ),
                (Lang::Pt, false) => format!(
                    "o mais rápido dentro de 10⁻⁶: exata de θ, {} ns por chamada",
                    n(ns[1])
                ),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 3);
            match l {
                Lang::En => format!(
                    "Schlick never meets 10⁻⁶: its error runs from {} (n₂/n₁ = 1.5) to {} (n₂/n₁ = 4), and with n₁ = n₂ its (1 − cos θ)⁵ still climbs to 1 at grazing incidence where there is no interface at all",
                    n(s15),
                    n(s4)
                ),
                Lang::Pt => format!(
                    "Schlick nunca fica dentro de 10⁻⁶: seu erro vai de {} (n₂/n₁ = 1,5) a {} (n₂/n₁ = 4), e com n₁ = n₂ seu (1 − cos θ)⁵ ainda sobe até 1 na incidência rasante, onde não há interface alguma",
                    n(s15),
                    n(s4)
                ),
            }
        }),
        Texts {
            en: format!(
                "angles 10⁻¹² to 10⁻⁶ rad with n₁/n₂ from 10⁴ to 10¹²: `fresnel` (from cos θ) disagrees with `snell` on total internal reflection in {disagree_cos} of {of} cases (cos θ rounds to 1 below 1.5 × 10⁻⁸ rad); `fresnel_at_angle` in {disagree_angle}"
            ),
            pt: format!(
                "ângulos de 10⁻¹² a 10⁻⁶ rad com n₁/n₂ de 10⁴ a 10¹²: `fresnel` (de cos θ) discorda de `snell` sobre a reflexão interna total em {disagree_cos} de {of} casos (cos θ arredonda para 1 abaixo de 1,5 × 10⁻⁸ rad); `fresnel_at_angle` em {disagree_angle}"
            ),
        },
    ];
    t
}
