//! `luz trace --explain X,Y`: one pixel's ray tree as the steps of a [`Solution`], in the
//! user's language. The tracer reports [`Event`]s to a [`Recorder`]; this one writes each as
//! a step, indented by its depth. The tracer itself formats nothing.

use super::{Event, RayCounts, Recorder};
use crate::error::Result;
use crate::figure::{Branch, Outline, RayTreePlan, Segment, ray_tree_svg};
use crate::intersect::surface::Surface;
use crate::report::{Lang, Solution, Step, Value, Work, formula};
use crate::trace::scene::Scene;
use glam::DVec3;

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

/// The recorder that keeps the ray tree's geometry for [`Scene::explain_svg`].
struct Tree {
    lang: Lang,
    /// The origin of the ray traced at each depth.
    origins: Vec<DVec3>,
    /// The direction, kind and weight of the ray traced at each depth (the primary at 0).
    rays: Vec<(DVec3, Branch, f64)>,
    /// The hit point at each depth.
    points: Vec<DVec3>,
    /// Labels at points: the Fresnel angle and reflectance at each transparent hit.
    labels: Vec<(DVec3, String)>,
    /// The length drawn for rays that leave the scene and for shadow rays.
    reach: f64,
    segments: Vec<Segment>,
}

impl Tree {
    fn set<T: Clone>(v: &mut Vec<T>, depth: usize, x: T, fill: T) {
        if v.len() <= depth {
            v.resize(depth + 1, fill);
        }
        v[depth] = x;
    }
}

impl Recorder for Tree {
    fn record(&mut self, depth: usize, event: Event<'_>) {
        let lang = self.lang;
        let origin = self.origins.get(depth).copied().unwrap_or(DVec3::ZERO);
        let (dir, branch, weight) =
            self.rays
                .get(depth)
                .copied()
                .unwrap_or((DVec3::Z, Branch::Primary, 1.0));
        let weight_text = |w: f64| {
            if depth == 0 {
                String::new()
            } else {
                format!(", k = {}", lang.num_to(w, 3))
            }
        };
        match event {
            Event::Hit { t, point, .. } => {
                self.segments.push(Segment {
                    from: origin,
                    to: point,
                    branch,
                    label: format!("t = {}{}", lang.num_to(t, 3), weight_text(weight)),
                    escapes: false,
                });
                Tree::set(&mut self.points, depth, point, DVec3::ZERO);
            }
            Event::Background { .. } => self.segments.push(Segment {
                from: origin,
                to: origin + dir.normalize_or_zero() * self.reach,
                branch: if depth == 0 { Branch::Primary } else { branch },
                label: format!(
                    "{}{}",
                    lang.pick("background", "fundo"),
                    weight_text(weight)
                ),
                escapes: true,
            }),
            Event::Lit {
                to_light, n_dot_l, ..
            } => {
                let from = self.points.get(depth - 1).copied().unwrap_or(origin);
                // The angle to the light, at the first hit only (deeper ones would crowd).
                let label = if depth == 1 {
                    format!(
                        "θ = {}°",
                        lang.num_to(n_dot_l.clamp(-1.0, 1.0).acos().to_degrees(), 3)
                    )
                } else {
                    String::new()
                };
                self.segments.push(Segment {
                    from,
                    to: from + to_light * self.reach * 0.4,
                    branch: Branch::Lit,
                    label,
                    escapes: false,
                });
            }
            Event::Shadowed { to_light } => {
                let from = self.points.get(depth - 1).copied().unwrap_or(origin);
                self.segments.push(Segment {
                    from,
                    to: from + to_light * self.reach * 0.4,
                    branch: Branch::Shadowed,
                    label: String::new(),
                    escapes: false,
                });
            }
            Event::Reflected { weight, direction } | Event::Refracted { weight, direction } => {
                let kind = if matches!(event, Event::Reflected { .. }) {
                    Branch::Reflected
                } else {
                    Branch::Refracted
                };
                let from = self.points.get(depth - 1).copied().unwrap_or(origin);
                Tree::set(&mut self.origins, depth, from, DVec3::ZERO);
                Tree::set(
                    &mut self.rays,
                    depth,
                    (direction, kind, weight),
                    (DVec3::Z, Branch::Primary, 1.0),
                );
            }
            Event::Weights {
                cos_i, reflectance, ..
            } => {
                // Labelled at the hit: the angle of incidence and Fresnel's R there.
                let theta = cos_i.clamp(-1.0, 1.0).acos().to_degrees();
                let at = self.points.get(depth - 1).copied().unwrap_or(origin);
                self.labels.push((
                    at,
                    format!(
                        "θᵢ = {}°, R = {}",
                        lang.num_to(theta, 3),
                        lang.num_to(reflectance, 3)
                    ),
                ));
            }
            Event::Returned { .. } => {}
        }
    }
}

