//! The steps that the exercises and `luz calc` share: one place writes how Snell's law, the
//! critical angle, an isotropic source, a ray against a plane or a sphere, the specular vectors
//! of Eqs. 6.3–6.4 and a hemicube's sum are explained. Each computes with the library and
//! returns what it found, so the caller can go on.

use crate::error::Result;
use crate::intersect::Ray;
use crate::intersect::plane::{PlaneIntersection, intersect_plane};
use crate::intersect::quadric::Quadric;
use crate::intersect::sphere::{Sphere, SphereMethod};
use crate::local::{self, LightTerm, Material};
use crate::optics::{self, Refraction};
use crate::photometry;
use crate::report::{Step, Value, Work, formula};
use glam::DVec3;

fn v3(v: DVec3) -> Value {
    Value::Vector(v.to_array().to_vec())
}

/// A medium at an interface: its index and how the formulas name it (`n₁`, `n_glass`).
#[derive(Clone, Copy)]
pub(crate) struct Medium<'a> {
    pub(crate) name: &'a str,
    pub(crate) tex: &'a str,
    pub(crate) n: f64,
}

/// How a step names the angles of incidence and refraction, in Unicode and in LaTeX.
#[derive(Clone, Copy)]
pub(crate) struct Angles<'a> {
    pub(crate) incident: (&'a str, &'a str),
    pub(crate) refracted: (&'a str, &'a str),
}

/// θᵢ and θₜ.
pub(crate) const INCIDENT_REFRACTED: Angles = Angles {
    incident: ("θᵢ", r"\theta_i"),
    refracted: ("θₜ", r"\theta_t"),
};

/// Snell's law from `from` into `to` at incidence `theta` (radians), as one step that says
/// `text` with the angles named by `angles`; total internal reflection is stated as `tir` and
/// returned as such.
pub(crate) fn snell(
    w: &mut Work,
    text: String,
    theta: f64,
    [from, to]: [Medium; 2],
    angles: Angles,
    tir: &str,
) -> Result<Refraction<f64>> {
    let ((i, i_tex), (t, t_tex)) = (angles.incident, angles.refracted);
    let r = optics::snell(theta, from.n, to.n)?;
    let ratio = format!(
        "{} · sin {}° / {}",
        w.num(from.n),
        w.num(theta.to_degrees()),
        w.num(to.n)
    );
    let step = match r {
        Refraction::Transmitted(refracted) => Step::new(text)
            .math(
                &format!("{t} = asin({} sin {i} / {})", from.name, to.name),
                &format!(
                    r"{t_tex} = \arcsin\frac{{{}\sin {i_tex}}}{{{}}}",
                    from.tex, to.tex
                ),
            )
            .with(format!("asin({ratio})"))
            .value(Value::Number(refracted.to_degrees()), "°"),
        Refraction::TotalInternalReflection => Step::new(text)
            .math(
                &format!("{} sin {i} / {} > 1", from.name, to.name),
                &format!(r"\frac{{{}\sin {i_tex}}}{{{}}} > 1", from.tex, to.tex),
            )
            .with({
                let q = from.n * theta.sin() / to.n;
                if q.is_finite() {
                    format!("{ratio} = {}", w.num(q))
                } else {
                    // The ratio overflows: compare without dividing.
                    format!(
                        "{} · sin {}° = {} > {}",
                        w.num(from.n),
                        w.num(theta.to_degrees()),
                        w.num(from.n * theta.sin()),
                        w.num(to.n)
                    )
                }
            })
            .value(Value::Text(tir.to_string()), ""),
    };
    w.push(step);
    Ok(r)
}

