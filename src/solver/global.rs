//! Exercises 6.15 (hemicube form factors) and 6.22 (the shadow map's transform).

use super::exercise::{Inputs, Kind, Spec, spec};
use super::steps;
use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::radiosity::hemicube::{side_cell_delta, top_cell_delta};
use crate::report::{Step, Value, Work};
use crate::shadow::{image_to_shadow_map, to_shadow_map};

pub(crate) const SPECS_6_15: &[Spec] = &[spec("dF", Kind::Number), spec("cells", Kind::Number)];

pub(crate) fn ex_6_15(i: &Inputs, w: &mut Work) -> Result<()> {
    let df = i.num("dF");
    let cells = i.num("cells");
    if !(cells.is_finite() && cells >= 0.0 && cells.fract() == 0.0) {
        return Err(Error::Domain {
            name: "cells",
            value: cells,
            expected: "a whole number of cells ≥ 0",
        });
    }
    if !(df.is_finite() && df >= 0.0) {
        return Err(Error::Domain {
            name: "dF",
            value: df,
            expected: "a delta form factor ≥ 0",
        });
    }
    w.push(Step::new(w.t("The form factor of a patch is the sum of the delta form factors of the hemicube cells it covers:", "O fator de forma de um retalho é a soma dos fatores de forma das células do semicubo que ele cobre:"))
.math("F_ij = Σ_{q ∈ A_j} ΔF_q", r"F_{ij} = \sum_{q\,\in\,A_j}\Delta F_q"));
    if i.assumed("cells") {
        w.assume(format!(
            "{} {} {}",
            w.t("the statement does not say how many cells A_j covers (its figure is not reproduced);", "o enunciado não diz quantas células A_j cobre (a figura não está reproduzida);"),
            w.num(cells),
            w.t("cells are assumed (--set cells=…).", "células são supostas (--set cells=…)."),
        ));
    }
    let f = df * cells;
    w.push(
        Step::new(w.t("With a constant ΔF:", "Com ΔF constante:"))
            .math("F_ij = k ΔF", r"F_{ij} = k\,\Delta F")
            .with(format!("{} · {}", w.num(cells), w.num(df)))
            .value(Value::Number(f), ""),
    );
    if f > 1.0 {
        w.inconsistency(w.t("a form factor above 1 is impossible: fewer cells, or a smaller ΔF, are needed.", "um fator de forma acima de 1 é impossível: são necessárias menos células, ou um ΔF menor."));
    }
    if df > 0.0 {
        let total = 1.0 / df;
        let whole = (total - total.round()).abs() < 1e-9;
        let (en, pt) = if whole {
            (
                "cells all alike; but real deltas are not constant, they fall off away from the normal.",
                "células todas iguais; mas os fatores reais não são constantes, decaem longe da normal.",
            )
        } else {
            (
                "cells, not a whole number; and real deltas are not constant, they fall off away from the normal.",
                "células, que não é inteiro; e os fatores reais não são constantes, decaem longe da normal.",
            )
        };
        let lead = w.t(
            "the deltas of a whole hemicube sum to 1, so a constant",
            "os fatores de um semicubo inteiro somam 1, então um",
        );
        let need = w.t("would need 1/ΔF =", "constante exigiria 1/ΔF =");
        w.inconsistency(format!(
            "{lead} ΔF = {} {need} {} {}",
            w.num(df),
            w.num(total),
            w.t(en, pt)
        ));
    }
    let n = 8usize;
    let h = 2.0 / n as f64;
    let (centre, corner, side) = (
        top_cell_delta(h / 2.0, h / 2.0, h * h),
        top_cell_delta(1.0 - h / 2.0, 1.0 - h / 2.0, h * h),
        side_cell_delta(h / 2.0, h / 2.0, h * h),
    );
    w.push(Step::new(format!("{} N = {}:", w.t("The real deltas of a hemicube of resolution", "Os fatores reais de um semicubo de resolução"), n))
.math(
            w.lang.pick(
                "ΔF_top = ΔA/(π(x² + y² + 1)²), ΔF_side = z ΔA/(π(y² + z² + 1)²)",
                "ΔF_topo = ΔA/(π(x² + y² + 1)²); ΔF_lado = z ΔA/(π(y² + z² + 1)²)",
            ),
            w.lang.pick(
                r"\Delta F_{top} = \frac{\Delta A}{\pi(x^2+y^2+1)^2},\quad \Delta F_{side} = \frac{z\,\Delta A}{\pi(y^2+z^2+1)^2}",
                r"\Delta F_{topo} = \frac{\Delta A}{\pi(x^2+y^2+1)^2},\quad \Delta F_{lado} = \frac{z\,\Delta A}{\pi(y^2+z^2+1)^2}",
            ),
        )
.value(Value::points([(w.t("top centre", "centro do topo"), vec![centre]), (w.t("top corner", "canto do topo"), vec![corner]), (w.t("side, bottom cell", "lateral, célula inferior"), vec![side])]), ""));
    steps::hemicube_sum(w, n)?;
    w.answer("form_factor", "F_ij", Value::Number(f), "");
    Ok(())
}

