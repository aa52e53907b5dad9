//! `luz trace SCENE`: render a scene, or explain one pixel's ray tree.

use super::{Failure, ImageFormat, OutputFile, write_atomically};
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
    /// The most rays a render may cast at worst ([`luz::trace::scene::Scene::worst_case_rays`]).
    pub max_rays: f64,
    pub quiet: bool,
    pub stats: bool,
    pub explain: Option<String>,
    /// With `explain`: the SVG file of the ray tree's plan.
    pub svg: Option<PathBuf>,
    pub format: Format,
    pub lang: Lang,
}

fn parse_pixel(s: &str) -> Result<(usize, usize), Failure> {
    let bad = || {
        Failure::by(|l| {
            format!(
                "--explain {s:?}: {}",
                l.pick(
                    "expected X,Y (pixel column and row, from 0)",
                    "esperado X,Y (coluna e linha do pixel, a partir de 0)"
                )
            )
        })
    };
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    ))
}

/// The text of each OBJ file the scene's meshes name, read relative to the scene file.
pub fn read_meshes(
    spec: &SceneSpec,
    scene: &std::path::Path,
) -> Result<std::collections::BTreeMap<String, String>, Failure> {
    let dir = scene.parent().unwrap_or(std::path::Path::new("."));
    let mut meshes = std::collections::BTreeMap::new();
    for name in spec.mesh_files() {
        let path = dir.join(name);
        let text = super::read_input(
            ("mesh file", "o arquivo da malha"),
            &path,
            super::MAX_MESH_BYTES,
        )?;
        meshes.insert(name.to_string(), text);
    }
    Ok(meshes)
}

