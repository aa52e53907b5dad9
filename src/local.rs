//! Local illumination models (§6.3): the reflection and halfway vectors, the specular terms the
//! chapter lists (Phong, Blinn, and the one it attributes to Romney), and Eqs. 6.2–6.4 with a
//! per-term breakdown.
//!
//! Vector conventions, as in the chapter and in Foley et al.: every vector points *away* from the
//! surface point. N is the surface normal, L points to the light, V to the viewer, R is the
//! mirror image of L about N and H the unit bisector of L and V. All are normalised by the
//! functions that take them, so any non-zero length is accepted.
//!
//! Clamping, stated once for every function here: a negative N·L means the light is behind the
//! surface, and then both its diffuse and its specular terms are 0; a negative R·V or N·H gives a
//! specular factor of 0. Without these clamps a light behind a surface would *darken* it.

use crate::error::{Error, Result, in_range, non_negative, unit};
use crate::light::Incidence;
use crate::optics;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The mirror reflection of the light vector: R = 2N(N·L) − L (unit). §6.3, Exercise 6.10.
///
/// N and L are normalised first. This is [`optics::reflect`] applied to the direction of
/// propagation −L: the same law of reflection, written for a vector that points to the light.
///
/// ```
/// use luz::local::reflection_vector;
/// use glam::DVec3;
/// let r = reflection_vector(DVec3::Y, DVec3::new(1.0, 1.0, 0.0))?;
/// assert!((r - DVec3::new(-1.0, 1.0, 0.0).normalize()).length() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn reflection_vector(normal: DVec3, to_light: DVec3) -> Result<DVec3> {
    let l = unit("L", to_light)?;
    let n = unit("N", normal)?;
    optics::reflect(-l, n)
}

/// The halfway vector H = (L + V)/|L + V| (unit), the bisector of the directions to the light and
/// to the viewer (§6.3, Blinn). Errors: L or V zero, or L = −V (no bisector).
///
/// ```
/// use luz::local::halfway_vector;
/// use glam::DVec3;
/// let h = halfway_vector(DVec3::X, DVec3::Y)?;
/// assert!((h - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
/// assert!(halfway_vector(DVec3::X, -DVec3::X).is_err());
/// # Ok::<(), luz::Error>(())
/// ```
pub fn halfway_vector(to_light: DVec3, to_viewer: DVec3) -> Result<DVec3> {
    let s = unit("L", to_light)? + unit("V", to_viewer)?;
    s.try_normalize().ok_or(Error::Degenerate {
        what: "L and V point in opposite directions, so they have no halfway vector",
    })
}

fn exponent(n: f64) -> Result<f64> {
    non_negative("n", n)
}

/// Phong's specular factor f_s = max(R̂·V̂, 0)ⁿ (§6.3, Phong 1975). R and V are normalised first.
/// Errors: a zero vector, a negative or non-finite exponent.
///
/// ```
/// use luz::local::phong_specular;
/// use glam::DVec3;
/// let f = phong_specular(DVec3::Y, DVec3::new(1.0, 1.0, 0.0), 2.0)?; // cos 45° squared
/// assert!((f - 0.5).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn phong_specular(reflection: DVec3, to_viewer: DVec3, n: f64) -> Result<f64> {
    let c = unit("R", reflection)?.dot(unit("V", to_viewer)?);
    Ok(c.max(0.0).powf(exponent(n)?))
}

/// Blinn's specular factor f_s = max(N̂·Ĥ, 0)ⁿ (§6.3, Blinn 1977; the N·H of Eq. 6.4).
///
/// The chapter prints Blinn's factor as (V·H)ⁿ, which does not depend on the normal at all
/// (V·H = L·H is half the angle between L and V); Blinn's term, and Eq. 6.4 itself, use N·H.
/// See the errata. Errors: a zero vector, a negative or non-finite exponent.
///
/// ```
/// use luz::local::{blinn_specular, halfway_vector};
/// use glam::DVec3;
/// let h = halfway_vector(DVec3::new(1.0, 1.0, 0.0), DVec3::new(-1.0, 1.0, 0.0))?;
/// assert!((blinn_specular(DVec3::Y, h, 50.0)? - 1.0).abs() < 1e-15); // mirror configuration
/// # Ok::<(), luz::Error>(())
/// ```
pub fn blinn_specular(normal: DVec3, halfway: DVec3, n: f64) -> Result<f64> {
    let c = unit("N", normal)?.dot(unit("H", halfway)?);
    Ok(c.max(0.0).powf(exponent(n)?))
}

