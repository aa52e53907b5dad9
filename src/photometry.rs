//! Photometry (§6.1): solid angles, flux, intensity, luminance, illuminance, the speed of light.
//!
//! Units are the photometric ones of the chapter: flux Φ in lumens (lm), intensity I in
//! candelas (cd = lm/sr), luminance L in cd/m², illuminance E in lux (lm/m²), solid angles in
//! steradians (sr), lengths in metres and angles in radians. The same formulas hold for the
//! radiometric quantities (W, W/sr, W/(sr·m²), W/m²), as Observation 6.2 says.
//!
//! The chapter writes luminance with the letter I, which elsewhere is intensity; here luminance
//! is always `luminance_*` and intensity always `intensity`.

use crate::error::{Result, in_range, non_negative, positive};
use glam::DVec3;
use std::f64::consts::PI;

/// The speed of light in vacuum, exactly 299 792 458 m/s (SI definition of the metre).
pub const SPEED_OF_LIGHT: f64 = 299_792_458.0;

/// The chapter's rounded speed of light, 3.0 × 10⁸ m/s (§6.1). The exercises use this one.
pub const SPEED_OF_LIGHT_CHAPTER: f64 = 3.0e8;

/// Solid angle of the whole sphere, 4π sr.
pub const SPHERE_SOLID_ANGLE: f64 = 4.0 * PI;

/// Solid angle of a hemisphere, 2π sr (Exercise 6.3).
pub const HEMISPHERE_SOLID_ANGLE: f64 = 2.0 * PI;

/// Solid angle of a right circular cone of half-angle θ (radians):
/// ω = 2π(1 − cos θ) = 4π sin²(θ/2) sr.
///
/// Computed in the sin² form, which keeps its digits for small θ where 1 − cos θ cancels.
/// θ = π/2 gives the hemisphere (2π), θ = π the sphere (4π). §6.1, Observation 6.3.
///
/// Precondition: 0 ≤ θ ≤ π, else [`Error::Domain`](crate::Error::Domain).
///
/// ```
/// use luz::photometry::cone_solid_angle;
/// use std::f64::consts::PI;
/// assert!((cone_solid_angle(PI / 2.0)? - 2.0 * PI).abs() < 1e-15);
/// assert!(cone_solid_angle(4.0).is_err());
/// # Ok::<(), luz::Error>(())
/// ```
pub fn cone_solid_angle(half_angle: f64) -> Result<f64> {
    let theta = in_range("theta", half_angle, 0.0, PI, "an angle in [0, π] rad")?;
    let s = (theta / 2.0).sin();
    Ok(4.0 * PI * s * s)
}

/// Solid angle subtended by a small flat area A facing the viewer at distance r: ω ≈ A / r² sr.
///
/// This is the differential form dω = dA/r² of Observation 6.3, good when √A ≪ r; for a disc,
/// [`cone_solid_angle`] is exact. Preconditions: A ≥ 0, r > 0.
///
/// ```
/// use luz::photometry::small_area_solid_angle;
/// assert_eq!(small_area_solid_angle(0.01, 10.0)?, 1e-4);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn small_area_solid_angle(area: f64, distance: f64) -> Result<f64> {
    let a = non_negative("A", area)?;
    let r = positive("r", distance)?;
    Ok(a / (r * r))
}

/// Flux through a solid angle ω from a source of constant intensity I: Φ = I ω (lm).
///
/// The definition of intensity, I = Φ/ω (§6.1), read the other way. Preconditions: I ≥ 0, ω ≥ 0.
///
/// ```
/// use luz::photometry::{flux_from_intensity, HEMISPHERE_SOLID_ANGLE};
/// let phi = flux_from_intensity(10.0, HEMISPHERE_SOLID_ANGLE)?;
/// assert!((phi - 20.0 * std::f64::consts::PI).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn flux_from_intensity(intensity: f64, solid_angle: f64) -> Result<f64> {
    Ok(non_negative("I", intensity)? * non_negative("omega", solid_angle)?)
}

/// Intensity of a source that sends flux Φ evenly through a solid angle ω: I = Φ/ω (cd). §6.1.
///
/// Preconditions: Φ ≥ 0, ω > 0.
///
/// ```
/// use luz::photometry::intensity_from_flux;
/// assert_eq!(intensity_from_flux(12.0, 3.0)?, 4.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn intensity_from_flux(flux: f64, solid_angle: f64) -> Result<f64> {
    Ok(non_negative("Phi", flux)? / positive("omega", solid_angle)?)
}

