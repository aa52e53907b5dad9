//! `luz calc`: any single library formula, evaluated with its steps.
//!
//! Each formula declares its parameters (name, kind, unit, default if it has one). Arguments are
//! `NAME=VALUE` with the same units and vector syntax as `luz solve --set`.

use super::exercise::{Exercise, Given, GivenValue, Inputs, Kind, Spec};
use crate::report::{Lang, Texts};
use crate::report::{Solution, Step, Value, Work, formula};
use crate::error::{Error, Result, unit};
use crate::intersect::Ray;
use crate::intersect::quadric::Quadric;
use crate::intersect::sphere::{Sphere, SphereMethod};
use crate::local::{self, LightTerm, Material};
use crate::optics::{self, Refraction};
use crate::photometry;
use glam::{DMat4, DVec3};

/// One parameter of a formula.
struct Param {
    name: &'static str,
    kind: Kind,
    unit: &'static str,
    default: Option<fn() -> GivenValue>,
    en: &'static str,
    pt: &'static str,
}

type Eval = fn(&Inputs, &mut Work) -> Result<()>;

/// One formula of the calculator.
struct Formula {
    name: &'static str,
    en: &'static str,
    pt: &'static str,
    params: &'static [Param],
    eval: Eval,
}

const fn p(
    name: &'static str,
    kind: Kind,
    unit: &'static str,
    en: &'static str,
    pt: &'static str,
) -> Param {
    Param {
        name,
        kind,
        unit,
        default: None,
        en,
        pt,
    }
}

const fn pd(
    name: &'static str,
    kind: Kind,
    unit: &'static str,
    default: fn() -> GivenValue,
    en: &'static str,
    pt: &'static str,
) -> Param {
    Param {
        name,
        kind,
        unit,
        default: Some(default),
        en,
        pt,
    }
}

const RAY_ORIGIN: Param = p(
    "origin",
    Kind::Numbers(3),
    "",
    "origin of the ray",
    "origem do raio",
);
const RAY_DIR: Param = p(
    "dir",
    Kind::Numbers(3),
    "",
    "direction of the ray",
    "direção do raio",
);

const INDICES_ANGLE: &[Param] = &[
    p(
        "n1",
        Kind::Number,
        "",
        "index of the medium the light comes from",
        "índice do meio de onde a luz vem",
    ),
    p(
        "n2",
        Kind::Number,
        "",
        "index of the medium it enters",
        "índice do meio em que ela entra",
    ),
    p(
        "theta",
        Kind::Angle,
        "deg",
        "angle of incidence",
        "ângulo de incidência",
    ),
];
const INDICES: &[Param] = &[
    p(
        "n1",
        Kind::Number,
        "",
        "index of the medium the light comes from",
        "índice do meio de onde a luz vem",
    ),
    p(
        "n2",
        Kind::Number,
        "",
        "index of the medium it enters",
        "índice do meio em que ela entra",
    ),
];
const LOCAL: &[Param] = &[
    p(
        "N",
        Kind::Numbers(3),
        "",
        "surface normal",
        "normal da superfície",
    ),
    p(
        "L",
        Kind::Numbers(3),
        "",
        "direction to the light",
        "direção para a fonte",
    ),
    p(
        "V",
        Kind::Numbers(3),
        "",
        "direction to the viewer",
        "direção para o observador",
    ),
    p(
        "kd",
        Kind::Number,
        "",
        "diffuse coefficient",
        "coeficiente difuso",
    ),
    p(
        "ks",
        Kind::Number,
        "",
        "specular coefficient",
        "coeficiente especular",
    ),
    p(
        "n",
        Kind::Number,
        "",
        "specular exponent",
        "expoente especular",
    ),
    p(
        "I",
        Kind::Number,
        "",
        "intensity of the light",
        "intensidade da fonte",
    ),
    pd(
        "ka",
        Kind::Number,
        "",
        || GivenValue::Number(0.0),
        "ambient coefficient",
        "coeficiente ambiente",
    ),
    pd(
        "IA",
        Kind::Number,
        "",
        || GivenValue::Number(0.0),
        "ambient intensity",
        "intensidade ambiente",
    ),
];

