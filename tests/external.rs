//! Checks that need tools outside Rust: pdflatex and pdffonts (TeX Live, poppler), pandoc,
//! mdBook, Chromium, and Node with the gift-pegjs parser. They are `#[ignore]`d so that `cargo test` needs only Rust; `.ci/run` installs the
//! tools (pinned Debian packages, and mdBook from crates.io) and runs them with
//! `cargo test --test external -- --ignored`. A missing tool fails the test: none of them
//! passes by skipping.

use luz::report::render::{Format, render};
use luz::report::{Lang, Solution};
use luz::solver::{answer_key, calc::calc, solve};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Compiles `dir/name.tex` with pdflatex, stopping at the first error.
fn pdflatex(dir: &Path, name: &str) -> String {
    run(
        dir,
        "pdflatex",
        &[
            "-interaction=nonstopmode",
            "-halt-on-error",
            &format!("{name}.tex"),
        ],
    )
}

fn run(dir: &Path, program: &str, args: &[&str]) -> String {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| {
            panic!("{program} is needed for this check (.ci/run installs it): {e}")
        });
    assert!(
        out.status.success(),
        "{program} {args:?} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("luz-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Everything the checks render: the key, and the calculator's structured outputs.
fn everything(lang: Lang) -> Vec<Solution> {
    let mut all = answer_key(lang).unwrap();
    let phong = [
        "N=0,0,1", "L=1,1,1", "V=0,1,1", "kd=0.6", "ks=0.3", "n=10", "I=1",
    ];
    all.push(calc("phong", &phong, lang).unwrap());
    all.push(
        calc(
            "quadric-hit",
            &["origin=-5,0,0", "dir=1,0,0", "shape=cylinder"],
            lang,
        )
        .unwrap(),
    );
    all
}

#[test]
#[ignore = "needs pdflatex and pdffonts; run by .ci/run"]
fn latex_key_compiles_with_vector_fonts_in_both_languages() {
    let dir = scratch("latex");
    for lang in [Lang::En, Lang::Pt] {
        let tex = render(&everything(lang), Format::Latex, lang, false).unwrap();
        let name = format!("key-{lang:?}");
        std::fs::write(dir.join(format!("{name}.tex")), tex).unwrap();
        pdflatex(&dir, &name);
        let fonts = run(&dir, "pdffonts", &[&format!("{name}.pdf")]);
        assert!(
            !fonts.contains("Type 3"),
            "bitmap fonts in the {lang:?} key:\n{fonts}"
        );
        assert!(fonts.contains("LMRoman"), "not Latin Modern:\n{fonts}");
        // The PDF copies as text: words whole, commands pasteable.
        let text = run(&dir, "pdftotext", &[&format!("{name}.pdf"), "-"]);
        let flux = lang.pick("flux", "fluxo");
        assert!(text.contains(flux), "{flux:?} does not copy out of the PDF");
        assert!(text.contains("--set"), "--set is not typeset verbatim");
        assert!(!text.contains("–set"), "--set became an en dash");
        // babel's shorthands are off: a closing quotation mark keeps the space after it.
        let quoted = lang.pick("candelas\" is read", "candelas\" é lido");
        assert!(text.contains(quoted), "{quoted:?} lost its space");
        let log = String::from_utf8_lossy(&std::fs::read(dir.join(format!("{name}.log"))).unwrap())
            .into_owned();
        assert!(
            !log.contains("Missing character"),
            "a character has no glyph"
        );
    }
}

#[test]
#[ignore = "needs pdflatex and pdftotext; run by .ci/run"]
fn quiz_sheets_compile_and_the_exam_matches_its_key() {
    use luz::quiz::{sheet, variants};
    let dir = scratch("quiz-latex");
    for lang in [Lang::En, Lang::Pt] {
        let q = variants(2027, 2, &luz::solver::ids(), lang).unwrap();
        let mut texts = Vec::new();
        for (name, which) in [
            ("exam", sheet::Sheet::Exam),
            ("key", sheet::Sheet::Key),
            ("solutions", sheet::Sheet::Solutions),
        ] {
            let name = format!("{name}-{lang:?}");
            std::fs::write(
                dir.join(format!("{name}.tex")),
                sheet::latex(&q, which, lang),
            )
            .unwrap();
            pdflatex(&dir, &name);
            let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap();
            assert!(
                !log.contains("Missing character"),
                "{name}: a character has no glyph"
            );
            texts.push(run(&dir, "pdftotext", &[&format!("{name}.pdf"), "-"]));
        }
        // The exam and the key print the same variants: each variant's heading, in order, in
        // both, on the exam's pages and the key's.
        let heading = lang.pick("Variant", "Variante");
        let headings = |t: &str| {
            t.lines()
                .map(|l| l.trim_start_matches('\u{c}')) // pdftotext's page breaks
                .filter(|l| l.starts_with(heading))
                .map(String::from)
                .collect::<Vec<_>>()
        };
        assert_eq!(headings(&texts[0]), headings(&texts[1]));
        assert_eq!(headings(&texts[0]).len(), 2);
        let tolerance = lang.pick("(± 0.005)", "(± 0,005)");
        assert!(texts[1].contains(tolerance), "the key's tolerances");
    }
}

/// The display-math blocks of a Markdown page, in order.
fn display_math(markdown: &str) -> Vec<String> {
    markdown
        .split("$$")
        .skip(1)
        .step_by(2)
        .map(|m| m.trim().to_string())
        .collect()
}

fn html_unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&amp;", "&")
}