/// The specular exponent that halves the highlight at angle β between N and H:
/// (cos β)ⁿ = 1/2, so n = −ln 2 / ln(cos β). §6.3 (the chapter's n = −ln 2/ln(N·H)).
///
/// β is the highlight's half-width at half maximum, in (0, π/2) rad; a narrower highlight gives a
/// larger n. Errors: β outside (0, π/2).
///
/// ```
/// use luz::local::blinn_exponent_from_half_width;
/// let n = blinn_exponent_from_half_width(10f64.to_radians())?;
/// assert!((10f64.to_radians().cos().powf(n) - 0.5).abs() < 1e-14);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn blinn_exponent_from_half_width(half_width: f64) -> Result<f64> {
    let beta = in_range(
        "beta",
        half_width,
        f64::MIN_POSITIVE,
        std::f64::consts::FRAC_PI_2 * (1.0 - f64::EPSILON),
        "a half-width in (0, π/2) rad",
    )?;
    let c = beta.cos();
    if c >= 1.0 {
        // β so small that cos β rounds to 1: no finite exponent is that sharp in f64.
        return Err(Error::Domain {
            name: "beta",
            value: half_width,
            expected: "a half-width large enough that cos β < 1 in f64 (β > 1e-8 rad)",
        });
    }
    Ok(-std::f64::consts::LN_2 / c.ln())
}

/// The factor the chapter attributes to Romney: f_s = (N̂·L̂)²/d², clamped to 0 for a light
/// behind the surface.
///
/// As printed it does not involve the viewer at all, so it cannot place a highlight: it is a
/// cos² fall-off with the inverse square of the distance d to the light, a sharper diffuse term.
/// We could not reach Romney, Watkins and Evans (1969) to check the attribution; the errata page
/// says so. Implemented as printed so that its behaviour can be shown, not as a specular model.
/// Errors: a zero vector, d ≤ 0.
///
/// ```
/// use luz::local::romney_factor;
/// use glam::DVec3;
/// let f = romney_factor(DVec3::Y, DVec3::new(1.0, 1.0, 0.0), 2.0)?; // cos² 45° / 4
/// assert!((f - 0.125).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn romney_factor(normal: DVec3, to_light: DVec3, distance: f64) -> Result<f64> {
    let c = unit("N", normal)?.dot(unit("L", to_light)?).max(0.0);
    let d = crate::error::positive("d", distance)?;
    Ok(c * c / (d * d))
}

/// The reflection coefficients and specular exponent of a surface (§6.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// k_a ∈ [0, 1]: reflection of ambient light (the chapter's k₀ in Eq. 6.2).
    pub ka: f64,
    /// k_d ∈ [0, 1]: diffuse reflection.
    pub kd: f64,
    /// k_s ∈ [0, 1]: specular reflection.
    pub ks: f64,
    /// The specular exponent n (or m) ≥ 0: large for a small, sharp highlight.
    pub exponent: f64,
}

impl Material {
    /// A material with its coefficients checked: k_a, k_d, k_s ∈ [0, 1], n ≥ 0.
    ///
    /// ```
    /// use luz::local::Material;
    /// assert!(Material::new(0.1, 0.7, 0.3, 20.0).is_ok());
    /// assert!(Material::new(0.1, 1.7, 0.3, 20.0).is_err());
    /// ```
    pub fn new(ka: f64, kd: f64, ks: f64, exponent: f64) -> Result<Self> {
        let m = Self {
            ka,
            kd,
            ks,
            exponent,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks a material built directly (as by serde). See [`Material::new`].
    ///
    /// ```
    /// use luz::local::Material;
    /// let m = Material { ka: 0.1, kd: 0.5, ks: 0.5, exponent: -3.0 };
    /// assert!(m.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        in_range("ka", self.ka, 0.0, 1.0, "a coefficient in [0, 1]")?;
        in_range("kd", self.kd, 0.0, 1.0, "a coefficient in [0, 1]")?;
        in_range("ks", self.ks, 0.0, 1.0, "a coefficient in [0, 1]")?;
        exponent(self.exponent)?;
        Ok(())
    }
}

/// Which specular term a model uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Specular {
    /// Phong, (R·V)ⁿ: Eq. 6.3.
    Phong,
    /// Blinn, (N·H)ⁿ: Eq. 6.4.
    Blinn,
}

