//! Exercises 6.1–6.9 and 6.16: photometry, Snell's law and Fresnel (§6.1, §6.4).

use super::exercise::{Inputs, Kind, Spec, spec};
use super::steps::{self, Angles, Medium};
use crate::error::Result;
use crate::optics::{self, Refraction};
use crate::photometry;
use crate::report::{Step, Value, Work};
use std::f64::consts::{FRAC_PI_2, PI};

/// The names of Exercise 6.7's two absorptions.
fn absorption_labels(w: &Work) -> (String, String) {
    (w.t("A_polished", "A_polida"), w.t("A_rough", "A_rugosa"))
}

pub(crate) const SPECS_6_1: &[Spec] = &[spec("I", Kind::Number)];

pub(crate) fn ex_6_1(i: &Inputs, w: &mut Work) -> Result<()> {
    let intensity = i.num("I");
    w.assume(w.t(
        "\"totalling I = 100 candelas\" is read as an intensity of 100 cd in every direction (an intensity is per solid angle; it does not total). Change it with --set I=…",
        "\"totalizando I = 100 candelas\" é lido como intensidade de 100 cd em cada direção (intensidade é por ângulo sólido; não se totaliza). Mude com --set I=…",
    ));
    w.push(
        Step::new(w.t(
            "An isotropic source sends its flux through the whole sphere of directions.",
            "Uma fonte isotrópica envia seu fluxo por toda a esfera de direções.",
        ))
        .math("ω = 4π", r"\omega = 4\pi")
        .with(format!("4 · {}", w.num(PI)))
        .value(Value::Number(photometry::SPHERE_SOLID_ANGLE), "sr"),
    );
    let phi = steps::isotropic_flux(w, intensity)?;
    w.answer("flux", "Φ", Value::Number(phi), "lm");
    Ok(())
}

pub(crate) const SPECS_6_2: &[Spec] = &[spec("Phi", Kind::Number)];

pub(crate) fn ex_6_2(i: &Inputs, w: &mut Work) -> Result<()> {
    let phi = i.num("Phi");
    let intensity = photometry::isotropic_intensity(phi)?;
    w.push(Step::new(w.t("The flux leaves evenly through the whole sphere, ω = 4π sr, so the intensity is the flux over 4π.", "O fluxo sai igualmente por toda a esfera, ω = 4π sr, logo a intensidade é o fluxo sobre 4π."))
.math("I = Φ / ω = Φ / (4π)", r"I = \frac{\Phi}{\omega} = \frac{\Phi}{4\pi}")
.with(format!("{} / (4π)", w.num(phi)))
.value(Value::Number(intensity), "cd"));
    w.note(w.t(
        "628 lm is 200π lm to three digits, so the intended answer is 50 cd; 49.97 cd is the exact quotient.",
        "628 lm é 200π lm com três dígitos, logo a resposta pretendida é 50 cd; 49,97 cd é o quociente exato.",
    ));
    w.answer("intensity", "I", Value::Number(intensity), "cd");
    Ok(())
}

pub(crate) const SPECS_6_3: &[Spec] = &[spec("theta", Kind::Angle)];

pub(crate) fn ex_6_3(i: &Inputs, w: &mut Work) -> Result<()> {
    let theta = i.angle("theta");
    w.push(Step::new(w.t("The solid angle of a cone of half-angle θ is the area it cuts on the unit sphere.", "O ângulo sólido de um cone de semiângulo θ é a área que ele recorta na esfera unitária."))
.math("ω = ∫₀^{2π} ∫₀^θ sin t dt dφ = 2π(1 − cos θ)", r"\omega = \int_0^{2\pi}\!\!\int_0^{\theta}\sin t\,dt\,d\varphi = 2\pi(1-\cos\theta)")
.with(format!("2π(1 − cos {}°)", w.num(theta.to_degrees())))
.value(Value::Number(photometry::cone_solid_angle(theta)?), "sr"));
    let omega = photometry::cone_solid_angle(theta)?;
    w.note(w.t(
        "A hemisphere is the cone of half-angle 90°: ω = 2π sr, half of the sphere's 4π sr.",
        "Uma semiesfera é o cone de semiângulo 90°: ω = 2π sr, metade dos 4π sr da esfera.",
    ));
    w.answer("solid_angle", "ω", Value::Number(omega), "sr");
    Ok(())
}

