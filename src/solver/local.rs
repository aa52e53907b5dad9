//! Exercises 6.10–6.14: the reflection vector, Phong's model, Blinn's halfway vector (§6.3).

use super::exercise::{Inputs, Kind, Spec, spec};
use super::steps;
use crate::error::{Result, unit};
use crate::local::{self, LightTerm, Material};
use crate::report::{Step, Value, Work, formula};
use glam::DVec3;

fn v3(v: DVec3) -> Value {
    Value::Vector(v.to_array().to_vec())
}

pub(crate) const SPECS_6_10: &[Spec] = &[spec("N", Kind::Numbers(3)), spec("L", Kind::Numbers(3))];

pub(crate) fn ex_6_10(i: &Inputs, w: &mut Work) -> Result<()> {
    let n = unit("N", i.vec3("N"))?;
    let l = unit("L", i.vec3("L"))?;
    w.note(w.t(
        "Let N and L be unit vectors from the surface point, N the normal and L towards the light. The law of reflection: R lies in the plane of N and L, on the other side of N, at the same angle θ from N.",
        "Sejam N e L vetores unitários a partir do ponto, N a normal e L para a luz. A lei da reflexão: R está no plano de N e L, do outro lado de N, com o mesmo ângulo θ em relação a N.",
    ));
    w.push(
        Step::new(w.t(
            "Split L into its part along N (the projection) and its part across N:",
            "Decomponha L na parte ao longo de N (a projeção) e na parte transversal a N:",
        ))
        .math(
            "L = N(N·L) + (L − N(N·L))",
            r"L = N(N\cdot L) + \bigl(L - N(N\cdot L)\bigr)",
        ),
    );
    w.push(Step::new(w.t("Mirroring about N keeps the part along N and reverses the part across it (same angle, other side, same plane):", "Espelhar em relação a N mantém a parte ao longo de N e inverte a transversal (mesmo ângulo, outro lado, mesmo plano):"))
.math("R = N(N·L) − (L − N(N·L))", r"R = N(N\cdot L) - \bigl(L - N(N\cdot L)\bigr)"));
    w.push(
        Step::new(w.t("Collecting terms:", "Agrupando os termos:"))
            .formula(formula::REFLECTION_VECTOR),
    );
    let text = w.t(
        "Numerical check with the given N and L:",
        "Verificação numérica com os N e L dados:",
    );
    let r = steps::reflection_vector(w, text, n, l)?;
    w.push(Step::new(w.t("Same angle with N (N·R = N·L), unit length, and in the plane of N and L ((N × L)·R = 0):", "Mesmo ângulo com N (N·R = N·L), comprimento unitário, e no plano de N e L ((N × L)·R = 0):"))
.math("(N·R, N·L, |R|, (N × L)·R)", r"(N\cdot R,\ N\cdot L,\ |R|,\ (N\times L)\cdot R)")
.value(Value::points([("N·R", vec![n.dot(r)]), ("N·L", vec![n.dot(l)]), ("|R|", vec![r.length()]), ("(N × L)·R", vec![n.cross(l).dot(r)])]), ""));
    w.answer(
        "reflection_formula",
        "R",
        Value::Text("2N(N·L) − L".into()),
        "",
    );
    w.answer(
        "reflection",
        &w.t("R for the given N, L", "R para os N, L dados"),
        v3(r),
        "",
    );
    Ok(())
}

pub(crate) const SPECS_6_11: &[Spec] = &[
    spec("P", Kind::Numbers(3)),
    spec("N", Kind::Numbers(3)),
    spec("F", Kind::Numbers(3)),
    spec("I", Kind::Number),
    spec("O", Kind::Numbers(3)),
    spec("kd_lambert", Kind::Number),
    spec("kd", Kind::Number),
    spec("ks", Kind::Number),
    spec("n_broad", Kind::Number),
    spec("n_sharp", Kind::Number),
    spec("ka", Kind::Number),
];

pub(crate) const SPECS_6_12: &[Spec] = &[
    spec("P", Kind::Numbers(3)),
    spec("N", Kind::Numbers(3)),
    spec("F", Kind::Numbers(3)),
    spec("I", Kind::Number),
    spec("O", Kind::Numbers(3)),
    spec("kd_lambert", Kind::Number),
    spec("kd", Kind::Number),
    spec("ks", Kind::Number),
    spec("n_broad", Kind::Number),
    spec("n_sharp", Kind::Number),
    spec("ka", Kind::Number),
    spec("x", Kind::Choice(&["light-to-point", "light-to-eye"])),
];

