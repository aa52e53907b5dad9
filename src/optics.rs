//! Geometric and energetic optics at a smooth interface (§6.1): the laws of Descartes–Snell,
//! the critical angle, total internal reflection, the Fresnel equations, Brewster's angle and
//! Schlick's approximation.
//!
//! Conventions, the same in every function:
//! - `n1` is the refractive index of the medium the light comes from, `n2` of the medium it
//!   enters. Both are absolute indices (> 0); no function takes a bare ratio "eta", because
//!   public code uses three incompatible meanings for it.
//! - Angles are in radians, measured from the surface normal, in [0, π/2].
//! - A direction of propagation (`incident`) points the way the light travels, towards the
//!   surface. Normals may face either side; the functions that need a side orient them.
//! - Total internal reflection is an outcome, [`Refraction::TotalInternalReflection`], never a NaN.
//!
//! Following pbrt-v4's `scattering.h`, cosines are clamped and square roots of quantities that
//! rounding may push slightly below zero go through [`safe_sqrt`].

use crate::error::{Result, in_range, positive, unit};
use glam::DVec3;
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// The outcome of refraction at an interface: a transmitted result, or total internal reflection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Refraction<T> {
    /// The light is (partly) transmitted; the value is the transmitted angle, direction, etc.
    Transmitted(T),
    /// sin θₜ would exceed 1: nothing is transmitted and all the energy is reflected.
    TotalInternalReflection,
}

impl<T> Refraction<T> {
    /// The transmitted value, or `None` under total internal reflection.
    ///
    /// ```
    /// use luz::optics::Refraction;
    /// assert_eq!(Refraction::Transmitted(0.5).transmitted(), Some(0.5));
    /// assert_eq!(Refraction::<f64>::TotalInternalReflection.transmitted(), None);
    /// ```
    pub fn transmitted(self) -> Option<T> {
        match self {
            Refraction::Transmitted(t) => Some(t),
            Refraction::TotalInternalReflection => None,
        }
    }

    /// `true` under total internal reflection.
    ///
    /// ```
    /// use luz::optics::Refraction;
    /// assert!(Refraction::<f64>::TotalInternalReflection.is_total_internal_reflection());
    /// ```
    pub fn is_total_internal_reflection(&self) -> bool {
        matches!(self, Refraction::TotalInternalReflection)
    }
}

/// √max(x, 0): a square root that treats the tiny negative values rounding produces as zero.
///
/// ```
/// assert_eq!(luz::optics::safe_sqrt(-1e-18), 0.0);
/// assert_eq!(luz::optics::safe_sqrt(4.0), 2.0);
/// ```
pub fn safe_sqrt(x: f64) -> f64 {
    x.max(0.0).sqrt()
}

/// Rounding allowance on sin²θₜ = 1: within it the ray is taken as refracted at grazing angle
/// (θₜ = π/2), so that exactly at the critical angle Snell's law gives 90°, not an outcome
/// decided by the last bit of a sine.
const GRAZING_SLACK: f64 = 4.0 * f64::EPSILON;

fn index(name: &'static str, n: f64) -> Result<f64> {
    positive(name, n)
}

fn cos_incidence(cos_theta_i: f64) -> Result<f64> {
    in_range(
        "cos_theta_i",
        cos_theta_i,
        0.0,
        1.0,
        "a cosine in [0, 1] (an angle of incidence in [0, π/2])",
    )
}

fn incidence_angle(theta: f64) -> Result<f64> {
    in_range(
        "theta",
        theta,
        0.0,
        FRAC_PI_2,
        "an angle of incidence in [0, π/2] rad",
    )
}

/// cos θₜ from cos θᵢ by Snell's law, or total internal reflection.
/// sin²θₜ = (n₁/n₂)² (1 − cos²θᵢ), cos θₜ = √(1 − sin²θₜ).
fn cos_transmitted(n1: f64, n2: f64, cos_i: f64) -> Refraction<f64> {
    if n1 == n2 {
        // No interface: the light goes straight on (and 1 − (1 − cos²) would lose cos²).
        return Refraction::Transmitted(cos_i);
    }
    // cos²θₜ = 1 − (n₁/n₂)² sin²θᵢ = (1 − (n₁/n₂)²) + (n₁/n₂)² cos²θᵢ: no 1 − cos² to round
    // away a small cos θᵢ (grazing incidence).
    let ratio = n1 / n2;
    let rc = ratio * cos_i;
    let cos2_t = ratio.mul_add(-ratio, 1.0) + rc * rc;
    cos_from_cos2(cos2_t)
}

