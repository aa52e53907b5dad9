//! Optics against independent values and physical invariants.
//!
//! Reference values marked "mpmath" were computed with mpmath at 50 significant digits from the
//! textbook cos-form Fresnel equations (Hecht, *Optics*, Eqs. 4.34–4.40), in a script separate
//! from the crate:
//!
//! ```text
//! ci = cos(ti); st = n1/n2*sin(ti); ct = sqrt(1 - st**2)
//! rs = (n1*ci - n2*ct)/(n1*ci + n2*ct); rp = (n2*ci - n1*ct)/(n2*ci + n1*ct)
//! ```

// The mpmath values are kept as printed (17 digits), more than an f64 holds.
#![allow(clippy::excessive_precision)]

use approx::assert_abs_diff_eq;
use glam::DVec3;
use luz::optics::*;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

fn deg(d: f64) -> f64 {
    d.to_radians()
}

#[test]
fn air_to_glass_matches_mpmath() {
    // (angle in degrees, R_s, R_p), n = 1 → 1.5, mpmath.
    let table = [
        (30.0, 0.057796105403213094, 0.025249146548429986),
        (45.0, 0.092013363045524405, 0.0084664589789474762),
        (60.0, 0.17657148808284053, 0.0018019375215850362),
        (80.0, 0.53859490574958052, 0.23681380363336485),
    ];
    for (d, rs, rp) in table {
        let f = fresnel(1.0, 1.5, deg(d).cos()).unwrap();
        assert_abs_diff_eq!(f.reflectance_s, rs, epsilon = 1e-15);
        assert_abs_diff_eq!(f.reflectance_p, rp, epsilon = 1e-15);
        assert_abs_diff_eq!(f.reflectance, 0.5 * (rs + rp), epsilon = 1e-15);
    }
}

#[test]
fn glass_to_air_below_the_critical_angle_matches_mpmath() {
    let f = fresnel(1.5, 1.0, deg(30.0).cos()).unwrap();
    assert_abs_diff_eq!(f.reflectance_s, 0.10577279114504319, epsilon = 1e-14);
    assert_abs_diff_eq!(f.reflectance_p, 0.004607543445708644, epsilon = 1e-14);
}

#[test]
fn normal_incidence_is_the_published_four_percent() {
    // ((n1 − n2)/(n1 + n2))² = (0.5/2.5)² = 0.04, the standard figure for glass; the same both
    // ways, and R_s = R_p at normal incidence.
    for (n1, n2) in [(1.0, 1.5), (1.5, 1.0)] {
        let f = fresnel(n1, n2, 1.0).unwrap();
        assert_abs_diff_eq!(f.reflectance, 0.04, epsilon = 1e-16);
        assert_abs_diff_eq!(f.reflectance_s, f.reflectance_p, epsilon = 1e-16);
        assert_abs_diff_eq!(f.transmittance, 0.96, epsilon = 1e-15);
    }
    // Amplitudes at normal incidence: r = (n1 − n2)/(n1 + n2), t = 2 n1/(n1 + n2).
    let a = fresnel_amplitudes(1.0, 1.5, 1.0)
        .unwrap()
        .transmitted()
        .unwrap();
    assert_abs_diff_eq!(a.r_s, -0.2, epsilon = 1e-16);
    assert_abs_diff_eq!(a.t_s, 0.8, epsilon = 1e-16);
    assert_abs_diff_eq!(a.t_p, 0.8, epsilon = 1e-16);
}

#[test]
fn grazing_incidence_reflects_everything_and_stays_finite() {
    for cos_i in [0.0, FRAC_PI_2.cos()] {
        let f = fresnel(1.0, 1.5, cos_i).unwrap();
        assert!(f.reflectance.is_finite() && f.transmittance.is_finite());
        assert_abs_diff_eq!(f.reflectance, 1.0, epsilon = 1e-15);
        assert_abs_diff_eq!(f.transmittance_s, 0.0, epsilon = 1e-15);
    }
    // Grazing out of the denser medium is far past the critical angle.
    assert_eq!(fresnel(1.5, 1.0, 0.0).unwrap().cos_theta_t, None);
}