/// The three cases of Exercises 6.11 and 6.12 with attenuation factor `f_at`.
fn phong_cases(i: &Inputs, w: &mut Work, attenuation: Option<(f64, f64)>) -> Result<()> {
    let (p, f, o) = (i.vec3("P"), i.vec3("F"), i.vec3("O"));
    let intensity = i.num("I");
    let raw_n = i.vec3("N");
    if (raw_n.length() - 1.0).abs() > 1e-9 {
        w.inconsistency(format!(
            "{} {} {} {}; {}",
            w.t("the normal", "a normal"),
            w.vec3(raw_n),
            w.t("is not a unit vector: its length is", "não é unitária: seu comprimento é"),
            w.num(raw_n.length()),
            w.t("only its direction is meant, so it is normalised (used as given, it would scale N·L and R).", "só a direção importa, então ela é normalizada (usada como dada, escalaria N·L e R)."),
        ));
    }
    let n = unit("N", raw_n)?;
    w.push(
        Step::new(w.t("Unit normal:", "Normal unitária:"))
            .math("N = n / |n|", r"N = \frac{n}{|n|}")
            .with(format!("{} / {}", w.vec3(raw_n), w.num(raw_n.length())))
            .value(v3(n), ""),
    );
    let l = unit("L", f - p)?;
    w.push(
        Step::new(w.t("Unit vector to the light:", "Vetor unitário para a fonte:"))
            .math("L = (F − P) / |F − P|", r"L = \frac{F - P}{|F - P|}")
            .with(format!("{} / {}", w.vec3(f - p), w.num((f - p).length())))
            .value(v3(l), ""),
    );
    let v = unit("V", o - p)?;
    w.push(
        Step::new(w.t(
            "Unit vector to the observer:",
            "Vetor unitário para o observador:",
        ))
        .math("V = (O − P) / |O − P|", r"V = \frac{O - P}{|O - P|}")
        .with(format!("{} / {}", w.vec3(o - p), w.num((o - p).length())))
        .value(v3(v), ""),
    );
    steps::specular_vectors(w, n, l, v, false)?;
    let ka = i.num("ka");
    let (kd_l, kd, ks) = (i.num("kd_lambert"), i.num("kd"), i.num("ks"));
    let (nb, ns) = (i.num("n_broad"), i.num("n_sharp"));
    if i.assumed("kd_lambert")
        || i.assumed("kd")
        || i.assumed("ks")
        || i.assumed("n_broad")
        || i.assumed("n_sharp")
        || i.assumed("ka")
    {
        w.assume(format!(
            "{} k_d = {} {} (--set kd_lambert=…); {} k_d = {}{sep}k_s = {} ({} 6.8: k_d + k_s = 1; --set kd=…, ks=…){sep}n = {} {} n = {} {} (--set n_broad=…, n_sharp=…); k_a = {} (--set ka=…).",
            w.t("the statement gives no coefficients. Case 1, a perfect Lambertian surface, reflects all the light diffusely:", "o enunciado não dá coeficientes. Caso 1, uma superfície lambertiana perfeita, reflete toda a luz difusamente:"),
            w.num(kd_l),
            w.t("and k_s = 0", "e k_s = 0"),
            w.t("cases 2 and 3:", "casos 2 e 3:"),
            w.num(kd),
            w.num(ks),
            w.t("Observation", "Observação"),
            w.num(nb),
            w.t("for the broad highlights and", "para os brilhos extensos e"),
            w.num(ns),
            w.t("for the small sharp ones", "para os bem limitados"),
            w.num(ka),
            sep = w.lang.list_separator(),
        ));
    }
    let f_at = match attenuation {
        None => 1.0,
        Some((x, f)) => {
            w.push(
                Step::new(w.t("The attenuation factor:", "O fator de atenuação:"))
                    .math("f_at = 1 / x²", r"f_{at} = \frac{1}{x^2}")
                    .with(format!("1 / {}²", w.num(x)))
                    .value(Value::Number(f), ""),
            );
            f
        }
    };
    let light = [LightTerm::new(intensity, f_at, l)];
    let cases = [
        (
            w.t("Case 1, Lambertian", "Caso 1, lambertiana"),
            Material::new(ka, kd_l, 0.0, 1.0)?,
        ),
        (
            w.t("Case 2, broad highlights", "Caso 2, brilhos extensos"),
            Material::new(ka, kd, ks, nb)?,
        ),
        (
            w.t("Case 3, sharp highlights", "Caso 3, brilhos bem limitados"),
            Material::new(ka, kd, ks, ns)?,
        ),
    ];
    let fat = if attenuation.is_some() { "f_at " } else { "" };
    let fat_tex = if attenuation.is_some() {
        r"f_{at}\,"
    } else {
        ""
    };
    for (k, (name, m)) in cases.iter().enumerate() {
        let res = local::phong_model(m, 0.0, &light, n, v)?;
        let c = &res.lights[0];
        w.push(
            Step::new(format!(
                "{name} (Eq. 6.3): k_d = {}{sep}k_s = {}{sep}n = {}.",
                w.num(m.kd),
                w.num(m.ks),
                w.num(m.exponent),
                sep = w.lang.list_separator()
            ))
            .math(
                &format!("I_P = k_a I_A + {fat}I (k_d N·L + k_s (R·V)ⁿ)"),
                &format!(
                    r"I_P = k_a I_A + {fat_tex}I\,\bigl(k_d\,N\cdot L + k_s\,(R\cdot V)^n\bigr)"
                ),
            )
            .with(format!(
                "{}{} · ({} · {} + {} · {}^{})",
                if attenuation.is_some() {
                    format!("{} · ", w.num(f_at))
                } else {
                    String::new()
                },
                w.num(intensity),
                w.num(m.kd),
                w.num(c.n_dot_l),
                w.num(m.ks),
                w.num(c.specular_cosine),
                w.num(m.exponent)
            ))
            .value(Value::Number(res.total), ""),
        );
        w.answer(
            &format!("case_{}", k + 1),
            &format!("{} {}", w.t("case", "caso"), k + 1),
            Value::Number(res.total),
            "",
        );
    }
    Ok(())
}