/// cos θₜ from cos²θₜ, total internal reflection below −[`GRAZING_SLACK`].
fn cos_from_cos2(cos2_t: f64) -> Refraction<f64> {
    if cos2_t < -GRAZING_SLACK {
        Refraction::TotalInternalReflection
    } else {
        Refraction::Transmitted(safe_sqrt(cos2_t))
    }
}

/// Mirror reflection of a direction of propagation: R = D − 2(D·N̂)N̂ (unit). §6.1, law of
/// reflection: R lies in the plane of D and N and makes the same angle with the normal.
///
/// `incident` points the way the light travels (towards the surface); both vectors are
/// normalised first, and the normal may face either side. The chapter's form for a vector L
/// that points *to* the light, R = 2N(N·L) − L (§6.3), is this with D = −L:
/// see [`crate::local::reflection_vector`].
///
/// Errors: a zero or non-finite vector.
///
/// ```
/// use luz::optics::reflect;
/// use glam::DVec3;
/// let r = reflect(DVec3::new(1.0, -1.0, 0.0), DVec3::Y)?;
/// assert!((r - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn reflect(incident: DVec3, normal: DVec3) -> Result<DVec3> {
    Ok(reflect_unit(
        unit("incident", incident)?,
        unit("normal", normal)?,
    ))
}

/// [`reflect`] for vectors that are already unit length (not checked): R = D − 2(D·N)N. The
/// inner loop of the local models and the tracer.
///
/// ```
/// use luz::optics::reflect_unit;
/// use glam::DVec3;
/// assert_eq!(reflect_unit(-DVec3::Y, DVec3::Y), DVec3::Y);
/// ```
pub fn reflect_unit(incident: DVec3, normal: DVec3) -> DVec3 {
    incident - 2.0 * incident.dot(normal) * normal
}

/// Refraction of a direction of propagation through an interface from index n₁ into n₂
/// (Descartes–Snell in vector form, §6.1): with η = n₁/n₂ and cos θᵢ = −D̂·N̂ (N̂ facing the
/// incident side), T = η D̂ + (η cos θᵢ − cos θₜ) N̂, cos θₜ = √(1 − η²(1 − cos²θᵢ)).
///
/// `incident` points the way the light travels; it and `normal` are normalised first and the
/// normal is flipped if it faces away from the incident side. The result is unit length, or
/// [`Refraction::TotalInternalReflection`] when sin θₜ would exceed 1.
///
/// Errors: a zero or non-finite vector, an index ≤ 0.
///
/// ```
/// use luz::optics::{refract, Refraction};
/// use glam::DVec3;
/// // 45° in air into n = √2: sin θₜ = 1/2, θₜ = 30° (Exercise 6.5, the top face).
/// let d = DVec3::new(1.0, -1.0, 0.0);
/// let t = refract(d, DVec3::Y, 1.0, 2f64.sqrt())?.transmitted().unwrap();
/// assert!((t.x - 0.5).abs() < 1e-15 && t.y < 0.0);
/// // Back out of glass beyond the critical angle: total internal reflection.
/// let back = refract(DVec3::new(1.0, 0.5, 0.0), DVec3::Y, 1.5, 1.0)?;
/// assert_eq!(back, Refraction::TotalInternalReflection);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn refract(incident: DVec3, normal: DVec3, n1: f64, n2: f64) -> Result<Refraction<DVec3>> {
    let d = unit("incident", incident)?;
    let mut n = unit("normal", normal)?;
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let mut cos_i = -d.dot(n);
    if cos_i < 0.0 {
        n = -n;
        cos_i = -cos_i;
    }
    let cos_i = cos_i.min(1.0);
    let eta = n1 / n2;
    Ok(match cos_transmitted(n1, n2, cos_i) {
        Refraction::Transmitted(cos_t) => {
            Refraction::Transmitted((eta * d + (eta * cos_i - cos_t) * n).normalize())
        }
        Refraction::TotalInternalReflection => Refraction::TotalInternalReflection,
    })
}