pub(crate) const SPECS_6_4: &[Spec] = &[spec("n", Kind::Number), spec("c", Kind::Number)];

pub(crate) fn ex_6_4(i: &Inputs, w: &mut Work) -> Result<()> {
    let (n, c) = (i.num("n"), i.num("c"));
    let v = photometry::speed_in_medium(n, c)?;
    w.push(Step::new(w.t("The absolute refractive index is the speed of light in vacuum over its speed in the medium, n = c/v.", "O índice de refração absoluto é a velocidade da luz no vácuo sobre a velocidade no meio, n = c/v."))
.math("v = c / n", r"v = \frac{c}{n}")
.with(format!("{} / {}", w.num(c), w.num(n)))
.value(Value::Number(v), "m/s"));
    let exact = photometry::speed_in_medium(n, photometry::SPEED_OF_LIGHT)?;
    w.push(
        Step::new(w.t(
            "With the exact c = 299 792 458 m/s instead of the chapter's 3.0 × 10⁸ m/s:",
            "Com o c exato = 299 792 458 m/s em vez dos 3,0 × 10⁸ m/s do capítulo:",
        ))
        .math("v = 299 792 458 / n", r"v = \frac{299\,792\,458}{n}")
        .with(format!("299792458 / {}", w.num(n)))
        .value(Value::Number(exact), "m/s"),
    );
    w.answer("speed", "v", Value::Number(v), "m/s");
    Ok(())
}

pub(crate) const SPECS_6_5: &[Spec] = &[
    spec("theta", Kind::Angle),
    spec("n_glass", Kind::Number),
    spec("n_air", Kind::Number),
    spec("n_medium", Kind::Number),
    spec("exit", Kind::Choice(&["bottom", "side"])),
];

/// The emergence of the ray through a cube surrounded by index `n_out`, as steps; the answer.
fn cube_emergence(w: &mut Work, theta: f64, n_glass: f64, n_out: f64, exit: &str) -> Result<Value> {
    let out = Medium {
        name: "n_out",
        tex: "n_{out}",
        n: n_out,
    };
    let glass = Medium {
        name: "n_glass",
        tex: "n_{glass}",
        n: n_glass,
    };
    let text = format!(
        "{} n = {}:",
        w.t(
            "Snell at the top face, from the surrounding medium",
            "Snell na face superior, a partir do meio envolvente"
        ),
        w.num(n_out)
    );
    // Total internal reflection here only when the surrounding medium is denser than the glass.
    let tir = w.t(
        "total internal reflection at the top face (the ray does not enter)",
        "reflexão total interna na face superior (o raio não entra)",
    );
    let Refraction::Transmitted(inside) = steps::snell(
        w,
        text,
        theta,
        [out, glass],
        Angles {
            incident: ("θ", r"\theta"),
            refracted: ("θₜ", r"\theta_t"),
        },
        &tir,
    )?
    else {
        return Ok(Value::Text(tir));
    };
    let at_exit = if exit == "bottom" {
        inside
    } else {
        FRAC_PI_2 - inside
    };
    let (text, formula, latex) = if exit == "bottom" {
        (
            w.t(
                "The bottom face is parallel to the top: the ray meets it at the same angle.",
                "A face inferior é paralela à superior: o raio a encontra com o mesmo ângulo.",
            ),
            "θ_exit = θₜ",
            r"\theta_{exit} = \theta_t",
        )
    } else {
        (
            w.t(
                "A side face is perpendicular to the top: the ray meets it at the complement.",
                "Uma face lateral é perpendicular à superior: o raio a encontra com o complemento.",
            ),
            "θ_exit = 90° − θₜ",
            r"\theta_{exit} = 90^\circ - \theta_t",
        )
    };
    w.push(
        Step::new(text)
            .math(formula, latex)
            .value(Value::Number(at_exit.to_degrees()), "°"),
    );
    let critical = w.t(
        "The critical angle for leaving the glass:",
        "O ângulo crítico para sair do vidro:",
    );
    steps::critical_angle(w, critical, glass, out)?;
    let text = w.t(
        "Snell at the exit face, from the glass out:",
        "Snell na face de saída, do vidro para fora:",
    );
    let tir = w.t(
        "total internal reflection (no emergence)",
        "reflexão total interna (não emerge)",
    );
    Ok(
        match steps::snell(
            w,
            text,
            at_exit,
            [glass, out],
            Angles {
                incident: ("θ_exit", r"\theta_{exit}"),
                refracted: ("θ_e", r"\theta_e"),
            },
            &tir,
        )? {
            Refraction::Transmitted(e) => Value::Number(e.to_degrees()),
            Refraction::TotalInternalReflection => Value::Text(tir),
        },
    )
}

