//! The command line: the solver's commands, their formats, languages and errors.

use assert_cmd::Command;

fn luz() -> Command {
    let mut c = Command::cargo_bin("luz").unwrap();
    // A known environment: no locale preference unless a test sets one.
    c.env_remove("LC_ALL")
        .env_remove("LC_MESSAGES")
        .env("LANG", "C");
    c
}

fn stdout(args: &[&str]) -> String {
    stdout_with_env(&[], args)
}

/// The output of a successful run with these environment variables set.
fn stdout_with_env(env: &[(&str, &str)], args: &[&str]) -> String {
    let mut cmd = luz();
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    String::from_utf8(out).unwrap()
}

/// Exit code 2, a short message on stderr that contains `needle`, nothing on stdout.
fn fails(args: &[&str], needle: &str) {
    let a = luz().args(args).assert().code(2);
    let o = a.get_output();
    assert!(
        o.stdout.is_empty(),
        "stdout for {args:?}: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(needle), "expected {needle:?} in {err:?}");
}

#[test]
fn key_prints_all_22_with_the_library_values() {
    let text = stdout(&["key"]);
    assert_eq!(
        text.lines()
            .filter(|l| l.starts_with("Exercise 6."))
            .count(),
        22
    );
    assert!(text.contains("Φ = 1256.64 lm")); // 4π · 100
    assert!(text.contains("I = 49.9747 cd")); // 628/4π
    assert!(
        !text.contains("\x1b["),
        "no colours when stdout is not a terminal"
    );
}

#[test]
fn key_json_is_an_array_of_22() {
    let v: serde_json::Value = serde_json::from_str(&stdout(&["key", "--format", "json"])).unwrap();
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), 22);
    assert_eq!(a[18]["id"], "6.19");
    assert_eq!(a[18]["answers"][1]["value"], 1.0);
}

#[test]
fn list_and_solve() {
    let list = stdout(&["list"]);
    assert_eq!(list.lines().count(), 22);
    assert!(list.starts_with("6.1   §6.1"));
    let s = stdout(&["solve", "6.19", "6.20"]);
    assert!(s.contains("Exercise 6.19") && s.contains("Exercise 6.20"));
    let all = stdout(&["solve", "--all", "--format", "markdown"]);
    assert_eq!(all.matches("# Exercise 6.").count(), 22);
    let one: serde_json::Value =
        serde_json::from_str(&stdout(&["solve", "6.8", "--format", "json"])).unwrap();
    assert_eq!(one["id"], "6.8");
    assert_eq!(one["answers"][0]["value"], 4.0);
}

#[test]
fn set_changes_the_givens() {
    let v: serde_json::Value = serde_json::from_str(&stdout(&[
        "solve", "6.8", "--set", "D=12m", "--format", "json",
    ]))
    .unwrap();
    assert_eq!(v["answers"][0]["value"], 8.0); // 12 · 10/15
    let side = stdout(&["solve", "6.5", "--set", "exit=side"]);
    assert!(side.contains("total internal reflection"));
}

#[test]
fn language_from_the_environment_and_the_flag() {
    let pt = stdout_with_env(&[("LANG", "pt_BR.UTF-8")], &["solve", "6.1"]);
    assert!(pt.contains("Exercício 6.1"));
    let lc_all = stdout_with_env(
        &[("LC_ALL", "pt_PT.UTF-8"), ("LANG", "en_US.UTF-8")],
        &["solve", "6.1"],
    );
    assert!(lc_all.contains("Exercício"), "LC_ALL wins over LANG");
    let en = stdout_with_env(
        &[("LANG", "pt_BR.UTF-8")],
        &["solve", "6.1", "--lang", "en"],
    );
    assert!(en.contains("Exercise 6.1"));
    // C and POSIX mean English, whatever LANG says: the first variable set decides.
    for c in ["C", "POSIX"] {
        let key = stdout_with_env(&[("LC_ALL", c), ("LANG", "pt_BR.UTF-8")], &["key"]);
        assert!(
            key.starts_with("Exercise 6.1"),
            "LC_ALL={c}: {}",
            &key[..40]
        );
    }
    // An empty LC_ALL is not set: LC_MESSAGES, then LANG.
    let msgs = stdout_with_env(
        &[
            ("LC_ALL", ""),
            ("LC_MESSAGES", "pt_BR.UTF-8"),
            ("LANG", "en_US.UTF-8"),
        ],
        &["solve", "6.1"],
    );
    assert!(msgs.contains("Exercício 6.1"));
}

