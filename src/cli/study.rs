//! `luz study intersect`: speed against accuracy of the intersection methods.

use super::{Failure, Format, OutputFile, write_atomically};
use luz::report::Lang;
use luz::study::table::Table;
use luz::study::{CASES, IntersectStudy, Verdict, study_intersect};
use std::fmt::Write;

/// Runs the study and formats it.
pub fn intersect(batch: usize, reps: usize, format: Format, lang: Lang) -> Result<String, Failure> {
    let study = study_intersect(batch, reps);
    match format {
        Format::Json => Ok(serde_json::to_string_pretty(&study)? + "\n"),
        Format::Text => Ok(text(&study, lang)),
    }
}

fn verdict(v: &Verdict, l: Lang) -> String {
    match v {
        Verdict::Correct { relative_error } if *relative_error == 0.0 => "ok".into(),
        Verdict::Correct { relative_error } => format!("ok {}", l.num_to(*relative_error, 1)),
        Verdict::WrongRoot { relative_error } => format!(
            "{} {}",
            l.pick("WRONG", "ERRADO"),
            l.num_to(*relative_error, 2)
        ),
        Verdict::FalseHit => l.pick("FALSE HIT", "FALSO ACERTO").into(),
        Verdict::FalseMiss => l.pick("FALSE MISS", "FALSA FALHA").into(),
        Verdict::Cracks { count, of } => format!("{count}/{of}"),
    }
}

fn text(study: &IntersectStudy, lang: Lang) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}\n",
        match lang {
            Lang::En => format!(
                "Intersection methods: median ns per test ({} rays × {} timed batches, after a warm-up),\n\
                 and the verdict on each stress case (relative error of t where there is a hit).",
                study.batch, study.reps
            ),
            Lang::Pt => format!(
                "Métodos de interseção: mediana de ns por teste ({} raios × {} lotes cronometrados, após um aquecimento),\n\
                 e o veredito em cada caso de estresse (erro relativo de t onde há interseção).",
                study.batch, study.reps
            ),
        }
    );
    for family in ["sphere", "triangle", "quadric"] {
        let rows: Vec<_> = study.rows.iter().filter(|r| r.family == family).collect();
        let Some(first) = rows.first() else { continue };
        let cases: Vec<&str> = first.cases.iter().map(|c| c.case).collect();
        let _ = write!(out, "{:<16} {:>4} {:>9}", family, "", "ns/test");
        for c in &cases {
            let _ = write!(out, " {c:>13}");
        }
        let _ = writeln!(out);
        for r in rows {
            let _ = write!(
                out,
                "{:<16} {:>4} {:>9}",
                r.method,
                r.precision,
                lang.num_to(r.ns_per_test, 4)
            );
            for c in &r.cases {
                let _ = write!(out, " {:>13}", verdict(&c.verdict, lang));
            }
            let _ = writeln!(out);
        }
        let _ = writeln!(out);
    }
    for precision in ["f64", "f32"] {
        if let Some(ratio) = study.ratio("robust", "naive", precision) {
            let _ = writeln!(
                out,
                "robust / naive ({precision}): {}×",
                lang.num_to(ratio, 3)
            );
        }
    }
    let _ = writeln!(out, "\n{}", lang.pick("Cases:", "Casos:"));
    for (name, en, pt) in CASES {
        let _ = writeln!(out, "  {name:<14} {}", lang.pick(en, pt));
    }
    out
}

/// `luz study radiosity ROOM`: form factors and solvers at two subdivisions and two hemicube
/// resolutions.
pub fn radiosity(
    room: &std::path::Path,
    subdivisions: &[usize],
    resolutions: &[usize],
    reps: usize,
    format: Format,
    chart_path: Option<&std::path::Path>,
    lang: Lang,
) -> Result<String, Failure> {
    use luz::radiosity::{FormFactorMethod, RoomSpec};
    let chart_file = chart_path
        .map(|p| OutputFile::check_svg("--chart", p))
        .transpose()?;
    let text = super::read_input(
        ("room file", "o arquivo da sala"),
        room,
        super::MAX_JSON_BYTES,
    )?;
    let spec = RoomSpec::from_json(&text).map_err(|e| Failure::in_file(room, e))?;
    let methods: Vec<FormFactorMethod> = resolutions
        .iter()
        .map(|&resolution| FormFactorMethod::Hemicube { resolution })
        .collect();
    let rows = luz::study::study_radiosity(&spec, subdivisions, &methods, reps)
        .map_err(|e| Failure::in_file(room, e))?;
    if let Some(file) = chart_file {
        write_atomically(
            &file,
            chart(&luz::study::radiosity_room_table(&rows))?.as_bytes(),
        )?;
    }
    if format == Format::Json {
        return Ok(serde_json::to_string_pretty(&rows)? + "\n");
    }
    let mut out = String::new();
    let threads = rayon::current_num_threads();
    let _ = writeln!(
        out,
        "{}\n",
        match lang {
            Lang::En => format!(
                "Radiosity of {}: median wall-clock seconds of {reps} run(s), {threads} threads",
                room.display()
            ),
            Lang::Pt => format!(
                "Radiosidade de {}: mediana dos segundos de relógio de {reps} execução(ões), {threads} linhas de execução",
                room.display()
            ),
        }
    );
    let fixed = |x: f64| {
        let t = format!("{x:.3}");
        if lang == Lang::Pt {
            t.replace('.', ",")
        } else {
            t
        }
    };
    let _ = writeln!(
        out,
        "{:>11} {:>8} {:<14} {:>10} {:>22} {:>22} {:>22}",
        lang.pick("subdivision", "subdivisão"),
        lang.pick("patches", "retalhos"),
        lang.pick("form factors", "fatores de forma"),
        lang.pick("seconds", "segundos"),
        lang.pick("jacobi s (sweeps)", "jacobi s (varreduras)"),
        lang.pick("gauss-seidel s (sweeps)", "gauss-seidel s (varreduras)"),
        lang.pick("progressive s (shots)", "progressivo s (disparos)")
    );
    for r in &rows {
        let cell = |k: usize| {
            let s = &r.solvers[k];
            format!(
                "{} ({})",
                fixed(s.seconds),
                s.iterations
                    .iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join("/")
            )
        };
        let _ = writeln!(
            out,
            "{:>11} {:>8} {:<14} {:>10} {:>22} {:>22} {:>22}",
            r.subdivision,
            r.patches,
            r.form_factors,
            fixed(r.seconds_form_factors),
            cell(0),
            cell(1),
            cell(2)
        );
    }
    Ok(out)
}

