//! `luz trace --explain X,Y`: one pixel's ray tree as the steps of a [`Solution`], in the
//! user's language. The tracer reports [`Event`]s to a [`Recorder`]; this one writes each as
//! a step, indented by its depth. The tracer itself formats nothing.

use super::{Event, RayCounts, Recorder};
use crate::error::Result;
use crate::intersect::surface::Surface;
use crate::report::{Lang, Solution, Step, Value, Work, formula};
use crate::trace::scene::Scene;

/// What the explanation calls an object of this shape.
fn shape_name(surface: &Surface, lang: Lang) -> &'static str {
    match surface {
        Surface::Sphere(_) => lang.pick("sphere", "a esfera"),
        Surface::Plane { .. } => lang.pick("plane", "o plano"),
        Surface::Triangle(_) | Surface::SmoothTriangle(..) => lang.pick("triangle", "o triângulo"),
        Surface::Quadric(..) => lang.pick("quadric", "a quádrica"),
        Surface::Torus(..) => lang.pick("torus", "o toro"),
    }
}

fn rgb(c: [f64; 3]) -> Value {
    Value::Vector(c.to_vec())
}

/// The recorder that turns events into steps.
struct Explanation {
    work: Work,
}

impl Explanation {
    fn push(&mut self, depth: usize, step: Step) {
        let indent = "  ".repeat(depth);
        let mut step = step;
        step.text = format!("{indent}{}", step.text);
        self.work.push(step);
    }
}

impl Recorder for Explanation {
    fn record(&mut self, depth: usize, event: Event<'_>) {
        let w = &self.work;
        let lang = w.lang;
        let step = match event {
            Event::Background { colour } => {
                Step::new(w.t("no object: the background", "nenhum objeto: o fundo"))
                    .value(rgb(colour), "")
            }
            Event::Hit {
                object,
                surface,
                material,
                t,
                point,
                normal,
                front_face,
            } => Step::new(format!(
                "{} {} {object} ({material}) {} t = {}, P = {}, N = {}{}",
                lang.pick("hit", "atinge"),
                shape_name(surface, lang),
                lang.pick("at", "em"),
                w.num(t),
                w.vec3(point),
                w.vec3(normal),
                if front_face {
                    ""
                } else {
                    lang.pick(" (from inside)", " (por dentro)")
                }
            ))
            .math("P = O + t D", r"P = O + t\,D")
            .value(Value::Vector(point.to_array().to_vec()), ""),
            Event::Shadowed { to_light } => Step::new(format!(
                "{} {}: {}",
                lang.pick("light towards", "luz na direção"),
                w.vec3(to_light),
                lang.pick("in shadow", "em sombra")
            ))
            .math(
                lang.pick("shadow ray blocked", "raio de sombra bloqueado"),
                "",
            ),
            Event::Lit {
                to_light,
                intensity,
                n_dot_l,
                diffuse,
                specular,
                term,
            } => Step::new(format!(
                "{} {}: I f_at = {}, N·L = {}, {} {}, {} {}",
                lang.pick("light towards", "luz na direção"),
                w.vec3(to_light),
                w.num(intensity),
                w.num(n_dot_l),
                lang.pick("diffuse", "difusa"),
                w.num(diffuse),
                lang.pick("specular", "especular"),
                w.num(specular)
            ))
            .math(
                "(k_d (N·L) C + k_s f_s) I",
                r"(k_d (N\cdot L) C + k_s f_s) I",
            )
            .value(rgb(term), ""),
            Event::Weights {
                n1,
                n2,
                cos_i,
                reflectance,
                kr,
                kt,
            } => Step::new(format!(
                "{}: n₁ = {}, n₂ = {}, cos θᵢ = {}, {} R = {}",
                lang.pick("weights", "pesos"),
                w.num(n1),
                w.num(n2),
                w.num(cos_i),
                lang.pick("Fresnel", "Fresnel:"),
                w.num(reflectance)
            ))
            .math("k_r, k_t", "k_r, k_t")
            .value(Value::points([("k_r", vec![kr]), ("k_t", vec![kt])]), ""),
            Event::Reflected { weight, direction } => Step::new(format!(
                "{} {}",
                lang.pick("reflected ray, weight", "raio refletido, peso"),
                w.num(weight)
            ))
            .formula(formula::MIRROR_DIRECTION)
            .value(Value::Vector(direction.to_array().to_vec()), ""),
            Event::Refracted { weight, direction } => Step::new(format!(
                "{} {}",
                lang.pick("refracted ray, weight", "raio refratado, peso"),
                w.num(weight)
            ))
            .formula(formula::REFRACTED_DIRECTION)
            .value(Value::Vector(direction.to_array().to_vec()), ""),
            Event::Returned { colour } => Step::new(format!(
                "{} {depth}",
                lang.pick("colour returned at depth", "cor devolvida na profundidade")
            ))
            .value(rgb(colour), ""),
        };
        self.push(depth, step);
    }
}

impl Scene {
    /// The ray tree of pixel (x, y) — its centre ray — as the steps of a solution: every hit,
    /// its normal, each light's diffuse and specular terms or its shadow, the Fresnel weights,
    /// and the colour returned at each level. The last answer is the pixel's colour, equal to
    /// the rendered pixel with one sample per pixel. Errors: a pixel outside the image.
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// use luz::report::Lang;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
    /// let s = spec.build()?.explain(4, 4, None, Lang::En)?;
    /// assert!(s.steps.iter().any(|st| st.text.contains("hit sphere 0")));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn explain(
        &self,
        x: usize,
        y: usize,
        max_depth: Option<usize>,
        lang: Lang,
    ) -> Result<Solution> {
        if x >= self.camera.width || y >= self.camera.height {
            let (w, h) = (self.camera.width, self.camera.height);
            return Err(crate::Error::invalid(
                format!("--explain {x},{y}"),
                crate::report::Texts::by(|l| match l {
                    Lang::En => format!("is outside the {w} × {h} image"),
                    Lang::Pt => format!("está fora da imagem de {w} × {h}"),
                }),
            ));
        }
        let mut work = Work::new(lang);
        let ray = self.camera.ray(x as f64 + 0.5, y as f64 + 0.5);
        work.push(
            Step::new(work.t(
                "The primary ray through the pixel's centre:",
                "O raio primário pelo centro do pixel:",
            ))
            .math(
                lang.pick(
                    "D = normalise(forward + s_x right + s_y up)",
                    "D = normalizar(frente + s_x direita + s_y cima)",
                ),
                "",
            )
            .with(format!("O = {}", work.vec3(ray.origin)))
            .value(Value::Vector(ray.direction.to_array().to_vec()), ""),
        );
        let mut counts = RayCounts::default();
        let mut explanation = Explanation { work };
        let colour = self.trace(
            &ray,
            0,
            max_depth.unwrap_or(self.max_depth),
            &mut counts,
            &mut explanation,
        );
        let mut work = explanation.work;
        work.answer(
            "pixel_colour",
            &work.t("pixel colour (linear RGB)", "cor do pixel (RGB linear)"),
            rgb(colour),
            "",
        );
        work.answer(
            "rays",
            &work.t("rays cast", "raios lançados"),
            Value::Number(counts.total() as f64 + 1.0),
            "",
        );
        let title = format!(
            "{} ({x}, {y})",
            work.t("The ray tree of pixel", "A árvore de raios do pixel")
        );
        Ok(work.finish(&format!("pixel {x},{y}"), title.clone(), title))
    }
}
