//! `luz study advise SCENE`: the measured curves turned into a rule. For each object of a scene,
//! its size and distance ratio, and the cheapest method and precision whose measured error
//! stays under the tolerance there, with the measured cost — from the same tables as the
//! charts (the sphere, triangle and implicit families, run here).

use super::table::{Cell, Table, accuracy, label, timing};
use crate::report::{Lang, Texts};
use crate::trace::scene::{ObjectSpec, SceneSpec};

/// The advice for every object of `spec` at `tolerance` (relative to the object's size), with
/// the families timed over `reps` repetitions.
///
/// ```
/// use luz::trace::scene::SceneSpec;
/// let spec = SceneSpec::from_json(r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0],
///   "up": [0,1,0], "vfov": 45, "width": 8, "height": 8 },
///   "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
///   "objects": [ { "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" } ] }"#)?;
/// let t = luz::study::advise::advise(&spec, 1e-6, 1);
/// assert_eq!(t.rows.len(), 1);
/// # Ok::<(), luz::Error>(())
/// ```
#[must_use]
pub fn advise(spec: &SceneSpec, tolerance: f64, reps: usize) -> Table {
    let mut t = Table::new(
        "advise",
        [
            "the cheapest method and precision within the tolerance, object by object",
            "o método e a precisão mais baratos dentro da tolerância, objeto por objeto",
        ],
        vec![
            accuracy("object"),
            label("kind"),
            accuracy("size"),
            accuracy("distance_ratio"),
            label("method"),
            accuracy("measured_error"),
            timing("ns_per_test"),
            label("why"),
        ],
    );
    let spheres = super::sphere::study(reps);
    let triangles = super::triangle::study(reps);
    let implicit = super::implicit::study(reps);
    let eye = spec.camera.position;
    let centres: Vec<glam::DVec3> = spec
        .objects
        .iter()
        .map(|o| match o {
            ObjectSpec::Sphere { center, .. }
            | ObjectSpec::Torus { center, .. }
            | ObjectSpec::Quadric { center, .. } => *center,
            ObjectSpec::Triangle { a, .. } => *a,
            ObjectSpec::Plane { point, .. } => *point,
            ObjectSpec::Mesh { translate, .. } => *translate,
        })
        .chain([eye])
        .collect();
    for (k, o) in spec.objects.iter().enumerate() {
        let row = match o {
            ObjectSpec::Sphere {
                center,
                radius,
                material,
            } => {
                let far = centres
                    .iter()
                    .map(|c| (*c - *center).length())
                    .fold(0.0, f64::max);
                let ratio = far / radius;
                // Rays start inside a transparent sphere: the chapter's reading (the near root,
                // for an eye outside) is wrong there (the intersection study's case "inside").
                let inside = spec
                    .materials
                    .get(material)
                    .is_some_and(|m| m.transparency > 0.0);
                sphere_advice(&spheres, ratio, tolerance, inside).map_or_else(
                    || {
                        row(k, "sphere", *radius, ratio, "none measured", f64::NAN, f64::NAN,
                            "beyond the sweep (D/r > 10⁸) or no method within the tolerance")
                    },
                    |(name, err, ns)| {
                        row(k, "sphere", *radius, ratio, &name, err, ns,
                            "cheapest method whose error and rim misses are within the tolerance at the next measured D/r")
                    },
                )
            }
            ObjectSpec::Triangle { a, b, c, .. } => {
                let size = (*b - *a).length().max((*c - *a).length());
                let ns = triangles.numbers("ns_test");
                let wt = triangles
                    .rows
                    .iter()
                    .position(|r| r[0] == Cell::Text("watertight".into()))
                    .map_or(f64::NAN, |i| ns[i]);
                row(
                    k,
                    "triangle",
                    size,
                    f64::NAN,
                    "watertight",
                    0.0,
                    wt,
                    "no cracks at shared edges and vertices; Möller–Trumbore lets up to 7 % through",
                )
            }
            ObjectSpec::Mesh { .. } => row(
                k,
                "mesh",
                f64::NAN,
                f64::NAN,
                "watertight",
                0.0,
                f64::NAN,
                "its triangles, through the BVH; no cracks at shared edges",
            ),
            ObjectSpec::Plane { .. } => row(
                k,
                "plane",
                f64::NAN,
                f64::NAN,
                "plane",
                0.0,
                f64::NAN,
                "one division: t = n·(P₀ − Pₛ)/(n·d), exact to rounding",
            ),
            ObjectSpec::Quadric { q, .. } => row(
                k,
                "quadric",
                f64::NAN,
                f64::NAN,
                if q.is_some() {
                    "stable roots, in the quadric's own frame where it is rotated"
                } else {
                    "stable roots"
                },
                f64::NAN,
                f64::NAN,
                "in the world frame t is lost within 10⁻⁶ rad of an asymptotic direction (luz study quadric)",
            ),
            ObjectSpec::Torus { major, minor, .. } => {
                let err = implicit.numbers("max_abs_error_t");
                let ns = implicit.numbers("ns_per_test");
                let tol = tolerance * minor;
                let best = (0..err.len())
                    .filter(|&i| err[i] <= tol)
                    .min_by(|a, b| ns[*a].total_cmp(&ns[*b]));
                match best {
                    Some(i) => {
                        let name = format!(
                            "{} at tolerance {:e}",
                            implicit.series_name(&implicit.rows[i], &["method"]),
                            implicit.numbers("tolerance")[i]
                        );
                        row(
                            k,
                            "torus",
                            *minor,
                            major / minor,
                            &name,
                            err[i],
                            ns[i],
                            "cheapest root finder within the tolerance on the unit test surface, scaled by the minor radius",
                        )
                    }
                    None => row(
                        k,
                        "torus",
                        *minor,
                        major / minor,
                        "none measured",
                        f64::NAN,
                        f64::NAN,
                        "no measured setting is within the tolerance",
                    ),
                }
            }
        };
        t.push(row);
    }
    t.findings = vec![
        Texts::by(|l| match l {
            Lang::En => format!(
                "tolerance {} of each object's size, at the next larger measured distance ratio; the chapter's sphere formula is advised only for opaque spheres (rays never start inside them) seen along unit directions",
                l.num_to(tolerance, 3)
            ),
            Lang::Pt => format!(
                "tolerância de {} do tamanho de cada objeto, na razão de distância medida logo acima; a fórmula da esfera do capítulo só é indicada para esferas opacas (os raios nunca partem de dentro delas) vistas em direções unitárias",
                l.num_to(tolerance, 3)
            ),
        }),
        Texts {
            en: "the tracer keeps robust f64 spheres, watertight triangles and sphere tracing at 10⁻⁹ for tori everywhere: where this table names the chapter's formula it saves about 2 ns per test, not worth a second code path that is wrong from inside".into(),
            pt: "o traçador mantém esferas robustas em f64, triângulos estanques e sphere tracing a 10⁻⁹ para os toros em toda parte: onde esta tabela indica a fórmula do capítulo ela poupa cerca de 2 ns por teste, o que não vale um segundo caminho de código errado por dentro".into(),
        },
    ];
    t
}