/// Total flux of an isotropic point source of intensity I: Φ = 4π I (lm). Exercise 6.1.
///
/// Precondition: I ≥ 0.
///
/// ```
/// use luz::photometry::isotropic_flux;
/// let phi = isotropic_flux(100.0)?; // Exercise 6.1: 100 cd
/// assert!((phi - 1256.6370614359173).abs() < 1e-9);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn isotropic_flux(intensity: f64) -> Result<f64> {
    flux_from_intensity(intensity, SPHERE_SOLID_ANGLE)
}

/// Intensity of an isotropic point source of total flux Φ: I = Φ / 4π (cd), the same in every
/// direction. Exercises 6.2 and 6.16. Precondition: Φ ≥ 0.
///
/// ```
/// use luz::photometry::isotropic_intensity;
/// let i = isotropic_intensity(628.0)?; // Exercise 6.2
/// assert!((i - 49.97465213).abs() < 1e-8);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn isotropic_intensity(flux: f64) -> Result<f64> {
    intensity_from_flux(flux, SPHERE_SOLID_ANGLE)
}

/// Area of a flat patch A seen at angle θ from its normal, projected on a plane perpendicular to
/// the line of sight: A_p = A cos θ (m²). §6.1, Observation 6.1.
///
/// Preconditions: A ≥ 0, 0 ≤ θ ≤ π/2 (a patch seen from behind has no projected area here).
///
/// ```
/// use luz::photometry::projected_area;
/// assert!((projected_area(2.0, std::f64::consts::FRAC_PI_3)? - 1.0).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn projected_area(area: f64, theta: f64) -> Result<f64> {
    let a = non_negative("A", area)?;
    let t = in_range("theta", theta, 0.0, PI / 2.0, "an angle in [0, π/2] rad")?;
    Ok(a * t.cos().max(0.0))
}

/// Luminance from intensity: L = I / A_p (cd/m²), the intensity in a direction divided by the
/// area of the source projected perpendicular to that direction. §6.1.
///
/// Preconditions: I ≥ 0, A_p > 0.
///
/// ```
/// use luz::photometry::luminance_from_intensity;
/// assert_eq!(luminance_from_intensity(50.0, 0.25)?, 200.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn luminance_from_intensity(intensity: f64, projected_area: f64) -> Result<f64> {
    Ok(non_negative("I", intensity)? / positive("A_p", projected_area)?)
}

/// Luminance from flux: L = Φ / (A_p ω) (cd/m²), the chapter's first luminance formula (§6.1),
/// with the flux Φ leaving the projected area A_p through the small solid angle ω.
///
/// Preconditions: Φ ≥ 0, A_p > 0, ω > 0.
///
/// ```
/// use luz::photometry::luminance_from_flux;
/// assert_eq!(luminance_from_flux(2.0, 0.5, 0.1)?, 40.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn luminance_from_flux(flux: f64, projected_area: f64, solid_angle: f64) -> Result<f64> {
    let phi = non_negative("Phi", flux)?;
    Ok(phi / (positive("A_p", projected_area)? * positive("omega", solid_angle)?))
}

/// Luminance of a flat patch of true area A seen at angle θ from its normal:
/// L = Φ / (A cos θ · ω) (cd/m²). Eq. 6.1, corrected.
///
/// The chapter prints Eq. 6.1 as I = Φ/(A_p cos θ): that drops the solid angle ω and, with A_p
/// already the projected area, counts the cos θ twice (see the errata). The projected area is
/// A cos θ, so this equals [`luminance_from_flux`] with A_p = A cos θ.
///
/// Preconditions: Φ ≥ 0, A > 0, ω > 0, 0 ≤ θ < π/2 (at grazing view A_p = 0).
///
/// ```
/// use luz::photometry::{luminance_at_angle, luminance_from_flux};
/// let t = std::f64::consts::FRAC_PI_3; // cos θ = 1/2
/// assert!((luminance_at_angle(2.0, 1.0, 0.1, t)? - 40.0).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn luminance_at_angle(flux: f64, area: f64, solid_angle: f64, theta: f64) -> Result<f64> {
    if !(theta.is_finite() && (0.0..PI / 2.0).contains(&theta)) {
        return Err(crate::Error::Domain {
            name: "theta",
            value: theta,
            expected: "an angle in [0, π/2) rad (at π/2 the patch has no projected area)",
        });
    }
    let a_p = projected_area(positive("A", area)?, theta)?;
    luminance_from_flux(flux, a_p, solid_angle)
}