/// Snell's law on angles: n₁ sin θᵢ = n₂ sin θₜ, so θₜ = asin(n₁ sin θᵢ / n₂) (rad). §6.1.
///
/// Returns [`Refraction::TotalInternalReflection`] when n₁ sin θᵢ / n₂ > 1 (only possible going
/// into a less dense medium, n₁ > n₂). Exactly at the critical angle θₜ = π/2.
///
/// Errors: an index ≤ 0, θᵢ outside [0, π/2].
///
/// ```
/// use luz::optics::{snell, Refraction};
/// use std::f64::consts::FRAC_PI_4;
/// let t = snell(FRAC_PI_4, 1.0, 2f64.sqrt())?.transmitted().unwrap();
/// assert!((t.to_degrees() - 30.0).abs() < 1e-12);
/// assert_eq!(snell(1.2, 1.5, 1.0)?, Refraction::TotalInternalReflection);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn snell(theta_i: f64, n1: f64, n2: f64) -> Result<Refraction<f64>> {
    let theta = incidence_angle(theta_i)?;
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let sin_t = n1 * theta.sin() / n2;
    Ok(if sin_t > 1.0 + GRAZING_SLACK {
        Refraction::TotalInternalReflection
    } else {
        Refraction::Transmitted(sin_t.min(1.0).asin())
    })
}

/// The relative refractive index n₂₁ = n₂/n₁ = sin θᵢ / sin θₜ of the medium of the refracted
/// ray with respect to the medium of the incident ray (Snell's law solved for the indices).
/// Exercise 6.6.
///
/// Errors: θᵢ outside [0, π/2], θₜ outside (0, π/2].
///
/// ```
/// use luz::optics::relative_index;
/// // Exercise 6.6: sin θᵢ = 0.60, θₜ = 30°.
/// let n21 = relative_index(0.6f64.asin(), 30f64.to_radians())?;
/// assert!((n21 - 1.2).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn relative_index(theta_i: f64, theta_t: f64) -> Result<f64> {
    let ti = incidence_angle(theta_i)?;
    let tt = in_range(
        "theta_t",
        theta_t,
        f64::MIN_POSITIVE,
        FRAC_PI_2,
        "an angle of refraction in (0, π/2] rad",
    )?;
    Ok(ti.sin() / tt.sin())
}

/// The critical angle θc = asin(n₂/n₁) (rad), beyond which light going from n₁ into n₂ is
/// totally reflected. §6.1. It exists only when n₁ > n₂ (from the denser medium); otherwise
/// the result is `None`: every angle of incidence refracts.
///
/// Errors: an index ≤ 0.
///
/// ```
/// use luz::optics::critical_angle;
/// let c = critical_angle(2f64.sqrt(), 1.0)?.unwrap();
/// assert!((c.to_degrees() - 45.0).abs() < 1e-12);
/// assert_eq!(critical_angle(1.0, 1.5)?, None);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn critical_angle(n1: f64, n2: f64) -> Result<Option<f64>> {
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    Ok((n1 > n2).then(|| (n2 / n1).asin()))
}

/// Brewster's angle θ_B = atan(n₂/n₁) (rad): at this incidence the reflected light is wholly
/// s-polarised, R_p = 0. It exists for both directions of travel and is always below the
/// critical angle. Errors: an index ≤ 0.
///
/// ```
/// use luz::optics::brewster_angle;
/// let b = brewster_angle(1.0, 1.5)?;
/// assert!((b.to_degrees() - 56.309932474020215).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn brewster_angle(n1: f64, n2: f64) -> Result<f64> {
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    Ok((n2 / n1).atan())
}

/// The Fresnel amplitude coefficients for s (⊥) and p (∥) polarisation (Hecht's sign
/// convention), with a = n₁ cos θᵢ, b = n₂ cos θₜ, a' = n₂ cos θᵢ, b' = n₁ cos θₜ:
///
/// r_s = (a − b)/(a + b), t_s = 2a/(a + b), r_p = (a' − b')/(a' + b'), t_p = 2n₁cos θᵢ/(a' + b').
///
/// Other books flip the sign of r_p; the reflectances r² do not depend on the convention.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FresnelAmplitudes {
    /// Reflected over incident amplitude, s-polarised.
    pub r_s: f64,
    /// Reflected over incident amplitude, p-polarised.
    pub r_p: f64,
    /// Transmitted over incident amplitude, s-polarised.
    pub t_s: f64,
    /// Transmitted over incident amplitude, p-polarised.
    pub t_p: f64,
    /// cos θₜ of the transmitted wave.
    pub cos_theta_t: f64,
}

