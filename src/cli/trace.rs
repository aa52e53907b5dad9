//! `luz trace SCENE`: render a scene, or explain one pixel's ray tree.

use super::{Failure, write_atomically};
use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::trace::RenderOptions;
use luz::trace::scene::SceneSpec;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// The command's settings.
pub struct Args {
    pub scene: PathBuf,
    pub output: Option<PathBuf>,
    pub width: Option<usize>,
    pub height: Option<usize>,
    pub depth: Option<usize>,
    pub samples: usize,
    pub threads: Option<usize>,
    pub quiet: bool,
    pub stats: bool,
    pub explain: Option<String>,
    pub format: Format,
    pub lang: Lang,
}

fn parse_pixel(s: &str) -> Result<(usize, usize), Failure> {
    let bad = || {
        Failure(format!(
            "--explain {s:?}: expected X,Y (pixel column and row, from 0)"
        ))
    };
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    ))
}

/// Runs the command.
pub fn run(a: &Args) -> Result<String, Failure> {
    let text = std::fs::read_to_string(&a.scene)
        .map_err(|e| Failure(format!("cannot read scene file {}: {e}", a.scene.display())))?;
    let named = |e: luz::Error| Failure(format!("{}: {e}", a.scene.display()));
    let mut spec = SceneSpec::from_json(&text).map_err(named)?;
    if let Some(w) = a.width {
        spec.camera.width = w;
    }
    if let Some(h) = a.height {
        spec.camera.height = h;
    }
    let scene = spec.build().map_err(named)?;
    if !(1..=64).contains(&a.samples) {
        return Err(Failure(format!(
            "--samples {}: expected 1 to 64 samples per pixel side",
            a.samples
        )));
    }
    if let Some(d) = a.depth.filter(|d| *d > 64) {
        return Err(Failure(format!("--depth {d}: expected at most 64")));
    }
    if a.threads == Some(0) {
        return Err(Failure("--threads 0: expected at least 1".into()));
    }
    if let Some(p) = &a.explain {
        let (x, y) = parse_pixel(p)?;
        let s = scene.explain(x, y, a.depth, a.lang)?;
        let bold = a.format == Format::Text && std::io::stdout().is_terminal();
        return Ok(render(&[s], a.format, a.lang, bold)?);
    }
    let output = a
        .output
        .as_ref()
        .ok_or_else(|| Failure("where to? give -o image.png (or .ppm), or --explain X,Y".into()))?;
    let opts = RenderOptions {
        samples: a.samples,
        max_depth: a.depth,
    };
    let show = !a.quiet && std::io::stderr().is_terminal();
    let bar = if show {
        indicatif::ProgressBar::new(scene.camera.height as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()
        .map_err(|e| Failure(format!("cannot start the threads: {e}")))?;
    let start = Instant::now();
    let (image, counts) = pool.install(|| scene.render(&opts, &|_| bar.inc(1)))?;
    let seconds = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let bytes = if output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ppm"))
    {
        image.encode_ppm(1.0)
    } else {
        image.encode_png(1.0)?
    };
    write_atomically(output, &bytes)?;
    if a.stats {
        let total = counts.total();
        return Ok(format!(
            "{} × {} pixels, {} sample(s) per pixel, {} thread(s): {:.3} s\nrays: {} primary, {} shadow, {} reflected, {} refracted, {} in all\n{:.3} million rays per second\n",
            image.width(),
            image.height(),
            a.samples * a.samples,
            pool.current_num_threads(),
            seconds,
            counts.primary,
            counts.shadow,
            counts.reflected,
            counts.refracted,
            total,
            total as f64 / seconds / 1e6
        ));
    }
    Ok(String::new())
}