pub(crate) fn ex_6_11(i: &Inputs, w: &mut Work) -> Result<()> {
    w.note(w.t(
        "No attenuation is given for this exercise (f_at = 1; Exercise 6.12 adds it) and no ambient light.",
        "Nenhuma atenuação é dada neste exercício (f_at = 1; o Exercício 6.12 a acrescenta) nem luz ambiente.",
    ));
    phong_cases(i, w, None)
}

pub(crate) fn ex_6_12(i: &Inputs, w: &mut Work) -> Result<()> {
    let (p, f, o) = (i.vec3("P"), i.vec3("F"), i.vec3("O"));
    let x = if i.text("x") == "light-to-eye" {
        (f - p).length() + (o - p).length()
    } else {
        (f - p).length()
    };
    if i.assumed("x") {
        w.assume(w.t(
            "the statement writes f_at = 1/x² without saying what x is; as in Eq. 6.3, x is the distance d from the source to the surface point, |F − P| (--set x=light-to-eye for the whole path F → P → O).",
            "o enunciado escreve f_at = 1/x² sem dizer o que é x; como na Eq. 6.3, x é a distância d da fonte ao ponto, |F − P| (--set x=light-to-eye para todo o caminho F → P → O).",
        ));
    }
    let f_at = crate::light::Attenuation::InverseSquare.factor(x)?;
    phong_cases(i, w, Some((x, f_at)))
}

pub(crate) const SPECS_6_13: &[Spec] = &[
    spec("N", Kind::Numbers(3)),
    spec("L", Kind::Numbers(3)),
    spec("V_coplanar", Kind::Numbers(3)),
    spec("V_skew", Kind::Numbers(3)),
];

fn angles(n: DVec3, l: DVec3, v: DVec3) -> Result<(f64, f64, DVec3, DVec3)> {
    let r = local::reflection_vector(n, l)?;
    let h = local::halfway_vector(l, v)?;
    let alpha = r.dot(unit("V", v)?).clamp(-1.0, 1.0).acos();
    let beta = unit("N", n)?.dot(h).clamp(-1.0, 1.0).acos();
    Ok((alpha, beta, r, h))
}