/// The Fresnel amplitude coefficients r_s, r_p, t_s, t_p at incidence cos θᵢ from n₁ into n₂
/// (see [`FresnelAmplitudes`] for the formulas). §6.1, the Fresnel equations.
///
/// Under total internal reflection the amplitudes are complex numbers of modulus 1 (for r);
/// that outcome is returned as [`Refraction::TotalInternalReflection`].
///
/// Errors: an index ≤ 0, cos θᵢ outside [0, 1].
///
/// ```
/// use luz::optics::fresnel_amplitudes;
/// // Normal incidence from air into glass: r = (1 − 1.5)/(1 + 1.5) = −0.2, t = 2/2.5 = 0.8.
/// let a = fresnel_amplitudes(1.0, 1.5, 1.0)?.transmitted().unwrap();
/// assert!((a.r_s + 0.2).abs() < 1e-15 && (a.t_s - 0.8).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel_amplitudes(
    n1: f64,
    n2: f64,
    cos_theta_i: f64,
) -> Result<Refraction<FresnelAmplitudes>> {
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let cos_i = cos_incidence(cos_theta_i)?;
    Ok(match cos_transmitted(n1, n2, cos_i) {
        Refraction::TotalInternalReflection => Refraction::TotalInternalReflection,
        Refraction::Transmitted(cos_t) => {
            let (a, b) = (n1 * cos_i, n2 * cos_t);
            let (ap, bp) = (n2 * cos_i, n1 * cos_t);
            // At grazing incidence into a denser medium a = a' = 0 but b, b' > 0; exactly at the
            // critical angle b = b' = 0 but a, a' > 0: no denominator is zero for n₁, n₂ > 0
            // except grazing incidence at the critical angle, which needs n₁ = n₂ = ∞.
            Refraction::Transmitted(FresnelAmplitudes {
                r_s: (a - b) / (a + b),
                r_p: (ap - bp) / (ap + bp),
                t_s: 2.0 * a / (a + b),
                t_p: 2.0 * n1 * cos_i / (ap + bp),
                cos_theta_t: cos_t,
            })
        }
    })
}

/// Fresnel reflectances and transmittances at one angle of incidence: the fraction of the
/// incident power reflected and transmitted, per polarisation and unpolarised.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fresnel {
    /// R_s = r_s².
    pub reflectance_s: f64,
    /// R_p = r_p².
    pub reflectance_p: f64,
    /// Unpolarised R = (R_s + R_p)/2: the chapter's "Fresnel reflectance" F_r.
    pub reflectance: f64,
    /// T_s = (n₂ cos θₜ)/(n₁ cos θᵢ) t_s² = 1 − R_s.
    pub transmittance_s: f64,
    /// T_p = (n₂ cos θₜ)/(n₁ cos θᵢ) t_p² = 1 − R_p.
    pub transmittance_p: f64,
    /// Unpolarised T = (T_s + T_p)/2 = 1 − R: the chapter's "Fresnel transmittance" F_t.
    pub transmittance: f64,
    /// cos θₜ, or `None` under total internal reflection (then R = 1, T = 0).
    pub cos_theta_t: Option<f64>,
}

/// The Fresnel equations for a smooth dielectric interface, light going from n₁ into n₂ at
/// incidence cos θᵢ (§6.1): R_s = r_s², R_p = r_p², R = (R_s + R_p)/2 for unpolarised light,
/// T = 1 − R (energy conservation, Φᵢ = Φ_r + Φₜ). Under total internal reflection R = 1, T = 0.
///
/// The transmittances are computed as T = 4ab/(a + b)² (a, b as in [`FresnelAmplitudes`]), which
/// is (n₂ cos θₜ)/(n₁ cos θᵢ) t² without its 0/0 at grazing incidence, and T = (T_s + T_p)/2,
/// not 1 − R, so that a tiny T keeps its digits. cos θₜ is computed as
/// √((1 − (n₁/n₂)²) + (n₁/n₂)² cos²θᵢ), with no 1 − cos²θᵢ to round away; n₁ = n₂ is no
/// interface (R = 0 at every angle, grazing included). The result is finite at normal
/// incidence, at grazing incidence and at the critical angle, in both directions.
///
/// The input is cos θᵢ, which cannot carry an angle below about 1.5 × 10⁻⁸ rad (its cosine
/// rounds to 1): for such angles with an index ratio n₁/n₂ beyond 1/θᵢ, use
/// [`fresnel_at_angle`], which agrees with [`snell`] there.
///
/// Errors: an index ≤ 0, cos θᵢ outside [0, 1].
///
/// ```
/// use luz::optics::fresnel;
/// // Air to glass at normal incidence: R = ((1 − 1.5)/(1 + 1.5))² = 0.04.
/// let f = fresnel(1.0, 1.5, 1.0)?;
/// assert!((f.reflectance - 0.04).abs() < 1e-15);
/// assert!((f.reflectance + f.transmittance - 1.0).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel(n1: f64, n2: f64, cos_theta_i: f64) -> Result<Fresnel> {
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let cos_i = cos_incidence(cos_theta_i)?;
    Ok(fresnel_from(n1, n2, cos_i, cos_transmitted(n1, n2, cos_i)))
}