/// One light as the local model sees it at a point: the intensities of Eq. 6.2 and the
/// direction L to it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightTerm {
    /// I_a,i: the ambient light this source adds (Eq. 6.2); 0 in most scenes.
    pub ambient: f64,
    /// I_d,i: the intensity that feeds the diffuse term (attenuation included).
    pub diffuse: f64,
    /// I_s,i: the intensity that feeds the specular term (attenuation included).
    pub specular: f64,
    /// L: the direction to the light (any non-zero length).
    pub to_light: DVec3,
}

impl LightTerm {
    /// The light of Eqs. 6.3–6.4: one intensity I_i, attenuated by f_at, feeding both the diffuse
    /// and the specular terms (I_d,i = I_s,i = f_at I_i), no ambient part.
    ///
    /// ```
    /// use luz::local::LightTerm;
    /// use glam::DVec3;
    /// let t = LightTerm::new(100.0, 0.5, DVec3::Y);
    /// assert_eq!((t.diffuse, t.specular, t.ambient), (50.0, 50.0, 0.0));
    /// ```
    pub fn new(intensity: f64, attenuation: f64, to_light: DVec3) -> Self {
        let i = intensity * attenuation;
        Self {
            ambient: 0.0,
            diffuse: i,
            specular: i,
            to_light,
        }
    }

    /// The light that a source delivers at a point ([`Incidence`]): I_d = I_s = I f_at (spot
    /// factor included), L = the incidence's direction.
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use luz::local::LightTerm;
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(0.0, 2.0, 0.0), 8.0, Attenuation::InverseSquare)?;
    /// let t = LightTerm::from_incidence(&lamp.incidence(DVec3::ZERO)?);
    /// assert_eq!(t.diffuse, 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn from_incidence(incidence: &Incidence) -> Self {
        Self {
            ambient: 0.0,
            diffuse: incidence.intensity,
            specular: incidence.intensity,
            to_light: incidence.to_light,
        }
    }
}

/// The contribution of one light at a point, term by term.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightContribution {
    /// N̂·L̂ before clamping (negative: the light is behind the surface).
    pub n_dot_l: f64,
    /// The cosine the specular term raises to the power n: R̂·V̂ (Phong) or N̂·Ĥ (Blinn), before
    /// clamping; 0 when the light is behind the surface.
    pub specular_cosine: f64,
    /// R (Phong) or H (Blinn), unit; zero when the light is behind the surface.
    pub specular_vector: DVec3,
    /// f_s = max(cosine, 0)ⁿ, 0 when the light is behind the surface.
    pub specular_factor: f64,
    /// k_d I_d,i max(N̂·L̂, 0).
    pub diffuse: f64,
    /// k_s I_s,i f_s.
    pub specular: f64,
}

/// The luminance at a point, with every term of Eq. 6.2 shown separately.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Illumination {
    /// k_a (I_A + Σᵢ I_a,i).
    pub ambient: f64,
    /// One entry per light, in the order given.
    pub lights: Vec<LightContribution>,
    /// The sum of all the terms.
    pub total: f64,
}