/// The critical angle for light going from `from` into `to`, as a step (`None`, and a step
/// saying so, when `to` is as dense or denser: every angle refracts).
pub(crate) fn critical_angle(
    w: &mut Work,
    text: String,
    from: Medium,
    to: Medium,
) -> Result<Option<f64>> {
    let c = optics::critical_angle(from.n, to.n)?;
    let step = match c {
        Some(c) => Step::new(text)
            .math(
                &format!("θc = asin({} / {})", to.name, from.name),
                &format!(r"\theta_c = \arcsin\frac{{{}}}{{{}}}", to.tex, from.tex),
            )
            .with(format!("asin({} / {})", w.num(to.n), w.num(from.n)))
            .value(Value::Number(c.to_degrees()), "°"),
        None => Step::new(w.t(
            "No critical angle: going into a denser (or equal) medium, every angle refracts.",
            "Sem ângulo crítico: indo para um meio mais denso (ou igual), todo ângulo refrata.",
        ))
        .math(
            &format!("{} / {} ≥ 1", to.name, from.name),
            &format!(r"\frac{{{}}}{{{}}} \ge 1", to.tex, from.tex),
        )
        .with(format!("{} / {}", w.num(to.n), w.num(from.n))),
    };
    w.push(step);
    Ok(c)
}

/// The Fresnel equations for unpolarised light from `n1` into `n2` at incidence `t` (radians):
/// cos θₜ, R_s and R_p, R and T, as steps and answers.
pub(crate) fn fresnel(w: &mut Work, n1: f64, n2: f64, t: f64) -> Result<()> {
    if !(0.0..=std::f64::consts::FRAC_PI_2).contains(&t) {
        return Err(crate::Error::Domain {
            name: "theta",
            value: t.to_degrees(),
            expected: "an angle of incidence in [0°, 90°]",
        });
    }
    let f = optics::fresnel(n1, n2, t.cos())?;
    match f.cos_theta_t {
        Some(ct) => w.push(
            Step::new(w.t("cos θₜ from Snell's law:", "cos θₜ pela lei de Snell:"))
                .math(
                    "cos θₜ = √(1 − (n₁/n₂)² sin²θᵢ)",
                    r"\cos\theta_t = \sqrt{1 - (n_1/n_2)^2\sin^2\theta_i}",
                )
                .with(format!(
                    "√(1 − ({}/{})² sin² {}°)",
                    w.num(n1),
                    w.num(n2),
                    w.num(t.to_degrees())
                ))
                .value(Value::Number(ct), ""),
        ),
        None => w.note(w.t(
            "Beyond the critical angle: total internal reflection, R = 1.",
            "Além do ângulo crítico: reflexão total interna, R = 1.",
        )),
    }
    w.push(Step::new(w.t("Reflectances for s and p polarisation:", "Refletâncias para as polarizações s e p:"))
.math("R_s = ((n₁cos θᵢ − n₂cos θₜ)/(n₁cos θᵢ + n₂cos θₜ))², R_p = ((n₂cos θᵢ − n₁cos θₜ)/(n₂cos θᵢ + n₁cos θₜ))²", r"R_s = \left(\frac{n_1\cos\theta_i - n_2\cos\theta_t}{n_1\cos\theta_i + n_2\cos\theta_t}\right)^2,\ R_p = \left(\frac{n_2\cos\theta_i - n_1\cos\theta_t}{n_2\cos\theta_i + n_1\cos\theta_t}\right)^2")
.value(Value::points([("R_s", vec![f.reflectance_s]), ("R_p", vec![f.reflectance_p])]), ""));
    w.push(
        Step::new(w.t(
            "Unpolarised reflectance and transmittance:",
            "Refletância e transmitância não polarizadas:",
        ))
        .math(
            "R = (R_s + R_p)/2, T = 1 − R",
            r"R = \frac{R_s + R_p}{2},\quad T = 1 - R",
        )
        .with(format!(
            "({} + {})/2",
            w.num(f.reflectance_s),
            w.num(f.reflectance_p)
        ))
        .value(
            Value::points([("R", vec![f.reflectance]), ("T", vec![f.transmittance])]),
            "",
        ),
    );
    w.answer("reflectance", "R", Value::Number(f.reflectance), "");
    w.answer("transmittance", "T", Value::Number(f.transmittance), "");
    w.answer("reflectance_s", "R_s", Value::Number(f.reflectance_s), "");
    w.answer("reflectance_p", "R_p", Value::Number(f.reflectance_p), "");
    Ok(())
}