/// Exit 2 with `needle` in the Portuguese message.
fn fails_pt(args: &[&str], needle: &str) {
    let a = luz().env("LANG", "pt_BR.UTF-8").args(args).assert().code(2);
    let o = a.get_output();
    assert!(o.stdout.is_empty());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(needle), "expected {needle:?} in {err:?}");
}

#[test]
fn errors_speak_the_users_language() {
    fails_pt(
        &["solve", "6.23"],
        "não existe; os exercícios são de 6.1 a 6.22",
    );
    fails_pt(
        &["solve", "6.5", "--set", "theta=abc"],
        "esperado um número",
    );
    fails_pt(
        &["solve", "6.5", "--set", "n_glass=-1"],
        "está fora do domínio",
    );
    fails_pt(&["solve", "--file", "/no/such/file.json"], "não existe");
    fails_pt(&["calc", "snell", "n1=1"], "precisa de n2=…");
    fails_pt(
        &["solve", "6.5", "--format", "xml"],
        "valor inválido \"xml\" para --format",
    );
    fails_pt(&["solve", "6.5", "--bogus"], "argumento inesperado");
    fails_pt(
        &["study", "intersect", "--reps", "0"],
        "fora do intervalo aceito",
    );
    fails_pt(
        &["solve", "6.1", "--set", "I=1e308"],
        "não é um número finito",
    );
    // The flag decides for the messages too.
    fails(&["solve", "6.23", "--lang", "en"], "does not exist");
    let bad = std::env::temp_dir().join(format!("luz-bad-{}.json", std::process::id()));
    std::fs::write(&bad, r#"{"id": "6.1", "section": "6.1", "title": 3}"#).unwrap();
    fails_pt(&["solve", "--file", bad.to_str().unwrap()], "tipo inválido");
    std::fs::remove_file(&bad).unwrap();
}

#[test]
fn portuguese_input_takes_the_decimal_comma() {
    let pt = luz()
        .env("LANG", "pt_BR.UTF-8")
        .args(["solve", "6.4", "--set", "n=1,25", "--format", "json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&pt).unwrap();
    assert_eq!(v["answers"][0]["value"], 2.4e8);
    let vec = stdout(&[
        "calc",
        "plane-hit",
        "origin=0;0;0,5",
        "dir=0,0,-1",
        "point=0,0,0",
        "normal=0,0,1",
        "--lang",
        "pt",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&vec).unwrap();
    assert_eq!(v["answers"][1]["value"], 0.5);
    // English keeps the comma for vectors only.
    fails(
        &["solve", "6.4", "--set", "n=1,25", "--lang", "en"],
        "1,25 has a decimal comma: write it with a point (1.25)",
    );
}

#[test]
fn solve_a_copied_file() {
    let dir = std::env::temp_dir().join(format!("luz-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/6.1.json"))
        .unwrap();
    let mine = dir.join("mine.json");
    std::fs::write(&mine, text.replace("\"value\": 100", "\"value\": 50")).unwrap();
    let out = stdout(&["solve", "--file", mine.to_str().unwrap()]);
    assert!(out.contains("628.319 lm"), "{out}"); // 4π · 50
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{ \"id\": \"6.1\", ").unwrap();
    fails(&["solve", "--file", bad.to_str().unwrap()], "line 1");
}

#[test]
fn calc_formulas() {
    let list = stdout(&["calc", "--list"]);
    for f in [
        "snell",
        "fresnel",
        "critical-angle",
        "brewster",
        "lambert-illuminance",
        "isotropic-flux",
        "phong",
        "blinn",
        "plane-hit",
        "sphere-hit",
        "quadric-hit",
        "hemicube-sum",
    ] {
        assert!(list.contains(f), "{f}");
    }
    let v: serde_json::Value = serde_json::from_str(&stdout(&[
        "calc",
        "critical-angle",
        "n1=1.5",
        "n2=1",
        "--format",
        "json",
    ]))
    .unwrap();
    assert_eq!(v["id"], "critical-angle");
    let c = v["answers"][0]["value"].as_f64().unwrap();
    assert!((c - (1.0f64 / 1.5).asin().to_degrees()).abs() < 1e-12);
    let miss = stdout(&[
        "calc",
        "sphere-hit",
        "origin=0,5,5",
        "dir=0,0,-1",
        "center=0,0,0",
        "radius=1",
    ]);
    assert!(miss.contains("no: the ray passes by the sphere"), "{miss}");
}

#[test]
fn bad_input_is_exit_2_with_a_clear_message() {
    fails(&["solve", "6.23"], "6.1 to 6.22");
    fails(&["solve"], "which exercise");
    fails(&["solve", "6.8", "--set", "X=1"], "I1, I2, D");
    fails(&["solve", "6.8", "--set", "D"], "NAME=VALUE");
    fails(&["solve", "6.8", "--set", "D=abc"], "expected a number");
    fails(&["solve", "6.1", "--set", "I=-3"], "I = -3");
    fails(
        &["solve", "6.1", "6.2", "--set", "I=3"],
        "with several exercises, name it: ID:I=3",
    );
    fails(&["calc", "snel"], "snell");
    fails(&["calc", "snell", "n1=0", "n2=1", "theta=10deg"], "n1 = 0");
    fails(&["calc", "isotropic-flux", "I=-1"], "I = -1");
    fails(
        &[
            "calc", "phong", "N=0,0,0", "L=1,1,0", "V=-1,1,0", "kd=0.6", "ks=0.3", "n=10", "I=1",
        ],
        "N has no direction",
    );
    fails(&["solve", "--file", "/no/such/file.json"], "cannot read");
    fails(&["no-such-command"], "no-such-command");
}

#[test]
fn help_and_completions() {
    assert!(stdout(&["--help"]).contains("solve"));
    assert!(stdout(&["completions", "bash"]).contains("luz"));
}

#[test]
fn a_scene_whose_mesh_file_is_missing_is_refused() {
    let dir = std::env::temp_dir().join(format!("luz-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("s.json");
    std::fs::write(
        &scene,
        r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0], "up": [0,1,0], "vfov": 45,
        "width": 8, "height": 8 }, "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
        "objects": [ { "type": "mesh", "obj": "missing.obj", "material": "m" } ] }"#,
    )
    .unwrap();
    let out = dir.join("o.png");
    fails(
        &[
            "trace",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        "missing.obj",
    );
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An overflow is refused in every format (exit 2, nothing printed: no `inf`, `NaN` or
/// `infe0`), naming the step and the given to blame, in both languages.
#[test]
fn an_overflow_names_the_step_and_the_given() {
    for format in ["text", "markdown", "latex", "json"] {
        fails(
            &["solve", "6.1", "--set", "I=1e308", "--format", format],
            "step 2 (Φ = I ω = 4π I): is not a finite number",
        );
        fails(
            &["solve", "6.1", "--set", "I=1e308", "--format", format],
            "the largest given is I = 10³⁰⁸ cd",
        );
        fails_pt(
            &["calc", "isotropic-flux", "I=1e308", "--format", format],
            "o maior dado é I = 10³⁰⁸ cd",
        );
    }
}

/// A camera with no up vector, or one along the view, is refused where the file is read, for a
/// scene and for a room, naming the field and its value; no image is written.
#[test]
fn a_degenerate_camera_up_is_refused_naming_it() {
    let dir = std::env::temp_dir().join(format!("luz-up-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("o.png");
    for (up, shown) in [
        ("[0,0,0]", "(0, 0, 0)"),
        ("[0,0,-3]", "(0, 0, -3)"),
        ("[1e-200,0,0]", "camera.up"),
    ] {
        let camera = format!(
            r#""camera": {{ "position": [0,0,5], "look_at": [0,0,0], "up": {up}, "vfov": 45, "width": 8, "height": 8 }}"#
        );
        let scene = dir.join("s.json");
        std::fs::write(
            &scene,
            format!(
                r#"{{ {camera}, "materials": {{ "m": {{ "color": 1.0, "kd": 1.0 }} }}, "lights": [],
                "objects": [ {{ "type": "sphere", "center": [0,0,0], "radius": 1, "material": "m" }} ] }}"#
            ),
        )
        .unwrap();
        let room = dir.join("r.json");
        std::fs::write(
            &room,
            format!(
                r#"{{ {camera}, "quads": [ {{ "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 }} ] }}"#
            ),
        )
        .unwrap();
        for args in [
            ["trace", scene.to_str().unwrap()],
            ["radiosity", room.to_str().unwrap()],
        ] {
            let mut all = args.to_vec();
            all.extend(["-o", out.to_str().unwrap()]);
            fails(&all, "camera.up");
            fails(&all, shown);
            assert!(!out.exists());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Output that cannot be written is reported (one line, exit 1), in the user's language; a
/// closed pipe ends quietly with exit 0, as other Unix tools do.
#[test]
fn stdout_errors_are_reported_and_a_closed_pipe_is_quiet() {
    if std::path::Path::new("/dev/full").exists() {
        for (lang, needle) in [
            ("en", "cannot write the output"),
            ("pt", "não foi possível escrever a saída: sem espaço"),
        ] {
            let out = std::process::Command::new(assert_cmd::cargo::cargo_bin("luz"))
                .args(["key", "--lang", lang])
                .stdout(
                    std::fs::OpenOptions::new()
                        .write(true)
                        .open("/dev/full")
                        .unwrap(),
                )
                .output()
                .unwrap();
            assert_eq!(out.status.code(), Some(1));
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(err.contains(needle) && err.lines().count() == 1, "{err}");
        }
    }
    // A reader that takes one line and closes the pipe.
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("luz"))
        .arg("key")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::BufRead;
        let mut first = String::new();
        std::io::BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut first)
            .unwrap();
        assert!(!first.is_empty());
    } // the read end is dropped here
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `-o` writes only a new file or over a regular file: a FIFO, a symbolic link (even to a
/// regular file), a directory or a missing directory is refused before any work, naming the
/// flag, the path and what is there; nothing is left behind, and what was there is untouched.
#[cfg(unix)]
#[test]
fn output_paths_that_are_not_regular_files_are_refused() {
    let dir = std::env::temp_dir().join(format!("luz-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("d.png")).unwrap();
    std::fs::write(dir.join("target.png"), b"keep").unwrap();
    std::os::unix::fs::symlink(dir.join("target.png"), dir.join("l.png")).unwrap();
    assert!(
        std::process::Command::new("mkfifo")
            .arg(dir.join("f.png"))
            .status()
            .unwrap()
            .success()
    );
    let scene = format!(
        "{}/exercises/scenes/four-spheres.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let room = format!(
        "{}/exercises/rooms/unit-cube.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let listing = || {
        let mut v: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        v.sort();
        v
    };
    let before = listing();
    for (name, what) in [
        ("f.png", "is a FIFO"),
        ("l.png", "is a symbolic link"),
        ("d.png", "is a directory"),
        ("none/x.png", "its directory does not exist"),
    ] {
        let path = dir.join(name);
        let p = path.to_str().unwrap();
        fails(
            &["trace", &scene, "--width", "8", "--height", "6", "-o", p],
            &format!("-o {p}: {what}"),
        );
        fails(&["radiosity", &room, "-o", p], &format!("-o {p}: {what}"));
    }
    fails_pt(
        &["trace", &scene, "-o", dir.join("f.png").to_str().unwrap()],
        "é um FIFO",
    );
    let svg = dir.join("l.svg");
    std::os::unix::fs::symlink(dir.join("target.png"), &svg).unwrap();
    fails(
        &[
            "study",
            "sphere",
            "--quick",
            "--chart",
            svg.to_str().unwrap(),
        ],
        "--chart",
    );
    std::fs::remove_file(&svg).unwrap();
    assert_eq!(listing(), before, "something was created or removed");
    assert_eq!(std::fs::read(dir.join("target.png")).unwrap(), b"keep");
    // Over a regular file: replaced whole, with no temporary file left.
    let out = dir.join("target.png");
    luz()
        .args([
            "trace",
            &scene,
            "--width",
            "8",
            "--height",
            "6",
            "-o",
            out.to_str().unwrap(),
        ])
        .assert()
        .success();
    assert_eq!(&std::fs::read(&out).unwrap()[1..4], b"PNG");
    assert_eq!(listing(), before);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An exercise file's units are honoured: a copied 6.8 with D = 900 cm is solved as 9 m (the
/// screen 6 m and 3 m from the sources, √100 : √25 = 2 : 1 of 9 m), not as 900 m; a distance in
/// lux, an unknown unit, and a unit on a pure number are refused, naming the given, its unit
/// and the units accepted, in both languages.
#[test]
fn a_files_units_are_converted_or_refused() {
    let dir = std::env::temp_dir().join(format!("luz-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/6.8.json"))
        .unwrap();
    let with_d = |value: &str, unit: &str| {
        let p = dir.join(format!("d-{unit}.json").replace('/', "_"));
        let t = text.replace(
            "\"value\": 6,\n      \"unit\": \"m\"",
            &format!("\"value\": {value},\n      \"unit\": \"{unit}\""),
        );
        assert_ne!(t, text, "the file's layout changed");
        std::fs::write(&p, t).unwrap();
        p
    };
    let cm = with_d("900", "cm");
    let out = stdout(&["solve", "--file", cm.to_str().unwrap()]);
    assert!(out.contains("distance from source 1 = 6 m"), "{out}");
    assert!(out.contains("distance from source 2 = 3 m"), "{out}");
    let lux = with_d("6", "lux");
    fails(
        &["solve", "--file", lux.to_str().unwrap()],
        "given \"D\": has unit \"lux\", not a unit of length: give it in m, cm, mm, km",
    );
    fails_pt(
        &["solve", "--file", lux.to_str().unwrap()],
        "que não é de comprimento",
    );
    let furlong = with_d("6", "furlong");
    fails(
        &["solve", "--file", furlong.to_str().unwrap()],
        "has unit \"furlong\"",
    );
    // 6.10's normal N is a pure vector: a unit on it is refused.
    let mut v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/6.10.json"))
            .unwrap(),
    )
    .unwrap();
    let n = v["givens"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|g| g["name"] == "N")
        .unwrap();
    n["unit"] = "m".into();
    let p = dir.join("n-in-m.json");
    std::fs::write(&p, v.to_string()).unwrap();
    fails(
        &["solve", "--file", p.to_str().unwrap()],
        "but it is a pure number: give no unit",
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Work is bounded before it starts: an endless input (/dev/zero) is refused after 16 MiB, a
/// render whose ray tree could explode (glass at depth 64, 8192² at 64² samples) is refused
/// with its bound and the flag that raises the limit, and threads are at most 8 per core.
#[test]
fn unbounded_work_is_refused_before_it_starts() {
    let scene = format!(
        "{}/exercises/scenes/four-spheres.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let glass = format!(
        "{}/exercises/scenes/glass-cube.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = std::env::temp_dir().join(format!("luz-bound-{}.png", std::process::id()));
    let o = out.to_str().unwrap();
    if std::path::Path::new("/dev/zero").exists() {
        fails(
            &["trace", "/dev/zero", "-o", o],
            "scene file /dev/zero: larger than 16 MiB",
        );
        fails(
            &["radiosity", "/dev/zero"],
            "room file /dev/zero: larger than 16 MiB",
        );
        fails(&["solve", "--file", "/dev/zero"], "larger than 16 MiB");
    }
    fails(
        &["trace", &glass, "--depth", "64", "-o", o],
        "over the limit of 10¹²",
    );
    fails(
        &[
            "trace",
            &scene,
            "--width",
            "8192",
            "--height",
            "8192",
            "--samples",
            "64",
            "-o",
            o,
        ],
        "raise the limit with --max-rays",
    );
    fails_pt(
        &["trace", &glass, "--depth", "64", "-o", o],
        "aumente o limite com --max-rays",
    );
    fails(
        &["trace", &scene, "--threads", "1000000", "-o", o],
        "--threads 1000000: expected 1 to",
    );
    fails(
        &["trace", &scene, "--max-rays", "0", "-o", o],
        "--max-rays = 0",
    );
    // The bound, lowered on purpose, refuses a small render; raised, lets it run.
    fails(
        &[
            "trace",
            &scene,
            "--width",
            "16",
            "--height",
            "12",
            "--max-rays",
            "1000",
            "-o",
            o,
        ],
        "over the limit of 1000",
    );
    luz()
        .args([
            "trace", &scene, "--width", "16", "--height", "12", "--quiet", "-o", o,
        ])
        .assert()
        .success();
    assert!(out.exists());
    std::fs::remove_file(&out).unwrap();
}

/// A refused given is named as the user set it: `--set near=0` blames near (it blamed far),
/// and an angle given in degrees is shown in degrees beside the radians the check uses.
#[test]
fn a_refused_given_is_named_as_the_user_set_it() {
    fails(
        &["solve", "6.22", "--set", "near=0"],
        "near = 0 is out of range",
    );
    fails(
        &["solve", "6.22", "--set", "far=0.5"],
        "far = 0.5 is out of range",
    );
    fails(
        &["solve", "6.5", "--set", "theta=100deg"],
        "theta: 100° (1.74533 rad) is out of range",
    );
    fails_pt(
        &["solve", "6.5", "--set", "theta=100deg"],
        "theta: 100° (1,74533 rad) está fora do domínio",
    );
}

/// A malformed file names the field, not only a line and column: its path in the document.
#[test]
fn a_malformed_file_names_the_field() {
    let dir = std::env::temp_dir().join(format!("luz-field-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let edit = |file: &str, f: &dyn Fn(&mut serde_json::Value)| {
        let mut v: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(format!("{}/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap(),
        )
        .unwrap();
        f(&mut v);
        let p = dir.join(file.replace('/', "-"));
        std::fs::write(&p, v.to_string()).unwrap();
        p
    };
    let out = dir.join("o.png");
    let o = out.to_str().unwrap();
    let scene = edit("exercises/scenes/four-spheres.json", &|v| {
        v["materials"]["glass"]["ior"] = serde_json::json!([1])
    });
    fails(
        &["trace", scene.to_str().unwrap(), "-o", o],
        "scene file, materials.glass.ior: invalid type",
    );
    let room = edit("exercises/rooms/unit-cube.json", &|v| {
        v["quads"][3]["reflectance"] = "x".into()
    });
    fails(
        &["radiosity", room.to_str().unwrap()],
        "room file, quads[3].reflectance:",
    );
    fails_pt(
        &["radiosity", room.to_str().unwrap()],
        "arquivo da sala, quads[3].reflectance:",
    );
    let ex = edit("exercises/6.8.json", &|v| v["section"] = 3.into());
    fails(
        &["solve", "--file", ex.to_str().unwrap()],
        "exercise file, section: invalid type",
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--set ID:NAME=VALUE` changes one exercise of several, in `solve` and in `key` (whose
/// statement then says so); a bare NAME=VALUE with several exercises, or an id not among them,
/// is refused naming the --set.
#[test]
fn set_names_the_exercise_among_several_and_works_in_the_key() {
    let key = stdout(&["key", "--set", "6.8:D=10"]);
    assert!(key.contains("are 10 m apart"), "the key's statement");
    assert!(key.contains("D = 10 m (changed; the chapter gives 6 m)"));
    assert!(
        key.contains("distance from source 1 = 6.66667 m"),
        "10 · 2/3"
    );
    let two = stdout(&[
        "solve", "6.8", "6.9", "--set", "6.8:D=10", "--set", "6.9:h=4",
    ]);
    assert!(
        two.contains("are 10 m apart") && two.contains("hangs 4 m above"),
        "{two}"
    );
    fails(
        &["solve", "6.8", "6.9", "--set", "D=10"],
        "with several exercises, name it: ID:D=10",
    );
    fails(
        &["key", "--set", "6.30:D=1"],
        "exercise 6.30 is not among those solved",
    );
    fails_pt(&["key", "--set", "6.8:D"], "esperado NOME=VALOR");
}

#[test]
fn quiz_gives_the_same_bytes_for_a_seed_and_names_it() {
    let args = [
        "quiz",
        "--seed",
        "2027",
        "--variants",
        "2",
        "--format",
        "moodle",
    ];
    let a = stdout(&args);
    assert_eq!(a, stdout(&args));
    assert!(a.contains("seed 2027, variant 2"));
    let exam = stdout(&[
        "quiz",
        "--seed",
        "2027",
        "--variants",
        "2",
        "--format",
        "latex",
    ]);
    let key = stdout(&[
        "quiz",
        "--seed",
        "2027",
        "--variants",
        "2",
        "--format",
        "latex",
        "--key",
    ]);
    assert!(exam.contains(r"\section*{Variant 2 (seed 2027)}"));
    assert!(key.contains(r"\section*{Variant 2 (seed 2027)}") && key.contains(r"\pm"));
    // The exam and its key state the same variants.
    let statement = |doc: &str| -> Vec<String> {
        doc.lines()
            .filter(|l| l.starts_with("Two sources of constant intensity"))
            .map(String::from)
            .collect()
    };
    assert_eq!(statement(&exam), statement(&key));
    assert_eq!(statement(&exam).len(), 2);
}

#[test]
fn quiz_refuses_what_it_cannot_do_naming_the_flag() {
    fails(
        &["quiz", "--seed", "1", "--format", "moodle", "--key"],
        "--key",
    );
    fails(&["quiz", "--seed", "1", "--exercises", "6.8,6.99"], "6.99");
    fails(&["quiz", "--seed", "1", "--exercises", "6.8,6.8"], "twice");
    fails(&["quiz", "--seed", "1", "--variants", "0"], "--variants");
    fails(&["quiz", "--variants", "2"], "--seed");
    fails(
        &["quiz", "--seed", "1", "--stress", "5", "--key"],
        "--stress",
    );
}

#[test]
fn quiz_stress_reports_ranges_and_refused_draws() {
    let out = stdout(&[
        "quiz",
        "--seed",
        "3",
        "--stress",
        "50",
        "--exercises",
        "6.17",
    ]);
    assert!(out.contains("Exercise 6.17: 50 variants kept"), "{out}");
    assert!(out.contains("fails: the ray meets the plane"), "{out}");
    let pt = stdout(&[
        "--lang",
        "pt",
        "quiz",
        "--seed",
        "3",
        "--stress",
        "50",
        "--exercises",
        "6.8",
    ]);
    assert!(
        pt.contains("variantes mantidas") && pt.contains(','),
        "{pt}"
    );
}

#[test]
fn check_says_right_or_which_mistake_an_answer_is() {
    let wrong = luz().args(["check", "6.19", "t=-1"]).assert().code(1);
    let text = String::from_utf8(wrong.get_output().stdout.clone()).unwrap();
    assert!(
        text.contains("wrong") && text.contains("sign error"),
        "{text}"
    );
    let right = stdout(&["check", "6.19", "t=1", "point=-1,1,1", "meets=yes"]);
    assert_eq!(right.matches("right").count(), 3, "{right}");
    fails(&["check", "6.19", "T=1"], "meets, t, point");
    fails(&["check", "6.19", "t"], "KEY=VALUE");
    let keys = stdout(&["check", "6.8"]);
    assert!(
        keys.contains("distance_1") && keys.contains("in m"),
        "{keys}"
    );
    let pt = stdout(&["--lang", "pt", "check", "6.8", "distance_1=4,0"]);
    assert!(pt.contains("certo"), "{pt}");
}

#[test]
fn check_reads_a_quiz_variant_from_its_seed() {
    let json = stdout(&[
        "quiz",
        "--seed",
        "9",
        "--variants",
        "2",
        "--exercises",
        "6.8",
        "--format",
        "json",
    ]);
    let q: serde_json::Value = serde_json::from_str(&json).unwrap();
    let d1 = q[1]["solution"]["answers"][0]["value"].as_f64().unwrap();
    assert_eq!(q[1]["number"], 2);
    let arg = format!("distance_1={d1}");
    stdout(&["check", "6.8", "--seed", "9", "--variant", "2", &arg]);
    // Against the chapter's numbers the same answer is wrong.
    luz().args(["check", "6.8", &arg]).assert().code(1);
    fails(&["check", "6.8", "--seed", "9", &arg], "--variant");
}

/// `-o -` writes the image to stdout (PNG), and the command's text (`--stats`, radiosity's
/// report) to stderr, so that the bytes on stdout are the image alone.
#[test]
fn dash_writes_the_image_to_stdout_and_the_text_to_stderr() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scene = format!("{root}/exercises/scenes/four-spheres.json");
    let out = luz()
        .args([
            "trace", &scene, "--width", "16", "--height", "12", "--stats", "-o", "-",
        ])
        .assert()
        .success();
    let o = out.get_output();
    assert!(o.stdout.starts_with(b"\x89PNG\r\n\x1a\n"));
    assert!(o.stdout.ends_with(b"IEND\xaeB`\x82"), "a whole PNG");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("16 × 12 pixels"), "{err}");
    let room = format!("{root}/exercises/rooms/unit-cube.json");
    let out = luz()
        .args([
            "radiosity",
            &room,
            "--subdivision",
            "2",
            "--width",
            "8",
            "--height",
            "8",
            "-o",
            "-",
        ])
        .assert()
        .success();
    let o = out.get_output();
    assert!(o.stdout.starts_with(b"\x89PNG\r\n\x1a\n"));
    assert!(String::from_utf8_lossy(&o.stderr).contains("patches"));
    // Only -o takes "-": a chart is a named SVG file.
    fails(&["study", "sphere", "--quick", "--chart", "-"], "--chart -");
}

/// A render killed with SIGTERM, SIGINT or SIGHUP exits with 130 and leaves neither the image
/// nor a temporary file behind.
#[cfg(unix)]
#[test]
fn a_killed_render_leaves_nothing_behind() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scene = format!("{root}/exercises/scenes/four-spheres.json");
    for signal in ["TERM", "INT", "HUP"] {
        let dir = std::env::temp_dir().join(format!("luz-kill-{signal}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let image = dir.join("big.png");
        let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("luz"))
            .args([
                "trace", &scene, "--width", "4000", "--height", "3000", "--quiet", "-o",
            ])
            .arg(&image)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Well into the render (which takes seconds), then the signal.
        std::thread::sleep(std::time::Duration::from_millis(400));
        let sent = std::process::Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(130), "SIG{signal}");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert!(left.is_empty(), "SIG{signal} left {left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn solve_draws_the_figure_of_one_exercise() {
    let dir = std::env::temp_dir().join(format!("luz-svg-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("fig.svg");
    let s = svg.to_str().unwrap();
    let text = stdout(&["solve", "6.8", "--set", "D=9", "--svg", s]);
    assert!(text.contains("Exercise 6.8"));
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(drawn.starts_with("<svg") && drawn.contains("x = 6 m"));
    fails(&["solve", "6.1", "--svg", s], "no figure");
    fails(&["solve", "6.8", "6.9", "--svg", s], "one exercise");
    fails(
        &[
            "solve",
            "6.8",
            "--svg",
            dir.join("fig.png").to_str().unwrap(),
        ],
        ".svg",
    );
    assert!(!dir.join("fig.png").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn explain_draws_the_ray_tree_to_svg() {
    let dir = std::env::temp_dir().join(format!("luz-tree-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = format!(
        "{}/exercises/scenes/glass-cube.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let svg = dir.join("tree.svg");
    let text = stdout(&[
        "trace",
        &scene,
        "--explain",
        "256,256",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(text.contains("refracted ray"));
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    fails(
        &["trace", &scene, "--svg", svg.to_str().unwrap()],
        "--explain",
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `luz study` tables and findings speak the user's language and never print e-notation: the
/// decimal comma and words in Portuguese, powers of ten as `× 10⁻¹⁵` in both.
#[test]
fn study_tables_speak_the_users_language_without_e_notation() {
    let e_notation = |t: &str| {
        t.split(|c: char| c.is_whitespace() || c == '(' || c == ',')
            .any(|w| {
                let w = w.trim_end_matches([')', ';', ':']);
                w.contains('e')
                    && w.split_once('e').is_some_and(|(m, x)| {
                        !m.is_empty()
                            && m.chars()
                                .all(|c| c.is_ascii_digit() || c == '.' || c == '-')
                            && x.trim_start_matches(['-', '+']).parse::<u32>().is_ok()
                    })
            })
    };
    for family in ["fresnel", "triangle"] {
        let en = stdout(&["study", family, "--quick"]);
        let pt = stdout(&["--lang", "pt", "study", family, "--quick"]);
        assert!(!e_notation(&en) && !e_notation(&pt), "{family}: e-notation");
        assert!(pt.contains(" × 10⁻") || family == "triangle", "{pt}");
        for english in [" per ", " against ", "fastest", " the "] {
            assert!(
                !pt.contains(english),
                "{family}: {english:?} in Portuguese:\n{pt}"
            );
        }
    }
    let pt = stdout(&[
        "--lang",
        "pt",
        "study",
        "intersect",
        "--batch",
        "8",
        "--reps",
        "3",
    ]);
    assert!(
        pt.contains("Casos:") && !pt.contains("Cases:") && !e_notation(&pt),
        "{pt}"
    );
}