/// Eq. 6.2 (and so Eqs. 6.3 and 6.4): the luminance at a surface point,
/// I = k_a(I_A + Σᵢ I_a,i) + k_d Σᵢ I_d,i max(N̂·L̂ᵢ, 0) + k_s Σᵢ I_s,i f_s,
/// with f_s = max(R̂ᵢ·V̂, 0)ⁿ for [`Specular::Phong`] (Eq. 6.3) and max(N̂·Ĥᵢ, 0)ⁿ for
/// [`Specular::Blinn`] (Eq. 6.4). Build the lights with [`LightTerm::new`] (I_d = I_s = f_at I)
/// for Eqs. 6.3–6.4, or set I_a, I_d, I_s apart for Eq. 6.2.
///
/// The attenuation f_at multiplies each light's terms inside the sum, as in Foley's Eq. 16.14:
/// the chapter writes it outside the sum, which is only right when every light is at the same
/// distance (see the errata). A light behind the surface (N·L ≤ 0) contributes no diffuse and no
/// specular light.
///
/// Errors: a zero N or V (or L of a light), a material outside its ranges, a negative intensity.
///
/// ```
/// use luz::local::{illuminate, LightTerm, Material, Specular};
/// use glam::DVec3;
/// let m = Material::new(0.1, 0.6, 0.3, 10.0)?;
/// let light = LightTerm::new(1.0, 1.0, DVec3::new(0.0, 1.0, 1.0));
/// let i = illuminate(&m, 1.0, &[light], DVec3::Y, DVec3::new(0.0, 1.0, -1.0), Specular::Phong)?;
/// // ambient 0.1, diffuse 0.6 cos 45°, and a mirror configuration: specular 0.3.
/// assert!((i.total - (0.1 + 0.6 * 0.5f64.sqrt() + 0.3)).abs() < 1e-12);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn illuminate(
    material: &Material,
    ambient: f64,
    lights: &[LightTerm],
    normal: DVec3,
    to_viewer: DVec3,
    specular: Specular,
) -> Result<Illumination> {
    material.validate()?;
    let n = unit("N", normal)?;
    let v = unit("V", to_viewer)?;
    let mut ambient_sum = non_negative("I_A", ambient)?;
    let mut contributions = Vec::with_capacity(lights.len());
    for light in lights {
        ambient_sum += non_negative("I_a", light.ambient)?;
        contributions.push(contribution(material, light, n, v, specular)?);
    }
    let ambient_term = material.ka * ambient_sum;
    let total = ambient_term
        + contributions
            .iter()
            .map(|c| c.diffuse + c.specular)
            .sum::<f64>();
    Ok(Illumination {
        ambient: ambient_term,
        lights: contributions,
        total,
    })
}

/// Phong's model, Eq. 6.3: [`illuminate`] with the (R·V)ⁿ term.
///
/// ```
/// use luz::local::{phong_model, LightTerm, Material};
/// use glam::DVec3;
/// let m = Material::new(0.0, 1.0, 0.0, 1.0)?; // a Lambertian surface
/// let i = phong_model(&m, 0.0, &[LightTerm::new(2.0, 1.0, DVec3::Y)], DVec3::Y, DVec3::X)?;
/// assert_eq!(i.total, 2.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn phong_model(
    material: &Material,
    ambient: f64,
    lights: &[LightTerm],
    normal: DVec3,
    to_viewer: DVec3,
) -> Result<Illumination> {
    illuminate(
        material,
        ambient,
        lights,
        normal,
        to_viewer,
        Specular::Phong,
    )
}

/// The halfway-vector model, Eq. 6.4: [`illuminate`] with the (N·H)ⁿ term.
///
/// ```
/// use luz::local::{blinn_model, LightTerm, Material};
/// use glam::DVec3;
/// let m = Material::new(0.0, 0.0, 1.0, 1.0)?;
/// let l = DVec3::new(1.0, 1.0, 0.0);
/// let i = blinn_model(&m, 0.0, &[LightTerm::new(1.0, 1.0, l)], DVec3::Y, DVec3::Y)?;
/// // H bisects L (45°) and V (0°): N·H = cos 22.5°.
/// assert!((i.total - 22.5f64.to_radians().cos()).abs() < 1e-15);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn blinn_model(
    material: &Material,
    ambient: f64,
    lights: &[LightTerm],
    normal: DVec3,
    to_viewer: DVec3,
) -> Result<Illumination> {
    illuminate(
        material,
        ambient,
        lights,
        normal,
        to_viewer,
        Specular::Blinn,
    )
}

/// The diffuse and specular terms of one light at a point (the per-light part of Eq. 6.2):
/// k_d I_d max(N̂·L̂, 0) and k_s I_s f_s, with f_s of the chosen model, both 0 when the light is
/// behind the surface. N and V must be unit vectors (they are not normalised here: this is the
/// inner loop of [`illuminate`] and of the tracer); L is normalised. The material is not
/// validated here either. Errors: a zero L, a negative intensity, L = −V with Blinn.
///
/// ```
/// use luz::local::{light_contribution, LightTerm, Material, Specular};
/// use glam::DVec3;
/// let m = Material::new(0.0, 0.5, 0.5, 1.0)?;
/// let c = light_contribution(&m, &LightTerm::new(2.0, 1.0, DVec3::Y), DVec3::Y, DVec3::Y, Specular::Phong)?;
/// assert_eq!((c.diffuse, c.specular), (1.0, 1.0));
/// # Ok::<(), luz::Error>(())
/// ```
pub fn light_contribution(
    material: &Material,
    light: &LightTerm,
    n: DVec3,
    v: DVec3,
    specular: Specular,
) -> Result<LightContribution> {
    contribution(material, light, n, v, specular)
}