pub(crate) fn ex_6_5(i: &Inputs, w: &mut Work) -> Result<()> {
    let (theta, n_glass) = (i.angle("theta"), i.num("n_glass"));
    let exit = i.text("exit");
    if i.assumed("exit") {
        w.assume(w.t(
            "the statement does not say through which face the ray leaves; it is taken to leave by the bottom face, parallel to the top (--set exit=side for a side face).",
            "o enunciado não diz por qual face o raio sai; toma-se a face inferior, paralela à superior (--set exit=side para uma face lateral).",
        ));
    }
    let air = cube_emergence(w, theta, n_glass, i.num("n_air"), &exit)?;
    let medium = cube_emergence(w, theta, n_glass, i.num("n_medium"), &exit)?;
    if exit == "bottom" {
        w.note(w.t(
            "Through parallel faces the ray leaves at the angle it entered, whatever the glass: n_out sin θ = n_glass sin θₜ = n_out sin θ_e.",
            "Por faces paralelas o raio sai com o ângulo com que entrou, qualquer que seja o vidro: n_out sin θ = n_glass sin θₜ = n_out sin θ_e.",
        ));
    }
    w.answer(
        "emergence_air",
        &format!("θ_e (n = {})", w.num(i.num("n_air"))),
        air,
        "°",
    );
    w.answer(
        "emergence_medium",
        &format!("θ_e (n = {})", w.num(i.num("n_medium"))),
        medium,
        "°",
    );
    Ok(())
}

pub(crate) const SPECS_6_6: &[Spec] = &[
    spec("sin_theta_i", Kind::Number),
    spec("theta_t", Kind::Angle),
];

pub(crate) fn ex_6_6(i: &Inputs, w: &mut Work) -> Result<()> {
    let s = i.num("sin_theta_i");
    let tt = i.angle("theta_t");
    if !(0.0..=1.0).contains(&s) {
        return Err(crate::Error::Domain {
            name: "sin_theta_i",
            value: s,
            expected: "a sine in [0, 1]",
        });
    }
    let theta_i = s.asin();
    w.push(
        Step::new(w.t(
            "Snell's law, n₁ sin θᵢ = n₂ sin θₜ, solved for the ratio of the indices:",
            "A lei de Snell, n₁ sin θᵢ = n₂ sin θₜ, resolvida para a razão dos índices:",
        ))
        .math(
            "n₂₁ = n₂ / n₁ = sin θᵢ / sin θₜ",
            r"n_{21} = \frac{n_2}{n_1} = \frac{\sin\theta_i}{\sin\theta_t}",
        )
        .with(format!(
            "{} / sin {}° = {} / {}",
            w.num(s),
            w.num(tt.to_degrees()),
            w.num(s),
            w.num(tt.sin())
        ))
        .value(Value::Number(optics::relative_index(theta_i, tt)?), ""),
    );
    let n21 = optics::relative_index(theta_i, tt)?;
    w.answer("relative_index", "n₂₁", Value::Number(n21), "");
    Ok(())
}

pub(crate) const SPECS_6_7: &[Spec] = &[spec("n", Kind::Number)];

