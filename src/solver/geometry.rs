//! Exercises 6.17–6.21: ray intersections (§6.5) and the order of interpolation (§6.6).

use super::exercise::{Inputs, Kind, Spec, spec};
use super::steps;
use crate::error::Result;
use crate::intersect::Ray;
use crate::intersect::plane::intersect_plane;
use crate::intersect::sphere::{Sphere, SphereMethod};
use crate::intersect::triangle::watertight;
use crate::report::{Step, Value, Work};
use crate::shading::{ScanOrder, barycentric, gouraud, gouraud_scanline};
use glam::{DVec2, DVec3};

/// The labels of Exercise 6.21's two interpolation orders.
fn rows_label(w: &Work) -> String {
    w.t("I_rows(p)", "I_linhas(p)")
}

fn columns_label(w: &Work) -> String {
    w.t("I_columns(p)", "I_colunas(p)")
}

fn rows_columns(w: &Work) -> &'static str {
    w.lang
        .pick("I_rows(p), I_columns(p)", "I_linhas(p), I_colunas(p)")
}

fn rows_columns_tex(w: &Work) -> &'static str {
    w.lang.pick(
        r"I_{rows}(p),\ I_{columns}(p)",
        r"I_{linhas}(p),\ I_{colunas}(p)",
    )
}

fn v3(v: DVec3) -> Value {
    Value::Vector(v.to_array().to_vec())
}

pub(crate) const SPECS_6_17: &[Spec] = &[spec("Ps", Kind::Numbers(3)), spec("d", Kind::Numbers(3))];

pub(crate) fn ex_6_17(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("Ps"), i.vec3("d"))?;
    w.push(Step::new(w.t("The xy plane is z = 0: P₀ = (0, 0, 0), n = (0, 0, 1). In general t = n·(P₀ − P_s)/(n·d) becomes", "O plano xy é z = 0: P₀ = (0, 0, 0), n = (0, 0, 1). Em geral t = n·(P₀ − P_s)/(n·d) fica"))
.math("t = −z_s / z_d,  P = (x_s − z_s x_d/z_d, y_s − z_s y_d/z_d, 0)  (z_d ≠ 0)", r"t = -\frac{z_s}{z_d},\quad P = \Bigl(x_s - z_s\frac{x_d}{z_d},\ y_s - z_s\frac{y_d}{z_d},\ 0\Bigr)\quad(z_d\neq 0)"));
    w.note(w.t(
        "If z_d = 0 the ray is parallel to the plane: no intersection, or the whole ray if z_s = 0. If t ≤ 0 the plane is behind the ray.",
        "Se z_d = 0 o raio é paralelo ao plano: sem interseção, ou todo o raio se z_s = 0. Se t ≤ 0 o plano está atrás do raio.",
    ));
    if i.assumed("Ps") || i.assumed("d") {
        w.assume(format!(
            "{} P_s = {}, d = {} (--set Ps=…, d=…).",
            w.t("worked example:", "exemplo resolvido:"),
            w.vec3(ray.origin),
            w.vec3(ray.direction)
        ));
    }
    w.answer(
        "general",
        &w.t("general", "geral"),
        Value::Text("t = −z_s/z_d, P = P_s + t d".into()),
        "",
    );
    steps::plane(w, &ray, DVec3::ZERO, DVec3::Z)
}

pub(crate) const SPECS_6_18: &[Spec] = &[
    spec("A", Kind::Numbers(3)),
    spec("B", Kind::Numbers(3)),
    spec("C", Kind::Numbers(3)),
    spec("Ps", Kind::Numbers(3)),
    spec("d", Kind::Numbers(3)),
];