#[test]
fn exactly_at_the_critical_angle() {
    let c = critical_angle(1.5, 1.0).unwrap().unwrap();
    // mpmath: asin(1/1.5) = 41.810314895778598°.
    assert_abs_diff_eq!(c.to_degrees(), 41.810314895778598, epsilon = 1e-12);
    // Snell gives a grazing refracted ray, θₜ = 90°, not total internal reflection.
    let t = snell(c, 1.5, 1.0).unwrap().transmitted().unwrap();
    assert_abs_diff_eq!(t, FRAC_PI_2, epsilon = 1e-7);
    // Fresnel: everything is reflected, nothing transmitted, nothing NaN.
    let f = fresnel(1.5, 1.0, c.cos()).unwrap();
    assert_abs_diff_eq!(f.reflectance, 1.0, epsilon = 1e-7);
    assert!(f.transmittance.abs() < 1e-7 && f.transmittance.is_finite());
    // A hair past it: total internal reflection, exactly R = 1.
    assert_eq!(
        snell(c + 1e-9, 1.5, 1.0).unwrap(),
        Refraction::TotalInternalReflection
    );
    assert_eq!(
        fresnel_reflectance(1.5, 1.0, (c + 1e-9).cos()).unwrap(),
        1.0
    );
    // Going into the denser medium there is no critical angle at all.
    assert_eq!(critical_angle(1.0, 1.5).unwrap(), None);
    assert!(snell(FRAC_PI_2, 1.0, 1.5).unwrap().transmitted().is_some());
}

#[test]
fn equal_indices_transmit_everything_undeviated() {
    let f = fresnel(1.33, 1.33, 0.3).unwrap();
    // cos θₜ = √(1 − sin²θᵢ) may differ from cos θᵢ in the last bit, so R is ~1e-32, not 0.
    assert!(f.reflectance < 1e-30);
    assert_abs_diff_eq!(f.transmittance, 1.0, epsilon = 1e-15);
    let d = DVec3::new(0.3, -1.0, 0.2);
    let t = refract(d, DVec3::Y, 1.33, 1.33)
        .unwrap()
        .transmitted()
        .unwrap();
    assert_abs_diff_eq!(t, d.normalize(), epsilon = 1e-15);
}

#[test]
fn brewster_angle_kills_p_reflection() {
    let b = brewster_angle(1.0, 1.5).unwrap();
    // atan(1.5) = 56.309932474020215° (closed form).
    assert_abs_diff_eq!(b.to_degrees(), 1.5f64.atan().to_degrees(), epsilon = 1e-13);
    let f = fresnel(1.0, 1.5, b.cos()).unwrap();
    assert!(f.reflectance_p < 1e-30);
    // At Brewster, R_s = ((n2² − n1²)/(n1² + n2²))² = (1.25/3.25)² (closed form).
    assert_abs_diff_eq!(f.reflectance_s, (1.25f64 / 3.25).powi(2), epsilon = 1e-15);
    // And from inside the glass, θ_B = atan(1/1.5) is below the critical angle.
    let inside = brewster_angle(1.5, 1.0).unwrap();
    assert!(inside < critical_angle(1.5, 1.0).unwrap().unwrap());
    assert!(fresnel(1.5, 1.0, inside.cos()).unwrap().reflectance_p < 1e-30);
}

#[test]
fn schlick_is_close_to_fresnel_with_the_known_worst_case() {
    // Exact at normal and grazing incidence.
    assert_abs_diff_eq!(
        schlick_reflectance(1.0, 1.5, 1.0).unwrap(),
        0.04,
        epsilon = 1e-16
    );
    assert_abs_diff_eq!(
        schlick_reflectance(1.0, 1.5, 0.0).unwrap(),
        1.0,
        epsilon = 1e-16
    );
    // Its largest error for n = 1.5 over 0–90° is 0.0357, near 85° (scan at 0.1° in a separate
    // Python script); check that no sampled angle does worse and that the bound is reached.
    let mut worst: f64 = 0.0;
    for i in 0..=900 {
        let c = deg(i as f64 / 10.0).cos();
        let e = (schlick_reflectance(1.0, 1.5, c).unwrap()
            - fresnel_reflectance(1.0, 1.5, c).unwrap())
        .abs();
        worst = worst.max(e);
    }
    assert!((worst - 0.03569207297069077).abs() < 1e-9, "worst {worst}");
    // From the denser side beyond the critical angle: 1.
    assert_eq!(schlick_reflectance(1.5, 1.0, deg(60.0).cos()).unwrap(), 1.0);
}

#[test]
fn exercise_6_5_both_media() {
    // Top face: sin θₜ = n_out sin 45° / √2. In air 1/2 → 30°; in n = 1.2, 0.6 → 36.8699°.
    let air = snell(FRAC_PI_4, 1.0, 2f64.sqrt())
        .unwrap()
        .transmitted()
        .unwrap();
    assert_abs_diff_eq!(air.to_degrees(), 30.0, epsilon = 1e-12);
    let medium = snell(FRAC_PI_4, 1.2, 2f64.sqrt())
        .unwrap()
        .transmitted()
        .unwrap();
    assert_abs_diff_eq!(medium, 0.6f64.asin(), epsilon = 1e-15);
    // Out through the bottom face (parallel): the ray leaves at 45° again.
    let out = snell(air, 2f64.sqrt(), 1.0).unwrap().transmitted().unwrap();
    assert_abs_diff_eq!(out, FRAC_PI_4, epsilon = 1e-15);
    // Out through a side face (perpendicular): incidence 60° inside, √2 sin 60° > 1 in air: TIR;
    // in n = 1.2, sin θ = √2 · 0.8 / 1.2 = 0.942809 → 70.5288°.
    assert!(
        snell(FRAC_PI_2 - air, 2f64.sqrt(), 1.0)
            .unwrap()
            .is_total_internal_reflection()
    );
    let side = snell(FRAC_PI_2 - medium, 2f64.sqrt(), 1.2)
        .unwrap()
        .transmitted()
        .unwrap();
    assert_abs_diff_eq!(side.sin(), 2f64.sqrt() * 0.8 / 1.2, epsilon = 1e-15);
}