pub(crate) const SPECS_6_22: &[Spec] = &[
    spec("eye", Kind::Numbers(3)),
    spec("eye_target", Kind::Numbers(3)),
    spec("eye_fov", Kind::Angle),
    spec("eye_size", Kind::Numbers(2)),
    spec("light", Kind::Numbers(3)),
    spec("light_target", Kind::Numbers(3)),
    spec("light_fov", Kind::Angle),
    spec("map_size", Kind::Numbers(2)),
    spec("near", Kind::Number),
    spec("far", Kind::Number),
    spec("point", Kind::Numbers(3)),
];

fn size(name: &'static str, v: glam::DVec2) -> Result<(usize, usize)> {
    let ok = |x: f64| x.is_finite() && x >= 1.0 && x.fract() == 0.0 && x <= 65536.0;
    if ok(v.x) && ok(v.y) {
        Ok((v.x as usize, v.y as usize))
    } else {
        Err(Error::Domain {
            name,
            value: if ok(v.x) { v.y } else { v.x },
            expected: "whole numbers of pixels, 1 to 65536",
        })
    }
}

pub(crate) fn ex_6_22(i: &Inputs, w: &mut Work) -> Result<()> {
    let (ew, eh) = size("eye_size", i.vec2("eye_size"))?;
    let (mw, mh) = size("map_size", i.vec2("map_size"))?;
    let up = glam::DVec3::Y;
    let eye = Camera::new(
        i.vec3("eye"),
        i.vec3("eye_target"),
        up,
        i.angle("eye_fov").to_degrees(),
        ew,
        eh,
    )?;
    let light = Camera::new(
        i.vec3("light"),
        i.vec3("light_target"),
        up,
        i.angle("light_fov").to_degrees(),
        mw,
        mh,
    )?;
    let (near, far) = (i.num("near"), i.num("far"));
    // The one the user got wrong is named: near when it is not positive, far otherwise.
    if !(near > 0.0 && near.is_finite()) {
        return Err(Error::Domain {
            name: "near",
            value: near,
            expected: "0 < near < far",
        });
    }
    if !(far > near && far.is_finite()) {
        return Err(Error::Domain {
            name: "far",
            value: far,
            expected: "0 < near < far",
        });
    }
    w.push(Step::new(w.t("A pixel p_I with its depth z_I is taken back to the world by the inverses of the eye's viewport W_E, projection P_E and view V_E, then into the light's image by V_L, P_L and W_L:", "Um pixel p_I com sua profundidade z_I é levado de volta ao mundo pelas inversas da viewport W_E, projeção P_E e visão V_E do observador, e depois à imagem da fonte por V_L, P_L e W_L:"))
.math("M = W_L P_L V_L V_E⁻¹ P_E⁻¹ W_E⁻¹", r"M = W_L\,P_L\,V_L\,V_E^{-1}\,P_E^{-1}\,W_E^{-1}"));
    w.push(Step::new(w.t("In homogeneous coordinates, followed by the division by w:", "Em coordenadas homogêneas, seguida da divisão por w:"))
.math("(x_M w, y_M w, z_M w, w)ᵀ = M (x_I, y_I, z_I, 1)ᵀ", r"\begin{pmatrix}x_M w\\ y_M w\\ z_M w\\ w\end{pmatrix} = M\begin{pmatrix}x_I\\ y_I\\ z_I\\ 1\end{pmatrix}"));
    if i.assumed("eye") {
        w.assume(format!(
            "{} {}, {}° {} {} × {}; {} {}, {}° {} {} × {}; near = {}{sep}far = {} (--set eye=…, light=…, …).",
            w.t("the statement gives no cameras; for a worked pixel: the eye at", "o enunciado não dá câmeras; para um pixel de exemplo: o observador em"),
            w.vector(&eye.position.to_array()),
            w.num(eye.vfov),
            w.t("field of view,", "de campo de visão,"),
            ew,
            eh,
            w.t("the light at", "a fonte em"),
            w.vector(&light.position.to_array()),
            w.num(light.vfov),
            w.t("field of view, map", "de campo de visão, mapa"),
            mw,
            mh,
            w.num(near),
            w.num(far),
            sep = w.lang.list_separator(),
        ));
    }
    let m = image_to_shadow_map(&eye, &light, near, far);
    w.push(
        Step::new(w.t("The composite matrix:", "A matriz composta:"))
            .math("M", "M")
            .value(Value::matrix4(m), ""),
    );
    // The worked pixel: where the eye sees the given point.
    let world = i.vec3("point");
    let to_eye = eye.viewport() * eye.projection(near, far) * eye.view();
    let pi = to_eye.project_point3(world);
    w.push(
        Step::new(format!(
            "{} {} {}",
            w.t(
                "The eye sees the floor point",
                "O observador vê o ponto do piso"
            ),
            w.vector(&world.to_array()),
            w.t(
                "at the pixel (with its depth):",
                "no pixel (com sua profundidade):"
            )
        ))
        .math("p_I = (x_I, y_I, z_I)", r"p_I = (x_I, y_I, z_I)")
        .value(Value::Vector(pi.to_array().to_vec()), ""),
    );
    let pm = to_shadow_map(&m, pi.x, pi.y, pi.z).ok_or(Error::Degenerate {
        what: "the worked point is behind the light",
    })?;
    w.push(
        Step::new(w.t(
            "Applying M and dividing by w gives the texel and the depth the light sees there:",
            "Aplicar M e dividir por w dá o texel e a profundidade que a fonte vê ali:",
        ))
        .math("p_M = M p_I / w", r"p_M = \frac{M\,p_I}{w}")
        .with(format!("M · {}", w.vector(&pi.to_array())))
        .value(Value::Vector(pm.to_array().to_vec()), ""),
    );
    let direct =
        (light.viewport() * light.projection(near, far) * light.view()).project_point3(world);
    w.push(Step::new(w.t("Check: projecting the world point directly into the light's image gives the same texel.", "Verificação: projetar o ponto diretamente na imagem da fonte dá o mesmo texel."))
.math("W_L P_L V_L X", r"W_L\,P_L\,V_L\,X")
.value(Value::Vector(direct.to_array().to_vec()), ""));
    w.answer(
        "relation",
        &w.t("relation", "relação"),
        Value::Text("p_M = W_L P_L V_L V_E⁻¹ P_E⁻¹ W_E⁻¹ p_I (÷ w)".into()),
        "",
    );
    w.answer("matrix", "M", Value::matrix4(m), "");
    w.answer("p_image", "p_I", Value::Vector(pi.to_array().to_vec()), "");
    w.answer("p_map", "p_M", Value::Vector(pm.to_array().to_vec()), "");
    Ok(())
}