impl Scene {
    /// Pixel (x, y)'s ray tree ([`Scene::explain`]) drawn as SVG over a plan of the scene seen
    /// from above the camera: every segment with its t and weight, the shadow rays with their
    /// angle of incidence (yellow-grey lit, red blocked), the objects' outlines and the point
    /// lights. Errors: a pixel outside the image.
    ///
    /// ```
    /// use luz::trace::scene::SceneSpec;
    /// use luz::report::Lang;
    /// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
    ///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
    ///   "materials": { "m": { "color": 1.0, "kd": 1.0, "mirror": 0.5 } },
    ///   "lights": [ { "type": "point", "position": [2,2,2], "intensity": 1 } ],
    ///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
    /// let svg = spec.build()?.explain_svg(4, 4, None, Lang::En)?;
    /// assert!(svg.contains("t = 4") && svg.contains("<circle"));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn explain_svg(
        &self,
        x: usize,
        y: usize,
        max_depth: Option<usize>,
        lang: Lang,
    ) -> Result<String> {
        // The same checks and the same ray as the explanation.
        let explained = self.explain(x, y, max_depth, lang)?;
        let ray = self.camera.ray(x as f64 + 0.5, y as f64 + 0.5);
        let (right, _, forward) = self.camera.frame();
        let mut outlines = Vec::new();
        let mut extent: f64 = 1.0;
        for o in self.objects.iter().take(5000) {
            use crate::intersect::surface::Surface as S;
            let outline = match &o.surface {
                S::Sphere(s) => Outline::Circle(s.center(), s.radius()),
                S::Torus(c, big, small) => Outline::Circle(*c, big + small),
                S::Triangle(v) | S::SmoothTriangle(v, _) => Outline::Polygon(v.to_vec()),
                S::Plane {
                    bounds: Some((lo, hi)),
                    ..
                }
                | S::Quadric(_, Some((lo, hi))) => {
                    // The box's shadow on the plan: its corners projected, as a hull of four.
                    let c = [
                        DVec3::new(lo.x, lo.y, lo.z),
                        DVec3::new(hi.x, lo.y, lo.z),
                        DVec3::new(hi.x, lo.y, hi.z),
                        DVec3::new(lo.x, lo.y, hi.z),
                    ];
                    Outline::Polygon(c.to_vec())
                }
                _ => continue,
            };
            if let Some(b) = o.surface.bounds() {
                extent = extent.max((b.hi - self.camera.position).length().min(1e4));
            }
            outlines.push(outline);
        }
        let mut lights = Vec::new();
        for l in &self.lights {
            lights.extend(l.sources().iter().filter_map(|s| s.position()));
        }
        let mut tree = Tree {
            lang,
            origins: vec![ray.origin],
            rays: vec![(ray.direction, Branch::Primary, 1.0)],
            points: Vec::new(),
            labels: Vec::new(),
            reach: 0.3 * extent,
            segments: Vec::new(),
        };
        let mut counts = RayCounts::default();
        self.trace(
            &ray,
            0,
            max_depth.unwrap_or(self.max_depth),
            &mut counts,
            &mut tree,
        );
        // Framed on the tree: the primary ray is drawn from a little before its hit, and the
        // rays that leave, the shadow rays and the lights within a few tree sizes of it.
        let first = tree.segments.first().map(|s| s.to).unwrap_or(ray.origin);
        let size = tree
            .segments
            .iter()
            .skip(1)
            .filter(|s| !s.escapes && !matches!(s.branch, Branch::Lit | Branch::Shadowed))
            .map(|s| (s.to - first).length())
            .fold(0.0, f64::max)
            .max(0.05 * (first - ray.origin).length())
            .max(1e-6);
        let reach = 0.8 * size;
        for (k, s) in tree.segments.iter_mut().enumerate() {
            let d = s.to - s.from;
            if k == 0 {
                s.from = s.to - d.normalize_or_zero() * reach.min(d.length());
            } else if s.escapes || matches!(s.branch, Branch::Lit | Branch::Shadowed) {
                s.to = s.from + d.normalize_or_zero() * reach * if s.escapes { 0.6 } else { 0.3 };
            }
        }
        lights.retain(|l| (*l - first).length() < 2.5 * size);
        let plan = RayTreePlan {
            eye: first,
            right,
            forward,
            outlines,
            lights,
            segments: tree.segments,
            labels: tree.labels,
            caption: format!(
                "{}\n{} {}",
                explained.title,
                lang.pick(
                    "seen from above the camera; rays cast:",
                    "visto de cima da câmera; raios lançados:"
                ),
                counts.total() + 1
            ),
        };
        Ok(ray_tree_svg(&plan))
    }
}
