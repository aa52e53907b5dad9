//! The tracer family: how deep the ray tree must go, and how many samples an area light needs,
//! for a given image error. The depth sweep renders the glass cube (128 × 128) at depths 0 to
//! 8 against depth 16; the sample sweep renders the room lit by a spot and a 1.5 × 1.5 area
//! light (96 × 72) with 1 to 256 shadow samples on the area light against 1024. The error is
//! the rms difference of the linear images (all pixels, all channels); the cost is seconds per
//! frame on the machine's cores.

use super::table::{Chart, Table, accuracy, label, timing};
use crate::image::Image;
use crate::report::{Lang, Texts};
use crate::trace::RenderOptions;
use crate::trace::scene::SceneSpec;

/// The depths of the sweep.
pub const DEPTHS: [usize; 9] = [0, 1, 2, 3, 4, 5, 6, 7, 8];
/// The area light's shadow samples of the sweep.
pub const SAMPLES: [usize; 5] = [1, 4, 16, 64, 256];
/// The object counts of the scale sweep (the flat list up to 10,000).
pub const COUNTS: [usize; 14] = [
    2, 4, 8, 16, 24, 32, 40, 48, 64, 128, 1024, 4096, 10_000, 100_000,
];

/// N random spheres on a sheet (x, y from −30 to 30, z from −1 to 1), of radius 36/√N so that
/// they cover about two thirds of it at every N: a ray stops on the sheet or passes a gap, so
/// it meets a bounded number of leaves and only the search through the hierarchy can grow. A
/// mirror-ish material, a distant light, seen from 105 away, 128 × 96 pixels, depth 2 (a
/// SplitMix64 stream: the same scene on every machine). In a cloud that rays cross, the cost
/// grows like ∛N instead, for any hierarchy: a ray pierces that many leaf boxes.
fn random_spheres(n: usize) -> SceneSpec {
    let mut rng = crate::rng::SplitMix64(n as u64);
    let side = 30.0;
    let radius = 36.0 / (n as f64).sqrt();
    let objects: Vec<serde_json::Value> = (0..n)
        .map(|_| {
            let mut c = |half: f64| half * (2.0 * rng.next_unit() - 1.0);
            let center = [c(side), c(side), c(1.0)];
            serde_json::json!({ "type": "sphere", "center": center, "radius": radius, "material": "m" })
        })
        .collect();
    let v = serde_json::json!({
        "camera": { "position": [0.0, 0.0, side * 3.5], "look_at": [0, 0, 0], "up": [0, 1, 0],
                    "vfov": 40, "width": 128, "height": 96 },
        "background": 0.1, "max_depth": 2,
        "materials": { "m": { "color": [0.8, 0.6, 0.4], "kd": 0.8, "ks": 0.2, "mirror": 0.2 } },
        "lights": [ { "type": "distant", "direction": [-1, -1, -1], "intensity": 1 } ],
        "objects": objects
    });
    SceneSpec::from_json(&v.to_string()).expect("a valid scene")
}

fn scene(json: &str, width: usize, height: usize, light_samples: Option<usize>) -> SceneSpec {
    let mut v: serde_json::Value = serde_json::from_str(json).expect("a shipped scene");
    v["camera"]["width"] = width.into();
    v["camera"]["height"] = height.into();
    if let (Some(n), Some(lights)) = (light_samples, v["lights"].as_array_mut()) {
        for l in lights.iter_mut().filter(|l| l.get("samples").is_some()) {
            l["samples"] = n.into();
        }
    }
    SceneSpec::from_json(&v.to_string()).expect("a shipped scene")
}

fn render(spec: &SceneSpec, depth: Option<usize>) -> Image {
    let s = spec.build().expect("a shipped scene");
    let opts = RenderOptions {
        samples: 1,
        max_depth: depth,
    };
    s.render(&opts, &|_| {}).expect("renders").0
}