/// Brewster's angle from `n1` into `n2`, as a step and the answer.
pub(crate) fn brewster(w: &mut Work, n1: f64, n2: f64) -> Result<()> {
    let b = optics::brewster_angle(n1, n2)?;
    w.push(
        Step::new(w.t(
            "At Brewster's angle the reflected light is wholly s-polarised (R_p = 0):",
            "No ângulo de Brewster a luz refletida é toda polarizada s (R_p = 0):",
        ))
        .math("θ_B = atan(n₂/n₁)", r"\theta_B = \arctan\frac{n_2}{n_1}")
        .with(format!("atan({}/{})", w.num(n2), w.num(n1)))
        .value(Value::Number(b.to_degrees()), "°"),
    );
    w.answer("brewster_angle", "θ_B", Value::Number(b.to_degrees()), "°");
    Ok(())
}

/// Lambert's law for a source of `intensity` (cd) at distance `r` (m) and incidence `t`
/// (radians), as a step and the answer (lux).
pub(crate) fn lambert(w: &mut Work, intensity: f64, t: f64, r: f64) -> Result<()> {
    let e = photometry::lambert_illuminance(intensity, t, r)?;
    w.push(
        Step::new(w.t("Lambert's law:", "Lei de Lambert:"))
            .math("E = I cos θ / r²", r"E = \frac{I\cos\theta}{r^2}")
            .with(format!(
                "{} · cos {}° / {}²",
                w.num(intensity),
                w.num(t.to_degrees()),
                w.num(r)
            ))
            .value(Value::Number(e), "lux"),
    );
    w.answer("illuminance", "E", Value::Number(e), "lux");
    Ok(())
}

/// The flux of an isotropic source of intensity `intensity` (cd), as a step; Φ in lm.
pub(crate) fn isotropic_flux(w: &mut Work, intensity: f64) -> Result<f64> {
    let phi = photometry::isotropic_flux(intensity)?;
    w.push(
        Step::new(w.t(
            "Flux is intensity times solid angle.",
            "O fluxo é a intensidade vezes o ângulo sólido.",
        ))
        .formula(formula::ISOTROPIC_FLUX)
        .with(format!("4π · {}", w.num(intensity)))
        .value(Value::Number(phi), "lm"),
    );
    Ok(phi)
}

