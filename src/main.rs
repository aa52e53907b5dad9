//! The `luz` command line: a thin layer that parses arguments, calls the library and formats.
//!
//! Exit codes: 0 on success, 2 on bad input (with a one-line message on stderr and nothing on
//! stdout).

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod cli;

use cli::{Failure, Format};

/// luz — the illumination chapter ("Capítulo 6 — Iluminação") as code.
#[derive(Parser, Debug)]
#[command(name = "luz", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Language of the output and of the messages (default: from LC_ALL, LC_MESSAGES or LANG;
    /// pt… gives Portuguese, C and POSIX English).
    #[arg(long, value_enum, global = true)]
    lang: Option<LangChoice>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// List the chapter's exercises.
    List,
    /// Solve exercises step by step.
    Solve {
        /// Exercise ids (6.1 … 6.22).
        ids: Vec<String>,
        /// Solve all 22.
        #[arg(long)]
        all: bool,
        /// Solve the exercise in this file (same schema as exercises/6.N.json; at most 16 MiB).
        #[arg(long)]
        file: Option<std::path::PathBuf>,
        /// Change a given: NAME=VALUE, with a unit if it has one (theta=45deg, d=3m, N=1,2,3);
        /// ID:NAME=VALUE (6.8:D=10) names the exercise when several are solved.
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// Also draw the exercise's figure to this SVG file (6.5, 6.8, 6.9, 6.11, 6.12, 6.19,
        /// 6.20, 6.21, 6.22), from the solution's numbers; one exercise at a time.
        #[arg(long, value_name = "FILE.svg")]
        svg: Option<std::path::PathBuf>,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Print the answer key: all 22 exercises solved.
    Key {
        /// Change a given of one exercise: ID:NAME=VALUE (as 6.8:D=10); repeatable.
        #[arg(long = "set", value_name = "ID:NAME=VALUE")]
        sets: Vec<String>,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Draw per-student variants from a seed: an exam sheet and its matching key (LaTeX,
    /// Markdown), a Moodle XML or GIFT quiz, or JSON; or a stress test of the draws.
    Quiz(cli::quiz::QuizArgs),
    /// Check answers to an exercise: right within the tolerance, or which known mistake gives
    /// them (exit code 1 if one is wrong). With no answers, list the answers' keys.
    Check {
        /// The exercise (6.1 … 6.22).
        id: String,
        /// Answers as KEY=VALUE (t=1.5, point=1,2,3; in Portuguese t=1,5 and point=0,5; 1; 2).
        answers: Vec<String>,
        /// The quiz's seed, to check a drawn variant (with --variant).
        #[arg(long, requires = "variant")]
        seed: Option<u64>,
        /// The variant's number, from 1 (with --seed).
        #[arg(long, requires = "seed", value_parser = clap::value_parser!(u32).range(1..=10_000))]
        variant: Option<u32>,
        /// Change a given, as for `luz solve`.
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
    },
    /// Evaluate one library formula with its steps (`luz calc --list` shows them).
    Calc {
        /// The formula (snell, fresnel, critical-angle, brewster, lambert-illuminance, …).
        formula: Option<String>,
        /// Its parameters, NAME=VALUE.
        args: Vec<String>,
        /// List the formulas and their parameters.
        #[arg(long)]
        list: bool,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Print a shell completion script.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Solve a room of patches by radiosity (Eq. 6.5) and print, or render, the solution.
    Radiosity {
        /// The room file (JSON, at most 16 MiB; see the book's radiosity chapter).
        room: std::path::PathBuf,
        /// How to compute the form factors.
        #[arg(long = "form-factors", value_enum, default_value_t = FfMethod::Auto)]
        form_factors: FfMethod,
        /// Hemicube resolution (cells per side of the top face, even).
        #[arg(long, default_value_t = 64)]
        resolution: usize,
        /// Gauss–Legendre order of the exact method (1 to 8).
        #[arg(long, default_value_t = 4)]
        order: usize,
        /// The iterative solver.
        #[arg(long, value_enum, default_value_t = SolverArg::GaussSeidel)]
        solver: SolverArg,
        /// Cut every quad into N × N patches, 1 to 64 (overrides the room's subdivision and
        /// each quad's own).
        #[arg(long, value_name = "N")]
        subdivision: Option<usize>,
        /// Stop when the residual is below this.
        #[arg(long, default_value_t = 1e-8, allow_hyphen_values = true)]
        tolerance: f64,
        /// The cap on iterations (at least 1).
        #[arg(long = "max-iterations", default_value_t = 100_000, value_parser = clap::value_parser!(u64).range(1..=1_000_000_000))]
        max_iterations: u64,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Render the solution from the room's camera to this PNG (or .ppm) file; `-` writes a
        /// PNG to stdout (the report then goes to stderr).
        #[arg(short = 'o', long)]
        output: Option<std::path::PathBuf>,
        /// Exposure of the render (default: the brightest non-emitting patch is white).
        #[arg(long, allow_hyphen_values = true)]
        exposure: Option<f64>,
        /// Render width (overrides the room's camera; at most 2^26 pixels in all).
        #[arg(long)]
        width: Option<usize>,
        /// Render height (overrides the room's camera).
        #[arg(long)]
        height: Option<usize>,
        /// Anti-aliasing: S × S samples per pixel, box-filtered (1 to 8).
        #[arg(long, default_value_t = 3)]
        samples: usize,
        /// The memory the n × n form-factor matrix may take, in GiB (default: 80 % of the
        /// memory available); a larger room is refused before anything is allocated.
        #[arg(long = "max-memory", value_name = "GIB", allow_hyphen_values = true)]
        max_memory: Option<f64>,
        /// Adaptive subdivision: solve, cut finer the quads whose neighbouring patches differ
        /// most (their flux jump), as long as the room stays within PATCHES, and solve again.
        #[arg(long, value_name = "PATCHES")]
        adaptive: Option<usize>,
    },
    /// Render a scene with the Whitted ray tracer, or explain one pixel's ray tree.
    Trace {
        /// The scene file (JSON, at most 16 MiB, its OBJ meshes 256 MiB; see the book's tracer
        /// chapter).
        scene: std::path::PathBuf,
        /// The image to write (.png, or .ppm), atomically; `-` writes a PNG to stdout (the text
        /// then goes to stderr).
        #[arg(short = 'o', long)]
        output: Option<std::path::PathBuf>,
        /// Image width (overrides the scene's camera; at most 2^26 pixels in all).
        #[arg(long)]
        width: Option<usize>,
        /// Image height (overrides the scene's camera).
        #[arg(long)]
        height: Option<usize>,
        /// Maximum depth of the ray tree (overrides the scene), at most 64.
        #[arg(long)]
        depth: Option<usize>,
        /// Samples per pixel side (S × S stratified samples per pixel), 1 to 64.
        #[arg(long, default_value_t = 1)]
        samples: usize,
        /// Threads (default: one per core; at most 8 per core).
        #[arg(long)]
        threads: Option<usize>,
        /// Refuse a render that could cast more rays than this at worst (pixels × samples² ×
        /// (1 + light samples) × its ray tree, 2 rays per level with glass).
        #[arg(long = "max-rays", default_value_t = 1e12, allow_hyphen_values = true)]
        max_rays: f64,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Print the rays cast by kind and the rays per second.
        #[arg(long)]
        stats: bool,
        /// Explain the ray tree of pixel X,Y instead of rendering.
        #[arg(long, value_name = "X,Y")]
        explain: Option<String>,
        /// With --explain: also draw the ray tree over a plan of the scene to this SVG file.
        #[arg(long, value_name = "FILE.svg", requires = "explain")]
        svg: Option<std::path::PathBuf>,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Measure speed against accuracy for a family of methods.
    Study {
        #[command(subcommand)]
        what: Study,
    },
}

#[derive(clap::Args, Debug)]
struct OutArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = SolveFormat::Text)]
    format: SolveFormat,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum LangChoice {
    En,
    Pt,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum SolveFormat {
    Text,
    Markdown,
    Latex,
    Json,
}

impl OutArgs {
    fn format(&self) -> luz::report::render::Format {
        use luz::report::render::Format;
        match self.format {
            SolveFormat::Text => Format::Text,
            SolveFormat::Markdown => Format::Markdown,
            SolveFormat::Latex => Format::Latex,
            SolveFormat::Json => Format::Json,
        }
    }
}

fn lang(choice: Option<LangChoice>) -> luz::report::Lang {
    use luz::report::Lang;
    cli::solver::language(choice.map(|c| match c {
        LangChoice::En => Lang::En,
        LangChoice::Pt => Lang::Pt,
    }))
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum FfMethod {
    /// The exact method where nothing occludes (a convex room) or the room has at most 1000
    /// patches, the hemicube otherwise.
    Auto,
    /// The contour integral (exact; occluders' shadows clipped from each receiver point).
    Exact,
    /// The hemicube (with occlusion).
    Hemicube,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum SolverArg {
    Jacobi,
    GaussSeidel,
    Progressive,
}

/// The options of one family's study.
#[derive(clap::Args, Debug)]
struct FamilyArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = cli::study::TableFormat::Text)]
    format: cli::study::TableFormat,
    /// Also draw the family's chart to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    chart: Option<std::path::PathBuf>,
    /// Few timed repetitions (the accuracy columns are the same).
    #[arg(long)]
    quick: bool,
}

#[derive(Subcommand, Debug)]
enum Study {
    /// Fresnel: exact (from cos θ, from θ) against Schlick, over angles and index ratios.
    Fresnel(FamilyArgs),
    /// The local model: Phong's R per point against Blinn's constant H (Exercise 6.14).
    Local(FamilyArgs),
    /// Ray–sphere: chapter, textbook and robust roots in f32 and f64, from near to 10⁸ radii.
    Sphere(FamilyArgs),
    /// Ray–triangle: Möller–Trumbore against the watertight test, cracks and cost.
    Triangle(FamilyArgs),
    /// Ray–quadric: textbook and stable roots, world and local frame, near a cylinder's axis.
    Quadric(FamilyArgs),
    /// Ray–implicit surface: root finders and sphere tracing by tolerance, and a thin shell.
    Implicit(FamilyArgs),
    /// Radiosity: form factors (contour, quadrature, hemicube, hemisphere), the three solvers.
    Radiosity(FamilyArgs),
    /// Shading: flat, Gouraud and Phong against exact per-pixel shading of a sphere.
    Shading(FamilyArgs),
    /// Shadows: the shadow map by resolution and bias, and shadow volumes, against rays.
    Shadows(FamilyArgs),
    /// The tracer: depth and area-light samples against image error and time.
    Tracer(FamilyArgs),
    /// For each object of a scene, the cheapest method and precision within a tolerance.
    Advise {
        /// The scene file.
        scene: std::path::PathBuf,
        /// The largest error allowed, relative to each object's size.
        #[arg(long, default_value_t = 1e-6)]
        tolerance: f64,
        /// Output format.
        #[arg(long, value_enum, default_value_t = cli::study::TableFormat::Text)]
        format: cli::study::TableFormat,
    },
    /// A hemicube's cells coloured by their delta form factor, as an SVG figure.
    Hemicube {
        /// Cells per side of the top face (even, 2 to 4096; a figure is legible to about 64).
        #[arg(long, default_value_t = 16)]
        resolution: usize,
        /// The SVG file to write.
        #[arg(long, value_name = "FILE.svg")]
        svg: std::path::PathBuf,
    },
    /// Every family: a CSV and an SVG chart each, into a folder.
    All {
        /// The folder to write (created if missing).
        #[arg(long)]
        out: std::path::PathBuf,
        /// Few timed repetitions (the accuracy columns are the same).
        #[arg(long)]
        quick: bool,
    },
    /// Form factors and the three solvers on a room at two subdivisions and two hemicube
    /// resolutions: median wall-clock seconds and iteration counts.
    RadiosityRoom {
        /// The room file.
        #[arg(default_value = "exercises/rooms/cornell-box.json")]
        room: std::path::PathBuf,
        /// Subdivisions to time (patches per side of each quad).
        #[arg(long, value_delimiter = ',', default_values_t = [4usize, 12])]
        subdivisions: Vec<usize>,
        /// Hemicube resolutions to time.
        #[arg(long, value_delimiter = ',', default_values_t = [32usize, 128])]
        resolutions: Vec<usize>,
        /// Runs per measurement (the median is reported).
        #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=1000))]
        reps: u32,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Also chart the seconds and the matrix memory against the patch count to this SVG.
        #[arg(long, value_name = "FILE.svg")]
        chart: Option<std::path::PathBuf>,
    },
    /// Ray–sphere (three methods, f32 and f64), ray–triangle (two) and ray–quadric: median ns
    /// per test and the verdicts on the stress cases.
    Intersect {
        /// Rays per timed batch.
        #[arg(long, default_value_t = 4096, value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
        batch: u32,
        /// Timed batches (the median is reported).
        #[arg(long, default_value_t = 101, value_parser = clap::value_parser!(u32).range(1..=100_000))]
        reps: u32,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
}

/// luz's command line, with negative numbers taken as values in every command, so that
/// `--samples -2` is refused as an invalid value of `--samples` (naming it) and not as an
/// unknown argument `-2`.
fn command_line() -> clap::Command {
    fn negatives(c: clap::Command) -> clap::Command {
        c.allow_negative_numbers(true).mut_subcommands(negatives)
    }
    negatives(<Cli as clap::CommandFactory>::command())
}

fn main() -> ExitCode {
    cli::output::remove_pending_on_signal();
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let message_lang = cli::error_language(&args);
    let cli = match command_line()
        .try_get_matches_from(&args)
        .and_then(|m| <Cli as clap::FromArgMatches>::from_arg_matches(&m))
    {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to stdout with exit 0; usage errors to stderr with exit 2.
            if !e.use_stderr() {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            eprint!("{}", cli::usage_message(&e, message_lang));
            return ExitCode::from(2);
        }
    };
    let lang = lang(cli.lang);
    let result: Result<String, Failure> = match cli.command {
        Command::List => cli::solver::list(lang),
        Command::Solve {
            ids,
            all,
            file,
            sets,
            svg,
            out,
        } => cli::solver::solve_cmd(
            &ids,
            all,
            file.as_deref(),
            &sets,
            svg.as_deref(),
            out.format(),
            lang,
        ),
        Command::Key { sets, out } => cli::solver::key(&sets, out.format(), lang),
        Command::Quiz(args) => cli::quiz::quiz(&args, lang),
        Command::Check {
            id,
            answers,
            seed,
            variant,
            sets,
        } => cli::quiz::check_cmd(&id, &answers, &sets, seed.zip(variant), lang),
        Command::Calc {
            formula,
            args,
            list,
            out,
        } => cli::solver::calc_cmd(formula.as_deref(), &args, list, out.format(), lang),
        Command::Trace {
            scene,
            output,
            width,
            height,
            depth,
            samples,
            threads,
            max_rays,
            quiet,
            stats,
            explain,
            svg,
            out,
        } => cli::trace::run(&cli::trace::Args {
            scene,
            output,
            width,
            height,
            depth,
            samples,
            threads,
            max_rays,
            quiet,
            stats,
            explain,
            svg,
            format: out.format(),
            lang,
        }),
        Command::Completions { shell } => {
            let mut buf = Vec::new();
            clap_complete::generate(
                shell,
                &mut <Cli as clap::CommandFactory>::command(),
                "luz",
                &mut buf,
            );
            Ok(String::from_utf8_lossy(&buf).into_owned())
        }
        Command::Study {
            what:
                Study::Intersect {
                    batch,
                    reps,
                    format,
                },
        } => cli::study::intersect(batch as usize, reps as usize, format, lang),
        Command::Study {
            what: Study::Fresnel(a),
        } => cli::study::family("fresnel", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Local(a),
        } => cli::study::family("local", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Sphere(a),
        } => cli::study::family("sphere", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Triangle(a),
        } => cli::study::family("triangle", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Quadric(a),
        } => cli::study::family("quadric", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Implicit(a),
        } => cli::study::family("implicit", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Radiosity(a),
        } => cli::study::family("radiosity", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Shading(a),
        } => cli::study::family("shading", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Shadows(a),
        } => cli::study::family("shadows", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what: Study::Tracer(a),
        } => cli::study::family("tracer", a.format, a.chart.as_deref(), a.quick, lang),
        Command::Study {
            what:
                Study::Advise {
                    scene,
                    tolerance,
                    format,
                },
        } => cli::study::advise(&scene, tolerance, format, lang),
        Command::Study {
            what: Study::All { out, quick },
        } => cli::study::all(&out, quick, lang),
        Command::Study {
            what: Study::Hemicube { resolution, svg },
        } => cli::study::hemicube(resolution, &svg, lang),
        Command::Study {
            what:
                Study::RadiosityRoom {
                    room,
                    subdivisions,
                    resolutions,
                    reps,
                    format,
                    chart,
                },
        } => cli::study::radiosity(
            &room,
            &subdivisions,
            &resolutions,
            reps as usize,
            format,
            chart.as_deref(),
            lang,
        ),
        Command::Radiosity {
            room,
            form_factors,
            resolution,
            order,
            solver,
            subdivision,
            tolerance,
            max_iterations,
            format,
            output,
            exposure,
            width,
            height,
            samples,
            max_memory,
            adaptive,
        } => {
            let checked = cli::positive_flag("--tolerance", tolerance)
                .and_then(|_| {
                    max_memory
                        .map(|m| cli::positive_flag("--max-memory", m))
                        .transpose()
                })
                .and_then(|_| {
                    exposure
                        .map(|e| cli::positive_flag("--exposure", e))
                        .transpose()
                });
            if let Err(failure) = checked {
                Err(failure)
            } else {
                cli::radiosity::run(&cli::radiosity::Args {
                    room,
                    method: match form_factors {
                        FfMethod::Auto => cli::radiosity::MethodChoice::Auto { order, resolution },
                        FfMethod::Exact => cli::radiosity::MethodChoice::Given(
                            luz::radiosity::FormFactorMethod::Exact { order },
                        ),
                        FfMethod::Hemicube => cli::radiosity::MethodChoice::Given(
                            luz::radiosity::FormFactorMethod::Hemicube { resolution },
                        ),
                    },
                    solver: match solver {
                        SolverArg::Jacobi => luz::radiosity::Solver::Jacobi,
                        SolverArg::GaussSeidel => luz::radiosity::Solver::GaussSeidel,
                        SolverArg::Progressive => luz::radiosity::Solver::Progressive,
                    },
                    subdivision,
                    tolerance,
                    max_iterations: usize::try_from(max_iterations).unwrap_or(usize::MAX),
                    format,
                    output,
                    exposure,
                    width,
                    height,
                    samples,
                    max_memory_gib: max_memory,
                    adaptive,
                    lang,
                })
            }
        }
    };
    match result {
        Ok(text) => {
            // A closed pipe (`luz key | head`) is not an error of ours: stop quietly. Any other
            // failure to write (a full disk, /dev/full) is reported, with exit code 1.
            use std::io::Write;
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    let message = match lang {
                        luz::report::Lang::En => format!("cannot write the output: {e}"),
                        luz::report::Lang::Pt => {
                            let why = match e.kind() {
                                std::io::ErrorKind::StorageFull => "sem espaço no dispositivo",
                                std::io::ErrorKind::PermissionDenied => "permissão negada",
                                _ => "erro de entrada e saída",
                            };
                            let code = e
                                .raw_os_error()
                                .map_or(String::new(), |c| format!(" (erro {c} do sistema)"));
                            format!("não foi possível escrever a saída: {why}{code}")
                        }
                    };
                    eprintln!("luz: {message}");
                    ExitCode::from(1)
                }
                _ if cli::quiz::WRONG_ANSWER.load(std::sync::atomic::Ordering::Relaxed) => {
                    ExitCode::from(1)
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(failure) => {
            eprintln!("luz: {}", failure.message(lang));
            ExitCode::from(2)
        }
    }
}
