//! `luz calc`: any single library formula, evaluated with its steps.
//!
//! Each formula declares its parameters (name, kind, unit, default if it has one, meaning in
//! both languages). Arguments are `NAME=VALUE` with the same units and vector syntax as
//! `luz solve --set`. The steps are the exercises' own ([`super::steps`]), so a formula is
//! explained the same way wherever it appears.

use super::exercise::{Exercise, Given, GivenValue, Inputs, Kind, Spec};
use super::steps::{self, Medium};
use crate::error::{Error, Result, unit};
use crate::intersect::Ray;
use crate::intersect::quadric::Quadric;
use crate::intersect::sphere::{Sphere, SphereMethod};
use crate::local::Material;
use crate::optics::Refraction;
use crate::report::{Lang, Solution, Texts, Value, Work};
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

/// Rows of `name, kind, unit, [default,] meaning in English, in Portuguese`.
macro_rules! params {
    ($($name:literal, $kind:expr, $unit:literal, $(default $d:expr,)? $en:literal, $pt:literal;)*) => {
        &[$(Param {
            name: $name,
            kind: $kind,
            unit: $unit,
            default: params!(@default $($d)?),
            en: $en,
            pt: $pt,
        }),*]
    };
    (@default) => { None };
    (@default $d:expr) => { Some($d) };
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

const INDICES_ANGLE: &[Param] = params! {
    "n1", Kind::Number, "", "index of the medium the light comes from", "índice do meio de onde a luz vem";
    "n2", Kind::Number, "", "index of the medium it enters", "índice do meio em que ela entra";
    "theta", Kind::Angle, "deg", "angle of incidence", "ângulo de incidência";
};
const INDICES: &[Param] = params! {
    "n1", Kind::Number, "", "index of the medium the light comes from", "índice do meio de onde a luz vem";
    "n2", Kind::Number, "", "index of the medium it enters", "índice do meio em que ela entra";
};
const LOCAL: &[Param] = params! {
    "N", Kind::Numbers(3), "", "surface normal", "normal da superfície";
    "L", Kind::Numbers(3), "", "direction to the light", "direção para a fonte";
    "V", Kind::Numbers(3), "", "direction to the viewer", "direção para o observador";
    "kd", Kind::Number, "", "diffuse coefficient", "coeficiente difuso";
    "ks", Kind::Number, "", "specular coefficient", "coeficiente especular";
    "n", Kind::Number, "", "specular exponent", "expoente especular";
    "I", Kind::Number, "", "intensity of the light", "intensidade da fonte";
    "ka", Kind::Number, "", default || GivenValue::Number(0.0), "ambient coefficient", "coeficiente ambiente";
    "IA", Kind::Number, "", default || GivenValue::Number(0.0), "ambient intensity", "intensidade ambiente";
};
const LAMBERT: &[Param] = params! {
    "I", Kind::Number, "cd", "intensity of the source", "intensidade da fonte";
    "theta", Kind::Angle, "deg", "angle of incidence", "ângulo de incidência";
    "r", Kind::Number, "m", "distance to the source", "distância à fonte";
};
const FLUX: &[Param] = params! {
    "I", Kind::Number, "cd", "intensity in every direction", "intensidade em todas as direções";
};
const PLANE: &[Param] = params! {
    "origin", Kind::Numbers(3), "", "origin of the ray", "origem do raio";
    "dir", Kind::Numbers(3), "", "direction of the ray", "direção do raio";
    "point", Kind::Numbers(3), "", "a point of the plane", "um ponto do plano";
    "normal", Kind::Numbers(3), "", "normal of the plane", "normal do plano";
};
const SPHERE: &[Param] = params! {
    "origin", Kind::Numbers(3), "", "origin of the ray", "origem do raio";
    "dir", Kind::Numbers(3), "", "direction of the ray", "direção do raio";
    "center", Kind::Numbers(3), "", "centre of the sphere", "centro da esfera";
    "radius", Kind::Number, "", "radius of the sphere", "raio da esfera";
    "method", Kind::Choice(&["chapter", "naive", "robust"]), "", default || GivenValue::Text("robust".into()),
        "chapter, naive or robust", "chapter (do capítulo), naive (ingênuo) ou robust (robusto)";
};
const QUADRIC: &[Param] = params! {
    "origin", Kind::Numbers(3), "", "origin of the ray", "origem do raio";
    "dir", Kind::Numbers(3), "", "direction of the ray", "direção do raio";
    "shape", Kind::Choice(&["sphere", "cylinder", "cone", "paraboloid", "hyperboloid"]), "",
        default || GivenValue::Text("sphere".into()),
        "a unit shape about the z axis (ignored when q is given)",
        "uma forma unitária em torno do eixo z (ignorada quando q é dada)";
    "q", Kind::Numbers(16), "", default || GivenValue::Numbers(vec![0.0; 16]),
        "the 16 entries of Q, row by row", "as 16 entradas de Q, linha por linha";
};
const HEMICUBE: &[Param] = params! {
    "resolution", Kind::Number, "", "cells per side of the top face (even)", "células por lado da face superior (par)";
};

/// Rows of `name, what it computes in English, in Portuguese, parameters, evaluation`.
macro_rules! formulas {
    ($($name:literal, $en:literal, $pt:literal, $params:expr, $eval:expr;)*) => {
        &[$(Formula { name: $name, en: $en, pt: $pt, params: $params, eval: $eval }),*]
    };
}

const FORMULAS: &[Formula] = formulas! {
    "snell", "Snell's law: the angle of refraction", "Lei de Snell: o ângulo de refração",
        INDICES_ANGLE, snell;
    "fresnel", "Fresnel equations: reflectance and transmittance",
        "Equações de Fresnel: refletância e transmitância", INDICES_ANGLE, fresnel;
    "critical-angle", "The critical angle of total internal reflection",
        "O ângulo crítico da reflexão total interna", INDICES, critical;
    "brewster", "Brewster's angle", "O ângulo de Brewster", INDICES, brewster;
    "lambert-illuminance", "Lambert's law: illuminance from a point source",
        "Lei de Lambert: iluminância de uma fonte puntiforme", LAMBERT, lambert;
    "isotropic-flux", "Total flux of an isotropic source", "Fluxo total de uma fonte isotrópica",
        FLUX, isotropic_flux;
    "phong", "Phong's model, Eq. 6.3", "Modelo de Phong, Eq. 6.3", LOCAL, phong;
    "blinn", "The halfway-vector model, Eq. 6.4", "O modelo do vetor bissetor, Eq. 6.4", LOCAL, blinn;
    "plane-hit", "A ray and a plane", "Um raio e um plano", PLANE, plane_hit;
    "sphere-hit", "A ray and a sphere", "Um raio e uma esfera", SPHERE, sphere_hit;
    "quadric-hit", "A ray and a quadric xᵀQx = 0", "Um raio e uma quádrica xᵀQx = 0",
        QUADRIC, quadric_hit;
    "hemicube-sum", "Sum of a hemicube's delta form factors",
        "Soma dos fatores de forma de um semicubo", HEMICUBE, hemicube_sum;
};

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
            (
                f.name,
                lang.pick(f.en, f.pt),
                f.params.iter().map(|p| p.name).collect(),
            )
        })
        .collect()
}

