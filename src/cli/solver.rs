//! `luz list`, `luz solve`, `luz key` and `luz calc`: the solver's commands.

use super::Failure;
use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::solver::exercise::Exercise;
use luz::solver::{builtin, calc, ids, solve};
use std::io::IsTerminal;

/// The language: the flag if given, else the locale variables as POSIX ranks them
/// ([`Lang::from_locale_vars`]: the first of LC_ALL, LC_MESSAGES, LANG that is set decides).
pub fn language(flag: Option<Lang>) -> Lang {
    flag.unwrap_or_else(|| {
        let [a, b, c] = ["LC_ALL", "LC_MESSAGES", "LANG"].map(|v| std::env::var(v).ok());
        Lang::from_locale_vars([a.as_deref(), b.as_deref(), c.as_deref()])
    })
}

fn bold(format: Format) -> bool {
    format == Format::Text && std::io::stdout().is_terminal()
}

/// `luz list`.
pub fn list(lang: Lang) -> Result<String, Failure> {
    let mut out = String::new();
    for id in ids() {
        let e = builtin(id)?;
        out += &format!("{:<5} §{:<4} {}\n", e.id, e.section, e.title.get(lang));
    }
    Ok(out)
}

/// `luz solve`.
pub fn solve_cmd(
    ids_given: &[String],
    all: bool,
    file: Option<&std::path::Path>,
    sets: &[String],
    svg: Option<&std::path::Path>,
    format: Format,
    lang: Lang,
) -> Result<String, Failure> {
    let svg = svg
        .map(|p| super::OutputFile::check_svg("--svg", p))
        .transpose()?;
    let mut exercises: Vec<Exercise> = Vec::new();
    if let Some(path) = file {
        if !ids_given.is_empty() || all {
            return Err(Failure::new(
                "--file solves the file's exercise; give no ids and no --all with it",
                "--file resolve o exercício do arquivo; não dê ids nem --all com ele",
            ));
        }
        let text = super::read_input(
            ("exercise file", "o arquivo de exercício"),
            path,
            super::MAX_JSON_BYTES,
        )?;
        exercises.push(Exercise::from_json(&text).map_err(|e| Failure::in_file(path, e))?);
    } else if all {
        if !ids_given.is_empty() {
            return Err(Failure::new(
                "give either exercise ids or --all, not both",
                "dê ids de exercícios ou --all, não ambos",
            ));
        }
        for id in ids() {
            exercises.push(builtin(id)?);
        }
    } else if ids_given.is_empty() {
        let (first, last) = (ids()[0], ids()[21]);
        return Err(Failure::new(
            format!(
                "which exercise? give one or more ids ({first} … {last}), --all, or --file F.json"
            ),
            format!(
                "qual exercício? dê um ou mais ids ({first} … {last}), --all, ou --file F.json"
            ),
        ));
    } else {
        for id in ids_given {
            exercises.push(builtin(id)?);
        }
    }
    apply_sets(&mut exercises, sets, lang)?;
    let solutions = exercises
        .iter()
        .map(|e| solve(e, lang))
        .collect::<luz::Result<Vec<_>>>()?;
    let text = render(&solutions, format, lang, bold(format))?;
    if let Some(out) = svg {
        let [s] = solutions.as_slice() else {
            return Err(Failure::new(
                "--svg draws one exercise's figure: give one exercise",
                "--svg desenha a figura de um exercício: dê um só exercício",
            ));
        };
        let figure = luz::figure::exercise_figure(s, lang).ok_or_else(|| {
            let with = luz::figure::WITH_FIGURES.join(", ");
            let id = s.id.clone();
            Failure::by(move |l| match l {
                Lang::En => format!(
                    "--svg: exercise {id} has no figure here (the exercises with one: {with})"
                ),
                Lang::Pt => {
                    format!("--svg: o exercício {id} não tem figura aqui (os que têm: {with})")
                }
            })
        })?;
        super::write_atomically(&out, figure.as_bytes())?;
    }
    Ok(text)
}

/// Applies `--set` values: `NAME=VALUE` when there is one exercise, `ID:NAME=VALUE` (as
/// `6.8:D=10`) for one of several. Errors name the `--set` and what is expected.
pub(crate) fn apply_sets(
    exercises: &mut [Exercise],
    sets: &[String],
    lang: Lang,
) -> Result<(), Failure> {
    for s in sets {
        let (target, assignment) = match s.split_once(':') {
            Some((id, rest)) if !id.contains('=') => (Some(id.trim()), rest),
            _ => (None, s.as_str()),
        };
        let (k, v) = assignment.split_once('=').ok_or_else(|| {
            Failure::new(
                format!("--set {s:?}: expected NAME=VALUE (or ID:NAME=VALUE)"),
                format!("--set {s:?}: esperado NOME=VALOR (ou ID:NOME=VALOR)"),
            )
        })?;
        let e = match target {
            Some(id) => exercises.iter_mut().find(|e| e.id == id).ok_or_else(|| {
                Failure::new(
                    format!("--set {s}: exercise {id} is not among those solved"),
                    format!("--set {s}: o exercício {id} não está entre os resolvidos"),
                )
            })?,
            None if exercises.len() == 1 => &mut exercises[0],
            None => {
                return Err(Failure::new(
                    format!("--set {s}: with several exercises, name it: ID:{s} (as 6.8:D=10)"),
                    format!("--set {s}: com vários exercícios, diga qual: ID:{s} (como 6.8:D=10)"),
                ));
            }
        };
        e.set_in(k.trim(), v, lang)?;
    }
    Ok(())
}

/// `luz key`: the answer key of all 22 exercises, with `--set ID:NAME=VALUE` changes.
pub fn key(sets: &[String], format: Format, lang: Lang) -> Result<String, Failure> {
    // The key is `solve --all`: every built-in exercise, with the changes asked for.
    solve_cmd(&[], true, None, sets, None, format, lang)
}

/// `luz calc`.
pub fn calc_cmd(
    formula: Option<&str>,
    args: &[String],
    list: bool,
    format: Format,
    lang: Lang,
) -> Result<String, Failure> {
    if list {
        let mut out = String::new();
        for (name, description, params) in calc::formulas(lang) {
            out += &format!(
                "{name:<20} {description}\n{:<20} {}\n",
                "",
                params.join(" ")
            );
        }
        return Ok(out);
    }
    let name = formula.ok_or_else(|| {
        let names: Vec<&str> = calc::formulas(lang).iter().map(|f| f.0).collect();
        let names = names.join(", ");
        Failure::new(
            format!("which formula? one of {names} (or --list)"),
            format!("qual fórmula? uma de {names} (ou --list)"),
        )
    })?;
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let s = calc::calc(name, &refs, lang)?;
    Ok(render(&[s], format, lang, bold(format))?)
}