#[test]
#[ignore = "needs pandoc; run by .ci/run"]
fn markdown_math_survives_pandoc_and_commonmark() {
    let dir = scratch("pandoc");
    for lang in [Lang::En, Lang::Pt] {
        let md = render(&everything(lang), Format::Markdown, lang, false).unwrap();
        std::fs::write(dir.join("key.md"), &md).unwrap();
        let want = display_math(&md);
        assert!(want.len() > 50, "{} display blocks", want.len());
        // pandoc's Markdown (tex_math_dollars) and GitHub-flavoured CommonMark with dollar
        // math: every block becomes display math, with its TeX intact.
        for from in ["markdown", "gfm+tex_math_dollars"] {
            let html = run(
                &dir,
                "pandoc",
                &[
                    "-f",
                    from,
                    "-t",
                    "html",
                    "--mathjax",
                    "--wrap=none",
                    "key.md",
                ],
            );
            let got: Vec<String> = html
                .split(r#"<span class="math display">\["#)
                .skip(1)
                .map(|m| {
                    html_unescape(m.split(r"\]</span>").next().unwrap())
                        .trim()
                        .to_string()
                })
                .collect();
            assert_eq!(got.len(), want.len(), "{from}: math blocks lost");
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(g, w, "{from} changed a formula");
            }
            assert!(!html.contains("$$"), "{from}: raw $$ left");
        }
        // Plain CommonMark (what mdBook's renderer does before MathJax reads the page): the
        // blocks must come through as text unchanged, with no backslash or emphasis eaten.
        let html = html_unescape(&run(
            &dir,
            "pandoc",
            &["-f", "commonmark", "-t", "html", "--wrap=none", "key.md"],
        ));
        for w in &want {
            assert!(html.contains(w.as_str()), "CommonMark changed {w:?}");
        }
    }
}

/// Every HTML page of a built book, with its path.
fn pages(dir: &Path) -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "html") {
                let text = std::fs::read_to_string(&p).unwrap();
                out.push((p, text));
            }
        }
    }
    out.sort();
    out
}

/// `text` without the elements named `tag` (their content too).
fn without(text: &str, tag: &str) -> String {
    let (open, close) = (format!("<{tag}"), format!("</{tag}>"));
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(&open) {
        out.push_str(&rest[..i]);
        match rest[i..].find(&close) {
            Some(j) => rest = &rest[i + j + close.len()..],
            None => return out,
        }
    }
    out + rest
}

/// The values of `attr="…"` in `text`.
fn attributes<'a>(text: &'a str, attr: &str) -> Vec<&'a str> {
    let key = format!(" {attr}=\"");
    text.match_indices(&key)
        .filter_map(|(i, _)| {
            let v = &text[i + key.len()..];
            v.find('"').map(|j| &v[..j])
        })
        .collect()
}