/// A ray against the plane through `p0` with normal `n`: the denominator, t, the point and its
/// check, and the answers (meets, t, P).
pub(crate) fn plane(w: &mut Work, ray: &Ray, p0: DVec3, n: DVec3) -> Result<()> {
    let nd = n.dot(ray.direction);
    w.push(
        Step::new(w.t(
            "The denominator n·d (zero: the ray is parallel to the plane):",
            "O denominador n·d (zero: o raio é paralelo ao plano):",
        ))
        .math("n·d", r"\vec n\cdot\vec d")
        .with(format!("{} · {}", w.vec3(n), w.vec3(ray.direction)))
        .value(Value::Number(nd), ""),
    );
    let meets = w.t("meets", "intersecta");
    let t_substituted = format!(
        "{} · {} / {}",
        w.vec3(n),
        w.vec3(p0 - ray.origin),
        w.numc(nd)
    );
    match intersect_plane(ray, p0, n, 0.0)? {
        PlaneIntersection::Hit(h) => {
            w.push(
                Step::new(w.t(
                    "The ray parameter at the plane:",
                    "O parâmetro do raio no plano:",
                ))
                .formula(formula::PLANE_T)
                .with(t_substituted)
                .value(Value::Number(h.t), ""),
            );
            w.push(
                Step::new(w.t(
                    "t > 0, so the ray meets the plane at",
                    "t > 0, então o raio encontra o plano em",
                ))
                .formula(formula::RAY_POINT)
                .with(format!(
                    "{} + {} · {}",
                    w.vec3(ray.origin),
                    w.num(h.t),
                    w.vec3(ray.direction)
                ))
                .value(v3(h.point), ""),
            );
            w.push(
                Step::new(w.t("Check: P is on the plane.", "Verificação: P está no plano."))
                    .math("(P − P₀)·n", r"(P - P_0)\cdot\vec n")
                    .with(format!("{} · {}", w.vec3(h.point - p0), w.vec3(n)))
                    .value(Value::Number((h.point - p0).dot(n)), ""),
            );
            w.answer("meets", &meets, Value::Text(w.t("yes", "sim")), "");
            w.answer("t", "t", Value::Number(h.t), "");
            w.answer("point", "P", v3(h.point), "");
        }
        PlaneIntersection::Behind { t } => {
            w.push(
                Step::new(w.t(
                    "The line meets the plane behind the ray's origin (t ≤ 0): the ray does not.",
                    "A reta encontra o plano atrás da origem do raio (t ≤ 0): o raio não.",
                ))
                .formula(formula::PLANE_T)
                .with(t_substituted)
                .value(Value::Number(t), ""),
            );
            let no = w.t(
                "no: the plane is behind the ray",
                "não: o plano está atrás do raio",
            );
            w.answer("meets", &meets, Value::Text(no), "");
        }
        PlaneIntersection::Parallel => {
            w.note(w.t(
                "n·d = 0 and P_s is off the plane: no intersection.",
                "n·d = 0 e P_s está fora do plano: sem interseção.",
            ));
            let no = w.t(
                "no: the ray is parallel to the plane",
                "não: o raio é paralelo ao plano",
            );
            w.answer("meets", &meets, Value::Text(no), "");
        }
        PlaneIntersection::InPlane => {
            w.note(w.t(
                "n·d = 0 and P_s is on the plane: the whole ray lies in it.",
                "n·d = 0 e P_s está no plano: todo o raio está nele.",
            ));
            let inside = w.t("the ray lies in the plane", "o raio está contido no plano");
            w.answer("meets", &meets, Value::Text(inside), "");
        }
    }
    Ok(())
}