fn rms(a: &Image, b: &Image) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for y in 0..a.height() {
        for x in 0..a.width() {
            let (p, q) = (a.pixel(x, y), b.pixel(x, y));
            for c in 0..3 {
                sum += (p[c] - q[c]).powi(2);
                n += 1;
            }
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Runs the study (`reps` timed frames per setting, at most 5).
///
/// ```no_run
/// let t = luz::study::tracer::study(1);
/// assert_eq!(t.rows.len(), 9 + 5);
/// ```
#[must_use]
pub fn study(reps: usize) -> Table {
    let mut t = Table::new(
        "tracer",
        [
            "the ray tree's depth and the area light's samples against image error and time",
            "a profundidade da árvore de raios e as amostras da luz extensa contra o erro da imagem e o tempo",
        ],
        vec![
            label("sweep"),
            accuracy("setting"),
            accuracy("rms_error"),
            timing("seconds_per_frame"),
        ],
    );
    let reps = reps.clamp(1, 5);
    let time = |f: &mut dyn FnMut() -> Image| super::timed(reps, f);
    let glass = scene(
        include_str!("../../exercises/scenes/glass-cube.json"),
        128,
        128,
        None,
    );
    let reference = render(&glass, Some(16));
    for &d in &DEPTHS {
        let (s, img) = time(&mut || render(&glass, Some(d)));
        t.push(vec![
            "depth".into(),
            (d as f64).into(),
            rms(&img, &reference).into(),
            s.into(),
        ]);
    }
    let room_json = include_str!("../../exercises/scenes/room-spot-area.json");
    let reference = render(&scene(room_json, 96, 72, Some(1024)), None);
    for &n in &SAMPLES {
        let spec = scene(room_json, 96, 72, Some(n));
        let (s, img) = time(&mut || render(&spec, None));
        t.push(vec![
            "area_samples".into(),
            (n as f64).into(),
            rms(&img, &reference).into(),
            s.into(),
        ]);
    }
    // Scale: the BVH against the flat list, and where it starts to pay.
    for &n in &COUNTS {
        let scene = random_spheres(n).build().expect("a valid scene");
        let opts = RenderOptions::default();
        let frame = |s: &crate::trace::scene::Scene| s.render(&opts, &|_| {}).expect("renders").0;
        let bvh = scene.clone().with_bvh_from(0);
        let (s_bvh, img_bvh) = time(&mut || frame(&bvh));
        if n <= 10_000 {
            let flat = scene.with_bvh_from(usize::MAX);
            let (s_flat, img_flat) = time(&mut || frame(&flat));
            t.push(vec![
                "objects_flat".into(),
                (n as f64).into(),
                0.0.into(),
                s_flat.into(),
            ]);
            t.push(vec![
                "objects_bvh".into(),
                (n as f64).into(),
                rms(&img_bvh, &img_flat).into(),
                s_bvh.into(),
            ]);
        } else {
            t.push(vec![
                "objects_bvh".into(),
                (n as f64).into(),
                f64::NAN.into(),
                s_bvh.into(),
            ]);
        }
    }
    t.charts.push(
        Chart::new(
            "glass cube: image error against the ray tree's depth",
            "setting",
            "rms_error",
            &["sweep"],
        )
        .log(false, true)
        .only("sweep", "depth"),
    );
    t.charts.push(
        Chart::new(
            "area light: image error against shadow samples",
            "setting",
            "rms_error",
            &["sweep"],
        )
        .log(true, true)
        .only("sweep", "area_samples"),
    );
    t.charts.push(
        Chart::new(
            "random spheres on a sheet: time per frame against the number of objects",
            "setting",
            "seconds_per_frame",
            &["sweep"],
        )
        .log(true, true)
        .only("sweep", "objects_flat")
        .only("sweep", "objects_bvh"),
    );
    let err = t.numbers("rms_error");
    let secs = t.numbers("seconds_per_frame");
    let d = DEPTHS.len();
    let first_depth = (0..d).find(|&i| err[i] <= 1e-3);
    let depth_ms: Vec<f64> = secs.iter().map(|s| s * 1e3).collect();
    let (e3, e4) = (err[3], err[4]);
    let (a1, a16, a256) = (err[d], err[d + 2], err[d + 4]);
    t.findings = vec![
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 2);
            match (first_depth, l) {
                (Some(i), Lang::En) => format!(
                    "the glass cube needs depth {} for an rms error ≤ 10⁻³ ({} ms per frame against {} ms at depth 8); the chapter's 3 to 4 levels (§6.8) give {} and {}",
                    DEPTHS[i], n(depth_ms[i]), n(depth_ms[d - 1]), n(e3), n(e4)
                ),
                (Some(i), Lang::Pt) => format!(
                    "o cubo de vidro precisa de profundidade {} para um erro rms ≤ 10⁻³ ({} ms por quadro contra {} ms com profundidade 8); os 3 a 4 níveis do capítulo (§6.8) dão {} e {}",
                    DEPTHS[i], n(depth_ms[i]), n(depth_ms[d - 1]), n(e3), n(e4)
                ),
                (None, Lang::En) => "no depth up to 8 reaches an rms error of 10⁻³".into(),
                (None, Lang::Pt) => "nenhuma profundidade até 8 alcança um erro rms de 10⁻³".into(),
            }
        }),
        Texts::by(|l| {
            let n = |x: f64| l.num_to(x, 2);
            match l {
                Lang::En => format!(
                    "area light: rms error {} at 1 sample, {} at 16, {} at 256 — stratified jitter, so faster than the 1/√n of independent samples; 16 samples cost {} ms per frame",
                    n(a1), n(a16), n(a256), n(depth_ms[d + 2])
                ),
                Lang::Pt => format!(
                    "luz extensa: erro rms {} com 1 amostra, {} com 16, {} com 256 — jitter estratificado, portanto mais rápido que o 1/√n de amostras independentes; 16 amostras custam {} ms por quadro",
                    n(a1), n(a16), n(a256), n(depth_ms[d + 2])
                ),
            }
        }),
        Texts {
            en: "10⁻⁶ is not a meaningful target for an 8-bit image: 10⁻³ (a quarter of a grey level) is used here".into(),
            pt: "10⁻⁶ não é um alvo significativo para uma imagem de 8 bits: usa-se aqui 10⁻³ (um quarto de nível de cinza)".into(),
        },
        scale_finding(&t),
    ];
    t
}