/// Lambert's cosine law for a point source: E = I cos θ / r² (lux). §6.1.
///
/// θ is the angle of incidence (between the surface normal and the direction to the source) and
/// r the distance to the source. The chapter writes the distance as r in the formula and d in the
/// text; they are the same. A source behind the surface (cos θ < 0) gives E = 0: the clamp is
/// deliberate, since a surface is not lit from behind.
///
/// Preconditions: I ≥ 0, θ finite, r > 0.
///
/// ```
/// use luz::photometry::lambert_illuminance;
/// assert!((lambert_illuminance(90.0, 0.0, 3.0)? - 10.0).abs() < 1e-12);
/// assert_eq!(lambert_illuminance(90.0, 2.0, 3.0)?, 0.0); // from behind
/// # Ok::<(), luz::Error>(())
/// ```
pub fn lambert_illuminance(intensity: f64, theta: f64, distance: f64) -> Result<f64> {
    let i = non_negative("I", intensity)?;
    if !theta.is_finite() {
        return Err(crate::Error::Domain {
            name: "theta",
            value: theta,
            expected: "a finite angle in rad",
        });
    }
    let r = positive("r", distance)?;
    Ok(i * theta.cos().max(0.0) / (r * r))
}

/// Lambert's law in vector form: the illuminance at `point` (surface normal `normal`) from an
/// isotropic point source of intensity I at `source`: E = I max(N·L̂, 0) / |S − P|² (lux). §6.1.
///
/// `normal` need not be unit length (it is normalised). Preconditions: I ≥ 0, a non-zero normal,
/// the source not at the point.
///
/// ```
/// use luz::photometry::point_source_illuminance;
/// use glam::DVec3;
/// let e = point_source_illuminance(90.0, DVec3::new(0.0, 3.0, 0.0), DVec3::ZERO, DVec3::Y)?;
/// assert!((e - 10.0).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn point_source_illuminance(
    intensity: f64,
    source: DVec3,
    point: DVec3,
    normal: DVec3,
) -> Result<f64> {
    let i = non_negative("I", intensity)?;
    let n = crate::error::unit("normal", normal)?;
    let to_source = source - point;
    let d2 = to_source.length_squared();
    positive("r", d2.sqrt())?;
    let l = to_source / d2.sqrt();
    Ok(i * n.dot(l).max(0.0) / d2)
}

/// Illuminance from flux and area: E = Φ / A (lux), the definition in §6.1.
///
/// Preconditions: Φ ≥ 0, A > 0.
///
/// ```
/// use luz::photometry::illuminance;
/// assert_eq!(illuminance(500.0, 2.0)?, 250.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn illuminance(flux: f64, area: f64) -> Result<f64> {
    Ok(non_negative("Phi", flux)? / positive("A", area)?)
}

/// Luminous exitance (the chapter's "emissão luminosa"): M = Φ / A (lm/m²), the flux a source
/// emits divided by the area of its surface. §6.1. Preconditions: Φ ≥ 0, A > 0.
///
/// ```
/// use luz::photometry::luminous_exitance;
/// assert_eq!(luminous_exitance(100.0, 4.0)?, 25.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn luminous_exitance(flux: f64, area: f64) -> Result<f64> {
    Ok(non_negative("Phi", flux)? / positive("A", area)?)
}

/// Speed of light in a medium of absolute refractive index n: v = c / n (m/s). §6.1, Exercise 6.4.
///
/// Pass [`SPEED_OF_LIGHT_CHAPTER`] for the chapter's rounded c, or [`SPEED_OF_LIGHT`] for the
/// exact one. Preconditions: c > 0, n > 0 (physically n ≥ 1 for ordinary media, but metamaterials
/// and plasmas have n < 1, so only n > 0 is required).
///
/// ```
/// use luz::photometry::{speed_in_medium, SPEED_OF_LIGHT_CHAPTER};
/// assert_eq!(speed_in_medium(1.5, SPEED_OF_LIGHT_CHAPTER)?, 2.0e8);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn speed_in_medium(n: f64, c: f64) -> Result<f64> {
    Ok(positive("c", c)? / positive("n", n)?)
}

