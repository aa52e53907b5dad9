//! The tracer family: how deep the ray tree must go, and how many samples an area light needs,
//! for a given image error. The depth sweep renders the glass cube (128 × 128) at depths 0 to
//! 8 against depth 16; the sample sweep renders the room lit by a spot and a 1.5 × 1.5 area
//! light (96 × 72) with 1 to 256 shadow samples on the area light against 1024. The error is
//! the rms difference of the linear images (all pixels, all channels); the cost is seconds per
//! frame on the machine's cores.

use super::median;
use super::table::{Chart, Table, accuracy, label, timing};
use crate::image::Image;
use crate::trace::RenderOptions;
use crate::trace::scene::SceneSpec;
use std::time::Instant;

/// The depths of the sweep.
pub const DEPTHS: [usize; 9] = [0, 1, 2, 3, 4, 5, 6, 7, 8];
/// The area light's shadow samples of the sweep.
pub const SAMPLES: [usize; 5] = [1, 4, 16, 64, 256];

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
        "the ray tree's depth and the area light's samples against image error and time",
        vec![
            label("sweep"),
            accuracy("setting"),
            accuracy("rms_error"),
            timing("seconds_per_frame"),
        ],
    );
    let reps = reps.clamp(1, 5);
    let time = |f: &mut dyn FnMut() -> Image| {
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..reps {
            let start = Instant::now();
            last = Some(f());
            times.push(start.elapsed().as_secs_f64());
        }
        (median(&times).unwrap_or(0.0), last.expect("one frame"))
    };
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
    t.charts.push(Chart {
        title: "glass cube: image error against the ray tree's depth",
        x: "setting",
        y: "rms_error",
        series: &["sweep"],
        log_x: false,
        log_y: true,
        pareto: false,
        floors: vec![],
        worst_per_series: false,
        only: Some(("sweep", "depth")),
    });
    t.charts.push(Chart {
        title: "area light: image error against shadow samples",
        x: "setting",
        y: "rms_error",
        series: &["sweep"],
        log_x: true,
        log_y: true,
        pareto: false,
        floors: vec![],
        worst_per_series: false,
        only: Some(("sweep", "area_samples")),
    });
    let err = t.numbers("rms_error");
    let secs = t.numbers("seconds_per_frame");
    let d = DEPTHS.len();
    let first_depth = (0..d).find(|&i| err[i] <= 1e-3);
    t.findings = vec![
        match first_depth {
            Some(i) => format!(
                "the glass cube needs depth {} for an rms error ≤ 10⁻³ ({:.1} ms per frame against {:.1} ms at depth 8); the chapter's 3 to 4 levels (§6.8) give {:.1e} and {:.1e}",
                DEPTHS[i], secs[i] * 1e3, secs[d - 1] * 1e3, err[3], err[4]
            ),
            None => "no depth up to 8 reaches an rms error of 10⁻³".into(),
        },
        format!(
            "area light: rms error {:.1e} at 1 sample, {:.1e} at 16, {:.1e} at 256 — stratified jitter, so faster than the 1/√n of independent samples; 16 samples cost {:.1} ms per frame",
            err[d], err[d + 2], err[d + 4], secs[d + 2] * 1e3
        ),
        "10⁻⁶ is not a meaningful target for an 8-bit image: 10⁻³ (a quarter of a grey level) is used here".into(),
    ];
    t
}