pub(crate) fn ex_6_7(i: &Inputs, w: &mut Work) -> Result<()> {
    let n = i.num("n");
    w.note(w.t(
        "Light that reaches an opaque surface is either reflected or absorbed: absorption = 1 − reflectance.",
        "A luz que atinge uma superfície opaca é refletida ou absorvida: absorção = 1 − refletância.",
    ));
    if i.assumed("n") {
        w.assume(w.t(
            "for the numbers, both surfaces are an opaque dielectric of index n = 1.5 (--set n=…); the unpolished one is modelled as a field of 90° V-grooves, lit along the mean normal, where each ray reflects twice, at 45°, before it leaves.",
            "para os números, as duas superfícies são um dielétrico opaco de índice n = 1,5 (--set n=…); a não polida é modelada como um campo de sulcos em V de 90°, iluminado ao longo da normal média, onde cada raio reflete duas vezes, a 45°, antes de sair.",
        ));
    }
    let r0 = optics::fresnel_reflectance(1.0, n, 1.0)?;
    w.push(
        Step::new(w.t(
            "The polished surface reflects once, at normal incidence (Fresnel):",
            "A superfície polida reflete uma vez, em incidência normal (Fresnel):",
        ))
        .math(
            "R = ((n − 1)/(n + 1))²",
            r"R = \left(\frac{n-1}{n+1}\right)^2",
        )
        .with(format!("(({} − 1)/({} + 1))²", w.num(n), w.num(n)))
        .value(Value::Number(r0), ""),
    );
    let r45 = optics::fresnel_reflectance(1.0, n, (PI / 4.0).cos())?;
    let rough = r45 * r45;
    w.push(Step::new(w.t("In a 90° groove the ray meets one wall at 45°, then the other at 45°, and leaves; each bounce keeps only the fraction R(45°) (Fresnel, unpolarised).", "Num sulco de 90° o raio encontra uma parede a 45°, depois a outra a 45°, e sai; cada reflexão guarda só a fração R(45°) (Fresnel, não polarizada)."))
.math(
            w.lang.pick("R_rough = R(45°)²", "R_rugosa = R(45°)²"),
            w.lang.pick(r"R_{rough} = R(45^\circ)^2", r"R_{rugosa} = R(45^\circ)^2"),
        )
.with(format!("{}²", w.num(r45)))
.value(Value::Number(rough), ""));
    w.push(
        Step::new(w.t(
            "Absorption of each surface, 1 − R:",
            "Absorção de cada superfície, 1 − R:",
        ))
        .math(
            w.lang.pick(
                "A_polished = 1 − R, A_rough = 1 − R_rough",
                "A_polida = 1 − R; A_rugosa = 1 − R_rugosa",
            ),
            w.lang.pick(
                r"A_{polished} = 1 - R,\quad A_{rough} = 1 - R_{rough}",
                r"A_{polida} = 1 - R,\quad A_{rugosa} = 1 - R_{rugosa}",
            ),
        )
        .with(format!("1 − {}; 1 − {}", w.num(r0), w.num(rough)))
        .value(
            Value::points([
                (absorption_labels(w).0, vec![1.0 - r0]),
                (absorption_labels(w).1, vec![1.0 - rough]),
            ]),
            "",
        ),
    );
    w.note(w.t(
        "Kirchhoff's law (Observation 6.4): in thermal equilibrium a surface emits, at each wavelength and direction, as much as it absorbs (emissivity = absorptivity). So the one that absorbs more also emits more.",
        "Lei de Kirchhoff (Observação 6.4): em equilíbrio térmico uma superfície emite, em cada comprimento de onda e direção, tanto quanto absorve (emissividade = absortividade). Logo a que absorve mais também emite mais.",
    ));
    let rougher = w.t(
        "the less polished (rougher) surface",
        "a superfície menos polida (mais rugosa)",
    );
    w.answer(
        "larger_absorption",
        &w.t("larger absorption", "maior absorção"),
        Value::Text(rougher.clone()),
        "",
    );
    w.answer(
        "emits_more",
        &w.t("emits more", "emite mais"),
        Value::Text(rougher),
        "",
    );
    let (polished, rough_label) = absorption_labels(w);
    w.answer(
        "absorptance_polished",
        &polished,
        Value::Number(1.0 - r0),
        "",
    );
    w.answer(
        "absorptance_rough",
        &rough_label,
        Value::Number(1.0 - rough),
        "",
    );
    Ok(())
}

