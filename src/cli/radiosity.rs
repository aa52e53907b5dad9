//! `luz radiosity ROOM.json`: build, compute form factors, solve, print, and optionally render.

use super::{Failure, Format, ImageFormat, OutputFile, write_atomically};
use luz::radiosity::solve::SolveOptions;
use luz::radiosity::{FormFactorMethod, Room, RoomSpec, Solver};
use luz::report::Lang;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

/// How the form factors are chosen: by luz for the room ([`Room::accurate_method`]), or as given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MethodChoice {
    /// The exact method where nothing occludes or the room is small, the hemicube otherwise.
    Auto { order: usize, resolution: usize },
    /// The method the user named.
    Given(FormFactorMethod),
}

/// The command's settings, as parsed.
pub struct Args {
    pub room: PathBuf,
    pub method: MethodChoice,
    pub solver: Solver,
    pub subdivision: Option<usize>,
    pub tolerance: f64,
    pub max_iterations: usize,
    pub format: Format,
    pub output: Option<PathBuf>,
    pub exposure: Option<f64>,
    /// Overrides of the camera's image size.
    pub width: Option<usize>,
    pub height: Option<usize>,
    /// Anti-aliasing samples per pixel side.
    pub samples: usize,
    /// The language of the text output.
    pub lang: Lang,
    /// The memory the form-factor matrix may take, in GiB (default: 80 % of what is available).
    pub max_memory_gib: Option<f64>,
    /// Adaptive subdivision up to this many patches (`--adaptive`).
    pub adaptive: Option<usize>,
}

/// What adaptive subdivision did.
#[derive(Serialize)]
struct AdaptiveOut {
    /// The most patches it could use.
    budget: usize,
    /// The patches of the first solution.
    patches_before: usize,
    /// Each quad's subdivision after it.
    subdivisions: Vec<usize>,
    /// Each quad's subdivision before it (not in the JSON: the room file has them).
    #[serde(skip)]
    before: Vec<usize>,
}

#[derive(Serialize)]
struct PatchOut<'a> {
    index: usize,
    quad: usize,
    surface: &'a str,
    center: [f64; 3],
    area: f64,
    /// The fraction of the area in the room (not buried in a closed solid).
    in_room: f64,
    radiosity: [f64; 3],
}

#[derive(Serialize)]
struct ChannelOut<'a> {
    iterations: usize,
    converged: bool,
    final_residual: f64,
    residuals: &'a [f64],
}

#[derive(Serialize)]
struct Out<'a> {
    room: &'a str,
    /// The quads' names (for the text).
    #[serde(skip)]
    quad_names: &'a [String],
    patches: Vec<PatchOut<'a>>,
    form_factors: FormFactorMethod,
    /// Whether luz chose the method for the room (`--form-factors auto`).
    form_factors_chosen: bool,
    /// Whether some patch can hide part of another (the exact method then clips shadows).
    occluders: bool,
    solver: Solver,
    channels: Vec<ChannelOut<'a>>,
    seconds_form_factors: f64,
    seconds_solve: f64,
    adaptive: Option<AdaptiveOut>,
    image: Option<String>,
    /// The render's exposure (the automatic one unless `--exposure` set it).
    exposure: Option<f64>,
}

/// Reads the room file as it describes the room, with `--subdivision`'s override; every
/// failure names the file.
fn load_spec(path: &std::path::Path, subdivision: Option<usize>) -> Result<RoomSpec, Failure> {
    let text = super::read_input(
        ("room file", "o arquivo da sala"),
        path,
        super::MAX_JSON_BYTES,
    )?;
    let spec = RoomSpec::from_json(&text).map_err(|e| Failure::in_file(path, e))?;
    Ok(match subdivision {
        Some(s) => spec.uniform(s),
        None => spec,
    })
}