#[allow(clippy::too_many_arguments)]
fn row(
    k: usize,
    kind: &str,
    size: f64,
    ratio: f64,
    method: &str,
    err: f64,
    ns: f64,
    why: &str,
) -> Vec<Cell> {
    vec![
        k.into(),
        kind.into(),
        size.into(),
        ratio.into(),
        method.into(),
        err.into(),
        ns.into(),
        why.into(),
    ]
}

/// The cheapest sphere method whose error (and rim misses against the f64 ray) stays within
/// `tolerance` at the smallest measured D/r at least `ratio`; not the chapter's when rays start
/// inside the sphere.
fn sphere_advice(
    t: &Table,
    ratio: f64,
    tolerance: f64,
    inside: bool,
) -> Option<(String, f64, f64)> {
    let chapter = t.column("method")?;
    let at = super::sphere::RATIOS
        .iter()
        .copied()
        .find(|r| *r >= ratio)?;
    let (r, e, rim, ns) = (
        t.numbers("distance_ratio"),
        t.numbers("max_error_over_r"),
        t.numbers("rim_misclassified_vs_f64_ray"),
        t.numbers("ns_t_only"),
    );
    (0..t.rows.len())
        .filter(|&i| r[i] == at && e[i] <= tolerance && rim[i] == 0.0 && ns[i].is_finite())
        .filter(|&i| !(inside && t.rows[i][chapter] == Cell::Text("chapter".into())))
        .min_by(|a, b| ns[*a].total_cmp(&ns[*b]))
        .map(|i| {
            (
                t.series_name(&t.rows[i], &["method", "precision"]),
                e[i],
                ns[i],
            )
        })
}
