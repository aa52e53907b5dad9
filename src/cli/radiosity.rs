//! `luz radiosity ROOM.json`: build, compute form factors, solve, print, and optionally render.

use super::{Failure, Format, ImageFormat, OutputFile, write_atomically};
use luz::radiosity::solve::SolveOptions;
use luz::radiosity::{FormFactorMethod, Room, RoomSolution, RoomSpec, Solver};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

/// How the form factors are chosen: by luz for the room ([`Room::accurate_method`]), or as given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MethodChoice {
    /// The exact method where nothing occludes, the hemicube otherwise.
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
}

#[derive(Serialize)]
struct PatchOut<'a> {
    index: usize,
    quad: usize,
    surface: &'a str,
    center: [f64; 3],
    area: f64,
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
    patches: Vec<PatchOut<'a>>,
    form_factors: FormFactorMethod,
    /// Whether luz chose the method for the room (`--form-factors auto`).
    form_factors_chosen: bool,
    solver: Solver,
    channels: Vec<ChannelOut<'a>>,
    seconds_form_factors: f64,
    seconds_solve: f64,
    image: Option<String>,
}

/// Reads the room file; every failure names the file.
pub fn load(path: &std::path::Path, subdivision: Option<usize>) -> Result<Room, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::unreadable(("room file", "o arquivo da sala"), path, &e))?;
    let mut spec = RoomSpec::from_json(&text).map_err(|e| Failure::in_file(path, e))?;
    if let Some(s) = subdivision {
        spec.subdivision = s;
        for q in &mut spec.quads {
            q.subdivision = None;
        }
    }
    spec.build().map_err(|e| Failure::in_file(path, e))
}

/// The exposure that maps the brightest non-emitting patch to white.
fn auto_exposure(room: &Room, sol: &RoomSolution) -> f64 {
    let peak = room
        .patches
        .iter()
        .zip(&sol.radiosity)
        .filter(|(p, _)| p.emission.iter().all(|&e| e == 0.0))
        .map(|(_, b)| b.iter().cloned().fold(0.0, f64::max))
        .fold(0.0, f64::max);
    if peak > 0.0 { 1.0 / peak } else { 1.0 }
}

/// Runs the command.
pub fn run(a: &Args) -> Result<String, Failure> {
    let image_format = a.output.as_deref().map(ImageFormat::of).transpose()?;
    let output = a
        .output
        .as_deref()
        .map(|p| OutputFile::check("-o", p))
        .transpose()?;
    let room = load(&a.room, a.subdivision)?;
    let opts = SolveOptions {
        tolerance: a.tolerance,
        max_iterations: a.max_iterations,
    };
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
    let t_solve = t1.elapsed().as_secs_f64();
    let mut image_path = None;
    if let (Some(output), Some(image_format)) = (output, image_format) {
        let path = output.path();
        let camera = room.camera.ok_or_else(|| {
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
        let exposure = match a.exposure {
            Some(e) => e,
            None => auto_exposure(&room, &sol),
        };
        let image = room.render(&room.vertex_radiosity(&sol.radiosity), &camera)?;
        write_atomically(&output, &image_format.encode(&image, exposure)?)?;
        image_path = Some(path.display().to_string());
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
                radiosity: *b,
            })
            .collect(),
        form_factors: method,
        form_factors_chosen: chosen,
        solver: a.solver,
        channels,
        seconds_form_factors: t_ff,
        seconds_solve: t_solve,
        image: image_path,
    };
    match a.format {
        Format::Json => Ok(serde_json::to_string_pretty(&out)? + "\n"),
        Format::Text => Ok(text(&out)),
    }
}

fn text(o: &Out) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{} — {} patches", o.room, o.patches.len());
    let method = match o.form_factors {
        FormFactorMethod::Exact { order } => {
            format!("exact (contour integral, Gauss order {order}; ignores occlusion)")
        }
        FormFactorMethod::Hemicube { resolution } => format!("hemicube, resolution {resolution}"),
    };
    let method = match (o.form_factors_chosen, o.form_factors) {
        (true, FormFactorMethod::Exact { .. }) => {
            format!("{method}, chosen: nothing in the room occludes")
        }
        (true, FormFactorMethod::Hemicube { .. }) => {
            format!("{method}, chosen: patches in the room occlude one another")
        }
        _ => method,
    };
    let _ = writeln!(
        s,
        "form factors: {method} ({:.3} s)",
        o.seconds_form_factors
    );
    let solver = match o.solver {
        Solver::Jacobi => "Jacobi",
        Solver::GaussSeidel => "Gauss–Seidel",
        Solver::Progressive => "progressive refinement",
    };
    let _ = writeln!(s, "solver: {solver} ({:.3} s)", o.seconds_solve);
    for (k, c) in o.channels.iter().enumerate() {
        let name = if o.channels.len() == 1 {
            "grey"
        } else {
            ["red", "green", "blue"][k]
        };
        let _ = writeln!(
            s,
            "  {name}: {} iterations, final residual {:.3e}{}",
            c.iterations,
            c.final_residual,
            if c.converged {
                ""
            } else {
                " (NOT converged: iteration cap reached)"
            }
        );
    }
    let _ = writeln!(
        s,
        "\n{:>6} {:>5}  {:<28} {:>10} {:>10} {:>10}",
        "patch", "quad", "surface", "B red", "B green", "B blue"
    );
    for p in &o.patches {
        let _ = writeln!(
            s,
            "{:>6} {:>5}  {:<28} {:>10.5} {:>10.5} {:>10.5}",
            p.index,
            p.quad,
            truncate(p.surface, 28),
            p.radiosity[0],
            p.radiosity[1],
            p.radiosity[2]
        );
    }
    if let Some(path) = &o.image {
        let _ = writeln!(s, "\nimage written to {path}");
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