/// Where the BVH starts to pay, and how its cost grows.
fn scale_finding(t: &Table) -> Texts {
    let sweep: Vec<String> = t
        .rows
        .iter()
        .map(|r| t.series_name(r, &["sweep"]))
        .collect();
    let n = t.numbers("setting");
    let s = t.numbers("seconds_per_frame");
    let e = t.numbers("rms_error");
    let at = |name: &str, count: f64| {
        (0..t.rows.len())
            .find(|&i| sweep[i] == name && n[i] == count)
            .map(|i| (s[i], e[i]))
    };
    let crossover = COUNTS
        .iter()
        .find(|&&c| matches!((at("objects_bvh", c as f64), at("objects_flat", c as f64)), (Some(b), Some(f)) if b.0 < f.0));
    let same = (0..t.rows.len())
        .filter(|&i| sweep[i] == "objects_bvh" && e[i] == 0.0)
        .count();
    let ms = |x: Option<(f64, f64)>| x.map_or(f64::NAN, |v| v.0 * 1e3);
    let ratio = |name: &str, a: f64, b: f64| ms(at(name, b)) / ms(at(name, a));
    let cross = crossover.map_or("—".into(), |c| c.to_string());
    let from = crate::trace::scene::BVH_FROM_SPHERES;
    let v = [
        ms(at("objects_bvh", 1024.0)),
        ms(at("objects_flat", 1024.0)),
        ms(at("objects_bvh", 10_000.0)),
        ms(at("objects_flat", 10_000.0)),
        ratio("objects_bvh", 128.0, 10_000.0),
        ratio("objects_flat", 128.0, 10_000.0),
        ratio("objects_bvh", 10_000.0, 100_000.0),
    ];
    Texts::by(|l| {
        let n = |x: f64| {
            if x.is_finite() {
                l.num_to(x, 3)
            } else {
                "—".into()
            }
        };
        let [
            bvh1k,
            flat1k,
            bvh10k,
            flat10k,
            bvh_growth,
            flat_growth,
            bvh_big,
        ] = v.map(n);
        match l {
            Lang::En => format!(
                "BVH: faster than the flat list from {cross} objects on (the tracer uses it from {from} spheres); 1024 spheres {bvh1k} ms per frame against {flat1k} ms flat, 10,000 {bvh10k} ms against {flat10k} ms; from 128 to 10,000 objects the BVH's time grows ×{bvh_growth} (log₂ N grows ×1.9) and the list's ×{flat_growth}; from 10,000 to 100,000 ×{bvh_big} (log₂ N ×1.25: the larger tree misses the caches); the images are the same bit for bit where both were rendered ({same} counts)"
            ),
            Lang::Pt => format!(
                "BVH: mais rápida que a lista simples a partir de {cross} objetos (o traçador a usa a partir de {from} esferas); 1024 esferas {bvh1k} ms por quadro contra {flat1k} ms na lista, 10 000 {bvh10k} ms contra {flat10k} ms; de 128 a 10 000 objetos o tempo da BVH cresce ×{bvh_growth} (log₂ N cresce ×1,9) e o da lista ×{flat_growth}; de 10 000 a 100 000 ×{bvh_big} (log₂ N ×1,25: a árvore maior não cabe nos caches); as imagens são idênticas bit a bit onde as duas foram feitas ({same} contagens)"
            ),
        }
    })
}