/// The roots of a ray against a sphere by `method`, the two points of the line and their
/// check, and the answers (the hit ahead, its t, the other point); a line that misses the
/// sphere gets a step and an answer saying so.
pub(crate) fn sphere(w: &mut Work, sphere: &Sphere, ray: &Ray, method: SphereMethod) -> Result<()> {
    let [a, b, c] = sphere.coefficients(ray);
    let (f, substituted) = match method {
        SphereMethod::Chapter => (formula::SPHERE_CHAPTER, String::new()),
        SphereMethod::Naive => (formula::SPHERE_NAIVE, String::new()),
        SphereMethod::Robust => (
            formula::SPHERE_ROOTS,
            format!(
                "(−{} ∓ √({}² − {} · {})) / {}",
                w.numc(b),
                w.numc(b),
                w.num(a),
                w.numc(c),
                w.num(a)
            ),
        ),
    };
    let length = a.sqrt();
    if method == SphereMethod::Chapter && (length - 1.0).abs() > 1e-12 {
        w.note(format!(
            "{} |d| = {}: {}",
            w.t(
                "The chapter's formula assumes a unit direction V, and here",
                "A fórmula do capítulo supõe uma direção V unitária, e aqui"
            ),
            w.num(length),
            w.t(
                "its v − d is a distance, not a t: the point P_s + t d it gives is not on the sphere (normalise d, or use method=robust).",
                "seu v − d é uma distância, não um t: o ponto P_s + t d que ele dá não está na esfera (normalize d, ou use method=robust)."
            )
        ));
    }
    let Some(roots) = sphere.roots(ray, method) else {
        w.push(
            Step::new(w.t(
                "The discriminant is negative: no intersection.",
                "O discriminante é negativo: sem interseção.",
            ))
            .math("b² − ac < 0", r"b^2 - ac < 0")
            .with(format!("{}² − {} · {}", w.num(b), w.num(a), w.num(c)))
            .value(Value::Number(b * b - a * c), ""),
        );
        let no = w.t(
            "no: the ray passes by the sphere",
            "não: o raio passa ao lado da esfera",
        );
        w.answer("meets", &w.t("meets", "intersecta"), Value::Text(no), "");
        return Ok(());
    };
    let text = match method {
        SphereMethod::Robust => w.t(
            "The roots (computed by the stable pair q = −(b + sign(b)√(b² − ac)), t = c/q, q/a):",
            "As raízes (pelo par estável q = −(b + sign(b)√(b² − ac)), t = c/q, q/a):",
        ),
        SphereMethod::Chapter => w.t(
            "The roots by the chapter's formula:",
            "As raízes pela fórmula do capítulo:",
        ),
        SphereMethod::Naive => w.t(
            "The roots by the textbook quadratic formula:",
            "As raízes pela fórmula quadrática de livro:",
        ),
    };
    w.push(Step::new(text).formula(f).with(substituted).value(
        Value::points([("t₁", vec![roots.near]), ("t₂", vec![roots.far])]),
        "",
    ));
    let (p_near, p_far) = (ray.at(roots.near), ray.at(roots.far));
    w.push(
        Step::new(w.t(
            "The two points of the line on the sphere:",
            "Os dois pontos da reta sobre a esfera:",
        ))
        .formula(formula::RAY_POINT)
        .with(format!(
            "{} + t · {}",
            w.vec3(ray.origin),
            w.vec3(ray.direction)
        ))
        .value(
            Value::points([
                ("P₁", p_near.to_array().to_vec()),
                ("P₂", p_far.to_array().to_vec()),
            ]),
            "",
        ),
    );
    w.push(
        Step::new(w.t(
            "Check: both are at distance r from the centre.",
            "Verificação: ambos estão à distância r do centro.",
        ))
        .math("|P − C|", r"|P - C|")
        .value(
            Value::points([
                ("|P₁ − C|", vec![(p_near - sphere.center()).length()]),
                ("|P₂ − C|", vec![(p_far - sphere.center()).length()]),
            ]),
            "",
        ),
    );
    match sphere.intersect(ray, 0.0, method) {
        Some(h) => {
            w.answer(
                "hit_ahead",
                &w.t("hit ahead (t > 0)", "interseção à frente (t > 0)"),
                v3(h.point),
                "",
            );
            w.answer("t", "t", Value::Number(h.t), "");
            if roots.near <= 0.0 {
                w.answer(
                    "other_point",
                    &w.t(
                        "other point of the line (behind, t < 0)",
                        "outro ponto da reta (atrás, t < 0)",
                    ),
                    v3(p_near),
                    "",
                );
            } else {
                w.answer(
                    "exit_point",
                    &w.t("exit point", "ponto de saída"),
                    v3(p_far),
                    "",
                );
            }
        }
        None => {
            let no = w.t(
                "no: the sphere is behind the ray",
                "não: a esfera está atrás do raio",
            );
            w.answer("meets", &w.t("meets", "intersecta"), Value::Text(no), "");
        }
    }
    Ok(())
}

/// Phong's R = 2N(N·L) − L for unit N and L (Exercise 6.10), as a step that says `text`.
pub(crate) fn reflection_vector(w: &mut Work, text: String, n: DVec3, l: DVec3) -> Result<DVec3> {
    let r = local::reflection_vector(n, l)?;
    w.push(
        Step::new(text)
            .formula(formula::REFLECTION_VECTOR)
            .with(format!(
                "2 · {} · {} − {}",
                w.vec3(n),
                w.num(n.dot(l)),
                w.vec3(l)
            ))
            .value(v3(r), ""),
    );
    Ok(r)
}