pub(crate) const SPECS_6_8: &[Spec] = &[
    spec("I1", Kind::Number),
    spec("I2", Kind::Number),
    spec("D", Kind::Number),
];

pub(crate) fn ex_6_8(i: &Inputs, w: &mut Work) -> Result<()> {
    let (i1, i2, d) = (i.num("I1"), i.num("I2"), i.num("D"));
    w.note(w.t(
        "Each source lights the face of the screen turned to it, at normal incidence (cos θ = 1); Lambert's law gives E = I/x².",
        "Cada fonte ilumina a face do anteparo voltada para ela, em incidência normal (cos θ = 1); a lei de Lambert dá E = I/x².",
    ));
    let x = photometry::equal_illuminance_position(i1, i2, d)?;
    w.push(
        Step::new(w.t(
            "Equal illuminance, I₁/x² = I₂/(D − x)², with 0 < x < D; taking square roots:",
            "Iluminâncias iguais, I₁/x² = I₂/(D − x)², com 0 < x < D; tirando raízes:",
        ))
        .math(
            "x = D √I₁ / (√I₁ + √I₂)",
            r"x = \frac{D\sqrt{I_1}}{\sqrt{I_1} + \sqrt{I_2}}",
        )
        .with(format!(
            "{} · √{} / (√{} + √{})",
            w.num(d),
            w.num(i1),
            w.num(i1),
            w.num(i2)
        ))
        .value(Value::Number(x), "m"),
    );
    let e1 = photometry::lambert_illuminance(i1, 0.0, x)?;
    let e2 = photometry::lambert_illuminance(i2, 0.0, d - x)?;
    w.push(
        Step::new(w.t(
            "Check: the illuminance of each face.",
            "Verificação: a iluminância de cada face.",
        ))
        .math(
            "E₁ = I₁/x², E₂ = I₂/(D − x)²",
            r"E_1 = \frac{I_1}{x^2},\quad E_2 = \frac{I_2}{(D-x)^2}",
        )
        .with(format!(
            "{}/{}² ; {}/{}²",
            w.num(i1),
            w.num(x),
            w.num(i2),
            w.num(d - x)
        ))
        .value(Value::points([("E₁", vec![e1]), ("E₂", vec![e2])]), "lux"),
    );
    w.note(w.t(
        "The other root of the quadratic, x = D√I₁/(√I₁ − √I₂), lies outside the segment: there both sources light the same face, so it does not answer the question.",
        "A outra raiz da quadrática, x = D√I₁/(√I₁ − √I₂), fica fora do segmento: lá as duas fontes iluminam a mesma face, então não responde à pergunta.",
    ));
    w.answer(
        "distance_1",
        &w.t("distance from source 1", "distância à fonte 1"),
        Value::Number(x),
        "m",
    );
    w.answer(
        "distance_2",
        &w.t("distance from source 2", "distância à fonte 2"),
        Value::Number(d - x),
        "m",
    );
    Ok(())
}

pub(crate) const SPECS_6_9: &[Spec] = &[
    spec("I1", Kind::Number),
    spec("I2", Kind::Number),
    spec("h", Kind::Number),
    spec("E", Kind::Number),
    spec("offset", Kind::Number),
];