const FORMULAS: &[Formula] = &[
    Formula {
        name: "snell",
        en: "Snell's law: the angle of refraction",
        pt: "Lei de Snell: o ângulo de refração",
        params: INDICES_ANGLE,
        eval: snell,
    },
    Formula {
        name: "fresnel",
        en: "Fresnel equations: reflectance and transmittance",
        pt: "Equações de Fresnel: refletância e transmitância",
        params: INDICES_ANGLE,
        eval: fresnel,
    },
    Formula {
        name: "critical-angle",
        en: "The critical angle of total internal reflection",
        pt: "O ângulo crítico da reflexão total interna",
        params: INDICES,
        eval: critical,
    },
    Formula {
        name: "brewster",
        en: "Brewster's angle",
        pt: "O ângulo de Brewster",
        params: INDICES,
        eval: brewster,
    },
    Formula {
        name: "lambert-illuminance",
        en: "Lambert's law: illuminance from a point source",
        pt: "Lei de Lambert: iluminância de uma fonte puntiforme",
        params: &[
            p(
                "I",
                Kind::Number,
                "cd",
                "intensity of the source",
                "intensidade da fonte",
            ),
            p(
                "theta",
                Kind::Angle,
                "deg",
                "angle of incidence",
                "ângulo de incidência",
            ),
            p(
                "r",
                Kind::Number,
                "m",
                "distance to the source",
                "distância à fonte",
            ),
        ],
        eval: lambert,
    },
    Formula {
        name: "isotropic-flux",
        en: "Total flux of an isotropic source",
        pt: "Fluxo total de uma fonte isotrópica",
        params: &[p(
            "I",
            Kind::Number,
            "cd",
            "intensity in every direction",
            "intensidade em todas as direções",
        )],
        eval: isotropic_flux,
    },
    Formula {
        name: "phong",
        en: "Phong's model, Eq. 6.3",
        pt: "Modelo de Phong, Eq. 6.3",
        params: LOCAL,
        eval: phong,
    },
    Formula {
        name: "blinn",
        en: "The halfway-vector model, Eq. 6.4",
        pt: "O modelo do vetor bissetor, Eq. 6.4",
        params: LOCAL,
        eval: blinn,
    },
    Formula {
        name: "plane-hit",
        en: "A ray and a plane",
        pt: "Um raio e um plano",
        params: &[
            RAY_ORIGIN,
            RAY_DIR,
            p(
                "point",
                Kind::Numbers(3),
                "",
                "a point of the plane",
                "um ponto do plano",
            ),
            p(
                "normal",
                Kind::Numbers(3),
                "",
                "normal of the plane",
                "normal do plano",
            ),
        ],
        eval: plane_hit,
    },
    Formula {
        name: "sphere-hit",
        en: "A ray and a sphere",
        pt: "Um raio e uma esfera",
        params: &[
            RAY_ORIGIN,
            RAY_DIR,
            p(
                "center",
                Kind::Numbers(3),
                "",
                "centre of the sphere",
                "centro da esfera",
            ),
            p(
                "radius",
                Kind::Number,
                "",
                "radius of the sphere",
                "raio da esfera",
            ),
            pd(
                "method",
                Kind::Choice(&["chapter", "naive", "robust"]),
                "",
                || GivenValue::Text("robust".into()),
                "chapter, naive or robust",
                "chapter, naive ou robust",
            ),
        ],
        eval: sphere_hit,
    },
    Formula {
        name: "quadric-hit",
        en: "A ray and a quadric xᵀQx = 0",
        pt: "Um raio e uma quádrica xᵀQx = 0",
        params: &[
            RAY_ORIGIN,
            RAY_DIR,
            pd(
                "shape",
                Kind::Choice(&["sphere", "cylinder", "cone", "paraboloid", "hyperboloid"]),
                "",
                || GivenValue::Text("sphere".into()),
                "a unit shape about the z axis (ignored when q is given)",
                "uma forma unitária em torno do eixo z (ignorada quando q é dada)",
            ),
            pd(
                "q",
                Kind::Numbers(16),
                "",
                || GivenValue::Numbers(vec![0.0; 16]),
                "the 16 entries of Q, row by row",
                "as 16 entradas de Q, linha por linha",
            ),
        ],
        eval: quadric_hit,
    },
    Formula {
        name: "hemicube-sum",
        en: "Sum of a hemicube's delta form factors",
        pt: "Soma dos fatores de forma de um semicubo",
        params: &[p(
            "resolution",
            Kind::Number,
            "",
            "cells per side of the top face (even)",
            "células por lado da face superior (par)",
        )],
        eval: hemicube_sum,
    },
];

