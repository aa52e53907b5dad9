//! `luz study intersect`: speed against accuracy of the intersection methods.

use super::{Failure, Format, OutputFile, write_atomically};
use luz::study::table::Table;
use luz::study::{CASES, IntersectStudy, Verdict, study_intersect};
use std::fmt::Write;

/// Runs the study and formats it.
pub fn intersect(batch: usize, reps: usize, format: Format) -> Result<String, Failure> {
    let study = study_intersect(batch, reps);
    match format {
        Format::Json => Ok(serde_json::to_string_pretty(&study)? + "\n"),
        Format::Text => Ok(text(&study)),
    }
}

fn verdict(v: &Verdict) -> String {
    match v {
        Verdict::Correct { relative_error } if *relative_error == 0.0 => "ok".into(),
        Verdict::Correct { relative_error } => format!("ok {relative_error:.0e}"),
        Verdict::WrongRoot { relative_error } => format!("WRONG {relative_error:.1e}"),
        Verdict::FalseHit => "FALSE HIT".into(),
        Verdict::FalseMiss => "FALSE MISS".into(),
        Verdict::Cracks { count, of } => format!("{count}/{of}"),
    }
}

fn text(study: &IntersectStudy) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Intersection methods: median ns per test ({} rays × {} timed batches, after a warm-up),\n\
         and the verdict on each stress case (relative error of t where there is a hit).\n",
        study.batch, study.reps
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
                "{:<16} {:>4} {:>9.2}",
                r.method, r.precision, r.ns_per_test
            );
            for c in &r.cases {
                let _ = write!(out, " {:>13}", verdict(&c.verdict));
            }
            let _ = writeln!(out);
        }
        let _ = writeln!(out);
    }
    if let Some(ratio) = study.ratio("robust", "naive", "f64") {
        let _ = writeln!(out, "robust / naive (f64): {ratio:.2}×");
    }
    if let Some(ratio) = study.ratio("robust", "naive", "f32") {
        let _ = writeln!(out, "robust / naive (f32): {ratio:.2}×");
    }
    let _ = writeln!(out, "\nCases:");
    for (name, what) in CASES {
        let _ = writeln!(out, "  {name:<14} {what}");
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
) -> Result<String, Failure> {
    use luz::radiosity::{FormFactorMethod, RoomSpec};
    if let Some(p) = chart_path
        && !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        return Err(Failure::new(
            format!("--chart {}: the chart is an SVG file (.svg)", p.display()),
            format!("--chart {}: o gráfico é um arquivo SVG (.svg)", p.display()),
        ));
    }
    let chart_file = chart_path
        .map(|p| OutputFile::check("--chart", p))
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
    let _ = writeln!(
        out,
        "Radiosity of {}: median wall-clock seconds of {reps} run(s), {} threads\n",
        room.display(),
        rayon::current_num_threads()
    );
    let _ = writeln!(
        out,
        "{:>11} {:>8} {:<14} {:>10} {:>22} {:>22} {:>22}",
        "subdivision",
        "patches",
        "form factors",
        "seconds",
        "jacobi s (sweeps)",
        "gauss-seidel s (sweeps)",
        "progressive s (shots)"
    );
    for r in &rows {
        let cell = |k: usize| {
            let s = &r.solvers[k];
            format!(
                "{:.3} ({})",
                s.seconds,
                s.iterations
                    .iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join("/")
            )
        };
        let _ = writeln!(
            out,
            "{:>11} {:>8} {:<14} {:>10.3} {:>22} {:>22} {:>22}",
            r.subdivision,
            r.patches,
            r.form_factors,
            r.seconds_form_factors,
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
) -> Result<String, Failure> {
    if let Some(p) = chart_path
        && !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        return Err(Failure::new(
            format!("--chart {}: the chart is an SVG file (.svg)", p.display()),
            format!("--chart {}: o gráfico é um arquivo SVG (.svg)", p.display()),
        ));
    }
    let chart_file = chart_path
        .map(|p| OutputFile::check("--chart", p))
        .transpose()?;
    let table = run_family(name, quick)?;
    if let Some(file) = chart_file {
        write_atomically(&file, chart(&table)?.as_bytes())?;
    }
    Ok(match format {
        TableFormat::Text => table.to_text(),
        TableFormat::Json => serde_json::to_string_pretty(&table)? + "\n",
        TableFormat::Csv => table.to_csv(false),
    })
}

/// `luz study all --out DIR`: FAMILY.csv and FAMILY.svg for every family.
pub fn all(out: &std::path::Path, quick: bool) -> Result<String, Failure> {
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
        summary += &format!("{:<10} {}\n", f.name, f.what);
        for finding in &table.findings {
            summary += &format!("           - {finding}\n");
        }
    }
    Ok(summary)
}

/// `luz study advise SCENE`.
pub fn advise(
    scene: &std::path::Path,
    tolerance: f64,
    format: TableFormat,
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
        TableFormat::Text => table.to_text(),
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
    if !svg
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        return Err(Failure::new(
            format!("--svg {}: the figure is an SVG file (.svg)", svg.display()),
            format!("--svg {}: a figura é um arquivo SVG (.svg)", svg.display()),
        ));
    }
    let out = OutputFile::check("--svg", svg)?;
    let h = luz::radiosity::hemicube::Hemicube::new(resolution)
        .map_err(|e| Failure::by(|l| format!("--resolution {resolution}: {}", e.message(l))))?;
    write_atomically(&out, luz::figure::hemicube_cells(&h, lang).as_bytes())?;
    Ok(String::new())
}