pub(crate) fn ex_6_9(i: &Inputs, w: &mut Work) -> Result<()> {
    let (i1, i2, h, e, offset) = (
        i.num("I1"),
        i.num("I2"),
        i.num("h"),
        i.num("E"),
        i.num("offset"),
    );
    if i.assumed("offset") {
        w.assume(w.t(
            "\"equidistant from both lamps\" places A anywhere on the perpendicular bisector of the lamps' feet; A is taken on the segment between them, midway (--set offset=… for a point off that line), which gives the largest separation.",
            "\"equidistante das duas lâmpadas\" põe A em qualquer ponto da mediatriz dos pés das lâmpadas; toma-se A no segmento entre eles, no meio (--set offset=… para um ponto fora dessa reta), o que dá a maior distância.",
        ));
    }
    w.note(w.t(
        "A is at the same distance r from both lamps, and both hang at the same height h, so both are seen from A at the same angle: cos θ = h/r.",
        "A está à mesma distância r das duas lâmpadas, ambas à mesma altura h, logo ambas são vistas de A sob o mesmo ângulo: cos θ = h/r.",
    ));
    let r = photometry::equidistant_source_distance(i1 + i2, h, e)?;
    w.push(Step::new(w.t("Lambert's law for both lamps: E = (I₁ + I₂) cos θ / r² = (I₁ + I₂) h / r³; solved for r:", "Lei de Lambert para as duas lâmpadas: E = (I₁ + I₂) cos θ / r² = (I₁ + I₂) h / r³; resolvida para r:"))
.math("r = ((I₁ + I₂) h / E)^(1/3)", r"r = \left(\frac{(I_1+I_2)\,h}{E}\right)^{1/3}")
.with(format!("(({} + {}) · {} / {})^(1/3)", w.num(i1), w.num(i2), w.num(h), w.num(e)))
.value(Value::Number(r), "m"));
    let theta = (h / r).acos();
    let check = photometry::lambert_illuminance(i1, theta, r)?
        + photometry::lambert_illuminance(i2, theta, r)?;
    w.push(
        Step::new(w.t(
            "Check with Lambert's law for each lamp:",
            "Verificação com a lei de Lambert para cada lâmpada:",
        ))
        .math(
            "E = I₁ cos θ / r² + I₂ cos θ / r²",
            r"E = \frac{I_1\cos\theta}{r^2} + \frac{I_2\cos\theta}{r^2}",
        )
        .with(format!(
            "({} + {}) · ({}/{}) / {}²",
            w.num(i1),
            w.num(i2),
            w.num(h),
            w.num(r),
            w.num(r)
        ))
        .value(Value::Number(check), "lux"),
    );
    let s = photometry::equidistant_sources_separation(r, h, offset)?;
    w.push(Step::new(w.t("Each lamp's foot is √(r² − h² − offset²) from the foot of the perpendicular through A; the lamps are twice that apart:", "O pé de cada lâmpada está a √(r² − h² − offset²) do pé da perpendicular por A; as lâmpadas distam o dobro disso:"))
.math("s = 2 √(r² − h² − offset²)", r"s = 2\sqrt{r^2 - h^2 - \mathrm{offset}^2}")
.with(format!("2 √({}² − {}² − {}²)", w.num(r), w.num(h), w.num(offset)))
.value(Value::Number(s), "m"));
    w.answer("radius", "r", Value::Number(r), "m");
    w.answer(
        "lamp_separation",
        &w.t("distance between the lamps", "distância entre as lâmpadas"),
        Value::Number(s),
        "m",
    );
    Ok(())
}

pub(crate) const SPECS_6_16: &[Spec] = &[
    spec("Phi", Kind::Number),
    spec("direction", Kind::Numbers(3)),
];

pub(crate) fn ex_6_16(i: &Inputs, w: &mut Work) -> Result<()> {
    let phi = i.num("Phi");
    let dir = i.vec3("direction");
    let unit = crate::error::unit("direction", dir)?;
    w.push(Step::new(w.t("The direction only needs to be normalised; an isotropic source has the same intensity in all of them.", "A direção só precisa ser normalizada; uma fonte isotrópica tem a mesma intensidade em todas."))
.math("d̂ = d / |d|", r"\hat d = \frac{d}{|d|}")
.with(format!("{} / {}", w.vector(&dir.to_array()), w.num(dir.length())))
.value(Value::Vector(unit.to_array().to_vec()), ""));
    let intensity = photometry::isotropic_intensity(phi)?;
    w.push(
        Step::new(w.t(
            "The flux leaves evenly through 4π sr:",
            "O fluxo sai igualmente por 4π sr:",
        ))
        .math("I = Φ / (4π)", r"I = \frac{\Phi}{4\pi}")
        .with(format!("{} / (4π)", w.num(phi)))
        .value(Value::Number(intensity), "cd"),
    );
    w.answer(
        "intensity",
        &format!("I {}", w.vector(&dir.to_array())),
        Value::Number(intensity),
        "cd",
    );
    Ok(())
}
