//! Snapshots of the text of a few solutions (insta): a change in wording or numbers shows up
//! as a reviewable diff. Update deliberately with `INSTA_UPDATE=always cargo test --test snapshots`.

use luz::report::Lang;
use luz::report::render::{Format, render};
use luz::solver::{builtin, solve};

fn text(id: &str, lang: Lang) -> String {
    render(
        &[solve(&builtin(id).unwrap(), lang).unwrap()],
        Format::Text,
        lang,
        false,
    )
    .unwrap()
}

#[test]
fn exercise_6_1_en() {
    insta::assert_snapshot!(text("6.1", Lang::En));
}

#[test]
fn exercise_6_5_pt() {
    insta::assert_snapshot!(text("6.5", Lang::Pt));
}

#[test]
fn exercise_6_11_en() {
    insta::assert_snapshot!(text("6.11", Lang::En));
}

#[test]
fn exercise_6_19_en() {
    insta::assert_snapshot!(text("6.19", Lang::En));
}