pub(crate) fn ex_6_18(i: &Inputs, w: &mut Work) -> Result<()> {
    let (a, b, c) = (i.vec3("A"), i.vec3("B"), i.vec3("C"));
    let ray = Ray::new(i.vec3("Ps"), i.vec3("d"))?;
    if [a, b, c].iter().any(|p| p.y != 0.0) {
        w.inconsistency(w.t("the triangle is said to lie on the xz plane, but a vertex has y ≠ 0; its own plane is used.", "diz-se que o triângulo está no plano xz, mas um vértice tem y ≠ 0; usa-se o plano do próprio triângulo."));
    }
    w.push(
        Step::new(w.t(
            "First the plane y = 0 (P₀ = (0,0,0), n = (0,1,0)):",
            "Primeiro o plano y = 0 (P₀ = (0,0,0), n = (0,1,0)):",
        ))
        .math(
            "t = −y_s / y_d  (y_d ≠ 0),  P = P_s + t d",
            r"t = -\frac{y_s}{y_d}\ (y_d\neq 0),\quad P = P_s + t\,\vec d",
        ),
    );
    w.push(Step::new(w.t("Then P is in the triangle when its barycentric coordinates (in the xz plane) are all ≥ 0:", "Depois P está no triângulo quando suas coordenadas baricêntricas (no plano xz) são todas ≥ 0:"))
.math("P = λ_A A + λ_B B + λ_C C,  λ_A + λ_B + λ_C = 1,  λ ≥ 0", r"P = \lambda_A A + \lambda_B B + \lambda_C C,\quad \textstyle\sum\lambda = 1,\quad \lambda \ge 0"));
    if i.assumed("A") || i.assumed("Ps") {
        w.assume(format!(
            "{} A = {}, B = {}, C = {}, P_s = {}, d = {} (--set A=…, B=…, C=…, Ps=…, d=…).",
            w.t(
                "the statement gives no triangle or ray; worked example:",
                "o enunciado não dá triângulo nem raio; exemplo resolvido:"
            ),
            w.vec3(a),
            w.vec3(b),
            w.vec3(c),
            w.vec3(ray.origin),
            w.vec3(ray.direction)
        ));
    }
    let n = (b - a).cross(c - a);
    let plane = intersect_plane(&ray, a, n, 0.0)?;
    let Some(h) = plane.hit() else {
        w.note(w.t(
            "The ray does not meet the triangle's plane ahead of its origin.",
            "O raio não encontra o plano do triângulo à frente da origem.",
        ));
        w.answer(
            "meets",
            &w.t("meets", "intersecta"),
            Value::Text(w.t("no", "não")),
            "",
        );
        return Ok(());
    };
    w.push(
        Step::new(w.t("The ray meets the plane at", "O raio encontra o plano em"))
            .math(
                "t = n·(A − P_s)/(n·d),  P = P_s + t d",
                r"t = \frac{\vec n\cdot(A - P_s)}{\vec n\cdot\vec d},\quad P = P_s + t\,\vec d",
            )
            .with(format!(
                "{} + {} · {}",
                w.vec3(ray.origin),
                w.num(h.t),
                w.vec3(ray.direction)
            ))
            .value(v3(h.point), ""),
    );
    let l = barycentric(h.point, a, b, c)?;
    let inside = l.min_element() >= 0.0;
    w.push(
        Step::new(w.t(
            "Barycentric coordinates of P:",
            "Coordenadas baricêntricas de P:",
        ))
        .math("(λ_A, λ_B, λ_C)", r"(\lambda_A, \lambda_B, \lambda_C)")
        .value(v3(l), ""),
    );
    let wt = watertight(&ray, a, b, c, 0.0);
    w.push(
        Step::new(w.t(
            "Cross-check with the watertight ray–triangle test (Woop et al.):",
            "Conferência com o teste raio–triângulo estanque (Woop et al.):",
        ))
        .math(
            w.lang.pick("hit?", "acerta?"),
            w.lang.pick(r"\text{hit?}", r"\text{acerta?}"),
        )
        .value(
            Value::Text(if wt.is_some() {
                w.t("hit", "acerta")
            } else {
                w.t("miss", "erra")
            }),
            "",
        ),
    );
    if inside {
        w.answer(
            "meets",
            &w.t("meets", "intersecta"),
            Value::Text(w.t("yes", "sim")),
            "",
        );
        w.answer("t", "t", Value::Number(h.t), "");
        w.answer("point", "P", v3(h.point), "");
    } else {
        w.answer(
            "meets",
            &w.t("meets", "intersecta"),
            Value::Text(w.t(
                "no: P is outside the triangle",
                "não: P está fora do triângulo",
            )),
            "",
        );
    }
    Ok(())
}

pub(crate) const SPECS_6_19: &[Spec] = &[
    spec("Ps", Kind::Numbers(3)),
    spec("d", Kind::Numbers(3)),
    spec("P0", Kind::Numbers(3)),
    spec("n", Kind::Numbers(3)),
];

pub(crate) fn ex_6_19(i: &Inputs, w: &mut Work) -> Result<()> {
    let ray = Ray::new(i.vec3("Ps"), i.vec3("d"))?;
    let (p0, n) = (i.vec3("P0"), i.vec3("n"));
    steps::plane(w, &ray, p0, n)?;
    let nd = n.dot(ray.direction);
    if nd != 0.0 {
        let chapter_t = n.dot(ray.origin - p0) / nd;
        let off = (ray.at(chapter_t) - p0).dot(n);
        if off.abs() > 1e-12 * (1.0 + n.length() * p0.length()) {
            w.inconsistency(format!(
                "{} t = n·(P_s − P₀)/(n·d) = {} {} {}. {}",
                w.t("the chapter's formula", "a fórmula do capítulo"),
                w.num(chapter_t),
                w.t("gives a point off the plane, (P − P₀)·n =", "dá um ponto fora do plano, (P − P₀)·n ="),
                w.num(off),
                w.t("Its sign is wrong: (P_s + t d − P₀)·n = t n·d + n·(P_s − P₀) (see the errata).", "Seu sinal está errado: (P_s + t d − P₀)·n = t n·d + n·(P_s − P₀) (ver a errata)."),
            ));
        }
    }
    Ok(())
}