#[test]
fn reflect_and_refract_vectors_obey_the_laws() {
    let d = DVec3::new(1.0, -2.0, 0.5).normalize();
    let n = DVec3::new(0.1, 1.0, -0.2).normalize();
    let r = reflect(d, n).unwrap();
    // Same angle with the normal, coplanar with d and n.
    assert_abs_diff_eq!(r.dot(n), -d.dot(n), epsilon = 1e-15);
    assert_abs_diff_eq!(r.dot(d.cross(n)), 0.0, epsilon = 1e-15);
    let t = refract(d, n, 1.0, 1.5).unwrap().transmitted().unwrap();
    let sin_i = d.cross(n).length();
    let sin_t = t.cross(n).length();
    assert_abs_diff_eq!(1.0 * sin_i, 1.5 * sin_t, epsilon = 1e-15);
    assert_abs_diff_eq!(t.dot(d.cross(n)), 0.0, epsilon = 1e-15);
    assert!(
        t.dot(n) < 0.0,
        "the refracted ray continues through the surface"
    );
    // The normal may face either way.
    assert_abs_diff_eq!(
        refract(d, -n, 1.0, 1.5).unwrap().transmitted().unwrap(),
        t,
        epsilon = 1e-15
    );
}

#[test]
fn bad_input_is_an_error_not_nan() {
    assert!(snell(0.3, -1.0, 1.5).is_err());
    assert!(snell(0.3, 1.0, 0.0).is_err());
    assert!(snell(f64::NAN, 1.0, 1.5).is_err());
    assert!(snell(2.0, 1.0, 1.5).is_err());
    assert!(fresnel(1.0, 1.5, 1.5).is_err());
    assert!(fresnel(1.0, f64::INFINITY, 0.5).is_err());
    assert!(reflect(DVec3::ZERO, DVec3::Y).is_err());
    assert!(refract(DVec3::X, DVec3::ZERO, 1.0, 1.5).is_err());
    assert!(critical_angle(0.0, 1.0).is_err());
    assert!(relative_index(0.5, 0.0).is_err());
    assert_eq!(fresnel_reflectance_from_angles(0.0, 0.0), None);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Energy conservation: R + T = 1 per polarisation, with T computed from the transmission
    /// amplitudes (T = n₂cos θₜ/(n₁cos θᵢ) t²), a different path from 1 − R.
    #[test]
    fn reflectance_plus_transmittance_is_one(n1 in 1.0f64..3.0, n2 in 1.0f64..3.0, c in 0.01f64..=1.0) {
        let f = fresnel(n1, n2, c).unwrap();
        prop_assert!((f.reflectance + f.transmittance - 1.0).abs() < 1e-15);
        if let Refraction::Transmitted(a) = fresnel_amplitudes(n1, n2, c).unwrap() {
            let k = n2 * a.cos_theta_t / (n1 * c);
            prop_assert!((a.r_s * a.r_s + k * a.t_s * a.t_s - 1.0).abs() < 1e-12);
            prop_assert!((a.r_p * a.r_p + k * a.t_p * a.t_p - 1.0).abs() < 1e-12);
            prop_assert!((f.transmittance_s - k * a.t_s * a.t_s).abs() < 1e-12);
        } else {
            prop_assert_eq!(f.reflectance, 1.0);
        }
    }

    /// Snell is reversible: refracting back gives the angle of incidence.
    #[test]
    fn snell_is_reversible(n1 in 1.0f64..3.0, n2 in 1.0f64..3.0, t in 0.0f64..1.5) {
        if let Refraction::Transmitted(tt) = snell(t, n1, n2).unwrap() {
            let back = snell(tt, n2, n1).unwrap().transmitted().unwrap();
            prop_assert!((back - t).abs() < 1e-9, "{back} vs {t}");
        } else {
            prop_assert!(n1 > n2 && n1 * t.sin() > n2);
        }
    }

    /// Fresnel reciprocity (Stokes): R from n₁ at θᵢ equals R from n₂ at θₜ.
    #[test]
    fn fresnel_reciprocity(n1 in 1.0f64..3.0, n2 in 1.0f64..3.0, t in 0.0f64..1.5) {
        if let Refraction::Transmitted(tt) = snell(t, n1, n2).unwrap() {
            let forward = fresnel(n1, n2, t.cos()).unwrap();
            let backward = fresnel(n2, n1, tt.cos()).unwrap();
            prop_assert!((forward.reflectance_s - backward.reflectance_s).abs() < 1e-9);
            prop_assert!((forward.reflectance_p - backward.reflectance_p).abs() < 1e-9);
        }
    }

    /// The cos θ form equals Fresnel's angle form, away from normal incidence.
    #[test]
    fn cos_form_equals_angle_form(n1 in 1.0f64..3.0, n2 in 1.0f64..3.0, t in 0.01f64..1.5) {
        prop_assume!((n1 - n2).abs() > 1e-3);
        if let Refraction::Transmitted(tt) = snell(t, n1, n2).unwrap() {
            prop_assume!(tt < 1.5);
            let (rs, rp) = fresnel_reflectance_from_angles(t, tt).unwrap();
            let f = fresnel(n1, n2, t.cos()).unwrap();
            prop_assert!((rs - f.reflectance_s).abs() < 1e-9, "{rs} {}", f.reflectance_s);
            prop_assert!((rp - f.reflectance_p).abs() < 1e-9, "{rp} {}", f.reflectance_p);
        }
    }

    /// The vector form of refraction agrees with Snell on angles.
    #[test]
    fn vector_refraction_matches_snell(n1 in 1.0f64..3.0, n2 in 1.0f64..3.0, t in 0.0f64..1.5) {
        let d = DVec3::new(t.sin(), -t.cos(), 0.0);
        match (refract(d, DVec3::Y, n1, n2).unwrap(), snell(t, n1, n2).unwrap()) {
            (Refraction::Transmitted(v), Refraction::Transmitted(tt)) => {
                prop_assert!((v.x - tt.sin()).abs() < 1e-12);
                prop_assert!((v.length() - 1.0).abs() < 1e-14);
            }
            (Refraction::TotalInternalReflection, Refraction::TotalInternalReflection) => {}
            (a, b) => prop_assert!(false, "vector {a:?} but angles {b:?}"),
        }
    }
}