/// The book as a site that works offline: built by mdBook with mdbook-katex (both pinned in
/// .ci/run), every page's math is rendered to KaTeX's HTML at build time — no raw TeX
/// delimiter left outside code — no asset (stylesheet, script, image, font) is fetched from
/// outside the book, every internal link and image resolves to a file of the book, and no page
/// holds a control character. The exercise pages keep the solver's display math.
#[test]
#[ignore = "needs mdBook and mdbook-katex; run by .ci/run"]
fn the_book_builds_offline_with_its_math_rendered() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = scratch("book");
    let dest = out.to_str().unwrap();
    run(&root, "mdbook", &["build", "book", "--dest-dir", dest]);
    let all = pages(&out);
    assert!(all.len() > 30, "{} pages", all.len());
    let mut problems = Vec::new();
    for (path, html) in &all {
        let name = path.strip_prefix(&out).unwrap().display().to_string();
        if let Some(c) = html
            .chars()
            .find(|c| c.is_control() && !matches!(c, '\n' | '\t' | '\r'))
        {
            problems.push(format!("{name}: control character {c:?}"));
        }
        // Raw TeX left: outside code, scripts and KaTeX's own annotations of its source.
        let mut prose = without(html, "code");
        for tag in ["pre", "script", "annotation", "style"] {
            prose = without(&prose, tag);
        }
        for raw in ["$$", "\\(", "\\[", "\\frac", "\\theta", "\\vec"] {
            if prose.contains(raw) {
                problems.push(format!("{name}: raw TeX {raw:?} left"));
            }
        }
        for tag in ["link", "script", "img", "source"] {
            for element in html.split(&format!("<{tag} ")).skip(1) {
                let element = &element[..element.find('>').unwrap_or(element.len())];
                for url in attributes(&format!(" {element}"), "href")
                    .into_iter()
                    .chain(attributes(&format!(" {element}"), "src"))
                {
                    if url.starts_with("http:")
                        || url.starts_with("https:")
                        || url.starts_with("//")
                    {
                        problems.push(format!("{name}: <{tag}> from outside the book: {url}"));
                    }
                }
            }
        }
        for url in attributes(html, "href")
            .into_iter()
            .chain(attributes(html, "src"))
        {
            let external = ["http:", "https:", "mailto:", "#", "javascript:", "//"]
                .iter()
                .any(|p| url.starts_with(p));
            if external || url.is_empty() {
                continue;
            }
            let file = url.split(['#', '?']).next().unwrap();
            if file.is_empty() {
                continue;
            }
            let target = path.parent().unwrap().join(file);
            if !target.exists() {
                problems.push(format!("{name}: broken link or image {url}"));
            }
        }
    }
    // The stylesheets too: KaTeX's fonts are the book's own files.
    let css = std::fs::read_to_string(out.join("katex/katex.min.css")).unwrap();
    for part in css.split("url(").skip(1) {
        let url = part[..part.find(')').unwrap()].trim_matches(['"', '\'']);
        if url.starts_with("http") || !out.join("katex").join(url).exists() {
            problems.push(format!("katex.min.css: font {url} not in the book"));
        }
    }
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
    // Math is there, rendered: the chapters' inline math and the exercises' display math.
    let page = |p: &str| &all.iter().find(|(q, _)| q.ends_with(p)).unwrap().1;
    assert!(page("radiosity.html").matches("class=\"katex\"").count() >= 14);
    assert!(page("errata.html").matches("class=\"katex\"").count() >= 70);
    for id in ["6.5", "6.11", "6.20", "6.22"] {
        let html = page(&format!("exercises/{id}.html"));
        assert!(
            html.contains("class=\"katex-display\""),
            "{id}: no display math"
        );
        let md = render(
            &[solve(&luz::solver::builtin(id).unwrap(), Lang::En).unwrap()],
            Format::Markdown,
            Lang::En,
            false,
        )
        .unwrap();
        // Each display formula of the solver is a rendered block of the page.
        assert_eq!(
            html.matches("class=\"katex-display\"").count(),
            display_math(&md).len(),
            "{id}: display formulas rendered"
        );
        if md.contains("--set") {
            assert!(
                html.contains("<code>--set"),
                "{id}: a command is not in a code span"
            );
        }
    }
}