/// The formulas of `luz calc`, with their parameter names and a description in `lang`.
///
/// ```
/// use luz::report::Lang;
/// use luz::solver::calc::formulas;
/// let f = formulas(Lang::En);
/// assert!(f.iter().any(|(name, _, params)| *name == "snell" && params == &["n1", "n2", "theta"]));
/// ```
pub fn formulas(lang: Lang) -> Vec<(&'static str, &'static str, Vec<&'static str>)> {
    FORMULAS
        .iter()
        .map(|f| {
            let d = if lang == Lang::En { f.en } else { f.pt };
            (f.name, d, f.params.iter().map(|p| p.name).collect())
        })
        .collect()
}

/// Evaluates a formula with `NAME=VALUE` arguments. Errors: an unknown formula (the message
/// lists them), an unknown or missing parameter (the message lists the formula's), a malformed
/// value, a value out of its domain.
///
/// ```
/// use luz::report::Lang;
/// use luz::report::Value;
/// use luz::solver::calc::calc;
/// let s = calc("snell", &["n1=1", "n2=1.5", "theta=30deg"], Lang::En)?;
/// let Value::Number(t) = s.answers[0].value else { unreachable!() };
/// assert!((t - 19.4712206).abs() < 1e-6);
/// assert!(calc("snel", &[], Lang::En).is_err());
/// # Ok::<(), luz::Error>(())
/// ```
pub fn calc(name: &str, args: &[&str], lang: Lang) -> Result<Solution> {
    let f = FORMULAS
        .iter()
        .find(|f| f.name == name)
        .ok_or_else(|| Error::Invalid {
            location: format!("formula {name:?}"),
            problem: format!(
                "is unknown; the formulas are {}",
                FORMULAS
                    .iter()
                    .map(|f| f.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })?;
    let names: Vec<&str> = f.params.iter().map(|p| p.name).collect();
    let mut ex = Exercise {
        id: f.name.to_string(),
        section: String::new(),
        title: Texts {
            en: f.en.into(),
            pt: f.pt.into(),
        },
        statement: Texts {
            en: f.en.into(),
            pt: f.pt.into(),
        },
        givens: Vec::new(),
        asked: Texts {
            en: String::new(),
            pt: String::new(),
        },
    };
    let mut given = std::collections::HashSet::new();
    for a in args {
        let (k, v) = a.split_once('=').ok_or_else(|| Error::Invalid {
            location: format!("argument {a:?}"),
            problem: format!(
                "expected NAME=VALUE; the parameters of {} are {}",
                f.name,
                names.join(", ")
            ),
        })?;
        let param = f
            .params
            .iter()
            .find(|p| p.name == k)
            .ok_or_else(|| Error::Invalid {
                location: format!("argument {k:?}"),
                problem: format!(
                    "{} has no parameter {k:?}; its parameters are {}",
                    f.name,
                    names.join(", ")
                ),
            })?;
        if !given.insert(param.name) {
            return Err(Error::Invalid {
                location: format!("argument {k:?}"),
                problem: "is given twice".into(),
            });
        }
        let shape = match param.kind {
            Kind::Number | Kind::Angle => GivenValue::Number(0.0),
            Kind::Numbers(n) => GivenValue::Numbers(vec![0.0; n]),
            Kind::Choice(_) => GivenValue::Text(String::new()),
        };
        ex.givens.push(Given {
            name: param.name.into(),
            value: shape,
            unit: param.unit.into(),
            meaning: Texts {
                en: param.en.into(),
                pt: param.pt.into(),
            },
            assumed: false,
        });
        ex.set(param.name, v)?;
    }
    for param in f.params {
        if !given.contains(param.name) {
            match param.default {
                Some(d) => ex.givens.push(Given {
                    name: param.name.into(),
                    value: d(),
                    unit: param.unit.into(),
                    meaning: Texts {
                        en: param.en.into(),
                        pt: param.pt.into(),
                    },
                    assumed: true,
                }),
                None => {
                    return Err(Error::Invalid {
                        location: format!("formula {}", f.name),
                        problem: format!(
                            "needs {}=…; its parameters are {}",
                            param.name,
                            names.join(", ")
                        ),
                    });
                }
            }
        }
    }
    let specs: Vec<Spec> = f
        .params
        .iter()
        .map(|p| Spec {
            name: p.name,
            kind: p.kind,
        })
        .collect();
    ex.check(&specs)?;
    let inputs = Inputs::new(&ex);
    let mut w = Work::new(lang);
    (f.eval)(&inputs, &mut w)?;
    let title = if lang == Lang::En { f.en } else { f.pt }.to_string();
    let statement = f
        .params
        .iter()
        .map(|p| {
            let g = ex.given(p.name).expect("set above");
            let v = match &g.value {
                GivenValue::Number(x) => w.num(*x),
                GivenValue::Numbers(v) => w.vector(v),
                GivenValue::Text(t) => t.clone(),
            };
            format!(
                "{} = {}{}",
                p.name,
                v,
                if g.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", g.unit)
                }
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    Ok(w.finish(f.name, title, statement))
}

fn snell(i: &Inputs, w: &mut Work) -> Result<()> {
    let (n1, n2, t) = (i.num("n1"), i.num("n2"), i.angle("theta"));
    match optics::snell(t, n1, n2)? {
        Refraction::Transmitted(tt) => {
            w.push(Step::new(w.t(
                    "Snell's law, n₁ sin θᵢ = n₂ sin θₜ:",
                    "Lei de Snell, n₁ sin θᵢ = n₂ sin θₜ:",
                ))
.formula(formula::SNELL)
.with(format!(
                    "asin({} · sin {}° / {})",
                    w.num(n1),
                    w.num(t.to_degrees()),
                    w.num(n2)
                ))
.value(Value::Number(tt.to_degrees()), "°"));
            w.answer("θₜ", Value::Number(tt.to_degrees()), "°");
        }
        Refraction::TotalInternalReflection => {
            let s = w.t("total internal reflection", "reflexão total interna");
            w.push(Step::new(w.t("n₁ sin θᵢ / n₂ exceeds 1:", "n₁ sin θᵢ / n₂ excede 1:"))
.math("n₁ sin θᵢ / n₂ > 1", r"\frac{n_1\sin\theta_i}{n_2} > 1")
.with(format!(
                    "{} · sin {}° / {} = {}",
                    w.num(n1),
                    w.num(t.to_degrees()),
                    w.num(n2),
                    w.num(n1 * t.sin() / n2)
                ))
.value(Value::Text(s.clone()), ""));
            w.answer("θₜ", Value::Text(s), "");
        }
    }
    Ok(())
}

fn fresnel(i: &Inputs, w: &mut Work) -> Result<()> {
    let (n1, n2, t) = (i.num("n1"), i.num("n2"), i.angle("theta"));
    if !(0.0..=std::f64::consts::FRAC_PI_2).contains(&t) {
        return Err(Error::Domain {
            name: "theta",
            value: t.to_degrees(),
            expected: "an angle of incidence in [0°, 90°]",
        });
    }
    let f = optics::fresnel(n1, n2, t.cos())?;
    match f.cos_theta_t {
        Some(ct) => w.push(Step::new(w.t("cos θₜ from Snell's law:", "cos θₜ pela lei de Snell:"))
.math("cos θₜ = √(1 − (n₁/n₂)² sin²θᵢ)", r"\cos\theta_t = \sqrt{1 - (n_1/n_2)^2\sin^2\theta_i}")
.with(format!(
                "√(1 − ({}/{})² sin² {}°)",
                w.num(n1),
                w.num(n2),
                w.num(t.to_degrees())
            ))
.value(Value::Number(ct), "")),
        None => w.note(w.t(
            "Beyond the critical angle: total internal reflection, R = 1.",
            "Além do ângulo crítico: reflexão total interna, R = 1.",
        )),
    }
    w.push(Step::new(w.t("Reflectances for s and p polarisation:", "Refletâncias para as polarizações s e p:"))
.math("R_s = ((n₁cos θᵢ − n₂cos θₜ)/(n₁cos θᵢ + n₂cos θₜ))², R_p = ((n₂cos θᵢ − n₁cos θₜ)/(n₂cos θᵢ + n₁cos θₜ))²", r"R_s = \left(\frac{n_1\cos\theta_i - n_2\cos\theta_t}{n_1\cos\theta_i + n_2\cos\theta_t}\right)^2,\ R_p = \left(\frac{n_2\cos\theta_i - n_1\cos\theta_t}{n_2\cos\theta_i + n_1\cos\theta_t}\right)^2")
.value(Value::points([("R_s", vec![f.reflectance_s]), ("R_p", vec![f.reflectance_p])]), ""));
    w.push(Step::new(w.t(
            "Unpolarised reflectance and transmittance:",
            "Refletância e transmitância não polarizadas:",
        ))
.math("R = (R_s + R_p)/2, T = 1 − R", r"R = \frac{R_s + R_p}{2},\quad T = 1 - R")
.with(format!("({} + {})/2", w.num(f.reflectance_s), w.num(f.reflectance_p)))
.value(Value::points([("R", vec![f.reflectance]), ("T", vec![f.transmittance])]), ""));
    w.answer("R", Value::Number(f.reflectance), "");
    w.answer("T", Value::Number(f.transmittance), "");
    w.answer("R_s", Value::Number(f.reflectance_s), "");
    w.answer("R_p", Value::Number(f.reflectance_p), "");
    Ok(())
}

fn critical(i: &Inputs, w: &mut Work) -> Result<()> {
    let (n1, n2) = (i.num("n1"), i.num("n2"));
    match optics::critical_angle(n1, n2)? {
        Some(c) => {
            w.push(Step::new(w.t(
                    "Total internal reflection begins where sin θₜ = 1:",
                    "A reflexão total interna começa onde sin θₜ = 1:",
                ))
.math("θc = asin(n₂/n₁)", r"\theta_c = \arcsin\frac{n_2}{n_1}")
.with(format!("asin({}/{})", w.num(n2), w.num(n1)))
.value(Value::Number(c.to_degrees()), "°"));
            w.answer("θc", Value::Number(c.to_degrees()), "°");
        }
        None => {
            let s = w.t(
                "none: n₁ ≤ n₂, every angle refracts",
                "nenhum: n₁ ≤ n₂, todo ângulo refrata",
            );
            w.push(Step::new(w.t(
                    "Going into a denser (or equal) medium, n₂/n₁ ≥ 1:",
                    "Indo para um meio mais denso (ou igual), n₂/n₁ ≥ 1:",
                ))
.math("n₂/n₁ ≥ 1", r"\frac{n_2}{n_1}\ge 1")
.with(format!("{}/{}", w.num(n2), w.num(n1)))
.value(Value::Text(s.clone()), ""));
            w.answer("θc", Value::Text(s), "");
        }
    }
    Ok(())
}

fn brewster(i: &Inputs, w: &mut Work) -> Result<()> {
    let (n1, n2) = (i.num("n1"), i.num("n2"));
    let b = optics::brewster_angle(n1, n2)?;
    w.push(Step::new(w.t(
            "At Brewster's angle the reflected light is wholly s-polarised (R_p = 0):",
            "No ângulo de Brewster a luz refletida é toda polarizada s (R_p = 0):",
        ))
.math("θ_B = atan(n₂/n₁)", r"\theta_B = \arctan\frac{n_2}{n_1}")
.with(format!("atan({}/{})", w.num(n2), w.num(n1)))
.value(Value::Number(b.to_degrees()), "°"));
    w.answer("θ_B", Value::Number(b.to_degrees()), "°");
    Ok(())
}

fn lambert(i: &Inputs, w: &mut Work) -> Result<()> {
    let (intensity, t, r) = (i.num("I"), i.angle("theta"), i.num("r"));
    let e = photometry::lambert_illuminance(intensity, t, r)?;
    w.push(Step::new(w.t("Lambert's law:", "Lei de Lambert:"))
.math("E = I cos θ / r²", r"E = \frac{I\cos\theta}{r^2}")
.with(format!(
            "{} · cos {}° / {}²",
            w.num(intensity),
            w.num(t.to_degrees()),
            w.num(r)
        ))
.value(Value::Number(e), "lux"));
    w.answer("E", Value::Number(e), "lux");
    Ok(())
}

fn isotropic_flux(i: &Inputs, w: &mut Work) -> Result<()> {
    let intensity = i.num("I");
    let phi = photometry::isotropic_flux(intensity)?;
    w.push(Step::new(w.t(
            "The flux of an isotropic source through the whole sphere:",
            "O fluxo de uma fonte isotrópica por toda a esfera:",
        ))
.math("Φ = 4π I", r"\Phi = 4\pi I")
.with(format!("4π · {}", w.num(intensity)))
.value(Value::Number(phi), "lm"));
    w.answer("Φ", Value::Number(phi), "lm");
    Ok(())
}

fn local_model(i: &Inputs, w: &mut Work, blinn: bool) -> Result<()> {
    let n = unit("N", i.vec3("N"))?;
    let l = unit("L", i.vec3("L"))?;
    let v = unit("V", i.vec3("V"))?;
    let m = Material::new(i.num("ka"), i.num("kd"), i.num("ks"), i.num("n"))?;
    let res = if blinn {
        local::blinn_model(&m, i.num("IA"), &[LightTerm::new(i.num("I"), 1.0, l)], n, v)?
    } else {
        local::phong_model(&m, i.num("IA"), &[LightTerm::new(i.num("I"), 1.0, l)], n, v)?
    };
    let c = res.lights[0];
    w.push(Step::new(w.t("Unit vectors:", "Vetores unitários:"))
.math("N̂, L̂, V̂", r"\hat N,\ \hat L,\ \hat V")
.value(Value::Vector([n.to_array(), l.to_array(), v.to_array()].concat()), ""));
    w.push(Step::new(w.t(
            "Diffuse cosine (0 if the light is behind):",
            "Cosseno difuso (0 se a luz está atrás):",
        ))
.math("N·L", r"N\cdot L")
.with(format!("{} · {}", w.vector(&n.to_array()), w.vector(&l.to_array())))
.value(Value::Number(c.n_dot_l), ""));
    let (vector_text, vector_formula, vector_tex, cosine) = if blinn {
        (
            w.t("Halfway vector:", "Vetor bissetor:"),
            "H = (L + V)/|L + V|",
            r"H = \frac{L+V}{|L+V|}",
            ("N·H", r"N\cdot H"),
        )
    } else {
        (
            w.t("Reflection vector:", "Vetor de reflexão:"),
            "R = 2N(N·L) − L",
            r"R = 2N(N\cdot L) - L",
            ("R·V", r"R\cdot V"),
        )
    };
    w.push(Step::new(vector_text)
.math(vector_formula, vector_tex)
.value(Value::Vector(c.specular_vector.to_array().to_vec()), ""));
    w.push(Step::new(w.t("Specular cosine:", "Cosseno especular:"))
.math(cosine.0, cosine.1)
.value(Value::Number(c.specular_cosine), ""));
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
    w.push(Step::new(w.t(
            "The model, term by term (ambient, diffuse, specular):",
            "O modelo, termo a termo (ambiente, difuso, especular):",
        ))
.math(f, tex)
.with(format!(
            "{} + {} + {} ({} = {})",
            w.num(res.ambient),
            w.num(c.diffuse),
            w.num(c.specular),
            sym,
            w.num(c.specular_cosine)
        ))
.value(Value::Number(res.total), ""));
    w.answer("I", Value::Number(res.total), "");
    w.answer(&w.t("ambient", "ambiente"), Value::Number(res.ambient), "");
    w.answer(&w.t("diffuse", "difusa"), Value::Number(c.diffuse), "");
    w.answer(&w.t("specular", "especular"), Value::Number(c.specular), "");
    Ok(())
}

fn phong(i: &Inputs, w: &mut Work) -> Result<()> {
    local_model(i, w, false)
}

fn blinn(i: &Inputs, w: &mut Work) -> Result<()> {
    local_model(i, w, true)
}

fn plane_hit(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("origin"), i.vec3("dir"))?;
    use crate::intersect::plane::{PlaneIntersection, intersect_plane};
    let (p0, n) = (i.vec3("point"), i.vec3("normal"));
    match intersect_plane(&ray, p0, n, 0.0)? {
        PlaneIntersection::Hit(h) => {
            w.push(Step::new(w.t(
                    "The ray parameter at the plane:",
                    "O parâmetro do raio no plano:",
                ))
.math("t = n·(P₀ − P_s)/(n·d)", r"t = \frac{\vec n\cdot(P_0 - P_s)}{\vec n\cdot\vec d}")
.with(format!(
                    "{} / {}",
                    w.num(n.dot(p0 - ray.origin)),
                    w.num(n.dot(ray.direction))
                ))
.value(Value::Number(h.t), ""));
            w.push(Step::new(w.t("The point:", "O ponto:"))
.math("P = P_s + t d", r"P = P_s + t\,\vec d")
.value(Value::Vector(h.point.to_array().to_vec()), ""));
            w.answer("t", Value::Number(h.t), "");
            w.answer("P", Value::Vector(h.point.to_array().to_vec()), "");
        }
        other => {
            let s = match other {
                PlaneIntersection::Behind { .. } => w.t(
                    "miss: the plane is behind the ray",
                    "não intersecta: o plano está atrás do raio",
                ),
                PlaneIntersection::Parallel => w.t(
                    "miss: the ray is parallel to the plane",
                    "não intersecta: o raio é paralelo ao plano",
                ),
                _ => w.t("the ray lies in the plane", "o raio está contido no plano"),
            };
            w.push(Step::new(w.t("n·d and the side of the origin:", "n·d e o lado da origem:"))
.math("n·d", r"\vec n\cdot\vec d")
.value(Value::Number(n.dot(ray.direction)), ""));
            w.answer(&w.t("hit", "interseção"), Value::Text(s), "");
        }
    }
    Ok(())
}

fn sphere_hit(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("origin"), i.vec3("dir"))?;
    let s = Sphere::new(i.vec3("center"), i.num("radius"))?;
    let method = match i.text("method").as_str() {
        "chapter" => SphereMethod::Chapter,
        "naive" => SphereMethod::Naive,
        _ => SphereMethod::Robust,
    };
    let (formula, tex) = match method {
        SphereMethod::Chapter => (
            "v = EO·V, d = √(r² − (EO·EO − v²)), t = v ∓ d",
            r"v = \vec{EO}\cdot V,\ d = \sqrt{r^2 - (\vec{EO}\cdot\vec{EO} - v^2)},\ t = v \mp d",
        ),
        SphereMethod::Naive => (
            "t = (−b ∓ √(b² − 4ac))/2a",
            r"t = \frac{-b \mp \sqrt{b^2 - 4ac}}{2a}",
        ),
        SphereMethod::Robust => (
            "Δ = a(r² − |f − (f·d/a)d|²), q = b + sign(b)√Δ, t = c/q, q/a",
            r"\Delta = a\bigl(r^2 - |f - \tfrac{f\cdot d}{a}d|^2\bigr),\ q = b + \mathrm{sign}(b)\sqrt\Delta,\ t = \tfrac{c}{q},\ \tfrac{q}{a}",
        ),
    };
    match s.roots(&ray, method) {
        Some(r) => {
            w.push(Step::new(w.t("Both roots of the line:", "As duas raízes da reta:"))
.math(formula, tex)
.value(Value::points([("t₁", vec![r.near]), ("t₂", vec![r.far])]), ""));
            match r.nearest_after(0.0) {
                Some(t) => {
                    w.answer("t", Value::Number(t), "");
                    w.answer("P", Value::Vector(ray.at(t).to_array().to_vec()), "");
                }
                None => w.answer(
                    &w.t("hit", "interseção"),
                    Value::Text(w.t(
                        "miss: the sphere is behind the ray",
                        "não intersecta: a esfera está atrás do raio",
                    )),
                    "",
                ),
            }
        }
        None => {
            w.push(Step::new(w.t("No real root:", "Nenhuma raiz real:"))
.math(formula, tex)
.value(Value::Text(w.t("miss", "não intersecta")), ""));
            w.answer(
                &w.t("hit", "interseção"),
                Value::Text(w.t(
                    "miss: the ray passes by the sphere",
                    "não intersecta: o raio passa ao lado da esfera",
                )),
                "",
            );
        }
    }
    Ok(())
}

fn quadric_hit(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("origin"), i.vec3("dir"))?;
    let q = i.nums("q");
    let quadric = if q.iter().any(|x| *x != 0.0) {
        Quadric::new(DMat4::from_cols_array(&q.try_into().expect("16 numbers")).transpose())?
    } else {
        match i.text("shape").as_str() {
            "cylinder" => Quadric::cylinder(DVec3::ZERO, 1.0)?,
            "cone" => Quadric::cone(DVec3::ZERO, std::f64::consts::FRAC_PI_4)?,
            "paraboloid" => Quadric::paraboloid(DVec3::ZERO, 0.25)?,
            "hyperboloid" => Quadric::hyperboloid(DVec3::ZERO, 1.0, 1.0)?,
            _ => Quadric::sphere(DVec3::ZERO, 1.0)?,
        }
    };
    let m = quadric.matrix();
    w.push(Step::new(w.t(
            "The quadric's matrix:",
            "A matriz da quádrica:",
        ))
.math("Q", "Q")
.value(Value::matrix4(m), ""));
    let r = quadric.roots(&ray);
    w.push(Step::new(w.t(
            "Along the ray, (P + tD)ᵀQ(P + tD) = a t² + 2b t + c with P = (P_s, 1), D = (d, 0):",
            "Ao longo do raio, (P + tD)ᵀQ(P + tD) = a t² + 2b t + c com P = (P_s, 1), D = (d, 0):",
        ))
.math("a = DᵀQD, b = PᵀQD, c = PᵀQP", r"a = D^TQD,\ b = P^TQD,\ c = P^TQP")
.value(Value::Vector(r.coefficients.to_vec()), ""));
    w.push(Step::new(w.t("Its real roots:", "Suas raízes reais:"))
.math("t = c/q, q/a,  q = −(b + sign(b)√(b² − ac))", r"t = \frac{c}{q},\ \frac{q}{a},\quad q = -\bigl(b + \mathrm{sign}(b)\sqrt{b^2 - ac}\bigr)")
.value(Value::Vector(r.roots.clone()), ""));
    match quadric.intersect(&ray, 0.0, f64::INFINITY, None) {
        Some(h) => {
            w.answer("t", Value::Number(h.t), "");
            w.answer("P", Value::Vector(h.point.to_array().to_vec()), "");
            w.answer("N", Value::Vector(h.normal.to_array().to_vec()), "");
        }
        None => w.answer(
            &w.t("hit", "interseção"),
            Value::Text(w.t("miss", "não intersecta")),
            "",
        ),
    }
    Ok(())
}

fn hemicube_sum(i: &Inputs, w: &mut Work) -> Result<()> {
    let n = i.num("resolution");
    if !(n.is_finite() && n.fract() == 0.0 && n >= 0.0) {
        return Err(Error::Domain {
            name: "resolution",
            value: n,
            expected: "an even whole number, 2 to 4096",
        });
    }
    let s = crate::radiosity::hemicube::hemicube_sum(n as usize)?;
    w.push(Step::new(w.t("Top-face cells ΔA/(π(x² + y² + 1)²) and side cells z ΔA/(π(y² + z² + 1)²), ΔA = (2/N)², summed:", "Células do topo ΔA/(π(x² + y² + 1)²) e laterais z ΔA/(π(y² + z² + 1)²), ΔA = (2/N)², somadas:"))
.math("Σ ΔF", r"\sum\Delta F")
.with(format!("N = {}", w.num(n)))
.value(Value::Number(s), ""));
    w.answer("Σ ΔF", Value::Number(s), "");
    w.answer("Σ ΔF − 1", Value::Number(s - 1.0), "");
    Ok(())
}