/// [`light_contribution`] for what a light source delivers ([`Incidence`]): its L is unit and
/// its intensity finite and ≥ 0 by the light's construction, so neither is checked or
/// normalised again — the tracer's inner loop. N and V unit, as for [`light_contribution`].
/// Errors: L = −V with Blinn (no halfway vector).
///
/// ```
/// use luz::light::{Attenuation, PointLight};
/// use luz::local::{incidence_contribution, light_contribution, LightTerm, Material, Specular};
/// use glam::DVec3;
/// let m = Material::new(0.0, 0.5, 0.5, 10.0)?;
/// let inc = PointLight::new(DVec3::new(1.0, 2.0, 0.0), 4.0, Attenuation::None)?.incidence(DVec3::ZERO)?;
/// let c = incidence_contribution(&m, &inc, DVec3::Y, DVec3::Y, Specular::Phong)?;
/// let checked = light_contribution(&m, &LightTerm::from_incidence(&inc), DVec3::Y, DVec3::Y, Specular::Phong)?;
/// // L is unit already: normalising it again moves it by an ulp at most.
/// assert!((c.diffuse - checked.diffuse).abs() < 1e-14 * checked.diffuse);
/// assert!((c.specular - checked.specular).abs() < 1e-13 * checked.specular);
/// assert!(c.diffuse > 0.8 && c.specular > 0.0);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn incidence_contribution(
    material: &Material,
    incidence: &Incidence,
    n: DVec3,
    v: DVec3,
    specular: Specular,
) -> Result<LightContribution> {
    let i = incidence.intensity;
    terms(
        material,
        [i, i],
        incidence.to_light,
        n,
        v,
        specular,
        |l, v| {
            (l + v).try_normalize().ok_or(Error::Degenerate {
                what: "L and V point in opposite directions, so they have no halfway vector",
            })
        },
    )
}

fn contribution(
    material: &Material,
    light: &LightTerm,
    n: DVec3,
    v: DVec3,
    specular: Specular,
) -> Result<LightContribution> {
    let i_d = non_negative("I_d", light.diffuse)?;
    let i_s = non_negative("I_s", light.specular)?;
    let l = unit("L", light.to_light)?;
    terms(material, [i_d, i_s], l, n, v, specular, halfway_vector)
}

/// The per-light terms from checked inputs: intensities [I_d, I_s], unit L, N, V, and how to
/// find the halfway vector (Blinn).
#[inline(always)]
fn terms(
    material: &Material,
    [i_d, i_s]: [f64; 2],
    l: DVec3,
    n: DVec3,
    v: DVec3,
    specular: Specular,
    halfway: impl FnOnce(DVec3, DVec3) -> Result<DVec3>,
) -> Result<LightContribution> {
    let n_dot_l = n.dot(l);
    let lit = n_dot_l > 0.0;
    let (vector, cosine) = match (lit, specular) {
        (false, _) => (DVec3::ZERO, 0.0),
        (true, Specular::Phong) => {
            // R = 2N(N·L) − L: the law of reflection of −L (see reflection_vector).
            let r = optics::reflect_unit(-l, n);
            (r, r.dot(v))
        }
        (true, Specular::Blinn) => {
            let h = halfway(l, v)?;
            (h, n.dot(h))
        }
    };
    let factor = if lit {
        specular_power(cosine.max(0.0), material.exponent)
    } else {
        0.0
    };
    Ok(LightContribution {
        n_dot_l,
        specular_cosine: cosine,
        specular_vector: vector,
        specular_factor: factor,
        diffuse: material.kd * i_d * n_dot_l.max(0.0),
        specular: material.ks * i_s * factor,
    })
}

/// xⁿ for the specular factor: by repeated squaring when n is a whole number (the usual case,
/// and several times faster than `powf`), else `powf`. "Whole" is tested by converting to i32
/// and back, not by `fract`, which the baseline x86-64 target makes a library call (SSE2 has no
/// rounding instruction) once per light sample.
fn specular_power(x: f64, n: f64) -> f64 {
    if n <= i32::MAX as f64 && f64::from(n as i32) == n {
        x.powi(n as i32)
    } else {
        x.powf(n)
    }
}