pub(crate) fn ex_6_13(i: &Inputs, w: &mut Work) -> Result<()> {
    let n = i.vec3("N");
    let l = i.vec3("L");
    w.note(w.t(
        "α is the angle between R and V; β the angle between N and H = (L + V)/|L + V|.",
        "α é o ângulo entre R e V; β o ângulo entre N e H = (L + V)/|L + V|.",
    ));
    w.push(Step::new(w.t("Coplanar case: measure signed angles from N in the common plane. L is at θ_L; its mirror R at −θ_L; V at θ_V.", "Caso coplanar: meça ângulos orientados a partir de N no plano comum. L está em θ_L; seu espelho R em −θ_L; V em θ_V."))
.math("α = |θ_V − (−θ_L)| = |θ_V + θ_L|", r"\alpha = |\theta_V - (-\theta_L)| = |\theta_V + \theta_L|"));
    w.push(
        Step::new(w.t(
            "H bisects L and V, so it lies at the mean of their angles:",
            "H é a bissetriz de L e V, logo fica na média de seus ângulos:",
        ))
        .math(
            "β = |(θ_L + θ_V)/2| = α/2",
            r"\beta = \left|\frac{\theta_L + \theta_V}{2}\right| = \frac{\alpha}{2}",
        ),
    );
    let (a1, b1, r1, h1) = angles(n, l, i.vec3("V_coplanar"))?;
    w.push(
        Step::new(format!(
            "{} V = {}: R = {}, H = {}.",
            w.t(
                "Check on numbers, coplanar",
                "Verificação numérica, coplanar"
            ),
            w.vec3(i.vec3("V_coplanar")),
            w.vec3(r1),
            w.vec3(h1)
        ))
        .math(
            "α = acos(R·V), β = acos(N·H)",
            r"\alpha = \arccos(R\cdot V),\quad \beta = \arccos(N\cdot H)",
        )
        .with(format!(
            "α = {}°, 2β = {}°",
            w.num(a1.to_degrees()),
            w.num(2.0 * b1.to_degrees())
        ))
        .value(
            Value::points([
                ("α", vec![a1.to_degrees()]),
                ("2β", vec![2.0 * b1.to_degrees()]),
            ]),
            "°",
        ),
    );
    let (a2, b2, r2, h2) = angles(n, l, i.vec3("V_skew"))?;
    w.push(
        Step::new(format!(
            "{} V = {}: R = {}, H = {}.",
            w.t("Not coplanar, with", "Não coplanar, com"),
            w.vec3(i.vec3("V_skew")),
            w.vec3(r2),
            w.vec3(h2)
        ))
        .math(
            "α = acos(R·V), β = acos(N·H)",
            r"\alpha = \arccos(R\cdot V),\quad \beta = \arccos(N\cdot H)",
        )
        .with(format!(
            "α = {}°, 2β = {}°",
            w.num(a2.to_degrees()),
            w.num(2.0 * b2.to_degrees())
        ))
        .value(
            Value::points([
                ("α", vec![a2.to_degrees()]),
                ("2β", vec![2.0 * b2.to_degrees()]),
            ]),
            "°",
        ),
    );
    w.note(w.t(
        "Out of the plane, the angle between R and V and the angle between N and H are measured in different planes, and the equality fails; it holds only approximately for small angles.",
        "Fora do plano, o ângulo entre R e V e o ângulo entre N e H são medidos em planos diferentes, e a igualdade falha; vale só aproximadamente para ângulos pequenos.",
    ));
    w.answer(
        "coplanar",
        &w.t("coplanar", "coplanares"),
        Value::Text(w.t("α = 2β", "α = 2β")),
        "",
    );
    w.answer(
        "not_coplanar",
        &w.t("not coplanar", "não coplanares"),
        Value::Text(w.t(
            "not in general (counter-example above)",
            "não em geral (contraexemplo acima)",
        )),
        "",
    );
    w.answer(
        "angles_not_coplanar",
        &w.t("α, 2β (not coplanar)", "α, 2β (não coplanares)"),
        Value::points([
            ("α", vec![a2.to_degrees()]),
            ("2β", vec![2.0 * b2.to_degrees()]),
        ]),
        "°",
    );
    Ok(())
}

pub(crate) const SPECS_6_14: &[Spec] = &[
    spec("L", Kind::Numbers(3)),
    spec("V", Kind::Numbers(3)),
    spec("points", Kind::Number),
];