/// Blinn's H = (L + V)/|L + V| for unit L and V (Eq. 6.4), as a step that says `text`.
pub(crate) fn halfway_vector(w: &mut Work, text: String, l: DVec3, v: DVec3) -> Result<DVec3> {
    let h = local::halfway_vector(l, v)?;
    w.push(
        Step::new(text)
            .formula(formula::HALF_VECTOR)
            .with(format!(
                "({} + {}) / {}",
                w.vec3(l),
                w.vec3(v),
                w.num((l + v).length())
            ))
            .value(v3(h), ""),
    );
    Ok(h)
}

/// N·L, the specular vector (Phong's R, or Blinn's H when `blinn`) and the specular cosine
/// for unit N, L, V, as steps; returns (N·L, the vector, the cosine).
pub(crate) fn specular_vectors(
    w: &mut Work,
    n: DVec3,
    l: DVec3,
    v: DVec3,
    blinn: bool,
) -> Result<(f64, DVec3, f64)> {
    w.push(
        Step::new(w.t("Diffuse cosine:", "Cosseno difuso:"))
            .math("N·L", r"N\cdot L")
            .with(format!("{} · {}", w.vec3(n), w.vec3(l)))
            .value(Value::Number(n.dot(l)), ""),
    );
    let (vector, cosine) = if blinn {
        let text = w.t("Halfway vector:", "Vetor bissetor:");
        let h = halfway_vector(w, text, l, v)?;
        (h, ("N·H", r"N\cdot H", n))
    } else {
        let text = w.t("Reflection vector:", "Vetor de reflexão:");
        let r = reflection_vector(w, text, n, l)?;
        (r, ("R·V", r"R\cdot V", v))
    };
    let (symbol, tex, other) = cosine;
    let cos = vector.dot(other);
    w.push(
        Step::new(w.t("Specular cosine:", "Cosseno especular:"))
            .math(symbol, tex)
            .with(format!("{} · {}", w.vec3(vector), w.vec3(other)))
            .value(Value::Number(cos), ""),
    );
    Ok((n.dot(l), vector, cos))
}

/// Eq. 6.3 (Phong) or 6.4 (Blinn, when `blinn`) for one light of intensity `intensity` and
/// ambient `ambient`, with unit `[N, L, V]`: the vectors, the cosines and the model term by
/// term, as steps and answers.
pub(crate) fn local_model(
    w: &mut Work,
    m: &Material,
    ambient: f64,
    intensity: f64,
    [n, l, v]: [DVec3; 3],
    blinn: bool,
) -> Result<()> {
    let lights = [LightTerm::new(intensity, 1.0, l)];
    let res = if blinn {
        local::blinn_model(m, ambient, &lights, n, v)?
    } else {
        local::phong_model(m, ambient, &lights, n, v)?
    };
    let c = res.lights[0];
    w.push(
        Step::new(w.t("Unit vectors:", "Vetores unitários:"))
            .math("N̂, L̂, V̂", r"\hat N,\ \hat L,\ \hat V")
            .value(
                Value::points([
                    ("N̂", n.to_array().to_vec()),
                    ("L̂", l.to_array().to_vec()),
                    ("V̂", v.to_array().to_vec()),
                ]),
                "",
            ),
    );
    specular_vectors(w, n, l, v, blinn)?;
    let (f, tex, sym) = if blinn {
        (
            "I = k_a I_A + I (k_d N·L + k_s (N·H)ⁿ)",
            r"I = k_a I_A + I\bigl(k_d\,N\cdot L + k_s (N\cdot H)^n\bigr)",
            "N·H",
        )
    } else {
        (
            "I = k_a I_A + I (k_d N·L + k_s (R·V)ⁿ)",
            r"I = k_a I_A + I\bigl(k_d\,N\cdot L + k_s (R\cdot V)^n\bigr)",
            "R·V",
        )
    };
    w.push(
        Step::new(w.t(
            "The model, term by term (ambient, diffuse, specular):",
            "O modelo, termo a termo (ambiente, difuso, especular):",
        ))
        .math(f, tex)
        .with(format!(
            "{} + {} + {} ({sym} = {})",
            w.num(res.ambient),
            w.num(c.diffuse),
            w.num(c.specular),
            w.num(c.specular_cosine)
        ))
        .value(Value::Number(res.total), ""),
    );
    w.answer("intensity", "I", Value::Number(res.total), "");
    w.answer(
        "ambient",
        &w.t("ambient", "ambiente"),
        Value::Number(res.ambient),
        "",
    );
    w.answer(
        "diffuse",
        &w.t("diffuse", "difusa"),
        Value::Number(c.diffuse),
        "",
    );
    w.answer(
        "specular",
        &w.t("specular", "especular"),
        Value::Number(c.specular),
        "",
    );
    Ok(())
}