pub(crate) const SPECS_6_20: &[Spec] = &[
    spec("center", Kind::Numbers(3)),
    spec("radius", Kind::Number),
    spec("Ps", Kind::Numbers(3)),
    spec("d", Kind::Numbers(3)),
];

pub(crate) fn ex_6_20(i: &Inputs, w: &mut Work) -> Result<()> {
    let sphere = Sphere::new(i.vec3("center"), i.num("radius"))?;
    let ray = Ray::new(i.vec3("Ps"), i.vec3("d"))?;
    let f = ray.origin - sphere.center();
    let [a, b, c] = sphere.coefficients(&ray);
    w.push(
        Step::new(w.t(
            "Substitute P(t) into |P − C|² = r²: a quadratic a t² + 2b t + c = 0 with f = P_s − C.",
            "Substitua P(t) em |P − C|² = r²: uma quadrática a t² + 2b t + c = 0 com f = P_s − C.",
        ))
        .math(
            "a = d·d,  b = f·d,  c = f·f − r²",
            r"a = \vec d\cdot\vec d,\quad b = f\cdot\vec d,\quad c = f\cdot f - r^2",
        )
        .value(
            Value::points([
                ("f", f.to_array().to_vec()),
                ("a", vec![a]),
                ("b", vec![b]),
                ("c", vec![c]),
            ]),
            "",
        ),
    );
    if c < 0.0 {
        w.inconsistency(format!(
            "{} |P_s − C| = {} < r = {}: {}",
            w.t("the ray starts inside the sphere,", "o raio começa dentro da esfera,"),
            w.num(f.length()),
            w.num(sphere.radius()),
            w.t("the chapter's P = E + (v − d)V (for a unit V and an eye outside) would return the point behind the origin; the hit ahead is the larger root.", "o P = E + (v − d)V do capítulo (para V unitário e olho fora) devolveria o ponto atrás da origem; a interseção à frente é a raiz maior."),
        ));
    }
    if (a - 1.0).abs() > 1e-12 {
        w.note(format!(
            "{} |d| = {}: {}",
            w.t(
                "The direction is not unit length,",
                "A direção não é unitária,"
            ),
            w.num(a.sqrt()),
            w.t(
                "t is in units of |d|, and the chapter's v = EO·V would need d normalised.",
                "t está em unidades de |d|, e o v = EO·V do capítulo exigiria d normalizada."
            )
        ));
    }
    steps::sphere(w, &sphere, &ray, SphereMethod::Robust)?;
    Ok(())
}

pub(crate) const SPECS_6_21: &[Spec] = &[
    spec("p", Kind::Numbers(2)),
    spec("quad_values", Kind::Numbers(4)),
    spec("triangle_values", Kind::Numbers(3)),
];

/// Exercise 6.21's quadrilateral, a diamond; its first three vertices are the triangle.
pub(crate) const QUAD_6_21: [DVec2; 4] = [
    DVec2::new(1.0, 0.0),
    DVec2::new(0.0, 1.0),
    DVec2::new(-1.0, 0.0),
    DVec2::new(0.0, -1.0),
];