/// "argument "x"", where an error is.
fn argument(a: &str) -> Texts {
    Texts::by(|l| format!("{} {a:?}", l.pick("argument", "argumento")))
}

fn given(param: &Param, value: GivenValue, assumed: bool) -> Given {
    Given {
        name: param.name.into(),
        value,
        unit: param.unit.into(),
        meaning: Texts {
            en: param.en.into(),
            pt: param.pt.into(),
        },
        assumed,
        draw: None,
    }
}

/// Evaluates a formula with `NAME=VALUE` arguments. Errors: an unknown formula (the message
/// lists them), an unknown or missing parameter (the message lists the formula's), a malformed
/// value, a value out of its domain.
///
/// ```
/// use luz::report::{Lang, Value};
/// use luz::solver::calc::calc;
/// let s = calc("snell", &["n1=1", "n2=1.5", "theta=30deg"], Lang::En)?;
/// let Value::Number(t) = s.answers[0].value else { unreachable!() };
/// assert!((t - 19.4712206).abs() < 1e-6);
/// assert!(calc("snel", &[], Lang::En).is_err());
/// # Ok::<(), luz::Error>(())
/// ```
pub fn calc(name: &str, args: &[&str], lang: Lang) -> Result<Solution> {
    let all: Vec<&str> = FORMULAS.iter().map(|f| f.name).collect();
    let f = FORMULAS.iter().find(|f| f.name == name).ok_or_else(|| {
        Error::invalid(
            Texts::by(|l| format!("{} {name:?}", l.pick("formula", "fórmula"))),
            Texts::by(|l| {
                format!(
                    "{} {}",
                    l.pick(
                        "is unknown; the formulas are",
                        "é desconhecida; as fórmulas são"
                    ),
                    all.join(", ")
                )
            }),
        )
    })?;
    let names: Vec<&str> = f.params.iter().map(|p| p.name).collect();
    let texts = Texts {
        en: f.en.into(),
        pt: f.pt.into(),
    };
    let mut ex = Exercise {
        id: f.name.to_string(),
        section: String::new(),
        title: texts.clone(),
        statement: texts,
        givens: Vec::new(),
        asked: Texts {
            en: String::new(),
            pt: String::new(),
        },
        conditions: Vec::new(),
    };
    for a in args {
        let (k, v) = a.split_once('=').ok_or_else(|| {
            Error::invalid(
                argument(a),
                Texts::by(|l| match l {
                    Lang::En => format!(
                        "expected NAME=VALUE; the parameters of {} are {}",
                        f.name,
                        names.join(", ")
                    ),
                    Lang::Pt => format!(
                        "esperado NOME=VALOR; os parâmetros de {} são {}",
                        f.name,
                        names.join(", ")
                    ),
                }),
            )
        })?;
        let param = f.params.iter().find(|p| p.name == k).ok_or_else(|| {
            Error::invalid(
                argument(k),
                Texts::by(|l| match l {
                    Lang::En => format!(
                        "{} has no parameter {k:?}; its parameters are {}",
                        f.name,
                        names.join(", ")
                    ),
                    Lang::Pt => format!(
                        "{} não tem o parâmetro {k:?}; seus parâmetros são {}",
                        f.name,
                        names.join(", ")
                    ),
                }),
            )
        })?;
        if ex.given(param.name).is_some() {
            return Err(Error::invalid(
                argument(k),
                Texts::by(|l| l.pick("is given twice", "foi dado duas vezes").into()),
            ));
        }
        let shape = match param.kind {
            Kind::Number | Kind::Angle => GivenValue::Number(0.0),
            Kind::Numbers(n) => GivenValue::Numbers(vec![0.0; n]),
            Kind::Choice(_) => GivenValue::Text(String::new()),
        };
        ex.givens.push(given(param, shape, false));
        ex.set_in(param.name, v, lang)?;
    }
    for param in f.params {
        if ex.given(param.name).is_none() {
            let d = param.default.ok_or_else(|| {
                Error::invalid(
                    Texts::by(|l| format!("{} {}", l.pick("formula", "fórmula"), f.name)),
                    Texts::by(|l| match l {
                        Lang::En => format!(
                            "needs {}=…; its parameters are {}",
                            param.name,
                            names.join(", ")
                        ),
                        Lang::Pt => format!(
                            "precisa de {}=…; seus parâmetros são {}",
                            param.name,
                            names.join(", ")
                        ),
                    }),
                )
            })?;
            ex.givens.push(given(param, d(), true));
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
    super::run(&ex, &specs, f.eval, lang)
}

fn indices(i: &Inputs) -> (Medium<'static>, Medium<'static>) {
    (
        Medium {
            name: "n₁",
            tex: "n_1",
            n: i.num("n1"),
        },
        Medium {
            name: "n₂",
            tex: "n_2",
            n: i.num("n2"),
        },
    )
}

fn snell(i: &Inputs, w: &mut Work) -> Result<()> {
    let (from, to) = indices(i);
    let text = w.t(
        "Snell's law, n₁ sin θᵢ = n₂ sin θₜ:",
        "Lei de Snell, n₁ sin θᵢ = n₂ sin θₜ:",
    );
    let tir = w.t("total internal reflection", "reflexão total interna");
    let answer = match steps::snell(
        w,
        text,
        i.angle("theta"),
        [from, to],
        steps::INCIDENT_REFRACTED,
        &tir,
    )? {
        Refraction::Transmitted(t) => Value::Number(t.to_degrees()),
        Refraction::TotalInternalReflection => Value::Text(tir),
    };
    w.answer("refraction_angle", "θₜ", answer, "°");
    Ok(())
}

fn fresnel(i: &Inputs, w: &mut Work) -> Result<()> {
    steps::fresnel(w, i.num("n1"), i.num("n2"), i.angle("theta"))
}

fn critical(i: &Inputs, w: &mut Work) -> Result<()> {
    let (from, to) = indices(i);
    let text = w.t(
        "Total internal reflection begins where sin θₜ = 1:",
        "A reflexão total interna começa onde sin θₜ = 1:",
    );
    let answer = match steps::critical_angle(w, text, from, to)? {
        Some(c) => Value::Number(c.to_degrees()),
        None => Value::Text(w.t(
            "none: n₁ ≤ n₂, every angle refracts",
            "nenhum: n₁ ≤ n₂, todo ângulo refrata",
        )),
    };
    w.answer("critical_angle", "θc", answer, "°");
    Ok(())
}

fn brewster(i: &Inputs, w: &mut Work) -> Result<()> {
    steps::brewster(w, i.num("n1"), i.num("n2"))
}

fn lambert(i: &Inputs, w: &mut Work) -> Result<()> {
    steps::lambert(w, i.num("I"), i.angle("theta"), i.num("r"))
}

fn isotropic_flux(i: &Inputs, w: &mut Work) -> Result<()> {
    let phi = steps::isotropic_flux(w, i.num("I"))?;
    w.answer("flux", "Φ", Value::Number(phi), "lm");
    Ok(())
}

fn local_model(i: &Inputs, w: &mut Work, blinn: bool) -> Result<()> {
    let m = Material::new(i.num("ka"), i.num("kd"), i.num("ks"), i.num("n"))?;
    let (n, l, v) = (
        unit("N", i.vec3("N"))?,
        unit("L", i.vec3("L"))?,
        unit("V", i.vec3("V"))?,
    );
    steps::local_model(w, &m, i.num("IA"), i.num("I"), [n, l, v], blinn)
}

fn phong(i: &Inputs, w: &mut Work) -> Result<()> {
    local_model(i, w, false)
}

fn blinn(i: &Inputs, w: &mut Work) -> Result<()> {
    local_model(i, w, true)
}

fn plane_hit(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("origin"), i.vec3("dir"))?;
    steps::plane(w, &ray, i.vec3("point"), i.vec3("normal"))
}

fn sphere_hit(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("origin"), i.vec3("dir"))?;
    let s = Sphere::new(i.vec3("center"), i.num("radius"))?;
    let method = match i.text("method").as_str() {
        "chapter" => SphereMethod::Chapter,
        "naive" => SphereMethod::Naive,
        _ => SphereMethod::Robust,
    };
    steps::sphere(w, &s, &ray, method)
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
    steps::quadric(w, &quadric, &ray)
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
    let s = steps::hemicube_sum(w, n as usize)?;
    w.answer("sum", "Σ ΔF", Value::Number(s), "");
    w.answer("sum_minus_one", "Σ ΔF − 1", Value::Number(s - 1.0), "");
    Ok(())
}