/// The reflectances and transmittances from cos θᵢ and the outcome for cos θₜ.
fn fresnel_from(n1: f64, n2: f64, cos_i: f64, cos_t: Refraction<f64>) -> Fresnel {
    let Refraction::Transmitted(cos_t) = cos_t else {
        return Fresnel {
            reflectance_s: 1.0,
            reflectance_p: 1.0,
            reflectance: 1.0,
            transmittance_s: 0.0,
            transmittance_p: 0.0,
            transmittance: 0.0,
            cos_theta_t: None,
        };
    };
    // r = (a − b)/(a + b) and T = 4ab/(a + b)² for both polarisations; a + b = 0 only at
    // grazing incidence with cos θₜ = 0 too, which needs n₁ = n₂: no interface.
    let pol = |a: f64, b: f64| {
        let s = a + b;
        if s == 0.0 {
            (0.0, 1.0)
        } else {
            let r = (a - b) / s;
            // 4ab/(a + b)² as 4 (a/s)(b/s): no underflow for tiny a and b.
            (r * r, 4.0 * (a / s) * (b / s))
        }
    };
    let (r_s, t_s) = pol(n1 * cos_i, n2 * cos_t);
    let (r_p, t_p) = pol(n2 * cos_i, n1 * cos_t);
    Fresnel {
        reflectance_s: r_s,
        reflectance_p: r_p,
        reflectance: 0.5 * (r_s + r_p),
        transmittance_s: t_s,
        transmittance_p: t_p,
        // Not 1 − R, which loses every digit where T is tiny (grazing incidence).
        transmittance: 0.5 * (t_s + t_p),
        cos_theta_t: Some(cos_t),
    }
}

/// [`fresnel`] at the angle of incidence θᵢ (radians, in [0, π/2]) instead of its cosine:
/// cos²θₜ = 1 − (n₁/n₂)² sin²θᵢ from sin θᵢ itself, so that an angle too small for its cosine
/// (θᵢ < 1.5 × 10⁻⁸ rad) keeps its sine, and total internal reflection is decided as
/// [`snell`] decides it. Errors: an index ≤ 0, θᵢ outside [0, π/2].
///
/// ```
/// use luz::optics::{fresnel, fresnel_at_angle, snell};
/// // Glass to air at 30°: the same as fresnel(cos 30°).
/// let (a, b) = (fresnel_at_angle(1.5, 1.0, 0.5236)?, fresnel(1.5, 1.0, 0.5236f64.cos())?);
/// assert!((a.reflectance - b.reflectance).abs() < 1e-13);
/// // 10⁻⁹ rad from a medium 2·10⁹ times denser: Snell says total internal reflection; so does
/// // this, while cos 10⁻⁹ = 1 exactly makes it normal incidence for `fresnel`.
/// assert!(snell(1e-9, 2e9, 1.0)?.is_total_internal_reflection());
/// assert_eq!(fresnel_at_angle(2e9, 1.0, 1e-9)?.cos_theta_t, None);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel_at_angle(n1: f64, n2: f64, theta_i: f64) -> Result<Fresnel> {
    let theta = incidence_angle(theta_i)?;
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let (sin_i, cos_i) = theta.sin_cos();
    let cos_t = if n1 == n2 {
        Refraction::Transmitted(cos_i)
    } else {
        let rs = n1 / n2 * sin_i;
        cos_from_cos2(rs.mul_add(-rs, 1.0))
    };
    Ok(fresnel_from(n1, n2, cos_i, cos_t))
}