/// Where to put a screen on the segment between two isotropic sources so that both faces are
/// equally lit: the distance from source 1, x = D √I₁ / (√I₁ + √I₂) (m). Exercise 6.8.
///
/// Derivation: each source lights the face turned to it at normal incidence, so Lambert's law
/// gives I₁/x² = I₂/(D − x)²; taking square roots (both sides positive, 0 < x < D) gives
/// √I₁ (D − x) = √I₂ x. Preconditions: I₁, I₂ ≥ 0 not both zero, D > 0.
///
/// ```
/// use luz::photometry::equal_illuminance_position;
/// assert!((equal_illuminance_position(100.0, 25.0, 6.0)? - 4.0).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn equal_illuminance_position(
    intensity_1: f64,
    intensity_2: f64,
    separation: f64,
) -> Result<f64> {
    let s1 = non_negative("I1", intensity_1)?.sqrt();
    let s2 = non_negative("I2", intensity_2)?.sqrt();
    let d = positive("D", separation)?;
    if s1 + s2 == 0.0 {
        return Err(crate::Error::Degenerate {
            what: "both sources have zero intensity, so every position is equally (un)lit",
        });
    }
    Ok(d * s1 / (s1 + s2))
}

/// The common distance r from several point sources at the same height h above a floor to a
/// floor point that is equidistant from all of them, given the total illuminance E there:
/// every source is seen at the same angle, cos θ = h/r, so Lambert's law gives
/// E = Σ Iₖ cos θ / r² = (Σ Iₖ) h / r³, and r = ((Σ Iₖ) h / E)^{1/3} (m). Exercise 6.9.
///
/// Preconditions: Σ Iₖ ≥ 0, h > 0, E > 0; the result is at least h (else no floor point fits).
///
/// ```
/// use luz::photometry::equidistant_source_distance;
/// // Exercise 6.9: 90 + 630 cd at 3 m give 10 lux at r = (720 · 3 / 10)^{1/3} = 6 m.
/// assert!((equidistant_source_distance(720.0, 3.0, 10.0)? - 6.0).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn equidistant_source_distance(
    total_intensity: f64,
    height: f64,
    illuminance: f64,
) -> Result<f64> {
    let i = non_negative("I", total_intensity)?;
    let h = positive("h", height)?;
    let e = positive("E", illuminance)?;
    let r = (i * h / e).cbrt();
    if r < h {
        let most = i / (h * h);
        return Err(crate::Error::invalid(
            crate::report::Texts::by(|l| format!("E = {} lux", l.num(e))),
            crate::report::Texts::by(|l| match l {
                crate::report::Lang::En => format!(
                    "is more than the sources give anywhere on the floor (at most {} lux, right below them)",
                    l.num(most)
                ),
                crate::report::Lang::Pt => format!(
                    "é mais do que as fontes dão em qualquer ponto do piso (no máximo {} lux, logo abaixo delas)",
                    l.num(most)
                ),
            }),
        ));
    }
    Ok(r)
}