/// The memory luz may give the form-factor matrix by default: 80 % of what the system reports
/// available (`MemAvailable` in /proc/meminfo), or 4 GiB where that cannot be read.
fn default_memory_limit() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|m| {
            m.lines()
                .find_map(|l| l.strip_prefix("MemAvailable:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        })
        .map_or(4 << 30, |kib| kib * 1024 / 5 * 4)
}

/// Refuses, before anything is allocated, a room whose n × n form-factor matrix needs more
/// than the limit (`--max-memory` GiB, or [`default_memory_limit`]), naming the patch count,
/// the memory needed, the limit and how to change it.
fn check_matrix_memory(patches: usize, max_gib: Option<f64>) -> Result<(), Failure> {
    let need = luz::radiosity::form_factor_matrix::FormFactors::bytes_for(patches);
    let limit = max_gib.map_or_else(default_memory_limit, |g| (g * (1u64 << 30) as f64) as u64);
    if need <= limit {
        return Ok(());
    }
    // The need in f64: the bytes saturate at 2⁶⁴ for a count past 1.5 billion patches.
    let (need, limit) = (
        luz::radiosity::form_factor_matrix::FormFactors::gib_for(patches),
        limit as f64 / (1u64 << 30) as f64,
    );
    Err(Failure::by(move |l| {
        let (need, limit) = (
            l.num((need * 100.0).ceil() / 100.0),
            l.num((limit * 100.0).floor() / 100.0),
        );
        match l {
            Lang::En => format!(
                "{patches} patches need a {patches} × {patches} form-factor matrix of {need} GiB, \
                 over the limit of {limit} GiB: lower --subdivision or --adaptive, or raise the \
                 limit with --max-memory GIB if the machine has the memory"
            ),
            Lang::Pt => format!(
                "{patches} retalhos precisam de uma matriz de fatores de forma {patches} × {patches} \
                 de {need} GiB, acima do limite de {limit} GiB: reduza --subdivision ou \
                 --adaptive, ou aumente o limite com --max-memory GIB se a máquina tiver a memória"
            ),
        }
    }))
}

/// Runs the command.
pub fn run(a: &Args) -> Result<String, Failure> {
    let image_format = a.output.as_deref().map(ImageFormat::of).transpose()?;
    let output = a
        .output
        .as_deref()
        .map(|p| OutputFile::check_or_stdout("-o", p))
        .transpose()?;
    let spec = load_spec(&a.room, a.subdivision)?;
    let mut room = spec.build().map_err(|e| Failure::in_file(&a.room, e))?;
    let opts = SolveOptions {
        tolerance: a.tolerance,
        max_iterations: a.max_iterations,
    };
    // The render's camera and settings, checked before any work.
    let camera = match &output {
        Some(_) => {
            let mut camera = room.camera.ok_or_else(|| {
                Failure::by(|l| {
                    format!(
                        "{}: {}",
                        a.room.display(),
                        l.pick(
                            "the room has no \"camera\", so it cannot be rendered (add one, or drop -o)",
                            "a sala não tem \"camera\", então não pode ser desenhada (acrescente uma, ou tire o -o)"
                        )
                    )
                })
            })?;
            camera.width = a.width.unwrap_or(camera.width);
            camera.height = a.height.unwrap_or(camera.height);
            Room::check_render(&camera, a.samples)?;
            Some(camera)
        }
        None => None,
    };
    if let Some(budget) = a.adaptive
        && budget < room.patches.len()
    {
        let n = room.patches.len();
        return Err(Failure::by(move |l| match l {
            Lang::En => format!("--adaptive = {budget}: expected at least the room's {n} patches"),
            Lang::Pt => {
                format!("--adaptive = {budget}: esperado no mínimo os {n} retalhos da sala")
            }
        }));
    }
    check_matrix_memory(
        a.adaptive.unwrap_or(0).max(room.patches.len()),
        a.max_memory_gib,
    )?;
    let solve = |room: &Room| -> Result<_, Failure> {
        let (method, chosen) = match a.method {
            MethodChoice::Auto { order, resolution } => {
                (room.accurate_method(order, resolution)?, true)
            }
            MethodChoice::Given(m) => (m, false),
        };
        let t0 = Instant::now();
        let f = room.form_factors(method)?;
        let t_ff = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let sol = room.solve(&f, a.solver, &opts)?;
        Ok((method, chosen, sol, t_ff, t1.elapsed().as_secs_f64()))
    };
    let (mut method, mut chosen, mut sol, mut t_ff, mut t_solve) = solve(&room)?;
    let mut adaptive = None;
    if let Some(budget) = a.adaptive {
        // Cut finer where neighbouring patches differ, and solve again (the times add up).
        let subdivisions = room.adaptive_subdivisions(&sol.radiosity, budget);
        let patches_before = room.patches.len();
        let before = room.quad_subdivisions();
        if subdivisions != before {
            room = spec.subdivided(&subdivisions)?.build()?;
            let (m, c, s, f, t) = solve(&room)?;
            (method, chosen, sol) = (m, c, s);
            (t_ff, t_solve) = (t_ff + f, t_solve + t);
        }
        adaptive = Some(AdaptiveOut {
            budget,
            patches_before,
            subdivisions,
            before,
        });
    }
    let (mut image_path, mut image_exposure) = (None, None);
    let to_stderr = output.as_ref().is_some_and(OutputFile::is_stdout);
    if let (Some(output), Some(image_format), Some(camera)) = (output, image_format, camera) {
        let path = output.path();
        let exposure = match a.exposure {
            Some(e) => e,
            None => room.auto_exposure(&sol.radiosity),
        };
        let image =
            room.render_antialiased(&room.vertex_radiosity(&sol.radiosity), &camera, a.samples)?;
        write_atomically(&output, &image_format.encode(&image, exposure)?)?;
        image_path = Some(path.display().to_string());
        image_exposure = Some(exposure);
    }
    let channels: Vec<ChannelOut> = sol
        .channels
        .iter()
        .map(|c| ChannelOut {
            iterations: c.iterations,
            converged: c.converged,
            final_residual: c.residuals.last().copied().unwrap_or(0.0),
            residuals: &c.residuals,
        })
        .collect();
    let out = Out {
        room: &room.name,
        quad_names: &room.quad_names,
        patches: room
            .patches
            .iter()
            .zip(&sol.radiosity)
            .enumerate()
            .map(|(i, (p, b))| PatchOut {
                index: i,
                quad: p.quad,
                surface: &room.quad_names[p.quad],
                center: p.center.to_array(),
                area: p.area,
                in_room: p.in_room,
                radiosity: *b,
            })
            .collect(),
        form_factors: method,
        form_factors_chosen: chosen,
        occluders: !room.nothing_occludes(),
        solver: a.solver,
        channels,
        seconds_form_factors: t_ff,
        seconds_solve: t_solve,
        adaptive,
        image: image_path,
        exposure: image_exposure,
    };
    let report = match a.format {
        Format::Json => serde_json::to_string_pretty(&out)? + "\n",
        Format::Text => text(&out, a.lang),
    };
    if to_stderr {
        eprint!("{report}"); // stdout holds the image
        return Ok(String::new());
    }
    Ok(report)
}

fn text(o: &Out, l: Lang) -> String {
    let pick = |en: &'static str, pt: &'static str| l.pick(en, pt);
    // Fixed decimals, with the language's decimal separator.
    let fixed = |x: f64, d: usize| {
        let t = format!("{x:.d$}");
        if l == Lang::Pt {
            t.replace('.', ",")
        } else {
            t
        }
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} — {} {}",
        o.room,
        o.patches.len(),
        pick("patches", "retalhos")
    );
    let method = match (o.form_factors, o.occluders) {
        (FormFactorMethod::Exact { order }, false) => match l {
            Lang::En => format!("exact (contour integral, Gauss order {order})"),
            Lang::Pt => format!("exato (integral de contorno, ordem de Gauss {order})"),
        },
        (FormFactorMethod::Exact { order }, true) => match l {
            Lang::En => format!(
                "exact (contour integral, Gauss order {order}; the occluders' shadows clipped)"
            ),
            Lang::Pt => format!(
                "exato (integral de contorno, ordem de Gauss {order}; as sombras dos oclusores \
                 recortadas)"
            ),
        },
        (FormFactorMethod::Hemicube { resolution }, _) => {
            format!(
                "{} {resolution}",
                pick("hemicube, resolution", "hemicubo, resolução")
            )
        }
    };
    let up_to = luz::radiosity::EXACT_UP_TO;
    let method = match (o.form_factors_chosen, o.form_factors, o.occluders) {
        (true, FormFactorMethod::Exact { .. }, false) => format!(
            "{method}, {}",
            pick(
                "chosen: nothing in the room occludes",
                "escolhido: nada na sala faz oclusão"
            )
        ),
        (true, FormFactorMethod::Exact { .. }, true) => format!(
            "{method}, {}",
            match l {
                Lang::En => format!("chosen: at most {up_to} patches"),
                Lang::Pt => format!("escolhido: no máximo {up_to} retalhos"),
            }
        ),
        (true, FormFactorMethod::Hemicube { .. }, _) => format!(
            "{method}, {}",
            match l {
                Lang::En => format!(
                    "chosen: patches in the room occlude one another, and there are more than \
                     {up_to}"
                ),
                Lang::Pt => format!(
                    "escolhido: há retalhos que se ocultam uns aos outros, e são mais de {up_to}"
                ),
            }
        ),
        _ => method,
    };
    if let Some(ad) = &o.adaptive {
        let refined: Vec<String> = ad
            .subdivisions
            .iter()
            .zip(o.quad_names)
            .zip(&ad.before)
            .filter(|((s, _), b)| *s != *b)
            .map(|((s, name), _)| format!("{name} {s} × {s}"))
            .collect();
        let refined = if refined.is_empty() {
            pick("none", "nenhum").to_string()
        } else {
            refined.join(", ")
        };
        let _ = writeln!(
            s,
            "{}: {} → {} {} ({} {}); {}: {refined}",
            pick("adaptive subdivision", "subdivisão adaptativa"),
            ad.patches_before,
            o.patches.len(),
            pick("patches", "retalhos"),
            pick("at most", "no máximo"),
            ad.budget,
            pick("quads cut finer", "quadriláteros subdivididos")
        );
    }
    let _ = writeln!(
        s,
        "{}: {method} ({} s)",
        pick("form factors", "fatores de forma"),
        fixed(o.seconds_form_factors, 3)
    );
    let solver = match o.solver {
        Solver::Jacobi => "Jacobi",
        Solver::GaussSeidel => "Gauss–Seidel",
        Solver::Progressive => pick("progressive refinement", "refinamento progressivo"),
    };
    let _ = writeln!(
        s,
        "{}: {solver} ({} s)",
        pick("solver", "método"),
        fixed(o.seconds_solve, 3)
    );
    for (k, c) in o.channels.iter().enumerate() {
        let name = if o.channels.len() == 1 {
            pick("grey", "cinza")
        } else {
            [
                pick("red", "vermelho"),
                pick("green", "verde"),
                pick("blue", "azul"),
            ][k]
        };
        let _ = writeln!(
            s,
            "  {name}: {} {}, {} {}{}",
            c.iterations,
            pick("iterations", "iterações"),
            pick("final residual", "resíduo final"),
            l.num(c.final_residual),
            if c.converged {
                ""
            } else {
                pick(
                    " (NOT converged: iteration cap reached)",
                    " (NÃO convergiu: limite de iterações atingido)",
                )
            }
        );
    }
    let (b_r, b_g, b_b) = match l {
        Lang::En => ("B red", "B green", "B blue"),
        Lang::Pt => ("B vermelho", "B verde", "B azul"),
    };
    let _ = writeln!(
        s,
        "\n{:>7} {:>5}  {:<28} {:>11} {:>11} {:>11}",
        pick("patch", "retalho"),
        pick("quad", "quadr."),
        pick("surface", "superfície"),
        b_r,
        b_g,
        b_b
    );
    for p in &o.patches {
        let _ = writeln!(
            s,
            "{:>7} {:>5}  {:<28} {:>11} {:>11} {:>11}",
            p.index,
            p.quad,
            truncate(p.surface, 28),
            fixed(p.radiosity[0], 5),
            fixed(p.radiosity[1], 5),
            fixed(p.radiosity[2], 5)
        );
    }
    if let (Some(path), Some(exposure)) = (&o.image, o.exposure) {
        let _ = writeln!(
            s,
            "\n{} {path} ({} {})",
            pick("image written to", "imagem gravada em"),
            pick("exposure", "exposição"),
            fixed(exposure, 4)
        );
    }
    s
}

fn truncate(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        s.chars().take(n - 1).collect::<String>() + "…"
    }
}
