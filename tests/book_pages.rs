//! The book's exercise pages are what `luz solve ID --format markdown --lang en` prints, with
//! the exercise's figure (what `luz solve ID --svg F.svg` draws) after the statement. This test
//! fails when a committed page or figure differs from the solver's output; regenerate them with
//! `LUZ_BLESS=1 cargo test --test book_pages`.

use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::solver::{builtin, ids, solve};
use std::path::PathBuf;

fn page(id: &str) -> (String, Option<String>) {
    let s = solve(&builtin(id).unwrap(), Lang::En).unwrap();
    let text = render(std::slice::from_ref(&s), Format::Markdown, Lang::En, false).unwrap();
    let Some(svg) = luz::figure::exercise_figure(&s, Lang::En) else {
        return (text, None);
    };
    // The figure after the statement (the page's first quoted paragraph).
    let at = text
        .find("\n> ")
        .and_then(|i| text[i + 1..].find("\n\n").map(|j| i + 1 + j + 2));
    let image = format!("![Figure of exercise {id}](../images/exercises/{id}.svg)\n\n");
    let page = match at {
        Some(k) => format!("{}{image}{}", &text[..k], &text[k..]),
        None => format!("{text}\n{image}"),
    };
    (page, Some(svg))
}

fn figure_path(id: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("book/src/images/exercises/{id}.svg"))
}

fn path(id: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("book/src/exercises/{id}.md"))
}

#[test]
fn committed_pages_match_the_solver() {
    let bless = std::env::var_os("LUZ_BLESS").is_some();
    let mut stale = Vec::new();
    let mut figures = 0;
    for id in ids() {
        let (want, svg) = page(id);
        let p = path(id);
        if bless {
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(&p, &want).unwrap();
        } else if std::fs::read_to_string(&p).ok().as_deref() != Some(want.as_str()) {
            stale.push(id);
        }
        let f = figure_path(id);
        match svg {
            Some(svg) if bless => {
                std::fs::create_dir_all(f.parent().unwrap()).unwrap();
                std::fs::write(&f, &svg).unwrap();
                figures += 1;
            }
            Some(svg) => {
                figures += 1;
                if std::fs::read_to_string(&f).ok().as_deref() != Some(svg.as_str()) {
                    stale.push(id);
                }
            }
            None => assert!(
                !f.exists(),
                "{id} has no figure, but {} is there",
                f.display()
            ),
        }
    }
    assert_eq!(
        figures,
        luz::figure::WITH_FIGURES.len(),
        "every figure is on its page"
    );
    assert!(
        stale.is_empty(),
        "book pages differ from the solver for {stale:?}: run LUZ_BLESS=1 cargo test --test book_pages"
    );
}

#[test]
fn summary_lists_every_page() {
    let summary = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("book/src/SUMMARY.md"),
    )
    .unwrap();
    for id in ids() {
        assert!(
            summary.contains(&format!("(exercises/{id}.md)")),
            "SUMMARY.md lacks {id}"
        );
    }
}

/// No page of the book holds a control character (other than the line feed): a LaTeX command
/// written in an ordinary Rust or Python string (`"\theta"`, `"\frac"`, `"\vec"`) turns into a
/// tab, a form feed or a vertical tab and renders as garbage. The exercise pages in every
/// language and format the solver prints are checked too.
#[test]
fn no_page_holds_a_control_character() {
    fn walk(dir: &std::path::Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p
                .extension()
                .is_some_and(|x| x == "md" || x == "svg" || x == "csv")
            {
                out.push(p);
            }
        }
    }
    let bad = |text: &str| text.chars().find(|c| c.is_control() && *c != '\n');
    let mut files = Vec::new();
    walk(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("book/src"),
        &mut files,
    );
    assert!(files.len() > 30, "{} pages", files.len());
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        if let Some(c) = bad(&text) {
            let line = text.lines().position(|l| l.contains(c)).unwrap() + 1;
            panic!("{}:{line}: control character {:?}", f.display(), c);
        }
    }
    for id in ids() {
        for lang in [Lang::En, Lang::Pt] {
            let solution = solve(&builtin(id).unwrap(), lang).unwrap();
            for format in [Format::Text, Format::Markdown, Format::Latex, Format::Json] {
                let text = render(std::slice::from_ref(&solution), format, lang, false).unwrap();
                assert_eq!(bad(&text), None, "{id} {lang:?} {format:?}");
            }
        }
    }
}

/// The hemicube figure of the radiosity chapter is what `luz study hemicube --resolution 16`
/// draws (regenerate with `LUZ_BLESS=1`).
#[test]
fn the_hemicube_figure_matches_the_library() {
    let h = luz::radiosity::hemicube::Hemicube::new(16).unwrap();
    let want = luz::figure::hemicube_cells(&h, Lang::En);
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("book/src/images/hemicube.svg");
    if std::env::var_os("LUZ_BLESS").is_some() {
        std::fs::write(&p, &want).unwrap();
    }
    assert_eq!(
        std::fs::read_to_string(&p).ok().as_deref(),
        Some(want.as_str()),
        "{} differs from the library's: run LUZ_BLESS=1 cargo test --test book_pages",
        p.display()
    );
}

/// The tracer chapter's ray-tree figure is what `luz trace exercises/scenes/four-spheres.json
/// --explain 400,400 --svg F.svg` draws (regenerate with `LUZ_BLESS=1`).
#[test]
fn the_ray_tree_figure_matches_the_tracer() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("exercises/scenes/four-spheres.json")).unwrap();
    let scene = luz::trace::scene::SceneSpec::from_json(&text)
        .unwrap()
        .build()
        .unwrap();
    let want = scene.explain_svg(400, 400, None, Lang::En).unwrap();
    let p = root.join("book/src/images/ray-tree.svg");
    if std::env::var_os("LUZ_BLESS").is_some() {
        std::fs::write(&p, &want).unwrap();
    }
    assert_eq!(
        std::fs::read_to_string(&p).ok().as_deref(),
        Some(want.as_str()),
        "{} differs from the tracer's: run LUZ_BLESS=1 cargo test --test book_pages",
        p.display()
    );
}