/// The horizontal distance between two sources at height h whose distances to a floor point A
/// are both r, when A lies at `offset` from the line joining the sources' feet:
/// s = 2 √(r² − h² − offset²) (m). Exercise 6.9. Errors: r ≤ 0, h < 0, an offset too large for
/// r and h (no such point).
///
/// ```
/// use luz::photometry::equidistant_sources_separation;
/// assert!((equidistant_sources_separation(6.0, 3.0, 0.0)? - 2.0 * 27f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn equidistant_sources_separation(distance: f64, height: f64, offset: f64) -> Result<f64> {
    let r = positive("r", distance)?;
    let h = non_negative("h", height)?;
    let o = non_negative("offset", offset.abs())?;
    let half2 = r * r - h * h - o * o;
    if half2 < 0.0 {
        return Err(crate::Error::invalid(
            "offset",
            crate::report::Texts::by(|l| match l {
                crate::report::Lang::En => format!(
                    "= {} m puts A farther than r = {} m from the lamps",
                    l.num(offset),
                    l.num(r)
                ),
                crate::report::Lang::Pt => format!(
                    "= {} m põe A mais longe das lâmpadas do que r = {} m",
                    l.num(offset),
                    l.num(r)
                ),
            }),
        ));
    }
    Ok(2.0 * half2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_solid_angle_matches_the_cosine_form_and_keeps_digits_when_small() {
        // Closed form 2π(1 − cos θ) at a moderate angle, computed here independently.
        let t: f64 = 0.7;
        let expected = 2.0 * PI * (1.0 - t.cos());
        assert!((cone_solid_angle(t).unwrap() - expected).abs() < 1e-14);
        // Small angle: ω ≈ π θ² (area of a disc of radius θ on the unit sphere), and the
        // cosine form would have lost about half its digits here.
        let t = 1e-6;
        let w = cone_solid_angle(t).unwrap();
        assert!((w / (PI * t * t) - 1.0).abs() < 1e-12);
        assert!((cone_solid_angle(PI).unwrap() - SPHERE_SOLID_ANGLE).abs() < 1e-14);
        assert!(cone_solid_angle(-0.1).is_err());
    }

    #[test]
    fn small_area_solid_angle_tends_to_the_exact_cone() {
        // A disc of radius a at distance r: exact ω = 2π(1 − r/√(r² + a²)).
        let (a, r): (f64, f64) = (0.01, 10.0);
        let exact = 2.0 * PI * (1.0 - r / (r * r + a * a).sqrt());
        let approx = small_area_solid_angle(PI * a * a, r).unwrap();
        assert!((approx / exact - 1.0).abs() < 1e-5);
    }

    #[test]
    fn flux_and_intensity_are_inverse() {
        let phi = isotropic_flux(37.0).unwrap();
        assert!((isotropic_intensity(phi).unwrap() - 37.0).abs() < 1e-12);
        assert!(isotropic_flux(-1.0).is_err());
        assert!(intensity_from_flux(1.0, 0.0).is_err());
    }

    #[test]
    fn luminance_forms_agree() {
        // L = I/A_p with I = Φ/ω equals Φ/(A_p ω).
        let (phi, ap, w) = (3.0, 0.2, 0.05);
        let via_i = luminance_from_intensity(intensity_from_flux(phi, w).unwrap(), ap).unwrap();
        assert!((via_i - luminance_from_flux(phi, ap, w).unwrap()).abs() < 1e-12);
        assert!(luminance_at_angle(1.0, 1.0, 1.0, PI / 2.0).is_err());
    }

    #[test]
    fn lambert_vector_form_equals_angle_form() {
        // Source at (3, 4, 0) seen from the origin with normal +y: r = 5, cos θ = 4/5.
        let e = point_source_illuminance(50.0, DVec3::new(3.0, 4.0, 0.0), DVec3::ZERO, DVec3::Y)
            .unwrap();
        let theta = (4.0f64 / 5.0).acos();
        assert!((e - lambert_illuminance(50.0, theta, 5.0).unwrap()).abs() < 1e-13);
        assert!((e - 50.0 * 0.8 / 25.0).abs() < 1e-13);
        assert!(point_source_illuminance(1.0, DVec3::ZERO, DVec3::ZERO, DVec3::Y).is_err());
        assert!(point_source_illuminance(1.0, DVec3::Y, DVec3::ZERO, DVec3::ZERO).is_err());
    }

    #[test]
    fn equal_illuminance_balances_lambert() {
        let x = equal_illuminance_position(100.0, 25.0, 6.0).unwrap();
        let e1 = lambert_illuminance(100.0, 0.0, x).unwrap();
        let e2 = lambert_illuminance(25.0, 0.0, 6.0 - x).unwrap();
        assert!((e1 - e2).abs() < 1e-12);
        assert!(equal_illuminance_position(0.0, 0.0, 1.0).is_err());
    }

    #[test]
    fn speed_of_light_in_glass() {
        // Exact c / 1.5 = 199 861 638.666… m/s.
        let v = speed_in_medium(1.5, SPEED_OF_LIGHT).unwrap();
        assert!((v - 199_861_638.666_666_7).abs() < 1e-6);
        assert!(speed_in_medium(0.0, SPEED_OF_LIGHT).is_err());
    }
}