/// A ray against a quadric: its matrix, the coefficients along the ray, the real roots, and
/// the answers (t, P, N of the hit ahead, or a miss).
pub(crate) fn quadric(w: &mut Work, quadric: &Quadric, ray: &Ray) -> Result<()> {
    let m = quadric.matrix();
    w.push(
        Step::new(w.t("The quadric's matrix:", "A matriz da quádrica:"))
            .math("Q", "Q")
            .value(Value::matrix4(m), ""),
    );
    let r = quadric.roots(ray);
    w.push(
        Step::new(w.t(
            "Along the ray, (P + tD)ᵀQ(P + tD) = a t² + 2b t + c with P = (P_s, 1), D = (d, 0):",
            "Ao longo do raio, (P + tD)ᵀQ(P + tD) = a t² + 2b t + c com P = (P_s, 1), D = (d, 0):",
        ))
        .math(
            "a = DᵀQD, b = PᵀQD, c = PᵀQP",
            r"a = D^TQD,\ b = P^TQD,\ c = P^TQP",
        )
        .value(Value::Vector(r.coefficients.to_vec()), ""),
    );
    w.push(Step::new(w.t("Its real roots:", "Suas raízes reais:"))
.math("t = c/q, q/a,  q = −(b + sign(b)√(b² − ac))", r"t = \frac{c}{q},\ \frac{q}{a},\quad q = -\bigl(b + \mathrm{sign}(b)\sqrt{b^2 - ac}\bigr)")
.value(Value::Vector(r.roots.clone()), ""));
    match quadric.intersect(ray, 0.0, f64::INFINITY, None) {
        Some(h) => {
            w.answer("t", "t", Value::Number(h.t), "");
            w.answer("point", "P", Value::Vector(h.point.to_array().to_vec()), "");
            w.answer(
                "normal",
                "N",
                Value::Vector(h.normal.to_array().to_vec()),
                "",
            );
        }
        None => w.answer(
            "hit",
            &w.t("hit", "interseção"),
            Value::Text(w.t("miss", "não intersecta")),
            "",
        ),
    }
    Ok(())
}

/// The sum of the delta form factors of a hemicube of resolution `n`, as a step; the sum.
pub(crate) fn hemicube_sum(w: &mut Work, n: usize) -> Result<f64> {
    let s = crate::radiosity::hemicube::hemicube_sum(n)?;
    w.push(
        Step::new(w.t(
            "Their sum over the whole hemicube (it tends to 1 as N grows):",
            "Sua soma sobre o semicubo inteiro (tende a 1 quando N cresce):",
        ))
        .math("Σ ΔF", r"\sum\Delta F")
        .with(format!("N = {n}"))
        .value(Value::Number(s), ""),
    );
    Ok(s)
}
