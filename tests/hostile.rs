//! A hostile corpus, made by mutating the shipped inputs: every exercise file, scene and room
//! has each of its values replaced in turn by something wrong (null, a string, an empty list, a
//! negative, zero, a huge number, a list of the wrong length), a key removed or an unknown key
//! added; `--set` and `luz calc` get malformed values. Every case must end with exit 0 or 2 —
//! never a panic, a signal or another code — and a refusal must be one short message on stderr
//! with nothing on stdout and no file written; an accepted case must print no NaN or infinity.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn luz() -> Command {
    Command::new(assert_cmd::cargo::cargo_bin("luz"))
}

/// Every path to a leaf (number, string, bool, null) of a JSON value, and to every object.
fn leaves(v: &Value, at: Vec<String>, out: &mut Vec<Vec<String>>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let mut p = at.clone();
                p.push(k.clone());
                leaves(x, p, out);
            }
        }
        Value::Array(a) => {
            // A list of numbers is one value (a point, a colour); a list of objects is walked.
            if a.iter().all(Value::is_number) {
                out.push(at);
            } else {
                for (i, x) in a.iter().enumerate() {
                    let mut p = at.clone();
                    p.push(i.to_string());
                    leaves(x, p, out);
                }
            }
        }
        _ => out.push(at),
    }
}

fn at_mut<'a>(v: &'a mut Value, path: &[String]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match v {
        Value::Array(a) => &mut a[k.parse::<usize>().unwrap()],
        other => &mut other[k.as_str()],
    })
}

/// The wrong values tried, in turn, one per leaf (rotating, so every kind is tried often).
fn wrong(k: usize) -> Value {
    let all = [
        Value::Null,
        Value::from("x"),
        serde_json::json!([]),
        Value::from(-1.0),
        Value::from(0),
        Value::from(1e308),
        serde_json::json!([1, 2]),
        serde_json::json!({}),
        Value::from(-1e-320),
        Value::from(true),
    ];
    all[k % all.len()].clone()
}

/// The mutants of one JSON document: one wrong value per leaf, a removed key and an unknown
/// key per object of the top level.
fn mutants(text: &str) -> Vec<(String, String)> {
    let doc: Value = serde_json::from_str(text).unwrap();
    let mut paths = Vec::new();
    leaves(&doc, Vec::new(), &mut paths);
    let mut out = Vec::new();
    for (k, p) in paths.iter().enumerate() {
        let mut m = doc.clone();
        let w = wrong(k);
        *at_mut(&mut m, p) = w.clone();
        out.push((format!("{} = {w}", p.join(".")), m.to_string()));
    }
    if let Value::Object(top) = &doc {
        for key in top.keys() {
            let mut m = doc.clone();
            m.as_object_mut().unwrap().remove(key);
            out.push((format!("without {key}"), m.to_string()));
        }
    }
    let mut m = doc.clone();
    m.as_object_mut()
        .unwrap()
        .insert("unexpected".into(), Value::from(1));
    out.push(("an unknown key".into(), m.to_string()));
    // Truncated and not UTF-8.
    out.push(("truncated".into(), text[..text.len() / 2].to_string()));
    out
}

/// Runs one case and checks the promise; returns a description of a broken one.
fn check(case: &str, args: &[&str], output: Option<&Path>) -> Option<String> {
    if let Some(o) = output {
        let _ = std::fs::remove_file(o);
    }
    let out = luz().args(args).output().unwrap();
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    let fail = |why: &str| Some(format!("{case}: {why}\n  stderr: {stderr}"));
    match out.status.code() {
        Some(0) => {
            let words: Vec<&str> = stdout.split(|c: char| !c.is_alphanumeric()).collect();
            let non_finite = words
                .iter()
                .any(|w| ["NaN", "nan", "inf", "infe0", "NaNe0"].contains(w));
            if non_finite || stdout.contains('∞') {
                return fail("accepted, but printed a non-finite number");
            }
        }
        Some(2) => {
            if !stdout.is_empty() {
                return fail("refused, but printed on stdout");
            }
            if stderr.trim().is_empty() || stderr.lines().count() > 2 {
                return fail("refused without one short message");
            }
            if stderr.contains("panicked") {
                return fail("panicked");
            }
            if output.is_some_and(Path::exists) {
                return fail("refused, but wrote the output file");
            }
        }
        other => return fail(&format!("exit {other:?} (a panic or a signal?)")),
    }
    None
}

fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("luz-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_hostile_corpus_never_panics_and_every_refusal_is_clean() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = scratch();
    let mut broken = Vec::new();
    let mut cases = 0;
    let mut run = |case: String, args: Vec<String>, output: Option<PathBuf>| {
        cases += 1;
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        if let Some(b) = check(&case, &args, output.as_deref()) {
            broken.push(b);
        }
    };
    // Exercise files.
    for id in ["6.1", "6.5", "6.8", "6.11", "6.19", "6.20", "6.22"] {
        let text = std::fs::read_to_string(root.join(format!("exercises/{id}.json"))).unwrap();
        for (k, (what, m)) in mutants(&text).into_iter().enumerate() {
            let f = dir.join(format!("ex-{id}-{k}.json"));
            std::fs::write(&f, m).unwrap();
            run(
                format!("exercise {id}, {what}"),
                vec!["solve".into(), "--file".into(), f.display().to_string()],
                None,
            );
        }
    }
    // Scenes, rendered tiny.
    let image = dir.join("out.png");
    for name in ["four-spheres", "quadrics", "room-spot-area"] {
        let text =
            std::fs::read_to_string(root.join(format!("exercises/scenes/{name}.json"))).unwrap();
        for (k, (what, m)) in mutants(&text).into_iter().enumerate() {
            let f = dir.join(format!("scene-{name}-{k}.json"));
            std::fs::write(&f, m).unwrap();
            let args = [
                "trace",
                &f.display().to_string(),
                "--width",
                "8",
                "--height",
                "6",
                "--quiet",
                "-o",
                &image.display().to_string(),
            ]
            .map(String::from)
            .to_vec();
            run(format!("scene {name}, {what}"), args, Some(image.clone()));
        }
    }
    // Rooms, coarse.
    let text = std::fs::read_to_string(root.join("exercises/rooms/unit-cube.json")).unwrap();
    for (k, (what, m)) in mutants(&text).into_iter().enumerate() {
        let f = dir.join(format!("room-{k}.json"));
        std::fs::write(&f, m).unwrap();
        let args = [
            "radiosity",
            &f.display().to_string(),
            "--subdivision",
            "2",
            "--width",
            "8",
            "--height",
            "8",
            "-o",
            &image.display().to_string(),
        ]
        .map(String::from)
        .to_vec();
        run(format!("room, {what}"), args, Some(image.clone()));
    }
    // --set and calc values.
    let bad_values = [
        "", "nan", "inf", "-inf", "1e400", "-0", "1,2,3", "x", "1e-400", "90deg", "-90deg",
        "1e308", "0",
    ];
    for id in [
        "6.1", "6.3", "6.5", "6.8", "6.9", "6.11", "6.12", "6.19", "6.20", "6.22",
    ] {
        let ex: Value = serde_json::from_str(
            &std::fs::read_to_string(root.join(format!("exercises/{id}.json"))).unwrap(),
        )
        .unwrap();
        for (k, g) in ex["givens"].as_array().unwrap().iter().enumerate() {
            let name = g["name"].as_str().unwrap();
            for v in [
                bad_values[k % bad_values.len()],
                bad_values[(k + 5) % bad_values.len()],
            ] {
                run(
                    format!("solve {id} --set {name}={v}"),
                    vec![
                        "solve".into(),
                        id.into(),
                        "--set".into(),
                        format!("{name}={v}"),
                    ],
                    None,
                );
            }
        }
    }
    for (formula, args) in [
        ("snell", "n1=1 n2=1.5 theta=x"),
        ("snell", "n1=0 n2=1.5 theta=30deg"),
        ("snell", "n1=1e308 n2=1e-308 theta=89.9999999deg"),
        ("isotropic-flux", "I=1e308"),
        ("isotropic-flux", "I=-1"),
        ("phong", "N=0,0,0 L=1,1,1 V=0,1,1 kd=0.6 ks=0.3 n=10 I=1"),
        ("phong", "N=0,0,1 L=1,1,1 V=0,1,1 kd=0.6 ks=0.3 n=1e308 I=1"),
        ("quadric-hit", "origin=-5,0,0 dir=0,0,0 shape=cylinder"),
        ("quadric-hit", "origin=-5,0,0 dir=1,0,0 shape=pyramid"),
        ("snell", "n1=1 n1=2 n2=1 theta=0"),
    ] {
        let mut a = vec!["calc".to_string(), formula.to_string()];
        a.extend(args.split(' ').map(String::from));
        run(format!("calc {formula} {args}"), a, None);
    }
    // `luz check` answers that cannot be read, for every answer of four exercises.
    for id in ["6.8", "6.19", "6.20", "6.21"] {
        let solution =
            luz::solver::solve(&luz::solver::builtin(id).unwrap(), luz::report::Lang::En).unwrap();
        for a in solution.answers.iter().filter(|a| a.tolerance.is_some()) {
            for v in ["", "nan", "inf", "1e400", "x", "1;2;3;4;5", "--", "0x10"] {
                run(
                    format!("check {id} {}={v}", a.key),
                    vec!["check".into(), id.into(), format!("{}={v}", a.key)],
                    None,
                );
            }
        }
        run(
            format!("check {id} with no '='"),
            vec!["check".into(), id.into(), "t".into()],
            None,
        );
    }
    // `luz quiz` flags.
    for flags in [
        "--exercises 6.0",
        "--exercises 6.1,,6.2",
        "--exercises 6.1,6.1",
        "--variants x",
        "--variants 0",
        "--variants 10001",
        "--seed 1.5",
        "--seed 18446744073709551616",
        "--format pdf",
        "--stress 0",
        "--stress 5 --key",
        "--key --format gift",
        "--solutions --format json",
        "--key --format moodle",
        "--json",
    ] {
        let mut a = vec!["quiz".to_string()];
        if !flags.contains("--seed") {
            a.extend(["--seed".to_string(), "1".to_string()]);
        }
        a.extend(flags.split(' ').map(String::from));
        run(format!("quiz {flags}"), a, None);
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(cases >= 300, "only {cases} cases");
    assert!(
        broken.is_empty(),
        "{} of {cases} cases broke the promise:\n{}",
        broken.len(),
        broken.join("\n")
    );
}

/// A negative number given to a whole-number flag of any command is refused as that flag's
/// invalid value, naming it (exit 2, nothing on stdout) — not as an unknown argument `-3`,
/// which is what the parser said before negative numbers were taken as values.
#[test]
fn a_negative_whole_number_names_its_flag() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scene = format!("{root}/exercises/scenes/four-spheres.json");
    let room = format!("{root}/exercises/rooms/unit-cube.json");
    let out = std::env::temp_dir().join("luz-negative-flag.ppm");
    let out = out.to_str().unwrap();
    for (args, flag) in [
        (
            vec!["trace", &scene, "-o", out, "--samples", "-2"],
            "--samples",
        ),
        (
            vec!["trace", &scene, "-o", out, "--threads", "-1"],
            "--threads",
        ),
        (vec!["quiz", "--seed", "-1", "--variants", "2"], "--seed"),
        (
            vec!["quiz", "--seed", "1", "--variants", "-3"],
            "--variants",
        ),
        (
            vec!["radiosity", &room, "--subdivision", "-3"],
            "--subdivision",
        ),
        (vec!["radiosity", &room, "--adaptive", "-3"], "--adaptive"),
    ] {
        let o = luz().env("LANG", "C").args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
        let value = args[args.iter().position(|a| *a == flag).unwrap() + 1];
        assert!(
            err.contains(&format!("invalid value '{value}' for '{flag}")),
            "{args:?}: {err}"
        );
        assert!(!Path::new(out).exists(), "{args:?} wrote {out}");
    }
}