/// The built book in a real browser (Debian's headless Chromium, pinned in .ci/run), with no
/// network: on the errata, radiosity, tracer and an exercise page every KaTeX box has a size
/// and KaTeX's own fonts are loaded, every image loads, and the search box finds "fresnel".
/// Screenshots of those pages are left in `target/book-screenshots/` to look at.
#[test]
#[ignore = "needs mdBook, mdbook-katex and Chromium; run by .ci/run"]
fn the_book_works_in_a_browser() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = scratch("book-browser");
    run(
        &root,
        "mdbook",
        &["build", "book", "--dest-dir", out.to_str().unwrap()],
    );
    let harness = root.join("tests/browser/check.html");
    let url = format!("file://{}?file://{}/", harness.display(), out.display());
    let chromium = |args: &[&str]| {
        let mut all = vec![
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
        ];
        all.extend_from_slice(args);
        run(&root, "chromium", &all)
    };
    let dom = chromium(&[
        "--allow-file-access-from-files",
        "--virtual-time-budget=20000",
        "--dump-dom",
        &url,
    ]);
    let report = dom
        .split("<pre id=\"out\">")
        .nth(1)
        .and_then(|r| r.split("</pre>").next())
        .unwrap_or_else(|| panic!("no report in the page: {dom}"));
    assert!(
        report.ends_with("done"),
        "the check did not finish: {report}"
    );
    let field = |line: &str, key: &str| -> usize {
        line.split_whitespace()
            .find_map(|w| w.strip_prefix(&format!("{key}=")))
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no {key} in {line:?}"))
    };
    let lines: Vec<&str> = report.lines().collect();
    assert_eq!(lines.len(), 6, "{report}");
    for line in &lines[..4] {
        assert!(field(line, "katex") > 0, "{line}");
        assert_eq!(field(line, "empty"), 0, "KaTeX boxes with no size: {line}");
        assert!(
            field(line, "katexfonts") > 0,
            "KaTeX's fonts not loaded: {line}"
        );
        assert_eq!(field(line, "broken"), 0, "images that did not load: {line}");
    }
    assert!(
        field(lines[1], "images") > 0 && field(lines[3], "images") > 0,
        "{report}"
    );
    assert!(
        field(lines[4], "results") > 0,
        "the search found nothing: {report}"
    );
    let shots = root.join("target/book-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    for page in ["errata", "radiosity", "trace", "exercises/6.11"] {
        let png = shots.join(format!("{}.png", page.replace('/', "-")));
        chromium(&[
            "--window-size=1200,1600",
            &format!("--screenshot={}", png.display()),
            &format!("file://{}/{page}.html", out.display()),
        ]);
        assert!(
            std::fs::metadata(&png).unwrap().len() > 10_000,
            "{}",
            png.display()
        );
    }
}

#[test]
#[ignore = "needs Node and gift-pegjs (LUZ_GIFT_PEGJS); run by .ci/run"]
fn gift_is_accepted_by_an_independent_parser() {
    use luz::quiz::{gift::gift, graded_numbers, variants};
    let parser = std::env::var("LUZ_GIFT_PEGJS")
        .expect("LUZ_GIFT_PEGJS: the path of gift-pegjs's pegjs-gift.js (.ci/run fetches it)");
    let dir = scratch("gift");
    // The parser's view of each question: its type, title, and its answers' numbers,
    // tolerances and weights, one JSON line per question.
    let script = r#"
const fs = require('fs');
const parse = require(process.argv[2]).parse;
for (const q of parse(fs.readFileSync(process.argv[3], 'utf8'))) {
  const choices = (q.choices || []).map(c => [c.text.number, c.text.range, c.weight]);
  console.log(JSON.stringify({type: q.type, title: q.title || null, choices}));
}
"#;
    std::fs::write(dir.join("read.js"), script).unwrap();
    for lang in [Lang::En, Lang::Pt] {
        let q = variants(2027, 2, &luz::solver::ids(), lang).unwrap();
        let file = dir.join(format!("quiz-{lang:?}.gift"));
        std::fs::write(&file, gift(&q, lang)).unwrap();
        let out = run(&dir, "node", &["read.js", &parser, file.to_str().unwrap()]);
        let parsed: Vec<serde_json::Value> = out
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        let categories = parsed.iter().filter(|p| p["type"] == "Category").count();
        assert_eq!(categories, 22);
        // One numerical question per graded number, right answer first, in order.
        let expected: Vec<f64> = q
            .iter()
            .flat_map(|v| {
                v.solution
                    .answers
                    .iter()
                    .filter(|a| a.tolerance.is_some())
                    .flat_map(|a| graded_numbers(&a.value).into_iter().map(|(_, x)| x))
                    .collect::<Vec<_>>()
            })
            .collect();
        let numerical: Vec<&serde_json::Value> =
            parsed.iter().filter(|p| p["type"] == "Numerical").collect();
        assert_eq!(numerical.len(), expected.len(), "{lang:?}");
        for (p, x) in numerical.iter().zip(&expected) {
            let first = &p["choices"][0];
            let (number, range) = (first[0].as_f64().unwrap(), first[1].as_f64().unwrap());
            assert_eq!(first[2].as_f64(), Some(100.0));
            assert!(range > 0.0);
            assert!(
                (number - x).abs() <= 1e-5 * x.abs().max(1e-3),
                "{}: {number} against {x}",
                p["title"]
            );
            for wrong in p["choices"].as_array().unwrap().iter().skip(1) {
                assert_eq!(wrong[2].as_f64(), Some(0.0));
            }
            let title = p["title"].as_str().unwrap();
            assert!(
                title.contains(lang.pick("seed 2027", "semente 2027")),
                "{title}"
            );
        }
    }
}