/// The unpolarised Fresnel reflectance R = (r_s² + r_p²)/2 alone (1 under total internal
/// reflection). See [`fresnel`]. Errors: an index ≤ 0, cos θᵢ outside [0, 1].
///
/// ```
/// use luz::optics::fresnel_reflectance;
/// // Glass to air beyond the critical angle (41.8°): everything is reflected.
/// assert_eq!(fresnel_reflectance(1.5, 1.0, 60f64.to_radians().cos())?, 1.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel_reflectance(n1: f64, n2: f64, cos_theta_i: f64) -> Result<f64> {
    Ok(fresnel(n1, n2, cos_theta_i)?.reflectance)
}

/// The unpolarised Fresnel transmittance T = 1 − R (0 under total internal reflection).
/// See [`fresnel`]. Errors: an index ≤ 0, cos θᵢ outside [0, 1].
///
/// ```
/// use luz::optics::fresnel_transmittance;
/// assert!((fresnel_transmittance(1.0, 1.5, 1.0)? - 0.96).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel_transmittance(n1: f64, n2: f64, cos_theta_i: f64) -> Result<f64> {
    Ok(fresnel(n1, n2, cos_theta_i)?.transmittance)
}

/// The Fresnel reflectances in their angle form (Fresnel's own), from the angles of incidence
/// and refraction: R_s = sin²(θᵢ − θₜ)/sin²(θᵢ + θₜ), R_p = tan²(θᵢ − θₜ)/tan²(θᵢ + θₜ).
/// Returns `(R_s, R_p)`.
///
/// This form needs no indices, which is also its weakness: at normal incidence it is 0/0 (the
/// limit depends on n₂/n₁, which the angles no longer carry), so it returns `None` there and
/// whenever θᵢ + θₜ = 0. At θᵢ + θₜ = π/2 (Brewster) tan² of the denominator is infinite and R_p
/// is 0, as it should be. Use [`fresnel`] for computation; this is here to check it.
///
/// ```
/// use luz::optics::{fresnel, fresnel_reflectance_from_angles, snell};
/// let (ti, n1, n2) = (0.6, 1.0, 1.5);
/// let tt = snell(ti, n1, n2)?.transmitted().unwrap();
/// let (rs, rp) = fresnel_reflectance_from_angles(ti, tt).unwrap();
/// let f = fresnel(n1, n2, ti.cos())?;
/// assert!((rs - f.reflectance_s).abs() < 1e-14 && (rp - f.reflectance_p).abs() < 1e-14);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn fresnel_reflectance_from_angles(theta_i: f64, theta_t: f64) -> Option<(f64, f64)> {
    let (diff, sum) = (theta_i - theta_t, theta_i + theta_t);
    if !(diff.is_finite() && sum.is_finite()) || sum.sin() == 0.0 {
        return None;
    }
    let rs = (diff.sin() / sum.sin()).powi(2);
    let rp = (diff.tan() / sum.tan()).powi(2);
    Some((rs, rp))
}

/// Schlick's approximation of the unpolarised Fresnel reflectance:
/// R ≈ R₀ + (1 − R₀)(1 − cos θ)⁵ with R₀ = ((n₁ − n₂)/(n₁ + n₂))².
///
/// θ is the angle on the *less dense* side: θᵢ when n₁ ≤ n₂, θₜ when n₁ > n₂ (the approximation
/// is poor if θᵢ is used from the denser side). From the denser side beyond the critical angle
/// the result is 1. Schlick (1994), "An inexpensive BRDF model for physically-based rendering".
/// Not in the chapter: it is here to be compared with [`fresnel_reflectance`].
///
/// Errors: an index ≤ 0, cos θᵢ outside [0, 1].
///
/// ```
/// use luz::optics::{fresnel_reflectance, schlick_reflectance};
/// let c = 60f64.to_radians().cos();
/// let (exact, approx) = (fresnel_reflectance(1.0, 1.5, c)?, schlick_reflectance(1.0, 1.5, c)?);
/// assert!((exact - approx).abs() < 0.02); // 0.0892 against 0.0700
/// # Ok::<(), luz::Error>(())
/// ```
pub fn schlick_reflectance(n1: f64, n2: f64, cos_theta_i: f64) -> Result<f64> {
    let (n1, n2) = (index("n1", n1)?, index("n2", n2)?);
    let cos_i = cos_incidence(cos_theta_i)?;
    let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
    let cos = if n1 > n2 {
        match cos_transmitted(n1, n2, cos_i) {
            Refraction::Transmitted(cos_t) => cos_t,
            Refraction::TotalInternalReflection => return Ok(1.0),
        }
    } else {
        cos_i
    };
    Ok(r0 + (1.0 - r0) * (1.0 - cos).powi(5))
}
