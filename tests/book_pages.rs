//! The book's exercise pages are what `luz solve ID --format markdown --lang en` prints. This
//! test fails when a committed page differs from the solver's output; regenerate the pages with
//! `LUZ_BLESS=1 cargo test --test book_pages`.

use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::solver::{builtin, ids, solve};
use std::path::PathBuf;

fn page(id: &str) -> String {
    render(
        &[solve(&builtin(id).unwrap(), Lang::En).unwrap()],
        Format::Markdown,
        Lang::En,
        false,
    )
    .unwrap()
}

fn path(id: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("book/src/exercises/{id}.md"))
}

#[test]
fn committed_pages_match_the_solver() {
    let bless = std::env::var_os("LUZ_BLESS").is_some();
    let mut stale = Vec::new();
    for id in ids() {
        let want = page(id);
        let p = path(id);
        if bless {
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(&p, &want).unwrap();
        } else if std::fs::read_to_string(&p).ok().as_deref() != Some(want.as_str()) {
            stale.push(id);
        }
    }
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