pub(crate) fn ex_6_14(i: &Inputs, w: &mut Work) -> Result<()> {
    let l = unit("L", i.vec3("L"))?;
    let v = unit("V", i.vec3("V"))?;
    let points = i.num("points");
    if !(points.is_finite() && points >= 1.0) {
        return Err(crate::Error::Domain {
            name: "points",
            value: points,
            expected: "at least 1 point",
        });
    }
    w.note(w.t(
        "With the light and the viewer very far away, L and V are the same at every surface point (Observation 6.7).",
        "Com a fonte e o observador muito distantes, L e V são os mesmos em todos os pontos da superfície (Observação 6.7).",
    ));
    let text = w.t(
        "So H depends only on L and V: it is computed once for the whole scene.",
        "Então H depende só de L e V: é calculado uma vez para toda a cena.",
    );
    steps::halfway_vector(w, text, l, v)?;
    let (n1, n2) = (
        DVec3::new(0.0, 0.2, 1.0).normalize(),
        DVec3::new(0.3, -0.1, 1.0).normalize(),
    );
    let (r1, r2) = (
        local::reflection_vector(n1, l)?,
        local::reflection_vector(n2, l)?,
    );
    w.push(Step::new(w.t("R depends on N, so Eq. 6.3 must rebuild it at every point; for two normals N₁, N₂ of the same surface:", "R depende de N, então a Eq. 6.3 precisa reconstruí-lo em cada ponto; para duas normais N₁, N₂ da mesma superfície:"))
.math("R₁ = 2N₁(N₁·L) − L,  R₂ = 2N₂(N₂·L) − L", r"R_1 = 2N_1(N_1\cdot L) - L,\quad R_2 = 2N_2(N_2\cdot L) - L")
.with(format!("N₁ = {}{}N₂ = {}", w.vec3(n1), w.lang.pick(", ", "; "), w.vec3(n2)))
.value(Value::points([("R₁", r1.to_array().to_vec()), ("R₂", r2.to_array().to_vec())]), ""));
    // Operation counts per point for the specular term; N·L is shared with the diffuse term.
    let (phong_mul, phong_add) = (7.0, 5.0);
    let (blinn_mul, blinn_add) = (3.0, 2.0);
    w.push(Step::new(w.t("Specular cost per point (N·L is already there for the diffuse term). Phong: 2(N·L) 1 ×, times N 3 ×, minus L 3 +, then R·V 3 × and 2 +. Blinn: N·H, 3 × and 2 +.", "Custo especular por ponto (N·L já existe para o termo difuso). Phong: 2(N·L) 1 ×, vezes N 3 ×, menos L 3 +, depois R·V 3 × e 2 +. Blinn: N·H, 3 × e 2 +."))
.math("Phong: 7 × + 5 +;  Blinn: 3 × + 2 +", r"\text{Phong: } 7\times + 5+;\quad \text{Blinn: } 3\times + 2+")
.value(Value::points([("Phong (×, +)", vec![phong_mul, phong_add]), ("Blinn (×, +)", vec![blinn_mul, blinn_add])]), ""));
    let saved = (phong_mul + phong_add - blinn_mul - blinn_add) * points;
    w.push(
        Step::new(format!(
            "{} {} {}",
            w.t("Over", "Em"),
            w.num(points),
            w.t(
                "points the halfway vector saves:",
                "pontos o vetor bissetor economiza:"
            )
        ))
        .math("(12 − 5) × points", r"(12 - 5)\times\text{points}")
        .with(format!("7 × {}", w.num(points)))
        .value(
            Value::Number(saved),
            w.t("operations", "operações").as_str(),
        ),
    );
    w.note(w.t(
        "When the light or the viewer is near, L or V changes from point to point and H must be recomputed too (an addition and a normalisation, with a square root): the advantage is lost.",
        "Quando a fonte ou o observador está próximo, L ou V muda de ponto a ponto e H também precisa ser recalculado (uma soma e uma normalização, com raiz quadrada): a vantagem se perde.",
    ));
    w.answer("reason", 
        &w.t("reason", "razão"),
        Value::Text(w.t(
            "with L and V constant, H is computed once and each point needs only N·H, while Eq. 6.3 rebuilds R = 2N(N·L) − L at every point",
            "com L e V constantes, H é calculado uma vez e cada ponto precisa só de N·H, enquanto a Eq. 6.3 reconstrói R = 2N(N·L) − L em cada ponto",
        )),
        "",
    );
    w.answer(
        "operations_saved",
        &w.t("operations saved", "operações economizadas"),
        Value::Number(saved),
        "",
    );
    Ok(())
}