/// The formats of a family's table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TableFormat {
    /// Aligned columns and the findings.
    Text,
    /// The table as JSON (columns, rows, charts, findings).
    Json,
    /// Comma-separated values, a header of column names.
    Csv,
}

fn run_family(name: &str, quick: bool) -> Result<Table, Failure> {
    let f = luz::study::family(name).ok_or_else(|| {
        Failure::new(
            format!("no study family {name:?}"),
            format!("não há a família {name:?}"),
        )
    })?;
    Ok((f.run)(luz::study::repetitions(quick)))
}

fn chart(table: &Table) -> Result<String, Failure> {
    luz::study::chart::svg(table).map_err(|e| {
        Failure::new(
            format!("cannot draw the chart: {e}"),
            format!("não foi possível desenhar o gráfico: {e}"),
        )
    })
}

/// `luz study FAMILY`: the family's table, and its chart with `--chart`.
pub fn family(
    name: &str,
    format: TableFormat,
    chart_path: Option<&std::path::Path>,
    quick: bool,
    lang: Lang,
) -> Result<String, Failure> {
    let chart_file = chart_path
        .map(|p| OutputFile::check_svg("--chart", p))
        .transpose()?;
    let table = run_family(name, quick)?;
    if let Some(file) = chart_file {
        write_atomically(&file, chart(&table)?.as_bytes())?;
    }
    Ok(match format {
        TableFormat::Text => table.to_text(lang),
        TableFormat::Json => serde_json::to_string_pretty(&table)? + "\n",
        TableFormat::Csv => table.to_csv(false),
    })
}

/// `luz study all --out DIR`: FAMILY.csv and FAMILY.svg for every family.
pub fn all(out: &std::path::Path, quick: bool, lang: Lang) -> Result<String, Failure> {
    std::fs::create_dir_all(out).map_err(|e| {
        let why = luz::report::messages::io_problem(&e);
        Failure::by(|l| {
            format!(
                "{} {}: {}",
                l.pick("cannot create", "não foi possível criar"),
                out.display(),
                why.get(l)
            )
        })
    })?;
    let mut summary = String::new();
    // Every file is checked before the first family runs.
    let files = luz::study::FAMILIES
        .iter()
        .map(|f| {
            let file =
                |ext: &str| OutputFile::check("--out", &out.join(format!("{}.{ext}", f.name)));
            Ok((file("csv")?, file("svg")?))
        })
        .collect::<Result<Vec<_>, Failure>>()?;
    for (f, (csv, svg)) in luz::study::FAMILIES.iter().zip(&files) {
        let table = (f.run)(luz::study::repetitions(quick));
        write_atomically(csv, table.to_csv(false).as_bytes())?;
        write_atomically(svg, chart(&table)?.as_bytes())?;
        summary += &format!(
            "{:<10} {}\n",
            f.name,
            lang.pick(table.title, table.title_pt)
        );
        for finding in &table.findings {
            summary += &format!("           - {}\n", finding.get(lang));
        }
    }
    Ok(summary)
}

/// `luz study advise SCENE`.
pub fn advise(
    scene: &std::path::Path,
    tolerance: f64,
    format: TableFormat,
    lang: Lang,
) -> Result<String, Failure> {
    super::positive_flag("--tolerance", tolerance)?;
    let text = super::read_input(
        ("scene file", "o arquivo da cena"),
        scene,
        super::MAX_JSON_BYTES,
    )?;
    let spec =
        luz::trace::scene::SceneSpec::from_json(&text).map_err(|e| Failure::in_file(scene, e))?;
    let meshes = super::trace::read_meshes(&spec, scene)?;
    spec.build_with_meshes(&meshes)
        .map_err(|e| Failure::in_file(scene, e))?;
    let table = luz::study::advise::advise(&spec, tolerance, luz::study::repetitions(true));
    Ok(match format {
        TableFormat::Text => table.to_text(lang),
        TableFormat::Json => serde_json::to_string_pretty(&table)? + "\n",
        TableFormat::Csv => table.to_csv(false),
    })
}

/// `luz study hemicube --svg F.svg`: the cells of a hemicube of `resolution`, coloured by ΔF.
pub fn hemicube(
    resolution: usize,
    svg: &std::path::Path,
    lang: luz::report::Lang,
) -> Result<String, Failure> {
    let out = OutputFile::check_svg("--svg", svg)?;
    let h = luz::radiosity::hemicube::Hemicube::new(resolution)
        .map_err(|e| Failure::by(|l| format!("--resolution {resolution}: {}", e.message(l))))?;
    write_atomically(&out, luz::figure::hemicube_cells(&h, lang).as_bytes())?;
    Ok(String::new())
}