#[test]
fn same_index_is_no_interface_at_every_angle_grazing_included() {
    // n₁ = n₂: no reflection at all. Before, cos θₜ = √(1 − (1 − cos²θᵢ)) lost a small cos θᵢ:
    // R came out 1 at θᵢ = 90° − 10⁻⁹ rad and NaN at exactly 90°.
    for c in [0.0, 1e-300, 1e-12, 1e-9, 0.3, 1.0] {
        let f = luz::optics::fresnel(1.5, 1.5, c).unwrap();
        assert_eq!(f.reflectance, 0.0, "cos θᵢ = {c}");
        assert_eq!(f.transmittance, 1.0, "cos θᵢ = {c}");
        assert_eq!(f.cos_theta_t, Some(c));
    }
    let f = luz::optics::fresnel_at_angle(1.5, 1.5, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!((f.reflectance, f.transmittance), (0.0, 1.0));
}

#[test]
fn a_tiny_transmittance_keeps_its_digits() {
    // Air into glass at cos θᵢ = 10⁻¹²: T = (T_s + T_p)/2 = 5.8137767414800532107e-12 (mpmath,
    // 50 digits, from the 4ab/(a + b)² forms). 1 − R gave 5.81401…e-12, 4 × 10⁻⁵ off.
    let t = luz::optics::fresnel(1.0, 1.5, 1e-12).unwrap().transmittance;
    let reference = 5.813_776_741_480_053e-12;
    assert!(((t - reference) / reference).abs() < 1e-12, "{t:e}");
}

#[test]
fn fresnel_at_an_angle_agrees_with_snell_where_the_cosine_rounds_to_one() {
    // Below 1.5e-8 rad, cos θ = 1 in f64: `fresnel` sees normal incidence. `fresnel_at_angle`
    // keeps sin θ and decides total internal reflection as `snell` does.
    for theta in [1e-12, 1e-10, 1e-9, 1e-8] {
        for ratio in [1e4, 1e8, 1e10, 1e12] {
            let tir = luz::optics::snell(theta, ratio, 1.0)
                .unwrap()
                .is_total_internal_reflection();
            let f = luz::optics::fresnel_at_angle(ratio, 1.0, theta).unwrap();
            assert_eq!(
                f.cos_theta_t.is_none(),
                tir,
                "θ = {theta:e}, n₁/n₂ = {ratio:e}"
            );
        }
    }
}