/// Runs the command.
pub fn run(a: &Args) -> Result<String, Failure> {
    if !(1..=64).contains(&a.samples) {
        let n = a.samples;
        return Err(Failure::by(|l| {
            format!(
                "--samples {n}: {}",
                l.pick(
                    "expected 1 to 64 samples per pixel side",
                    "esperado de 1 a 64 amostras por lado do pixel"
                )
            )
        }));
    }
    if let Some(d) = a.depth.filter(|d| *d > 64) {
        return Err(Failure::by(|l| {
            format!(
                "--depth {d}: {}",
                l.pick("expected at most 64", "esperado no máximo 64")
            )
        }));
    }
    super::positive_flag("--max-rays", a.max_rays)?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if let Some(t) = a.threads.filter(|t| *t == 0 || *t > 8 * cores) {
        let most = 8 * cores;
        return Err(Failure::by(|l| match l {
            Lang::En => format!(
                "--threads {t}: expected 1 to {most} (8 per core; this machine has {cores})"
            ),
            Lang::Pt => format!(
                "--threads {t}: esperado de 1 a {most} (8 por núcleo; esta máquina tem {cores})"
            ),
        }));
    }
    if a.explain.is_some() && a.output.is_some() {
        return Err(Failure::new(
            "--explain prints one pixel's ray tree and writes no image: give -o or --explain, not both",
            "--explain imprime a árvore de raios de um pixel e não grava imagem: dê -o ou --explain, não ambos",
        ));
    }
    let svg = a
        .svg
        .as_deref()
        .map(|p| OutputFile::check_svg("--svg", p))
        .transpose()?;
    let image_format = a.output.as_deref().map(ImageFormat::of).transpose()?;
    let output = a
        .output
        .as_deref()
        .map(|p| OutputFile::check_or_stdout("-o", p))
        .transpose()?;
    let text = super::read_input(
        ("scene file", "o arquivo da cena"),
        &a.scene,
        super::MAX_JSON_BYTES,
    )?;
    let named = |e: luz::Error| Failure::in_file(&a.scene, e);
    let mut spec = SceneSpec::from_json(&text).map_err(named)?;
    if let Some(w) = a.width {
        spec.camera.width = w;
    }
    if let Some(h) = a.height {
        spec.camera.height = h;
    }
    let meshes = read_meshes(&spec, &a.scene)?;
    let scene = spec.build_with_meshes(&meshes).map_err(named)?;
    if let Some(p) = &a.explain {
        let (x, y) = parse_pixel(p)?;
        let s = scene.explain(x, y, a.depth, a.lang)?;
        if let Some(out) = &svg {
            write_atomically(out, scene.explain_svg(x, y, a.depth, a.lang)?.as_bytes())?;
        }
        let bold = a.format == Format::Text && std::io::stdout().is_terminal();
        return Ok(render(&[s], a.format, a.lang, bold)?);
    }
    let (Some(output), Some(image_format)) = (output, image_format) else {
        return Err(Failure::new(
            "where to? give -o image.png (or .ppm), or --explain X,Y",
            "para onde? dê -o imagem.png (ou .ppm), ou --explain X,Y",
        ));
    };
    let opts = RenderOptions {
        samples: a.samples,
        max_depth: a.depth,
    };
    let bound = scene.worst_case_rays(&opts);
    if bound > a.max_rays {
        let max = a.max_rays;
        return Err(Failure::by(|l| {
            let (bound, max) = (l.num(bound), l.num(max));
            match l {
                Lang::En => format!(
                    "this render could cast up to {bound} rays (pixels × samples² × (1 + lights) × \
                     its ray tree), over the limit of {max}: lower --samples, --depth or the size, \
                     or raise the limit with --max-rays"
                ),
                Lang::Pt => format!(
                    "esta imagem pode lançar até {bound} raios (pixels × amostras² × (1 + luzes) × \
                     sua árvore de raios), acima do limite de {max}: reduza --samples, --depth ou o \
                     tamanho, ou aumente o limite com --max-rays"
                ),
            }
        }));
    }
    let show = !a.quiet && std::io::stderr().is_terminal();
    let bar = if show {
        indicatif::ProgressBar::new(scene.camera.height as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()
        .map_err(|e| {
            Failure::new(
                format!("cannot start the threads: {e}"),
                format!("não foi possível iniciar as threads: {e}"),
            )
        })?;
    let start = Instant::now();
    let (rgb, counts) = pool.install(|| scene.render_rgb8(&opts, &|_| bar.inc(1), 1.0))?;
    let seconds = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let (width, height) = (scene.camera.width, scene.camera.height);
    image_format.write_rgb8(&output, width, height, &rgb)?;
    drop(rgb);
    let to_stderr = output.is_stdout();
    if a.stats {
        let total = counts.total();
        let l = a.lang;
        let words: [&str; 9] = match l {
            Lang::En => [
                "sample(s) per pixel",
                "rays",
                "primary",
                "shadow",
                "reflected",
                "refracted",
                "in all",
                "million rays per second",
                "thread(s)",
            ],
            Lang::Pt => [
                "amostra(s) por pixel",
                "raios",
                "primários",
                "de sombra",
                "refletidos",
                "refratados",
                "no total",
                "milhões de raios por segundo",
                "linha(s) de execução",
            ],
        };
        let [
            per_pixel,
            rays,
            primary,
            shadow,
            reflected,
            refracted,
            in_all,
            rate,
            threads,
        ] = words;
        let text = format!(
            "{} × {} pixels, {} {per_pixel}, {} {threads}: {} s\n{rays}: {} {primary}, {} {shadow}, {} {reflected}, {} {refracted}, {total} {in_all}\n{} {rate}\n",
            width,
            height,
            a.samples * a.samples,
            pool.current_num_threads(),
            l.num(seconds),
            counts.primary,
            counts.shadow,
            counts.reflected,
            counts.refracted,
            l.num(total as f64 / seconds / 1e6)
        );
        if to_stderr {
            eprint!("{text}"); // stdout holds the image
            return Ok(String::new());
        }
        return Ok(text);
    }
    Ok(String::new())
}