pub(crate) fn ex_6_21(i: &Inputs, w: &mut Work) -> Result<()> {
    let p = i.vec2("p");
    let qv = i.nums("quad_values");
    let tv = i.nums("triangle_values");
    w.push(Step::new(w.t("Linear interpolation along a segment reproduces any linear function f(x, y) = a + bx + cy exactly; so interpolating along two edges and then along the span, in any order, reproduces it too.", "A interpolação linear ao longo de um segmento reproduz exatamente qualquer função linear f(x, y) = a + bx + cy; logo interpolar ao longo de duas arestas e depois do vão, em qualquer ordem, também a reproduz."))
.math("f(x, y) = a + b x + c y", r"f(x, y) = a + b\,x + c\,y"));
    w.push(Step::new(w.t("A triangle's three vertex values determine exactly one such plane (three equations, three unknowns a, b, c; the vertices are not collinear). Every order of successive linear interpolations therefore gives that plane's value: the barycentric one.", "Os três valores dos vértices de um triângulo determinam exatamente um tal plano (três equações, três incógnitas a, b, c; os vértices não são colineares). Toda ordem de interpolações lineares sucessivas dá, portanto, o valor desse plano: o baricêntrico."))
.math("f(P) = λ_A f_A + λ_B f_B + λ_C f_C", r"f(P) = \lambda_A f_A + \lambda_B f_B + \lambda_C f_C"));
    w.note(w.t(
        "Four arbitrary vertex values do not lie on one plane, so on a quadrilateral the result depends on which edges the scanline crosses: rotating the polygon, or scanning by columns instead of rows, changes it.",
        "Quatro valores arbitrários não estão num plano, então num quadrilátero o resultado depende de quais arestas a linha de varredura cruza: girar o polígono, ou varrer por colunas em vez de linhas, o muda.",
    ));
    let quad = QUAD_6_21;
    if i.assumed("p") {
        let list = |v: &[DVec2]| {
            v.iter()
                .map(|p| w.vector(&[p.x, p.y]))
                .collect::<Vec<_>>()
                .join(w.lang.pick(", ", "; "))
        };
        let p = i.vec2("p");
        w.assume(format!(
            "{} {} {} {}, {} p = {} (--set p=…, quad_values=…, triangle_values=…).",
            w.t(
                "the figure (Foley, Fig. 16.20) is not reproduced; the demonstration uses the diamond",
                "a figura (Foley, Fig. 16.20) não está reproduzida; a demonstração usa o losango"
            ),
            list(&quad),
            w.t("and the triangle", "e o triângulo"),
            list(&quad[..3]),
            w.t("at the point", "no ponto"),
            w.vector(&[p.x, p.y]),
        ));
    }
    let tri = [quad[0], quad[1], quad[2]];
    let qr = gouraud_scanline(&quad, &qv, p, ScanOrder::Rows)?;
    let qc = gouraud_scanline(&quad, &qv, p, ScanOrder::Columns)?;
    w.push(
        Step::new(format!(
            "{} p = {}: {}",
            w.t("Quadrilateral at", "Quadrilátero em"),
            w.vector(&[p.x, p.y]),
            w.t(
                "rows first, then columns first.",
                "linhas primeiro, depois colunas primeiro."
            )
        ))
        .math(rows_columns(w), rows_columns_tex(w))
        .value(
            Value::points([(rows_label(w), vec![qr]), (columns_label(w), vec![qc])]),
            "",
        ),
    );
    let tr = gouraud_scanline(&tri, &tv, p, ScanOrder::Rows)?;
    let tc = gouraud_scanline(&tri, &tv, p, ScanOrder::Columns)?;
    let l = barycentric(
        p.extend(0.0),
        tri[0].extend(0.0),
        tri[1].extend(0.0),
        tri[2].extend(0.0),
    )?;
    let tb = gouraud(l, [tv[0], tv[1], tv[2]]);
    w.push(
        Step::new(format!(
            "{} {}",
            w.t(
                "Triangle at the same point: rows first, columns first, barycentric",
                "Triângulo no mesmo ponto: linhas primeiro, colunas primeiro, baricêntrico"
            ),
            w.vector(&l.to_array())
        ))
        .math(
            &format!("{}, Σ λᵢ Iᵢ", rows_columns(w)),
            &format!(r"{},\ \textstyle\sum\lambda_i I_i", rows_columns_tex(w)),
        )
        .value(
            Value::points([
                (rows_label(w), vec![tr]),
                (columns_label(w), vec![tc]),
                ("Σ λᵢ Iᵢ".to_string(), vec![tb]),
            ]),
            "",
        ),
    );
    w.answer("reason", 
        &w.t("reason", "razão"),
        Value::Text(w.t(
            "three values fix a unique linear function on the triangle, which every chain of linear interpolations reproduces; four generally do not",
            "três valores fixam uma única função linear no triângulo, que toda cadeia de interpolações lineares reproduz; quatro em geral não",
        )),
        "",
    );
    w.answer(
        "quadrilateral",
        &w.t(
            "quadrilateral: rows, columns",
            "quadrilátero: linhas, colunas",
        ),
        Value::points([(rows_label(w), vec![qr]), (columns_label(w), vec![qc])]),
        "",
    );
    w.answer(
        "triangle",
        &w.t(
            "triangle: rows, columns, barycentric",
            "triângulo: linhas, colunas, baricêntrico",
        ),
        Value::points([
            (rows_label(w), vec![tr]),
            (columns_label(w), vec![tc]),
            ("Σ λᵢ Iᵢ".to_string(), vec![tb]),
        ]),
        "",
    );
    Ok(())
}
